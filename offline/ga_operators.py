"""The GA's operators (Section III.C, Steps 1-3), vectorised over the population: parent
selection (roulette wheel, rank, SUS, tournament), the weighted-mean crossover of eqs. (2)-(3)
and the mutation of eq. (4) with Table I's ranges. The readings of what the paper leaves open
are in `offline.ga`'s module docstring; `offline.ga` runs the generations."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from scipy.stats import rankdata

if TYPE_CHECKING:
    from .ga import GAConfig

LOWER = np.array([0.0, -math.pi / 2, -math.pi / 2])     # Table I ranges: accel, body_dir, ball_dir
UPPER = np.array([1.0, math.pi / 2, math.pi / 2])
PARAM_MAX = np.array([1.0, math.pi, math.pi])           # "maximum value" of eq. (4)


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
