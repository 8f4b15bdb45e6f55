"""Benchmarks of the player against the mock server. Run: python tests/bench/bench_player.py

Targets: per-cycle CPU time of one player (parse + world + decide + send) median < 1 ms,
p99 < 5 ms; eleven players (one process each) in synch mode: >= 50 simulated cycles per
second on 2 cores with none missed.
"""
from __future__ import annotations

import math
import os
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tests"))

from tests.mock import MockServer  # noqa: E402
from test_player import ThreadPlayer  # noqa: E402


def one_player(cycles: int = 400) -> None:
    with MockServer(manual=True) as m:
        p = ThreadPlayer(m.player_port)
        m.wait_for_players(1)
        m.add_defender("r", 0.0, 0.0, body=math.pi)
        m.step(3)
        m.place_player("l", 1, -30.0, 0.0, body=0.0)
        m.place_ball(-29.0, 0.0)
        m.set_play_mode("play_on")
        m.step(cycles)
        p.stop()
    c = np.array(p.player.stats.cycle_seconds[5:]) * 1e3
    d = np.array(p.player.stats.decide_seconds[5:]) * 1e3
    print(f"one player, {len(c)} cycles (dribbling, intercepting, defender near):")
    print(f"  per-cycle CPU (parse + world + decide + send): median {np.median(c):.3f} ms, "
          f"p99 {np.percentile(c, 99):.3f} ms   target < 1 ms / < 5 ms: "
          f"{'ok' if np.median(c) < 1 and np.percentile(c, 99) < 5 else 'MISSED'}")
    print(f"  of which decide: median {np.median(d):.3f} ms, p99 {np.percentile(d, 99):.3f} ms")


def eleven_players(cycles: int = 300) -> None:
    with MockServer() as m:
        proc = subprocess.Popen([sys.executable, "-m", "agent.team", "--team", "Bench",
                                 "--port", str(m.player_port), "--cycles", str(cycles + 20)],
                                cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        m.wait_for_players(11, timeout=60)
        m.step(5, timeout=60)
        m.place_ball(0.0, 0.0)
        m.set_play_mode("play_on")
        t0 = time.perf_counter()
        m.step(cycles, timeout=600)
        dt = time.perf_counter() - t0
        missed = m.missed_cycles
        proc.wait(60)
    rate = cycles / dt
    print(f"eleven players, synch mode, {cycles} cycles: {rate:.1f} cycles/s, {missed} missed   "
          f"target >= 50 cycles/s, 0 missed: {'ok' if rate >= 50 and missed == 0 else 'MISSED'}")


if __name__ == "__main__":
    one_player()
    eleven_players()
