"""The dribble skill's one-state path (`DribbleSkill.decide`): the shared logic on Python floats,
one candidate at a time, with branch and bound (`_evaluate_one`) over the candidates of the
state's `_Situation` (`_situation_one`)."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from plans.frames import GOAL_CENTRE

from agent import physics
from agent.commands import Command
from agent.params import PlayerType
from agent.physics import KIND_KICK
from agent.skills.dribble.candidates import _candidates
from agent.skills.dribble.cost import (_accel_cost, _body_cost, _control_cost, _control_floor,
                                       _kick_bound, _plan_cost)
from agent.skills.dribble.decision import _command
from agent.skills.dribble.predict import (_dash_effect, _inc_ball, _inc_player, _kick_effect,
                                          _move, _turn_effect, _velocity_after)
from agent.skills.dribble.situation import _situation, _Situation, _wrap
from agent.skills.dribble.state import DribbleState, _batch_of_one, _pair
from agent.skills.dribble_input import check_state
from agent.xp import FLOATS

if TYPE_CHECKING:
    from agent.skills.dribble.constants import _TypeConstants


class _OneStatePath:
    """`DribbleSkill`'s one-state methods (mixed in; they use its ``server``, ``params``,
    ``library``, ``player_type``, `_constants`, `_control`, `decide_batch` and `_duel_one`)."""

    def decide(self, state: DribbleState) -> Command:
        """The body command for one state: the logic of `decide_batch` on plain floats, one
        candidate at a time (falls back to a batch of one where floats cannot serve: a player
        type with array fields, or a plan point the single-point interpolation leaves to the
        batch path)."""
        check_state(state, self.server)
        pt = state.player_type or self.player_type
        tc = self._constants(pt)
        s = self._situation_one(state, pt, tc) if physics._scalar_type(pt) else None
        if s is None:
            return self.decide_batch(_batch_of_one(state), player_type=pt).command(0)
        if self.params.duel.enabled:
            duel = self._duel_one(pt, s, state.obstacle_body, state.obstacle_frozen,
                                  float(state.obstacle_tackle_rate),
                                  int(state.obstacle_push_model))
            if duel is not None:
                return _command(*duel)
        a1, a2 = _candidates(FLOATS, s, tc, self.params, self.server, pt)
        costs = self._evaluate_one(s, a1, a2, tc, pt)
        best = costs.index(min(costs))           # the first of equal costs, as argmin
        return _command(tc.kinds[best], a1[best], a2[best])

    def _evaluate_one(self, s: "_Situation", a1: list, a2: list, tc: "_TypeConstants",
                      pt: PlayerType, prune: bool = True) -> list[float]:
        """The cost of every candidate of one state (floats), candidate by candidate. What
        several candidates share (the ball without a kick, the player without a dash, the
        free ball's path) is computed once. ``prune`` (branch and bound): candidates are
        scored in the order of a lower bound of their cost (the plan terms, less the largest
        reward of the control terms, or for the candidates that leave player and ball
        drifting, plus `_control_floor` of their shared next state; every other weight is
        non-negative, `_TypeConstants.can_prune`), and those whose bound exceeds the cheapest
        cost so far get inf without the rest: the argmin is unchanged."""
        sp, prm = self.server, self.params
        prune = prune and tc.can_prune
        free = _inc_ball(FLOATS, s, 0.0, 0.0, sp)            # no kick
        drift = _inc_player(FLOATS, s, 0.0, 0.0, sp, pt)      # no dash
        still = _move(FLOATS, drift, free, sp, pt)            # neither (none, turns)
        # the reward the control terms can give at most: the tempo reward of K cycles, with
        # the ball kickable now (then a kick's effect waits: its plan terms are at least the
        # body term, as the kick leaves the body; else a kick does nothing and costs lost_cost)
        reward = tc.tempo_max if s.can_kick else 0.0
        keep_body = _body_cost(s, s.body, prm)       # the body term of all that keep the body
        # the candidates that leave player and ball as they drift share a tighter floor
        free_path: list = []                  # the free ball's cycles, shared, as computed
        still_path = free_path if still[4:] == free else []
        floor = _control_floor(s, still, still_path, tc, prm, sp) if prune else -reward
        C = tc.n_candidates
        nexts, bodies = [still] * C, [s.body] * C
        stay = keep_body + _accel_cost(s, still[2], still[3], tc, pt)            # none
        plan, lower = [stay] * C, [stay + floor] * C
        for j in range(tc.dashes.start, tc.dashes.stop):
            # the plan terms need only the velocity; the collision's positions may wait
            player = nexts[j] = _inc_player(FLOATS, s, *_dash_effect(FLOATS, s, a1[j], a2[j], sp,
                                                                     pt), sp, pt)
            c = plan[j] = keep_body + _accel_cost(s, *_velocity_after(FLOATS, player, free, sp,
                                                                      pt), tc, pt)
            lower[j] = c - reward
        for j in range(tc.turns.start, tc.turns.stop):
            nbody = bodies[j] = _turn_effect(FLOATS, s, a1[j], sp, pt)
            c = plan[j] = _plan_cost(FLOATS, s, still[2], still[3], nbody, tc, prm, pt)
            lower[j] = c + floor
        for j in range(tc.kicks.start, tc.kicks.stop):
            if s.can_kick:
                nexts[j], plan[j] = None, None           # computed when its turn comes
                lower[j] = keep_body - reward
            else:                                        # a kick does nothing but cost
                lower[j] = stay + floor + prm.lost_cost
        # among equal bounds (the kicks') the longest kick first: when it is the best, the
        # shorter ones' tighter bounds (`_kick_bound`) skip their control terms
        order = sorted(tc.scan_order, key=lower.__getitem__) if prune else range(C)
        drift_plan = None
        best = math.inf
        costs = [math.inf] * C
        for j in order:
            margin = best + 1e-9 * (1.0 + abs(best))      # covers rounding
            if prune and lower[j] > margin:
                break                                 # so are all later ones in this order
            nxt = nexts[j]
            if nxt is None:                            # a kick (the ball kickable)
                ball = _inc_ball(FLOATS, s, *_kick_effect(FLOATS, s, a1[j], a2[j], sp, pt), sp)
                nxt = _move(FLOATS, drift, ball, sp, pt)
                if nxt[2] != drift[2] or nxt[3] != drift[3]:      # the ball hit the player
                    plan[j] = keep_body + _accel_cost(s, nxt[2], nxt[3], tc, pt)
                else:                   # the drifting player's plan terms, shared by kicks
                    if drift_plan is None:
                        drift_plan = keep_body + _accel_cost(s, drift[2], drift[3], tc, pt)
                    plan[j] = drift_plan
                # pruned if the touch comes by its meeting cycle (the test only where that
                # would prune it)
                if prune and plan[j] - s.tempo * tc.ahead_list[j] > margin and \
                        plan[j] + _kick_bound(s, nxt, tc.ahead_list[j] - 1, tc) > margin:
                    continue
            elif len(nxt) == 4:                        # a dash: the moved player, not resolved
                nxt = _move(FLOATS, nxt, free, sp, pt)
            path = still_path if nxt is still else free_path if nxt[4:] == free else []
            cost = costs[j] = _control_cost(FLOATS, s, nxt, bodies[j], path,
                                            tc.kinds[j] == KIND_KICK, plan[j], tc, prm, sp)
            best = cost if cost < best else best
        return costs

    def _situation_one(self, state: DribbleState, pt: PlayerType,
                       tc: "_TypeConstants") -> "_Situation | None":
        """`_prepare` for one state of type ``pt`` (constants ``tc``), as floats (None: not
        finite, or the plan point needs the batch interpolation)."""
        sp, prm = self.server, self.params
        x, y = _pair(state.self_pos)
        vx, vy = _pair(state.self_vel)
        bx, by = _pair(state.ball_pos)
        bvx, bvy = _pair(state.ball_vel)
        ox, oy = _pair(state.obstacle_pos)
        ovx, ovy = _pair(state.obstacle_vel)
        body, stamina = float(state.body_dir), float(state.stamina)
        if not all(map(math.isfinite, (x, y, vx, vy, bx, by, bvx, bvy, ox, oy, ovx, ovy,
                                       body, stamina))):
            return None
        frame = math.atan2(GOAL_CENTRE[1] - oy, GOAL_CENTRE[0] - ox)      # frame_angle
        c, sn = math.cos(frame), math.sin(frame)
        dx, dy = x - ox, y - oy
        px, py = (ox, oy) if state.plan_obstacle is None else _pair(state.plan_obstacle)
        pv = self.library.query_one(px, py, c * dx + sn * dy, -sn * dx + c * dy, prm.method)
        if pv is None:
            return None
        effort = float(pt.effort_max)
        return _situation(FLOATS, x, y, vx, vy, body, stamina, effort, bx, by, bvx, bvy, ox, oy,
                          ovx, ovy, FLOATS.clip(pv[0], 0.0, 1.0), _wrap(pv[1] + frame), pv[2],
                          self._control(pt, effort), tc, prm, sp, pt)
