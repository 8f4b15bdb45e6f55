"""How an object moves in one cycle, ``MPObject::_inc`` (accel and speed caps, noise, decay),
and a free ball's noise-free path over many cycles. Metres, m/cycle."""
from __future__ import annotations

import math

import numpy as np

from agent.params import DEFAULT_SERVER_PARAMS, ServerParams
from agent.physics.state import BallState, _Array, _uniform
from agent.xp import ARRAYS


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
