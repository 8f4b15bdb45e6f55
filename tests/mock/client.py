"""A raw UDP test client for the mock (or a real) rcssserver: bytes in, strings out.

No parsing beyond the message head; tests use it to speak the protocol by hand.
"""
from __future__ import annotations

import socket
import time
import zlib


class RawClient:
    """One UDP socket on 127.0.0.1. ``init`` sends to the init port and adopts the address
    the reply came from (the server's per-client socket), as a real client must."""

    def __init__(self, host: str, port: int, timeout: float = 3.0) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(timeout)
        self.init_addr = (host, port)
        self.addr: tuple[str, int] | None = None
        self.timeout = timeout
        self.compressed = False

    def send_raw(self, data: bytes, to_init_port: bool = False) -> None:
        """Send bytes exactly as given (no NUL added)."""
        self.sock.sendto(data, self.init_addr if to_init_port or self.addr is None else self.addr)

    def send(self, text: str, to_init_port: bool = False) -> None:
        """Send ``text`` NUL-terminated (zlib-framed after ``(ok compression N)``)."""
        data = text.encode() + b"\x00"
        if self.compressed:
            c = zlib.compressobj(1)
            data = c.compress(data) + c.flush(zlib.Z_SYNC_FLUSH)
        self.send_raw(data, to_init_port)

    def recv(self, timeout: float | None = None) -> str:
        """The next datagram as text, trailing NUL stripped (``socket.timeout`` if none)."""
        self.sock.settimeout(self.timeout if timeout is None else timeout)
        data, addr = self.sock.recvfrom(65536)
        if self.compressed:
            data = zlib.decompressobj().decompress(data)
        if self.addr is None:
            self.addr = addr
        return data.rstrip(b"\x00").decode("latin-1")

    def recv_from(self, timeout: float | None = None) -> tuple[str, tuple[str, int]]:
        """Like ``recv`` but also the sender's address."""
        self.sock.settimeout(self.timeout if timeout is None else timeout)
        data, addr = self.sock.recvfrom(65536)
        return data.rstrip(b"\x00").decode("latin-1"), addr

    def init(self, text: str) -> list[str]:
        """Send an init message to the init port; return every reply up to and including
        ``(ok synch_see)`` (player) or the last ``player_type`` (trainer: 21 messages)."""
        self.addr = None
        self.send(text, to_init_port=True)
        out = [self.recv()]
        if out[0].startswith("(error"):
            return out
        player = out[0].startswith("(init l") or out[0].startswith("(init r")
        while True:
            out.append(self.recv())
            if player and out[-1] == "(ok synch_see)":
                return out
            if not player and out[-1].startswith("(player_type (id 17)"):
                return out

    def until(self, head: str, timeout: float | None = None) -> list[str]:
        """Receive until a message starting with ``head``; returns all of them (in order)."""
        deadline = time.monotonic() + (self.timeout if timeout is None else timeout)
        out = []
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"no message starting with {head!r}; got {out[-5:]}")
            out.append(self.recv(left))
            if out[-1].startswith(head):
                return out

    def drain(self, wait: float = 0.0) -> list[str]:
        """Every datagram that arrives within ``wait`` seconds from now (at least the ones
        already queued)."""
        deadline = time.monotonic() + wait
        out = []
        while True:
            left = deadline - time.monotonic()
            try:
                out.append(self.recv(max(left, 0.001)))
            except (socket.timeout, TimeoutError):
                return out
            if left <= 0:
                return out

    def close(self) -> None:
        self.sock.close()
