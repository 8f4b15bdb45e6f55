"""A player's UDP connection to rcssserver 19 (the socket side of :mod:`agent.protocol`).

    with PlayerConnection("MyTeam") as conn:          # sends (init MyTeam (version 19))
        while True:
            for msg in conn.recv_messages(timeout=0.2):  # every pending message, parsed
                world.update(msg)
                if isinstance(msg, Think):
                    conn.send(commands)
                    conn.done()
    # (bye) is sent on leaving the block, also on KeyboardInterrupt or an exception.

The init goes to host:port (default 127.0.0.1:6000); the server answers ``(init SIDE UNUM
PLAYMODE)`` from a new port, and every later datagram goes there. An init without an answer is
retried ``init_attempts`` times, ``init_timeout`` seconds each; then :class:`ConnectionFailed`
says which host/port and what happened (also for a refusing ``(error ...)`` reply).
"""
from __future__ import annotations

import errno
import logging
import select
import socket
import time
from collections import deque
from typing import IO, Iterable

from agent.protocol import messages as m
from agent.protocol.session import PlayerSession, explain_error
from agent.protocol.wire import CommandLike
from agent.record import record_datagram

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 6000
_RECV_BYTES = 65536


class ConnectionFailed(ConnectionError):
    """The player could not connect. ``host``, ``port``, ``reason`` (a sentence) and
    ``server_error`` (the ``(error X)`` reason, or None when the server never answered).
    ``exit_code`` is what a command line should exit with: 3 no answer, 4 refused by the server.
    """

    def __init__(self, host: str, port: int, reason: str, server_error: str | None = None):
        self.host = host
        self.port = port
        self.reason = reason
        self.server_error = server_error
        self.exit_code = 4 if server_error is not None else 3
        super().__init__(f"cannot connect to rcssserver at {host}:{port}: {reason}")


class PlayerConnection:
    """One player's socket. Use as a context manager (connects on enter, says bye on exit) or
    call :meth:`connect` / :meth:`close`.

    ``team``: team name; ``goalie``: init as the goalie; ``reconnect_unum``: send
    ``(reconnect TEAM UNUM)`` instead; ``init_timeout`` (s per attempt) and ``init_attempts``
    bound the wait for the init reply.
    """

    def __init__(self, team: str, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, *,
                 goalie: bool = False, version: int = 19, reconnect_unum: int | None = None,
                 init_timeout: float = 1.0, init_attempts: int = 3,
                 logger: logging.Logger | None = None):
        if init_timeout <= 0 or init_attempts < 1:
            raise ValueError("init_timeout must be > 0 and init_attempts >= 1")
        self.log = logger or logging.getLogger("agent.connection")
        self.session = PlayerSession(team, version=version, goalie=goalie,
                                     reconnect_unum=reconnect_unum, logger=self.log)
        self.host = host
        self.port = int(port)
        self.init_timeout = float(init_timeout)
        self.init_attempts = int(init_attempts)
        self.server_addr: tuple[str, int] | None = None  # the player's own server port
        self.sock: socket.socket | None = None
        self._pending: deque[m.Message] = deque()
        self._host_ip: str | None = None
        #: a text file to record every datagram in and out to (`agent.record`; `close` closes
        #: it), or None
        self.record: IO[str] | None = None

    # ------------------------------------------------------------------ lifecycle
    def __enter__(self) -> PlayerConnection:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def connect(self) -> m.Message:
        """Send the init (or reconnect) and wait for the reply; switch to the reply's port.

        Returns the ``Init`` (or ``Reconnect``) message, which :meth:`recv_messages` also
        yields first, followed by everything the server sent after it (params, ...).
        Raises :class:`ConnectionFailed` after ``init_attempts`` unanswered tries or at once on
        an ``(error ...)`` reply that refuses the player."""
        if self.sock is not None:
            raise RuntimeError("PlayerConnection.connect: already connected")
        try:
            infos = socket.getaddrinfo(self.host, self.port, socket.AF_INET, socket.SOCK_DGRAM)
        except socket.gaierror as e:
            raise ConnectionFailed(self.host, self.port, f"unknown host ({e})") from None
        self._host_ip = infos[0][4][0]
        init_addr = (self._host_ip, self.port)
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.setblocking(False)
        sock.bind(("0.0.0.0" if self._host_ip != "127.0.0.1" else "127.0.0.1", 0))
        self.sock = sock
        datagram = self.session.init_datagram()
        last = "no reply"
        try:
            for attempt in range(1, self.init_attempts + 1):
                self.log.info("init attempt %d/%d to %s:%d: %s", attempt, self.init_attempts,
                              self.host, self.port, datagram[:-1].decode())
                try:
                    sock.sendto(datagram, init_addr)
                    if self.record is not None:
                        record_datagram(self.record, "out", datagram)
                except OSError as e:
                    last = f"send failed ({e.strerror or e})"
                    self.log.warning("init to %s:%d: %s", self.host, self.port, last)
                    time.sleep(min(self.init_timeout, 0.1))
                    continue
                reply = self._await_init(self.init_timeout)
                if isinstance(reply, m.Message):
                    return reply
                if reply is not None:
                    last = reply
            raise ConnectionFailed(
                self.host, self.port,
                f"{last} to {datagram[:-1].decode()} after {self.init_attempts} attempt(s) of "
                f"{self.init_timeout:g} s (is rcssserver running there?)")
        except BaseException:
            self._close_socket()
            raise

    def _await_init(self, timeout: float) -> m.Message | str | None:
        """Wait up to ``timeout`` s for the init reply. Returns the message, a short reason
        string for a retry, or raises ConnectionFailed for a refusal."""
        deadline = time.monotonic() + timeout
        assert self.sock is not None
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            ready, _, _ = select.select([self.sock], [], [], left)
            if not ready:
                return None
            try:
                data, addr = self.sock.recvfrom(_RECV_BYTES)
            except ConnectionRefusedError:
                return "connection refused (nothing listens on that port)"
            except BlockingIOError:
                continue
            except OSError as e:
                return f"receive failed ({e.strerror or e})"
            if addr[0] != self._host_ip:
                self.log.debug("ignoring a datagram from %s:%d", *addr)
                continue
            for msg in self._receive(data):
                if isinstance(msg, (m.Init, m.Reconnect)):
                    self.server_addr = addr
                    self._pending.append(msg)
                    return msg
                if isinstance(msg, m.ErrorReply):  # an answer to the init: a refusal
                    raise ConnectionFailed(
                        self.host, self.port,
                        f"the server refused {self.session.init_datagram()[:-1].decode()} with "
                        f"(error {msg.reason}): {explain_error(msg.reason)}", msg.reason)
                self._pending.append(msg)

    def close(self) -> None:
        """Send ``(bye)`` (once, if connected) and close the socket and the recording, if
        any. Idempotent."""
        if self.record is not None:
            self.record.close()
            self.record = None
        if self.sock is None:
            return
        if self.server_addr is not None and self.session.state != "closed":
            try:
                self.sock.sendto(self.session.bye_datagram(), self.server_addr)
                self.log.info("sent (bye) to %s:%d", *self.server_addr)
            except OSError as e:
                self.log.warning("could not send (bye): %s", e)
        self._close_socket()

    def _close_socket(self) -> None:
        if self.sock is not None:
            self.sock.close()
            self.sock = None

    # ------------------------------------------------------------------ traffic
    @property
    def connected(self) -> bool:
        """True between a successful connect and close."""
        return self.sock is not None and self.server_addr is not None

    def send(self, commands: Iterable[CommandLike] | CommandLike) -> int:
        """Send commands (``agent.commands`` objects or wire strings) to the player's port,
        packed into NUL-terminated datagrams of at most 8191 bytes. Returns the datagrams sent."""
        if not self.connected:
            raise RuntimeError("PlayerConnection.send: not connected")
        if isinstance(commands, (str,)) or hasattr(commands, "to_wire"):
            commands = [commands]  # type: ignore[list-item]
        datagrams = self.session.command_datagrams(commands)  # type: ignore[arg-type]
        for d in datagrams:
            self._sendto(d)
        return len(datagrams)

    def done(self) -> None:
        """Send ``(done)`` (synch mode: the cycle's commands are complete)."""
        if not self.connected:
            raise RuntimeError("PlayerConnection.done: not connected")
        self._sendto(self.session.done_datagram())

    def _sendto(self, data: bytes) -> None:
        assert self.sock is not None and self.server_addr is not None
        if self.record is not None:
            record_datagram(self.record, "out", data)
        try:
            self.sock.sendto(data, self.server_addr)
        except BlockingIOError:
            select.select([], [self.sock], [], 0.05)
            self.sock.sendto(data, self.server_addr)

    def recv_messages(self, timeout: float = 0.0) -> list[m.Message]:
        """Every message that is pending now, parsed, in arrival order.

        Waits up to ``timeout`` seconds for the first datagram when none is pending (0: do not
        wait), then drains the socket without waiting. Malformed datagrams are logged once per
        kind and skipped; socket errors are logged; this never raises for server input."""
        if self.sock is None:
            raise RuntimeError("PlayerConnection.recv_messages: not connected")
        out = list(self._pending)
        self._pending.clear()
        if not out and timeout > 0:
            try:
                select.select([self.sock], [], [], timeout)
            except (OSError, ValueError) as e:
                self.log.warning("select failed: %s", e)
                return out
        while True:
            try:
                data, addr = self.sock.recvfrom(_RECV_BYTES)
            except (BlockingIOError, InterruptedError):
                break
            except OSError as e:
                if e.errno in (errno.ECONNREFUSED, errno.ECONNRESET):
                    self.log.warning("server port %s unreachable: %s", self.server_addr, e)
                    break
                self.log.warning("receive failed: %s", e)
                break
            if addr[0] != self._host_ip:
                self.log.debug("ignoring a datagram from %s:%d (not the server)", *addr)
                continue
            out.extend(self._receive(data))
        return out

    def _receive(self, data: bytes) -> list[m.Message]:
        if self.record is not None:
            record_datagram(self.record, "in", data)
        return self.session.receive(data)

    @property
    def side(self) -> str | None:
        """``"l"`` or ``"r"`` once connected."""
        return self.session.side

    @property
    def unum(self) -> int | None:
        """The uniform number the server gave."""
        return self.session.unum
