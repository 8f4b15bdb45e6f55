"""The defender's reach (`agent.skills.duel`'s safety test): from its inertia point, the cycles
it needs to have a ball in reach, the earlier of a kick (its kickable area, any direction) and a
tackle (``defender_reach`` straight ahead after facing the ball, or without a turn in its tackle
area as its body points: the p >= 0.5 superellipse, ``tackle_area``), its turns and dashes by
the dash model, plus the cycles it is still frozen after a tackle. Field frame, metres, cycles."""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from agent.xp import ARRAYS


class _Defender(NamedTuple):
    """The defender of B states for the reach tests (`DuelPlanner._defender`): (B,) arrays,
    or Python floats for one state (they broadcast as one row); ``cos_lim``: the three turn
    cosines, each shaped as the rest; ``frozen``: the cycles it cannot act yet (after a
    tackle)."""

    x: np.ndarray
    y: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    cos_lim: tuple
    frozen: np.ndarray

    def rows(self) -> "_Defender":
        """This defender as (B,) arrays (one state's floats as one row)."""
        if not isinstance(self.x, float):
            return self
        one = lambda v: np.array([v], float)                      # noqa: E731
        return _Defender(*(one(v) for v in self[:6]), tuple(one(c) for c in self.cos_lim),
                         np.array([self.frozen], np.int64))

    def take(self, rows) -> "_Defender":
        """The defender of the states ``rows`` (one state's floats stand for any rows)."""
        if isinstance(self.x, float):
            return self
        return _Defender(*(v[rows] for v in self[:6]), tuple(c[rows] for c in self.cos_lim),
                         self.frozen[rows])


def turn_count(along, dist, cos_lim, xp=ARRAYS):
    """The turn cycles (int, shaped like ``along``) a player needs before it moves towards a
    point at distance ``dist`` whose projection on its body direction is ``along``, given its
    three turn cosines ``cos_lim`` (`_Defender.cos_lim`): one per cosine the direction's
    cosine falls below (arrays, or floats with ``xp`` FLOATS)."""
    c = along / xp.maximum(dist, 1e-9)
    return 1 * (c < cos_lim[0]) + (c < cos_lim[1]) + (c < cos_lim[2])


class _DefenderReach:
    """`DuelPlanner`'s reach methods (mixed in; they use its tables: ``def_sum``,
    ``def_reach``, ``reach``, ``tackle_width``, ``area_length``, ``kick_area``, ``horizon``,
    ``params``, ``sp``, ``dt``)."""

    def _defender(self, ox, oy, ovx, ovy, obody, frozen=None, xp=ARRAYS) -> "_Defender":
        """What the reach tests need of the defender, from (B,) arrays (``xp`` ARRAYS) or
        one state's floats (FLOATS): its position, velocity, body unit vector, the cosines
        beyond which it needs 1, 2 and 3 turn cycles (180 deg / (1 + inertia_moment * speed)
        a cycle beyond defender_turn, its speed decaying while it turns) and ``frozen``, the
        cycles it cannot act yet after a tackle (None: 0; each of them adds a cycle to its
        reach, it drifts meanwhile)."""
        prm, sp, dt = self.params, self.sp, self.dt
        if xp is ARRAYS:
            ox, oy, ovx, ovy, obody = (np.asarray(v, float).reshape(-1)
                                       for v in (ox, oy, ovx, ovy, obody))
            frozen = (np.zeros(ox.shape, np.int64) if frozen is None else
                      np.maximum(np.asarray(frozen).reshape(-1).astype(np.int64), 0))
        else:
            frozen = 0 if frozen is None else max(int(frozen), 0)
        # the turn limits before cycles 1-3, its speed decaying in the turn cycles 1, 2
        speed = xp.sqrt(ovx * ovx + ovy * ovy)
        lim2 = prm.defender_turn + sp.maxmoment / (1.0 + dt.inertia_moment * speed)
        lim3 = lim2 + sp.maxmoment / (1.0 + dt.inertia_moment * (speed * dt.player_decay))
        first = math.cos(prm.defender_turn) if prm.defender_turn < math.pi else -2.0
        cos_lim = (first + 0.0 * speed,) + tuple(
            xp.where(lim < math.pi, xp.cos(xp.minimum(lim, math.pi)), -2.0) for lim in (lim2, lim3))
        return _Defender(ox, oy, ovx, ovy, xp.cos(obody), xp.sin(obody), cos_lim, frozen)

    def _at(self, d: "_Defender", t, ndim: int, rows=None) -> tuple:
        """`_cycles`' terms of defender ``d`` (its ``rows``, or all) at the cycle(s) ``t``
        (an int, or an int array for a trailing cycle axis), shaped to broadcast against
        (rows, ...) points of ``ndim`` dimensions: its inertia point then, body unit vector,
        turn cosines and frozen cycles (one state's floats broadcast as they are)."""
        if rows is not None and not isinstance(d.x, float) and len(d.x) > 1:
            d = d.take(rows)          # (one state's terms broadcast over the rows)
        f = self.def_sum[min(t, self.horizon) if isinstance(t, int) else np.minimum(t, self.horizon)]
        if isinstance(d.x, float):
            r = lambda v: v                                          # noqa: E731
            fx = float(f) if isinstance(t, int) else np.reshape(f, (1,) * (ndim - 1) + (-1,))
        else:
            shape = (len(d.x),) + (1,) * (ndim - 1)
            fx = np.reshape(f, (1,) * (ndim - 1) + (-1,)) if np.ndim(t) else f
            r = lambda v: v.reshape(shape)                           # noqa: E731
        return (r(d.x) + r(d.vx) * fx, r(d.y) + r(d.vy) * fx, r(d.ux), r(d.uy),
                tuple(r(c) for c in d.cos_lim), r(d.frozen))

    def _cycles(self, qx, qy, d, xp=ARRAYS) -> np.ndarray:
        """The defender's cycles (int, shaped like qx) to have a ball at (qx, qy) in reach,
        ``d`` its `_at` terms: the earlier of a kick and a tackle (module docstring), plus
        the cycles it is still frozen (arrays, or one point's floats with ``xp`` FLOATS)."""
        ix, iy, ux, uy, cos_lim, frozen = d
        prm = self.params
        dx, dy = qx - ix, qy - iy
        dist = xp.sqrt(dx * dx + dy * dy)
        along = dx * ux + dy * uy
        n_turn = turn_count(along, dist, cos_lim, xp)
        dist = dist - prm.safety_buffer
        tackle = n_turn + self._dash_cycles(dist - self.reach, xp=xp)
        if self.reach < self.kick_area or not prm.frozen_feet:
            # (else a kick never comes before the tackle: the tackle reaches farther after
            # the same turns, and a ball within the kickable area is reach 0 below)
            d_kick = dist - self.kick_area
            tackle = xp.minimum(tackle, xp.where(d_kick > 0.0, n_turn, 0) +
                                self._dash_cycles(d_kick, xp=xp))
        if prm.tackle_area:
            # or, without turning, the tackle's area as it is: the ball ahead, within the
            # width, after dashes along the body bring it within the area's length there
            rx = along - prm.safety_buffer
            side = abs(dy * ux - dx * uy)
            length = self.area_length[xp.index(xp.minimum(side * 1000.0,
                                                          len(self.area_length) - 1.0))]
            ahead = (rx > 0.0) & (side - prm.safety_buffer < self.tackle_width)
            tackle = xp.where(ahead, xp.minimum(tackle, self._dash_cycles(rx - length, xp=xp)),
                              tackle)
        reach = tackle + frozen
        if prm.frozen_feet:
            # a ball within its kickable area is its ball even while it is frozen (the duel's
            # rule: lost once the defender ever has it within its kickable distance)
            reach = xp.where(dist <= self.kick_area, 0, reach)
        return reach

    def _dash_cycles(self, dist, reach=None, xp=ARRAYS):
        """The defender's dash cycles to cover ``dist`` metres (0 for dist <= 0): the first
        k with def_reach[k] >= dist (len(def_reach) beyond it). ``reach``: another player's
        `reach_table` (None: the defender's)."""
        return xp.searchsorted(self.def_reach if reach is None else reach, dist)

    def defender_cycles(self, px, py, ox, oy, ovx, ovy, obody, t: int) -> np.ndarray:
        """Cycles (B,) the defender needs to have a ball at (px, py) (B,) in reach, the point
        taken at cycle ``t`` (its inertia point then)."""
        d = self._defender(ox, oy, ovx, ovy, obody)
        return self._cycles(np.asarray(px, float).reshape(-1), np.asarray(py, float).reshape(-1),
                            self._at(d, int(t), 1))

    def threat(self, bx, by, defender: "_Defender", xp=ARRAYS) -> np.ndarray:
        """Whether the defender (`_defender`) can reach the ball's current spot (bx, by)
        within threat_cycles: (B,) for (B,) arrays, a bool for one state's floats (``xp``
        FLOATS, ``defender`` of floats)."""
        if xp is ARRAYS:
            bx, by = np.asarray(bx, float), np.asarray(by, float)
        c = self._cycles(bx, by, self._at(defender, 1, 1), xp)
        return c <= self.params.threat_cycles

    # ------------------------------------------------------------------ courses
