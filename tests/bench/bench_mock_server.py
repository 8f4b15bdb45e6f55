"""Timings of the mock rcssserver (run: python tests/bench/bench_mock_server.py).

Targets: the team tests run 11 v 11 players for 300 cycles, so a whole synch cycle with 22
UDP clients (step, 22 sense_body, ~11 see, think/done round trip) must stay far below the
real server's 100 ms. Prints median / p99 per target.
"""
from __future__ import annotations

import math
import random
import socket
import statistics
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from agent.params import TRANSCRIPT_PLAYER_TYPES  # noqa: E402
from tests.mock import MockServer  # noqa: E402
from tests.mock.body import sense_body  # noqa: E402
from tests.mock.see import see  # noqa: E402
from tests.mock.sim import Simulator  # noqa: E402
from tests.mock.state import Player, World  # noqa: E402


def report(name: str, samples: list[float]) -> None:
    s = sorted(samples)
    p99 = s[min(len(s) - 1, int(0.99 * len(s)))]
    print(f"{name:48s} median {statistics.median(s) * 1e3:8.3f} ms   p99 {p99 * 1e3:8.3f} ms"
          f"   (n={len(s)})")


def world22() -> World:
    w = World()
    rng = random.Random(1)
    for side in ("l", "r"):
        for unum in range(1, 12):
            p = Player(side=side, unum=unum, team="A" if side == "l" else "B",
                       ptype=TRANSCRIPT_PLAYER_TYPES[unum % 18],
                       x=rng.uniform(-50, 50), y=rng.uniform(-30, 30),
                       body_c=rng.uniform(-math.pi, math.pi))
            p.body = p.body_c
            w.players.append(p)
    w.play_mode = "play_on"
    return w


def bench_messages() -> None:
    w = world22()
    rng = random.Random(0)
    for width in ("narrow", "normal", "wide"):
        for p in w.players:
            p.set_view_width(width)
        samples = []
        for _ in range(30):
            for p in w.players:
                t0 = time.perf_counter()
                see(w, p, rng)
                samples.append(time.perf_counter() - t0)
        report(f"see message, 22 players on the pitch, {width}", samples)
    samples = []
    for _ in range(200):
        for p in w.players[:5]:
            t0 = time.perf_counter()
            sense_body(p, 10)
            samples.append(time.perf_counter() - t0)
    report("sense_body message", samples)


def bench_step() -> None:
    w = world22()
    sim = Simulator(w)
    samples = []
    for k in range(200):
        for i, p in enumerate(w.players):
            if (i + k) % 3 == 0:
                sim.dash(p, 80, 0)
            elif (i + k) % 3 == 1:
                sim.turn(p, 20)
        t0 = time.perf_counter()
        sim.step()
        samples.append(time.perf_counter() - t0)
    report("simulation step (22 players, dash/turn mix)", samples)


def bench_synch_cycle(n_players: int = 22, cycles: int = 150) -> None:
    """Full synch cycles through UDP: every client answers (think) with a dash and (done)."""
    server = MockServer(synch=True).start()
    socks = []
    try:
        for k in range(n_players):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            s.settimeout(5.0)
            team = "TeamA" if k < 11 else "TeamB"
            s.sendto(f"(init {team} (version 19))\0".encode(), ("127.0.0.1", server.player_port))
            _, addr = s.recvfrom(8192)
            for _ in range(21):
                s.recvfrom(8192)
            socks.append((s, addr))
        server.set_play_mode("play_on")
        stop = threading.Event()

        def answer(s: socket.socket, addr) -> None:
            while not stop.is_set():
                try:
                    data, _ = s.recvfrom(65536)
                except (TimeoutError, socket.timeout, OSError):
                    return
                if data.startswith(b"(think)"):
                    s.sendto(b"(dash 60)\0", addr)
                    s.sendto(b"(done)\0", addr)

        threads = [threading.Thread(target=answer, args=sa, daemon=True) for sa in socks]
        for th in threads:
            th.start()
        server.step(10)
        samples = []
        for _ in range(cycles):
            t0 = time.perf_counter()
            server.step(1)
            samples.append(time.perf_counter() - t0)
        stop.set()
        report(f"synch cycle over UDP, {n_players} clients (think/done)", samples)
        print(f"{'':48s} missed cycles: {server.missed_cycles}")
    finally:
        server.stop()
        for s, _ in socks:
            s.close()


if __name__ == "__main__":
    bench_messages()
    bench_step()
    bench_synch_cycle(2)
    bench_synch_cycle(22)
