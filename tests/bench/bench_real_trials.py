"""Benchmark: real-server trials in synch mode, our player (the shipped library) against the
chaser, on the duel set. Run: python tests/bench/bench_real_trials.py [N_DUELS]

Target (issue 12): at least 600 simulated cycles per second. Needs rcssserver (the build cache,
$RCSSSERVER or PATH); prints one line and exits 0 without it. Reports the server cycles per
wall-clock second over the whole run (placement and settling included) and the trial cycles
alone, and the players' CPU per cycle. (A chaser in a process of its own was tried: no faster
on this shared 2-core machine, 186-217 against 245-289 cycles/s in a thread, back to back.)
"""
from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tests"))

from realserver import (RealServerUnavailable, build_loopback_shim,  # noqa: E402
                        start_real_server)


def main(n: int = 60) -> int:
    from agent.skills.dribble import DribbleSkill
    from offline import real_trials as rt
    with tempfile.TemporaryDirectory(prefix="bench-real-") as tmp:
        try:
            shim = build_loopback_shim(Path(tmp) / "shim")
            srv = start_real_server(Path(tmp) / "run", shim, synch_mode=True,
                                    extra_args=["server::fullstate_r=true"])
        except RealServerUnavailable as exc:
            print(f"skipped: {exc}")
            return 0
        times = []
        real_leave = rt._close_trainer

        def leave(trainer):                         # the server clock at the end
            times.append(trainer.seen.time if trainer.seen is not None else 0)
            real_leave(trainer)

        stats = {}
        real_close = rt._Sides.close

        def close(sides):                           # the players' CPU per cycle
            stats["player"] = sides.me.player.stats.cycle_seconds
            de = sides.others[1]
            stats["chaser"] = de.chaser.stats.decide_seconds if hasattr(de, "chaser") else []
            real_close(sides)

        rt._close_trainer = leave
        rt._Sides.close = close
        try:
            skill = DribbleSkill()
            t0, c0 = time.perf_counter(), time.process_time()
            res = rt.run_duels(skill, rt.duel_starts(n), srv.port, srv.coach_port,
                               defender="chaser")
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        finally:
            rt._close_trainer = real_leave
            rt._Sides.close = real_close
            srv.stop()
    server_cycles = times[0]
    trial = int(res.cycles.sum())
    print(f"{n} duels, our player (shipped library) vs the chaser, synch mode: "
          f"{server_cycles} server cycles in {wall:.1f} s = {server_cycles / wall:.0f} cycles/s "
          f"(target >= 600); trial cycles alone {trial} = {trial / wall:.0f}/s")
    import numpy as np
    pc = np.asarray(stats["player"])
    print(f"per server cycle: wall {wall / server_cycles * 1e3:.2f} ms, CPU of this process (trainer, "
          f"dribbler, chaser) {cpu / server_cycles * 1e3:.2f} ms; our player's cycle (thread time) "
          f"median {np.median(pc) * 1e6:.0f} us, mean {pc.mean() * 1e6:.0f} us, p99 "
          f"{np.percentile(pc, 99) * 1e6:.0f} us; the chaser's decision median "
          f"{np.median(stats['chaser']) * 1e6:.0f} us; os.cpu_count() = {os.cpu_count()}, load "
          f"average {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 60))
