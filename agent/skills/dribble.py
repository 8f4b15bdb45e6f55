"""The plan dribble skill: trajectory plan -> one dash, turn or kick per cycle.

Importable by a team code base; it opens no socket. Each cycle (Section IV of the paper):

1. blend the library for the obstacle position and read the plan at the dribbler's plan-frame
   position (Delaunay twice, eq. 1): ``accel`` (fraction of the maximum dash acceleration),
   ``body_dir`` (plan frame) and ``ball_dir`` (relative to the body);
2. build a small set of candidate body commands: dashes (powers x directions), turns (to the
   plan's body direction, to the ball) and kicks that put the ball where the plan wants it
   relative to the body when the dribbler, dashing as the plan asks, meets it again 1..N cycles
   later ("kick ahead, then dash");
3. predict the next state of every candidate with the rcssserver physics model
   (`agent.physics.apply_commands`) and score it against the plan: body direction error,
   acceleration error, ball direction at the next touch; a kick earns a tempo reward per cycle
   the ball runs ahead; control is a hard constraint (the ball must be kickable again within
   ``control_cycles``, judged by a reachability bound, and stay in the field), danger a soft
   one (the obstacle's reach to the ball before the next touch);
4. return the cheapest candidate.

`decide_batch` does this for B states at once (the offline simulator uses it); `decide` is the
same code on a batch of one. Field frame, metres, metres per cycle, radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np

import plans
from plans import PlanLibrary, TrajectoryPlan
from plans.frames import frame_angle, wrap_angle

from agent import physics
from agent.commands import Command, Dash, Kick, Turn, TurnNeck
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics import KIND_DASH, KIND_KICK, KIND_NONE, KIND_TURN, BallState, PlayerState
from agent.skills.intercept import reach_table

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

    @classmethod
    def of(cls, states: Sequence[DribbleState]) -> "DribbleBatch":
        """Stack single states into a batch."""
        def vec(name):
            return np.array([getattr(s, name) for s in states], dtype=float).reshape(len(states), 2)

        def scal(name):
            return np.array([getattr(s, name) for s in states], dtype=float).reshape(len(states))
        return cls(vec("self_pos"), vec("self_vel"), scal("body_dir"), scal("stamina"),
                   vec("ball_pos"), vec("ball_vel"), vec("obstacle_pos"), vec("obstacle_vel"))

    def __len__(self) -> int:
        return len(self.body_dir)


@dataclass(frozen=True)
class DribbleParams:
    """The skill's knobs (defaults chosen by simulated dribbles; see the README)."""

    control_cycles: int = 4        # the ball must be kickable again within this many cycles
    kick_ahead: tuple[int, ...] = (1, 2, 3, 4)   # kick so the ball is met again after n cycles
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
        k = int(self.kind[i])
        if k == KIND_DASH:
            return Dash(_round_power(self.arg1[i]), _round_dir(self.arg2[i]))
        if k == KIND_TURN:
            return Turn(_round_dir(self.arg1[i]))
        if k == KIND_KICK:
            return Kick(_round_power(self.arg1[i]), _round_dir(self.arg2[i]))
        return Dash(0.0, 0.0)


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
        self._constants(player_type)

    # ------------------------------------------------------------------ public

    def decide(self, state: DribbleState) -> Command:
        """The body command for one state: `decide_batch` on a batch of one (one decision
        logic for both)."""
        ptype = state.player_type or self.player_type
        return self.decide_batch(_batch_of_one(state), player_type=ptype).command(0)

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
            self_next[part] = np.take(ev.next_player.pos.reshape(-1, 2), flat, axis=0)
            ball_next[part] = np.take(ev.next_ball.pos.reshape(-1, 2), flat, axis=0)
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
        pv = self._plan_values(me, ob, frame, tables, table_index)
        eff = pt.effort_max if effort is None else effort
        effort_b = np.empty(B)                          # as PlayerState.create broadcasts it
        try:
            effort_b[...] = eff
        except ValueError:
            raise ValueError(f"decide_batch: effort must be a number or have shape ({B},), "
                             f"got shape {np.shape(eff)}") from None
        # the reachability bound of the control test takes the batch's mean effort
        reach = self._reach(pt, effort_b, self.params.control_cycles - 1)
        return _Prepared(tc, pt, me, me_vel, body, stamina, effort_b, ball_pos, ball_vel, ob,
                         ob_vel, pv.accel.clip(0.0, 1.0),
                         wrap_angle(pv.body_dir + frame), pv.ball_dir, reach)

    def _evaluate_part(self, plan: "_Prepared", part: slice) -> "_Evaluation":
        """`_evaluate` for the states ``part`` of a prepared batch."""
        sp, tc, pt = self.server, plan.constants, plan.player_type
        me, me_vel, body = plan.me[part], plan.me_vel[part], plan.body[part]
        stamina, effort_b = plan.stamina[part], plan.effort[part]
        ball_pos, ball_vel = plan.ball_pos[part], plan.ball_vel[part]
        accel_frac, body_goal = plan.accel_frac[part], plan.body_goal[part]
        ball_goal = plan.ball_goal[part]
        player = _Player(me, me_vel, body, stamina, effort_b)
        kick_rate, can_kick = self._kick_terms(player, ball_pos, pt)
        a1, a2 = self._candidates(player, ball_pos, ball_vel, accel_frac, body_goal, ball_goal,
                                  kick_rate, tc, pt)
        state = PlayerState(me[None], me_vel[None], body[None], stamina[None], effort_b[None],
                            tc.recover_init, tc.stamina_capacity)             # (1, B)
        ball = BallState(ball_pos[None], ball_vel[None])
        nxt_p, nxt_b = physics.apply_commands(state, ball, tc.kind[:, None], a1, a2, sp, pt)
        cost = self._score(player, nxt_p, nxt_b, accel_frac, body_goal, ball_goal, can_kick,
                           plan.ob[part], plan.ob_vel[part], plan.reach, tc, pt)
        return _Evaluation(tc, accel_frac, body_goal, ball_goal, a1, a2, nxt_p, nxt_b, cost)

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

    # ------------------------------------------------------------------ candidates

    def _kick_terms(self, player: "_Player", ball_pos: np.ndarray,
                    pt: PlayerType) -> tuple[np.ndarray, np.ndarray]:
        """The kick power rate (B,) of `physics.kick_power_rate` and whether the ball is
        kickable now (B,) (`physics.kickable`), for the ball at ``ball_pos``."""
        sp = self.server
        p = PlayerState(player.pos, player.vel, player.body, player.stamina, player.effort,
                        sp.recover_init, sp.stamina_capacity)
        b = BallState(ball_pos, np.zeros(2))
        return physics.kick_power_rate(p, b, sp, pt), physics.kickable(p, b, sp, pt)

    def _candidates(self, player: "_Player", ball_pos: np.ndarray, ball_vel: np.ndarray,
                    accel_frac, body_goal, ball_goal, kick_rate,
                    tc: "_TypeConstants", pt: PlayerType) -> tuple[np.ndarray, np.ndarray]:
        """Candidate commands (C, B): arg1, arg2 in the layout of ``tc.kind`` (none, dashes,
        turns, kicks); ``tc.ahead`` (C,) is each kick's cycles ahead."""
        sp, prm = self.server, self.params
        B = len(player.body)
        body = player.body
        # where the ball is heading relative to where the player drifts (for dash/turn to ball);
        # goal[:, 0] = body_goal, goal[:, 1] = direction to the ball, both field frame
        rel_next = (ball_pos + ball_vel) - (player.pos + player.vel)
        goal = np.empty((B, 2))
        goal[:, 0] = body_goal
        np.arctan2(rel_next[:, 1], rel_next[:, 0], out=goal[:, 1])
        d_goal_ball = wrap_angle(goal - body[:, None])                   # (B, 2) d_goal, d_ball
        speed = np.hypot(player.vel[:, 0], player.vel[:, 1])
        inertia = 1.0 + pt.inertia_moment * speed

        # dashes: full and plan power along the body, full power towards the plan's direction
        # and towards the ball (v19 omni-directional dash); turns to both directions
        a1 = np.empty((tc.n_candidates, B))
        a1[:] = tc.arg1_row[:, None]
        a2 = np.zeros((tc.n_candidates, B))
        a1[tc.dash_plan] = 100.0 * accel_frac
        a2[tc.dash_dirs] = d_goal_ball.T
        a1[tc.turns] = (d_goal_ball * inertia[:, None]).T

        # kicks: meet the ball n cycles later, catch_distance off the body at ball_goal (or 0)
        ang = np.empty((2, B))
        ang[0] = body + ball_goal
        ang[1] = body + 0.0
        cos_d, sin_d = np.cos(ang), np.sin(ang)                          # (2, B) per direction
        pnx, pny = self._dash_path(player, accel_frac, cos_d[1], sin_d[1], tc, pt)  # (N, B)
        cd = prm.catch_distance
        scale = tc.kick_scale                                             # (N, 1, 1)
        nx = (pnx[:, None] + cd * cos_d - ball_pos[:, 0]) * scale - ball_vel[:, 0]  # (N, 2, B)
        ny = (pny[:, None] + cd * sin_d - ball_pos[:, 1]) * scale - ball_vel[:, 1]
        mag = np.hypot(nx, ny).reshape(-1, B)                             # (2N, B)
        a1[tc.kicks] = np.minimum(mag / np.maximum(kick_rate, 1e-9), sp.maxpower)
        a2[tc.kicks] = wrap_angle(np.arctan2(ny, nx).reshape(-1, B) - body)
        return a1, a2

    def _dash_path(self, player: "_Player", accel_frac, cos_body: np.ndarray,
                   sin_body: np.ndarray, tc: "_TypeConstants",
                   pt: PlayerType) -> tuple[np.ndarray, np.ndarray]:
        """Player positions x, y (N, B) n cycles from now if it kicks now and then dashes along
        its body at the plan's acceleration (no noise, speed capped as the server caps it)."""
        sp = self.server
        B = len(player.body)
        a = np.minimum(accel_frac * 100.0 * pt.dash_power_rate * player.effort, sp.player_accel_max)
        ax, ay = a * cos_body, a * sin_body
        decay, vmax = pt.player_decay, pt.player_speed_max
        px = player.pos[:, 0] + player.vel[:, 0]         # cycle 1: the kick cycle, no dash
        py = player.pos[:, 1] + player.vel[:, 1]
        vx, vy = player.vel[:, 0] * decay, player.vel[:, 1] * decay
        out_x, out_y = np.empty((tc.n_max, B)), np.empty((tc.n_max, B))
        out_x[0], out_y[0] = px, py
        for k in range(1, tc.n_max):
            wx, wy = vx + ax, vy + ay
            sv = np.hypot(wx, wy)
            if np.count_nonzero(sv > vmax):       # else the cap's factor is 1.0 (v * 1.0 == v)
                f = np.minimum(1.0, vmax / np.maximum(sv, 1e-12))
                wx, wy = wx * f, wy * f
            px, py = px + wx, py + wy
            vx, vy = wx * decay, wy * decay
            out_x[k], out_y[k] = px, py
        if tc.all_n:
            return out_x, out_y
        return out_x[tc.n_index], out_y[tc.n_index]

    # ------------------------------------------------------------------ scoring

    def _reach(self, pt: PlayerType, effort, n: int) -> np.ndarray:
        """Distance (n+1,) a player of type pt covers from rest dashing at full power for
        0..n cycles (speed capped): the reachability bound of the control test
        (`agent.skills.intercept.reach_table` at the mean ``effort``)."""
        e = effort if isinstance(effort, float) else float(np.mean(effort))
        return reach_table(pt, n, e, self.server)

    def _score(self, player: "_Player", nxt_p: PlayerState, nxt_b: BallState, accel_frac,
               body_goal, ball_goal, can_kick, ob, ob_vel, reach: np.ndarray,
               tc: "_TypeConstants", pt: PlayerType) -> np.ndarray:
        """Cost (C, B) of each candidate's predicted next state against the plan.

        The control test looks at the K cycles after the next one: cycle 0 for every candidate
        ((C, B) arrays), cycles 1..K-1 only for the candidates whose ball is not in reach at
        cycle 0 ((K-1, n) arrays); every later term needs only the cycles up to the first in
        reach. The values are those of testing all K cycles for all candidates. (x and y are
        kept apart: numpy is slow on (..., 2) arrays broadcast along their middle axes.)"""
        sp, prm = self.server, self.params
        C, B = nxt_p.body.shape
        body1 = nxt_p.body
        # the body direction: as it was except for the turns
        turns, body = tc.turns, player.body
        cb, sb, e_body = np.empty((C, B)), np.empty((C, B)), np.empty((C, B))
        cb[:] = np.cos(body)
        sb[:] = np.sin(body)
        e_body[:] = wrap_angle(body - body_goal) / prm.turn_tolerance
        cb[turns] = np.cos(body1[turns])
        sb[turns] = np.sin(body1[turns])
        e_body[turns] = wrap_angle(body1[turns] - body_goal) / prm.turn_tolerance
        # plan terms on the next state: body direction, acceleration
        want = accel_frac * tc.max_acc
        pd = pt.player_decay
        npx, npy, nvx, nvy = (nxt_p.pos[..., 0], nxt_p.pos[..., 1], nxt_p.vel[..., 0],
                              nxt_p.vel[..., 1])
        nbx, nby, nbvx, nbvy = (nxt_b.pos[..., 0], nxt_b.pos[..., 1], nxt_b.vel[..., 0],
                                nxt_b.vel[..., 1])
        gx = nvx / pd - player.vel[:, 0] - np.cos(body_goal) * want
        gy = nvy / pd - player.vel[:, 1] - np.sin(body_goal) * want
        cost = e_body * e_body + (gx * gx + gy * gy) / tc.max_acc ** 2

        # control: first cycle k (0..K-1 after the next) at which the ball is within reach
        # (drift + dash bound); cycle 0 for all candidates
        test = _ControlTest(sp, tc.control_radius, reach)
        fb, fp, fo, o_reach = tc.ball_drift, tc.player_drift, tc.obstacle_drift, tc.obstacle_reach
        hl, hw = sp.pitch_half_length, sp.pitch_half_width
        bx0, by0 = nbx + nbvx * fb[0], nby + nbvy * fb[0]                    # (C, B)
        rx0, ry0 = bx0 - (npx + nvx * fp[0]), by0 - (npy + nvy * fp[0])
        ok0 = test.ok(0, np.sqrt(rx0 * rx0 + ry0 * ry0), rx0, ry0, cb, sb)
        lost = (np.abs(bx0) > hl) | (np.abs(by0) > hw)  # out of the field before the next touch
        dx = bx0 - (ob[:, 0] + ob_vel[:, 0] * fo[0])
        dy = by0 - (ob[:, 1] + ob_vel[:, 1] * fo[0])
        intrude = np.maximum(o_reach[0] - np.sqrt(dx * dx + dy * dy), 0.0)
        danger = intrude * intrude
        first = np.zeros((C, B), dtype=np.intp)
        fx, fy = rx0, ry0                           # the ball relative to the player then
        controlled = ok0
        # cycles 1..K-1 for the candidates not yet in reach
        later = np.flatnonzero(~ok0)
        K = len(reach)
        if later.size and K > 1:
            controlled, fx, fy = ok0.copy(), rx0.copy(), ry0.copy()

            def take(a):
                return np.take(a.reshape(-1), later)

            fbk, fpk, fok = fb[1:, None], fp[1:, None], fo[1:, None]
            bx, by = take(nbx) + take(nbvx) * fbk, take(nby) + take(nbvy) * fbk   # (K-1, n)
            rx, ry = bx - (take(npx) + take(nvx) * fpk), by - (take(npy) + take(nvy) * fpk)
            dist = np.sqrt(rx * rx + ry * ry)
            cbl, sbl = take(cb), take(sb)
            ok = np.stack([test.ok(k, dist[k - 1], rx[k - 1], ry[k - 1], cbl, sbl)
                           for k in range(1, K)])                            # (K-1, n)
            k_first = np.zeros(later.size, dtype=np.intp)                    # 0: none
            for k in range(K - 1, 0, -1):           # the first cycle in reach wins
                k_first = np.where(ok[k - 1], k, k_first)
            found = k_first > 0
            hit, cols = later[found], np.flatnonzero(found)
            controlled.reshape(-1)[hit] = True
            first.reshape(-1)[later] = k_first
            pick = (k_first[found] - 1) * later.size + cols                  # flat in (K-1, n)
            fx.reshape(-1)[hit] = np.take(rx.reshape(-1), pick)
            fy.reshape(-1)[hit] = np.take(ry.reshape(-1), pick)
            before = np.arange(1, K)[:, None] <= k_first                     # (K-1, n)
            out = (np.abs(bx) > hl) | (np.abs(by) > hw)
            lost.reshape(-1)[later] |= (out & before).any(axis=0)
            state = later % B
            ox = np.take(ob[:, 0] + ob_vel[:, 0] * fok, state, axis=1)       # (K-1, n)
            oy = np.take(ob[:, 1] + ob_vel[:, 1] * fok, state, axis=1)
            dx, dy = bx - ox, by - oy
            intrude = np.maximum(o_reach[1:, None] - np.sqrt(dx * dx + dy * dy), 0.0) * before
            dl = take(danger)
            for k in range(K - 1):                  # the sum over cycles, in cycle order
                dl = dl + intrude[k] * intrude[k]
            danger.reshape(-1)[later] = dl
        lost = ~controlled | lost
        cost = cost + prm.lost_cost * lost

        # ball direction at the next touch, relative to the body
        e_ball = wrap_angle(np.arctan2(fy, fx) - body1 - ball_goal) / prm.ball_tolerance
        cost = cost + prm.w_ball * e_ball * e_ball

        # with the ball at the feet: tempo reward per cycle until the next touch (so a kick
        # ahead beats a dash only when it sends the ball far enough); no kick out of reach
        cost = cost - prm.w_tempo * can_kick * (first + 1)
        # chasing the ball (not kickable now): the sooner the next touch, the better
        cost = cost + prm.w_chase * ~can_kick * first
        cost = cost + prm.lost_cost * (tc.is_kick[:, None] & ~can_kick)

        # danger: the obstacle's reach into the ball's path until the next touch
        cost = cost + prm.w_danger * danger
        return cost


class _ControlTest:
    """``dist <= control_radius + reach[k] * rate`` with the dash direction rate towards the
    ball linear in the cosine (a bound, not the server's exact rate): 1 ahead, side_dash_rate
    abeam, back_dash_rate behind. The rate lies between the least and the greatest of (back,
    side, 1), so far enough from the threshold the answer is known without it (rounding is
    monotonic); the rate is computed only in between."""

    def __init__(self, sp: ServerParams, control_radius: float, reach: np.ndarray) -> None:
        self.side, self.back = sp.side_dash_rate, sp.back_dash_rate
        self.radius, self.reach = control_radius, reach.tolist()
        r_lo = min(self.back, self.side, 1.0) - 1e-9
        r_hi = max(self.back, self.side, 1.0) + 1e-9
        self.sure_in = [control_radius + q * r_lo for q in self.reach]
        self.sure_out = [control_radius + q * r_hi for q in self.reach]

    def ok(self, k: int, dist, rx, ry, cb, sb) -> np.ndarray:
        """The test at cycle k for arrays of one shape (the ball at (rx, ry) from the player,
        at distance dist; cos and sin of the body)."""
        ok = dist <= self.sure_in[k]
        band = np.flatnonzero(~ok & (dist <= self.sure_out[k]))
        if band.size:
            d = dist.reshape(-1)[band]
            c = ((rx.reshape(-1)[band] * cb.reshape(-1)[band]
                  + ry.reshape(-1)[band] * sb.reshape(-1)[band]) / np.maximum(d, 1e-9))
            side, back = self.side, self.back
            rate = side + (1 - side) * np.maximum(c, 0.0) + (back - side) * np.maximum(-c, 0.0)
            ok.reshape(-1)[band] = d <= self.radius + self.reach[k] * rate
        return ok


class _Evaluation(NamedTuple):
    """`DribbleSkill._evaluate`: the candidates of B states and their costs."""

    constants: "_TypeConstants"
    accel_frac: np.ndarray      # (B,) the plan's values
    body_goal: np.ndarray
    ball_goal: np.ndarray
    arg1: np.ndarray            # (C, B) candidate commands (kinds: constants.kind)
    arg2: np.ndarray
    next_player: PlayerState    # (C, B) predicted next states
    next_ball: BallState
    cost: np.ndarray            # (C, B)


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
    reach: np.ndarray           # (K,) the control test's reach bound (mean effort of the batch)


_CHUNK = 1024   # states per chunk in decide_batch


class _Player(NamedTuple):
    """The dribbler's state (B, 2) / (B,) arrays, field frame (the skill's working copy)."""

    pos: np.ndarray
    vel: np.ndarray
    body: np.ndarray
    stamina: np.ndarray
    effort: np.ndarray


@dataclass(frozen=True)
class _TypeConstants:
    """What `DribbleSkill` precomputes per player type: the candidate layout (C columns: one
    no-op, dashes, turns, kicks) and the look-ahead factors of the control and danger terms."""

    kind: np.ndarray            # (C,) KIND_* per candidate column
    is_kick: np.ndarray         # (C,) bool
    ahead: np.ndarray           # (C,) a kick's cycles until the next touch, else 0
    arg1_row: np.ndarray        # (C,) the constant arg1 values (dash powers 100)
    n_candidates: int
    dash_plan: int              # column of the dash at the plan's power
    dash_dirs: slice            # columns of the dashes to the plan direction and to the ball
    turns: slice
    kicks: slice
    n_max: int                  # the longest kick ahead (cycles)
    n_index: np.ndarray         # kick_ahead - 1
    all_n: bool                 # kick_ahead is 1..n_max
    kick_scale: np.ndarray      # (N, 1, 1): velocity needed per metre to travel in n cycles
    max_acc: float
    control_radius: float       # kickable area minus the control margin (m)
    ball_drift: np.ndarray      # (K,) distance factors of a free ball, player, obstacle over
    player_drift: np.ndarray    # the K cycles after the next one (0..K-1)
    obstacle_drift: np.ndarray
    obstacle_reach: np.ndarray  # (K,) the obstacle's reach then (m)
    recover_init: np.ndarray    # 0-d: the physics look-ahead's recovery and capacity
    stamina_capacity: np.ndarray

    @classmethod
    def build(cls, prm: DribbleParams, sp: ServerParams, pt: PlayerType,
              reach) -> "_TypeConstants":
        """The constants for params ``prm``, server ``sp``, type ``pt``; ``reach`` is
        `DribbleSkill._reach`."""
        ns = np.asarray(prm.kick_ahead)
        n_dash, n_turn, n_kick = 4, 2, 2 * len(ns)
        kind = np.array([KIND_NONE] + [KIND_DASH] * n_dash + [KIND_TURN] * n_turn
                        + [KIND_KICK] * n_kick, dtype=np.int64)
        ahead = np.concatenate([np.zeros(1 + n_dash + n_turn, dtype=int), np.repeat(ns, 2)])
        arg1 = np.zeros(len(kind))
        arg1[1:1 + n_dash] = 100.0
        n_max = int(ns.max())
        d = sp.ball_decay
        scale = (1.0 - d) / (1.0 - d ** ns)                                             # (N,)
        K = prm.control_cycles
        k = np.arange(K, dtype=float)                                  # cycles after next
        db, dp, do = sp.ball_decay, pt.player_decay, pt.player_decay
        fb, fp = (1 - db ** k) / (1 - db), (1 - dp ** k) / (1 - dp)
        fo = (1 - do ** (k + 1.0)) / (1 - do)
        kick_area = pt.player_size + pt.kickable_margin + sp.ball_size
        o_reach = prm.obstacle_reach + reach(pt, pt.effort_max, K)[1:]
        return cls(
            kind=kind, is_kick=kind == KIND_KICK, ahead=ahead, arg1_row=arg1,
            n_candidates=len(kind), dash_plan=2, dash_dirs=slice(3, 5),
            turns=slice(1 + n_dash, 1 + n_dash + n_turn),
            kicks=slice(1 + n_dash + n_turn, len(kind)),
            n_max=n_max, n_index=ns - 1, all_n=bool(np.array_equal(ns, np.arange(1, n_max + 1))),
            kick_scale=scale[:, None, None],
            max_acc=min(100.0 * pt.dash_power_rate * pt.effort_max, sp.player_accel_max),
            control_radius=kick_area - prm.control_margin,
            ball_drift=fb, player_drift=fp, obstacle_drift=fo, obstacle_reach=o_reach,
            recover_init=np.asarray(float(sp.recover_init)),
            stamina_capacity=np.asarray(float(sp.stamina_capacity)))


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
