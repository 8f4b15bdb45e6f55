"""Number formats and fixed texts of rcssserver 19's messages.

The server writes doubles with a default C++ ``std::ostream`` (``%g``, 6 significant digits,
``-0`` kept) and integers plainly; ``num`` reproduces that. ``Deg2Rad``, ``Rad2IDeg``,
``Rad2IDegRound`` and ``Quantize`` mirror ``src/utility.h`` operation for operation, so that
the integer degrees the mock prints truncate or round exactly where the real server's do
(``(turn_neck 30)`` gives ``(head_angle 29)``).

The server_param / player_param / player_type lines are the exact texts a real rcssserver
19.0.0 sent (``tests/data/*.txt``, copied from ``rcss-transcripts/player_A.txt``).
"""
from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

EPS = 1.0e-10
RAD2DEG = 180.0 / math.pi
DEG2RAD = math.pi / 180.0
TWO_PI = 2.0 * math.pi

DATA_DIR = Path(__file__).resolve().parent.parent / "data"


def num(v: float) -> str:
    """A double as ``std::ostream << double`` prints it (``%g``, precision 6)."""
    return "%g" % v


def deg2rad(a: float) -> float:
    """``Deg2Rad``: degrees -> radians (a * (pi/180))."""
    return a * DEG2RAD


def rad2deg(a: float) -> float:
    """``Rad2Deg``: radians -> degrees (a * (180/pi))."""
    return a * RAD2DEG


def rad2ideg(a: float) -> int:
    """``Rad2IDeg``: radians -> integer degrees, truncated towards zero."""
    return int(a * RAD2DEG)


def rad2ideg_round(a: float) -> int:
    """``Rad2IDegRound``: radians -> integer degrees, ``rint`` (half to even)."""
    return int(round(a * RAD2DEG))


def quantize(v: float, q: float) -> float:
    """``Quantize``: ``rint(v / q) * q`` (no quantisation for q < EPS)."""
    if q < EPS:
        return v
    x = v / q
    r = round(x)
    if r == 0:
        return math.copysign(0.0, x) * q  # rint keeps the sign: -0 prints as "-0"
    return r * q


def normalize_angle(ang: float) -> float:
    """``normalize_angle``: radians into [-pi, pi] the server's way."""
    if abs(ang) > TWO_PI:
        ang = math.fmod(ang, TWO_PI)
    if ang < -math.pi:
        ang += TWO_PI
    if ang > math.pi:
        ang -= TWO_PI
    return ang


def bound(low: float, value: float, high: float) -> float:
    """``rcss::bound``: min(max(low, value), high)."""
    return min(max(low, value), high)


@lru_cache(maxsize=None)
def server_param_line(synch_mode: bool = True) -> str:
    """The real ``(server_param ...)`` message; ``synch_mode`` sets its ``(synch_mode 0|1)``."""
    text = (DATA_DIR / "server_param.txt").read_text().strip()
    if "(synch_mode 1)" not in text:
        raise ValueError("tests/data/server_param.txt: no (synch_mode 1) field")
    return text if synch_mode else text.replace("(synch_mode 1)", "(synch_mode 0)")


@lru_cache(maxsize=None)
def player_param_line() -> str:
    """The real ``(player_param ...)`` message."""
    return (DATA_DIR / "player_param.txt").read_text().strip()


@lru_cache(maxsize=None)
def player_type_lines() -> tuple[str, ...]:
    """The 18 real ``(player_type (id N) ...)`` messages, ids 0..17."""
    lines = tuple(ln for ln in (DATA_DIR / "player_types.txt").read_text().splitlines() if ln)
    if len(lines) != 18:
        raise ValueError(f"tests/data/player_types.txt: expected 18 lines, found {len(lines)}")
    return lines


def parse_param_line(line: str) -> dict[str, str]:
    """``(server_param (a 1)(b "x")...)`` -> {"a": "1", "b": '"x"'} (values as text)."""
    inner = line[line.index("(", 1):line.rindex(")")]
    out: dict[str, str] = {}
    for part in inner.split(")("):
        part = part.strip("()")
        name, _, value = part.partition(" ")
        out[name] = value
    return out
