"""The tackle counter (agent.skills.duel.counter): when a tackle is expected, the kick chosen
for both of its outcomes, checked on agent.physics (the server's rules: the two pushes add up,
capped; the tackler frozen either way)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent import physics
from agent.commands import Kick
from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP
from agent.physics import KIND_KICK, KIND_NONE, BallState, PlayerState
from agent.skills.dribble import DribbleBatch, DribbleParams, DribbleSkill, DribbleState
from agent.skills.duel import DuelParams, DuelPlanner
from agent.skills.duel.tackle_push import (PUSH_MODELS, PUSH_OUT_OF_REACH, PUSH_TOWARDS_GOAL,
                                          chaser_push, helios_push)


def a(*v):
    return np.array(v, float)


@pytest.fixture(scope="module")
def planner():
    return DuelPlanner(DuelParams(), SP, PT)


# the dribbler at the origin facing +x, the ball at its feet; the defender 1.9 m ahead facing
# it, still closing in: the ball 1.4 m in front of the defender (p ~ 0.88), out of its kickable
# area: it tackles this cycle
ME, BALL = (0.0, 0.0), (0.5, 0.05)
DEF, DEF_VEL, DEF_BODY = (1.9, 0.1), (-0.3, 0.0), math.pi


def defender(planner, pos=DEF, vel=DEF_VEL, body=DEF_BODY, frozen=0):
    return planner._defender(a(pos[0]), a(pos[1]), a(vel[0]), a(vel[1]), a(body),
                             frozen=np.array([frozen]))


def test_a_tackle_is_expected_where_the_defender_tackles_at_p_half(planner):
    expected, p = planner.tackle_expected(a(BALL[0]), a(BALL[1]), defender(planner))
    ball = BallState.create(np.array([BALL]), np.zeros((1, 2)))
    de = PlayerState.create(np.array([DEF]), np.array([DEF_VEL]), np.array([DEF_BODY]),
                            sp=SP, ptype=PT)
    assert expected[0] and p[0] == pytest.approx(float(physics.tackle_probability(de, ball, SP)[0]))
    # behind it (no back tackle), frozen after its tackle, the ball in its kickable area
    # (it kicks), or at p < 0.5 (1.85 m ahead): none
    assert not planner.tackle_expected(a(BALL[0]), a(BALL[1]),
                                       defender(planner, body=0.0))[0][0]
    assert not planner.tackle_expected(a(BALL[0]), a(BALL[1]), defender(planner, frozen=5))[0][0]
    assert not planner.tackle_expected(a(1.2), a(0.1), defender(planner))[0][0]
    assert not planner.tackle_expected(a(0.05), a(0.1), defender(planner))[0][0]


def test_the_expected_push_is_the_servers_tackle_towards_minus_x(planner):
    de = PlayerState.create(np.array([DEF]), np.array([DEF_VEL]), np.array([2.6]), sp=SP, ptype=PT)
    ball = BallState.create(np.array([BALL]), np.zeros((1, 2)))
    direction = np.clip(physics.normalize_angle(math.pi - 2.6), -math.pi / 2, math.pi / 2)
    want = physics.tackle_accel(de, ball, direction, SP, PT)[0]
    got = chaser_push(a(DEF[0]), a(DEF[1]), a(2.6), a(BALL[0]), a(BALL[1]), SP, PT)
    assert np.allclose([got[0][0], got[1][0]], want)


def _play(me, ball, de, kick, touched):
    """One cycle on agent.physics: our kick (power, direction) or none, the defender's tackle
    (touching or not), then 10 cycles with the defender frozen and the dribbler standing.
    Returns the ball's positions (11, 2) and the defender's (11, 2)."""
    kind = np.array([KIND_NONE if kick is None else KIND_KICK])
    p1, p2 = ((np.zeros(1), np.zeros(1)) if kick is None
              else (np.array([kick[0]]), np.array([kick[1]])))
    me2, m_acc, b_acc = physics.command_effects(me, ball, kind, p1, p2, SP, PT)
    if touched:
        direction = np.clip(physics.normalize_angle(math.pi - de.body), -math.pi / 2, math.pi / 2)
        b_acc = b_acc + physics.tackle_accel(de, ball, direction, SP, PT)
    balls, des = [ball.pos[0]], [de.pos[0]]
    zero = np.zeros((1, 2))
    (me2, de2), ball2 = physics.step_players([me2, de], [PT, PT], ball, [m_acc, zero], b_acc, SP)
    balls.append(ball2.pos[0]); des.append(de2.pos[0])
    for _ in range(9):
        (me2, de2), ball2 = physics.step_players([me2, de2], [PT, PT], ball2, [zero, zero],
                                                 zero, SP)
        balls.append(ball2.pos[0]); des.append(de2.pos[0])
    return np.array(balls), np.array(des)


def test_the_counter_kick_keeps_the_ball_whether_the_tackle_touches_or_not(planner):
    """Without a kick a touching tackle sends the ball ~2.6 m/cycle back past the dribbler;
    the counter kick takes most of that push off, and when the tackle misses its ball stays
    out of the frozen defender's kickable area."""
    rate = float(physics.kick_power_rate(
        PlayerState.create(np.array([ME]), np.zeros((1, 2)), np.zeros(1), sp=SP, ptype=PT),
        BallState.create(np.array([BALL]), np.zeros((1, 2))), SP, PT)[0])
    d = defender(planner)
    power, direction, kick, ev_kick, ev_none = planner.counter(
        a(ME[0]), a(ME[1]), a(0.0), a(0.0), a(0.0), a(BALL[0]), a(BALL[1]), a(0.0), a(0.0),
        a(rate), d)
    assert kick[0] and ev_kick[0] > ev_none[0] + 0.2
    me = PlayerState.create(np.array([ME]), np.zeros((1, 2)), np.zeros(1), sp=SP, ptype=PT)
    ball = BallState.create(np.array([BALL]), np.zeros((1, 2)))
    de = PlayerState.create(np.array([DEF]), np.array([DEF_VEL]), np.array([DEF_BODY]),
                            sp=SP, ptype=PT)
    area = PT.kickable_area(SP)
    pushed, _ = _play(me, ball, de, None, touched=True)
    countered, _ = _play(me, ball, de, (power[0], direction[0]), touched=True)
    step_pushed = np.hypot(*(pushed[1] - pushed[0]))
    step_countered = np.hypot(*(countered[1] - countered[0]))
    assert step_pushed > 2.0 and step_countered < 0.5 * step_pushed
    missed, des = _play(me, ball, de, (power[0], direction[0]), touched=False)
    assert (np.hypot(*(missed - des).T)[1:] > area).all()


def test_the_skill_sends_the_counter_in_the_tackle_cycle_and_not_without_it():
    s = DribbleState(ME, (0.0, 0.0), 0.0, 8000.0, BALL, (0.0, 0.0), DEF, DEF_VEL,
                     obstacle_body=DEF_BODY)
    skill = DribbleSkill()
    off = DribbleSkill(params=DribbleParams(duel=DuelParams(counter=False)))
    one = skill.decide(s)
    assert isinstance(one, Kick) and one != off.decide(s)
    assert skill.decide_batch(DribbleBatch.of([s])).command(0) == one
    # the defender frozen after its tackle: no tackle to counter, the courses decide
    frozen = DribbleState(ME, (0.0, 0.0), 0.0, 8000.0, BALL, (0.0, 0.0), DEF, DEF_VEL,
                          obstacle_body=DEF_BODY, obstacle_frozen=8)
    assert skill.decide(frozen) == off.decide(frozen)


def test_counter_params_are_checked():
    with pytest.raises(ValueError, match="counter_directions"):
        DuelParams(counter_directions=0)
    for bad in (-0.1, 1.5, float("nan")):
        with pytest.raises(ValueError, match="counter_w_touched"):
            DuelParams(counter_w_touched=bad)


def _tackle_states(rng, n):
    """The ball at the dribbler's feet, the defender 1.3-2 m from it facing it (p >= 0.5)."""
    me = np.zeros((n, 2))
    body = rng.uniform(-0.5, 0.5, n)
    ball = 0.5 * np.stack([np.cos(body + rng.uniform(-1, 1, n)),
                           np.sin(body + rng.uniform(-1, 1, n))], axis=1)
    r, side = rng.uniform(1.3, 1.75, n), rng.uniform(-0.6, 0.6, n)
    de = ball + np.stack([r * np.cos(body + side), r * np.sin(body + side)], axis=1)
    de_body = np.arctan2(ball[:, 1] - de[:, 1], ball[:, 0] - de[:, 0])
    return me, body, ball, de, de_body


def test_the_touched_outcome_counts_counter_w_touched_of_the_missed_one():
    """The counter kick maximises (1 - p) * missed + w * p * touched over its candidates; a
    smaller w never picks a kick worse for the missed tackle (the clean dribble), and 0.5 (the
    default) picks other kicks than 1.0 in some states."""
    rng = np.random.default_rng(3)
    me, body, ball, de, de_body = _tackle_states(rng, 60)
    n = len(body)
    z = np.zeros(n)
    rate = physics.kick_power_rate(PlayerState.create(me, body=body), BallState.create(ball),
                                   SP, PT)
    picks, miss_of_pick = {}, {}
    for w in (1.0, 0.5, 0.0):
        pl = DuelPlanner(DuelParams(counter_w_touched=w), SP, PT)
        d = pl._defender(de[:, 0], de[:, 1], z, z, de_body)
        args = (me[:, 0], me[:, 1], z, z, body, ball[:, 0], ball[:, 1], z, z, rate, d)
        assert pl.tackle_expected(ball[:, 0], ball[:, 1], d)[0].all()
        missed, touched, p, power, direction = pl.counter_outcomes(*args)
        got_power, got_dir, use, ev_best, ev_none = pl.counter(*args)
        ev = (1 - p)[:, None] * missed + w * p[:, None] * touched
        best = ev[:, 1:].argmax(axis=1) + 1
        rows = np.arange(n)
        assert np.allclose(ev_best, ev[rows, best]) and np.allclose(ev_none, ev[:, 0])
        assert np.allclose(got_power, power[best - 1])
        assert np.allclose(np.cos(got_dir + body - direction[best - 1]), 1.0)
        assert (use == (ev[rows, best] > ev[:, 0])).all()
        picks[w], miss_of_pick[w] = best, missed[rows, best]
    assert (miss_of_pick[0.5] >= miss_of_pick[1.0] - 1e-12).all()
    assert (miss_of_pick[0.0] >= miss_of_pick[0.5] - 1e-12).all()
    assert (picks[0.5] != picks[1.0]).sum() >= 3
    assert DuelParams().counter_w_touched == 0.5


def _counter_args(pl, me, body, ball, de, de_body):
    z = np.zeros(len(body))
    rate = physics.kick_power_rate(PlayerState.create(me, body=body), BallState.create(ball),
                                   SP, PT)
    d = pl._defender(de[:, 0], de[:, 1], z, z, de_body)
    return (me[:, 0], me[:, 1], z, z, body, ball[:, 0], ball[:, 1], z, z, rate, d), rate


def test_a_counter_kick_whose_ball_would_roll_out_of_the_field_is_lost():
    """By the touch line (the dribbler 2.5 m from it, facing along it, the defender tackling):
    every candidate kick whose ball, untouched, leaves the field less counter_field_margin
    within the horizon is worth nothing when the tackle misses, even where the dribbler's reach
    would meet it in time; without the check (a margin far outside) some of them were kept."""
    y0 = SP.pitch_half_width - 2.5
    me, body = np.array([[0.0, y0]]), np.zeros(1)
    ball = np.array([[0.5, y0 + 0.05]])
    de = np.array([[1.9, y0 + 0.1]])
    de_body = np.array([math.pi])
    pl = DuelPlanner(DuelParams(), SP, PT)
    args, rate = _counter_args(pl, me, body, ball, de, de_body)
    assert pl.tackle_expected(ball[:, 0], ball[:, 1], args[-1])[0][0]
    missed, _, _, power, direction = pl.counter_outcomes(*args)
    acc = power * rate[0]
    cap = np.minimum(1.0, SP.ball_accel_max / np.maximum(acc, 1e-9))
    v = acc * cap
    v = np.minimum(v, SP.ball_speed_max)
    g = pl.counter_sum
    qy = ball[0, 1] + (v * np.sin(direction))[:, None] * g[None, :]
    qx = ball[0, 0] + (v * np.cos(direction))[:, None] * g[None, :]
    m = DuelParams().counter_field_margin
    rolls_out = ((np.abs(qy) > SP.pitch_half_width - m) |
                 (np.abs(qx) > SP.pitch_half_length - m)).any(axis=1)
    assert rolls_out.sum() >= 10 and (~rolls_out).sum() >= 10
    assert (missed[0, 1:][rolls_out] == 0.0).all()
    assert (missed[0, 1:][~rolls_out] > 0.0).any()
    loose = DuelPlanner(DuelParams(counter_field_margin=-50.0), SP, PT)
    missed_loose = loose.counter_outcomes(*_counter_args(loose, me, body, ball, de, de_body)[0])[0]
    assert (missed_loose[0, 1:][rolls_out] > 0.0).any()


def test_a_counter_ball_reached_only_at_the_horizons_end_is_lost():
    """counter_late: the dribbler must control the ball that many cycles before the horizon
    ends; with it 0 more candidates count (a superset), in some states strictly more."""
    rng = np.random.default_rng(11)
    me, body, ball, de, de_body = _tackle_states(rng, 60)
    kept = {}
    for late in (0, 3):
        pl = DuelPlanner(DuelParams(counter_late=late), SP, PT)
        missed, touched, *_ = pl.counter_outcomes(*_counter_args(pl, me, body, ball, de, de_body)[0])
        kept[late] = np.concatenate([missed, touched], axis=1) > 0.0
    assert (kept[0] | ~kept[3]).all()              # late 3 keeps nothing late 0 drops
    assert (kept[0] & ~kept[3]).sum() >= 5
    assert DuelParams().counter_late == 3


def _pushes(rows, model):
    """The push model's direction error (deg) on recorded pushes (tests/data/tackle_pushes.json)."""
    from agent.skills.duel.tackle_push import tackle_push
    col = lambda k, i: np.array([r[k][i] for r in rows], float)       # noqa: E731
    px, py = tackle_push(np.full(len(rows), model), col("defender", 0), col("defender", 1),
                         col("defender", 2), col("ball", 0), col("ball", 1), col("ball", 2),
                         col("ball", 3), col("dribbler", 0), col("dribbler", 1),
                         col("dribbler", 2), col("dribbler", 3), SP, PT, PT)
    seen = np.arctan2(col("push", 1), col("push", 0))
    return np.degrees(np.abs(physics.normalize_angle(np.arctan2(py, px) - seen)))


def test_each_push_model_gives_the_direction_its_defender_pushes_the_ball_on_the_server():
    """On pushes of the ball by real tackles (rcssserver 19; HELIOS base's, 62, mostly fouls,
    and the chaser's, 60), each rule gives its own defender's push direction within 20 deg in
    most cases and the other's in few: the counter can tell them apart and answer each."""
    import json
    from pathlib import Path
    data = json.loads((Path(__file__).parent / "data" / "tackle_pushes.json").read_text())
    helios, chaser = data["helios"], data["chaser"]
    assert len(helios) >= 60 and len(chaser) >= 60
    assert (_pushes(helios, PUSH_OUT_OF_REACH) < 20).mean() >= 0.75      # measured 0.81
    assert (_pushes(helios, PUSH_TOWARDS_GOAL) < 20).mean() <= 0.25      # 0.11
    assert (_pushes(chaser, PUSH_TOWARDS_GOAL) < 20).mean() >= 0.9       # 0.98
    assert (_pushes(chaser, PUSH_OUT_OF_REACH) < 20).mean() <= 0.25      # 0.10


def test_helios_rule_sends_the_ball_back_towards_the_nearer_touchline():
    """HELIOS base's tackle, facing us 1.9 m ahead: the ball back past us and off to the
    nearer touchline (out of our reach), where the chaser's goes straight back (-x)."""
    for y0, side in ((20.0, 1.0), (-20.0, -1.0)):
        one = [a(v) for v in (DEF[0], y0 + DEF[1], math.pi, BALL[0], y0 + BALL[1], 0.0, 0.0,
                              0.0, y0, 0.0, 0.0)]
        hx, hy = helios_push(*one, SP, PT)
        cx, cy = chaser_push(*one[:5], SP, PT)
        assert hx[0] < -1.0 and side * hy[0] > 0.5
        assert cx[0] < -2.0 and abs(cy[0]) < 1e-9


def test_the_counter_plays_the_touched_outcome_by_the_opponents_push_rule():
    """The touched outcome: our kick plus the defender's push by its rule (the tackler frozen
    for tackle_cycles - 1 cycles after it either way); the missed outcome is the same for
    both. 4 m from the touchline, with HELIOS base's push coming: the kick chosen for the
    chaser's rule sends the ball, with that push, out over the touchline; the kick chosen for
    HELIOS base's rule keeps it in the field."""
    y0 = SP.pitch_half_width - 4.0
    me, body = np.array([[0.0, y0]]), np.zeros(1)
    ball = np.array([[BALL[0], y0 + BALL[1]]])
    de = np.array([[DEF[0], y0 + DEF[1]]])
    pl = DuelPlanner(DuelParams(), SP, PT)
    args, rate = _counter_args(pl, me, body, ball, de, np.array([math.pi]))
    d = args[-1]
    t = np.arange(1, len(pl.counter_sum) + 1)
    col = lambda v: np.asarray(v, float)[:, None]                     # noqa: E731
    phi = np.repeat(pl.counter_dirs, len(pl.params.counter_powers))
    acc = np.tile(np.asarray(pl.params.counter_powers), len(pl.counter_dirs)) * SP.maxpower * rate[0]
    kx = np.concatenate([[0.0], acc * np.cos(phi)])[None, :]
    ky = np.concatenate([[0.0], acc * np.sin(phi)])[None, :]
    me_at = pl._at(pl._defender(me[:, 0], me[:, 1], np.zeros(1), np.zeros(1), body), t, 3)
    frozen = d._replace(frozen=np.full(1, SP.tackle_cycles - 1, np.int64))
    one = [a(v) for v in (de[0, 0], de[0, 1], math.pi, ball[0, 0], ball[0, 1], 0.0, 0.0,
                          me[0, 0], me[0, 1], 0.0, 0.0)]
    pushes = {PUSH_TOWARDS_GOAL: chaser_push(*one[:5], SP, PT),
              PUSH_OUT_OF_REACH: helios_push(*one, SP, PT)}
    missed = {}
    for model, (px, py) in pushes.items():
        want = pl._counter_value(col(ball[:, 0]), col(ball[:, 1]), col([0.0]), col([0.0]),
                                 kx + px[0], ky + py[0], frozen, pl._at(frozen, t, 3), me_at)
        missed[model], touched, *_ = pl.counter_outcomes(*args, np.array([model]))
        assert np.allclose(touched, want)
    assert np.allclose(missed[PUSH_TOWARDS_GOAL], missed[PUSH_OUT_OF_REACH])
    hx, hy = pushes[PUSH_OUT_OF_REACH]
    end_y = {}
    for model in PUSH_MODELS:
        power, direction, kick, _, _ = pl.counter(*args, None, np.array([model]))
        assert kick[0]
        k = physics.kick_accel(PlayerState.create(me, body=body), BallState.create(ball),
                               power, direction, SP, PT)[0]
        v = np.array([k[0] + hx[0], k[1] + hy[0]])
        v *= min(1.0, SP.ball_accel_max / np.hypot(*v))
        end_y[model] = ball[0, 1] + v[1] / (1.0 - SP.ball_decay)     # where it stops rolling
    assert end_y[PUSH_TOWARDS_GOAL] > SP.pitch_half_width
    assert end_y[PUSH_OUT_OF_REACH] < SP.pitch_half_width - 5.0
