"""The per-cycle loop of one player: receive, update the world model, decide, send.

Each cycle the server sends ``sense_body`` (and ``see`` when due). In synch mode it then sends
``(think)`` and waits for ``(done)``: the player detects this by itself (the first ``think``)
and from then on acts on ``think``; otherwise it acts on each ``sense_body``. It sends exactly
one body command (plus turn_neck / change_view) per cycle and never blocks on the network for
longer than a cycle. Missed cycles (a jump in the server time, or a cycle with no decision)
are counted and logged. It plays from its own vision, or from the server's fullstate when it is sent
(`agent.world.fullstate`). `PlayerThread` plays one in a background thread; a player in a
process of its own is `agent.process.PlayerProcess`.
"""
from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

from agent.behaviours import Brain
from agent.commands import Command
from agent.connection import PlayerConnection
from agent.protocol import ErrorReply, SenseBody, Think, WarningReply
from agent.record import open_recording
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


def connect_player(team: str, port: int, host: str, goalie: bool = False,
                   record: str | Path | None = None) -> PlayerConnection:
    """A connected `PlayerConnection`, its traffic recorded to the file ``record`` if given
    (`agent.record`; the connection's ``close`` closes it)."""
    conn = PlayerConnection(team, host, port, goalie=goalie)
    if record is not None:
        conn.record = open_recording(record)
    conn.connect()
    return conn


class PlayerThread:
    """A full player (connection, world model, brain) playing in a background thread: for
    trials and tests that drive the server from the same process. ``stop()`` says bye.
    ``use_fullstate``: as `WorldModel`'s (False: vision only, whatever the server sends);
    ``record``: a file to record its traffic to (`agent.record`).
    (`PlayerProcess` plays in a process of its own, beside this one's threads.)"""

    def __init__(self, team: str, port: int, host: str = "127.0.0.1", brain: Brain | None = None,
                 goalie: bool = False, trace: IO[str] | None = None,
                 server_timeout: float = 3.0, use_fullstate: bool = True,
                 record: str | Path | None = None) -> None:
        import threading
        from agent.skills.dribble import DribbleSkill
        self.conn = connect_player(team, port, host, goalie, record)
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
