"""The world model's state records: ``SelfState`` (our player), ``ObjectState`` (a ball or
player estimate), ``DribbleInputs`` (what the dribble skill needs); our frame, m, m/cycle, rad."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.localize import wrap
from agent.params import PlayerType

#: Confidence factor per cycle without a sighting (ball, players, own position).
CONF_DECAY = 0.9
#: Players unseen so long are forgotten.
FORGET_CONFIDENCE = 0.05


class _Kinematic:
    """``pos`` and ``vel`` (2,) arrays of a record's x, y, vx, vy (m, m/cycle)."""

    x: float
    y: float
    vx: float
    vy: float

    @property
    def pos(self) -> np.ndarray:
        return np.array((self.x, self.y))

    @property
    def vel(self) -> np.ndarray:
        return np.array((self.vx, self.vy))


@dataclass
class SelfState(_Kinematic):
    """Our own player, our frame. ``pos`` (2,) m, ``vel`` (2,) m/cycle, ``body`` rad,
    ``neck`` rad (head relative to body, from sense_body), stamina/effort/capacity;
    ``pos_time``: the cycle of the last localization (None: never), ``pos_err`` its 1-sigma m
    grown since by prediction, ``face_err`` rad."""

    x: float = 0.0
    y: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    body: float = 0.0
    neck: float = 0.0
    stamina: float = 8000.0
    effort: float = 1.0
    capacity: float = 130600.0
    view_quality: str = "high"
    view_width: str = "normal"
    pos_time: int | None = None
    pos_err: float = math.inf
    face_err: float = math.pi

    @property
    def face(self) -> float:
        """body + neck (rad): the direction of the view cone."""
        return wrap(self.body + self.neck)


@dataclass
class ObjectState(_Kinematic):
    """A ball or player estimate, our frame: ``pos`` / ``vel`` (2,), m and m/cycle;
    ``seen_time`` (cycle of the last sighting), ``vel_time`` (of the last velocity
    observation or own-kick update, None if never), ``conf`` in [0, 1] (1 when just seen,
    x CONF_DECAY per cycle unseen, 0 when it should have been seen and was not). Players also: ``side`` ("our",
    "their" or None), ``unum``/``goalie`` when known, ``body`` rad (None unless seen),
    ``tackling``, ``kicked``; ``tackle_since``: the cycle of the tackle a player is seen
    frozen by (one before its first sighting with the tackle marker), None when not tackling;
    ``seen_at``: (x, y) of the last sighting (None: never seen, or not kept);
    ``marked_time``: the cycle of the last sighting in the view cone, which carries the
    tackle and kick markers (None: never; the close circle carries none)."""

    x: float
    y: float
    vx: float = 0.0
    vy: float = 0.0
    seen_time: int = 0
    vel_time: int | None = None
    conf: float = 1.0
    dist: float = 0.0
    side: str | None = None
    unum: int | None = None
    goalie: bool = False
    body: float | None = None
    tackling: bool = False
    kicked: bool = False
    tackle_since: int | None = None
    seen_at: tuple[float, float] | None = None
    marked_time: int | None = None

    def age(self, now: int) -> int:
        """Cycles since the last sighting."""
        return now - self.seen_time

    def observe_tackle(self, tackling: bool, now: int, tackle_cycles: int) -> None:
        """A sighting at ``now`` with (or without) the tackle marker: a new tackle (not
        tackling before, or its tackle_cycles over) was commanded the cycle before."""
        if not tackling:
            self.tackle_since = None
        elif (self.tackle_since is None or not self.tackling or
              now - self.tackle_since >= tackle_cycles):
            self.tackle_since = now - 1
        self.tackling = tackling

    def frozen(self, now: int, tackle_cycles: int) -> int:
        """Cycles from ``now`` on (now included) in which the player cannot act yet after its
        tackle: the server refuses its commands for tackle_cycles - 1 cycles after the tackle's
        (0 when it is not known to be tackling)."""
        if self.tackle_since is None:
            return 0
        return max(0, tackle_cycles - (now - self.tackle_since))


@dataclass(frozen=True)
class DribbleInputs:
    """What ``agent.skills.dribble`` needs, our frame (attacking +x), m, m/cycle, rad; with the
    age (cycles since seen/localized) and confidence of each part. Obstacle fields are None
    when no opponent is known."""

    self_pos: np.ndarray
    self_vel: np.ndarray
    body_dir: float
    neck_angle: float
    stamina: float
    ball_pos: np.ndarray
    ball_vel: np.ndarray
    obstacle_pos: np.ndarray | None
    obstacle_vel: np.ndarray | None
    player_type: PlayerType
    self_age: int
    ball_age: int
    obstacle_age: int | None
    self_conf: float
    ball_conf: float
    obstacle_conf: float

    def state(self):
        """The ``agent.skills.dribble.DribbleState`` (ValueError if there is no obstacle)."""
        from agent.skills.dribble import DribbleState
        if self.obstacle_pos is None:
            raise ValueError("DribbleInputs.state: no obstacle (opponent) is known")
        return DribbleState(self.self_pos, self.self_vel, self.body_dir, self.stamina,
                            self.ball_pos, self.ball_vel, self.obstacle_pos,
                            self.obstacle_vel, self.player_type, self.neck_angle)
