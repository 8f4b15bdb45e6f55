"""The world model from fullstate (agent.world.fullstate), on messages captured from a real
rcssserver 19.0.0 (tests/data/fullstate_v19.txt)."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from agent.skills.dribble import DribbleSkill

from agent.protocol.parser import parse
from agent.world import WorldModel

DATA = Path(__file__).parent / "data" / "fullstate_v19.txt"


def _captured(receiver: str) -> list[str]:
    """The fullstate lines sent to ``receiver`` (a '# to ...' header) in capture order."""
    out, to = [], None
    for line in DATA.read_text().splitlines():
        if line.startswith("# to "):
            to = line[5:].strip()
        elif line.startswith("(fullstate") and to == receiver:
            out.append(line)
    return out


def _world(side: str, unum: int, team: str, **kw) -> WorldModel:
    w = WorldModel(team, **kw)
    w.update(parse(f"(init {side} {unum} before_kick_off)"))
    return w


def test_left_player_takes_the_exact_state():
    w = _world("l", 1, "Dribblers")
    w.update(parse("(sense_body 2 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) "
                   "(head_angle 0) (kick 1) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) "
                   "(move 0) (change_view 0) (change_focus 0) (arm (movable 0) (expires 0) "
                   "(target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) "
                   "(count 0)) (collision none) (foul  (charged 0) (card none)) "
                   "(focus_point 0 0))"))
    w.update(parse(_captured("Dribblers 1 (l)")[1]))        # cycle 2: after its kick
    assert w.fullstate_time == 2
    assert (w.me.x, w.me.y) == (8.6, 4.3)
    assert w.me.body == pytest.approx(math.radians(30))
    assert w.me.pos_err == 0.0 and w.me.pos_time == 2
    assert (w.ball.x, w.ball.y, w.ball.vx, w.ball.vy) == (8.34426, 3.8938, -1.08682, -0.757573)
    assert w.ball.seen_time == 2 and w.ball.vel_time == 2
    their = sorted((p for p in w.players if p.side == "their"), key=lambda p: p.unum)
    assert [p.unum for p in their] == [1, 2] and their[0].goalie and not their[1].goalie
    assert (their[1].x, their[1].y) == (10.0, 5.0)
    assert their[1].body == pytest.approx(math.radians(-150))
    # the tackle marker: commanded the cycle before its first 't'
    assert their[1].tackling and their[1].tackle_since == 1
    assert not any(p.side == "our" and p.unum == 1 for p in w.players)   # not ourselves


def test_a_tackle_keeps_its_start_over_later_fullstates():
    w = _world("l", 1, "Dribblers")
    lines = _captured("Dribblers 1 (l)")
    for line in lines[1:]:
        w.update(parse(line))
    p = next(p for p in w.players if p.unum == 2)
    assert p.tackling and p.tackle_since == 1


def test_right_player_mirrors_into_its_own_frame():
    w = _world("r", 2, "Defenders")
    w.update(parse(_captured("Defenders 2 (r)")[0]))        # cycle 1
    assert (w.me.x, w.me.y) == (-10.0, -5.0)
    assert w.me.body == pytest.approx(math.radians(30))          # -150 + 180
    assert (w.ball.x, w.ball.y) == (-9.50045, -4.69973)
    assert (w.ball.vx, w.ball.vy) == (-0.282422, -0.0937488)
    dribbler = next(p for p in w.players if p.side == "their")
    assert (dribbler.x, dribbler.y, dribbler.unum) == (-8.6, -4.3, 1)
    assert dribbler.body == pytest.approx(math.radians(-150))    # 30 + 180
    goalie = next(p for p in w.players if p.side == "our")
    assert goalie.goalie and (goalie.x, goalie.y) == (-50.0, 0.0)


def test_the_same_cycles_see_changes_nothing():
    w = _world("l", 1, "Dribblers")
    w.update(parse(_captured("Dribblers 1 (l)")[0]))        # cycle 1
    # a see of cycle 1 with the ball somewhere else and flags that would re-localize
    w.update(parse("(see 1 ((f c) 20 -30) ((b) 1 0 0 0) ((p \"Defenders\" 2) 3 0))"))
    assert w.see_time == 1
    assert (w.me.x, w.me.y) == (8.6, 4.3)
    assert (w.ball.x, w.ball.y) == (9.50045, 4.69973)
    assert sorted((p.x, p.y) for p in w.players) == [(10.0, 5.0), (50.0, 0.0)]


def test_use_fullstate_false_ignores_it():
    w = _world("l", 1, "Dribblers", use_fullstate=False)
    w.update(parse(_captured("Dribblers 1 (l)")[0]))
    assert w.fullstate_time is None and w.ball is None and w.players == []
    assert w.me.pos_time is None


pytest_plugins = ["realserver"]


@pytest.mark.realserver
def test_a_player_on_a_server_sending_fullstate_plays_on_it(real_server_factory):
    """End to end on rcssserver 19 with server::fullstate_l=true: the left player's world
    model takes the fullstate (exact position: its move before kick-off, error 0)."""
    import time
    from agent.behaviours import FORMATION
    from agent.player import PlayerThread
    srv = real_server_factory(synch_mode=False, coach=False,
                              extra_args=["server::fullstate_l=true"])
    p = PlayerThread("Dribblers", srv.port, srv.host)
    try:
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and (
                p.world.fullstate_time is None or
                math.hypot(p.world.me.x - FORMATION[1][0], p.world.me.y - FORMATION[1][1]) > 1e-6):
            time.sleep(0.05)
        w = p.world
        assert p.error is None
        assert w.fullstate_time is not None and w.me.pos_err == 0.0
        assert (w.me.x, w.me.y) == pytest.approx(FORMATION[1], abs=1e-6)   # exact, not seen
    finally:
        p.stop()


@pytest.mark.realserver
def test_the_trial_player_defender_keeps_its_own_vision(real_server_factory):
    """In real trials the server sends the defenders' side fullstate (for the chaser); our
    own player as the defender ignores it, our dribbler takes its side's when it is on."""
    from agent.behaviours import BrainParams
    from offline.real.sides import SERVER_ARGS, _Sides
    srv = real_server_factory(synch_mode=True, coach=True,
                              extra_args=[*SERVER_ARGS, "server::fullstate_l=true"])
    sides = _Sides(DribbleSkill(), srv.port, srv.coach_port, srv.host, "player", BrainParams(),
                   processes=False)
    try:
        sides.trainer.step(5)
        dribbler, defender = sides.others
        assert dribbler.world.fullstate_time is not None and dribbler.world.me.pos_err == 0.0
        assert defender.world.fullstate_time is None and not defender.world.use_fullstate
    finally:
        sides.close()
    sides.check()
