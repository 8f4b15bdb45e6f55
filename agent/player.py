"""The per-cycle loop of one player: receive, update the world model, decide, send.

Each cycle the server sends ``sense_body`` (and ``see`` when due). In synch mode it then sends
``(think)`` and waits for ``(done)``: the player detects this by itself (the first ``think``)
and from then on acts on ``think``; otherwise it acts on each ``sense_body``. It sends exactly
one body command (plus turn_neck / change_view) per cycle and never blocks on the network for
longer than a cycle. Missed cycles (a jump in the server time, or a cycle with no decision)
are counted and logged. It plays from its own vision, or from the server's fullstate when it is sent
(`agent.world.fullstate`).
"""
from __future__ import annotations

import atexit
import json
import logging
import math
import os
import select
import signal
import time
import traceback
from dataclasses import dataclass, field
from typing import IO

from agent.behaviours import Brain
from agent.commands import Command
from agent.connection import PlayerConnection
from agent.protocol import ErrorReply, SenseBody, Think, WarningReply
from agent.world import WorldModel

log = logging.getLogger("agent.player")


@dataclass
class PlayerStats:
    """Counters of a run: cycles acted, missed cycles; CPU seconds (of this thread) per
    decision, and per cycle from the cycle's first message to the commands sent (parse +
    world update + decide + send)."""

    cycles: int = 0
    missed: int = 0
    decide_seconds: list[float] = field(default_factory=list)
    cycle_seconds: list[float] = field(default_factory=list)


class Player:
    """One connected player. ``trace``: a text file receiving one JSON line per cycle."""

    def __init__(self, connection: PlayerConnection, world: WorldModel, brain: Brain,
                 trace: IO[str] | None = None, server_timeout: float = 10.0) -> None:
        self.conn = connection
        self.world = world
        self.brain = brain
        self.trace = trace
        self.server_timeout = server_timeout
        self.synch = False
        self.stopped = False            # set (from another thread) to leave run() cleanly
        self.stats = PlayerStats()
        self._acted_time: int | None = None
        self._cycle_start: float | None = None
        self._last_heard = time.monotonic()

    def run(self, until_time: int | None = None) -> PlayerStats:
        """Play until the server goes away (nothing heard for ``server_timeout`` s) or, with
        ``until_time``, the server's clock reaches that cycle."""
        while not self.stopped and (until_time is None or self.world.time < until_time):
            if not self.poll(timeout=0.5):
                log.warning("no message from the server for %.0f s: stopping", self.server_timeout)
                break
        return self.stats

    def poll(self, timeout: float = 0.5) -> bool:
        """Handle what has arrived (waiting up to ``timeout`` s); False when the server has been
        silent for ``server_timeout`` seconds."""
        msgs = self.conn.recv_messages(timeout=timeout)
        if self._cycle_start is None:
            self._cycle_start = time.thread_time()
        now = time.monotonic()
        if msgs:
            self._last_heard = now
        elif now - self._last_heard > self.server_timeout:
            return False
        for msg in msgs:
            self.world.update(msg)
            if isinstance(msg, Think):
                self.synch = True
                self._act()
                self.conn.done()
            elif isinstance(msg, SenseBody) and not self.synch:
                self._act()
            elif isinstance(msg, (ErrorReply, WarningReply)):
                log.warning("server said %s", msg)
        return True

    def _act(self) -> None:
        w = self.world
        if self._acted_time is not None and w.time == self._acted_time and w.time != 0:
            return          # one decision per cycle (time stays 0 before kick-off)
        if self._acted_time is not None and w.time > self._acted_time + 1:
            missed = w.time - self._acted_time - 1
            self.stats.missed += missed
            log.info("missed %d cycle(s) before %d", missed, w.time)
        t0 = time.thread_time()
        try:
            commands = self.brain.decide(w)
        except Exception:   # a bug must not stop the player: log it, do a harmless dash
            log.exception("decision failed at cycle %d", w.time)
            from agent.commands import Dash
            commands = [Dash(0.0)]
        self.stats.decide_seconds.append(time.thread_time() - t0)
        self.conn.send(commands)
        if self._cycle_start is not None:
            self.stats.cycle_seconds.append(time.thread_time() - self._cycle_start)
        self._cycle_start = None
        w.note_commands(commands)
        self._acted_time = w.time
        self.stats.cycles += 1
        if self.trace is not None:
            self._trace(commands)

    def _trace(self, commands: list[Command]) -> None:
        w = self.world
        ob = w.obstacle()
        rec = {"cycle": w.time, "play_mode": w.play_mode,
               "self": [round(w.me.x, 3), round(w.me.y, 3)],
               "body": round(math.degrees(w.me.body), 2),
               "vel": [round(w.me.vx, 4), round(w.me.vy, 4)],
               "ball": None if w.ball is None else [round(w.ball.x, 3), round(w.ball.y, 3)],
               "obstacle": None if ob is None else [round(ob.x, 3), round(ob.y, 3)],
               "action": self.brain.last_action,
               "commands": [c.to_wire() for c in commands]}
        self.trace.write(json.dumps(rec) + "\n")


class PlayerThread:
    """A full player (connection, world model, brain) playing in a background thread: for
    trials and tests that drive the server from the same process. ``stop()`` says bye.
    ``use_fullstate``: as `WorldModel`'s (False: vision only, whatever the server sends).
    (`PlayerProcess` plays in a process of its own, beside this one's threads.)"""

    def __init__(self, team: str, port: int, host: str = "127.0.0.1", brain: Brain | None = None,
                 goalie: bool = False, trace: IO[str] | None = None,
                 server_timeout: float = 3.0, use_fullstate: bool = True) -> None:
        import threading
        from agent.skills.dribble import DribbleSkill
        self.conn = PlayerConnection(team, host, port, goalie=goalie)
        self.conn.connect()
        self.world = WorldModel(team, use_fullstate)
        self.player = Player(self.conn, self.world, brain or Brain(DribbleSkill(), goalie=goalie),
                             trace, server_timeout=server_timeout)
        self.error: BaseException | None = None
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self) -> None:
        try:
            self.player.run()
        except BaseException as exc:  # reported through .error
            self.error = exc

    @property
    def unum(self) -> int | None:
        return self.conn.unum

    @property
    def stats(self) -> PlayerStats:
        return self.player.stats

    def apply(self, func, *args):
        """``func(brain, *args)`` on the player's brain (as `PlayerProcess.apply`)."""
        return func(self.player.brain, *args)

    def stop(self) -> None:
        """Leave the game: end the loop (within one receive wait), then say bye."""
        self.player.stopped = True
        self.thread.join(5)
        self.conn.close()


# ------------------------------------------------------------------ a player in a process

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
                 server_timeout: float, use_fullstate: bool = True) -> Player:
    """A connected `Player` (in a `PlayerProcess`)."""
    conn = PlayerConnection(team, host, port, goalie=goalie)
    conn.connect()
    return Player(conn, WorldModel(team, use_fullstate), brain, None,
                  server_timeout=server_timeout)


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
    `ClientProcess`; ``apply`` works on its brain; ``use_fullstate`` as `PlayerThread`'s)."""

    def __init__(self, team: str, port: int, host: str = "127.0.0.1", brain: Brain | None = None,
                 goalie: bool = False, server_timeout: float = 3.0, start_timeout: float = 10.0,
                 stop_timeout: float = 5.0, use_fullstate: bool = True) -> None:
        import functools
        from agent.skills.dribble import DribbleSkill
        make = functools.partial(_make_player, team, port, host,
                                 brain or Brain(DribbleSkill(), goalie=goalie), goalie,
                                 server_timeout, use_fullstate)
        super().__init__(make, f"player-{team}", PlayerStats(), start_timeout, stop_timeout)
