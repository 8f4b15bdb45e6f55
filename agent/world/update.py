"""The world model's time update: every estimate from one cycle to the next by the decay
model, our own motion from sense_body, and the own-command model (the kick, turn or move sent,
applied when the sense_body counters show it executed)."""
from __future__ import annotations

import logging
import math
from typing import Iterable, Sequence

from agent import physics
from agent.commands import Command, Dash, Kick, Move, Turn, TurnNeck
from agent.localize import wrap
from agent.params import PlayerType, ServerParams
from agent.physics.collisions import COLLISION_VEL, _collision_pos
from agent.physics.kick import (_kick_args, _kick_factor, _kick_max_rand, _kick_push,
                                _kick_terms)
from agent.protocol import messages as m
from agent.world.ball_filter import UNMODELLED_VEL_VAR, ball_rand_var, kick_noise_var
from agent.world.objects import CONF_DECAY, FORGET_CONFIDENCE
from agent.xp import FLOATS

log = logging.getLogger("agent.world")

#: (m^2 per axis) added to the ball's position variance by a collision with us: the push
#: from the midpoint is applied to estimates, not to the exact positions
COLLISION_POS_VAR = 0.05 ** 2


class TimeUpdateMixin:
    """``WorldModel``'s time update and own commands (its state: ``agent.world.model``)."""

    # ------------------------------------------------------------------ commands
    def note_commands(self, commands: Iterable[Command]) -> None:
        """The commands sent this cycle (their effect shows in the next sense_body's counters;
        an executed kick, turn or move is then applied to the estimates)."""
        self._sent[self.time] = [c for c in commands if isinstance(c, Command)]
        for t in [t for t in self._sent if t < self.time - 2]:
            del self._sent[t]

    # ------------------------------------------------------------------ time
    def _advance(self, t: int, sb: m.SenseBody | None) -> None:
        """Move every estimate from self.time to t (t > self.time): decay model, own motion
        from sense_body, and the executed own commands."""
        dt = t - self.time
        me = self.me
        sent = self._sent.get(self.time, ())
        prev = self.sense
        executed = _executed(sent, prev, sb) if sb is not None and dt == 1 else {}
        sp = self.server_params
        pt = self.player_type
        speed_then = math.hypot(me.vx, me.vy)
        ball = self.ball
        if ball is not None:
            bdec = self.ball_decay
            kick = executed.get("kick")
            vx, vy = ball.vx, ball.vy
            cov = self.ball_cov
            if kick is not None:
                ax, ay, max_rand = self._kick_accel(kick, sp, pt)
                vx, vy = vx + ax, vy + ay
                s = math.hypot(vx, vy)
                if s > sp.ball_speed_max:
                    vx, vy = vx * sp.ball_speed_max / s, vy * sp.ball_speed_max / s
                ball.vel_time = t
                cov.add_velocity_noise(kick_noise_var(max_rand))
            speed = math.hypot(vx, vy)
            for _ in range(dt):
                cov.add_velocity_noise(ball_rand_var(speed, float(sp.ball_rand))
                                       + UNMODELLED_VEL_VAR)
                cov.step(bdec)
                speed *= bdec
            g, dn = _decay_sum(bdec, dt)
            ball.x += vx * g
            ball.y += vy * g
            ball.vx, ball.vy = vx * dn, vy * dn
            ball.conf *= CONF_DECAY ** dt
            if self._kick_fault(sent, executed, sb, dt):
                ball.conf = 0.0     # it was not within our kickable area: not where we think
        pdec = float(sp.player_decay)
        g, dn = _decay_sum(pdec, dt)
        keep = []
        for p in self.players:
            p.x += p.vx * g
            p.y += p.vy * g
            p.vx *= dn
            p.vy *= dn
            p.conf *= CONF_DECAY ** dt
            if p.conf >= FORGET_CONFIDENCE:
                keep.append(p)
        self.players = keep
        turn = executed.get("turn")
        if turn is not None:
            me.body = wrap(me.body + float(physics.turn_angle(turn.moment, speed_then, sp, pt)))
        move = executed.get("move")
        if move is not None:
            me.x, me.y, me.vx, me.vy = float(move.x), float(move.y), 0.0, 0.0
            me.pos_err = 0.1
        elif sb is not None:
            face = me.body + sb.head_angle
            a = face + sb.speed_dir
            me.vx = sb.speed_amount * math.cos(a)
            me.vy = sb.speed_amount * math.sin(a)
            step = 1.0 / max(self.player_decay, 1e-6)
            if dt == 1 and sb.collisions:
                # the server scaled our velocity by COLLISION_VEL after the move: the move
                # itself was the velocity before that, undecayed
                step /= COLLISION_VEL
            me.x += me.vx * step * dt
            me.y += me.vy * step * dt
            if dt == 1 and "ball" in sb.collisions and ball is not None:
                self._ball_collided(sp, pt)
        else:
            me.x += me.vx * dt
            me.y += me.vy * dt
        me.pos_err = math.hypot(me.pos_err, 0.02 * dt) if me.pos_err < math.inf else math.inf
        self.time = t

    def _kick_fault(self, sent: Sequence[Command], executed: dict[str, Command],
                    sb: m.SenseBody | None, dt: int) -> bool:
        """True when last cycle's kick, sent in play_on, did not execute (its sense_body
        counter did not rise: rcssserver's ``Player::kick`` counts only a kick of a ball within
        the kickable area, a KICK_FAULT otherwise), while another command of the same
        datagram did: the server had it, so the ball was out of our reach where the estimate
        had it kickable (a tackle's push unseen, an estimate off)."""
        if dt != 1 or sb is None or self.play_mode != "play_on" or "kick" in executed:
            return False
        return any(isinstance(c, Kick) for c in sent) and bool(executed)

    def _ball_collided(self, sp: ServerParams, pt: PlayerType) -> None:
        """sense_body says we collided with the ball this cycle (``Stadium::collisions``):
        both were pushed apart from their midpoint to ball_size + player_size and the ball's
        velocity scaled by COLLISION_VEL, as `agent.physics` does it; applied to the predicted
        positions (our own move before the push from the sense_body velocity)."""
        me, ball = self.me, self.ball
        limit = sp.ball_size + pt.player_size
        bx, by, px, py = _collision_pos(ball.x, ball.y, me.x, me.y, 0.5 * limit, None, FLOATS)
        ball.x, ball.y, me.x, me.y = float(bx), float(by), float(px), float(py)
        ball.vx *= COLLISION_VEL
        ball.vy *= COLLISION_VEL
        self.ball_cov.scale_velocity(COLLISION_VEL)
        self.ball_cov.pp += COLLISION_POS_VAR
        ball.conf = max(ball.conf, CONF_DECAY)      # we know where it is: at our feet

    def _kick_accel(self, kick: Kick, sp: ServerParams,
                    pt: PlayerType) -> tuple[float, float, float]:
        """Our executed kick's noiseless ball acceleration (x, y, m/cycle^2, clipped to
        ball_accel_max) and its noise bound (``max_rand``, m/cycle), on the estimates."""
        me, ball = self.me, self.ball
        assert ball is not None
        # `physics.kick_accel` of one kick, its core (`_kick_xy` without noise) on floats: the
        # same values; the kick's geometry once for the push and the noise bound
        power, direction = _kick_args(float(kick.power), float(kick.direction), sp, FLOATS)
        ok, dir_diff, dist_ball = _kick_terms(ball.x - me.x, ball.y - me.y, me.body,
                                              pt.player_size, pt.kickable_margin, sp, FLOATS)
        ax, ay = _kick_push(power, direction, me.body, ok,
                            _kick_factor(dir_diff, dist_ball, pt.kickable_margin),
                            pt.kick_power_rate, FLOATS)
        ax, ay = float(ax), float(ay)
        s = math.hypot(ax, ay)
        if s > sp.ball_accel_max:
            ax, ay = ax * sp.ball_accel_max / s, ay * sp.ball_accel_max / s
        max_rand = _kick_max_rand(dir_diff, max(dist_ball, 0.0), ball.vx, ball.vy, power,
                                  pt.kick_rand, pt.kickable_margin, sp, FLOATS)
        return ax, ay, float(max_rand)

    def _on_sense_body(self, sb: m.SenseBody) -> None:
        if self.sense_time is not None and sb.time > self.sense_time + 1:
            n = sb.time - self.sense_time - 1
            self.missed_cycles += n
            log.warning("missed %d cycle(s) before %d (no sense_body)", n, sb.time)
        if sb.time > self.time:
            self._advance(sb.time, sb)
        else:  # the same cycle (time 0 before kick-off, an extra sense_body, see came first)
            me = self.me
            moved = _executed(self._sent.get(self.time, ()), self.sense, sb).get("move")
            if moved is not None:
                me.x, me.y, me.pos_err = float(moved.x), float(moved.y), 0.1
            face = me.body + sb.head_angle
            a = face + sb.speed_dir
            me.vx, me.vy = sb.speed_amount * math.cos(a), sb.speed_amount * math.sin(a)
        me = self.me
        me.neck = sb.head_angle
        me.stamina, me.effort, me.capacity = sb.stamina, sb.effort, sb.capacity
        me.view_quality, me.view_width = sb.view_quality, sb.view_width
        self.sense = sb
        self.sense_time = sb.time


def _decay_sum(decay: float, n: int) -> tuple[float, float]:
    """(1 + d + ... + d^(n-1), d^n): n cycles of ``pos += vel; vel *= d`` move pos by
    vel * the first and leave vel * the second."""
    dn = decay ** n
    return (float(n) if decay == 1.0 else (1.0 - dn) / (1.0 - decay)), dn



def _executed(sent: Sequence[Command], prev: m.SenseBody | None,
              now: m.SenseBody | None) -> dict[str, Command]:
    """The commands of ``sent`` whose sense_body counter rose from ``prev`` to ``now``."""
    if prev is None or now is None:
        return {}
    out: dict[str, Command] = {}
    for c in sent:
        if isinstance(c, Kick) and now.kick_count > prev.kick_count:
            out["kick"] = c
        elif isinstance(c, Turn) and now.turn_count > prev.turn_count:
            out["turn"] = c
        elif isinstance(c, Dash) and now.dash_count > prev.dash_count:
            out["dash"] = c
        elif isinstance(c, Move) and now.move_count > prev.move_count:
            out["move"] = c
        elif isinstance(c, TurnNeck) and now.turn_neck_count > prev.turn_neck_count:
            out["turn_neck"] = c
    return out
