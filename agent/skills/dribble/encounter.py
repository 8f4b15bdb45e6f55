"""`Encounter`: where the plan is retrieved, once per obstacle met (Section IV of the paper:
"by encountering any obstacle, desired trajectory plan will be retrieved by applying Linear
Interpolation on Delaunay mesh of soccer field").

The library blends three cells' plans at an obstacle field position (eq. (1)). Blended at the
obstacle's current position every cycle, the plan changes under the dribbler while the
defender runs at it (the defender's run crosses cells, and the blend's weights follow it). An
`Encounter` keeps the obstacle's position at the first cycle of a duel and hands it to the skill
as `DribbleState.plan_obstacle` for as long as the duel lasts: the plan is retrieved there and
kept, placed (its frame) at the obstacle's current position every cycle.

A new encounter starts (the plan retrieved again) when:

- there was none, or `reset` was called (a set play, a goal: whatever ends the duel);
- the last call was more than ``gap`` cycles ago (100: the duel was interrupted for 10 s;
  a ball lost and won back within that is the same duel, as in the simulator, where the plan
  is retrieved at the defender's start for the whole duel. Real, 2,500 tuning duels against
  the chaser in two runs, the library: gap 100 67.3%, gap 10 64.3%, the old jump rule below
  63.8%, the seed plan 64.0%);
- the obstacle is another player: its uniform number differs (both known), or it, or the
  dribbler, moved farther than a player can (``max_speed`` m/cycle x the cycles between plus
  ``slack`` m of vision noise; a trainer's move, or the nearest opponent is another one now).
  The dribbler's move is measured since the last call; the obstacle's since its last
  observation (``seen_time``), over the cycles between the two observations: a world model
  keeps an opponent it does not see where it saw it last, and on the real server (the defender
  out of the view cone for a few cycles, then seen 4-7 m on) measuring from the last call
  started a new encounter in the middle of most duels, the plan then retrieved where the
  defender had run to (on 100 real duels, 1-7 encounters a duel, 2.7 on average).

Field frame, metres, server cycles. Team code keeps one per player and calls `plan_obstacle`
each cycle it dribbles near an opponent.
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

_Vec = Sequence[float] | np.ndarray


class Encounter:
    """The obstacle position of the current duel's encounter (field frame, metres)."""

    def __init__(self, gap: int = 100, max_speed: float = 1.2, slack: float = 2.0) -> None:
        self.gap = gap
        self.max_speed = max_speed
        self.slack = slack
        self.reset()

    def reset(self) -> None:
        """Forget the encounter: the next `plan_obstacle` starts a new one."""
        self.position: tuple[float, float] | None = None   # the obstacle at the encounter
        self._time: int | None = None
        self._unum: int | None = None
        self._obstacle: tuple[float, float] = (math.nan, math.nan)   # at its last observation
        self._seen_time: int | None = None
        self._self: tuple[float, float] = (math.nan, math.nan)

    def plan_obstacle(self, time: int, obstacle_pos: _Vec, self_pos: _Vec,
                      unum: int | None = None, seen_time: int | None = None
                      ) -> tuple[float, float]:
        """The position to retrieve the plan at this cycle (``time``, server cycles): the
        obstacle's position when this duel began; ``obstacle_pos`` itself when a new one
        begins now (see the module docstring for when). ``unum``: the obstacle's uniform
        number when known; ``seen_time``: the cycle ``obstacle_pos`` was observed (None: now)."""
        ob = (float(obstacle_pos[0]), float(obstacle_pos[1]))
        me = (float(self_pos[0]), float(self_pos[1]))
        seen = time if seen_time is None else int(seen_time)
        if self._new(time, ob, me, unum, seen):
            self.position = ob
            self._unum = unum
            self._obstacle, self._seen_time = ob, seen
        else:
            if unum is not None:
                self._unum = unum
            if seen > self._seen_time:
                self._obstacle, self._seen_time = ob, seen
        self._time, self._self = time, me
        return self.position

    def _new(self, time: int, ob: tuple[float, float], me: tuple[float, float],
             unum: int | None, seen: int) -> bool:
        if self.position is None:     # (set with _time and _seen_time)
            return True
        dt = time - self._time
        if dt < 0 or dt > self.gap:
            return True
        if unum is not None and self._unum is not None and unum != self._unum:
            return True
        if math.dist(me, self._self) > self.max_speed * max(dt, 1) + self.slack:
            return True
        ds = seen - self._seen_time
        if ds <= 0:             # the same observation (or an older one): nothing new to test
            return False
        return math.dist(ob, self._obstacle) > self.max_speed * ds + self.slack


__all__ = ["Encounter"]
