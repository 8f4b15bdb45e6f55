"""The dribble skill's candidate body commands for a state (`_candidates`): none, dashes, turns
and kicks that meet the ball again n cycles later (`_kick_command`, along `_dash_path`).
Floats or arrays (see `agent.skills.dribble.situation`); radians relative to the body."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from agent.params import PlayerType, ServerParams
from agent.skills.dribble.params import DribbleParams
from agent.skills.dribble.situation import _Situation, _wrap
from agent.xp import FLOATS

if TYPE_CHECKING:
    from agent.skills.dribble.constants import _TypeConstants


def _candidates(xp, s: _Situation, tc: "_TypeConstants", prm: DribbleParams, sp: ServerParams,
                pt: PlayerType) -> tuple[list, list]:
    """The candidate commands (arg1, arg2) in the layout of ``tc.kinds`` (none, 4 dashes, 2
    turns, kicks): full and plan power along the body, full power towards the plan's
    direction and towards the ball (v19 omni-directional dash); turns to both directions;
    kicks that meet the ball n cycles later (``tc.ahead``), ``catch_distance`` off the body at
    the plan's ball direction or straight ahead (`_kick_command`). Floats: one entry per
    candidate; arrays: one entry per none/dash/turn candidate, then the kicks as one (kicks,
    n) array each."""
    body = s.body
    # where the ball is heading relative to where the player drifts
    rnx, rny = (s.bx + s.bvx) - (s.x + s.vx), (s.by + s.bvy) - (s.y + s.vy)
    d_goal = _wrap(s.body_goal - body)
    d_ball = _wrap(xp.arctan2(rny, rnx) - body)
    inertia = 1.0 + pt.inertia_moment * xp.sqrt(s.vx * s.vx + s.vy * s.vy)
    a1 = [0.0, 100.0, 100.0 * s.accel_frac, 100.0, 100.0, d_goal * inertia, d_ball * inertia]
    a2 = [0.0, 0.0, 0.0, d_goal, d_ball, 0.0, 0.0]
    ang = body + s.ball_goal
    straight = body + 0.0
    ahead = (xp.cos(straight), xp.sin(straight))
    planned = (xp.cos(ang), xp.sin(ang))
    dirs = (planned, ahead) if prm.straight_kicks else (planned,)
    path = _dash_path(xp, s, ahead[0], ahead[1], tc, sp, pt)
    rate = xp.maximum(s.kick_rate, 1e-9)
    if xp is FLOATS:                        # candidate by candidate
        for n, scale in zip(tc.kick_ahead, tc.kick_scale):
            pnx, pny = path[n - 1]
            for c, sn in dirs:
                k1, k2 = _kick_command(xp, pnx, pny, c, sn, scale, s, rate, prm, sp)
                a1.append(k1)
                a2.append(k2)
        return a1, a2
    # arrays: (N, 1, n) meeting points x (1, 2, n) directions -> (N, 2, n), rows n-major
    pnx = np.stack([path[n - 1][0] for n in tc.kick_ahead])[:, None]
    pny = np.stack([path[n - 1][1] for n in tc.kick_ahead])[:, None]
    c = np.stack([np.broadcast_to(d[0], body.shape) for d in dirs])[None]
    sn = np.stack([np.broadcast_to(d[1], body.shape) for d in dirs])[None]
    k1, k2 = _kick_command(xp, pnx, pny, c, sn, tc.kick_scale_col, s, rate, prm, sp)
    a1.append(k1.reshape(-1, k1.shape[-1]))
    a2.append(k2.reshape(-1, k2.shape[-1]))
    return a1, a2


def _kick_command(xp, pnx, pny, c, sn, scale, s: _Situation, rate, prm: DribbleParams,
                  sp: ServerParams):
    """A kick (power, direction relative to the body) that sends the ball to meet the player
    at (pnx, pny) ``catch_distance`` off it in the direction (c, sn), ``scale`` = the velocity
    per metre of a ball that travels for the cycles until then; ``rate`` the kick power rate
    (power capped at maxpower)."""
    cd = prm.catch_distance
    nx = (pnx + cd * c - s.bx) * scale - s.bvx
    ny = (pny + cd * sn - s.by) * scale - s.bvy
    return (xp.minimum(xp.sqrt(nx * nx + ny * ny) / rate, sp.maxpower),
            _wrap(xp.arctan2(ny, nx) - s.body))


def _dash_path(xp, s: _Situation, cos_body, sin_body, tc: "_TypeConstants", sp: ServerParams,
               pt: PlayerType) -> list:
    """Player positions (x, y), n = 1..n_max cycles from now, if it kicks now and then dashes
    along its body at the plan's acceleration (no noise, speed capped as the server caps)."""
    a = xp.minimum(s.accel_frac * 100.0 * pt.dash_power_rate * s.effort, sp.player_accel_max)
    ax, ay = a * cos_body, a * sin_body
    decay, vmax = pt.player_decay, pt.player_speed_max
    px, py = s.x + s.vx, s.y + s.vy                  # cycle 1: the kick cycle, no dash
    vx, vy = s.vx * decay, s.vy * decay
    path = [(px, py)]
    for _ in range(1, tc.n_max):
        wx, wy = vx + ax, vy + ay
        sv = xp.sqrt(wx * wx + wy * wy)
        if xp.any(sv > vmax):            # else the cap's factor is 1.0 (v * 1.0 == v)
            f = xp.minimum(1.0, vmax / xp.maximum(sv, 1e-12))
            wx, wy = wx * f, wy * f
        px, py = px + wx, py + wy
        vx, vy = wx * decay, wy * decay
        path.append((px, py))
    return path
