"""``fullstate``: the exact state a player gets each cycle with ``server::fullstate_l`` /
``server::fullstate_r`` on (rcssserver 19, ``FullStateSenderPlayerV18``).

Captured from rcssserver 19.0.0 (``tests/data/fullstate_v19.txt``), sent right after each
``sense_body`` (before ``(think)`` in synch mode)::

    (fullstate 2 (pmode play_on) (vmode high normal) (count 0 0 0 0 0 0 0 0 0)
     (arm (movable 4) (expires 19) (target 10 20) (count 1)) (score 0 0)
     ((b) 8.34426 3.8938 -1.08682 -0.757573)
     ((p l 1 0) 8.6 4.3 0 0 30 0 (focus_point 0 0) (stamina 8000 1 1 130600) k)
     ((p r 1 g 0) 50 0 0 0 180 0 (focus_point 0 0) (stamina 8000 1 1 130600))
     ((p r 2 0) 10 5 0 0 -150 0 10 0.349066 (focus_point 0 0) (stamina 8000 1 1 130600) t))

* Positions, velocities and the body direction are the server's **absolute** field frame for
  both sides (a right-side player is *not* mirrored: it attacks -x). Body and neck in degrees
  (neck relative to the body), unquantised.
* ``(count ...)``: this player's kick, dash, turn, catch, move, turn_neck, change_view, say and
  change_focus counts; ``(arm ...)`` its pointing arm (target distance, integer degrees);
  ``(score OURS THEIRS)`` (swapped for the right side).
* A player: ``(p SIDE UNUM [g] TYPE)``, x y vx vy body neck, then, only while it points, the
  pointing vector's length and direction (this one is in **radians** on the wire), then
  ``(focus_point DIST DIR)``, ``(stamina STAMINA EFFORT RECOVERY CAPACITY)`` and a trailing
  ``t`` (tackling: within tackle_cycles of a tackle, successful or not) or ``k`` (kicked).

As everywhere in :mod:`agent.protocol`, angles become radians here.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import ClassVar, NamedTuple

from agent.protocol import messages as m
from agent.protocol._common import D2R as _D2R
from agent.protocol._common import find as _find
from agent.protocol._common import integer as _int
from agent.protocol._common import num as _num
from agent.protocol._common import show as _show
from agent.protocol._common import word as _word
from agent.protocol.errors import ProtocolError
from agent.protocol.sexp import read

KIND = "fullstate"


class FullStateBall(NamedTuple):
    """The ball: absolute x, y (m), vx, vy (m/cycle)."""

    x: float
    y: float
    vx: float
    vy: float


class FullStatePlayer(NamedTuple):
    """One player of a fullstate: ``side`` "l"/"r", ``unum``, ``goalie``, ``type_id``
    (heterogeneous type), absolute x, y, vx, vy, ``body`` (rad, absolute), ``neck`` (rad,
    relative to the body), stamina, effort, recovery, capacity, focus distance (m) and
    direction (rad), the pointing arm's vector (m, rad; None when not pointing) and
    ``state``: "t" (tackling), "k" (kicked) or ""."""

    side: str
    unum: int
    goalie: bool
    type_id: int
    x: float
    y: float
    vx: float
    vy: float
    body: float
    neck: float
    stamina: float
    effort: float
    recovery: float
    capacity: float
    focus_dist: float = 0.0
    focus_dir: float = 0.0
    point_dist: float | None = None
    point_dir: float | None = None
    state: str = ""

    @property
    def tackling(self) -> bool:
        return self.state == "t"


@dataclass(frozen=True, slots=True)
class FullState(m.Message):
    """``(fullstate T ...)``: see the module docstring. ``counts``: kick, dash, turn, catch,
    move, turn_neck, change_view, say, change_focus; ``arm``: (movable cycles, expires cycles,
    target distance m, target direction rad, count); ``score``: (ours, theirs)."""

    KIND: ClassVar[str] = KIND
    time: int
    play_mode: str
    view_quality: str
    view_width: str
    counts: tuple[int, ...]
    arm: tuple[int, int, float, float, int] | None
    score: tuple[int, int]
    ball: FullStateBall | None
    players: tuple[FullStatePlayer, ...]

    def player(self, side: str, unum: int) -> FullStatePlayer | None:
        """The entry of player ``unum`` of ``side`` (None if absent)."""
        return next((p for p in self.players if p.side == side and p.unum == unum), None)


def _sub(item: object, head: str, n: int, text: str) -> list:
    if not isinstance(item, list) or not item or item[0] != head or len(item) != n + 1:
        raise ProtocolError(f"expected ({head} {n} values), got {_show(item)[:60]}", kind=KIND,
                            position=_find(text, item))
    return item[1:]


def _player(obj: list, text: str) -> FullStatePlayer:
    name = obj[0]
    if len(name) not in (4, 5) or name[0] != "p":
        raise ProtocolError(f"player {_show(name)} is not (p SIDE UNUM [g] TYPE)", kind=KIND,
                            position=_find(text, obj))
    side = _word(name[1], KIND, "side", text)
    if side not in ("l", "r"):
        raise ProtocolError(f"side must be l or r, got {side!r}", kind=KIND,
                            position=_find(text, obj))
    goalie = len(name) == 5
    if goalie and name[3] != "g":
        raise ProtocolError(f"player {_show(name)}: expected g before the type", kind=KIND,
                            position=_find(text, obj))
    unum = _int(name[2], KIND, "unum", text)
    tid = _int(name[-1], KIND, "player type", text)
    rest = obj[1:]
    state = ""
    if rest and rest[-1] in ("t", "k"):
        state = rest.pop()
    nums = [a for a in rest if not isinstance(a, list)]
    subs = [a for a in rest if isinstance(a, list)]
    if len(nums) not in (6, 8) or len(subs) != 2:
        raise ProtocolError(f"player {_show(name)} needs x y vx vy body neck [point dist dir] "
                            f"(focus_point ..) (stamina ..)", kind=KIND, position=_find(text, obj))
    v = [_num(a, KIND, f"player {_show(name)}", text) for a in nums]
    fd, fdir = (_num(a, KIND, "focus_point", text) for a in _sub(subs[0], "focus_point", 2, text))
    st = [_num(a, KIND, "stamina", text) for a in _sub(subs[1], "stamina", 4, text)]
    pd, pdir = (v[6], v[7]) if len(v) == 8 else (None, None)   # radians on the wire
    return FullStatePlayer(side, unum, goalie, tid, v[0], v[1], v[2], v[3], v[4] * _D2R,
                           v[5] * _D2R, st[0], st[1], st[2], st[3], fd, fdir * _D2R, pd, pdir,
                           state)


_N = r"([^\s()]+)"
_HEAD_RE = re.compile(
    r"\(fullstate (\d+) \(pmode ([^\s()]+)\) \(vmode ([^\s()]+) ([^\s()]+)\) "
    r"\(count ([\d ]*)\) \(arm \(movable (\d+)\) \(expires (\d+)\) \(target " + _N + " " + _N
    + r"\) \(count (\d+)\)\) \(score (-?\d+) (-?\d+)\) \(\(b\) " + " ".join([_N] * 4) + r"\)")
def _player_pattern(g: str) -> str:
    """One player entry; ``g`` opens a group ("(" capturing, "(?:" not)."""
    n = g + r"[^\s()]+)"
    return (r" \(\(p " + g + r"[lr]) " + g + r"\d+)" + g + r" g)? " + g + r"\d+)\) "
            + " ".join([n] * 6) + "(?: " + n + " " + n + r")? \(focus_point " + n + " " + n
            + r"\) \(stamina " + " ".join([n] * 4) + r"\)(?: " + g + r"[tk]))?\)")


_PLAYER_RE = re.compile(_player_pattern("("))
_PLAYERS_RE = re.compile(r"(?:" + _player_pattern("(?:") + r")*\)")


def _f(tok: str) -> float:
    v = float(tok)
    if v - v != 0.0:
        raise ValueError(f"value {tok!r} is not finite")
    return v


def _fast(text: str) -> FullState | None:
    """The canonical form by two compiled expressions; None when it does not match exactly."""
    h = _HEAD_RE.match(text)
    if h is None or _PLAYERS_RE.fullmatch(text, h.end()) is None:
        return None
    g = h.groups()
    try:
        players = []
        for p in _PLAYER_RE.finditer(text, h.end()):
            q = p.groups()
            players.append(FullStatePlayer(
                q[0], int(q[1]), q[2] is not None, int(q[3]), _f(q[4]), _f(q[5]), _f(q[6]),
                _f(q[7]), _f(q[8]) * _D2R, _f(q[9]) * _D2R, _f(q[14]), _f(q[15]), _f(q[16]),
                _f(q[17]), _f(q[12]), _f(q[13]) * _D2R,
                None if q[10] is None else _f(q[10]), None if q[11] is None else _f(q[11]),
                q[18] or ""))
        return FullState(int(g[0]), g[1], g[2], g[3], tuple(int(c) for c in g[4].split()),
                         (int(g[5]), int(g[6]), _f(g[7]), _f(g[8]) * _D2R, int(g[9])),
                         (int(g[10]), int(g[11])),
                         FullStateBall(_f(g[12]), _f(g[13]), _f(g[14]), _f(g[15])),
                         tuple(players))
    except ValueError:
        return None     # the strict reader names the fault


def parse_fullstate(text: str) -> FullState:
    """Parse one ``(fullstate ...)`` message (ProtocolError naming the fault otherwise).
    The server's canonical form takes a fast path (two compiled expressions, ~25 us for three
    players); anything else the strict tree reader, which builds the same message or raises."""
    fast = _fast(text)
    if fast is not None:
        return fast
    t = read(text, KIND)
    if len(t) < 2 or t[0] != KIND:
        raise ProtocolError("expected (fullstate TIME ...)", kind=KIND, position=0)
    time = _int(t[1], KIND, "time", text)
    play_mode, quality, width = "", "", ""
    counts: tuple[int, ...] = ()
    arm = None
    score = (0, 0)
    ball = None
    players = []
    for item in t[2:]:
        if not isinstance(item, list) or not item:
            raise ProtocolError(f"unexpected {_show(item)[:40]}", kind=KIND,
                                position=_find(text, item))
        head = item[0]
        if head == "pmode":
            play_mode = _word(_sub(item, "pmode", 1, text)[0], KIND, "play mode", text)
        elif head == "vmode":
            quality, width = (_word(a, KIND, "view mode", text)
                              for a in _sub(item, "vmode", 2, text))
        elif head == "count":
            counts = tuple(_int(a, KIND, "count", text) for a in item[1:])
        elif head == "arm":
            mv = _sub(item[1], "movable", 1, text)[0]
            ex = _sub(item[2], "expires", 1, text)[0]
            td, tdir = _sub(item[3], "target", 2, text)
            ct = _sub(item[4], "count", 1, text)[0]
            arm = (_int(mv, KIND, "arm", text), _int(ex, KIND, "arm", text),
                   _num(td, KIND, "arm", text), _num(tdir, KIND, "arm", text) * _D2R,
                   _int(ct, KIND, "arm", text))
        elif head == "score":
            a, b = _sub(item, "score", 2, text)
            score = (_int(a, KIND, "score", text), _int(b, KIND, "score", text))
        elif isinstance(head, list) and head == ["b"]:
            if len(item) != 5:
                raise ProtocolError("ball needs x y vx vy", kind=KIND, position=_find(text, item))
            ball = FullStateBall(*(_num(a, KIND, "ball", text) for a in item[1:]))
        elif isinstance(head, list) and head and head[0] == "p":
            players.append(_player(item, text))
        else:
            raise ProtocolError(f"unknown part {_show(item)[:40]}", kind=KIND,
                                position=_find(text, item))
    return FullState(time, play_mode, quality, width, counts, arm, score, ball, tuple(players))


def own_attack_angle(side: str) -> float:
    """The direction (rad, absolute frame) a side attacks in: 0 for "l", pi for "r"."""
    return 0.0 if side == "l" else math.pi
