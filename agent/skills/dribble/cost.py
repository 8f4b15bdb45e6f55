"""The dribble skill's cost of a candidate (lower is better): the plan terms (`_plan_cost`:
`_body_cost`, `_accel_cost`), the control terms (`_control_cost`, with the reachability test
`_ControlTest`) and the lower bounds the one-state path prunes by (`_control_floor`,
`_kick_bound`). Floats or arrays (see `agent.skills.dribble.situation`)."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from agent.params import PlayerType, ServerParams
from agent.skills.dribble.params import DribbleParams
from agent.skills.dribble.predict import _ball_cycle
from agent.skills.dribble.situation import _Situation, _wrap
from agent.xp import FLOATS

if TYPE_CHECKING:
    from agent.skills.dribble.constants import _TypeConstants


def _plan_cost(xp, s: _Situation, nvx, nvy, nbody, tc: "_TypeConstants", prm: DribbleParams,
               pt: PlayerType):
    """The plan terms of a candidate's cost (lower is better): body direction error
    (`_body_cost`) and acceleration error (`_accel_cost`) of its predicted next velocity
    (nvx, nvy) (`_move`, or `_velocity_after`) and body ``nbody``."""
    return _body_cost(s, nbody, prm) + _accel_cost(s, nvx, nvy, tc, pt)


def _accel_cost(s: _Situation, nvx, nvy, tc: "_TypeConstants", pt: PlayerType):
    """The acceleration term of the cost: (|acceleration implied by the next velocity (nvx,
    nvy) - the plan's| / the type's maximum dash acceleration)^2."""
    pd = pt.player_decay
    gx = nvx / pd - s.vx - s.want_x
    gy = nvy / pd - s.vy - s.want_y
    return (gx * gx + gy * gy) / tc.max_acc ** 2


def _body_cost(s: _Situation, nbody, prm: DribbleParams):
    """The body direction term of the cost: (error to the plan's body direction /
    turn_tolerance)^2."""
    e_body = _wrap(nbody - s.body_goal) / prm.turn_tolerance
    return e_body * e_body


def _control_floor(s: _Situation, nxt: tuple, path: list, tc: "_TypeConstants",
                   prm: DribbleParams, sp: ServerParams) -> float:
    """A lower bound (floats) of the control terms `_control_cost` adds for the next state
    ``nxt``, from its cycle 0 alone (the pruning of `DribbleSkill._evaluate_one`): that cycle's
    danger and out-of-field count whatever follows; the ball in reach then (the test without
    dash reach) puts the touch there, one cycle's tempo reward, else at most K cycles'; the
    ball, chase and other danger terms are at least 0. ``path``: the ball's `_ball_cycle`s,
    cycle 0 appended if missing."""
    if not path:
        path.append(_ball_cycle(FLOATS, nxt[4:], 0, s, tc, sp))
    bkx, bky, out, d2 = path[0]
    f, test = tc.player_drift[0], s.control
    rx, ry = bkx - (nxt[0] + nxt[2] * f), bky - (nxt[1] + nxt[3] * f)    # as _control_cost
    at_feet = test.reach[0] == 0.0 and math.sqrt(rx * rx + ry * ry) <= test.radius
    return (prm.lost_cost * out + prm.w_danger * d2
            - s.tempo * (1 if at_feet else len(tc.player_drift)))


def _kick_bound(s: _Situation, nxt: tuple, k0: int, tc: "_TypeConstants") -> float:
    """A lower bound (floats) of the control terms of a kick with next state ``nxt`` that
    means to meet the ball at cycle ``k0``: the ball in reach then (`_ControlTest.ok`) puts
    the touch there at the latest, so the tempo reward is at most k0 + 1 cycles', else K
    cycles'; every other term is at least 0 (the pruning of `DribbleSkill._evaluate_one`)."""
    fb, f = tc.ball_drift[k0], tc.player_drift[k0]     # positions as `_ball_cycle` moves them
    rx = (nxt[4] + nxt[6] * fb) - (nxt[0] + nxt[2] * f)
    ry = (nxt[5] + nxt[7] * fb) - (nxt[1] + nxt[3] * f)
    ok = s.control.ok(FLOATS, k0, math.sqrt(rx * rx + ry * ry), rx, ry, math.cos(s.body),
                      math.sin(s.body))                  # a kick keeps the body
    return -s.tempo * (k0 + 1 if ok else len(tc.player_drift))


def _control_cost(xp, s: _Situation, nxt: tuple, nbody, ball_path: list, is_kick, cost,
                  tc: "_TypeConstants", prm: DribbleParams, sp: ServerParams):
    """A candidate's whole cost: its plan terms ``cost`` (`_plan_cost`) plus the control terms
    of its predicted next state ``nxt`` and body ``nbody``. ``ball_path``: the cycles of its
    free ball (`_ball_cycle`) computed so far, extended here as the loop needs them
    (candidates with the same ball share one list).

    Control, a hard constraint: the first of the K cycles after the next one at which the ball
    is within reach (drift + dash bound, `_ControlTest`), none: lost; the ball out of the field
    before then: lost. Then the ball direction at that touch, relative to the body; a tempo
    reward per cycle until it with the ball at the feet (a kick ahead beats a dash only when it
    sends the ball far enough), a chase cost per cycle without; no kick out of reach; danger,
    the obstacle's reach into the ball's path until the touch. The K cycles stop early once
    every candidate has its touch."""
    npx, npy, nvx, nvy = nxt[:4]
    cb, sb = xp.cos(nbody), xp.sin(nbody)
    test, fp = s.control, tc.player_drift
    for k in range(len(fp)):
        if k == len(ball_path):
            ball_path.append(_ball_cycle(xp, nxt[4:], k, s, tc, sp))
        bkx, bky, out, d2 = ball_path[k]
        rx, ry = bkx - (npx + nvx * fp[k]), bky - (npy + nvy * fp[k])
        ok = test.ok(xp, k, xp.sqrt(rx * rx + ry * ry), rx, ry, cb, sb)
        if k == 0:
            first, fx, fy = 0, rx, ry               # the ball relative to the player then
            found, off, danger = ok, out, d2
            danger0 = danger
        else:
            pending = xp.logical_not(found)         # the cycles up to the first in reach
            new = ok & pending
            first = first + new * k                 # set once: at the first in reach
            fx, fy = xp.where(new, rx, fx), xp.where(new, ry, fy)
            off = off | (out & pending)
            danger = danger + d2 * pending
            found = found | ok
        if xp.all(found):
            break
    danger = xp.where(found, danger, danger0)       # never in reach: cycle 0 only
    cost = cost + prm.lost_cost * (xp.logical_not(found) | off)

    e_ball = _wrap(xp.arctan2(fy, fx) - nbody - s.ball_goal) / prm.ball_tolerance
    cost = cost + prm.w_ball * e_ball * e_ball
    cost = cost - s.tempo * (first + 1)
    cost = cost + s.chase * first
    cost = cost + is_kick * s.kick_lost
    return cost + prm.w_danger * danger


class _ControlTest:
    """``dist <= control_radius + reach[k] * rate`` with the dash direction rate towards the
    ball linear in the cosine (a bound, not the server's exact rate): 1 ahead, side_dash_rate
    abeam, back_dash_rate behind. The rate lies between the least and the greatest of (back,
    side, 1), so far enough from the threshold the answer is known without it (rounding is
    monotonic): a float outside that band is settled at once (arrays compute the rate for
    all: cheaper than picking the band out). Without dash reach (k = 0) the rate does not
    matter."""

    def __init__(self, sp: ServerParams, control_radius: float, reach: np.ndarray) -> None:
        self.side, self.back = sp.side_dash_rate, sp.back_dash_rate
        self.radius, self.reach = control_radius, reach.tolist()
        r_lo = min(self.back, self.side, 1.0) - 1e-9
        r_hi = max(self.back, self.side, 1.0) + 1e-9
        self.sure_in = [control_radius + q * r_lo for q in self.reach]
        self.sure_out = [control_radius + q * r_hi for q in self.reach]

    def ok(self, xp, k: int, dist, rx, ry, cb, sb):
        """The test at cycle k (the ball at (rx, ry) from the player, at distance dist; cos
        and sin of the body), floats or arrays."""
        reach = self.reach[k]
        if reach == 0.0:
            return dist <= self.radius
        if xp is FLOATS:
            if dist <= self.sure_in[k]:
                return True
            if dist > self.sure_out[k]:
                return False
        c = (rx * cb + ry * sb) / xp.maximum(dist, 1e-9)
        side, back = self.side, self.back
        rate = side + (1 - side) * xp.maximum(c, 0.0) + (back - side) * xp.maximum(-c, 0.0)
        return dist <= self.radius + reach * rate
