"""Start and stop a real rcssserver (19.x) on loopback: for the tests, the evaluation and scripts.

Finding the server (:func:`find_rcssserver`): ``$RCSSSERVER`` (a path to the binary), then the
build cache of ``python -m offline.rcss build`` (the default archive's entry), then ``PATH``.

rcssserver binds ``INADDR_ANY`` and has no bind-address option, so it is started with
``LD_PRELOAD`` of the project's shim (``offline/rcss/bind_loopback.c``), which rewrites
``bind(0.0.0.0)`` to ``bind(127.0.0.1)``: the build's ``lib/libbind_loopback.so`` when the server
came from the cache, else compiled with ``gcc`` into a temporary folder (``$RCSS_BIND_LOOPBACK_C``
names another source). Each server gets fresh free UDP ports (``server::port``,
``server::coach_port``, ``server::olcoach_port``), its own ``RCSS_CONF_DIR`` and working
directory, and writes no logs unless asked. After start :func:`start_real_server` checks (from
``/proc``) that every socket of the process is bound to 127.0.0.1. The server runs in its own
session (a Ctrl-C in the terminal does not reach it) and is stopped by its own pid (SIGTERM, then
SIGKILL): by :meth:`RealServer.stop`, by :func:`running_real_server` on leaving, at the latest
when the Python process exits (``atexit``), and by the kernel (``PR_SET_PDEATHSIG``) when the
process that started it is killed outright.

    with running_real_server(tmp_dir, synch_mode=True, auto_mode=True) as srv:
        ...  # players to (srv.host, srv.port), trainer to srv.coach_port
"""
from __future__ import annotations

import atexit
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, Sequence

from offline.rcss import build as _build
from offline.rcss.errors import RealServerError, RealServerUnavailable
from offline.rcss.loopback import (DEFAULT_SHIM_SOURCE, LOOPBACK, SHIM_SOURCE_ENV,  # noqa: F401
                                   SocketAddress, build_loopback_shim, cached_shim,
                                   free_udp_ports, loopback_shim, non_loopback,
                                   process_socket_addresses, shim_source)

SERVER_ENV = "RCSSSERVER"
REQUIRE_ENV = "RCSS_REQUIRE_SERVER"
NOT_ON_PATH = ("rcssserver not found ($RCSSSERVER, the build cache, PATH); "
               "build it with `python -m offline.rcss build`; real-server tests skipped")

# Flags of the transcripts' server, minus synch_mode, coach, auto_mode and the ports.
BASE_FLAGS: tuple[str, ...] = (
    "server::coach=true",
    "server::auto_mode=false",
    "server::text_logging=false",
    "server::game_logging=false",
    "server::keepaway_logging=false",
    "server::verbose=false",
    "CSVSaver::save=false",
    "player::random_seed=42",
)
_FLAG_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*::[A-Za-z_][A-Za-z0-9_]*=\S+$")
_PORT_FLAGS = ("server::port=", "server::coach_port=", "server::olcoach_port=")


# every server started by this process and not yet stopped: stopped at exit whatever happened
_LIVE: dict[int, "RealServer"] = {}
_LIVE_LOCK = threading.Lock()


@dataclass
class RealServer:
    """A running rcssserver. ``port`` is the player port, ``coach_port`` the trainer (offline
    coach) port, ``olcoach_port`` the online coach port; all UDP on ``host`` (127.0.0.1)."""

    host: str
    port: int
    coach_port: int
    olcoach_port: int
    synch_mode: bool
    run_dir: Path
    log_path: Path
    args: tuple[str, ...]
    process: subprocess.Popen = field(repr=False)

    @property
    def pid(self) -> int:
        return self.process.pid

    @property
    def player_address(self) -> tuple[str, int]:
        return (self.host, self.port)

    @property
    def trainer_address(self) -> tuple[str, int]:
        return (self.host, self.coach_port)

    @property
    def online_coach_address(self) -> tuple[str, int]:
        return (self.host, self.olcoach_port)

    def is_running(self) -> bool:
        return self.process.poll() is None

    def bound_addresses(self) -> list[SocketAddress]:
        """Every socket the server process holds now (listen ports and per-client sockets)."""
        return process_socket_addresses(self.pid)

    def read_log(self) -> str:
        """The server's stdout and stderr so far."""
        return self.log_path.read_text(errors="replace") if self.log_path.exists() else ""

    def wait(self, timeout_s: float | None = None) -> int | None:
        """Wait for the server to exit by itself (e.g. after a game in auto mode); its exit
        code, or None if it is still running after ``timeout_s``."""
        try:
            code = self.process.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return None
        _forget(self)
        return code

    def stop(self, timeout_s: float = 5.0) -> int:
        """SIGTERM (clean "Server Killed. Exiting..."), SIGKILL after ``timeout_s``; exit code."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=timeout_s)
        _forget(self)
        return self.process.returncode


def _remember(server: RealServer) -> None:
    with _LIVE_LOCK:
        _LIVE[server.pid] = server


def _forget(server: RealServer) -> None:
    with _LIVE_LOCK:
        _LIVE.pop(server.pid, None)


@atexit.register
def stop_all_servers() -> None:
    """Stop every server this process started and has not stopped (also run at exit)."""
    with _LIVE_LOCK:
        servers = list(_LIVE.values())
    for s in servers:
        try:
            s.stop(timeout_s=2.0)
        except Exception:  # noqa: BLE001 - best effort at exit
            pass


# ------------------------------------------------------------------ finding server and shim

def find_rcssserver() -> str | None:
    """``$RCSSSERVER``, else the build cache's rcssserver, else ``rcssserver`` on PATH; or None.

    Raises RealServerUnavailable when ``$RCSSSERVER`` is set but is not an executable file.
    """
    env = os.environ.get(SERVER_ENV)
    if env:
        if os.path.isfile(env) and os.access(env, os.X_OK):
            return env
        raise RealServerUnavailable(f"${SERVER_ENV}={env} is not an executable file; "
                                    "real-server tests skipped")
    cached = _build.cached_rcssserver()
    if cached is not None:
        return str(cached.path("rcssserver"))
    return shutil.which("rcssserver")


# ------------------------------------------------------------------ starting

def _bool(v: bool) -> str:
    return "true" if v else "false"


def server_flags(ports: Sequence[int], synch_mode: bool = True, extra_args: Sequence[str] = (), *,
                 coach: bool = True, referee: bool = False, auto_mode: bool = False) -> list[str]:
    """The command-line flags of a server on ``ports`` (player, trainer, online coach).

    ``coach``: the trainer port accepts a trainer (``server::coach``); ``referee`` keeps the
    automatic referee on while the trainer is allowed (``server::coach_w_referee``; without
    ``coach`` the referee always runs); ``auto_mode``: kick-offs and the end of the game happen
    by themselves (``server::auto_mode``). ``extra_args`` come last and override.
    """
    for a in extra_args:
        if not isinstance(a, str) or not _FLAG_RE.match(a):
            raise ValueError(f"rcssserver extra arg must look like 'server::name=value', got {a!r}")
        if a.startswith(_PORT_FLAGS):
            raise ValueError(f"rcssserver ports are chosen by the fixture; do not pass {a!r}")
    port, coach_port, olcoach_port = ports
    base = [f for f in BASE_FLAGS if not f.startswith(("server::coach=", "server::auto_mode="))]
    flags = [
        f"server::synch_mode={_bool(synch_mode)}",
        f"server::coach={_bool(coach)}",
        f"server::auto_mode={_bool(auto_mode)}",
        *base,
        f"server::port={port}",
        f"server::coach_port={coach_port}",
        f"server::olcoach_port={olcoach_port}",
    ]
    if coach and referee:
        flags.append("server::coach_w_referee=true")
    return [*flags, *extra_args]


def _server_args(ports: Sequence[int], synch_mode: bool, extra_args: Sequence[str]) -> list[str]:
    return server_flags(ports, synch_mode, extra_args)


def _wait_bound(proc: subprocess.Popen, ports: Sequence[int], timeout_s: float) -> list[SocketAddress] | None:
    """Poll /proc until the process holds UDP sockets on all ``ports``; None if it exited."""
    deadline = time.monotonic() + timeout_s
    want = set(ports)
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            return None
        try:
            addrs = process_socket_addresses(proc.pid)
        except (FileNotFoundError, ProcessLookupError):
            addrs = []
        if want <= {a.port for a in addrs if a.proto == "udp"}:
            return addrs
        time.sleep(0.02)
    raise RealServerError(f"rcssserver (pid {proc.pid}) did not bind ports {sorted(want)} within {timeout_s} s")


def _die_with_parent(parent_pid: int):
    """A preexec_fn asking Linux to SIGTERM the child when the thread that started it dies (a
    test process killed with SIGKILL, which runs no cleanup). Best effort; None off Linux."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        prctl = libc.prctl
    except (OSError, AttributeError):
        return None
    if not sys.platform.startswith("linux"):
        return None

    def preexec() -> None:
        prctl(1, signal.SIGTERM, 0, 0, 0)       # PR_SET_PDEATHSIG
        if os.getppid() != parent_pid:          # the parent died before prctl
            os._exit(1)
    return preexec


def start_real_server(work_dir: Path, shim: Path | None = None, *, synch_mode: bool = True,
                      coach: bool = True, referee: bool = False, auto_mode: bool = False,
                      extra_args: Sequence[str] = (), executable: str | None = None,
                      attempts: int = 3, bind_timeout_s: float = 10.0) -> RealServer:
    """Start rcssserver on free loopback ports; return once its three UDP ports are bound.

    ``work_dir`` becomes the server's cwd (with ``conf/`` as RCSS_CONF_DIR and ``server.log``).
    ``shim``: the loopback shim to preload (default :func:`loopback_shim`). ``coach``,
    ``referee``, ``auto_mode``: see :func:`server_flags`; ``extra_args`` are further
    ``ns::name=value`` flags. Retries with new ports if the server exits during start-up (a port
    taken meanwhile). Raises RealServerUnavailable without a server, RealServerError if it does
    not start or binds a non-loopback address.
    """
    flags_check = server_flags((0, 0, 0), synch_mode, extra_args, coach=coach, referee=referee,
                               auto_mode=auto_mode)  # validates extra_args before anything else
    del flags_check
    exe = executable or find_rcssserver()
    if exe is None:
        raise RealServerUnavailable(NOT_ON_PATH)
    work_dir = Path(work_dir)
    if shim is None:
        shim = loopback_shim(work_dir / "shim")
    conf_dir = work_dir / "conf"
    conf_dir.mkdir(parents=True, exist_ok=True)
    log_path = work_dir / "server.log"
    env = dict(os.environ)
    env["RCSS_CONF_DIR"] = str(conf_dir)
    env["LD_PRELOAD"] = f"{shim}:{env['LD_PRELOAD']}" if env.get("LD_PRELOAD") else str(shim)
    last_log = ""
    for _ in range(max(1, attempts)):
        ports = free_udp_ports(3)
        args = server_flags(ports, synch_mode, extra_args, coach=coach, referee=referee,
                            auto_mode=auto_mode)
        with open(log_path, "wb") as log:
            proc = subprocess.Popen([exe, *args], cwd=work_dir, env=env, stdin=subprocess.DEVNULL,
                                    stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                                    preexec_fn=_die_with_parent(os.getpid()))
        server = RealServer(LOOPBACK, ports[0], ports[1], ports[2], synch_mode, work_dir,
                            log_path, tuple(args), proc)
        _remember(server)
        try:
            addrs = _wait_bound(proc, ports, bind_timeout_s)
        except BaseException:
            server.stop(timeout_s=1.0)
            raise
        if addrs is None:  # exited during start-up
            _forget(server)
            last_log = log_path.read_text(errors="replace")
            continue
        bad = non_loopback(addrs)
        if bad:
            server.stop()
            raise RealServerError(f"rcssserver bound non-loopback addresses {bad}; is {shim} preloaded?")
        return server
    raise RealServerError(f"rcssserver exited during start-up {attempts} times; last log:\n{last_log}")


@contextmanager
def running_real_server(work_dir: Path, shim: Path | None = None, **kwargs) -> Iterator[RealServer]:
    """``start_real_server`` as a context manager that stops the server on exit."""
    server = start_real_server(work_dir, shim, **kwargs)
    try:
        yield server
    finally:
        server.stop()
