"""The plan library of Section IV: one plan per obstacle field position, blended by Delaunay.

All plans share one node set (the paper: each node has a unique position in all plans), so a
blend is a weighted sum of node values: eq. (1) weights (or barycentric) over the Delaunay
triangle of obstacle positions that holds the obstacle; nearest cell outside their hull.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from .errors import PlanError
from .model import TrajectoryPlan
from .triangulation import Triangulation, triangulation_for


class PlanLibrary:
    """Plans keyed by obstacle field positions (k, 2), field frame, metres."""

    def __init__(self, obstacle_positions, plans: Sequence[TrajectoryPlan],
                 metadata: dict | None = None) -> None:
        obs = np.array(obstacle_positions, dtype=float).reshape(-1, 2)
        plans = list(plans)
        if len(plans) == 0:
            raise PlanError("a plan library needs at least one plan")
        if len(obs) != len(plans):
            raise PlanError(f"{len(obs)} obstacle positions but {len(plans)} plans")
        if not np.isfinite(obs).all():
            i = int(np.argmax(~np.isfinite(obs).all(axis=1)))
            raise PlanError(f"cell {i}: obstacle position is not finite", node=i, field="obstacle")
        order = np.lexsort((obs[:, 1], obs[:, 0]))
        same = (np.diff(obs[order], axis=0) == 0).all(axis=1)
        if same.any():
            k = int(np.argmax(same))
            i, j = sorted((int(order[k]), int(order[k + 1])))
            raise PlanError(f"cell {j}: obstacle position repeats cell {i}", node=j, field="obstacle")
        nodes = plans[0].positions
        for i, p in enumerate(plans[1:], start=1):
            if not np.array_equal(p.positions, nodes):
                raise PlanError(f"cell {i}: its plan's node positions differ from cell 0's; "
                                "all plans of a library share one node set", node=i, field="nodes")
        obs.setflags(write=False)
        self.obstacle_positions = obs
        self.plans = plans
        self.metadata = dict(metadata or {})
        self.node_triangulation: Triangulation = plans[0].triangulation
        self.cell_triangulation: Triangulation = triangulation_for(obs)
        self._tables = np.stack([p.node_table() for p in plans])   # (k, n, 5)

    def __len__(self) -> int:
        return len(self.plans)

    def __getitem__(self, i: int) -> TrajectoryPlan:
        return self.plans[i]

    @property
    def node_positions(self) -> np.ndarray:
        """The shared node positions (n, 2), plan frame."""
        return self.node_triangulation.points

    def blend_tables(self, obstacle_xy, method: str = "idw") -> np.ndarray:
        """Blended node tables (m, n, 5) for (m, 2) obstacle positions: accel, cos/sin body_dir,
        cos/sin ball_dir per node, the angles blended as unit vectors and renormalised."""
        idx, w = self.cell_triangulation.weights(obstacle_xy, method)   # (m, 3)
        t = np.einsum("mk,mknf->mnf", w, self._tables[idx])
        return _normalise(t)

    def blend_arrays(self, obstacle_xy, method: str = "idw") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Blended node values for (m, 2) obstacle positions: accel, body_dir, ball_dir, (m, n) each."""
        t = self.blend_tables(obstacle_xy, method)
        return t[..., 0], np.arctan2(t[..., 2], t[..., 1]), np.arctan2(t[..., 4], t[..., 3])

    def blend(self, obstacle_xy, method: str = "idw") -> TrajectoryPlan:
        """The plan for one obstacle field position (2,): blend of its triangle's three plans."""
        ox, oy = np.asarray(obstacle_xy, dtype=float).reshape(2)
        (i, j, k), (wi, wj, wk) = self.cell_triangulation.weights_one(float(ox), float(oy), method)
        if wi == 1.0:
            return self.plans[i]
        tb = self._tables
        t = _normalise(wi * tb[i] + wj * tb[j] + wk * tb[k])
        return TrajectoryPlan._from_table(self.node_triangulation, t)


def _normalise(t: np.ndarray) -> np.ndarray:
    """Scale the (cos, sin) pairs of node tables (..., n, 5) back to unit length, in place.

    A pair that sums to zero (opposite directions of equal weight) stays (0, 0): no preferred
    direction; it reads as direction 0 and adds nothing when interpolated further."""
    cs = t[..., 1:].reshape(t.shape[:-1] + (2, 2))
    cs /= np.maximum(np.sqrt((cs * cs).sum(axis=-1, keepdims=True)), 1e-12)
    t[..., 1:] = cs.reshape(t.shape[:-1] + (4,))
    return t


__all__ = ["PlanLibrary"]
