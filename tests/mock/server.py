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
"""
from __future__ import annotations

import math
import random
import re
import select
import socket
import sys
import threading
import time as _time
import zlib
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field

from agent.params import DEFAULT_SERVER_PARAMS, TRANSCRIPT_PLAYER_TYPES
from . import see as see_mod
from .body import sense_body
from .commands import Cmd, IllegalCommand, TrainerCmd, parse_player, parse_trainer
from .defender import ScriptedDefender
from .sim import Simulator
from .state import PLAY_MODES, Player, World
from .wire import (
    deg2rad,
    normalize_angle,
    player_param_line,
    player_type_lines,
    rad2ideg,
    server_param_line,
)

MAX_MESG = 8192
SAY_MSG_SIZE = 10
AUDIO_CUT_DIST = 50.0
HEAR_MAX = 1
MAX_PLAYER = 11
SUPPORTED_VERSIONS = (18.0, 20.0)  # [min, max): the v18/v19 message formats

_INIT_TEAM = re.compile(r"\s*\(\s*init\s*([+-_a-zA-Z0-9]{0,15})\s*")
_VERSION = re.compile(r"\s*\(\s*version\s+([+\-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+\-]?[0-9]+)?)"
                      r"\s*\)\s*")
_RECONNECT = re.compile(r"\s*\(\s*reconnect\s+(\S{1,127})\s+([+\-]?[0-9]+)")
_TRAINER_COM = re.compile(r"\s*\(\s*([-0-9a-zA-Z.+*/?<>_]+)")
_TRAINER_INIT = re.compile(r"\s*\(\s*init\s*\(\s*version\s+([+\-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)"
                           r"(?:[eE][+\-]?[0-9]+)?)\s*\)\s*\)")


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


@dataclass(frozen=True)
class PlayerSnapshot:
    """A player's true state: field frame (global, +y down), m, m/cycle, radians."""

    side: str
    unum: int
    team: str
    x: float
    y: float
    vx: float
    vy: float
    body: float
    neck: float
    stamina: float
    effort: float
    recovery: float
    capacity: float
    view_width: str
    counts: dict[str, int]
    tackle_cycles: int
    enabled: bool
    scripted: bool


@dataclass(frozen=True)
class WorldSnapshot:
    """The true world at one moment: ``time``, ``play_mode``, ``cycles`` (simulation steps
    run since start, advancing before kick-off too), ``ball`` (x, y, vx, vy), ``players``
    keyed by (side, unum)."""

    time: int
    cycles: int
    play_mode: str
    ball: tuple[float, float, float, float]
    players: dict[tuple[str, int], PlayerSnapshot] = field(default_factory=dict)
    score: tuple[int, int] = (0, 0)


class MockServer:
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

    def _new_player(self, side: str, unum: int, team: str, goalie: bool,
                    version: float) -> Player:
        p = Player(side=side, unum=unum, team=team, ptype=TRANSCRIPT_PLAYER_TYPES[0],
                   goalie=goalie, version=version)
        p.x = -(unum * 3 * p.sign)
        p.y = -self.world.sp.pitch_width / 2.0 - 3.0
        p.body_c = 0.0 if side == "l" else math.pi  # SideDirection; M_angle_body stays 0
        p.body = 0.0
        p.stamina = self.world.sp.stamina_max
        p.effort = float(p.ptype.effort_max)
        p.capacity = self.world.sp.stamina_capacity
        p.synch_see = True
        p.set_view_width("normal")
        self.world.players.append(p)
        return p

    def _announce_play_mode(self, mode: str) -> None:
        t = self.world.time
        for c in self._players:
            c.send(f"(hear {t} referee {mode})")
        if self._trainer is not None and self._trainer.ear:
            self._trainer.send(f"(hear referee {t} {mode})")

    # ------------------------------------------------------------------ the loop
    def _sockets(self) -> list[socket.socket]:
        socks = [self.player_sock, self.trainer_sock]
        socks += [c.sock for c in self._players]
        if self._trainer is not None:
            socks.append(self._trainer.sock)
        return socks

    def _poll(self, timeout: float) -> None:
        """Wait up to ``timeout`` s for datagrams and handle all that are there."""
        try:
            ready, _, _ = select.select(self._sockets(), [], [], max(0.0, timeout))
        except (OSError, ValueError):
            return
        for s in ready:
            while True:
                try:
                    data, addr = s.recvfrom(MAX_MESG)
                except (BlockingIOError, InterruptedError):
                    break
                except OSError:
                    break
                with self._lock:
                    self._dispatch(s, data, addr)

    def _run(self) -> None:
        try:
            if self.synch:
                self._run_synch()
            else:
                self._run_realtime()
        except BaseException as exc:  # reported by stop() / step()
            self._error = exc
            print(f"mock rcssserver thread failed: {exc!r}", file=sys.stderr)
        finally:
            with self._cycle_done:
                self._cycle_done.notify_all()

    def _run_synch(self) -> None:
        while not self._stop.is_set():
            if self.manual:
                while not self._stop.is_set():
                    with self._lock:
                        if self._requested > 0:
                            self._requested -= 1
                            break
                    self._poll(0.01)
                if self._stop.is_set():
                    return
            self._cycle_phase()
            self._think_phase()
            with self._cycle_done:
                self._finished += 1
                self._cycle_done.notify_all()
            if self.world.time <= 0 and self.before_kickoff_sleep > 0:
                self._poll(self.before_kickoff_sleep)

    def _run_realtime(self) -> None:
        next_tick = _time.monotonic() + self.step_seconds
        while not self._stop.is_set():
            self._poll(next_tick - _time.monotonic())
            if _time.monotonic() < next_tick:
                continue
            next_tick += self.step_seconds
            self._cycle_phase()
            with self._lock:
                for p, brain in self._defenders:
                    self._act_scripted(p, brain)
            with self._cycle_done:
                self._cycle_done.notify_all()

    def _cycle_phase(self) -> None:
        """Step, then sense_body, audio, see (when due) and see_global to everyone."""
        with self._lock:
            self.sim.step()
            self.cycles += 1
            for c in self._players:
                c.hear_cap = {k: min(HEAR_MAX, v + 1) for k, v in c.hear_cap.items()}
            w = self.world
            for c in self._players:
                if c.player.enabled:
                    c.send(sense_body(c.player, w.time))
            for c in self._players:
                self._deliver_audio(c)
            for p in w.players:
                p.ball_collide = p.player_collide = p.post_collide = False
            for c in self._players:
                p = c.player
                if not (p.enabled and p.synch_see):
                    continue
                p.send_count += 1
                if p.send_count >= p.visual_send_interval:
                    p.send_count = 0
                    c.send(see_mod.see(w, p, self.vision_rng, gaussian=c.gaussian,
                                       exact_point_dir=not self.noise))
            if self._trainer is not None and self._trainer.eye:
                self._trainer.send(see_mod.see_global(w))

    def _think_phase(self) -> None:
        with self._lock:
            waiting: list[_Client] = [c for c in self._players if c.player.enabled]
            if self._trainer is not None and self._trainer.eye:
                waiting.append(self._trainer)
            for c in waiting:
                if isinstance(c, _TrainerClient):
                    c.done = False
                c.send("(think)")
            for p, brain in self._defenders:
                self._act_scripted(p, brain)
        if not waiting:
            if self.idle_sleep > 0 and not self.manual:
                self._poll(self.idle_sleep)
            else:
                self._poll(0.0)
            return
        deadline = _time.monotonic() + self.think_timeout
        while not self._stop.is_set():
            with self._lock:
                pending = [c for c in waiting if self._is_pending(c)]
            if not pending:
                return
            left = deadline - _time.monotonic()
            if left <= 0:
                with self._lock:
                    if self.world.time > 0:
                        self.missed_cycles += 1
                        print(f"Someone missed a cycle at {self.world.time}", file=sys.stderr)
                return
            self._poll(min(left, 0.05))

    def _is_pending(self, c: _Client) -> bool:
        if isinstance(c, _PlayerClient):
            return c in self._players and c.player.enabled and not c.player.done_received
        return c is self._trainer and c.eye and not c.done  # type: ignore[attr-defined]

    def _act_scripted(self, p: Player, brain: ScriptedDefender) -> None:
        for cmd in brain.decide(self.world, p):
            self._apply_player_command(None, p, cmd)

    # ------------------------------------------------------------------ datagrams
    def _dispatch(self, sock: socket.socket, data: bytes, addr: tuple[str, int]) -> None:
        if sock is self.player_sock:
            self._on_init_port(data, addr)
        elif sock is self.trainer_sock:
            self._on_trainer_port(data, addr)
        else:
            for c in self._players:
                if c.sock is sock:
                    if addr == c.addr:
                        self._on_player(c, data)
                    return
            t = self._trainer
            if t is not None and t.sock is sock and addr == t.addr:
                self._on_trainer(t, data)

    @staticmethod
    def _cstring(data: bytes) -> str:
        text = data.split(b"\x00", 1)[0].decode("latin-1")
        return text

    def _reply_from(self, sock: socket.socket, addr: tuple[str, int], text: str) -> None:
        try:
            sock.sendto(text.encode() + b"\x00", addr)
        except OSError:
            return
        if self.record:
            self.log.append((self.world.time, "send", f"{addr[0]}:{addr[1]}", text))

    def _on_init_port(self, data: bytes, addr: tuple[str, int]) -> None:
        known = self._by_addr.get(addr)
        if isinstance(known, _PlayerClient):
            known.send("(error only_init_allowed_on_init_port)")
            return
        if data.endswith(b"\n"):
            data = data[:-1]
        text = self._cstring(data)
        if text.startswith("(init "):
            self._init_player(text, addr)
        elif text.startswith("(reconnect "):
            self._reconnect_player(text, addr)
        else:
            self._reply_from(self.player_sock, addr, "(error unknown_command)")

    def _init_player(self, text: str, addr: tuple[str, int]) -> None:
        m = _INIT_TEAM.match(text)
        if m is None or not m.group(1):
            self._reply_from(self.player_sock, addr, "(error illegal_teamname)")
            return
        team = m.group(1)
        rest = text[m.end():]
        nxt = text[m.end(1):m.end(1) + 1]
        if nxt and nxt not in "()" and not nxt.isspace():
            self._reply_from(self.player_sock, addr,
                             "(error illegal_teamname_or_too_long_teamname)")
            return
        version, goalie = 3.0, False
        rest = rest[rest.find("("):] if "(" in rest else ""
        while rest and not rest.startswith(")"):
            mv = _VERSION.match(rest)
            if rest.startswith("(version "):
                if mv is None:
                    self._reply_from(self.player_sock, addr, "(error illegal_command_form)")
                    return
                version = float(mv.group(1))
                rest = rest[mv.end():]
            elif rest.startswith("(goalie)"):
                goalie = True
                rest = rest[len("(goalie)"):].lstrip()
            else:
                self._reply_from(self.player_sock, addr, "(error illegal_command_form)")
                return
        w = self.world
        if not w.team_l or w.team_l == team:
            side = "l"
        elif not w.team_r or w.team_r == team:
            side = "r"
        else:
            self._reply_from(self.player_sock, addr, "(error no_more_team)")
            return
        if side == "l":
            w.team_l = team
        else:
            w.team_r = team
        mates = w.team_players(side)
        if (len(mates) >= MAX_PLAYER or (goalie and any(q.goalie for q in mates))
                or not SUPPORTED_VERSIONS[0] <= version < SUPPORTED_VERSIONS[1]):
            self._reply_from(self.player_sock, addr,
                             "(error no_more_player_or_goalie_or_illegal_client_version)")
            return
        p = self._new_player(side, len(mates) + 1, team, goalie, version)
        c = _PlayerClient(self._bind(), addr, self, p)
        self._players.append(c)
        self._by_addr[addr] = c
        self._record("recv", c, text)
        c.send(f"(init {side} {p.unum} {w.play_mode})")
        self._send_params(c)
        c.send("(ok synch_see)")

    def _send_params(self, c: _Client) -> None:
        c.send(server_param_line(self.synch))
        c.send(player_param_line())
        for line in player_type_lines():
            c.send(line)

    def _reconnect_player(self, text: str, addr: tuple[str, int]) -> None:
        w = self.world
        if w.play_mode == "play_on":
            self._reply_from(self.player_sock, addr, "(error cannot_reconnect_while_playon)")
            return
        m = _RECONNECT.match(text)
        if m is None:
            self._reply_from(self.player_sock, addr, "(error illegal_command_form)")
            return
        team, unum = m.group(1).rstrip(")"), int(m.group(2))
        side = w.side_of(team)
        p = w.player(side, unum) if side else None
        scripted = any(p is q for q, _ in self._defenders)
        if p is None or scripted:
            self._reply_from(self.player_sock, addr, "(error no_such_team_or_player)")
            return
        for old in [c for c in self._players if c.player is p]:
            self._drop(old)
        p.enabled = True
        c = _PlayerClient(self._bind(), addr, self, p)
        self._players.append(c)
        self._by_addr[addr] = c
        c.send(f"(reconnect {p.side} {w.play_mode})")
        self._send_params(c)

    def _drop(self, c: _PlayerClient) -> None:
        if c in self._players:
            self._players.remove(c)
        self._by_addr.pop(c.addr, None)
        c.close()

    def _on_player(self, c: _PlayerClient, data: bytes) -> None:
        raw = c.decode(data)
        if not raw:  # a zero-length datagram (or broken zlib): nothing to parse
            return
        if raw[-1:] != b"\x00":
            c.send("(warning message_not_null_terminated)")
        text = self._cstring(raw)
        self._record("recv", c, text)
        try:
            for cmd in parse_player(text):
                self._apply_player_command(c, c.player, cmd)
                if c not in self._players:
                    return
        except IllegalCommand:
            c.send("(error illegal_command_form)")

    def _apply_player_command(self, c: _PlayerClient | None, p: Player, cmd: Cmd) -> None:
        sim, w, a = self.sim, self.world, cmd.args
        name = cmd.name
        body_cmd = name in ("dash", "dash_legs", "turn", "kick", "tackle", "move", "catch")
        if body_cmd and not p.enabled:
            return
        if name == "dash":
            sim.dash(p, a[0], a[1])
        elif name == "dash_legs":
            if not p.command_done:
                sim.dash_legs(p, a[0], a[1])
        elif name == "turn":
            sim.turn(p, a[0])
        elif name == "turn_neck":
            sim.turn_neck(p, a[0])
        elif name == "kick":
            sim.kick(p, a[0], a[1])
        elif name == "long_kick":
            pass  # Player::long_kick returns at once in rcssserver 19
        elif name == "tackle":
            sim.tackle(p, a[0], a[1])
        elif name == "move":
            warning = sim.move(p, a[0], a[1])
            if warning and c is not None:
                c.send(warning)
        elif name == "catch":
            sim.catch(p, a[0])
        elif name == "change_view":
            sim.change_view(p, a[0], a[1])
        elif name == "change_focus":
            sim.change_focus(p, a[0], a[1])
        elif name == "pointto":
            sim.pointto(p, a[0], a[1], a[2])
        elif name == "attentionto":
            sim.attentionto(p, *a)
        elif name == "say":
            self._say(p, a[0])
        elif name == "done":
            p.done_received = True
        elif c is None:
            return
        elif name == "sense_body":
            c.send(sense_body(p, w.time))
        elif name == "score":
            ours, theirs = (w.score_l, w.score_r) if p.side == "l" else (w.score_r, w.score_l)
            c.send(f"(score {w.time} {ours} {theirs})")
        elif name == "compression":
            if a[0] <= 9:
                c.send(f"(ok compression {a[0]})")
                c.compression = a[0]
        elif name == "bye":
            p.enabled = False
            p.command_done = True
            p.x = -(p.unum * 3 * p.sign)
            p.y = -w.sp.pitch_width / 2.0 - 3.0
            p.vx = p.vy = p.ax = p.ay = 0.0
            self._drop(c)
        elif name == "synch_see":
            p.synch_see = True
            p.set_view_width(p.view_width)
            c.send("(ok synch_see)")
        elif name == "gaussian_see":
            c.gaussian = True
            c.send("(ok gaussian_see)")
        elif name == "clang":
            c.clang = (a[0], a[1])
            c.send(f"(ok clang (ver {a[0]} {a[1]}))")
        elif name == "ear":
            self._ear(c, *a)

    def _ear(self, c: _PlayerClient, on: bool, team_side: str | None, team_name: str | None,
             mode: str | None) -> None:
        p, w = c.player, self.world
        if team_side == "our":
            sides = [p.side]
        elif team_side == "opp":
            sides = ["r" if p.side == "l" else "l"]
        elif team_side in ("l", "r"):
            sides = [team_side]
        elif team_name:
            s = w.side_of(team_name)
            if s is None:
                c.send(f"(error no team with name {team_name})")
                return
            sides = [s]
        else:
            sides = ["l", "r"]
        for s in sides:
            if mode in (None, "partial"):
                c.ear[s][0] = on
            if mode in (None, "complete"):
                c.ear[s][1] = on

    # ------------------------------------------------------------------ audio
    def _say(self, speaker: Player, msg: str) -> None:
        if len(msg) > SAY_MSG_SIZE:
            return
        speaker.say_count += 1
        for c in self._players:
            q = c.player
            if q is speaker:
                c.audio_self.append(msg)
            elif math.hypot(q.x - speaker.x, q.y - speaker.y) <= AUDIO_CUT_DIST:
                part, comp = c.ear[speaker.side]
                if part or comp:
                    c.audio_players.append((speaker, msg))
        t = self._trainer
        if t is not None and t.ear:
            t.send(f"(hear {self.world.time} {see_mod.player_name(speaker, speaker, 0)}"
                   f" \"{msg}\")")

    def _deliver_audio(self, c: _PlayerClient) -> None:
        t = self.world.time
        for msg in c.audio_coach:
            c.send(f"(hear {t} coach \"{msg}\")")
        for msg in c.audio_self:
            c.send(f"(hear {t} self \"{msg}\")")
        c.audio_coach.clear()
        c.audio_self.clear()
        me = c.player
        msgs = c.audio_players
        c.audio_players = []
        while msgs:
            speaker, msg = msgs.pop(self.vision_rng.randrange(len(msgs)) if len(msgs) > 1 else 0)
            key = "our" if speaker.side == me.side else "opp"
            part, comp = c.ear[speaker.side]
            if c.hear_cap[key] >= 1:
                if comp:
                    d = rad2ideg(normalize_angle(
                        math.atan2(speaker.y - me.y, speaker.x - me.x) - me.body_c))
                    if key == "our":
                        c.send(f"(hear {t} {d} our {speaker.unum} \"{msg}\")")
                    else:
                        c.send(f"(hear {t} {d} opp \"{msg}\")")
                    c.hear_cap[key] -= 1
            elif part:
                c.send(f"(hear {t} our {speaker.unum})" if key == "our" else f"(hear {t} opp)")

    # ------------------------------------------------------------------ trainer
    def _on_trainer_port(self, data: bytes, addr: tuple[str, int]) -> None:
        if data.endswith(b"\n"):
            data = data[:-1]
        text = self._cstring(data)
        if self._trainer is not None:
            if addr == self._trainer.addr:
                self._on_trainer(self._trainer, data)
            else:
                self._reply_from(self.trainer_sock, addr, "(error already_have_offline_coach)")
            return
        m = _TRAINER_COM.match(text)
        if m is None:
            self._reply_from(self.trainer_sock, addr, "(error illegal_command_form)")
            return
        if m.group(1) != "init":
            self._reply_from(self.trainer_sock, addr, "(error illegal_command_form)")
            return
        mv = _TRAINER_INIT.match(text)
        version = float(mv.group(1)) if mv else 3.0
        if (mv is None and not re.match(r"\s*\(\s*init\s*\)", text)) or version < 1.0:
            self._reply_from(self.trainer_sock, addr, "(error illegal_command_form)")
            return
        t = _TrainerClient(self._bind(), addr, self)
        self._trainer = t
        self._record("recv", t, text)
        t.send("(init ok)")
        self._send_params(t)

    def _on_trainer(self, t: _TrainerClient, data: bytes) -> None:
        raw = t.decode(data)
        if raw[-1:] != b"\x00":
            t.send("(warning message_not_null_terminated)")
        text = self._cstring(raw)
        self._record("recv", t, text)
        cmd = parse_trainer(text)
        if cmd.error:
            t.send(cmd.error)
            return
        self._apply_trainer_command(t, cmd)

    def _apply_trainer_command(self, t: _TrainerClient, cmd: TrainerCmd) -> None:
        w, sim, a = self.world, self.sim, cmd.args
        name = cmd.name
        if name == "done":
            t.done = True
        elif name == "eye":
            if a[0] not in ("on", "off"):
                t.send("(error illegal_command_form)")
                return
            t.eye = a[0] == "on"
            t.send(f"(ok eye {a[0]})")
        elif name == "ear":
            if a[0] not in ("on", "off"):
                t.send("(error illegal_command_form)")
                return
            t.ear = a[0] == "on"
            t.send(f"(ok ear {a[0]})")
        elif name == "look":
            t.send(see_mod.look(w))
        elif name == "team_names":
            parts = ["(ok team_names"]
            if w.team_l:
                parts.append(f" (team l {w.team_l})")
            if w.team_r:
                parts.append(f" (team r {w.team_r})")
            t.send("".join(parts) + ")\n")
        elif name == "check_ball":
            t.send(f"(ok check_ball {w.time} {self._ball_pos_info()})")
        elif name == "change_mode":
            if a[0] not in PLAY_MODES or not a[0]:
                t.send("(error illegal_mode)")
                return
            sim.change_play_mode(a[0])
            t.send("(ok change_mode)")
        elif name == "start":
            if w.play_mode == "before_kick_off":
                sim.change_play_mode("kick_off_l")
            t.send("(ok start)")
        elif name == "move_ball":
            v = a
            if len(v) == 5:
                sim.move_ball(v[0], v[1], v[3], v[4])
            else:
                sim.move_ball(v[0], v[1])
            t.send("(ok move)")
        elif name == "move_player":
            team, unum, v = a[0], a[1], a[2:]
            side = w.side_of(team)
            p = w.player(side, unum) if side else None
            if p is not None:
                body = deg2rad(max(-180.0, min(180.0, v[2]))) if len(v) >= 3 else None
                vx, vy = (v[3], v[4]) if len(v) == 5 else (None, None)
                sim.move_player(p, v[0], v[1], body, vx, vy)
            t.send("(ok move)")
        elif name == "recover":
            sim.recover()
            t.send("(ok recover)\n")
        elif name == "say":
            msg = a[0]
            t.send(f"(hear {w.time} referee \"{msg}\")")
            for c in self._players:
                c.audio_coach.append(msg)
            t.send("(ok say)")
        elif name == "change_player_type":
            team, unum, ptype = a
            side = w.side_of(team)
            if side is None:
                t.send("(warning no_team_found)")
                return
            if not 0 <= ptype < len(TRANSCRIPT_PLAYER_TYPES):
                t.send("(error out_of_range_player_type)")
                return
            p = w.player(side, unum)
            if p is None:
                t.send("(warning no_such_player)")
                return
            p.ptype = TRANSCRIPT_PLAYER_TYPES[ptype]
            self.sim.recover_player(p)
            for c in self._players:
                if c.player.side == side:
                    c.send(f"(change_player_type {unum} {ptype})")
                else:
                    c.send(f"(change_player_type {unum})")
            t.send(f"(ok change_player_type {team} {unum} {ptype})")
        elif name == "compression":
            if a[0] > 9:
                t.send("(error illegal_command_form)")
                return
            t.send(f"(ok compression {a[0]})")
            t.compression = a[0]

    def _ball_pos_info(self) -> str:
        b, sp = self.world.ball, self.world.sp
        hl, hw = sp.pitch_length / 2.0, sp.pitch_width / 2.0
        gw = sp.goal_width / 2.0 + sp.goal_post_radius / 2.0
        if abs(b.y) <= gw and -hl - sp.goal_depth - sp.ball_size <= b.x <= -hl - sp.ball_size:
            return "goal_l"
        if abs(b.y) <= gw and hl + sp.ball_size <= b.x <= hl + sp.goal_depth + sp.ball_size:
            return "goal_r"
        if abs(b.x) > hl + sp.ball_size or abs(b.y) > hw + sp.ball_size:
            return "out_of_field"
        return "in_field"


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
