"""The dribble skill's hand-over to the duel executor (`agent.skills.duel`): while the defender
threatens the ball, its course (ball in reach) or the interception (`agent.skills.intercept`,
ball away) overrides the plan's decision, for a batch (`_duel_batch`, `_duel`) and one state
(`decide`, `_duel_one`: the same values, the per-state parts on floats)."""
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
from agent.xp import ARRAYS, FLOATS

if TYPE_CHECKING:
    from agent.skills.dribble.batch import _Prepared
    from agent.skills.dribble.situation import _Situation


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
        tackles = batch.obstacle_tackle_rate
        tackles = np.ones(len(kind)) if tackles is None else np.asarray(tackles, float)
        pushes = batch.obstacle_push_model
        pushes = np.zeros(len(kind), np.int64) if pushes is None else np.asarray(pushes)
        take = lambda a: a[idx]                                   # noqa: E731
        duel = self._duel(pt, *map(take, (
            me[:, 0], me[:, 1], plan.me_vel[:, 0], plan.me_vel[:, 1], plan.body, plan.effort,
            ball[:, 0], ball[:, 1], plan.ball_vel[:, 0], plan.ball_vel[:, 1], ob[:, 0], ob[:, 1],
            plan.ob_vel[:, 0], plan.ob_vel[:, 1], ob_body, rate, plan.body_goal,
            plan.ball_goal, plan.accel_frac)), frozen, tackles, pushes)
        if duel is None:
            return
        active, k, a1, a2 = duel
        sel = idx[active]
        kind[sel], arg1[sel], arg2[sel] = k[active], a1[active], a2[active]

    def _duel(self, pt: PlayerType, x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx,
              ovy, ob_body, kick_rate, body_goal, ball_goal, accel_frac, ob_frozen,
              ob_tackles, ob_pushes):
        """The duel executor on (n,) arrays of states (``kick_rate`` 0 where the ball is not
        kickable): (active (n,): threatened and, with the ball in reach, a course found; and
        the body command's kind, arg1, arg2 (n,) where active: the course's first command,
        or with the ball away the interception the player makes, `agent.skills.intercept`),
        or None when no state is threatened. An unseen obstacle body (NaN) is taken as facing
        the ball; ``ob_frozen`` (n,): the cycles the obstacle cannot act yet;
        ``ob_tackles`` (n,): the chance it tackles where it would succeed; ``ob_pushes`` (n,):
        where its tackle sends the ball (`PUSH_MODELS`)."""
        planner = self._duel_planner(pt)
        ob_body = np.where(np.isnan(ob_body), np.arctan2(by - oy, bx - ox), ob_body)
        defender = planner._defender(ox, oy, ovx, ovy, ob_body, ob_frozen)
        active = planner.threat(bx, by, defender)
        if not active.any():
            return None
        n = len(active)
        k_out, a1_out, a2_out = np.zeros(n, dtype=np.int64), np.zeros(n), np.zeros(n)
        # the ball in reach: the tackle counter where the defender tackles now (its kick,
        # when it beats no kick, overrides the course), the courses for the rest
        i = np.flatnonzero(active & (kick_rate > 0.0))
        if i.size and planner.params.counter:
            d_i = defender if i.size == n else defender.take(i)
            q_i, m_i = ob_tackles[i], ob_pushes[i]
            expected, _ = planner.tackle_expected(bx[i], by[i], d_i, tackle_rate=q_i)
            c = i[expected]
            if c.size:
                power, direction, kick, _, _ = planner.counter(*(a[c] for a in (
                    x, y, vx, vy, body, bx, by, bvx, bvy, kick_rate)), d_i.take(expected),
                    q_i[expected], m_i[expected])
                c = c[kick]
                k_out[c], a1_out[c], a2_out[c] = physics.KIND_KICK, power[kick], direction[kick]
                i = np.setdiff1d(i, c, assume_unique=True)
        if i.size:
            rows = (lambda a: a) if i.size == n else (lambda a: a[i])   # all: no copies
            k, a1, a2, usable, _, _, _ = planner.choose(*map(rows, (
                x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, ob_body,
                kick_rate, body_goal, ball_goal, accel_frac)),
                defender=defender if i.size == n else defender.take(i))
            active[i] = usable
            k_out[i], a1_out[i], a2_out[i] = k, a1, a2
        # the ball away: intercept it as fast as possible, as the player does
        j = np.flatnonzero(active & (kick_rate <= 0.0))
        if j.size:
            k_out[j], a1_out[j], a2_out[j] = self._intercept_ball(
                pt, *(a[j] for a in (x, y, vx, vy, body, bx, by, bvx, bvy)))
        return active, k_out, a1_out, a2_out

    def _duel_one(self, pt: PlayerType, s: "_Situation", ob_body: float | None,
                  ob_frozen: int = 0, ob_tackles: float = 1.0,
                  ob_push: int = 0) -> tuple | None:
        """`_duel` for one state (``s`` its `_Situation` of floats): the body command
        (kind, arg1, arg2) when the duel executor decides, else None. The defender, the
        threat and the tackle test run on floats, the courses and the counter on arrays of
        one row (the same values as `_duel`)."""
        planner = self._duel_planner(pt)
        if ob_body is None or math.isnan(ob_body):
            ob_body = math.atan2(s.by - s.oy, s.bx - s.ox)
        defender = planner._defender(s.ox, s.oy, s.ovx, s.ovy, ob_body, ob_frozen, xp=FLOATS)
        if not planner.threat(s.bx, s.by, defender, xp=FLOATS):
            return None
        one = lambda *v: (np.array([a], float) for a in v)           # noqa: E731
        if s.kick_rate <= 0.0:                  # the ball away: intercept it
            k, a1, a2 = self._intercept_ball(pt, *one(s.x, s.y, s.vx, s.vy, s.body, s.bx, s.by,
                                                      s.bvx, s.bvy))
            return int(k[0]), float(a1[0]), float(a2[0])
        if planner.params.counter and planner.tackle_expected(s.bx, s.by, defender, FLOATS,
                                                              tackle_rate=ob_tackles)[0]:
            # the defender tackles now: the counter's kick, when it beats no kick, overrides
            # the course (so the courses are not needed then)
            power, direction, kick, _, _ = planner.counter(*one(
                s.x, s.y, s.vx, s.vy, s.body, s.bx, s.by, s.bvx, s.bvy, s.kick_rate),
                defender.rows(), np.array([ob_tackles], float), np.array([ob_push]))
            if kick[0]:
                return physics.KIND_KICK, float(power[0]), float(direction[0])
        k, a1, a2, usable, _, _, _ = planner.choose(*one(
            s.x, s.y, s.vx, s.vy, s.body, s.effort, s.bx, s.by, s.bvx, s.bvy, s.ox, s.oy,
            s.ovx, s.ovy, ob_body, s.kick_rate, s.body_goal, s.ball_goal, s.accel_frac),
            defender=defender)
        if not usable[0]:
            return None
        return int(k[0]), float(a1[0]), float(a2[0])

    def _intercept_ball(self, pt: PlayerType, x, y, vx, vy, body, bx, by, bvx, bvy) -> tuple:
        """The command (kind, arg1, arg2) (n,) each of n players (n,) arrays that intercept
        the ball as fast as possible, as the player does (`agent.skills.intercept`)."""
        me = np.stack([x, y], axis=1)
        ball = physics.BallState.create(np.stack([bx, by], axis=1), np.stack([bvx, bvy], axis=1))
        _, target = intercept(me, ball, pt, 30, self.server)
        return go_to(me, np.stack([vx, vy], axis=1), body, target, pt, arrive=0.0)

    def _duel_planner(self, pt: PlayerType) -> DuelPlanner:
        """The duel planner of player type ``pt`` (one per type, cached)."""
        key = ("duel", id(pt))
        hit = self._type_cache.get(key)
        if hit is None or hit[0] is not pt:
            hit = self._type_cache[key] = (pt, DuelPlanner(self.params.duel, self.server, pt))
        return hit[1]
