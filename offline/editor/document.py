"""The editor's document: a plan or a library as the page holds it, and back to `plans` objects.

The page holds a document as plain JSON, angles in degrees as in the files::

    {"kind": "plan", "name": "seed.yaml", "header": "...", "metadata": {...},
     "nodes": [[x, y, accel, body_dir, ball_dir], ...]}
    {"kind": "library", "name": "library.yaml", "header": "...", "metadata": {...},
     "positions": [[x, y], ...],
     "cells": [{"obstacle": [x, y], "metadata": {...}, "values": [[accel, body_dir, ball_dir], ...]}]}

Validation goes through the same code and messages as `plans.load_plan` / `load_library`
(the document is turned into the file's YAML document and read by `plans.io`'s own readers),
so an invalid value reads e.g. ``seed.yaml: nodes[12].ball_dir: 120 deg is outside [-90, 90]
deg``, exactly what loading a file with that value would say.
"""
from __future__ import annotations

import math
import re
from typing import Any

import numpy as np

import plans
from plans import PlanError, PlanLibrary, TrajectoryPlan
from plans import io as plan_io
from plans import model as plan_model
from plans.triangulation import Triangulation

from .quickdoc import read_header  # noqa: F401  (the file's header comment; also used here)

NODE_KEYS = plan_io.NODE_KEYS


class DocumentError(ValueError):
    """A request's document is not shaped like a document (not a plan's fault: a client's)."""


# ---------------------------------------------------------------- file -> document

def to_document(obj: TrajectoryPlan | PlanLibrary, name: str, header: str = "") -> dict:
    """A plan or library as the page's document (degrees, file rounding)."""
    if isinstance(obj, TrajectoryPlan):
        doc = plan_io.plan_document(obj)
        return {"kind": "plan", "name": name, "header": header, "metadata": doc["metadata"],
                "nodes": [[n[k] for k in NODE_KEYS] for n in doc["nodes"]]}
    doc = plan_io.library_document(obj)
    cells = doc["cells"]
    positions = [[n["x"], n["y"]] for n in cells[0]["nodes"]]
    return {"kind": "library", "name": name, "header": header, "metadata": doc["metadata"],
            "positions": positions,
            "cells": [{"obstacle": c["obstacle"], "metadata": c.get("metadata", {}),
                       "values": [[n["accel"], n["body_dir"], n["ball_dir"]] for n in c["nodes"]]}
                      for c in cells]}


def read_document(path, name: str) -> dict:
    """A file as a page document, checked by `plans.io`'s readers (the same messages as
    `plans.load`, naming the file by ``name``); plans on `QuickTriangulation` (no grid to build:
    the page opens sooner)."""
    from pathlib import Path
    try:
        fdoc = plan_io._read(path)
    except PlanError as exc:             # named by the file name, as the rest
        msg = str(exc)
        raise PlanError(name + msg[len(str(path)):] if msg.startswith(str(path)) else msg,
                        path=name) from None
    text = Path(path).read_text(encoding="utf-8")
    kind = fdoc.get("kind")
    if kind == "plan":
        obj = plan_from_file_document(fdoc, name, quick=True)
    elif kind == "library":
        obj = library_from_file_document(fdoc, name, quick=True)
    else:
        raise PlanError(f"{name}: kind: must be 'plan' or 'library', got {kind!r}", path=name)
    return to_document(obj, name, read_header(text))


# ---------------------------------------------------------------- document -> file document

def _rows(v: Any, width: int, what: str) -> list:
    if not isinstance(v, list):
        raise DocumentError(f"{what} must be a list of [{width} numbers] rows")
    for i, r in enumerate(v):
        if not isinstance(r, list) or len(r) != width:
            raise DocumentError(f"{what}[{i}] must be a list of {width} values")
    return v


def _meta(doc: dict, key: str = "metadata") -> Any:
    m = doc.get(key, {})
    return {} if m is None else m


def kind_of(doc: Any) -> str:
    if not isinstance(doc, dict):
        raise DocumentError("document must be a JSON object with kind 'plan' or 'library'")
    kind = doc.get("kind")
    if kind not in ("plan", "library"):
        raise DocumentError(f"document kind must be 'plan' or 'library', got {kind!r}")
    return kind


def file_document(doc: dict) -> dict:
    """The YAML document (as in the file) of a page document; shape errors raise DocumentError."""
    kind = kind_of(doc)
    if kind == "plan":
        nodes = _rows(doc.get("nodes"), 5, "nodes")
        return {"format": plan_io.FORMAT, "kind": "plan", "metadata": _meta(doc),
                "nodes": [dict(zip(NODE_KEYS, r)) for r in nodes]}
    positions, cells = _library_parts(doc)
    out = [file_cell(c, i, positions) for i, c in enumerate(cells)]
    return {"format": plan_io.FORMAT, "kind": "library", "metadata": _meta(doc), "cells": out}


def _library_parts(doc: dict) -> tuple[list, list]:
    positions = _rows(doc.get("positions"), 2, "positions")
    cells = doc.get("cells")
    if not isinstance(cells, list):
        raise DocumentError("cells must be a list of {obstacle, metadata, values}")
    return positions, cells


def file_cell(c: Any, i: int, positions: list) -> dict:
    """Cell ``i`` of a page library document as the file's cell (obstacle, metadata, nodes)."""
    if not isinstance(c, dict):
        raise DocumentError(f"cells[{i}] must be an object with obstacle and values")
    if c.get("values") is None:
        raise DocumentError(f"cells[{i}].values: not loaded yet (a library opened with "
                            "/api/open?lazy=1: fetch its cells with /api/cells first)")
    values = _rows(c.get("values"), 3, f"cells[{i}].values")
    if len(values) != len(positions):
        raise DocumentError(f"cells[{i}].values has {len(values)} rows but there are "
                            f"{len(positions)} node positions")
    cell = {"obstacle": c.get("obstacle")}
    if _meta(c):
        cell["metadata"] = _meta(c)
    cell["nodes"] = [dict(zip(NODE_KEYS, list(p) + list(v))) for p, v in zip(positions, values)]
    return cell


# ---------------------------------------------------------------- a quick plan for drawing

class QuickTriangulation(Triangulation):
    """The same Delaunay triangulation and weights as `plans.Triangulation`, without its
    point-location grid: that grid makes a query fast but costs ~100 ms to build for 200 nodes,
    and every move of a node makes a new node set. Points are located with scipy's
    ``find_simplex`` instead (a point exactly on an edge may take the neighbouring triangle,
    where eq. (1), not continuous across edges, differs). Drawing only: saving, PLAY and
    EVOLVE use `plans.TrajectoryPlan` as it is."""

    def _build_grid(self) -> None:
        pass

    def _locate(self, q, bary: bool = True):
        simplex = self._delaunay.find_simplex(q).astype(np.intp)
        if not bary:
            return simplex, None
        b = np.zeros((len(q), 3))
        inside = simplex >= 0
        b[inside] = self._barycentric(q[inside], simplex[inside])
        return simplex, b

    def _weights_exact_one(self, x, y, method="idw"):
        return None                       # the batch path (no grid here)

    def weights_one(self, x, y, method="idw"):
        idx, w = self.weights(np.array([[x, y]], float), method)
        return tuple(int(i) for i in idx[0]), tuple(float(v) for v in w[0])


def quick_plan(positions, accel, body_dir, ball_dir, metadata=None) -> TrajectoryPlan:
    """`TrajectoryPlan(...)`'s checks and messages (`plans.model`), on a `QuickTriangulation`."""
    pos = plan_model._array("positions", positions, 2)
    arrays = {f: plan_model._array(f, v, 1)
              for f, v in zip(plan_model.FIELDS, (accel, body_dir, ball_dir))}
    for f, a in arrays.items():
        if len(a) != len(pos):
            raise PlanError(f"{f} has {len(a)} values but there are {len(pos)} nodes", field=f)
    plan_model._validate(pos, arrays)
    return TrajectoryPlan._trusted(QuickTriangulation(pos), arrays["accel"], arrays["body_dir"],
                                   arrays["ball_dir"], metadata)


def _plan_from(nodes, metadata, where: str, key: str, quick: bool = False) -> TrajectoryPlan:
    """`plans.io._plan_from` (the same checks and messages); ``quick``: on `quick_plan`."""
    if not quick:
        return plan_io._plan_from(nodes, metadata, where, key)
    if not isinstance(nodes, list):
        raise PlanError(f"{where}: {key}: must be a list of nodes", path=where)
    rows = np.empty((len(nodes), 5))
    for i, node in enumerate(nodes):
        nk = f"{key}[{i}]"
        if not isinstance(node, dict):
            raise PlanError(f"{where}: {nk}: must be a mapping with {', '.join(NODE_KEYS)}", path=where)
        plan_io._check_keys(node, set(NODE_KEYS), set(NODE_KEYS), where, nk + ".")
        for j, f in enumerate(NODE_KEYS):
            v = node[f]
            if not plan_io._is_number(v):
                raise PlanError(f"{where}: {nk}.{f}: must be a number, got {v!r}", path=where)
            rows[i, j] = v
    try:
        return quick_plan(rows[:, :2], rows[:, 2], np.radians(rows[:, 3]), np.radians(rows[:, 4]),
                          metadata)
    except PlanError as exc:
        at = f"{key}[{exc.node}].{exc.field}" if exc.node is not None else key
        raise PlanError(f"{where}: {at}: {exc.detail}", path=where, node=exc.node,
                        field=exc.field, detail=exc.detail) from None


# ---------------------------------------------------------------- validation (plans.io's readers)

def plan_from_file_document(fdoc: dict, where: str, quick: bool = False) -> TrajectoryPlan:
    """`plans.load_plan` after its YAML read: the same checks, the same messages."""
    plan_io._check_header(fdoc, "plan", where)
    plan_io._check_keys(fdoc, {"format", "kind", "metadata", "nodes"}, {"nodes"}, where, "")
    return _plan_from(fdoc["nodes"], plan_io._metadata(fdoc, where, "metadata"), where, "nodes", quick)


def cell_plan(cell: dict, i: int, where: str, quick: bool = False) -> TrajectoryPlan:
    """The plan of ``cell``, cell ``i`` of a library file document, checked as
    `plans.load_library` does."""
    key = f"cells[{i}]"
    ob = cell["obstacle"]
    if (not isinstance(ob, list) or len(ob) != 2
            or not all(plan_io._is_number(v) and math.isfinite(v) for v in ob)):
        raise PlanError(f"{where}: {key}.obstacle: must be [x, y], two finite numbers (metres)",
                        path=where)
    return _plan_from(cell["nodes"], plan_io._metadata(cell, where, key + ".metadata"),
                      where, key + ".nodes", quick)


def library_from_file_document(fdoc: dict, where: str, quick: bool = False) -> PlanLibrary:
    """`plans.load_library` after its YAML read: the same checks, the same messages."""
    plan_io._check_header(fdoc, "library", where)
    plan_io._check_keys(fdoc, {"format", "kind", "metadata", "cells"}, {"cells"}, where, "")
    cells = fdoc["cells"]
    if not isinstance(cells, list) or not cells:
        raise PlanError(f"{where}: cells: must be a non-empty list of cells", path=where)
    obstacles, cell_plans = [], []
    for i in range(len(cells)):
        plan = cell_plan(cells[i], i, where, quick)
        if cell_plans and not np.array_equal(plan.positions, cell_plans[0].positions):
            p0 = cell_plans[0].positions
            j = int(np.argmax((plan.positions != p0).any(axis=1))) if len(plan) == len(p0) \
                else min(len(plan), len(p0))
            raise PlanError(f"{where}: cells[{i}].nodes[{j}]: node positions differ from cells[0]'s; "
                            "all cells of a library share one node set", path=where)
        obstacles.append([float(v) for v in cells[i]["obstacle"]])
        cell_plans.append(plan)
    try:
        return PlanLibrary(obstacles, cell_plans, plan_io._metadata(fdoc, where, "metadata"))
    except PlanError as exc:
        key = f"cells[{exc.node}].obstacle: " if exc.node is not None else ""
        raise PlanError(f"{where}: {key}{exc}", path=where) from None


def build(doc: dict) -> TrajectoryPlan | PlanLibrary:
    """The validated plan or library of a page document (PlanError / DocumentError)."""
    fdoc = file_document(doc)
    where = str(doc.get("name") or "document")
    if fdoc["kind"] == "plan":
        return plan_from_file_document(fdoc, where)
    return library_from_file_document(fdoc, where)


def build_view_plan(doc: dict, cell: int | None = None, obstacle=None,
                    quick: bool = False) -> TrajectoryPlan:
    """The plan a view shows: the document's plan; a library's cell ``cell`` (only that cell
    checked, and needed: the others may be not loaded yet); or, with ``obstacle`` (field
    frame), the library's blend there. ``quick``: on a `QuickTriangulation` (for drawing)."""
    where = str(doc.get("name") or "document")
    if kind_of(doc) == "plan":
        return plan_from_file_document(file_document(doc), where, quick)
    if obstacle is not None:
        return library_from_file_document(file_document(doc), where).blend(obstacle)
    positions, cells = _library_parts(doc)
    n = len(cells)
    if not isinstance(cell, int) or isinstance(cell, bool) or not 0 <= cell < n:
        raise DocumentError(f"cell must be an index in [0, {n - 1}], got {cell!r}")
    return cell_plan(file_cell(cells[cell], cell, positions), cell, where, quick)


def error_json(exc: PlanError) -> dict:
    """A PlanError for the page: the message, and the node index and field it names."""
    msg = str(exc)
    node, field = exc.node, exc.field
    m = re.search(r"(?:nodes|\.nodes)\[(\d+)\]\.(\w+):", msg)
    if m:
        node, field = int(m.group(1)), m.group(2)
    m2 = re.search(r"cells\[(\d+)\]", msg)
    return {"message": msg, "node": node, "field": field,
            "cell": int(m2.group(1)) if m2 else None}


# ---------------------------------------------------------------- views

def view(plan: TrajectoryPlan, spacing: float | None = None, max_points: int = 1600,
         margin: float = 2.0) -> dict:
    """What the page draws besides the nodes: the Delaunay triangles and the interpolated
    plan (eq. 1) on a grid over the nodes' box plus ``margin`` m."""
    tri = plan.triangulation
    pos = plan.positions
    lo = pos.min(axis=0) - margin
    hi = pos.max(axis=0) + margin
    w, h = hi - lo
    if spacing is None:
        spacing = max(math.sqrt(w * h / max_points), 0.25)
    nx = max(int(w / spacing) + 1, 2)
    ny = max(int(h / spacing) + 1, 2)
    xs = lo[0] + 0.5 * (w - spacing * (nx - 1)) + spacing * np.arange(nx)
    ys = lo[1] + 0.5 * (h - spacing * (ny - 1)) + spacing * np.arange(ny)
    gx, gy = np.meshgrid(xs, ys)
    pts = np.stack([gx.ravel(), gy.ravel()], axis=1)
    v = plan.query(pts)
    return {"triangles": tri.simplices.tolist(),
            "field": {"x0": float(xs[0]), "y0": float(ys[0]), "nx": nx, "ny": ny,
                      "spacing": spacing,          # point k = (x0 + (k % nx) * spacing, y0 + (k // nx) * spacing)
                      "accel": np.round(v.accel, 3).tolist(),
                      "body_dir": np.round(np.degrees(v.body_dir), 1).tolist(),
                      "ball_dir": np.round(np.degrees(v.ball_dir), 1).tolist()}}


def node_rows(plan: TrajectoryPlan) -> list:
    """A plan's nodes as [x, y, accel, body_dir, ball_dir] rows (degrees, file rounding)."""
    return [[n[k] for k in NODE_KEYS] for n in plan_io.plan_document(plan)["nodes"]]


def query(plan: TrajectoryPlan, points) -> list:
    """Interpolated [accel, body_dir, ball_dir] (degrees, file rounding) at plan-frame points."""
    p = np.asarray(points, float).reshape(-1, 2)
    v = plan.query(p)
    return [[round(float(a), 6), round(math.degrees(b), 4), round(math.degrees(c), 4)]
            for a, b, c in zip(v.accel, v.body_dir, v.ball_dir)]


def save(doc: dict, path, source=None) -> TrajectoryPlan | PlanLibrary:
    """Validate and write atomically with `plans.save_plan` / `save_library` (the file's
    header kept; ``source``: the file the page opened, whose metadata number types are kept,
    `file_numbers`); nothing is written when the document is invalid."""
    if source is not None:
        from .filenumbers import file_numbers
        doc = file_numbers(doc, source)
    obj = build(doc)
    header = str(doc.get("header") or "")
    if isinstance(obj, TrajectoryPlan):
        plans.save_plan(obj, path, header=header)
    else:
        plans.save_library(obj, path, header=header)
    return obj
