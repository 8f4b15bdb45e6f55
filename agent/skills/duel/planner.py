"""`DuelPlanner`: the duel executor's tables for one player type and server, and its choice
among courses and holds (`choose`)."""
from __future__ import annotations

import math

import numpy as np

from agent import physics
from agent.params import PlayerType, ServerParams
from agent.physics import KIND_KICK
from agent.skills.duel.counter import _counter_tables, _TackleCounter
from agent.skills.duel.courses import _CourseGeneration, _evenly
from agent.skills.duel.hold import _Holds
from agent.skills.duel.params import DuelParams
from agent.skills.duel.reach import _Defender, _DefenderReach
from agent.skills.duel.rollout import CandidatePaths, _ChaserRollout
from agent.skills.intercept import reach_table


class DuelPlanner(_DefenderReach, _CourseGeneration, _Holds, _TackleCounter, _ChaserRollout):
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
        reach = (sp.tackle_dist * 0.5 ** (1.0 / sp.tackle_exponent)
                 if prm.defender_reach is None else prm.defender_reach)
        self.reach = float(reach)
        # the tackle area's half width at the same probability (the reach's superellipse)
        self.tackle_width = float(sp.tackle_width * (reach / sp.tackle_dist))
        # the area's length ahead of the defender by the ball's side offset (before the
        # safety buffer), on a 1 mm grid, each bin's length at its far side (never longer)
        side = np.arange(1, int((self.tackle_width + prm.safety_buffer) * 1000.0) + 3) / 1000.0
        w = np.clip((side - prm.safety_buffer) / self.tackle_width, 0.0, 1.0) ** sp.tackle_exponent
        self.area_length = self.reach * (1.0 - w) ** (1.0 / sp.tackle_exponent)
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
        # the courses' directions (D,): offsets from the body, dash rate, whether they kick
        self.course_offsets = np.concatenate([self.kick_offsets, self.side])
        self.course_rate = np.concatenate([np.ones(len(self.kick_offsets)), self.side_rate])
        self.course_kick = np.arange(len(self.course_offsets)) < len(self.kick_offsets)
        self.turn_left = np.abs(self.kick_offsets) - math.radians(1.0)   # to turn, less 1 deg
        self.t_int = t                                                     # (T,) 1 .. t_max
        _counter_tables(self)
        self._rollout_tables()

    # ------------------------------------------------------------------ defender

    def _fallback_survival(self, paths, rows_fb, bx, by, bvx, bvy, defender: "_Defender",
                           B: int, K: int) -> np.ndarray:
        """`tackle_survival` (B, K), to 0.01, of the candidate courses of the states
        ``rows_fb`` (B,) (0 elsewhere: the other states' choice does not use it)."""
        out = np.zeros(B * K)
        b = paths.index // K
        sel = np.flatnonzero(rows_fb[b])
        if sel.size:
            rows = b[sel]                    # (one state's defender floats stand for any rows)
            ball = (np.asarray(v, float).reshape(-1)[rows] for v in (bx, by, bvx, bvy))
            part = CandidatePaths(*(a[sel] for a in paths))
            out[part.index] = np.round(self.tackle_survival(part, *ball, defender.take(rows)), 2)
        return out.reshape(B, K)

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
        # no safe course: a hold waits for the defender, only while it closes in on the ball
        # (else the fallback's course goes on: a hold against a defender that waits never
        # ends); decided first, so that the fallback is not rolled out where a hold keeps it
        dx, dy = np.asarray(bx, float) - defender.x, np.asarray(by, float) - defender.y
        closing = (defender.vx * dx + defender.vy * dy) > \
            self.params.hold_closing * np.sqrt(dx * dx + dy * dy)
        h = np.flatnonzero(~has_safe & closing)
        held = np.zeros(B, bool)
        if h.size:
            col = lambda v: np.asarray(v, float)[h, None]           # noqa: E731
            power, direction, ok, h_slack = self._hold(
                *map(col, (x, y, vx, vy, body, bx, by, bvx, bvy, kick_rate)),
                defender.take(h))
            h = h[ok]
            held[h] = True
        # else the valid course of the best score: 100 x the chance that the chaser's rule
        # neither tackles nor kicks it (`rollout`, to 0.01), plus its slack (cycles), less
        # fallback_plan_w x the plan's cost of it (2: a course the plan wants can cost a few
        # points of survival; at 1e-3, the plan only broke ties of slack)
        fb = np.where(valid, slack - self.params.fallback_plan_w * np.minimum(cost, 100.0),
                      -np.inf)
        fallback = ~has_safe & ~held
        if self.params.rollout and c.paths is not None and fallback.any():
            fb = fb + 100.0 * self._fallback_survival(c.paths, fallback, bx, by, bvx, bvy,
                                                      defender, B, D * N)
        pick = np.where(has_safe, best, fb.argmax(axis=1))
        d, n = pick // N, pick % N
        kind, a1, a2 = self.first_command(c, np.asarray(body, float), rows, d, n)
        cycles, slack = c.cycles[rows, d, n], slack[rows, pick]
        usable = has_safe | np.isfinite(fb[rows, pick])
        if h.size:
            kind[h], a1[h], a2[h] = KIND_KICK, power[ok], direction[ok]
            cycles[h], slack[h], usable[h] = 1, h_slack[ok], True
        return kind, a1, a2, usable, has_safe, cycles, slack
