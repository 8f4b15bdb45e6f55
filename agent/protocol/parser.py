"""Text of one server message -> one typed message (see :mod:`agent.protocol.messages`).

``parse`` dispatches on the message head. The hot messages have fast paths built from C-level
string operations (``see``: ``str.split`` on the object separator; ``sense_body`` and the param
messages: one compiled regular expression each). Anything the fast path does not accept goes to
the strict generic reader (:mod:`agent.protocol.sexp`), which either builds the same message
from the tree (e.g. unusual white space) or raises :class:`ProtocolError` with the position.
Directions become radians here (the wire's integer degrees); nowhere else converts them.
"""
from __future__ import annotations

import math
import re
from typing import Callable

from agent.protocol import messages as m
from agent.protocol._common import D2R as _D2R
from agent.protocol._common import arity as _arity
from agent.protocol._common import find as _find
from agent.protocol._common import integer as _int
from agent.protocol._common import num as _num
from agent.protocol._common import show as _show
from agent.protocol._common import unparse as _unparse
from agent.protocol._common import word as _word
from agent.protocol.errors import ProtocolError
from agent.protocol.see import MARKERS as _MARKERS
from agent.protocol.see import parse_see
from agent.protocol.fullstate import parse_fullstate
from agent.protocol.sense_body import parse_sense_body
from agent.protocol.sexp import Quoted, read

#: Longer text is refused outright (the server's longest message, server_param, is ~5.5 kB;
#: a UDP datagram from rcssserver is at most 8 kB).
MAX_MESSAGE_CHARS = 65536

_HEAD = re.compile(r"\(([^\s()\"]+)")


def parse(text: str) -> m.Message:
    """Parse one message (without its NUL terminator) into its typed message.

    Surrounding white space is ignored. A well-formed message of a kind this layer does not
    interpret gives :class:`~agent.protocol.messages.Unknown`. Malformed text raises
    :class:`ProtocolError` (and nothing else), naming the message kind and position.
    """
    if not isinstance(text, str):
        raise ProtocolError(f"expected str, got {type(text).__name__}")
    kind = None
    try:
        if text[:5] == "(see " and text[-1:] == ")" and len(text) <= MAX_MESSAGE_CHARS:
            kind = "see"
            return parse_see(text)  # the hot path first
        if len(text) > MAX_MESSAGE_CHARS:
            raise ProtocolError(f"message of {len(text)} characters is longer than "
                                f"{MAX_MESSAGE_CHARS}", position=MAX_MESSAGE_CHARS)
        text = text.strip()
        hm = _HEAD.match(text)
        if hm is None:
            if not text:
                raise ProtocolError("empty message", position=0)
            raise ProtocolError("a message starts with '(' and a kind", position=0)
        kind = hm.group(1)
        handler = _HANDLERS.get(kind)
        if handler is None:
            read(text, kind)  # must at least be well formed
            return m.Unknown(kind=kind, text=text)
        return handler(text)
    except ProtocolError:
        raise
    except (ValueError, IndexError, KeyError, TypeError, AttributeError, OverflowError) as e:
        # A defect a typed builder noticed without a position (a safety net: the builders
        # raise ProtocolError themselves for everything they check).
        raise ProtocolError(f"{type(e).__name__}: {e}", kind=kind) from None


# --------------------------------------------------------------------------- params

_PVAL = r'(?:"[^"]*"|[^\s()"]+)'
_PARAMS_MSG = re.compile(r"\((server_param|player_param|player_type)((?: ?\(\w+ " + _PVAL
                         + r"\))*)\s*\)")
_PARAM = re.compile(r'\((\w+) ("[^"]*"|[^\s()"]+)\)')


def _param_value(raw: str) -> m.ParamValue:
    if raw[:1] == '"':
        return raw[1:-1]
    try:
        return int(raw)
    except ValueError:
        pass
    try:
        v = float(raw)
    except ValueError:
        return raw
    if v != v or v in (math.inf, -math.inf):
        return raw
    return v


def _params(text: str, kind: str) -> dict[str, m.ParamValue]:
    g = _PARAMS_MSG.fullmatch(text)
    if g is not None and g.group(1) == kind:
        return {k: _param_value(v) for k, v in _PARAM.findall(g.group(2))}
    tree = read(text, kind)
    out: dict[str, m.ParamValue] = {}
    for item in tree[1:]:
        if (not isinstance(item, list) or len(item) != 2 or isinstance(item[0], (list, Quoted))
                or isinstance(item[1], list)):
            raise ProtocolError(f"parameter {_show(item)[:60]} is not (name value)", kind=kind,
                                position=_find(text, item))
        v = item[1]
        out[item[0]] = str(v) if isinstance(v, Quoted) else _param_value(v)
    return out


def _parse_server_param(text: str) -> m.ServerParam:
    return m.ServerParam(_params(text, "server_param"))


def _parse_player_param(text: str) -> m.PlayerParam:
    return m.PlayerParam(_params(text, "player_param"))


def _parse_player_type(text: str) -> m.PlayerType:
    p = _params(text, "player_type")
    tid = p.get("id")
    if not isinstance(tid, int):
        raise ProtocolError(f"missing or non-integer (id N): {tid!r}", kind="player_type",
                            position=_find(text, "(id"))
    return m.PlayerType(tid, p)


# --------------------------------------------------------------------------- small messages

def _parse_init(text: str) -> m.Message:
    kind = "init"
    t = read(text, kind)
    if len(t) == 4 and t[3] != "ok":
        side = _word(t[1], kind, "side", text)
        if side not in ("l", "r"):
            raise ProtocolError(f"side must be l or r, got {side!r}", kind=kind,
                                position=_find(text, side))
        return m.Init(side, _int(t[2], kind, "unum", text), _word(t[3], kind, "play mode", text))
    if len(t) == 2 and t[1] == "ok":
        return m.CoachInit(None)
    if len(t) == 3 and t[2] == "ok":
        return m.CoachInit(_word(t[1], kind, "side", text))
    raise ProtocolError(f"expected (init SIDE UNUM PLAYMODE), got {_show(t)[:60]}", kind=kind,
                        position=0)


def _parse_reconnect(text: str) -> m.Reconnect:
    kind = "reconnect"
    t = read(text, kind)
    _arity(t, kind, 3, text)
    return m.Reconnect(_word(t[1], kind, "side", text), _word(t[2], kind, "play mode", text))


def _parse_change_player_type(text: str) -> m.ChangePlayerType:
    kind = "change_player_type"
    t = read(text, kind)
    _arity(t, kind, (2, 3), text)
    return m.ChangePlayerType(_int(t[1], kind, "unum", text),
                              _int(t[2], kind, "type", text) if len(t) == 3 else None)


def _parse_score(text: str) -> m.Score:
    kind = "score"
    t = read(text, kind)
    _arity(t, kind, 4, text)
    return m.Score(_int(t[1], kind, "time", text), _int(t[2], kind, "ours", text),
                   _int(t[3], kind, "theirs", text))


def _reply(text: str, kind: str):
    t = read(text, kind)
    if len(t) < 2:
        raise ProtocolError("missing the reason/command", kind=kind, position=len(text) - 1)
    head = _word(t[1], kind, "reason", text)
    detail = " ".join(_unparse(a) for a in t[2:])
    return head, detail


def _parse_ok(text: str) -> m.OkReply:
    return m.OkReply(*_reply(text, "ok"))


def _parse_warning(text: str) -> m.WarningReply:
    return m.WarningReply(*_reply(text, "warning"))


def _parse_error(text: str) -> m.ErrorReply:
    return m.ErrorReply(*_reply(text, "error"))


def _parse_think(text: str) -> m.Think:
    if text != "(think)":
        t = read(text, "think")
        _arity(t, "think", 1, text)
    return m.Think()


def _message_text(a: object) -> str:
    return str(a) if isinstance(a, str) else _unparse(a)


def _parse_hear(text: str) -> m.Hear:
    kind = "hear"
    t = read(text, kind)
    if len(t) < 3:
        raise ProtocolError(f"expected (hear T SENDER ...), got {_show(t)[:60]}", kind=kind,
                            position=len(text) - 1)
    a1 = t[1]
    # trainer form: (hear referee T MSG)
    if a1 == "referee" and len(t) == 4:
        return m.Hear(_int(t[2], kind, "time", text), "referee", _message_text(t[3]))
    time = _int(a1, kind, "time", text)
    s = t[2]
    rest = t[3:]
    if isinstance(s, list):  # trainer: (hear T (p "TEAM" N) "msg")
        team = str(s[1]) if len(s) > 1 and isinstance(s[1], str) else None
        unum = _int(s[2], kind, "unum", text) if len(s) > 2 else None
        _arity(t, kind, 4, text)
        return m.Hear(time, "player", _message_text(t[3]), None, unum, team)
    if isinstance(s, Quoted):
        raise ProtocolError(f"sender {_show(s)} is a string", kind=kind, position=_find(text, s))
    if s in ("referee", "self", "coach", "online_coach_left", "online_coach_right"):
        _arity(t, kind, 4, text)
        return m.Hear(time, s, _message_text(t[3]))
    if s == "our":  # short form (hear T our UNUM)
        _arity(t, kind, 4, text)
        return m.Hear(time, "our", None, None, _int(t[3], kind, "unum", text))
    if s == "opp":
        _arity(t, kind, 3, text)
        return m.Hear(time, "opp", None)
    direction = _num(s, kind, "sender (a direction or a name)", text) * _D2R
    if rest and rest[0] == "our":
        _arity(t, kind, 6, text)
        return m.Hear(time, "our", _message_text(t[5]), direction, _int(t[4], kind, "unum", text))
    if rest and rest[0] == "opp":
        _arity(t, kind, 5, text)
        return m.Hear(time, "opp", _message_text(t[4]), direction)
    _arity(t, kind, 4, text)
    return m.Hear(time, "player", _message_text(t[3]), direction)


def _global_obj(obj: list, kind: str, text: str) -> tuple[str, object]:
    if not isinstance(obj, list) or len(obj) < 2 or not isinstance(obj[0], list) or not obj[0]:
        raise ProtocolError(f"object {_show(obj)[:60]} is not ((name) values...)", kind=kind,
                            position=_find(text, obj))
    name = obj[0]
    vals = [a for a in obj[1:] if not (isinstance(a, str) and a in _MARKERS)]
    markers = tuple(a for a in obj[1:] if isinstance(a, str) and a in _MARKERS)
    nums = [_num(a, kind, f"object {_show(name)}", text) for a in vals]
    head = name[0]
    if head == "g":
        if len(nums) != 2:
            raise ProtocolError(f"goal {_show(name)} needs x y", kind=kind,
                                position=_find(text, obj))
        return "g", (" ".join(map(str, name)), nums[0], nums[1])
    if head == "b":
        if len(nums) != 4:
            raise ProtocolError("ball needs x y vx vy", kind=kind, position=_find(text, obj))
        return "b", m.GlobalObject(None, None, False, *nums)
    if head == "p":
        if len(nums) not in (6, 7) or len(name) < 3:
            raise ProtocolError(f"player {_show(name)} needs x y vx vy body neck [point]",
                                kind=kind, position=_find(text, obj))
        goalie = len(name) > 3 and name[3] in ("goalie", "g")
        return "p", m.GlobalObject(str(name[1]), _int(name[2], kind, "unum", text), goalie,
                                   nums[0], nums[1], nums[2], nums[3], nums[4] * _D2R,
                                   nums[5] * _D2R, markers)
    raise ProtocolError(f"unknown object {_show(name)}", kind=kind, position=_find(text, obj))


def _see_global_from(tree: list, start: int, time: int, kind: str, text: str) -> m.SeeGlobal:
    ball = None
    players = []
    goals = []
    for obj in tree[start:]:
        what, o = _global_obj(obj, kind, text)
        if what == "b":
            ball = o
        elif what == "p":
            players.append(o)
        else:
            goals.append(o)
    return m.SeeGlobal(time, ball, tuple(players), tuple(goals))


def _sg_object(g: str) -> str:
    """One see_global object; ``g`` opens a group ("(" capturing, "(?:" not)."""
    n = g + r"[^\s()]+)"
    return (r" \(\((?:" + g + r"g [lr])\) " + n + " " + n + r"|b\) " + " ".join([n] * 4)
            + r'|p "' + g + r'[^"]*)" ' + g + r"\d+)" + g + r" goalie)?\) " + " ".join([n] * 6)
            + "(?: " + g + r"[-+.\d][^\s()]*))?" + g + r"(?: [tkfyr])*))\)")


_SG_OBJ_RE = re.compile(_sg_object("("))
_SG_ALL_RE = re.compile(r"\(see_global (\d+)((?:" + _sg_object("(?:") + r")*)\)")


def _fin(tok: str) -> float:
    v = float(tok)
    if v - v != 0.0:
        raise ValueError(tok)
    return v


def _fast_see_global(text: str) -> m.SeeGlobal | None:
    """The trainer's hot message in the server's canonical form by compiled expressions (the
    same message as the tree reader's); None when it does not match exactly."""
    whole = _SG_ALL_RE.fullmatch(text)
    if whole is None:
        return None
    ball, players, goals = None, [], []
    G = m.GlobalObject
    try:
        for o in _SG_OBJ_RE.finditer(text, whole.start(2), whole.end(2)):
            q = o.groups()
            if q[0] is not None:
                goals.append((q[0], _fin(q[1]), _fin(q[2])))
            elif q[3] is not None:
                ball = G(None, None, False, _fin(q[3]), _fin(q[4]), _fin(q[5]), _fin(q[6]))
            else:
                players.append(G(q[7], int(q[8]), q[9] is not None, _fin(q[10]), _fin(q[11]),
                                 _fin(q[12]), _fin(q[13]), _fin(q[14]) * _D2R,
                                 _fin(q[15]) * _D2R, tuple(q[17].split())))
    except ValueError:
        return None
    return m.SeeGlobal(int(whole.group(1)), ball, tuple(players), tuple(goals))


def _parse_see_global(text: str) -> m.SeeGlobal:
    kind = "see_global"
    fast = _fast_see_global(text)
    if fast is not None:
        return fast
    t = read(text, kind)
    if len(t) < 2:
        raise ProtocolError("missing the time", kind=kind, position=len(text) - 1)
    return _see_global_from(t, 2, _int(t[1], kind, "time", text), kind, text)


def parse_look(reply: m.OkReply) -> m.SeeGlobal:
    """The SeeGlobal inside a trainer's ``(ok look T ...)`` reply."""
    if reply.command != "look":
        raise ProtocolError(f"not an (ok look ...) reply: (ok {reply.command} ...)", kind="ok")
    text = f"(look {reply.detail})"
    t = read(text, "ok")
    return _see_global_from(t, 2, _int(t[1], "ok", "time", text), "ok", text)


_HANDLERS: dict[str, Callable[[str], m.Message]] = {
    "see": parse_see,
    "sense_body": parse_sense_body,
    "hear": _parse_hear,
    "think": _parse_think,
    "init": _parse_init,
    "reconnect": _parse_reconnect,
    "server_param": _parse_server_param,
    "player_param": _parse_player_param,
    "player_type": _parse_player_type,
    "change_player_type": _parse_change_player_type,
    "score": _parse_score,
    "ok": _parse_ok,
    "warning": _parse_warning,
    "error": _parse_error,
    "see_global": _parse_see_global,
    "fullstate": parse_fullstate,
}
