"""Where a defender's successful tackle sends the ball: the push models of the tackle counter.

The server adds a tackle's push to our kick of the same cycle (``Ball::push``), so the counter
(`agent.skills.duel.counter`) must know the push before it sees it. Two rules, one per kind
of defender the project plays against, chosen per opponent by what it was seen to do
(`agent.world.tackle_rates.TackleRates.push_model`):

- `PUSH_TOWARDS_GOAL` (0): the reference chaser's (`agent.defenders.chaser`): the tackle
  aimed at its attacking direction (-x in our frame) as far as its body allows (within
  90 deg of it), and the tackler frozen for tackle_cycles afterwards.
- `PUSH_OUT_OF_REACH` (1): HELIOS base's (helios-base ``TackleGenerator``, used by
  ``Bhv_BasicTackle`` for protocol 14+): of 40 tackle directions (every 9 deg around its
  body) the one whose ball scores best by ``10000 * goal_angle_rate * y_rate * opp_rate``:
  away from its own goal (+x here; ``1 - exp(-diff^2 / (2 * 40^2))``, diff in deg), the ball's
  end point (where we would reach it, or where it leaves the pitch) near a touchline
  (``exp(-(|y| - W)^2 / (2 * (0.7 W)^2))``, 1 beyond it), and we (the only opponent it
  considers here) late for it (``1 - exp(-n^2 / (2 * 30^2))``, n our reach step, 1000 when the
  ball leaves the pitch first); a ball into its own goal mouth penalised, into ours from
  within 20 m taken as a shot. Our reach step is its ``predictOpponentReachStep`` without the
  turn term: our inertia point, full dashes from rest, its 0.5 m bonus. HELIOS base fouls
  (``foul`` on, no card yet, outside its penalty area), and a foul that touches leaves the
  fouler free at once (``Player::tackle``: tackle_cycles 0 after a foul; the counter still
  takes it as frozen, which measured better: `counter_outcomes`). On a real recording against
  HELIOS base (200 duels 2-4 m, 110 pushes of the ball by its tackles) this rule gave the
  push's direction within 20 deg in 94 of 110 (median 4 deg), the chaser's rule in 18 (median
  37 deg); on one against the chaser (240 pushes) the chaser's rule in 234, this one in 33.

Field frame (we attack +x), metres, m/cycle, radians; (B,) arrays.
"""
from __future__ import annotations

import math

import numpy as np

from agent import physics
from agent.params import PlayerType, ServerParams
from agent.skills.duel.courses import _wrap
from agent.skills.intercept import reach_table

PUSH_TOWARDS_GOAL = 0
PUSH_OUT_OF_REACH = 1
PUSH_MODELS = (PUSH_TOWARDS_GOAL, PUSH_OUT_OF_REACH)

#: TackleGenerator's directions: ANGLE_DIVS 40 from minmoment
_ANGLE_DIVS = 40
#: cycles of the ball's path followed for our reach step (TackleGenerator: 50 before 1000)
_REACH_CYCLES = 50


def chaser_push(dx, dy, dbody, bx, by, sp: ServerParams, dt: PlayerType) -> tuple:
    """The ball acceleration (x, y) (B,) of `PUSH_TOWARDS_GOAL`'s tackle by a defender at
    (dx, dy) facing ``dbody`` on a ball at (bx, by) (noiseless `agent.physics.tackle_accel`)."""
    dbody = np.asarray(dbody, float)
    de = physics.PlayerState.create(np.stack([dx, dy], axis=1), np.zeros((len(dbody), 2)),
                                    dbody, sp=sp, ptype=dt)
    ball = physics.BallState.create(np.stack([bx, by], axis=1), np.zeros((len(dbody), 2)))
    direction = np.clip(_wrap(math.pi - dbody), -0.5 * math.pi, 0.5 * math.pi)
    push = physics.tackle_accel(de, ball, direction, sp, dt)
    return push[:, 0], push[:, 1]


def helios_push(dx, dy, dbody, bx, by, bvx, bvy, mx, my, mvx, mvy, sp: ServerParams,
                pt: PlayerType) -> tuple:
    """The ball acceleration (x, y) (B,) of `PUSH_OUT_OF_REACH`'s tackle (the module
    docstring): the defender at (dx, dy) facing ``dbody``, the ball at (bx, by) moving
    (bvx, bvy), we at (mx, my) moving (mvx, mvy) with player type ``pt``."""
    col = lambda v: np.asarray(v, float)[:, None]                      # noqa: E731
    dx, dy, dbody, bx, by, bvx, bvy, mx, my, mvx, mvy = map(col, (
        dx, dy, dbody, bx, by, bvx, bvy, mx, my, mvx, mvy))
    rel = _wrap(np.arctan2(by - dy, bx - dx) - dbody)
    rate = sp.tackle_power_rate * (1.0 - 0.5 * np.abs(rel) / math.pi)
    step = (sp.maxmoment - sp.minmoment) / _ANGLE_DIVS                 # radians
    dirs = (sp.minmoment + step * np.arange(_ANGLE_DIVS))[None, :]                 # (1, A)
    eff = (sp.max_back_tackle_power + (sp.max_tackle_power - sp.max_back_tackle_power)
           * (1.0 - np.abs(dirs) / math.pi)) * rate
    ax, ay = eff * np.cos(dbody + dirs), eff * np.sin(dbody + dirs)               # (B, A)
    vx, vy = bvx + ax, bvy + ay
    speed = np.hypot(vx, vy)
    cap = np.minimum(1.0, sp.ball_speed_max / np.maximum(speed, 1e-9))
    vx, vy, speed = vx * cap, vy * cap, speed * cap
    score = _helios_score(bx, by, vx, vy, speed, mx, my, mvx, mvy, sp, pt)
    k = score.argmax(axis=1)
    rows = np.arange(len(k))
    return ax[rows, k], ay[rows, k]


def _helios_score(bx, by, vx, vy, speed, mx, my, mvx, mvy, sp: ServerParams,
                  pt: PlayerType) -> np.ndarray:
    """TackleGenerator::evaluate of each candidate ball velocity (B, A) (our frame)."""
    L, W, dec = sp.pitch_half_length, sp.pitch_half_width, sp.ball_decay
    t = np.arange(1, _REACH_CYCLES + 1, dtype=float)
    g = (1.0 - dec ** t) / (1.0 - dec)
    px, py = bx[..., None] + vx[..., None] * g, by[..., None] + vy[..., None] * g  # (B, A, T)
    out = (np.abs(px) > L) | (np.abs(py) > W)
    pd = pt.player_decay
    h = (1.0 - pd ** t) / (1.0 - pd)
    dist = np.hypot(px - (mx[..., None] + mvx[..., None] * h),
                    py - (my[..., None] + mvy[..., None] * h))
    area = pt.kickable_area(sp)
    reach = reach_table(pt, _REACH_CYCLES, sp=sp)[1:]
    got = (dist - area <= 0.001) | (reach >= np.where(t > 1, dist - area - 0.5, dist))
    first_out = np.where(out.any(-1), out.argmax(-1), _REACH_CYCLES)
    first_got = np.where(got.any(-1), got.argmax(-1), _REACH_CYCLES)
    ours = first_got < first_out
    n = np.where(ours, first_got + 1, 1000).astype(float)
    end = np.minimum(np.where(ours, first_got, first_out), _REACH_CYCLES - 1)[..., None]
    fy = np.clip(np.take_along_axis(py, end, -1)[..., 0], -W, W)
    move = np.arctan2(vy, vx)
    diff = np.degrees(np.abs(_wrap(np.arctan2(-by, L - bx) - move)))
    goal_rate = 1.0 - np.exp(-diff ** 2 / (2.0 * 40.0 ** 2))
    y_rate = np.where(np.abs(fy) > W - 0.1, 1.0,
                      np.exp(-(np.abs(fy) - W) ** 2 / (2.0 * (0.7 * W) ** 2)))
    opp_rate = 1.0 - np.exp(-n ** 2 / (2.0 * 30.0 ** 2))
    score = 10000.0 * goal_rate * y_rate * opp_rate
    # the ball's end point beyond a goal line, through the goal mouth (+1 m at its own)
    ex = bx + vx / (1.0 - dec)
    safe_vx = np.where(np.abs(vx) > 1e-9, vx, 1e-9)
    goal = sp.goal_width / 2.0
    y_own = by + vy * (L - bx) / safe_vx
    own = (ex > L) & (np.abs(y_own) < goal + 1.0)
    slow = np.exp(-speed ** 2 / (2.0 * (0.5 * sp.ball_speed_max) ** 2))
    score = np.where(own, -10000.0 * np.exp(-(np.abs(y_own) - goal) ** 2 / (2.0 * goal ** 2))
                     + 10000.0 * slow, score)
    y_theirs = by + vy * (-L - bx) / safe_vx
    shot = (ex < -L) & (np.hypot(bx + L, by) < 20.0) & (np.abs(y_theirs) < goal)
    return np.where(shot, 1e6 * (1.0 - slow) * np.exp(-y_theirs ** 2 / (2.0 * sp.goal_width ** 2)),
                    score)


def tackle_push(model, dx, dy, dbody, bx, by, bvx, bvy, mx, my, mvx, mvy, sp: ServerParams,
                dt: PlayerType, pt: PlayerType) -> tuple:
    """The push (x, y) (B,) of each state's defender by its ``model`` (B,) of `PUSH_MODELS`
    (``dt`` the defender's player type, ``pt`` ours)."""
    px, py = chaser_push(dx, dy, dbody, bx, by, sp, dt)
    model = np.asarray(model)
    rows = np.flatnonzero(model == PUSH_OUT_OF_REACH)
    if rows.size:
        take = lambda v: np.asarray(v, float)[rows]                     # noqa: E731
        hx, hy = helios_push(*map(take, (dx, dy, dbody, bx, by, bvx, bvy, mx, my, mvx, mvy)),
                             sp, pt)
        px, py = px.copy(), py.copy()
        px[rows], py[rows] = hx, hy
    return px, py
