"""Start a real rcssserver (19.x) for tests: helper functions and the ``real_server`` fixture.

The server is never part of this repository. Tests find it only through ``PATH``::

    PATH=/opt/rcss/install/bin:$PATH python -m pytest tests/test_realserver_smoke.py

Without ``rcssserver`` on PATH every test using the fixtures is skipped with the message
``rcssserver not on PATH; real-server tests skipped``.

rcssserver binds ``INADDR_ANY`` and has no bind-address option, so it is started with
``LD_PRELOAD`` of a small shim that rewrites ``bind(0.0.0.0)`` to ``bind(127.0.0.1)``. The shim is
compiled with ``gcc`` from ``../shared/rcss-transcripts/tools/bind_loopback.c`` (relative to the
repository root) or from the file named by the environment variable ``RCSS_BIND_LOOPBACK_C``.
Each server gets fresh free UDP ports (``server::port``, ``server::coach_port``,
``server::olcoach_port``), its own ``RCSS_CONF_DIR`` and working directory, and writes no logs.
After start the helper checks (from ``/proc``) that every socket of the process is bound to
127.0.0.1.

Use in a test module::

    pytest_plugins = ["realserver"]          # registers the fixtures below
    pytestmark = pytest.mark.realserver

    def test_x(real_server):                 # synch_mode=True
        sock.sendto(b"(init T (version 19))\\0", (real_server.host, real_server.port))

    @pytest.mark.parametrize("real_server", [{"synch_mode": False}], indirect=True)
    def test_y(real_server): ...

    def test_z(real_server_factory):
        srv = real_server_factory(synch_mode=False, extra_args=["server::coach_w_referee=true"])
"""
from __future__ import annotations

import os
import re
import shutil
import signal
import socket
import struct
import subprocess
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator, Sequence

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_SHIM_SOURCE = REPO_ROOT.parent / "shared" / "rcss-transcripts" / "tools" / "bind_loopback.c"
SHIM_SOURCE_ENV = "RCSS_BIND_LOOPBACK_C"
LOOPBACK = "127.0.0.1"
NOT_ON_PATH = "rcssserver not on PATH; real-server tests skipped"

# Flags of tools/run_server.sh (the transcripts' server), minus synch_mode and the ports.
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


class RealServerUnavailable(RuntimeError):
    """rcssserver, the shim source or gcc is missing: the real-server tests cannot run here."""


class RealServerError(RuntimeError):
    """rcssserver was found but did not start, or bound a non-loopback address."""


@dataclass(frozen=True)
class SocketAddress:
    """One bound socket of a process, as read from /proc/net/{udp,udp6,tcp,tcp6}."""

    proto: str  # "udp", "udp6", "tcp" or "tcp6"
    ip: str
    port: int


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

    def stop(self, timeout_s: float = 5.0) -> int:
        """SIGTERM (clean "Server Killed. Exiting..."), SIGKILL after ``timeout_s``; exit code."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=timeout_s)
        return self.process.returncode


def find_rcssserver() -> str | None:
    """Path of ``rcssserver`` on PATH, or None."""
    return shutil.which("rcssserver")


def shim_source() -> Path:
    """The bind_loopback.c to compile: ``$RCSS_BIND_LOOPBACK_C`` or the shared transcripts' copy."""
    env = os.environ.get(SHIM_SOURCE_ENV)
    return Path(env) if env else DEFAULT_SHIM_SOURCE


def build_loopback_shim(out_dir: Path, source: Path | None = None) -> Path:
    """Compile the LD_PRELOAD loopback shim into ``out_dir``; return the .so path.

    Raises RealServerUnavailable when the source or gcc is missing, RealServerError when gcc fails.
    """
    src = Path(source) if source is not None else shim_source()
    if not src.is_file():
        raise RealServerUnavailable(
            f"loopback shim source {src} not found (set {SHIM_SOURCE_ENV}); real-server tests skipped")
    gcc = shutil.which("gcc")
    if gcc is None:
        raise RealServerUnavailable("gcc not on PATH (needed for the loopback shim); real-server tests skipped")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    lib = out_dir / "libbind_loopback.so"
    res = subprocess.run([gcc, "-O2", "-shared", "-fPIC", "-o", str(lib), str(src), "-ldl"],
                         capture_output=True, text=True)
    if res.returncode != 0 or not lib.is_file():
        raise RealServerError(f"gcc failed to build the loopback shim from {src}:\n{res.stderr}")
    return lib


def free_udp_ports(n: int) -> list[int]:
    """``n`` distinct UDP ports free on 127.0.0.1 right now (held together, then released)."""
    if n < 1:
        raise ValueError(f"free_udp_ports needs n >= 1, got {n}")
    socks = []
    try:
        for _ in range(n):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            s.bind((LOOPBACK, 0))
            socks.append(s)
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


def _decode_ipv4(hex_addr: str) -> str:
    return socket.inet_ntoa(struct.pack("<I", int(hex_addr, 16)))


def _decode_ipv6(hex_addr: str) -> str:
    words = [int(hex_addr[i:i + 8], 16) for i in range(0, 32, 8)]
    return socket.inet_ntop(socket.AF_INET6, struct.pack("<4I", *words))


def process_socket_addresses(pid: int) -> list[SocketAddress]:
    """Local addresses of every inet socket held by process ``pid`` (Linux /proc)."""
    inodes = set()
    fd_dir = Path(f"/proc/{pid}/fd")
    for fd in fd_dir.iterdir():
        try:
            target = os.readlink(fd)
        except OSError:
            continue
        m = re.fullmatch(r"socket:\[(\d+)\]", target)
        if m:
            inodes.add(m.group(1))
    out = []
    for proto in ("udp", "udp6", "tcp", "tcp6"):
        table = Path(f"/proc/{pid}/net/{proto}")
        if not table.exists():
            continue
        for line in table.read_text().splitlines()[1:]:
            cols = line.split()
            if len(cols) < 10 or cols[9] not in inodes:
                continue
            hex_ip, hex_port = cols[1].split(":")
            ip = _decode_ipv4(hex_ip) if len(hex_ip) == 8 else _decode_ipv6(hex_ip)
            out.append(SocketAddress(proto, ip, int(hex_port, 16)))
    return out


def non_loopback(addresses: Sequence[SocketAddress]) -> list[SocketAddress]:
    """The addresses not bound to 127.0.0.1."""
    return [a for a in addresses if a.ip != LOOPBACK]


def _server_args(ports: Sequence[int], synch_mode: bool, extra_args: Sequence[str]) -> list[str]:
    for a in extra_args:
        if not isinstance(a, str) or not _FLAG_RE.match(a):
            raise ValueError(f"rcssserver extra arg must look like 'server::name=value', got {a!r}")
        if a.startswith(_PORT_FLAGS):
            raise ValueError(f"rcssserver ports are chosen by the fixture; do not pass {a!r}")
    port, coach_port, olcoach_port = ports
    return [
        f"server::synch_mode={'true' if synch_mode else 'false'}",
        *BASE_FLAGS,
        f"server::port={port}",
        f"server::coach_port={coach_port}",
        f"server::olcoach_port={olcoach_port}",
        *extra_args,
    ]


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


def start_real_server(work_dir: Path, shim: Path, *, synch_mode: bool = True,
                      extra_args: Sequence[str] = (), executable: str | None = None,
                      attempts: int = 3, bind_timeout_s: float = 10.0) -> RealServer:
    """Start rcssserver on free loopback ports; return once its three UDP ports are bound.

    ``work_dir`` becomes the server's cwd (with ``conf/`` as RCSS_CONF_DIR and ``server.log``).
    ``extra_args`` are further ``ns::name=value`` flags. Retries with new ports if the server
    exits during start-up (a port taken meanwhile). Raises RealServerUnavailable without
    rcssserver on PATH, RealServerError if it does not start or binds a non-loopback address.
    """
    exe = executable or find_rcssserver()
    if exe is None:
        raise RealServerUnavailable(NOT_ON_PATH)
    work_dir = Path(work_dir)
    conf_dir = work_dir / "conf"
    conf_dir.mkdir(parents=True, exist_ok=True)
    log_path = work_dir / "server.log"
    env = dict(os.environ)
    env["RCSS_CONF_DIR"] = str(conf_dir)
    env["LD_PRELOAD"] = f"{shim}:{env['LD_PRELOAD']}" if env.get("LD_PRELOAD") else str(shim)
    last_log = ""
    for _ in range(max(1, attempts)):
        ports = free_udp_ports(3)
        args = _server_args(ports, synch_mode, extra_args)
        with open(log_path, "wb") as log:
            proc = subprocess.Popen([exe, *args], cwd=work_dir, env=env, stdin=subprocess.DEVNULL,
                                    stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            addrs = _wait_bound(proc, ports, bind_timeout_s)
        except BaseException:
            proc.kill()
            proc.wait()
            raise
        if addrs is None:  # exited during start-up
            last_log = log_path.read_text(errors="replace")
            continue
        server = RealServer(LOOPBACK, ports[0], ports[1], ports[2], synch_mode, work_dir,
                            log_path, tuple(args), proc)
        bad = non_loopback(addrs)
        if bad:
            server.stop()
            raise RealServerError(f"rcssserver bound non-loopback addresses {bad}; is {shim} preloaded?")
        return server
    raise RealServerError(f"rcssserver exited during start-up {attempts} times; last log:\n{last_log}")


@contextmanager
def running_real_server(work_dir: Path, shim: Path, **kwargs) -> Iterator[RealServer]:
    """``start_real_server`` as a context manager that stops the server on exit."""
    server = start_real_server(work_dir, shim, **kwargs)
    try:
        yield server
    finally:
        server.stop()


# ---------------------------------------------------------------- pytest fixtures

@pytest.fixture(scope="session")
def loopback_shim(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The compiled libbind_loopback.so (once per session); skips without rcssserver, shim or gcc."""
    if find_rcssserver() is None:
        pytest.skip(NOT_ON_PATH)
    try:
        return build_loopback_shim(tmp_path_factory.mktemp("rcss-shim"))
    except RealServerUnavailable as exc:
        pytest.skip(str(exc))


@pytest.fixture
def real_server_factory(loopback_shim: Path, tmp_path_factory: pytest.TempPathFactory
                        ) -> Iterator[Callable[..., RealServer]]:
    """A callable ``(synch_mode=True, extra_args=()) -> RealServer``; every server it starts is
    stopped at teardown."""
    started: list[RealServer] = []

    def start(synch_mode: bool = True, extra_args: Sequence[str] = ()) -> RealServer:
        server = start_real_server(tmp_path_factory.mktemp("rcss-run"), loopback_shim,
                                   synch_mode=synch_mode, extra_args=extra_args)
        started.append(server)
        return server

    yield start
    for server in started:
        server.stop()


@pytest.fixture
def real_server(request: pytest.FixtureRequest, real_server_factory: Callable[..., RealServer]) -> RealServer:
    """A fresh rcssserver on free loopback ports (synch_mode=True unless parametrized indirectly
    with a dict such as ``{"synch_mode": False, "extra_args": [...]}``); stopped at teardown."""
    options = dict(getattr(request, "param", None) or {})
    unknown = set(options) - {"synch_mode", "extra_args"}
    if unknown:
        raise ValueError(f"real_server options are synch_mode and extra_args, got {sorted(unknown)}")
    return real_server_factory(**options)
