"""The mock server's true world state: ball, players, play mode, time; and the frozen
snapshots of it that tests get (``PlayerSnapshot``, ``WorldSnapshot``).

Field frame = the server's global frame (metres, +y down, radians); a right-side player's
state is kept in that global frame too, exactly as rcssserver keeps it (its ``(move x y)`` is
stored as (-x, -y)). Each player keeps the server's two copies of its angles: ``body`` /
``neck`` (changed at once by turn / turn_neck, ``M_angle_body``) and ``body_c`` / ``neck_c``
(the committed values every message uses, updated by the next simulation step).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from agent.params import DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from .wire import normalize_angle

#: The play modes rcssserver knows, in its PLAYMODE_STRINGS order (index = PlayMode id).
PLAY_MODES: tuple[str, ...] = (
    "", "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l",
    "kick_in_r", "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l",
    "goal_kick_r", "goal_l", "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l",
    "penalty_kick_r", "first_half_over", "pause", "human_judge", "foul_charge_l", "foul_charge_r",
    "foul_push_l", "foul_push_r", "foul_multiple_attack_l", "foul_multiple_attack_r",
    "foul_ballout_l", "foul_ballout_r", "back_pass_l", "back_pass_r", "free_kick_fault_l",
    "free_kick_fault_r", "catch_fault_l", "catch_fault_r", "indirect_free_kick_l",
    "indirect_free_kick_r", "penalty_setup_l", "penalty_setup_r", "penalty_ready_l",
    "penalty_ready_r", "penalty_taken_l", "penalty_taken_r", "penalty_miss_l", "penalty_miss_r",
    "penalty_score_l", "penalty_score_r", "illegal_defense_l", "illegal_defense_r",
)

#: Modes in which a kick or a tackle has no effect on the ball (``Player::kick``).
NO_KICK_MODES: frozenset[str] = frozenset({
    "before_kick_off", "goal_l", "goal_r", "offside_l", "offside_r", "illegal_defense_l",
    "illegal_defense_r", "foul_charge_l", "foul_charge_r", "foul_push_l", "foul_push_r",
    "back_pass_l", "back_pass_r", "free_kick_fault_l", "free_kick_fault_r", "catch_fault_l",
    "catch_fault_r", "time_over",
})
# rcssserver's AfterGoal_* modes are sent as "goal_l"/"goal_r" + score; the mock has no
# separate after-goal state.

#: Set plays in which a player's (move) is allowed: before_kick_off, after a goal.
MOVE_MODES: frozenset[str] = frozenset({"before_kick_off", "goal_l", "goal_r"})

#: View width -> (visible angle factor of visible_angle, synch see interval in cycles).
VIEW_WIDTHS: dict[str, tuple[float, int]] = {
    "narrow": (2.0 / 3.0, 1),
    "normal": (4.0 / 3.0, 2),
    "wide": (6.0 / 3.0, 3),
}

POINT_TO_BAN = 5
POINT_TO_DURATION = 20
UNUM_FAR_LENGTH = 20.0  # Player::M_unum_far_length (not the player_type value)
UNUM_TOO_FAR_LENGTH = 40.0
TEAM_FAR_LENGTH = 40.0
TEAM_TOO_FAR_LENGTH = 60.0


@dataclass
class Ball:
    """The ball: position / velocity / pending acceleration, m, m/cycle, field frame."""

    x: float = 0.0
    y: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    ax: float = 0.0
    ay: float = 0.0


@dataclass
class Arm:
    """``Arm`` of rcssserver: pointto target (global point) and its timer."""

    dest_x: float = 0.0
    dest_y: float = 0.0
    timer: int = POINT_TO_DURATION
    count: int = 0

    def movable(self) -> bool:
        return self.timer >= POINT_TO_BAN

    def pointing(self) -> bool:
        return self.timer < POINT_TO_DURATION

    def cycles_till_movable(self) -> int:
        return 0 if self.movable() else POINT_TO_BAN - self.timer

    def cycles_till_expiry(self) -> int:
        return POINT_TO_DURATION - self.timer if self.pointing() else 0

    def point_to(self, ox: float, oy: float, orientation: float, dist: float,
                 head: float) -> None:
        if not self.movable():
            return
        rx, ry = dist * math.cos(head), dist * math.sin(head)
        c, s = math.cos(orientation), math.sin(orientation)
        self.dest_x = ox + rx * c - ry * s
        self.dest_y = oy + rx * s + ry * c
        self.timer = 0
        self.count += 1

    def stop(self) -> None:
        if not self.movable():
            return
        self.dest_x = self.dest_y = 0.0
        self.timer = POINT_TO_DURATION
        self.count += 1

    def rel_dest(self, ox: float, oy: float, orientation: float) -> tuple[float, float] | None:
        """The target relative to (ox, oy) rotated by -orientation, or None if not pointing."""
        if not self.pointing():
            return None
        dx, dy = self.dest_x - ox, self.dest_y - oy
        c, s = math.cos(-orientation), math.sin(-orientation)
        return dx * c - dy * s, dx * s + dy * c


@dataclass
class Player:
    """One player's true state and the server-side bookkeeping its messages report."""

    side: str  # "l" or "r"
    unum: int
    team: str
    ptype: PlayerType
    goalie: bool = False
    version: float = 19.0
    x: float = 0.0
    y: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    ax: float = 0.0
    ay: float = 0.0
    body: float = 0.0  # M_angle_body (radians, global)
    body_c: float = 0.0  # M_angle_body_committed
    neck: float = 0.0  # M_angle_neck (relative to the body)
    neck_c: float = 0.0
    stamina: float = 8000.0
    effort: float = 1.0
    recovery: float = 1.0
    capacity: float = 130600.0
    # command counters, in sense_body order
    kick_count: int = 0
    dash_count: int = 0
    turn_count: int = 0
    say_count: int = 0
    turn_neck_count: int = 0
    catch_count: int = 0
    move_count: int = 0
    change_view_count: int = 0
    change_focus_count: int = 0
    # per-cycle flags (Player::resetCommandFlags)
    command_done: bool = False
    turn_neck_done: bool = False
    done_received: bool = False
    kick_cycles: int = -1  # >= 0: "kicked" (k) in see messages
    dash_cycles: int = -1
    tackle_cycles: int = 0  # > 0: tackling (t); body commands ignored
    tackle_count: int = 0
    foul_cycles: int = 0
    card: str = "none"
    # the pending dash of each leg: (power, direction deg) or None
    dash_left: tuple[float, float] | None = None
    dash_right: tuple[float, float] | None = None
    leg_command_left: str | None = None
    leg_command_right: str | None = None
    # view and focus
    view_width: str = "normal"
    visible_angle: float = math.radians(90.0) * 4.0 / 3.0
    visual_send_interval: int = 2
    send_count: int = 0
    synch_see: bool = False
    focus_dist: float = 0.0
    focus_dir: float = 0.0
    arm: Arm = field(default_factory=Arm)
    attention: tuple[str, int] | None = None  # (side, unum)
    attention_count: int = 0
    ball_collide: bool = False
    player_collide: bool = False
    post_collide: bool = False
    enabled: bool = True

    @property
    def sign(self) -> int:
        """+1 for the left side, -1 for the right (rcssserver's ``side()``)."""
        return 1 if self.side == "l" else -1

    def kicked(self) -> bool:
        return self.kick_cycles >= 0

    def tackling(self) -> bool:
        return self.tackle_cycles > 0

    def set_view_width(self, width: str) -> None:
        factor, interval = VIEW_WIDTHS[width]
        self.view_width = width
        self.visible_angle = math.radians(90.0) * factor
        self.visual_send_interval = interval

    def focus_point(self) -> tuple[float, float]:
        """``Player::focusPoint``: pos + polar(focus_dist, body_c + neck_c + focus_dir)."""
        a = normalize_angle(self.body_c + self.neck_c + self.focus_dir)
        return self.x + self.focus_dist * math.cos(a), self.y + self.focus_dist * math.sin(a)


@dataclass
class World:
    """Everything the mock simulates. ``players`` is in the server's order: the left team's
    players by unum, then the right team's (``Stadium::players()``)."""

    sp: ServerParams = DEFAULT_SERVER_PARAMS
    time: int = 0
    play_mode: str = "before_kick_off"
    ball: Ball = field(default_factory=Ball)
    players: list[Player] = field(default_factory=list)
    team_l: str = ""
    team_r: str = ""
    score_l: int = 0
    score_r: int = 0

    def player(self, side: str, unum: int) -> Player | None:
        for p in self.players:
            if p.side == side and p.unum == unum:
                return p
        return None

    def team_players(self, side: str) -> list[Player]:
        return [p for p in self.players if p.side == side]

    def ordered_players(self) -> list[Player]:
        """Enabled players, left team by unum then right team by unum."""
        return sorted((p for p in self.players if p.enabled),
                      key=lambda p: (p.side != "l", p.unum))

    def side_of(self, team: str) -> str | None:
        if team and team == self.team_l:
            return "l"
        if team and team == self.team_r:
            return "r"
        return None


@dataclass(frozen=True)
class PlayerSnapshot:
    """A player's true state: field frame (global, +y down), m, m/cycle, radians."""

    side: str
    unum: int
    team: str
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
    view_width: str
    counts: dict[str, int]
    tackle_cycles: int
    enabled: bool
    scripted: bool


@dataclass(frozen=True)
class WorldSnapshot:
    """The true world at one moment: ``time``, ``play_mode``, ``cycles`` (simulation steps
    run since start, advancing before kick-off too), ``ball`` (x, y, vx, vy), ``players``
    keyed by (side, unum)."""

    time: int
    cycles: int
    play_mode: str
    ball: tuple[float, float, float, float]
    players: dict[tuple[str, int], PlayerSnapshot] = field(default_factory=dict)
    score: tuple[int, int] = (0, 0)
