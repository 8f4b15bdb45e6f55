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
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

import plans
from plans import PlanLibrary, TrajectoryPlan
from plans.frames import field_to_plan, frame_angle, wrap_angle

from agent import physics
from agent.commands import Command, Dash, Kick, Turn, TurnNeck
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics import KIND_DASH, KIND_KICK, KIND_NONE, KIND_TURN, BallState, PlayerState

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
        self._reach_cache: dict[tuple, np.ndarray] = {}

    # ------------------------------------------------------------------ public

    def decide(self, state: DribbleState) -> Command:
        """The body command for one state (a batch of one through `decide_batch`)."""
        ptype = state.player_type or self.player_type
        return self.decide_batch(DribbleBatch.of([state]), player_type=ptype).command(0)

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
        method = self.params.method
        pp = field_to_plan(batch.self_pos, batch.obstacle_pos)
        if tables is None:
            return self.library.query(batch.obstacle_pos, pp, method)
        ni, nw = self.library.node_triangulation.weights(pp, method)
        idx = np.zeros(len(batch), dtype=np.intp) if table_index is None else np.asarray(table_index)
        v = tables[idx[:, None], ni]                                            # (B, 3, 5)
        s = np.einsum("bk,bkf->bf", nw, v)
        return plans.PlanValues(s[:, 0], np.arctan2(s[:, 2], s[:, 1]), np.arctan2(s[:, 4], s[:, 3]))

    def decide_batch(self, batch: DribbleBatch, tables: np.ndarray | None = None,
                     table_index: np.ndarray | None = None,
                     player_type: PlayerType | None = None,
                     effort: np.ndarray | float | None = None) -> Decision:
        """Decisions for B states (see the module docstring for the logic)."""
        prm, sp = self.params, self.server
        pt = player_type or self.player_type
        B = len(batch)
        pv = self.plan_values(batch, tables, table_index)
        accel_frac = np.clip(pv.accel, 0.0, 1.0)
        body_goal = wrap_angle(pv.body_dir + frame_angle(batch.obstacle_pos))   # field frame
        ball_goal = pv.ball_dir

        eff = pt.effort_max if effort is None else effort
        player = PlayerState.create(batch.self_pos, batch.self_vel, batch.body_dir,
                                    batch.stamina, eff, sp=sp, ptype=pt)
        ball = BallState.create(batch.ball_pos, batch.ball_vel)
        kind, a1, a2, ahead = self._candidates(player, ball, accel_frac, body_goal, ball_goal, pt)
        nxt_p, nxt_b = physics.apply_commands(player[:, None], ball[:, None], kind, a1, a2, sp, pt)
        cost = self._score(player, ball, nxt_p, nxt_b, kind, accel_frac, body_goal, ball_goal,
                           batch, pt)
        best = cost.argmin(axis=1)
        r = np.arange(B)
        return Decision(kind[r, best], a1[r, best], a2[r, best], accel_frac, body_goal, ball_goal,
                        cost[r, best], nxt_p.pos[r, best], nxt_b.pos[r, best], ahead[best])

    # ------------------------------------------------------------------ candidates

    def _candidates(self, player: PlayerState, ball: BallState, accel_frac, body_goal, ball_goal,
                    pt: PlayerType) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Candidate commands (B, C): kind, arg1, arg2; and (C,) each kick's cycles ahead."""
        sp, prm = self.server, self.params
        B = player.pos.shape[0]
        body = player.body
        # where the ball is heading relative to where the player drifts (for dash/turn to ball)
        rel_next = (ball.pos + ball.vel) - (player.pos + player.vel)
        to_ball = np.arctan2(rel_next[:, 1], rel_next[:, 0])
        d_goal = wrap_angle(body_goal - body)
        d_ball = wrap_angle(to_ball - body)
        speed = np.hypot(player.vel[:, 0], player.vel[:, 1])
        inertia = 1.0 + pt.inertia_moment * speed

        # dashes: full and plan power along the body, full power towards the plan's direction
        # and towards the ball (v19 omni-directional dash)
        full = np.full(B, 100.0)
        zero = np.zeros(B)
        dash_p = np.stack([full, 100.0 * accel_frac, full, full], axis=1)
        dash_d = np.stack([zero, zero, d_goal, d_ball], axis=1)
        turn_m = np.stack([d_goal * inertia, d_ball * inertia], axis=1)

        # kicks: meet the ball n cycles later, catch_distance off the body at ball_goal (or 0)
        ns = np.asarray(prm.kick_ahead)
        pos_n = self._dash_path(player, accel_frac, ns, pt)                             # (B, N, 2)
        kick_dirs = np.stack([ball_goal, zero], axis=1)                                 # (B, 2)
        ang = body[:, None, None] + kick_dirs[:, None, :]                                # (B, 1, 2)
        tgt = pos_n[:, :, None, :] + prm.catch_distance * np.stack([np.cos(ang), np.sin(ang)], -1)
        d = sp.ball_decay
        scale = (1.0 - d) / (1.0 - d ** ns)                                             # (N,)
        need = ((tgt - ball.pos[:, None, None, :]) * scale[None, :, None, None]
                - ball.vel[:, None, None, :]).reshape(B, -1, 2)                          # (B, 2N, 2)
        rate = physics.kick_power_rate(player, ball, sp, pt)                            # (B,)
        mag = np.hypot(need[..., 0], need[..., 1])
        kick_p = np.minimum(mag / np.maximum(rate, 1e-9)[:, None], sp.maxpower)
        kick_d = wrap_angle(np.arctan2(need[..., 1], need[..., 0]) - body[:, None])

        nd, nt, nk = dash_p.shape[1], turn_m.shape[1], kick_p.shape[1]
        kind = np.concatenate([np.full((B, 1), KIND_NONE), np.full((B, nd), KIND_DASH),
                               np.full((B, nt), KIND_TURN), np.full((B, nk), KIND_KICK)], axis=1)
        a1 = np.concatenate([np.zeros((B, 1)), dash_p, turn_m, kick_p], axis=1)
        a2 = np.concatenate([np.zeros((B, 1)), dash_d, np.zeros((B, nt)), kick_d], axis=1)
        ahead = np.concatenate([np.zeros(1 + nd + nt, dtype=int), np.repeat(ns, 2)])
        return kind.astype(np.int64), a1, a2, ahead

    def _dash_path(self, player: PlayerState, accel_frac, ns: np.ndarray, pt: PlayerType) -> np.ndarray:
        """Player positions (B, N, 2) n cycles from now if it kicks now and then dashes along its
        body at the plan's acceleration (no noise, speed capped as the server caps it)."""
        sp = self.server
        B = player.pos.shape[0]
        a = np.minimum(accel_frac * 100.0 * pt.dash_power_rate * player.effort, sp.player_accel_max)
        acc = a[:, None] * np.stack([np.cos(player.body), np.sin(player.body)], axis=1)
        decay, vmax = pt.player_decay, pt.player_speed_max
        pos = player.pos + player.vel            # cycle 1: the kick cycle, no dash
        vel = player.vel * decay
        out = np.empty((B, int(ns.max()), 2))
        out[:, 0] = pos
        for k in range(1, int(ns.max())):
            v = vel + acc
            sv = np.hypot(v[:, 0], v[:, 1])
            v = v * np.minimum(1.0, vmax / np.maximum(sv, 1e-12))[:, None]
            pos = pos + v
            vel = v * decay
            out[:, k] = pos
        return out[:, ns - 1]

    # ------------------------------------------------------------------ scoring

    def _reach(self, pt: PlayerType, effort: float, n: int) -> np.ndarray:
        """Distance (n+1,) a player of type pt covers from rest dashing at full power for
        0..n cycles (speed capped): the reachability bound of the control test."""
        key = (pt.dash_power_rate, pt.player_decay, pt.player_speed_max, float(np.mean(effort)), n)
        r = self._reach_cache.get(key)
        if r is None:
            a = min(100.0 * pt.dash_power_rate * float(np.mean(effort)), self.server.player_accel_max)
            v, s, out = 0.0, 0.0, [0.0]
            for _ in range(n):
                step = min(v + a, pt.player_speed_max)
                s += step
                v = step * pt.player_decay
                out.append(s)
            r = self._reach_cache[key] = np.array(out)
        return r

    def _score(self, player, ball, nxt_p: PlayerState, nxt_b: BallState, kind, accel_frac,
               body_goal, ball_goal, batch: DribbleBatch, pt: PlayerType) -> np.ndarray:
        """Cost (B, C) of each candidate's predicted next state against the plan.

        Works on x and y arrays of shape (K, B, C) for the K cycles after the next one."""
        sp, prm = self.server, self.params
        K = prm.control_cycles
        kick_area = pt.player_size + pt.kickable_margin + sp.ball_size
        body1 = nxt_p.body
        cb, sb = np.cos(body1), np.sin(body1)
        # plan terms on the next state: body direction, acceleration
        e_body = wrap_angle(body1 - body_goal[:, None]) / prm.turn_tolerance
        max_acc = min(100.0 * pt.dash_power_rate * pt.effort_max, sp.player_accel_max)
        want = accel_frac * max_acc
        gx = nxt_p.vel[..., 0] / pt.player_decay - player.vel[:, None, 0] - (want * np.cos(body_goal))[:, None]
        gy = nxt_p.vel[..., 1] / pt.player_decay - player.vel[:, None, 1] - (want * np.sin(body_goal))[:, None]
        cost = e_body * e_body + (gx * gx + gy * gy) / max_acc ** 2

        # control: first cycle k (1..K) at which the ball is within reach (drift + dash bound)
        k = np.arange(K, dtype=float)[:, None, None]                        # cycles after next
        db, dp = sp.ball_decay, pt.player_decay
        fb, fp = (1 - db ** k) / (1 - db), (1 - dp ** k) / (1 - dp)
        bx = nxt_b.pos[..., 0] + nxt_b.vel[..., 0] * fb                      # (K, B, C)
        by = nxt_b.pos[..., 1] + nxt_b.vel[..., 1] * fb
        rx = bx - (nxt_p.pos[..., 0] + nxt_p.vel[..., 0] * fp)
        ry = by - (nxt_p.pos[..., 1] + nxt_p.vel[..., 1] * fp)
        dist = np.sqrt(rx * rx + ry * ry)
        # dash direction rate towards the ball, linear in the cosine (a bound, not the server's
        # exact rate): 1 ahead, side_dash_rate abeam, back_dash_rate behind
        c = (rx * cb + ry * sb) / np.maximum(dist, 1e-9)
        side, back = sp.side_dash_rate, sp.back_dash_rate
        rate = side + (1 - side) * np.maximum(c, 0.0) + (back - side) * np.maximum(-c, 0.0)
        reach = self._reach(pt, player.effort, K - 1)[:, None, None]         # (K, 1, 1)
        ok = dist <= (kick_area - prm.control_margin) + reach * rate
        first = ok.argmax(axis=0)                                            # (B, C), 0-based
        controlled = np.take_along_axis(ok, first[None], axis=0)[0]
        before = k <= first                                                  # (K, B, C)
        out = (np.abs(bx) > sp.pitch_half_length) | (np.abs(by) > sp.pitch_half_width)
        lost = ~controlled | (out & before).any(axis=0)
        cost = cost + prm.lost_cost * lost

        # ball direction at the next touch, relative to the body
        fx = np.take_along_axis(rx, first[None], axis=0)[0]
        fy = np.take_along_axis(ry, first[None], axis=0)[0]
        e_ball = wrap_angle(np.arctan2(fy, fx) - body1 - ball_goal[:, None]) / prm.ball_tolerance
        cost = cost + prm.w_ball * e_ball * e_ball

        # with the ball at the feet: tempo reward per cycle until the next touch (so a kick
        # ahead beats a dash only when it sends the ball far enough); no kick out of reach
        is_kick = kind == KIND_KICK
        can_kick = physics.kickable(player, ball, sp, pt)[:, None]
        cost = cost - prm.w_tempo * can_kick * (first + 1)
        # chasing the ball (not kickable now): the sooner the next touch, the better
        cost = cost + prm.w_chase * ~can_kick * first
        cost = cost + prm.lost_cost * (is_kick & ~can_kick)

        # danger: the obstacle's reach into the ball's path until the next touch
        do = pt.player_decay
        fo = (1 - do ** (k + 1.0)) / (1 - do)
        ox = bx - (batch.obstacle_pos[None, :, 0, None] + batch.obstacle_vel[None, :, 0, None] * fo)
        oy = by - (batch.obstacle_pos[None, :, 1, None] + batch.obstacle_vel[None, :, 1, None] * fo)
        o_reach = prm.obstacle_reach + self._reach(pt, pt.effort_max, K)[1:][:, None, None]
        intrude = np.maximum(o_reach - np.sqrt(ox * ox + oy * oy), 0.0) * before
        cost = cost + prm.w_danger * (intrude * intrude).sum(axis=0)
        return cost
