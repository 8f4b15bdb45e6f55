"""Dribble courses (`agent.skills.duel`): every kick-then-run and no-kick run of B states by
direction and dash count, checked cycle by cycle against the defender's reach, with the plan's
cost; and a course's first command. Field frame, metres, m/cycle, radians."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from agent.physics import KIND_DASH, KIND_KICK
from agent.skills.duel.rollout import CandidatePaths

if TYPE_CHECKING:
    from agent.skills.duel.reach import _Defender


class Courses(NamedTuple):
    """Every course of B states by direction (D) and dash count (N): running direction theta
    (B, D) (field frame), whether the direction's courses kick first (D,); length T (cycles),
    the kick's power and ball acceleration (x, y) (kicks only), whether it can be played (kick
    within limits, no collision, ball inside the field), the defender's slack (its cycles to
    the ball less t, the least over the course's cycles) and the plan cost, (B, D, N); the
    ``paths`` of the candidates checked cycle by cycle (None when there were none).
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
    paths: CandidatePaths | None = None


def _wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _evenly(n: int) -> np.ndarray:
    """n directions (radians) evenly spaced around the circle from 0, wrapped."""
    return _wrap(np.arange(n) * (2.0 * math.pi / n))


class _CourseGeneration:
    """`DuelPlanner`'s course methods (mixed in; they use its tables and `_DefenderReach`)."""

    def _turn_limits(self, speed) -> np.ndarray:
        """The turn (radians, (B, max_turns + 1)) the dribbler at ``speed`` (B, 1) completes
        within 1, 2, ... max_turns + 1 cycles (its speed decays while it turns)."""
        sp, pt = self.sp, self.pt
        if speed.shape[0] == 1:       # one state: the same operations on floats, no calls
            s, total, out = float(speed[0, 0]), 0.0, []
            for _ in range(self.params.max_turns + 1):
                total = total + sp.maxmoment / (1.0 + pt.inertia_moment * s)
                out.append(total)
                s = s * pt.player_decay
            return np.array([out])
        decay = np.full((speed.shape[0], self.params.max_turns), pt.player_decay)
        speeds = np.cumprod(np.concatenate([speed, decay], axis=1), axis=1)
        return np.cumsum(sp.maxmoment / (1.0 + pt.inertia_moment * speeds), axis=1)

    def _turn_cycles(self, limits: np.ndarray) -> np.ndarray:
        """Turn cycles (B, Dk) to face body + each kick direction, given `_turn_limits` (each
        row increasing): one per limit below the turn, one more than max_turns when beyond
        them all (a degree of error is left to the dash)."""
        left = self.turn_left
        if limits.shape[0] == 1:      # one state: the count of limits below, by bisection
            return ((left > 0.0) + np.searchsorted(limits[0], left))[None, :]
        n = np.zeros((limits.shape[0], len(left)), dtype=np.int64) + (left > 0.0)
        for r in range(limits.shape[1]):
            n += left > limits[:, r:r + 1]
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
        x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, obody, rate, \
            body_goal, ball_goal, accel_frac = np.array([
                x, y, vx, vy, body, effort, bx, by, bvx, bvy, ox, oy, ovx, ovy, obody,
                kick_rate, body_goal, ball_goal, accel_frac], float)[:, :, None]   # (B, 1) each
        B, N = x.shape[0], len(self.dashes)
        speed = np.sqrt(vx * vx + vy * vy)
        # directions (B, D) of both families and where their dashes begin (the side dashes
        # take -1 turn cycles: valid, their dashes begin at once)
        k_turn = self._turn_cycles(self._turn_limits(speed * pt.player_decay))
        Ds = len(self.side)
        k_turn = np.concatenate([k_turn, np.full((B, Ds), -1, np.int64)], axis=1)
        ok = k_turn <= prm.max_turns
        begin = 1 + np.minimum(k_turn, prm.max_turns)
        Dk, rate_d, kick = len(self.kick_offsets), self.course_rate, self.course_kick
        theta = body + self.course_offsets[None, :]                          # (B, D)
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
        ga = theta[..., :Dk, None] + ball_goal[..., None]
        tx = pTx.copy()
        ty = pTy.copy()
        tx[:, :Dk] += prm.trap_distance * np.cos(ga)
        ty[:, :Dk] += prm.trap_distance * np.sin(ga)
        v1x, v1y = (tx - bx[..., None]) / g, (ty - by[..., None]) / g
        v1x[:, Dk:], v1y[:, Dk:] = bvx[..., None], bvy[..., None]     # no kick: its own
        ax_, ay_ = v1x - bvx[..., None], v1y - bvy[..., None]
        acc = np.sqrt(ax_ * ax_ + ay_ * ay_)
        power = acc / np.maximum(rate[..., None], 1e-9)
        kick_ok = ((power <= sp.maxpower) & (acc <= sp.ball_accel_max) &
                   (v1x * v1x + v1y * v1y <= sp.ball_speed_max ** 2))
        # no kick: the ball's own path, met within the kickable area at T (the side slice)
        qTx = bx[..., None] + v1x[:, Dk:] * g[:, Dk:]
        qTy = by[..., None] + v1y[:, Dk:] * g[:, Dk:]
        near = (qTx - pTx[:, Dk:]) ** 2 + (qTy - pTy[:, Dk:]) ** 2 <= (
            pt.player_size + pt.kickable_margin + sp.ball_size - prm.control_margin) ** 2
        valid = ok[..., None] & kick_ok
        valid[:, Dk:] = ok[:, Dk:, None] & near
        tx[:, Dk:], ty[:, Dk:] = qTx, qTy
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
            m = (top + (np.arange(B) * K)[:, None]).reshape(-1)
            m = m[valid.reshape(-1)[m]]            # the valid ones among the cheapest
            valid = np.zeros((B, D, N), bool)      # valid again: those checked, not hit
        else:
            m = np.flatnonzero(valid)
        slack = np.full((B, D, N), -99, dtype=np.int64)
        paths = None
        if m.size:
            b, d = m // K, (m // N) % D
            n = m % N
            r = b if B > 1 else 0             # one state: its row (a view), broadcast
            run = self.run[begin[r, d], n] * eff_d[r, d][:, None]           # (M, T)
            px = (x[r] + vx[r] * self.self_sum) + ct[r, d][:, None] * run
            py = (y[r] + vy[r] * self.self_sum) + st[r, d][:, None] * run
            w1x, w1y = v1x.reshape(-1)[m][:, None], v1y.reshape(-1)[m][:, None]
            qx = bx[r] + w1x * self.ball_sum
            qy = by[r] + w1y * self.ball_sum
            T_m = Tc.reshape(-1)[m][:, None]
            gap2 = (qx - px) ** 2 + (qy - py) ** 2
            hit = ((self.t < T_m) & (gap2 < (pt.player_size + sp.ball_size + 0.05) ** 2)).any(axis=1)
            dcyc = self._cycles(qx, qy, self._at(defender, self.t_int, 2, rows=b))
            sl = np.where(self.t <= T_m, dcyc - self.t_int, 99).min(axis=1)
            slack.reshape(-1)[m] = np.where(hit, -99, sl)
            valid.reshape(-1)[m] = ~hit
            paths = (m, qx, qy, w1x, w1y, T_m)
        short = np.maximum(prm.margin_goal - slack, 0)
        cost = cost + prm.w_margin * short * short
        if paths is not None:
            paths = CandidatePaths(*paths)
        return Courses(theta, kick, Tc, power, ax_, ay_, valid, slack, cost, paths)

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
