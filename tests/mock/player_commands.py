"""The mock's player commands (`Simulator`'s mixin): what ``(dash)``, ``(turn)``, ``(kick)``,
``(tackle)``, ``(move)``, ``(catch)``, ``(change_view)``, ``(change_focus)``, ``(pointto)`` and
``(attentionto)`` do to the world, with the acceptance rules of ``src/player.cpp`` (see
`tests.mock.sim`). The methods use the Simulator's ``world``, ``rng``, ``sp`` and helpers."""
from __future__ import annotations

import math

from agent import physics
from .state import MOVE_MODES, NO_KICK_MODES, Player
from .wire import bound, deg2rad, normalize_angle

#: After a kick in one of these set plays by the side that has it, play goes on
#: (what the real referee does; the mock runs without a referee unless ``auto_play_on``).
_SET_PLAYS = ("kick_off", "kick_in", "free_kick", "corner_kick", "goal_kick",
              "indirect_free_kick")


class _PlayerCommands:
    """`Simulator`'s player commands (mixed in)."""

    # ------------------------------------------------------------------ body commands
    def dash(self, p: Player, power: float, direction: float) -> None:
        """``(dash power dir)`` (dir degrees): both legs; the effect comes at the step."""
        if p.command_done:
            return
        self.dash_legs(p, (power, direction), (power, direction))

    def dash_legs(self, p: Player, left: tuple[float, float] | None,
                  right: tuple[float, float] | None) -> None:
        """``(dash (l P D) (r P D))``: each given leg dashes (``Player::dashLeftLeg``...)."""
        for leg, cmd in (("left", left), ("right", right)):
            if cmd is None:
                continue
            if getattr(p, f"leg_command_{leg}") is not None:
                continue
            setattr(p, f"dash_{leg}", cmd)
            setattr(p, f"leg_command_{leg}", "dash")
            p.dash_cycles = 1
            p.command_done = True

    def _legs_busy(self, p: Player, what: str) -> None:
        if p.leg_command_left is None:
            p.leg_command_left = what
        if p.leg_command_right is None:
            p.leg_command_right = what

    def turn(self, p: Player, moment: float) -> None:
        """``(turn moment)`` (degrees): the body turns at once (committed at the step)."""
        if p.command_done:
            return
        self._legs_busy(p, "turn")
        rng = self._motion_rng
        turn = float(physics.turn_angle(deg2rad(bound(-180.0, moment, 180.0)),
                                        math.hypot(p.vx, p.vy), self.world.sp, p.ptype, rng))
        p.body = normalize_angle(p.body_c + turn)
        p.turn_count += 1
        p.command_done = True

    def turn_neck(self, p: Player, moment: float) -> None:
        """``(turn_neck moment)`` (degrees): neck angle bounded to [-90, 90] deg."""
        if p.turn_neck_done:
            return
        p.neck = bound(deg2rad(-90.0), p.neck_c + deg2rad(bound(-180.0, moment, 180.0)),
                       deg2rad(90.0))
        p.turn_neck_count += 1
        p.turn_neck_done = True

    def kick(self, p: Player, power: float, direction: float) -> None:
        """``(kick power dir)`` (dir degrees): pushes the ball now if it is kickable."""
        if p.command_done:
            return
        p.command_done = True
        p.kick_cycles = 1
        self._legs_busy(p, "kick")
        w = self.world
        if w.play_mode in NO_KICK_MODES:
            return
        ball = self._bstate()
        me = self._pstate(p)
        if not bool(physics.kickable(me, ball, w.sp, p.ptype)):
            return
        accel = physics.kick_accel(me, ball, power, deg2rad(bound(-180.0, direction, 180.0)),
                                   w.sp, p.ptype, self._motion_rng)
        w.ball.ax += float(accel[0])
        w.ball.ay += float(accel[1])
        p.kick_count += 1
        self._kick_taken(p)

    def _kick_taken(self, p: Player) -> None:
        mode = self.world.play_mode
        if not self.auto_play_on:
            return
        for sp_name in _SET_PLAYS:
            if mode == f"{sp_name}_{p.side}":
                self.change_play_mode("play_on")
                return

    def tackle(self, p: Player, power_or_angle: float, foul: bool = False) -> None:
        """``(tackle dir [on])`` (v12+: the argument is a direction in degrees)."""
        if p.command_done:
            return
        self._legs_busy(p, "tackle")
        p.command_done = True
        p.tackle_cycles = self.world.sp.tackle_cycles
        p.tackle_count += 1
        w = self.world
        ball = self._bstate()
        me = self._pstate(p)
        if foul:
            foul = any(o.enabled and o.side != p.side
                       and bool(physics.kickable(self._pstate(o), ball, w.sp, o.ptype))
                       for o in w.players)
        prob = float(physics.tackle_probability(me, ball, w.sp, foul))
        if prob <= 0.0 or self.rng.random() >= prob:
            return
        if w.play_mode in NO_KICK_MODES:
            return
        if foul:
            p.tackle_cycles = 0
        accel = physics.tackle_accel(me, ball, deg2rad(bound(-180.0, power_or_angle, 180.0)),
                                     w.sp, p.ptype, self._motion_rng, foul)
        w.ball.ax += float(accel[0])
        w.ball.ay += float(accel[1])
        self._kick_taken(p)

    def move(self, p: Player, x: float, y: float) -> str | None:
        """``(move x y)`` in the player's own frame; returns a warning text or None."""
        if p.command_done:
            return None
        w = self.world
        if w.play_mode not in MOVE_MODES:
            return None
        warning = None
        if w.play_mode == "before_kick_off" and x >= -p.ptype.player_size:
            warning = "(warning moving_to_opponent_field)"
        p.x, p.y = x * p.sign, y * p.sign
        self._legs_busy(p, "move")
        p.command_done = True
        p.move_count += 1
        return warning

    def catch(self, p: Player, direction: float) -> None:
        """``(catch dir)``: takes the cycle's body command; only a goalie in play_on counts it
        (the catch itself is not modelled)."""
        if p.command_done:
            return
        p.command_done = True
        if not p.goalie or self.world.play_mode != "play_on":
            return
        p.catch_count += 1

    # ------------------------------------------------------------------ other commands
    def change_view(self, p: Player, width: str, quality: str | None) -> None:
        """``(change_view W [Q])``: only high quality in synch_see mode."""
        if quality == "low" and p.synch_see:
            return
        p.set_view_width(width)
        if quality is None:
            p.focus_dir = bound(-p.visible_angle * 0.5, p.focus_dir, p.visible_angle * 0.5)
        p.change_view_count += 1

    def change_focus(self, p: Player, dist: float, direction: float) -> None:
        """``(change_focus dist dir)`` (v18+): moves the focus point (dist 0..40 m)."""
        p.focus_dist = bound(0.0, p.focus_dist + dist, 40.0)
        p.focus_dir = bound(-p.visible_angle * 0.5,
                            normalize_angle(p.focus_dir + deg2rad(direction)),
                            p.visible_angle * 0.5)
        p.change_focus_count += 1

    def pointto(self, p: Player, on: bool, dist: float, head: float) -> None:
        """``(pointto dist dir)`` / ``(pointto off)``."""
        if on:
            p.arm.point_to(p.x, p.y, p.body_c + p.neck_c, dist, deg2rad(head))
        else:
            p.arm.stop()

    def attentionto(self, p: Player, on: bool, team_side: str | None, team_name: str | None,
                    unum: int) -> None:
        """``(attentionto our|opp|l|r|TEAM UNUM)`` / ``(attentionto off)``."""
        w = self.world
        if not on:
            p.attention = None
            p.attention_count += 1
            return
        if team_side == "our":
            side = p.side
        elif team_side == "opp":
            side = "r" if p.side == "l" else "l"
        elif team_side in ("l", "r"):
            side = team_side
        else:
            side = w.side_of(team_name or "")
            if side is None:
                return
        if not (w.team_l if side == "l" else w.team_r):
            return
        if side == p.side and unum == p.unum:
            return
        target = w.player(side, unum)
        if target is None:
            return
        p.attention = (side, unum)
        p.attention_count += 1
