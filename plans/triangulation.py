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

import math
from collections import OrderedDict

import numpy as np
from scipy.spatial import Delaunay, QhullError, cKDTree

from .errors import PlanError

METHODS = ("idw", "barycentric")
_EXACT = 1e-12      # metres: a query closer than this to a vertex takes that vertex's value
_KDTREE_MIN = 64    # batches at least this big find nearest points with a KD-tree
_EDGE = 1e-10       # barycentric tolerance: a point this close to an edge counts as inside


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
            self.simplices = self._delaunay.simplices.astype(np.intp)
            self._transform = np.ascontiguousarray(self._delaunay.transform)
            self._build_grid()
        else:
            self.simplices = np.zeros((0, 3), dtype=np.intp)
            self._transform = np.zeros((0, 3, 2))

    def _build_grid(self) -> None:
        """Bucket the triangles on a uniform grid (about 6 cells per median edge) for fast lookup.

        Each cell lists the triangles whose bounding box overlaps it (padded with -1), the one
        holding the cell's centre first, so most queries are settled by their first candidate.
        """
        pts, tri = self.points, self.simplices
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        edges = np.linalg.norm(pts[tri] - pts[np.roll(tri, 1, axis=1)], axis=-1)
        h = max(float(np.median(edges)) / 6.0, float((hi - lo).max()) / 1024.0, 1e-9)
        shape = np.maximum(np.ceil((hi - lo) / h).astype(int), 1)
        tlo = np.floor((pts[tri].min(axis=1) - lo) / h).astype(int)
        thi = np.minimum(np.floor((pts[tri].max(axis=1) - lo) / h).astype(int), shape - 1)
        ii, jj = np.meshgrid(np.arange(shape[0]), np.arange(shape[1]), indexing="ij")
        centres = lo + (np.stack([ii.ravel(), jj.ravel()], axis=1) + 0.5) * h
        centre_tri = self._delaunay.find_simplex(centres)
        buckets: list[list[int]] = [[] for _ in range(int(shape[0] * shape[1]))]
        for t in range(len(tri)):  # build time only, once per point set
            for i in range(tlo[t, 0], thi[t, 0] + 1):
                row = i * shape[1]
                for j in range(tlo[t, 1], thi[t, 1] + 1):
                    buckets[row + j].append(t)
        for c, b in enumerate(buckets):
            if centre_tri[c] in b:
                b.remove(centre_tri[c])
                b.insert(0, int(centre_tri[c]))
        k = max(len(b) for b in buckets)
        table = np.full((len(buckets), max(k, 1)), -1, dtype=np.intp)
        for c, b in enumerate(buckets):
            table[c, :len(b)] = b
        self._grid_lo, self._grid_h, self._grid_shape, self._grid = lo, h, shape, table
        # a cell whose four corners lie in one triangle lies wholly in it (triangles are convex)
        ci, cj = np.meshgrid(np.arange(shape[0] + 1), np.arange(shape[1] + 1), indexing="ij")
        corner = self._delaunay.find_simplex(lo + np.stack([ci.ravel(), cj.ravel()], axis=1) * h)
        corner = corner.reshape(shape[0] + 1, shape[1] + 1)
        c00, c10, c01, c11 = corner[:-1, :-1], corner[1:, :-1], corner[:-1, 1:], corner[1:, 1:]
        pure = np.where((c00 == c10) & (c00 == c01) & (c00 == c11), c00, -1)
        self._pure = pure.ravel().astype(np.intp)
        # plain-Python copies for the single-point path
        self._py = (float(lo[0]), float(lo[1]), h, int(shape[0]), int(shape[1]),
                    [[t for t in b] for b in buckets], self._transform.tolist(),
                    self.simplices.tolist(), self.points.tolist())

    def __len__(self) -> int:
        return len(self.points)

    def find_simplex(self, query: np.ndarray) -> np.ndarray:
        """Index of the triangle holding each (m, 2) point, -1 outside the hull."""
        q = np.asarray(query, dtype=float).reshape(-1, 2)
        if self._delaunay is None:
            return np.full(len(q), -1, dtype=np.intp)
        return self._locate(q)[0]

    def _locate(self, q: np.ndarray, bary: bool = True) -> tuple[np.ndarray, np.ndarray | None]:
        """Triangle index (m,) (-1 outside) and, if ``bary``, barycentric coordinates (m, 3).

        A point in a grid cell wholly inside one triangle is settled at once; the others are
        tested against their cell's candidates, one candidate column at a time, on the points
        still unresolved (most are settled by the first).
        """
        m = len(q)
        cell = np.floor((q - self._grid_lo) / self._grid_h).astype(np.intp)
        shape = self._grid_shape
        in_box = ((cell[:, 0] >= 0) & (cell[:, 0] < shape[0])
                  & (cell[:, 1] >= 0) & (cell[:, 1] < shape[1]))
        cid = np.where(in_box, cell[:, 0] * shape[1] + cell[:, 1], 0)
        simplex = np.where(in_box, self._pure[cid], -1)
        todo = np.flatnonzero(in_box & (simplex < 0))
        cid = cid[todo]
        for k in range(self._grid.shape[1]):
            if todo.size == 0:
                break
            cand = self._grid[cid, k]
            if k:  # cells with fewer candidates are finished: their points are outside
                keep = cand >= 0
                todo, cid, cand = todo[keep], cid[keep], cand[keep]
            b = self._barycentric(q[todo], cand)
            hit = (b >= -_EDGE).all(axis=1)
            simplex[todo[hit]] = cand[hit]
            miss = ~hit
            todo, cid = todo[miss], cid[miss]
        if not bary:
            return simplex, None
        b = np.zeros((m, 3))
        inside = simplex >= 0
        b[inside] = self._barycentric(q[inside], simplex[inside])
        return simplex, b

    def _barycentric(self, q: np.ndarray, simplex: np.ndarray) -> np.ndarray:
        """Barycentric coordinates (s, 3) of points (s, 2) in triangles (s,)."""
        t = self._transform[simplex]                                      # (s, 3, 2)
        r = q - t[:, 2, :]
        b = np.empty((len(q), 3))
        b[:, 0] = t[:, 0, 0] * r[:, 0] + t[:, 0, 1] * r[:, 1]
        b[:, 1] = t[:, 1, 0] * r[:, 0] + t[:, 1, 1] * r[:, 1]
        b[:, 2] = 1.0 - b[:, 0] - b[:, 1]
        return b

    def weights_one(self, x: float, y: float, method: str = "idw") -> tuple[tuple, tuple]:
        """Single-point form of `weights` in plain Python floats: ((i, j, k), (wi, wj, wk)).

        Same triangles and weights as the batch form (tested); used on the per-cycle hot path.
        """
        if self._delaunay is None:
            return self._nearest_one(x, y)
        x0, y0, h, nx, ny, buckets, tf, simplices, pts = self._py
        i, j = math.floor((x - x0) / h), math.floor((y - y0) / h)
        if 0 <= i < nx and 0 <= j < ny:
            for t in buckets[i * ny + j]:
                (a, b), (c, d), (rx, ry) = tf[t]
                dx, dy = x - rx, y - ry
                b0 = a * dx + b * dy
                b1 = c * dx + d * dy
                b2 = 1.0 - b0 - b1
                if b0 >= -_EDGE and b1 >= -_EDGE and b2 >= -_EDGE:
                    v = simplices[t]
                    if method == "barycentric":
                        w = (min(max(b0, 0.0), 1.0), min(max(b1, 0.0), 1.0), min(max(b2, 0.0), 1.0))
                    elif method == "idw":
                        dd = [math.hypot(pts[k][0] - x, pts[k][1] - y) for k in v]
                        if min(dd) < _EXACT:
                            w = tuple(1.0 if e < _EXACT else 0.0 for e in dd)
                        else:
                            w = (1.0 / dd[0], 1.0 / dd[1], 1.0 / dd[2])
                    else:
                        raise PlanError(f"unknown interpolation method {method!r}; use one of {METHODS}")
                    s = w[0] + w[1] + w[2]
                    return (v[0], v[1], v[2]), (w[0] / s, w[1] / s, w[2] / s)
        return self._nearest_one(x, y)

    def nearest(self, query: np.ndarray) -> np.ndarray:
        """Index of the nearest point for each (m, 2) query."""
        if len(query) >= _KDTREE_MIN:
            if self._tree is None:
                self._tree = cKDTree(self.points)
            return self._tree.query(query)[1]
        d2 = ((query[:, None, :] - self.points[None, :, :]) ** 2).sum(-1)
        return d2.argmin(axis=1)

    def _nearest_one(self, x: float, y: float) -> tuple[tuple, tuple]:
        d2 = (self.points[:, 0] - x) ** 2 + (self.points[:, 1] - y) ** 2
        k = int(d2.argmin())
        return (k, k, k), (1.0, 0.0, 0.0)

    def weights(self, query: np.ndarray, method: str = "idw") -> tuple[np.ndarray, np.ndarray]:
        """Vertex indices (m, 3) and weights (m, 3) for (m, 2) query points."""
        if method not in METHODS:
            raise PlanError(f"unknown interpolation method {method!r}; use one of {METHODS}")
        q = np.asarray(query, dtype=float).reshape(-1, 2)
        if len(q) == 1:
            one = self._weights_exact_one(float(q[0, 0]), float(q[0, 1]), method)
            if one is not None:
                return np.array([one[0]], dtype=np.intp), np.array([one[1]])
        if self._delaunay is None:
            simplex = np.full(len(q), -1, dtype=np.intp)
            bary = np.zeros((len(q), 3))
        else:
            simplex, bary = self._locate(q, bary=(method == "barycentric"))
        if len(self.simplices):
            idx = self.simplices[simplex]      # rows for -1 are overwritten below
        else:
            idx = np.zeros((len(q), 3), dtype=np.intp)
        if method == "barycentric":
            w = np.clip(bary, 0.0, 1.0)
            w /= np.maximum(w.sum(axis=1, keepdims=True), _EXACT)
        else:
            d = self.points[idx] - q[:, None, :]
            d = np.sqrt(d[..., 0] ** 2 + d[..., 1] ** 2)                    # (m, 3)
            at_vertex = d < _EXACT
            inv = 1.0 / np.maximum(d, _EXACT)
            w = np.where(at_vertex.any(axis=1, keepdims=True), at_vertex, inv)
            w /= w.sum(axis=1, keepdims=True)
        out = simplex < 0
        if out.any():
            idx[out] = self.nearest(q[out])[:, None]
            w[out] = (1.0, 0.0, 0.0)
        return idx, w

    def _weights_exact_one(self, x: float, y: float,
                           method: str = "idw") -> tuple[tuple, tuple] | None:
        """`weights` for one query point in plain Python: ((i, j, k), (wi, wj, wk)). The batch
        path's grid lookup and arithmetic, operation by operation (same triangle, bit-identical
        weights; tested), without its per-array overhead: the per-cycle fast path of `weights`
        and `PlanLibrary.query` (`weights_one` is close but not bit-identical: it uses hypot).
        None for a point that is not finite or very far away (use `weights`)."""
        if method not in METHODS:
            raise PlanError(f"unknown interpolation method {method!r}; use one of {METHODS}")
        if not (abs(x) < 1e15 and abs(y) < 1e15):     # also False for nan
            return None
        if self._delaunay is None:
            return self._nearest_exact_one(x, y)
        single = self.__dict__.get("_single")
        if single is None:
            single = self._single = (self._py, self._pure.tolist(), self._grid.tolist())
        (x0, y0, h, nx, ny, _, tf, simplices, pts), pure, grid = single
        i, j = math.floor((x - x0) / h), math.floor((y - y0) / h)
        if not (0 <= i < nx and 0 <= j < ny):
            return self._nearest_exact_one(x, y)

        def bary(t: int) -> tuple[float, float, float]:
            (a, b), (c, d), (rx, ry) = tf[t]
            dx, dy = x - rx, y - ry
            b0 = a * dx + b * dy
            b1 = c * dx + d * dy
            return b0, b1, 1.0 - b0 - b1

        cid = i * ny + j
        t = pure[cid]           # a cell wholly inside one triangle: no test (as _locate)
        if t < 0:
            for c in grid[cid]:
                if c >= 0 and all(e >= -_EDGE for e in bary(c)):
                    t = c
                    break
            else:
                return self._nearest_exact_one(x, y)
        v = simplices[t]
        if method == "barycentric":     # np.clip(b, 0, 1), then / max(sum, _EXACT)
            w = [e if e >= 0.0 else 0.0 for e in bary(t)]   # np.clip keeps -0.0
            w = [e if e <= 1.0 else 1.0 for e in w]
            s = w[0] + w[1] + w[2]
            s = s if s >= _EXACT else _EXACT
        else:                           # eq. (1): inverse distances, exact at a vertex
            dd = []
            for k in v:
                ex, ey = pts[k][0] - x, pts[k][1] - y
                dd.append(math.sqrt(ex * ex + ey * ey))
            if dd[0] < _EXACT or dd[1] < _EXACT or dd[2] < _EXACT:
                w = [1.0 if e < _EXACT else 0.0 for e in dd]
            else:
                w = [1.0 / e for e in dd]
            s = w[0] + w[1] + w[2]
        return (v[0], v[1], v[2]), (w[0] / s, w[1] / s, w[2] / s)

    def _nearest_exact_one(self, x: float, y: float) -> tuple[tuple, tuple]:
        """The outside-the-hull answer of `weights` for one point: the nearest point (the
        first of equals, as argmin), weight 1; plain Python for small sets."""
        n = len(self.points)
        if n == 1:
            return (0, 0, 0), (1.0, 0.0, 0.0)
        if n > 32:
            return self._nearest_one(x, y)
        pts = self.__dict__.get("_points_py")
        if pts is None:
            pts = self._points_py = self.points.tolist()
        best, bd = 0, math.inf
        for k, (px, py) in enumerate(pts):
            ex, ey = px - x, py - y
            d2 = ex * ex + ey * ey
            if d2 < bd:
                best, bd = k, d2
        return (best, best, best), (1.0, 0.0, 0.0)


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
