"""The duel executor (agent.skills.duel): the defender's reach, courses that the physics plays
as planned, safe choices that keep the plan's direction when they can, holds, and the skill's
single-state and batch paths deciding alike."""
from __future__ import annotations

import math

import numpy as np
import pytest

import plans
from agent import physics
from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP
from agent.physics import KIND_DASH, KIND_KICK, KIND_TURN, BallState, PlayerState
from agent.skills.dribble import DribbleBatch, DribbleParams, DribbleSkill, DribbleState
from agent.skills.duel import DuelParams, DuelPlanner
from agent.skills.intercept import reach_table
from agent.xp import FLOATS


def a(*v):
    return np.array(v, float)


@pytest.fixture(scope="module")
def planner():
    return DuelPlanner(DuelParams(), SP, PT)


def cycles(planner, point, ob, ob_vel=(0.0, 0.0), ob_body=0.0, t=1):
    return int(planner.defender_cycles(a(point[0]), a(point[1]), a(ob[0]), a(ob[1]),
                                       a(ob_vel[0]), a(ob_vel[1]), a(ob_body), t)[0])


def test_defender_cycles_follow_its_dash_reach(planner):
    reach = reach_table(PT, 30)
    for d in (3.0, 6.0, 10.0):       # straight ahead of a standing defender: a tackle
        need = d - planner.reach - planner.params.safety_buffer
        want = int(np.searchsorted(reach, need))
        assert cycles(planner, (d, 0.0), (0.0, 0.0)) == want
    assert cycles(planner, (1.5, 0.0), (0.0, 0.0)) == 0          # in tackle reach now


def test_a_ball_beside_or_behind_needs_turns_and_a_fast_defender_turns_slowly(planner):
    ahead = cycles(planner, (5.0, 0.0), (0.0, 0.0))
    behind = cycles(planner, (-5.0, 0.0), (0.0, 0.0))
    assert behind == ahead + 1                                   # one turn at rest
    beside = cycles(planner, (0.0, 1.5), (0.0, 0.0))             # not kickable, not ahead
    assert beside >= 1
    # running at full speed (server velocity after decay ~0.42) it needs more turn cycles
    fast = cycles(planner, (-5.0, 0.0), (0.0, 0.0), ob_vel=(0.42, 0.0))
    slow = cycles(planner, (-5.0, 0.0), (0.0, 0.0), ob_vel=(0.0, 0.0))
    assert fast >= slow + 1      # 58 deg a cycle at that speed, 180 at rest: two turns, not one
    fast_beside = cycles(planner, (0.0, 1.5), (0.0, 0.0), ob_vel=(0.42, 0.0))
    assert fast_beside >= beside


def test_the_tackle_area_reaches_off_its_body_axis_without_a_turn():
    """The defender tackles the ball where it is, in its area (p >= 0.5 up to ~1.1 m to the
    side): 45 deg off its body at 1.4 m (out of its kickable area) it needs no turn; beyond the area's width, or behind,
    it still does; with the area model off it turned first. (No safety buffer here.)"""
    area = DuelPlanner(DuelParams(safety_buffer=0.0), SP, PT)
    turn_first = DuelPlanner(DuelParams(safety_buffer=0.0, tackle_area=False), SP, PT)
    at45 = (1.4 * math.cos(math.radians(45)), 1.4 * math.sin(math.radians(45)))   # p ~ 0.74
    assert cycles(area, at45, (0.0, 0.0)) == 0 and cycles(turn_first, at45, (0.0, 0.0)) == 1
    # the superellipse's edge: 1.0 m ahead, 1.05 m aside is in (p > 0.5), 1.2 m aside is out
    assert 1.0 - (1.0 / SP.tackle_dist) ** 6 - (1.05 / SP.tackle_width) ** 6 > 0.5
    assert cycles(area, (1.0, 1.05), (0.0, 0.0)) == 0
    assert cycles(area, (0.2, 1.2), (0.0, 0.0)) >= 1
    assert cycles(area, (-1.3, 0.3), (0.0, 0.0)) >= 1
    # it only adds ways to reach the ball: never more cycles than the turn-first model
    for q in ((1.5, 0.9), (2.5, 0.5), (3.0, 2.0), (-2.0, 1.0), (1.2, -1.0)):
        assert cycles(area, q, (0.0, 0.0)) <= cycles(turn_first, q, (0.0, 0.0))


def state(ob=(8.0, 0.0), ob_vel=(0.0, 0.0), ob_body=math.pi, ball=(0.5, 0.0), vel=(0.0, 0.0),
          body=0.0, me=(0.0, 0.0), ball_vel=(0.0, 0.0)):
    return DribbleState(me, vel, body, 8000.0, ball, ball_vel, ob, ob_vel, obstacle_body=ob_body)


def plan_skill(body_deg: float = 0.0) -> DribbleSkill:
    seed = plans.seed_plan()
    n = len(seed)
    plan = seed.with_values(np.ones(n), np.full(n, math.radians(body_deg)), np.zeros(n), {})
    return DribbleSkill(plan)


def courses_of(skill: DribbleSkill, s: DribbleState):
    """The planner's courses for one state, as the skill sees it (plan values included)."""
    pt = skill.player_type
    tc = skill._constants(pt)
    sit = skill._situation_one(s, pt, tc)
    args = [np.array([v], float) for v in (
        sit.x, sit.y, sit.vx, sit.vy, sit.body, sit.effort, sit.bx, sit.by, sit.bvx, sit.bvy,
        sit.ox, sit.oy, sit.ovx, sit.ovy, s.obstacle_body, sit.kick_rate, sit.body_goal,
        sit.ball_goal, sit.accel_frac)]
    planner = skill._duel_planner(pt)
    return planner, args, planner.courses(*args)


def test_kick_courses_meet_the_ball_where_the_physics_takes_it():
    """Every valid kick course: its kick, played by the physics model (noise off), sends the
    ball to where the planned run meets it, and the run (turns, then full dashes) gets there."""
    skill = plan_skill()
    s = state(ob=(30.0, 0.0), vel=(0.2, 0.0), ball_vel=(0.1, 0.0))
    planner, args, c = courses_of(skill, s)
    B, D, N = c.cost.shape
    checked = 0
    for d in range(D):
        if not c.kick[d]:
            continue
        for n in range(N):
            if not c.valid[0, d, n]:
                continue
            me = PlayerState.create(np.array([s.self_pos]), np.array([s.self_vel]),
                                    np.array([s.body_dir]), sp=SP, ptype=PT)
            ball = BallState.create(np.array([s.ball_pos]), np.array([s.ball_vel]))
            T = int(c.cycles[0, d, n])
            theta = float(c.theta[0, d])
            kind, a1, a2 = planner.first_command(c, np.array([s.body_dir]), np.array([0]),
                                                 np.array([d]), np.array([n]))
            assert kind[0] == KIND_KICK
            me, ball = physics.apply_commands(me, ball, kind, a1, a2, SP, PT)
            for _ in range(T - 1):      # turns to theta, then full dashes along it
                err = float(physics.normalize_angle(theta - me.body[0]))
                if abs(err) > math.radians(1.0):
                    speed = float(np.hypot(*me.vel[0]))
                    kind, a1, a2 = KIND_TURN, err * (1 + PT.inertia_moment * speed), 0.0
                else:
                    kind, a1, a2 = KIND_DASH, 100.0, err
                me, ball = physics.apply_commands(me, ball, np.array([kind]), np.array([a1]),
                                                  np.array([a2]), SP, PT)
            gap = float(np.hypot(*(ball.pos[0] - me.pos[0])))
            assert gap <= PT.kickable_area(SP), (d, n, T, gap)
            checked += 1
    assert checked >= 10


def test_far_from_the_defender_the_skill_plays_the_plan_executor():
    skill = plan_skill()
    s = state(ob=(40.0, 0.0))
    plain = DribbleSkill(skill.library, DribbleParams(duel=DuelParams(enabled=False)))
    assert skill.decide(s) == plain.decide(s)


def test_with_the_defender_ahead_a_safe_course_is_chosen_and_it_avoids_it():
    skill = plan_skill()
    s = state(ob=(5.0, 0.0), ob_vel=(-0.3, 0.0))
    planner, args, c = courses_of(skill, s)
    kind, a1, a2, usable, safe, T, slack = planner.choose(*args)
    assert usable[0] and safe[0] and slack[0] >= planner.params.min_margin
    # a dash straight at the defender, kept for many cycles, is never safe
    straight = int(np.argmin(np.abs(c.theta[0])))
    assert not (c.valid[0, straight, -1] and c.slack[0, straight, -1] >= 1)


def test_the_plan_direction_decides_among_safe_courses():
    left, right = plan_skill(60.0), plan_skill(-60.0)
    s = state(ob=(12.0, 0.0))
    for skill, sign in ((left, 1), (right, -1)):
        planner, args, c = courses_of(skill, s)
        B, D, N = c.cost.shape
        safe = c.valid & (c.slack >= planner.params.min_margin)
        best = np.unravel_index(np.where(safe, c.cost, np.inf).argmin(), (B, D, N))
        assert sign * c.theta[best[0], best[1]] > 0


def test_a_hold_keeps_the_ball_in_reach_away_from_an_adjacent_defender(planner):
    # defender 2.4 m to the right facing us, ball at the feet on its side
    col = [np.array([[v]], float) for v in (0.0, 0.0, 0.0, 0.0, 0.0, 0.4, -0.2, 0.0, 0.0,
                                              PT.kick_power_rate * 0.9)]
    defender = planner._defender(a(0.2), a(-2.4), a(0.0), a(0.0), a(math.pi / 2))
    power, direction, ok, slack = planner._hold(*col, defender)
    assert ok[0] and slack[0] >= planner.params.min_margin
    me = PlayerState.create(np.zeros((1, 2)), np.zeros((1, 2)), np.zeros(1), sp=SP, ptype=PT)
    ball = BallState.create(np.array([[0.4, -0.2]]), np.zeros((1, 2)))
    me, ball = physics.apply_commands(me, ball, np.array([KIND_KICK]), power, direction, SP, PT)
    assert np.hypot(*(ball.pos[0] - me.pos[0])) <= PT.kickable_area(SP)
    # away from the defender: the ball ends farther from it than it was
    assert np.hypot(*(ball.pos[0] - [0.2, -2.4])) > np.hypot(0.2, 2.2) + 0.5


def test_decide_and_decide_batch_agree_in_duels():
    skill = DribbleSkill()
    rng = np.random.default_rng(3)
    states = []
    for _ in range(60):
        me = rng.uniform([-40, -25], [40, 25])
        body = rng.uniform(-math.pi, math.pi)
        ang = body + rng.uniform(-1, 1)
        ball = me + rng.uniform(0.3, 0.9) * np.array([math.cos(ang), math.sin(ang)])
        ob = me + rng.uniform(1.5, 9.0) * np.array([math.cos(ang + rng.uniform(-1, 1)),
                                                   math.sin(ang + rng.uniform(-1, 1))])
        states.append(DribbleState(me, rng.uniform(-0.3, 0.3, 2), body, 8000.0, ball,
                                   rng.uniform(-0.3, 0.3, 2), ob, rng.uniform(-0.3, 0.3, 2),
                                   obstacle_body=rng.uniform(-math.pi, math.pi)))
    batch = skill.decide_batch(DribbleBatch.of(states))
    kinds = 0
    for i, s in enumerate(states):
        one = skill.decide(s)
        want = batch.command(i)
        assert type(one) is type(want), i
        assert one == want, (i, one, want)
        kinds += isinstance(one, type(batch.command(0)))
    assert kinds >= 1


def test_the_reach_on_one_states_floats_equals_the_reach_on_arrays(planner):
    """`decide` runs the defender, the threat and the tackle test on floats (`_duel_one`),
    `decide_batch` on arrays: the same cycles, threat, expected tackle and probability, for
    defenders moving, turned and frozen, points all around (also in the tackle area)."""
    rng = np.random.default_rng(11)
    off = DuelPlanner(DuelParams(frozen_feet=False, tackle_area=False), SP, PT)
    for k in range(400):
        pl = planner if k % 2 else off
        ox, oy, ovx, ovy = rng.uniform(-3, 3), rng.uniform(-3, 3), *rng.uniform(-0.5, 0.5, 2)
        body, frozen = rng.uniform(-math.pi, math.pi), int(rng.integers(0, 3)) * int(rng.integers(0, 9))
        qx, qy = ox + rng.uniform(-8, 8) * rng.random(), oy + rng.uniform(-8, 8) * rng.random()
        d_f = pl._defender(ox, oy, ovx, ovy, body, frozen, xp=FLOATS)
        d_a = pl._defender(a(ox), a(oy), a(ovx), a(ovy), a(body), np.array([frozen]))
        for t in (1, 4):
            want = int(pl._cycles(a(qx), a(qy), pl._at(d_a, t, 1))[0])
            assert pl._cycles(qx, qy, pl._at(d_f, t, 1), FLOATS) == want, (k, t)
        assert bool(pl.threat(qx, qy, d_f, FLOATS)) == bool(pl.threat(a(qx), a(qy), d_a)[0])
        e_f, p_f = pl.tackle_expected(qx, qy, d_f, FLOATS)
        e_a, p_a = pl.tackle_expected(a(qx), a(qy), d_a)
        assert bool(e_f) == bool(e_a[0]) and p_f == float(p_a[0]), k


def test_an_unseen_defender_body_is_taken_as_facing_the_ball():
    skill = DribbleSkill()
    s = state(ob=(4.0, 0.5), ob_body=None)
    facing = state(ob=(4.0, 0.5), ob_body=math.atan2(0.0 - 0.5, 0.5 - 4.0))
    assert skill.decide(s) == skill.decide(facing)



def test_a_frozen_defender_needs_its_frozen_cycles_more(planner):
    """After its tackle the defender cannot act for tackle_cycles - 1 cycles: each of them
    adds a cycle to its reach everywhere (it drifts meanwhile)."""
    d0 = planner._defender(a(3.0), a(0.0), a(-0.4), a(0.0), a(math.pi))
    d9 = planner._defender(a(3.0), a(0.0), a(-0.4), a(0.0), a(math.pi), frozen=np.array([9]))
    for q in ((0.0, 0.0), (-2.0, 1.5), (5.0, -3.0)):
        c0 = planner._cycles(a(q[0]), a(q[1]), planner._at(d0, 1, 1))
        c9 = planner._cycles(a(q[0]), a(q[1]), planner._at(d9, 1, 1))
        assert int(c9[0]) == int(c0[0]) + 9


def test_a_ball_at_a_frozen_defenders_feet_is_its_ball(planner):
    """The duel is lost once the defender has the ball within its kickable area, frozen or not:
    a point within that area of its inertia point is in reach at once (0 cycles); just outside,
    the frozen cycles still count; with ``frozen_feet`` off the frozen cycles counted there too."""
    d9 = planner._defender(a(3.0), a(0.0), a(-0.4), a(0.0), a(math.pi), frozen=np.array([9]))
    at = planner._at(d9, 1, 1)                       # its inertia point after a cycle: ~2.6 m
    ix = float(at[0][0])
    feet = ix - (PT.kickable_area(SP) + planner.params.safety_buffer) + 0.05
    assert int(planner._cycles(a(feet), a(0.0), at)[0]) == 0
    outside = ix - 1.9 - planner.params.safety_buffer      # beyond kick and tackle reach
    assert int(planner._cycles(a(outside), a(0.0), at)[0]) >= 9
    off = DuelPlanner(DuelParams(frozen_feet=False), SP, PT)
    assert int(off._cycles(a(feet), a(0.0), off._at(d9, 1, 1))[0]) == 9


def test_past_a_frozen_defender_the_skill_goes_on_where_it_held_before():
    """An adjacent defender that has just tackled (and missed): the skill no longer holds the
    ball against it but plays a course towards the plan's direction."""
    skill = DribbleSkill()
    s = state(ob=(1.9, 0.4), ob_body=math.pi)
    planner, args, c = courses_of(skill, s)
    frozen = DribbleState(*[getattr(s, f) for f in (
        "self_pos", "self_vel", "body_dir", "stamina", "ball_pos", "ball_vel", "obstacle_pos",
        "obstacle_vel", "player_type", "neck_angle", "obstacle_body")], obstacle_frozen=9)
    defender = planner._defender(*args[10:15], frozen=np.array([9]))
    c9 = planner.courses(*args, defender=defender)
    safe0 = (c.valid & (c.slack >= planner.params.min_margin)).sum()
    safe9 = (c9.valid & (c9.slack >= planner.params.min_margin)).sum()
    assert safe9 > safe0
    assert skill.decide(frozen) != skill.decide(s)
    assert skill.decide_batch(DribbleBatch.of([frozen])).command(0) == skill.decide(frozen)
