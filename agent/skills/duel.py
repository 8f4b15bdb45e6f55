"""Dribble courses the defender cannot win: the opponent-aware half of the dribble executor.

While the defender threatens the ball, the plan still says where to go and how (its body
direction, acceleration and ball direction at the dribbler), but a one-cycle look-ahead cannot
tell a kick the defender will intercept from one it will not. Here, as in HELIOS base's
``ShortDribbleGenerator`` (helios-base ``src/player/planner/short_dribble_generator.cpp``), a
*course* is one of

- a kick now, then ``n_turn`` turns and ``n_dash`` full-power dashes along a direction theta,
  the kick sending the ball to where the dribbler will be after ``T = 1 + n_turn + n_dash``
  cycles, ``trap_distance`` off its body at the plan's ball direction;
- no kick: full-power dashes along the body or v19 side dashes (at the dash direction's
  power rate) that meet the ball on its own path within the kickable area (how a dribble
  keeps the ball between kicks).

A course is *safe* when at every cycle t = 1..T of the ball's path the defender needs more
than ``t + min_margin - 1`` cycles to have that ball in reach (`DuelPlanner.defender_cycles`):
from its inertia point at t (``PlayerObject::inertiaPoint``), the earlier of a kick (the ball
within its kickable area in any direction; turns only when it must move towards it) and a
tackle (the ball within ``defender_reach`` straight ahead: the tackle's p >= 0.5 distance,
tackle_dist * 0.5^(1/tackle_exponent) = 1.78 m by default, after facing it), turns taking
180 deg / (1 + inertia_moment * speed) a cycle at its decaying speed beyond
``defender_turn``, dashes from `reach_table`, ``safety_buffer`` taken off every distance, and
the cycles it is still frozen after a tackle (seen by its tackle marker) added.

Of the safe courses the cheapest against the plan is kept: (direction error / dir_tolerance)^2
+ w_speed * ((course speed - accel * speed_max) / speed_max)^2 + w_margin * (cycles of slack
short of margin_goal)^2. With none safe the dribbler *holds* the ball (librcsc
``Body_HoldBall``) while the defender closes in (``hold_closing``): a kick that leaves it
within its own kickable area next cycle, out of the defender's next-cycle reach, the one
farthest from it; otherwise, or with no hold, the valid course of the largest slack (the
plan's choice among equal slack).

Everything is vectorised over states (B,) x courses (K,) x path cycles (T,); `decide_batch`
and the single-state `decide` run the same arrays (B = 1). Field frame, metres, m/cycle,
radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from agent import physics
from agent.params import PlayerType, ServerParams
from agent.physics import KIND_DASH, KIND_KICK
from agent.skills.intercept import reach_table


@dataclass(frozen=True)
class DuelParams:
    """The duel executor's knobs (metres, cycles, radians)."""

    enabled: bool = True
    threat_cycles: int = 14        # duel mode while the defender can reach the ball within this
    directions: int = 16           # kick courses' directions, evenly spaced around the body
    dash_counts: tuple[int, ...] = (1, 2, 3, 5, 8)
    side_dashes: tuple[float, ...] = (0.0, -45.0, 45.0, -90.0, 90.0)   # deg, no-kick dashes
    max_turns: int = 2             # courses needing more turn cycles are not generated
    trap_distance: float = 0.55    # m ahead of the body where a kick course meets the ball
    control_margin: float = 0.15   # m inside the kickable area where a no-kick course ends
    defender_reach: float | None = None   # m; None: the tackle's p >= 0.5 distance
    defender_turn: float = math.radians(25)   # the defender turns first beyond this angle
    safety_buffer: float = 0.3     # m taken off the defender's distance (noise, its view)
    min_margin: int = 1            # safe: the defender needs at least t + min_margin cycles
    dir_tolerance: float = math.radians(30)
    w_speed: float = 0.5
    w_margin: float = 0.5          # per (cycle short of margin_goal)^2
    margin_goal: int = 4           # the defender's slack a course should leave (cycles)
    w_progress: float = 2.0        # per metre the ball advances along the plan's direction
    candidates: int = 24           # the cheapest valid courses of a state checked cycle by cycle
    hold_directions: int = 12
    hold_distance: float = 0.65    # m from the body centre where a hold kick leaves the ball
    hold_closing: float = 0.05     # m/cycle: hold only while the defender closes in this fast

    def __post_init__(self) -> None:
        if min(self.directions, self.hold_directions) < 1:
            raise ValueError("DuelParams.directions and hold_directions must be at least 1")
        if not self.dash_counts or min(self.dash_counts) < 1:
            raise ValueError("DuelParams.dash_counts must list dash counts >= 1")
        if self.threat_cycles < 1 or self.max_turns < 0:
            raise ValueError("DuelParams.threat_cycles must be >= 1 and max_turns >= 0")


class _Defender(NamedTuple):
    """The defender of B states for the reach tests (`DuelPlanner._defender`), (B,) each
    but the turn cosines (B, 3); ``frozen``: the cycles it cannot act yet (after a tackle)."""

    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    cos_lim: np.ndarray
    frozen: np.ndarray

    def take(self, rows) -> "_Defender":
        """The defender of the states ``rows``."""
        return _Defender(*(v[rows] for v in self))


class Courses(NamedTuple):
    """Every course of B states by direction (D) and dash count (N): running direction theta
    (B, D) (field frame), whether the direction's courses kick first (D,); length T (cycles),
    the kick's power and ball acceleration (x, y) (kicks only), whether it can be played (kick
    within limits, no collision, ball inside the field), the defender's slack (its cycles to
    the ball less t, the least over the course's cycles) and the plan cost, (B, D, N).
    `DuelPlanner.first_command` turns one into a command."""

    theta: np.ndarray
    kick: np.ndarray
    cycles: np.ndarray
    power: np.ndarray
    ax: np.ndarray
    ay: np.ndarray
    valid: np.ndarray
    slack: np.ndarray
    cost: np.ndarray


def _wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _evenly(n: int) -> np.ndarray:
    """n directions (radians) evenly spaced around the circle from 0, wrapped."""
    return _wrap(np.arange(n) * (2.0 * math.pi / n))


class DuelPlanner:
    """Course generation and the defender's reach for one player type and server (the
    tables that do not depend on the state are computed here, once)."""

    def __init__(self, params: DuelParams, sp: ServerParams, pt: PlayerType,
                 defender: PlayerType | None = None) -> None:
        prm, dt = params, (defender or pt)
        self.params, self.sp, self.pt, self.dt = params, sp, pt, dt
        self.dashes = np.asarray(sorted(set(prm.dash_counts)))               # (N,)
        self.t_max = 1 + prm.max_turns + int(self.dashes.max())
        self.horizon = max(self.t_max, prm.threat_cycles) + 2
        t = np.arange(1, self.t_max + 1)
        self.t = t.astype(float)                                             # (T,)
        self.ball_sum = (1.0 - sp.ball_decay ** self.t) / (1.0 - sp.ball_decay)
        self.self_sum = (1.0 - pt.player_decay ** self.t) / (1.0 - pt.player_decay)
        th = np.arange(self.horizon + 1, dtype=float)
        self.def_sum = (1.0 - dt.player_decay ** th) / (1.0 - dt.player_decay)
        self.def_reach = reach_table(dt, self.horizon + 2, sp=sp)
        # cycles to cover each whole centimetre up to the table's end (a distance d is
        # rounded down to the cm below, so the cycles never fall short by more than 1 cm)
        grid = np.arange(int(self.def_reach[-1] * 100.0) + 1) / 100.0
        self.dash_table = np.searchsorted(self.def_reach, grid)
        reach = (sp.tackle_dist * 0.5 ** (1.0 / sp.tackle_exponent)
                 if prm.defender_reach is None else prm.defender_reach)
        self.reach = float(reach)
        self.kick_area = float(dt.player_size + dt.kickable_margin + sp.ball_size)
        # the dribbler's run along theta from the first dash cycle ``begin`` (rows) for each
        # dash count (columns), cycle by cycle: (begins, N, T), and the course lengths
        self_reach = reach_table(pt, self.t_max, sp=sp)
        begins = np.arange(prm.max_turns + 2)[:, None, None]
        k = np.clip(t[None, None, :] - begins, 0, self.dashes[None, :, None])
        self.run = self_reach[k]
        self.lengths = np.minimum(begins[..., 0] + self.dashes[None, :], self.t_max)  # (begins, N)
        self.run_end = np.take_along_axis(self.run, (self.lengths - 1)[..., None], axis=-1)[..., 0]
        # directions: kicks all around; no kick: side dashes, then turns first
        self.kick_offsets = _evenly(prm.directions)
        self.side = np.radians(np.asarray(prm.side_dashes, float))
        self.side_rate = physics._dash_dir_rate(self.side, sp, np)
        self.hold_dirs = _evenly(prm.hold_directions)

    # ------------------------------------------------------------------ defender

    def _defender(self, ox, oy, ovx, ovy, obody, frozen=None) -> "_Defender":
        """What the reach tests need of the defender, from (B,) arrays: its position,
        velocity, body unit vector, the cosines (B, 3) beyond which it needs 1, 2 and 3
        turn cycles (180 deg / (1 + inertia_moment * speed) a cycle beyond defender_turn,
        its speed decaying while it turns) and ``frozen`` (B,), the cycles it cannot act yet
        after a tackle (None: 0; each of them adds a cycle to its reach, it drifts meanwhile)."""
        prm, sp, dt = self.params, self.sp, self.dt
        ox, oy, ovx, ovy, obody = (np.asarray(v, float).reshape(-1)
                                   for v in (ox, oy, ovx, ovy, obody))
        frozen = (np.zeros(ox.shape, np.int64) if frozen is None else
                  np.maximum(np.asarray(frozen).reshape(-1).astype(np.int64), 0))
        B = ox.shape[0]
        # its speed in the turn cycles 1, 2 (decaying), the turn limits before cycles 1-3
        speed = np.sqrt(ovx * ovx + ovy * ovy)[:, None] * np.array([1.0, dt.player_decay])
        step = sp.maxmoment / (1.0 + dt.inertia_moment * speed)                  # (B, 2)
        lim = np.cumsum(np.concatenate([np.full((B, 1), prm.defender_turn), step], axis=1), axis=1)
        cos_lim = np.where(lim < math.pi, np.cos(np.minimum(lim, math.pi)), -2.0)
        return _Defender(ox, oy, ovx, ovy, np.cos(obody), np.sin(obody), cos_lim, frozen)

    def _at(self, d: "_Defender", t, ndim: int, rows=None) -> tuple:
        """`_cycles`' terms of defender ``d`` (its ``rows``, or all) at the cycle(s) ``t``
        (an int, or an int array for a trailing cycle axis), shaped to broadcast against
        (rows, ...) points of ``ndim`` dimensions: its inertia point then, body unit vector
        and turn cosines."""
        if rows is not None:
            d = d.take(rows)
        f = self.def_sum[np.minimum(t, self.horizon)]
        shape = (len(d.x),) + (1,) * (ndim - 1)
        fx = np.reshape(f, (1,) * (ndim - 1) + (-1,)) if np.ndim(t) else f
        r = lambda v: v.reshape(shape)                               # noqa: E731
        return (r(d.x) + r(d.vx) * fx, r(d.y) + r(d.vy) * fx, r(d.ux), r(d.uy),
                d.cos_lim.reshape(shape + (3,)), r(d.frozen))

    def _cycles(self, qx, qy, d) -> np.ndarray:
        """The defender's cycles (int, shaped like qx) to have a ball at (qx, qy) in reach,
        ``d`` its `_at` terms: the earlier of a kick and a tackle (module docstring), plus
        the cycles it is still frozen."""
        ix, iy, ux, uy, cos_lim, frozen = d
        dx, dy = qx - ix, qy - iy
        dist = np.sqrt(dx * dx + dy * dy)
        c = (dx * ux + dy * uy) / np.maximum(dist, 1e-9)
        n_turn = (c[..., None] < cos_lim).sum(axis=-1)
        dist = dist - self.params.safety_buffer
        d_kick = dist - self.kick_area
        kick = np.where(d_kick > 0.0, n_turn, 0) + self._dash_cycles(d_kick)
        tackle = n_turn + self._dash_cycles(dist - self.reach)
        return np.minimum(kick, tackle) + frozen

    def _dash_cycles(self, dist):
        """The defender's dash cycles to cover ``dist`` metres (0 for dist <= 0): the first
        k with def_reach[k] >= dist, read from a table on a 1 cm grid (rounded up; beyond
        the table the horizon + 2)."""
        i = np.minimum(np.maximum(dist * 100.0, 0.0), len(self.dash_table) - 1).astype(np.int64)
        return self.dash_table[i]

    def defender_cycles(self, px, py, ox, oy, ovx, ovy, obody, t: int) -> np.ndarray:
        """Cycles (B,) the defender needs to have a ball at (px, py) (B,) in reach, the point
        taken at cycle ``t`` (its inertia point then)."""
        d = self._defender(ox, oy, ovx, ovy, obody)
        return self._cycles(np.asarray(px, float).reshape(-1), np.asarray(py, float).reshape(-1),
                            self._at(d, int(t), 1))

    def threat(self, bx, by, defender: "_Defender") -> np.ndarray:
        """(B,) whether the defender (`_defender`) can reach the ball's current spot (bx, by)
        (B,) within threat_cycles."""
        c = self._cycles(np.asarray(bx, float), np.asarray(by, float), self._at(defender, 1, 1))
        return c <= self.params.threat_cycles

    # ------------------------------------------------------------------ courses

    def _turn_limits(self, speed) -> list:
        """The turn the dribbler at ``speed`` (B, 1) completes within 1, 2, ... max_turns + 1
        cycles (radians, (B, 1) each; its speed decays while it turns)."""
        sp, pt = self.sp, self.pt
        out, total = [], 0.0
        for _ in range(self.params.max_turns + 1):
            total = total + sp.maxmoment / (1.0 + pt.inertia_moment * speed)
            out.append(total)
            speed = speed * pt.player_decay
        return out

    def _turn_cycles(self, offsets: np.ndarray, limits: list) -> np.ndarray:
        """Turn cycles (B, D) to face body + ``offsets`` (D,), given `_turn_limits`: one
        more than max_turns when beyond them (a degree of error is left to the dash)."""
        left = np.abs(offsets)[None, :] - math.radians(1.0)
        n = np.zeros((limits[0].shape[0], len(offsets)), dtype=np.int64) + (left > 0.0)
        for lim in limits:
            n += left > lim
        return n

    def courses(self, x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, obody,
                kick_rate, body_goal, ball_goal, accel_frac,
                defender: "_Defender | None" = None) -> Courses:
        """Every course of B states (each argument (B,); ``kick_rate`` 0 where the ball is
        not kickable, which rules out the kicks), with the defender's slack and plan cost
        (``defender``: `_defender` of the same states, when already made)."""
        sp, pt, prm = self.sp, self.pt, self.params
        if defender is None:
            defender = self._defender(ox, oy, ovx, ovy, obody)
        col = (slice(None), None)
        x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, obody, rate, \
            body_goal, ball_goal, accel_frac = (np.asarray(a, float)[col] for a in (
                x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, obody,
                kick_rate, body_goal, ball_goal, accel_frac))
        B, N = x.shape[0], len(self.dashes)
        speed = np.sqrt(vx * vx + vy * vy)
        # directions (B, D) of both families and where their dashes begin
        k_turn = self._turn_cycles(self.kick_offsets, self._turn_limits(speed * pt.player_decay))
        offs = np.concatenate([self.kick_offsets, self.side])
        Dk, Ds = len(self.kick_offsets), len(self.side)
        ok = np.concatenate([k_turn <= prm.max_turns, np.ones((B, Ds), bool)], axis=1)
        begin = np.concatenate([1 + np.minimum(k_turn, prm.max_turns),
                                np.zeros((B, Ds), np.int64)], axis=1)
        rate_d = np.concatenate([np.ones(Dk), self.side_rate])
        theta = body + offs[None, :]                                         # (B, D)
        D = theta.shape[1]
        # where each course ends (B, D, N)
        eff_d = rate_d[None, :] * effort                                     # (B, D)
        ct, st = np.cos(theta), np.sin(theta)
        Tc = self.lengths[begin]
        runT = self.run_end[begin] * eff_d[..., None]
        drift = self.self_sum[Tc - 1]
        pTx = x[..., None] + vx[..., None] * drift + ct[..., None] * runT
        pTy = y[..., None] + vy[..., None] * drift + st[..., None] * runT
        g = self.ball_sum[Tc - 1]
        # kicks: the trap point off the body at the plan's ball direction, the kick to it
        kick = np.zeros(D, bool)
        kick[:Dk] = True
        ga = theta[..., :Dk, None] + ball_goal[..., None]
        tx = pTx.copy()
        ty = pTy.copy()
        tx[:, :Dk] += prm.trap_distance * np.cos(ga)
        ty[:, :Dk] += prm.trap_distance * np.sin(ga)
        v1x = np.where(kick[:, None], (tx - bx[..., None]) / g, bvx[..., None])
        v1y = np.where(kick[:, None], (ty - by[..., None]) / g, bvy[..., None])
        ax_, ay_ = v1x - bvx[..., None], v1y - bvy[..., None]
        acc = np.sqrt(ax_ * ax_ + ay_ * ay_)
        power = acc / np.maximum(rate[..., None], 1e-9)
        kick_ok = ((power <= sp.maxpower) & (acc <= sp.ball_accel_max) &
                   (v1x * v1x + v1y * v1y <= sp.ball_speed_max ** 2))
        # no kick: the ball's own path, met within the kickable area at T
        qTx, qTy = bx[..., None] + v1x * g, by[..., None] + v1y * g
        near = (qTx - pTx) ** 2 + (qTy - pTy) ** 2 <= (
            pt.player_size + pt.kickable_margin + sp.ball_size - prm.control_margin) ** 2
        valid = ok[..., None] & np.where(kick[:, None], kick_ok, near)
        tx = np.where(kick[:, None], tx, qTx)
        ty = np.where(kick[:, None], ty, qTy)
        hx, hy = sp.pitch_half_length - 1.0, sp.pitch_half_width - 1.0
        valid &= (np.abs(tx) <= hx) & (np.abs(ty) <= hy)
        # the plan's cost before the defender's margin (B, D, N)
        derr = _wrap(theta - body_goal) / prm.dir_tolerance
        cspeed = np.sqrt((tx - x[..., None]) ** 2 + (ty - y[..., None]) ** 2) / Tc
        vmax = float(pt.player_speed_max)
        gx, gy = np.cos(body_goal)[..., None], np.sin(body_goal)[..., None]
        progress = (tx - bx[..., None]) * gx + (ty - by[..., None]) * gy
        cost = ((derr * derr)[..., None] +
                prm.w_speed * ((cspeed - accel_frac[..., None] * vmax) / vmax) ** 2 -
                prm.w_progress * progress)
        # cycle by cycle (M, T), only for each state's ``candidates`` cheapest valid courses
        # (the rest are dropped): the dribbler's run, the ball's path, no collision on the
        # way, the defender's slack
        K = D * N
        flat_cost = np.where(valid, cost, np.inf).reshape(B, K)
        if prm.candidates < K:
            top = np.argpartition(flat_cost, prm.candidates - 1, axis=1)[:, :prm.candidates]
            keep = np.zeros((B, K), bool)
            keep[np.arange(B)[:, None], top] = True
            valid &= keep.reshape(B, D, N)
        slack = np.full((B, D, N), -99, dtype=np.int64)
        m = np.flatnonzero(valid)
        if m.size:
            b, d = m // K, (m // N) % D
            n = m % N
            run = self.run[begin[b, d], n] * eff_d[b, d][:, None]           # (M, T)
            px = (x[b] + vx[b] * self.self_sum) + ct[b, d][:, None] * run
            py = (y[b] + vy[b] * self.self_sum) + st[b, d][:, None] * run
            w1x, w1y = v1x.reshape(-1)[m][:, None], v1y.reshape(-1)[m][:, None]
            qx = bx[b] + w1x * self.ball_sum
            qy = by[b] + w1y * self.ball_sum
            T_m = Tc.reshape(-1)[m][:, None]
            gap2 = (qx - px) ** 2 + (qy - py) ** 2
            hit = ((self.t < T_m) & (gap2 < (pt.player_size + sp.ball_size + 0.05) ** 2)).any(axis=1)
            t_int = np.arange(1, self.t_max + 1)
            dcyc = self._cycles(qx, qy, self._at(defender, t_int, 2, rows=b))
            sl = np.where(self.t <= T_m, dcyc - t_int, 99).min(axis=1)
            slack.reshape(-1)[m] = np.where(hit, -99, sl)
            valid.reshape(-1)[m] = ~hit
        short = np.maximum(prm.margin_goal - slack, 0)
        cost = cost + prm.w_margin * short * short
        return Courses(theta, kick, Tc, power, ax_, ay_, valid, slack, cost)

    def first_command(self, c: Courses, body, rows, d, n) -> tuple:
        """The first command (kind, arg1, arg2 as in `agent.physics`) of the courses
        (rows, d, n) of ``c``, ``body`` (rows,) the dribblers' body directions: the kick, or
        the full dash along the body or to its side."""
        k = c.kick[d]
        kind = np.where(k, KIND_KICK, KIND_DASH)
        a1 = np.where(k, np.minimum(c.power[rows, d, n], self.sp.maxpower), self.sp.maxpower)
        a2 = _wrap(np.where(k, np.arctan2(c.ay[rows, d, n], c.ax[rows, d, n]),
                            c.theta[rows, d]) - body)
        return kind, a1, a2

    def choose(self, x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, obody,
               kick_rate, body_goal, ball_goal, accel_frac,
               defender: "_Defender | None" = None) -> tuple:
        """For B states (each argument (B,)): the first command (kind, arg1, arg2) of the
        chosen course or hold, whether there was any course or hold to choose (a ball out of
        reach has only the no-kick courses that meet it), whether it is safe, its T and slack
        (cycles), each (B,). ``kick_rate`` 0 (the ball not kickable) rules out the kicks."""
        if defender is None:
            defender = self._defender(ox, oy, ovx, ovy, obody)
        c = self.courses(x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy,
                         obody, kick_rate, body_goal, ball_goal, accel_frac, defender)
        B, D, N = c.cost.shape
        rows = np.arange(B)
        valid, slack, cost = (a.reshape(B, D * N) for a in (c.valid, c.slack, c.cost))
        safe = valid & (slack >= self.params.min_margin)
        best = np.where(safe, cost, np.inf).argmin(axis=1)
        has_safe = safe[rows, best]
        # no safe course: the valid course of most slack (among equal slack the plan's
        # choice: 1e-3 keeps the slack first), unless a hold keeps the ball
        fb = np.where(valid, slack - 1e-3 * np.minimum(cost, 100.0), -np.inf)
        pick = np.where(has_safe, best, fb.argmax(axis=1))
        d, n = pick // N, pick % N
        kind, a1, a2 = self.first_command(c, np.asarray(body, float), rows, d, n)
        cycles, slack = c.cycles[rows, d, n], slack[rows, pick]
        usable = has_safe | np.isfinite(fb[rows, pick])
        # a hold waits for the defender: only while it closes in on the ball (else the
        # course of most slack goes on: a hold against a defender that waits never ends)
        dx, dy = np.asarray(bx, float) - defender.x, np.asarray(by, float) - defender.y
        closing = (defender.vx * dx + defender.vy * dy) > \
            self.params.hold_closing * np.sqrt(dx * dx + dy * dy)
        h = np.flatnonzero(~has_safe & closing)
        if h.size:
            col = lambda v: np.asarray(v, float)[h, None]           # noqa: E731
            power, direction, ok, h_slack = self._hold(
                *map(col, (x, y, vx, vy, body, bx, by, bvx, bvy, kick_rate)),
                defender.take(h))
            h = h[ok]
            kind[h], a1[h], a2[h] = KIND_KICK, power[ok], direction[ok]
            cycles[h], slack[h], usable[h] = 1, h_slack[ok], True
        return kind, a1, a2, usable, has_safe, cycles, slack

    def _kicks_to(self, tx, ty, nx, ny, bx, by, bvx, bvy, rate) -> tuple:
        """Kicks that put the ball on (tx, ty) (B, H) next cycle, the dribbler next at (nx, ny)
        (B, 1): ball acceleration (x, y), power and whether each can be played (within the
        power and acceleration limits, its straight way off the dribbler's next position, the
        target inside the field less 0.5 m), (B, H) each."""
        sp, pt = self.sp, self.pt
        ax_, ay_ = (tx - bx) - bvx, (ty - by) - bvy                 # there in one cycle
        acc = np.sqrt(ax_ * ax_ + ay_ * ay_)
        power = acc / np.maximum(rate, 1e-9)
        ok = (power <= sp.maxpower) & (acc <= sp.ball_accel_max)
        sx, sy = tx - bx, ty - by
        u = np.clip(((nx - bx) * sx + (ny - by) * sy) / np.maximum(sx * sx + sy * sy, 1e-12),
                    0.0, 1.0)
        cx, cy = bx + u * sx - nx, by + u * sy - ny
        ok &= cx * cx + cy * cy >= (pt.player_size + sp.ball_size + 0.05) ** 2
        ok &= (np.abs(tx) <= sp.pitch_half_length - 0.5) & (np.abs(ty) <= sp.pitch_half_width - 0.5)
        return ax_, ay_, power, ok

    def _hold(self, x, y, vx, vy, body, bx, by, bvx, bvy, rate, defender: "_Defender"):
        """Hold kicks, (B, 1) arrays in (``defender`` of the same B states): power,
        direction (relative to the body), whether one exists that the defender cannot reach
        next cycle, and its slack, each (B,)."""
        sp, pt, prm = self.sp, self.pt, self.params
        nx, ny = x + vx, y + vy                                     # the next position
        phi = self.hold_dirs[None, :]                               # (1, H) field angles
        tx, ty = nx + prm.hold_distance * np.cos(phi), ny + prm.hold_distance * np.sin(phi)
        ax_, ay_, power, ok = self._kicks_to(tx, ty, nx, ny, bx, by, bvx, bvy, rate)
        d = self._at(defender, 1, 2)
        d1 = self._cycles(tx, ty, d)                                # (B, H)
        ix, iy = d[0], d[1]
        room = np.sqrt((tx - ix) ** 2 + (ty - iy) ** 2)
        score = np.where(ok, room, -np.inf)
        best = score.argmax(axis=1)
        rows = np.arange(len(best))
        h_ok = ok[rows, best] & (d1[rows, best] >= 1 + prm.min_margin)
        h_dir = _wrap(np.arctan2(ay_[rows, best], ax_[rows, best]) - body[:, 0])
        return power[rows, best], h_dir, h_ok, d1[rows, best] - 1
