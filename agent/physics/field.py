"""The field's lines: whether the ball is in play (``TouchRef``) and whether it crossed a goal
line between the posts (``Referee::crossGoalLine``). Field frame, metres."""
from __future__ import annotations

import numpy as np

from agent.params import DEFAULT_SERVER_PARAMS, ServerParams
from agent.physics.state import _Array, _ArrayLike, _vec


def in_field(pos: _ArrayLike, sp: ServerParams = DEFAULT_SERVER_PARAMS) -> _Array:
    """Whether the ball is in play (``TouchRef::analyseImpl``): out once |x| > 52.5 +
    ball_size or |y| > 34 + ball_size (the whole ball beyond the line). ``pos`` (..., 2)."""
    pos = _vec("pos", pos)
    return ((np.abs(pos[..., 0]) <= sp.pitch_half_length + sp.ball_size)
            & (np.abs(pos[..., 1]) <= sp.pitch_half_width + sp.ball_size))


def goal_crossed(prev_pos: _ArrayLike, pos: _ArrayLike,
                 sp: ServerParams = DEFAULT_SERVER_PARAMS) -> _Array:
    """``Referee::crossGoalLine`` for both goals: +1 where the ball moving from ``prev_pos``
    to ``pos`` crossed x = +(52.5 + ball_size) between the posts (|y at the line| <=
    goal_width/2 + goal_post_radius), -1 for the goal at -x, 0 otherwise (int array)."""
    prev = _vec("prev_pos", prev_pos)
    pos = _vec("pos", pos)
    line = sp.pitch_half_length + sp.ball_size
    mouth = sp.goal_half_width + sp.goal_post_radius
    x0, y0, x1, y1 = prev[..., 0], prev[..., 1], pos[..., 0], pos[..., 1]
    dx = x1 - x0
    moving = dx != 0.0
    grad = (y1 - y0) / np.where(moving, dx, 1.0)
    offset = y0 - grad * x0
    side = np.sign(x1)
    y_at_line = grad * (side * line) + offset
    ok = (moving & (np.abs(x1) > line) & (np.abs(x0) <= line)
          & ~((np.abs(y0) > mouth) & (np.abs(x0) > sp.pitch_half_length))
          & (np.abs(y_at_line) <= mouth))
    return np.where(ok, side, 0.0).astype(int)
