"""``(tackle dir [on])``: ``Player::tackle`` v12+ (success probability, ball acceleration,
tackle noise). Directions in radians relative to the body."""
from __future__ import annotations

import math

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.xp import ARRAYS, FLOATS
from agent.physics.state import BallState, PlayerState, _Array, _ArrayLike, _th, _uniform, _xy


def _tackle_rel(player, ball):
    dx = ball.pos[..., 0] - player.pos[..., 0]
    dy = ball.pos[..., 1] - player.pos[..., 1]
    c, s = np.cos(player.body), np.sin(player.body)
    return dx * c + dy * s, -dx * s + dy * c  # rotated by -body


def _tackle_fail(rx, ry, sp, foul, xp=ARRAYS):
    tackle_dist = xp.where(rx > 0.0, sp.tackle_dist, sp.tackle_back_dist)
    foul = np.asarray(foul, dtype=bool) if xp is ARRAYS else bool(foul)
    exponent = xp.where(foul, sp.foul_exponent, sp.tackle_exponent)
    possible = abs(tackle_dist) > 1.0e-5
    safe = xp.where(possible, tackle_dist, 1.0)
    fail = (abs(rx) / safe) ** exponent + (abs(ry) / sp.tackle_width) ** exponent
    return xp.where(possible, fail, math.inf)


def tackle_probability(player: PlayerState, ball: BallState,
                       sp: ServerParams = DEFAULT_SERVER_PARAMS,
                       foul: _ArrayLike = False) -> _Array:
    """Success probability of a tackle (``Player::tackle``): with the ball at (x, y) in the
    body frame, fail = (|x| / tackle_dist)^e + (|y| / tackle_width)^e (tackle_back_dist when
    x <= 0; no chance when that distance is <= 1e-5, e.g. the default 0); success = 1 - fail
    when fail < 1, else 0. e = tackle_exponent, or foul_exponent where ``foul`` is true (a
    ``(tackle dir on)`` while an opponent has the ball kickable)."""
    rx, ry = _tackle_rel(player, ball)
    return tackle_probability_at(rx, ry, sp, foul)


def tackle_probability_from(px: float, py: float, body: float, bx: float, by: float,
                            sp: ServerParams = DEFAULT_SERVER_PARAMS) -> float:
    """`tackle_probability` of one (non-foul) tackler on plain floats: the tackler at (px, py)
    facing ``body`` (rad), the ball at (bx, by) (m, one frame)."""
    dx, dy = bx - px, by - py
    c, s = math.cos(body), math.sin(body)
    return float(tackle_probability_at(dx * c + dy * s, -dx * s + dy * c, sp, xp=FLOATS))


def tackle_probability_at(rx: _ArrayLike, ry: _ArrayLike, sp: ServerParams = DEFAULT_SERVER_PARAMS,
                          foul: _ArrayLike = False, xp=ARRAYS) -> _Array:
    """`tackle_probability` with the ball already in the tackler's body frame: (rx, ry)
    metres, rx > 0 ahead (arrays, or one ball's floats with ``xp`` `agent.xp.FLOATS`)."""
    if xp is ARRAYS:
        rx, ry = np.asarray(rx, dtype=float), np.asarray(ry, dtype=float)
    fail = _tackle_fail(rx, ry, sp, foul, xp)
    return xp.where(fail < 1.0, 1.0 - fail, 0.0)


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
