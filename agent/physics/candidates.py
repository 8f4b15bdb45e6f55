"""``apply_commands``: one whole cycle for a batch of candidate commands (`command_effects`
then `step`), with its noiseless fast path for one candidate set against many states."""
from __future__ import annotations

from typing import Any

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics.collisions import _ball_player_collision
from agent.physics.commands import KIND_DASH, KIND_KICK, KIND_TURN, _check_kind, command_effects
from agent.physics.dash import _dash
from agent.physics.kick import _kick_args, _kick_xy
from agent.physics.movement import _inc
from agent.physics.stamina import _update_stamina
from agent.physics.state import (_CACHE_MAX, BallState, PlayerState, _Array, _ArrayLike,
                                 _new_ball, _new_player, _scalar_type)
from agent.physics.cycle import step
from agent.physics.turn import _turned_body


# ------------------------------------------------------- apply_commands: noiseless fast path
#
# The online skill evaluates one candidate set (C commands) for each of B states: ``kind``
# varies along one axis only (the candidate axis: (C,) against states (B, 1), or (C, 1)
# against states (1, B)), the player type is one scalar type and there is no noise. The fast
# path below computes each command kind on its slice of the candidate axis by plain
# broadcasting (the states keep their size-1 axis), runs ``_inc`` and resolves the only
# possible collision, ball-player, on the overlapping elements. Per element it does the same
# floating point operations, in the same order, as the general path (tested equal in
# tests/test_dribble_speedpath.py), so results are identical.

_COLUMN_PLANS: dict[tuple, tuple[tuple[int, Any], ...]] = {}


def _candidate_axis(kind: _Array) -> int | None:
    """The axis along which ``kind`` varies, counted from the last (0: the last axis), 0 when it
    does not vary, None when it varies along several (no fast path)."""
    axes = [i for i, n in enumerate(kind.shape) if n != 1]
    if len(axes) > 1:
        return None
    return kind.ndim - 1 - axes[0] if axes else 0


def _column_plan(kind: _Array) -> tuple[tuple[int, Any], ...]:
    """For a ``kind`` that varies along one axis only (the candidate axis): ((kind, columns),
    ...) for the command kinds present, columns a slice (contiguous) or an index array along
    that axis, or None for all of it. Validates ``kind``; cached for short kind arrays (one
    candidate set)."""
    key = None
    if kind.size <= 256:
        key = (kind.dtype.str, kind.shape, kind.tobytes())
        hit = _COLUMN_PLANS.get(key)
        if hit is not None:
            return hit
    _check_kind(kind)
    row = kind.reshape(-1)
    plan = []
    for k in (KIND_DASH, KIND_TURN, KIND_KICK):
        cols = np.flatnonzero(row == k)
        if cols.size == 0:
            continue
        if cols.size == row.size:
            plan.append((k, None))
        elif int(cols[-1]) - int(cols[0]) + 1 == cols.size:
            plan.append((k, slice(int(cols[0]), int(cols[-1]) + 1)))
        else:
            plan.append((k, cols))
    out = tuple(plan)
    if key is not None:
        if len(_COLUMN_PLANS) >= _CACHE_MAX:
            _COLUMN_PLANS.clear()
        _COLUMN_PLANS[key] = out
    return out


def _cols(a: _Array, cols: Any, axis: int = 0) -> _Array:
    """The columns ``cols`` along the candidate axis (``axis`` from the last) of a batch
    array; the array as is where it broadcasts along that axis."""
    if cols is None or a.ndim <= axis or a.shape[-1 - axis] == 1:
        return a
    return a[(Ellipsis, cols) + (slice(None),) * axis]


def _put(out: _Array, cols: Any, axis: int, value: _ArrayLike) -> None:
    """``out`` (the full batch shape) at columns ``cols`` along the candidate axis = value."""
    if cols is None:
        out[...] = value
    else:
        out[(Ellipsis, cols) + (slice(None),) * axis] = value


def _filled(shape: tuple[int, ...], a: _ArrayLike) -> _Array:
    """A new float array of ``shape`` holding ``a`` broadcast (``_own`` without the view)."""
    out = np.empty(shape)
    out[...] = a
    return out


def _own_fast(a: _Array, shape: tuple[int, ...]) -> _Array:
    """``_own`` for an array already float: as is when it has the shape, else a copy."""
    return a if a.shape == shape else _filled(shape, a)


def _pack(x: _Array, y: _Array) -> _Array:
    """(..., 2) from two arrays of one shape."""
    out = np.empty(x.shape + (2,))
    out[..., 0] = x
    out[..., 1] = y
    return out


def _apply_commands_noiseless(player: PlayerState, ball: BallState, kind: _Array, arg1: _Array,
                              arg2: _Array, sp: ServerParams,
                              ptype: PlayerType) -> tuple[PlayerState, BallState] | None:
    """Fast path of ``apply_commands`` (no noise, one scalar player type, ``kind`` varying along
    one batch axis only): the same results, without gathering states per command. None for a
    single state (batch shape ()), which the general path handles."""
    ppx, ppy = player.pos[..., 0], player.pos[..., 1]
    pvx, pvy = player.vel[..., 0], player.vel[..., 1]
    bpx, bpy = ball.pos[..., 0], ball.pos[..., 1]
    bvx, bvy = ball.vel[..., 0], ball.vel[..., 1]
    try:
        shape = np.broadcast(ppx, pvx, player.body, player.stamina, player.effort,
                             player.recovery, player.capacity, bpx, bvx, kind, arg1, arg2).shape
    except ValueError as exc:
        raise ValueError(f"apply_commands: shapes do not broadcast: {exc}") from None
    if not shape:
        return None
    plan = _column_plan(kind)
    ax = _candidate_axis(kind)
    f = np.asarray  # the general path sees the type's fields as 0-d arrays: keep its arithmetic
    body = _filled(shape, player.body)
    stamina = _filled(shape, player.stamina)
    pax, pay, bax, bay = (np.zeros(shape) for _ in range(4))
    for k, cols in plan:
        def c(a: _Array) -> _Array:
            return _cols(a, cols, ax)

        pbody = c(player.body)
        if k == KIND_DASH:
            dx, dy, st = _dash(pbody, c(player.stamina), c(player.effort), c(arg1), c(arg2),
                               f(ptype.extra_stamina, dtype=float),
                               f(ptype.dash_power_rate, dtype=float), sp)
            _put(pax, cols, ax, dx)
            _put(pay, cols, ax, dy)
            _put(stamina, cols, ax, st)
        elif k == KIND_TURN:
            _put(body, cols, ax, _turned_body(pbody, c(pvx), c(pvy), c(arg1),
                                              f(ptype.inertia_moment, dtype=float), sp))
        else:
            power, direction = _kick_args(c(arg1), c(arg2), sp)
            kx, ky = _kick_xy(c(ppx), c(ppy), pbody, c(bpx), c(bpy), c(bvx), c(bvy), power,
                              direction, f(ptype.player_size, dtype=float),
                              f(ptype.kickable_margin, dtype=float),
                              f(ptype.kick_power_rate, dtype=float),
                              f(ptype.kick_rand, dtype=float), sp, None)
            _put(bax, cols, ax, kx)
            _put(bay, cols, ax, ky)

    # the cycle (step_players for one player): _inc, collisions, stamina
    bx, by, bvx, bvy = _inc(bpx, bpy, bvx, bvy, bax, bay, sp.ball_accel_max, sp.ball_speed_max,
                            sp.ball_rand, sp.ball_decay, None)
    px, py, vx, vy = _inc(ppx, ppy, pvx, pvy, pax, pay, sp.player_accel_max,
                          ptype.player_speed_max, sp.player_rand, ptype.player_decay, None)
    bx, by, bvx, bvy, px, py, vx, vy = _ball_player_collision(
        bx, by, bvx, bvy, px, py, vx, vy, sp.ball_size + ptype.player_size)
    st, rec, eff, cap = _update_stamina(stamina, player.recovery, player.effort,
                                        player.capacity, sp, ptype)
    return (_new_player(_pack(px, py), _pack(vx, vy), body, _own_fast(st, shape),
                        _own_fast(np.asarray(eff, dtype=float), shape),
                        _own_fast(np.asarray(rec, dtype=float), shape),
                        _own_fast(np.asarray(cap, dtype=float), shape)),
            _new_ball(_pack(bx, by), _pack(bvx, bvy)))


def apply_commands(player: PlayerState, ball: BallState, kind: _ArrayLike, arg1: _ArrayLike,
                   arg2: _ArrayLike, sp: ServerParams = DEFAULT_SERVER_PARAMS,
                   ptype: PlayerType = DEFAULT_PLAYER_TYPE,
                   rng: np.random.Generator | None = None) -> tuple[PlayerState, BallState]:
    """One cycle with one body command per state, for a batch of mixed candidate commands.

    ``kind`` (int array): ``KIND_NONE`` 0, ``KIND_DASH`` 1 (arg1 = power, arg2 = direction),
    ``KIND_TURN`` 2 (arg1 = moment), ``KIND_KICK`` 3 (arg1 = power, arg2 = direction);
    directions and moments in radians relative to the body. The command is applied as the
    server does (``dash_accel``, ``turn_angle``, ``kick_accel``; a kick of a ball out of reach
    does nothing) and the cycle is run with ``step``. ``kind``, ``arg1``, ``arg2`` broadcast
    against the states: for B states and C candidates pass ``player[:, None]``,
    ``ball[:, None]`` and (B, C) command arrays; the results have shape (B, C)."""
    kind = np.asarray(kind)
    arg1 = np.asarray(arg1, dtype=float)
    arg2 = np.asarray(arg2, dtype=float)
    if rng is None and _candidate_axis(kind) is not None and _scalar_type(ptype):
        fast = _apply_commands_noiseless(player, ball, kind, arg1, arg2, sp, ptype)
        if fast is not None:
            return fast
    moved, paccel, baccel = command_effects(player, ball, kind, arg1, arg2, sp, ptype, rng)
    return step(moved, ball, paccel, baccel, sp, ptype, rng)
