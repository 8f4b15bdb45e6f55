"""Dribble courses the defender cannot win: the opponent-aware half of the dribble executor.

When the defender threatens the ball, the plan still says where to go and how (its body
direction, acceleration and ball direction at the dribbler), but a one-cycle look-ahead cannot
tell a kick the defender will intercept from one it will not. Here, as in HELIOS base's
``ShortDribbleGenerator`` (helios-base, ``src/player/planner/short_dribble_generator.cpp``),
a *course* is a kick now followed by ``n_turn`` turns and ``n_dash`` straight dashes along a
direction theta, the kick sending the ball to where the dribbler will be after
``T = 1 + n_turn + n_dash`` cycles (``trap_distance`` ahead of the body, at the plan's ball
direction). A course is *safe* when, at every cycle t = 1..T of the ball's free path, the
defender needs more than t cycles to have that ball within its reach: its inertia point
(``PlayerObject::inertiaPoint``) plus one turn cycle when the point is more than
``defender_turn`` off its body, plus the dash cycles of `reach_table` (full power from rest)
for the distance less ``defender_reach`` (the tackle's p >= 0.5 distance: tackle_dist *
(1 - p)^(1/tackle_exponent), 1.78 m by default) less ``safety_buffer``.

Of the safe courses the cheapest against the plan is kept: (direction error / dir_tolerance)^2
+ w_speed * (course speed - accel * speed_max)^2 / speed_max^2 - w_margin * min(margin, 3).
With none safe, the dribbler *holds* the ball: a kick that keeps it within its own kickable
area next cycle on the side away from the defender (librcsc ``Body_HoldBall``), the one
farthest from the defender's reach; with no such kick either, the course of the largest
margin.

Everything is vectorised over states (B,) x courses (C,) x path cycles (T,): `decide_batch`
and the single-state `decide` run the same arrays (B = 1). Field frame, metres, m/cycle,
radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent import physics
from agent.params import PlayerType, ServerParams
from agent.physics import KIND_DASH, KIND_KICK, KIND_TURN
from agent.skills.intercept import reach_table


@dataclass(frozen=True)
class DuelParams:
    """The duel executor's knobs (metres, cycles, radians)."""

    enabled: bool = True
    threat_cycles: int = 14        # duel mode while the defender can reach the ball within this
    directions: int = 24           # course directions, evenly spaced around the body
    dash_counts: tuple[int, ...] = (1, 2, 3, 4, 6, 8, 11)
    max_turns: int = 2             # courses needing more turn cycles are not generated
    trap_distance: float = 0.55    # m ahead of the body where the course meets the ball
    defender_reach: float | None = None   # m; None: the tackle's p >= 0.5 distance
    defender_turn: float = math.radians(25)   # the defender turns first beyond this angle
    safety_buffer: float = 0.3     # m taken off the defender's distance (noise, its view)
    check_path: bool = True        # every cycle of the ball's path, or only the trap point
    min_margin: int = 1            # safe: the defender needs at least t + min_margin cycles
    dir_tolerance: float = math.radians(30)
    w_speed: float = 0.5
    w_margin: float = 0.5          # per (cycle short of margin_goal)^2
    margin_goal: int = 4           # the defender's slack a course should leave (cycles)
    hold_directions: int = 12
    hold_distance: float = 0.65    # m from the body centre where a hold kick leaves the ball
    control_margin: float = 0.15   # m inside the kickable area where a no-kick course ends

    def __post_init__(self) -> None:
        if self.directions < 1 or self.hold_directions < 1:
            raise ValueError("DuelParams.directions and hold_directions must be at least 1")
        if not self.dash_counts or min(self.dash_counts) < 1:
            raise ValueError("DuelParams.dash_counts must list dash counts >= 1")
        if self.threat_cycles < 1:
            raise ValueError("DuelParams.threat_cycles must be at least 1")


_SIDE_DASHES = (0.0, -30.0, 30.0, -60.0, 60.0, -90.0, 90.0)   # deg, no-kick dash directions


def _wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class DuelPlanner:
    """Course generation and the defender's reach for one player type and server."""

    def __init__(self, params: DuelParams, sp: ServerParams, pt: PlayerType,
                 defender: PlayerType | None = None) -> None:
        self.params, self.sp, self.pt = params, sp, pt
        dt = defender or pt
        self.dt = dt
        prm = params
        self.t_max = 1 + prm.max_turns + max(prm.dash_counts)
        self.horizon = max(self.t_max, prm.threat_cycles) + 2
        self.self_reach = reach_table(pt, self.t_max, sp=sp)                 # (t_max+1,)
        self.def_reach = reach_table(dt, self.horizon + 2, sp=sp)
        if prm.defender_reach is None:
            reach = sp.tackle_dist * (0.5 ** (1.0 / sp.tackle_exponent))
        else:
            reach = prm.defender_reach
        self.reach = float(reach)
        self.kick_area = dt.player_size + dt.kickable_margin + sp.ball_size
        t = np.arange(1, self.t_max + 1, dtype=float)
        self.t = t                                                           # (T,)
        self.ball_sum = (1.0 - sp.ball_decay ** t) / (1.0 - sp.ball_decay)   # sum of decays
        self.self_sum = (1.0 - pt.player_decay ** t) / (1.0 - pt.player_decay)
        th = np.arange(self.horizon + 1, dtype=float)
        self.def_sum = (1.0 - dt.player_decay ** th) / (1.0 - dt.player_decay)
        self.offsets = np.arange(prm.directions) * (2.0 * math.pi / prm.directions)
        self.offsets = _wrap(self.offsets)                                   # (D,)
        self.dashes = np.asarray(prm.dash_counts)                            # (N,)
        hold = np.arange(prm.hold_directions) * (2.0 * math.pi / prm.hold_directions)
        self.hold_dirs = _wrap(hold)

    # ------------------------------------------------------------------ defender

    def defender_cycles(self, px, py, ox, oy, ovx, ovy, obody, t):
        """Cycles the defender needs to have a ball at (px, py) in reach, each array
        broadcast together; ``t`` the cycle index of the point (its inertia point is taken
        at that cycle, capped at the horizon). The earlier of two ways: a kick (the ball
        within its kickable area, in any direction: turns only when it must move, to dash
        towards the point) or a tackle (the ball within ``reach`` straight ahead: it must face
        the ball first, however near). Turns take 180 deg / (1 + inertia_moment * speed) a
        cycle at its decaying speed, so a fast defender turns slowly."""
        prm, dt, sp = self.params, self.dt, self.sp
        tt = np.minimum(t, self.horizon).astype(int)
        f = self.def_sum[tt]
        ix, iy = ox + ovx * f, oy + ovy * f
        dx, dy = px - ix, py - iy
        dist = np.sqrt(dx * dx + dy * dy) - prm.safety_buffer
        ang = np.abs(_wrap(np.arctan2(py - oy, px - ox) - obody)) - prm.defender_turn
        speed = np.sqrt(ovx * ovx + ovy * ovy)
        n_turn = np.zeros(np.broadcast(ang, speed).shape, dtype=int)
        for _ in range(3):
            n_turn += ang > 0.0
            ang = ang - sp.maxmoment / (1.0 + dt.inertia_moment * speed)
            speed = speed * dt.player_decay
        d_kick = dist - self.kick_area
        kick = np.where(d_kick > 0.0, n_turn, 0) + np.searchsorted(
            self.def_reach, np.maximum(d_kick, 0.0), side="left")
        tackle = n_turn + np.searchsorted(self.def_reach, np.maximum(dist - self.reach, 0.0),
                                          side="left")
        return np.minimum(kick, tackle)

    def threat(self, bx, by, ox, oy, ovx, ovy, obody):
        """(B,) whether the defender can reach the ball's current spot within threat_cycles."""
        c = self.defender_cycles(bx, by, ox, oy, ovx, ovy, obody, 1)
        return c <= self.params.threat_cycles

    # ------------------------------------------------------------------ courses

    def _turn_cycles(self, offsets, vx, vy, kick: bool):
        """Turn cycles (B, D) to face body + ``offsets`` (D,), the player moving at (vx, vy)
        (B, 1), after a kick cycle when ``kick`` (its speed decays once first)."""
        sp, pt = self.sp, self.pt
        speed = np.sqrt(vx * vx + vy * vy) * (pt.player_decay if kick else 1.0)
        left = np.abs(offsets)[None, :] - math.radians(1.0)
        n_turn = np.zeros((speed.shape[0], len(offsets)), dtype=int)
        for _ in range(self.params.max_turns + 1):      # a few steps at most
            n_turn += left > 0.0
            left = left - sp.maxmoment / (1.0 + pt.inertia_moment * speed)
            speed = speed * pt.player_decay
        return n_turn

    def _family(self, x, y, vx, vy, body, effort, bx, by, bvx, bvy, rate, ball_goal,
                kick: bool):
        """One family of courses for B states: with a kick now (every direction, after its
        turns), or without (dashes along the body and v19 side dashes, or turns first, the
        ball rolling on its own path). Returns the courses' (B, K) running direction, T,
        first command (kind, arg1, arg2), validity, and (B, K, T) ball path."""
        sp, pt, prm = self.sp, self.pt, self.params
        B = x.shape[0]
        tt = self.t[None, None, :]
        if kick:
            offs = self.offsets
            n_turn = self._turn_cycles(offs, vx, vy, True)                   # (B, D)
            dash_rate = np.ones(len(offs))
        else:
            side = np.radians(np.asarray(_SIDE_DASHES))
            offs = np.concatenate([side, self.offsets[np.abs(self.offsets) > math.radians(15)]])
            n_turn = np.concatenate([np.zeros((B, len(side)), int),
                                     self._turn_cycles(offs[len(side):], vx, vy, False)], axis=1)
            dash_rate = np.concatenate([physics._dash_dir_rate(side, sp, np),
                                        np.ones(len(offs) - len(side))])
        D, N = len(offs), len(self.dashes)
        ok_dir = np.broadcast_to((n_turn <= prm.max_turns)[..., None], (B, D, N))
        theta = np.broadcast_to((body + offs[None, :])[..., None], (B, D, N))
        n_dash = np.broadcast_to(self.dashes[None, None, :], (B, D, N))
        begin = n_turn[..., None] + (1 if kick else 0)                      # first dash cycle
        Tc = np.minimum(begin + n_dash, self.t_max)                         # (B, D, N)
        rate_d = np.broadcast_to(dash_rate[None, :, None], (B, D, N))
        shape = (B, D * N)
        theta, Tc, n_dash, rate_d, ok_dir = (a.reshape(shape) for a in
                                             (theta, Tc, n_dash, rate_d, ok_dir))
        begin = np.broadcast_to(begin, (B, D, N)).reshape(shape)
        k = np.clip(tt - begin[..., None], 0, None)
        k = np.minimum(k, n_dash[..., None]).astype(int)
        run = self.self_reach[k] * (rate_d * effort)[..., None]
        ct, st = np.cos(theta)[..., None], np.sin(theta)[..., None]
        px = x[..., None] + vx[..., None] * self.self_sum + ct * run         # (B, K, T)
        py = y[..., None] + vy[..., None] * self.self_sum + st * run
        iT = (Tc - 1)[..., None]
        pTx = np.take_along_axis(px, iT, axis=-1)[..., 0]
        pTy = np.take_along_axis(py, iT, axis=-1)[..., 0]
        if kick:
            ga = theta + ball_goal
            tx = pTx + prm.trap_distance * np.cos(ga)
            ty = pTy + prm.trap_distance * np.sin(ga)
            g = self.ball_sum[Tc - 1]
            v1x, v1y = (tx - bx) / g, (ty - by) / g
            ax_, ay_ = v1x - bvx, v1y - bvy
            acc = np.sqrt(ax_ * ax_ + ay_ * ay_)
            power = acc / np.maximum(rate, 1e-9)
            v1 = np.sqrt(v1x * v1x + v1y * v1y)
            valid = ((power <= sp.maxpower) & (acc <= sp.ball_accel_max) &
                     (v1 <= sp.ball_speed_max) & ok_dir)
            kind = np.full(shape, KIND_KICK)
            a1, a2 = np.minimum(power, sp.maxpower), _wrap(np.arctan2(ay_, ax_) - body)
        else:
            v1x, v1y = np.broadcast_to(bvx, shape), np.broadcast_to(bvy, shape)
            tx = bx + bvx * self.ball_sum[Tc - 1]
            ty = by + bvy * self.ball_sum[Tc - 1]
            near = np.sqrt((tx - pTx) ** 2 + (ty - pTy) ** 2)
            valid = ok_dir & (near <= pt.player_size + pt.kickable_margin + sp.ball_size
                              - prm.control_margin)
            first_turn = begin > 0
            moment = np.clip(_wrap(theta - body) * (1.0 + pt.inertia_moment *
                                                    np.sqrt(vx * vx + vy * vy)),
                             sp.minmoment, sp.maxmoment)
            kind = np.where(first_turn, KIND_TURN, KIND_DASH)
            a1 = np.where(first_turn, moment, sp.maxpower)
            a2 = np.where(first_turn, 0.0, _wrap(theta - body))
        qx = bx[..., None] + v1x[..., None] * self.ball_sum
        qy = by[..., None] + v1y[..., None] * self.ball_sum
        live = tt <= Tc[..., None]
        gap = np.sqrt((qx - px) ** 2 + (qy - py) ** 2)
        body_r = pt.player_size + sp.ball_size + 0.05
        valid &= ~((tt < Tc[..., None]) & (gap < body_r)).any(axis=-1)
        hx, hy = sp.pitch_half_length - 1.0, sp.pitch_half_width - 1.0
        valid &= (np.abs(tx) <= hx) & (np.abs(ty) <= hy)
        return theta, Tc, kind, a1, a2, valid, qx, qy, live, tx, ty

    def choose(self, x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, obody,
               kick_rate, body_goal, ball_goal, accel_frac) -> tuple:
        """For B states (each argument (B,)): the first command (kind, arg1, arg2) of the
        chosen course or hold, whether there was any course or hold (a ball out of reach
        has only the no-kick courses that meet it), whether it is safe, its T and margin
        (cycles), each (B,). ``kick_rate`` 0 (the ball not kickable) rules out the kicks."""
        sp, pt, prm = self.sp, self.pt, self.params
        B = np.shape(x)[0]
        col = (slice(None), None)                                   # (B, 1)
        x, y, vx, vy, body = (np.asarray(a, float)[col] for a in (x, y, vx, vy, body))
        bx, by, bvx, bvy = (np.asarray(a, float)[col] for a in (bx, by, bvx, bvy))
        ox, oy, ovx, ovy, obody = (np.asarray(a, float)[col] for a in (ox, oy, ovx, ovy, obody))
        rate = np.asarray(kick_rate, float)[col]
        effort = np.broadcast_to(np.asarray(effort, float), (B,))[col]
        goal = np.asarray(ball_goal, float)[col]
        fams = [self._family(x, y, vx, vy, body, effort, bx, by, bvx, bvy, rate, goal, k)
                for k in (True, False)]
        theta, Tc, kind, a1, a2, valid, qx, qy, live, tx, ty = (
            np.concatenate(parts, axis=1) for parts in zip(*fams))
        self.last = (theta, Tc, kind, a1, a2, valid)   # for inspection
        tt = self.t[None, None, :]
        dcyc = self.defender_cycles(qx, qy, ox[..., None], oy[..., None], ovx[..., None],
                                    ovy[..., None], obody[..., None], tt)
        at = live if prm.check_path else (tt == Tc[..., None])
        slack = np.where(at, dcyc - tt, 99).min(axis=-1)            # (B, K)
        safe = valid & (slack >= prm.min_margin)
        # --- the plan's cost of each course
        derr = _wrap(theta - np.asarray(body_goal, float)[col]) / prm.dir_tolerance
        cspeed = np.sqrt((tx - x) ** 2 + (ty - y) ** 2) / Tc
        vmax = float(pt.player_speed_max)
        want = np.asarray(accel_frac, float)[col] * vmax
        short = np.maximum(prm.margin_goal - slack, 0)
        cost = (derr * derr + prm.w_speed * ((cspeed - want) / vmax) ** 2
                + prm.w_margin * short * short)
        plan_cost = cost
        cost = np.where(safe, cost, np.inf)
        self.last = self.last + (slack, cost)
        best = cost.argmin(axis=1)
        rows = np.arange(B)
        has_safe = np.isfinite(cost[rows, best])
        # no safe course: hold the ball; no hold either: the valid course of most slack
        h_power, h_dir, h_ok, h_margin = self._hold(x, y, vx, vy, body, bx, by, bvx, bvy,
                                                    ox, oy, ovx, ovy, obody, rate)
        # (among equal slack the plan's choice: 1e-3 keeps the slack first)
        fb = np.where(valid, slack - 1e-3 * np.minimum(plan_cost, 100.0), -np.inf)
        fbest = fb.argmax(axis=1)
        use_hold = ~has_safe & h_ok
        pick = np.where(has_safe, best, fbest)
        out_kind = np.where(use_hold, KIND_KICK, kind[rows, pick])
        out_a1 = np.where(use_hold, h_power, a1[rows, pick])
        out_a2 = np.where(use_hold, h_dir, a2[rows, pick])
        cycles = np.where(use_hold, 1, Tc[rows, pick])
        margin = np.where(use_hold, h_margin, slack[rows, pick])
        usable = has_safe | use_hold | np.isfinite(fb[rows, fbest])
        return out_kind, out_a1, out_a2, usable, has_safe, cycles, margin

    def _hold(self, x, y, vx, vy, body, bx, by, bvx, bvy, ox, oy, ovx, ovy, obody, rate):
        """Hold kicks (B,): power, direction, whether one exists, the defender's slack."""
        sp, pt, prm = self.sp, self.pt, self.params
        nx, ny = x + vx, y + vy                                     # (B, 1) next position
        phi = self.hold_dirs[None, :]                               # (1, H) field angles
        tx, ty = nx + prm.hold_distance * np.cos(phi), ny + prm.hold_distance * np.sin(phi)
        v1x, v1y = tx - bx, ty - by                                 # reach it in one cycle
        ax_, ay_ = v1x - bvx, v1y - bvy
        acc = np.sqrt(ax_ * ax_ + ay_ * ay_)
        power = acc / np.maximum(rate, 1e-9)
        ok = (power <= sp.maxpower) & (acc <= sp.ball_accel_max)
        # the ball must not pass through the body on its way: its straight segment from the
        # ball to the target stays off the player's next position
        sx, sy = tx - bx, ty - by
        L2 = np.maximum(sx * sx + sy * sy, 1e-12)
        u = np.clip(((nx - bx) * sx + (ny - by) * sy) / L2, 0.0, 1.0)
        cx, cy = bx + u * sx - nx, by + u * sy - ny
        ok &= np.sqrt(cx * cx + cy * cy) >= pt.player_size + sp.ball_size + 0.05
        hx, hy = sp.pitch_half_length - 0.5, sp.pitch_half_width - 0.5
        ok &= (np.abs(tx) <= hx) & (np.abs(ty) <= hy)
        # the defender at the next cycle: the distance from its reach (metres, not cycles)
        f = self.def_sum[2]
        ix, iy = ox + ovx * f, oy + ovy * f
        room = np.sqrt((tx - ix) ** 2 + (ty - iy) ** 2) - self.reach - self.def_reach[1]
        d1 = self.defender_cycles(tx, ty, ox, oy, ovx, ovy, obody, 1)
        score = np.where(ok, room, -np.inf)
        best = score.argmax(axis=1)
        rows = np.arange(len(best))
        h_ok = np.isfinite(score[rows, best]) & (d1[rows, best] >= 1 + prm.min_margin)
        h_power = power[rows, best]
        h_dir = _wrap(np.arctan2(ay_[rows, best], ax_[rows, best]) - body[:, 0])
        return h_power, h_dir, h_ok, d1[rows, best] - 1
