"""The rules of a trial on a running rcssserver 19: what is observed each cycle (`Frame`) and
how it is judged. Outcomes use the simulator's rules (`judge`):
success when dribbler and ball are ``pass_distance`` past the defender along the plan axis with
the ball within ``control_distance``; lost when the defender has the ball within its kickable
area or tackles it (a successful tackle sends the ball away within the cycle, so
the ball's distance the cycle before the tackle marker appears counts), or the ball leaves the
field; otherwise a timeout.

`duel_starts` and `DuelConfig` are the 1-vs-1 trial set of issue 13 (played by
`offline.real_trials.run_duels`): the dribbler with the
ball at its feet 6-10 m in front of a standing defender that faces it, anywhere on the field,
both rested; success once the ball is ``beyond`` (6 m) past the defender's start along the duel
axis with the dribbler within ``control_distance`` (2 m) of it, before the defender ever had the
ball within its kickable distance; strict success also needs that no defender tackle touched
the ball (`judge_duel`, `tackle_touched`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from agent.behaviours import BrainParams
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS

from ..simulate import (LOST, LOST_KICK, LOST_OUT, LOST_TACKLE, SUCCESS, RolloutConfig,
                        RolloutResult, StartStates)


class Frame(NamedTuple):
    """One observed cycle of a trial: ball, dribbler and defender positions (2,) in metres,
    field frame, and whether the defender shows the tackle marker (and the dribbler the
    foul-charged one, ``f``: frozen by a foul that touched the ball)."""

    ball: np.ndarray
    dribbler: np.ndarray
    defender: np.ndarray
    tackling: bool
    ball_vel: np.ndarray | None = None      # m/cycle
    defender_body: float | None = None      # rad
    dribbler_kicked: bool = False           # the dribbler's kick marker
    dribbler_body: float | None = None      # rad
    time: int | None = None                 # the server's cycle
    dribbler_fouled: bool = False           # the dribbler's foul-charged marker

    @classmethod
    def of(cls, ball, dribbler, defender, time: int | None = None) -> "Frame":
        """From the trainer's ball and the two players' see_global entries (at ``time``)."""
        return cls(np.array([ball.x, ball.y]), np.array([dribbler.x, dribbler.y]),
                   np.array([defender.x, defender.y]), "t" in defender.markers,
                   np.array([ball.vx, ball.vy]), defender.body, "k" in dribbler.markers,
                   dribbler.body, time, "f" in dribbler.markers)


def _ball_lost(now: Frame, sp, area: float | None) -> tuple[int, int] | None:
    """(LOST, LOST_OUT) once the ball is out of the field, (LOST, LOST_KICK) with the ball
    within the defender's kickable ``area`` (None: the default type's), else None."""
    if area is None:
        area = DEFAULT_PLAYER_TYPE.player_size + DEFAULT_PLAYER_TYPE.kickable_margin + sp.ball_size
    b = now.ball
    if abs(b[0]) > sp.pitch_half_length + sp.ball_size or \
            abs(b[1]) > sp.pitch_half_width + sp.ball_size:
        return LOST, LOST_OUT
    if np.hypot(*(b - now.defender)) <= area:
        return LOST, LOST_KICK
    return None


def judge(before: Frame, now: Frame, axis: np.ndarray, config: RolloutConfig,
          sp=DEFAULT_SERVER_PARAMS, area: float | None = None) -> tuple[int, int] | None:
    """The outcome after the observed cycle ``now`` (``before`` the one before it), with the
    simulator's rules: (LOST, LOST_OUT) once the ball is out of the field; (LOST, LOST_KICK)
    with the ball within the defender's kickable ``area``; (LOST, LOST_TACKLE) when the
    defender tackles with the ball within tackle_dist of it, seen now or, as a tackle sends the
    ball away at once, in the cycle before its tackle marker appeared; (SUCCESS, 0) with ball
    and dribbler ``pass_distance`` past the defender along ``axis`` and the ball within
    ``control_distance`` of the dribbler; None while undecided."""
    lost = _ball_lost(now, sp, area)
    if lost is not None:
        return lost
    b, a, d = now.ball, now.dribbler, now.defender
    if now.tackling and (np.hypot(*(b - d)) <= sp.tackle_dist or (
            not before.tackling and np.hypot(*(before.ball - before.defender)) <= sp.tackle_dist)):
        return LOST, LOST_TACKLE
    if ((b - d) @ axis >= config.pass_distance and (a - d) @ axis >= config.pass_distance
            and np.hypot(*(b - a)) <= config.control_distance):
        return SUCCESS, 0
    return None


# ------------------------------------------------------------------ the duel set (issue 13)

@dataclass(frozen=True)
class DuelConfig:
    """Rules of a duel: ``cycles`` before a timeout, ``beyond`` (m past the defender's start
    along the duel axis the ball must reach), ``control_distance`` (m, dribbler to ball then),
    ``touch_accel`` (m/cycle^2: the ball's unexplained acceleration in the cycle a tackle
    begins above which the tackle touched it)."""

    cycles: int = 100
    beyond: float = 6.0
    control_distance: float = 2.0
    touch_accel: float = 0.3


# the dribbler of the duels never shoots: a shot near the goal (the duel set reaches x = 50)
# ended as "ball out by the dribbler" though the dribble had got past (seen against HELIOS)
DUEL_BRAIN = BrainParams(shoot_distance=0.0)


class Duels(NamedTuple):
    """N duel starts: ``obstacles`` (N, 2), the defenders' field positions, and ``starts``
    (N) in each one's plan frame (trial i pairs obstacles[i] with starts[i])."""

    obstacles: np.ndarray
    starts: StartStates

    def __len__(self) -> int:
        return len(self.obstacles)


#: where the duel sets put the defender (field frame, metres)
DUEL_X_RANGE = (-40.0, 40.0)
DUEL_Y_RANGE = (-28.0, 28.0)


#: m: the held-out duel set's start distance range (dribbler to defender along the plan axis)
#: and its lateral offset bound
HELD_OUT_DISTANCE = (6.0, 10.0)
HELD_OUT_LATERAL = 1.0


def duel_starts(n: int = 300, seed: int = 1913, x_range=DUEL_X_RANGE,
                y_range=DUEL_Y_RANGE, distance=HELD_OUT_DISTANCE,
                lateral: float = HELD_OUT_LATERAL) -> Duels:
    """The held-out duel set (a fixed seed, the same set every time, never used by the GA):
    the defender anywhere on the field (x, y uniform in the ranges), the dribbler 6-10 m in front
    of it on the plan axis (the defender's position towards the opponent goal) and up to 1 m to
    the side, standing (speed 0), body along the axis, the ball at its feet (0.4-0.6 m ahead at up
    to +-20 deg). The defender faces the dribbler (`run_duels`). ``distance`` (lo, hi) and
    ``lateral`` (m) draw another start set the same way (the seed's draws in the same order)."""
    lo, hi = (float(v) for v in distance)
    if not (0.0 < lo <= hi) or not np.isfinite(hi) or not (0.0 <= float(lateral) < np.inf):
        raise ValueError(f"duel start distance must be 0 < low <= high and lateral >= 0 "
                         f"(metres), got distance {distance!r}, lateral {lateral!r}")
    rng = np.random.default_rng(seed)
    ob = np.stack([rng.uniform(*x_range, n), rng.uniform(*y_range, n)], axis=1)
    dist = rng.uniform(lo, hi, n)
    lat = rng.uniform(-float(lateral), float(lateral), n)
    ang = np.radians(rng.uniform(-20.0, 20.0, n))
    r = rng.uniform(0.4, 0.6, n)
    starts = StartStates(np.stack([-dist, lat], axis=1), np.zeros(n),
                         np.stack([r * np.cos(ang), r * np.sin(ang)], axis=1))
    return Duels(ob, starts)


def tackle_touched(before: Frame, now: Frame, sp=DEFAULT_SERVER_PARAMS,
                   touch_accel: float = 0.3, own_kick: tuple[float, float] | None = None) -> bool:
    """Whether a tackle that began between ``before`` and ``now`` (marker off, then on)
    touched the ball. The tackle is judged on the state of ``before`` (commands are executed
    on the state the players saw): no chance outside the tackle area; inside, it touched the ball
    when the ball's unexplained acceleration ``|v_now / ball_decay - v_before|`` exceeds
    ``touch_accel`` (a successful tackle pushes at least ~1 m/cycle^2 towards the tackler's
    front half, the ball's own noise is at most ball_rand * speed). When the dribbler kicked in
    the same cycle, its kick (``own_kick``: power, direction in radians relative to its body,
    as it sent it in that cycle) is taken off first, with ``KICK_NOISE`` more allowed for the
    kick's noise; without it the push cannot be told apart, and the tackle counts as touching
    when it was at least 50% likely. (A push along the kick that the ball's acceleration cap
    swallows is missed.)

    A foul that touches shows no tackle marker (``Player::tackle`` leaves the fouler free:
    HELIOS base fouls), but it freezes the dribbler, whose see_global entry then carries the
    foul-charged marker ``f`` for foul_cycles (``Referee::checkFoul``: only a successful foul,
    the ball kickable for the dribbler): that marker turning on is a touch too."""
    if now.dribbler_fouled and not before.dribbler_fouled:
        return True
    if not now.tackling or before.tackling or before.defender_body is None:
        return False
    d = before.ball - before.defender
    c, s_ = math.cos(before.defender_body), math.sin(before.defender_body)
    rx, ry = d[0] * c + d[1] * s_, -d[0] * s_ + d[1] * c
    from agent.defenders.chaser import tackle_probability
    p = tackle_probability(rx, ry, sp)
    if p <= 0.0:
        return False
    if before.ball_vel is None or now.ball_vel is None:
        return p >= 0.5
    push = now.ball_vel / sp.ball_decay - before.ball_vel
    if now.dribbler_kicked:
        if own_kick is None or before.dribbler_body is None:
            return p >= 0.5
        return float(np.hypot(*(push - own_kick_accel(before, *own_kick, sp)))) > \
            touch_accel + KICK_NOISE
    return float(np.hypot(*push)) > touch_accel


#: the most a kick's noise adds to its acceleration (kick_rand 0.1 x (pos + speed rates <= 2))
KICK_NOISE = 0.2


def own_kick_accel(before: Frame, power: float, direction: float, sp=DEFAULT_SERVER_PARAMS,
                   pt=DEFAULT_PLAYER_TYPE) -> np.ndarray:
    """The ball acceleration (2,), m/cycle^2, of the dribbler's kick (power, direction in
    radians relative to its body) on the state of ``before`` (`agent.physics.kick_accel`,
    noiseless; zero when the ball was not kickable)."""
    from agent.physics import BallState, PlayerState, kick_accel
    me = PlayerState.create(before.dribbler[None], np.zeros((1, 2)),
                            np.array([before.dribbler_body]), sp=sp, ptype=pt)
    ball = BallState.create(before.ball[None], before.ball_vel[None])
    return np.asarray(kick_accel(me, ball, power, direction, sp, pt))[0]


def judge_duel(now: Frame, start_defender: np.ndarray, axis: np.ndarray,
               config: DuelConfig = DuelConfig(), sp=DEFAULT_SERVER_PARAMS,
               area: float | None = None) -> tuple[int, int] | None:
    """The non-strict verdict after the observed cycle ``now``: (LOST, LOST_OUT) once the ball
    is out of the field; (LOST, LOST_KICK) with the ball within the defender's kickable
    ``area``; (SUCCESS, 0) with the ball ``beyond`` m past ``start_defender`` along ``axis``
    and within ``control_distance`` of the dribbler; None while undecided. (A tackle's touch
    is `tackle_touched`, which only the strict rate counts.)"""
    lost = _ball_lost(now, sp, area)
    if lost is not None:
        return lost
    b, a = now.ball, now.dribbler
    if (b - start_defender) @ axis >= config.beyond and np.hypot(*(b - a)) <= config.control_distance:
        return SUCCESS, 0
    return None


@dataclass
class DuelResult:
    """Per duel (N,): non-strict outcome (SUCCESS, LOST, TIMEOUT), loss cause (LOST_KICK: the
    defender had the ball within its kickable distance; LOST_OUT), cycles, progress (m of the
    ball along the axis), ``touched`` (a defender tackle touched the ball before the end) and
    ``strict`` (success with no such touch)."""

    outcome: np.ndarray
    cause: np.ndarray
    cycles: np.ndarray
    progress: np.ndarray
    touched: np.ndarray

    @property
    def strict(self) -> np.ndarray:
        return (self.outcome == SUCCESS) & ~self.touched

    @classmethod
    def concat(cls, parts: "list[DuelResult]") -> "DuelResult":
        """Several results as one, duels in the order given."""
        return cls(*(np.concatenate([getattr(p, f) for p in parts])
                     for f in ("outcome", "cause", "cycles", "progress", "touched")))

    def as_rollouts(self, strict: bool = False) -> RolloutResult:
        """A RolloutResult (for `offline.evaluate.summarise`); ``strict``: a touching tackle
        is a loss by tackle."""
        outcome, cause = self.outcome.copy(), self.cause.copy()
        if strict:
            hit = self.touched & (outcome != LOST)
            outcome[hit], cause[hit] = LOST, LOST_TACKLE
        return RolloutResult(outcome, cause, self.cycles, np.zeros(len(outcome)), self.progress)

