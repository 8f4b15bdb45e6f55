"""The ``chaser``: a reference defender with perfect information, for real-server trials.

A UDP player of the defending team that reads the server's ``fullstate`` (start the server
with ``server::fullstate_r=true``, or ``_l`` for a left-side chaser) instead of seeing, and each
cycle, in the absolute field frame of the fullstate (not mirrored for the right side):

1. kicks the ball at full power towards its own attacking direction (+x for side l, -x for r)
   when the ball is within its kickable area;
2. else tackles when the ball is in its tackle area and the tackle's success probability
   ``1 - ((x/tackle_dist)^e + (|y|/tackle_width)^e)`` (x, y: the ball in its body frame, x > 0
   ahead; tackle_back_dist instead of tackle_dist for x <= 0, 0 by default: no back tackle;
   e = tackle_exponent, 6) is at least ``tackle_threshold`` (0.5), towards its attacking
   direction as far as the body allows (within 90 deg of the body, where the v12+ tackle keeps at
   least half its power);
3. else goes for the earliest point of the ball's free path (ball_decay) it can reach: at cycle k
   its own drift plus the full-power dash reach from rest (`agent.skills.intercept.reach_table`)
   over k cycles, one fewer when the point is more than ``turn_threshold`` (25 deg) off its body
   (a turn cycle first), must bring the ball within its kickable area; it turns towards that
   point, or dashes at full power towards it with the v19 dash direction
   (`agent.skills.intercept.go_to`'s rule, `go_to_one`, aimed for its drift).

`decide` is the decision on plain numbers (`ChaserState`); `Chaser` adds the socket:
synch mode (answers each ``(think)`` with ``(done)``) and plain mode (acts on each fullstate),
one body command per cycle, and ``release_time``: it sends no body command while the server's
time is below it (trials hold it during placement). `ChaserThread` runs one in a thread,
`ChaserProcess` in a process of its own;
``python -m agent.defenders.chaser --port P --team T`` runs one from the command line.
"""
from __future__ import annotations

import argparse
import logging
import math
import select
import sys
import threading
import time
from dataclasses import dataclass, field
from typing import NamedTuple

from agent.commands import Command, Dash, Kick, Tackle, Turn
from agent.connection import ConnectionFailed, PlayerConnection
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.player import shared_int, value_property
from agent.protocol import parse
from agent.protocol.fullstate import FullState, own_attack_angle, parse_fullstate
from agent.skills.intercept import reach_table

log = logging.getLogger("agent.defenders.chaser")
_PI, _TWO_PI = math.pi, 2.0 * math.pi


@dataclass(frozen=True)
class ChaserParams:
    """The chaser's knobs: radians, probabilities, cycles."""

    turn_threshold: float = math.radians(25)   # turn first when the point is further off the body
    tackle_threshold: float = 0.5              # tackle when at least this likely to succeed
    horizon: int = 50                          # cycles of the ball's path searched
    kick_power: float = 100.0
    dash_power: float = 100.0


class ChaserState(NamedTuple):
    """What the chaser decides on, absolute field frame: own position (m), velocity
    (m/cycle), body (rad), the ball's position and velocity, and its attacking direction (rad:
    0 attacks +x, pi attacks -x)."""

    pos: tuple[float, float]
    vel: tuple[float, float]
    body: float
    ball_pos: tuple[float, float]
    ball_vel: tuple[float, float]
    attack: float = 0.0


def _norm(a: float) -> float:
    """An angle into [-pi, pi]."""
    a = math.fmod(a, _TWO_PI)
    if a > _PI:
        a -= _TWO_PI
    elif a < -_PI:
        a += _TWO_PI
    return a


def tackle_probability(rx: float, ry: float, sp: ServerParams = DEFAULT_SERVER_PARAMS) -> float:
    """Success probability of a (non-foul) tackle with the ball at (rx, ry) in the tackler's
    body frame (x > 0 ahead): 1 - ((|rx|/d)^e + (|ry|/tackle_width)^e), d = tackle_dist for
    rx > 0, tackle_back_dist otherwise (no chance when d <= 1e-5), e = tackle_exponent; 0 when
    that is negative (``Player::tackle``; `agent.physics.tackle_probability` on arrays)."""
    d = sp.tackle_dist if rx > 0.0 else sp.tackle_back_dist
    if abs(d) <= 1.0e-5:
        return 0.0
    e = sp.tackle_exponent
    fail = (abs(rx) / d) ** e + (abs(ry) / sp.tackle_width) ** e
    return 1.0 - fail if fail < 1.0 else 0.0


def ball_in_body_frame(s: ChaserState) -> tuple[float, float]:
    """The ball relative to the chaser, rotated into its body frame (x ahead, y to its left
    in the server's sense)."""
    dx, dy = s.ball_pos[0] - s.pos[0], s.ball_pos[1] - s.pos[1]
    c, n = math.cos(s.body), math.sin(s.body)
    return dx * c + dy * n, -dx * n + dy * c


class Intercept(NamedTuple):
    """The chosen point: cycle ``k`` (1..horizon; horizon when none is reachable), the ball's
    position then, where to aim the dash now (the point less the chaser's own drift, from its
    position) and whether a turn comes first."""

    k: int
    point: tuple[float, float]
    aim: tuple[float, float]
    turn_first: bool
    reachable: bool


def intercept_point(s: ChaserState, pt: PlayerType = DEFAULT_PLAYER_TYPE,
                    sp: ServerParams = DEFAULT_SERVER_PARAMS,
                    params: ChaserParams = ChaserParams()) -> Intercept:
    """The earliest cycle k at which the chaser can have the ball of its free path within its
    kickable area: |ball_k - drift_k| <= reach[k - turn] + kickable area, with drift_k its own
    position after k cycles without a command, reach from `reach_table` (full power from rest;
    superposes exactly on the drift below the speed cap) and turn = 1 when the direction of
    ball_k - drift_k is more than ``turn_threshold`` off the body."""
    H = params.horizon
    reach = reach_table(pt, H, sp=sp)
    area = pt.player_size + pt.kickable_margin + sp.ball_size
    bd, pd = sp.ball_decay, pt.player_decay
    bx, by = s.ball_pos
    bvx, bvy = s.ball_vel
    x0, y0 = s.pos
    px, py = x0, y0
    vx, vy = s.vel
    thr = params.turn_threshold
    dx = dy = 0.0
    turn = False
    for k in range(1, H + 1):
        bx += bvx
        by += bvy
        bvx *= bd
        bvy *= bd
        px += vx
        py += vy
        vx *= pd
        vy *= pd
        dx, dy = bx - px, by - py
        dist = math.hypot(dx, dy)
        turn = dist > area and abs(_norm(math.atan2(dy, dx) - s.body)) > thr
        if dist <= reach[k - 1 if turn else k] + area:
            return Intercept(k, (bx, by), (x0 + dx, y0 + dy), turn, True)
    return Intercept(H, (bx, by), (x0 + dx, y0 + dy), turn, False)


def decide(s: ChaserState, pt: PlayerType = DEFAULT_PLAYER_TYPE,
           sp: ServerParams = DEFAULT_SERVER_PARAMS,
           params: ChaserParams = ChaserParams()) -> Command:
    """The chaser's body command for one cycle (see the module docstring)."""
    dx, dy = s.ball_pos[0] - s.pos[0], s.ball_pos[1] - s.pos[1]
    area = pt.player_size + pt.kickable_margin + sp.ball_size
    if dx * dx + dy * dy <= area * area:
        return Kick(params.kick_power, _norm(s.attack - s.body))
    rx, ry = ball_in_body_frame(s)
    if tackle_probability(rx, ry, sp) >= params.tackle_threshold:
        return Tackle(max(-0.5 * _PI, min(0.5 * _PI, _norm(s.attack - s.body))))
    ic = intercept_point(s, pt, sp, params)
    return go_to_one(s.pos, s.vel, s.body, ic.aim, pt, params.turn_threshold, params.dash_power)


def go_to_one(pos, vel, body: float, target, pt: PlayerType = DEFAULT_PLAYER_TYPE,
              turn_threshold: float = math.radians(25), power: float = 100.0) -> Command:
    """`agent.skills.intercept.go_to` (arrive 0) for one player on floats (the same rule, a
    tenth of its time): turn when the target is more than ``turn_threshold`` off the body (the
    moment corrected for the turn inertia at the current speed), else dash at ``power`` towards
    it (v19 dash direction); Dash(0) on the target."""
    rx, ry = target[0] - pos[0], target[1] - pos[1]
    if rx == 0.0 and ry == 0.0:
        return Dash(0.0)
    ang = _norm(math.atan2(ry, rx) - body)
    if abs(ang) > turn_threshold:
        return Turn(ang * (1.0 + pt.inertia_moment * math.hypot(vel[0], vel[1])))
    return Dash(power, ang)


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
    """A `Chaser` playing in a process of its own (`agent.player.ClientProcess`: forked, its
    own session, stopped by its pid); ``release_time`` is shared memory; ``stats`` come back
    at ``stop()``, ``fullstates()`` asks the child now."""

    def __init__(self, team: str, port: int, host: str = "127.0.0.1",
                 params: ChaserParams = ChaserParams(), goalie: bool = False,
                 server_timeout: float = 3.0) -> None:
        import functools
        from agent.player import ClientProcess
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
