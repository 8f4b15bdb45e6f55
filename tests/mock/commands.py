"""Parsing of player and trainer datagrams the way rcssserver 19 parses them.

Player commands follow the server's flex lexer and bison grammar
(``src/player_command_tok.lpp``, ``src/player_command_parser.ypp``): a datagram is one or
more commands; each command takes effect as soon as it is recognised, so in
``(dash 50)(foo)`` the dash is done before the parse fails; any failure gives one
``(error illegal_command_form)`` and ends the datagram. Numbers are ``[+-]?digits``,
``[+-]?digits?.digits`` or those with an exponent; keywords win over words of the same length
(flex's first-rule tie-break), and ``(say ...)`` is one greedy token.

Trainer commands follow ``Coach::parse_command`` (``sscanf`` based, ``src/coach.cpp``).
"""
from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass


class IllegalCommand(ValueError):
    """A datagram the server answers with ``(error illegal_command_form)``."""


@dataclass(frozen=True)
class Cmd:
    """One parsed player command: ``name`` as the server's builder calls it, ``args``."""

    name: str
    args: tuple = ()


_KEYWORDS = {
    "dash", "turn", "turn_neck", "change_focus", "kick", "long_kick", "catch", "say",
    "sense_body", "score", "move", "change_view", "compression", "bye", "done", "pointto",
    "attentionto", "tackle", "clang", "ear", "synch_see", "gaussian_see", "narrow", "normal",
    "wide", "low", "high", "on", "off", "our", "opp", "left", "right", "l", "r", "partial",
    "complete", "p", "c", "ver", "true", "false",
}
_SAY_CHARS = r"[0-9A-Za-z().+\-*/?<>_ ]"
_UNQ_SAY = re.compile(r"\(say " + _SAY_CHARS + r"+\)")
_QSTR = re.compile(r'"' + _SAY_CHARS + r'+"')
_STR = re.compile(r"[\-_a-zA-Z0-9]+")
_EXP = re.compile(r"(?:[+\-]?[0-9]*\.[0-9]+|[+\-]?[0-9]+)[eE][+\-]?[0-9]+")
_REAL = re.compile(r"[+\-]?[0-9]*\.[0-9]+")
_INT = re.compile(r"[+\-]?[0-9]+")
_WS = re.compile(r"[ \t\n]+")


@dataclass(frozen=True)
class _Tok:
    kind: str  # "(", ")", "kw", "int", "real", "str", "say"
    text: str
    value: object = None


def _lex(text: str) -> Iterator[_Tok]:
    pos, n = 0, len(text)
    while pos < n:
        ch = text[pos]
        m = _WS.match(text, pos)
        if m:
            pos = m.end()
            continue
        if ch == "(":
            m = _UNQ_SAY.match(text, pos)
            if m:
                pos = m.end()
                yield _Tok("say", m.group(), m.group()[5:-1])
                continue
            pos += 1
            yield _Tok("(", ch)
            continue
        if ch == ")":
            pos += 1
            yield _Tok(")", ch)
            continue
        if ch == '"':
            m = _QSTR.match(text, pos)
            if not m:
                raise IllegalCommand(f"bad character {ch!r} at {pos}")
            pos = m.end()
            yield _Tok("str", m.group(), m.group())
            continue
        ms = _STR.match(text, pos)
        best = None
        for kind, rx in (("int", _INT), ("real", _REAL), ("real", _EXP)):
            mn = rx.match(text, pos)
            if mn and (best is None or mn.end() > best[1].end()):
                best = (kind, mn)
        if best and (ms is None or best[1].end() >= ms.end()):
            kind, mn = best
            word = mn.group()
            pos = mn.end()
            yield _Tok(kind, word, int(word) if kind == "int" else float(word))
            continue
        if ms:
            word = ms.group()
            pos = ms.end()
            yield _Tok("kw" if word in _KEYWORDS else "str", word, word)
            continue
        raise IllegalCommand(f"bad character {ch!r} at {pos}")


class _Tokens:
    def __init__(self, text: str) -> None:
        self._it = _lex(text)
        self._peek: _Tok | None = None
        self._done = False

    def peek(self) -> _Tok | None:
        if self._peek is None and not self._done:
            try:
                self._peek = next(self._it)
            except StopIteration:
                self._done = True
        return self._peek

    def next(self) -> _Tok:
        t = self.peek()
        if t is None:
            raise IllegalCommand("unexpected end of message")
        self._peek = None
        return t

    def expect(self, kind: str, text: str | None = None) -> _Tok:
        t = self.next()
        if t.kind != kind or (text is not None and t.text != text):
            raise IllegalCommand(f"expected {text or kind}, got {t.text!r}")
        return t

    def number(self) -> float:
        t = self.next()
        if t.kind not in ("int", "real"):
            raise IllegalCommand(f"expected a number, got {t.text!r}")
        return float(t.value)  # type: ignore[arg-type]

    def integer(self) -> int:
        t = self.next()
        if t.kind != "int":
            raise IllegalCommand(f"expected an integer, got {t.text!r}")
        return int(t.value)  # type: ignore[arg-type]

    def kw(self, *words: str) -> str:
        t = self.next()
        if t.kind != "kw" or t.text not in words:
            raise IllegalCommand(f"expected one of {words}, got {t.text!r}")
        return t.text

    def close(self) -> None:
        self.expect(")")


_TEAM_SIDES = {"our": "our", "opp": "opp", "left": "l", "l": "l", "right": "r", "r": "r"}


def _command(ts: _Tokens) -> Cmd:
    t = ts.next()
    if t.kind == "say":
        return Cmd("say", (t.value,))
    if t.kind != "(":
        raise IllegalCommand(f"expected '(', got {t.text!r}")
    head = ts.next()
    if head.kind != "kw":
        raise IllegalCommand(f"unknown command {head.text!r}")
    name = head.text
    if name == "dash":
        nxt = ts.peek()
        if nxt is not None and nxt.kind == "(":
            legs: dict[str, tuple[float, float]] = {}
            while True:
                ts.expect("(")
                leg = ts.kw("l", "left", "r", "right")[0]
                if leg in legs:
                    raise IllegalCommand("the same leg twice in one dash")
                legs[leg] = (ts.number(), ts.number())
                ts.close()
                nxt = ts.peek()
                if nxt is None or nxt.kind != "(" or len(legs) == 2:
                    break
            ts.close()
            return Cmd("dash_legs", (legs.get("l"), legs.get("r")))
        power = ts.number()
        nxt = ts.peek()
        if nxt is not None and nxt.kind in ("int", "real"):
            direction = ts.number()
            ts.close()
            return Cmd("dash", (power, direction))
        ts.close()
        return Cmd("dash", (power, 0.0))
    if name in ("turn", "turn_neck", "catch"):
        v = ts.number()
        ts.close()
        return Cmd(name, (v,))
    if name in ("kick", "long_kick", "move", "change_focus"):
        a, b = ts.number(), ts.number()
        ts.close()
        return Cmd(name, (a, b))
    if name in ("sense_body", "score", "bye", "done", "synch_see", "gaussian_see"):
        ts.close()
        return Cmd(name)
    if name == "say":
        s = ts.expect("str")
        ts.close()
        return Cmd("say", (s.text.strip('"'),))
    if name == "change_view":
        width = ts.kw("narrow", "normal", "wide")
        nxt = ts.peek()
        if nxt is not None and nxt.kind == "kw" and nxt.text in ("low", "high"):
            quality = ts.kw("low", "high")
            ts.close()
            return Cmd("change_view", (width, quality))
        ts.close()
        return Cmd("change_view", (width, None))
    if name == "compression":
        level = ts.integer()
        ts.close()
        return Cmd("compression", (level,))
    if name == "pointto":
        nxt = ts.peek()
        if nxt is not None and nxt.kind == "kw" and nxt.text == "off":
            ts.next()
            ts.close()
            return Cmd("pointto", (False, 0.0, 0.0))
        a, b = ts.number(), ts.number()
        ts.close()
        return Cmd("pointto", (True, a, b))
    if name == "attentionto":
        t = ts.next()
        if t.kind == "kw" and t.text == "off":
            ts.close()
            return Cmd("attentionto", (False, None, None, 0))
        if t.kind == "kw" and t.text in _TEAM_SIDES:
            unum = ts.integer()
            ts.close()
            return Cmd("attentionto", (True, _TEAM_SIDES[t.text], None, unum))
        if t.kind == "str":
            unum = ts.integer()
            ts.close()
            return Cmd("attentionto", (True, None, t.text, unum))
        raise IllegalCommand(f"bad attentionto target {t.text!r}")
    if name == "tackle":
        v = ts.number()
        nxt = ts.peek()
        foul = False
        if nxt is not None and nxt.kind == "kw" and nxt.text in ("on", "off", "true", "false"):
            foul = ts.next().text in ("on", "true")
        ts.close()
        return Cmd("tackle", (v, foul))
    if name == "clang":
        ts.expect("(")
        ts.kw("ver")
        a, b = ts.integer(), ts.integer()
        ts.close()
        ts.close()
        return Cmd("clang", (a, b))
    if name == "ear":
        ts.expect("(")
        on = ts.kw("on", "off") == "on"
        team_side = team_name = mode = None
        t = ts.next()
        if t.kind == "kw" and t.text in _TEAM_SIDES:
            team_side = _TEAM_SIDES[t.text]
            t = ts.next()
        elif t.kind == "str":
            team_name = t.text
            t = ts.next()
        if t.kind == "kw" and t.text in ("partial", "p", "complete", "c"):
            mode = "partial" if t.text in ("partial", "p") else "complete"
            t = ts.next()
        if t.kind != ")":
            raise IllegalCommand("bad ear command")
        ts.close()
        return Cmd("ear", (on, team_side, team_name, mode))
    raise IllegalCommand(f"unknown command {name!r}")


def parse_player(text: str) -> Iterator[Cmd]:
    """Yield the commands of one player datagram (text without its NUL) one by one; raises
    ``IllegalCommand`` where the server's parser fails (after yielding the ones before)."""
    ts = _Tokens(text)
    if ts.peek() is None:
        raise IllegalCommand("empty message")
    while ts.peek() is not None:
        yield _command(ts)


# ----------------------------------------------------------------------------- trainer

_COM = re.compile(r"\s*\(\s*([-0-9a-zA-Z.+*/?<>_]+)")
_MODE_ARG = re.compile(r"\s*\(\s*change_mode\s+([-0-9a-zA-Z.+*/?<>_]+)\s*\)")
_ONOFF_ARG = re.compile(r"\s*\(\s*(?:ear|eye)\s+([^ ()]+)\s*\)")
_MOVE_OBJ = re.compile(r"\s*\(\s*move\s*\(\s*([^)]+)\)")
_LF = re.compile(r"\s*([+\-]?(?:inf(?:inity)?|nan"
                 r"|(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+\-]?[0-9]+)?))", re.IGNORECASE)
_PLAYER_OBJ = re.compile(r"player\s+(\S+)\s+([+\-]?[0-9]+)")
_CPT = re.compile(r"\s*\(\s*change_player_type\s+(\S+)\s+([+\-]?[0-9]+)\s+([+\-]?[0-9]+)\s*\)")
_SAY = re.compile(r"\s*\(\s*(\S+)\s+([-0-9a-zA-Z ().+*/?<>_]+)")
_COMPRESSION = re.compile(r"\s*\(\s*compression\s+([+\-]?[0-9]+)\s*\)")


@dataclass(frozen=True)
class TrainerCmd:
    """One parsed trainer command, or an immediate reply in ``error``."""

    name: str
    args: tuple = ()
    error: str | None = None


def parse_trainer(text: str) -> TrainerCmd:
    """Parse a trainer (offline coach) datagram as ``Coach::parse_command`` does."""
    m = _COM.match(text)
    if not m:
        return TrainerCmd("", error="(error illegal_command_form)")
    com = m.group(1)
    if com in ("start", "look", "team_names", "recover", "check_ball", "done"):
        return TrainerCmd(com)
    if com == "change_mode":
        mm = _MODE_ARG.match(text)
        if not mm:
            return TrainerCmd(com, error="(error illegal_command_form)")
        return TrainerCmd(com, (mm.group(1),))
    if com in ("ear", "eye"):
        mm = _ONOFF_ARG.match(text)
        if not mm:
            return TrainerCmd(com, error="(error illegal_command_form)")
        return TrainerCmd(com, (mm.group(1),))
    if com == "move":
        mm = _MOVE_OBJ.match(text)
        if not mm:
            return TrainerCmd(com, error="(error illegal_object_form)")
        obj = mm.group(1)
        pos = mm.end()
        values: list[float] = []
        while len(values) < 5:
            mv = _LF.match(text, pos)
            if not mv:
                break
            values.append(float(mv.group(1)))
            pos = mv.end()
        n = 1 + len(values)
        if n < 3 or any(v != v for v in values):
            return TrainerCmd(com, error="(error illegal_object_form)")
        if obj.strip() == "ball":
            if n == 5:
                return TrainerCmd(com, error="(error illegal_command_form)")
            return TrainerCmd("move_ball", tuple(values))
        mp = _PLAYER_OBJ.fullmatch(obj.strip())
        if not mp or not 1 <= int(mp.group(2)) <= 11:
            return TrainerCmd(com, error="(error illegal_object_form)")
        if n == 5:
            return TrainerCmd(com, error="(error illegal_command_form)")
        return TrainerCmd("move_player", (mp.group(1), int(mp.group(2))) + tuple(values))
    if com == "say":
        mm = _SAY.match(text)
        if not mm:
            return TrainerCmd(com, error="(error illegal_command_form)")
        msg = mm.group(2)
        if msg.endswith(")"):
            msg = msg[:-1]
        return TrainerCmd(com, (msg,))
    if com == "change_player_type":
        mm = _CPT.match(text)
        if not mm:
            return TrainerCmd(com, error="(error illegal_command_form)")
        return TrainerCmd(com, (mm.group(1), int(mm.group(2)), int(mm.group(3))))
    if com == "compression":
        mm = _COMPRESSION.match(text)
        if not mm:
            return TrainerCmd(com, error="(error illegal_command_form)")
        return TrainerCmd(com, (int(mm.group(1)),))
    return TrainerCmd(com, error="(error unknown_command)")
