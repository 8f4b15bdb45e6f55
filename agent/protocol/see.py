"""``see``: the hot message (every 1-3 cycles, ~25 objects).

Fast path for the server's canonical form ``(see T ((name) v v ...) ((name) v v ...) ...)``:
one ``str.split`` on the object separator ``") (("``, a parenthesis count that proves the
structure, then one lean loop per object (no per-character work, no regex). Anything it does
not accept goes to the strict tree reader, which builds the same message or raises
:class:`ProtocolError` naming the object and its position. Directions to radians here.
"""
from __future__ import annotations

from agent.field import FLAGS
from agent.protocol import messages as m
from agent.protocol._common import D2R as _D2R
from agent.protocol._common import find as _find
from agent.protocol._common import integer as _int
from agent.protocol._common import show as _show
from agent.protocol.errors import ProtocolError
from agent.protocol.sexp import Quoted, read

#: Trailing player markers: tackling, kicked, foul-charged, yellow card, red card.
MARKERS = frozenset(("t", "k", "f", "y", "r"))
LINE_NAMES = frozenset(("l l", "l r", "l t", "l b"))
CLOSE_NAMES = frozenset(("B", "F", "G", "P"))

_tnew = tuple.__new__
_LM = m.SeenLandmark
_LN = m.SeenLine


def _F(token: str) -> float:
    """float(token), refusing nan and inf (float() accepts 'nan', 'inf', '1e400'; the server
    never sends them)."""
    f = float(token)
    if f - f != 0.0:
        raise ValueError(f"value {token!r} is not finite")
    return f


def _player(name: str, v: list) -> m.SeenPlayer:
    """name: 'p', 'p "TEAM"', 'p "TEAM" UNUM' or 'p "TEAM" UNUM goalie'; v: value tokens."""
    team = None
    unum = None
    goalie = False
    if len(name) > 1:
        if name[1:3] != ' "':
            raise ValueError(f'player name ({name}) is not (p "TEAM" [UNUM [goalie]])')
        j = name.index('"', 3)
        team = name[3:j]
        tail = name[j + 1:].split()
        if tail:
            unum = int(tail[0])
            if len(tail) == 2 and tail[1] == "goalie":
                goalie = True
            elif len(tail) != 1:
                raise ValueError(f"player name ({name}) has unexpected words after the unum")
    tackling = kicked = fouled = False
    card = None
    if v and v[-1] in MARKERS:
        v = list(v)  # do not consume the caller's list
        while v and v[-1] in MARKERS:
            c = v.pop()
            if c == "t":
                tackling = True
            elif c == "k":
                kicked = True
            elif c == "f":
                fouled = True
            elif c == "y":
                card = "yellow"
            else:
                card = "red"
    n = len(v)
    d = _D2R
    if n == 6 or n == 7:
        return m.SeenPlayer(team, unum, goalie, _F(v[0]), _F(v[1]) * d, _F(v[2]), _F(v[3]) * d,
                            _F(v[4]) * d, _F(v[5]) * d, _F(v[6]) * d if n == 7 else None,
                            tackling, kicked, fouled, card)
    if n == 2:
        return m.SeenPlayer(team, unum, goalie, _F(v[0]), _F(v[1]) * d, None, None, None, None,
                            None, tackling, kicked, fouled, card)
    if n == 3:  # dist dir pointdir
        return m.SeenPlayer(team, unum, goalie, _F(v[0]), _F(v[1]) * d, None, None, None, None,
                            _F(v[2]) * d, tackling, kicked, fouled, card)
    if n == 4:  # dist dir distchg dirchg (protocol < 4: no body dir)
        return m.SeenPlayer(team, unum, goalie, _F(v[0]), _F(v[1]) * d, _F(v[2]), _F(v[3]) * d,
                            None, None, None, tackling, kicked, fouled, card)
    if n == 5:  # protocol 4: + body dir
        return m.SeenPlayer(team, unum, goalie, _F(v[0]), _F(v[1]) * d, _F(v[2]), _F(v[3]) * d,
                            _F(v[4]) * d, None, None, tackling, kicked, fouled, card)
    if n == 1:  # low view quality
        return m.SeenPlayer(team, unum, goalie, None, _F(v[0]) * d, None, None, None, None, None,
                            tackling, kicked, fouled, card)
    raise ValueError(f"player ({name}) has {n} values, expected 1 to 7")


def _other(name: str, v: list, see: dict) -> None:
    """Every object that is not a flag/goal with 2 or 4 values; fills the lists in ``see``."""
    c = name[:1]
    if c == "p":
        see["players"].append(_player(name, v))
        return
    n = len(v)
    if c == "f" or c == "g":
        if name[1:2] != " ":
            raise ValueError(f"object ({name}) is not a flag or goal name")
        if n == 1:
            see["landmarks"].append(m.SeenLandmark(name, None, _F(v[0]) * _D2R))
            return
        raise ValueError(f"flag ({name}) has {n} values, expected 1, 2 or 4")
    if name == "b":
        if see["ball"] is not None:
            raise ValueError("two balls")
        if n == 2:
            see["ball"] = m.SeenBall(_F(v[0]), _F(v[1]) * _D2R)
        elif n == 4:
            see["ball"] = m.SeenBall(_F(v[0]), _F(v[1]) * _D2R, _F(v[2]), _F(v[3]) * _D2R)
        elif n == 1:
            see["ball"] = m.SeenBall(None, _F(v[0]) * _D2R)
        else:
            raise ValueError(f"ball has {n} values, expected 1, 2 or 4")
        return
    if c == "l":
        if name not in LINE_NAMES:
            raise ValueError(f"unknown line ({name})")
        if n == 2:
            see["lines"].append(_tnew(_LN, (name, _F(v[0]), _F(v[1]) * _D2R)))
        elif n == 1:
            see["lines"].append(_tnew(_LN, (name, None, _F(v[0]) * _D2R)))
        else:
            raise ValueError(f"line ({name}) has {n} values, expected 1 or 2")
        return
    if name in CLOSE_NAMES:
        if n == 2:
            see["close"].append(m.SeenClose(name, _F(v[0]), _F(v[1]) * _D2R))
        elif n == 1:
            see["close"].append(m.SeenClose(name, None, _F(v[0]) * _D2R))
        else:
            raise ValueError(f"({name}) has {n} values, expected 1 or 2")
        return
    raise ValueError(f"unknown object ({name})")


def build_see(time: int, objects) -> m.See:
    """(name, value tokens) pairs -> See. Raises ValueError/IndexError on a bad object."""
    landmarks: list = []
    rest = {"landmarks": landmarks, "lines": [], "players": [], "ball": None, "close": []}
    add = landmarks.append
    d = _D2R
    for name, v in objects:
        c = name[:1]
        if (c == "f" or c == "g") and name[1:2] == " ":
            n = len(v)
            if n == 2:
                add(_tnew(_LM, (name, _F(v[0]), _F(v[1]) * d, None, None)))
                continue
            if n == 4:
                add(_tnew(_LM, (name, _F(v[0]), _F(v[1]) * d, _F(v[2]), _F(v[3]) * d)))
                continue
        _other(name, v, rest)
    return m.See(time, tuple(landmarks), tuple(rest["lines"]), rest["ball"],
                 tuple(rest["players"]), tuple(rest["close"]))


def parse_see(text: str) -> m.See:
    """``(see T obj...)`` text -> See (directions in radians)."""
    # Fast path: "(see T ((n) v v) ((n) v v) ... ((n) v v))", single spaces as the server writes.
    sp = text.find(" ", 5)
    if sp > 5 and text[sp + 1:sp + 3] == "((" and text[-2:] == "))" and text[:5] == "(see ":
        body = text[sp + 3:-2]
        lst = body.replace(") ((", ") ").split(") ")
        n = len(lst) >> 1
        # Each object adds two '(' and two ')' (the first's '((' and the last's '))' are cut),
        # and exactly one ") " ends each name: the counts prove the flat structure.
        if len(lst) == 2 * n and body.count("(") == 2 * n - 2 and body.count(")") == 2 * n - 1:
            try:
                return _fast_see(int(text[5:sp]), lst)
            except (ValueError, IndexError, KeyError):
                pass  # unusual values: the strict path builds the message or names the defect
    return _parse_see_tree(text)


def _fast_see(time: int, lst: list) -> m.See:
    """lst = [name0, values0, name1, values1, ...]. Distances and directions of the server's
    format come from lookup tables (exact same floats as float(); KeyError -> strict path)."""
    it = iter(lst)
    landmarks: list = []
    add = landmarks.append
    dist = _DIST
    dirs = _DIR
    lines = players = close = None
    ball = None
    for name, v in zip(it, it):
        t = v.split()
        n = len(t)
        if name in _LANDMARK_SET:
            if n == 2:
                add(_tnew(_LM, (name, dist[t[0]], dirs[t[1]], None, None)))
                continue
            if n == 4:
                add(_tnew(_LM, (name, dist[t[0]], dirs[t[1]], _F(t[2]), _F(t[3]) * _D2R)))
                continue
            raise ValueError(name)
        if name[0] == "p":
            if players is None:
                players = []
            players.append(_fast_player(name, t, n))
        elif name == "b" and ball is None:
            if n == 4:
                ball = _tnew(_BA, (dist[t[0]], dirs[t[1]], _F(t[2]), _F(t[3]) * _D2R))
            elif n == 2:
                ball = _tnew(_BA, (dist[t[0]], dirs[t[1]], None, None))
            else:
                raise ValueError(name)
        elif name in LINE_NAMES and n == 2:
            if lines is None:
                lines = []
            lines.append(_tnew(_LN, (name, dist[t[0]], dirs[t[1]])))
        elif name in CLOSE_NAMES and n == 2:
            if close is None:
                close = []
            close.append(_tnew(_CL, (name, dist[t[0]], dirs[t[1]])))
        else:
            raise ValueError(name)
    return m.See(time, tuple(landmarks), () if lines is None else tuple(lines), ball,
                 () if players is None else tuple(players), () if close is None else tuple(close))


def _fast_player(name: str, t: list, n: int) -> m.SeenPlayer:
    """The server's usual player forms; anything else raises for the strict path."""
    if name == "p":
        team = None
        unum = None
        goalie = False
    else:
        if name[1:3] != ' "':
            raise ValueError(name)
        j = name.index('"', 3)
        team = name[3:j]
        tail = name[j + 1:]
        if not tail:
            unum = None
            goalie = False
        elif tail[-7:] == " goalie":
            unum = int(tail[:-7])
            goalie = True
        else:
            unum = int(tail)
            goalie = False
    tackling = kicked = False
    last = t[-1]
    if last == "t" or last == "k":
        tackling = last == "t"
        kicked = not tackling
        t = t[:-1]
        n -= 1
    dirs = _DIR
    if n == 6:
        return _tnew(_PL, (team, unum, goalie, _DIST[t[0]], dirs[t[1]], _F(t[2]),
                           _F(t[3]) * _D2R, dirs[t[4]], dirs[t[5]], None, tackling, kicked,
                           False, None))
    if n == 2:
        return _tnew(_PL, (team, unum, goalie, _DIST[t[0]], dirs[t[1]], None, None, None, None,
                           None, tackling, kicked, False, None))
    if n == 7:
        return _tnew(_PL, (team, unum, goalie, _DIST[t[0]], dirs[t[1]], _F(t[2]),
                           _F(t[3]) * _D2R, dirs[t[4]], dirs[t[5]], dirs[t[6]], tackling,
                           kicked, False, None))
    if n == 3:
        return _tnew(_PL, (team, unum, goalie, _DIST[t[0]], dirs[t[1]], None, None, None, None,
                           dirs[t[2]], tackling, kicked, False, None))
    raise ValueError(name)


def _dist_table() -> dict[str, float]:
    """'62.8' -> 62.8 for every distance the server prints (0.1 m steps, C++ default format,
    which is Python's '%g' for these values), up to 300 m."""
    out = {}
    for k in range(0, 3001):
        v = k / 10.0
        out[f"{v:g}"] = float(f"{v:g}")
    return out


#: Wire distance text -> metres (the fast path's lookup; misses go to the strict path).
_DIST = _dist_table()
#: Wire integer degrees text -> radians.
_DIR = {str(k): k * _D2R for k in range(-180, 181)}
_LANDMARK_SET = frozenset(FLAGS)
_BA = m.SeenBall
_PL = m.SeenPlayer
_CL = m.SeenClose


def _parse_see_tree(text: str) -> m.See:
    kind = "see"
    tree = read(text, kind)
    if len(tree) < 2:
        raise ProtocolError("missing the time", kind=kind, position=len(text) - 1)
    time = _int(tree[1], kind, "time", text)
    objs = []
    for obj in tree[2:]:
        if not isinstance(obj, list) or not obj or not isinstance(obj[0], list) or not obj[0]:
            raise ProtocolError(f"object {_show(obj)[:60]} is not ((name) values...)",
                                kind=kind, position=_find(text, obj))
        name_atoms = obj[0]
        for a in name_atoms:
            if isinstance(a, list):
                raise ProtocolError(f"object name {_show(name_atoms)} is nested", kind=kind,
                                    position=_find(text, name_atoms))
        name = " ".join(f'"{a}"' if isinstance(a, Quoted) else a for a in name_atoms)
        vals = []
        for a in obj[1:]:
            if isinstance(a, (list, Quoted)):
                raise ProtocolError(f"object ({name}): value {_show(a)} is not a number",
                                    kind=kind, position=_find(text, a))
            vals.append(a)
        objs.append((name, vals, obj))
    try:
        return build_see(time, [(n, v) for n, v, _ in objs])
    except (ValueError, IndexError) as e:
        for name, vals, obj in objs:  # which object?
            try:
                build_see(time, [(name, vals)])
            except (ValueError, IndexError) as e2:
                pos = _find(text, obj)
                if pos is None:
                    pos = _find(text, obj[0])
                    pos = pos - 1 if pos else pos
                raise ProtocolError(f"object ({name}): {e2}", kind=kind, position=pos) from None
        raise ProtocolError(str(e), kind=kind) from None
