"""The genetic algorithm of Section III.C, vectorised over the population.

An individual is a trajectory plan's node values, a genome (n, 3): ``accel`` (fraction of the
maximum dash acceleration, [0, 1]), ``body_dir`` and ``ball_dir`` (radians, [-pi/2, pi/2]);
node positions x, y are fixed and not evolved. A population is (P, n, 3).

One generation (Steps 1-4 of the paper), with these readings of what the paper leaves open:

1. Parent selection. ``parent_selection_probability`` (Table I: 0.6) is read as the fraction of
   the population copied into the mating pool: ``round(0.6 * P)`` parents are drawn (with
   replacement) by roulette wheel, rank, stochastic universal sampling (SUS) or tournament.
   Roulette and SUS need positive weights: a fitness with all values > 0 (the paper's, a sum
   of exponentials) is used as it is; otherwise it is shifted to ``f - min(f) + (max - min) / P``
   so that the worst keeps a small chance, and a population of equal fitness is drawn uniformly.
   Rank is linear ranking with pressure ``rank_pressure`` s in [1, 2]: the best is expected
   s times per draw of P, the worst 2 - s times (ties share their average rank).
   Tournament: the best of ``tournament_size`` individuals drawn uniformly with replacement.
2. Crossover. The pool is shuffled and paired; each pair is crossed with probability
   ``crossover_probability`` (Table I: 0.8) into two children by the weighted mean of eqs. (2)
   and (3), w_i, w_j uniform in ``crossover_weight_range`` (0.8, 1.2), one pair of weights per
   pair of parents, the same for every parameter. Uncrossed pairs give no child (they are
   already in the population).
3. Mutation (eq. 4). Of the population and the offspring, a fraction ``mutation_rate``
   (default 1: all of them) each give one mutant; every parameter gets
   ``max_k * GRN * mutation_coefficient / 100`` with ``max_k`` = pi for the angles (the paper's
   180 deg) and 1 for accel, GRN a Gaussian of standard deviation ``grn_sigma`` truncated to
   [-1, 1] (values outside are drawn again). Values are clipped to Table I's ranges.
4. Truncation. Population, offspring and mutants are ranked by fitness and the best P go on
   (ties keep the earlier: population before offspring before mutants). So the best fitness
   never decreases; a survivor's fitness is not re-evaluated.

The initial population is the seed plan and P - 1 mutants of it made by eq. (4) with
``initial_mutation_coefficient`` (not given in Table I; default 10, i.e. up to 18 deg and 0.1
of accel, about twice the later mutations' spread, to scatter the start around the hand-made
plan). ``keep_seed=False`` replaces the seed itself by one more mutant.

Heading variants (an extension; the paper starts from the seed and its mutants only; off by
default, on in the library build): eq. (4)'s mutants stay within a few degrees of the seed, and
no sequence of them turns a whole plan, while in simulated duels the side a plan sends the
dribbler decides more than any node's detail (on 1,000 fresh duels per plan, the seed with
every body direction at +30 deg scored 69% where the seed scored 54%, at one cell). So the
initial population may hold, after the seed, the seed ``turned`` by each angle of
``seed_rotations`` (every body direction plus the angle, clipped to Table I's range) and a
``straight`` plan for each heading of ``straight_headings`` (every body direction at the
heading, every ball direction 0, the seed's accelerations); the mutants fill the rest.

Randomness comes from one ``numpy.random.Generator``: the same seed gives identical results.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Callable

import numpy as np

# The operators live in offline.ga_operators; imported here, they keep the old import paths.
from .ga_operators import (LOWER, PARAM_MAX, UPPER, crossover, mutate,  # noqa: F401
                           rank_probabilities, roulette_weights, select_parents, select_rank,
                           select_roulette, select_sus, select_tournament, truncated_grn,
                           weighted_mean_crossover)

SELECTIONS = ("roulette", "rank", "sus", "tournament")

Fitness = Callable[[np.ndarray], np.ndarray]


class GAError(ValueError):
    """Bad GA parameters, seed genome or fitness output."""


@dataclass(frozen=True)
class GAConfig:
    """Every parameter of the GA; defaults are Table I's where it gives one.

    population_size: P (50). generations: generation count (Table I: 1000).
    selection: one of SELECTIONS (Table I: roulette).
    parent_selection_probability: fraction of P copied into the mating pool (0.6).
    crossover_probability: per pair of parents (0.8). crossover_weight_range: (0.8, 1.2).
    mutation_coefficient: eq. (4)'s coefficient (4). initial_mutation_coefficient: for the
    initial population (10; not in Table I). mutation_rate: fraction of population + offspring
    that each give one mutant (1). grn_sigma: standard deviation of the GRN before truncation
    to [-1, 1] (0.5). tournament_size (3), rank_pressure (1.5): for those selections.
    keep_seed: the seed plan itself is individual 0 of the initial population (True).
    seed_rotations, straight_headings: heading variants of the seed in the initial population
    (degrees; module doc), after the seed; () each by default.
    """

    population_size: int = 50
    generations: int = 1000
    selection: str = "roulette"
    parent_selection_probability: float = 0.6
    crossover_probability: float = 0.8
    crossover_weight_range: tuple[float, float] = (0.8, 1.2)
    mutation_coefficient: float = 4.0
    initial_mutation_coefficient: float = 10.0
    mutation_rate: float = 1.0
    grn_sigma: float = 0.5
    tournament_size: int = 3
    rank_pressure: float = 1.5
    keep_seed: bool = True
    seed_rotations: tuple[float, ...] = ()
    straight_headings: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        _int("population_size", self.population_size, 2)
        _int("generations", self.generations, 0)
        _int("tournament_size", self.tournament_size, 1)
        if self.selection not in SELECTIONS:
            raise GAError(f"selection must be one of {', '.join(SELECTIONS)}, got {self.selection!r}")
        for name in ("parent_selection_probability", "crossover_probability", "mutation_rate"):
            v = _num(name, getattr(self, name))
            if not 0.0 <= v <= 1.0:
                raise GAError(f"{name} must be in [0, 1], got {v!r}")
        if self.mating_pool_size < 2 and self.crossover_probability > 0:
            raise GAError(f"parent_selection_probability {self.parent_selection_probability!r} x "
                          f"population_size {self.population_size} gives a mating pool of "
                          f"{self.mating_pool_size}; crossover needs at least 2 parents")
        for name in ("mutation_coefficient", "initial_mutation_coefficient"):
            if _num(name, getattr(self, name)) < 0:
                raise GAError(f"{name} must be >= 0, got {getattr(self, name)!r}")
        if _num("grn_sigma", self.grn_sigma) <= 0:
            raise GAError(f"grn_sigma must be > 0, got {self.grn_sigma!r}")
        if not 1.0 <= _num("rank_pressure", self.rank_pressure) <= 2.0:
            raise GAError(f"rank_pressure must be in [1, 2], got {self.rank_pressure!r}")
        w = self.crossover_weight_range
        try:
            lo, hi = (float(v) for v in w)
        except (TypeError, ValueError):
            raise GAError(f"crossover_weight_range must be two numbers (low, high), got {w!r}") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= hi):
            raise GAError(f"crossover_weight_range must satisfy 0 < low <= high, got {w!r}")
        object.__setattr__(self, "crossover_weight_range", (lo, hi))
        if not isinstance(self.keep_seed, bool):
            raise GAError(f"keep_seed must be true or false, got {self.keep_seed!r}")
        for name, limit in (("seed_rotations", 180.0), ("straight_headings", 90.0)):
            object.__setattr__(self, name, _angles(name, getattr(self, name), limit))
        n_variants = len(self.seed_rotations) + len(self.straight_headings)
        if n_variants + int(self.keep_seed) > self.population_size:
            raise GAError(f"seed_rotations and straight_headings give {n_variants} heading "
                          f"variants, more than population_size {self.population_size} "
                          f"{'less the seed ' if self.keep_seed else ''}holds; give fewer "
                          "(seed_rotations: [] and straight_headings: [] in a settings file) "
                          "or a larger population")

    @property
    def mating_pool_size(self) -> int:
        """Parents drawn per generation: round(parent_selection_probability * P)."""
        return int(round(self.parent_selection_probability * self.population_size))

    def to_dict(self) -> dict:
        """Plain types, for metadata and YAML."""
        d = asdict(self)
        d["crossover_weight_range"] = list(self.crossover_weight_range)
        d["seed_rotations"] = list(self.seed_rotations)
        d["straight_headings"] = list(self.straight_headings)
        return d


@dataclass(frozen=True)
class GAResult:
    """What `evolve` returns.

    best_genome (n, 3) and best_fitness: the best individual of the last population.
    history (G, 3): best, mean and worst fitness of the population after each generation 1..G.
    initial_stats (3,): the same for the initial population. population (P, n, 3) and
    fitness (P,): the last population, best first. evaluations: fitness evaluations made.
    seed_fitness: the seed plan's own fitness (NaN when ``keep_seed`` is off).
    """

    best_genome: np.ndarray
    best_fitness: float
    history: np.ndarray
    initial_stats: np.ndarray
    population: np.ndarray
    fitness: np.ndarray
    evaluations: int
    seed_fitness: float = math.nan


def heading_variants(seed_genome: np.ndarray, config: GAConfig) -> np.ndarray:
    """The seed's heading variants (V, n, 3), V = len(seed_rotations) + len(straight_headings):
    the seed turned by each rotation (body directions + angle, clipped to Table I), then a
    straight plan per heading (body directions at the heading, ball directions 0, the seed's
    accelerations). Degrees in the config, radians in the genomes."""
    seed = np.asarray(seed_genome, dtype=float)
    turned = np.repeat(seed[None], len(config.seed_rotations), axis=0)
    turned[:, :, 1] += np.radians(np.asarray(config.seed_rotations, float))[:, None]
    straight = np.repeat(seed[None], len(config.straight_headings), axis=0)
    straight[:, :, 1] = np.radians(np.asarray(config.straight_headings, float))[:, None]
    straight[:, :, 2] = 0.0
    return np.clip(np.concatenate([turned, straight]), LOWER, UPPER)


def initial_population(seed_genome: np.ndarray, rng: np.random.Generator,
                       config: GAConfig) -> np.ndarray:
    """The seed (if keep_seed), its heading variants (`heading_variants`), and mutants of the
    seed with the initial mutation coefficient for the rest: (P, n, 3)."""
    head = [seed_genome[None]] if config.keep_seed else []
    head.append(heading_variants(seed_genome, config))
    head = np.concatenate(head)
    k = config.population_size - len(head)
    mutants = mutate(np.broadcast_to(seed_genome, (k,) + seed_genome.shape),
                     config.initial_mutation_coefficient, rng, config.grn_sigma)
    return np.concatenate([head, mutants])


# ---------------------------------------------------------------- the loop (Step 4)

def check_genome(genome, what: str = "seed genome") -> np.ndarray:
    """A (n, 3) float copy of ``genome`` inside Table I's ranges, or a GAError saying what is wrong."""
    g = np.array(genome, dtype=float)
    if g.ndim != 2 or g.shape[1] != 3 or len(g) == 0:
        raise GAError(f"{what} must have shape (n, 3) (accel, body_dir, ball_dir per node), "
                      f"got {g.shape}")
    bad = ~np.isfinite(g)
    if bad.any():
        i, k = np.argwhere(bad)[0]
        raise GAError(f"{what}: node {i} {('accel', 'body_dir', 'ball_dir')[k]} is not finite")
    tol = 1e-9
    bad = (g < LOWER - tol) | (g > UPPER + tol)
    if bad.any():
        i, k = np.argwhere(bad)[0]
        name = ("accel", "body_dir", "ball_dir")[k]
        raise GAError(f"{what}: node {i} {name} = {float(g[i, k])!r} is outside "
                      f"[{LOWER[k]:g}, {UPPER[k]:g}]")
    return np.clip(g, LOWER, UPPER)


def _evaluate(fitness: Fitness, genomes: np.ndarray) -> np.ndarray:
    f = np.asarray(fitness(genomes), dtype=float)
    if f.shape != (len(genomes),):
        raise GAError(f"the fitness returned shape {f.shape} for {len(genomes)} genomes; "
                      f"expected ({len(genomes)},)")
    bad = np.isnan(f)
    if bad.any():
        raise GAError(f"the fitness returned NaN for individual {int(np.argmax(bad))}")
    return f


def truncate(fitness: np.ndarray, size: int) -> np.ndarray:
    """Step 4: indices of the best ``size`` individuals, best first (ties keep the earlier)."""
    return np.argsort(-np.asarray(fitness, dtype=float), kind="stable")[:size]


def _stats(f: np.ndarray) -> np.ndarray:
    return np.array([f.max(), f.mean(), f.min()])


def step(population: np.ndarray, fitness_values: np.ndarray, fitness: Fitness,
         rng: np.random.Generator, config: GAConfig) -> tuple[np.ndarray, np.ndarray, int]:
    """One generation, Steps 1-4: (P, n, 3) population and its (P,) fitness, best first ->
    the next population and fitness, best first, and the number of fitness evaluations made."""
    pop, fit = population, fitness_values
    p = len(pop)
    m = config.mating_pool_size
    parents = select_parents(fit, m, rng, config)
    offspring = crossover(pop[parents], rng, config) if m >= 2 else pop[:0]
    source = np.concatenate([pop, offspring])
    k = int(round(config.mutation_rate * len(source)))
    if k < len(source):
        source = source[np.sort(rng.choice(len(source), size=k, replace=False))]
    mutants = mutate(source, config.mutation_coefficient, rng, config.grn_sigma)
    new = np.concatenate([offspring, mutants])
    new_fit = _evaluate(fitness, new) if len(new) else np.empty(0)
    all_f = np.concatenate([fit, new_fit])
    keep = truncate(all_f, p)
    return np.concatenate([pop, new])[keep], all_f[keep], len(new)


def evolve(seed_genome, fitness: Fitness, config: GAConfig | None = None,
           rng: np.random.Generator | int | None = None, *,
           on_generation: Callable[[int, np.ndarray], None] | None = None) -> GAResult:
    """Evolve a plan's node values from the hand-made seed (Section III.C).

    ``seed_genome`` (n, 3): accel, body_dir, ball_dir per node (Table I ranges, radians).
    ``fitness``: (P, n, 3) -> (P,), higher is better, called once on the initial population and
    once per generation on its offspring and mutants together. ``rng``: a Generator or a seed.
    ``on_generation(g, stats)`` is called after each generation g = 1..G with
    stats = (best, mean, worst).
    """
    config = GAConfig() if config is None else config
    if not isinstance(config, GAConfig):
        raise GAError(f"config must be a GAConfig, got {type(config).__name__}")
    rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    seed = check_genome(seed_genome)
    p = config.population_size
    pop = initial_population(seed, rng, config)
    fit = _evaluate(fitness, pop)
    seed_fitness = float(fit[0]) if config.keep_seed else math.nan
    order = truncate(fit, p)
    pop, fit = pop[order], fit[order]
    evaluations = p
    initial = _stats(fit)
    history = np.empty((config.generations, 3))
    for gen in range(config.generations):
        pop, fit, n_new = step(pop, fit, fitness, rng, config)
        evaluations += n_new
        history[gen, 0] = fit[0]
        history[gen, 1] = fit.mean()
        history[gen, 2] = fit[-1]
        if on_generation is not None:
            on_generation(gen + 1, history[gen])
    return GAResult(best_genome=pop[0].copy(), best_fitness=float(fit[0]), history=history,
                    initial_stats=initial, population=pop, fitness=fit, evaluations=evaluations,
                    seed_fitness=seed_fitness)


def _int(name: str, v, low: int) -> None:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < low:
        raise GAError(f"{name} must be an integer >= {low}, got {v!r}")


def _angles(name: str, values, limit: float) -> tuple[float, ...]:
    """``values`` as a tuple of finite degrees within [-limit, limit], or a GAError."""
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise GAError(f"{name} must be a list of angles in degrees, got {values!r}")
    out = tuple(_num(f"{name} entry", v) for v in values)
    bad = [v for v in out if abs(v) > limit]
    if bad:
        raise GAError(f"{name} must lie within [-{limit:g}, {limit:g}] deg, got {bad[0]!r}")
    return out


def _num(name: str, v) -> float:
    numeric = isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)
    if not numeric or not math.isfinite(v):
        raise GAError(f"{name} must be a finite number, got {v!r}")
    return float(v)


__all__ = ["GAConfig", "GAError", "GAResult", "SELECTIONS", "check_genome", "crossover", "evolve",
           "heading_variants", "initial_population", "mutate", "rank_probabilities", "roulette_weights",
           "select_parents", "select_rank", "select_roulette", "select_sus", "select_tournament",
           "step", "truncate", "truncated_grn", "weighted_mean_crossover"]
