"""The editor's cold start: the opened file's document and first view without numpy or scipy.

`FirstView` reads the opened file while the browser loads the page: a library in
`plans.save_library`'s layout through `lazylib` (its header, cell heads and cell 0 only), any
other file through `quickdoc`; then `quickview` draws the first view. `quick_view` answers a
later ``/api/view`` the same way while `plans` is not imported yet. Each answers only what it
can vouch for (None: the `plans` path answers, with its own messages). `Libraries` keeps the
lazily read libraries the page fetches cells of (``/api/cells``).
"""
from __future__ import annotations

import threading
from collections import OrderedDict
from pathlib import Path

from . import lazylib, quickdoc, quickview


def _stat(p: Path):
    try:
        st = p.stat()
    except OSError:
        return None
    return (st.st_mtime_ns, st.st_size, st.st_ino)


class FirstView:
    """The opened file's (document, new, view, library) prepared in a thread; ``library`` is
    the `lazylib.LazyLibrary` when the document's cells are read lazily, else None."""

    def __init__(self, path: Path, name: str) -> None:
        self.path, self.name = path, name
        self.first: tuple | None = None      # (stat, document, new, view, library)
        self.ready = threading.Event()
        threading.Thread(target=self._prepare, daemon=True).start()

    def _prepare(self) -> None:
        try:
            stat = _stat(self.path)
            new = not self.path.exists()
            src = quickview.seed_path() if new else self.path
            text = Path(src).read_text(encoding="utf-8") if src is not None else None
            lib = lazylib.open_text(text, self.name, self.path) if text and not new else None
            doc = lib.document() if lib is not None else (
                quickdoc.document_from_text(text, self.name) if text is not None else None)
            if doc is not None:
                if new:                 # as `document.to_document(plans.seed_plan(), name)`
                    doc["header"] = ""
                    doc["metadata"] = {"source": "new plan, from the seed plan"}
                rows = doc.pop("_rows")
                self.first = (stat, doc, new, quickview.view(rows), lib)
        except Exception:               # noqa: BLE001 - the plans path answers instead
            self.first = None
        finally:
            self.ready.set()

    def get(self) -> tuple | None:
        """(document, new, view, library) if the file is as it was when prepared, else None."""
        if not self.ready.wait(10.0) or self.first is None:
            return None
        stat, *rest = self.first
        return tuple(rest) if _stat(self.path) == stat else None


class Libraries:
    """The lazily read libraries the page was given, by token (the last ``keep``)."""

    def __init__(self, keep: int = 8) -> None:
        self.keep = keep
        self._libs: OrderedDict = OrderedDict()
        self._lock = threading.Lock()

    def add(self, lib: lazylib.LazyLibrary) -> str:
        with self._lock:
            self._libs[lib.token] = self._libs.get(lib.token, lib)
            self._libs.move_to_end(lib.token)
            while len(self._libs) > self.keep:
                self._libs.popitem(last=False)
        return lib.token

    def get(self, token) -> lazylib.LazyLibrary | None:
        with self._lock:
            return self._libs.get(token)


def _view_rows(doc: dict, cell) -> list | None:
    """The [x, y, accel, body_dir, ball_dir] rows a view of ``doc`` (a plan, or a library's
    ``cell``) shows, when shaped as `document.build_view_plan` wants them; else None."""
    if doc.get("kind") == "plan":
        return doc.get("nodes")
    if doc.get("kind") != "library":
        return None
    cell = 0 if cell is None else cell
    cells, pos = doc.get("cells"), doc.get("positions")
    if (not isinstance(cell, int) or isinstance(cell, bool) or not isinstance(cells, list)
            or not 0 <= cell < len(cells) or not isinstance(cells[cell], dict)
            or not isinstance(pos, list)):
        return None
    c = cells[cell]
    values, cmeta, ob = c.get("values"), c.get("metadata", {}), c.get("obstacle")
    if (not isinstance(values, list) or len(values) != len(pos)
            or (cmeta is not None and not isinstance(cmeta, dict))
            or not isinstance(ob, list) or len(ob) != 2 or not all(quickdoc.num(v) for v in ob)
            or not all(isinstance(p, list) and len(p) == 2 for p in pos)
            or not all(isinstance(v, list) and len(v) == 3 for v in values)):
        return None
    return [p + v for p, v in zip(pos, values)]


def quick_view(body: dict, first: tuple | None) -> dict | None:
    """``/api/view`` without `plans` (a cold start's views), or None: let `plans` answer.
    ``first``: `FirstView.get`'s answer (its view when the page sends its document back)."""
    doc = body.get("document")
    if not isinstance(doc, dict) or body.get("blend"):
        return None
    if first is not None and first[2] is not None and body.get("cell") in (0, None) \
            and doc == first[0]:
        return dict(first[2], ok=True)      # the document the page was given, unchanged
    meta = doc.get("metadata", {})
    if meta is not None and not isinstance(meta, dict):
        return None
    rows = _view_rows(doc, body.get("cell", 0))
    if not isinstance(rows, list) or not all(isinstance(r, list) and len(r) == 5 for r in rows):
        return None
    nodes = quickdoc.node_rows([dict(zip(quickdoc.NODE_KEYS, r)) for r in rows])
    if nodes is None:
        return None
    out = quickview.view(nodes)
    if out is not None:
        out["ok"] = True
    return out
