"""The trainer's see_global fast path (agent.protocol.parser._fast_see_global) builds the same
message as the strict tree reader on every see_global of the real-server transcripts."""
from __future__ import annotations

from pathlib import Path

import pytest

from agent import protocol as P
from agent.protocol import parser
from agent.protocol.sexp import read

DATA = Path(__file__).parent / "data"


def _see_globals() -> list[str]:
    out = []
    for f in sorted(DATA.rglob("*.txt")):
        for ln in f.read_text().splitlines():
            ln = ln[5:] if ln.startswith("recv ") else ln
            ln = ln.split("   [from port")[0]
            if ln.startswith("(see_global"):
                out.append(ln)
    return out


LINES = _see_globals()


def _strict(text: str):
    t = read(text, "see_global")
    return parser._see_global_from(t, 2, int(t[1]), "see_global", text)


def test_there_are_many_with_markers_and_goalies():
    assert len(LINES) > 100
    assert any(" k)" in t for t in LINES) and any(" t)" in t for t in LINES)
    assert any(" goalie)" in t for t in LINES) and any("-130 t)" in t for t in LINES)


@pytest.mark.parametrize("text", LINES)
def test_fast_equals_strict(text):
    fast = parser._fast_see_global(text)
    assert fast is not None
    assert fast == _strict(text) == P.parse(text)


def test_other_forms_fall_back_to_the_reader():
    text = LINES[0]
    odd = text.replace(" ((b)", "  ((b)")
    assert parser._fast_see_global(odd) is None and P.parse(odd) == P.parse(text)
    with pytest.raises(P.ProtocolError):
        P.parse(text.replace("((b) ", "((b) nan ", 1))
    with pytest.raises(P.ProtocolError):
        P.parse('(see_global 3 ((p "A" 1) 1 2 3))')
