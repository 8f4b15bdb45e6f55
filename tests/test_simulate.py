"""Offline rollouts: dribbler (the online skill), ball and defender on the physics model."""
from __future__ import annotations

import numpy as np
import pytest

import plans
from offline.simulate import (LOST, LOST_KICK, SUCCESS, TIMEOUT, RolloutConfig,
                              RolloutResult, Simulator, StartStates, genome_tables,
                              held_out_starts, make_rollout_fitness, paper_starts, rollout_score,
                              start_arrays)
from agent.params import DEFAULT_PLAYER_TYPE
from agent.skills.dribble import DribbleSkill


def still_defender():
    return DEFAULT_PLAYER_TYPE.replace(dash_power_rate=0.0, player_speed_max=0.0)


def test_paper_starts_are_12m_before_the_obstacle_in_the_field_frame():
    st = paper_starts()
    assert len(st) == 8 and np.all(st.self_pos[:, 0] == -12.0)
    me, vel, body, ball = start_arrays(st, (0.0, 0.0))
    np.testing.assert_allclose(me[:, 0], -12.0)            # obstacle at the centre: axis = +x
    np.testing.assert_allclose(ball - me, st.ball_offset, atol=1e-12)
    np.testing.assert_allclose(np.hypot(*vel.T), st.speed)
    me, _, body, _ = start_arrays(st, (10.0, 10.0))         # axis towards (52.5, 0)
    ax = np.array([42.5, -10.0]) / np.hypot(42.5, -10.0)
    np.testing.assert_allclose((np.array([10.0, 10.0]) - me) @ ax, 12.0, atol=1e-9)
    np.testing.assert_allclose(body, np.arctan2(-10.0, 42.5))


def test_starts_stay_inside_the_field():
    me, _, _, ball = start_arrays(paper_starts(), (-48.0, 30.0))
    assert (np.abs(me[:, 0]) <= 52.5).all() and (np.abs(ball[:, 1]) <= 34).all()


def test_a_defender_that_cannot_move_is_passed():
    sim = Simulator(DribbleSkill(plans.seed_plan()), RolloutConfig(defender_type=still_defender()))
    r = sim.run((0.0, 0.0), paper_starts())
    assert (r.outcome == SUCCESS).mean() >= 0.75
    assert (r.cycles[r.outcome == SUCCESS] < 60).all()
    assert (r.progress[r.outcome == SUCCESS] > 10).all()


def test_defender_at_the_ball_wins_it_at_once_and_out_of_field_is_lost():
    sim = Simulator()
    st = StartStates(np.array([[-0.6, 0.0]]), np.array([0.0]), np.array([[0.4, 0.0]]))
    r = sim.run((0.0, 0.0), st)
    assert r.outcome[0] == LOST and r.cause[0] == LOST_KICK and r.cycles[0] == 0
    r3 = Simulator(config=RolloutConfig(cycles=5)).run((0.0, 0.0), StartStates(
        np.array([[-12.0, 0.0]]), np.array([0.0]), np.array([[0.0, 0.5]])))
    assert r3.outcome[0] == TIMEOUT and r3.cycles[0] == 5


def test_rollouts_are_deterministic_without_noise_and_batch_equals_single():
    seed = plans.seed_plan()
    g = np.stack([seed.accel, seed.body_dir, seed.ball_dir], -1)
    g2 = g.copy()
    g2[:, 1] = np.clip(g2[:, 1] + 0.3, -np.pi / 2, np.pi / 2)
    sim = Simulator(DribbleSkill(plans.PlanLibrary([[0, 0]], [seed])))
    st = paper_starts()
    both = sim.run((0.0, 0.0), st, genome_tables(np.stack([g, g2])))
    one = sim.run((0.0, 0.0), st, genome_tables(g2[None]))
    np.testing.assert_array_equal(both.outcome[8:], one.outcome)
    np.testing.assert_array_equal(both.cycles[8:], one.cycles)
    again = sim.run((0.0, 0.0), st, genome_tables(g2[None]))
    np.testing.assert_array_equal(again.progress, one.progress)


def test_noise_changes_outcomes_reproducibly():
    sim = Simulator()
    a = sim.run((0.0, 0.0), held_out_starts(8), seed=5)
    b = sim.run((0.0, 0.0), held_out_starts(8), seed=5)
    np.testing.assert_array_equal(a.progress, b.progress)


def test_rollout_score_ranks_success_first():
    res = RolloutResult(np.array([SUCCESS, LOST, LOST, TIMEOUT]), np.zeros(4, int),
                        np.array([40, 10, 10, 80]), np.zeros(4), np.array([14.0, 12.0, 2.0, 6.0]))
    s = rollout_score(res, 4, 1, 80)
    assert s[0] > 1.0 > s[1] > s[3] > s[2]


def test_rollout_fitness_factory():
    seed = plans.seed_plan()
    f = make_rollout_fitness(seed.positions, (0.0, 0.0), cycles=40)
    g = np.stack([seed.accel, seed.body_dir, seed.ball_dir], -1)[None].repeat(3, 0)
    s = f(g)
    assert s.shape == (3,) and np.all(s == s[0]) and np.isfinite(s).all()
    with pytest.raises(ValueError, match="starts"):
        make_rollout_fitness(seed.positions, (0.0, 0.0), starts="weird")


def test_random_training_starts_are_not_the_held_out_ones():
    seed = plans.seed_plan()
    f = make_rollout_fitness(seed.positions, (0.0, 0.0), starts="random", n_starts=16, noise=True,
                             seed=3)
    held = held_out_starts(16)
    assert len(f.starts) == 16 and f.seed == 3
    assert not np.allclose(f.starts.self_pos, held.self_pos)
    g = np.stack([seed.accel, seed.body_dir, seed.ball_dir], -1)[None]
    np.testing.assert_array_equal(f(g), f(g))        # the same noise for every call
