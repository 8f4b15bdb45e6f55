"""Benchmarks of the plan editor (issue 14), in headless Chromium. Run: python tests/bench/bench_editor.py

Targets:
- an edit (move a node) redraws in under 50 ms with 200 nodes: from the edit in the page to
  the canvas redrawn with the server's new triangulation and interpolated field;
- PLAY of 8 starts (the paper's) answers in under 1 s: from the request in the page to the
  answer parsed (the simulation, 8 rollouts of up to 80 cycles, traces included);
- the page loads in under 1 s from a cold start of the server: from launching
  ``python -m offline.editor FILE`` to the page showing the plan (Chromium already running),
  for the 200-node plan and for the shipped 35-cell library (plans/data/library.yaml: its first
  view shows cell 0; the page reads the other cells afterwards, also timed).

Needs chromium, chromedriver and selenium (as tests/test_editor_browser.py).
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

import plans  # noqa: E402
from test_editor_browser import chromium_paths, start_chromium  # noqa: E402


def plan_200(seed: int = 0) -> plans.TrajectoryPlan:
    """A valid 200-node plan: the seed plan's values read at 200 jittered grid points."""
    rng = np.random.default_rng(seed)
    xs, ys = np.meshgrid(np.linspace(-13, 9, 20), np.linspace(-9, 9, 10))
    pts = np.stack([xs.ravel(), ys.ravel()], axis=1) + rng.uniform(-0.3, 0.3, (200, 2))
    pts = np.round(pts, 4)
    v = plans.seed_plan().query(pts)
    return plans.TrajectoryPlan(pts, np.clip(v.accel, 0, 1), v.body_dir, v.ball_dir,
                                {"source": "bench_editor: 200 nodes"})


def stats(ms) -> str:
    a = np.asarray(ms, float)
    return f"median {np.median(a):8.1f} ms   p99 {np.percentile(a, 99):8.1f} ms   (n={len(a)})"


def line(name: str, ms, target: float) -> None:
    ok = "ok" if float(np.median(ms)) < target else "MISSED"
    print(f"{name:<52} {stats(ms)}   target < {target:g} ms: {ok}", flush=True)


def start_server(path: Path):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.Popen([sys.executable, "-m", "offline.editor", str(path), "--port", "0"],
                         stdout=subprocess.PIPE, text=True, env=env)
    url = p.stdout.readline().split()[2]
    return p, url


def _cpu_ms(pid: int) -> float:
    """User + system CPU time of a running process so far (Linux /proc), ms."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        return 1000 * (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return float("nan")


def cold_start(drv, path: Path) -> dict:
    """One cold start of the editor on ``path``: launch to the plan shown (wall, ms), the
    page's part (navigation to shown), the server's CPU until then and, for a library, the
    page's time (from navigation) until every cell is read."""
    out = {}
    t0 = time.perf_counter()
    proc, url = start_server(path)
    try:
        drv.get(url)
        wait_ready(drv)
        out["cold"] = 1000 * (time.perf_counter() - t0)
        out["cpu"] = _cpu_ms(proc.pid)
        out["page"] = drv.execute_script("return window.editor.state.stats.readyMs")
        if drv.execute_script("return window.editor.state.doc.kind === 'library' && "
                              "window.editor.state.stats.lazyCells > 0"):
            t_all = time.time()
            while not drv.execute_script("return window.editor.state.stats.allCellsMs"):
                if time.time() - t_all > 60:
                    raise RuntimeError("the library's cells were not all read")
                time.sleep(0.01)
            out["all_cells"] = drv.execute_script("return window.editor.state.stats.allCellsMs")
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    drv.get("about:blank")
    return out


def wait_ready(drv, timeout: float = 30.0) -> None:
    t0 = time.time()
    while not drv.execute_script("return document.body && document.body.dataset.ready === '1'"):
        if time.time() - t0 > timeout:
            raise RuntimeError("the page did not get ready")
        time.sleep(0.005)


def main(runs: int = 7) -> int:
    found = chromium_paths()
    if isinstance(found, str):
        print(f"bench_editor skipped: {found}")
        return 0
    folder = Path(tempfile.mkdtemp(prefix="bench-editor-"))
    path = folder / "plan200.yaml"
    plans.save_plan(plan_200(), path)
    library = folder / "library.yaml"
    shutil.copy(plans.data_path("library.yaml"), library)
    profile = tempfile.mkdtemp(prefix="bench-editor-chromium-")
    drv = start_chromium(profile)
    drv.set_script_timeout(120)
    try:
        drv.get("about:blank")
        # --- cold start: launch the server, load the page, until the plan is drawn
        # (the plan and the library alternately, so that both see the same load)
        load0 = os.getloadavg()[0]
        plan_cs: dict = {k: [] for k in ("cold", "page", "cpu", "all_cells")}
        lib_cs: dict = {k: [] for k in plan_cs}
        for _ in range(runs):
            for acc, p in ((plan_cs, path), (lib_cs, library)):
                for k, v in cold_start(drv, p).items():
                    acc[k].append(v)
        proc, url = start_server(path)
        try:
            drv.get(url)
            wait_ready(drv)
            n = drv.execute_script("return window.editor.state.doc.nodes.length")
            assert n == 200, n
            # --- edits: move a node (200 nodes), time to the redraw with the new view
            rng = np.random.default_rng(1)
            moves = []
            for k in range(120):
                i = int(rng.integers(0, 200))
                x, y = drv.execute_script(f"return window.editor.state.doc.nodes[{i}].slice(0, 2)")
                dx, dy = rng.uniform(-0.2, 0.2, 2)
                ms = drv.execute_async_script(
                    "const done = arguments[arguments.length - 1];"
                    "window.editor.moveNode(arguments[0], arguments[1], arguments[2]).then(done);",
                    i, round(x + dx, 4), round(y + dy, 4))
                if k >= 10:
                    moves.append(ms)
            err = drv.execute_script("return window.editor.state.error")
            assert err is None, err
            # --- PLAY of the paper's 8 starts
            play = []
            for k in range(8):
                drv.execute_async_script(
                    "const done = arguments[arguments.length - 1];"
                    "window.editor.play().then(() => done(window.editor.state.stats.playMs));")
                if k >= 1:
                    play.append(drv.execute_script("return window.editor.state.stats.playMs"))
        finally:
            proc.terminate()
            proc.wait(timeout=30)
        print(f"plan editor, {n} nodes; Chromium {drv.capabilities.get('browserVersion')}")
        line("edit (move a node) -> redrawn, 200 nodes", moves, 50)
        line("PLAY, 8 starts (request -> answer in the page)", play, 1000)
        for what, cs in (("plan, 200 nodes", plan_cs), ("library, 35 cells", lib_cs)):
            print(f"cold start, {what}:")
            line("  server launch -> page shows the plan", cs["cold"], 1000)
            print(f"{'    of which the page (navigation -> ready)':<52} {stats(cs['page'])}")
            print(f"{'    server CPU time until ready (user + sys)':<52} {stats(cs['cpu'])}")
            if cs["all_cells"]:
                print(f"{'    page: navigation -> every cell read':<52} {stats(cs['all_cells'])}")
        print(f"  (load average {load0:.1f} at the start, {os.getloadavg()[0]:.1f} at the end, on "
              f"{os.cpu_count()} cores: wall times include waiting for the CPU)")
    finally:
        drv.quit()
        shutil.rmtree(profile, ignore_errors=True)
        shutil.rmtree(folder, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 7))
