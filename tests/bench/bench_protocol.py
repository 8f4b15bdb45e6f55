"""Benchmarks of agent.protocol, agent.localize and agent.world on the real transcripts.

Run: ``python tests/bench/bench_protocol.py`` (prints median / p99 per target).

Targets (issue 5): parsing a typical ``see`` median < 50 us; parse + world update + localize
per cycle median < 300 us. For comparison, Pyrus2D's parsers (Cyrus2D/Pyrus2D, pure Python)
on the same messages, when a copy is available under /tmp: the script prepares one from the
git mirror ``/work/.mirror/Cyrus2D+Pyrus2D/repo`` if that exists (files extracted to /tmp
only, never into this repository; its logging module is replaced by a stub that logs to
``logging`` because the original pulls in a debug client and pyrusgeom). Otherwise that part
is skipped with a message.
"""
from __future__ import annotations

import gc
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from agent import protocol as P  # noqa: E402
from agent.localize import localize  # noqa: E402
from agent.world import WorldModel  # noqa: E402

DATA = ROOT / "tests" / "data" / "transcripts"
PYRUS_DIR = Path(os.environ.get("PYRUS2D_DIR", "/tmp/pyrus2d"))
PYRUS_MIRROR = Path("/work/.mirror/Cyrus2D+Pyrus2D/repo")
PYRUS_FILES = ["lib/player/sensor/visual_sensor.py", "lib/player/sensor/body_sensor.py",
               "lib/parser/message_params_parser_see.py", "lib/rcsc/types.py",
               "lib/rcsc/game_time.py"]
_LOG_STUB = '''"""Stub of Pyrus2D's lib/debug/debug.py for an isolated benchmark (logging)."""
import logging


class _Log:
    def os_log(self):
        return logging.getLogger("pyrus2d")

    def sw_log(self):
        return self


log = _Log()
'''


def _recv(name: str) -> list[str]:
    return [ln[5:] for ln in (DATA / name).read_text().splitlines() if ln.startswith("recv ")]


def _stats(samples_ns: list[int]) -> tuple[float, float]:
    s = sorted(samples_ns)
    return statistics.median(s) / 1e3, s[min(len(s) - 1, int(0.99 * len(s)))] / 1e3


def _time_each(fn, items, rounds: int) -> list[int]:
    """Per-call wall time (ns) of fn(item) for every item, ``rounds`` times."""
    out = []
    pc = time.perf_counter_ns
    gc.disable()
    try:
        for _ in range(rounds):
            for it in items:
                t0 = pc()
                fn(it)
                out.append(pc() - t0)
    finally:
        gc.enable()
    return out


def _report(name: str, samples: list[int], target_us: float | None = None) -> float:
    med, p99 = _stats(samples)
    goal = "" if target_us is None else f"  (target median < {target_us:g} us: " \
        f"{'met' if med < target_us else 'NOT met'})"
    print(f"{name:<44} median {med:8.1f} us   p99 {p99:8.1f} us   n={len(samples)}{goal}")
    return med


def _prepare_pyrus() -> bool:
    if (PYRUS_DIR / PYRUS_FILES[0]).exists():
        return True
    if not PYRUS_MIRROR.exists():
        return False
    PYRUS_DIR.mkdir(parents=True, exist_ok=True)
    for f in PYRUS_FILES:
        data = subprocess.run(["git", "--git-dir", str(PYRUS_MIRROR), "show", f"HEAD:{f}"],
                              check=True, capture_output=True).stdout
        dest = PYRUS_DIR / f
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_bytes(data)
    (PYRUS_DIR / "lib" / "debug").mkdir(parents=True, exist_ok=True)
    (PYRUS_DIR / "lib" / "debug" / "debug.py").write_text(_LOG_STUB)
    return True


def main() -> None:
    a = _recv("player_A.txt")
    b = _recv("player_B.txt")
    sees = [t for t in a + b if t.startswith("(see ")]
    bodies = [t for t in a + b if t.startswith("(sense_body ")]
    print(f"{len(sees)} see and {len(bodies)} sense_body messages from player_A/B.txt "
          f"(mean see length {sum(map(len, sees)) / len(sees):.0f} chars, "
          f"{statistics.mean(len(P.parse(s).landmarks) for s in sees):.1f} landmarks)")
    print(f"python {sys.version.split()[0]}, {os.cpu_count()} cpu(s), load average "
          f"{os.getloadavg()[0]:.2f}")

    see_med = _report("parse(see)", _time_each(P.parse, sees, 100), 50)
    _report("parse(sense_body)", _time_each(P.parse, bodies, 50))
    parsed = [P.parse(s) for s in sees]
    _report("localize(see) alone", _time_each(
        lambda s: localize(s.landmarks, s.lines), parsed, 100))

    # one cycle = the messages up to and including its (think): sense_body [+ see] + think
    for name, team, msgs in (("A", "TeamA", a), ("B", "TeamB", b)):
        cycles, cur = [], []
        for t in msgs:
            cur.append(t)
            if t == "(think)":
                cycles.append(cur)
                cur = []
        head = [t for c in cycles for t in c if not (t.startswith("(sense_body")
                                                      or t.startswith("(see "))]
        play = [c for c in cycles if len(c) <= 4]  # the per-cycle messages only
        samples: list[int] = []
        see_samples: list[int] = []
        for _ in range(15):
            w = WorldModel(team)
            for t in head[:25]:  # init and params first
                w.update(P.parse(t))
            for c in play:
                t0 = time.perf_counter_ns()
                for t in c:
                    w.update(P.parse(t))
                dt = time.perf_counter_ns() - t0
                samples.append(dt)
                if any(t.startswith("(see ") for t in c):
                    see_samples.append(dt)
        _report(f"cycle parse+world+localize ({name}, all)", samples, 300)
        _report(f"cycle parse+world+localize ({name}, with see)", see_samples, 300)

    if not _prepare_pyrus():
        print(f"Pyrus2D: skipped (no copy at {PYRUS_DIR} and no mirror at {PYRUS_MIRROR}; "
              "fetch github:Cyrus2D/Pyrus2D to get one)")
        return
    sys.path.insert(0, str(PYRUS_DIR))
    try:
        from lib.player.sensor.body_sensor import SenseBodyParser
        from lib.player.sensor.visual_sensor import SeeParser
        from lib.rcsc.game_time import GameTime
    except Exception as e:  # pragma: no cover - depends on the copy
        print(f"Pyrus2D: skipped (cannot import its parser from {PYRUS_DIR}: {e})")
        return
    counter = iter(range(10 ** 9))

    def pyrus_see(text: str) -> None:
        SeeParser().parse(text, "TeamA", GameTime(next(counter), 0))

    def pyrus_body(text: str) -> None:
        SenseBodyParser().parse(text, GameTime(next(counter), 0))

    pyrus_med = _report("Pyrus2D SeeParser.parse(see)", _time_each(pyrus_see, sees, 100))
    ok_bodies = []
    for t in bodies:
        try:
            pyrus_body(t)
            ok_bodies.append(t)
        except (ValueError, IndexError) as e:
            failed = (t, e)
    if len(ok_bodies) < len(bodies):
        print(f"Pyrus2D SenseBodyParser fails on {len(bodies) - len(ok_bodies)} of {len(bodies)} "
              f"real sense_body messages (e.g. {type(failed[1]).__name__}: {failed[1]} on "
              f"{failed[0][:60]}...); timed on the others")
    if ok_bodies:
        _report("Pyrus2D SenseBodyParser.parse(sense_body)", _time_each(pyrus_body, ok_bodies,
                                                                         50))
        _report("parse(sense_body) on the same messages", _time_each(P.parse, ok_bodies, 50))
    print(f"ratio Pyrus2D / agent.protocol on see: {pyrus_med / see_med:.2f}x "
          f"(Pyrus2D keeps degrees, no validation; agent.protocol validates and converts)")


if __name__ == "__main__":
    main()
