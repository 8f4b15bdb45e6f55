"""The dribble skill's batch path (`DribbleSkill.decide_batch`): the shared logic on (C, n)
arrays, candidates first, over chunks of the prepared (`_prepare`) batch (`_evaluate_part`)."""
from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from plans.frames import frame_angle, wrap_angle

from agent.params import PlayerType
from agent.skills.dribble.candidates import _candidates
from agent.skills.dribble.cost import _control_cost, _ControlTest, _plan_cost
from agent.skills.dribble.decision import Decision
from agent.skills.dribble.predict import (_dash_effect, _inc_ball, _inc_player, _kick_effect,
                                          _move, _turn_effect)
from agent.skills.dribble.situation import _situation
from agent.skills.dribble.state import DribbleBatch, _checked
from agent.skills.dribble_input import check_batch
from agent.xp import ARRAYS

if TYPE_CHECKING:
    from agent.skills.dribble.constants import _TypeConstants


class _Evaluation(NamedTuple):
    """`DribbleSkill._evaluate`: the candidates of n states and their costs, (C, n) arrays."""

    constants: "_TypeConstants"
    arg1: np.ndarray            # candidate commands (kinds: constants.kind)
    arg2: np.ndarray
    next_state: tuple           # `_move`'s 8 predicted values
    cost: np.ndarray


class _Prepared(NamedTuple):
    """`DribbleSkill._prepare`: a checked batch, the plan at each state, the batch's reach."""

    constants: "_TypeConstants"
    player_type: PlayerType
    me: np.ndarray              # (B, 2) self position, velocity
    me_vel: np.ndarray
    body: np.ndarray            # (B,)
    stamina: np.ndarray
    effort: np.ndarray
    ball_pos: np.ndarray        # (B, 2)
    ball_vel: np.ndarray
    ob: np.ndarray              # (B, 2) obstacle position, velocity
    ob_vel: np.ndarray
    accel_frac: np.ndarray      # (B,) the plan's values (body_goal in the field frame)
    body_goal: np.ndarray
    ball_goal: np.ndarray
    control: _ControlTest       # the control test at the batch's mean effort


_CHUNK = 1024   # states per chunk in decide_batch



class _BatchPath:
    """`DribbleSkill`'s batch methods (mixed in; they use its ``server``, ``params``,
    ``player_type``, `_constants`, `_control`, `_plan_values` and `_duel_batch`)."""

    def decide_batch(self, batch: DribbleBatch, tables: np.ndarray | None = None,
                     table_index: np.ndarray | None = None,
                     player_type: PlayerType | None = None,
                     effort: np.ndarray | float | None = None) -> Decision:
        """Decisions for B states (see the module docstring for the logic)."""
        check_batch(batch, self.server)
        pt = player_type or self.player_type
        plan = self._prepare(batch, tables, table_index, pt, effort)
        B, tc = len(plan.body), plan.constants
        kind, arg1, arg2, cost = np.empty(B, np.int64), np.empty(B), np.empty(B), np.empty(B)
        ahead = np.empty(B, dtype=tc.ahead.dtype)
        self_next, ball_next = np.empty((B, 2)), np.empty((B, 2))
        # in chunks of states: the (C, n) temporaries stay small (cache; no fresh pages)
        for lo in range(0, B, _CHUNK):
            part = slice(lo, min(lo + _CHUNK, B))
            ev = self._evaluate_part(plan, part)
            n = part.stop - part.start
            best = ev.cost.argmin(axis=0)                  # candidates along axis 0
            flat = best * n + np.arange(n)
            kind[part], ahead[part] = tc.kind[best], tc.ahead[best]
            for out, a in ((arg1, ev.arg1), (arg2, ev.arg2), (cost, ev.cost)):
                out[part] = np.take(a.reshape(-1), flat)
            npx, npy, _, _, nbx, nby, _, _ = ev.next_state
            self_next[part, 0], self_next[part, 1] = npx.take(flat), npy.take(flat)
            ball_next[part, 0], ball_next[part, 1] = nbx.take(flat), nby.take(flat)
        if self.params.duel.enabled:
            self._duel_batch(plan, batch, pt, kind, arg1, arg2)
        return Decision(kind, arg1, arg2, plan.accel_frac, plan.body_goal, plan.ball_goal, cost,
                        self_next, ball_next, ahead)

    def _evaluate(self, batch: DribbleBatch, tables: np.ndarray | None,
                  table_index: np.ndarray | None, pt: PlayerType,
                  effort: np.ndarray | float | None) -> "_Evaluation":
        """Every candidate of every state: commands, predicted next states, costs, (C, B)
        arrays (candidates first: numpy then broadcasts the per-state (B,) values along
        contiguous rows)."""
        return self._evaluate_part(self._prepare(batch, tables, table_index, pt, effort),
                                   slice(None))

    def _prepare(self, batch: DribbleBatch, tables: np.ndarray | None,
                 table_index: np.ndarray | None, pt: PlayerType,
                 effort: np.ndarray | float | None) -> "_Prepared":
        """The checked states, the plan at each of them and what the whole batch shares."""
        tc = self._constants(pt)
        me, me_vel, body, stamina, ball_pos, ball_vel, ob, ob_vel = _checked(batch)
        B = len(body)
        frame = frame_angle(ob)
        pv = self._plan_values(me, ob, frame, tables, table_index, batch.plan_obstacle)
        eff = pt.effort_max if effort is None else effort
        effort_b = np.empty(B)                          # as PlayerState.create broadcasts it
        try:
            effort_b[...] = eff
        except ValueError:
            raise ValueError(f"decide_batch: effort must be a number or have shape ({B},), "
                             f"got shape {np.shape(eff)}") from None
        # the reachability bound of the control test takes the batch's mean effort
        mean_effort = eff if isinstance(eff, float) else float(np.mean(effort_b))
        return _Prepared(tc, pt, me, me_vel, body, stamina, effort_b, ball_pos, ball_vel, ob,
                         ob_vel, pv.accel.clip(0.0, 1.0),
                         wrap_angle(pv.body_dir + frame), pv.ball_dir,
                         self._control(pt, mean_effort))

    def _evaluate_part(self, plan: "_Prepared", part: slice) -> "_Evaluation":
        """`_evaluate` for the states ``part`` of a prepared batch: the candidates laid out as
        (C, n) arrays, each command kind computed on its rows."""
        sp, tc, pt = self.server, plan.constants, plan.player_type
        me, vel, ball, bvel = plan.me[part], plan.me_vel[part], plan.ball_pos[part], plan.ball_vel[part]
        ob, ovel, body = plan.ob[part], plan.ob_vel[part], plan.body[part]
        s = _situation(ARRAYS, me[:, 0], me[:, 1], vel[:, 0], vel[:, 1], body, plan.stamina[part],
                       plan.effort[part], ball[:, 0], ball[:, 1], bvel[:, 0], bvel[:, 1],
                       ob[:, 0], ob[:, 1], ovel[:, 0], ovel[:, 1], plan.accel_frac[part],
                       plan.body_goal[part], plan.ball_goal[part], plan.control, tc, self.params,
                       sp, pt)
        n = len(body)
        rows1, rows2 = _candidates(ARRAYS, s, tc, self.params, sp, pt)
        shape = (tc.n_candidates, n)
        a1, a2 = np.empty(shape), np.empty(shape)
        for j in range(tc.kicks.start):
            a1[j], a2[j] = rows1[j], rows2[j]
        a1[tc.kicks], a2[tc.kicks] = rows1[-1], rows2[-1]
        pax, pay, bax, bay = (np.zeros(shape) for _ in range(4))
        nbody = np.empty(shape)
        nbody[...] = body
        d, t, k = tc.dashes, tc.turns, tc.kicks
        pax[d], pay[d] = _dash_effect(ARRAYS, s, a1[d], a2[d], sp, pt)
        nbody[t] = _turn_effect(ARRAYS, s, a1[t], sp, pt)
        bax[k], bay[k] = _kick_effect(ARRAYS, s, a1[k], a2[k], sp, pt)
        nxt = _move(ARRAYS, _inc_player(ARRAYS, s, pax, pay, sp, pt),
                    _inc_ball(ARRAYS, s, bax, bay, sp), sp, pt)
        cost = _plan_cost(ARRAYS, s, nxt[2], nxt[3], nbody, tc, self.params, pt)
        cost = _control_cost(ARRAYS, s, nxt, nbody, [], tc.is_kick_col, cost, tc, self.params, sp)
        return _Evaluation(tc, a1, a2, nxt, cost)
