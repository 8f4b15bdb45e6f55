"""A plan or library file as the page's document, without numpy: the standard library and PyYAML.

The file is read with ``yaml.safe_load`` and checked conservatively: a file that is valid with
a margin gives the same document as `offline.editor.document.read_document` (same rounding:
``math.radians`` / ``math.degrees`` are numpy's ``x * (pi / 180)`` / ``x * (180 / pi)``);
anything else -- an invalid value, a value within 1e-9 of a range's end, a repeated position,
nodes near one line, NaN, ... -- is None, and ``plans.io``'s readers give the error with their
own message. `offline.editor.lazylib` builds a library's document from the same pieces, one
cell at a time.
"""
from __future__ import annotations

import math
from pathlib import Path

FORMAT = 1
NODE_KEYS = ("x", "y", "accel", "body_dir", "ball_dir")
CELL_KEYS = {"obstacle", "metadata", "nodes"}


def num(v) -> bool:
    """A finite int or float (not a bool)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _round(v: float, digits: int) -> float:
    r = round(float(v), digits)
    return 0.0 if r == 0 else r


def plain(v):
    """Metadata as the page holds it (string keys, lists for tuples)."""
    if isinstance(v, dict):
        return {str(k): plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    return v


def meta(d: dict) -> dict | None:
    """``d``'s metadata mapping ({} when absent or null), or None when it is not a mapping."""
    m = d.get("metadata", {})
    if m is None:
        return {}
    return m if isinstance(m, dict) else None


def node_rows(nodes) -> list | None:
    """[[x, y, accel, body_dir_rad, ball_dir_rad], ...] of a valid node list (float, as numpy
    would hold them), or None."""
    if not isinstance(nodes, list) or len(nodes) < 3:
        return None
    out = []
    for n in nodes:
        if not isinstance(n, dict) or len(n) != 5 or any(k not in n for k in NODE_KEYS):
            return None
        v = [n[k] for k in NODE_KEYS]
        if not all(num(e) for e in v):
            return None
        x, y, a, b, c = (float(e) for e in v)
        if not (0.0 <= a <= 1.0 and -90.0 <= b <= 90.0 and -90.0 <= c <= 90.0):
            return None
        out.append([x, y, a, math.radians(b), math.radians(c)])
    pts = [(r[0], r[1]) for r in out]
    if len(set(pts)) != len(pts):
        return None
    n = len(pts)
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    syy = sum((p[1] - my) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    tr, det = sxx + syy, sxx * syy - sxy * sxy
    disc = math.sqrt(max(tr * tr / 4 - det, 0.0))
    s0 = math.sqrt(max(tr / 2 + disc, 0.0))
    s1 = math.sqrt(max(tr / 2 - disc, 0.0))
    if s1 <= 1e-6 * max(s0, 1.0):        # plans: s1 <= 1e-9 * max(s0, 1) is "on one line"
        return None
    return out


def doc_rows(rows) -> list:
    """Node rows in degrees with the file's rounding (as `plans.io` writes them)."""
    return [[_round(x, 6), _round(y, 6), _round(a, 6), _round(math.degrees(b), 4),
             _round(math.degrees(c), 4)] for x, y, a, b, c in rows]


def read_header(text: str) -> str:
    """The ``# `` comment lines at the top of a file, as `plans.save_plan`'s ``header``."""
    lines = []
    for line in text.splitlines():
        if line.startswith("#"):
            lines.append(line[2:] if line.startswith("# ") else line[1:])
        else:
            break
    return "\n".join(lines)


def file_head(fdoc, kind: str) -> dict | None:
    """The checked metadata of a file document of ``kind`` (format 1, known keys), or None."""
    if not isinstance(fdoc, dict) or fdoc.get("format") != FORMAT or isinstance(fdoc.get("format"), bool):
        return None
    keys = {"format", "kind", "metadata", "nodes" if kind == "plan" else "cells"}
    if fdoc.get("kind") != kind or set(fdoc) - keys:
        return None
    return meta(fdoc)


def cell_head(cell) -> tuple | None:
    """((x, y), metadata) of a library cell with valid obstacle and metadata, or None."""
    if not isinstance(cell, dict) or set(cell) - CELL_KEYS or "obstacle" not in cell:
        return None
    ob = cell["obstacle"]
    if not isinstance(ob, list) or len(ob) != 2 or not all(num(v) for v in ob):
        return None
    m = meta(cell)
    return None if m is None else ((float(ob[0]), float(ob[1])), m)


def cell_entry(obstacle, metadata: dict, rows) -> dict:
    """A cell of the page's library document (``values`` None: not read yet)."""
    return {"obstacle": [_round(obstacle[0], 6), _round(obstacle[1], 6)],
            "metadata": plain(metadata),
            "values": None if rows is None else [r[2:] for r in doc_rows(rows)]}


def library_document(name: str, header: str, metadata: dict, first_rows, cells: list) -> dict:
    """The page's library document (``_rows``: cell 0's node rows, for the first view)."""
    return {"kind": "library", "name": name, "header": header, "metadata": plain(metadata),
            "positions": [r[:2] for r in doc_rows(first_rows)], "cells": cells, "_rows": first_rows}


def read_document(path, name: str) -> dict | None:
    """The page document of a valid plan or library file (as `document.read_document`), with
    ``_rows`` (a plan's, or a library's cell 0's, node values as floats, radians) for the
    first view; None for anything this module does not vouch for."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeError):
        return None
    return document_from_text(text, name)


def document_from_text(text: str, name: str) -> dict | None:
    """`read_document` of a file's text (one ``yaml.safe_load`` of all of it)."""
    import yaml
    try:
        fdoc = yaml.safe_load(text)
    except yaml.YAMLError:
        return None
    kind = fdoc.get("kind") if isinstance(fdoc, dict) else None
    m = file_head(fdoc, kind) if kind in ("plan", "library") else None
    if m is None:
        return None
    header = read_header(text)
    if kind == "plan":
        rows = node_rows(fdoc.get("nodes"))
        if rows is None:
            return None
        return {"kind": "plan", "name": name, "header": header, "metadata": plain(m),
                "nodes": doc_rows(rows), "_rows": rows}
    cells = fdoc.get("cells")
    if not isinstance(cells, list) or not cells:
        return None
    out, obstacles, first = [], [], None
    for cell in cells:
        head = cell_head(cell)
        rows = node_rows(cell.get("nodes")) if head is not None else None
        if rows is None:
            return None
        if first is None:
            first = rows
        elif [r[:2] for r in rows] != [r[:2] for r in first]:
            return None
        obstacles.append(head[0])
        out.append(cell_entry(head[0], head[1], rows))
    if len(set(obstacles)) != len(obstacles):
        return None
    return library_document(name, header, m, first, out)
