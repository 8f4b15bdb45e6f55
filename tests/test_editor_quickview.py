"""The editor's cold start (offline.editor.quickview): the page, the opened document and its
first view are served without numpy or scipy, and are exactly what the `plans` path gives;
anything quickview does not vouch for goes to `plans` (PlanError's own messages)."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import plans
from offline.editor import document as docmod
from offline.editor import quickdoc, quickview as qv

ROOT = Path(__file__).resolve().parents[1]


def _random_plan(seed: int, n: int | None = None) -> plans.TrajectoryPlan:
    rng = np.random.default_rng(seed)
    n = n or int(rng.integers(3, 250))
    pts = np.round(rng.uniform(-15, 15, (n, 2)), 3)
    return plans.TrajectoryPlan(pts, rng.uniform(0, 1, n), rng.uniform(-1.5, 1.5, n),
                                rng.uniform(-1.5, 1.5, n), {"seed": seed, 3: (1, 2)})


def _jittered_200(seed: int) -> plans.TrajectoryPlan:
    rng = np.random.default_rng(seed)
    xs, ys = np.meshgrid(np.linspace(-13, 9, 20), np.linspace(-9, 9, 10))
    pts = np.round(np.stack([xs.ravel(), ys.ravel()], axis=1) + rng.uniform(-0.3, 0.3, (200, 2)), 4)
    v = plans.seed_plan().query(pts)
    return plans.TrajectoryPlan(pts, np.clip(v.accel, 0, 1), v.body_dir, v.ball_dir)


def _files(tmp_path):
    out = [Path(plans.data_path("seed.yaml")), Path(plans.data_path("library.yaml"))]
    for s in range(4):
        out.append(tmp_path / f"j{s}.yaml")
        plans.save_plan(_jittered_200(s), out[-1], header="a header\nline two")
    for s in range(6):
        out.append(tmp_path / f"r{s}.yaml")
        plans.save_plan(_random_plan(s), out[-1])
    return out


def _same_view(q: dict, ref: dict) -> None:
    assert sorted(sorted(t) for t in q["triangles"]) == sorted(sorted(t) for t in ref["triangles"])
    assert q["field"] == ref["field"]


def test_document_and_view_equal_the_plans_path(tmp_path):
    shown = 0
    for f in _files(tmp_path):
        q = quickdoc.read_document(f, f.name)
        full = docmod.read_document(f, f.name)
        rows = q.pop("_rows")
        assert q == full, f.name
        v = qv.view(rows)
        plan = docmod.build_view_plan(full, cell=0 if full["kind"] == "library" else None,
                                      quick=True)
        if v is not None:
            _same_view(v, docmod.view(plan))
            shown += 1
    assert shown >= 10                 # quickview answers nearly all (the seed grid included)
    # the shipped seed plan's grid has no unique triangulation: its triangles are recorded
    seed = quickdoc.read_document(plans.data_path("seed.yaml"), "seed.yaml")["_rows"]
    assert qv._unique_delaunay([tuple(r[:2]) for r in seed]) is None
    assert qv.view(seed) is not None


def test_known_triangles_are_scipys_for_the_shipped_node_sets():
    recorded = json.loads((ROOT / "offline/editor/known_triangles.json").read_text())
    assert qv.record_known([plans.data_path("seed.yaml"), plans.data_path("library.yaml")]) == recorded


def test_cocircular_nodes_unknown_to_it_are_left_to_plans():
    xs, ys = np.meshgrid(np.arange(-6.0, 7.0, 3.0), np.arange(-4.0, 5.0, 2.0))
    rows = [[float(x), float(y), 1.0, 0.0, 0.0] for x, y in zip(xs.ravel(), ys.ravel())]
    assert qv.view(rows) is None       # a square grid: two Delaunay diagonals per square


@pytest.mark.parametrize("accel, plans_says", [
    ("1.0", None),                                           # valid: the control
    ("1.5", "nodes[0].accel: 1.5 is outside [0, 1]"),
    ("1.0000000001", None),                                  # valid (plans' tolerance), doubtful
    (".nan", "nodes[0].accel: is not a finite number"),
    ("true", "nodes[0].accel: must be a number, got True"),
])
def test_doubtful_files_go_to_plans(tmp_path, accel, plans_says):
    text = Path(plans.data_path("seed.yaml")).read_text()
    assert "{x: -12.0, y: -7.0, accel: 1.0," in text
    f = tmp_path / "p.yaml"
    f.write_text(text.replace("{x: -12.0, y: -7.0, accel: 1.0,",
                              "{x: -12.0, y: -7.0, accel: " + accel + ",", 1))
    q = quickdoc.read_document(f, "p.yaml")
    if accel == "1.0":
        assert q is not None
        return
    assert q is None                   # never vouches for a doubtful file: plans answers
    if plans_says:
        with pytest.raises(plans.PlanError) as exc:
            docmod.read_document(f, "p.yaml")
        assert str(exc.value) == "p.yaml: " + plans_says
    else:
        docmod.read_document(f, "p.yaml")


def test_first_page_open_and_view_are_served_without_numpy_or_scipy(tmp_path):
    """Fails if any of the page's first requests (the page, its JS and CSS, /api/info,
    /api/open, /api/files, the first /api/view) makes the server import numpy or scipy, or if
    a library's first view parses more than its header, cell heads and cell 0 (``yaml.safe_load``
    counted); the cells read afterwards (/api/cells) make the full parse's document."""
    for name in ("seed.yaml", "library.yaml"):
        shutil.copy(plans.data_path(name), tmp_path / name)
    plans.save_plan(_jittered_200(0), tmp_path / "p200.yaml")
    script = textwrap.dedent("""
        import json, sys, threading, urllib.request
        import yaml
        parsed, safe_load = [], yaml.safe_load
        yaml.safe_load = lambda text: parsed.append(len(text)) or safe_load(text)
        from offline.editor import background, server as S
        background.BACKGROUND.set()        # no background import: see what the requests import
        srv = S.EditorServer(sys.argv[1], port=0)
        threading.Thread(target=srv.serve_forever, daemon=True).start()
        def get(path, body=None):
            req = urllib.request.Request(srv.url.rstrip("/") + path,
                                         data=None if body is None else json.dumps(body).encode(),
                                         headers={"Content-Type": "application/json"})
            with urllib.request.urlopen(req) as r:
                data = r.read()
            return json.loads(data) if path.startswith("/api") else data
        for p in ("/", "/static/cells.js", "/static/editor.js", "/static/editor.css"):
            assert len(get(p)) > 100, p
        info = get("/api/info")
        opened = get("/api/open?lazy=1")
        doc = opened["document"]
        get("/api/files")
        body = {"document": doc}
        if doc["kind"] == "library":
            body["cell"] = 0
        view = get("/api/view", body)
        loaded = sorted(m for m in ("numpy", "scipy", "plans", "offline.simulate") if m in sys.modules)
        first = {"parsed": sum(parsed), "calls": len(parsed), "lazy": doc["kind"] == "library" and
                 [i for i, c in enumerate(doc["cells"]) if c["values"] is None]}
        if doc["kind"] == "library":    # the other cells, as the page asks for them
            rest = ",".join(str(i) for i in first["lazy"])
            got = get(f"/api/cells?token={opened['cells_token']}&cells={rest}")["values"]
            for k, v in got.items():
                doc["cells"][int(k)]["values"] = v
        print(json.dumps({"loaded": loaded, "ok": view.get("ok"), "tri": len(view["triangles"]),
                          "field": len(view["field"]["accel"]), "version": info["version"],
                          "doc": doc, "view": view, "first": first}))
    """)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    for name in ("seed.yaml", "library.yaml", "p200.yaml", "new.yaml"):
        r = subprocess.run([sys.executable, "-c", script, str(tmp_path / name)], env=env,
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        out = json.loads(r.stdout)
        assert out["loaded"] == [], f"{name}: the first view imported {out['loaded']}"
        assert out["ok"] and out["tri"] > 0 and out["field"] > 100, name
        assert out["version"] == plans.__version__
        if name == "library.yaml":      # header, heads and cell 0: ~5 % of the text, not all
            size = len((tmp_path / name).read_text())
            assert out["first"]["lazy"] == list(range(1, 35))
            assert 0 < out["first"]["parsed"] < 0.1 * size, out["first"]
        else:
            assert out["first"]["calls"] == 1, out["first"]
        if name == "new.yaml":          # a new file: the seed plan, written on SAVE
            want = docmod.to_document(plans.seed_plan(), name)
            want["metadata"] = {"source": "new plan, from the seed plan"}
        else:
            want = docmod.read_document(tmp_path / name, name)
        assert out["doc"] == want, name
        view = docmod.view(docmod.build_view_plan(want, cell=0 if want["kind"] == "library"
                                                  else None, quick=True))
        _same_view(out["view"], view)
