"""The editor's HTTP plumbing: JSON requests and answers, refused hosts and origins, errors."""
from __future__ import annotations

import json
from http.server import BaseHTTPRequestHandler

from . import background as bg

HOST = "127.0.0.1"
MAX_BODY = 32 * 1024 * 1024
CSP = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
       "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")


class DocumentError(ValueError):
    """A request whose JSON is not shaped as the API expects (400)."""


class Refused(Exception):
    """A request the server will not serve: an HTTP status and a message."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status


class JsonHandler(BaseHTTPRequestHandler):
    """JSON in and out: the origin checks, the body's limits, errors as ``{"error": ...}``;
    subclasses route ``_get`` and ``_post``. The server has ``quiet``, ``hosts``, ``origins``
    and ``port``."""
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
            m = bg.mods()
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
