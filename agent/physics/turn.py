"""``(turn moment)``: ``Player::turn`` (the moment in radians, the inertia of a moving
player, the turn noise)."""
from __future__ import annotations

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics.state import _Array, _ArrayLike, _normalize_angle, _uniform
from agent.commands import Turn
from agent.xp import ARRAYS, FLOATS


def turn_angle(moment: _ArrayLike, speed: _ArrayLike,
               sp: ServerParams = DEFAULT_SERVER_PARAMS,
               ptype: PlayerType = DEFAULT_PLAYER_TYPE,
               rng: np.random.Generator | None = None) -> _Array:
    """The body rotation of ``(turn moment)`` (``Player::turn``): moment (radians) clipped to
    [minmoment, maxmoment], times 1 + U(-player_rand, player_rand) when ``rng`` is given,
    divided by 1 + inertia_moment * speed (speed = |vel| at command time, m/cycle)."""
    m = np.clip(np.asarray(moment, dtype=float), sp.minmoment, sp.maxmoment)
    return _turn(m, np.asarray(speed, dtype=float), ptype.inertia_moment, sp, rng)


def body_after(body: float, vx: float, vy: float, command: object,
               sp: ServerParams = DEFAULT_SERVER_PARAMS,
               ptype: PlayerType = DEFAULT_PLAYER_TYPE) -> float:
    """The body direction (rad) once this cycle's body ``command`` is executed by a player
    moving at (vx, vy) m/cycle: a `Turn` turns it (``Player::turn`` sets the body at once, so
    a turn_neck and the next see of the same cycle are relative to the turned body), any
    other command leaves it."""
    if not isinstance(command, Turn):
        return body
    return float(_turned_body(body, vx, vy, command.moment, ptype.inertia_moment, sp, None, FLOATS))


def _turned_body(body, vx, vy, moment, inertia_moment, sp, rng=None, xp=ARRAYS):
    """The body direction after ``(turn moment)`` (``Player::turn``) for a player moving at
    (vx, vy): the moment clipped to [minmoment, maxmoment], `_turn`, normalised."""
    m = xp.clip(moment, sp.minmoment, sp.maxmoment)
    return _normalize_angle(body + _turn(m, xp.sqrt(vx * vx + vy * vy), inertia_moment, sp, rng),
                            xp)


def _turn(moment, speed, inertia_moment, sp, rng):
    """Core of ``turn_angle`` on a clipped moment."""
    turn = moment / (1.0 + inertia_moment * speed)
    if rng is not None:
        turn = turn * (1.0 + sp.player_rand * (2.0 * _uniform(rng, np.shape(turn)) - 1.0))
    return turn
