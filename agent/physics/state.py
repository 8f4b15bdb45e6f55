"""Player and ball states (batches of arrays) and the helpers every module shares: angles
(``normalize_angle``), the vector packing, the noise draw and whether a player type is one
scalar type (`_scalar_type`). Field frame, metres, m/cycle, radians."""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import Any

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.xp import ARRAYS


EPS = 1.0e-10  # utility.h EPS
TWO_PI = 2.0 * math.pi
_Array = np.ndarray
_ArrayLike = Any


def _vec(name: str, v: _ArrayLike) -> _Array:
    a = np.asarray(v, dtype=float)
    if a.ndim == 0 or a.shape[-1] != 2:
        raise ValueError(f"{name} must have shape (..., 2), got {a.shape}")
    return a


def _scal(v: _ArrayLike) -> _Array:
    return np.asarray(v, dtype=float)


@dataclass(frozen=True)
class PlayerState:
    """A batch of players: ``pos``/``vel`` (..., 2) in m and m/cycle (field frame),
    ``body`` (...) radians, ``stamina``, ``effort``, ``recovery``, ``capacity`` (...) as the
    server's ``sense_body (stamina S E C)`` and ``Player::M_recovery``.

    Arrays are not copied; do not modify them in place. Index the batch axes with ``[...]``,
    e.g. ``player[:, None]`` to broadcast B states against C candidate commands."""

    pos: _Array
    vel: _Array
    body: _Array
    stamina: _Array
    effort: _Array
    recovery: _Array
    capacity: _Array

    def __post_init__(self) -> None:
        object.__setattr__(self, "pos", _vec("PlayerState.pos", self.pos))
        object.__setattr__(self, "vel", _vec("PlayerState.vel", self.vel))
        for name in ("body", "stamina", "effort", "recovery", "capacity"):
            object.__setattr__(self, name, _scal(getattr(self, name)))

    @classmethod
    def create(cls, pos: _ArrayLike, vel: _ArrayLike = (0.0, 0.0), body: _ArrayLike = 0.0,
               stamina: _ArrayLike | None = None, effort: _ArrayLike | None = None,
               recovery: _ArrayLike | None = None, capacity: _ArrayLike | None = None, *,
               sp: ServerParams = DEFAULT_SERVER_PARAMS,
               ptype: PlayerType = DEFAULT_PLAYER_TYPE) -> PlayerState:
        """A state broadcast to one batch shape; missing stamina values are those of
        ``Player::recoverAll`` (stamina_max, effort_max of the type, recover_init = 1,
        stamina_capacity)."""
        pos = _vec("pos", pos)
        vel = _vec("vel", vel)
        body = _scal(body)
        stamina = _scal(sp.stamina_max if stamina is None else stamina)
        effort = _scal(ptype.effort_max if effort is None else effort)
        recovery = _scal(sp.recover_init if recovery is None else recovery)
        capacity = _scal(sp.stamina_capacity if capacity is None else capacity)
        try:
            shape = np.broadcast_shapes(pos.shape[:-1], vel.shape[:-1], body.shape,
                                        stamina.shape, effort.shape, recovery.shape,
                                        capacity.shape)
        except ValueError as exc:
            raise ValueError(f"PlayerState.create: batch shapes do not broadcast: {exc}") from None
        b = _broadcast_copy          # (checked above: built without validating again)
        return _new_player(b(pos, shape + (2,)), b(vel, shape + (2,)), b(body, shape),
                           b(stamina, shape), b(effort, shape), b(recovery, shape),
                           b(capacity, shape))

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """The broadcast batch shape of all fields."""
        return np.broadcast_shapes(self.pos.shape[:-1], self.vel.shape[:-1], self.body.shape,
                                   self.stamina.shape, self.effort.shape,
                                   self.recovery.shape, self.capacity.shape)

    @property
    def speed(self) -> _Array:
        """|vel| (m/cycle)."""
        return np.sqrt(self.vel[..., 0] ** 2 + self.vel[..., 1] ** 2)

    def __getitem__(self, idx: Any) -> PlayerState:
        b = self.body.shape
        if (self.pos.shape[:-1] == b and self.vel.shape[:-1] == b and self.stamina.shape == b
                and self.effort.shape == b and self.recovery.shape == b
                and self.capacity.shape == b):          # every field has the batch shape
            return _new_player(self.pos[idx], self.vel[idx], self.body[idx], self.stamina[idx],
                               self.effort[idx], self.recovery[idx], self.capacity[idx])
        shape = self.batch_shape
        kw = {}
        for f in fields(self):
            a = getattr(self, f.name)
            if f.name in ("pos", "vel"):
                kw[f.name] = np.broadcast_to(a, shape + (2,))[idx]
            else:
                kw[f.name] = np.broadcast_to(a, shape)[idx]
        return PlayerState(**kw)

    def replace(self, **kw: Any) -> PlayerState:
        """A copy with the given fields changed."""
        return replace(self, **kw)


@dataclass(frozen=True)
class BallState:
    """A batch of balls: ``pos``, ``vel`` (..., 2), m and m/cycle, field frame."""

    pos: _Array
    vel: _Array

    def __post_init__(self) -> None:
        object.__setattr__(self, "pos", _vec("BallState.pos", self.pos))
        object.__setattr__(self, "vel", _vec("BallState.vel", self.vel))

    @classmethod
    def create(cls, pos: _ArrayLike, vel: _ArrayLike = (0.0, 0.0)) -> BallState:
        """A ball state broadcast to one batch shape."""
        pos, vel = _vec("pos", pos), _vec("vel", vel)
        try:
            shape = np.broadcast_shapes(pos.shape, vel.shape)
        except ValueError as exc:
            raise ValueError(f"BallState.create: shapes do not broadcast: {exc}") from None
        # (checked: built without validating again)
        return _new_ball(_broadcast_copy(pos, shape), _broadcast_copy(vel, shape))

    @property
    def batch_shape(self) -> tuple[int, ...]:
        return np.broadcast_shapes(self.pos.shape[:-1], self.vel.shape[:-1])

    @property
    def speed(self) -> _Array:
        """|vel| (m/cycle)."""
        return np.sqrt(self.vel[..., 0] ** 2 + self.vel[..., 1] ** 2)

    def __getitem__(self, idx: Any) -> BallState:
        if self.pos.shape == self.vel.shape:
            return _new_ball(self.pos[idx], self.vel[idx])
        shape = self.batch_shape + (2,)
        return BallState(np.broadcast_to(self.pos, shape)[idx],
                         np.broadcast_to(self.vel, shape)[idx])

    def replace(self, **kw: Any) -> BallState:
        """A copy with the given fields changed."""
        return replace(self, **kw)


def _new_player(pos, vel, body, stamina, effort, recovery, capacity) -> PlayerState:
    """Build without validation (internal, arrays already right)."""
    p = object.__new__(PlayerState)
    object.__setattr__(p, "pos", pos)
    object.__setattr__(p, "vel", vel)
    object.__setattr__(p, "body", body)
    object.__setattr__(p, "stamina", stamina)
    object.__setattr__(p, "effort", effort)
    object.__setattr__(p, "recovery", recovery)
    object.__setattr__(p, "capacity", capacity)
    return p


def _broadcast_copy(a: _Array, shape: tuple) -> _Array:
    """A writable copy of ``a`` broadcast to ``shape`` (a plain copy when it has it)."""
    return a.copy() if a.shape == shape else np.broadcast_to(a, shape).copy()


def _new_ball(pos, vel) -> BallState:
    b = object.__new__(BallState)
    object.__setattr__(b, "pos", pos)
    object.__setattr__(b, "vel", vel)
    return b


def _xy(x: _Array, y: _Array) -> _Array:
    x, y = np.broadcast_arrays(x, y)
    out = np.empty(x.shape + (2,))
    out[..., 0] = x
    out[..., 1] = y
    return out


def normalize_angle(a: _ArrayLike) -> _Array:
    """utility.h ``normalize_angle``: fmod by 2*pi when |a| > 2*pi, then into [-pi, pi]."""
    return _normalize_angle(np.asarray(a, dtype=float), ARRAYS)


def _normalize_angle(a, xp):
    """Core of ``normalize_angle`` (``xp``: `agent.xp` namespace of ``a``)."""
    big = abs(a) > TWO_PI
    if xp.any(big):
        a = xp.where(big, xp.fmod(a, TWO_PI), a)
    # the same values as the server's two ifs; an add of 0.0 where none applies keeps the
    # arithmetic of the unconditional form (-0.0 + 0.0 == 0.0; x - 0.0 == x)
    low = a < -math.pi
    a = a + TWO_PI * low if xp.any(low) else a + 0.0
    high = a > math.pi
    return a - TWO_PI * high if xp.any(high) else a


def _th(x: _Array, y: _Array) -> _Array:
    """``PVector::th``: atan2(y, x), 0 for the zero vector (np.arctan2(0, 0) is 0 too)."""
    return np.arctan2(y, x)


def _uniform(rng: np.random.Generator, shape: tuple[int, ...]) -> _Array:
    return rng.random(shape)


#: `_scalar_type`'s cache (by identity), and the size at which it and other small caches of the
#: package are cleared.
_SCALAR_TYPES: dict[int, tuple[PlayerType, bool]] = {}
_CACHE_MAX = 64


def _scalar_type(ptype: PlayerType) -> bool:
    """True when every field of ``ptype`` is a plain number (one type for the whole batch).
    Cached by identity (player types are frozen)."""
    hit = _SCALAR_TYPES.get(id(ptype))
    if hit is not None and hit[0] is ptype:
        return hit[1]
    ok = all(isinstance(v, (int, float)) for v in vars(ptype).values())
    if len(_SCALAR_TYPES) >= _CACHE_MAX:
        _SCALAR_TYPES.clear()
    _SCALAR_TYPES[id(ptype)] = (ptype, ok)
    return ok
