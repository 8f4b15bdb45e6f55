"""Body commands applied to a batch: one command per state (``kind`` and two arguments), each
computed only for the states that chose it (``Player::dash`` / ``turn`` / ``kick``)."""
from __future__ import annotations

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics.dash import _dash
from agent.physics.kick import _kick_args, _kick_xy
from agent.physics.state import (BallState, PlayerState, _Array, _ArrayLike, _new_player,
                                 _scalar_type)
from agent.physics.turn import _turned_body


#: Command kinds of ``apply_commands``.
KIND_NONE, KIND_DASH, KIND_TURN, KIND_KICK = 0, 1, 2, 3


class _Gather:
    """Pick the batch elements ``idx`` (flat indices into ``work``) of arrays that broadcast
    to ``work``, without materialising the broadcast (one flat index per source shape)."""

    def __init__(self, idx: _Array, work: tuple[int, ...]) -> None:
        self.coords = np.unravel_index(idx, work)
        self.ndim = len(work)
        self.flat: dict[tuple[int, ...], _Array] = {}

    def __call__(self, a: _ArrayLike) -> _Array:
        a = np.asarray(a, dtype=float)
        if a.ndim == 0:
            return a
        flat = self.flat.get(a.shape)
        if flat is None:
            own = self.coords[self.ndim - a.ndim:]
            own = tuple(c if n > 1 else 0 for c, n in zip(own, a.shape))
            flat = self.flat[a.shape] = np.ravel_multi_index(own, a.shape)
        return a.reshape(-1).take(flat)


class _Take:
    """`_Gather` for 1-D batches: the elements ``idx`` of (B,) arrays (scalars as they are)."""

    def __init__(self, idx: _Array) -> None:
        self.idx = idx

    def __call__(self, a: _ArrayLike) -> _Array:
        a = np.asarray(a, dtype=float)
        return a if a.ndim == 0 else a[self.idx]


def _one_batch_axis(player: PlayerState, ball: BallState, kind: _Array, arg1: _Array,
                    arg2: _Array, ptype: PlayerType) -> bool:
    """Whether every batch array has the one shape (B,) of ``kind`` (vectors (B, 2)), the
    arguments (B,) or scalars, and the player type is one scalar type: the common case (a
    simulator's B states), where no broadcasting is needed."""
    if kind.ndim != 1 or not _scalar_type(ptype):
        return False
    b, v = kind.shape, kind.shape + (2,)
    return (player.pos.shape == v and player.vel.shape == v and ball.pos.shape == v
            and ball.vel.shape == v and player.body.shape == b and player.stamina.shape == b
            and player.effort.shape == b and player.recovery.shape == b
            and player.capacity.shape == b and arg1.shape in (b, ()) and arg2.shape in (b, ()))


def _check_kind(kind: _Array) -> None:
    """The ``kind`` argument of ``apply_commands``: integers 0..3."""
    if not np.issubdtype(kind.dtype, np.integer):
        raise ValueError(f"apply_commands: kind must be integers 0..3, got dtype {kind.dtype}")
    if kind.size and (kind.min() < KIND_NONE or kind.max() > KIND_KICK):
        raise ValueError("apply_commands: kind must be 0 (none), 1 (dash), 2 (turn) or 3 (kick)")


def command_effects(player: PlayerState, ball: BallState, kind: _ArrayLike, arg1: _ArrayLike,
                    arg2: _ArrayLike, sp: ServerParams = DEFAULT_SERVER_PARAMS,
                    ptype: PlayerType = DEFAULT_PLAYER_TYPE,
                    rng: np.random.Generator | None = None
                    ) -> tuple[PlayerState, _Array, _Array]:
    """What one body command per state does before the cycle's movement, as the server
    applies it (``Player::dash`` / ``turn`` / ``kick``): the player after a turn (body) and a
    dash (stamina), its dash acceleration (..., 2) and the kick's ball acceleration (..., 2).
    ``kind``, ``arg1``, ``arg2`` as in `apply_commands` (which is this plus `step`); each
    command is computed only for the states that chose it."""
    kind = np.asarray(kind)
    arg1 = np.asarray(arg1, dtype=float)
    arg2 = np.asarray(arg2, dtype=float)
    _check_kind(kind)
    if _one_batch_axis(player, ball, kind, arg1, arg2, ptype):
        shape = kind.shape                  # (B,) everywhere: plain indexing gathers
    else:
        try:
            shape = np.broadcast_shapes(player.batch_shape, ball.batch_shape, kind.shape,
                                        arg1.shape, arg2.shape,
                                        *(np.shape(v) for v in vars(ptype).values()))
        except ValueError as exc:
            raise ValueError(f"command_effects: shapes do not broadcast: {exc}") from None
    work = shape if shape else (1,)
    kinds = np.broadcast_to(kind, work).reshape(-1)
    paccel = np.zeros(work + (2,))
    baccel = np.zeros(work + (2,))
    # C order: reshape(-1) below must be a view of these (a broadcast copy may not be C order)
    body = np.array(np.broadcast_to(player.body, work), dtype=float, order="C")
    stamina = np.array(np.broadcast_to(player.stamina, work), dtype=float, order="C")
    flat_pacc, flat_bacc = paccel.reshape(-1, 2), baccel.reshape(-1, 2)
    flat_body, flat_stamina = body.reshape(-1), stamina.reshape(-1)

    # each command is computed only for the states that chose it
    for k in (KIND_DASH, KIND_TURN, KIND_KICK):
        idx = np.flatnonzero(kinds == k)
        if idx.size == 0:
            continue
        g = _Take(idx) if len(work) == 1 else _Gather(idx, work)

        pbody = g(player.body)
        if k == KIND_DASH:
            ax, ay, st = _dash(pbody, g(player.stamina), g(player.effort), g(arg1), g(arg2),
                               g(ptype.extra_stamina), g(ptype.dash_power_rate), sp)
            flat_pacc[idx, 0], flat_pacc[idx, 1], flat_stamina[idx] = ax, ay, st
        elif k == KIND_TURN:
            flat_body[idx] = _turned_body(pbody, g(player.vel[..., 0]), g(player.vel[..., 1]),
                                          g(arg1), g(ptype.inertia_moment), sp, rng)
        else:
            power, direction = _kick_args(g(arg1), g(arg2), sp)
            ax, ay = _kick_xy(g(player.pos[..., 0]), g(player.pos[..., 1]), pbody,
                              g(ball.pos[..., 0]), g(ball.pos[..., 1]), g(ball.vel[..., 0]),
                              g(ball.vel[..., 1]), power, direction, g(ptype.player_size),
                              g(ptype.kickable_margin), g(ptype.kick_power_rate),
                              g(ptype.kick_rand), sp, rng)
            flat_bacc[idx, 0], flat_bacc[idx, 1] = ax, ay
    if not shape:
        paccel, baccel, body, stamina = paccel[0], baccel[0], body[0], stamina[0]
    moved = _new_player(player.pos, player.vel, body, stamina, player.effort, player.recovery,
                        player.capacity)
    return moved, paccel, baccel
