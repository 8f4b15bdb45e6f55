"""The plan library of Section IV: one plan per obstacle field position, blended by Delaunay.

All plans share one node set (the paper: each node has a unique position in all plans), so a
blend is a weighted sum of node values: eq. (1) weights (or barycentric) over the Delaunay
triangle of obstacle positions that holds the obstacle; nearest cell outside their hull.
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from .errors import PlanError
from .model import PlanValues, TrajectoryPlan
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
        cos/sin ball_dir per node, the angles blended as unit vectors (sums, not renormalised,
        so that interpolating a blended table equals interpolating over cells and nodes at once)."""
        idx, w = self.cell_triangulation.weights(obstacle_xy, method)   # (m, 3)
        return np.einsum("mk,mknf->mnf", w, self._tables[idx])

    def blend_arrays(self, obstacle_xy, method: str = "idw") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Blended node values for (m, 2) obstacle positions: accel, body_dir, ball_dir, (m, n) each."""
        t = self.blend_tables(obstacle_xy, method)
        return t[..., 0], np.arctan2(t[..., 2], t[..., 1]), np.arctan2(t[..., 4], t[..., 3])

    def blend(self, obstacle_xy, method: str = "idw") -> TrajectoryPlan:
        """The plan for one obstacle field position (2,): blend of its triangle's three plans.

        Its angles are the blended unit vectors' directions; querying it equals `query`."""
        ox, oy = np.asarray(obstacle_xy, dtype=float).reshape(2)
        (i, j, k), (wi, wj, wk) = self.cell_triangulation.weights_one(float(ox), float(oy), method)
        if wi == 1.0:
            return self.plans[i]
        tb = self._tables
        return TrajectoryPlan._from_table(self.node_triangulation, wi * tb[i] + wj * tb[j] + wk * tb[k])

    def query(self, obstacle_xy, points, method: str = "idw") -> PlanValues:
        """Blend and query in one pass for m obstacles (m, 2) and m plan-frame points (m, 2):
        the sum over the obstacle's three cells and the point's three nodes of both weights
        times the node values (angles as unit vectors). Equals ``blend(o).query(p)`` row by row."""
        ob = np.asarray(obstacle_xy, dtype=float).reshape(-1, 2)
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        if len(ob) == 1 and len(pts) == 1:
            one = self.query_one(float(ob[0, 0]), float(ob[0, 1]), float(pts[0, 0]),
                                  float(pts[0, 1]), method)
            if one is not None:
                return PlanValues(np.array([one[0]]), np.array([one[1]]), np.array([one[2]]))
        ci, cw = self.cell_triangulation.weights(ob, method)              # (m, 3) cells
        ni, nw = self.node_triangulation.weights(pts, method)             # (m, 3) nodes
        v = self._tables[ci[:, :, None], ni[:, None, :]]                  # (m, 3, 3, 5)
        s = np.einsum("mc,mn,mcnf->mf", cw, nw, v)
        return PlanValues(s[:, 0], np.arctan2(s[:, 2], s[:, 1]), np.arctan2(s[:, 4], s[:, 3]))

    def query_one(self, ox: float, oy: float, x: float, y: float,
                  method: str = "idw") -> tuple[float, float, float] | None:
        """`query` for one obstacle (ox, oy) and one plan-frame point (x, y), as plain floats
        (accel, body_dir, ball_dir radians): the per-cycle fast path. The same weights and the
        same sum as the batch einsum (cells outer, nodes inner, (cell weight * node weight) *
        value added from 0.0), so bit-identical to `query` (tested). None where the weights
        need the batch path (a point not finite or very far away)."""
        cell = self.cell_triangulation._weights_exact_one(ox, oy, method)
        node = self.node_triangulation._weights_exact_one(x, y, method)
        if cell is None or node is None:
            return None
        rows = self.__dict__.get("_rows")
        if rows is None:
            rows = self._rows = self._tables.tolist()
        (ci, cw), (ni, nw) = cell, node
        s0 = s1 = s2 = s3 = s4 = 0.0
        for c in range(3):
            table, wc = rows[ci[c]], cw[c]
            for n in range(3):
                w = wc * nw[n]
                if w == 0.0:    # adds +-0.0 to a sum that started at +0.0: no change
                    continue
                v = table[ni[n]]
                s0, s1, s2 = s0 + w * v[0], s1 + w * v[1], s2 + w * v[2]
                s3, s4 = s3 + w * v[3], s4 + w * v[4]
        return s0, math.atan2(s2, s1), math.atan2(s4, s3)

__all__ = ["PlanLibrary"]
