"""A library file read one cell at a time: its first view parses only what it shows.

``yaml.safe_load`` (pure Python: the project reads YAML with safe_load only) takes ~1.5 s for
the shipped 35-cell library, nearly all of it in the cells' node lists. A file in the exact
layout `plans.save_library` writes is cut into pieces at its line structure::

    # header comment lines
    format: 1
    kind: library
    metadata: ...            (``metadata: {}``, or ``metadata:`` and lines indented by 2)
    cells:
    - obstacle: [x, y]       <- cell i's head: this line, then optionally
      metadata: ...             ``  metadata:`` and lines indented by 4
      nodes:
      - {x: .., y: .., accel: .., body_dir: .., ball_dir: ..}   <- node lines, one per node

and each piece is read by ``yaml.safe_load`` on its own: at opening the header, every cell's
head (obstacle and metadata) and cell 0 (about 5 % of the text); any other cell when the page
asks for it. Why the pieces read alone are the full parse: a piece that parses alone ends
outside any quoted scalar, flow collection or block scalar, so the next piece starts at a
line the full parse also reads from a clean state; node lines are single-line flow mappings of
plain tokens (no quotes, anchors, aliases, tags or comments), and no ``&`` anywhere outside
them rules out anchors (an alias then fails in both parses). Anything else -- a comment among
the cells, a blank line, another key order, flow style, CR line ends, a ``&`` -- is not this
layout: `open_text` gives None and the whole file is read by one ``safe_load`` as before.

A cell that does not read here (not valid YAML on its own, a doubtful value, node positions
other than cell 0's) raises `Doubtful`: the server then reads the whole file with `plans.io`
and answers with its values or with PlanError's own message, as an opening does.
"""
from __future__ import annotations

import hashlib
import re
import threading
from pathlib import Path

from . import quickdoc

_TOKEN = r"[-+.0-9A-Za-z_]+"
NODE_LINE = re.compile(r"  - \{x: %s, y: %s, accel: %s, body_dir: %s, ball_dir: %s\}" % ((_TOKEN,) * 5))
OBSTACLE_LINE = re.compile(r"- obstacle: \[%s, %s\]" % (_TOKEN, _TOKEN))
_HEADER_KEYS = ("format: 1", "kind: library")


class Doubtful(Exception):
    """A cell this module does not vouch for: let `plans.io` read the whole file."""


class Layout:
    """A library file's text cut into pieces: ``header`` (up to ``cells:``), and per cell its
    ``heads`` (obstacle and metadata lines) and ``bodies`` (``  nodes:`` and the node lines)."""

    def __init__(self, header: str, heads: tuple, bodies: tuple) -> None:
        self.header, self.heads, self.bodies = header, heads, bodies


def split(text: str) -> Layout | None:
    """The pieces of ``text`` when it is in `plans.save_library`'s exact layout, else None."""
    if "\r" in text or not text.endswith("\n"):
        return None
    lines = text[:-1].split("\n")
    top = k = _skip(lines, 0, lambda x: x.startswith("#"))   # after the comment lines
    if tuple(lines[k:k + 2]) != _HEADER_KEYS:
        return None
    k += 2
    if k < len(lines) and lines[k] == "metadata: {}":
        k += 1
    elif k < len(lines) and lines[k] == "metadata:":
        k = _block(lines, k, "  ")
    else:
        return None
    if k is None or k >= len(lines) or lines[k] != "cells:":
        return None
    if "&" in "\n".join(lines[top:k]):
        return None
    header = "".join(line + "\n" for line in lines[:k + 1])
    k += 1
    heads, bodies = [], []
    while k < len(lines):
        piece = _cell(lines, k)
        if piece is None:
            return None
        head, body, k = piece
        heads.append(head)
        bodies.append(body)
    return Layout(header, tuple(heads), tuple(bodies)) if heads else None


def _cell(lines: list, k: int) -> tuple | None:
    """(head, body, next line) of the cell starting at line ``k``, or None (not the layout)."""
    start = k
    if not OBSTACLE_LINE.fullmatch(lines[k]):
        return None
    k += 1
    if k < len(lines) and lines[k] == "  metadata:":
        k = _block(lines, k, "    ")
        if k is None:
            return None
    head = lines[start:k]
    if k >= len(lines) or lines[k] != "  nodes:" or "&" in "\n".join(head):
        return None
    end = _skip(lines, k + 1, NODE_LINE.fullmatch)
    if end == k + 1 or (end < len(lines) and not lines[end].startswith("- ")):
        return None
    return "".join(x + "\n" for x in head), "".join(x + "\n" for x in lines[k:end]), end


def _skip(lines: list, k: int, keep) -> int:
    """The first line from ``k`` on that ``keep`` does not accept."""
    while k < len(lines) and keep(lines[k]):
        k += 1
    return k


def _block(lines: list, k: int, indent: str) -> int | None:
    """The line after the block that key line ``k`` opens (its lines start with ``indent``;
    at least one), or None."""
    end = _skip(lines, k + 1, lambda x: x.startswith(indent))
    return end if end > k + 1 else None


def _load(text: str):
    import yaml
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError:
        return None


class LazyLibrary:
    """A canonical library file's document, its cells' values read on request (thread-safe).

    ``parsed``: the cells whose node lists were read so far (cell 0 at opening)."""

    def __init__(self, text: str, name: str, path, layout: Layout, metadata: dict,
                 heads: list, rows0: list) -> None:
        self.text, self.name, self.path = text, name, Path(path)
        self.layout = layout
        self.token = hashlib.sha256(f"{name}\0{text}".encode()).hexdigest()[:20]
        self.metadata = metadata
        self.heads = heads                      # [((x, y), metadata)] per cell
        self.rows0 = rows0
        self.positions = [r[:2] for r in rows0]
        self.values: dict = {0: quickdoc.cell_entry(*heads[0], rows0)["values"]}
        self.parsed = {0}
        self.lock = threading.Lock()

    def document(self) -> dict:
        """The page document with cell 0's values and ``values: None`` for cells not read yet;
        ``_rows``: cell 0's node rows (for its first view)."""
        cells = [quickdoc.cell_entry(ob, m, None) for ob, m in self.heads]
        with self.lock:                     # (another request may be reading a cell)
            values = dict(self.values)
        for i, v in values.items():
            cells[i]["values"] = v
        return quickdoc.library_document(self.name, quickdoc.read_header(self.text), self.metadata,
                                         self.rows0, cells)

    def cell_values(self, i: int) -> list:
        """Cell ``i``'s [accel, body_dir, ball_dir] rows (degrees, file rounding), read now if
        not yet; raises `Doubtful` when this module does not vouch for that cell."""
        with self.lock:
            if i in self.values:
                return self.values[i]
            got = _load(self.layout.heads[i] + self.layout.bodies[i])
            self.parsed.add(i)
            cell = got[0] if isinstance(got, list) and len(got) == 1 else None
            head = quickdoc.cell_head(cell)
            rows = quickdoc.node_rows(cell.get("nodes")) if head is not None else None
            if (rows is None or head != self.heads[i]
                    or [r[:2] for r in rows] != self.positions):
                raise Doubtful(f"{self.name}: cells[{i}]")
            self.values[i] = quickdoc.cell_entry(head[0], head[1], rows)["values"]
            return self.values[i]

    def adopt(self, doc: dict) -> bool:
        """Take every cell's values from ``doc``, the whole file read by `plans.io`, if it is
        the document this library stands for (same header, positions, obstacles, metadata)."""
        mine = self.document()
        mine.pop("_rows")
        cells = doc.get("cells") or []
        same = (doc.get("kind") == "library" and len(cells) == len(mine["cells"])
                and all(doc.get(k) == mine[k] for k in ("name", "header", "metadata", "positions"))
                and all(c["obstacle"] == m["obstacle"] and c["metadata"] == m["metadata"]
                        for c, m in zip(cells, mine["cells"])))
        if same:
            with self.lock:
                self.values.update({i: c["values"] for i, c in enumerate(cells)})
        return same


def open_text(text: str, name: str, path) -> LazyLibrary | None:
    """A `LazyLibrary` of a library file's text in the canonical layout whose header, cell
    heads and cell 0 are valid as `quickdoc` checks them; None for anything else (read it whole)."""
    layout = split(text)
    if layout is None:
        return None
    fdoc = _load(layout.header)
    m = quickdoc.file_head(fdoc, "library")
    if m is None or fdoc.get("cells") is not None:
        return None
    heads = []
    for h in layout.heads:
        got = _load(h)
        head = quickdoc.cell_head(got[0]) if isinstance(got, list) and len(got) == 1 else None
        if head is None or "nodes" in got[0]:
            return None
        heads.append(head)
    if len({ob for ob, _ in heads}) != len(heads):
        return None
    first = _load(layout.heads[0] + layout.bodies[0])
    cell = first[0] if isinstance(first, list) and len(first) == 1 else None
    if quickdoc.cell_head(cell) != heads[0]:
        return None
    rows0 = quickdoc.node_rows(cell.get("nodes"))
    return None if rows0 is None else LazyLibrary(text, name, path, layout, m, heads, rows0)


def open_file(path, name: str) -> LazyLibrary | None:
    """`open_text` of a file (None when it cannot be read or is not a canonical library)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeError):
        return None
    return open_text(text, name, path)
