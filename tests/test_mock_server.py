"""The mock rcssserver against the real one (tests/data excerpts of rcss-transcripts/) and
against the server's formulas: handshake, params, sense_body, see, errors, synch mode, two
teams, trainer, physics effects, scripted defender."""
from __future__ import annotations

import math
import random
import re
import threading
import time
from pathlib import Path

import pytest

from agent import physics
from agent.field import FLAGS
from agent.params import DEFAULT_PLAYER_TYPE, TRANSCRIPT_PLAYER_TYPES
from tests.mock import MockServer
from tests.mock.client import RawClient
from tests.mock.commands import IllegalCommand, parse_player, parse_trainer
from tests.mock.see import observed_dist, see, see_global
from tests.mock.sexp import parse
from tests.mock.state import Ball, Player, World
from tests.mock.wire import (
    parse_param_line,
    player_param_line,
    player_type_lines,
    server_param_line,
)

DATA = Path(__file__).resolve().parent / "data"
TRANSCRIPTS = Path("/work/shared/rcss-transcripts")
_NUM = re.compile(r"^-?(\d+(\.\d+)?(e[+-]\d+)?|\.\d+)$")


def _excerpt() -> dict[str, list[str]]:
    out: dict[str, list[str]] = {"A": [], "B": [], "T": []}
    for line in (DATA / "rcss_synch_excerpt.txt").read_text().splitlines():
        if line and not line.startswith("#"):
            out[line[0]].append(line[2:])
    return out


REAL = _excerpt()


def _real(who: str, head: str) -> list[str]:
    return [m for m in REAL[who] if m.startswith(head)]


def shape(expr: object) -> object:
    """Structure of a parsed message: numbers -> 'N', other atoms kept, lists recursively."""
    if isinstance(expr, list):
        return [shape(e) for e in expr]
    assert isinstance(expr, str)
    return "N" if _NUM.match(expr) else expr


def numbers(expr: object) -> list[str]:
    if isinstance(expr, list):
        return [n for e in expr for n in numbers(e)]
    return [expr] if isinstance(expr, str) and _NUM.match(expr) else []


def assert_cpp_number(text: str) -> None:
    """The text is what C++'s ``ostream << double`` (or an int) prints for its value."""
    assert text == "%g" % float(text), f"number {text!r} is not in the server's %g format"


def stepper(server: MockServer, n: int) -> threading.Thread:
    """Run ``server.step(n)`` (manual mode) in a thread, so that the test can answer."""
    th = threading.Thread(target=server.step, args=(n,), daemon=True)
    th.start()
    return th


def cycle(server: MockServer, clients: list[RawClient], commands: dict | None = None) -> dict:
    """One manual-mode cycle: every client gets its messages up to (think), sends its
    commands (``commands[client]``: list of texts) and (done). Returns client -> messages."""
    th = stepper(server, 1)
    got = {}
    for c in clients:
        got[c] = c.until("(think)")
        for text in (commands or {}).get(c, []):
            c.send(text)
        c.send("(done)")
    th.join(5)
    assert not th.is_alive()
    return got


def connect(raw_client, team: str = "TeamA", goalie: bool = False) -> RawClient:
    c = raw_client()
    replies = c.init(f"(init {team} (version 19){' (goalie)' if goalie else ''})")
    assert replies[-1] == "(ok synch_see)", replies[:2]
    return c


# ----------------------------------------------------------------------------- handshake

def test_param_files_are_the_real_server_lines():
    sp = parse_param_line(server_param_line())
    assert len(sp) == 200 and sp["synch_mode"] == "1" and sp["visible_angle"] == "90"
    assert sp["landmark_file"] == '"~/.rcssserver-landmark.xml"'
    assert parse_param_line(server_param_line(False))["synch_mode"] == "0"
    types = [parse_param_line(t) for t in player_type_lines()]
    assert [int(t["id"]) for t in types] == list(range(18))
    assert all(len(t) == 30 for t in types)
    assert float(types[3]["kickable_margin"]) == TRANSCRIPT_PLAYER_TYPES[3].kickable_margin
    if TRANSCRIPTS.is_dir():
        real = [ln[5:].rstrip("\n") for ln in (TRANSCRIPTS / "player_A.txt").open()
                if ln.startswith("recv (")][1:22]
        assert real[0] == server_param_line()
        assert real[1] == player_param_line()
        assert real[2:20] == list(player_type_lines())


@pytest.mark.mock_server(manual=True)
def test_init_handshake_from_a_new_port(mock_server, raw_client):
    c = raw_client()
    c.send("(init TeamA (version 19))", to_init_port=True)
    first, addr = c.recv_from()
    assert first == "(init l 1 before_kick_off)"
    assert addr[1] != mock_server.player_port  # the per-player socket answers
    rest = [c.recv() for _ in range(21)]
    assert rest[0] == server_param_line()
    assert rest[1].startswith("(player_param (allow_mult_default_type 0)")
    assert rest[2:20] == list(player_type_lines())
    assert rest[20] == "(ok synch_see)"
    # the second player of the team, then the other team on the right side
    assert connect(raw_client).init_addr == ("127.0.0.1", mock_server.player_port)
    d = raw_client()
    assert d.init("(init TeamB (version 19) (goalie))")[0] == "(init r 1 before_kick_off)"
    snap = mock_server.snapshot()
    assert sorted(snap.players) == [("l", 1), ("l", 2), ("r", 1)]
    # initial places: (-3 * unum * side, -37), as rcssserver puts them
    assert (snap.players[("l", 2)].x, snap.players[("l", 2)].y) == (-6.0, -37.0)
    assert (snap.players[("r", 1)].x, snap.players[("r", 1)].y) == (3.0, -37.0)


@pytest.mark.mock_server(manual=True)
def test_connection_errors_as_the_real_server(mock_server, raw_client):
    c = raw_client()
    cases = [
        ("(init)", "(error unknown_command)"),
        ("(init TeamA (version 99))", "(error no_more_player_or_goalie_or_illegal_client_version)"),
        ("(init TeamA (version 0))", "(error no_more_player_or_goalie_or_illegal_client_version)"),
        ("(init Team-A! (version 19))", "(error illegal_teamname_or_too_long_teamname)"),
        ("(init ABCDEFGHIJKLMNOPQ (version 19))", "(error illegal_teamname_or_too_long_teamname)"),
        ("(dash 100)", "(error unknown_command)"),
        ("(reconnect TeamC 1)", "(error no_such_team_or_player)"),
    ]
    for sent, expected in cases:
        c.send(sent, to_init_port=True)
        assert c.recv() == expected, sent
    connect(raw_client, "TeamA")
    connect(raw_client, "TeamB")
    c.send("(init TeamC (version 19))", to_init_port=True)
    assert c.recv() == "(error no_more_team)"
    for _ in range(10):
        connect(raw_client, "TeamB")
    c.send("(init TeamB (version 19))", to_init_port=True)
    assert c.recv() == "(error no_more_player_or_goalie_or_illegal_client_version)"
    # a connected player writing to the init port
    a = connect(raw_client, "TeamA", goalie=True)
    a.send("(turn 10)", to_init_port=True)
    msg, addr = a.recv_from()
    assert msg == "(error only_init_allowed_on_init_port)" and addr == a.addr
    t = raw_client(mock_server.trainer_port)
    assert t.init("(init (version 19))")[0] == "(init ok)"
    t2 = raw_client(mock_server.trainer_port)
    t2.send("(init (version 19))")
    assert t2.recv() == "(error already_have_offline_coach)"


@pytest.mark.mock_server(manual=True)
def test_bad_commands_one_error_each_and_unterminated_warning(mock_server, raw_client):
    a = connect(raw_client)
    cycle(mock_server, [a])
    th = stepper(mock_server, 1)
    a.until("(think)")
    bad = ["(foo 1 2)", "(dash)", "dash 100", "(turn abc)", "(kick 10)", "(turn 10", ""]
    for text in bad:
        a.send(text)
    a.send("(score)")
    replies = [a.recv() for _ in range(len(bad) + 1)]
    assert replies == ["(error illegal_command_form)"] * len(bad) + ["(score 0 0 0)"]
    a.send_raw(b"(turn_neck 45)")  # no NUL: warned, still executed
    assert a.recv() == "(warning message_not_null_terminated)"
    a.send("(done)")
    th.join(5)
    body = cycle(mock_server, [a])[a][0]
    assert "(turn_neck 1)" in body and "(head_angle 45)" in body


def test_player_parser_follows_the_server_grammar():
    cmds = list(parse_player("(dash 50)(turn 30)"))
    assert [(c.name, c.args) for c in cmds] == [("dash", (50.0, 0.0)), ("turn", (30.0,))]
    assert list(parse_player("(dash (l 80 0) (r 60 10))"))[0].args == ((80.0, 0.0), (60.0, 10.0))
    assert list(parse_player("(say hello)"))[0].args == ("hello",)
    assert list(parse_player("(change_view wide high)"))[0].args == ("wide", "high")
    assert list(parse_player("(ear (off opp))"))[0].args == (False, "opp", None, None)
    assert list(parse_player("(tackle -30 on)"))[0].args == (-30.0, True)
    assert list(parse_player("(kick 1e2 -.5)"))[0].args == (100.0, -0.5)
    it = parse_player("(dash 50)(foo)")
    assert next(it).name == "dash"  # executed before the parse fails, as bison does
    with pytest.raises(IllegalCommand):
        next(it)
    for bad in ("", "(dash)", "(turn 10", "(kick 10)", "(move 1 2 3)", "(change_view big)"):
        with pytest.raises(IllegalCommand):
            list(parse_player(bad))


def test_trainer_parser_errors():
    assert parse_trainer("(change_mode foo)").args == ("foo",)
    assert parse_trainer("(move (ball))").error == "(error illegal_object_form)"
    assert parse_trainer("(move (ball) 0 0 0 0)").error == "(error illegal_command_form)"
    assert parse_trainer("(move (player TeamA 12) 0 0)").error == "(error illegal_object_form)"
    move = parse_trainer("(move (player TeamA 1) -10 0 0 0 0)")
    assert (move.name, move.args) == ("move_player", ("TeamA", 1, -10, 0, 0, 0, 0))
    assert parse_trainer("(bogus)").error == "(error unknown_command)"
    assert parse_trainer("hello").error == "(error illegal_command_form)"


# ----------------------------------------------------------------------------- formats

def _by_head(msgs: list[str], head: str) -> list[str]:
    return [m for m in msgs if m.startswith(head)]


@pytest.mark.mock_server(manual=True)
def test_sense_body_has_the_real_structure_and_number_format(mock_server, raw_client):
    a = connect(raw_client, "TeamA")
    b = connect(raw_client, "TeamB")
    cycle(mock_server, [a, b], {a: ["(move -10 0)"], b: ["(move -15 5)"]})
    mock_server.set_play_mode("play_on")
    cycle(mock_server, [a, b], {a: ["(dash 80 0)", "(turn_neck -20)"]})
    got = _by_head(cycle(mock_server, [a, b], {a: ["(change_focus 5 10)"]})[a], "(sense_body")
    # the real server (with its noise) sent "(speed 0.19 18)" after the same commands
    assert got[-1].startswith("(sense_body 2 (view_mode high normal) (stamina 7965 1 130555) "
                              "(speed 0.19 20) (head_angle -20) (kick 0) (dash 1) (turn 0)")
    mock_server.place_player("l", 1, -10.0, 0.0, vx=0.0, vy=0.0)
    cycle(mock_server, [a, b], {a: ["(pointto 10 10)", "(attentionto opp 1)"]})
    got += _by_head(cycle(mock_server, [a, b])[a], "(sense_body")
    # as the real sense_body 52 after the same commands
    assert ("(change_focus 1) (arm (movable 4) (expires 19) (target 10 10) (count 1)) "
            "(focus (target r 1) (count 1)) (tackle (expires 0) (count 0)) (collision none) "
            "(foul (charged 0) (card none)) (focus_point 5 10))") in got[-1]
    real = _real("A", "(sense_body")
    real_fields: dict[str, set[str]] = {}
    for m in real:
        for f in parse(m)[2:]:
            real_fields.setdefault(f[0], set()).add(repr(shape(f)))
    order = [f[0] for f in parse(real[0])[2:]]
    for m in got:
        e = parse(m)
        assert [f[0] for f in e[2:]] == order  # the same fields in the same order
        for f in e[2:]:
            assert repr(shape(f)) in real_fields[f[0]], f
        for n in numbers(e):
            assert_cpp_number(n)


@pytest.mark.mock_server(manual=True)
def test_see_objects_have_the_real_shapes(mock_server, raw_client):
    a = connect(raw_client, "TeamA")
    b = connect(raw_client, "TeamB")
    cycle(mock_server, [a, b], {a: ["(move -10 0)"], b: ["(move -15 5)"]})
    mock_server.set_play_mode("play_on")
    mock_server.place_ball(-9.5, 0.0)
    sees = []
    for _ in range(4):
        got = cycle(mock_server, [a, b], {a: ["(turn_neck 10)"], b: ["(turn_neck 20)"]})
        sees += _by_head(got[a], "(see ") + _by_head(got[b], "(see ")
    assert sees

    def kinds(msg: str) -> set[tuple]:
        out = set()
        for o in parse(msg)[2:]:
            name = o[0]
            head = name[0] if isinstance(name, list) else name
            named = isinstance(name, list) and len(name) > 1 and name[1].startswith('"')
            team = "T" if named else ""
            out.add((head, team, len(name) if head == "p" else 0,
                     tuple(shape(x) for x in o[1:])))
        return out

    real_kinds = set().union(*(kinds(m) for m in _real("A", "(see ") + _real("B", "(see ")))
    for m in sees:
        for k in kinds(m):
            assert k in real_kinds, f"object form {k} never seen from the real server"
        for n in numbers(parse(m)):
            assert_cpp_number(n)


def _world_from_see_global(msg: str, view: str, focus: tuple[float, float],
                           me_team: str) -> tuple[World, Player]:
    e = parse(msg)
    w = World(time=int(e[1]))
    me = None
    for o in e[2:]:
        if o[0] == ["b"]:
            w.ball = Ball(*map(float, o[1:5]))
        elif o[0][0] == "p":
            team = o[0][1].strip('"')
            x, y, vx, vy, body, neck = map(float, o[1:7])
            p = Player(side="l" if team == "TeamA" else "r", unum=int(o[0][2]), team=team,
                       ptype=DEFAULT_PLAYER_TYPE, x=x, y=y, vx=vx, vy=vy,
                       body_c=math.radians(body), neck_c=math.radians(neck))
            w.players.append(p)
            if team == me_team:
                me = p
    assert me is not None
    me.set_view_width(view)
    me.focus_dist, me.focus_dir = focus[0], math.radians(focus[1])
    return w, me


def _objects(msg: str) -> dict[str, list[str]]:
    return {" ".join(o[0]): o[1:] for o in parse(msg)[2:]}


@pytest.mark.parametrize("who,team", [("A", "TeamA"), ("B", "TeamB")])
def test_see_reproduces_the_real_server_from_the_true_state(who, team):
    """From the trainer's see_global (the true state) the mock computes every distance and
    direction the real player saw, times 1..17 (integer body and neck angles)."""
    globals_ = {int(parse(m)[1]): m for m in _real("T", "(see_global ")}
    checked = 0
    msgs = REAL[who]
    for i, m in enumerate(msgs):
        if not m.startswith("(see ") or int(parse(m)[1]) not in globals_:
            continue
        if int(parse(m)[1]) == 0:  # several states at time 0 (before kick-off)
            continue
        t = int(parse(m)[1])
        body = parse([x for x in msgs[:i] if x.startswith("(sense_body")][-1])
        fields = {f[0]: f for f in body[2:]}
        w, me = _world_from_see_global(globals_[t], fields["view_mode"][2],
                                       (float(fields["focus_point"][1]),
                                        float(fields["focus_point"][2])), team)
        mine = _objects(see(w, me, random.Random(0)))
        real = _objects(m)
        for name, values in real.items():
            key = name
            if name.startswith("p "):  # far players may lose unum/team at random
                key = next(k for k in mine if k.split()[:2] == name.split()[:2])
            assert key in mine, (t, name)
            assert mine[key][:2] == values[:2], (t, name, mine[key], values)
            if len(values) >= 4 and len(mine[key]) >= 4:
                assert mine[key][2:4] == values[2:4], (t, name, mine[key], values)
            checked += 1
        assert not {k for k in mine if not k.startswith("p")} - set(real), t
    assert checked > 100


def test_see_quantisation_is_the_server_formula():
    w = World()
    me = Player(side="l", unum=1, team="T", ptype=DEFAULT_PLAYER_TYPE, x=-20.0, y=7.0,
                body_c=math.radians(15.0), neck_c=math.radians(-10.0))
    me.set_view_width("wide")
    w.players.append(me)
    w.ball = Ball(-12.3, 9.9)
    objs = _objects(see(w, me, random.Random(0)))
    eps = 1e-10

    def q(v, s):
        return round(v / s) * s

    for name, (fx, fy) in FLAGS.items():
        d = math.hypot(fx - me.x, fy - me.y)
        direction = math.degrees(math.atan2(fy - me.y, fx - me.x)) - 5.0
        direction = (direction + 180) % 360 - 180
        if abs(direction) < 90:
            expected = q(math.exp(q(math.log(d + eps), 0.01)), 0.1)
            got = objs[name]
            assert float(got[0]) == pytest.approx(expected, abs=1e-9), name
            assert int(got[1]) == round(direction), name
        else:
            assert name not in objs
    d = math.hypot(-12.3 + 20.0, 9.9 - 7.0)
    assert float(objs["b"][0]) == pytest.approx(q(math.exp(q(math.log(d + eps), 0.1)), 0.1))
    assert observed_dist(d, d, 0.1) == pytest.approx(q(math.exp(q(math.log(d + eps), 0.1)), 0.1))


def _q(v: float, s: float) -> float:
    return round(v / s) * s


def _seen_dist(d: float, qstep: float) -> str:
    return "%g" % _q(math.exp(_q(math.log(d + 1e-10), qstep)), 0.1)


def test_close_objects_behind_and_far_players():
    w = World()
    me = Player(side="l", unum=1, team="A", ptype=DEFAULT_PLAYER_TYPE, x=0.5, y=1.0)
    me.set_view_width("narrow")
    near = Player(side="r", unum=1, team="B", ptype=DEFAULT_PLAYER_TYPE, x=-1.0, y=2.0)
    far = Player(side="r", unum=2, team="B", ptype=DEFAULT_PLAYER_TYPE, x=70.0, y=1.0)
    mid = Player(side="l", unum=2, team="A", ptype=DEFAULT_PLAYER_TYPE, x=10.5, y=2.0,
                 body_c=math.radians(90.0))
    w.players += [me, near, far, mid]
    w.ball = Ball(-1.0, 0.0)
    objs = _objects(see(w, me, random.Random(0)))
    # behind but within visible_distance 3 m: name, distance and direction only
    assert objs["B"] == [_seen_dist(math.hypot(1.5, 1.0), 0.1),
                         "%d" % round(math.degrees(math.atan2(-1.0, -1.5)))]
    assert objs["P"] == [_seen_dist(math.hypot(1.5, 1.0), 0.1),
                         "%d" % round(math.degrees(math.atan2(1.0, -1.5)))]
    assert objs["F"] == [_seen_dist(math.hypot(0.5, 1.0), 0.01),
                         "%d" % round(math.degrees(math.atan2(-1.0, -0.5)))]  # (f c)
    assert objs["p"] == [_seen_dist(69.5, 0.1), "0"]  # beyond team_too_far_length 60 m
    mate = objs['p "A" 2']  # 10 m: unum, velocity, body and head directions
    assert mate[0] == _seen_dist(math.hypot(10.0, 1.0), 0.1) and mate[4:] == ["90", "90"]
    assert objs["l r"] == [_seen_dist(52.0, 0.01), "90"]  # the line straight ahead
    assert "l t" not in objs and "l b" not in objs  # inside the pitch: one line only


# ----------------------------------------------------------------------------- view modes

@pytest.mark.mock_server(manual=True)
def test_view_mode_periods_and_cones(mock_server, raw_client):
    a = connect(raw_client)
    cycle(mock_server, [a], {a: ["(move -10 0)"]})

    def see_pattern(n: int, first_cmds: list[str]) -> list[bool]:
        out = []
        for k in range(n):
            got = cycle(mock_server, [a], {a: first_cmds if k == 0 else []})[a]
            out.append(any(m.startswith("(see ") for m in got))
        return out

    # the synch_see counter of Player::sendSynchVisual, as in player_A.txt: normal sees on
    # every 2nd cycle from the 2nd after init, a narrow view every cycle, wide every 3rd
    assert see_pattern(6, []) == [True, False] * 3
    assert see_pattern(4, ["(change_view narrow)"]) == [True] * 4
    assert see_pattern(7, ["(change_view wide high)"]) == [True, False, False] * 2 + [True]
    cycle(mock_server, [a], {a: ["(change_view normal low)"]})  # low: ignored in synch_see
    body = cycle(mock_server, [a])[a][0]
    assert "(view_mode high wide)" in body and "(change_view 2)" in body
    # cone: (f r t) is 29 deg off the body from (-10, 0): inside narrow's 30, outside after a
    # 10 deg neck turn away
    cycle(mock_server, [a], {a: ["(change_view narrow)"]})
    got = cycle(mock_server, [a])[a]
    assert "((f r t) " in next(m for m in got if m.startswith("(see "))
    cycle(mock_server, [a], {a: ["(turn_neck 10)"]})
    got = cycle(mock_server, [a])[a]
    assert "((f r t) " not in next(m for m in got if m.startswith("(see "))


# ----------------------------------------------------------------------------- synch mode

@pytest.mark.mock_server(think_timeout=0.3)
def test_synch_mode_waits_for_done_and_counts_missed_cycles(mock_server, raw_client):
    a = connect(raw_client)
    mock_server.set_play_mode("play_on")
    t0 = time.monotonic()
    times = []
    for _ in range(5):
        msgs = a.until("(think)")
        times.append(int(parse(_by_head(msgs, "(sense_body")[-1])[1]))
        a.send("(done)")
    assert times == sorted(times) and times[-1] - times[0] == 4  # one cycle per done
    assert time.monotonic() - t0 < 0.3 * 3
    assert mock_server.missed_cycles == 0
    a.until("(think)")  # now stay silent: the server goes on after think_timeout
    t1 = time.monotonic()
    a.until("(think)", timeout=2.0)
    assert time.monotonic() - t1 >= 0.25
    assert mock_server.missed_cycles >= 1


@pytest.mark.mock_server(synch=False, step_seconds=0.03)
def test_real_time_mode_steps_by_the_clock(mock_server, raw_client):
    a = connect(raw_client)
    mock_server.set_play_mode("play_on")
    msgs = a.drain(0.35)
    bodies = [int(parse(m)[1]) for m in _by_head(msgs, "(sense_body")]
    assert not _by_head(msgs, "(think)")
    assert 6 <= len(bodies) <= 14 and bodies == sorted(bodies)


# ----------------------------------------------------------------------------- physics

@pytest.mark.mock_server(manual=True)
def test_move_then_dash_follows_the_physics_model(mock_server, raw_client):
    """Commands sent after (think) act in the next cycle's step, through agent.physics."""
    a = connect(raw_client)
    cycle(mock_server, [a], {a: ["(move -10 5)"]})
    snap = mock_server.snapshot().players[("l", 1)]
    assert (snap.x, snap.y, snap.vx, snap.vy) == (-10.0, 5.0, 0.0, 0.0)
    cycle(mock_server, [a], {a: ["(dash 100)"]})
    cycle(mock_server, [a])  # the dash acts in a before_kick_off step: no motion
    snap = mock_server.snapshot().players[("l", 1)]
    assert (snap.x, snap.vx, snap.counts["dash"]) == (-10.0, 0.0, 1)
    mock_server.set_play_mode("play_on")
    cycle(mock_server, [a], {a: ["(move 0 0)"]})  # ignored in play_on
    snap = mock_server.snapshot().players[("l", 1)]
    assert (snap.x, snap.y, snap.counts["move"]) == (-10.0, 5.0, 1)
    powers = [100, 60, 30]
    cycle(mock_server, [a], {a: [f"(dash {powers[0]})"]})
    snap = mock_server.snapshot().players[("l", 1)]
    me = physics.PlayerState.create((-10.0, 5.0), stamina=snap.stamina,
                                    capacity=snap.capacity)
    ball = physics.BallState.create((0.0, 0.0))
    for k, power in enumerate(powers):  # cycle k's step applies dash k
        nxt = [f"(dash {powers[k + 1]})"] if k + 1 < len(powers) else []
        got = cycle(mock_server, [a], {a: nxt})[a]
        eff = physics.dash_accel(me, power, 0.0)
        me, ball = physics.step(me.replace(stamina=eff.stamina), ball, eff.accel, (0.0, 0.0))
        snap = mock_server.snapshot().players[("l", 1)]
        assert (snap.x, snap.y) == pytest.approx(tuple(me.pos), abs=1e-12)
        assert (snap.vx, snap.vy) == pytest.approx(tuple(me.vel), abs=1e-12)
        assert snap.stamina == pytest.approx(float(me.stamina), abs=1e-9)
        fields = {f[0]: f for f in parse(_by_head(got, "(sense_body")[-1])[2:]}
        assert fields["speed"][1] == "%g" % (round(float(me.speed) / 0.01) * 0.01)
        assert fields["stamina"][1] == "%g" % float(me.stamina)
    assert snap.counts["dash"] == 4


@pytest.mark.mock_server(manual=True)
def test_one_body_command_per_cycle_and_tackle_blocks(mock_server, raw_client):
    a = connect(raw_client)
    cycle(mock_server, [a], {a: ["(move -10 0)"]})
    mock_server.set_play_mode("play_on")

    def counts_after(cmds: list[str]) -> dict[str, int]:
        cycle(mock_server, [a], {a: cmds})
        cycle(mock_server, [a])  # the step that applies them
        return mock_server.snapshot().players[("l", 1)].counts

    c = counts_after(["(dash 50)(turn 30)"])  # one datagram
    assert (c["dash"], c["turn"]) == (1, 0)
    c = counts_after(["(turn 30)", "(dash 50)"])  # two datagrams
    assert (c["dash"], c["turn"]) == (1, 1)
    c = counts_after(["(turn_neck 10)", "(turn_neck 10)"])  # one turn_neck per cycle
    assert c["turn_neck"] == 1
    c = counts_after(["(catch 30)", "(dash 50)"])  # a non-goalie's catch takes the cycle
    assert (c["dash"], c["catch"]) == (1, 0)
    mock_server.place_ball(-8.5, 0.0)
    cycle(mock_server, [a], {a: ["(tackle 0)"]})
    for _ in range(3):
        got = cycle(mock_server, [a], {a: ["(dash 100)", "(turn_neck 5)"]})[a]
    snap = mock_server.snapshot().players[("l", 1)]
    assert (snap.counts["dash"], snap.counts["tackle"]) == (1, 1)  # dashes ignored
    assert snap.counts["turn_neck"] == 1 + 3  # the neck still turns
    # tackle_cycles 10, minus one per step since (as the real sense_body 95..97: 9, 8, 7)
    assert "(tackle (expires 7) (count 1))" in _by_head(got, "(sense_body")[-1]


@pytest.mark.mock_server(manual=True)
def test_kick_pushes_the_ball_by_the_kick_model(mock_server, raw_client):
    a = connect(raw_client)
    cycle(mock_server, [a], {a: ["(move -10 0)"]})
    mock_server.place_ball(-9.5, 0.0)
    cycle(mock_server, [a], {a: ["(kick 100 0)"]})  # before kick-off: a kick fault
    cycle(mock_server, [a])
    assert mock_server.snapshot().ball == (-9.5, 0.0, 0.0, 0.0)
    assert mock_server.snapshot().players[("l", 1)].counts["kick"] == 0
    mock_server.set_play_mode("play_on")
    mock_server.place_ball(-9.5, 0.2)
    cycle(mock_server, [a], {a: ["(kick 80 30)"]})
    cycle(mock_server, [a])  # the step that moves the kicked ball
    me = physics.PlayerState.create((-10.0, 0.0))
    ball = physics.BallState.create((-9.5, 0.2))
    acc = physics.kick_accel(me, ball, 80, math.radians(30))
    _, ball = physics.step(me, ball, (0.0, 0.0), acc)
    snap = mock_server.snapshot()
    assert snap.ball[:2] == pytest.approx(tuple(ball.pos), abs=1e-12)
    assert snap.ball[2:] == pytest.approx(tuple(ball.vel), abs=1e-12)
    assert snap.players[("l", 1)].counts["kick"] == 1


# ----------------------------------------------------------------------------- two teams

MIRROR = str.maketrans({"l": "r", "r": "l", "t": "b", "b": "t"})


@pytest.mark.mock_server(manual=True)
def test_right_side_is_the_mirror_of_the_left(mock_server, raw_client):
    a = connect(raw_client, "TeamA")
    b = connect(raw_client, "TeamB")
    cycle(mock_server, [a, b], {a: ["(move -10 -3)"], b: ["(move -10 -3)"]})
    snap = mock_server.snapshot().players
    assert (snap[("r", 1)].x, snap[("r", 1)].y) == (10.0, 3.0)  # global = (-x, -y)
    # face each other's attacking direction: A global 0, B global pi
    mock_server.place_player("r", 1, 10.0, 3.0, body=math.pi)
    got = {}
    while not all(got.get(c) for c in (a, b)):
        msgs = cycle(mock_server, [a, b])
        for c in (a, b):
            got[c] = _by_head(msgs[c], "(see ") or got.get(c)
    sa, sb = _objects(got[a][-1]), _objects(got[b][-1])
    for name, values in sa.items():
        if name.startswith(("f ", "g ", "l ")):
            mname = name[:1] + name[1:].translate(MIRROR)
            # equal up to the sign of a zero change (-0 / 0)
            assert [float(v) for v in sb[mname]] == [float(v) for v in values], (name, mname)
    assert sa['p "TeamB" 1'][:2] == sb['p "TeamA" 1'][:2]


# ----------------------------------------------------------------------------- trainer

@pytest.mark.mock_server(manual=True)
def test_trainer_protocol(mock_server, raw_client):
    a = connect(raw_client, "TeamA")
    t = raw_client(mock_server.trainer_port)
    replies = t.init("(init (version 19))")
    assert replies[0] == "(init ok)" and replies[1] == server_param_line()
    for text, expected in (("(eye on)", "(ok eye on)"), ("(ear on)", "(ok ear on)"),
                           ("(team_names)", "(ok team_names (team l TeamA))\n"),
                           ("(change_mode foo)", "(error illegal_mode)"),
                           ("(move (ball) 0 0 0 0)", "(error illegal_command_form)"),
                           ("(bogus)", "(error unknown_command)"),
                           ("(move (player TeamZ 1) 0 0)", "(ok move)"),
                           ("(move (player TeamA 1) -10 0 0 0 0)", "(ok move)"),
                           ("(move (ball) -9.5 0)", "(ok move)"),
                           ("(check_ball)", "(ok check_ball 0 in_field)")):
        t.send(text)
        assert t.recv() == expected, text
    t.send("(change_mode play_on)")
    assert t.recv() == "(hear referee 0 play_on)" and t.recv() == "(ok change_mode)"
    th = stepper(mock_server, 1)
    msgs = a.until("(think)")
    assert "(hear 0 referee play_on)" in msgs
    a.send("(done)")
    tm = t.until("(think)")
    t.send("(done)")
    th.join(5)
    glob = _by_head(tm, "(see_global")[-1]
    real_shape = shape(parse(_real("T", "(see_global 1 ")[0]))
    assert shape(parse(glob))[:5] == real_shape[:5]
    assert glob.startswith("(see_global 1 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -9.5 0 0 0) "
                           "((p \"TeamA\" 1) -10 0 0 0 0 0")
    t.send("(look)")
    assert t.recv().startswith("(ok look 1 ((g r) 52.5 0)")


# ----------------------------------------------------------------------------- audio

@pytest.mark.mock_server(manual=True)
def test_say_and_hear(mock_server, raw_client):
    a = connect(raw_client, "TeamA")
    b = connect(raw_client, "TeamB")
    cycle(mock_server, [a, b], {a: ["(move -10 0)"], b: ["(move -15 5)"]})
    mock_server.set_play_mode("play_on")
    cycle(mock_server, [a, b], {a: ["(say hello_too_long_msg)"]})
    got = cycle(mock_server, [a, b], {a: ["(say helloA)"]})
    assert not [m for m in got[a] + got[b] if m.startswith("(hear") and "hello" in m]
    got = cycle(mock_server, [a, b])
    t = mock_server.snapshot().time
    assert f'(hear {t} self "helloA")' in got[a]
    heard = [m for m in got[b] if m.startswith(f"(hear {t} ")]
    assert len(heard) == 1 and re.fullmatch(rf'\(hear {t} -?\d+ opp "helloA"\)', heard[0])
    assert mock_server.snapshot().players[("l", 1)].counts["say"] == 1


# ----------------------------------------------------------------------------- defender

@pytest.mark.mock_server(manual=True)
def test_scripted_defender_chases_and_clears_the_ball(mock_server):
    mock_server.set_play_mode("play_on")
    side, unum = mock_server.add_defender("r", 5.0, 3.0, body=math.pi)
    mock_server.place_ball(0.0, 0.0)
    snap = mock_server.step(40)
    d = snap.players[(side, unum)]
    assert d.scripted and d.counts["kick"] >= 1
    assert snap.ball[0] < -3.0  # cleared towards the right side's attacking direction (-x)


# ----------------------------------------------------------------------------- misc

@pytest.mark.mock_server(manual=True)
def test_compression_and_bye(mock_server, raw_client):
    a = connect(raw_client)
    a.send("(compression 1)")
    assert a.recv() == "(ok compression 1)"
    a.compressed = True
    th = stepper(mock_server, 1)
    msgs = a.until("(think)")
    assert msgs[0].startswith("(sense_body 0 ")
    a.send("(score)")
    assert a.recv() == "(score 0 0 0)"
    a.send("(bye)")
    th.join(5)
    assert not th.is_alive()
    assert not mock_server.snapshot().players[("l", 1)].enabled
    mock_server.step(1)


def test_every_mock_message_parses_with_the_client_parser():
    proto = pytest.importorskip("agent.protocol")
    parse_fn = getattr(proto, "parse", None)
    if parse_fn is None:
        pytest.skip("agent.protocol.parse not written yet")
    msgs: list[str] = []
    with MockServer(manual=True) as server:
        a = RawClient("127.0.0.1", server.player_port)
        b = RawClient("127.0.0.1", server.player_port)
        t = RawClient("127.0.0.1", server.trainer_port)
        msgs += a.init("(init TeamA (version 19))") + b.init("(init TeamB (version 19))")
        msgs += t.init("(init (version 19))")
        for text in ("(eye on)", "(ear on)", "(look)", "(check_ball)", "(team_names)",
                     "(bogus)"):
            t.send(text)
            msgs.append(t.recv())
        server.place_ball(-9.5, 0.0)
        t.send("(change_mode play_on)")
        msgs += [t.recv(), t.recv()]
        for cmds in (["(move -10 0)", "(say hi)", "(foo)", "(score)"],
                     ["(dash 80)", "(pointto 5 5)", "(attentionto opp 1)"], ["(turn 20)"],
                     ["(kick 10 0)", "(change_view narrow)"], ["(tackle 0)"], []):
            th = stepper(server, 1)
            for c in (a, b, t):
                msgs += c.until("(think)")
            for text in cmds:
                a.send(text)
            for c in (a, b, t):
                c.send("(done)")
            th.join(5)
        msgs += a.drain(0.05) + b.drain(0.05) + t.drain(0.05)
        for c in (a, b, t):
            c.close()
    kinds = set()
    for m in msgs:
        parsed = parse_fn(m)
        assert type(parsed).__name__ != "Unknown", m
        kinds.add(m.split()[0].strip("()"))
    assert {"init", "server_param", "player_type", "sense_body", "see", "see_global", "hear",
            "think", "ok", "error", "score"} <= kinds


def test_simulation_step_is_one_physics_step_players_call():
    """The mock splits the players into those that may collide and the rest (batched): the
    result is the one exact ``physics.step_players`` call over everybody."""
    from tests.mock.sim import Simulator

    rng = random.Random(5)
    collisions = 0
    for trial in range(5):
        w = World(play_mode="play_on")
        for k in range(22):
            pt = TRANSCRIPT_PLAYER_TYPES[k % 18]
            near = k < 4  # a cluster around the ball, the rest spread out
            p = Player(side="l" if k < 11 else "r", unum=k % 11 + 1, team="T", ptype=pt,
                       x=rng.uniform(-1, 1) if near else rng.uniform(-50, 50),
                       y=rng.uniform(-1, 1) if near else rng.uniform(-30, 30),
                       vx=rng.uniform(-0.5, 0.5), vy=rng.uniform(-0.5, 0.5),
                       body_c=rng.uniform(-3, 3))
            p.body = p.body_c
            w.players.append(p)
        w.ball = Ball(0.0, 0.0, rng.uniform(-2, 2), rng.uniform(-2, 2))
        sim = Simulator(w)
        for k, p in enumerate(w.players):
            if k % 2:
                sim.dash(p, rng.uniform(0, 100), rng.uniform(-180, 180))
        states = [physics.PlayerState.create((p.x, p.y), (p.vx, p.vy), p.body_c, p.stamina,
                                             p.effort, p.recovery, p.capacity, ptype=p.ptype)
                  for p in w.players]
        # what the dashes do, as the server applies them (both legs alike)
        accels = []
        for k, (p, st) in enumerate(zip(w.players, states)):
            if p.dash_left is None:
                accels.append((0.0, 0.0))
                continue
            eff = physics.dash_accel(st, p.dash_left[0], math.radians(p.dash_left[1]),
                                     ptype=p.ptype)
            states[k] = st.replace(stamina=eff.stamina)
            accels.append(tuple(eff.accel))
        ball = physics.BallState.create((w.ball.x, w.ball.y), (w.ball.vx, w.ball.vy))
        moved, ball = physics.step_players(states, [p.ptype for p in w.players], ball, accels,
                                           (0.0, 0.0))
        sim.step()
        assert (w.ball.x, w.ball.y) == pytest.approx(tuple(ball.pos), abs=1e-12), trial
        for p, st in zip(w.players, moved):
            assert (p.x, p.y, p.vx, p.vy) == pytest.approx(
                (*st.pos, *st.vel), abs=1e-12), (trial, p.unum)
            assert p.stamina == pytest.approx(float(st.stamina), abs=1e-9)
        collisions += sum(p.ball_collide or p.player_collide for p in w.players)
    assert collisions > 0  # the exact path was exercised


@pytest.mark.mock_server(manual=True)
def test_reconnect_after_bye(mock_server, raw_client):
    a = connect(raw_client, "TeamA")
    cycle(mock_server, [a], {a: ["(move -20 4)", "(bye)"]})
    snap = mock_server.snapshot().players[("l", 1)]
    assert not snap.enabled and (snap.x, snap.y) == (-3.0, -37.0)  # back off the pitch
    again = raw_client()
    replies = again.init("(reconnect TeamA 1)")
    assert replies[0] == "(reconnect l before_kick_off)" and len(replies) == 21
    assert replies[1] == server_param_line()
    assert mock_server.snapshot().players[("l", 1)].enabled
    msgs = cycle(mock_server, [again])[again]
    assert msgs[0].startswith("(sense_body 0 ")
    mock_server.set_play_mode("play_on")
    late = raw_client()
    late.send("(reconnect TeamA 1)", to_init_port=True)
    assert late.recv() == "(error cannot_reconnect_while_playon)"


@pytest.mark.mock_server(manual=True)
def test_trainer_say_recover_and_player_types(mock_server, raw_client):
    a = connect(raw_client, "TeamA")
    b = connect(raw_client, "TeamB")
    t = raw_client(mock_server.trainer_port)
    t.init("(init (version 19))")
    mock_server.set_play_mode("play_on")
    cycle(mock_server, [a, b], {a: ["(dash 100)"]})
    cycle(mock_server, [a, b])
    assert mock_server.snapshot().players[("l", 1)].stamina < 8000
    t.send("(say trainer_hi)")
    now = mock_server.snapshot().time
    assert t.recv() == f'(hear {now} referee "trainer_hi")' and t.recv() == "(ok say)"
    t.send("(recover)")
    assert t.recv() == "(ok recover)\n"
    assert mock_server.snapshot().players[("l", 1)].stamina == 8000
    t.send("(change_player_type TeamA 1 99)")
    assert t.recv() == "(error out_of_range_player_type)"
    t.send("(change_player_type TeamB 1 3)")
    assert t.recv() == "(ok change_player_type TeamB 1 3)"
    assert b.recv() == "(change_player_type 1 3)" and a.recv() == "(change_player_type 1)"
    got = cycle(mock_server, [a, b])
    assert f'(hear {now + 1} coach "trainer_hi")' in got[a]  # players hear it next cycle
    mock_server.place_ball(60.0, 0.0)
    t.send("(check_ball)")
    assert t.recv() == f"(ok check_ball {now + 1} out_of_field)"
    mock_server.place_ball(53.5, 1.0)
    t.send("(check_ball)")
    assert t.recv() == f"(ok check_ball {now + 1} goal_r)"


@pytest.mark.mock_server(manual=True, auto_play_on=True)
def test_kick_off_kick_starts_play_when_auto_play_on(mock_server, raw_client):
    a = connect(raw_client, "TeamA")
    cycle(mock_server, [a], {a: ["(move -0.5 0)"]})
    mock_server.set_play_mode("kick_off_l")
    assert a.recv() == "(hear 0 referee kick_off_l)"
    cycle(mock_server, [a], {a: ["(kick 50 0)"]})
    got = cycle(mock_server, [a])[a]
    assert mock_server.snapshot().play_mode == "play_on"
    assert any(re.fullmatch(r"\(hear \d+ referee play_on\)", m) for m in got)
    assert mock_server.snapshot().ball[2] > 0.5


def test_tackling_and_kicking_players_are_marked():
    w = World()
    me = Player(side="r", unum=1, team="B", ptype=DEFAULT_PLAYER_TYPE, x=15.0, y=-5.0,
                body_c=math.pi)
    tackler = Player(side="l", unum=1, team="A", ptype=DEFAULT_PLAYER_TYPE, x=8.0, y=-6.0,
                     tackle_cycles=9)
    kicker = Player(side="l", unum=2, team="A", ptype=DEFAULT_PLAYER_TYPE, x=5.0, y=-2.0,
                    kick_cycles=0)
    w.players += [tackler, kicker, me]
    objs = {k: v for k, v in _objects(see(w, me, random.Random(0))).items() if k.startswith("p")}
    assert objs['p "A" 1'][-1] == "t" and len(objs['p "A" 1']) == 7  # as player_B.txt see 96
    assert objs['p "A" 2'][-1] == "k"
    glob = parse(see_global(w))
    assert [o[-1] for o in glob[2:] if o[0][0] == "p"] == ["t", "k", "0"]


def test_noise_is_off_by_default_and_seeded_when_on():
    from tests.mock.sim import Simulator

    def run(noise: bool, seed: int) -> tuple[float, ...]:
        w = World(play_mode="play_on")
        p = Player(side="l", unum=1, team="A", ptype=DEFAULT_PLAYER_TYPE)
        w.players.append(p)
        w.ball = Ball(0.5, 0.0)
        sim = Simulator(w, noise=noise, seed=seed)
        sim.kick(p, 100, 0)
        sim.step()
        for _ in range(5):
            sim.dash(p, 100, 0)
            sim.step()
        return (p.x, p.y, w.ball.x, w.ball.y)

    exact = run(False, 0)
    assert exact[1] == 0.0 and exact[3] == 0.0  # straight ahead, no noise
    assert run(False, 7) == exact
    assert run(True, 3) == run(True, 3) != exact
    assert run(True, 3) != run(True, 4)


def test_manual_step_returns_after_the_think_phase():
    """In synch mode ``step()`` returns once every player has answered the cycle's think (its
    commands are queued for the next cycle), not as soon as the cycle has begun: a player that
    takes 0.3 s to decide is waited for. (Returning early let a test move players while their
    last command was still on its way, and the duel tests' starts differed from run to run.)"""
    import plans
    from agent.behaviours import Brain
    from agent.player import PlayerThread
    from agent.skills.dribble import DribbleSkill

    decided = []

    class SlowBrain(Brain):
        def decide(self, world):
            time.sleep(0.3)
            decided.append(world.time)
            return super().decide(world)

    with MockServer(manual=True) as m:
        p = PlayerThread("Slow", m.player_port, brain=SlowBrain(DribbleSkill(plans.seed_plan())))
        try:
            m.wait_for_players(1)
            m.step(1)          # the first cycle: the player learns it is in synch mode
            assert decided
            for _ in range(3):
                n = len(decided)
                m.step(1)
                assert len(decided) == n + 1
        finally:
            p.stop()
