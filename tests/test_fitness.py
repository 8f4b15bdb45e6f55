"""offline.fitness: eqs. (5)-(8) of the paper, the sign of alpha, the fitness factory."""
from __future__ import annotations

import math
import sys

import numpy as np
import pytest

from offline.fitness import (FitnessConfig, FitnessError, MixedFitness, PaperFitness,
                             make_fitness, rollout_available)

PI = math.pi


def near(dist: float) -> float:
    """Eq. (8)'s distance factor, written out."""
    return 0.1 + 50.0 * math.exp(-2.0 * dist)


def genome(accel, body, ball) -> np.ndarray:
    return np.array([[[accel, body, ball]]], dtype=float)


def test_eq7_beside_the_obstacle_hand_computed():
    # node (0, 2): the obstacle is straight below (-y). bodyRlObs = pi/2; the obstacle is at
    # -pi/2 from the node. body pi/4, ball pi/4: the ball goes at pi/2, opposite the obstacle,
    # so (ballRlObs - pi)^2 = 0; (bodyDir - bodyRlObs)^2 = (pi/4)^2.
    f = PaperFitness([[0.0, 2.0]])
    a, b = 0.66 * near(2.0), 0.33 * near(2.0)
    q = (PI / 4) ** 2
    expected = -a * q - q - b * q - 0.0
    assert f.desired(genome(1.0, PI / 4, PI / 4))[0, 0] == pytest.approx(expected, rel=1e-12)


def test_eq7_behind_the_obstacle_wraps_the_angle_difference():
    # node (-2, 0): bodyRlObs = pi; body -pi/2 differs by -3pi/2, wrapped to pi/2.
    # ball -pi/2 more: the ball goes at -pi, the obstacle is at 0: ballRlObs = pi.
    f = PaperFitness([[-2.0, 0.0]])
    a, b = 0.66 * near(2.0), 0.33 * near(2.0)
    q = (PI / 2) ** 2
    expected = -a * q - q - b * q - 0.0
    assert f.desired(genome(0.5, -PI / 2, -PI / 2))[0, 0] == pytest.approx(expected, rel=1e-12)


def test_eq7_ball_towards_the_obstacle_is_the_worst():
    # node (3, 0) in front of the obstacle: obstacle at pi from the node. body 0, ball 0: the
    # ball points away from the obstacle (ballRlObs = pi, no penalty). Body pi/2, ball pi/2:
    # the ball points at pi, straight at the obstacle: ballRlObs = 0, penalty pi^2.
    f = PaperFitness([[3.0, 0.0]], FitnessConfig(alpha_user=0.0, beta_user=0.0))
    assert f.desired(genome(1.0, 0.0, 0.0))[0, 0] == pytest.approx(0.0, abs=1e-12)
    assert f.desired(genome(1.0, PI / 2, PI / 2))[0, 0] == pytest.approx(-(PI / 2) ** 2 - PI ** 2)


def test_plan_fitness_is_the_sum_of_exponentials_over_nodes_eq5_eq6():
    rng = np.random.default_rng(1)
    nodes = rng.uniform(-8, 8, size=(12, 2))
    g = np.stack([rng.uniform(0, 1, (7, 12)), rng.uniform(-PI / 2, PI / 2, (7, 12)),
                  rng.uniform(-PI / 2, PI / 2, (7, 12))], axis=-1)
    for rho in (1.0, 2.5):
        f = PaperFitness(nodes, FitnessConfig(rho=rho))
        scores = f(g)
        assert scores.shape == (7,)
        one_node = [PaperFitness(nodes[i:i + 1], FitnessConfig(rho=rho)) for i in range(12)]
        for p in range(7):   # one individual at a time, one node at a time
            want = sum(math.exp(one_node[i].desired(g[p:p + 1, i:i + 1])[0, 0] / rho ** 2)
                       for i in range(12))
            assert scores[p] == pytest.approx(want, rel=1e-12)
        # accel does not enter eqs. (5)-(8)
        g2 = g.copy()
        g2[..., 0] = 0.3
        np.testing.assert_array_equal(f(g2), scores)


def test_vectorised_over_the_population_matches_one_by_one():
    rng = np.random.default_rng(2)
    nodes = rng.uniform(-6, 6, size=(30, 2))
    g = np.stack([rng.uniform(0, 1, (50, 30)), rng.uniform(-PI / 2, PI / 2, (50, 30)),
                  rng.uniform(-PI / 2, PI / 2, (50, 30))], axis=-1)
    f = PaperFitness(nodes)
    batch = f(g)
    single = np.array([f(g[i:i + 1])[0] for i in range(50)])
    np.testing.assert_allclose(batch, single, rtol=0, atol=0)


def _optimum(node, config: FitnessConfig) -> tuple[float, float]:
    """argmax over a 2-D grid of (body_dir, ball_dir) at one node: (body, ball)."""
    grid = np.linspace(-PI / 2, PI / 2, 181)           # 1 deg steps
    body, ball = np.meshgrid(grid, grid, indexing="ij")
    g = np.stack([np.ones(body.size), body.ravel(), ball.ravel()], axis=-1)[:, None, :]
    s = PaperFitness([node], config)(g)
    k = int(np.argmax(s))
    return float(g[k, 0, 1]), float(g[k, 0, 2])


@pytest.mark.parametrize("node", [(-1.0, 1.0), (-3.0, -2.0), (0.5, 1.5), (2.0, -0.7)])
def test_raising_alpha_straightens_the_optimal_body_direction(node):
    alphas = [0.0, 0.33, 0.66, 2.0, 8.0]
    bodies = [abs(_optimum(node, FitnessConfig(alpha_user=a))[0]) for a in alphas]
    assert all(b2 <= b1 + 1e-12 for b1, b2 in zip(bodies, bodies[1:])), bodies
    assert bodies[-1] < bodies[0] - math.radians(10), bodies


def test_the_printed_plus_alpha_sign_does_the_opposite():
    node = (2.0, -0.7)
    lo = abs(_optimum(node, FitnessConfig(alpha_user=0.0, alpha_sign=+1))[0])
    hi = abs(_optimum(node, FitnessConfig(alpha_user=2.0, alpha_sign=+1))[0])
    assert hi > lo


def test_raising_beta_keeps_the_ball_in_front_of_the_body():
    node = (-1.0, 1.0)
    balls = [abs(_optimum(node, FitnessConfig(beta_user=b))[1]) for b in (0.0, 0.33, 3.0)]
    assert balls[0] >= balls[1] >= balls[2] and balls[2] < balls[0]


def test_paper_scores_are_in_0_1_per_node_with_the_default_sign():
    rng = np.random.default_rng(3)
    nodes = rng.uniform(-8, 8, size=(20, 2))
    g = np.stack([rng.uniform(0, 1, (40, 20)), rng.uniform(-PI / 2, PI / 2, (40, 20)),
                  rng.uniform(-PI / 2, PI / 2, (40, 20))], axis=-1)
    s = PaperFitness(nodes).node_scores(g)
    assert (s > 0).all() and (s <= 1).all()


# ---------------------------------------------------------------- the factory

NODES = np.array([[-3.0, 1.0], [-1.0, -2.0], [2.0, 0.5], [0.0, 3.0]])


def _pop(p: int = 5, n: int = 4, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.stack([rng.uniform(0, 1, (p, n)), rng.uniform(-1.5, 1.5, (p, n)),
                     rng.uniform(-1.5, 1.5, (p, n))], axis=-1)


def test_make_fitness_paper():
    f = make_fitness("paper", NODES, (10.0, -5.0))
    assert isinstance(f, PaperFitness)
    g = _pop()
    np.testing.assert_array_equal(f(g), PaperFitness(NODES)(g))


def test_make_fitness_rollout_and_mixed_with_an_injected_rollout():
    calls = []

    def rollout(g):
        calls.append(g.shape)
        return g[..., 0].sum(axis=1)          # any (P,) score

    g = _pop()
    r = make_fitness("rollout", NODES, (0.0, 0.0), rollout_fn=rollout)
    np.testing.assert_array_equal(r(g), g[..., 0].sum(axis=1))
    cfg = FitnessConfig(w_paper=0.25, w_rollout=2.0)
    m = make_fitness("mixed", NODES, (0.0, 0.0), cfg, rollout_fn=rollout)
    assert isinstance(m, MixedFitness)
    want = 0.25 * PaperFitness(NODES, cfg)(g) / len(NODES) + 2.0 * g[..., 0].sum(axis=1)
    np.testing.assert_allclose(m(g), want, rtol=1e-14)
    assert calls == [(5, 4, 3), (5, 4, 3)]


def test_a_bad_rollout_output_is_a_clear_error():
    r = make_fitness("rollout", NODES, (0.0, 0.0), rollout_fn=lambda g: np.zeros(len(g) + 1))
    with pytest.raises(FitnessError, match=r"rollout fitness returned shape \(6,\), expected \(5,\)"):
        r(_pop())
    r = make_fitness("mixed", NODES, (0.0, 0.0), rollout_fn=lambda g: np.full(len(g), np.nan))
    with pytest.raises(FitnessError, match="rollout fitness returned nan for individual 0"):
        r(_pop())


@pytest.mark.parametrize("kind", ["rollout", "mixed"])
def test_rollout_without_the_simulator_says_so(monkeypatch, kind):
    monkeypatch.setitem(sys.modules, "offline.simulate", None)   # import fails
    ok, why = rollout_available()
    assert not ok and "offline.simulate" in why
    with pytest.raises(FitnessError, match=rf"fitness '{kind}'.*offline\.simulate.*--fitness paper"):
        make_fitness(kind, NODES, (0.0, 0.0))


def test_rollout_built_from_the_simulator_module(monkeypatch):
    import types
    fake = types.ModuleType("offline.simulate")
    seen = {}

    def make_rollout_fitness(nodes, obstacle_xy, *, seed, **options):
        seen.update(nodes=nodes, obstacle=obstacle_xy, seed=seed, options=options)
        return lambda g: np.full(len(g), 7.0)

    fake.make_rollout_fitness = make_rollout_fitness
    monkeypatch.setitem(sys.modules, "offline.simulate", fake)
    f = make_fitness("rollout", NODES, (1.0, 2.0), FitnessConfig(rollout={"starts": 4}), seed=11)
    np.testing.assert_array_equal(f(_pop()), np.full(5, 7.0))
    assert seen["seed"] == 11 and seen["options"] == {"starts": 4}
    np.testing.assert_array_equal(seen["obstacle"], [1.0, 2.0])
    np.testing.assert_array_equal(seen["nodes"], NODES)


@pytest.mark.parametrize("kwargs, message", [
    ({"rho": 0.0}, "rho must be > 0"),
    ({"rho": float("nan")}, "rho must be a finite number"),
    ({"alpha_sign": 0}, "alpha_sign must be -1 or \\+1"),
    ({"alpha_user": -1.0}, "alpha_user and beta_user must be >= 0"),
    ({"w_paper": 0.0, "w_rollout": 0.0}, "not both 0"),
    ({"beta_user": "x"}, "beta_user must be a finite number"),
])
def test_config_errors(kwargs, message):
    with pytest.raises(FitnessError, match=message):
        FitnessConfig(**kwargs)


def test_factory_errors():
    with pytest.raises(FitnessError, match="unknown fitness kind 'best'"):
        make_fitness("best", NODES, (0, 0))
    with pytest.raises(FitnessError, match="nodes must be a non-empty"):
        make_fitness("paper", np.zeros((3, 3)), (0, 0))
    with pytest.raises(FitnessError, match="obstacle_xy must be two finite numbers"):
        make_fitness("paper", NODES, (0, 0, 0))
    with pytest.raises(FitnessError, match=r"genomes must have shape \(P, 4, 3\)"):
        PaperFitness(NODES)(np.zeros((2, 5, 3)))
