"""What one decision knows of a state (`_Situation`, built once by `_situation` with the values
every candidate shares), the kick geometry now (`_kick_now`) and the angle wrap (`_wrap`).

This and the modules `candidates`, `predict` and `cost` are the logic the one-state and the
batch paths share: each function runs on floats (xp = FLOATS, one state, one candidate) or on
arrays (xp = ARRAYS: per-state values (n,), candidate values (c, n)); see `agent.xp`. Field
frame, metres, metres per cycle, radians.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

from agent import physics
from agent.params import PlayerType, ServerParams
from agent.skills.dribble.params import DribbleParams

if TYPE_CHECKING:
    from agent.skills.dribble.constants import _TypeConstants
    from agent.skills.dribble.cost import _ControlTest

_PI, _TWO_PI = math.pi, 2.0 * math.pi


def _wrap(a):
    """`plans.frames.wrap_angle` on floats or arrays: into [-pi, pi)."""
    return (a + _PI) % _TWO_PI - _PI


class _Situation(NamedTuple):
    """What the decision knows of a state (floats) or of n states ((n,) arrays): the dribbler
    (x, y, vx, vy, body, stamina, effort), the ball, the obstacle, field frame; the plan there
    (accel_frac in [0, 1], body_goal field frame, ball_goal relative to the body); the kick
    power rate, kickability and power factor now; the control test; the plan's acceleration
    vector (want_x, want_y) and the obstacle's drifted position at each of the K cycles after
    the next."""

    x: object
    y: object
    vx: object
    vy: object
    body: object
    stamina: object
    effort: object
    bx: object
    by: object
    bvx: object
    bvy: object
    ox: object
    oy: object
    ovx: object
    ovy: object
    accel_frac: object
    body_goal: object
    ball_goal: object
    kick_rate: object
    can_kick: object
    kick_factor: object
    control: "_ControlTest"
    want_x: object
    want_y: object
    obstacle_path: list
    tempo: object           # the control terms' weights here: tempo reward per cycle (ball at
    chase: object           # the feet now), chase cost per cycle (not), a kick's cost (not)
    kick_lost: object


def _situation(xp, x, y, vx, vy, body, stamina, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy,
               accel_frac, body_goal, ball_goal, control: "_ControlTest", tc: "_TypeConstants",
               prm: DribbleParams, sp: ServerParams, pt: PlayerType) -> _Situation:
    """A `_Situation` with the values every candidate shares computed once."""
    kick_rate, can_kick, kick_factor = _kick_now(xp, x, y, body, bx, by, sp, pt)
    want = accel_frac * tc.max_acc
    path = [(ox + ovx * f, oy + ovy * f) for f in tc.obstacle_drift]
    cannot = xp.logical_not(can_kick)
    return _Situation(x, y, vx, vy, body, stamina, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy,
                      accel_frac, body_goal, ball_goal, kick_rate, can_kick, kick_factor, control,
                      xp.cos(body_goal) * want, xp.sin(body_goal) * want, path,
                      prm.w_tempo * can_kick, prm.w_chase * cannot, prm.lost_cost * cannot)


def _kick_now(xp, x, y, body, bx, by, sp: ServerParams, pt: PlayerType):
    """The kick power rate (`physics.kick_power_rate`, 0 out of reach), whether the ball is
    kickable now (`physics.kickable`) and the kick's power factor (`physics._kick_factor`)."""
    ok, dir_diff, dist_ball = physics._kick_terms(bx - x, by - y, body, pt.player_size,
                                                  pt.kickable_margin, sp, xp)
    factor = physics._kick_factor(dir_diff, dist_ball, pt.kickable_margin)
    return xp.where(ok, pt.kick_power_rate * factor, 0.0), ok, factor
