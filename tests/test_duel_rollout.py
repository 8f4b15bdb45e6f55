"""The chaser's rule played against the duel executor's courses (agent.skills.duel.rollout):
its vectorised movement is the chaser's own decision, the survival of each candidate course is
what the chaser's rule, stepped cycle by cycle on the physics, does to it, and the fallback
takes the course it least likely tackles."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent import physics
from agent.commands import Dash, Kick, Tackle, Turn
from agent.defenders.chaser_rule import ChaserRule, ChaserState, decide, tackle_probability
from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP
from agent.physics import KIND_DASH, KIND_TURN, BallState, PlayerState
from agent.skills.duel import DuelParams, DuelPlanner
from agent.xp import FLOATS


@pytest.fixture(scope="module")
def planner():
    return DuelPlanner(DuelParams(), SP, PT)


def test_chaser_rule_arrays_are_its_decision_on_plain_numbers():
    rng = np.random.default_rng(11)
    B = 300
    x, y = rng.uniform(-20, 20, B), rng.uniform(-20, 20, B)
    vx, vy = rng.uniform(-0.5, 0.5, B), rng.uniform(-0.5, 0.5, B)
    body = rng.uniform(-math.pi, math.pi, B)
    bx, by = x + rng.uniform(-10, 10, B), y + rng.uniform(-10, 10, B)
    bvx, bvy = rng.uniform(-2, 2, B), rng.uniform(-2, 2, B)
    kind, a1, a2 = ChaserRule().go(x, y, vx, vy, body, bx, by, bvx, bvy)
    moved = 0
    for i in range(B):
        c = decide(ChaserState((x[i], y[i]), (vx[i], vy[i]), body[i], (bx[i], by[i]),
                               (bvx[i], bvy[i]), math.pi))
        if isinstance(c, Dash):
            assert kind[i] == KIND_DASH
            assert (a1[i], a2[i]) == pytest.approx((c.power, c.direction))
        elif isinstance(c, Turn):
            assert kind[i] == KIND_TURN and a1[i] == pytest.approx(c.moment)
        else:
            continue
        moved += 1
    assert moved > B // 2


def _reference_survival(path_x, path_y, w1, cycles, ball_now, defender, frozen=0):
    """The chaser's scalar rule (`decide`) stepped on agent.physics, one course: 0 when it
    kicks, 1 - p at its first tackle, 1 when neither by the course's end (t = 0: it moves on
    the ball as it is now)."""
    pos, vel, body = defender
    player = PlayerState.create(np.array([pos], float), np.array([vel], float), body, sp=SP, ptype=PT)
    ball = ball_now
    for t in range(cycles + 1):
        if t >= 1:
            decay = SP.ball_decay ** t
            ball = ((path_x[t - 1], path_y[t - 1]), (w1[0] * decay, w1[1] * decay))
        s = ChaserState(tuple(player.pos[0]), tuple(player.vel[0]), float(player.body[0]),
                        ball[0], ball[1], math.pi)
        c = decide(s, PT, SP)
        if t >= 1 and t >= frozen:
            if isinstance(c, Kick):
                return 0.0
            if isinstance(c, Tackle):
                dx, dy = ball[0][0] - s.pos[0], ball[0][1] - s.pos[1]
                cb, sb = math.cos(s.body), math.sin(s.body)
                return 1.0 - tackle_probability(dx * cb + dy * sb, -dx * sb + dy * cb, SP)
        elif t >= 1:          # frozen: it may not tackle, but a ball at its feet is its ball
            if isinstance(c, Kick):
                return 0.0
        if t == cycles:
            return 1.0
        if t < frozen:
            c = Dash(0.0)
        elif isinstance(c, (Kick, Tackle)):      # t = 0: it moves, the tackle is the counter's
            kind, a1, a2 = ChaserRule(PT, SP).go(*(np.array([v]) for v in (
                s.pos[0], s.pos[1], s.vel[0], s.vel[1], s.body, ball[0][0], ball[0][1],
                ball[1][0], ball[1][1])))
            c = Turn(a1[0]) if kind[0] == KIND_TURN else Dash(a1[0], a2[0])
        if isinstance(c, Turn):
            body = physics._turned_body(player.body, player.vel[:, 0], player.vel[:, 1],
                                        c.moment, PT.inertia_moment, SP)
            player = PlayerState.create(player.pos, player.vel, body, sp=SP, ptype=PT)
            acc = np.zeros((1, 2))
        else:
            acc = physics.dash_accel(player, c.power, c.direction, SP, PT).accel
        player, _ = physics.step(player, BallState.create(np.zeros((1, 2))), acc, np.zeros((1, 2)),
                                 SP, PT)
    return 1.0


def _duel_states(rng, n):
    """Dribbler standing with the ball at its feet, the defender 2-6 m ahead facing it."""
    out = []
    for _ in range(n):
        d = rng.uniform(2.0, 6.0)
        side = rng.uniform(-1.5, 1.5)
        body = rng.uniform(-0.4, 0.4)
        me = (0.0, 0.0)
        ball = (0.5 * math.cos(body), 0.5 * math.sin(body))
        ob = (d, side)
        ob_body = math.atan2(ball[1] - ob[1], ball[0] - ob[0]) + rng.uniform(-0.3, 0.3)
        ob_vel = (-rng.uniform(0.0, 0.4), 0.0)
        out.append((me, body, ball, ob, ob_vel, ob_body))
    return out


def _courses_of(planner, state):
    me, body, ball, ob, ob_vel, ob_body = state
    one = lambda v: np.array([v], float)                          # noqa: E731
    args = [one(v) for v in (me[0], me[1], 0.0, 0.0, body, 1.0, ball[0], ball[1], 0.0, 0.0,
                             ob[0], ob[1], ob_vel[0], ob_vel[1], ob_body)]
    ball_state = BallState.create(np.array([ball]))
    player = PlayerState.create(np.array([me]), body=body)
    rate = physics.kick_power_rate(player, ball_state, SP, PT)
    return planner.courses(*args, rate, one(0.0), one(0.0), one(1.0))


def test_survival_is_the_chasers_rule_stepped_cycle_by_cycle(planner):
    rng = np.random.default_rng(5)
    checked = {"kick": 0, "tackle": 0, "clear": 0}
    for state in _duel_states(rng, 12):
        c = _courses_of(planner, state)
        assert c.paths is not None
        _, _, ball, ob, ob_vel, ob_body = state
        d = planner._defender(*(np.array([v], float) for v in (ob[0], ob[1], ob_vel[0], ob_vel[1], ob_body)))
        M = len(c.paths.index)
        qx = np.broadcast_to(c.paths.qx, (M, c.paths.qx.shape[1]))
        qy = np.broadcast_to(c.paths.qy, (M, c.paths.qy.shape[1]))
        got = planner.tackle_survival(c.paths, ball[0], ball[1], 0.0, 0.0, d)
        # one state's defender as floats (what `decide` passes): the same survivals
        d_one = planner._defender(ob[0], ob[1], ob_vel[0], ob_vel[1], ob_body, xp=FLOATS)
        assert planner.tackle_survival(c.paths, ball[0], ball[1], 0.0, 0.0, d_one) == \
            pytest.approx(got, abs=1e-12)
        for j in range(M):
            want = _reference_survival(qx[j], qy[j], (c.paths.vx[j, 0], c.paths.vy[j, 0]),
                                       int(c.paths.cycles[j, 0]), (ball, (0.0, 0.0)),
                                       (ob, ob_vel, ob_body))
            assert got[j] == pytest.approx(want, abs=1e-6), (state, j)
            checked["kick" if want == 0.0 else "clear" if want == 1.0 else "tackle"] += 1
    assert min(checked.values()) > 5, checked       # all three outcomes were met


def test_a_frozen_chaser_neither_tackles_nor_moves_until_it_thaws(planner):
    rng = np.random.default_rng(9)
    state = _duel_states(rng, 1)[0]
    c = _courses_of(planner, state)
    _, _, ball, ob, ob_vel, ob_body = state
    args = [np.array([v], float) for v in (ob[0], ob[1], ob_vel[0], ob_vel[1], ob_body)]
    live = planner.tackle_survival(c.paths, ball[0], ball[1], 0.0, 0.0, planner._defender(*args))
    frozen = planner.tackle_survival(c.paths, ball[0], ball[1], 0.0, 0.0,
                                     planner._defender(*args, frozen=np.array([30])))
    # frozen for the whole course it tackles nothing: only a ball at its feet is lost
    assert set(np.unique(frozen)) <= {0.0, 1.0} and (frozen > live).any()
    M = len(c.paths.index)
    for j in range(M):
        want = _reference_survival(np.broadcast_to(c.paths.qx, (M, c.paths.qx.shape[1]))[j],
                                   np.broadcast_to(c.paths.qy, (M, c.paths.qy.shape[1]))[j],
                                   (c.paths.vx[j, 0], c.paths.vy[j, 0]), int(c.paths.cycles[j, 0]),
                                   (ball, (0.0, 0.0)), (ob, ob_vel, ob_body), frozen=30)
        assert frozen[j] == pytest.approx(want, abs=1e-6)


def _unsafe_args(rng, n):
    """choose()'s arguments for n duel states (the plan: straight ahead, full accel)."""
    for state in _duel_states(rng, n):
        me, body, ball, ob, ob_vel, ob_body = state
        one = lambda v: np.array([v], float)                          # noqa: E731
        ball_state = BallState.create(np.array([ball]))
        rate = physics.kick_power_rate(PlayerState.create(np.array([me]), body=body), ball_state, SP, PT)
        yield [one(v) for v in (me[0], me[1], 0.0, 0.0, body, 1.0, ball[0], ball[1], 0.0, 0.0,
                                ob[0], ob[1], ob_vel[0], ob_vel[1], ob_body)] + \
            [rate, one(0.0), one(0.0), one(1.0)]


def _picked_course(planner, args, choice):
    """(survival, slack, plan cost) of the valid course whose first command is ``choice``'s
    (the best scored of those that share it), or None for a hold kick."""
    c = planner.courses(*args)
    d = planner._defender(*args[10:15])
    D, N = c.valid.shape[1], c.valid.shape[2]
    surv = planner._fallback_survival(c.paths, np.array([True]), *args[6:10], d, 1, D * N)[0]
    w = planner.params.fallback_plan_w
    best = None
    for k in range(D * N):
        if not c.valid.reshape(-1)[k]:
            continue
        cmd = planner.first_command(c, args[4], np.array([0]), np.array([k // N]), np.array([k % N]))
        if all(float(cmd[i][0]) == pytest.approx(float(choice[i][0])) for i in range(3)):
            slack, cost = float(c.slack.reshape(-1)[k]), float(min(c.cost.reshape(-1)[k], 100.0))
            score = 100.0 * surv[k] + slack - w * cost
            if best is None or score > best[0]:
                best = (score, float(surv[k]), slack, cost)
    return None if best is None else best[1:]


def test_the_fallback_trades_survival_for_the_plan_by_its_weight():
    """No safe course: the fallback maximises 100 x survival + slack - fallback_plan_w x plan
    cost, so a larger weight never picks a course the plan likes less, nor one that survives
    better; the default 2 picks another course than 1e-3 in some states."""
    low = DuelPlanner(DuelParams(fallback_plan_w=1e-3), SP, PT)
    high = DuelPlanner(DuelParams(), SP, PT)
    assert high.params.fallback_plan_w == 2.0
    compared = differ = 0
    for args in _unsafe_args(np.random.default_rng(21), 60):
        a, b = low.choose(*args), high.choose(*args)
        if a[4][0]:                          # a safe course: the fallback is not asked
            continue
        pa, pb = _picked_course(low, args, a), _picked_course(high, args, b)
        if pa is None or pb is None:         # a hold kick
            continue
        compared += 1
        (sa, la, ca), (sb, lb, cb) = pa, pb
        assert cb <= ca + 1e-9
        assert 100.0 * sb + lb <= 100.0 * sa + la + 1e-6
        differ += (sa, la, ca) != (sb, lb, cb)
    assert compared >= 10 and differ >= 1, (compared, differ)


def test_the_fallback_takes_the_course_the_chaser_least_likely_wins():
    """States with no safe course: with the rollout (and the plan only breaking ties,
    fallback_plan_w 1e-3) the chosen course survives the chaser's rule at least as well as the
    one the slack alone chose, better in some; with a safe course the choice does not change."""
    planner = DuelPlanner(DuelParams(fallback_plan_w=1e-3), SP, PT)
    off = DuelPlanner(DuelParams(rollout=False, fallback_plan_w=1e-3), SP, PT)
    rng = np.random.default_rng(21)
    better = unsafe = 0
    for state in _duel_states(rng, 40):
        me, body, ball, ob, ob_vel, ob_body = state
        one = lambda v: np.array([v], float)                          # noqa: E731
        ball_state = BallState.create(np.array([ball]))
        rate = physics.kick_power_rate(PlayerState.create(np.array([me]), body=body), ball_state, SP, PT)
        args = [one(v) for v in (me[0], me[1], 0.0, 0.0, body, 1.0, ball[0], ball[1], 0.0, 0.0,
                                 ob[0], ob[1], ob_vel[0], ob_vel[1], ob_body)] + \
            [rate, one(0.0), one(0.0), one(1.0)]
        with_, without = planner.choose(*args), off.choose(*args)
        if with_[4][0]:                      # a safe course: the rollout is not asked
            assert [float(v[0]) for v in with_] == [float(v[0]) for v in without]
            continue
        unsafe += 1
        c = planner.courses(*args)
        d = planner._defender(*args[10:15])
        K = c.valid.shape[1] * c.valid.shape[2]
        surv = planner._fallback_survival(c.paths, np.array([True]), *args[6:10], d, 1, K)[0]
        commands = [planner.first_command(c, args[4], np.array([0]), np.array([k // c.valid.shape[2]]),
                                          np.array([k % c.valid.shape[2]])) for k in range(K)]

        def survival_of(choice):
            hits = [surv[k] for k in range(K) if c.valid.reshape(-1)[k] and all(
                float(commands[k][i][0]) == pytest.approx(float(choice[i][0])) for i in range(3))]
            return max(hits) if hits else None

        s_with, s_without = survival_of(with_), survival_of(without)
        if s_with is None or s_without is None:   # a hold kick: not a course
            continue
        assert s_with >= s_without
        better += s_with > s_without
    assert unsafe >= 10 and better >= 1, (unsafe, better)


def test_one_state_and_batch_decide_alike_where_the_rollout_chooses():
    """Duel states with no safe course: `decide` (the one-state path, the defender on floats)
    and `decide_batch` give the same commands, and the rollout changes some of them."""
    from dataclasses import replace

    from agent.skills.dribble import DribbleBatch, DribbleSkill, DribbleState
    skill = DribbleSkill()
    off = DribbleSkill(params=replace(skill.params, duel=replace(skill.params.duel, rollout=False)))
    rng = np.random.default_rng(4)
    states = []
    for me, body, ball, ob, ob_vel, ob_body in _duel_states(rng, 60):
        base = np.array([rng.uniform(-30, 30), rng.uniform(-20, 20)])
        states.append(DribbleState(base + me, (0.0, 0.0), body, 8000.0, base + np.array(ball),
                                   (0.0, 0.0), base + np.array(ob), ob_vel, obstacle_body=ob_body))
    batch = skill.decide_batch(DribbleBatch.of(states))
    changed = 0
    for i, s in enumerate(states):
        one = skill.decide(s)
        assert one == batch.command(i), i
        changed += one != off.decide(s)
    assert changed >= 3, changed
