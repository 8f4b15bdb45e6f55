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

- ``GET /api/open[?name=F]``: the opened file (or F in the folder) as a document;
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
import json
import os
import subprocess
import sys
import threading
import time
import urllib.parse
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

from . import quickview

_MODULES: dict = {}
_IMPORT_LOCK = threading.Lock()


def _mods():
    """`plans` and the document module, imported once. numpy and scipy take most of a cold
    start's CPU: the page, its first document and its first view are answered without them
    (`quickview`), and a background thread imports them once the first view is out."""
    if not _MODULES:
        with _IMPORT_LOCK:
            if not _MODULES:
                import plans
                from . import document
                _MODULES.update(plans=plans, doc=document)
    return _MODULES


def _quick() -> bool:
    """True while `plans` is not imported yet: the first requests go to `quickview`."""
    return not _MODULES


_FIRST_VIEW = threading.Event()
_BACKGROUND = threading.Event()


def _start_background(wait: float = 3.0) -> None:
    """Import `plans` (numpy, scipy), then the simulator, in a daemon thread, 0.3 s after the
    first view is answered (or after ``wait`` s): not while the first requests are served
    (they would share the GIL with the imports) nor while the page draws them. A request
    that needs `plans` before then imports it itself (`_mods`), as before."""
    if _BACKGROUND.is_set():
        return
    _BACKGROUND.set()

    def imp() -> None:
        if _FIRST_VIEW.wait(wait):
            time.sleep(0.3)             # the page draws the first view meanwhile (2 cores)
        _mods()
        import offline.simulate  # noqa: F401
        import agent.skills.dribble  # noqa: F401
    threading.Thread(target=imp, daemon=True).start()


def _warm_simulator() -> None:
    """The first view is out: start the imports (PLAY then answers without their second)."""
    _FIRST_VIEW.set()
    _start_background()


class _Lazy:
    def __init__(self, key: str) -> None:
        self._key = key

    def __getattr__(self, name: str):
        return getattr(_mods()[self._key], name)


plans = _Lazy("plans")
docmod = _Lazy("doc")


class DocumentError(ValueError):
    """A request whose JSON is not shaped as the API expects (400)."""

HOST = "127.0.0.1"
PLAN_EXTS = (".yaml", ".yml")
TRACE_EXTS = (".jsonl",)
MAX_BODY = 32 * 1024 * 1024
STATIC = {"/": ("index.html", "text/html; charset=utf-8"),
          "/index.html": ("index.html", "text/html; charset=utf-8"),
          "/static/editor.js": ("editor.js", "text/javascript; charset=utf-8"),
          "/static/editor.css": ("editor.css", "text/css; charset=utf-8")}
CSP = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
       "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")


class Refused(Exception):
    """A request the server will not serve: an HTTP status and a message."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status


_STATIC_DIR = Path(__file__).resolve().with_name("static")


def static_text(name: str) -> bytes:
    return (_STATIC_DIR / name).read_bytes()


# ---------------------------------------------------------------- EVOLVE jobs

class EvolveJob:
    """One `offline.editor.evolve_job` subprocess and what it reported."""

    def __init__(self, job_id: str, spec: dict) -> None:
        self.id = job_id
        self.spec = spec
        self.events: list[dict] = []
        self.state = "running"
        self.result: dict | None = None
        self.error: str | None = None
        self.cond = threading.Condition()
        root = str(Path(__file__).resolve().parents[2])
        env = dict(os.environ)
        env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        self.proc = subprocess.Popen([sys.executable, "-m", "offline.editor.evolve_job"],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, env=env)
        self.proc.stdin.write(json.dumps(spec))
        self.proc.stdin.close()
        self.t0 = time.monotonic()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.proc.stdout:
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue
            with self.cond:
                if rec.get("done"):
                    self.result, self.state = rec, "done"
                elif "error" in rec:
                    self.error, self.state = rec["error"], "error"
                rec["elapsed"] = round(time.monotonic() - self.t0, 2)
                self.events.append(rec)
                self.cond.notify_all()
        rc = self.proc.wait()
        err = self.proc.stderr.read()
        with self.cond:
            if self.state == "running":
                self.state = "stopped" if rc < 0 else "error"
                self.error = self.error or ("stopped" if rc < 0 else
                                            f"the evolution ended with exit status {rc}: "
                                            f"{err.strip().splitlines()[-1] if err.strip() else ''}")
                self.events.append({"error": self.error, "state": self.state})
            self.cond.notify_all()

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()

    def status(self) -> dict:
        with self.cond:
            last = next((e for e in reversed(self.events) if "generation" in e), {})
            return {"job": self.id, "state": self.state, "generation": last.get("generation", 0),
                    "total": last.get("total", self.spec.get("generations")),
                    "best": last.get("best"), "error": self.error, "result": self.result,
                    "events": len(self.events)}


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
        self.first: tuple | None = None      # (stat, document, new, view): the first view
        self.first_ready = threading.Event()
        threading.Thread(target=self._prepare_first, daemon=True).start()
        _start_background()
        self.port = self.server_address[1]
        self.origins = {f"http://{HOST}:{self.port}", f"http://localhost:{self.port}"}
        self.hosts = {f"{HOST}:{self.port}", f"localhost:{self.port}"}

    def _prepare_first(self) -> None:
        """The opened file's document and first view by `quickview` (no numpy), computed while
        the browser loads the page (a cold start's CPU is then spent in parallel)."""
        try:
            p = self.folder / self.opened
            new = not p.exists()
            src = quickview.seed_path() if new else p
            doc = quickview.read_document(src, self.opened) if src is not None else None
            if doc is not None:
                if new:                 # as `document.to_document(plans.seed_plan(), name)`
                    doc["header"] = ""
                    doc["metadata"] = {"source": "new plan, from the seed plan"}
                rows = doc.pop("_rows")
                self.first = (self._stat(p), doc, new, quickview.view(rows))
        except Exception:               # noqa: BLE001 - the plans path answers instead
            self.first = None
        finally:
            self.first_ready.set()

    @staticmethod
    def _stat(p: Path):
        try:
            st = p.stat()
        except OSError:
            return None
        return (st.st_mtime_ns, st.st_size, st.st_ino)

    def first_view(self, p: Path) -> tuple | None:
        """The prepared (document, new, view) of the opened file while `plans` is not
        imported, if the file is as it was when prepared; else None."""
        if not _quick() or not self.first_ready.wait(10.0) or self.first is None:
            return None
        stat, doc, new, view = self.first
        return (doc, new, view) if self._stat(p) == stat else None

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


class Handler(BaseHTTPRequestHandler):
    server: EditorServer
    server_version = "rcss-dribble-editor/1"
    protocol_version = "HTTP/1.1"

    def log_message(self, fmt, *args) -> None:
        if not self.server.quiet:
            super().log_message(fmt, *args)

    # ------------------------------------------------------------ plumbing

    def _send(self, status: int, body: bytes, ctype: str, extra: dict | None = None) -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("X-Frame-Options", "DENY")
        self.send_header("Content-Security-Policy", CSP)
        self.send_header("Referrer-Policy", "no-referrer")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def _json(self, status: int, obj) -> None:
        self._send(status, json.dumps(obj, allow_nan=False).encode(), "application/json")

    def _error(self, status: int, message: str, **more) -> None:
        self._json(status, {"error": message, **more})

    def _check_origin(self) -> None:
        host = self.headers.get("Host")
        if host not in self.server.hosts:
            raise Refused(403, f"Host {host!r} is not this server ({HOST}:{self.server.port})")
        origin = self.headers.get("Origin")
        if origin is not None and origin not in self.server.origins:
            raise Refused(403, f"requests from origin {origin!r} are refused")
        site = self.headers.get("Sec-Fetch-Site")
        if site is not None and site not in ("same-origin", "none"):
            raise Refused(403, f"cross-site request refused (Sec-Fetch-Site: {site})")

    def _body(self):
        ctype = (self.headers.get("Content-Type") or "").split(";")[0].strip().lower()
        if ctype != "application/json":
            raise Refused(415, "the request body must be JSON (Content-Type: application/json)")
        try:
            n = int(self.headers.get("Content-Length", ""))
        except ValueError:
            raise Refused(411, "Content-Length is required") from None
        if n < 0 or n > MAX_BODY:
            raise Refused(413, f"request body over {MAX_BODY // 2**20} MiB")
        raw = self.rfile.read(n)
        try:
            body = json.loads(raw.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise Refused(400, f"request body is not valid JSON: {exc}") from None
        if not isinstance(body, dict):
            raise Refused(400, "request body must be a JSON object")
        return body

    def _run(self, fn) -> None:
        try:
            self._check_origin()
            fn()
        except Refused as exc:
            self._error(exc.status, str(exc))
        except (BrokenPipeError, ConnectionResetError):
            pass
        except Exception as exc:
            m = _mods()
            if isinstance(exc, (DocumentError, m["doc"].DocumentError)):
                self._error(400, f"malformed request: {exc}")
            elif isinstance(exc, m["plans"].PlanError):
                self._error(422, str(exc), plan_error=m["doc"].error_json(exc))
            else:                       # a bug: say so, keep serving
                self._error(500, f"internal error: {type(exc).__name__}: {exc}")

    def do_GET(self) -> None:
        self._run(self._get)

    def do_HEAD(self) -> None:
        self._run(self._get)

    def do_POST(self) -> None:
        self._run(self._post)

    def _not_allowed(self) -> None:
        self._run(lambda: (_ for _ in ()).throw(Refused(405, f"method {self.command} not allowed")))

    do_PUT = do_DELETE = do_PATCH = do_OPTIONS = _not_allowed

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
            return self._json(200, self._open(q.get("name", [self.server.opened])[0]))
        if path == "/api/files":
            return self._json(200, self._files())
        if path == "/api/info":
            from .defenders import DEFENDERS
            version = quickview.plans_version() if _quick() else plans.__version__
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
                return self._events(job)
        raise Refused(404, f"{path}: not found")

    def _open(self, name: str) -> dict:
        p = self.server.safe_path(name, PLAN_EXTS)
        if name == self.server.opened:   # a cold start: prepared without numpy (quickview)
            first = self.server.first_view(p)
            if first is not None:
                return {"document": first[0], "new": first[1]}
        if not p.exists():
            if name != self.server.opened:
                raise Refused(404, f"{name}: no such file in the editor's folder")
            doc = docmod.to_document(plans.seed_plan(), name)
            doc["metadata"] = {"source": "new plan, from the seed plan"}
            return {"document": doc, "new": True}
        if _quick():                     # a cold start: without numpy, if quickview vouches
            doc = quickview.read_document(p, p.name)
            if doc is not None:
                doc.pop("_rows")
                return {"document": doc, "new": False}
        return {"document": docmod.read_document(p, p.name), "new": False}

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

    def _events(self, job: EvolveJob) -> None:
        self.send_response(200)
        self.send_header("Content-Type", "text/event-stream")
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Connection", "close")
        self.end_headers()
        self.close_connection = True
        i = 0
        while True:
            with job.cond:
                while i >= len(job.events) and job.state == "running":
                    job.cond.wait(15.0)
                    if i >= len(job.events) and job.state == "running":
                        break           # keep-alive comment below
                new = job.events[i:]
                i = len(job.events)
                finished = job.state != "running" and i >= len(job.events)
            try:
                if not new:
                    self.wfile.write(b": keep-alive\n\n")
                for e in new:
                    self.wfile.write(f"data: {json.dumps(e)}\n\n".encode())
                self.wfile.flush()
            except OSError:
                return
            if finished:
                try:
                    self.wfile.write(f"event: end\ndata: {json.dumps(job.status())}\n\n".encode())
                    self.wfile.flush()
                except OSError:
                    pass
                return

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

    @staticmethod
    def _doc(body: dict) -> dict:
        if "document" not in body:
            raise DocumentError("missing 'document'")
        docmod.kind_of(body["document"])
        return body["document"]

    @staticmethod
    def _where(body: dict):
        ob = body.get("obstacle")
        if ob is not None and (not isinstance(ob, list) or len(ob) != 2 or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) for v in ob)):
            raise DocumentError("obstacle must be [x, y] (field frame, metres)")
        return body.get("cell"), ob

    def _plan_for(self, body: dict, quick: bool = False):
        doc = self._doc(body)
        cell, ob = self._where(body)
        blend = bool(body.get("blend"))
        if doc["kind"] == "library" and not blend:
            return docmod.build_view_plan(doc, cell=cell if cell is not None else 0, quick=quick)
        return docmod.build_view_plan(doc, obstacle=ob if blend else None, quick=quick)

    def _view(self, body: dict) -> None:
        t0 = time.perf_counter()
        if _quick():
            out = self._quick_view(body)
            if out is not None:
                out["ms"] = round(1000 * (time.perf_counter() - t0), 2)
                self._json(200, out)
                _warm_simulator()
                return
        docmod = _mods()["doc"]
        try:
            plan = self._plan_for(body, quick=True)
        except _mods()["plans"].PlanError as exc:
            return self._json(200, {"ok": False, "error": docmod.error_json(exc)})
        out = docmod.view(plan)
        out["ok"] = True
        _warm_simulator()
        if body.get("blend"):
            out["nodes"] = docmod.node_rows(plan)
        out["ms"] = round(1000 * (time.perf_counter() - t0), 2)
        self._json(200, out)

    def _quick_view(self, body: dict) -> dict | None:
        """`/api/view` by `quickview` (a cold start's first view), or None: let `plans` answer."""
        doc = body.get("document")
        if not isinstance(doc, dict) or body.get("blend"):
            return None
        first = self.server.first_view(self.server.folder / self.server.opened)
        if first is not None and first[2] is not None and body.get("cell") in (0, None) \
                and doc == first[0]:
            return dict(first[2], ok=True)      # the document the page was given, unchanged
        meta = doc.get("metadata", {})
        if meta is not None and not isinstance(meta, dict):
            return None
        if doc.get("kind") == "plan":
            rows = doc.get("nodes")
        elif doc.get("kind") == "library":
            cell = body.get("cell", 0)
            cell = 0 if cell is None else cell
            cells, pos = doc.get("cells"), doc.get("positions")
            if (not isinstance(cell, int) or isinstance(cell, bool) or not isinstance(cells, list)
                    or not 0 <= cell < len(cells) or not isinstance(cells[cell], dict)
                    or not isinstance(pos, list)):
                return None
            if not all(isinstance(c, dict) and isinstance(c.get("values"), list)
                       and len(c["values"]) == len(pos) for c in cells):
                return None
            c = cells[cell]
            values = c.get("values")
            cmeta = c.get("metadata", {})
            ob = c.get("obstacle")
            if (not isinstance(values, list) or len(values) != len(pos)
                    or (cmeta is not None and not isinstance(cmeta, dict))
                    or not isinstance(ob, list) or len(ob) != 2
                    or not all(quickview._num(v) for v in ob)
                    or not all(isinstance(p, list) and len(p) == 2 for p in pos)
                    or not all(isinstance(v, list) and len(v) == 3 for v in values)):
                return None
            rows = [p + v for p, v in zip(pos, values)]
        else:
            return None
        if not isinstance(rows, list) or not all(isinstance(r, list) and len(r) == 5 for r in rows):
            return None
        nodes = quickview._nodes([dict(zip(quickview.NODE_KEYS, r)) for r in rows])
        if nodes is None:
            return None
        out = quickview.view(nodes)
        if out is not None:
            out["ok"] = True
        return out

    def _query(self, body: dict) -> None:
        pts = body.get("points")
        if not isinstance(pts, list) or not pts or not all(
                isinstance(p, list) and len(p) == 2 and all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) for v in p) for p in pts):
            raise DocumentError("points must be a non-empty list of [x, y]")
        doc = self._doc(body)
        if doc["kind"] == "library" and body.get("all_cells"):
            # one value per cell (a node inserted into a library gets each cell's own values)
            values = [docmod.query(docmod.build_view_plan(doc, cell=c), pts[:1])[0]
                      for c in range(len(doc["cells"]))]
            return self._json(200, {"values": values})
        self._json(200, {"values": docmod.query(self._plan_for(body), pts)})

    def _validate(self, body: dict) -> None:
        docmod = _mods()["doc"]
        try:
            docmod.build(self._doc(body))
        except _mods()["plans"].PlanError as exc:
            return self._json(200, {"ok": False, "error": docmod.error_json(exc)})
        self._json(200, {"ok": True})

    def _save(self, body: dict) -> None:
        doc = self._doc(body)
        name = body.get("name", self.server.opened)
        p = self.server.safe_path(name, PLAN_EXTS)
        own = name in (self.server.opened, doc.get("name"))    # the file it came from
        if p.exists() and not own and not body.get("overwrite"):
            raise Refused(409, f"{name}: exists; save with overwrite to replace it")
        doc = dict(doc, name=p.name)
        with self.server.lock:
            docmod.save(doc, p)          # validates first: an invalid plan writes nothing
        data = p.read_bytes()
        self._json(200, {"ok": True, "name": p.name, "bytes": len(data),
                         "sha256": hashlib.sha256(data).hexdigest()})

    def _play(self, body: dict) -> None:
        from .play import parse_starts, play
        doc = self._doc(body)
        cell, ob = self._where(body)
        if doc["kind"] == "library" and not body.get("blend"):
            obj = docmod.build_view_plan(doc, cell=cell if cell is not None else 0)
        else:
            obj = docmod.build(doc)
        if ob is None:
            ob = [0.0, 0.0]
        t0 = time.perf_counter()
        cycles = body.get("cycles", 80)
        seed = body.get("seed")
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
            raise DocumentError(f"seed must be null or an integer >= 0, got {seed!r}")
        out = play(obj, ob, parse_starts(body.get("starts", "paper")),
                   str(body.get("defender", "simulator")), cycles, seed)
        out["ms"] = round(1000 * (time.perf_counter() - t0), 1)
        self._json(200, out)

    def _replay_post(self, body: dict) -> None:
        text = body.get("text")
        if not isinstance(text, str):
            raise DocumentError("text must be the trace file's content (a string)")
        self._replay(text, str(body.get("name") or "trace"))

    def _evolve(self, body: dict) -> None:
        doc = self._doc(body)
        cell, ob = self._where(body)
        if doc["kind"] == "library":
            c = cell if cell is not None else 0
            plan = docmod.build_view_plan(doc, cell=c)
            ob = ob if ob is not None else doc["cells"][c]["obstacle"]
        else:
            plan = docmod.build(doc)
            c = 0
            ob = ob if ob is not None else [0.0, 0.0]
        spec = {"plan": docmod.node_rows(plan), "obstacle": [float(ob[0]), float(ob[1])],
                "cell": int(c) if not isinstance(body.get("build_cell"), int) else body["build_cell"]}
        for key in ("generations", "population", "selection", "fitness", "seed"):
            if body.get(key) is not None:
                spec[key] = body[key]
        gens = spec.get("generations", 20)
        if isinstance(gens, bool) or not isinstance(gens, int) or not 1 <= gens <= 5000:
            raise DocumentError(f"generations must be an integer in [1, 5000], got {gens!r}")
        spec["generations"] = gens
        from .evolve_job import settings_for
        from offline.config import ConfigError
        try:
            settings_for(spec)
        except ConfigError as exc:
            raise DocumentError(str(exc)) from None
        with self.server.lock:
            running = [j for j in self.server.jobs.values() if j.state == "running"]
            if running:
                raise Refused(409, f"evolve job {running[0].id} is still running; stop it first")
            job_id = hashlib.sha1(f"{time.time()}{len(self.server.jobs)}".encode()).hexdigest()[:10]
            job = EvolveJob(job_id, spec)
            self.server.jobs[job_id] = job
        self._json(200, {"job": job_id, "spec": {k: v for k, v in spec.items() if k != "plan"}})


def serve(path: str | os.PathLike, port: int = 8765, quiet: bool = True) -> EditorServer:
    """A ready server (not yet serving: call ``serve_forever``)."""
    return EditorServer(path, port, quiet)
