"""Plan and library files: YAML a person can read and edit, degrees in the file.

Plan file::

    format: 1
    kind: plan
    metadata: {source: hand-designed seed, ...}     # free mapping; no timestamp
    nodes:
      - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 14.0, ball_dir: 0.0}

Library file: ``kind: library``, ``metadata``, and ``cells``, each ``{obstacle: [x, y],
metadata: {...}, nodes: [...]}`` with the node list of a plan file; every cell has the same
node positions. Angles are degrees (rounded to 1e-4 deg), accel a fraction (1e-6): saving what
was loaded gives the same bytes. Reads use the safe loader only (``yaml.safe_load``'s
SafeLoader, or its C build CSafeLoader); writes are atomic.
"""
from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from .errors import PlanError
from .library import PlanLibrary
from .model import TrajectoryPlan

FORMAT = 1
#: yaml.safe_load's loader (SafeLoader), libyaml's C build of it when PyYAML has one: a
#: library file loads in 0.2 s instead of 2 s (11 players start at once).
_safe_loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
NODE_KEYS = ("x", "y", "accel", "body_dir", "ball_dir")
_ANGLE_DIGITS = 4
_ACCEL_DIGITS = 6
_POS_DIGITS = 6


# ---------------------------------------------------------------- reading

def load_plan(path: str | os.PathLike) -> TrajectoryPlan:
    """Read a plan file. Raises PlanError naming the file, the key path and the fault."""
    doc = _read(path)
    where = str(path)
    _check_header(doc, "plan", where)
    _check_keys(doc, {"format", "kind", "metadata", "nodes"}, {"nodes"}, where, "")
    return _plan_from(doc["nodes"], _metadata(doc, where, "metadata"), where, "nodes")


def load_library(path: str | os.PathLike) -> PlanLibrary:
    """Read a library file. Raises PlanError naming the file, the key path and the fault."""
    doc = _read(path)
    where = str(path)
    _check_header(doc, "library", where)
    _check_keys(doc, {"format", "kind", "metadata", "cells"}, {"cells"}, where, "")
    cells = doc["cells"]
    if not isinstance(cells, list) or not cells:
        raise PlanError(f"{where}: cells: must be a non-empty list of cells", path=where)
    obstacles, plans = [], []
    for i, cell in enumerate(cells):
        key = f"cells[{i}]"
        if not isinstance(cell, dict):
            raise PlanError(f"{where}: {key}: must be a mapping with obstacle and nodes", path=where)
        _check_keys(cell, {"obstacle", "metadata", "nodes"}, {"obstacle", "nodes"}, where, key + ".")
        ob = cell["obstacle"]
        if (not isinstance(ob, list) or len(ob) != 2
                or not all(_is_number(v) and math.isfinite(v) for v in ob)):
            raise PlanError(f"{where}: {key}.obstacle: must be [x, y], two finite numbers (metres)",
                            path=where)
        plan = _plan_from(cell["nodes"], _metadata(cell, where, key + ".metadata"), where, key + ".nodes")
        if plans and not np.array_equal(plan.positions, plans[0].positions):
            j = int(np.argmax((plan.positions != plans[0].positions).any(axis=1))) \
                if len(plan) == len(plans[0]) else min(len(plan), len(plans[0]))
            raise PlanError(f"{where}: {key}.nodes[{j}]: node positions differ from cells[0]'s; "
                            "all cells of a library share one node set", path=where)
        obstacles.append([float(ob[0]), float(ob[1])])
        plans.append(plan)
    try:
        return PlanLibrary(obstacles, plans, _metadata(doc, where, "metadata"))
    except PlanError as exc:
        key = f"cells[{exc.node}].obstacle: " if exc.node is not None else ""
        raise PlanError(f"{where}: {key}{exc}", path=where) from None


def load(path: str | os.PathLike) -> TrajectoryPlan | PlanLibrary:
    """Read a plan or a library file, whichever it is."""
    doc = _read(path)
    kind = doc.get("kind")
    if kind == "library":
        return load_library(path)
    if kind == "plan":
        return load_plan(path)
    raise PlanError(f"{path}: kind: must be 'plan' or 'library', got {kind!r}", path=str(path))


def _read(path) -> dict:
    where = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise PlanError(f"{where}: no such file", path=where) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise PlanError(f"{where}: cannot read: {exc}", path=where) from None
    try:
        doc = yaml.load(text, Loader=_safe_loader)   # = yaml.safe_load, in C when available
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise PlanError(f"{where}: not valid YAML{at}: {problem}", path=where) from None
    if not isinstance(doc, dict):
        raise PlanError(f"{where}: must be a YAML mapping with format, kind and nodes/cells",
                        path=where)
    return doc


def _check_keys(d: dict, allowed: set, required: set, where: str, prefix: str) -> None:
    for k in d:
        if k not in allowed:
            raise PlanError(f"{where}: {prefix}{k}: unknown key (allowed: {', '.join(sorted(allowed))})",
                            path=where)
    for k in sorted(required):
        if k not in d:
            raise PlanError(f"{where}: {prefix}{k}: missing", path=where)


def _check_header(doc: dict, kind: str, where: str) -> None:
    for k in ("format", "kind"):
        if k not in doc:
            raise PlanError(f"{where}: {k}: missing", path=where)
    if doc["format"] != FORMAT or isinstance(doc["format"], bool):
        raise PlanError(f"{where}: format: unsupported version {doc['format']!r} (this reader knows {FORMAT})",
                        path=where)
    if doc["kind"] != kind:
        raise PlanError(f"{where}: kind: expected {kind!r}, got {doc['kind']!r}", path=where)


def _metadata(d: dict, where: str, key: str) -> dict:
    m = d.get("metadata", {})
    if m is None:
        return {}
    if not isinstance(m, dict):
        raise PlanError(f"{where}: {key}: must be a mapping", path=where)
    return m


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _plan_from(nodes: Any, metadata: dict, where: str, key: str) -> TrajectoryPlan:
    if not isinstance(nodes, list):
        raise PlanError(f"{where}: {key}: must be a list of nodes", path=where)
    rows = np.empty((len(nodes), 5))
    for i, node in enumerate(nodes):
        nk = f"{key}[{i}]"
        if not isinstance(node, dict):
            raise PlanError(f"{where}: {nk}: must be a mapping with {', '.join(NODE_KEYS)}", path=where)
        _check_keys(node, set(NODE_KEYS), set(NODE_KEYS), where, nk + ".")
        for j, f in enumerate(NODE_KEYS):
            v = node[f]
            if not _is_number(v):
                raise PlanError(f"{where}: {nk}.{f}: must be a number, got {v!r}", path=where)
            rows[i, j] = v
    try:
        return TrajectoryPlan(rows[:, :2], rows[:, 2], np.radians(rows[:, 3]), np.radians(rows[:, 4]),
                              metadata)
    except PlanError as exc:
        at = f"{key}[{exc.node}].{exc.field}" if exc.node is not None else key
        raise PlanError(f"{where}: {at}: {exc.detail}", path=where, node=exc.node,
                        field=exc.field, detail=exc.detail) from None


# ---------------------------------------------------------------- writing

def plan_document(plan: TrajectoryPlan) -> dict:
    """The YAML document of a plan, as plain Python data."""
    return {"format": FORMAT, "kind": "plan", "metadata": _plain(plan.metadata),
            "nodes": _nodes(plan)}


def library_document(library: PlanLibrary) -> dict:
    """The YAML document of a library, as plain Python data."""
    cells = []
    for ob, plan in zip(library.obstacle_positions, library.plans):
        cell = {"obstacle": [_round(ob[0], _POS_DIGITS), _round(ob[1], _POS_DIGITS)]}
        if plan.metadata:
            cell["metadata"] = _plain(plan.metadata)
        cell["nodes"] = _nodes(plan)
        cells.append(cell)
    return {"format": FORMAT, "kind": "library", "metadata": _plain(library.metadata), "cells": cells}


def save_plan(plan: TrajectoryPlan, path: str | os.PathLike, header: str = "") -> None:
    """Write a plan file atomically (temporary file in the same folder, then rename)."""
    _write(path, plan_document(plan), header)


def save_library(library: PlanLibrary, path: str | os.PathLike, header: str = "") -> None:
    """Write a library file atomically (temporary file in the same folder, then rename)."""
    _write(path, library_document(library), header)


def _nodes(plan: TrajectoryPlan) -> list:
    out = []
    for (x, y), a, body, ball in zip(plan.positions, plan.accel, plan.body_dir, plan.ball_dir):
        out.append({"x": _round(x, _POS_DIGITS), "y": _round(y, _POS_DIGITS),
                    "accel": _round(a, _ACCEL_DIGITS),
                    "body_dir": _round(math.degrees(body), _ANGLE_DIGITS),
                    "ball_dir": _round(math.degrees(ball), _ANGLE_DIGITS)})
    return out


def _round(v: float, digits: int) -> float:
    r = round(float(v), digits)
    return 0.0 if r == 0 else r  # no "-0.0" in files


def _plain(v: Any) -> Any:
    """Metadata as plain YAML types (numpy scalars and arrays become numbers and lists)."""
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.ndarray):
        return _plain(v.tolist())
    if isinstance(v, np.generic):
        return v.item()
    return v


class _Dumper(yaml.SafeDumper):
    """Safe dumper: nodes as one-line flow mappings, everything else block style."""


def _represent_dict(dumper: yaml.SafeDumper, data: dict):
    flow = set(data) == set(NODE_KEYS)
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=flow)


def _represent_list(dumper: yaml.SafeDumper, data: list):
    flow = len(data) <= 8 and all(_is_number(x) or isinstance(x, str) for x in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_Dumper.add_representer(dict, _represent_dict)
_Dumper.add_representer(list, _represent_list)


def dumps(doc: dict, header: str = "") -> str:
    """YAML text of a document (``header`` lines become ``#`` comments at the top)."""
    body = yaml.dump(doc, Dumper=_Dumper, sort_keys=False, width=120, allow_unicode=True)
    lines = "".join(f"# {line}".rstrip() + "\n" for line in header.splitlines()) if header else ""
    return lines + body


def atomic_write(path: str | os.PathLike, write, mode: str = "w") -> None:
    """Write a file atomically: ``write(f)`` fills a temporary file in the same folder, which is
    then renamed over ``path`` (no partial file after a crash; the old file stays until then).
    ``mode`` "w" (text, UTF-8) or "wb"."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, mode, **({"encoding": "utf-8"} if "b" not in mode else {})) as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())          # mkstemp makes 0600; a plan file is shared
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _write(path, doc: dict, header: str) -> None:
    text = dumps(doc, header)
    atomic_write(path, lambda f: f.write(text))


__all__ = ["atomic_write", "load_plan", "save_plan", "load_library", "save_library", "load", "dumps",
           "plan_document", "library_document", "FORMAT"]
