"""rcssserver 19 physics, vectorised over leading batch axes.

One model for the online skill's look-ahead and the offline simulator. Every function takes
arrays with any leading batch shape: vectors are ``(..., 2)``, scalars per state ``(...)``;
``PlayerType`` fields may be floats or arrays broadcastable to the batch (heterogeneous types,
see ``agent.params.stack_player_types``). Field frame, metres, m/cycle, radians.

Reproduced from rcssserver 19.0.0 (commit ce87001, ``src/``):

- one cycle (``Stadium::step``): the commands of the cycle were parsed before it (a turn sets
  the body at once, ``Player::turn``; a kick pushes the ball, ``Player::kick`` ->
  ``Stadium::kickTaken``); then ``Player::applyLegsEffect`` pushes the dash acceleration and
  consumes stamina; ``Stadium::incMovableObjects`` runs ``MPObject::_inc`` for every object
  (accel cap -> vel += accel -> speed cap -> noise -> pos += vel -> vel *= decay) and then
  ``Stadium::collisions``; finally ``Player::updateStamina``.
- noise: ``MPObject::noise`` (a vector of length U(0, rand * |v|) in a uniform direction),
  the turn noise ``1 + U(-player_rand, player_rand)``, the kick and tackle noise. ``rng`` is a
  ``numpy.random.Generator``; ``rng=None`` switches all noise off (deterministic).

Not modelled: goal-post collisions in ``MPObject::_inc``, wind (``wind_rand`` 0 in the
defaults), ``slowness_on_top_*`` (1 in the defaults), the goalie catch, the asymmetric v19
bipedal dash ``(dash (l P D) (r P D))`` (a normal dash drives both legs alike, which is what is
modelled), and ball-player collisions outside play_on (``Stadium::calcBallCollisionPos``).
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields, replace
from typing import Any, NamedTuple

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.xp import ARRAYS

__all__ = [
    "KIND_NONE", "KIND_DASH", "KIND_TURN", "KIND_KICK",
    "PlayerState", "BallState", "DashEffect",
    "normalize_angle", "dash_dir_rate", "normalize_dash", "dash_accel", "turn_angle",
    "kickable", "kick_power_rate", "kick_accel", "tackle_probability", "tackle_accel",
    "update_stamina", "step", "step_players", "apply_commands", "command_effects",
    "ball_trajectory",
    "in_field", "goal_crossed",
]

#: Command kinds of ``apply_commands``.
KIND_NONE, KIND_DASH, KIND_TURN, KIND_KICK = 0, 1, 2, 3

EPS = 1.0e-10  # utility.h EPS
TWO_PI = 2.0 * math.pi
_Array = np.ndarray
_ArrayLike = Any


# ----------------------------------------------------------------------------- states

def _vec(name: str, v: _ArrayLike) -> _Array:
    a = np.asarray(v, dtype=float)
    if a.ndim == 0 or a.shape[-1] != 2:
        raise ValueError(f"{name} must have shape (..., 2), got {a.shape}")
    return a


def _scal(v: _ArrayLike) -> _Array:
    return np.asarray(v, dtype=float)


@dataclass(frozen=True)
class PlayerState:
    """A batch of players: ``pos``/``vel`` (..., 2) in m and m/cycle (field frame),
    ``body`` (...) radians, ``stamina``, ``effort``, ``recovery``, ``capacity`` (...) as the
    server's ``sense_body (stamina S E C)`` and ``Player::M_recovery``.

    Arrays are not copied; do not modify them in place. Index the batch axes with ``[...]``,
    e.g. ``player[:, None]`` to broadcast B states against C candidate commands."""

    pos: _Array
    vel: _Array
    body: _Array
    stamina: _Array
    effort: _Array
    recovery: _Array
    capacity: _Array

    def __post_init__(self) -> None:
        object.__setattr__(self, "pos", _vec("PlayerState.pos", self.pos))
        object.__setattr__(self, "vel", _vec("PlayerState.vel", self.vel))
        for name in ("body", "stamina", "effort", "recovery", "capacity"):
            object.__setattr__(self, name, _scal(getattr(self, name)))

    @classmethod
    def create(cls, pos: _ArrayLike, vel: _ArrayLike = (0.0, 0.0), body: _ArrayLike = 0.0,
               stamina: _ArrayLike | None = None, effort: _ArrayLike | None = None,
               recovery: _ArrayLike | None = None, capacity: _ArrayLike | None = None, *,
               sp: ServerParams = DEFAULT_SERVER_PARAMS,
               ptype: PlayerType = DEFAULT_PLAYER_TYPE) -> PlayerState:
        """A state broadcast to one batch shape; missing stamina values are those of
        ``Player::recoverAll`` (stamina_max, effort_max of the type, recover_init = 1,
        stamina_capacity)."""
        pos = _vec("pos", pos)
        vel = _vec("vel", vel)
        body = _scal(body)
        stamina = _scal(sp.stamina_max if stamina is None else stamina)
        effort = _scal(ptype.effort_max if effort is None else effort)
        recovery = _scal(sp.recover_init if recovery is None else recovery)
        capacity = _scal(sp.stamina_capacity if capacity is None else capacity)
        try:
            shape = np.broadcast_shapes(pos.shape[:-1], vel.shape[:-1], body.shape,
                                        stamina.shape, effort.shape, recovery.shape,
                                        capacity.shape)
        except ValueError as exc:
            raise ValueError(f"PlayerState.create: batch shapes do not broadcast: {exc}") from None
        b = np.broadcast_to
        return cls(b(pos, shape + (2,)).copy(), b(vel, shape + (2,)).copy(),
                   b(body, shape).copy(), b(stamina, shape).copy(), b(effort, shape).copy(),
                   b(recovery, shape).copy(), b(capacity, shape).copy())

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """The broadcast batch shape of all fields."""
        return np.broadcast_shapes(self.pos.shape[:-1], self.vel.shape[:-1], self.body.shape,
                                   self.stamina.shape, self.effort.shape,
                                   self.recovery.shape, self.capacity.shape)

    @property
    def speed(self) -> _Array:
        """|vel| (m/cycle)."""
        return np.sqrt(self.vel[..., 0] ** 2 + self.vel[..., 1] ** 2)

    def __getitem__(self, idx: Any) -> PlayerState:
        b = self.body.shape
        if (self.pos.shape[:-1] == b and self.vel.shape[:-1] == b and self.stamina.shape == b
                and self.effort.shape == b and self.recovery.shape == b
                and self.capacity.shape == b):          # every field has the batch shape
            return _new_player(self.pos[idx], self.vel[idx], self.body[idx], self.stamina[idx],
                               self.effort[idx], self.recovery[idx], self.capacity[idx])
        shape = self.batch_shape
        kw = {}
        for f in fields(self):
            a = getattr(self, f.name)
            if f.name in ("pos", "vel"):
                kw[f.name] = np.broadcast_to(a, shape + (2,))[idx]
            else:
                kw[f.name] = np.broadcast_to(a, shape)[idx]
        return PlayerState(**kw)

    def replace(self, **kw: Any) -> PlayerState:
        """A copy with the given fields changed."""
        return replace(self, **kw)


@dataclass(frozen=True)
class BallState:
    """A batch of balls: ``pos``, ``vel`` (..., 2), m and m/cycle, field frame."""

    pos: _Array
    vel: _Array

    def __post_init__(self) -> None:
        object.__setattr__(self, "pos", _vec("BallState.pos", self.pos))
        object.__setattr__(self, "vel", _vec("BallState.vel", self.vel))

    @classmethod
    def create(cls, pos: _ArrayLike, vel: _ArrayLike = (0.0, 0.0)) -> BallState:
        """A ball state broadcast to one batch shape."""
        pos, vel = _vec("pos", pos), _vec("vel", vel)
        try:
            shape = np.broadcast_shapes(pos.shape, vel.shape)
        except ValueError as exc:
            raise ValueError(f"BallState.create: shapes do not broadcast: {exc}") from None
        return cls(np.broadcast_to(pos, shape).copy(), np.broadcast_to(vel, shape).copy())

    @property
    def batch_shape(self) -> tuple[int, ...]:
        return np.broadcast_shapes(self.pos.shape[:-1], self.vel.shape[:-1])

    @property
    def speed(self) -> _Array:
        """|vel| (m/cycle)."""
        return np.sqrt(self.vel[..., 0] ** 2 + self.vel[..., 1] ** 2)

    def __getitem__(self, idx: Any) -> BallState:
        if self.pos.shape == self.vel.shape:
            return _new_ball(self.pos[idx], self.vel[idx])
        shape = self.batch_shape + (2,)
        return BallState(np.broadcast_to(self.pos, shape)[idx],
                         np.broadcast_to(self.vel, shape)[idx])

    def replace(self, **kw: Any) -> BallState:
        """A copy with the given fields changed."""
        return replace(self, **kw)


def _new_player(pos, vel, body, stamina, effort, recovery, capacity) -> PlayerState:
    """Build without validation (internal, arrays already right)."""
    p = object.__new__(PlayerState)
    object.__setattr__(p, "pos", pos)
    object.__setattr__(p, "vel", vel)
    object.__setattr__(p, "body", body)
    object.__setattr__(p, "stamina", stamina)
    object.__setattr__(p, "effort", effort)
    object.__setattr__(p, "recovery", recovery)
    object.__setattr__(p, "capacity", capacity)
    return p


def _new_ball(pos, vel) -> BallState:
    b = object.__new__(BallState)
    object.__setattr__(b, "pos", pos)
    object.__setattr__(b, "vel", vel)
    return b


def _xy(x: _Array, y: _Array) -> _Array:
    x, y = np.broadcast_arrays(x, y)
    out = np.empty(x.shape + (2,))
    out[..., 0] = x
    out[..., 1] = y
    return out


# ----------------------------------------------------------------------------- helpers

def normalize_angle(a: _ArrayLike) -> _Array:
    """utility.h ``normalize_angle``: fmod by 2*pi when |a| > 2*pi, then into [-pi, pi]."""
    return _normalize_angle(np.asarray(a, dtype=float), ARRAYS)


def _normalize_angle(a, xp):
    """Core of ``normalize_angle`` (``xp``: `agent.xp` namespace of ``a``)."""
    big = abs(a) > TWO_PI
    if xp.any(big):
        a = xp.where(big, xp.fmod(a, TWO_PI), a)
    # the same values as the server's two ifs; an add of 0.0 where none applies keeps the
    # arithmetic of the unconditional form (-0.0 + 0.0 == 0.0; x - 0.0 == x)
    low = a < -math.pi
    a = a + TWO_PI * low if xp.any(low) else a + 0.0
    high = a > math.pi
    return a - TWO_PI * high if xp.any(high) else a


def _th(x: _Array, y: _Array) -> _Array:
    """``PVector::th``: atan2(y, x), 0 for the zero vector (np.arctan2(0, 0) is 0 too)."""
    return np.arctan2(y, x)


def _uniform(rng: np.random.Generator, shape: tuple[int, ...]) -> _Array:
    return rng.random(shape)


# ----------------------------------------------------------------------------- dash

def normalize_dash(power: _ArrayLike, direction: _ArrayLike,
                   sp: ServerParams = DEFAULT_SERVER_PARAMS) -> tuple[_Array, _Array]:
    """The dash arguments as the server applies them (``leg.cpp`` ``normalize_dash_power`` /
    ``normalize_dash_angle``): power clipped to [min_dash_power, max_dash_power], direction
    (radians, relative to the body) clipped to [min_dash_angle, max_dash_angle] and rounded to
    a multiple of dash_angle_step (``rint``, half to even)."""
    return _normalize_dash(np.asarray(power, dtype=float), np.asarray(direction, dtype=float),
                           sp, ARRAYS)


def _normalize_dash(power, d, sp, xp):
    """Core of ``normalize_dash`` (``xp``: `agent.xp` namespace of the arguments)."""
    power = xp.clip(power, sp.min_dash_power, sp.max_dash_power)
    d = xp.clip(d, sp.min_dash_angle, sp.max_dash_angle)
    if sp.dash_angle_step >= EPS:
        d = sp.dash_angle_step * xp.rint(d / sp.dash_angle_step)
    return power, d


def dash_dir_rate(direction: _ArrayLike, sp: ServerParams = DEFAULT_SERVER_PARAMS) -> _Array:
    """The dash direction rate (``Leg::calcDashAccel``) for an already normalised direction
    (radians): |d| <= 90 deg: side + (1 - side) * (1 - |d|/90);
    |d| > 90 deg: back - (back - side) * (1 - (|d| - 90)/90); clipped to [0, 1]."""
    return _dash_dir_rate(np.asarray(direction, dtype=float), sp, ARRAYS)


def _dash_dir_rate(direction, sp, xp):
    """Core of ``dash_dir_rate`` (``xp``: `agent.xp` namespace of ``direction``)."""
    ad = abs(direction)
    half = 0.5 * math.pi
    side, back = sp.side_dash_rate, sp.back_dash_rate
    rate = side + (1.0 - side) * (1.0 - ad / half)
    behind = ad > half
    if xp.any(behind):
        rate = xp.where(behind, back - (back - side) * (1.0 - (ad - half) / half), rate)
    return xp.clip(rate, 0.0, 1.0)


class DashEffect(NamedTuple):
    """What a dash does: the acceleration pushed on the player (..., 2) and the stamina after
    the consumption (...). Effort, recovery and capacity change only at the end of the cycle
    (``update_stamina``)."""

    accel: _Array
    stamina: _Array


def dash_accel(player: PlayerState, power: _ArrayLike, direction: _ArrayLike,
               sp: ServerParams = DEFAULT_SERVER_PARAMS,
               ptype: PlayerType = DEFAULT_PLAYER_TYPE) -> DashEffect:
    """``(dash power dir)``: ``Player::dash`` -> both ``Leg::dash`` -> ``Player::applyDashEffect``
    with ``Leg::calcDashAccel``.

    consumed = power (forward) or -2 * power (backward, power < 0), limited to
    stamina + extra_stamina; effective power = consumed (or -consumed / 2 backward);
    |accel| = |effort * power * dir_rate * dash_power_rate| along body + dir (reversed for a
    backward dash); stamina -= consumed (>= 0). No effect when consumed < 1e-5. The cap by
    player_accel_max is applied in ``step`` (``MPObject::_inc``). ``direction`` radians."""
    ax, ay, stamina = _dash(player.body, player.stamina, player.effort,
                            np.asarray(power, dtype=float), np.asarray(direction, dtype=float),
                            ptype.extra_stamina, ptype.dash_power_rate, sp)
    return DashEffect(_xy(ax, ay), stamina)


def _dash(body, stamina, effort, power, direction, extra_stamina, dash_power_rate, sp,
          xp=ARRAYS):
    """``(dash power dir)`` as the server applies it, on raw arguments: `_normalize_dash`
    then `_dash_xy` (accel x, accel y, new stamina)."""
    p, d = _normalize_dash(power, direction, sp, xp)
    return _dash_xy(body, stamina, effort, p, d, extra_stamina, dash_power_rate, sp, xp)


def _dash_xy(body, stamina, effort, p, d, extra_stamina, dash_power_rate, sp, xp=ARRAYS):
    """Core of ``dash_accel`` on normalised arguments: (accel x, accel y, new stamina)
    (``xp``: `agent.xp` namespace of the arguments)."""
    back = p < 0.0
    any_back = xp.any(back)
    consumed = xp.where(back, -2.0 * p, p) if any_back else p
    active = consumed >= 1.0e-5
    consumed = xp.minimum(consumed, stamina + extra_stamina) * active   # x * True == x
    # each leg consumes half; its power is 2 * half (forward) or -half (backward)
    eff_power = xp.where(back, -0.5 * consumed, consumed) if any_back else consumed
    eff_power = xp.clip(eff_power, sp.min_dash_power, sp.max_dash_power)
    mag = abs(effort * eff_power * _dash_dir_rate(d, sp, xp) * dash_power_rate)
    if any_back:
        mag = xp.where(eff_power < 0.0, -mag, mag)
    ang = body + d
    return mag * xp.cos(ang), mag * xp.sin(ang), xp.maximum(0.0, stamina - consumed)


# ----------------------------------------------------------------------------- turn

def turn_angle(moment: _ArrayLike, speed: _ArrayLike,
               sp: ServerParams = DEFAULT_SERVER_PARAMS,
               ptype: PlayerType = DEFAULT_PLAYER_TYPE,
               rng: np.random.Generator | None = None) -> _Array:
    """The body rotation of ``(turn moment)`` (``Player::turn``): moment (radians) clipped to
    [minmoment, maxmoment], times 1 + U(-player_rand, player_rand) when ``rng`` is given,
    divided by 1 + inertia_moment * speed (speed = |vel| at command time, m/cycle)."""
    m = np.clip(np.asarray(moment, dtype=float), sp.minmoment, sp.maxmoment)
    return _turn(m, np.asarray(speed, dtype=float), ptype.inertia_moment, sp, rng)


def _turned_body(body, vx, vy, moment, inertia_moment, sp, rng=None, xp=ARRAYS):
    """The body direction after ``(turn moment)`` (``Player::turn``) for a player moving at
    (vx, vy): the moment clipped to [minmoment, maxmoment], `_turn`, normalised."""
    m = xp.clip(moment, sp.minmoment, sp.maxmoment)
    return _normalize_angle(body + _turn(m, xp.sqrt(vx * vx + vy * vy), inertia_moment, sp, rng),
                            xp)


def _kick_args(power, direction, sp, xp=ARRAYS):
    """``(kick power dir)``'s arguments as ``Player::kick`` clips them: power to [minpower,
    maxpower], direction (radians) to [minmoment, maxmoment]."""
    return xp.clip(power, sp.minpower, sp.maxpower), xp.clip(direction, sp.minmoment, sp.maxmoment)


def _turn(moment, speed, inertia_moment, sp, rng):
    """Core of ``turn_angle`` on a clipped moment."""
    turn = moment / (1.0 + inertia_moment * speed)
    if rng is not None:
        turn = turn * (1.0 + sp.player_rand * (2.0 * _uniform(rng, np.shape(turn)) - 1.0))
    return turn


# ----------------------------------------------------------------------------- kick

def kickable(player: PlayerState, ball: BallState,
             sp: ServerParams = DEFAULT_SERVER_PARAMS,
             ptype: PlayerType = DEFAULT_PLAYER_TYPE) -> _Array:
    """``Player::ballKickable``: |ball - player|^2 <= kickable_area^2, with kickable_area =
    player_size + kickable_margin + ball_size."""
    dx = ball.pos[..., 0] - player.pos[..., 0]
    dy = ball.pos[..., 1] - player.pos[..., 1]
    return dx * dx + dy * dy <= (ptype.player_size + ptype.kickable_margin + sp.ball_size) ** 2


def _kick_terms(dx, dy, body, player_size, kickable_margin, sp, xp=ARRAYS):
    """``Player::kick`` geometry for the ball at (dx, dy) from the player: (kickable,
    dir_diff = |ball angle from the body|, dist_ball = distance - player_size - ball_size)
    (``xp``: `agent.xp` namespace of the arguments)."""
    d2 = dx * dx + dy * dy
    ok = d2 <= (player_size + kickable_margin + sp.ball_size) ** 2
    dir_diff = abs(_normalize_angle(xp.arctan2(dy, dx) - body, xp))
    dist_ball = xp.sqrt(d2) - player_size - sp.ball_size
    return ok, dir_diff, dist_ball


def kick_power_rate(player: PlayerState, ball: BallState,
                    sp: ServerParams = DEFAULT_SERVER_PARAMS,
                    ptype: PlayerType = DEFAULT_PLAYER_TYPE) -> _Array:
    """The effective kick power rate of ``Player::kick`` (accel per unit power):
    kick_power_rate * (1 - 0.25 * dir_diff / pi - 0.25 * dist_ball / kickable_margin), with
    dir_diff = |angle of the ball from the body| and dist_ball = |ball - player| -
    player_size - ball_size; 0 when the ball is not kickable."""
    ok, dir_diff, dist_ball = _kick_terms(ball.pos[..., 0] - player.pos[..., 0],
                                          ball.pos[..., 1] - player.pos[..., 1], player.body,
                                          ptype.player_size, ptype.kickable_margin, sp)
    rate = ptype.kick_power_rate * _kick_factor(dir_diff, dist_ball, ptype.kickable_margin)
    return np.where(ok, rate, 0.0)


def kick_accel(player: PlayerState, ball: BallState, power: _ArrayLike, direction: _ArrayLike,
               sp: ServerParams = DEFAULT_SERVER_PARAMS,
               ptype: PlayerType = DEFAULT_PLAYER_TYPE,
               rng: np.random.Generator | None = None) -> _Array:
    """The ball acceleration (..., 2) of ``(kick power dir)`` (``Player::kick``): power clipped
    to [minpower, maxpower], dir (radians, relative to the body) to [minmoment, maxmoment];
    accel = power * ``kick_power_rate(...)`` along body + dir, plus, with ``rng``, the kick
    noise of length U(0, kick_rand * power/maxpower * (pos_rate + speed_rate)) in a uniform
    direction (pos_rate = 0.5 + 0.25 * (dir_diff/pi + dist_ball/kickable_margin),
    speed_rate = 0.5 + 0.5 * |ball vel| / (ball_speed_max * ball_decay)). Zero when the ball
    is not kickable. ball_accel_max and ball_speed_max are applied in ``step``."""
    power, direction = _kick_args(np.asarray(power, dtype=float),
                                  np.asarray(direction, dtype=float), sp)
    ax, ay = _kick_xy(player.pos[..., 0], player.pos[..., 1], player.body, ball.pos[..., 0],
                      ball.pos[..., 1], ball.vel[..., 0], ball.vel[..., 1], power, direction,
                      ptype.player_size, ptype.kickable_margin, ptype.kick_power_rate,
                      ptype.kick_rand, sp, rng)
    return _xy(ax, ay)


def _kick_factor(dir_diff, dist_ball, kickable_margin):
    """``Player::kick``'s factor of kick_power_rate: 1 - 0.25 * dir_diff / pi - 0.25 *
    dist_ball / kickable_margin (`_kick_terms`)."""
    return 1.0 - 0.25 * dir_diff / math.pi - 0.25 * dist_ball / kickable_margin


def _kick_push(power, direction, body, ok, factor, kick_power_rate, xp=ARRAYS):
    """The noiseless ball acceleration (x, y) of a kick of clipped ``power`` and
    ``direction`` (radians, relative to ``body``) with the ball kickable where ``ok`` and the
    power factor ``factor`` (`_kick_factor`)."""
    eff = power * kick_power_rate * factor * ok      # x * True == x
    ang = direction + body
    return eff * xp.cos(ang), eff * xp.sin(ang)


def _kick_xy(px, py, body, bx, by, bvx, bvy, power, direction, player_size, kickable_margin,
             kick_power_rate, kick_rand, sp, rng, xp=ARRAYS):
    """Core of ``kick_accel`` on clipped arguments: (accel x, accel y) (``xp``: `agent.xp`
    namespace of the arguments; noise, ``rng``, with arrays only)."""
    ok, dir_diff, dist_ball = _kick_terms(bx - px, by - py, body, player_size,
                                          kickable_margin, sp, xp)
    ax, ay = _kick_push(power, direction, body, ok,
                        _kick_factor(dir_diff, dist_ball, kickable_margin), kick_power_rate, xp)
    if rng is not None:
        pos_rate = 0.5 + 0.25 * (dir_diff / math.pi + dist_ball / kickable_margin)
        speed_rate = 0.5 + 0.5 * np.sqrt(bvx * bvx + bvy * bvy) / (sp.ball_speed_max
                                                                  * sp.ball_decay)
        max_rand = kick_rand * (power / sp.maxpower) * (pos_rate + speed_rate) * ok
        shape = np.broadcast_shapes(np.shape(ax), np.shape(max_rand))
        r = max_rand * _uniform(rng, shape)
        t = math.pi * (2.0 * _uniform(rng, shape) - 1.0)
        ax = ax + r * np.cos(t)
        ay = ay + r * np.sin(t)
    return ax, ay


# ----------------------------------------------------------------------------- tackle

def _tackle_rel(player, ball):
    dx = ball.pos[..., 0] - player.pos[..., 0]
    dy = ball.pos[..., 1] - player.pos[..., 1]
    c, s = np.cos(player.body), np.sin(player.body)
    return dx * c + dy * s, -dx * s + dy * c  # rotated by -body


def _tackle_fail(rx, ry, sp, foul):
    tackle_dist = np.where(rx > 0.0, sp.tackle_dist, sp.tackle_back_dist)
    exponent = np.where(np.asarray(foul, dtype=bool), sp.foul_exponent, sp.tackle_exponent)
    possible = np.abs(tackle_dist) > 1.0e-5
    safe = np.where(possible, tackle_dist, 1.0)
    fail = (np.abs(rx) / safe) ** exponent + (np.abs(ry) / sp.tackle_width) ** exponent
    return np.where(possible, fail, np.inf)


def tackle_probability(player: PlayerState, ball: BallState,
                       sp: ServerParams = DEFAULT_SERVER_PARAMS,
                       foul: _ArrayLike = False) -> _Array:
    """Success probability of a tackle (``Player::tackle``): with the ball at (x, y) in the
    body frame, fail = (|x| / tackle_dist)^e + (|y| / tackle_width)^e (tackle_back_dist when
    x <= 0; no chance when that distance is <= 1e-5, e.g. the default 0); success = 1 - fail
    when fail < 1, else 0. e = tackle_exponent, or foul_exponent where ``foul`` is true (a
    ``(tackle dir on)`` while an opponent has the ball kickable)."""
    rx, ry = _tackle_rel(player, ball)
    fail = _tackle_fail(rx, ry, sp, foul)
    return np.where(fail < 1.0, 1.0 - fail, 0.0)


def tackle_accel(player: PlayerState, ball: BallState, direction: _ArrayLike,
                 sp: ServerParams = DEFAULT_SERVER_PARAMS,
                 ptype: PlayerType = DEFAULT_PLAYER_TYPE,
                 rng: np.random.Generator | None = None,
                 foul: _ArrayLike = False) -> _Array:
    """The ball acceleration (..., 2) of a *successful* v12+ tackle (``Player::tackle``):
    angle (radians, relative to the body) clipped to [minmoment, maxmoment];
    |accel| = (max_back_tackle_power + (max_tackle_power - max_back_tackle_power)
    * (1 - |angle|/pi)) * tackle_power_rate * (1 - 0.5 * |angle of the ball from the body|/pi)
    along body + angle; with ``rng`` the noise of length U(0, kick_rand * tackle_rand_factor *
    (pos_rate + speed_rate)), pos_rate = 0.5 + 0.5 * success probability. Draw success
    yourself with ``tackle_probability``; a failed tackle does not touch the ball."""
    ang = np.clip(np.asarray(direction, dtype=float), sp.minmoment, sp.maxmoment)
    rx, ry = _tackle_rel(player, ball)
    eff = ((sp.max_back_tackle_power
            + (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - np.abs(ang) / math.pi))
           * sp.tackle_power_rate)
    eff = eff * (1.0 - 0.5 * np.abs(_th(rx, ry)) / math.pi)
    a = ang + player.body
    ax, ay = eff * np.cos(a), eff * np.sin(a)
    if rng is not None:
        fail = np.minimum(_tackle_fail(rx, ry, sp, foul), 1.0)
        pos_rate = 0.5 + 0.5 * (1.0 - fail)
        bspeed = np.sqrt(ball.vel[..., 0] ** 2 + ball.vel[..., 1] ** 2)
        speed_rate = 0.5 + 0.5 * bspeed / (sp.ball_speed_max * sp.ball_decay)
        max_rand = ptype.kick_rand * sp.tackle_rand_factor * (pos_rate + speed_rate)
        shape = np.broadcast_shapes(np.shape(ax), np.shape(max_rand))
        r = max_rand * _uniform(rng, shape)
        t = math.pi * (2.0 * _uniform(rng, shape) - 1.0)
        ax, ay = ax + r * np.cos(t), ay + r * np.sin(t)
    return _xy(ax, ay)


# ----------------------------------------------------------------------------- stamina

def update_stamina(player: PlayerState, sp: ServerParams = DEFAULT_SERVER_PARAMS,
                   ptype: PlayerType = DEFAULT_PLAYER_TYPE) -> PlayerState:
    """End-of-cycle stamina model, ``Player::updateStamina``: recovery -= recover_dec (>=
    recover_min) when stamina <= recover_dec_thr * stamina_max; effort -= effort_dec (>=
    effort_min of the type) when stamina <= effort_dec_thr * stamina_max; effort +=
    effort_inc (<= effort_max) when stamina >= effort_inc_thr * stamina_max; then stamina +=
    min(recovery * stamina_inc_max, stamina_max - stamina, capacity) and capacity -= that
    (capacity limits only when server stamina_capacity >= 0)."""
    st, rec, eff, cap = _update_stamina(player.stamina, player.recovery, player.effort,
                                        player.capacity, sp, ptype)
    return _new_player(player.pos, player.vel, player.body, st, eff, rec, cap)


def _update_stamina(st, rec, eff, cap, sp, ptype, xp=ARRAYS):
    """Core of ``update_stamina`` (``xp``: `agent.xp` namespace of the arguments)."""
    smax = sp.stamina_max
    low = st <= sp.recover_dec_thr * smax
    if xp.any(low):
        rec = xp.where(low & (rec > sp.recover_min), rec - sp.recover_dec, rec)
        rec = xp.where(low & (rec < sp.recover_min), sp.recover_min, rec)
    emin, emax = ptype.effort_min, ptype.effort_max
    low = st <= sp.effort_dec_thr * smax
    if xp.any(low):
        eff = xp.where(low & (eff > emin), eff - sp.effort_dec, eff)
        eff = xp.where(low & (eff < emin), emin, eff)
    high = (st >= sp.effort_inc_thr * smax) & (eff < emax)
    if xp.any(high):
        eff = xp.where(high, xp.minimum(eff + sp.effort_inc, emax), eff)
    inc = xp.minimum(rec * ptype.stamina_inc_max, smax - st)
    if sp.stamina_capacity >= 0.0:
        inc = xp.minimum(inc, cap)
    st = xp.minimum(st + inc, smax)
    if sp.stamina_capacity >= 0.0:
        cap = xp.maximum(cap - inc, 0.0)
    return st, rec, eff, cap


# ----------------------------------------------------------------------------- movement

def _inc(px, py, vx, vy, ax, ay, max_accel, max_speed, rand, decay, rng, xp=ARRAYS):
    """``MPObject::_inc`` without posts and wind. Returns px, py, vx, vy (new values)
    (``xp``: `agent.xp` namespace of the arguments; noise, ``rng``, with arrays only)."""
    a2 = ax * ax + ay * ay
    over = a2 > max_accel * max_accel
    if xp.any(over):  # where over, a2 > max_accel^2 >= 0: the maximum() changes nothing
        scale = xp.where(over, max_accel / xp.sqrt(xp.maximum(a2, 1e-300)), 1.0)
        ax, ay = ax * scale, ay * scale
    vx = vx + ax
    vy = vy + ay
    s2 = vx * vx + vy * vy
    over = s2 > max_speed * max_speed
    if xp.any(over):
        over = over & (a2 > 0.0)  # capped only when accelerated
        if xp.any(over):
            scale = xp.where(over, max_speed / xp.sqrt(xp.maximum(s2, 1e-300)), 1.0)
            vx, vy = vx * scale, vy * scale
            s2 = vx * vx + vy * vy
    if rng is not None and rand > 0.0:
        r = rand * np.sqrt(s2) * _uniform(rng, vx.shape)
        t = math.pi * (2.0 * _uniform(rng, vx.shape) - 1.0)
        vx = vx + r * np.cos(t)
        vy = vy + r * np.sin(t)
    return px + vx, py + vy, vx * decay, vy * decay


def _collision_pos(ax, ay, bx, by, half, rng, xp=ARRAYS):
    """``Stadium::calcCollisionPos``: both objects moved apart from their midpoint to
    (size_a + size_b)/2 + EPS each (then grown by 0.01 % while still overlapping)
    (``xp``: `agent.xp` namespace of the arguments; ``rng`` with arrays only)."""
    mx = (ax + bx) / 2.0
    my = (ay + by) / 2.0
    max_, may = ax - mx, ay - my
    mbx, mby = bx - mx, by - my
    ra = xp.sqrt(max_ * max_ + may * may)
    rb = xp.sqrt(mbx * mbx + mby * mby)
    same = ((ax == bx) & (ay == by)) | ((ra < EPS) & (rb < EPS))
    length = half + EPS
    fa = length / xp.maximum(ra, EPS)
    fb = length / xp.maximum(rb, EPS)
    max_, may, mbx, mby = max_ * fa, may * fa, mbx * fb, mby * fb
    if xp.any(same):
        ang = (math.pi * (2.0 * _uniform(rng, same.shape) - 1.0) if rng is not None else 0.0)
        ca, sa = length * xp.cos(ang), length * xp.sin(ang)
        max_, may = xp.where(same, ca, max_), xp.where(same, sa, may)
        mbx, mby = xp.where(same, -ca, mbx), xp.where(same, -sa, mby)
    pax, pay, pbx, pby = mx + max_, my + may, mx + mbx, my + mby
    dist2 = (2.0 * half) ** 2
    for _ in range(10):
        close = (pax - pbx) ** 2 + (pay - pby) ** 2 < dist2
        if not xp.any(close):
            break
        ra = xp.sqrt(max_ * max_ + may * may)
        rb = xp.sqrt(mbx * mbx + mby * mby)
        fa = xp.where(close, ra * 1.0001 / xp.maximum(ra, EPS), 1.0)
        fb = xp.where(close, rb * 1.0001 / xp.maximum(rb, EPS), 1.0)
        max_, may, mbx, mby = max_ * fa, may * fa, mbx * fb, mby * fb
        pax, pay, pbx, pby = mx + max_, my + may, mx + mbx, my + mby
    return pax, pay, pbx, pby


def _collisions(xs, ys, vxs, vys, sizes, rng):
    """``Stadium::collisions`` in play_on for objects 0 (the ball) .. M-1 (players), all 1-D
    arrays of one length. Modifies the lists in place."""
    m = len(xs)
    pairs = [(0, j) for j in range(1, m)] + [(i, j) for i in range(1, m) for j in range(i + 1, m)]
    n = xs[0].shape[0]
    collided = [np.zeros(n, dtype=bool) for _ in range(m)]
    for _ in range(10):  # max_loop
        sx = [np.zeros(n) for _ in range(m)]
        sy = [np.zeros(n) for _ in range(m)]
        cnt = [np.zeros(n) for _ in range(m)]
        col_any = False
        for a, b in pairs:
            limit = sizes[a] + sizes[b]
            col = (xs[a] - xs[b]) ** 2 + (ys[a] - ys[b]) ** 2 < limit * limit
            if not np.count_nonzero(col):
                continue
            col_any = True
            pax, pay, pbx, pby = _collision_pos(xs[a], ys[a], xs[b], ys[b], 0.5 * limit, rng)
            for k, px, py in ((a, pax, pay), (b, pbx, pby)):
                sx[k] += np.where(col, px, 0.0)
                sy[k] += np.where(col, py, 0.0)
                cnt[k] += col
        if not col_any:
            break
        for k in range(m):
            hit = cnt[k] > 0
            c = np.where(hit, cnt[k], 1.0)
            xs[k] = np.where(hit, sx[k] / c, xs[k])
            ys[k] = np.where(hit, sy[k] / c, ys[k])
            collided[k] |= hit
    for k in range(m):
        f = np.where(collided[k], COLLISION_VEL, 1.0)  # MPObject::updateCollisionVel
        vxs[k] = vxs[k] * f
        vys[k] = vys[k] * f


def _resolve_collisions(bx, by, bvx, bvy, players_xy, sp, ptypes, shape, rng):
    """Find overlapping states cheaply, run the exact collision loop only on those."""
    def size(pt):
        return pt.player_size if isinstance(pt.player_size, float) else \
            np.broadcast_to(pt.player_size, shape)

    limit2 = [(size(pt) + sp.ball_size) ** 2 for pt in ptypes]
    hit = np.zeros(shape, dtype=bool)
    for (px, py, _, _), l2 in zip(players_xy, limit2):
        hit |= (bx - px) ** 2 + (by - py) ** 2 < l2
    for i in range(len(players_xy)):
        for j in range(i + 1, len(players_xy)):
            pi, pj = players_xy[i], players_xy[j]
            lim = size(ptypes[i]) + size(ptypes[j])
            hit |= (pi[0] - pj[0]) ** 2 + (pi[1] - pj[1]) ** 2 < lim * lim
    if not np.count_nonzero(hit):
        return bx, by, bvx, bvy, players_xy
    idx = np.flatnonzero(hit)

    def sub(a):
        return np.broadcast_to(a, shape).reshape(-1)[idx]

    xs = [sub(bx)] + [sub(p[0]) for p in players_xy]
    ys = [sub(by)] + [sub(p[1]) for p in players_xy]
    vxs = [sub(bvx)] + [sub(p[2]) for p in players_xy]
    vys = [sub(bvy)] + [sub(p[3]) for p in players_xy]
    sizes = [np.full(idx.shape, sp.ball_size)] + [sub(pt.player_size) for pt in ptypes]
    _collisions(xs, ys, vxs, vys, sizes, rng)

    def put(a, v):
        out = np.array(np.broadcast_to(a, shape), dtype=float)  # copy
        out.reshape(-1)[idx] = v
        return out

    bx, by, bvx, bvy = put(bx, xs[0]), put(by, ys[0]), put(bvx, vxs[0]), put(bvy, vys[0])
    players_xy = [(put(p[0], xs[k + 1]), put(p[1], ys[k + 1]), put(p[2], vxs[k + 1]),
                   put(p[3], vys[k + 1])) for k, p in enumerate(players_xy)]
    return bx, by, bvx, bvy, players_xy


def _own(a: _ArrayLike, shape: tuple[int, ...]) -> _Array:
    """``a`` with the batch shape: as is when it has it, else a broadcast copy."""
    a = np.asarray(a, dtype=float)
    return a if a.shape == shape else np.array(np.broadcast_to(a, shape))


def _common_shape(players, ptypes, ball, paccs, bacc) -> tuple[int, ...] | None:
    """The batch shape when every state, acceleration and the ball already have it and the
    player types are scalar (no broadcasting needed), else None."""
    v = ball.pos.shape
    if ball.vel.shape != v or bacc.shape != v:
        return None
    b = v[:-1]
    for p, pt, a in zip(players, ptypes, paccs):
        if (a.shape != v or p.pos.shape != v or p.vel.shape != v or p.body.shape != b
                or p.stamina.shape != b or p.effort.shape != b or p.recovery.shape != b
                or p.capacity.shape != b or not _scalar_type(pt)):
            return None
    return b


def step_players(players: Sequence[PlayerState], ptypes: Sequence[PlayerType], ball: BallState,
                 player_accels: Sequence[_ArrayLike], ball_accel: _ArrayLike,
                 sp: ServerParams = DEFAULT_SERVER_PARAMS,
                 rng: np.random.Generator | None = None
                 ) -> tuple[list[PlayerState], BallState]:
    """One simulation cycle for several players (e.g. dribbler and defender) and the ball,
    after the commands (``Stadium::step`` from ``incMovableObjects`` on):

    for each object ``MPObject::_inc``: accel capped at player_accel_max / ball_accel_max,
    vel += accel, speed capped at player_speed_max (type) / ball_speed_max (only when
    accelerated), noise (player_rand / ball_rand; ``rng=None`` off), pos += vel, vel *= decay;
    then ``Stadium::collisions`` (play_on: overlapping ball-player and player-player pairs are
    pushed apart from their midpoint, repeated up to 10 times; every object that collided gets
    vel *= -0.1); then ``Player::updateStamina``.

    ``players`` carry the stamina *after* the commands (use ``dash_accel``'s stamina, or
    ``apply_commands``); ``player_accels[i]`` (..., 2) is the dash acceleration of player i,
    ``ball_accel`` (..., 2) the sum of kick/tackle accelerations. All batches broadcast to one
    shape, which the results have."""
    if len(players) != len(ptypes) or len(players) != len(player_accels):
        raise ValueError(f"step_players: {len(players)} players, {len(ptypes)} player types and "
                         f"{len(player_accels)} accelerations: need one of each per player")
    if len(players) == 0:
        raise ValueError("step_players: no players given")
    paccs = [_vec(f"player_accels[{i}]", a) for i, a in enumerate(player_accels)]
    bacc = _vec("ball_accel", ball_accel)
    shape = _common_shape(players, ptypes, ball, paccs, bacc)
    if shape is None:
        shapes = [ball.batch_shape, bacc.shape[:-1]]
        for p, pt, a in zip(players, ptypes, paccs):
            shapes += [p.batch_shape, a.shape[:-1], np.shape(pt.player_size),
                       np.shape(pt.player_decay)]
        try:
            shape = np.broadcast_shapes(*shapes)
        except ValueError as exc:
            raise ValueError(f"step_players: batch shapes do not broadcast: {exc}") from None

    def full(a: _Array) -> _Array:  # a read-only broadcast view; nothing is written in place
        return a if a.shape == shape else np.broadcast_to(a, shape)

    bx, by, bvx, bvy = _inc(full(ball.pos[..., 0]), full(ball.pos[..., 1]),
                            full(ball.vel[..., 0]), full(ball.vel[..., 1]), bacc[..., 0],
                            bacc[..., 1], sp.ball_accel_max, sp.ball_speed_max, sp.ball_rand,
                            sp.ball_decay, rng)
    moved = []
    for p, pt, a in zip(players, ptypes, paccs):
        moved.append(_inc(full(p.pos[..., 0]), full(p.pos[..., 1]), full(p.vel[..., 0]),
                          full(p.vel[..., 1]), a[..., 0], a[..., 1], sp.player_accel_max,
                          pt.player_speed_max, sp.player_rand, pt.player_decay, rng))
    bx, by, bvx, bvy, moved = _resolve_collisions(bx, by, bvx, bvy, moved, sp, ptypes, shape, rng)
    out = []
    for p, pt, (px, py, vx, vy) in zip(players, ptypes, moved):
        st, rec, eff, cap = _update_stamina(p.stamina, p.recovery, p.effort, p.capacity, sp, pt)
        out.append(_new_player(_xy(px, py), _xy(vx, vy), _own(p.body, shape), _own(st, shape),
                               _own(eff, shape), _own(rec, shape), _own(cap, shape)))
    return out, _new_ball(_xy(bx, by), _xy(bvx, bvy))


def step(player: PlayerState, ball: BallState, player_accel: _ArrayLike, ball_accel: _ArrayLike,
         sp: ServerParams = DEFAULT_SERVER_PARAMS, ptype: PlayerType = DEFAULT_PLAYER_TYPE,
         rng: np.random.Generator | None = None) -> tuple[PlayerState, BallState]:
    """``step_players`` for one player and the ball: returns (player, ball) one cycle later."""
    players, ball = step_players([player], [ptype], ball, [player_accel], ball_accel, sp, rng)
    return players[0], ball


class _Gather:
    """Pick the batch elements ``idx`` (flat indices into ``work``) of arrays that broadcast
    to ``work``, without materialising the broadcast (one flat index per source shape)."""

    def __init__(self, idx: _Array, work: tuple[int, ...]) -> None:
        self.coords = np.unravel_index(idx, work)
        self.ndim = len(work)
        self.flat: dict[tuple[int, ...], _Array] = {}

    def __call__(self, a: _ArrayLike) -> _Array:
        a = np.asarray(a, dtype=float)
        if a.ndim == 0:
            return a
        flat = self.flat.get(a.shape)
        if flat is None:
            own = self.coords[self.ndim - a.ndim:]
            own = tuple(c if n > 1 else 0 for c, n in zip(own, a.shape))
            flat = self.flat[a.shape] = np.ravel_multi_index(own, a.shape)
        return a.reshape(-1).take(flat)


class _Take:
    """`_Gather` for 1-D batches: the elements ``idx`` of (B,) arrays (scalars as they are)."""

    def __init__(self, idx: _Array) -> None:
        self.idx = idx

    def __call__(self, a: _ArrayLike) -> _Array:
        a = np.asarray(a, dtype=float)
        return a if a.ndim == 0 else a[self.idx]


def _one_batch_axis(player: PlayerState, ball: BallState, kind: _Array, arg1: _Array,
                    arg2: _Array, ptype: PlayerType) -> bool:
    """Whether every batch array has the one shape (B,) of ``kind`` (vectors (B, 2)), the
    arguments (B,) or scalars, and the player type is one scalar type: the common case (a
    simulator's B states), where no broadcasting is needed."""
    if kind.ndim != 1 or not _scalar_type(ptype):
        return False
    b, v = kind.shape, kind.shape + (2,)
    return (player.pos.shape == v and player.vel.shape == v and ball.pos.shape == v
            and ball.vel.shape == v and player.body.shape == b and player.stamina.shape == b
            and player.effort.shape == b and player.recovery.shape == b
            and player.capacity.shape == b and arg1.shape in (b, ()) and arg2.shape in (b, ()))


def _check_kind(kind: _Array) -> None:
    """The ``kind`` argument of ``apply_commands``: integers 0..3."""
    if not np.issubdtype(kind.dtype, np.integer):
        raise ValueError(f"apply_commands: kind must be integers 0..3, got dtype {kind.dtype}")
    if kind.size and (kind.min() < KIND_NONE or kind.max() > KIND_KICK):
        raise ValueError("apply_commands: kind must be 0 (none), 1 (dash), 2 (turn) or 3 (kick)")


# ------------------------------------------------------- apply_commands: noiseless fast path
#
# The online skill evaluates one candidate set (C commands) for each of B states: ``kind``
# varies along one axis only (the candidate axis: (C,) against states (B, 1), or (C, 1)
# against states (1, B)), the player type is one scalar type and there is no noise. The fast
# path below computes each command kind on its slice of the candidate axis by plain
# broadcasting (the states keep their size-1 axis), runs ``_inc`` and resolves the only
# possible collision, ball-player, on the overlapping elements. Per element it does the same
# floating point operations, in the same order, as the general path (tested equal in
# tests/test_dribble_speedpath.py), so results are identical.

_SCALAR_TYPES: dict[int, tuple[PlayerType, bool]] = {}
_COLUMN_PLANS: dict[tuple, tuple[tuple[int, Any], ...]] = {}
_CACHE_MAX = 64


def _scalar_type(ptype: PlayerType) -> bool:
    """True when every field of ``ptype`` is a plain number (one type for the whole batch).
    Cached by identity (player types are frozen)."""
    hit = _SCALAR_TYPES.get(id(ptype))
    if hit is not None and hit[0] is ptype:
        return hit[1]
    ok = all(isinstance(v, (int, float)) for v in vars(ptype).values())
    if len(_SCALAR_TYPES) >= _CACHE_MAX:
        _SCALAR_TYPES.clear()
    _SCALAR_TYPES[id(ptype)] = (ptype, ok)
    return ok


def _candidate_axis(kind: _Array) -> int | None:
    """The axis along which ``kind`` varies, counted from the last (0: the last axis), 0 when it
    does not vary, None when it varies along several (no fast path)."""
    axes = [i for i, n in enumerate(kind.shape) if n != 1]
    if len(axes) > 1:
        return None
    return kind.ndim - 1 - axes[0] if axes else 0


def _column_plan(kind: _Array) -> tuple[tuple[int, Any], ...]:
    """For a ``kind`` that varies along one axis only (the candidate axis): ((kind, columns),
    ...) for the command kinds present, columns a slice (contiguous) or an index array along
    that axis, or None for all of it. Validates ``kind``; cached for short kind arrays (one
    candidate set)."""
    key = None
    if kind.size <= 256:
        key = (kind.dtype.str, kind.shape, kind.tobytes())
        hit = _COLUMN_PLANS.get(key)
        if hit is not None:
            return hit
    _check_kind(kind)
    row = kind.reshape(-1)
    plan = []
    for k in (KIND_DASH, KIND_TURN, KIND_KICK):
        cols = np.flatnonzero(row == k)
        if cols.size == 0:
            continue
        if cols.size == row.size:
            plan.append((k, None))
        elif int(cols[-1]) - int(cols[0]) + 1 == cols.size:
            plan.append((k, slice(int(cols[0]), int(cols[-1]) + 1)))
        else:
            plan.append((k, cols))
    out = tuple(plan)
    if key is not None:
        if len(_COLUMN_PLANS) >= _CACHE_MAX:
            _COLUMN_PLANS.clear()
        _COLUMN_PLANS[key] = out
    return out


def _cols(a: _Array, cols: Any, axis: int = 0) -> _Array:
    """The columns ``cols`` along the candidate axis (``axis`` from the last) of a batch
    array; the array as is where it broadcasts along that axis."""
    if cols is None or a.ndim <= axis or a.shape[-1 - axis] == 1:
        return a
    return a[(Ellipsis, cols) + (slice(None),) * axis]


def _put(out: _Array, cols: Any, axis: int, value: _ArrayLike) -> None:
    """``out`` (the full batch shape) at columns ``cols`` along the candidate axis = value."""
    if cols is None:
        out[...] = value
    else:
        out[(Ellipsis, cols) + (slice(None),) * axis] = value


def _filled(shape: tuple[int, ...], a: _ArrayLike) -> _Array:
    """A new float array of ``shape`` holding ``a`` broadcast (``_own`` without the view)."""
    out = np.empty(shape)
    out[...] = a
    return out


def _own_fast(a: _Array, shape: tuple[int, ...]) -> _Array:
    """``_own`` for an array already float: as is when it has the shape, else a copy."""
    return a if a.shape == shape else _filled(shape, a)


def _pack(x: _Array, y: _Array) -> _Array:
    """(..., 2) from two arrays of one shape."""
    out = np.empty(x.shape + (2,))
    out[..., 0] = x
    out[..., 1] = y
    return out


def _collide_ball_player(bx, by, bvx, bvy, px, py, pvx, pvy, limit, xp=ARRAYS):
    """``_collisions`` for the two objects ball (0) and one player (1): the 8 values after it
    (``xp``: `agent.xp` namespace of the arguments); ``limit`` = ball_size + player_size. The
    same operations as the general loop for M = 2: every sum there has a single term, so the
    positions are simply replaced."""
    collided = False
    for _ in range(10):  # max_loop
        col = _overlap(bx, by, px, py, limit)
        if not xp.any(col):
            break
        pax, pay, pbx, pby = _collision_pos(bx, by, px, py, 0.5 * limit, None, xp)
        bx, by = xp.where(col, pax, bx), xp.where(col, pay, by)
        px, py = xp.where(col, pbx, px), xp.where(col, pby, py)
        collided = collided | col
    if xp.any(collided):  # MPObject::updateCollisionVel
        f = COLLISION_VEL
        bvx, bvy = xp.where(collided, bvx * f, bvx), xp.where(collided, bvy * f, bvy)
        pvx, pvy = xp.where(collided, pvx * f, pvx), xp.where(collided, pvy * f, pvy)
    return bx, by, bvx, bvy, px, py, pvx, pvy


#: ``MPObject::updateCollisionVel``: an object that collided in a cycle keeps this factor of
#: its velocity (every overlapping ball-player pair collides: with one player, exactly the
#: pair that overlaps after the moves, `_overlap`).
COLLISION_VEL = -0.1


def _overlap(bx, by, px, py, limit):
    """Whether ball and player overlap (``limit`` = ball_size + player_size): the collision
    test of ``Stadium::collisions``."""
    return (bx - px) ** 2 + (by - py) ** 2 < limit * limit


def _ball_player_collision(bx, by, bvx, bvy, px, py, pvx, pvy, limit, xp=ARRAYS):
    """``Stadium::collisions`` in play_on for the ball and one player after their ``_inc``:
    the 8 values (ball x, y, vx, vy, player x, y, vx, vy) with the overlapping elements
    resolved by ``_collide_ball_player``. ``limit`` = ball_size + player_size. Arrays
    (``xp`` = ARRAYS) must all have one shape and are modified in place (the collision is
    computed on the overlapping elements only)."""
    hit = _overlap(bx, by, px, py, limit)
    if not xp.any(hit):
        return bx, by, bvx, bvy, px, py, pvx, pvy
    values = (bx, by, bvx, bvy, px, py, pvx, pvy)
    if xp is not ARRAYS:
        return _collide_ball_player(*values, limit, xp)
    idx = np.flatnonzero(hit)
    arrays = [a.reshape(-1) for a in values]
    sub = _collide_ball_player(*(a[idx] for a in arrays), limit)
    for a, s in zip(arrays, sub):
        a[idx] = s
    return values


def _apply_commands_noiseless(player: PlayerState, ball: BallState, kind: _Array, arg1: _Array,
                              arg2: _Array, sp: ServerParams,
                              ptype: PlayerType) -> tuple[PlayerState, BallState] | None:
    """Fast path of ``apply_commands`` (no noise, one scalar player type, ``kind`` varying along
    one batch axis only): the same results, without gathering states per command. None for a
    single state (batch shape ()), which the general path handles."""
    ppx, ppy = player.pos[..., 0], player.pos[..., 1]
    pvx, pvy = player.vel[..., 0], player.vel[..., 1]
    bpx, bpy = ball.pos[..., 0], ball.pos[..., 1]
    bvx, bvy = ball.vel[..., 0], ball.vel[..., 1]
    try:
        shape = np.broadcast(ppx, pvx, player.body, player.stamina, player.effort,
                             player.recovery, player.capacity, bpx, bvx, kind, arg1, arg2).shape
    except ValueError as exc:
        raise ValueError(f"apply_commands: shapes do not broadcast: {exc}") from None
    if not shape:
        return None
    plan = _column_plan(kind)
    ax = _candidate_axis(kind)
    f = np.asarray  # the general path sees the type's fields as 0-d arrays: keep its arithmetic
    body = _filled(shape, player.body)
    stamina = _filled(shape, player.stamina)
    pax, pay, bax, bay = (np.zeros(shape) for _ in range(4))
    for k, cols in plan:
        def c(a: _Array) -> _Array:
            return _cols(a, cols, ax)

        pbody = c(player.body)
        if k == KIND_DASH:
            dx, dy, st = _dash(pbody, c(player.stamina), c(player.effort), c(arg1), c(arg2),
                               f(ptype.extra_stamina, dtype=float),
                               f(ptype.dash_power_rate, dtype=float), sp)
            _put(pax, cols, ax, dx)
            _put(pay, cols, ax, dy)
            _put(stamina, cols, ax, st)
        elif k == KIND_TURN:
            _put(body, cols, ax, _turned_body(pbody, c(pvx), c(pvy), c(arg1),
                                              f(ptype.inertia_moment, dtype=float), sp))
        else:
            power, direction = _kick_args(c(arg1), c(arg2), sp)
            kx, ky = _kick_xy(c(ppx), c(ppy), pbody, c(bpx), c(bpy), c(bvx), c(bvy), power,
                              direction, f(ptype.player_size, dtype=float),
                              f(ptype.kickable_margin, dtype=float),
                              f(ptype.kick_power_rate, dtype=float),
                              f(ptype.kick_rand, dtype=float), sp, None)
            _put(bax, cols, ax, kx)
            _put(bay, cols, ax, ky)

    # the cycle (step_players for one player): _inc, collisions, stamina
    bx, by, bvx, bvy = _inc(bpx, bpy, bvx, bvy, bax, bay, sp.ball_accel_max, sp.ball_speed_max,
                            sp.ball_rand, sp.ball_decay, None)
    px, py, vx, vy = _inc(ppx, ppy, pvx, pvy, pax, pay, sp.player_accel_max,
                          ptype.player_speed_max, sp.player_rand, ptype.player_decay, None)
    bx, by, bvx, bvy, px, py, vx, vy = _ball_player_collision(
        bx, by, bvx, bvy, px, py, vx, vy, sp.ball_size + ptype.player_size)
    st, rec, eff, cap = _update_stamina(stamina, player.recovery, player.effort,
                                        player.capacity, sp, ptype)
    return (_new_player(_pack(px, py), _pack(vx, vy), body, _own_fast(st, shape),
                        _own_fast(np.asarray(eff, dtype=float), shape),
                        _own_fast(np.asarray(rec, dtype=float), shape),
                        _own_fast(np.asarray(cap, dtype=float), shape)),
            _new_ball(_pack(bx, by), _pack(bvx, bvy)))


def apply_commands(player: PlayerState, ball: BallState, kind: _ArrayLike, arg1: _ArrayLike,
                   arg2: _ArrayLike, sp: ServerParams = DEFAULT_SERVER_PARAMS,
                   ptype: PlayerType = DEFAULT_PLAYER_TYPE,
                   rng: np.random.Generator | None = None) -> tuple[PlayerState, BallState]:
    """One cycle with one body command per state, for a batch of mixed candidate commands.

    ``kind`` (int array): ``KIND_NONE`` 0, ``KIND_DASH`` 1 (arg1 = power, arg2 = direction),
    ``KIND_TURN`` 2 (arg1 = moment), ``KIND_KICK`` 3 (arg1 = power, arg2 = direction);
    directions and moments in radians relative to the body. The command is applied as the
    server does (``dash_accel``, ``turn_angle``, ``kick_accel``; a kick of a ball out of reach
    does nothing) and the cycle is run with ``step``. ``kind``, ``arg1``, ``arg2`` broadcast
    against the states: for B states and C candidates pass ``player[:, None]``,
    ``ball[:, None]`` and (B, C) command arrays; the results have shape (B, C)."""
    kind = np.asarray(kind)
    arg1 = np.asarray(arg1, dtype=float)
    arg2 = np.asarray(arg2, dtype=float)
    if rng is None and _candidate_axis(kind) is not None and _scalar_type(ptype):
        fast = _apply_commands_noiseless(player, ball, kind, arg1, arg2, sp, ptype)
        if fast is not None:
            return fast
    moved, paccel, baccel = command_effects(player, ball, kind, arg1, arg2, sp, ptype, rng)
    return step(moved, ball, paccel, baccel, sp, ptype, rng)


def command_effects(player: PlayerState, ball: BallState, kind: _ArrayLike, arg1: _ArrayLike,
                    arg2: _ArrayLike, sp: ServerParams = DEFAULT_SERVER_PARAMS,
                    ptype: PlayerType = DEFAULT_PLAYER_TYPE,
                    rng: np.random.Generator | None = None
                    ) -> tuple[PlayerState, _Array, _Array]:
    """What one body command per state does before the cycle's movement, as the server
    applies it (``Player::dash`` / ``turn`` / ``kick``): the player after a turn (body) and a
    dash (stamina), its dash acceleration (..., 2) and the kick's ball acceleration (..., 2).
    ``kind``, ``arg1``, ``arg2`` as in `apply_commands` (which is this plus `step`); each
    command is computed only for the states that chose it."""
    kind = np.asarray(kind)
    arg1 = np.asarray(arg1, dtype=float)
    arg2 = np.asarray(arg2, dtype=float)
    _check_kind(kind)
    if _one_batch_axis(player, ball, kind, arg1, arg2, ptype):
        shape = kind.shape                  # (B,) everywhere: plain indexing gathers
    else:
        try:
            shape = np.broadcast_shapes(player.batch_shape, ball.batch_shape, kind.shape,
                                        arg1.shape, arg2.shape,
                                        *(np.shape(v) for v in vars(ptype).values()))
        except ValueError as exc:
            raise ValueError(f"command_effects: shapes do not broadcast: {exc}") from None
    work = shape if shape else (1,)
    kinds = np.broadcast_to(kind, work).reshape(-1)
    paccel = np.zeros(work + (2,))
    baccel = np.zeros(work + (2,))
    # C order: reshape(-1) below must be a view of these (a broadcast copy may not be C order)
    body = np.array(np.broadcast_to(player.body, work), dtype=float, order="C")
    stamina = np.array(np.broadcast_to(player.stamina, work), dtype=float, order="C")
    flat_pacc, flat_bacc = paccel.reshape(-1, 2), baccel.reshape(-1, 2)
    flat_body, flat_stamina = body.reshape(-1), stamina.reshape(-1)

    # each command is computed only for the states that chose it
    for k in (KIND_DASH, KIND_TURN, KIND_KICK):
        idx = np.flatnonzero(kinds == k)
        if idx.size == 0:
            continue
        g = _Take(idx) if len(work) == 1 else _Gather(idx, work)

        pbody = g(player.body)
        if k == KIND_DASH:
            ax, ay, st = _dash(pbody, g(player.stamina), g(player.effort), g(arg1), g(arg2),
                               g(ptype.extra_stamina), g(ptype.dash_power_rate), sp)
            flat_pacc[idx, 0], flat_pacc[idx, 1], flat_stamina[idx] = ax, ay, st
        elif k == KIND_TURN:
            flat_body[idx] = _turned_body(pbody, g(player.vel[..., 0]), g(player.vel[..., 1]),
                                          g(arg1), g(ptype.inertia_moment), sp, rng)
        else:
            power, direction = _kick_args(g(arg1), g(arg2), sp)
            ax, ay = _kick_xy(g(player.pos[..., 0]), g(player.pos[..., 1]), pbody,
                              g(ball.pos[..., 0]), g(ball.pos[..., 1]), g(ball.vel[..., 0]),
                              g(ball.vel[..., 1]), power, direction, g(ptype.player_size),
                              g(ptype.kickable_margin), g(ptype.kick_power_rate),
                              g(ptype.kick_rand), sp, rng)
            flat_bacc[idx, 0], flat_bacc[idx, 1] = ax, ay
    if not shape:
        paccel, baccel, body, stamina = paccel[0], baccel[0], body[0], stamina[0]
    moved = _new_player(player.pos, player.vel, body, stamina, player.effort, player.recovery,
                        player.capacity)
    return moved, paccel, baccel


def ball_trajectory(ball: BallState, n_cycles: int,
                    sp: ServerParams = DEFAULT_SERVER_PARAMS,
                    with_velocity: bool = True) -> tuple[_Array, _Array | None]:
    """Noise-free positions and velocities of a free ball for cycles 1..n_cycles (no kick, no
    collision): pos_k = pos + vel * (1 - decay^k) / (1 - decay), vel_k = vel * decay^k.
    Returns two arrays of shape (n_cycles, ..., 2) (the velocities None unless
    ``with_velocity``)."""
    if int(n_cycles) != n_cycles or n_cycles < 0:
        raise ValueError(
            f"ball_trajectory: n_cycles must be a non-negative integer, got {n_cycles}")
    k = np.arange(1, int(n_cycles) + 1, dtype=float).reshape((-1,) + (1,) * ball.pos.ndim)
    dk = sp.ball_decay ** k
    pos = ball.pos + ball.vel * (1.0 - dk) / (1.0 - sp.ball_decay)
    return pos, (ball.vel * dk if with_velocity else None)


# ----------------------------------------------------------------------------- field

def in_field(pos: _ArrayLike, sp: ServerParams = DEFAULT_SERVER_PARAMS) -> _Array:
    """Whether the ball is in play (``TouchRef::analyseImpl``): out once |x| > 52.5 +
    ball_size or |y| > 34 + ball_size (the whole ball beyond the line). ``pos`` (..., 2)."""
    pos = _vec("pos", pos)
    return ((np.abs(pos[..., 0]) <= sp.pitch_half_length + sp.ball_size)
            & (np.abs(pos[..., 1]) <= sp.pitch_half_width + sp.ball_size))


def goal_crossed(prev_pos: _ArrayLike, pos: _ArrayLike,
                 sp: ServerParams = DEFAULT_SERVER_PARAMS) -> _Array:
    """``Referee::crossGoalLine`` for both goals: +1 where the ball moving from ``prev_pos``
    to ``pos`` crossed x = +(52.5 + ball_size) between the posts (|y at the line| <=
    goal_width/2 + goal_post_radius), -1 for the goal at -x, 0 otherwise (int array)."""
    prev = _vec("prev_pos", prev_pos)
    pos = _vec("pos", pos)
    line = sp.pitch_half_length + sp.ball_size
    mouth = sp.goal_half_width + sp.goal_post_radius
    x0, y0, x1, y1 = prev[..., 0], prev[..., 1], pos[..., 0], pos[..., 1]
    dx = x1 - x0
    moving = dx != 0.0
    grad = (y1 - y0) / np.where(moving, dx, 1.0)
    offset = y0 - grad * x0
    side = np.sign(x1)
    y_at_line = grad * (side * line) + offset
    ok = (moving & (np.abs(x1) > line) & (np.abs(x0) <= line)
          & ~((np.abs(y0) > mouth) & (np.abs(x0) > sp.pitch_half_length))
          & (np.abs(y_at_line) <= mouth))
    return np.where(ok, side, 0.0).astype(int)
