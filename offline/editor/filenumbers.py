"""Saving through the page keeps the file's number types: the page's JavaScript has one kind of
number, so a file's metadata ``4.0`` comes back as ``4``; where the page's value equals the
file's, the file's is written (`file_numbers`), so saving an unchanged file changes nothing."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from plans import PlanError
from plans import io as plan_io

from . import lazylib


def file_numbers(doc: dict, source) -> dict:
    """``doc`` with the metadata's numbers typed as in the file ``source`` (the file the page
    opened) wherever their values are equal: the page's JavaScript has one kind of number, so
    the file's ``4.0`` comes back as ``4``, and saving an unchanged file must not change it. A
    value the page changed is kept as it is; an unreadable ``source`` changes nothing."""
    old = _file_metadata(source)
    if old is None:
        return doc
    meta, cell_metas = old
    out = dict(doc, metadata=_typed_as(doc.get("metadata") or {}, meta))
    cells = doc.get("cells")
    if (doc.get("kind") == "library" and isinstance(cells, list) and cell_metas is not None
            and len(cells) == len(cell_metas)):
        out["cells"] = [dict(c, metadata=_typed_as(c.get("metadata") or {}, m))
                        if isinstance(c, dict) else c for c, m in zip(cells, cell_metas)]
    return out


def _typed_as(new: Any, old: Any) -> Any:
    """``new`` with ``old``'s number types where the two are equal, recursively."""
    if isinstance(new, dict) and isinstance(old, dict):
        return {k: _typed_as(v, old[k]) if k in old else v for k, v in new.items()}
    if isinstance(new, list) and isinstance(old, list) and len(new) == len(old):
        return [_typed_as(a, b) for a, b in zip(new, old)]
    if type(new) in (int, float) and type(old) in (int, float) and new == old:
        return old
    return new


def _file_metadata(path) -> tuple | None:
    """(metadata, each cell's metadata or None for a plan) of the plan or library file at
    ``path`` as it is on disk (`plans.io`'s reader; the header and cell heads alone for a
    library in `plans.save_library`'s layout); None when it cannot be read."""
    path = Path(path)
    lib = lazylib.open_file(path, path.name)
    if lib is not None:
        return lib.metadata, [m for _, m in lib.heads]
    try:
        fdoc = plan_io._read(path)           # the project's reader (safe_load, a dict)
    except PlanError:
        return None
    cells = fdoc.get("cells")
    cell_metas = ([c.get("metadata", {}) if isinstance(c, dict) else None for c in cells]
                  if isinstance(cells, list) else None)
    return fdoc.get("metadata", {}), cell_metas
