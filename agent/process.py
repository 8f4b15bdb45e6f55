"""Clients in processes of their own: `ClientProcess` (forked from this process on Linux,
so what it needs is inherited, not pickled; stopped by its pid) and `PlayerProcess` (a full
player in one), with the shared-memory values the trials use to talk to them (`shared_int`,
`value_property`)."""
from __future__ import annotations

import atexit
import logging
import os
import select
import signal
import time
import traceback
from pathlib import Path

from agent.behaviours import Brain
from agent.player import Player, PlayerStats, connect_player
from agent.world import WorldModel

log = logging.getLogger("agent.player")


def shared_int(value: int = 0):
    """An integer in shared memory (``.value``) that a process forked later sees change."""
    import multiprocessing
    return multiprocessing.get_context("fork").RawValue("q", value)


def value_property(attr: str, doc: str | None = None) -> property:
    """A property that reads and writes ``getattr(self, attr).value`` (a `shared_int`)."""
    return property(lambda self: getattr(self, attr).value,
                    lambda self, v: setattr(getattr(self, attr), "value", int(v)), doc=doc)


_LIVE_PROCESSES: dict[int, "ClientProcess"] = {}


def _stop_live_processes() -> None:
    for p in list(_LIVE_PROCESSES.values()):
        p.kill()


atexit.register(_stop_live_processes)


def _die_with_parent() -> None:
    """Linux: SIGKILL this process when its parent dies (prctl PR_SET_PDEATHSIG)."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)      # PR_SET_PDEATHSIG
    except Exception:                               # not Linux: the parent's atexit stops it
        pass


def _make_player(team: str, port: int, host: str, brain: Brain, goalie: bool,
                 server_timeout: float, use_fullstate: bool = True,
                 record: str | Path | None = None) -> Player:
    """A connected `Player` (in a `PlayerProcess`)."""
    return Player(connect_player(team, port, host, goalie, record),
                  WorldModel(team, use_fullstate), brain, None, server_timeout=server_timeout)


def _process_main(ctl, make, parent: int) -> None:
    """The child's side of `ClientProcess`: ``make()`` (a connected client: ``conn``,
    ``poll(timeout)``, ``stats``, ``stopped``), report ("ready", unum, side), then play,
    answering the parent's ("apply", func, args) and ("stop",) between cycles; last
    ("stopped", stats, error text or None)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)    # a Ctrl-C is the parent's to handle
    try:
        os.setsid()         # a session of its own, as the server's: the terminal's signals are
    except OSError:         # the parent's, which stops it by its pid (and its own scheduling
        pass                # group where the kernel groups by session: sched_autogroup)
    _die_with_parent()
    if os.getppid() != parent:
        os._exit(1)
    try:
        client = make()
    except BaseException as exc:
        ctl.send(("error", f"{type(exc).__name__}: {exc}"))
        return
    conn = client.conn
    target = getattr(client, "brain", client)       # what `apply` works on
    ctl.send(("ready", conn.unum, conn.side))
    error = None
    try:
        while not client.stopped:
            ready, _, _ = select.select([conn.sock, ctl], [], [], 0.5)
            if ctl in ready:
                msg = ctl.recv()
                if msg[0] == "stop":
                    break
                if msg[0] == "apply":
                    try:
                        result = msg[1](target, *msg[2])
                        ctl.send(("applied", None, result))
                    except Exception as exc:
                        ctl.send(("applied", f"{type(exc).__name__}: {exc}", None))
            if not client.poll(timeout=0.0):
                log.warning("no message from the server for %.0f s: stopping",
                            client.server_timeout)
                break
    except BaseException:
        error = traceback.format_exc()
    finally:
        conn.close()
        try:
            ctl.send(("stopped", client.stats, error))
        except OSError:
            pass


class ClientProcess:
    """A connected client (``make()`` builds it in the child: a `Player`, an
    `agent.defenders.chaser.Chaser`) playing in a process of its own, forked from this one
    (Linux; what ``make`` needs is inherited, not pickled), so that its decisions run beside
    this process's threads instead of sharing their interpreter lock. Connected when the
    constructor returns (``unum``, ``side``). ``apply(func, *args)`` runs ``func(target, *args)``
    in the child between cycles (the target: a player's brain, else the client). ``stop()``
    says bye and collects ``stats``; a child that does not end within ``stop_timeout`` s is
    stopped by its pid (SIGTERM, then SIGKILL), and one left when Python exits or its parent
    dies is killed. ``error``: the child's exception, or its unexpected exit."""

    def __init__(self, make, name: str, stats=None, start_timeout: float = 10.0,
                 stop_timeout: float = 5.0) -> None:
        import multiprocessing
        ctx = multiprocessing.get_context("fork")
        self._ctl, child = ctx.Pipe()
        self.stop_timeout = stop_timeout
        self.stats = stats
        self.unum: int | None = None
        self.side: str | None = None
        self._error: str | None = None
        self._ended = False            # the child sent "stopped"
        self._stopping = False
        self.process = ctx.Process(target=_process_main, name=name, daemon=True,
                                   args=(child, make, os.getpid()))
        self.process.start()
        child.close()
        _LIVE_PROCESSES[self.pid] = self
        try:
            reply = self._recv(start_timeout, "ready")
        except BaseException:
            self.kill()
            raise
        if reply[0] == "error":
            self.kill()
            raise ConnectionError(f"{name} process {self.pid}: {reply[1]}")
        _, self.unum, self.side = reply

    @property
    def pid(self) -> int:
        return self.process.pid

    def _recv(self, timeout: float, want: str):
        """The child's next message of kind ``want`` (or "error"/"stopped"), within
        ``timeout`` s; a "stopped" is recorded."""
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0 or not self._ctl.poll(left):
                raise TimeoutError(f"{self.process.name} process {self.pid}: no {want!r} within {timeout:g} s")
            try:
                msg = self._ctl.recv()
            except EOFError:
                raise RuntimeError(f"{self.process.name} process {self.pid} ended "
                                   f"(exit code {self.process.exitcode})") from None
            if msg[0] == "stopped":
                self._ended = True
                self.stats, self._error = msg[1], msg[2]
            if msg[0] in (want, "error", "stopped"):
                return msg

    def apply(self, func, *args, timeout: float = 10.0):
        """Run ``func(brain, *args)`` in the child between two cycles and return its result
        (``func``, ``args`` and the result are pickled: a module-level function)."""
        if self._ended or not self.process.is_alive():
            raise RuntimeError(f"{self.process.name} process {self.pid} is not running")
        self._ctl.send(("apply", func, args))
        reply = self._recv(timeout, "applied")
        if reply[0] != "applied":
            raise RuntimeError(f"{self.process.name} process {self.pid} ended before apply: {self._error}")
        if reply[1] is not None:
            raise RuntimeError(f"{self.process.name} process {self.pid}: apply failed: {reply[1]}")
        return reply[2]

    @property
    def error(self) -> BaseException | None:
        if self._error:
            return RuntimeError(f"{self.process.name} process {self.pid} failed:\n{self._error}")
        code = self.process.exitcode
        if not self._stopping and code not in (None, 0):
            return RuntimeError(f"{self.process.name} process {self.pid} exited with {code}")
        return None

    def stop(self) -> None:
        """Say bye (the child does), collect the stats, and make sure the child has ended."""
        self._stopping = True
        if not self._ended and self.process.is_alive():
            try:
                self._ctl.send(("stop",))
                self._recv(self.stop_timeout, "stopped")
            except (OSError, EOFError, TimeoutError, RuntimeError):
                pass
        self.process.join(self.stop_timeout if self._ended else 0.5)
        self.kill()

    def kill(self) -> None:
        """Stop the child by its pid now (SIGTERM, then SIGKILL); idempotent."""
        self._stopping = True
        p = self.process
        if p.is_alive():
            p.terminate()
            p.join(2)
            if p.is_alive():
                p.kill()
                p.join(2)
        _LIVE_PROCESSES.pop(self.pid, None)
        try:
            self._ctl.close()
        except OSError:
            pass


class PlayerProcess(ClientProcess):
    """A full player (connection, world model, ``brain``) in a process of its own (see
    `ClientProcess`; ``apply`` works on its brain; ``use_fullstate`` and ``record`` as
    `PlayerThread`'s)."""

    def __init__(self, team: str, port: int, host: str = "127.0.0.1", brain: Brain | None = None,
                 goalie: bool = False, server_timeout: float = 3.0, start_timeout: float = 10.0,
                 stop_timeout: float = 5.0, use_fullstate: bool = True,
                 record: str | Path | None = None) -> None:
        import functools
        from agent.skills.dribble import DribbleSkill
        make = functools.partial(_make_player, team, port, host,
                                 brain or Brain(DribbleSkill(), goalie=goalie), goalie,
                                 server_timeout, use_fullstate, record)
        super().__init__(make, f"player-{team}", PlayerStats(), start_timeout, stop_timeout)
