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

Randomness comes from one ``numpy.random.Generator``: the same seed gives identical results.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Callable

import numpy as np
from scipy.stats import rankdata

SELECTIONS = ("roulette", "rank", "sus", "tournament")
LOWER = np.array([0.0, -math.pi / 2, -math.pi / 2])     # Table I ranges: accel, body_dir, ball_dir
UPPER = np.array([1.0, math.pi / 2, math.pi / 2])
PARAM_MAX = np.array([1.0, math.pi, math.pi])           # "maximum value" of eq. (4)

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

    @property
    def mating_pool_size(self) -> int:
        """Parents drawn per generation: round(parent_selection_probability * P)."""
        return int(round(self.parent_selection_probability * self.population_size))

    def to_dict(self) -> dict:
        """Plain types, for metadata and YAML."""
        d = asdict(self)
        d["crossover_weight_range"] = list(self.crossover_weight_range)
        return d


@dataclass(frozen=True)
class GAResult:
    """What `evolve` returns.

    best_genome (n, 3) and best_fitness: the best individual of the last population.
    history (G, 3): best, mean and worst fitness of the population after each generation 1..G.
    initial_stats (3,): the same for the initial population. population (P, n, 3) and
    fitness (P,): the last population, best first. evaluations: fitness evaluations made.
    """

    best_genome: np.ndarray
    best_fitness: float
    history: np.ndarray
    initial_stats: np.ndarray
    population: np.ndarray
    fitness: np.ndarray
    evaluations: int


# ---------------------------------------------------------------- selection (Step 1)

def roulette_weights(fitness: np.ndarray) -> np.ndarray:
    """Positive selection weights: the fitness itself if all > 0, else shifted (module doc)."""
    f = np.asarray(fitness, dtype=float)
    lo = f.min()
    if lo > 0:
        return f
    span = f.max() - lo
    if span == 0:
        return np.ones_like(f)
    return f - lo + span / len(f)


def _draw(weights: np.ndarray, u: np.ndarray) -> np.ndarray:
    cum = np.cumsum(weights)
    idx = np.searchsorted(cum, u * cum[-1], side="right")
    return np.minimum(idx, len(weights) - 1)


def select_roulette(fitness: np.ndarray, m: int, rng: np.random.Generator) -> np.ndarray:
    """m indices drawn independently with probability proportional to the (shifted) fitness."""
    return _draw(roulette_weights(fitness), rng.random(m))


def select_sus(fitness: np.ndarray, m: int, rng: np.random.Generator) -> np.ndarray:
    """Stochastic universal sampling: m equally spaced pointers, one random offset.

    Each individual is chosen floor or ceil of its expected count m * p_i times.
    """
    return _draw(roulette_weights(fitness), (rng.random() + np.arange(m)) / m)


def rank_probabilities(fitness: np.ndarray, pressure: float) -> np.ndarray:
    """Linear ranking: p = (2 - s)/P + 2 (s - 1) r / (P (P - 1)), r = 0 worst .. P - 1 best."""
    f = np.asarray(fitness, dtype=float)
    p = len(f)
    r = rankdata(f) - 1.0                     # average rank of ties
    return (2.0 - pressure) / p + 2.0 * (pressure - 1.0) * r / (p * (p - 1))


def select_rank(fitness: np.ndarray, m: int, rng: np.random.Generator,
                pressure: float = 1.5) -> np.ndarray:
    """m indices drawn independently with linear-ranking probabilities (pressure s in [1, 2])."""
    return _draw(rank_probabilities(fitness, pressure), rng.random(m))


def select_tournament(fitness: np.ndarray, m: int, rng: np.random.Generator,
                      size: int = 3) -> np.ndarray:
    """m winners of tournaments of ``size`` individuals drawn uniformly with replacement."""
    f = np.asarray(fitness, dtype=float)
    entrants = rng.integers(0, len(f), size=(m, size))
    return entrants[np.arange(m), np.argmax(f[entrants], axis=1)]


def select_parents(fitness: np.ndarray, m: int, rng: np.random.Generator,
                   config: GAConfig) -> np.ndarray:
    """The mating pool (m indices into the population) by ``config.selection``."""
    s = config.selection
    if s == "roulette":
        return select_roulette(fitness, m, rng)
    if s == "sus":
        return select_sus(fitness, m, rng)
    if s == "rank":
        return select_rank(fitness, m, rng, config.rank_pressure)
    return select_tournament(fitness, m, rng, config.tournament_size)


# ---------------------------------------------------------------- variation (Steps 2-3)

def weighted_mean_crossover(a: np.ndarray, b: np.ndarray, w_a: np.ndarray,
                            w_b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eqs. (2)-(3) for k pairs: parents a, b (k, n, 3), weights (k,); two children (k, n, 3)."""
    wa = np.asarray(w_a, dtype=float)[:, None, None]
    wb = np.asarray(w_b, dtype=float)[:, None, None]
    s = wa + wb
    return (wa * a + wb * b) / s, (wb * a + wa * b) / s


def crossover(pool: np.ndarray, rng: np.random.Generator, config: GAConfig) -> np.ndarray:
    """Shuffle and pair the mating pool (m, n, 3); cross each pair with the crossover probability."""
    m = len(pool)
    order = rng.permutation(m)
    k = m // 2
    cross = rng.random(k) < config.crossover_probability
    lo, hi = config.crossover_weight_range
    w = rng.uniform(lo, hi, size=(k, 2))
    i = order[0:2 * k:2][cross]
    j = order[1:2 * k:2][cross]
    c1, c2 = weighted_mean_crossover(pool[i], pool[j], w[cross, 0], w[cross, 1])
    return np.concatenate([c1, c2])


def truncated_grn(shape, rng: np.random.Generator, sigma: float) -> np.ndarray:
    """Gaussian random numbers of standard deviation sigma truncated to [-1, 1].

    Exact truncation by rejection: the values outside [-1, 1] are drawn again until none is.
    """
    z = rng.standard_normal(size=shape)
    z *= sigma
    flat = z.reshape(-1)
    idx = np.flatnonzero(np.abs(flat) > 1.0)
    while len(idx):
        w = rng.standard_normal(size=len(idx))
        w *= sigma
        flat[idx] = w
        idx = idx[np.abs(w) > 1.0]
    return z


def _bounds(n: int, coefficient: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. (4)'s step scale and Table I's bounds tiled over n nodes (rows of n * 3)."""
    key = (n, coefficient)
    b = _BOUNDS_CACHE.get(key)
    if b is None:
        b = (np.tile(PARAM_MAX * (coefficient / 100.0), n), np.tile(LOWER, n), np.tile(UPPER, n))
        if len(_BOUNDS_CACHE) > 64:
            _BOUNDS_CACHE.clear()
        _BOUNDS_CACHE[key] = b
    return b


_BOUNDS_CACHE: dict[tuple[int, float], tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def mutate(genomes: np.ndarray, coefficient: float, rng: np.random.Generator,
           sigma: float = 0.5) -> np.ndarray:
    """Eq. (4) on every parameter: + max_k * GRN * coefficient / 100, then clipped to Table I.

    ``genomes`` (P, n, 3); returns a new (P, n, 3) array.
    """
    g = np.asarray(genomes, dtype=float)
    p, n = g.shape[0], g.shape[1]
    scale, lower, upper = _bounds(n, float(coefficient))
    flat = truncated_grn((p, 3 * n), rng, sigma)          # rows of n*3: fast inner loops
    flat *= scale
    flat += g.reshape(p, 3 * n)
    np.maximum(flat, lower, out=flat)
    np.minimum(flat, upper, out=flat)
    return flat.reshape(g.shape)


def initial_population(seed_genome: np.ndarray, rng: np.random.Generator,
                       config: GAConfig) -> np.ndarray:
    """The seed (if keep_seed) and mutants of it with the initial mutation coefficient: (P, n, 3)."""
    p = config.population_size
    k = p - 1 if config.keep_seed else p
    mutants = mutate(np.broadcast_to(seed_genome, (k,) + seed_genome.shape),
                     config.initial_mutation_coefficient, rng, config.grn_sigma)
    if config.keep_seed:
        return np.concatenate([seed_genome[None], mutants])
    return mutants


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
                    initial_stats=initial, population=pop, fitness=fit, evaluations=evaluations)


def _int(name: str, v, low: int) -> None:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < low:
        raise GAError(f"{name} must be an integer >= {low}, got {v!r}")


def _num(name: str, v) -> float:
    numeric = isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)
    if not numeric or not math.isfinite(v):
        raise GAError(f"{name} must be a finite number, got {v!r}")
    return float(v)


__all__ = ["GAConfig", "GAError", "GAResult", "SELECTIONS", "check_genome", "crossover", "evolve",
           "initial_population", "mutate", "rank_probabilities", "roulette_weights",
           "select_parents", "select_rank", "select_roulette", "select_sus", "select_tournament",
           "step", "truncate", "truncated_grn", "weighted_mean_crossover"]
