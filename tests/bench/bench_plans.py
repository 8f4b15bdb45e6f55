"""Benchmarks of the plans package (issue: foundation). Run: python tests/bench/bench_plans.py

Targets: single-point query median < 30 us; blend + query for one obstacle and one dribbler
position median < 100 us; a batch of 100,000 points < 50 ms.
"""
from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from _timing import measure, report  # noqa: E402

import plans  # noqa: E402


def main() -> None:
    seed = plans.seed_plan()
    rng = np.random.default_rng(0)
    cells = np.array([[x, y] for x in np.linspace(-45, 45, 7) for y in np.linspace(-28, 28, 5)])
    lib = plans.PlanLibrary(cells, [seed.with_values(np.clip(seed.accel - rng.uniform(0, .2, len(seed)), 0, 1),
                                                     seed.body_dir, seed.ball_dir) for _ in cells])
    q1 = np.array([[-3.2, 1.1]])
    report("query, 1 point (plan.query)", measure(lambda: seed.query(q1), 5000), 30)
    report("query_one, 1 point (floats)", measure(lambda: seed.query_one(-3.2, 1.1), 5000), 30)
    ob = np.array([12.3, -7.9])
    report("blend + query_one, 1 obstacle + 1 point",
           measure(lambda: lib.blend(ob).query_one(-3.2, 1.1), 5000), 100)
    # a batch where dribblers are: inside the plan's node hull (x -12..7, y -7..7), 10% outside
    pts = np.concatenate([rng.uniform([-12, -7], [7, 7], (90000, 2)),
                          rng.uniform([-20, -15], [15, 15], (10000, 2))])
    report("query, batch of 100,000 points", measure(lambda: seed.query(pts), 30, 3), 50_000, "ms")
    obs = rng.uniform([-50, -32], [50, 32], (1000, 2))
    report("blend_tables, 1,000 obstacles (35 cells)", measure(lambda: lib.blend_tables(obs), 30, 3),
           None, "ms")


if __name__ == "__main__":
    main()
