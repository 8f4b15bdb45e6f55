"""The one-cycle prediction of a candidate with the rcssserver physics model (the cores of
`agent.physics`, combined as `agent.physics.apply_commands` combines them, noise off): each
command's effect (`_dash_effect`, `_turn_effect`, `_kick_effect`), the move of player and ball
(`_inc_player`, `_inc_ball`) and their collision (`_move`, `_velocity_after`); and the free
ball's later cycles (`_ball_cycle`). Floats or arrays (see `agent.skills.dribble.situation`);
field frame, metres, metres per cycle."""
from __future__ import annotations

from typing import TYPE_CHECKING

from agent import physics
from agent.params import PlayerType, ServerParams
from agent.skills.dribble.situation import _Situation

if TYPE_CHECKING:
    from agent.skills.dribble.constants import _TypeConstants


def _dash_effect(xp, s: _Situation, power, direction, sp: ServerParams, pt: PlayerType):
    """A dash's acceleration (x, y) (`physics.dash_accel`)."""
    ax, ay, _ = physics._dash(s.body, s.stamina, s.effort, power, direction, pt.extra_stamina,
                              pt.dash_power_rate, sp, xp)
    return ax, ay


def _turn_effect(xp, s: _Situation, moment, sp: ServerParams, pt: PlayerType):
    """The body direction after a turn (`physics.turn_angle`, noise off)."""
    return physics._turned_body(s.body, s.vx, s.vy, moment, pt.inertia_moment, sp, None, xp)


def _kick_effect(xp, s: _Situation, power, direction, sp: ServerParams, pt: PlayerType):
    """A kick's ball acceleration (x, y) (`physics.kick_accel`, noise off; the kick's geometry
    is the situation's, computed once)."""
    return physics._kick_push(*physics._kick_args(power, direction, sp, xp), s.body, s.can_kick,
                              s.kick_factor, pt.kick_power_rate, xp)


def _inc_ball(xp, s: _Situation, bax, bay, sp: ServerParams) -> tuple:
    """The ball moved one cycle with the acceleration (bax, bay) (``MPObject::_inc``, noise
    off): (x, y, vx, vy) before any collision."""
    return physics._inc(s.bx, s.by, s.bvx, s.bvy, bax, bay, sp.ball_accel_max,
                        sp.ball_speed_max, sp.ball_rand, sp.ball_decay, None, xp)


def _inc_player(xp, s: _Situation, pax, pay, sp: ServerParams, pt: PlayerType) -> tuple:
    """The dribbler moved one cycle with the dash acceleration (pax, pay)
    (``MPObject::_inc``, noise off): (x, y, vx, vy) before any collision."""
    return physics._inc(s.x, s.y, s.vx, s.vy, pax, pay, sp.player_accel_max,
                        pt.player_speed_max, sp.player_rand, pt.player_decay, None, xp)


def _move(xp, player: tuple, ball: tuple, sp: ServerParams, pt: PlayerType) -> tuple:
    """The end of the cycle (`physics.step`, noise off): the moved ``player`` (`_inc_player`)
    and ``ball`` (`_inc_ball`) with their collision resolved. Returns (player x, y, vx, vy,
    ball x, y, vx, vy). With arrays, all have the full (c, n) shape."""
    bx, by, bvx, bvy, px, py, vx, vy = physics._ball_player_collision(
        *ball, *player, sp.ball_size + pt.player_size, xp)
    return px, py, vx, vy, bx, by, bvx, bvy


def _velocity_after(xp, player: tuple, ball: tuple, sp: ServerParams, pt: PlayerType) -> tuple:
    """The player's velocity at the end of the cycle, as `_move` leaves it, without resolving
    the positions: times ``physics.COLLISION_VEL`` where it overlaps the ball."""
    hit = physics._overlap(ball[0], ball[1], player[0], player[1], sp.ball_size + pt.player_size)
    f = physics.COLLISION_VEL
    return xp.where(hit, player[2] * f, player[2]), xp.where(hit, player[3] * f, player[3])


def _ball_cycle(xp, ball: tuple, k: int, s: _Situation, tc: "_TypeConstants",
                sp: ServerParams) -> tuple:
    """The free ball from its next state ``ball`` (x, y, vx, vy), k of the K cycles after the
    next one: (x, y, out of the field, the obstacle's reach into it squared)."""
    bx, by, bvx, bvy = ball
    f = tc.ball_drift[k]
    okx, oky = s.obstacle_path[k]
    bkx, bky = bx + bvx * f, by + bvy * f
    dx, dy = bkx - okx, bky - oky
    intrude = xp.maximum(tc.obstacle_reach[k] - xp.sqrt(dx * dx + dy * dy), 0.0)
    out = (abs(bkx) > tc.half_length) | (abs(bky) > tc.half_width)
    return bkx, bky, out, intrude * intrude
