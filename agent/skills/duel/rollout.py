"""The defender's own rule played against the duel executor's candidate courses: how likely each
course keeps the ball from the chaser (`tackle_survival`), for `DuelPlanner.choose`'s fallback.

The reach test (`agent.skills.duel.reach`) asks whether *any* defender could reach a course's
ball; when every course fails it (no safe course: a defender as fast as the dribbler and
between it and the goal), the question that decides a duel is what *this* defender will do.
Against the chaser (`agent.defenders.chaser_rule`) that is known: each cycle it kicks a ball
within its kickable area, else tackles once the tackle would succeed with p >= 0.5, else runs
to the earliest reachable point of the ball's free path. Real traces show the duel is decided
there: in 300 real duels 88 of 220 first tackles came the cycle after our own fallback kick had
put the ball deep in its tackle area (p 0.77 on average), so the fallback of most slack, which
knows only the worst-case defender, mostly chose where the tackle would come, not how likely
it is to touch.

For each candidate course (its ball path cycle by cycle, from `DuelPlanner.courses`) the chaser
is played from its observed state (position, velocity, body; frozen cycles after its tackle)
with its own rule (`ChaserRule.go`, the server's dash (v19 direction, power rate, accel and
speed caps) and turn (inertia), noiseless, rested), cycle by cycle up to the course's end, and
the course scores the probability that no tackle touches the ball and the ball never gets
within its kickable area: 0 once the ball is within its kickable area, 1 - p at its first
tackle (p its success probability there; after it the chaser is frozen and the course goes on),
1 when neither happens by the course's end. Choices made here (the paper is silent, the
duel issue asks for them):

- t = 0 is the current cycle: the chaser moves on the ball as it is now (before our kick), its
  tackle of the current ball is the tackle counter's business (`agent.skills.duel.counter`);
  from t = 1 it sees the ball on the course's path;
- the dribbler follows the course open-loop and no collision is modelled;
- only the fallback uses it (a safe course is safe against any defender, the chaser included),
  and not where a hold kick keeps the ball (`DuelPlanner.choose` decides the holds first);
  survival is rounded to 0.01 so that courses equally likely to survive keep the fallback's
  own order (most slack, then the plan's cost).

Field frame, metres, m/cycle, radians.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from agent import physics
from agent.defenders.chaser_rule import ChaserParams, ChaserRule
from agent.physics import KIND_DASH, KIND_TURN
from agent.physics.dash import _dash
from agent.physics.movement import _inc

if TYPE_CHECKING:
    from agent.skills.duel.reach import _Defender


class CandidatePaths(NamedTuple):
    """The candidate courses checked cycle by cycle (`DuelPlanner.courses`): ``index`` (M,)
    flat indices into the (B, D, N) courses, the ball's path ``qx``, ``qy`` (M, T) at t = 1..T,
    its velocity after the course's first command ``vx``, ``vy`` (M, 1) and the course
    lengths ``cycles`` (M, 1)."""

    index: np.ndarray
    qx: np.ndarray
    qy: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    cycles: np.ndarray


class _ChaserRollout:
    """`DuelPlanner`'s rollout methods (mixed in; they use its ``sp``, ``dt``, ``kick_area``)."""

    def _rollout_tables(self) -> None:
        self.chaser_rule = ChaserRule(self.dt, self.sp, ChaserParams())

    def tackle_survival(self, paths: CandidatePaths, bx, by, bvx, bvy,
                        defender: "_Defender") -> np.ndarray:
        """For the M courses of ``paths``: the probability (M,) that the chaser, playing its
        rule from ``defender`` (`_Defender` of the courses' states: floats for one state, or
        (M,) arrays), neither touches the ball by a tackle nor has it within its kickable area
        by each course's end (module docstring); ``bx, by, bvx, bvy`` the ball now (floats, or
        (M,) arrays)."""
        sp, dt = self.sp, self.dt
        M, T = paths.qx.shape
        # the open courses (no kick or tackle yet, not ended), compacted as they close: the
        # chaser's state, its frozen cycles, the course's index, length and ball velocity
        # after the first command, one row each (one index operation compacts them all)
        state = np.empty((10, M))
        state[0], state[1], state[2], state[3] = defender.x, defender.y, defender.vx, defender.vy
        state[4] = np.arctan2(defender.uy, defender.ux)
        state[5], state[6] = defender.frozen, np.arange(M)
        state[7], state[8], state[9] = paths.cycles[:, 0], paths.vx[:, 0], paths.vy[:, 0]
        x, y, vx, vy, body, frozen, idx, cycles, pvx, pvy = state
        qx, qy = paths.qx, paths.qy
        ball_x, ball_y, ball_vx, ball_vy = (np.broadcast_to(np.asarray(v, float), (M,))
                                            for v in (bx, by, bvx, bvy))
        survive = np.ones(M)
        threshold = self.chaser_rule.params.tackle_threshold
        for t in range(T + 1):
            if t >= 1:
                ball_x, ball_y = qx[:, t - 1], qy[:, t - 1]
                decay = sp.ball_decay ** t
                ball_vx, ball_vy = pvx * decay, pvy * decay
                dx, dy = ball_x - x, ball_y - y
                kicked = dx * dx + dy * dy <= self.kick_area ** 2
                c, s = np.cos(body), np.sin(body)
                p = physics.tackle_probability_at(dx * c + dy * s, -dx * s + dy * c, sp)
                tackled = ~kicked & (p >= threshold) & (t >= frozen)
                closed = kicked | tackled
                if closed.any():
                    survive[idx[closed].astype(np.int64)] = np.where(kicked, 0.0, 1.0 - p)[closed]
                keep = ~closed & (cycles > t)
                if not keep.any():
                    break
                if not keep.all():
                    state = np.stack([x, y, vx, vy, body, frozen, idx, cycles, pvx, pvy])[:, keep]
                    x, y, vx, vy, body, frozen, idx, cycles, pvx, pvy = state
                    qx, qy, ball_x, ball_y = qx[keep], qy[keep], ball_x[keep], ball_y[keep]
                    ball_vx, ball_vy = ball_vx[keep], ball_vy[keep]
            acts = t >= frozen
            kind, a1, a2 = self.chaser_rule.go(x, y, vx, vy, body, ball_x, ball_y, ball_vx, ball_vy)
            turn = acts & (kind == KIND_TURN)
            dash = acts & (kind == KIND_DASH)
            body = np.where(turn, physics._turned_body(body, vx, vy, a1, dt.inertia_moment, sp),
                            body)
            ax, ay, _ = _dash(body, sp.stamina_max, dt.effort_max, np.where(dash, a1, 0.0),
                              np.where(dash, a2, 0.0), dt.extra_stamina, dt.dash_power_rate, sp)
            x, y, vx, vy = _inc(x, y, vx, vy, ax, ay, sp.player_accel_max, dt.player_speed_max,
                                0.0, dt.player_decay, None)
        return survive
