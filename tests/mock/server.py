"""A mock rcssserver 19 for the test suite: UDP on 127.0.0.1, protocol 19, in a thread.

It speaks what the real server speaks (ground truth: ``rcss-transcripts/``): players init on
the player port and are answered from a new per-player socket (init, server_param,
player_param, 18 player_type, ``(ok synch_see)``); each cycle every player gets a
``sense_body``, a ``see`` when its view mode's interval is due, and in synch mode a
``(think)``; the trainer (offline coach) inits on the trainer port and gets ``see_global``
while its eye is on. Errors, warnings and silent refusals are the real server's.

Modes: ``synch=True`` (the default, as the transcripts): a cycle ends when every client sent
``(done)`` or after ``think_timeout`` (1.25 s, a "missed" cycle); ``manual=True`` in synch mode
makes the server wait for ``step(n)`` calls of the test instead of running on; ``synch=False``
is real time, one cycle every ``step_seconds``.

Test hooks (thread-safe, in-process): ``place_ball``, ``place_player``, ``set_play_mode``,
``snapshot``, ``step``, ``wait_for_players``, ``add_defender`` (a mock-controlled opponent that
chases the ball and kicks it away), ``recover``. Noise is off unless ``noise=True``; ``seed``
fixes every random choice (the server's see decisions, tackle success, noise).

The parts of the server, one job each: ``session`` (the clients), ``connect`` (the ports and
handshakes), ``handlers`` (the commands), ``audio`` (hear), ``cycle`` (the cycle loop); the
messages are formatted in ``see``, ``body`` and ``wire``.
"""
from __future__ import annotations

import random
import socket
import threading
import time as _time
from collections.abc import Iterator
from contextlib import contextmanager

from agent.params import DEFAULT_SERVER_PARAMS
from .audio import Audio
from .connect import MAX_PLAYER, Connections
from .cycle import Cycles
from .defender import ScriptedDefender
from .handlers import CommandHandlers
from .session import _Client, _PlayerClient, _TrainerClient
from .sim import Simulator
from .state import Player, World
# the snapshots live in .state now; imported here to keep the old import paths
from .state import PlayerSnapshot, WorldSnapshot  # noqa: F401


class MockServer(Cycles, Connections, CommandHandlers, Audio):
    """The mock rcssserver. Use as a context manager or ``start()`` / ``stop()``.

    Parameters: ``synch`` (synch mode, default True), ``manual`` (synch mode driven by
    ``step``), ``noise`` (motion noise), ``seed``, ``think_timeout`` (s, 1.25 as the real
    server), ``step_seconds`` (real-time cycle length, 0.1), ``before_kickoff_sleep`` (s slept
    per cycle while the time is 0; the real server sleeps 0.05), ``idle_sleep`` (s per cycle
    when no client is waited for), ``auto_play_on`` (a kick in a set play by the side that has
    it switches to play_on, as the real referee does; off like the transcripts'
    ``server::coach=true`` run), ``record`` (keep every datagram in ``log``).
    """

    def __init__(self, *, synch: bool = True, manual: bool = False, noise: bool = False,
                 seed: int = 0, think_timeout: float = 1.25, step_seconds: float = 0.1,
                 before_kickoff_sleep: float = 0.0, idle_sleep: float = 0.005,
                 auto_play_on: bool = False, record: bool = False,
                 host: str = "127.0.0.1") -> None:
        if manual and not synch:
            raise ValueError("MockServer: manual stepping needs synch mode (synch=True)")
        if think_timeout <= 0 or step_seconds <= 0:
            raise ValueError("MockServer: think_timeout and step_seconds must be positive")
        self.synch = synch
        self.manual = manual
        self.think_timeout = think_timeout
        self.step_seconds = step_seconds
        self.before_kickoff_sleep = before_kickoff_sleep
        self.idle_sleep = idle_sleep
        self.host = host
        self.world = World(sp=DEFAULT_SERVER_PARAMS)
        self.sim = Simulator(self.world, noise=noise, seed=seed, auto_play_on=auto_play_on,
                             on_play_mode=self._announce_play_mode)
        self.vision_rng = random.Random(seed + 1)
        self.noise = noise
        self.record = record
        self.log: list[tuple[int, str, str, str]] = []  # (time, "send"|"recv", client, text)
        self.missed_cycles = 0
        self.cycles = 0
        self._finished = 0      # cycles whose think phase is over too (synch mode)
        self._lock = threading.RLock()
        self._cycle_done = threading.Condition(self._lock)
        self._requested = 0
        self._players: list[_PlayerClient] = []
        self._by_addr: dict[tuple[str, int], _Client] = {}
        self._trainer: _TrainerClient | None = None
        self._defenders: list[tuple[Player, ScriptedDefender]] = []
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._error: BaseException | None = None
        self.player_sock = self._bind()
        self.trainer_sock = self._bind()

    # ------------------------------------------------------------------ lifecycle
    def _bind(self) -> socket.socket:
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind((self.host, 0))
        s.setblocking(False)
        return s

    @property
    def player_port(self) -> int:
        """The player (init) port, like rcssserver's 6000."""
        return self.player_sock.getsockname()[1]

    @property
    def trainer_port(self) -> int:
        """The offline coach (trainer) port, like rcssserver's 6001."""
        return self.trainer_sock.getsockname()[1]

    def start(self) -> MockServer:
        """Start the server thread; returns self."""
        if self._thread is not None:
            raise RuntimeError("MockServer.start: already started")
        self._thread = threading.Thread(target=self._run, name="mock-rcssserver", daemon=True)
        self._thread.start()
        return self

    def stop(self, timeout: float = 5.0) -> None:
        """Stop the thread and close every socket (idempotent)."""
        self._stop.set()
        with self._cycle_done:
            self._cycle_done.notify_all()
        if self._thread is not None:
            self._thread.join(timeout)
            if self._thread.is_alive():
                raise RuntimeError("MockServer.stop: the server thread did not stop")
        for c in list(self._players) + ([self._trainer] if self._trainer else []):
            c.close()
        self.player_sock.close()
        self.trainer_sock.close()
        if self._error is not None:
            err, self._error = self._error, None
            raise RuntimeError("MockServer thread failed") from err

    def __enter__(self) -> MockServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    # ------------------------------------------------------------------ hooks
    def place_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        """Put the ball at (x, y) with velocity (vx, vy): field frame, m, m/cycle."""
        with self._lock:
            self.sim.move_ball(x, y, vx, vy)

    def place_player(self, side: str, unum: int, x: float, y: float,
                     body: float | None = None, vx: float | None = None,
                     vy: float | None = None) -> None:
        """Put player (side, unum) at (x, y) (field frame, m); ``body`` radians (global),
        velocity m/cycle; omitted values are kept. ``KeyError`` if there is no such player."""
        with self._lock:
            p = self._player_or_raise(side, unum)
            self.sim.move_player(p, x, y, body, vx, vy)

    def set_play_mode(self, mode: str) -> None:
        """Change the play mode; players hear ``(hear T referee MODE)``."""
        with self._lock:
            self.sim.change_play_mode(mode)

    def recover(self) -> None:
        """Restore every player's stamina (the trainer's ``(recover)``)."""
        with self._lock:
            self.sim.recover()

    def snapshot(self) -> WorldSnapshot:
        """A copy of the true world state now."""
        with self._lock:
            w = self.world
            scripted = {id(p) for p, _ in self._defenders}
            players = {}
            for p in w.players:
                players[(p.side, p.unum)] = PlayerSnapshot(
                    p.side, p.unum, p.team, p.x, p.y, p.vx, p.vy, p.body_c, p.neck_c,
                    p.stamina, p.effort, p.recovery, p.capacity, p.view_width,
                    {"kick": p.kick_count, "dash": p.dash_count, "turn": p.turn_count,
                     "say": p.say_count, "turn_neck": p.turn_neck_count,
                     "catch": p.catch_count, "move": p.move_count,
                     "change_view": p.change_view_count,
                     "change_focus": p.change_focus_count, "tackle": p.tackle_count},
                    p.tackle_cycles, p.enabled, id(p) in scripted)
            b = w.ball
            return WorldSnapshot(w.time, self.cycles, w.play_mode, (b.x, b.y, b.vx, b.vy),
                                 players, (w.score_l, w.score_r))

    def step(self, n: int = 1, timeout: float = 30.0) -> WorldSnapshot:
        """Run (manual mode) or wait for (other modes) ``n`` more simulation cycles; returns
        the snapshot after them. ``TimeoutError`` if they do not come within ``timeout`` s."""
        if n < 0:
            raise ValueError(f"MockServer.step: n must be >= 0, got {n}")
        if self._thread is None:
            raise RuntimeError("MockServer.step: the server is not started")
        deadline = _time.monotonic() + timeout
        with self._cycle_done:
            # synch mode: a cycle is done when its think phase is over (every player has sent
            # its commands and done), not when it has merely started
            def count() -> int:
                return self._finished if self.synch else self.cycles
            target = count() + n
            if self.manual:
                self._requested += n
                self._cycle_done.notify_all()
            while count() < target:
                if self._error is not None:
                    raise RuntimeError("MockServer thread failed") from self._error
                left = deadline - _time.monotonic()
                if left <= 0 or self._stop.is_set():
                    raise TimeoutError(f"MockServer.step: {target - count()} of {n} cycles "
                                       f"not done within {timeout} s")
                self._cycle_done.wait(min(left, 0.1))
        return self.snapshot()

    def wait_for_players(self, n: int, timeout: float = 10.0) -> None:
        """Block until ``n`` player clients are connected (``TimeoutError`` otherwise)."""
        deadline = _time.monotonic() + timeout
        while True:
            with self._lock:
                if len(self._players) >= n:
                    return
            if _time.monotonic() > deadline:
                raise TimeoutError(f"MockServer.wait_for_players: {len(self._players)} of {n} "
                                   f"players connected after {timeout} s")
            _time.sleep(0.005)

    def add_defender(self, side: str, x: float, y: float, body: float = 0.0,
                     team: str | None = None, kick_power: float = 100.0,
                     tackle: bool = False) -> tuple[str, int]:
        """Add a mock-controlled player on ``side`` ("l"/"r") at (x, y) (field frame, m),
        body radians (global). It chases the ball and, when the ball is kickable, kicks it
        away at ``kick_power`` towards the side line it is nearer (``tackle``: also tackles
        when the ball is in tackle range). The team is the side's team (or ``team``, or
        "MockDefenders" when the side has none). Returns (side, unum)."""
        if side not in ("l", "r"):
            raise ValueError(f"add_defender: side must be 'l' or 'r', got {side!r}")
        with self._lock:
            w = self.world
            name = w.team_l if side == "l" else w.team_r
            if not name:
                name = team or "MockDefenders"
                if side == "l":
                    w.team_l = name
                else:
                    w.team_r = name
            elif team is not None and team != name:
                raise ValueError(f"add_defender: side {side} is team {name!r}, not {team!r}")
            unum = len(w.team_players(side)) + 1
            if unum > MAX_PLAYER:
                raise ValueError(f"add_defender: side {side} already has {MAX_PLAYER} players")
            p = self._new_player(side, unum, name, False, 19.0)
            p.x, p.y = x, y
            p.body = p.body_c = body
            self._defenders.append((p, ScriptedDefender(kick_power=kick_power,
                                                        tackle=tackle)))
            return side, unum

    # ------------------------------------------------------------------ internals
    def _player_or_raise(self, side: str, unum: int) -> Player:
        p = self.world.player(side, unum)
        if p is None:
            raise KeyError(f"no player {side} {unum} in the mock world")
        return p

    def _record(self, direction: str, client: _Client, text: str) -> None:
        if self.record:
            self.log.append((self.world.time, direction, client.name, text))


@contextmanager
def running(**kw: object) -> Iterator[MockServer]:
    """``with running(synch=True) as server: ...``: a started MockServer, stopped after."""
    server = MockServer(**kw)  # type: ignore[arg-type]
    server.start()
    try:
        yield server
    finally:
        server.stop()


__all__ = ["MockServer", "PlayerSnapshot", "WorldSnapshot", "running"]
