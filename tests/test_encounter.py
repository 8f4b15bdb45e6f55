"""The plan retrieved at the encounter (`DribbleState.plan_obstacle`, `Encounter`): the skill,
the input checks, our player's Brain and the simulator."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import plans
from agent.behaviours import Brain, BrainParams
from agent.skills.dribble import DribbleBatch, DribbleSkill, DribbleState, Encounter
from agent.world import ObjectState
from offline.real.rules import DUEL_BRAIN, Duels
from offline.sim_duels import simulate_duels
from offline.real_trials import duel_starts
from offline.simulate import RolloutConfig
from plans import PlanLibrary

from test_behaviours import world


def two_plan_library() -> PlanLibrary:
    """Two cells whose plans differ everywhere: the seed plan and the seed turned by 60 deg
    (within the body_dir range), at half its acceleration."""
    seed = plans.seed_plan()
    turned = seed.with_values(seed.accel * 0.5,
                              np.clip(seed.body_dir + math.radians(60), -1.5, 1.5),
                              seed.ball_dir)
    return PlanLibrary([[-20.0, 0.0], [20.0, 0.0]], [seed, turned])


def state(ob=(0.0, 0.0), plan_ob=None, me=(-5.0, 1.0)) -> DribbleState:
    return DribbleState(me, (0.3, 0.0), 0.1, 8000.0, (me[0] + 0.5, me[1]), (0.3, 0.0), ob,
                        (-0.2, 0.0), plan_obstacle=plan_ob)


# ------------------------------------------------------------------------------ Encounter

def test_encounter_keeps_the_first_position_while_the_duel_goes_on():
    e = Encounter()
    assert e.plan_obstacle(10, (5.0, 2.0), (0.0, 0.0), unum=4) == (5.0, 2.0)
    # the defender runs at the dribbler, 1 m a cycle: the plan stays where it was met
    for t in range(1, 6):
        assert e.plan_obstacle(10 + t, (5.0 - t, 2.0), (0.5 * t, 0.0), unum=4) == (5.0, 2.0)
    assert e.position == (5.0, 2.0)


@pytest.mark.parametrize("time, ob, me, unum", [
    (111, (5.0, 2.0), (0.0, 0.0), 4),      # more than `gap` cycles since the last call
    (11, (5.0, 2.0), (0.0, 0.0), 9),       # another opponent (uniform numbers differ)
    (11, (15.0, 2.0), (0.0, 0.0), 4),      # the obstacle moved more than a player can
    (11, (5.0, 2.0), (10.0, 0.0), None),   # the dribbler did (a trainer's move)
    (9, (5.0, 2.0), (0.0, 0.0), 4),        # the clock went back (a new session)
])
def test_encounter_starts_anew(time, ob, me, unum):
    e = Encounter()
    e.plan_obstacle(10, (6.0, 1.0), (0.0, 0.0), unum=4)
    assert e.plan_obstacle(time, ob, me, unum) == ob


def test_an_unseen_obstacle_is_measured_from_its_last_observation():
    """The real server's case: the defender out of the view cone for six cycles (the world model
    keeps it where it was seen), then seen 4.4 m on: the same duel, not a new encounter."""
    e = Encounter()
    assert e.plan_obstacle(79, (39.7, 14.8), (31.0, 14.0), unum=1) == (39.7, 14.8)
    assert e.plan_obstacle(81, (39.3, 15.3), (31.5, 14.0), unum=1) == (39.7, 14.8)
    for t in range(82, 88):                          # not seen: the last sighting kept
        assert e.plan_obstacle(t, (39.3, 15.3), (31.5 + 0.2 * (t - 81), 14.0), unum=1,
                               seen_time=81) == (39.7, 14.8)
    assert e.plan_obstacle(88, (34.7, 15.9), (33.0, 14.0), unum=1, seen_time=88) == (39.7, 14.8)
    # measured from the last call (the old rule) this was a jump: 4.6 m > 1.2 x 1 + 2
    assert math.dist((34.7, 15.9), (39.3, 15.3)) > 1.2 + 2.0
    # a fresh sighting farther than a player runs in the cycles since the last one: new
    assert e.plan_obstacle(89, (20.0, 15.9), (33.2, 14.0), unum=None) == (20.0, 15.9)


def test_a_stale_obstacle_does_not_hide_a_trainers_move_of_the_dribbler():
    e = Encounter()
    e.plan_obstacle(10, (6.0, 1.0), (0.0, 0.0), unum=4)
    # the dribbler moved across the field; the defender not seen yet: its old place for now
    assert e.plan_obstacle(12, (6.0, 1.0), (30.0, -20.0), unum=4, seen_time=10) == (6.0, 1.0)
    assert e.position == (6.0, 1.0)
    # the next cycle it is seen at its new place: a jump from its last sighting, a new encounter
    assert e.plan_obstacle(13, (38.0, -20.0), (30.2, -20.0), unum=4, seen_time=13) == (38.0, -20.0)


def test_encounter_reset_and_an_unknown_number_keep_continuity_by_distance():
    e = Encounter()
    e.plan_obstacle(10, (6.0, 1.0), (0.0, 0.0), unum=None)
    assert e.plan_obstacle(11, (5.5, 1.0), (0.2, 0.0), unum=7) == (6.0, 1.0)
    e.reset()
    assert e.position is None
    assert e.plan_obstacle(12, (5.0, 1.0), (0.4, 0.0)) == (5.0, 1.0)


# ------------------------------------------------------------------------------ the skill

def test_plan_obstacle_chooses_the_plan_and_the_obstacle_places_it():
    lib = two_plan_library()
    skill = DribbleSkill(lib)
    st = state(ob=(-20.0, 0.0), plan_ob=(20.0, 0.0))
    got = skill.plan_values(DribbleBatch.of([st]))
    # the same as the plan blended at (20, 0) alone, placed at the obstacle (-20, 0)
    alone = DribbleSkill(PlanLibrary([[-20.0, 0.0]], [lib.blend((20.0, 0.0))]))
    want = alone.plan_values(DribbleBatch.of([dataclasses.replace(st, plan_obstacle=None)]))
    for a, b in zip(got, want):
        np.testing.assert_allclose(a, b, atol=1e-12)
    live = skill.plan_values(DribbleBatch.of([dataclasses.replace(st, plan_obstacle=None)]))
    assert abs(float(live.body_dir[0] - got.body_dir[0])) > 0.3     # the plans differ there


def test_plan_obstacle_one_state_and_batch_agree():
    skill = DribbleSkill(two_plan_library())
    states = [state(ob=(0.0, 3.0), plan_ob=(18.0, -2.0), me=(-4.0, 2.5)),
              state(ob=(-3.0, 0.0), plan_ob=None, me=(-6.0, -1.0)),
              state(ob=(-15.0, 0.0), plan_ob=(15.0, 0.0), me=(-19.0, 0.5))]
    dec = skill.decide_batch(DribbleBatch.of(states))
    for i, st in enumerate(states):
        assert skill.decide(st) == dec.command(i)
    # and the plan obstacle changes what is decided in the last one
    assert skill.decide(dataclasses.replace(states[2], plan_obstacle=None)) != skill.decide(states[2])


@pytest.mark.parametrize("bad", [(math.nan, 0.0), (0.0,), (200.0, 0.0), "far", (1.0, math.inf)])
def test_plan_obstacle_is_checked_like_a_position(bad):
    skill = DribbleSkill(two_plan_library())
    with pytest.raises(ValueError, match="plan_obstacle"):
        skill.decide(state(plan_ob=bad))


def test_batch_plan_obstacle_is_checked_with_its_index():
    skill = DribbleSkill(two_plan_library())
    b = DribbleBatch.of([state(plan_ob=(1.0, 1.0)), state(plan_ob=(2.0, 2.0))])
    bad = b.plan_obstacle.copy()
    bad[1, 1] = math.nan
    with pytest.raises(ValueError, match=r"plan_obstacle\[1\]"):
        skill.decide_batch(dataclasses.replace(b, plan_obstacle=bad))
    with pytest.raises(ValueError, match="plan_obstacle must have shape"):
        skill.decide_batch(dataclasses.replace(b, plan_obstacle=np.zeros((3, 2))))


# ------------------------------------------------------------------------------ our player

def test_brain_retrieves_the_plan_where_the_opponent_was_met():
    b = Brain(DribbleSkill(two_plan_library()))
    opp = ObjectState(6.0, 1.0, side="their", unum=3, seen_time=0)
    w = world(me=(0.0, 0.0), ball=(0.5, 0.0), players=[opp])
    b.decide(w)
    assert b._dribbled.plan_obstacle == (6.0, 1.0)
    w.time = 1
    opp.x, w.me.x, w.ball.x = 5.2, 0.3, 0.8
    b.decide(w)
    assert b._dribbled.plan_obstacle == (6.0, 1.0)           # kept
    np.testing.assert_allclose(b._dribbled.obstacle_pos, (5.2, 1.0))   # the plan placed here
    # not seen for two cycles (kept where it was seen), then seen 3 m on: the same duel
    w.time = 3
    w.me.x, w.ball.x = 0.6, 1.1
    b.decide(w)
    opp.x, opp.seen_time, w.time = 2.2, 4, 4
    w.me.x, w.ball.x = 0.8, 1.3
    b.decide(w)
    assert b._dribbled.plan_obstacle == (6.0, 1.0)
    # no opponent near: free space, the encounter kept for the same opponent within its gap
    opp.x, opp.seen_time, w.time = 40.0, 5, 5
    b.decide(w)
    assert b._dribbled.plan_obstacle is None
    opp.x, opp.seen_time, w.time = 3.0, 6, 6
    b.decide(w)
    assert b._dribbled.plan_obstacle == (6.0, 1.0)
    # met again after more than the gap: a new encounter
    opp.x, opp.seen_time, w.time = 5.0, 120, 120
    b.decide(w)
    assert b._dribbled.plan_obstacle == (5.0, 1.0)
    # a set play ends the duel: the next one is a new encounter however soon
    w.play_mode, w.time = "free_kick_l", 121
    b.decide(w)
    assert b.encounter.position is None
    w.play_mode, w.time, opp.x, opp.seen_time = "play_on", 122, 4.5, 122
    b.decide(w)
    assert b._dribbled.plan_obstacle == (4.5, 1.0)
    off = Brain(DribbleSkill(two_plan_library()), BrainParams(plan_at_encounter=False))
    off.decide(w)
    assert off._dribbled.plan_obstacle is None


# ------------------------------------------------------------------------------ the simulator

def test_simulated_duels_retrieve_the_plan_at_the_defender_start():
    """A duel simulated with the plan at the encounter plays exactly as the same duel with a
    library of that one plan, retrieved at the defender's start (no noise: deterministic)."""
    lib = two_plan_library()
    duels = duel_starts(6, seed=5)
    duels = Duels(np.array([[0.0, 4.0]] * 6), duels.starts)
    cfg = RolloutConfig.chaser()
    got = simulate_duels(DribbleSkill(lib), duels, cfg, record=True)
    alone = DribbleSkill(PlanLibrary([[0.0, 4.0]], [lib.blend((0.0, 4.0))]))
    want = simulate_duels(alone, duels, cfg, record=True)
    np.testing.assert_allclose(got.frames, want.frames, equal_nan=True)
    live = simulate_duels(DribbleSkill(lib), duels, cfg, record=True,
                          brain=dataclasses.replace(DUEL_BRAIN, plan_at_encounter=False))
    assert not np.allclose(live.frames, got.frames, equal_nan=True)
