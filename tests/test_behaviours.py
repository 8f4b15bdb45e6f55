"""Behaviours by play mode, on a world model fed with hand-made facts."""
from __future__ import annotations

import math

import pytest

from agent.behaviours import FORMATION, Brain, ball_owner_is_us
from agent.commands import Catch, Kick, Move, Tackle
from agent.skills.dribble import DribbleSkill
from agent.world import ObjectState, WorldModel


def world(mode="play_on", side="l", unum=7, me=(0.0, 0.0), body=0.0, ball=(5.0, 0.0),
          ball_vel=(0.0, 0.0), players=()):
    w = WorldModel("Us")
    w.side, w.unum, w.play_mode = side, unum, mode
    w.me.x, w.me.y, w.me.body = me[0], me[1], body
    w.me.pos_time = 0
    w.ball = ObjectState(ball[0], ball[1], ball_vel[0], ball_vel[1], seen_time=0)
    w.players = list(players)
    return w


def body_of(brain, w):
    return brain.decide(w)[0]


def test_before_kick_off_moves_to_formation_once_then_faces_ball():
    b = Brain(DribbleSkill())
    w = world(mode="before_kick_off", unum=7)
    cmd = body_of(b, w)
    assert isinstance(cmd, Move) and (cmd.x, cmd.y) == FORMATION[7]
    w.me.x, w.me.y = FORMATION[7]
    assert not isinstance(body_of(b, w), Move)


def test_kickable_in_range_shoots_far_from_goal_dribbles():
    b = Brain(DribbleSkill())
    cmd = body_of(b, world(me=(40.0, 0.0), ball=(40.6, 0.0)))
    assert isinstance(cmd, Kick) and cmd.power == 100 and b.last_action == "shoot"
    opp = ObjectState(5.0, 0.0, side="their", unum=3)
    body_of(b, world(me=(-10.0, 0.0), ball=(-9.4, 0.0), players=[opp]))
    assert b.last_action == "dribble"


def test_not_kickable_first_to_ball_intercepts_else_holds():
    b = Brain(DribbleSkill())
    body_of(b, world(me=(0.0, 0.0), ball=(6.0, 0.0)))
    assert b.last_action == "intercept"
    mate = ObjectState(5.5, 0.0, side="our", unum=8)
    body_of(b, world(me=(0.0, 0.0), ball=(6.0, 0.0), players=[mate]))
    assert b.last_action == "hold"


def test_their_free_kick_keeps_away_and_fault_modes_swap_the_owner():
    w = world(mode="free_kick_r")
    assert ball_owner_is_us(w) is False
    assert ball_owner_is_us(world(mode="offside_r")) is True     # their offside: our free kick
    assert ball_owner_is_us(world(mode="kick_in_l")) is True
    b = Brain(DribbleSkill())
    body_of(b, world(mode="free_kick_r", me=(3.0, 0.0), ball=(5.0, 0.0)))
    assert b.last_action == "hold"


def test_goalie_catches_in_its_area_and_tackle_when_opponent_has_ball():
    g = Brain(DribbleSkill(), goalie=True)
    cmd = body_of(g, world(unum=1, me=(-50.0, 0.0), ball=(-49.2, 0.3)))
    assert isinstance(cmd, Catch)
    b = Brain(DribbleSkill())
    opp = ObjectState(1.6, 0.0, side="their", unum=9)
    cmd = body_of(b, world(me=(0.0, 0.0), ball=(1.0, 0.0), players=[opp]))
    # ball 1 m ahead of us but kickable by us too: we kick, not tackle
    assert not isinstance(cmd, Tackle)
    cmd = body_of(b, world(me=(0.0, 0.0), ball=(1.3, 0.0), players=[opp]))
    assert isinstance(cmd, Tackle) and b.last_action == "tackle"


def test_chasing_the_ball_in_a_duel_keeps_the_narrow_view_and_the_opponent_in_it():
    """Intercepting with an opponent within duel_reach of the ball: narrow view, the neck
    towards the opponent (the ball near enough to be seen anyway); with none near, the
    normal view and the ball."""
    from agent.commands import ChangeView, TurnNeck
    b = Brain(DribbleSkill())
    opp = ObjectState(2.0, 2.0, side="their", unum=3)
    w = world(me=(0.0, 0.0), ball=(1.8, 0.0), players=[opp])
    w.sense = object()                       # a sense_body has come: view changes are sent
    out = b.decide(w)
    assert b.last_action == "intercept"
    assert ChangeView("narrow") in out
    neck = next(c for c in out if isinstance(c, TurnNeck))
    assert neck.angle == pytest.approx(math.atan2(2.0, 2.0), abs=0.02)
    alone = world(me=(0.0, 0.0), ball=(1.8, 0.0))
    alone.sense, alone.me.view_width = object(), "narrow"
    out = b.decide(alone)
    assert b.last_action == "intercept" and ChangeView("normal") in out
    neck = next(c for c in out if isinstance(c, TurnNeck))
    assert neck.angle == pytest.approx(0.0, abs=0.02)


def test_an_opponent_unseen_for_some_cycles_counts_as_near_as_it_may_have_run():
    """Chasing the ball with an opponent 9 m from it: no duel when it was just seen (the
    normal view, the neck on the ball); seen 4 cycles ago it may have run 4.2 m since (within
    duel_reach 6 m): a duel, the neck turned to look for it in the normal view's wider cone."""
    from agent.commands import ChangeView, TurnNeck
    b = Brain(DribbleSkill())
    opp = ObjectState(-7.0, -5.0, side="their", unum=3, seen_time=10)
    w = world(me=(0.0, 0.0), ball=(1.8, 0.0), players=[opp])
    w.time, w.ball.seen_time = 10, 10
    w.sense, w.me.view_width = object(), "normal"
    out = b.decide(w)
    assert b.last_action == "intercept" and not any(isinstance(c, ChangeView) for c in out)
    assert next(c for c in out if isinstance(c, TurnNeck)).angle == pytest.approx(0.0, abs=0.02)
    w.time, w.ball.seen_time = 14, 14
    out = b.decide(w)
    assert b.last_action == "intercept" and b._chasing_in_duel
    assert not any(isinstance(c, ChangeView) for c in out)     # the normal view's wide cone
    neck = next(c for c in out if isinstance(c, TurnNeck))
    assert neck.angle < -math.radians(60)        # towards the opponent behind-right


def test_the_neck_is_aimed_from_the_body_the_cycles_turn_leaves():
    """Chasing a ball off to the side, the Brain turns its body and aims the neck from the
    turned body (the server turns the body at once and the neck is relative to it): the face
    after both commands points at the ball."""
    from agent import physics
    from agent.commands import Turn, TurnNeck
    b = Brain(DribbleSkill())
    w = world(me=(0.0, 0.0), body=0.0, ball=(2.0, 4.0))
    cmds = b.decide(w)
    turn = cmds[0]
    assert b.last_action == "intercept" and isinstance(turn, Turn)
    neck, = [c for c in cmds if isinstance(c, TurnNeck)]
    turned = float(physics.turn_angle(turn.moment, 0.0, w.server_params, w.player_type))
    face = w.me.body + turned + w.me.neck + neck.angle
    assert face == pytest.approx(math.atan2(4.0, 2.0), abs=math.radians(1))


@pytest.mark.parametrize("neck", [0.5, -0.5])
def test_a_ball_whose_estimate_says_nothing_is_searched_for_with_body_and_neck(neck):
    """A ball estimate of no confidence (missing from a see that should have shown it) is
    no direction: the body turns to search and the neck sweeps as with no ball at all,
    instead of looking at where the ball was thought to be."""
    from agent.commands import Turn, TurnNeck

    def commands(ball_conf):
        w = world(me=(0.0, 0.0), body=0.0, ball=(0.5, 0.3))
        w.me.neck = neck
        if ball_conf is None:
            w.ball = None
        else:
            w.ball.conf = ball_conf
        b = Brain(DribbleSkill())
        cmds = b.decide(w)
        turn_neck, = [c for c in cmds if isinstance(c, TurnNeck)]
        return b.last_action, cmds[0], turn_neck.angle

    action, body, lost_neck = commands(0.0)
    assert action == "search" and isinstance(body, Turn)
    assert commands(None) == (action, body, lost_neck)
    assert commands(1.0)[0] != "search"
