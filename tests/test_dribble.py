"""The plan dribble skill: plan -> dash/turn/kick through the physics model."""
from __future__ import annotations

import math

import numpy as np
import pytest

import plans
from agent import physics
from agent.commands import Dash, Kick, Turn
from agent.physics import KIND_DASH, KIND_KICK, KIND_TURN, BallState, PlayerState
from agent.skills.dribble import DribbleBatch, DribbleParams, DribbleSkill, DribbleState


def constant_plan(body_deg=0.0, ball_deg=0.0, accel=1.0) -> plans.TrajectoryPlan:
    seed = plans.seed_plan()
    n = len(seed)
    return seed.with_values(np.full(n, accel), np.full(n, math.radians(body_deg)),
                            np.full(n, math.radians(ball_deg)))


def state_of(p: PlayerState, b: BallState, obstacle=(40.0, 0.0), ob_vel=(0.0, 0.0)) -> DribbleState:
    return DribbleState(tuple(p.pos), tuple(p.vel), float(p.body), float(p.stamina),
                        tuple(b.pos), tuple(b.vel), obstacle, ob_vel)


def wire_to_kind(cmd):
    """Back from the wire command (rounded as sent) to physics arguments."""
    if isinstance(cmd, Dash):
        return KIND_DASH, cmd.power, cmd.direction
    if isinstance(cmd, Turn):
        return KIND_TURN, cmd.moment, 0.0
    if isinstance(cmd, Kick):
        return KIND_KICK, cmd.power, cmd.direction
    raise AssertionError(cmd)


def play(skill, p, b, cycles, obstacle=(40.0, 0.0)):
    """Run the skill against the physics model (noise off); yields (cycle, cmd, p, b)."""
    for t in range(cycles):
        cmd = skill.decide(state_of(p, b, obstacle))
        k, a1, a2 = wire_to_kind(cmd)
        p, b = physics.apply_commands(p, b, k, a1, a2)
        yield t, cmd, p, b


def test_kick_puts_the_ball_where_the_skill_predicted():
    skill = DribbleSkill(constant_plan())
    p = PlayerState.create((-10.0, 0.0), (0.3, 0.0), 0.0)
    b = BallState.create((-9.4, 0.05), (0.0, 0.0))
    batch = DribbleBatch.of([state_of(p, b)])
    d = skill.decide_batch(batch)
    assert d.kind[0] == KIND_KICK            # at the feet, free space: kick ahead
    cmd = d.command(0)
    k, a1, a2 = wire_to_kind(cmd)
    p1, b1 = physics.apply_commands(p, b, k, a1, a2)
    np.testing.assert_allclose(b1.pos, d.next_ball_pos[0], atol=0.01)
    # and the dribbler meets it n cycles later by dashing as the plan says, at catch distance
    n = d.kick_cycles[0]
    assert n >= 2
    for _ in range(n - 1):
        p1, b1 = physics.apply_commands(p1, b1, KIND_DASH, 100.0, 0.0)
    assert np.hypot(*(b1.pos - p1.pos)) == pytest.approx(skill.params.catch_distance, abs=0.1)


def test_plan_says_body_30_deg_skill_turns_then_dashes():
    skill = DribbleSkill(constant_plan(body_deg=30.0))
    p = PlayerState.create((-10.0, 0.0), (0.0, 0.0), 0.0)
    b = BallState.create((-9.5, 0.0), (0.0, 0.0))
    cmds = [c for _, c, p, b in play(skill, p, b, 3)]
    assert isinstance(cmds[0], Turn) and math.degrees(cmds[0].moment) == pytest.approx(30.0, abs=1)
    assert not any(isinstance(c, Turn) for c in cmds[1:])
    assert any(isinstance(c, (Dash, Kick)) for c in cmds[1:])


def test_ball_under_control_over_40_cycles_and_dribbler_advances():
    skill = DribbleSkill()
    p = PlayerState.create((-30.0, 5.0), (0.0, 0.0), 0.0)
    b = BallState.create((-29.5, 5.0), (0.0, 0.0))
    far = (45.0, 0.0)                   # no obstacle near: far ahead, plan frame ~ field frame
    kickable_gaps, dashes = [], 0
    for t, cmd, p, b in play(skill, p, b, 40, obstacle=far):
        d = np.hypot(*(b.pos - p.pos))
        assert d < 3.5, f"cycle {t}: ball {d:.2f} m away"
        kickable_gaps.append(d <= 1.085)
        dashes += isinstance(cmd, Dash)
    # kickable again at least every control_cycles + 1 cycles
    since = 0
    for k in kickable_gaps:
        since = 0 if k else since + 1
        assert since <= skill.params.control_cycles + 1
    assert p.pos[0] > -30.0 + 20.0          # 40 cycles: well over 0.5 m per cycle
    assert dashes >= 20                     # kick ahead, then dash


def test_single_and_batched_decisions_agree():
    skill = DribbleSkill()
    rng = np.random.default_rng(3)
    states = []
    for _ in range(40):
        me = rng.uniform([-40, -25], [40, 25])
        ball = me + rng.uniform(-1.0, 1.0, 2)
        ob = me + rng.uniform([-2, -6], [10, 6])
        states.append(DribbleState(me, rng.uniform(-0.3, 0.5, 2), rng.uniform(-3, 3), 8000.0,
                                   ball, rng.uniform(-0.5, 0.5, 2), ob, rng.uniform(-0.3, 0.3, 2)))
    batch = skill.decide_batch(DribbleBatch.of(states))
    for i, s in enumerate(states):
        assert skill.decide(s) == batch.command(i)


def test_plan_values_use_the_plan_frame():
    # obstacle straight ahead towards the goal: plan frame = field frame shifted
    skill = DribbleSkill(plans.seed_plan())
    st = DribbleState((-3.0, 1.0), (0, 0), 0.0, 8000.0, (-2.5, 1.0), (0, 0), (0.0, 0.0))
    pv = skill.plan_values(DribbleBatch.of([st]))
    want = plans.seed_plan().query_one(-3.0, 1.0)
    assert (pv.accel[0], pv.body_dir[0], pv.ball_dir[0]) == pytest.approx(want)


def test_turn_neck_looks_at_the_obstacle_with_the_ball_in_the_close_view():
    """The ball at the feet is seen within visible_distance whatever the head does: the head
    goes to the obstacle (its body and velocity come only from the view cone)."""
    skill = DribbleSkill()
    st = DribbleState((0, 0), (0, 0), 0.0, 8000.0, (0.5, 0.0), (0, 0), (3.0, 3.0), neck_angle=0.0)
    neck = skill.turn_neck(st)
    assert math.degrees(neck.angle) == pytest.approx(45.0, abs=1.0)
    assert neck.to_wire().startswith("(turn_neck ")
    behind = DribbleState((0, 0), (0, 0), 0.0, 8000.0, (0.5, 0.0), (0, 0), (-3.0, 0.5),
                          neck_angle=0.3)           # the neck stops at maxneckang (90 deg)
    assert math.degrees(skill.turn_neck(behind).angle + 0.3) == pytest.approx(90.0, abs=1.0)


def test_turn_neck_keeps_ball_and_obstacle_in_the_cone_or_the_ball_first():
    skill = DribbleSkill()
    far = DribbleState((0, 0), (0, 0), 0.0, 8000.0, (5.0, 0.0), (0, 0), (6.0, 2.0))
    mid = math.degrees(0.5 * math.atan2(2.0, 6.0))
    assert math.degrees(skill.turn_neck(far).angle) == pytest.approx(mid, abs=1.0)
    apart = DribbleState((0, 0), (0, 0), 0.0, 8000.0, (5.0, 0.0), (0, 0), (0.0, 6.0))
    assert math.degrees(skill.turn_neck(apart).angle) == pytest.approx(0.0, abs=1.0)
    wide = skill.turn_neck(apart, view_width=math.radians(120))    # both fit a normal view
    assert math.degrees(wide.angle) == pytest.approx(45.0, abs=1.0)


def test_turn_neck_aims_from_the_body_this_cycles_turn_leaves():
    """The neck is relative to the body and the server turns the body in the same cycle
    (`Player::turn` sets the body at once): after a Turn the neck is aimed from the turned body
    (moment / (1 + inertia_moment x speed)), so that the face still points at the obstacle."""
    from agent import physics
    from agent.commands import Dash, Turn
    skill = DribbleSkill()
    st = DribbleState((0, 0), (0.2, 0.0), 0.0, 8000.0, (0.6, 0.0), (0, 0), (3.0, 3.0),
                      neck_angle=0.0)
    want = math.atan2(3.0, 3.0 - 0.2)                 # the obstacle from the next position
    turn = Turn(math.radians(60))
    turned = float(physics.turn_angle(turn.moment, 0.2, skill.server, skill.player_type))
    assert math.radians(20) < turned < math.radians(60)    # slowed by the speed, but a turn
    neck = skill.turn_neck(st, body=turn).angle
    assert turned + neck == pytest.approx(want, abs=math.radians(1))      # the face after both
    assert skill.turn_neck(st, body=Dash(100.0)).angle == pytest.approx(skill.turn_neck(st).angle)
    assert skill.turn_neck(st).angle == pytest.approx(want, abs=math.radians(1))


def test_params_validated():
    with pytest.raises(ValueError, match="control_cycles"):
        DribbleParams(control_cycles=0)
    with pytest.raises(ValueError, match="method"):
        DribbleParams(method="nearest")


def test_wire_forms_match_the_transcripts():
    # forms the real server accepted in ../shared/rcss-transcripts/player_A.txt
    assert Dash(80, 0).to_wire() == "(dash 80 0)"
    assert Dash(100, math.radians(-30)).to_wire() == "(dash 100 -30)"
    assert Turn(math.radians(60)).to_wire() == "(turn 60)"
    assert Kick(100, math.radians(30)).to_wire() == "(kick 100 30)"
    assert Kick(40, 0).to_wire() == "(kick 40 0)"
    assert Kick(63.456, math.radians(-20.004)).to_wire() == "(kick 63.46 -20)"
