"""``(kick power dir)``: ``Player::kick`` (kickable area, effective kick power rate, kick
noise). Directions in radians relative to the body; the ball acceleration in the field frame."""
from __future__ import annotations

import math

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics.state import (BallState, PlayerState, _Array, _ArrayLike, _normalize_angle,
                                 _uniform, _xy)
from agent.xp import ARRAYS


def _kick_args(power, direction, sp, xp=ARRAYS):
    """``(kick power dir)``'s arguments as ``Player::kick`` clips them: power to [minpower,
    maxpower], direction (radians) to [minmoment, maxmoment]."""
    return xp.clip(power, sp.minpower, sp.maxpower), xp.clip(direction, sp.minmoment, sp.maxmoment)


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


def _kick_max_rand(dir_diff, dist_ball, bvx, bvy, power, kick_rand, kickable_margin, sp,
                   xp=ARRAYS):
    """``Player::kick``'s noise bound (m/cycle): the noise's length is U(0, max_rand) with
    max_rand = kick_rand * power / maxpower * (pos_rate + speed_rate), pos_rate = 0.5 + 0.25 *
    (dir_diff / pi + dist_ball / kickable_margin), speed_rate = 0.5 + 0.5 * ball speed /
    (ball_speed_max * ball_decay); ``power`` clipped, the ball's velocity (bvx, bvy) before
    the kick."""
    pos_rate = 0.5 + 0.25 * (dir_diff / math.pi + dist_ball / kickable_margin)
    speed_rate = 0.5 + 0.5 * xp.sqrt(bvx * bvx + bvy * bvy) / (sp.ball_speed_max
                                                                * sp.ball_decay)
    return kick_rand * (power / sp.maxpower) * (pos_rate + speed_rate)


def _kick_xy(px, py, body, bx, by, bvx, bvy, power, direction, player_size, kickable_margin,
             kick_power_rate, kick_rand, sp, rng, xp=ARRAYS):
    """Core of ``kick_accel`` on clipped arguments: (accel x, accel y) (``xp``: `agent.xp`
    namespace of the arguments; noise, ``rng``, with arrays only)."""
    ok, dir_diff, dist_ball = _kick_terms(bx - px, by - py, body, player_size,
                                          kickable_margin, sp, xp)
    ax, ay = _kick_push(power, direction, body, ok,
                        _kick_factor(dir_diff, dist_ball, kickable_margin), kick_power_rate, xp)
    if rng is not None:
        max_rand = _kick_max_rand(dir_diff, dist_ball, bvx, bvy, power, kick_rand,
                                  kickable_margin, sp, xp) * ok
        shape = np.broadcast_shapes(np.shape(ax), np.shape(max_rand))
        r = max_rand * _uniform(rng, shape)
        t = math.pi * (2.0 * _uniform(rng, shape) - 1.0)
        ax = ax + r * np.cos(t)
        ay = ay + r * np.sin(t)
    return ax, ay
