"""The tackle counter: the kick the dribbler sends in the cycle the defender tackles.

A defender tackles on the state it sees at the start of a cycle (``Player::tackle``: the ball
in its body frame, success with p = 1 - ((x/tackle_dist)^6 + (|y|/tackle_width)^6)); our kick
in that same cycle is not undone by it: the server adds the two pushes (``Ball::push``) and caps
their sum at ball_accel_max, and the tackler is frozen for tackle_cycles whether or not it
touched the ball. So when the ball is kickable for us and lies where the defender tackles
(p >= ``counter_p``, the defender not frozen and without the ball in its kickable area), the
dribbler chooses the kick for both outcomes at once:

- the tackle misses (1 - p): the ball takes our kick alone;
- the tackle succeeds (p): the ball takes our kick plus the tackle's push, towards the
  defender's attacking direction (-x in our frame) as far as its body allows (within 90 deg of
  it, the v12+ tackle's power; the reference chaser's rule, `agent.defenders.chaser`).

For each candidate kick (``counter_directions`` directions x ``counter_powers``, and no kick) and
outcome the ball runs free; the defender drifts frozen (`_DefenderReach` with ``frozen`` =
tackle_cycles - 1), then reaches as usual; the dribbler, after its kick cycle, turns and dashes
to meet the ball (the same reach rules, its own kickable area less ``control_margin``). An
outcome is lost when the ball comes within the defender's kickable area (+ ``counter_gap``)
before the dribbler controls it, or the defender can reach it first, or its free path leaves
the field (``counter_field_margin`` in from the lines) within the horizon at all, or the
dribbler controls it only in the horizon's last ``counter_late`` cycles (a dribbler late for
a fast ball does not stop it: against HELIOS base, 2-4 m in front of it, 30 of the 40 balls
our dribbler kicked out of the field were counter kicks at 70-100% of maxpower, chased for 20
cycles at 0.9 m/cycle where the reach table runs 1.0); else
it is worth ``1 - counter_w_time * t + counter_w_progress * progress``, t the cycles until the
dribbler controls the ball and progress the metres the ball then is along the duel axis (from
the defender towards the opponent goal) from where it is now. The kick of the best expected
value, (1 - p) * missed + ``counter_w_touched`` * p * touched, is sent, unless no kick is best
(the planner's command stays). ``counter_w_touched`` is 0.5 (the paper is silent; the duel
issue's choice): a ball a tackle touched is kept at best, no clean dribble past the defender
(its strict success), so that outcome counts half; on 2,400 real tuning duels against the
chaser, the same runs with 1.0 beside it, strict success rose from 25.0% to 27.2% and success
went from 58.4% to 57.7% (simulated against the refitted chaser, 6,000 duels on each of two
duel sets: strict +1.1 and +0.8, success +1.0 and +2.3). Field frame, metres, m/cycle, radians.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from agent import physics
from agent.skills.duel.courses import _evenly, _wrap
from agent.skills.duel.reach import turn_count
from agent.skills.duel.tackle_push import PUSH_TOWARDS_GOAL, tackle_push
from agent.xp import ARRAYS

if TYPE_CHECKING:
    from agent.skills.duel.reach import _Defender


class _TackleCounter:
    """`DuelPlanner`'s counter methods (mixed in; they use its tables and `_DefenderReach`)."""

    def tackle_expected(self, bx, by, defender: "_Defender", xp=ARRAYS,
                        tackle_rate=None) -> tuple:
        """(expected (B,), p (B,)): whether the defender tackles this cycle by the rule of
        the module docstring (rate x p >= counter_p, not frozen, the ball outside its kickable
        area) and the tackle's success probability p on the ball (bx, by) (B,) (or one state's
        floats, ``xp`` FLOATS). ``tackle_rate`` (B,) or a float: the chance the defender
        tackles where it would succeed (None: 1, it always does)."""
        if xp is ARRAYS:
            bx, by = np.asarray(bx, float), np.asarray(by, float)
        dx, dy = bx - defender.x, by - defender.y
        p = physics.tackle_probability_at(dx * defender.ux + dy * defender.uy,
                                          -dx * defender.uy + dy * defender.ux, self.sp, xp=xp)
        outside = dx * dx + dy * dy > self.kick_area ** 2      # not kickable for it
        q = 1.0 if tackle_rate is None else tackle_rate
        expected = (q * p >= self.params.counter_p) & (defender.frozen <= 0) & outside
        return expected, p

    def counter(self, x, y, vx, vy, body, bx, by, bvx, bvy, kick_rate,
                defender: "_Defender", tackle_rate=None, push_model=None) -> tuple:
        """For B states (each argument (B,), ``defender`` the same states'; the ball kickable,
        a tackle expected): the counter kick's power and direction (relative to the body),
        whether a kick beats no kick, and the expected values of the best kick and of no
        kick (B,) each: (1 - p) * missed + counter_w_touched * p * touched, p the chance the
        tackle touches: its success probability times ``tackle_rate`` (B,), the chance it
        comes at all (None: 1). ``push_model`` (B,): each defender's tackle push
        (`agent.skills.duel.tackle_push`; None: `PUSH_TOWARDS_GOAL`)."""
        prm = self.params
        missed, touched, p, power, direction = self.counter_outcomes(
            x, y, vx, vy, body, bx, by, bvx, bvy, kick_rate, defender, push_model)
        if tackle_rate is not None:
            p = p * np.asarray(tackle_rate, float)
        ev = (1.0 - p)[:, None] * missed + (prm.counter_w_touched * p)[:, None] * touched
        best = ev[:, 1:].argmax(axis=1) + 1
        rows = np.arange(len(best))
        return (power[best - 1], _wrap(direction[best - 1] - np.asarray(body, float)),
                ev[rows, best] > ev[:, 0], ev[rows, best], ev[:, 0])

    def counter_outcomes(self, x, y, vx, vy, body, bx, by, bvx, bvy, kick_rate,
                         defender: "_Defender", push_model=None) -> tuple:
        """The counter's candidates for B states (arguments as `counter`): the values (B, K)
        of each candidate (no kick first) when the tackle misses and when it touches, the
        tackle's p (B,), and the kicks' power and field direction (K - 1,). The push is the
        defender's by its ``push_model``; the tackler is taken as frozen for tackle_cycles
        after either outcome, HELIOS base's fouler too (a successful foul leaves it free on
        the server, but a counter that played it free gave the touched outcome up: against
        HELIOS base 2-4 m away 47.0% against 57.5% with the freeze, 400 real duels)."""
        prm, sp = self.params, self.sp
        col = lambda v: np.asarray(v, float)[:, None]              # noqa: E731
        x, y, vx, vy, body, bx, by, bvx, bvy, rate = map(col, (
            x, y, vx, vy, body, bx, by, bvx, bvy, kick_rate))
        B = x.shape[0]
        _, p = self.tackle_expected(bx[:, 0], by[:, 0], defender)
        # candidate kicks (B, K): no kick first, then directions x powers
        phi = np.repeat(self.counter_dirs, len(prm.counter_powers))[None, :]
        frac = np.tile(np.asarray(prm.counter_powers, float), len(self.counter_dirs))[None, :]
        acc = frac * sp.maxpower * rate
        kx = np.concatenate([np.zeros((B, 1)), acc * np.cos(phi)], axis=1)
        ky = np.concatenate([np.zeros((B, 1)), acc * np.sin(phi)], axis=1)
        model = np.full(B, PUSH_TOWARDS_GOAL) if push_model is None else np.asarray(push_model)
        px, py = (v[:, None] for v in tackle_push(
            model, defender.x, defender.y, np.arctan2(defender.uy, defender.ux), bx[:, 0],
            by[:, 0], bvx[:, 0], bvy[:, 0], x[:, 0], y[:, 0], vx[:, 0], vy[:, 0], sp, self.dt,
            self.pt))
        frozen = defender._replace(frozen=np.full(B, sp.tackle_cycles - 1, np.int64))
        t = np.arange(1, len(self.counter_sum) + 1)
        # the same for both outcomes: the frozen defender's and our terms over the horizon
        d_at = self._at(frozen, t, 3)
        me_at = self._at(self._defender(x[:, 0], y[:, 0], vx[:, 0], vy[:, 0], body[:, 0]), t, 3)
        # both outcomes in one pass (B, 2K): missed, touched
        value = self._counter_value(bx, by, bvx, bvy, np.concatenate([kx, kx + px], axis=1),
                                    np.concatenate([ky, ky + py], axis=1), frozen, d_at, me_at)
        K = kx.shape[1]
        return value[:, :K], value[:, K:], p, (frac * sp.maxpower)[0], phi[0]

    def _counter_value(self, bx, by, bvx, bvy, ax_, ay_, frozen: "_Defender", d_at: tuple,
                       me_at: tuple) -> np.ndarray:
        """The value (B, K) of the ball (bx, by, bvx, bvy: (B, 1)) taking the accelerations
        (ax_, ay_) (B, K) this cycle (capped at ball_accel_max, its speed at ball_speed_max),
        the defender frozen (``frozen``; ``d_at`` its `_at` terms over the counter's horizon,
        ``me_at`` the dribbler's), by the module docstring's rule."""
        prm, sp, pt = self.params, self.sp, self.pt
        a = np.sqrt(ax_ * ax_ + ay_ * ay_)
        cap = np.minimum(1.0, sp.ball_accel_max / np.maximum(a, 1e-9))
        v1x, v1y = bvx + ax_ * cap, bvy + ay_ * cap
        s = np.sqrt(v1x * v1x + v1y * v1y)
        cap = np.minimum(1.0, sp.ball_speed_max / np.maximum(s, 1e-9))
        v1x, v1y = v1x * cap, v1y * cap
        H = len(self.counter_sum)
        g = self.counter_sum[None, None, :]                         # (1, 1, H)
        qx, qy = bx[..., None] + v1x[..., None] * g, by[..., None] + v1y[..., None] * g
        t = np.arange(1, H + 1)
        B = bx.shape[0]
        # the defender frozen, then reaching; and the ball in its kickable area on the way
        dcyc = self._cycles(qx, qy, d_at)
        ix, iy = d_at[:2]
        near = (qx - ix) ** 2 + (qy - iy) ** 2 <= (self.kick_area + prm.counter_gap) ** 2
        # the dribbler: kicks this cycle, then turns and dashes (from its inertia point)
        mx, my, ux, uy, cos_lim, _ = me_at
        ddx, ddy = qx - mx, qy - my
        dist = np.sqrt(ddx * ddx + ddy * ddy)
        n_turn = turn_count(ddx * ux + ddy * uy, dist, cos_lim)
        reach = dist - (pt.player_size + pt.kickable_margin + sp.ball_size - prm.control_margin)
        mine = 1 + np.where(reach > 0.0, n_turn, 0) + self._dash_cycles(reach, self.own_reach)
        got = mine <= t                                                        # (B, K, H)
        t_me = np.where(got.any(axis=-1), got.argmax(axis=-1), H - 1)          # index
        upto = t[None, None, :] <= (t_me[..., None] + 1)
        # a ball the dribbler is late for rolls on: its free path must stay inside the field,
        # counter_field_margin in from the lines, over the whole horizon, and the dribbler
        # control it counter_late cycles before the horizon ends
        hx = sp.pitch_half_length - prm.counter_field_margin
        hy = sp.pitch_half_width - prm.counter_field_margin
        out = ((np.abs(qx) > hx) | (np.abs(qy) > hy)).any(axis=-1)
        late = max(H - prm.counter_late, 1)       # it may be late: control that much earlier
        lost = ~got[..., :late].any(axis=-1) | out | ((near | (dcyc <= t)) & upto).any(axis=-1)
        slack = np.where(upto, dcyc - t, 99).min(axis=-1)
        # progress along the duel axis (from the defender towards the opponent goal)
        gx, gy = sp.pitch_half_length - frozen.x, -frozen.y
        norm = np.maximum(np.hypot(gx, gy), 1e-9)
        k = np.arange(qx.shape[1])[None, :]
        q_end_x = qx[np.arange(B)[:, None], k, t_me]
        q_end_y = qy[np.arange(B)[:, None], k, t_me]
        progress = ((q_end_x - bx) * (gx / norm)[:, None] + (q_end_y - by) * (gy / norm)[:, None])
        value = (1.0 - prm.counter_w_time * (t_me + 1) + prm.counter_w_progress * progress
                 - prm.counter_w_slack * np.maximum(prm.margin_goal - slack, 0))
        return np.where(lost, 0.0, np.maximum(value, 0.01))


def _counter_tables(planner) -> None:
    """The counter's tables on ``planner`` (a `DuelPlanner` being made): candidate
    directions, the ball's free path sums over counter_horizon cycles and the dribbler's own
    reach table."""
    from agent.skills.intercept import reach_table
    prm, sp = planner.params, planner.sp
    planner.counter_dirs = _evenly(prm.counter_directions)
    t = np.arange(1, prm.counter_horizon + 1, dtype=float)
    planner.counter_sum = (1.0 - sp.ball_decay ** t) / (1.0 - sp.ball_decay)
    planner.own_reach = reach_table(planner.pt, prm.counter_horizon + 2, sp=sp)
