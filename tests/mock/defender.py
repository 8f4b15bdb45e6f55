"""A scripted opponent for end-to-end dribble tests: it chases the ball and clears it.

Each cycle (from the true state, no perception): when the ball is kickable it kicks it at
``kick_power`` towards its own attacking direction (global 0 for the left side, pi for the
right); otherwise, with ``tackle``, it tackles when the tackle would succeed with probability
>= ``tackle_min_prob``; otherwise it turns towards where the ball will be next cycle when that
is more than ``turn_threshold`` off its body direction, and dashes at full power at it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from agent import physics
from .commands import Cmd
from .state import NO_KICK_MODES, Player, World
from .wire import RAD2DEG, normalize_angle


@dataclass
class ScriptedDefender:
    """The chase-and-clear policy (parameters: kick power 0..100, turn threshold radians)."""

    kick_power: float = 100.0
    tackle: bool = False
    tackle_min_prob: float = 0.8
    turn_threshold: float = math.radians(10.0)

    def decide(self, world: World, p: Player) -> list[Cmd]:
        """The commands ``p`` sends this cycle (at most one body command)."""
        if not p.enabled or p.tackling() or world.play_mode == "before_kick_off":
            return []
        b = world.ball
        sp, pt = world.sp, p.ptype
        me = physics.PlayerState.create((p.x, p.y), (p.vx, p.vy), p.body_c, sp=sp, ptype=pt)
        ball = physics.BallState.create((b.x, b.y), (b.vx, b.vy))
        attack = 0.0 if p.side == "l" else math.pi
        if world.play_mode not in NO_KICK_MODES and bool(physics.kickable(me, ball, sp, pt)):
            rel = normalize_angle(attack - p.body_c) * RAD2DEG
            return [Cmd("kick", (self.kick_power, rel))]
        if (self.tackle and world.play_mode not in NO_KICK_MODES
                and float(physics.tackle_probability(me, ball, sp)) >= self.tackle_min_prob):
            return [Cmd("tackle", (normalize_angle(attack - p.body_c) * RAD2DEG, False))]
        tx, ty = b.x + b.vx, b.y + b.vy  # the ball next cycle
        nx, ny = p.x + p.vx, p.y + p.vy  # where inertia takes the defender
        angle = normalize_angle(math.atan2(ty - ny, tx - nx) - p.body_c)
        if abs(angle) > self.turn_threshold:
            speed = math.hypot(p.vx, p.vy)
            moment = angle * (1.0 + float(pt.inertia_moment) * speed) * RAD2DEG
            return [Cmd("turn", (max(-180.0, min(180.0, moment)),))]
        return [Cmd("dash", (100.0, 0.0))]
