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
        self._accel = np.stack([p.accel for p in plans])        # (k, n)
        self._body = np.stack([p.body_dir for p in plans])
        self._ball = np.stack([p.ball_dir for p in plans])

    def __len__(self) -> int:
        return len(self.plans)

    def __getitem__(self, i: int) -> TrajectoryPlan:
        return self.plans[i]

    @property
    def node_positions(self) -> np.ndarray:
        """The shared node positions (n, 2), plan frame."""
        return self.node_triangulation.points

    def blend_arrays(self, obstacle_xy, method: str = "idw") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Blended node values for (m, 2) obstacle positions: accel, body_dir, ball_dir, (m, n) each."""
        idx, w = self.cell_triangulation.weights(obstacle_xy, method)   # (m, 3)
        w3 = w[:, :, None]
        accel = (w3 * self._accel[idx]).sum(axis=1)
        b = self._body[idx]
        body = np.arctan2((w3 * np.sin(b)).sum(axis=1), (w3 * np.cos(b)).sum(axis=1))
        b = self._ball[idx]
        ball = np.arctan2((w3 * np.sin(b)).sum(axis=1), (w3 * np.cos(b)).sum(axis=1))
        return accel, body, ball

    def blend(self, obstacle_xy, method: str = "idw") -> TrajectoryPlan:
        """The plan for one obstacle field position (2,): blend of its triangle's three plans."""
        idx, w = self.cell_triangulation.weights(np.asarray(obstacle_xy, float).reshape(1, 2), method)
        i, wi = idx[0], w[0]
        if wi[0] == 1.0:
            return self.plans[int(i[0])]
        accel = wi @ self._accel[i]
        body = np.arctan2(wi @ np.sin(self._body[i]), wi @ np.cos(self._body[i]))
        ball = np.arctan2(wi @ np.sin(self._ball[i]), wi @ np.cos(self._ball[i]))
        return TrajectoryPlan._trusted(self.node_triangulation, accel, body, ball)


__all__ = ["PlanLibrary"]
