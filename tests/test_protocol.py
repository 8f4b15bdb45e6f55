"""agent.protocol against real rcssserver 19.0.0 transcripts (tests/data/transcripts/)."""
from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agent import protocol as P
from agent.commands import Dash, Raw, Turn, TurnNeck
from agent.params import PlayerType as TypeParams
from agent.params import ServerParams
from agent.protocol.see import _parse_see_tree

DATA = Path(__file__).parent / "data" / "transcripts"
PLAYER_FILES = ["player_A.txt", "player_B.txt", "realtime/player_A_v19.txt",
                "realtime/player_A2_v17.txt", "extra/connection_errors.txt",
                "extra/trainer_without_coach_mode.txt"]
TRAINER_FILES = ["trainer.txt", "realtime/trainer.txt"]


def _received(name: str) -> list[tuple[str, int, str]]:
    """(file, line number, message text) of every received datagram in a transcript."""
    out = []
    for i, line in enumerate((DATA / name).read_text().splitlines(), 1):
        if not line.startswith("recv "):
            continue
        text = line[5:]
        if text.startswith("[zlib"):
            text = text.split(":] ", 1)[1]
        text = text.split("   [from port")[0].replace("\\n", "\n")
        out.append((name, i, text))
    return out


ALL_PLAYER = [r for f in PLAYER_FILES for r in _received(f)]
ALL_TRAINER = [r for f in TRAINER_FILES for r in _received(f)]
WHOLE = [r for r in ALL_PLAYER + ALL_TRAINER if not r[2].endswith("...[cut]")]
CUT = [r for r in ALL_PLAYER if r[2].endswith("...[cut]")]


def _lines(kind: str, name: str = "player_A.txt") -> list[str]:
    return [t for _, _, t in _received(name) if t.startswith(f"({kind} ") or t == f"({kind})"]


def test_transcripts_are_there():
    assert len(ALL_PLAYER) > 500 and len(CUT) > 30 and len(ALL_TRAINER) > 300


@pytest.mark.parametrize("name,line,text", WHOLE, ids=[f"{f}:{n}" for f, n, _ in WHOLE])
def test_every_transcript_message_parses(name, line, text):
    msg = P.parse(text)
    assert not isinstance(msg, P.Unknown), f"{name}:{line} not interpreted"
    head = text[1:].split(" ", 1)[0].rstrip(")")
    assert msg.KIND == head


@pytest.mark.parametrize("name,line,text", CUT, ids=[f"{f}:{n}" for f, n, _ in CUT])
def test_cut_transcript_lines_are_protocol_errors(name, line, text):
    with pytest.raises(P.ProtocolError) as e:
        P.parse(text)
    assert e.value.kind == text[1:].split(" ", 1)[0]
    assert e.value.position is not None


def test_every_see_fast_path_equals_strict_reader():
    sees = [t for _, _, t in ALL_PLAYER if t.startswith("(see ") and not t.endswith("[cut]")]
    assert len(sees) > 170
    for t in sees:
        fast = P.parse(t)
        assert fast == _parse_see_tree(t)
        # unusual but legal white space goes to the strict path and gives the same message
        assert P.parse("  " + t.replace(") ((", ")  ((").replace(" ", "  ") + "\n") == fast


def test_sense_body_v19_all_fields():
    text = [t for t in _lines("sense_body") if t.startswith("(sense_body 52 ")][0]
    sb = P.parse(text)
    assert isinstance(sb, P.SenseBody)
    assert (sb.time, sb.view_quality, sb.view_width) == (52, "high", "normal")
    assert (sb.stamina, sb.effort, sb.capacity) == (7700.0, 1.0, 128350.0)
    assert sb.speed_amount == 0.0 and sb.speed_dir == pytest.approx(math.radians(20))
    assert sb.head_angle == pytest.approx(math.radians(-20))
    assert (sb.kick_count, sb.dash_count, sb.turn_count, sb.say_count, sb.turn_neck_count,
            sb.catch_count, sb.move_count, sb.change_view_count, sb.change_focus_count) == \
        (2, 33, 10, 0, 18, 0, 1, 3, 1)
    assert (sb.arm_movable, sb.arm_expires, sb.arm_target_dist, sb.arm_count) == (4, 19, 10.0, 1)
    assert sb.arm_target_dir == pytest.approx(math.radians(10))
    assert sb.focus_target == ("r", 1) and sb.focus_count == 1
    assert (sb.tackle_expires, sb.tackle_count) == (0, 0)
    assert sb.collisions == () and sb.foul_charged == 0 and sb.card == "none"
    assert sb.focus_point_dist == 5.0 and sb.focus_point_dir == pytest.approx(math.radians(10))


def test_sense_body_tackle_and_v17_and_strict_path():
    tackling = [P.parse(t) for t in _lines("sense_body") if "(tackle (expires 9)" in t]
    assert tackling and all(sb.tackle_expires == 9 and sb.tackle_count == 1 for sb in tackling)
    v17 = P.parse(_lines("sense_body", "realtime/player_A2_v17.txt")[0])
    assert v17.change_focus_count == 0 and v17.focus_point_dist == 0.0
    assert v17.view_width == "normal"
    for t in _lines("sense_body")[::10]:  # the regex path and the tree path agree
        assert P.parse(t) == P.parse(t.replace(" (", "  ("))
    coll = P.parse(_lines("sense_body")[0].replace("(collision none)", "(collision (ball) (post))"))
    assert coll.collisions == ("ball", "post")


def test_see_hand_checked():
    see = P.parse([t for t in _lines("see") if t.startswith("(see 1 ")][0])
    assert isinstance(see, P.See) and see.time == 1
    fc = see.landmarks[0]
    assert fc == P.SeenLandmark("f c", 10.0, 0.0, 0.0, 0.0)
    assert see.landmarks[1] == P.SeenLandmark("f r t", 70.8, math.radians(-29), None, None)
    assert len(see.landmarks) == 24
    assert "g r" in {lm.name for lm in see.landmarks}
    assert see.ball == P.SeenBall(0.5, 0.0, 0.0, 0.0)
    (p,) = see.players
    assert (p.team, p.unum, p.goalie, p.dist, p.direction) == ("TeamB", 1, False, 24.5,
                                                                math.radians(-11))
    assert (p.dist_chg, p.dir_chg, p.body_dir, p.head_dir, p.point_dir) == (0, 0, 0, 0, None)
    assert see.lines == (P.SeenLine("l r", 62.8, math.radians(90)),)
    far = P.parse([t for t in _lines("see") if '((p "TeamB") 24.5 -56)' in t][0])
    assert far.players[0][:5] == ("TeamB", None, False, 24.5, math.radians(-56))
    assert far.lines == (P.SeenLine("l b", 47.9, math.radians(-45)),)


def test_see_player_markers_and_close_objects():
    t = [t for t in _lines("see", "player_B.txt") if '-70 -20 t)' in t][0]
    p = P.parse(t).players[0]
    assert p.tackling and not p.kicked and p.unum == 1 and p.team == "TeamA"
    assert p.body_dir == pytest.approx(math.radians(-70))
    assert p.dist_chg == 0.0  # "-0"
    s = P.parse('(see 3 ((F) 2.5 170) ((B) 1.2 -120) ((p "Opp" 7 goalie) 12 5 0.2 -0.1 30 40 '
                '-15 k) ((p) 60 3) ((P) 0.9 150) ((p "Opp" 3) 5 5 10 y))')
    assert s.close == (P.SeenClose("F", 2.5, math.radians(170)),
                       P.SeenClose("B", 1.2, math.radians(-120)),
                       P.SeenClose("P", 0.9, math.radians(150)))
    g = s.players[0]
    assert g.goalie and g.kicked and g.unum == 7 and g.point_dir == pytest.approx(
        math.radians(-15))
    assert s.players[1].team is None and s.players[1].unum is None
    assert s.players[2].card == "yellow" and s.players[2].point_dir == pytest.approx(
        math.radians(10))
    assert s.ball is None and s.landmarks == ()
    assert P.parse("(see 7)") == P.See(7)


def test_params_for_agent_params():
    sp = P.parse(_lines("server_param")[0])
    # 200 pairs (the transcripts' README says 201, counting the head)
    assert isinstance(sp, P.ServerParam) and len(sp.params) == 200
    assert sp.params["ball_decay"] == 0.94 and sp.params["visible_angle"] == 90
    assert sp.params["landmark_file"] == "~/.rcssserver-landmark.xml"
    assert sp.params["fixed_teamname_l"] == "" and sp.params["quantize_step_l"] == 0.01
    assert ServerParams.from_dict(sp.params).visible_angle == pytest.approx(math.pi / 2)
    pp = P.parse(_lines("player_param")[0])
    assert isinstance(pp, P.PlayerParam) and len(pp.params) == 29
    types = [P.parse(t) for t in _lines("player_type")]
    assert [t.id for t in types] == list(range(18))
    assert all(len(t.params) == 30 for t in types)
    assert types[1].params["player_decay"] == 0.459309
    assert TypeParams.from_dict(types[1].params).player_decay == 0.459309
    # the strict path (odd spacing) reads the same dict
    assert P.parse(_lines("player_type")[3].replace(")(", ") (")) == types[3]


def test_hear_forms():
    hears = [P.parse(t) for t in _lines("hear")]
    assert hears[0] == P.Hear(0, "referee", "play_on")
    assert hears[1] == P.Hear(54, "self", "helloA")
    assert hears[2] == P.Hear(55, "opp", "helloB", math.radians(-18))
    assert hears[3] == P.Hear(56, "coach", "trainer_hi")
    assert hears[4] == P.Hear(71, "referee", "free_kick_l")
    assert P.parse('(hear 12 -30 our 7 "pass")') == P.Hear(12, "our", "pass", math.radians(-30), 7)
    assert P.parse("(hear 12 our 7)") == P.Hear(12, "our", None, None, 7)
    assert P.parse("(hear 12 opp)") == P.Hear(12, "opp", None)
    assert P.parse("(hear 3 online_coach_left (info (true)))").message == "(info (true))"
    tr = [P.parse(t) for t in _lines("hear", "trainer.txt")]
    assert tr[0] == P.Hear(0, "referee", "play_on")  # trainer order: (hear referee 0 play_on)
    assert P.Hear(53, "player", "helloA", None, 1, "TeamA") in tr


def test_small_messages():
    assert P.parse("(init l 1 before_kick_off)") == P.Init("l", 1, "before_kick_off")
    assert P.parse("(init r 11 play_on)") == P.Init("r", 11, "play_on")
    assert P.parse("(init ok)") == P.CoachInit(None)
    assert P.parse("(init l ok)") == P.CoachInit("l")
    assert P.parse("(reconnect r play_on)") == P.Reconnect("r", "play_on")
    assert P.parse("(change_player_type 1 3)") == P.ChangePlayerType(1, 3)
    assert P.parse("(change_player_type 1)") == P.ChangePlayerType(1, None)
    assert P.parse("(score 0 0 0)") == P.Score(0, 0, 0)
    assert P.parse("(ok synch_see)") == P.OkReply("synch_see")
    assert P.parse("(ok compression 1)") == P.OkReply("compression", "1")
    assert P.parse("(ok team_names (team l TeamA) (team r TeamB))\n").detail == \
        "(team l TeamA) (team r TeamB)"
    assert P.parse("(warning message_not_null_terminated)") == P.WarningReply(
        "message_not_null_terminated")
    assert P.parse("(error no_more_team)") == P.ErrorReply("no_more_team")
    assert P.parse("(think)") == P.Think()
    u = P.parse('(fullstate 5 (pmode play_on) ((b) 0 0 0 0))')    # tests/test_fullstate.py
    assert isinstance(u, P.FullState) and u.ball == P.FullStateBall(0.0, 0.0, 0.0, 0.0)
    u = P.parse('(clang (ver 8 8))')
    assert isinstance(u, P.Unknown) and u.kind == "clang"


def test_see_global_and_look():
    g = P.parse(_lines("see_global", "trainer.txt")[4])
    assert isinstance(g, P.SeeGlobal) and g.time == 2
    assert g.ball[3:7] == (-8.45909, 0.0174097, 0.978458, 0.0163651)
    a = g.players[0]
    assert (a.team, a.unum, a.x, a.y, a.markers) == ("TeamA", 1, -10.0, 0.0, ("k",))
    assert [n for n, _, _ in g.goals] == ["g r", "g l"]
    look = P.parse([t for t in _lines("ok", "trainer.txt") if t.startswith("(ok look 76")][0])
    lg = P.parse_look(look)
    assert lg.time == 76 and lg.players[1].neck == pytest.approx(math.radians(80))


@pytest.mark.parametrize("text,kind,pos", [
    ("(see 1 ((f c) 1 x))", "see", 7),
    ("(see 1 ((f c) 1 2)", "see", 18),
    ("(see 1 ((f c) 1 2)))", "see", 19),
    ("(see x ((f c) 1 2))", "see", 5),
    ("(see 1 ((f c) 1 nan))", "see", 7),
    ("(see 1 ((b) 1 2 3 1e400))", "see", 7),
    ("(see 1 ((zz) 1 2))", "see", 7),
    ("(sense_body 1 (view_mode high normal))", "sense_body", None),
    (_lines("sense_body")[0].replace("(stamina 8000", "(stamina a"), "sense_body", 47),
    ("(server_param (ball_decay 0.94) ((x) 1))", "server_param", 32),
    ("(player_type (player_decay 0.4))", "player_type", None),
    ("(hear 1)", "hear", 7),
    ("(score 1 2)", "score", None),
    ('(init l "x" play_on)', "init", None),
    ("(think 1)", "think", None),
    ("(foo (bar)", "foo", 10),
    ("", None, 0),
    ("see 1", None, 0),
])
def test_malformed_names_kind_and_position(text, kind, pos):
    with pytest.raises(P.ProtocolError) as e:
        P.parse(text)
    assert e.value.kind == kind
    if pos is not None:
        assert e.value.position is not None
        if pos:
            assert e.value.position == pos
    assert (kind or "message") in str(e.value)


def test_non_str_and_huge():
    with pytest.raises(P.ProtocolError):
        P.parse(b"(think)")  # type: ignore[arg-type]
    with pytest.raises(P.ProtocolError, match="longer than"):
        P.parse("(see 1 " + "((f c) 1 2) " * 10000 + ")")
    with pytest.raises(P.ProtocolError, match="nesting"):
        P.parse("(a " * 40 + ")" * 40)


_SAMPLES = [t for _, _, t in WHOLE]


def _finite(msg) -> bool:
    vals: list = []
    if isinstance(msg, P.See):
        groups = [msg.landmarks, msg.lines, msg.players, msg.close,
                  [msg.ball] if msg.ball else []]
        vals = [x for g in groups for o in g for x in o if isinstance(x, float)]
    elif isinstance(msg, P.SenseBody):
        vals = [getattr(msg, f) for f in msg.__slots__ if isinstance(getattr(msg, f), float)]
    return all(math.isfinite(v) for v in vals)


def _parse_only_protocol_error(text: str) -> None:
    try:
        msg = P.parse(text)
    except P.ProtocolError as e:
        assert str(e).startswith("malformed")
    else:
        assert isinstance(msg, P.Message) and _finite(msg)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(_SAMPLES), st.data())
def test_fuzz_truncated_and_mutated(text, data):
    cut = data.draw(st.integers(0, len(text)))
    _parse_only_protocol_error(text[:cut])
    i = data.draw(st.integers(0, len(text)))
    ins = data.draw(st.sampled_from(["(", ")", '"', " ", "nan", "inf", "1e400", "-", "((", "t",
                                     "\0", "\u00e9", "goalie", ") (("]))
    _parse_only_protocol_error(text[:i] + ins + text[i:])
    j = data.draw(st.integers(0, max(0, len(text) - 1)))
    _parse_only_protocol_error(text[:j] + text[j + 1:])


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet=st.sampled_from(list('()" abcfglpt0123456789.-enai\n')), max_size=200))
def test_fuzz_garbage(text):
    _parse_only_protocol_error(text)
    _parse_only_protocol_error("(see 1 " + text + ")")
    _parse_only_protocol_error("(sense_body 1 " + text + ")")


@settings(max_examples=30, deadline=None)
@given(st.integers(1, 2000), st.sampled_from(["(", "((f c) 1 2) ", "x", ")"]))
def test_fuzz_huge_and_deep(n, piece):
    _parse_only_protocol_error("(see 1 " + piece * n + ")")
    _parse_only_protocol_error(piece * n)


# ------------------------------------------------------------------------------ wire


def test_decode_datagram():
    assert P.decode_datagram(b"(think)\0") == "(think)"
    assert P.decode_datagram(b"(ok recover)\n\0") == "(ok recover)"
    assert P.decode_datagram(b"(hear 1 self \"\xff\")\0").endswith('"\ufffd")')


def test_encode_commands_nul_size_and_done_alone():
    dgs = P.encode_commands([Dash(80.0), TurnNeck(math.radians(20)), Raw("(done)")])
    assert dgs == [b"(dash 80 0)(turn_neck 20)\0", b"(done)\0"]
    many = P.encode_commands([Turn(math.radians(30))] * 2000)
    assert len(many) > 1
    assert all(d.endswith(b"\0") and d.count(b"\0") == 1 for d in many)
    assert all(len(d) <= P.MAX_DATAGRAM_BYTES for d in many)
    assert b"".join(d[:-1] for d in many) == b"(turn 30)" * 2000
    assert P.encode_commands([]) == []
    with pytest.raises(ValueError):
        P.encode_datagram("x" * 8191)
    with pytest.raises(ValueError):
        P.encode_datagram("(say a\0b)")
    assert len(P.encode_datagram("x" * 8190)) == 8191
