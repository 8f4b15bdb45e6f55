"""offline.ga: eqs. (2)-(4), the four parent selections, truncation, the evolution loop."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from offline import ga
from offline.fitness import PaperFitness
from offline.ga import GAConfig, GAError, evolve

PI = math.pi


def seed_genome(n: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """A small plan: nodes around the obstacle, straight full-speed values."""
    xs, ys = np.meshgrid(np.linspace(-6, 4, 4), np.linspace(-3, 3, 3), indexing="ij")
    nodes = np.stack([xs.ravel(), ys.ravel() + 0.25], axis=1)[:n]
    g = np.zeros((len(nodes), 3))
    g[:, 0] = 0.8
    return nodes, g


# ---------------------------------------------------------------- eqs. (2)-(3)

def test_weighted_mean_crossover_hand_computed():
    a = np.array([[[1.0, 0.5, -1.0]]])
    b = np.array([[[0.0, -0.5, 1.0]]])
    c1, c2 = ga.weighted_mean_crossover(a, b, np.array([0.8]), np.array([1.2]))
    # eq. (2): (0.8 a + 1.2 b) / 2 ; eq. (3): (1.2 a + 0.8 b) / 2
    np.testing.assert_allclose(c1, [[[0.4, -0.1, 0.2]]], rtol=1e-15)
    np.testing.assert_allclose(c2, [[[0.6, 0.1, -0.2]]], rtol=1e-15)


def test_crossover_pairs_the_pool_with_weights_in_range():
    rng = np.random.default_rng(0)
    pool = rng.uniform(0, 1, size=(10, 6, 3))
    kids = ga.crossover(pool, rng, GAConfig(crossover_probability=1.0))
    assert kids.shape == (10, 6, 3)
    # each child is a*t + b*(1-t), one t per child, t = w_i / (w_i + w_j) in [0.4, 0.6]
    for k in range(5):
        c1, c2 = kids[k], kids[k + 5]
        found = False
        for i in range(10):
            for j in range(10):
                d = pool[i] - pool[j]
                if i == j:
                    continue
                t = ((c1 - pool[j]) * d).sum() / (d * d).sum()
                if np.allclose(c1, t * pool[i] + (1 - t) * pool[j], atol=1e-12):
                    assert 0.4 - 1e-12 <= t <= 0.6 + 1e-12
                    np.testing.assert_allclose(c2, (1 - t) * pool[i] + t * pool[j], atol=1e-12)
                    found = True
        assert found
    assert ga.crossover(pool, rng, GAConfig(crossover_probability=0.0)).shape == (0, 6, 3)


def test_crossover_probability_is_per_pair():
    rng = np.random.default_rng(1)
    pool = rng.uniform(0, 1, size=(30, 2, 3))
    cfg = GAConfig(crossover_probability=0.8)
    counts = [len(ga.crossover(pool, rng, cfg)) for _ in range(2000)]
    assert all(c % 2 == 0 for c in counts)
    assert np.mean(counts) == pytest.approx(0.8 * 30, abs=0.3)


# ---------------------------------------------------------------- eq. (4)

class FixedNormals:
    """Stands in for the Generator: standard normals all equal to ``z``."""

    def __init__(self, z: float) -> None:
        self.z = z

    def standard_normal(self, size):
        return np.full(size, self.z)


def test_mutation_hand_computed():
    g = np.array([[[0.5, 0.0, 0.3], [1.0, 1.55, -1.5]]])
    # z = 1 standard normal, sigma 0.5: GRN = 0.5; coefficient 4: +0.5 * max * 4 / 100
    m = ga.mutate(g, 4.0, FixedNormals(1.0), sigma=0.5)
    np.testing.assert_allclose(m[0, 0], [0.5 + 0.02, 0.02 * PI, 0.3 + 0.02 * PI], rtol=1e-14)
    # clipped to Table I's ranges
    np.testing.assert_allclose(m[0, 1], [1.0, PI / 2, -1.5 + 0.02 * PI], rtol=1e-14)
    m = ga.mutate(g, 4.0, FixedNormals(-1.0), sigma=0.5)
    np.testing.assert_allclose(m[0, 0], [0.48, -0.02 * PI, 0.3 - 0.02 * PI], rtol=1e-14)


def test_mutation_is_limited_to_coefficient_percent_of_the_maximum():
    rng = np.random.default_rng(2)
    g = np.tile([0.5, 0.0, 0.0], (400, 10, 1))
    m = ga.mutate(g, 4.0, rng, sigma=0.5)
    d = m - g
    assert np.abs(d[..., 0]).max() <= 0.04 + 1e-15
    assert np.abs(d[..., 1:]).max() <= 0.04 * PI + 1e-15
    assert np.abs(d[..., 1:]).max() > 0.9 * 0.04 * PI       # reaches near the limit
    assert (d != 0).all()                                   # every parameter is mutated


def test_grn_is_a_gaussian_truncated_to_plus_minus_one():
    z = ga.truncated_grn((200_000,), np.random.default_rng(3), 0.5)
    assert np.abs(z).max() <= 1.0
    a = 1.0 / 0.5
    want = stats.truncnorm(-a, a, scale=0.5)
    assert z.std() == pytest.approx(want.std(), rel=0.01)
    assert abs(z.mean()) < 0.005
    assert stats.kstest(z[:20000], want.cdf).pvalue > 1e-4


# ---------------------------------------------------------------- selection (Step 1)

def test_roulette_draws_in_proportion_to_fitness():
    f = np.array([1.0, 2.0, 3.0, 4.0])
    idx = ga.select_roulette(f, 200_000, np.random.default_rng(4))
    freq = np.bincount(idx, minlength=4) / len(idx)
    np.testing.assert_allclose(freq, f / f.sum(), atol=0.005)


def test_roulette_shifts_non_positive_fitness():
    f = np.array([-3.0, -1.0, 1.0])
    w = ga.roulette_weights(f)
    np.testing.assert_allclose(w, [4.0 / 3, 2 + 4.0 / 3, 4 + 4.0 / 3])
    np.testing.assert_array_equal(ga.roulette_weights(np.array([2.0, 2.0])), [2.0, 2.0])
    np.testing.assert_array_equal(ga.roulette_weights(np.array([0.0, 0.0, 0.0])), [1.0, 1.0, 1.0])
    idx = ga.select_roulette(f, 100_000, np.random.default_rng(5))
    freq = np.bincount(idx, minlength=3) / len(idx)
    np.testing.assert_allclose(freq, w / w.sum(), atol=0.005)


def test_sus_gives_each_individual_floor_or_ceil_of_its_expected_count():
    rng = np.random.default_rng(6)
    for _ in range(300):
        p = int(rng.integers(2, 40))
        m = int(rng.integers(1, 60))
        f = rng.exponential(size=p)
        counts = np.bincount(ga.select_sus(f, m, rng), minlength=p)
        expected = m * f / f.sum()
        assert counts.sum() == m
        assert (counts >= np.floor(expected) - 1e-9).all() and (counts <= np.ceil(expected) + 1e-9).all()


def test_sus_is_unbiased():
    f = np.array([0.5, 1.0, 1.7, 0.3])
    rng = np.random.default_rng(7)
    counts = sum(np.bincount(ga.select_sus(f, 3, rng), minlength=4) for _ in range(8000))
    np.testing.assert_allclose(counts / (3 * 8000), f / f.sum(), atol=0.008)


@pytest.mark.parametrize("pressure", [1.0, 1.5, 2.0])
def test_rank_selection_pressure(pressure):
    p = 10
    f = np.exp(np.linspace(0, 5, p))[::-1]            # ranks matter, not the values
    prob = ga.rank_probabilities(f, pressure)
    assert prob.sum() == pytest.approx(1.0)
    best, worst = int(np.argmax(f)), int(np.argmin(f))
    assert p * prob[best] == pytest.approx(pressure)    # expected copies of the best per P draws
    assert p * prob[worst] == pytest.approx(2 - pressure)
    idx = ga.select_rank(f, 200_000, np.random.default_rng(8), pressure)
    freq = np.bincount(idx, minlength=p) / len(idx)
    np.testing.assert_allclose(freq, prob, atol=0.004)
    # only the order counts
    np.testing.assert_allclose(ga.rank_probabilities(np.log(f), pressure), prob)


def test_rank_ties_share_probability():
    prob = ga.rank_probabilities(np.array([1.0, 5.0, 5.0, 2.0]), 2.0)
    assert prob[1] == prob[2]
    assert prob[0] == 0.0


@pytest.mark.parametrize("size", [1, 2, 3, 5])
def test_tournament_selection_pressure(size):
    p = 8
    f = np.random.default_rng(9).permutation(p).astype(float)
    idx = ga.select_tournament(f, 200_000, np.random.default_rng(10), size)
    freq = np.bincount(idx, minlength=p) / len(idx)
    r = stats.rankdata(-f)                              # 1 = best
    want = ((p - r + 1) ** size - (p - r) ** size) / p ** size
    np.testing.assert_allclose(freq, want, atol=0.004)


def test_tournament_pressure_grows_with_size():
    f = np.arange(10.0)
    shares = [np.mean(ga.select_tournament(f, 50_000, np.random.default_rng(11), k) == 9)
              for k in (1, 2, 4)]
    assert shares[0] < shares[1] < shares[2]


@pytest.mark.parametrize("method", ga.SELECTIONS)
def test_mating_pool_size_is_the_parent_selection_probability_times_p(method):
    cfg = GAConfig(population_size=50, selection=method)
    assert cfg.mating_pool_size == 30
    idx = ga.select_parents(np.arange(1.0, 51.0), cfg.mating_pool_size, np.random.default_rng(0), cfg)
    assert idx.shape == (30,) and idx.min() >= 0 and idx.max() < 50


# ---------------------------------------------------------------- truncation and the loop

def test_truncation_keeps_the_best_ties_keep_the_earlier():
    f = np.array([3.0, 9.0, 1.0, 9.0, 5.0, -2.0])
    np.testing.assert_array_equal(ga.truncate(f, 3), [1, 3, 4])
    np.testing.assert_array_equal(ga.truncate(f, 6), [1, 3, 4, 0, 2, 5])


class Recorder:
    """Wraps a fitness and keeps every value it returned."""

    def __init__(self, f) -> None:
        self.f = f
        self.values: list[np.ndarray] = []
        self.calls = 0

    def __call__(self, g):
        v = self.f(g)
        self.values.append(v)
        self.calls += 1
        return v


@pytest.mark.parametrize("method", ga.SELECTIONS)
def test_the_last_population_is_the_best_of_all_ever_evaluated(method):
    nodes, g0 = seed_genome()
    rec = Recorder(PaperFitness(nodes))
    cfg = GAConfig(population_size=12, generations=25, selection=method)
    res = evolve(g0, rec, cfg, rng=5)
    everything = np.sort(np.concatenate(rec.values))[::-1]
    np.testing.assert_array_equal(np.sort(res.fitness)[::-1], everything[:12])
    assert res.best_fitness == everything[0]
    np.testing.assert_array_equal(res.fitness, np.sort(res.fitness)[::-1])   # best first
    np.testing.assert_allclose(rec.f(res.population), res.fitness, rtol=1e-13)
    assert res.evaluations == sum(len(v) for v in rec.values)
    assert rec.calls == 26                              # initial + one per generation


def test_best_fitness_never_decreases_and_history_is_consistent():
    nodes, g0 = seed_genome()
    f = PaperFitness(nodes)
    res = evolve(g0, f, GAConfig(population_size=20, generations=150), rng=1)
    h = res.history
    assert h.shape == (150, 3)
    assert (np.diff(h[:, 0]) >= 0).all()
    assert (np.diff(h[:, 2]) >= 0).all()                # worst of an elitist truncation too
    assert (h[:, 0] >= h[:, 1]).all() and (h[:, 1] >= h[:, 2]).all()
    assert h[0, 0] >= res.initial_stats[0] >= f(g0[None])[0]   # the seed is in the start
    assert h[-1, 0] == res.best_fitness
    assert res.best_fitness > 1.3 * f(g0[None])[0]      # it does optimise


def test_evaluation_count_follows_steps_1_to_3():
    nodes, g0 = seed_genome()
    cfg = GAConfig(population_size=50, generations=3, crossover_probability=1.0)
    res = evolve(g0, PaperFitness(nodes), cfg, rng=0)
    # pool 30 -> 15 pairs -> 30 children; mutants of 50 + 30; per generation 110
    assert res.evaluations == 50 + 3 * 110
    cfg = GAConfig(population_size=50, generations=3, crossover_probability=1.0, mutation_rate=0.5)
    assert evolve(g0, PaperFitness(nodes), cfg, rng=0).evaluations == 50 + 3 * (30 + 40)


def test_initial_population_is_the_seed_and_its_mutants():
    nodes, g0 = seed_genome()
    cfg = GAConfig(population_size=30, initial_mutation_coefficient=10.0)
    pop = ga.initial_population(g0, np.random.default_rng(0), cfg)
    assert pop.shape == (30,) + g0.shape
    np.testing.assert_array_equal(pop[0], g0)
    d = pop[1:] - g0
    assert (np.abs(d[..., 0]) <= 0.1 + 1e-15).all() and (np.abs(d[..., 1:]) <= 0.1 * PI + 1e-15).all()
    assert (d[..., 1:] != 0).all()
    cfg = GAConfig(population_size=30, keep_seed=False)
    pop = ga.initial_population(g0, np.random.default_rng(0), cfg)
    assert not (pop == g0).all(axis=(1, 2)).any()


def test_heading_variants_turn_the_seed_and_straighten_it():
    nodes, g0 = seed_genome()
    g0[:, 1] = np.linspace(-0.5, 0.5, len(g0))
    g0[:, 2] = 0.2
    cfg = GAConfig(population_size=8, seed_rotations=(80.0, -80.0), straight_headings=(45.0,))
    v = ga.heading_variants(g0, cfg)
    assert v.shape == (3,) + g0.shape
    np.testing.assert_allclose(v[0, :, 1], np.minimum(g0[:, 1] + math.radians(80), PI / 2))
    np.testing.assert_allclose(v[1, :, 1], np.maximum(g0[:, 1] - math.radians(80), -PI / 2))
    assert (v[0, :, 1] == PI / 2).any() and (v[1, :, 1] == -PI / 2).any()   # clipped to Table I
    np.testing.assert_array_equal(v[:2, :, [0, 2]], np.broadcast_to(g0[:, [0, 2]], (2,) + g0[:, [0, 2]].shape))
    np.testing.assert_allclose(v[2, :, 1], math.radians(45))                # straight
    np.testing.assert_array_equal(v[2, :, 2], 0.0)
    np.testing.assert_array_equal(v[2, :, 0], g0[:, 0])


def test_initial_population_holds_the_seed_its_heading_variants_then_mutants():
    nodes, g0 = seed_genome()
    cfg = GAConfig(population_size=10, seed_rotations=(20.0, -20.0), straight_headings=(0.0,))
    pop = ga.initial_population(g0, np.random.default_rng(0), cfg)
    assert pop.shape == (10,) + g0.shape
    np.testing.assert_array_equal(pop[0], g0)
    np.testing.assert_array_equal(pop[1:4], ga.heading_variants(g0, cfg))
    d = pop[4:] - g0                                     # mutants of the seed
    assert (np.abs(d[..., 1:]) <= 0.1 * PI + 1e-15).all() and (d[..., 1:] != 0).all()
    # no variants: the same population, bytes and all, as the paper's seed + mutants
    plain = ga.initial_population(g0, np.random.default_rng(0), GAConfig(population_size=10))
    assert plain[0].tobytes() == g0.tobytes() and not np.array_equal(plain[1], pop[1])
    off = GAConfig(population_size=10, keep_seed=False, straight_headings=(10.0,))
    pop = ga.initial_population(g0, np.random.default_rng(0), off)
    np.testing.assert_allclose(pop[0, :, 1], math.radians(10.0))
    assert not (pop == g0).all(axis=(1, 2)).any()


def test_a_heading_variant_that_scores_best_wins_and_the_seed_fitness_is_reported():
    nodes, g0 = seed_genome()
    target = math.radians(40.0)
    f = lambda g: -np.abs(g[..., 1] - target).mean(axis=-1)      # noqa: E731  best: all at 40 deg
    cfg = GAConfig(population_size=6, generations=0, straight_headings=(40.0,))
    res = evolve(g0, f, cfg, rng=0)
    np.testing.assert_allclose(res.best_genome[:, 1], target)
    assert res.seed_fitness == pytest.approx(f(g0[None])[0])
    assert math.isnan(evolve(g0, f, GAConfig(population_size=6, generations=0, keep_seed=False),
                             rng=0).seed_fitness)


def test_values_stay_in_table_1_ranges():
    nodes, g0 = seed_genome()
    g0[:, 0] = 1.0
    g0[:, 1] = PI / 2
    g0[:, 2] = -PI / 2
    res = evolve(g0, PaperFitness(nodes), GAConfig(population_size=10, generations=20), rng=2)
    p = res.population
    assert (p[..., 0] >= 0).all() and (p[..., 0] <= 1).all()
    assert (np.abs(p[..., 1:]) <= PI / 2).all()


def test_same_seed_same_bytes_other_seed_other_result():
    nodes, g0 = seed_genome()
    f = PaperFitness(nodes)
    cfg = GAConfig(population_size=16, generations=40, selection="sus")
    a = evolve(g0, f, cfg, rng=123)
    b = evolve(g0, f, cfg, rng=np.random.default_rng(123))
    assert a.best_genome.tobytes() == b.best_genome.tobytes()
    assert a.history.tobytes() == b.history.tobytes()
    assert a.population.tobytes() == b.population.tobytes()
    c = evolve(g0, f, cfg, rng=124)
    assert c.population.tobytes() != a.population.tobytes()


def test_on_generation_reports_every_generation():
    nodes, g0 = seed_genome()
    seen = []
    res = evolve(g0, PaperFitness(nodes), GAConfig(population_size=8, generations=7), rng=0,
                 on_generation=lambda g, s: seen.append((g, s.copy())))
    assert [g for g, _ in seen] == list(range(1, 8))
    np.testing.assert_array_equal(np.array([s for _, s in seen]), res.history)


def test_zero_generations_returns_the_initial_population():
    nodes, g0 = seed_genome()
    res = evolve(g0, PaperFitness(nodes), GAConfig(population_size=5, generations=0), rng=0)
    assert res.history.shape == (0, 3) and res.evaluations == 5
    assert res.best_fitness == res.initial_stats[0]


@pytest.mark.parametrize("kwargs, message", [
    ({"population_size": 1}, "population_size must be an integer >= 2"),
    ({"population_size": 10.0}, "population_size must be an integer"),
    ({"generations": -1}, "generations must be an integer >= 0"),
    ({"selection": "elitist"}, "selection must be one of roulette, rank, sus, tournament"),
    ({"crossover_probability": 1.5}, r"crossover_probability must be in \[0, 1\]"),
    ({"parent_selection_probability": 0.01}, "mating pool of 0"),
    ({"mutation_coefficient": -1}, "mutation_coefficient must be >= 0"),
    ({"grn_sigma": 0}, "grn_sigma must be > 0"),
    ({"rank_pressure": 2.5}, r"rank_pressure must be in \[1, 2\]"),
    ({"tournament_size": 0}, "tournament_size must be an integer >= 1"),
    ({"crossover_weight_range": (1.2, 0.8)}, "0 < low <= high"),
    ({"crossover_weight_range": "wide"}, "two numbers"),
    ({"keep_seed": "yes"}, "keep_seed must be true or false"),
    ({"seed_rotations": 30}, "seed_rotations must be a list of angles in degrees"),
    ({"seed_rotations": "30"}, "seed_rotations must be a list of angles in degrees"),
    ({"seed_rotations": [200.0]}, r"seed_rotations must lie within \[-180, 180\] deg"),
    ({"straight_headings": [95.0]}, r"straight_headings must lie within \[-90, 90\] deg"),
    ({"straight_headings": [float("nan")]}, "straight_headings entry must be a finite number"),
    ({"straight_headings": [True]}, "straight_headings entry must be a finite number"),
    ({"population_size": 4, "seed_rotations": [10, 20], "straight_headings": [0, 5]},
     "give 4 heading variants, more than population_size 4 less the seed holds"),
])
def test_config_errors(kwargs, message):
    with pytest.raises(GAError, match=message):
        GAConfig(**kwargs)


def test_table_1_defaults():
    c = GAConfig()
    assert (c.population_size, c.generations, c.selection) == (50, 1000, "roulette")
    assert c.crossover_probability == 0.8 and c.mutation_coefficient == 4.0
    assert c.parent_selection_probability == 0.6
    assert c.crossover_weight_range == (0.8, 1.2)
    assert c.seed_rotations == () and c.straight_headings == ()     # the paper: seed + mutants
    d = GAConfig(seed_rotations=[15, -15.5]).to_dict()
    assert d["seed_rotations"] == [15.0, -15.5] and d["straight_headings"] == []


def test_bad_seed_and_bad_fitness_are_clear_errors():
    nodes, g0 = seed_genome()
    f = PaperFitness(nodes)
    bad = g0.copy()
    bad[3, 1] = 2.0
    with pytest.raises(GAError, match=r"node 3 body_dir = 2.0 is outside"):
        evolve(bad, f, GAConfig(generations=1))
    with pytest.raises(GAError, match=r"shape \(n, 3\)"):
        evolve(g0[:, :2], f, GAConfig(generations=1))
    with pytest.raises(GAError, match=r"fitness returned shape \(1,\) for 50 genomes"):
        evolve(g0, lambda g: np.zeros(1), GAConfig(generations=1))
    with pytest.raises(GAError, match="fitness returned NaN for individual 0"):
        evolve(g0, lambda g: np.full(len(g), np.nan), GAConfig(generations=1))
