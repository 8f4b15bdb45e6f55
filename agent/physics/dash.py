"""``(dash power dir)``: ``Player::dash`` -> ``Leg::dash`` -> ``Player::applyDashEffect``
(``leg.cpp`` ``normalize_dash_power`` / ``normalize_dash_angle``, ``Leg::calcDashAccel``).
Directions in radians relative to the body."""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics.state import EPS, PlayerState, _Array, _ArrayLike, _xy
from agent.xp import ARRAYS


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
