"""The editor's HTTP server: the standard library's `http.server`, one page and a JSON API.

Listens on 127.0.0.1 only. Reads and writes only plan/library files (``.yaml``, ``.yml``) and
trace files (``.jsonl``) directly in the folder of the file it was opened with: a name with a
separator, ``..``, an absolute path, a hidden name or a symlink leading out of the folder is
refused (403). Requests whose Host is not the server's own address (DNS rebinding) or whose
Origin / Sec-Fetch-Site says another site sent them are refused (403); POST bodies must be JSON
(``Content-Type: application/json``: a cross-site form cannot send that without a preflight,
which is refused too). Errors are JSON ``{"error": "..."}`` with a 4xx status; a plan that is
not valid is 422 with the `plans.PlanError` message, and nothing is written.

API (JSON; documents as in `offline.editor.document`):

- ``GET /api/open[?name=F][&lazy=1]``: the opened file (or F in the folder) as a document;
  ``lazy=1``: a library in `plans.save_library`'s layout comes with only cell 0's values (the
  others ``null``) and a ``cells_token``;
- ``GET /api/cells?token=T&cells=I,J``: those cells' values, ``{"values": {"I": [...]}}``;
- ``GET /api/files``: plan and trace files in the folder;
- ``POST /api/view {document, cell | obstacle}``: triangles and interpolated field (or the error);
- ``POST /api/query {document, cell | obstacle, points}``: interpolated values at points;
- ``POST /api/validate {document}``; ``POST /api/save {document, name?}``: written by
  `plans.save_plan` / `save_library`, atomically;
- ``POST /api/play {document, cell | obstacle, starts, defender, cycles?}``: simulated dribbles;
- ``GET /api/replay?name=F`` / ``POST /api/replay {name, text}``: a player ``--trace`` file;
- ``POST /api/evolve {document, cell, obstacle, generations, population, fitness, seed}``;
  ``GET /api/evolve/ID`` (status), ``GET /api/evolve/ID/events`` (Server-Sent Events),
  ``POST /api/evolve/ID/stop``.
"""
from __future__ import annotations

import hashlib
import os
import threading
import urllib.parse
from http.server import ThreadingHTTPServer
from pathlib import Path

from . import lazylib, quickdoc, quickview
from . import background as bg
from .background import docmod, plans
from .firstview import FirstView, Libraries
from .httpjson import HOST, DocumentError, JsonHandler, Refused
from .jobs import EvolveJob, stream_events
from .plan_api import PlanApiMixin


PLAN_EXTS = (".yaml", ".yml")
TRACE_EXTS = (".jsonl",)
STATIC = {"/": ("index.html", "text/html; charset=utf-8"),
          "/index.html": ("index.html", "text/html; charset=utf-8"),
          "/static/editor.js": ("editor.js", "text/javascript; charset=utf-8"),
          "/static/cells.js": ("cells.js", "text/javascript; charset=utf-8"),
          "/static/editor.css": ("editor.css", "text/css; charset=utf-8")}


_STATIC_DIR = Path(__file__).resolve().with_name("static")


def static_text(name: str) -> bytes:
    return (_STATIC_DIR / name).read_bytes()


# ---------------------------------------------------------------- the server

class EditorServer(ThreadingHTTPServer):
    daemon_threads = True
    allow_reuse_address = True

    def __init__(self, path: str | os.PathLike, port: int = 8765, quiet: bool = True) -> None:
        p = Path(path)
        if p.is_dir():
            raise ValueError(f"{path}: is a folder; give a plan or library file")
        if p.suffix.lower() not in PLAN_EXTS:
            raise ValueError(f"{path}: a plan or library file ends in .yaml or .yml")
        self.folder = p.resolve().parent if not p.is_symlink() else p.absolute().parent.resolve()
        self.opened = p.name
        self.quiet = quiet
        self.jobs: dict[str, EvolveJob] = {}
        self.lock = threading.Lock()
        super().__init__((HOST, port), Handler)
        self.firstview = FirstView(self.folder / self.opened, self.opened)
        self.libraries = Libraries()
        bg.start_background()
        self.port = self.server_address[1]
        self.origins = {f"http://{HOST}:{self.port}", f"http://localhost:{self.port}"}
        self.hosts = {f"{HOST}:{self.port}", f"localhost:{self.port}"}

    def first_view(self) -> tuple | None:
        """The prepared (document, new, view, library) of the opened file while `plans` is
        not imported, if the file is as it was when prepared; else None."""
        return self.firstview.get() if bg.quick() else None

    @property
    def url(self) -> str:
        return f"http://{HOST}:{self.port}/"

    def safe_path(self, name, exts) -> Path:
        """``name`` in the folder, or Refused."""
        if not isinstance(name, str) or not name:
            raise Refused(400, "name must be a non-empty file name")
        if ("/" in name or "\\" in name or "\0" in name or name in (".", "..")
                or os.path.isabs(name) or ":" in name):
            raise Refused(403, f"{name!r}: only files in the editor's folder can be opened or "
                               "saved (a bare file name, no path)")
        if name.startswith("."):
            raise Refused(403, f"{name!r}: hidden files are not served")
        if not name.lower().endswith(exts):
            raise Refused(403, f"{name!r}: only {', '.join(exts)} files here")
        p = self.folder / name
        if p.is_symlink() or p.exists():
            real = p.resolve()
            if real.parent != self.folder:
                raise Refused(403, f"{name!r} leads out of the editor's folder (a symlink)")
            if p.exists() and not real.is_file():
                raise Refused(403, f"{name!r} is not a regular file")
        return p

    def server_close(self) -> None:
        for job in list(self.jobs.values()):
            job.stop()
        super().server_close()


class Handler(PlanApiMixin, JsonHandler):
    """The page and the API (`JsonHandler`: the checks, the JSON answers and errors;
    `PlanApiMixin`: the computations on the document's plan); here the routes and the files."""
    server: EditorServer

    # ------------------------------------------------------------ GET

    def _get(self) -> None:
        url = urllib.parse.urlsplit(self.path)
        q = urllib.parse.parse_qs(url.query)
        path = url.path
        if path in STATIC:
            name, ctype = STATIC[path]
            return self._send(200, static_text(name), ctype)
        if path == "/favicon.ico":
            return self._send(204, b"", "image/x-icon")
        if path == "/api/open":
            lazy = q.get("lazy", ["0"])[0] in ("1", "true")
            return self._json(200, self._open(q.get("name", [self.server.opened])[0], lazy))
        if path == "/api/cells":
            return self._json(200, self._cells(q))
        if path == "/api/files":
            return self._json(200, self._files())
        if path == "/api/info":
            from .defenders import DEFENDERS
            version = quickview.plans_version() if bg.quick() else plans.__version__
            return self._json(200, {"opened": self.server.opened, "folder": str(self.server.folder),
                                    "defenders": {k: v[0] for k, v in DEFENDERS.items()},
                                    "version": version})
        if path == "/api/replay":
            p = self.server.safe_path(q.get("name", [""])[0], TRACE_EXTS)
            if not p.exists():
                raise Refused(404, f"{p.name}: no such file in the editor's folder")
            return self._replay(p.read_text(encoding="utf-8", errors="replace"), p.name)
        parts = path.strip("/").split("/")
        if len(parts) in (3, 4) and parts[:2] == ["api", "evolve"]:
            job = self.server.jobs.get(parts[2])
            if job is None:
                raise Refused(404, f"no evolve job {parts[2]!r}")
            if len(parts) == 3:
                return self._json(200, job.status())
            if parts[3] == "events":
                return stream_events(self, job)
        raise Refused(404, f"{path}: not found")

    def _open(self, name: str, lazy: bool = False) -> dict:
        """``/api/open``: the file as a document; ``lazy``: a library in `plans.save_library`'s
        layout with only cell 0's values (the others ``None``, read by ``/api/cells``)."""
        p = self.server.safe_path(name, PLAN_EXTS)
        if name == self.server.opened:   # a cold start: prepared without numpy
            first = self.server.first_view()
            if first is not None and (lazy or first[3] is None):
                return self._opened(first[0], first[1], first[3])
        if not p.exists():
            if name != self.server.opened:
                raise Refused(404, f"{name}: no such file in the editor's folder")
            doc = docmod.to_document(plans.seed_plan(), name)
            doc["metadata"] = {"source": "new plan, from the seed plan"}
            return {"document": doc, "new": True}
        lib = lazylib.open_file(p, p.name) if lazy else None
        if lib is not None:
            doc = lib.document()
            doc.pop("_rows")
            return self._opened(doc, False, lib)
        if bg.quick():                   # a cold start: without numpy, if quickdoc vouches
            doc = quickdoc.read_document(p, p.name)
            if doc is not None:
                doc.pop("_rows")
                return {"document": doc, "new": False}
        return {"document": docmod.read_document(p, p.name), "new": False}

    def _opened(self, doc: dict, new: bool, lib) -> dict:
        out = {"document": doc, "new": new}
        if lib is not None:
            out["cells_token"] = self.server.libraries.add(lib)
        return out

    def _cells(self, q: dict) -> dict:
        """``/api/cells?token=T&cells=1,2``: cells' values of a lazily opened library, read
        from the text it was opened from."""
        lib = self.server.libraries.get(q.get("token", [""])[0])
        if lib is None:
            raise Refused(404, "no lazily opened library with that token: open the file again")
        raw = q.get("cells", [""])[0]
        n = len(lib.heads)
        try:
            idx = [int(v) for v in raw.split(",")]
        except ValueError:
            idx = []
        if not idx or not all(0 <= i < n for i in idx):
            raise Refused(400, f"cells must be cell indices in [0, {n - 1}] separated by commas, "
                               f"got {raw!r}")
        try:
            return {"values": {str(i): lib.cell_values(i) for i in idx}}
        except lazylib.Doubtful:
            return {"values": self._cells_by_plans(lib, idx)}

    def _cells_by_plans(self, lib, idx: list) -> dict:
        """Cells `lazylib` does not vouch for: the whole file read by `plans.io`, as opening it
        does (an invalid file: PlanError, 422, with the message opening it gives)."""
        try:
            same = lib.path.read_text(encoding="utf-8") == lib.text
        except (OSError, UnicodeError):
            same = False
        if not same:
            raise Refused(409, f"{lib.name} changed on disk since it was opened: open it again")
        if not lib.adopt(docmod.read_document(lib.path, lib.name)):
            raise Refused(500, f"internal error: {lib.name} read by cells differs from plans.io's "
                               "reading of it")
        return {str(i): lib.values[i] for i in idx}

    def _files(self) -> dict:
        folder = self.server.folder
        out = {"plans": [], "traces": [], "opened": self.server.opened}
        for e in sorted(os.listdir(folder)):
            if e.startswith("."):
                continue
            try:
                self.server.safe_path(e, PLAN_EXTS + TRACE_EXTS)
            except Refused:
                continue
            if (folder / e).is_file():
                out["traces" if e.lower().endswith(TRACE_EXTS) else "plans"].append(e)
        return out

    def _replay(self, text: str, name: str) -> None:
        from .play import parse_trace
        try:
            self._json(200, parse_trace(text, name))
        except ValueError as exc:
            raise Refused(422, str(exc)) from None

    # ------------------------------------------------------------ POST

    def _post(self) -> None:
        path = urllib.parse.urlsplit(self.path).path
        body = self._body()
        routes = {"/api/view": self._view, "/api/query": self._query,
                  "/api/validate": self._validate, "/api/save": self._save,
                  "/api/play": self._play, "/api/replay": self._replay_post,
                  "/api/evolve": self._evolve}
        if path in routes:
            return routes[path](body)
        parts = path.strip("/").split("/")
        if len(parts) == 4 and parts[:2] == ["api", "evolve"] and parts[3] == "stop":
            job = self.server.jobs.get(parts[2])
            if job is None:
                raise Refused(404, f"no evolve job {parts[2]!r}")
            job.stop()
            return self._json(200, {"job": job.id, "stopping": True})
        raise Refused(404, f"{path}: not found")

    def _save(self, body: dict) -> None:
        doc = self._doc(body)
        name = body.get("name", self.server.opened)
        p = self.server.safe_path(name, PLAN_EXTS)
        own = name in (self.server.opened, doc.get("name"))    # the file it came from
        if p.exists() and not own and not body.get("overwrite"):
            raise Refused(409, f"{name}: exists; save with overwrite to replace it")
        source = self._source(doc)
        doc = dict(doc, name=p.name)
        with self.server.lock:
            docmod.save(doc, p, source)  # validates first: an invalid plan writes nothing
        data = p.read_bytes()
        self._json(200, {"ok": True, "name": p.name, "bytes": len(data),
                         "sha256": hashlib.sha256(data).hexdigest()})

    def _source(self, doc: dict):
        """The file in the folder the page document was opened from (its metadata's number
        types are kept on saving), or None."""
        try:
            p = self.server.safe_path(str(doc.get("name") or self.server.opened), PLAN_EXTS)
        except Refused:
            return None
        return p if p.is_file() else None

    def _replay_post(self, body: dict) -> None:
        text = body.get("text")
        if not isinstance(text, str):
            raise DocumentError("text must be the trace file's content (a string)")
        self._replay(text, str(body.get("name") or "trace"))


def serve(path: str | os.PathLike, port: int = 8765, quiet: bool = True) -> EditorServer:
    """A ready server (not yet serving: call ``serve_forever``)."""
    return EditorServer(path, port, quiet)
