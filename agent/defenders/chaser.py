"""The ``chaser``: a reference defender with perfect information, for real-server trials.

A UDP player of the defending team that reads the server's ``fullstate`` (start the server
with ``server::fullstate_r=true``, or ``_l`` for a left-side chaser) instead of seeing, and each
cycle, in the absolute field frame of the fullstate (not mirrored for the right side), plays the
chaser's rule (`agent.defenders.chaser_rule`: kick when kickable, else tackle at a success
probability of at least 0.5, else run to the earliest reachable point of the ball's path).

`decide` (`chaser_rule`) is the decision on plain numbers (`ChaserState`); `Chaser` adds the socket:
synch mode (answers each ``(think)`` with ``(done)``) and plain mode (acts on each fullstate),
one body command per cycle, and ``release_time``: it sends no body command while the server's
time is below it (trials hold it during placement). `ChaserThread` runs one in a thread,
`ChaserProcess` in a process of its own;
``python -m agent.defenders.chaser --port P --team T`` runs one from the command line.
"""
from __future__ import annotations

import argparse
import logging
import select
import sys
import threading
import time
from dataclasses import dataclass, field

from agent.commands import Command
from agent.connection import ConnectionFailed, PlayerConnection
# the rule on plain numbers, re-exported: the client's users import it from here
from agent.defenders.chaser_rule import (ChaserParams, ChaserState, Intercept,  # noqa: F401
                                         ball_in_body_frame, decide, go_to_one,
                                         intercept_point, tackle_probability)
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.process import shared_int, value_property
from agent.protocol import parse
from agent.protocol.fullstate import FullState, own_attack_angle, parse_fullstate

log = logging.getLogger("agent.defenders.chaser")


def state_of(full: FullState, side: str, unum: int) -> ChaserState | None:
    """The ChaserState of player ``unum`` of ``side`` in a fullstate (None if it or the ball is
    missing)."""
    me = full.player(side, unum)
    if me is None or full.ball is None:
        return None
    b = full.ball
    return ChaserState((me.x, me.y), (me.vx, me.vy), me.body, (b.x, b.y), (b.vx, b.vy),
                       own_attack_angle(side))


@dataclass
class ChaserStats:
    """Counters of a run: cycles acted, held, missed, fullstates received, decide CPU seconds."""

    cycles: int = 0
    held: int = 0
    missed: int = 0
    fullstates: int = 0
    decide_seconds: list[float] = field(default_factory=list)


class Chaser:
    """One connected chaser. ``release_time``: no body command while the server time is below
    it. Raises `ConnectionFailed` when the server does not take it."""

    def __init__(self, team: str, port: int, host: str = "127.0.0.1",
                 params: ChaserParams = ChaserParams(), goalie: bool = False,
                 server_timeout: float = 3.0, release=None) -> None:
        self.params = params
        # ``release``: a shared integer (multiprocessing RawValue) holding release_time, for a
        # chaser in a process of its own (`ChaserProcess`)
        self._release = release if release is not None else shared_int()
        self.conn = PlayerConnection(team, host, port, goalie=goalie)
        self.conn.connect()
        self.side = self.conn.side or "r"
        self.unum = self.conn.unum or 0
        self.sp = DEFAULT_SERVER_PARAMS
        self.types: dict[int, PlayerType] = {}
        self.full: FullState | None = None
        self.synch = False
        self.stopped = False
        self.server_timeout = server_timeout
        self.stats = ChaserStats()
        self.last_command: Command | None = None
        self._acted: int | None = None
        self._thinks_without_fullstate = 0
        self._last_heard = time.monotonic()

    release_time = value_property("_release", "no body command while the server time is below it")

    def run(self) -> ChaserStats:
        """Play until stopped or the server is silent for ``server_timeout`` seconds."""
        while not self.stopped:
            if not self.poll(0.2):
                log.warning("no message from the server for %.0f s: stopping", self.server_timeout)
                break
        return self.stats

    def poll(self, timeout: float = 0.2) -> bool:
        """Handle what has arrived (waiting up to ``timeout`` s); False once the server has been
        silent for ``server_timeout`` seconds."""
        sock = self.conn.sock
        if sock is None:
            return False
        ready, _, _ = select.select([sock], [], [], timeout)
        now = time.monotonic()
        if not ready:
            return now - self._last_heard <= self.server_timeout
        self._last_heard = now
        while True:
            try:
                data = sock.recvfrom(65536)[0]
            except (BlockingIOError, InterruptedError):
                return True
            except OSError as exc:
                log.warning("receive failed: %s", exc)
                return True
            self._handle(data.rstrip(b"\0"))

    def _handle(self, data: bytes) -> None:
        if data.startswith(b"(fullstate"):
            try:
                self.full = parse_fullstate(data.decode())
            except Exception as exc:       # never stop on server input
                log.warning("bad fullstate: %s", exc)
                return
            self.stats.fullstates += 1
            if not self.synch:
                self._act()
        elif data == b"(think)":
            self.synch = True
            if self.full is None:
                self._thinks_without_fullstate += 1
                if self._thinks_without_fullstate == 20:
                    log.warning("no fullstate after 20 cycles: start the server with "
                                "server::fullstate_%s=true", self.side)
            else:
                self._act()
            self.conn.done()
        elif data.startswith((b"(server_param", b"(player_type", b"(error", b"(warning")):
            try:
                msg = parse(data.decode(errors="replace"))
            except Exception as exc:
                log.warning("bad message: %s", exc)
                return
            kind = getattr(msg, "KIND", "")
            if kind == "server_param":
                self.sp = ServerParams.from_dict(msg.params)
            elif kind == "player_type":
                self.types[msg.id] = PlayerType.from_dict(msg.params)
            else:
                log.info("server said %s", msg)

    def _act(self) -> None:
        full = self.full
        if full is None or full.time == self._acted:
            return
        if self._acted is not None and full.time > self._acted + 1:
            self.stats.missed += full.time - self._acted - 1
        self._acted = full.time
        if full.time < self.release_time or full.play_mode != "play_on":
            self.stats.held += 1
            return
        s = state_of(full, self.side, self.unum)
        if s is None:
            return
        me = full.player(self.side, self.unum)
        pt = self.types.get(me.type_id, DEFAULT_PLAYER_TYPE) if me is not None else DEFAULT_PLAYER_TYPE
        t0 = time.thread_time()
        cmd = decide(s, pt, self.sp, self.params)
        self.stats.decide_seconds.append(time.thread_time() - t0)
        self.conn.send(cmd)
        self.last_command = cmd
        self.stats.cycles += 1

    def close(self) -> None:
        """Say bye and close the socket (idempotent)."""
        self.stopped = True
        self.conn.close()


def _fullstates(chaser: Chaser) -> int:
    """In a `ChaserProcess` (by `apply`): the fullstates received so far."""
    return chaser.stats.fullstates


class ChaserProcess:
    """A `Chaser` playing in a process of its own (`agent.process.ClientProcess`: forked, its
    own session, stopped by its pid); ``release_time`` is shared memory; ``stats`` come back
    at ``stop()``, ``fullstates()`` asks the child now."""

    def __init__(self, team: str, port: int, host: str = "127.0.0.1",
                 params: ChaserParams = ChaserParams(), goalie: bool = False,
                 server_timeout: float = 3.0) -> None:
        import functools
        from agent.process import ClientProcess
        self._release = shared_int()
        self.process = ClientProcess(
            functools.partial(Chaser, team, port, host, params, goalie, server_timeout,
                              self._release), f"chaser-{team}", ChaserStats())
        self.unum, self.side = self.process.unum, self.process.side

    @property
    def pid(self) -> int:
        return self.process.pid

    @property
    def stats(self) -> ChaserStats:
        return self.process.stats

    @property
    def error(self):
        return self.process.error

    def fullstates(self) -> int:
        return self.process.apply(_fullstates)

    release_time = value_property("_release")

    def stop(self) -> None:
        self.process.stop()


class ChaserThread:
    """A `Chaser` playing in a background thread; ``stop()`` ends it and says bye."""

    def __init__(self, team: str, port: int, host: str = "127.0.0.1",
                 params: ChaserParams = ChaserParams(), goalie: bool = False,
                 server_timeout: float = 3.0) -> None:
        self.chaser = Chaser(team, port, host, params, goalie, server_timeout)
        self._release = self.chaser._release
        self.conn = self.chaser.conn
        self.unum = self.conn.unum
        self.error: BaseException | None = None
        self.thread = threading.Thread(target=self._run, daemon=True, name="chaser")
        self.thread.start()

    def _run(self) -> None:
        try:
            self.chaser.run()
        except BaseException as exc:   # reported through .error
            self.error = exc

    @property
    def stats(self) -> ChaserStats:
        return self.chaser.stats

    def fullstates(self) -> int:
        return self.chaser.stats.fullstates

    release_time = value_property("_release")

    def stop(self) -> None:
        self.chaser.stopped = True
        self.thread.join(5)
        self.chaser.close()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m agent.defenders.chaser",
                                 description="a perfect-information chaser (needs fullstate)")
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=6000)
    ap.add_argument("--team", default="Defenders")
    ap.add_argument("--goalie", action="store_true")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s")
    try:
        c = Chaser(args.team, args.port, args.host, goalie=args.goalie)
    except ConnectionFailed as exc:
        print(f"error: {exc}", file=sys.stderr)
        return exc.exit_code
    try:
        c.run()
    except KeyboardInterrupt:
        pass
    finally:
        c.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
