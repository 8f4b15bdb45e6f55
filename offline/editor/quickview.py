"""The editor's first view without numpy or scipy: the standard library only.

A cold start of the editor spends most of its CPU importing numpy and scipy (``plans`` needs
them), about 0.6 s of a 2-core machine's time. The page's first requests -- the opened file as
a document (``/api/open``, `offline.editor.quickdoc` / `offline.editor.lazylib`) and its first
view, triangles and interpolated field (``/api/view``, here) -- are answered without them,
while the server imports ``plans`` in a background thread for everything else (edits,
validation of edits, SAVE, PLAY, EVOLVE).

Every answer here is either exactly what the ``plans`` path gives or ``None`` ("ask plans"):
`view` builds the Delaunay triangulation (Bowyer-Watson) and accepts it only when it is
provably the unique one (every interior edge strictly locally Delaunay, a relative margin of
1e-9, the triangles tiling the convex hull, every node a vertex), so its triangles are
scipy's (as a set; order does not matter to the page). A node set with cocircular nodes
(a rectangular grid, as the shipped seed plan and library) has no unique triangulation:
its triangles come from ``known_triangles.json`` (qhull's, recorded for the shipped node set
and checked against scipy by the tests) or the view is None. The interpolated field is eq. (1)
computed as ``plans`` does, operation for operation; a grid point within 1e-9 (barycentric)
of a triangle edge, where eq. (1) is not continuous and qhull's point location might pick
the neighbouring triangle, makes the whole view None rather than risk a different value.
"""
from __future__ import annotations

import hashlib
import json
import math
import re
from pathlib import Path

_MARGIN = 1e-9          # relative margin of every geometric decision taken here
_KNOWN = Path(__file__).with_name("known_triangles.json")
_known_cache: dict | None = None


# ---------------------------------------------------------------- Delaunay

def _orient(a, b, c) -> float:
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def _incircle(a, b, c, d) -> tuple[float, float]:
    """The in-circle determinant (> 0 when d is inside the circle through a, b, c, counter-
    clockwise) and its permanent (the sum of its terms' magnitudes: the scale of its error)."""
    adx, ady = a[0] - d[0], a[1] - d[1]
    bdx, bdy = b[0] - d[0], b[1] - d[1]
    cdx, cdy = c[0] - d[0], c[1] - d[1]
    ad, bd, cd = adx * adx + ady * ady, bdx * bdx + bdy * bdy, cdx * cdx + cdy * cdy
    det = adx * (bdy * cd - bd * cdy) - ady * (bdx * cd - bd * cdx) + ad * (bdx * cdy - bdy * cdx)
    perm = (abs(adx) * (abs(bdy) * cd + bd * abs(cdy)) + abs(ady) * (abs(bdx) * cd + bd * abs(cdx))
            + ad * (abs(bdx * cdy) + abs(bdy * cdx)))
    return det, perm


def _bowyer_watson(pts) -> list:
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
    r = max(max(xs) - min(xs), max(ys) - min(ys), 1.0) * 1e3
    n = len(pts)
    P = list(pts) + [(cx - 2 * r, cy - r), (cx + 2 * r, cy - r), (cx, cy + 2 * r)]
    tris = {(n, n + 1, n + 2): None}

    def circ(t):
        (ax, ay), (bx, by), (qx, qy) = P[t[0]], P[t[1]], P[t[2]]
        d = 2 * (ax * (by - qy) + bx * (qy - ay) + qx * (ay - by))
        ux = ((ax * ax + ay * ay) * (by - qy) + (bx * bx + by * by) * (qy - ay)
              + (qx * qx + qy * qy) * (ay - by)) / d
        uy = ((ax * ax + ay * ay) * (qx - bx) + (bx * bx + by * by) * (ax - qx)
              + (qx * qx + qy * qy) * (bx - ax)) / d
        return ux, uy, (ax - ux) ** 2 + (ay - uy) ** 2

    tris[(n, n + 1, n + 2)] = circ((n, n + 1, n + 2))
    for i in range(n):
        px, py = P[i]
        bad = [t for t, (ux, uy, r2) in tris.items() if (px - ux) ** 2 + (py - uy) ** 2 < r2]
        edges: dict = {}
        for t in bad:
            del tris[t]
            for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
                k = (min(e), max(e))
                edges[k] = None if k in edges else e
        for e in edges.values():
            if e is not None:
                t = (e[0], e[1], i)
                if _orient(P[t[0]], P[t[1]], P[t[2]]) < 0:
                    t = (e[1], e[0], i)
                tris[t] = circ(t)
    return [t for t in tris if max(t) < n]


def _hull_area(pts) -> float:
    s = sorted(set(pts))
    if len(s) < 3:
        return 0.0

    def half(seq):
        h = []
        for p in seq:
            while len(h) >= 2 and _orient(h[-2], h[-1], p) <= 0:
                h.pop()
            h.append(p)
        return h
    hull = half(s)[:-1] + half(s[::-1])[:-1]
    return 0.5 * sum(hull[i][0] * hull[i - 1][1] - hull[i - 1][0] * hull[i][1]
                     for i in range(len(hull))) * -1


def _unique_delaunay(pts) -> list | None:
    """The Delaunay triangles of ``pts`` when provably unique, else None."""
    tris = _bowyer_watson(pts)
    if not tris:
        return None
    scale = max(max(p[0] for p in pts) - min(p[0] for p in pts),
                max(p[1] for p in pts) - min(p[1] for p in pts))
    area = 0.0
    opp: dict = {}
    for t in tris:
        a, b, c = (pts[k] for k in t)
        o = _orient(a, b, c)
        if o <= _MARGIN * (abs((b[0] - a[0]) * (c[1] - a[1])) + abs((b[1] - a[1]) * (c[0] - a[0]))):
            return None                 # a flat triangle
        area += o / 2
        for e, v in (((t[0], t[1]), t[2]), ((t[1], t[2]), t[0]), ((t[2], t[0]), t[1])):
            if e in opp:
                return None
            opp[e] = v
    if len({k for t in tris for k in t}) != len(pts):
        return None
    if abs(area - _hull_area(pts)) > _MARGIN * scale * scale:
        return None
    for (i, j), v in opp.items():
        w = opp.get((j, i))
        if w is not None:
            det, perm = _incircle(pts[i], pts[j], pts[v], pts[w])
            if det > -_MARGIN * perm:
                return None             # not strictly Delaunay: cocircular or worse
    return tris


def positions_key(pts) -> str:
    return hashlib.sha256(json.dumps([[float(x), float(y)] for x, y in pts]).encode()).hexdigest()


def _known(pts) -> list | None:
    global _known_cache
    if _known_cache is None:
        try:
            _known_cache = json.loads(_KNOWN.read_text())
        except (OSError, ValueError):
            _known_cache = {}
    return _known_cache.get(positions_key(pts))


def triangles(pts) -> list | None:
    """The triangles scipy's Delaunay gives for ``pts`` (as a set), or None (not known here)."""
    t = _unique_delaunay(pts)
    return t if t is not None else _known(pts)


# ---------------------------------------------------------------- the view

def view(rows, max_points: int = 1600, margin: float = 2.0) -> dict | None:
    """`document.view` of the plan with node ``rows`` ([x, y, accel, body_rad, ball_rad]),
    or None when this module cannot vouch for every value."""
    pts = [(r[0], r[1]) for r in rows]
    tris = triangles(pts)
    if tris is None:
        return None
    lo = [min(p[0] for p in pts) - margin, min(p[1] for p in pts) - margin]
    hi = [max(p[0] for p in pts) + margin, max(p[1] for p in pts) + margin]
    w, h = hi[0] - lo[0], hi[1] - lo[1]
    spacing = max(math.sqrt(w * h / max_points), 0.25)
    nx = max(int(w / spacing) + 1, 2)
    ny = max(int(h / spacing) + 1, 2)
    x0 = lo[0] + 0.5 * (w - spacing * (nx - 1))
    y0 = lo[1] + 0.5 * (h - spacing * (ny - 1))
    xs = [x0 + spacing * k for k in range(nx)]
    ys = [y0 + spacing * k for k in range(ny)]
    table = [(r[2], math.cos(r[3]), math.sin(r[3]), math.cos(r[4]), math.sin(r[4])) for r in rows]
    # bucket the triangles on a grid of about 4 triangles a cell
    ncell = max(int(math.sqrt(len(tris))), 1)
    bx0, by0 = lo[0] + margin, lo[1] + margin
    cw = max((w - 2 * margin) / ncell, 1e-9)
    chh = max((h - 2 * margin) / ncell, 1e-9)
    buckets: dict = {}
    geo = []
    for ti, t in enumerate(tris):
        (ax, ay), (bx, by), (qx, qy) = (pts[k] for k in t)
        d = (by - qy) * (ax - qx) + (qx - bx) * (ay - qy)
        geo.append((ax, ay, bx, by, qx, qy, d))
        i0 = math.floor((min(ax, bx, qx) - bx0) / cw)
        i1 = math.floor((max(ax, bx, qx) - bx0) / cw)
        j0 = math.floor((min(ay, by, qy) - by0) / chh)
        j1 = math.floor((max(ay, by, qy) - by0) / chh)
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                buckets.setdefault((i, j), []).append(ti)
    edges = {(t[i], t[(i + 1) % 3]) for t in tris for i in range(3)}
    hull_edges = [e for e in edges if (e[1], e[0]) not in edges]
    acc, body, ball = [], [], []
    for y in ys:
        for x in xs:
            found = None
            for ti in buckets.get((math.floor((x - bx0) / cw), math.floor((y - by0) / chh)), ()):
                ax, ay, bx, by, qx, qy, d = geo[ti]
                l0 = ((by - qy) * (x - qx) + (qx - bx) * (y - qy)) / d
                l1 = ((qy - ay) * (x - qx) + (ax - qx) * (y - qy)) / d
                l2 = 1.0 - l0 - l1
                m = min(l0, l1, l2)
                if abs(m) <= _MARGIN:
                    return None         # on an edge: which triangle is qhull's choice
                if m > 0:
                    found = tris[ti]
                    break
            if found is None:
                if _near_hull(x, y, hull_edges, pts):
                    return None
                d2 = [(px - x) * (px - x) + (py - y) * (py - y) for px, py in pts]
                bd = min(d2)                # outside the hull: the nearest node
                lim = bd * (1 + _MARGIN) + 1e-300
                if sum(1 for e in d2 if e <= lim) > 1:
                    return None         # equidistant nodes: the KD-tree's pick
                a_, c1, s1, c2, s2 = table[d2.index(bd)]
            else:
                dd = []
                for k in found:
                    ex, ey = pts[k][0] - x, pts[k][1] - y
                    dd.append(math.sqrt(ex * ex + ey * ey))
                if min(dd) < 1e-6:
                    return None
                iw = [1.0 / e for e in dd]
                tot = iw[0] + iw[1] + iw[2]
                ww = [e / tot for e in iw]
                r0, r1, r2 = (table[k] for k in found)
                a_, c1, s1, c2, s2 = (ww[0] * r0[f] + ww[1] * r1[f] + ww[2] * r2[f]
                                      for f in range(5))
            acc.append(round(a_ * 1000) / 1000)
            body.append(round(math.degrees(math.atan2(s1, c1)) * 10) / 10)
            ball.append(round(math.degrees(math.atan2(s2, c2)) * 10) / 10)
    return {"triangles": [list(t) for t in tris],
            "field": {"x0": xs[0], "y0": ys[0], "nx": nx, "ny": ny, "spacing": spacing,
                      "accel": acc, "body_dir": body, "ball_dir": ball}}


def _near_hull(x, y, hull_edges, pts) -> bool:
    """True when (x, y), outside every triangle, is within 1e-6 m of the hull's boundary
    (qhull's point location, with its own tolerance, could call it inside)."""
    for i, j in hull_edges:
        (ax, ay), (bx, by) = pts[i], pts[j]
        ex, ey = bx - ax, by - ay
        L2 = ex * ex + ey * ey
        t = max(0.0, min(1.0, ((x - ax) * ex + (y - ay) * ey) / L2))
        dx, dy = ax + t * ex - x, ay + t * ey - y
        if dx * dx + dy * dy < 1e-12:
            return True
    return False


def _plans_dir() -> Path | None:
    import importlib.util
    try:
        return Path(importlib.util.find_spec("plans").origin).parent
    except (AttributeError, ImportError, TypeError):
        return None


def seed_path() -> Path | None:
    """``plans.data_path("seed.yaml")`` without importing plans."""
    d = _plans_dir()
    return d / "data" / "seed.yaml" if d is not None else None


def plans_version() -> str | None:
    """``plans.__version__`` read from its source (importing plans imports numpy)."""
    d = _plans_dir()
    try:
        src = (d / "__init__.py").read_text(encoding="utf-8")
    except (OSError, TypeError):
        return None
    m = re.search(r'^__version__ = "([^"]+)"', src, re.M)
    return m.group(1) if m else None


def record_known(paths) -> dict:
    """qhull's triangles (scipy) for the node sets of plan/library files that have no unique
    Delaunay triangulation: what ``known_triangles.json`` holds (after a change of the shipped
    seed's node set: ``python -c "import json; from offline.editor.quickview import record_known;
    print(json.dumps(record_known(['plans/data/seed.yaml', 'plans/data/library.yaml'])))"
    > offline/editor/known_triangles.json``; a test checks it)."""
    import plans
    from scipy.spatial import Delaunay
    out = {}
    for p in paths:
        obj = plans.load(p)
        pos = obj.positions if hasattr(obj, "positions") else obj.plans[0].positions
        pts = [tuple(map(float, r)) for r in pos]
        if _unique_delaunay(pts) is None:
            out[positions_key(pts)] = Delaunay(pos).simplices.tolist()
    return out
