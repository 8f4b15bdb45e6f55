"""One simulation cycle after the commands (``Stadium::step`` from ``incMovableObjects`` on):
movement, collisions, stamina, for several players and the ball."""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics.collisions import _resolve_collisions
from agent.physics.movement import _inc
from agent.physics.stamina import _update_stamina
from agent.physics.state import (BallState, PlayerState, _Array, _ArrayLike, _new_ball,
                                 _new_player, _scalar_type, _vec, _xy)


def _own(a: _ArrayLike, shape: tuple[int, ...]) -> _Array:
    """``a`` with the batch shape: as is when it has it, else a broadcast copy."""
    a = np.asarray(a, dtype=float)
    return a if a.shape == shape else np.array(np.broadcast_to(a, shape))


def _common_shape(players, ptypes, ball, paccs, bacc) -> tuple[int, ...] | None:
    """The batch shape when every state, acceleration and the ball already have it and the
    player types are scalar (no broadcasting needed), else None."""
    v = ball.pos.shape
    if ball.vel.shape != v or bacc.shape != v:
        return None
    b = v[:-1]
    for p, pt, a in zip(players, ptypes, paccs):
        if (a.shape != v or p.pos.shape != v or p.vel.shape != v or p.body.shape != b
                or p.stamina.shape != b or p.effort.shape != b or p.recovery.shape != b
                or p.capacity.shape != b or not _scalar_type(pt)):
            return None
    return b


def step_players(players: Sequence[PlayerState], ptypes: Sequence[PlayerType], ball: BallState,
                 player_accels: Sequence[_ArrayLike], ball_accel: _ArrayLike,
                 sp: ServerParams = DEFAULT_SERVER_PARAMS,
                 rng: np.random.Generator | None = None
                 ) -> tuple[list[PlayerState], BallState]:
    """One simulation cycle for several players (e.g. dribbler and defender) and the ball,
    after the commands (``Stadium::step`` from ``incMovableObjects`` on):

    for each object ``MPObject::_inc``: accel capped at player_accel_max / ball_accel_max,
    vel += accel, speed capped at player_speed_max (type) / ball_speed_max (only when
    accelerated), noise (player_rand / ball_rand; ``rng=None`` off), pos += vel, vel *= decay;
    then ``Stadium::collisions`` (play_on: overlapping ball-player and player-player pairs are
    pushed apart from their midpoint, repeated up to 10 times; every object that collided gets
    vel *= -0.1); then ``Player::updateStamina``.

    ``players`` carry the stamina *after* the commands (use ``dash_accel``'s stamina, or
    ``apply_commands``); ``player_accels[i]`` (..., 2) is the dash acceleration of player i,
    ``ball_accel`` (..., 2) the sum of kick/tackle accelerations. All batches broadcast to one
    shape, which the results have."""
    if len(players) != len(ptypes) or len(players) != len(player_accels):
        raise ValueError(f"step_players: {len(players)} players, {len(ptypes)} player types and "
                         f"{len(player_accels)} accelerations: need one of each per player")
    if len(players) == 0:
        raise ValueError("step_players: no players given")
    paccs = [_vec(f"player_accels[{i}]", a) for i, a in enumerate(player_accels)]
    bacc = _vec("ball_accel", ball_accel)
    shape = _common_shape(players, ptypes, ball, paccs, bacc)
    if shape is None:
        shapes = [ball.batch_shape, bacc.shape[:-1]]
        for p, pt, a in zip(players, ptypes, paccs):
            shapes += [p.batch_shape, a.shape[:-1], np.shape(pt.player_size),
                       np.shape(pt.player_decay)]
        try:
            shape = np.broadcast_shapes(*shapes)
        except ValueError as exc:
            raise ValueError(f"step_players: batch shapes do not broadcast: {exc}") from None

    def full(a: _Array) -> _Array:  # a read-only broadcast view; nothing is written in place
        return a if a.shape == shape else np.broadcast_to(a, shape)

    bx, by, bvx, bvy = _inc(full(ball.pos[..., 0]), full(ball.pos[..., 1]),
                            full(ball.vel[..., 0]), full(ball.vel[..., 1]), bacc[..., 0],
                            bacc[..., 1], sp.ball_accel_max, sp.ball_speed_max, sp.ball_rand,
                            sp.ball_decay, rng)
    moved = []
    for p, pt, a in zip(players, ptypes, paccs):
        moved.append(_inc(full(p.pos[..., 0]), full(p.pos[..., 1]), full(p.vel[..., 0]),
                          full(p.vel[..., 1]), a[..., 0], a[..., 1], sp.player_accel_max,
                          pt.player_speed_max, sp.player_rand, pt.player_decay, rng))
    bx, by, bvx, bvy, moved = _resolve_collisions(bx, by, bvx, bvy, moved, sp, ptypes, shape, rng)
    out = []
    for p, pt, (px, py, vx, vy) in zip(players, ptypes, moved):
        st, rec, eff, cap = _update_stamina(p.stamina, p.recovery, p.effort, p.capacity, sp, pt)
        out.append(_new_player(_xy(px, py), _xy(vx, vy), _own(p.body, shape), _own(st, shape),
                               _own(eff, shape), _own(rec, shape), _own(cap, shape)))
    return out, _new_ball(_xy(bx, by), _xy(bvx, bvy))


def step(player: PlayerState, ball: BallState, player_accel: _ArrayLike, ball_accel: _ArrayLike,
         sp: ServerParams = DEFAULT_SERVER_PARAMS, ptype: PlayerType = DEFAULT_PLAYER_TYPE,
         rng: np.random.Generator | None = None) -> tuple[PlayerState, BallState]:
    """``step_players`` for one player and the ball: returns (player, ball) one cycle later."""
    players, ball = step_players([player], [ptype], ball, [player_accel], ball_accel, sp, rng)
    return players[0], ball
