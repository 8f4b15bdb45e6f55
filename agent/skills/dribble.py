"""The plan dribble skill: trajectory plan -> one dash, turn or kick per cycle.

Importable by a team code base; it opens no socket. Each cycle (Section IV of the paper):

1. blend the library for the obstacle position and read the plan at the dribbler's plan-frame
   position (Delaunay twice, eq. 1): ``accel`` (fraction of the maximum dash acceleration),
   ``body_dir`` (plan frame) and ``ball_dir`` (relative to the body);
2. build a small set of candidate body commands: dashes (powers x directions), turns (to the
   plan's body direction, to the ball) and kicks that put the ball where the plan wants it
   relative to the body when the dribbler, dashing as the plan asks, meets it again 1..N cycles
   later ("kick ahead, then dash");
3. predict the next state of every candidate with the rcssserver physics model (the cores of
   `agent.physics`, combined as `agent.physics.apply_commands` combines them) and score it
   against the plan: body direction error, acceleration error, ball direction at the next touch; a kick earns a tempo reward per cycle
   the ball runs ahead; control is a hard constraint (the ball must be kickable again within
   ``control_cycles``, judged by a reachability bound, and stay in the field), danger a soft
   one (the obstacle's reach to the ball before the next touch);
4. return the cheapest candidate.

`decide_batch` does this for B states at once (the offline simulator uses it); `decide` does it
for one state. Both run the same functions (`_candidates`, `_dash_effect`, `_turn_effect`,
`_kick_effect`, `_inc_player`, `_inc_ball`, `_move`, `_plan_cost`, `_ball_cycle`,
`_control_cost`, and the physics cores they call), written once against an
`agent.xp` namespace: numpy arrays (C candidates x B states) for a batch, Python floats (one
candidate at a time) for one state, where numpy's per-call cost would dominate. The drivers
differ only in how they lay the candidates out; the values are the same (tested). Field frame,
metres, metres per cycle, radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np

import plans
from plans import PlanLibrary, TrajectoryPlan
from plans.frames import GOAL_CENTRE, frame_angle, wrap_angle

from agent import physics
from agent.commands import Command, Dash, Kick, Turn, TurnNeck
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics import KIND_DASH, KIND_KICK, KIND_NONE, KIND_TURN
from agent.skills.dribble_input import check_batch, check_state
from agent.skills.duel import DuelParams, DuelPlanner
from agent.skills.intercept import go_to, intercept, reach_table
from agent.xp import ARRAYS, FLOATS

_Vec = Sequence[float] | np.ndarray


@dataclass(frozen=True)
class DribbleState:
    """What the skill needs to know, in the field frame (attacking +x), metres, m/cycle, radians.

    ``neck_angle`` (head relative to body) is used by `DribbleSkill.turn_neck` only."""

    self_pos: _Vec
    self_vel: _Vec
    body_dir: float
    stamina: float
    ball_pos: _Vec
    ball_vel: _Vec
    obstacle_pos: _Vec
    obstacle_vel: _Vec = (0.0, 0.0)
    player_type: PlayerType | None = None
    neck_angle: float = 0.0
    obstacle_body: float | None = None    # the obstacle's body direction; None: unseen


@dataclass(frozen=True)
class DribbleBatch:
    """B dribble states as arrays: positions and velocities (B, 2), body_dir and stamina (B,)."""

    self_pos: np.ndarray
    self_vel: np.ndarray
    body_dir: np.ndarray
    stamina: np.ndarray
    ball_pos: np.ndarray
    ball_vel: np.ndarray
    obstacle_pos: np.ndarray
    obstacle_vel: np.ndarray
    obstacle_body: np.ndarray | None = None   # (B,); None or NaN: unseen

    @classmethod
    def of(cls, states: Sequence[DribbleState]) -> "DribbleBatch":
        """Stack single states into a batch."""
        def vec(name):
            return np.array([getattr(s, name) for s in states], dtype=float).reshape(len(states), 2)

        def scal(name):
            return np.array([getattr(s, name) for s in states], dtype=float).reshape(len(states))
        body = np.array([math.nan if s.obstacle_body is None else float(s.obstacle_body)
                         for s in states], dtype=float).reshape(len(states))
        return cls(vec("self_pos"), vec("self_vel"), scal("body_dir"), scal("stamina"),
                   vec("ball_pos"), vec("ball_vel"), vec("obstacle_pos"), vec("obstacle_vel"),
                   body)

    def __len__(self) -> int:
        return len(self.body_dir)


@dataclass(frozen=True)
class DribbleParams:
    """The skill's knobs (defaults chosen by simulated dribbles; see the README)."""

    control_cycles: int = 4        # the ball must be kickable again within this many cycles
    kick_ahead: tuple[int, ...] = (1, 2, 3, 4)   # kick so the ball is met again after n cycles
    # also kicks that meet the ball straight ahead of the body (4 more candidates): measured
    # no better in simulated dribbles (README "Choices"), so off
    straight_kicks: bool = False
    catch_distance: float = 0.6    # m, ball distance from the body centre when met again
    control_margin: float = 0.25   # m inside the kickable area counted as "kickable"
    turn_tolerance: float = math.radians(25)     # body error that weighs as much as a full dash
    ball_tolerance: float = math.radians(45)     # ball direction error that weighs 1
    w_ball: float = 0.5
    w_tempo: float = 0.4           # ball at the feet: reward per cycle until the next touch
    w_chase: float = 0.5           # ball away: cost per cycle until the next touch
    w_danger: float = 2.0          # per m^2 of obstacle reach into the ball's path
    obstacle_reach: float = 1.2    # m: the obstacle's kick/tackle reach around its body
    lost_cost: float = 50.0        # a candidate that loses control
    method: str = "idw"            # plan interpolation: "idw" (eq. 1) or "barycentric"
    # the opponent-aware courses while the defender threatens the ball (`agent.skills.duel`)
    duel: DuelParams = DuelParams()

    def __post_init__(self) -> None:
        if self.control_cycles < 1:
            raise ValueError("DribbleParams.control_cycles must be at least 1")
        if not self.kick_ahead or min(self.kick_ahead) < 1:
            raise ValueError("DribbleParams.kick_ahead must list cycle counts >= 1")
        if self.method not in ("idw", "barycentric"):
            raise ValueError(f"DribbleParams.method must be 'idw' or 'barycentric', not {self.method!r}")


@dataclass(frozen=True)
class Decision:
    """Batched decisions: ``kind`` (B,) of agent.physics KIND_*, ``arg1`` power or moment,
    ``arg2`` direction (radians, relative to the body), and the plan values that drove them."""

    kind: np.ndarray
    arg1: np.ndarray
    arg2: np.ndarray
    plan_accel: np.ndarray
    plan_body_dir: np.ndarray     # field frame
    plan_ball_dir: np.ndarray     # relative to the body
    cost: np.ndarray
    next_self_pos: np.ndarray     # (B, 2) predicted by the physics model, noise off
    next_ball_pos: np.ndarray     # (B, 2)
    kick_cycles: np.ndarray       # (B,) a kick's planned cycles to the next touch, else 0

    def command(self, i: int = 0) -> Command:
        """The i-th decision as a wire command."""
        return _command(int(self.kind[i]), float(self.arg1[i]), float(self.arg2[i]))


def _round_power(p: float) -> float:
    return round(float(p), 2)


def _round_dir(a: float) -> float:
    return math.radians(round(math.degrees(float(a)), 2))


class DribbleSkill:
    """Dribble by a plan library (`plans.PlanLibrary`, or a single `TrajectoryPlan`).

    ``DribbleSkill()`` uses the library shipped in the package."""

    def __init__(self, library: PlanLibrary | TrajectoryPlan | None = None,
                 params: DribbleParams = DribbleParams(),
                 server: ServerParams = DEFAULT_SERVER_PARAMS,
                 player_type: PlayerType = DEFAULT_PLAYER_TYPE) -> None:
        if library is None:
            library = plans.default_library()
        if isinstance(library, TrajectoryPlan):
            library = PlanLibrary([[0.0, 0.0]], [library], {"source": "single plan"})
        self.library = library
        self.params = params
        self.server = server
        self.player_type = player_type
        self._type_cache: dict[int, tuple[PlayerType, _TypeConstants]] = {}
        self._control_cache: dict[tuple, tuple[PlayerType, _ControlTest]] = {}
        self._constants(player_type)

    # ------------------------------------------------------------------ public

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
            ob_body = state.obstacle_body
            duel = self._duel(pt, *(np.array([v]) for v in (
                s.x, s.y, s.vx, s.vy, s.body, s.effort, s.bx, s.by, s.bvx, s.bvy, s.ox, s.oy,
                s.ovx, s.ovy, math.nan if ob_body is None else ob_body, s.kick_rate,
                s.body_goal, s.ball_goal, s.accel_frac)))
            if duel is not None and duel[0][0]:
                return _command(int(duel[1][0]), float(duel[2][0]), float(duel[3][0]))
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
        pv = self.library.query_one(ox, oy, c * dx + sn * dy, -sn * dx + c * dy, prm.method)
        if pv is None:
            return None
        effort = float(pt.effort_max)
        return _situation(FLOATS, x, y, vx, vy, body, stamina, effort, bx, by, bvx, bvy, ox, oy,
                          ovx, ovy, FLOATS.clip(pv[0], 0.0, 1.0), _wrap(pv[1] + frame), pv[2],
                          self._control(pt, effort), tc, prm, sp, pt)

    def turn_neck(self, state: DribbleState) -> TurnNeck:
        """A turn_neck that points the head between the ball and the obstacle (radians moment,
        the neck kept within [minneckang, maxneckang])."""
        sp = self.server
        b = np.asarray(state.ball_pos, float) - np.asarray(state.self_pos, float)
        o = np.asarray(state.obstacle_pos, float) - np.asarray(state.self_pos, float)
        target = math.atan2(b[1] + o[1], b[0] + o[0])
        neck = float(wrap_angle(target - state.body_dir))
        neck = min(max(neck, sp.minneckang), sp.maxneckang)
        return TurnNeck(_round_dir(neck - state.neck_angle))

    def plan_values(self, batch: DribbleBatch, tables: np.ndarray | None = None,
                    table_index: np.ndarray | None = None) -> plans.PlanValues:
        """The plan at each dribbler: accel, body_dir (plan frame), ball_dir (relative to body).

        ``tables`` (T, n, 5) with ``table_index`` (B,) give each state its own plan (node tables
        as `TrajectoryPlan.node_table`, same node set as the library), bypassing the blend."""
        ob = np.asarray(batch.obstacle_pos, dtype=float)
        return self._plan_values(np.asarray(batch.self_pos, dtype=float), ob, frame_angle(ob),
                                 tables, table_index)

    def _plan_values(self, me: np.ndarray, ob: np.ndarray, frame: np.ndarray,
                     tables: np.ndarray | None,
                     table_index: np.ndarray | None) -> plans.PlanValues:
        """`plan_values` for self positions ``me`` and obstacles ``ob`` (B, 2) whose plan-frame
        angles ``frame`` (B,) are known (``field_to_plan`` with the rotation done here)."""
        method = self.params.method
        c, s = np.cos(frame), np.sin(frame)
        d = me - ob
        pp = np.empty(d.shape)
        pp[:, 0] = c * d[:, 0] + s * d[:, 1]
        pp[:, 1] = -s * d[:, 0] + c * d[:, 1]
        if tables is None:
            return self.library.query(ob, pp, method)
        ni, nw = self.library.node_triangulation.weights(pp, method)
        idx = np.zeros(len(me), dtype=np.intp) if table_index is None else np.asarray(table_index)
        v = tables[idx[:, None], ni]                                            # (B, 3, 5)
        s = np.einsum("bk,bkf->bf", nw, v)
        return plans.PlanValues(s[:, 0], np.arctan2(s[:, 2], s[:, 1]), np.arctan2(s[:, 4], s[:, 3]))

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
        take = lambda a: a[idx]                                   # noqa: E731
        duel = self._duel(pt, *map(take, (
            me[:, 0], me[:, 1], plan.me_vel[:, 0], plan.me_vel[:, 1], plan.body, plan.effort,
            ball[:, 0], ball[:, 1], plan.ball_vel[:, 0], plan.ball_vel[:, 1], ob[:, 0], ob[:, 1],
            plan.ob_vel[:, 0], plan.ob_vel[:, 1], ob_body, rate, plan.body_goal,
            plan.ball_goal, plan.accel_frac)))
        if duel is None:
            return
        active, k, a1, a2 = duel
        sel = idx[active]
        kind[sel], arg1[sel], arg2[sel] = k[active], a1[active], a2[active]

    def _duel(self, pt: PlayerType, x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx,
              ovy, ob_body, kick_rate, body_goal, ball_goal, accel_frac):
        """The duel executor on (n,) arrays of states (``kick_rate`` 0 where the ball is not
        kickable): (active (n,): threatened and, with the ball in reach, a course found; and
        the body command's kind, arg1, arg2 (n,) where active: the course's first command,
        or with the ball away the interception the player makes, `agent.skills.intercept`),
        or None when no state is threatened. An unseen obstacle body (NaN) is taken as facing the ball."""
        planner = self._duel_planner(pt)
        ob_body = np.where(np.isnan(ob_body), np.arctan2(by - oy, bx - ox), ob_body)
        defender = planner._defender(ox, oy, ovx, ovy, ob_body)
        active = planner.threat(bx, by, defender)
        if not active.any():
            return None
        n = len(active)
        k_out, a1_out, a2_out = np.zeros(n, dtype=np.int64), np.zeros(n), np.zeros(n)
        # the ball in reach: the courses
        i = np.flatnonzero(active & (kick_rate > 0.0))
        if i.size:
            k, a1, a2, usable, _, _, _ = planner.choose(*(a[i] for a in (
                x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, ob_body,
                kick_rate, body_goal, ball_goal, accel_frac)), defender=defender.take(i))
            active[i] = usable
            i = i[usable]
            k_out[i], a1_out[i], a2_out[i] = k[usable], a1[usable], a2[usable]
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
        pv = self._plan_values(me, ob, frame, tables, table_index)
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

    # ------------------------------------------------------------------ constants

    def _constants(self, pt: PlayerType) -> "_TypeConstants":
        """The candidate layout and the look-ahead factors for player type ``pt`` (computed
        once per type; the params and server of the skill are fixed)."""
        hit = self._type_cache.get(id(pt))
        if hit is not None and hit[0] is pt:
            return hit[1]
        tc = _TypeConstants.build(self.params, self.server, pt, self._reach)
        self._type_cache[id(pt)] = (pt, tc)
        return tc

    def _reach(self, pt: PlayerType, effort: float, n: int) -> np.ndarray:
        """Distance (n+1,) a player of type pt covers from rest dashing at full power for
        0..n cycles (speed capped) at ``effort``: the reachability bound of the control test
        (`agent.skills.intercept.reach_table`)."""
        return reach_table(pt, n, effort, self.server)

    def _control(self, pt: PlayerType, effort: float) -> "_ControlTest":
        """The control test of type ``pt`` at ``effort``: the radius is the kickable area
        minus the control margin, the reach bound `_reach` over the K - 1 cycles after the
        next one (cached)."""
        key = (id(pt), effort)
        hit = self._control_cache.get(key)
        if hit is not None and hit[0] is pt:
            return hit[1]
        sp, prm = self.server, self.params
        radius = pt.player_size + pt.kickable_margin + sp.ball_size - prm.control_margin
        test = _ControlTest(sp, radius, self._reach(pt, effort, prm.control_cycles - 1))
        if len(self._control_cache) > 256:
            self._control_cache.clear()
        self._control_cache[key] = (pt, test)
        return test


# ---------------------------------------------------------------------- the shared logic
#
# Each function below runs on floats (xp = FLOATS, one state, one candidate) or on arrays
# (xp = ARRAYS: per-state values (n,), candidate values (c, n)); see `agent.xp`.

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


def _dash_effect(xp, s: _Situation, power, direction, sp: ServerParams, pt: PlayerType):
    """A dash's acceleration (x, y) (`physics.dash_accel`)."""
    ax, ay, _ = physics._dash(s.body, s.stamina, s.effort, power, direction, pt.extra_stamina,
                              pt.dash_power_rate, sp, xp)
    return ax, ay


def _turn_effect(xp, s: _Situation, moment, sp: ServerParams, pt: PlayerType):
    """The body direction after a turn (`physics.turn_angle`, noise off)."""
    return physics._turned_body(s.body, s.vx, s.vy, moment, pt.inertia_moment, sp, None, xp)


def _kick_effect(xp, s: _Situation, power, direction, sp: ServerParams, pt: PlayerType):
    """A kick's ball acceleration (x, y) (`physics.kick_accel`, noise off; the kick's geometry
    is the situation's, computed once)."""
    return physics._kick_push(*physics._kick_args(power, direction, sp, xp), s.body, s.can_kick,
                              s.kick_factor, pt.kick_power_rate, xp)


def _inc_ball(xp, s: _Situation, bax, bay, sp: ServerParams) -> tuple:
    """The ball moved one cycle with the acceleration (bax, bay) (``MPObject::_inc``, noise
    off): (x, y, vx, vy) before any collision."""
    return physics._inc(s.bx, s.by, s.bvx, s.bvy, bax, bay, sp.ball_accel_max,
                        sp.ball_speed_max, sp.ball_rand, sp.ball_decay, None, xp)


def _inc_player(xp, s: _Situation, pax, pay, sp: ServerParams, pt: PlayerType) -> tuple:
    """The dribbler moved one cycle with the dash acceleration (pax, pay)
    (``MPObject::_inc``, noise off): (x, y, vx, vy) before any collision."""
    return physics._inc(s.x, s.y, s.vx, s.vy, pax, pay, sp.player_accel_max,
                        pt.player_speed_max, sp.player_rand, pt.player_decay, None, xp)


def _move(xp, player: tuple, ball: tuple, sp: ServerParams, pt: PlayerType) -> tuple:
    """The end of the cycle (`physics.step`, noise off): the moved ``player`` (`_inc_player`)
    and ``ball`` (`_inc_ball`) with their collision resolved. Returns (player x, y, vx, vy,
    ball x, y, vx, vy). With arrays, all have the full (c, n) shape."""
    bx, by, bvx, bvy, px, py, vx, vy = physics._ball_player_collision(
        *ball, *player, sp.ball_size + pt.player_size, xp)
    return px, py, vx, vy, bx, by, bvx, bvy


def _velocity_after(xp, player: tuple, ball: tuple, sp: ServerParams, pt: PlayerType) -> tuple:
    """The player's velocity at the end of the cycle, as `_move` leaves it, without resolving
    the positions: times ``physics.COLLISION_VEL`` where it overlaps the ball."""
    hit = physics._overlap(ball[0], ball[1], player[0], player[1], sp.ball_size + pt.player_size)
    f = physics.COLLISION_VEL
    return xp.where(hit, player[2] * f, player[2]), xp.where(hit, player[3] * f, player[3])


def _ball_cycle(xp, ball: tuple, k: int, s: _Situation, tc: "_TypeConstants",
                sp: ServerParams) -> tuple:
    """The free ball from its next state ``ball`` (x, y, vx, vy), k of the K cycles after the
    next one: (x, y, out of the field, the obstacle's reach into it squared)."""
    bx, by, bvx, bvy = ball
    f = tc.ball_drift[k]
    okx, oky = s.obstacle_path[k]
    bkx, bky = bx + bvx * f, by + bvy * f
    dx, dy = bkx - okx, bky - oky
    intrude = xp.maximum(tc.obstacle_reach[k] - xp.sqrt(dx * dx + dy * dy), 0.0)
    out = (abs(bkx) > tc.half_length) | (abs(bky) > tc.half_width)
    return bkx, bky, out, intrude * intrude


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


@dataclass(frozen=True)
class _TypeConstants:
    """What `DribbleSkill` precomputes per player type: the candidate layout (C columns: one
    no-op, dashes, turns, kicks) and the look-ahead factors of the control and danger terms
    (Python floats: they multiply floats or arrays alike)."""

    kind: np.ndarray            # (C,) KIND_* per candidate column
    kinds: tuple                # the same as ints
    is_kick_col: np.ndarray     # (C, 1) bool
    ahead: np.ndarray           # (C,) a kick's cycles until the next touch, else 0
    ahead_list: tuple           # the same as ints
    scan_order: tuple           # the rows, the kicks longest first (decide's order among ties)
    n_candidates: int
    dashes: slice               # rows of the dashes, turns, kicks
    turns: slice
    kicks: slice
    n_max: int                  # the longest kick ahead (cycles)
    kick_ahead: tuple           # the kicks' cycles ahead, and the velocity needed per metre
    kick_scale: tuple           # to travel in that many cycles (and as an (N, 1, 1) array)
    kick_scale_col: np.ndarray
    max_acc: float
    ball_drift: tuple           # (K,) distance factors of a free ball, player, obstacle over
    player_drift: tuple         # the K cycles after the next one (0..K-1)
    obstacle_drift: tuple
    obstacle_reach: tuple       # (K,) the obstacle's reach then (m)
    tempo_max: float            # the largest reward of the control terms (w_tempo * K)
    half_length: float          # the field's half length and half width (m)
    half_width: float
    can_prune: bool             # every other weight non-negative: the lower bound is sound

    @classmethod
    def build(cls, prm: DribbleParams, sp: ServerParams, pt: PlayerType,
              reach) -> "_TypeConstants":
        """The constants for params ``prm``, server ``sp``, type ``pt``; ``reach`` is
        `DribbleSkill._reach`."""
        ns = np.asarray(prm.kick_ahead)
        per_n = 2 if prm.straight_kicks else 1
        n_dash, n_turn, n_kick = 4, 2, per_n * len(ns)
        kind = np.array([KIND_NONE] + [KIND_DASH] * n_dash + [KIND_TURN] * n_turn
                        + [KIND_KICK] * n_kick, dtype=np.int64)
        ahead = np.concatenate([np.zeros(1 + n_dash + n_turn, dtype=int), np.repeat(ns, per_n)])
        d = sp.ball_decay
        scale = (1.0 - d) / (1.0 - d ** ns)                                             # (N,)
        K = prm.control_cycles
        k = np.arange(K, dtype=float)                                  # cycles after next
        db, dp, do = sp.ball_decay, pt.player_decay, pt.player_decay
        fb, fp = (1 - db ** k) / (1 - db), (1 - dp ** k) / (1 - dp)
        fo = (1 - do ** (k + 1.0)) / (1 - do)
        o_reach = prm.obstacle_reach + reach(pt, pt.effort_max, K)[1:]
        return cls(
            kind=kind, kinds=tuple(int(v) for v in kind), is_kick_col=(kind == KIND_KICK)[:, None],
            ahead=ahead, ahead_list=tuple(int(n) for n in ahead),
            scan_order=tuple(sorted(range(len(kind)), key=lambda j: -ahead[j])),
            n_candidates=len(kind), dashes=slice(1, 1 + n_dash),
            turns=slice(1 + n_dash, 1 + n_dash + n_turn),
            kicks=slice(1 + n_dash + n_turn, len(kind)),
            n_max=int(ns.max()), kick_ahead=tuple(int(v) for v in ns),
            kick_scale=tuple(scale.tolist()), kick_scale_col=scale[:, None, None],
            max_acc=min(100.0 * pt.dash_power_rate * pt.effort_max, sp.player_accel_max),
            ball_drift=tuple(fb.tolist()), player_drift=tuple(fp.tolist()),
            obstacle_drift=tuple(fo.tolist()), obstacle_reach=tuple(o_reach.tolist()),
            tempo_max=prm.w_tempo * K,
            half_length=sp.pitch_half_length, half_width=sp.pitch_half_width,
            can_prune=min(prm.w_ball, prm.w_tempo, prm.w_chase, prm.w_danger,
                          prm.lost_cost) >= 0.0)


def _command(kind: int, arg1: float, arg2: float) -> Command:
    """A decision as a wire command (arguments rounded as the wire carries them)."""
    if kind == KIND_DASH:
        return Dash(_round_power(arg1), _round_dir(arg2))
    if kind == KIND_TURN:
        return Turn(_round_dir(arg1))
    if kind == KIND_KICK:
        return Kick(_round_power(arg1), _round_dir(arg2))
    return Dash(0.0, 0.0)


def _pair(v) -> tuple[float, float]:
    """A 2-vector (tuple, list or array) as two floats."""
    return float(v[0]), float(v[1])


def _checked(batch: DribbleBatch) -> tuple[np.ndarray, ...]:
    """The batch's arrays as floats, checked: vectors (B, 2), body_dir and stamina (B,)."""
    arrays = []
    n = None
    for f in _BATCH_FIELDS:
        a = np.asarray(getattr(batch, f), dtype=float)
        vec = f not in ("body_dir", "stamina")
        if n is None:
            n = a.shape[0] if a.ndim else -1
        want = (n, 2) if vec else (n,)
        if a.shape != want:
            raise ValueError(f"DribbleBatch.{f} must have shape (B, 2) for vectors or (B,) "
                             f"(B = {n} from self_pos), got {a.shape}")
        arrays.append(a)
    return tuple(arrays)


_BATCH_FIELDS = ("self_pos", "self_vel", "body_dir", "stamina", "ball_pos", "ball_vel",
                 "obstacle_pos", "obstacle_vel")


def _batch_of_one(state: DribbleState) -> DribbleBatch:
    """`DribbleBatch.of([state])` without the per-field stacking."""
    def vec(v):
        return np.array(v, dtype=float).reshape(1, 2)

    return DribbleBatch(vec(state.self_pos), vec(state.self_vel),
                        np.array([state.body_dir], dtype=float),
                        np.array([state.stamina], dtype=float), vec(state.ball_pos),
                        vec(state.ball_vel), vec(state.obstacle_pos), vec(state.obstacle_vel))
