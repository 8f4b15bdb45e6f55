"""Ball interception and going to a point, vectorised over players (field frame, radians).

One logic for the online player (intercept the ball, go to a formation position) and the
offline simulator's defender. A player's reach after k cycles is bounded by dashing at full
power from rest (`reach_table`); the earliest reachable point of the ball's free path
(`agent.physics.ball_trajectory`) is the interception point.
"""
from __future__ import annotations

import math

import numpy as np

from agent import physics
from agent.params import DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics import KIND_DASH, KIND_NONE, KIND_TURN, BallState

_REACH: dict[tuple, np.ndarray] = {}


def reach_table(pt: PlayerType, n: int, effort: float | None = None,
                sp: ServerParams = DEFAULT_SERVER_PARAMS) -> np.ndarray:
    """Distance (n+1,) in metres a player of type ``pt`` covers from rest in 0..n cycles
    dashing at full power straight ahead (accel capped by player_accel_max, speed by the
    type's player_speed_max)."""
    eff = pt.effort_max if effort is None else float(effort)
    key = (pt.dash_power_rate, pt.player_decay, pt.player_speed_max, eff, sp.player_accel_max, n)
    r = _REACH.get(key)
    if r is None:
        a = min(sp.max_dash_power * pt.dash_power_rate * eff, sp.player_accel_max)
        v, s, out = 0.0, 0.0, [0.0]
        for _ in range(n):
            step = min(v + a, pt.player_speed_max)
            s += step
            v = step * pt.player_decay
            out.append(s)
        r = _REACH[key] = np.array(out)
        r.setflags(write=False)
    return r


def intercept(player_pos: np.ndarray, ball: BallState, pt: PlayerType, horizon: int = 30,
              sp: ServerParams = DEFAULT_SERVER_PARAMS) -> tuple[np.ndarray, np.ndarray]:
    """Earliest cycle k (B,) in 1..horizon at which a player at ``player_pos`` (B, 2) can have
    the ball of its free path within its kickable area, and that ball position (B, 2);
    ``horizon`` when it cannot within it (then the ball's position at the horizon)."""
    bpos, _ = physics.ball_trajectory(ball, horizon, sp, with_velocity=False)   # (H, B, 2)
    reach = reach_table(pt, horizon, sp=sp)[1:]                           # (H,)
    area = pt.player_size + pt.kickable_margin + sp.ball_size
    d = np.hypot(bpos[..., 0] - player_pos[..., 0], bpos[..., 1] - player_pos[..., 1])
    can = d <= reach[:, None] + area
    hit = can.any(axis=0)
    k = np.where(hit, can.argmax(axis=0), horizon - 1)
    return k + 1, bpos[k, np.arange(len(k))]


def go_to(pos: np.ndarray, vel: np.ndarray, body: np.ndarray, target: np.ndarray,
          pt: PlayerType, turn_threshold: float = math.radians(20), arrive: float = 0.5,
          power: float | np.ndarray = 100.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The body command (kind, arg1, arg2), each (B,), that heads for ``target`` (B, 2): turn
    when the target is more than ``turn_threshold`` off the body (the moment corrected for
    the turn inertia at the current speed), else dash at ``power`` towards it (v19 dash
    direction); nothing within ``arrive`` metres."""
    rel = target - pos
    ang = physics.normalize_angle(np.arctan2(rel[:, 1], rel[:, 0]) - body)
    dist = np.hypot(rel[:, 0], rel[:, 1])
    turn = np.abs(ang) > turn_threshold
    moment = ang * (1.0 + pt.inertia_moment * np.hypot(vel[:, 0], vel[:, 1]))
    kind = np.where(dist <= arrive, KIND_NONE, np.where(turn, KIND_TURN, KIND_DASH))
    a1 = np.where(turn, moment, np.broadcast_to(power, dist.shape))
    a2 = np.where(turn, 0.0, ang)
    return kind, a1, a2
