"""The defender's reach (`agent.skills.duel`'s safety test): from its inertia point, the cycles
it needs to have a ball in reach, the earlier of a kick (its kickable area, any direction) and a
tackle (``defender_reach`` straight ahead after facing the ball, or without a turn in its tackle
area as its body points: the p >= 0.5 superellipse, ``tackle_area``), its turns and dashes by
the dash model, plus the cycles it is still frozen after a tackle. Field frame, metres, cycles."""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np


class _Defender(NamedTuple):
    """The defender of B states for the reach tests (`DuelPlanner._defender`), (B,) each
    but the turn cosines (B, 3); ``frozen``: the cycles it cannot act yet (after a tackle)."""

    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    cos_lim: np.ndarray
    frozen: np.ndarray

    def take(self, rows) -> "_Defender":
        """The defender of the states ``rows``."""
        return _Defender(*(v[rows] for v in self))


def dash_table(reach: np.ndarray) -> np.ndarray:
    """Cycles to cover each whole centimetre up to the end of ``reach`` (a `reach_table`): a
    distance d is rounded down to the cm below, so the cycles never fall short by more than
    1 cm (`_DefenderReach._dash_cycles` reads it)."""
    grid = np.arange(int(reach[-1] * 100.0) + 1) / 100.0
    return np.searchsorted(reach, grid)


def turn_count(dx, dy, dist, ux, uy, cos_lim):
    """The turn cycles (int, shaped like dx) a player with body unit vector (ux, uy) and turn
    cosines ``cos_lim`` (`_Defender.cos_lim`, trailing axis 3) needs before it moves towards
    (dx, dy) at distance ``dist``."""
    c = (dx * ux + dy * uy) / np.maximum(dist, 1e-9)
    return (c[..., None] < cos_lim).sum(axis=-1)


class _DefenderReach:
    """`DuelPlanner`'s reach methods (mixed in; they use its tables: ``def_sum``,
    ``dash_table``, ``reach``, ``kick_area``, ``horizon``, ``params``, ``sp``, ``dt``)."""

    def _defender(self, ox, oy, ovx, ovy, obody, frozen=None) -> "_Defender":
        """What the reach tests need of the defender, from (B,) arrays: its position,
        velocity, body unit vector, the cosines (B, 3) beyond which it needs 1, 2 and 3
        turn cycles (180 deg / (1 + inertia_moment * speed) a cycle beyond defender_turn,
        its speed decaying while it turns) and ``frozen`` (B,), the cycles it cannot act yet
        after a tackle (None: 0; each of them adds a cycle to its reach, it drifts meanwhile)."""
        prm, sp, dt = self.params, self.sp, self.dt
        ox, oy, ovx, ovy, obody = (np.asarray(v, float).reshape(-1)
                                   for v in (ox, oy, ovx, ovy, obody))
        frozen = (np.zeros(ox.shape, np.int64) if frozen is None else
                  np.maximum(np.asarray(frozen).reshape(-1).astype(np.int64), 0))
        B = ox.shape[0]
        # its speed in the turn cycles 1, 2 (decaying), the turn limits before cycles 1-3
        speed = np.sqrt(ovx * ovx + ovy * ovy)[:, None] * np.array([1.0, dt.player_decay])
        step = sp.maxmoment / (1.0 + dt.inertia_moment * speed)                  # (B, 2)
        lim = np.cumsum(np.concatenate([np.full((B, 1), prm.defender_turn), step], axis=1), axis=1)
        cos_lim = np.where(lim < math.pi, np.cos(np.minimum(lim, math.pi)), -2.0)
        return _Defender(ox, oy, ovx, ovy, np.cos(obody), np.sin(obody), cos_lim, frozen)

    def _at(self, d: "_Defender", t, ndim: int, rows=None) -> tuple:
        """`_cycles`' terms of defender ``d`` (its ``rows``, or all) at the cycle(s) ``t``
        (an int, or an int array for a trailing cycle axis), shaped to broadcast against
        (rows, ...) points of ``ndim`` dimensions: its inertia point then, body unit vector
        and turn cosines."""
        if rows is not None:
            d = d.take(rows)
        f = self.def_sum[np.minimum(t, self.horizon)]
        shape = (len(d.x),) + (1,) * (ndim - 1)
        fx = np.reshape(f, (1,) * (ndim - 1) + (-1,)) if np.ndim(t) else f
        r = lambda v: v.reshape(shape)                               # noqa: E731
        return (r(d.x) + r(d.vx) * fx, r(d.y) + r(d.vy) * fx, r(d.ux), r(d.uy),
                d.cos_lim.reshape(shape + (3,)), r(d.frozen))

    def _cycles(self, qx, qy, d) -> np.ndarray:
        """The defender's cycles (int, shaped like qx) to have a ball at (qx, qy) in reach,
        ``d`` its `_at` terms: the earlier of a kick and a tackle (module docstring), plus
        the cycles it is still frozen."""
        ix, iy, ux, uy, cos_lim, frozen = d
        dx, dy = qx - ix, qy - iy
        dist = np.sqrt(dx * dx + dy * dy)
        n_turn = turn_count(dx, dy, dist, ux, uy, cos_lim)
        dist = dist - self.params.safety_buffer
        d_kick = dist - self.kick_area
        kick = np.where(d_kick > 0.0, n_turn, 0) + self._dash_cycles(d_kick)
        tackle = n_turn + self._dash_cycles(dist - self.reach)
        if self.params.tackle_area:
            # or, without turning, the tackle's area as it is: the ball ahead, within the
            # width, after dashes along the body bring it within the area's length there
            rx = dx * ux + dy * uy - self.params.safety_buffer
            ry = np.abs(-dx * uy + dy * ux) - self.params.safety_buffer
            w = np.clip(ry / self.tackle_width, 0.0, 1.0) ** self.sp.tackle_exponent
            length = self.reach * (1.0 - w) ** (1.0 / self.sp.tackle_exponent)
            ahead = (rx > 0.0) & (ry < self.tackle_width)
            tackle = np.where(ahead, np.minimum(tackle, self._dash_cycles(rx - length)), tackle)
        reach = np.minimum(kick, tackle) + frozen
        if self.params.frozen_feet:
            # a ball within its kickable area is its ball even while it is frozen (the duel's
            # rule: lost once the defender ever has it within its kickable distance)
            reach = np.where(d_kick <= 0.0, 0, reach)
        return reach

    def _dash_cycles(self, dist, table=None):
        """The defender's dash cycles to cover ``dist`` metres (0 for dist <= 0): the first
        k with def_reach[k] >= dist, read from a table on a 1 cm grid (`dash_table`; rounded
        up; beyond the table the horizon + 2). ``table``: another player's (None: the
        defender's)."""
        table = self.dash_table if table is None else table
        i = np.minimum(np.maximum(dist * 100.0, 0.0), len(table) - 1).astype(np.int64)
        return table[i]

    def defender_cycles(self, px, py, ox, oy, ovx, ovy, obody, t: int) -> np.ndarray:
        """Cycles (B,) the defender needs to have a ball at (px, py) (B,) in reach, the point
        taken at cycle ``t`` (its inertia point then)."""
        d = self._defender(ox, oy, ovx, ovy, obody)
        return self._cycles(np.asarray(px, float).reshape(-1), np.asarray(py, float).reshape(-1),
                            self._at(d, int(t), 1))

    def threat(self, bx, by, defender: "_Defender") -> np.ndarray:
        """(B,) whether the defender (`_defender`) can reach the ball's current spot (bx, by)
        (B,) within threat_cycles."""
        c = self._cycles(np.asarray(bx, float), np.asarray(by, float), self._at(defender, 1, 1))
        return c <= self.params.threat_cycles

    # ------------------------------------------------------------------ courses
