"""Benchmark: real-server trials in synch mode, our player (the shipped library) against the
chaser, on the duel set. Run: python tests/bench/bench_real_trials.py [N_DUELS] [--micro-sleep US]

Target (issue 12): at least 600 simulated cycles per second. Needs rcssserver (the build cache,
$RCSSSERVER or PATH); prints one line and exits 0 without it. Reports the server cycles per
wall-clock second over the whole run (placement and settling included) and the trial cycles
alone; per server cycle the CPU of rcssserver, of this process (the trainer) and of our player
(our player and the chaser play in processes of their own by default, `agent.process.PlayerProcess`
and `agent.defenders.chaser.ChaserProcess`; ``RCSS_TRIAL_THREADS=1``: threads of this one, as
before); and `DribbleSkill.decide`'s CPU per call, over all trial cycles
and over those in which the duel executor chose the command (the duels proper), with the load
average (the machine is shared: compare runs made side by side).

Where the time went (2026-12-17, 2 cores shared with other work): with the trainer, the chaser
and our player as threads of one process (and the server's default synch_micro_sleep of 1 us)
a cycle cost 2.7-3.1 ms of CPU in this process (trainer ~0.5, chaser ~0.4, player 1.2-1.6), all
serialised by the interpreter lock, plus 1.0-1.7 ms in rcssserver (most of it polling for the
(done)s every ~60 us): 180-243 cycles/s at load 2-4. With the player and the chaser in processes
of their own and synch_micro_sleep 200, the same work spreads over the 2 cores: trainer
0.33-0.43 ms, server 0.5-0.74 ms, player 1.2-1.45 ms (its `DribbleSkill.decide`, called in ~28%
of the cycles, 1.9-2.2 ms median in the cycles where the duel executor chose): 232-350 cycles/s
side by side (farm-bench, 5 runs each, wall per run 0.69x), 582 once at load 4 with a faster
decide (1.7 ms). The critical path is now our player's cycle plus the server's step; on a busy
machine the sum of the CPU above over the cores left.

The server runs with `offline.real.sides.SERVER_ARGS` (``fullstate_r``, ``synch_micro_sleep=200``:
the server's poll interval while it waits for the (done)s; its default, 1 us, polls every ~60 us);
``--micro-sleep US`` sets another (1: the server's default).
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tests"))

from realserver import (RealServerUnavailable, build_loopback_shim,  # noqa: E402
                        start_real_server)

_DECIDES: list[tuple[float, bool]] = []     # (CPU s, duel executor chose) per decide, per process
_DUEL_ACTIVE = [False]


def _instrument_decide() -> None:
    """Time `DribbleSkill.decide` (thread CPU) and note whether the duel executor chose the
    command; patched on the class before the player's process forks, so it inherits it."""
    from agent.skills.dribble import DribbleSkill
    decide, duel = DribbleSkill.decide, DribbleSkill._duel_one

    def timed_decide(self, state):
        _DUEL_ACTIVE[0] = False
        t0 = time.thread_time()
        out = decide(self, state)
        _DECIDES.append((time.thread_time() - t0, _DUEL_ACTIVE[0]))
        return out

    def noted_duel(self, *a, **k):
        out = duel(self, *a, **k)
        _DUEL_ACTIVE[0] = out is not None
        return out

    DribbleSkill.decide, DribbleSkill._duel_one = timed_decide, noted_duel


def _collect(brain) -> list[tuple[float, bool]]:
    """In the player's process (`PlayerProcess.apply`): its decide records."""
    return list(_DECIDES)


def _cpu_seconds(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _ms(x) -> str:
    x = np.asarray(x) * 1e3
    if not len(x):
        return "n/a"
    return f"median {np.median(x):.2f} ms, p90 {np.percentile(x, 90):.2f}, mean {x.mean():.2f}"


def main(n: int = 60, micro_sleep: int | None = None) -> int:
    from agent.skills.dribble import DribbleSkill
    from offline import real_trials as rt
    from offline.real import sides as rs
    from offline.real.rules import duel_starts
    from offline.simulate import SUCCESS
    _instrument_decide()
    extra = list(rs.SERVER_ARGS)          # fullstate for the chaser, synch_micro_sleep 200
    if micro_sleep is not None:
        extra = [a for a in extra if "synch_micro_sleep" not in a] + \
            [f"server::synch_micro_sleep={micro_sleep}"]
    load0 = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="bench-real-") as tmp:
        try:
            shim = build_loopback_shim(Path(tmp) / "shim")
            srv = start_real_server(Path(tmp) / "run", shim, synch_mode=True, extra_args=extra)
        except RealServerUnavailable as exc:
            print(f"skipped: {exc}")
            return 0
        times = []
        real_leave = rs._close_trainer

        def leave(trainer):                         # the server clock at the end
            times.append(trainer.seen.time if trainer.seen is not None else 0)
            real_leave(trainer)

        stats = {}
        real_close = rs._Sides.close

        def close(sides):                           # the players' CPU per cycle
            try:
                stats["decides"] = sides.me.apply(_collect)
            except Exception as exc:                # noqa: BLE001 (a bench: say it, go on)
                print(f"could not collect the decide times: {exc}")
                stats["decides"] = []
            real_close(sides)                       # (a player process sends its stats at stop)
            stats["player"] = sides.me.stats.cycle_seconds
            stats["processes"] = sides.processes
            stats["chaser"] = sides.others[1].stats.decide_seconds

        rs._close_trainer = leave               # where _Sides.close calls it
        rs._Sides.close = close
        try:
            skill = DribbleSkill()
            s0 = _cpu_seconds(srv.pid)
            t0, c0 = time.perf_counter(), time.process_time()
            res = rt.run_duels(skill, duel_starts(n), srv.port, srv.coach_port,
                               defender="chaser")
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            server_cpu = _cpu_seconds(srv.pid) - s0
        finally:
            rs._close_trainer = real_leave
            rs._Sides.close = real_close
            srv.stop()
    server_cycles = times[0]
    trial = int(res.cycles.sum())
    where = "processes of their own" if stats["processes"] else "threads of this process"
    print(f"{n} duels, our player (shipped library) vs the chaser, both in {where}, synch mode"
          f", {' '.join(a.split('::')[1] for a in extra)}: "
          f"{server_cycles} server cycles in {wall:.1f} s = {server_cycles / wall:.0f} cycles/s "
          f"(target >= 600); trial cycles alone {trial} = {trial / wall:.0f}/s; "
          f"successes {int((res.outcome == SUCCESS).sum())}/{n}")
    pc = np.asarray(stats["player"])
    mine = "trainer" + ("" if stats["processes"] else ", chaser, dribbler")
    print(f"per server cycle: wall {wall / server_cycles * 1e3:.2f} ms; CPU of rcssserver "
          f"{server_cpu / server_cycles * 1e3:.2f} ms, of this process ({mine}) "
          f"{cpu / server_cycles * 1e3:.2f} ms, our player's cycle (thread CPU) "
          f"{_ms(pc)}, p99 {np.percentile(pc, 99) * 1e3:.2f}; the chaser's decision median "
          f"{np.median(stats['chaser']) * 1e6:.0f} us")
    d = np.array([t for t, _ in stats["decides"]])
    duel = np.array([t for t, a in stats["decides"] if a])
    print(f"DribbleSkill.decide (thread CPU): all {len(d)} calls {_ms(d)}; duel executor "
          f"chose ({len(duel)} calls) {_ms(duel)}; os.cpu_count() = {os.cpu_count()}, load "
          f"average {load0:.1f} before, {os.getloadavg()[0]:.1f} after")
    return 0


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("n", nargs="?", type=int, default=60, help="duels (default 60)")
    ap.add_argument("--micro-sleep", type=int, default=None,
                    help="server::synch_micro_sleep in us (default 200, SERVER_ARGS; the "
                         "server's own default is 1)")
    a = ap.parse_args()
    sys.exit(main(a.n, a.micro_sleep))
