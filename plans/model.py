"""The trajectory plan of Section III.B: nodes in the plan frame, each with three values.

Plan frame: origin at the obstacle (the opponent), +x from the obstacle towards the centre of
the opponent goal, metres. A node's values:

- ``accel``: fraction of the player type's maximum dash acceleration, in [0, 1]
  (Table I's 3 m/s^2 maximum is the paper's unit; here it is the server's dash);
- ``body_dir``: desired body direction in the plan frame, radians, in [-pi/2, pi/2];
- ``ball_dir``: desired direction of the ball relative to the body, radians, in [-pi/2, pi/2].
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import PlanError
from .triangulation import Triangulation, triangulation_for

ACCEL_RANGE = (0.0, 1.0)
ANGLE_RANGE = (-math.pi / 2, math.pi / 2)   # Table I: bodyDir and ballDir in [-pi/2, pi/2]
FIELDS = ("accel", "body_dir", "ball_dir")
_TOL = 1e-9


@dataclass(frozen=True)
class PlanValues:
    """What a plan asks at query points: arrays of length m (accel fraction, radians)."""

    accel: np.ndarray
    body_dir: np.ndarray
    ball_dir: np.ndarray

    def __iter__(self):
        return iter((self.accel, self.body_dir, self.ball_dir))


class TrajectoryPlan:
    """Nodes (n, 2) in the plan frame with ``accel``, ``body_dir``, ``ball_dir`` (n,) each.

    Construction validates: finite values, Table I ranges, at least 3 nodes not all on one
    line, no two nodes at one position; a failure raises PlanError naming node and field.
    """

    __slots__ = ("positions", "accel", "body_dir", "ball_dir", "metadata", "_tri", "_table", "_rows")

    def __init__(self, positions, accel, body_dir, ball_dir, metadata: dict | None = None) -> None:
        pos = _array("positions", positions, 2)
        n = len(pos)
        arrays = {f: _array(f, v, 1) for f, v in zip(FIELDS, (accel, body_dir, ball_dir))}
        for f, a in arrays.items():
            if len(a) != n:
                raise PlanError(f"{f} has {len(a)} values but there are {n} nodes", field=f)
        _validate(pos, arrays)
        self._set(pos, arrays["accel"], arrays["body_dir"], arrays["ball_dir"], metadata,
                  triangulation_for(pos))

    @classmethod
    def _trusted(cls, tri: Triangulation, accel: np.ndarray, body_dir: np.ndarray,
                 ball_dir: np.ndarray, metadata: dict | None = None) -> "TrajectoryPlan":
        """A plan from values already known valid (blends of valid plans): no checks, no copies."""
        plan = cls.__new__(cls)
        plan._set(tri.points, accel, body_dir, ball_dir, metadata, tri)
        return plan

    @classmethod
    def _from_table(cls, tri: Triangulation, table: np.ndarray) -> "TrajectoryPlan":
        """A plan from a node table (n, 5) (a library blend; its angle vectors are weighted sums
        of unit vectors, not renormalised): no checks."""
        plan = cls._trusted(tri, table[:, 0], np.arctan2(table[:, 2], table[:, 1]),
                            np.arctan2(table[:, 4], table[:, 3]))
        plan._table = table
        return plan

    def _set(self, pos, accel, body_dir, ball_dir, metadata, tri) -> None:
        self.positions = pos
        self.accel = accel
        self.body_dir = body_dir
        self.ball_dir = ball_dir
        self.metadata = dict(metadata or {})
        self._tri = tri
        self._table = None
        self._rows = None

    def node_table(self) -> np.ndarray:
        """(n, 5) per node: accel, cos/sin body_dir, cos/sin ball_dir (what interpolation sums)."""
        if self._table is None:
            self._table = np.stack([self.accel, np.cos(self.body_dir), np.sin(self.body_dir),
                                    np.cos(self.ball_dir), np.sin(self.ball_dir)], axis=1)
        return self._table

    @property
    def triangulation(self) -> Triangulation:
        """The Delaunay triangulation of the node positions (shared by equal node sets)."""
        return self._tri

    def __len__(self) -> int:
        return len(self.positions)

    def __repr__(self) -> str:
        return f"TrajectoryPlan({len(self)} nodes)"

    def values(self) -> np.ndarray:
        """Node values as one (n, 3) array: accel, body_dir, ball_dir."""
        return np.stack([self.accel, self.body_dir, self.ball_dir], axis=1)

    def with_values(self, accel, body_dir, ball_dir, metadata: dict | None = None) -> "TrajectoryPlan":
        """A validated plan on the same nodes with new values."""
        return TrajectoryPlan(self.positions, accel, body_dir, ball_dir,
                              self.metadata if metadata is None else metadata)

    def query(self, points, method: str = "idw") -> PlanValues:
        """Interpolate the plan at (m, 2) plan-frame points (metres).

        ``method``: ``"idw"`` (eq. 1, default) or ``"barycentric"``. Angles are blended as unit
        vectors. Outside the hull of the nodes the nearest node's values are returned.
        """
        q = np.asarray(points, dtype=float).reshape(-1, 2)
        if len(q) == 1:
            a, b, c = self.query_one(float(q[0, 0]), float(q[0, 1]), method)
            return PlanValues(np.array([a]), np.array([b]), np.array([c]))
        idx, w = self._tri.weights(q, method)
        return values_at(idx, w, self.node_table())

    def query_one(self, x: float, y: float, method: str = "idw") -> tuple[float, float, float]:
        """`query` at one plan-frame point, as plain floats (accel, body_dir, ball_dir radians)."""
        (i, j, k), (wi, wj, wk) = self._tri.weights_one(x, y, method)
        if self._rows is None:
            self._rows = self.node_table().tolist()
        ri, rj, rk = self._rows[i], self._rows[j], self._rows[k]
        s = [wi * ri[f] + wj * rj[f] + wk * rk[f] for f in range(5)]
        return s[0], math.atan2(s[2], s[1]), math.atan2(s[4], s[3])

    def equals(self, other: "TrajectoryPlan") -> bool:
        """Same nodes and exactly the same values."""
        return (np.array_equal(self.positions, other.positions)
                and all(np.array_equal(getattr(self, f), getattr(other, f)) for f in FIELDS))


def values_at(idx: np.ndarray, w: np.ndarray, table: np.ndarray) -> PlanValues:
    """Interpolated values from vertex indices and weights (m, 3) and a node table (n, 5)
    (or (m, n, 5), one table per query). Angles are summed as unit vectors."""
    if table.ndim == 2:
        v = table[idx]                                                  # (m, 3, 5)
    else:
        v = np.take_along_axis(table, idx[:, :, None], axis=1)
    s = np.einsum("mk,mkf->mf", w, v)
    return PlanValues(s[:, 0], np.arctan2(s[:, 2], s[:, 1]), np.arctan2(s[:, 4], s[:, 3]))


def _array(name: str, value, ndim: int) -> np.ndarray:
    try:
        a = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise PlanError(f"{name} is not numeric: {exc}", field=name) from None
    if a.ndim != ndim or (ndim == 2 and a.shape[1] != 2):
        want = "(n, 2)" if ndim == 2 else "(n,)"
        raise PlanError(f"{name} must have shape {want}, got {a.shape}", field=name)
    a.setflags(write=False)
    return a


def _validate(pos: np.ndarray, arrays: dict[str, np.ndarray]) -> None:
    bad = ~np.isfinite(pos).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        f = "x" if not np.isfinite(pos[i, 0]) else "y"
        raise PlanError(f"node {i}: {f} is not a finite number", node=i, field=f,
                        detail="is not a finite number")
    for f, a in arrays.items():
        lo, hi = ACCEL_RANGE if f == "accel" else ANGLE_RANGE
        bad = ~np.isfinite(a)
        if bad.any():
            i = int(np.argmax(bad))
            raise PlanError(f"node {i}: {f} is not a finite number", node=i, field=f,
                            detail="is not a finite number")
        bad = (a < lo - _TOL) | (a > hi + _TOL)
        if bad.any():
            i = int(np.argmax(bad))
            if f == "accel":
                what = f"{a[i]:g} is outside [0, 1]"
            else:
                what = f"{math.degrees(a[i]):g} deg is outside [-90, 90] deg"
            raise PlanError(f"node {i}: {f} = {what}", node=i, field=f, detail=what)
    n = len(pos)
    if n < 3:
        raise PlanError(f"a plan needs at least 3 nodes, got {n}")
    order = np.lexsort((pos[:, 1], pos[:, 0]))
    same = (np.diff(pos[order], axis=0) == 0).all(axis=1)
    if same.any():
        k = int(np.argmax(same))
        i, j = sorted((int(order[k]), int(order[k + 1])))
        what = f"position ({pos[j, 0]:g}, {pos[j, 1]:g}) repeats node {i}'s"
        raise PlanError(f"node {j}: {what}", node=j, field="x", detail=what)
    c = pos - pos.mean(axis=0)
    s = np.linalg.svd(c, compute_uv=False)
    if s[1] <= 1e-9 * max(s[0], 1.0):
        raise PlanError("the nodes all lie on one line: a plan needs a 2-D spread of nodes")
