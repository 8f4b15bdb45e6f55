"""The ``chaser``'s rule: what the perfect-information reference defender
(`agent.defenders.chaser`, the UDP client) does each cycle, on plain numbers (`decide`) and, for
its movement, on arrays of many chasers (`ChaserRule`: the simulator's chaser,
`offline.sim_defender`, and the duel executor's model of the defender,
`agent.skills.duel.rollout`). Absolute field frame, metres, m/cycle, radians.

Each cycle the chaser

1. kicks the ball at full power towards its own attacking direction (+x for side l, -x for r)
   when the ball is within its kickable area;
2. else tackles when the ball is in its tackle area and the tackle's success probability
   ``1 - ((x/tackle_dist)^e + (|y|/tackle_width)^e)`` (x, y: the ball in its body frame, x > 0
   ahead; tackle_back_dist instead of tackle_dist for x <= 0, 0 by default: no back tackle;
   e = tackle_exponent, 6) is at least ``tackle_threshold`` (0.5), towards its attacking
   direction as far as the body allows (within 90 deg of the body, where the v12+ tackle keeps at
   least half its power);
3. else goes for the earliest point of the ball's free path (ball_decay) it can reach: at cycle k
   its own drift plus the full-power dash reach from rest (`agent.skills.intercept.reach_table`)
   over k cycles, one fewer when the point is more than ``turn_threshold`` (25 deg) off its body
   (a turn cycle first), must bring the ball within its kickable area; it turns towards that
   point, or dashes at full power towards it with the v19 dash direction
   (`agent.skills.intercept.go_to`'s rule, `go_to_one`, aimed for its drift).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from agent.commands import Command, Dash, Kick, Tackle, Turn
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics import KIND_DASH, KIND_TURN
from agent.skills.intercept import reach_table

_PI, _TWO_PI = math.pi, 2.0 * math.pi


@dataclass(frozen=True)
class ChaserParams:
    """The chaser's knobs: radians, probabilities, cycles."""

    turn_threshold: float = math.radians(25)   # turn first when the point is further off the body
    tackle_threshold: float = 0.5              # tackle when at least this likely to succeed
    horizon: int = 50                          # cycles of the ball's path searched
    kick_power: float = 100.0
    dash_power: float = 100.0


class ChaserState(NamedTuple):
    """What the chaser decides on, absolute field frame: own position (m), velocity
    (m/cycle), body (rad), the ball's position and velocity, and its attacking direction (rad:
    0 attacks +x, pi attacks -x)."""

    pos: tuple[float, float]
    vel: tuple[float, float]
    body: float
    ball_pos: tuple[float, float]
    ball_vel: tuple[float, float]
    attack: float = 0.0


def _norm(a: float) -> float:
    """An angle into [-pi, pi]."""
    a = math.fmod(a, _TWO_PI)
    if a > _PI:
        a -= _TWO_PI
    elif a < -_PI:
        a += _TWO_PI
    return a


def tackle_probability(rx: float, ry: float, sp: ServerParams = DEFAULT_SERVER_PARAMS) -> float:
    """Success probability of a (non-foul) tackle with the ball at (rx, ry) in the tackler's
    body frame (x > 0 ahead): 1 - ((|rx|/d)^e + (|ry|/tackle_width)^e), d = tackle_dist for
    rx > 0, tackle_back_dist otherwise (no chance when d <= 1e-5), e = tackle_exponent; 0 when
    that is negative (``Player::tackle``; `agent.physics.tackle_probability` on arrays)."""
    d = sp.tackle_dist if rx > 0.0 else sp.tackle_back_dist
    if abs(d) <= 1.0e-5:
        return 0.0
    e = sp.tackle_exponent
    fail = (abs(rx) / d) ** e + (abs(ry) / sp.tackle_width) ** e
    return 1.0 - fail if fail < 1.0 else 0.0


def ball_in_body_frame(s: ChaserState) -> tuple[float, float]:
    """The ball relative to the chaser, rotated into its body frame (x ahead, y to its left
    in the server's sense)."""
    dx, dy = s.ball_pos[0] - s.pos[0], s.ball_pos[1] - s.pos[1]
    c, n = math.cos(s.body), math.sin(s.body)
    return dx * c + dy * n, -dx * n + dy * c


class Intercept(NamedTuple):
    """The chosen point: cycle ``k`` (1..horizon; horizon when none is reachable), the ball's
    position then, where to aim the dash now (the point less the chaser's own drift, from its
    position) and whether a turn comes first."""

    k: int
    point: tuple[float, float]
    aim: tuple[float, float]
    turn_first: bool
    reachable: bool


def intercept_point(s: ChaserState, pt: PlayerType = DEFAULT_PLAYER_TYPE,
                    sp: ServerParams = DEFAULT_SERVER_PARAMS,
                    params: ChaserParams = ChaserParams()) -> Intercept:
    """The earliest cycle k at which the chaser can have the ball of its free path within its
    kickable area: |ball_k - drift_k| <= reach[k - turn] + kickable area, with drift_k its own
    position after k cycles without a command, reach from `reach_table` (full power from rest;
    superposes exactly on the drift below the speed cap) and turn = 1 when the direction of
    ball_k - drift_k is more than ``turn_threshold`` off the body."""
    H = params.horizon
    reach = reach_table(pt, H, sp=sp)
    area = pt.player_size + pt.kickable_margin + sp.ball_size
    bd, pd = sp.ball_decay, pt.player_decay
    bx, by = s.ball_pos
    bvx, bvy = s.ball_vel
    x0, y0 = s.pos
    px, py = x0, y0
    vx, vy = s.vel
    thr = params.turn_threshold
    dx = dy = 0.0
    turn = False
    for k in range(1, H + 1):
        bx += bvx
        by += bvy
        bvx *= bd
        bvy *= bd
        px += vx
        py += vy
        vx *= pd
        vy *= pd
        dx, dy = bx - px, by - py
        dist = math.hypot(dx, dy)
        turn = dist > area and abs(_norm(math.atan2(dy, dx) - s.body)) > thr
        if dist <= reach[k - 1 if turn else k] + area:
            return Intercept(k, (bx, by), (x0 + dx, y0 + dy), turn, True)
    return Intercept(H, (bx, by), (x0 + dx, y0 + dy), turn, False)


def decide(s: ChaserState, pt: PlayerType = DEFAULT_PLAYER_TYPE,
           sp: ServerParams = DEFAULT_SERVER_PARAMS,
           params: ChaserParams = ChaserParams()) -> Command:
    """The chaser's body command for one cycle (see the module docstring)."""
    dx, dy = s.ball_pos[0] - s.pos[0], s.ball_pos[1] - s.pos[1]
    area = pt.player_size + pt.kickable_margin + sp.ball_size
    if dx * dx + dy * dy <= area * area:
        return Kick(params.kick_power, _norm(s.attack - s.body))
    rx, ry = ball_in_body_frame(s)
    if tackle_probability(rx, ry, sp) >= params.tackle_threshold:
        return Tackle(max(-0.5 * _PI, min(0.5 * _PI, _norm(s.attack - s.body))))
    ic = intercept_point(s, pt, sp, params)
    return go_to_one(s.pos, s.vel, s.body, ic.aim, pt, params.turn_threshold, params.dash_power)


def go_to_one(pos, vel, body: float, target, pt: PlayerType = DEFAULT_PLAYER_TYPE,
              turn_threshold: float = math.radians(25), power: float = 100.0) -> Command:
    """`agent.skills.intercept.go_to` (arrive 0) for one player on floats (the same rule, a
    tenth of its time): turn when the target is more than ``turn_threshold`` off the body (the
    moment corrected for the turn inertia at the current speed), else dash at ``power`` towards
    it (v19 dash direction); Dash(0) on the target."""
    rx, ry = target[0] - pos[0], target[1] - pos[1]
    if rx == 0.0 and ry == 0.0:
        return Dash(0.0)
    ang = _norm(math.atan2(ry, rx) - body)
    if abs(ang) > turn_threshold:
        return Turn(ang * (1.0 + pt.inertia_moment * math.hypot(vel[0], vel[1])))
    return Dash(power, ang)


class ChaserRule:
    """Step 3 of the rule (the movement) for B chasers at once, on (B,) arrays: the tables of
    one player type, server and `ChaserParams`, computed once. `go` is `intercept_point` then
    `go_to_one` for each chaser (tested equal to `decide`), its tests on squared distances and
    the cosine of the turn threshold (no square roots or arc tangents over the horizon)."""

    def __init__(self, pt: PlayerType = DEFAULT_PLAYER_TYPE,
                 sp: ServerParams = DEFAULT_SERVER_PARAMS,
                 params: ChaserParams = ChaserParams()) -> None:
        self.pt, self.sp, self.params = pt, sp, params
        H = params.horizon
        reach = reach_table(pt, H, sp=sp)                                     # (H+1,)
        self.area = pt.player_size + pt.kickable_margin + sp.ball_size
        k = np.arange(1, H + 1, dtype=float)[:, None]                         # (H, 1)
        self.ball_sum = (1.0 - sp.ball_decay ** k) / (1.0 - sp.ball_decay)
        self.drift_sum = (1.0 - pt.player_decay ** k) / (1.0 - pt.player_decay)
        # the squared reach at cycle k plus the kickable area: straight (k dashes) and after a
        # turn cycle (k - 1 dashes), (H, 1)
        self.reach2 = ((reach[1:] + self.area) ** 2)[:, None]
        self.reach2_turn = ((reach[:-1] + self.area) ** 2)[:, None]
        self.cos_turn = math.cos(params.turn_threshold)

    def go(self, x, y, vx, vy, body, bx, by, bvx, bvy) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The movement command (kind, arg1, arg2 as in `agent.physics`: a turn's moment, or a
        dash's power and direction relative to the body), each (B,), of chasers at (x, y) with
        velocity (vx, vy) and ``body``, towards a ball at (bx, by) moving (bvx, bvy), all (B,).
        The earliest point is searched over the first ``_WINDOW`` cycles, then over the whole
        horizon for the chasers that reach none there (the same points, less work)."""
        prm = self.params
        c, s = np.cos(body), np.sin(body)
        hit, rx, ry = self._aim(x, y, vx, vy, c, s, bx, by, bvx, bvy, min(_WINDOW, prm.horizon))
        if prm.horizon > _WINDOW and not hit.all():
            far = np.flatnonzero(~hit)
            _, rx[far], ry[far] = self._aim(*(v[far] for v in (x, y, vx, vy, c, s, bx, by, bvx, bvy)),
                                            prm.horizon)
        ang = (np.arctan2(ry, rx) - body + _PI) % _TWO_PI - _PI
        zero = (rx == 0.0) & (ry == 0.0)
        do_turn = (np.abs(ang) > prm.turn_threshold) & ~zero
        moment = ang * (1.0 + self.pt.inertia_moment * np.sqrt(vx * vx + vy * vy))
        kind = np.where(do_turn, KIND_TURN, KIND_DASH)
        a1 = np.where(do_turn, moment, np.where(zero, 0.0, prm.dash_power))
        a2 = np.where(do_turn | zero, 0.0, ang)
        return kind, a1, a2

    def _aim(self, x, y, vx, vy, c, s, bx, by, bvx, bvy, H: int) -> tuple:
        """(hit (B,), aim x, aim y): whether a point of the first H cycles is reachable, and
        the ball then less the chaser's drift (the last of the H when none is)."""
        dx = (bx + bvx * self.ball_sum[:H]) - (x + vx * self.drift_sum[:H])    # (H, B)
        dy = (by + bvy * self.ball_sum[:H]) - (y + vy * self.drift_sum[:H])
        d2 = dx * dx + dy * dy
        along = dx * c + dy * s
        # a turn first: beyond the kickable area and more than turn_threshold off the body
        # (cos(off) < cos(threshold), on squares: the sign of ``along`` decides the side)
        c2 = self.cos_turn * self.cos_turn * d2
        if self.cos_turn >= 0.0:
            off = (along < 0.0) | (along * along < c2)
        else:
            off = (along < 0.0) & (along * along > c2)
        turn = (d2 > self.area * self.area) & off
        can = d2 <= np.where(turn, self.reach2_turn[:H], self.reach2[:H])
        hit = can.any(axis=0)
        first = np.where(hit, can.argmax(axis=0), H - 1)
        cols = np.arange(dx.shape[1])
        return hit, dx[first, cols], dy[first, cols]


# the cycles of the ball's path searched first (`ChaserRule.go`): in a duel the chaser reaches
# the ball within them nearly always
_WINDOW = 16
