"""Delaunay triangulation of a fixed 2-D point set and the weights that interpolate over it.

Used twice, as in Section IV of the paper: over a plan's nodes (plan frame, metres) and over a
library's obstacle field positions (field frame, metres). Each point set is triangulated once
(`triangulation_for` caches by the points' bytes), so every plan sharing a node set shares it.

Weights are returned as ``(idx, w)``, both (m, 3): the vertex indices of the triangle that holds
each query point and their weights, which sum to 1. Two methods:

- ``"idw"``: the paper's eq. (1), inverse distances to the three vertices, exact at a vertex.
- ``"barycentric"``: plain linear interpolation in the triangle.

Outside the convex hull the nearest point gets weight 1 (as HELIOS's Delaunay formations do).
"""
from __future__ import annotations

from collections import OrderedDict

import numpy as np
from scipy.spatial import Delaunay, QhullError, cKDTree

from .errors import PlanError

METHODS = ("idw", "barycentric")
_EXACT = 1e-12      # metres: a query closer than this to a vertex takes that vertex's value
_KDTREE_MIN = 64    # batches at least this big find nearest points with a KD-tree


class Triangulation:
    """A point set (n, 2), its Delaunay triangulation and interpolation weights.

    A set with fewer than 3 points, or all on one line, has no triangles: every query then
    takes the nearest point.
    """

    def __init__(self, points: np.ndarray) -> None:
        pts = np.array(points, dtype=float, copy=True)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) == 0:
            raise PlanError(f"points must be a non-empty (n, 2) array, got shape {pts.shape}")
        pts.setflags(write=False)
        self.points = pts
        self._tree: cKDTree | None = None
        self._delaunay: Delaunay | None = None
        if len(pts) >= 3 and _spans_plane(pts):
            try:
                self._delaunay = Delaunay(pts)
            except QhullError:  # pragma: no cover - guarded by _spans_plane
                self._delaunay = None
        if self._delaunay is not None:
            self.simplices = self._delaunay.simplices
            self._transform = self._delaunay.transform
        else:
            self.simplices = np.zeros((0, 3), dtype=np.intc)
            self._transform = np.zeros((0, 3, 2))

    def __len__(self) -> int:
        return len(self.points)

    def find_simplex(self, query: np.ndarray) -> np.ndarray:
        """Index of the triangle holding each (m, 2) point, -1 outside the hull."""
        if self._delaunay is None:
            return np.full(len(query), -1, dtype=np.intp)
        return self._delaunay.find_simplex(query)

    def nearest(self, query: np.ndarray) -> np.ndarray:
        """Index of the nearest point for each (m, 2) query."""
        if len(query) >= _KDTREE_MIN:
            if self._tree is None:
                self._tree = cKDTree(self.points)
            return self._tree.query(query)[1]
        d2 = ((query[:, None, :] - self.points[None, :, :]) ** 2).sum(-1)
        return d2.argmin(axis=1)

    def weights(self, query: np.ndarray, method: str = "idw") -> tuple[np.ndarray, np.ndarray]:
        """Vertex indices (m, 3) and weights (m, 3) for (m, 2) query points."""
        if method not in METHODS:
            raise PlanError(f"unknown interpolation method {method!r}; use one of {METHODS}")
        q = np.asarray(query, dtype=float).reshape(-1, 2)
        simplex = self.find_simplex(q)
        inside = simplex >= 0
        idx = np.empty((len(q), 3), dtype=np.intp)
        w = np.zeros((len(q), 3))
        if inside.all():
            idx[:] = self.simplices[simplex]
            w[:] = self._inside_weights(q, simplex, idx, method)
            return idx, w
        if inside.any():
            s = simplex[inside]
            idx[inside] = self.simplices[s]
            w[inside] = self._inside_weights(q[inside], s, idx[inside], method)
        out = ~inside
        idx[out] = self.nearest(q[out])[:, None]
        w[out, 0] = 1.0
        return idx, w

    def _inside_weights(self, q: np.ndarray, simplex: np.ndarray, idx: np.ndarray,
                        method: str) -> np.ndarray:
        if method == "barycentric":
            t = self._transform[simplex]                       # (m, 3, 2)
            b = np.einsum("mij,mj->mi", t[:, :2, :], q - t[:, 2, :])
            w = np.empty((len(q), 3))
            w[:, :2] = b
            w[:, 2] = 1.0 - b.sum(axis=1)
            return np.clip(w, 0.0, 1.0)  # round-off at edges only
        d = np.sqrt(((self.points[idx] - q[:, None, :]) ** 2).sum(-1))  # (m, 3)
        at_vertex = d < _EXACT
        inv = 1.0 / np.maximum(d, _EXACT)
        inv = np.where(at_vertex.any(axis=1, keepdims=True), at_vertex, inv)
        return inv / inv.sum(axis=1, keepdims=True)


def _spans_plane(pts: np.ndarray) -> bool:
    """True when the points are not all on one line (relative tolerance)."""
    c = pts - pts.mean(axis=0)
    s = np.linalg.svd(c, compute_uv=False)
    return len(s) >= 2 and s[1] > 1e-9 * max(s[0], 1.0)


def combine(idx: np.ndarray, w: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Weighted sum of vertex values: ``values`` (n,) shared, or (m, n) one row per query."""
    if values.ndim == 1:
        v = values[idx]
    else:
        v = np.take_along_axis(values, idx, axis=1)
    return (w * v).sum(axis=-1)


def combine_angle(idx: np.ndarray, w: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Weighted mean of vertex angles (radians) as unit vectors, result in (-pi, pi]."""
    if angles.ndim == 1:
        a = angles[idx]
    else:
        a = np.take_along_axis(angles, idx, axis=1)
    return np.arctan2((w * np.sin(a)).sum(axis=-1), (w * np.cos(a)).sum(axis=-1))


def mean_angle(weights: np.ndarray, angles: np.ndarray, axis: int = -1) -> np.ndarray:
    """Weighted circular mean (radians) along ``axis``: 179 deg and -179 deg give 180 deg."""
    w = np.asarray(weights, dtype=float)
    a = np.asarray(angles, dtype=float)
    return np.arctan2((w * np.sin(a)).sum(axis=axis), (w * np.cos(a)).sum(axis=axis))


_CACHE: OrderedDict[bytes, Triangulation] = OrderedDict()
_CACHE_SIZE = 64


def triangulation_for(points: np.ndarray) -> Triangulation:
    """The shared Triangulation of a point set: built once, reused by every plan that has it."""
    pts = np.ascontiguousarray(points, dtype=float)
    key = pts.shape[0].to_bytes(4, "little") + pts.tobytes()
    tri = _CACHE.get(key)
    if tri is None:
        tri = Triangulation(pts)
        _CACHE[key] = tri
        if len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    else:
        _CACHE.move_to_end(key)
    return tri
