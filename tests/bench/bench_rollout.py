"""Benchmark of a GA generation with the rollout fitness. Run: python tests/bench/bench_rollout.py

Target: one generation, population 50, `rollout` fitness over 8 starts x 80 cycles: < 100 ms.
Also the `mixed` fitness (what build_plans uses) and the cost of one rollout batch.
"""
from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from _timing import measure, report  # noqa: E402

import plans  # noqa: E402
from offline import ga  # noqa: E402
from offline.fitness import make_fitness  # noqa: E402
from offline.simulate import make_rollout_fitness  # noqa: E402


def main() -> None:
    seed = plans.seed_plan()
    genome = np.stack([seed.accel, seed.body_dir, seed.ball_dir], axis=1)
    cfg = ga.GAConfig(population_size=50)
    rng = np.random.default_rng(0)
    pop = ga.initial_population(genome, rng, cfg)
    for kind in ("rollout", "mixed"):
        fit = make_fitness(kind, seed.positions, (10.0, 5.0), seed=1)
        values = fit(pop)
        state = {"pop": pop, "fit": values}

        def generation():
            state["pop"], state["fit"], _ = ga.step(state["pop"], state["fit"], fit, rng, cfg)
        report(f"one generation, population 50, {kind} fitness", measure(generation, 10, 2),
               100_000 if kind == "rollout" else None, "ms")
    roll = make_rollout_fitness(seed.positions, (10.0, 5.0))
    t = time.perf_counter()
    roll(pop)
    print(f"50 plans x 8 starts x up to 80 cycles of rollouts: {(time.perf_counter() - t) * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
