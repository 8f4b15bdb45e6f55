"""Field frame <-> plan frame (Fig. 3 of the paper), in batches.

Field frame: the server's, metres, every player attacking +x (the agent mirrors the right side).
Plan frame: origin at the obstacle, +x from the obstacle towards the opponent goal centre
(52.5, 0). Angles in radians; rotating frames adds or subtracts the frame angle.
"""
from __future__ import annotations

import numpy as np

GOAL_CENTRE = (52.5, 0.0)


def frame_angle(obstacle_xy) -> np.ndarray:
    """Direction (radians, field frame) of the plan frame's +x for obstacle position(s) (..., 2)."""
    o = np.asarray(obstacle_xy, dtype=float)
    return np.arctan2(GOAL_CENTRE[1] - o[..., 1], GOAL_CENTRE[0] - o[..., 0])


def wrap_angle(a) -> np.ndarray:
    """Angles wrapped into [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def field_to_plan(points, obstacle_xy) -> np.ndarray:
    """Field points (..., 2) into the plan frame of obstacle(s) (2,) or (..., 2)."""
    p = np.asarray(points, dtype=float)
    o = np.asarray(obstacle_xy, dtype=float)
    th = frame_angle(o)
    c, s = np.cos(th), np.sin(th)
    d = p - o
    out = np.empty(np.broadcast_shapes(d.shape), dtype=float)
    out[..., 0] = c * d[..., 0] + s * d[..., 1]
    out[..., 1] = -s * d[..., 0] + c * d[..., 1]
    return out


def plan_to_field(points, obstacle_xy) -> np.ndarray:
    """Plan-frame points (..., 2) of obstacle(s) back into the field frame."""
    p = np.asarray(points, dtype=float)
    o = np.asarray(obstacle_xy, dtype=float)
    th = frame_angle(o)
    c, s = np.cos(th), np.sin(th)
    out = np.empty(np.broadcast_shapes(p.shape, o.shape), dtype=float)
    out[..., 0] = c * p[..., 0] - s * p[..., 1] + o[..., 0]
    out[..., 1] = s * p[..., 0] + c * p[..., 1] + o[..., 1]
    return out


def angle_field_to_plan(angles, obstacle_xy) -> np.ndarray:
    """Field-frame directions (radians) into the plan frame, wrapped to [-pi, pi)."""
    return wrap_angle(np.asarray(angles, dtype=float) - frame_angle(obstacle_xy))


def angle_plan_to_field(angles, obstacle_xy) -> np.ndarray:
    """Plan-frame directions (radians) into the field frame, wrapped to [-pi, pi)."""
    return wrap_angle(np.asarray(angles, dtype=float) + frame_angle(obstacle_xy))
