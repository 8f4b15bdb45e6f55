"""Keeping rcssserver on 127.0.0.1: the LD_PRELOAD shim that rewrites its ``bind(0.0.0.0)``
(found in the build cache or compiled with gcc), free loopback UDP ports, and the check, from
Linux ``/proc``, of the addresses a process has bound. `offline.rcss.server` starts the server
with them (and re-exports these names)."""
from __future__ import annotations

import os
import re
import shutil
import socket
import struct
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from offline.rcss import build as _build
from offline.rcss.errors import RealServerError, RealServerUnavailable

SHIM_SOURCE_ENV = "RCSS_BIND_LOOPBACK_C"
DEFAULT_SHIM_SOURCE = _build.SHIM_SOURCE
LOOPBACK = "127.0.0.1"


@dataclass(frozen=True)
class SocketAddress:
    """One bound socket of a process, as read from /proc/net/{udp,udp6,tcp,tcp6}."""

    proto: str  # "udp", "udp6", "tcp" or "tcp6"
    ip: str
    port: int


# ------------------------------------------------------------------ the shim

def cached_shim() -> Path | None:
    """The build cache's loopback shim, when the cache holds a complete rcssserver entry."""
    cached = _build.cached_rcssserver()
    if cached is None:
        return None
    shim = cached.path("shim")
    return shim if shim.is_file() else None


def shim_source() -> Path:
    """The bind_loopback.c to compile: ``$RCSS_BIND_LOOPBACK_C`` or the package's own."""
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


def loopback_shim(out_dir: Path | None = None) -> Path:
    """The shim to preload: the cache's (unless ``$RCSS_BIND_LOOPBACK_C`` names a source), else
    compiled into ``out_dir`` (default: a new temporary folder)."""
    if not os.environ.get(SHIM_SOURCE_ENV):
        shim = cached_shim()
        if shim is not None:
            return shim
    if out_dir is None:
        out_dir = Path(tempfile.mkdtemp(prefix="rcss-shim-"))
    return build_loopback_shim(out_dir)


# ------------------------------------------------------------------ sockets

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
