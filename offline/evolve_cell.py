"""One cell of the plan-library build: its task, its result, and the GA run that evolves it.

`run_cell` evolves one cell's plan from the seed genome (`offline.ga`, scored by
`offline.fitness` for the cell's obstacle position) with the cell's own seeds (`cell_seeds`);
it runs in a worker process (progress through the queue `_init_worker` sets), in this process,
or on a Dask worker. Used by `offline.build_plans` and the editor's evolve job.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from .fitness import FitnessConfig, make_fitness
from .ga import GAConfig, evolve


@dataclass(frozen=True)
class CellTask:
    """What a worker needs to evolve one cell's plan (picklable)."""

    index: int
    obstacle: tuple[float, float]        # field frame, metres
    nodes: np.ndarray                    # (n, 2) plan frame, metres
    seed_genome: np.ndarray              # (n, 3) accel, body_dir, ball_dir (radians)
    ga: GAConfig
    fitness_kind: str
    fitness: FitnessConfig
    seed: int


@dataclass(frozen=True)
class CellResult:
    """An evolved cell: best genome (n, 3), its fitness, history (G, 3), initial stats (3,)."""

    index: int
    genome: np.ndarray
    best_fitness: float
    history: np.ndarray
    initial_stats: np.ndarray
    seconds: float


_PROGRESS_QUEUE: Any = None              # set in pool workers by _init_worker


def _init_worker(q) -> None:
    global _PROGRESS_QUEUE
    _PROGRESS_QUEUE = q


def cell_seeds(seed: int, index: int) -> tuple[np.random.SeedSequence, int]:
    """Cell ``index``'s GA seed sequence and rollout seed, from the build seed only."""
    ga_ss, rollout_ss = np.random.SeedSequence([seed, index]).spawn(2)
    return ga_ss, int(rollout_ss.generate_state(1)[0])


def run_cell(task: CellTask, progress: Callable[[int, int, float], None] | None = None) -> CellResult:
    """Evolve one cell's plan. ``progress(cell, generation, best)`` is called now and then."""
    t0 = time.perf_counter()
    ga_ss, rollout_seed = cell_seeds(task.seed, task.index)
    fitness = make_fitness(task.fitness_kind, task.nodes, np.asarray(task.obstacle, float),
                           task.fitness, seed=rollout_seed)
    report = progress
    if report is None and _PROGRESS_QUEUE is not None:
        q = _PROGRESS_QUEUE
        report = lambda c, g, b: q.put((c, g, b))   # noqa: E731
    on_gen = None
    if report is not None:
        last = [0.0]
        total = task.ga.generations

        def on_gen(g: int, stats: np.ndarray) -> None:
            now = time.perf_counter()
            if now - last[0] >= 0.25 or g == total:
                last[0] = now
                report(task.index, g, float(stats[0]))
    res = evolve(task.seed_genome, fitness, task.ga, np.random.default_rng(ga_ss), on_generation=on_gen)
    return CellResult(task.index, res.best_genome, res.best_fitness, res.history,
                      res.initial_stats, time.perf_counter() - t0)
