"""Timings of agent.physics (run: python tests/bench/bench_physics.py).

Targets: one physics step (``step``) for 10,000 states below 5 ms (median); the mixed
candidate function ``apply_commands`` for 1000 states x 20 candidates (reported).
"""
from __future__ import annotations

import math
import time

import numpy as np

from agent.params import DEFAULT_SERVER_PARAMS as SP
from agent.params import TRANSCRIPT_PLAYER_TYPES, stack_player_types
from agent.physics import BallState, PlayerState, apply_commands, dash_accel, step


def timeit(fn, repeat: int) -> tuple[float, float]:
    fn()  # warm up
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    ms = np.array(times) * 1e3
    return float(np.median(ms)), float(np.percentile(ms, 99))


def states(rng, n):
    player = PlayerState.create(rng.uniform(-1, 1, (n, 2)), rng.uniform(-0.5, 0.5, (n, 2)),
                                rng.uniform(-math.pi, math.pi, n))
    ball = BallState.create(player.pos + rng.uniform(-1.2, 1.2, (n, 2)),
                            rng.uniform(-1, 1, (n, 2)))
    return player, ball


def main() -> None:
    rng = np.random.default_rng(0)
    n = 10_000
    player, ball = states(rng, n)
    accel = dash_accel(player, rng.uniform(0, 100, n), rng.uniform(-math.pi, math.pi, n)).accel
    baccel = np.zeros((n, 2))
    noise_rng = np.random.default_rng(1)
    collide = np.mean(np.linalg.norm(ball.pos - player.pos, axis=-1) < 0.5)
    print(f"step, {n} states ({collide:.0%} near a collision):")
    for label, r in (("noise off", None), ("noise on ", noise_rng)):
        med, p99 = timeit(lambda: step(player, ball, accel, baccel, SP, rng=r), 200)
        print(f"  {label}: median {med:.2f} ms, p99 {p99:.2f} ms  (target < 5 ms median)")

    b, c = 1000, 20
    player, ball = states(rng, b)
    kind = rng.integers(0, 4, (b, c))
    a1 = np.where(kind == 2, rng.uniform(-math.pi, math.pi, (b, c)), rng.uniform(0, 100, (b, c)))
    a2 = rng.uniform(-math.pi, math.pi, (b, c))
    types = stack_player_types(TRANSCRIPT_PLAYER_TYPES, rng.integers(0, 18, b)[:, None])
    print(f"apply_commands, {b} states x {c} candidates (mixed dash/turn/kick/none):")
    pb, bb = player[:, None], ball[:, None]
    for label, r, pt in (("noise off, type 0     ", None, TRANSCRIPT_PLAYER_TYPES[0]),
                         ("noise off, hetero types", None, types),
                         ("noise on,  hetero types", noise_rng, types)):
        med, p99 = timeit(lambda: apply_commands(pb, bb, kind, a1, a2, SP, pt, r), 100)
        print(f"  {label}: median {med:.2f} ms, p99 {p99:.2f} ms")


if __name__ == "__main__":
    main()
