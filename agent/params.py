"""rcssserver 19 parameters: ``ServerParams`` (server_param) and ``PlayerType`` (player_type).

The defaults are the values a real rcssserver 19.0.0 sent in its ``(server_param ...)`` and
``(player_type ...)`` messages (``rcss-transcripts/player_A.txt``, line 3 onward; the player
types were drawn with ``player::random_seed=42``). The pitch geometry, which the server does not
send, comes from ``src/serverparam.cpp`` (via ``agent.field``).

Units: metres, cycles (100 ms), metres/cycle for speeds, and **radians** for every angle
parameter. The wire gives angles in degrees; ``ServerParams.from_dict`` converts them once.
"""
from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from typing import Any, ClassVar, TypeVar

import numpy as np

from agent.field import (
    CENTER_CIRCLE_R,
    GOAL_AREA_LENGTH,
    GOAL_AREA_WIDTH,
    GOAL_DEPTH,
    GOAL_POST_RADIUS,
    PENALTY_AREA_LENGTH,
    PENALTY_AREA_WIDTH,
    PITCH_LENGTH,
    PITCH_MARGIN,
    PITCH_WIDTH,
)

__all__ = [
    "ServerParams",
    "PlayerType",
    "DEFAULT_SERVER_PARAMS",
    "DEFAULT_PLAYER_TYPE",
    "TRANSCRIPT_PLAYER_TYPES",
    "stack_player_types",
]

_T = TypeVar("_T")


def _to_float(name: str, value: Any) -> float:
    if isinstance(value, bool):
        return float(value)
    if isinstance(value, (int, float, np.integer, np.floating)):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            pass
    raise ValueError(f"parameter {name!r}: expected a number, got {value!r}")


def _replace(obj: _T, kw: Mapping[str, Any]) -> _T:
    names = {f.name for f in fields(obj)}  # type: ignore[arg-type]
    unknown = sorted(set(kw) - names)
    if unknown:
        raise TypeError(f"{type(obj).__name__}.replace: unknown field(s) {', '.join(unknown)}")
    return dataclasses.replace(obj, **kw)  # type: ignore[type-var]


@dataclass(frozen=True)
class ServerParams:
    """The rcssserver 19 ``server_param`` values the physics and the skills need.

    Every angle field (``maxmoment``, ``minmoment``, ``maxneckang``, ``minneckang``,
    ``maxneckmoment``, ``minneckmoment``, ``max_dash_angle``, ``min_dash_angle``,
    ``dash_angle_step``, ``visible_angle``, ``max_catch_angle``, ``min_catch_angle``) is in
    RADIANS; the server's message has degrees and ``from_dict`` converts them. Distances in
    metres, speeds in m/cycle, stamina in the server's stamina units.
    """

    ANGLE_FIELDS: ClassVar[frozenset[str]] = frozenset({
        "maxmoment", "minmoment", "maxneckang", "minneckang", "maxneckmoment",
        "minneckmoment", "max_dash_angle", "min_dash_angle", "dash_angle_step",
        "visible_angle", "max_catch_angle", "min_catch_angle",
    })

    # ball
    ball_decay: float = 0.94
    ball_rand: float = 0.05
    ball_size: float = 0.085
    ball_speed_max: float = 3.0
    ball_accel_max: float = 2.7
    ball_weight: float = 0.2
    stopped_ball_vel: float = 0.01
    # player (type 0 values; heterogeneous values live in PlayerType)
    player_decay: float = 0.4
    player_rand: float = 0.1
    player_size: float = 0.3
    player_speed_max: float = 1.05
    player_speed_max_min: float = 0.75
    player_accel_max: float = 1.0
    player_weight: float = 60.0
    prand_factor_l: float = 1.0
    prand_factor_r: float = 1.0
    # dash
    dash_power_rate: float = 0.006
    maxpower: float = 100.0
    minpower: float = -100.0
    max_dash_power: float = 100.0
    min_dash_power: float = 0.0
    max_dash_angle: float = math.pi
    min_dash_angle: float = -math.pi
    dash_angle_step: float = math.radians(1.0)
    side_dash_rate: float = 0.4
    back_dash_rate: float = 0.7
    slowness_on_top_for_left_team: float = 1.0
    slowness_on_top_for_right_team: float = 1.0
    # turn / neck
    inertia_moment: float = 5.0
    maxmoment: float = math.pi
    minmoment: float = -math.pi
    maxneckang: float = math.pi / 2
    minneckang: float = -math.pi / 2
    maxneckmoment: float = math.pi
    minneckmoment: float = -math.pi
    # kick
    kick_power_rate: float = 0.027
    kickable_margin: float = 0.7
    kick_rand: float = 0.1
    kick_rand_factor_l: float = 1.0
    kick_rand_factor_r: float = 1.0
    team_actuator_noise: float = 0.0
    # stamina
    stamina_max: float = 8000.0
    stamina_inc_max: float = 45.0
    stamina_capacity: float = 130600.0
    extra_stamina: float = 50.0
    recover_init: float = 1.0
    recover_dec_thr: float = 0.3
    recover_dec: float = 0.002
    recover_min: float = 0.5
    effort_init: float = 1.0
    effort_min: float = 0.6
    effort_dec_thr: float = 0.3
    effort_dec: float = 0.005
    effort_inc_thr: float = 0.6
    effort_inc: float = 0.01
    # tackle / foul
    tackle_dist: float = 2.0
    tackle_back_dist: float = 0.0
    tackle_width: float = 1.25
    tackle_exponent: float = 6.0
    tackle_power_rate: float = 0.027
    max_tackle_power: float = 100.0
    max_back_tackle_power: float = 0.0
    tackle_rand_factor: float = 2.0
    tackle_cycles: int = 10
    foul_exponent: float = 10.0
    foul_cycles: int = 5
    foul_detect_probability: float = 0.5
    # goalie catch
    catchable_area_l: float = 1.2
    catchable_area_w: float = 1.0
    catch_probability: float = 1.0
    max_catch_angle: float = math.pi / 2
    min_catch_angle: float = -math.pi / 2
    catch_ban_cycle: int = 5
    # perception / misc
    control_radius: float = 2.0
    visible_angle: float = math.pi / 2
    visible_distance: float = 3.0
    quantize_step: float = 0.1
    ball_stuck_area: float = 3.0
    wind_rand: float = 0.0
    wind_force: float = 0.0
    simulator_step: int = 100
    # pitch geometry (not in server_param; src/serverparam.cpp constants), goal_width is sent
    goal_width: float = 14.02
    pitch_length: float = PITCH_LENGTH
    pitch_width: float = PITCH_WIDTH
    pitch_margin: float = PITCH_MARGIN
    goal_depth: float = GOAL_DEPTH
    goal_post_radius: float = GOAL_POST_RADIUS
    penalty_area_length: float = PENALTY_AREA_LENGTH
    penalty_area_width: float = PENALTY_AREA_WIDTH
    goal_area_length: float = GOAL_AREA_LENGTH
    goal_area_width: float = GOAL_AREA_WIDTH
    center_circle_r: float = CENTER_CIRCLE_R

    @classmethod
    def from_dict(cls, d: Mapping[str, float | int | str]) -> ServerParams:
        """Build from a parsed ``(server_param ...)`` dict (names as on the wire).

        Unknown keys are ignored, missing ones keep the rcssserver 19 default; angle
        parameters are converted from degrees to radians. A non-numeric value for a known
        key raises ``ValueError`` naming the key.
        """
        if not isinstance(d, Mapping):
            raise TypeError(f"ServerParams.from_dict: expected a mapping, got {type(d).__name__}")
        kw: dict[str, Any] = {}
        for f in fields(cls):
            if f.name not in d:
                continue
            v = _to_float(f.name, d[f.name])
            if f.name in cls.ANGLE_FIELDS:
                v = math.radians(v)
            if f.type in ("int", int):
                v = int(round(v))
            kw[f.name] = v
        return cls(**kw)

    def replace(self, **kw: Any) -> ServerParams:
        """A copy with the given fields changed (angles in radians)."""
        return _replace(self, kw)

    @property
    def pitch_half_length(self) -> float:
        """52.5 m: the goal lines are at x = +-pitch_half_length."""
        return self.pitch_length * 0.5

    @property
    def pitch_half_width(self) -> float:
        """34 m: the touch lines are at y = +-pitch_half_width."""
        return self.pitch_width * 0.5

    @property
    def goal_half_width(self) -> float:
        """7.01 m: half the goal mouth (posts' centres are at +-(goal_width/2 + post radius))."""
        return self.goal_width * 0.5


#: The player_type fields of protocol v19, in the server's message order.
_CORE_TYPE_FIELDS = (
    "id", "player_speed_max", "stamina_inc_max", "player_decay", "inertia_moment",
    "dash_power_rate", "player_size", "kickable_margin", "kick_rand", "extra_stamina",
    "effort_max", "effort_min", "kick_power_rate", "foul_detect_probability",
    "catchable_area_l_stretch",
)


@dataclass(frozen=True)
class PlayerType:
    """A heterogeneous player type (rcssserver 19 ``player_type``, ``src/heteroplayer.cpp``).

    Units as ``ServerParams``. The fields are floats for one type, or numpy arrays (all of
    one shape, broadcastable to a batch) after ``stack_player_types``: the physics functions
    accept both.
    """

    id: Any = 0
    player_speed_max: Any = 1.05
    stamina_inc_max: Any = 45.0
    player_decay: Any = 0.4
    inertia_moment: Any = 5.0
    dash_power_rate: Any = 0.006
    player_size: Any = 0.3
    kickable_margin: Any = 0.7
    kick_rand: Any = 0.1
    extra_stamina: Any = 50.0
    effort_max: Any = 1.0
    effort_min: Any = 0.6
    kick_power_rate: Any = 0.027
    foul_detect_probability: Any = 0.5
    catchable_area_l_stretch: Any = 1.0
    # observation parameters (v18/v19); the same for every type in rcssserver 19
    unum_far_length: Any = 20.0
    unum_too_far_length: Any = 40.0
    team_far_length: Any = 125.096
    team_too_far_length: Any = 125.096
    player_max_observation_length: Any = 125.096
    ball_vel_far_length: Any = 20.0
    ball_vel_too_far_length: Any = 40.0
    ball_max_observation_length: Any = 125.096
    flag_chg_far_length: Any = 20.0
    flag_chg_too_far_length: Any = 40.0
    flag_max_observation_length: Any = 125.096
    dist_noise_rate: Any = 0.0125
    focus_dist_noise_rate: Any = 0.0125
    land_dist_noise_rate: Any = 0.00125
    land_focus_dist_noise_rate: Any = 0.00125

    @classmethod
    def from_dict(cls, d: Mapping[str, float | int | str]) -> PlayerType:
        """Build from a parsed ``(player_type (id N) ...)`` dict.

        The 15 physics fields (id .. catchable_area_l_stretch) are required (``ValueError``
        names the missing ones); the observation fields default; unknown keys are ignored.
        """
        if not isinstance(d, Mapping):
            raise TypeError(f"PlayerType.from_dict: expected a mapping, got {type(d).__name__}")
        missing = [k for k in _CORE_TYPE_FIELDS if k not in d]
        if missing:
            raise ValueError(f"player_type: missing field(s) {', '.join(missing)}")
        kw: dict[str, Any] = {}
        for f in fields(cls):
            if f.name in d:
                v = _to_float(f.name, d[f.name])
                kw[f.name] = int(round(v)) if f.name == "id" else v
        return cls(**kw)

    def replace(self, **kw: Any) -> PlayerType:
        """A copy with the given fields changed."""
        return _replace(self, kw)

    def kickable_area(self, sp: ServerParams | None = None) -> Any:
        """player_size + kickable_margin + ball_size (m): ``Player::kickableArea``."""
        sp = DEFAULT_SERVER_PARAMS if sp is None else sp
        return self.player_size + self.kickable_margin + sp.ball_size

    def max_accel(self, sp: ServerParams | None = None) -> Any:
        """The dash acceleration (m/cycle^2) at max_dash_power, dir 0 and effort_max, capped by
        player_accel_max (``Leg::calcDashAccel`` and ``MPObject::_inc``)."""
        sp = DEFAULT_SERVER_PARAMS if sp is None else sp
        return np.minimum(sp.max_dash_power * self.dash_power_rate * self.effort_max,
                          sp.player_accel_max) + 0.0

    def real_speed_max(self, sp: ServerParams | None = None) -> Any:
        """The reachable top speed (m/cycle, the per-cycle displacement of a full-power dash):
        min(player_speed_max, max_accel / (1 - player_decay)), as in ``HeteroPlayer``'s
        ``real_speed_max`` check."""
        return np.minimum(self.player_speed_max,
                          self.max_accel(sp) / (1.0 - self.player_decay)) + 0.0


def stack_player_types(types: Sequence[PlayerType],
                       index: Any = None) -> PlayerType:
    """One ``PlayerType`` whose fields are float arrays: ``types[index]`` field-wise.

    ``index`` (int array of any shape) picks a type per batch element; None stacks all types
    (shape ``(len(types),)``). Reshape ``index`` so it broadcasts against the batch, e.g.
    ``index[:, None]`` for a ``(B, C)`` candidate batch.
    """
    if len(types) == 0:
        raise ValueError("stack_player_types: no player types given")
    idx = np.arange(len(types)) if index is None else np.asarray(index)
    if not np.issubdtype(idx.dtype, np.integer):
        raise ValueError(f"stack_player_types: index must be integers, got dtype {idx.dtype}")
    if idx.size and (idx.min() < 0 or idx.max() >= len(types)):
        raise ValueError(f"stack_player_types: index out of range 0..{len(types) - 1}")
    kw = {}
    for f in fields(PlayerType):
        column = np.array([float(getattr(t, f.name)) for t in types])
        kw[f.name] = column[idx]
    return PlayerType(**kw)


DEFAULT_SERVER_PARAMS = ServerParams()

# The 18 types a real rcssserver 19.0.0 sent with player::random_seed=42 (player_A.txt),
# fields in _CORE_TYPE_FIELDS order; the observation fields were the same for all.
_TRANSCRIPT_TYPES_TABLE = """
0 1.05 45 0.4 5 0.006 0.3 0.7 0.1 50 1 0.6 0.027 0.5 1
1 1.05 49.9988 0.459309 6.48271 0.00516687 0.3 0.755938 0.155938 79.8425 0.88063 0.48063 0.027 0.5 1.13375
2 1.05 46.689 0.319995 2.99987 0.0057185 0.3 0.666742 0.0667417 57.1433 0.971427 0.571427 0.027 0.5 1.19527
3 1.05 43.536 0.311282 2.78206 0.006244 0.3 0.787711 0.187711 50.0389 0.999844 0.599844 0.027 0.5 1.29766
4 1.05 44.8602 0.423496 5.58741 0.00602331 0.3 0.601413 0.00141326 51.1531 0.995388 0.595388 0.027 0.5 1.15743
5 1.05 51.64 0.379972 4.4993 0.00489333 0.3 0.794751 0.194751 61.6386 0.953446 0.553446 0.027 0.5 1.02718
6 1.05 47.6105 0.423677 5.59193 0.00556492 0.3 0.796646 0.196646 73.3381 0.906647 0.506647 0.027 0.5 1.25798
7 1.05 46.794 0.436062 5.90154 0.005701 0.3 0.602653 0.00265299 97.1101 0.81156 0.41156 0.027 0.5 1.16899
8 1.05 42.2017 0.421999 5.54998 0.00646639 0.3 0.634673 0.0346729 69.553 0.921788 0.521788 0.027 0.5 1.05467
9 1.05 47.0981 0.451072 6.27681 0.00565031 0.3 0.641588 0.0415883 78.385 0.88646 0.48646 0.027 0.5 1.00939
10 1.05 46.803 0.468457 6.71142 0.00569951 0.3 0.67903 0.07903 96.3329 0.814668 0.414668 0.027 0.5 1.21818
11 1.05 45.3547 0.365308 4.1327 0.00594089 0.3 0.704167 0.104167 98.0586 0.807766 0.407766 0.027 0.5 1.25336
12 1.05 45.7237 0.449464 6.2366 0.00587938 0.3 0.71735 0.11735 98.2628 0.806949 0.406949 0.027 0.5 1.18211
13 1.05 48.6447 0.3552 3.88 0.00539255 0.3 0.633053 0.0330534 50.7818 0.996873 0.596873 0.027 0.5 1.12702
14 1.05 48.6781 0.378976 4.47441 0.00538698 0.3 0.602816 0.00281596 59.9421 0.960232 0.560232 0.027 0.5 1.2134
15 1.05 44.9285 0.458035 6.45088 0.00601192 0.3 0.78526 0.18526 82.5539 0.869785 0.469785 0.027 0.5 1.27449
16 1.05 46.8066 0.470008 6.75019 0.0056989 0.3 0.619082 0.019082 68.5409 0.925836 0.525836 0.027 0.5 1.20065
17 1.05 45.1044 0.433184 5.82961 0.0059826 0.3 0.654944 0.0549444 78.0622 0.887751 0.487751 0.027 0.5 1.11488
"""


def _parse_table(table: str) -> tuple[PlayerType, ...]:
    out = []
    for line in table.strip().splitlines():
        values = line.split()
        out.append(PlayerType.from_dict(dict(zip(_CORE_TYPE_FIELDS, values))))
    return tuple(out)


#: The 18 heterogeneous types of the real server run (ids 0-17, seed 42).
TRANSCRIPT_PLAYER_TYPES: tuple[PlayerType, ...] = _parse_table(_TRANSCRIPT_TYPES_TABLE)
#: Player type 0, the default (homogeneous) type.
DEFAULT_PLAYER_TYPE: PlayerType = TRANSCRIPT_PLAYER_TYPES[0]
