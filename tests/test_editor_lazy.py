"""A library's first view reads only what it shows (offline.editor.lazylib): ``/api/open?lazy=1``
gives cell 0's values, ``/api/cells`` the others, each cell parsed by ``yaml.safe_load`` on its
own; the cells read that way are the full parse's, a file in any other layout is read whole, a
cell that does not read gives PlanError's message as opening the file did, and saving still
writes `plans.save_library`'s bytes."""
from __future__ import annotations

import http.client
import json
import re
import shutil
import threading
from pathlib import Path

import numpy as np
import pytest

import plans
from offline.editor import document as docmod
from offline.editor import lazylib, quickdoc
from offline.editor.server import EditorServer

SHIPPED = Path(plans.data_path("library.yaml"))


@pytest.fixture()
def folder(tmp_path):
    shutil.copy(SHIPPED, tmp_path / "library.yaml")
    return tmp_path


def _serve(path: Path) -> EditorServer:
    srv = EditorServer(path, port=0)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True).start()
    return srv


@pytest.fixture()
def server(folder):
    srv = _serve(folder / "library.yaml")
    yield srv
    srv.shutdown()
    srv.server_close()


def call(srv, method, path, body=None):
    conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=120)
    data = None if body is None else json.dumps(body).encode()
    conn.request(method, path, body=data, headers={"Content-Type": "application/json"})
    r = conn.getresponse()
    out = r.status, json.loads(r.read())
    conn.close()
    return out


def lazy_open(srv, name="library.yaml"):
    st, r = call(srv, "GET", f"/api/open?lazy=1&name={name}")
    assert st == 200, r
    return r["document"], r.get("cells_token")


def fetch(srv, doc, token, cells) -> None:
    st, r = call(srv, "GET", f"/api/cells?token={token}&cells={','.join(map(str, cells))}")
    assert st == 200, r
    for k, v in r["values"].items():
        doc["cells"][int(k)]["values"] = v


def full(path: Path, name="library.yaml") -> dict:
    return docmod.read_document(path, name)


def assembled(text: str, name="x.yaml") -> dict | None:
    """The document `lazylib` assembles cell by cell, or None (not the canonical layout)."""
    lib = lazylib.open_text(text, name, "unused")
    if lib is None:
        return None
    doc = lib.document()
    for i in range(len(doc["cells"])):
        doc["cells"][i]["values"] = lib.cell_values(i)
    return doc


def _small_library(metadata: dict, cell_meta: list, n_cells: int = 4) -> plans.PlanLibrary:
    lib = plans.load_library(SHIPPED)
    cells = [p.with_values(p.accel, p.body_dir, p.ball_dir) for p in lib.plans[:n_cells]]
    for p, m in zip(cells, cell_meta):
        p.metadata.clear()
        p.metadata.update(m)
    return plans.PlanLibrary(lib.obstacle_positions[:n_cells], cells, metadata)


# ---------------------------------------------------------------- the lazy path

def test_first_view_reads_cell_0_only_and_the_cells_equal_the_full_parse(server, folder):
    doc, token = lazy_open(server)
    assert token and [i for i, c in enumerate(doc["cells"]) if c["values"] is None] == list(range(1, 35))
    lib = server.libraries.get(token)
    assert lib.parsed == {0}
    st, v = call(server, "POST", "/api/view", {"document": doc, "cell": 0})
    assert st == 200 and v["ok"] and lib.parsed == {0}
    want = full(folder / "library.yaml")
    for i in (0, 1):                    # header, positions, obstacles, metadata: the full parse's
        assert {k: v for k, v in doc.items() if k != "cells"} == {k: v for k, v in want.items() if k != "cells"}
        assert doc["cells"][i]["obstacle"] == want["cells"][i]["obstacle"]
        assert doc["cells"][i]["metadata"] == want["cells"][i]["metadata"]
    fetch(server, doc, token, [17])
    assert lib.parsed == {0, 17} and doc["cells"][17] == want["cells"][17]
    st, v = call(server, "POST", "/api/view", {"document": doc, "cell": 17})
    assert st == 200 and v["ok"]
    ref = docmod.view(docmod.build_view_plan(want, cell=17, quick=True))
    assert v["field"] == ref["field"]
    fetch(server, doc, token, range(35))
    assert doc == want and lib.parsed == set(range(35))


def test_a_cell_not_read_yet_is_a_clear_error_and_nothing_is_written(server, folder):
    doc, token = lazy_open(server)
    before = (folder / "library.yaml").read_bytes()
    st, r = call(server, "POST", "/api/save", {"document": doc})
    assert st == 400 and "cells[1].values: not loaded yet" in r["error"]
    st, r = call(server, "POST", "/api/view", {"document": doc, "cell": 3})
    assert st == 400 and "cells[3].values: not loaded yet" in r["error"]
    st, r = call(server, "POST", "/api/view", {"document": doc, "blend": True, "obstacle": [1.0, 2.0]})
    assert st == 400 and "not loaded yet" in r["error"]
    assert (folder / "library.yaml").read_bytes() == before
    # an edit of the cell shown and PLAY of it need only that cell
    doc["cells"][0]["values"][5][0] = 0.5
    st, v = call(server, "POST", "/api/view", {"document": doc, "cell": 0})
    assert st == 200 and v["ok"]
    st, r = call(server, "POST", "/api/play", {"document": doc, "cell": 0, "starts": [{"x": -10, "y": 1}],
                                               "defender": "standing"})
    assert st == 200 and len(r["rollouts"]) == 1
    assert call(server, "GET", "/api/cells?token=nope&cells=1")[0] == 404
    for bad in ("", "1,x", "35", "-1"):
        st, r = call(server, "GET", f"/api/cells?token={token}&cells={bad}")
        assert st == 400 and "cell indices in [0, 34]" in r["error"], bad


def test_saving_a_lazily_read_library_writes_save_librarys_bytes(server, folder, tmp_path_factory):
    doc, token = lazy_open(server)
    fetch(server, doc, token, range(1, 35))
    st, r = call(server, "POST", "/api/save", {"document": doc})
    assert st == 200, r
    assert (folder / "library.yaml").read_bytes() == SHIPPED.read_bytes()
    doc["cells"][9]["values"][4] = [0.25, -12.5, 33.0]
    st, r = call(server, "POST", "/api/save", {"document": doc, "name": "edited.yaml"})
    assert st == 200, r
    lib = plans.load_library(SHIPPED)
    p = lib.plans[9]
    acc, body, ball = p.accel.copy(), p.body_dir.copy(), p.ball_dir.copy()
    acc[4], body[4], ball[4] = 0.25, np.radians(-12.5), np.radians(33.0)
    ref_lib = plans.PlanLibrary(lib.obstacle_positions,
                                [q if i != 9 else q.with_values(acc, body, ball) for i, q in enumerate(lib.plans)],
                                lib.metadata)
    ref = tmp_path_factory.mktemp("ref") / "edited.yaml"
    plans.save_library(ref_lib, ref, header=doc["header"])
    assert (folder / "edited.yaml").read_bytes() == ref.read_bytes()
    assert not [f for f in folder.iterdir() if f.name.endswith(".tmp")]


def test_cells_come_from_the_text_that_was_opened(server, folder):
    doc, token = lazy_open(server)
    lines = (folder / "library.yaml").read_text().split("\n")
    k = _first_node_line(lines, "- obstacle: [-30.0, 28.0]")       # a node line of cell 9
    lines[k] = re.sub(r"accel: [^,]+", "accel: 0.123", lines[k])
    assert "accel: 0.123" in lines[k]
    (folder / "library.yaml").write_text("\n".join(lines))
    want = full(SHIPPED)
    fetch(server, doc, token, [9])
    assert doc["cells"][9] == want["cells"][9]


# ---------------------------------------------------------------- which files go the lazy way

METADATA = [
    ({"generator": "t", "grid": [2, 2], "x_range": [-45.0, 45.0]}, [{"cell": 0}, {}, {"cell": 2}, {}]),
    ({}, [{}, {}, {}, {}]),
    ({"note": "a\n- obstacle: [1, 2]\n  nodes:\nz", "long": "word " * 40, "amp": "a & b", "star": "*x",
      "q": "it's \"quoted\"", "u": "\u00fc\u2202", "e": {}, "n": None, "big": list(range(12))},
     [{"note": "x\n\ny\n- obstacle: [0, 0]"}, {"deep": {"a": {"b": [1, 2, {"c": 3}]}}},
      {"long": "w " * 80, "amp": "&anchor-like"}, {"list": list(range(10)), "flag": True}]),
]


@pytest.mark.parametrize("k", range(len(METADATA)))
def test_save_librarys_files_assemble_to_the_full_parse(tmp_path, k):
    meta, cell_meta = METADATA[k]
    f = tmp_path / "lib.yaml"
    plans.save_library(_small_library(meta, cell_meta), f, header="a header\n\nthird line & more")
    text = f.read_text()
    want = quickdoc.document_from_text(text, "x.yaml")
    want.pop("_rows")
    got = assembled(text)
    if k < 2:                           # plain metadata: read cell by cell
        assert got is not None
    if got is not None:
        got.pop("_rows")
        assert got == want
    assert want == full(f, "x.yaml")


def _swap_keys(text: str, obstacle: str) -> str:
    """Cell ``obstacle``'s obstacle line moved after its metadata (valid YAML, another order)."""
    lines = text.split("\n")
    k = lines.index(f"- obstacle: {obstacle}")
    n = lines.index("  nodes:", k)
    return "\n".join(lines[:k] + ["- metadata:"] + lines[k + 2:n] + [f"  obstacle: {obstacle}"] + lines[n:])


def _hand_edits(text: str) -> dict:
    lines = text.split("\n")
    i = lines.index("cells:")
    c1 = "\n- obstacle: [-45.0, -14.0]\n"
    return {
        "comment among the cells": text.replace(c1, "\n# moved" + c1),
        "blank line": text.replace(c1, "\n" + c1),
        "no final newline": text.rstrip("\n"),
        "indented cells": "\n".join(lines[:i + 1] + ["  " + x if x else x for x in lines[i + 1:]]),
        "another key order": _swap_keys(text, "[-45.0, 0.0]"),
        "an alias": text.replace("    cell: 0\n", "    cell: &c 0\n", 1).replace("    cell: 1\n", "    cell: *c\n", 1),
        "a duplicate anchor": text.replace("    cell: 0\n", "    cell: &c 0\n", 1).replace("    cell: 1\n", "    cell: &c 1\n", 1),
        "a quoted scalar over a cell boundary": text.replace(
            "    cell: 0\n", "    cell: 0\n    note: \"open\n", 1).replace(
            "    cell: 1\n", "    x: \"\n    cell: 1\n", 1),
        "flow cells": text.replace("cells:\n", "cells: []\nextra:\n", 1),
        "document start": "---\n" + text,
    }


@pytest.mark.parametrize("edit", list(_hand_edits(SHIPPED.read_text())))
def test_hand_edited_libraries_are_read_whole(server, folder, edit):
    text = _hand_edits(SHIPPED.read_text())[edit]
    assert lazylib.open_text(text, "h.yaml", "unused") is None
    (folder / "h.yaml").write_bytes(text.encode())
    try:
        want = full(folder / "h.yaml", "h.yaml")
    except plans.PlanError as exc:      # not a valid library: opening says what plans.io says
        st, r = call(server, "GET", "/api/open?lazy=1&name=h.yaml")
        assert st == 422 and r["error"] == str(exc)
        return
    doc, token = lazy_open(server, "h.yaml")
    assert token is None and doc == want


def test_crlf_line_ends_read_as_the_full_parse_does(server, folder):
    text = SHIPPED.read_text()
    assert lazylib.open_text(text.replace("\n", "\r\n"), "c.yaml", "unused") is None
    (folder / "c.yaml").write_bytes(text.replace("\n", "\r\n").encode())   # read_text: "\n"
    doc, token = lazy_open(server, "c.yaml")
    fetch(server, doc, token, range(1, 35))
    assert doc == full(folder / "c.yaml", "c.yaml")


def test_the_shipped_library_goes_the_lazy_way():
    lay = lazylib.split(SHIPPED.read_text())
    assert lay is not None and len(lay.heads) == 35
    assert sum(map(len, lay.heads)) + len(lay.header) < 0.05 * len(SHIPPED.read_text())


# ---------------------------------------------------------------- a cell that does not read

def _first_node_line(lines: list[str], obstacle_line: str) -> int:
    """The index of the first node line of the cell whose obstacle line is given."""
    start = lines.index(obstacle_line)
    return lines.index("  nodes:", start) + 1


def _node_line_of_cell_7(text: str, edit) -> str:
    lines = text.split("\n")
    k = _first_node_line(lines, "- obstacle: [-30.0, 0.0]")  # a node line of cell 7
    assert lines[k].startswith("  - {x: ")
    lines[k] = edit(lines[k])
    return "\n".join(lines)


BROKEN = {"accel": lambda x: re.sub(r"accel: [^,]+", "accel: 1.5", x),
          "not a number": lambda x: re.sub(r"accel: [^,]+", "accel: 0.9.1", x),
          "moved": lambda x: re.sub(r"\{x: [^,]+", "{x: -11.5", x)}


@pytest.mark.parametrize("how", ["accel", "not a number", "moved"])
def test_a_broken_cell_gives_the_message_opening_it_gave(server, folder, how):
    text = _node_line_of_cell_7(SHIPPED.read_text(), BROKEN[how])
    (folder / "b.yaml").write_text(text)
    with pytest.raises(plans.PlanError) as exc:
        plans.load_library(folder / "b.yaml")
    message = str(exc.value).replace(str(folder / "b.yaml"), "b.yaml")
    assert "cells[7]" in message
    st, r = call(server, "GET", "/api/open?name=b.yaml")            # what opening it says
    assert st == 422 and r["error"] == message
    doc, token = lazy_open(server, "b.yaml")                         # the first view opens
    assert token and doc["cells"][7]["values"] is None
    st, r = call(server, "GET", f"/api/cells?token={token}&cells=6,7")
    assert st == 422 and r["error"] == message and r["plan_error"]["cell"] == 7
    fetch(server, doc, token, [6, 8])                                # the others still read
    # changed on disk meanwhile: the opened text can no longer be read whole
    (folder / "b.yaml").write_text(SHIPPED.read_text())
    st, r = call(server, "GET", f"/api/cells?token={token}&cells=7")
    assert st == 409 and "changed on disk" in r["error"]


def test_a_doubtful_but_valid_cell_is_read_by_plans(server, folder):
    text = _node_line_of_cell_7(SHIPPED.read_text(), lambda x: re.sub(r"accel: [^,]+", "accel: 0.9999999999", x))
    (folder / "d.yaml").write_text(text)
    doc, token = lazy_open(server, "d.yaml")
    fetch(server, doc, token, range(1, 35))
    assert doc == full(folder / "d.yaml", "d.yaml")
