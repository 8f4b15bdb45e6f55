"""The dribble skill's hand-over to the duel executor (`agent.skills.duel`): while the defender
threatens the ball, its course (ball in reach) or the interception (`agent.skills.intercept`,
ball away) overrides the plan's decision, for one state (`decide`) and a batch
(`_duel_batch`) alike (`_duel`)."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from agent import physics
from agent.params import PlayerType
from agent.skills.dribble.situation import _kick_now
from agent.skills.dribble.state import DribbleBatch
from agent.skills.duel import DuelPlanner
from agent.skills.intercept import go_to, intercept
from agent.xp import ARRAYS

if TYPE_CHECKING:
    from agent.skills.dribble.batch import _Prepared


class _DuelOverride:
    """`DribbleSkill`'s duel methods (mixed in; they use its ``server``, ``params`` and
    ``_type_cache``)."""

    def _duel_batch(self, plan: "_Prepared", batch: DribbleBatch, pt: PlayerType,
                    kind: np.ndarray, arg1: np.ndarray, arg2: np.ndarray) -> None:
        """Override, in place, the decisions of the states where the defender threatens the
        ball by the duel executor's (`_duel`)."""
        me, ball, ob = plan.me, plan.ball_pos, plan.ob
        rate, _, _ = _kick_now(ARRAYS, me[:, 0], me[:, 1], plan.body, ball[:, 0], ball[:, 1],
                               self.server, pt)
        idx = np.arange(len(kind))
        ob_body = batch.obstacle_body
        ob_body = np.full(len(kind), math.nan) if ob_body is None else np.asarray(ob_body, float)
        frozen = batch.obstacle_frozen
        frozen = np.zeros(len(kind)) if frozen is None else np.asarray(frozen, float)
        take = lambda a: a[idx]                                   # noqa: E731
        duel = self._duel(pt, *map(take, (
            me[:, 0], me[:, 1], plan.me_vel[:, 0], plan.me_vel[:, 1], plan.body, plan.effort,
            ball[:, 0], ball[:, 1], plan.ball_vel[:, 0], plan.ball_vel[:, 1], ob[:, 0], ob[:, 1],
            plan.ob_vel[:, 0], plan.ob_vel[:, 1], ob_body, rate, plan.body_goal,
            plan.ball_goal, plan.accel_frac)), frozen)
        if duel is None:
            return
        active, k, a1, a2 = duel
        sel = idx[active]
        kind[sel], arg1[sel], arg2[sel] = k[active], a1[active], a2[active]

    def _duel(self, pt: PlayerType, x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx,
              ovy, ob_body, kick_rate, body_goal, ball_goal, accel_frac, ob_frozen=None):
        """The duel executor on (n,) arrays of states (``kick_rate`` 0 where the ball is not
        kickable): (active (n,): threatened and, with the ball in reach, a course found; and
        the body command's kind, arg1, arg2 (n,) where active: the course's first command,
        or with the ball away the interception the player makes, `agent.skills.intercept`),
        or None when no state is threatened. An unseen obstacle body (NaN) is taken as facing
        the ball; ``ob_frozen`` (n,): the cycles the obstacle cannot act yet (None: 0)."""
        planner = self._duel_planner(pt)
        ob_body = np.where(np.isnan(ob_body), np.arctan2(by - oy, bx - ox), ob_body)
        defender = planner._defender(ox, oy, ovx, ovy, ob_body, ob_frozen)
        active = planner.threat(bx, by, defender)
        if not active.any():
            return None
        n = len(active)
        k_out, a1_out, a2_out = np.zeros(n, dtype=np.int64), np.zeros(n), np.zeros(n)
        # the ball in reach: the courses
        i = np.flatnonzero(active & (kick_rate > 0.0))
        if i.size:
            d_i = defender.take(i)
            k, a1, a2, usable, _, _, _ = planner.choose(*(a[i] for a in (
                x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, ob_body,
                kick_rate, body_goal, ball_goal, accel_frac)), defender=d_i)
            active[i] = usable
            k_out[i], a1_out[i], a2_out[i] = k, a1, a2
            if planner.params.counter:        # the defender tackles now: the tackle counter
                expected, _ = planner.tackle_expected(bx[i], by[i], d_i)
                c = i[expected]
                if c.size:
                    power, direction, kick, _, _ = planner.counter(*(a[c] for a in (
                        x, y, vx, vy, body, bx, by, bvx, bvy, kick_rate)), d_i.take(expected))
                    c, power, direction = c[kick], power[kick], direction[kick]
                    active[c] = True
                    k_out[c], a1_out[c], a2_out[c] = physics.KIND_KICK, power, direction
        # the ball away: intercept it as fast as possible, as the player does
        j = np.flatnonzero(active & (kick_rate <= 0.0))
        if j.size:
            me = np.stack([x[j], y[j]], axis=1)
            vel = np.stack([vx[j], vy[j]], axis=1)
            ball = physics.BallState.create(np.stack([bx[j], by[j]], axis=1),
                                            np.stack([bvx[j], bvy[j]], axis=1))
            _, target = intercept(me, ball, pt, 30, self.server)
            k_out[j], a1_out[j], a2_out[j] = go_to(me, vel, body[j], target, pt, arrive=0.0)
        return active, k_out, a1_out, a2_out

    def _duel_planner(self, pt: PlayerType) -> DuelPlanner:
        """The duel planner of player type ``pt`` (one per type, cached)."""
        key = ("duel", id(pt))
        hit = self._type_cache.get(key)
        if hit is None or hit[0] is not pt:
            hit = self._type_cache[key] = (pt, DuelPlanner(self.params.duel, self.server, pt))
        return hit[1]
