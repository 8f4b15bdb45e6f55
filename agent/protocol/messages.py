"""Typed messages from rcssserver 19 to a player (and the trainer's ``see_global``).

One frozen dataclass per message kind; each has a class attribute ``KIND`` (the wire head,
e.g. ``"see"``). The objects inside a ``see`` are small NamedTuples (immutable, cheap to build).

Units and frames (chosen once, here):

* **Angles are radians** (the wire's integer degrees times pi/180), converted by the parser;
  nothing downstream sees degrees. Directions in ``see`` and ``sense_body`` keep the server's
  sense: relative to the observer's *face* (body + neck) unless said otherwise, positive
  towards the server's +y (clockwise on the monitor), exactly as the server's ``atan2(dy, dx)``.
* Distances metres, distance changes metres/cycle, direction changes radians/cycle.
* Params (``ServerParam.params`` ...) stay raw wire values (``int | float | str``; booleans
  0/1, angles in degrees as the server defines them) so that ``agent.params`` converts them in
  its one place.
* Landmark and line names are the server's absolute names without parentheses (``"f r t"``,
  ``"g l"``, ``"l b"``), the keys of :data:`agent.field.FLAGS`; the server does not mirror them
  for the right side.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar, NamedTuple

ParamValue = int | float | str


class Message:
    """Base of every typed message. ``KIND`` is the message head on the wire."""

    __slots__ = ()
    KIND: ClassVar[str] = ""


# --------------------------------------------------------------------------- init & params

@dataclass(frozen=True, slots=True)
class Init(Message):
    """``(init SIDE UNUM PLAYMODE)``: the reply to a player's init; it comes from the
    player's own new port. ``side`` is ``"l"`` or ``"r"``."""

    KIND: ClassVar[str] = "init"
    side: str
    unum: int
    play_mode: str


@dataclass(frozen=True, slots=True)
class CoachInit(Message):
    """``(init ok)`` (trainer) or ``(init SIDE ok)`` (online coach); ``side`` None for the
    trainer."""

    KIND: ClassVar[str] = "init"
    side: str | None


@dataclass(frozen=True, slots=True)
class Reconnect(Message):
    """``(reconnect SIDE PLAYMODE)``: the reply to ``(reconnect TEAM UNUM)``."""

    KIND: ClassVar[str] = "reconnect"
    side: str
    play_mode: str


@dataclass(frozen=True, slots=True)
class ServerParam(Message):
    """``(server_param (name value)...)``: every server parameter, raw wire values."""

    KIND: ClassVar[str] = "server_param"
    params: dict[str, ParamValue]


@dataclass(frozen=True, slots=True)
class PlayerParam(Message):
    """``(player_param (name value)...)``: the heterogeneous player ranges, raw wire values."""

    KIND: ClassVar[str] = "player_param"
    params: dict[str, ParamValue]


@dataclass(frozen=True, slots=True)
class PlayerType(Message):
    """``(player_type (id N) (name value)...)``: one heterogeneous type; ``params`` includes
    ``id``."""

    KIND: ClassVar[str] = "player_type"
    id: int
    params: dict[str, ParamValue]


@dataclass(frozen=True, slots=True)
class ChangePlayerType(Message):
    """``(change_player_type UNUM [TYPE])``: a teammate's new type (``type_id``), or an
    opponent's change without the type (``type_id`` None)."""

    KIND: ClassVar[str] = "change_player_type"
    unum: int
    type_id: int | None


# --------------------------------------------------------------------------- sense_body

@dataclass(frozen=True, slots=True)
class SenseBody(Message):
    """``(sense_body T ...)``: the player's own body, every cycle (v19: all fields present;
    v17 lacks ``change_focus`` and ``focus_point``, which then default to 0).

    speed_amount m/cycle; speed_dir rad relative to the face (body + neck); head_angle rad,
    the neck angle relative to the body; arm_target_dist m, arm_target_dir rad;
    focus_target None or (side, unum); collisions a tuple of "ball"/"player"/"post" (empty for
    none); card "none" | "yellow" | "red"; focus_point_dist m, focus_point_dir rad.
    """

    KIND: ClassVar[str] = "sense_body"
    time: int
    view_quality: str
    view_width: str
    stamina: float
    effort: float
    capacity: float
    speed_amount: float
    speed_dir: float
    head_angle: float
    kick_count: int
    dash_count: int
    turn_count: int
    say_count: int
    turn_neck_count: int
    catch_count: int
    move_count: int
    change_view_count: int
    change_focus_count: int
    arm_movable: int
    arm_expires: int
    arm_target_dist: float
    arm_target_dir: float
    arm_count: int
    focus_target: tuple[str, int] | None
    focus_count: int
    tackle_expires: int
    tackle_count: int
    collisions: tuple[str, ...]
    foul_charged: int
    card: str
    focus_point_dist: float
    focus_point_dir: float


# --------------------------------------------------------------------------- see

class SeenLandmark(NamedTuple):
    """A flag ``(f ...)`` or goal ``(g l|r)`` in the view cone. ``name`` e.g. ``"f r t"``.
    dist m (None in low view quality), direction rad from the face; dist_chg m/cycle and
    dir_chg rad/cycle only for near flags (else None)."""

    name: str
    dist: float | None
    direction: float
    dist_chg: float | None = None
    dir_chg: float | None = None


class SeenLine(NamedTuple):
    """A field line ``(l l|r|t|b)``: dist m along the line of sight to the line, direction rad
    = the angle of the line relative to the line of sight, in (-pi/2, pi/2]."""

    name: str
    dist: float | None
    direction: float


class SeenBall(NamedTuple):
    """The ball ``(b)`` in the view cone: dist m, direction rad, changes when it is near."""

    dist: float | None
    direction: float
    dist_chg: float | None = None
    dir_chg: float | None = None


class SeenPlayer(NamedTuple):
    """A player ``(p ["TEAM" [UNUM [goalie]]])``. team/unum None when too far to tell.
    body_dir / head_dir rad relative to the observer's face (None when not given);
    point_dir rad (the arm, None unless pointing). tackling ``t``, kicked ``k``, fouled ``f``;
    card ``"yellow"``/``"red"`` from a ``y``/``r`` marker, else None."""

    team: str | None
    unum: int | None
    goalie: bool
    dist: float | None
    direction: float
    dist_chg: float | None = None
    dir_chg: float | None = None
    body_dir: float | None = None
    head_dir: float | None = None
    point_dir: float | None = None
    tackling: bool = False
    kicked: bool = False
    fouled: bool = False
    card: str | None = None


class SeenClose(NamedTuple):
    """An object outside the view cone but within visible_distance: ``kind`` is ``"B"``
    (ball), ``"F"`` (flag), ``"G"`` (goal) or ``"P"`` (player); dist m, direction rad."""

    kind: str
    dist: float | None
    direction: float


@dataclass(frozen=True, slots=True)
class See(Message):
    """``(see T obj...)``: what the player sees at cycle T (in synch_see mode every 1, 2 or 3
    cycles for narrow, normal, wide). Objects keep the server's order within each group."""

    KIND: ClassVar[str] = "see"
    time: int
    landmarks: tuple[SeenLandmark, ...] = ()
    lines: tuple[SeenLine, ...] = ()
    ball: SeenBall | None = None
    players: tuple[SeenPlayer, ...] = ()
    close: tuple[SeenClose, ...] = ()


class GlobalObject(NamedTuple):
    """An object of the trainer's ``see_global``: field-frame x, y (m), vx, vy (m/cycle);
    players also body and neck (rad; neck relative to body). For the ball team is None."""

    team: str | None
    unum: int | None
    goalie: bool
    x: float
    y: float
    vx: float
    vy: float
    body: float | None = None
    neck: float | None = None
    markers: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class SeeGlobal(Message):
    """``(see_global T ...)`` (trainer / offline coach with eye on; also the body of
    ``(ok look T ...)``): exact, unquantised global state in the absolute field frame."""

    KIND: ClassVar[str] = "see_global"
    time: int
    ball: GlobalObject | None
    players: tuple[GlobalObject, ...]
    goals: tuple[tuple[str, float, float], ...] = ()


# --------------------------------------------------------------------------- hear

@dataclass(frozen=True, slots=True)
class Hear(Message):
    """``(hear ...)``. ``sender`` is one of:

    * ``"referee"``: ``message`` is the play mode or event (``play_on``, ``goal_l_1`` ...);
    * ``"self"``: our own say;
    * ``"coach"`` (the trainer), ``"online_coach_left"``, ``"online_coach_right"``;
    * ``"our"`` (a teammate, ``unum`` set, ``direction`` rad from the face) or ``"opp"``;
      ``message`` is None in the short form ``(hear T our UNUM)`` / ``(hear T opp)``;
    * ``"player"``: the old form ``(hear T DIR msg)`` or the trainer's
      ``(hear T (p "TEAM" N) msg)``.

    A non-string message (the coach's CLang) is kept as its raw text.
    """

    KIND: ClassVar[str] = "hear"
    time: int
    sender: str
    message: str | None
    direction: float | None = None
    unum: int | None = None
    team: str | None = None


# --------------------------------------------------------------------------- replies

@dataclass(frozen=True, slots=True)
class Score(Message):
    """``(score T OURS THEIRS)``."""

    KIND: ClassVar[str] = "score"
    time: int
    ours: int
    theirs: int


@dataclass(frozen=True, slots=True)
class OkReply(Message):
    """``(ok COMMAND ...)``, e.g. ``(ok synch_see)``, ``(ok compression 1)``; ``detail`` is the
    raw text after the command (empty if none)."""

    KIND: ClassVar[str] = "ok"
    command: str
    detail: str = ""


@dataclass(frozen=True, slots=True)
class WarningReply(Message):
    """``(warning REASON ...)``, e.g. ``message_not_null_terminated``."""

    KIND: ClassVar[str] = "warning"
    reason: str
    detail: str = ""


@dataclass(frozen=True, slots=True)
class ErrorReply(Message):
    """``(error REASON ...)``, e.g. ``illegal_command_form``, ``no_more_team``."""

    KIND: ClassVar[str] = "error"
    reason: str
    detail: str = ""


@dataclass(frozen=True, slots=True)
class Think(Message):
    """``(think)``: synch mode; answer with the cycle's commands, then ``(done)``."""

    KIND: ClassVar[str] = "think"


@dataclass(frozen=True, slots=True)
class Unknown(Message):
    """A well-formed message of a kind this layer does not interpret (``fullstate``, ...)."""

    KIND: ClassVar[str] = "unknown"
    kind: str
    text: str = field(repr=False, default="")
