"""The rcssserver 19 pitch: landmark table, field lines and pitch constants.

Field frame = the server's global frame, metres: the left team's goal at x = -52.5, the right
team's at x = +52.5, and **+y points DOWN** (towards the bottom touch line, "b" flags have
y = +34 / +39; "t" flags y = -34 / -39). Angles in this frame grow clockwise on a screen,
exactly as the server's `atan2(dy, dx)`.

The values are rcssserver's defaults (`src/landmarkreader.cpp`, `loadDefaults`, with the
pitch rectangle (-52.5, -34)..(52.5, 34), the goal mouths +-7.01, the penalty areas x = +-36,
y = +-20.16 and the outer pitch (-57.5, -39)..(57.5, 39)); the constants are those of
`src/serverparam.cpp`.

Landmark names are absolute: "(f r t)" is the flag at (52.5, -34) for both teams, and a see
message gives each landmark relative to the viewer's head (distance, direction), which does not
depend on the frame. A right-side player that mirrors its world (so that it attacks towards +x)
must therefore place every landmark at `mirrored(FLAGS[name])`; the server also mirrors the
`(move x y)` of a right-side player (global = (-x, -y)) and its initial body direction is pi
in the global frame, but the first before_kick_off step commits the (still zero) body angle, so
a freshly connected right-side player faces global +x (seen in player_B.txt / trainer.txt).
"""

from __future__ import annotations

from typing import Final

PITCH_LENGTH: Final = 105.0
PITCH_WIDTH: Final = 68.0
PITCH_HALF_LENGTH: Final = PITCH_LENGTH / 2.0  # 52.5
PITCH_HALF_WIDTH: Final = PITCH_WIDTH / 2.0  # 34.0
PITCH_MARGIN: Final = 5.0
CENTER_CIRCLE_R: Final = 9.15
PENALTY_AREA_LENGTH: Final = 16.5
PENALTY_AREA_WIDTH: Final = 40.32
PENALTY_AREA_HALF_WIDTH: Final = PENALTY_AREA_WIDTH / 2.0  # 20.16
GOAL_AREA_LENGTH: Final = 5.5
GOAL_AREA_WIDTH: Final = 18.32
GOAL_WIDTH: Final = 14.02
GOAL_HALF_WIDTH: Final = GOAL_WIDTH / 2.0  # 7.01
GOAL_DEPTH: Final = 2.44
GOAL_POST_RADIUS: Final = 0.06
PENALTY_SPOT_DIST: Final = 11.0
CORNER_ARC_R: Final = 1.0
#: `VISIBLE_DISTANCE` of the server (= server_param visible_distance 3.0): objects outside the
#: view cone but within this distance are seen as (B)/(F)/(P)/(G) with dist and dir only.
VISIBLE_DISTANCE: Final = 3.0

_HL = PITCH_HALF_LENGTH
_HW = PITCH_HALF_WIDTH
_OL = PITCH_HALF_LENGTH + PITCH_MARGIN  # 57.5, outer flags
_OW = PITCH_HALF_WIDTH + PITCH_MARGIN  # 39.0
_PX = PITCH_HALF_LENGTH - PENALTY_AREA_LENGTH  # 36.0
_PY = PENALTY_AREA_HALF_WIDTH
_GY = GOAL_HALF_WIDTH


def _build_flags() -> dict[str, tuple[float, float]]:
    """The landmark table in the order the server's field lists them (see messages follow it)."""
    f: dict[str, tuple[float, float]] = {}
    f["f c"] = (0.0, 0.0)
    f["f c t"] = (0.0, -_HW)
    f["f c b"] = (0.0, _HW)
    f["f r t"] = (_HL, -_HW)
    f["f r b"] = (_HL, _HW)
    f["f l t"] = (-_HL, -_HW)
    f["f l b"] = (-_HL, _HW)
    f["f g r b"] = (_HL, _GY)
    f["g r"] = (_HL, 0.0)
    f["f g r t"] = (_HL, -_GY)
    f["f g l b"] = (-_HL, _GY)
    f["g l"] = (-_HL, 0.0)
    f["f g l t"] = (-_HL, -_GY)
    f["f p r b"] = (_PX, _PY)
    f["f p r c"] = (_PX, 0.0)
    f["f p r t"] = (_PX, -_PY)
    f["f p l b"] = (-_PX, _PY)
    f["f p l c"] = (-_PX, 0.0)
    f["f p l t"] = (-_PX, -_PY)
    f["f t 0"] = (0.0, -_OW)
    for side, sign in (("r", 1.0), ("l", -1.0)):
        for d in (10, 20, 30, 40, 50):
            f[f"f t {side} {d}"] = (sign * d, -_OW)
    f["f b 0"] = (0.0, _OW)
    for side, sign in (("r", 1.0), ("l", -1.0)):
        for d in (10, 20, 30, 40, 50):
            f[f"f b {side} {d}"] = (sign * d, _OW)
    for side, sign in (("r", 1.0), ("l", -1.0)):
        f[f"f {side} 0"] = (sign * _OL, 0.0)
        for d in (10, 20, 30):
            f[f"f {side} t {d}"] = (sign * _OL, -float(d))
        for d in (10, 20, 30):
            f[f"f {side} b {d}"] = (sign * _OL, float(d))
    return f


#: Every landmark the server sends (53 flags and the 2 goals), name as in a see message
#: without parentheses -> (x, y) in the field frame, metres. Insertion order is the server's.
FLAGS: Final[dict[str, tuple[float, float]]] = _build_flags()

#: The two goal centres (also in FLAGS).
GOALS: Final[dict[str, tuple[float, float]]] = {"g l": FLAGS["g l"], "g r": FLAGS["g r"]}

#: The four boundary lines as segments ((x0, y0), (x1, y1)), field frame, metres.
#: Order = the order the server tests them in (l, r, t, b).
LINES: Final[dict[str, tuple[tuple[float, float], tuple[float, float]]]] = {
    "l l": ((-_HL, -_HW), (-_HL, _HW)),
    "l r": ((_HL, -_HW), (_HL, _HW)),
    "l t": ((-_HL, -_HW), (_HL, -_HW)),
    "l b": ((-_HL, _HW), (_HL, _HW)),
}


def mirrored(point: tuple[float, float]) -> tuple[float, float]:
    """Rotate a field-frame point by 180 degrees, (x, y) -> (-x, -y): the frame of a right-side
    player, whose see messages the server computes from the mirrored world."""
    return (-point[0], -point[1])


def in_pitch(x: float, y: float) -> bool:
    """True if (x, y) [m, field frame] lies strictly inside the touch and goal lines."""
    return abs(x) < PITCH_HALF_LENGTH and abs(y) < PITCH_HALF_WIDTH
