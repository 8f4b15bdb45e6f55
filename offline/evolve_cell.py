"""One cell of the plan-library build: its task, its result, and the GA run that evolves it.

`run_cell` evolves one cell's plan from the seed genome (`offline.ga`, scored by
`offline.fitness` for the cell's obstacle position) with the cell's own seeds (`cell_seeds`);
it runs in a worker process (progress through the queue `_init_worker` sets), in this process,
or on a Dask worker. Used by `offline.build_plans` and the editor's evolve job.

Validation (``validation_top`` > 0; the library build's default, not the paper's): the GA scores
every plan of a generation on the same few training duels, and truncation never scores a
survivor again, so the best of the last population is partly the luckiest on those duels (a
winner's curse). `validate` plays the seed plan and the GA's ``validation_top`` best on
``validation_duels`` other duels (`VALIDATION_STARTS_SEED`, the cell's own noise) with the
rollout fitness alone, and the cell keeps the best of them: the seed unless a GA plan beats it.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, Callable

import numpy as np

from .fitness import Fitness, FitnessConfig, make_fitness
from .ga import GAConfig, GAResult, evolve

if TYPE_CHECKING:
    from .real_rescore import RealScores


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
    validation_top: int = 0                # 0: no validation (the GA's best is kept)
    validation_duels: int = 240


@dataclass(frozen=True)
class CellResult:
    """An evolved cell: the kept genome (n, 3), the GA's best fitness, history (G, 3), initial
    stats (3,), seconds; the seed's GA fitness; with validation, the validation scores (K + 1,)
    of the seed and the GA's K best and which was kept (``chosen``: 0 the seed, r the GA's
    rank r; -1 without validation: the GA's best) and those candidates' genomes (K + 1, n, 3);
    after ``build_plans --real-server``, their real trials (`offline.real_rescore.RealScores`),
    ``genome`` then being the candidate they kept."""

    index: int
    genome: np.ndarray
    best_fitness: float
    history: np.ndarray
    initial_stats: np.ndarray
    seconds: float
    seed_fitness: float = math.nan
    validation: np.ndarray | None = None
    chosen: int = -1
    candidates: np.ndarray | None = None
    real: "RealScores | None" = None

    @property
    def kept(self) -> str | None:
        """Which plan the validation kept: "seed" or "GA rank r" (None without validation)."""
        if self.validation is None:
            return None
        return candidate_name(self.chosen)


def candidate_name(k: int) -> str:
    """Validation candidate ``k``'s name: "seed" (0) or "GA rank k"."""
    return "seed" if k == 0 else f"GA rank {k}"


_PROGRESS_QUEUE: Any = None              # set in pool workers by _init_worker


def _init_worker(q) -> None:
    global _PROGRESS_QUEUE
    _PROGRESS_QUEUE = q


def cell_seeds(seed: int, index: int) -> tuple[np.random.SeedSequence, int]:
    """Cell ``index``'s GA seed sequence and rollout seed, from the build seed only."""
    ga_ss, rollout_ss = np.random.SeedSequence([seed, index]).spawn(2)
    return ga_ss, int(rollout_ss.generate_state(1)[0])


def validation_seed(seed: int, index: int) -> int:
    """Cell ``index``'s validation noise seed (a third child of the cell's seed sequence: the
    GA's and the rollout's seeds stay as `cell_seeds` gives them)."""
    return int(np.random.SeedSequence([seed, index]).spawn(3)[2].generate_state(1)[0])


def validation_fitness(task: CellTask) -> Fitness:
    """The rollout fitness of the cell's validation duels: the build's rollout options with
    ``validation_duels`` starts drawn from `VALIDATION_STARTS_SEED` and the cell's validation
    noise seed."""
    from .simulate import VALIDATION_STARTS_SEED      # the simulator only where it is needed
    options = {**dict(task.fitness.rollout), "n_starts": task.validation_duels,
               "starts_seed": VALIDATION_STARTS_SEED}
    return make_fitness("rollout", task.nodes, np.asarray(task.obstacle, float),
                        replace(task.fitness, rollout=options),
                        seed=validation_seed(task.seed, task.index))


def validation_candidates(task: CellTask, result: GAResult) -> np.ndarray:
    """The seed plan and the GA's ``task.validation_top`` best: (K + 1, n, 3)."""
    return np.concatenate([np.asarray(task.seed_genome, float)[None],
                           result.population[:task.validation_top]])


def validate(task: CellTask, result: GAResult, fitness: Fitness | None = None,
             candidates: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, int]:
    """``candidates`` (default `validation_candidates`) scored by ``fitness`` (default
    `validation_fitness`): (the kept genome (n, 3), the scores (K + 1,), its index: 0 the seed,
    r the GA's rank r). The first of the best is kept, so the seed stays unless beaten."""
    if candidates is None:
        candidates = validation_candidates(task, result)
    scores = np.asarray((fitness or validation_fitness(task))(candidates), float)
    if scores.shape != (len(candidates),) or not np.isfinite(scores).all():
        raise ValueError(f"cell {task.index}: the validation fitness returned {scores!r} for "
                         f"{len(candidates)} candidates")
    pick = int(np.argmax(scores))
    return candidates[pick].copy(), scores, pick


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
    genome, scores, chosen, candidates = res.best_genome, None, -1, None
    if task.validation_top > 0:
        candidates = validation_candidates(task, res)
        genome, scores, chosen = validate(task, res, candidates=candidates)
    return CellResult(task.index, genome, res.best_fitness, res.history, res.initial_stats,
                      time.perf_counter() - t0, res.seed_fitness, scores, chosen, candidates)
