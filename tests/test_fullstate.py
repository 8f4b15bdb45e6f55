"""The ``fullstate`` parser on messages captured from rcssserver 19.0.0
(tests/data/fullstate_v19.txt): the fast path and the strict reader agree, values and frames."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from agent import protocol as P
from agent.protocol import fullstate as F
from agent.protocol.sexp import read

DATA = Path(__file__).parent / "data" / "fullstate_v19.txt"


def _messages(head: str) -> list[str]:
    return [ln for ln in DATA.read_text().splitlines() if ln.startswith(head)]


FULL = _messages("(fullstate")


def _strict(text: str) -> F.FullState:
    """The strict reader's message (the fast path bypassed)."""
    orig = F._fast
    try:
        F._fast = lambda _t: None
        return F.parse_fullstate(text)
    finally:
        F._fast = orig


def test_the_sample_has_the_interesting_cases():
    assert len(FULL) >= 10
    assert any(" g 0)" in t for t in FULL) and any(" t)" in t for t in FULL)
    assert any(" k)" in t for t in FULL) and any("(movable 4)" in t for t in FULL)


@pytest.mark.parametrize("text", FULL)
def test_fast_path_equals_strict_reader(text):
    fast = F._fast(text)
    assert fast is not None, "the server's canonical form takes the fast path"
    assert fast == _strict(text) == P.parse(text)


def test_values_of_one_message():
    msg = P.parse(next(t for t in FULL if t.startswith("(fullstate 2 ") and "(movable 4)" in t))
    assert isinstance(msg, P.FullState) and msg.KIND == "fullstate"
    assert (msg.time, msg.play_mode, msg.view_quality, msg.view_width) == (2, "play_on", "high", "normal")
    assert msg.counts == (0,) * 9 and msg.score == (0, 0)
    assert msg.arm == (4, 19, 10.0, pytest.approx(math.radians(20)), 1)
    assert msg.ball == P.FullStateBall(8.34426, 3.8938, -1.08682, -0.757573)
    dribbler, goalie, defender = msg.players
    assert (dribbler.side, dribbler.unum, dribbler.goalie, dribbler.state) == ("l", 1, False, "k")
    assert dribbler.body == pytest.approx(math.radians(30))
    assert (goalie.side, goalie.unum, goalie.goalie, goalie.type_id) == ("r", 1, True, 0)
    assert goalie.body == pytest.approx(math.pi)
    assert (defender.x, defender.y, defender.body) == (10.0, 5.0, pytest.approx(math.radians(-150)))
    assert defender.tackling and defender.point_dist == 10.0
    assert defender.point_dir == pytest.approx(math.radians(20), abs=1e-6)   # radians on the wire
    assert (defender.stamina, defender.effort, defender.recovery, defender.capacity) == \
        (8000.0, 1.0, 1.0, 130600.0)
    assert msg.player("r", 2) is defender and msg.player("l", 5) is None


def test_right_side_is_not_mirrored():
    """The right-side player's fullstate and the trainer's see_global of the same cycle give the
    same absolute coordinates, and a dash along body 30 deg moves it along +30 deg."""
    full = P.parse(next(t for t in FULL if t.startswith("(fullstate 5 ")))
    seen = P.parse(_messages("(see_global 5 ")[0])
    me = full.player("r", 1)
    ref = next(p for p in seen.players if p.team == "Defenders")
    assert (me.x, me.y, me.vx, me.vy) == (ref.x, ref.y, ref.vx, ref.vy)
    assert me.body == pytest.approx(ref.body) == pytest.approx(math.radians(30))
    assert math.degrees(math.atan2(me.vy, me.vx)) == pytest.approx(30, abs=5)
    assert (full.ball.x, full.ball.y) == (seen.ball.x, seen.ball.y)
    assert F.own_attack_angle("r") == math.pi and F.own_attack_angle("l") == 0.0


@pytest.mark.parametrize("bad", [
    "(fullstate x (pmode play_on))",
    "(fullstate 3 ((b) 1 2 3))",
    "(fullstate 3 ((p l 1 0) 1 2 3 4 5 6 (focus_point 0 0)))",
    "(fullstate 3 ((p q 1 0) 1 2 3 4 5 6 (focus_point 0 0) (stamina 1 1 1 1)))",
    "(fullstate 3 ((p l 1 0) 1 2 nan 4 5 6 (focus_point 0 0) (stamina 1 1 1 1)))",
    "(fullstate 3 (weird 1))",
    "(fullstate 3 (pmode play_on)",
])
def test_malformed_raises_protocol_error(bad):
    with pytest.raises(P.ProtocolError):
        P.parse(bad)


def test_whitespace_variant_reads_the_same():
    text = FULL[0]
    assert P.parse(text.replace(" ((b)", "  ((b)")) == P.parse(text)
    assert read(text)[0] == "fullstate"
