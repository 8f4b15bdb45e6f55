"""The connected clients of the mock server: each one's own UDP socket, its peer address and
zlib framing, and what the server keeps per client (a player's ear, hear capacity and audio
queues; the trainer's eye, ear and done)."""
from __future__ import annotations

import socket
import zlib
from typing import TYPE_CHECKING

from .state import Player

if TYPE_CHECKING:
    from .server import MockServer

HEAR_MAX = 1


class _Client:
    """A connected client: its own socket, the peer address, zlib framing when on."""

    def __init__(self, sock: socket.socket, addr: tuple[str, int], server: MockServer) -> None:
        self.sock = sock
        self.addr = addr
        self.server = server
        self.compression = -1

    def send(self, text: str) -> None:
        data = text.encode() + b"\x00"
        if self.compression >= 0:
            c = zlib.compressobj(self.compression)
            data = c.compress(data) + c.flush(zlib.Z_SYNC_FLUSH)
        try:
            self.sock.sendto(data, self.addr)
        except OSError:
            return
        self.server._record("send", self, text)

    def decode(self, data: bytes) -> bytes:
        if self.compression >= 0:
            try:
                return zlib.decompressobj().decompress(data)
            except zlib.error:
                return b""
        return data

    def close(self) -> None:
        try:
            self.sock.close()
        except OSError:
            pass


class _PlayerClient(_Client):
    def __init__(self, sock: socket.socket, addr: tuple[str, int], server: MockServer,
                 player: Player) -> None:
        super().__init__(sock, addr, server)
        self.player = player
        self.gaussian = False
        self.clang = (0, 0)
        # ear: side -> [partial, complete]
        self.ear = {"l": [True, True], "r": [True, True]}
        self.hear_cap = {"our": HEAR_MAX, "opp": HEAR_MAX}
        self.audio_coach: list[str] = []
        self.audio_self: list[str] = []
        self.audio_players: list[tuple[Player, str]] = []

    @property
    def name(self) -> str:
        return f"{self.player.team} {self.player.unum}"


class _TrainerClient(_Client):
    def __init__(self, sock: socket.socket, addr: tuple[str, int], server: MockServer) -> None:
        super().__init__(sock, addr, server)
        self.eye = False
        self.ear = False
        self.done = False

    @property
    def name(self) -> str:
        return "trainer"
