"""Dribble trials on a running rcssserver 19, placed and watched through its trainer port.

The server must run with ``server::coach=true`` (the trainer may place players and change the
play mode); synch mode keeps it fast. For every start state the trainer puts our dribbler
(team ``Dribblers``, driven by the controller's `DribbleSkill` in a full player: connection,
world model, behaviours) and a defender (team ``Defenders``: our own player, which intercepts
the ball and tackles it) where the simulator would (`offline.simulate.start_arrays`), starts
play and reads the exact state every cycle (see_global). Outcomes use the simulator's rules:
success when dribbler and ball are ``pass_distance`` past the defender along the plan axis with
the ball within ``control_distance``; lost when the defender has the ball within its kickable
area or tackles it (see `judge`: a successful tackle sends the ball away within the cycle, so
the ball's distance the cycle before the tackle marker appears counts), or the ball leaves the
field; otherwise a timeout.

Defenders (``defender=``): ``"player"``, our own player with its own vision (the default);
``"chaser"``, the perfect-information `agent.defenders.chaser` (the server must run with
``server::fullstate_r=true``: the dribblers connect first and are side l); ``"helios"``, HELIOS
base's ``sample_player`` as a field player of the Defenders (a goalie of its team connects
first, as a lone HELIOS player is its team's goalie; once the field player is in, the goalie's
process is stopped by its pid and the server drops it, so it cannot join a duel near its goal;
the field player keeps its role, and 60 duels gave the same rate either way, 86.7%;
``RCSS_HELIOS_GOALIE=goal`` keeps it, placed on its goal line beside a post). The bin folder of HELIOS base is
``$RCSS_HELIOS_BIN`` or the build cache's (``python -m offline.rcss build --helios``); without
it `HeliosUnavailable` says so. Our own players (dribbler, ``player`` and ``chaser`` defenders)
send no body command while the trainer places them (``release_time``), so a trial starts from
exactly the placed state; HELIOS base cannot be held and is placed again after settling.
Our dribbler and the ``player`` defender play in processes of their own, forked from this one
(`agent.player.PlayerProcess`: their decisions run beside the trainer's and the chaser's
threads instead of sharing one interpreter lock; each is stopped by its pid when the trials end
or fail, and a player that dies stops the trials at the next start); ``RCSS_TRIAL_THREADS=1``
plays them in threads of this process, as before. The release cycle is shared memory and is
set before the last settling step, so a player in a process starts from the same cycle as a
thread did.

`duel_starts` and `run_duels` are the 1-vs-1 trial set of issue 13: the dribbler with the
ball at its feet 6-10 m in front of a standing defender that faces it, anywhere on the field,
both rested; success once the ball is ``beyond`` (6 m) past the defender's start along the duel
axis with the dribbler within ``control_distance`` (2 m) of it, before the defender ever had the
ball within its kickable distance; strict success also needs that no defender tackle touched
the ball (`judge_duel`).
"""
from __future__ import annotations

import math
import os
import signal
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np

from agent.behaviours import Brain, BrainParams
from agent.commands import Kick, Turn
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS
from agent.player import PlayerProcess, PlayerThread, shared_int, value_property
from agent.skills.dribble import DribbleSkill
from agent.trainer import Trainer, find
from plans.frames import frame_angle

from .simulate import (LOST, LOST_KICK, LOST_OUT, LOST_TACKLE, SUCCESS, TIMEOUT, RolloutConfig,
                       RolloutResult, StartStates, start_arrays)

DRIBBLERS, DEFENDERS = "Dribblers", "Defenders"
# rcssserver options for trials (a server the caller starts): the chaser's fullstate, and the
# server's poll interval while it waits for the cycle's (done)s (synch_micro_sleep, default 1 us:
# it then wakes every ~60 us and spent 0.8-1.7 ms of CPU a cycle, most of it polling, on the 2
# cores our clients need; at 200 us 0.5-0.8 ms, and the bench ran 1.3x faster under load, 100 us
# in between). Outcomes do not depend on it: it only sets how soon the server sees the (done)s.
SERVER_ARGS = ("server::fullstate_r=true", "server::synch_micro_sleep=200")
DEFENDER_KINDS = ("player", "chaser", "helios")
HELIOS_ENV = "RCSS_HELIOS_BIN"


class Frame(NamedTuple):
    """One observed cycle of a trial: ball, dribbler and defender positions (2,) in metres,
    field frame, and whether the defender shows the tackle marker."""

    ball: np.ndarray
    dribbler: np.ndarray
    defender: np.ndarray
    tackling: bool
    ball_vel: np.ndarray | None = None      # m/cycle
    defender_body: float | None = None      # rad
    dribbler_kicked: bool = False           # the dribbler's kick marker
    dribbler_body: float | None = None      # rad
    time: int | None = None                 # the server's cycle

    @classmethod
    def of(cls, ball, dribbler, defender, time: int | None = None) -> "Frame":
        """From the trainer's ball and the two players' see_global entries (at ``time``)."""
        return cls(np.array([ball.x, ball.y]), np.array([dribbler.x, dribbler.y]),
                   np.array([defender.x, defender.y]), "t" in defender.markers,
                   np.array([ball.vx, ball.vy]), defender.body, "k" in dribbler.markers,
                   dribbler.body, time)


def _ball_lost(now: Frame, sp, area: float | None) -> tuple[int, int] | None:
    """(LOST, LOST_OUT) once the ball is out of the field, (LOST, LOST_KICK) with the ball
    within the defender's kickable ``area`` (None: the default type's), else None."""
    if area is None:
        area = DEFAULT_PLAYER_TYPE.player_size + DEFAULT_PLAYER_TYPE.kickable_margin + sp.ball_size
    b = now.ball
    if abs(b[0]) > sp.pitch_half_length + sp.ball_size or \
            abs(b[1]) > sp.pitch_half_width + sp.ball_size:
        return LOST, LOST_OUT
    if np.hypot(*(b - now.defender)) <= area:
        return LOST, LOST_KICK
    return None


def judge(before: Frame, now: Frame, axis: np.ndarray, config: RolloutConfig,
          sp=DEFAULT_SERVER_PARAMS, area: float | None = None) -> tuple[int, int] | None:
    """The outcome after the observed cycle ``now`` (``before`` the one before it), with the
    simulator's rules: (LOST, LOST_OUT) once the ball is out of the field; (LOST, LOST_KICK)
    with the ball within the defender's kickable ``area``; (LOST, LOST_TACKLE) when the
    defender tackles with the ball within tackle_dist of it, seen now or, as a tackle sends the
    ball away at once, in the cycle before its tackle marker appeared; (SUCCESS, 0) with ball
    and dribbler ``pass_distance`` past the defender along ``axis`` and the ball within
    ``control_distance`` of the dribbler; None while undecided."""
    lost = _ball_lost(now, sp, area)
    if lost is not None:
        return lost
    b, a, d = now.ball, now.dribbler, now.defender
    if now.tackling and (np.hypot(*(b - d)) <= sp.tackle_dist or (
            not before.tackling and np.hypot(*(before.ball - before.defender)) <= sp.tackle_dist)):
        return LOST, LOST_TACKLE
    if ((b - d) @ axis >= config.pass_distance and (a - d) @ axis >= config.pass_distance
            and np.hypot(*(b - a)) <= config.control_distance):
        return SUCCESS, 0
    return None


# ------------------------------------------------------------------ the duel set (issue 13)

@dataclass(frozen=True)
class DuelConfig:
    """Rules of a duel: ``cycles`` before a timeout, ``beyond`` (m past the defender's start
    along the duel axis the ball must reach), ``control_distance`` (m, dribbler to ball then),
    ``touch_accel`` (m/cycle^2: the ball's unexplained acceleration in the cycle a tackle
    begins above which the tackle touched it)."""

    cycles: int = 100
    beyond: float = 6.0
    control_distance: float = 2.0
    touch_accel: float = 0.3


# the dribbler of the duels never shoots: a shot near the goal (the duel set reaches x = 50)
# ended as "ball out by the dribbler" though the dribble had got past (seen against HELIOS)
DUEL_BRAIN = BrainParams(shoot_distance=0.0)


class Duels(NamedTuple):
    """N duel starts: ``obstacles`` (N, 2), the defenders' field positions, and ``starts``
    (N) in each one's plan frame (trial i pairs obstacles[i] with starts[i])."""

    obstacles: np.ndarray
    starts: StartStates

    def __len__(self) -> int:
        return len(self.obstacles)


def duel_starts(n: int = 300, seed: int = 1913, x_range=(-40.0, 40.0),
                y_range=(-28.0, 28.0)) -> Duels:
    """The held-out duel set (a fixed seed, the same set every time, never used by the GA):
    the defender anywhere on the field (x, y uniform in the ranges), the dribbler 6-10 m in front
    of it on the plan axis (the defender's position towards the opponent goal) and up to 1 m to
    the side, standing (speed 0), body along the axis, the ball at its feet (0.4-0.6 m ahead at up
    to +-20 deg). The defender faces the dribbler (`run_duels`)."""
    rng = np.random.default_rng(seed)
    ob = np.stack([rng.uniform(*x_range, n), rng.uniform(*y_range, n)], axis=1)
    dist = rng.uniform(6.0, 10.0, n)
    lat = rng.uniform(-1.0, 1.0, n)
    ang = np.radians(rng.uniform(-20.0, 20.0, n))
    r = rng.uniform(0.4, 0.6, n)
    starts = StartStates(np.stack([-dist, lat], axis=1), np.zeros(n),
                         np.stack([r * np.cos(ang), r * np.sin(ang)], axis=1))
    return Duels(ob, starts)


def tackle_touched(before: Frame, now: Frame, sp=DEFAULT_SERVER_PARAMS,
                   touch_accel: float = 0.3, own_kick: tuple[float, float] | None = None) -> bool:
    """Whether a tackle that began between ``before`` and ``now`` (marker off, then on)
    touched the ball. The tackle is judged on the state of ``before`` (commands are executed
    on the state the players saw): no chance outside the tackle area; inside, it touched the ball
    when the ball's unexplained acceleration ``|v_now / ball_decay - v_before|`` exceeds
    ``touch_accel`` (a successful tackle pushes at least ~1 m/cycle^2 towards the tackler's
    front half, the ball's own noise is at most ball_rand * speed). When the dribbler kicked in
    the same cycle, its kick (``own_kick``: power, direction in radians relative to its body,
    as it sent it in that cycle) is taken off first, with ``KICK_NOISE`` more allowed for the
    kick's noise; without it the push cannot be told apart, and the tackle counts as touching
    when it was at least 50% likely. (A push along the kick that the ball's acceleration cap
    swallows is missed.)"""
    if not now.tackling or before.tackling or before.defender_body is None:
        return False
    d = before.ball - before.defender
    c, s_ = math.cos(before.defender_body), math.sin(before.defender_body)
    rx, ry = d[0] * c + d[1] * s_, -d[0] * s_ + d[1] * c
    from agent.defenders.chaser import tackle_probability
    p = tackle_probability(rx, ry, sp)
    if p <= 0.0:
        return False
    if before.ball_vel is None or now.ball_vel is None:
        return p >= 0.5
    push = now.ball_vel / sp.ball_decay - before.ball_vel
    if now.dribbler_kicked:
        if own_kick is None or before.dribbler_body is None:
            return p >= 0.5
        return float(np.hypot(*(push - own_kick_accel(before, *own_kick, sp)))) > \
            touch_accel + KICK_NOISE
    return float(np.hypot(*push)) > touch_accel


#: the most a kick's noise adds to its acceleration (kick_rand 0.1 x (pos + speed rates <= 2))
KICK_NOISE = 0.2


def own_kick_accel(before: Frame, power: float, direction: float, sp=DEFAULT_SERVER_PARAMS,
                   pt=DEFAULT_PLAYER_TYPE) -> np.ndarray:
    """The ball acceleration (2,), m/cycle^2, of the dribbler's kick (power, direction in
    radians relative to its body) on the state of ``before`` (`agent.physics.kick_accel`,
    noiseless; zero when the ball was not kickable)."""
    from agent.physics import BallState, PlayerState, kick_accel
    me = PlayerState.create(before.dribbler[None], np.zeros((1, 2)),
                            np.array([before.dribbler_body]), sp=sp, ptype=pt)
    ball = BallState.create(before.ball[None], before.ball_vel[None])
    return np.asarray(kick_accel(me, ball, power, direction, sp, pt))[0]


def judge_duel(now: Frame, start_defender: np.ndarray, axis: np.ndarray,
               config: DuelConfig = DuelConfig(), sp=DEFAULT_SERVER_PARAMS,
               area: float | None = None) -> tuple[int, int] | None:
    """The non-strict verdict after the observed cycle ``now``: (LOST, LOST_OUT) once the ball
    is out of the field; (LOST, LOST_KICK) with the ball within the defender's kickable
    ``area``; (SUCCESS, 0) with the ball ``beyond`` m past ``start_defender`` along ``axis``
    and within ``control_distance`` of the dribbler; None while undecided. (A tackle's touch
    is `tackle_touched`, which only the strict rate counts.)"""
    lost = _ball_lost(now, sp, area)
    if lost is not None:
        return lost
    b, a = now.ball, now.dribbler
    if (b - start_defender) @ axis >= config.beyond and np.hypot(*(b - a)) <= config.control_distance:
        return SUCCESS, 0
    return None


@dataclass
class DuelResult:
    """Per duel (N,): non-strict outcome (SUCCESS, LOST, TIMEOUT), loss cause (LOST_KICK: the
    defender had the ball within its kickable distance; LOST_OUT), cycles, progress (m of the
    ball along the axis), ``touched`` (a defender tackle touched the ball before the end) and
    ``strict`` (success with no such touch)."""

    outcome: np.ndarray
    cause: np.ndarray
    cycles: np.ndarray
    progress: np.ndarray
    touched: np.ndarray

    @property
    def strict(self) -> np.ndarray:
        return (self.outcome == SUCCESS) & ~self.touched

    @classmethod
    def concat(cls, parts: "list[DuelResult]") -> "DuelResult":
        """Several results as one, duels in the order given."""
        return cls(*(np.concatenate([getattr(p, f) for p in parts])
                     for f in ("outcome", "cause", "cycles", "progress", "touched")))

    def as_rollouts(self, strict: bool = False) -> RolloutResult:
        """A RolloutResult (for `offline.evaluate.summarise`); ``strict``: a touching tackle
        is a loss by tackle."""
        outcome, cause = self.outcome.copy(), self.cause.copy()
        if strict:
            hit = self.touched & (outcome != LOST)
            outcome[hit], cause[hit] = LOST, LOST_TACKLE
        return RolloutResult(outcome, cause, self.cycles, np.zeros(len(outcome)), self.progress)


# ------------------------------------------------------------------ the two sides

class HeliosUnavailable(RuntimeError):
    """HELIOS base's bin folder is not found (``$RCSS_HELIOS_BIN`` or the build cache)."""


def helios_bin() -> Path:
    """HELIOS base's bin folder (``sample_player``, ``player.conf``, ``formations-dt``):
    ``$RCSS_HELIOS_BIN``, else the build cache's; HeliosUnavailable otherwise."""
    env = os.environ.get(HELIOS_ENV)
    if env:
        d = Path(env)
    else:
        d = None
        try:
            from offline.rcss.build import cached_helios
            built = cached_helios()
            d = built.path("bin_dir") if built is not None else None
        except Exception:       # no build module or no entry: the message below
            d = None
    if d is None or not (d / "sample_player").is_file():
        raise HeliosUnavailable(
            f"HELIOS base not found: build it with `python -m offline.rcss build --helios` or set "
            f"${HELIOS_ENV} to its bin folder (sample_player, player.conf, formations-dt)"
            + (f"; {d} has no sample_player" if d is not None else ""))
    return d


class _HoldBrain:
    """A Brain that sends no body command (a zero turn) while the server time is below
    ``release_time``; it still decides, so its view and neck keep working. ``release_time``
    lives in shared memory, so a player forked from here (`PlayerProcess`) sees every change;
    ``known`` are skills the child inherits (swapped by index, not pickled)."""

    def __init__(self, brain: Brain, known=()) -> None:
        self.brain = brain
        self.known = list(known)
        self._release = shared_int()
        self._kick = shared_kick()

    release_time = value_property("_release")

    @property
    def last_kick(self) -> tuple[int, float, float]:
        """(server cycle, power, direction rad) of the last kick sent (cycle -1: none)."""
        return kick_of(self._kick)

    def decide(self, world):
        out = self.brain.decide(world)
        if world.time < self._release.value:
            out = [Turn(0.0)] + [c for c in out if not getattr(c, "body", False)]
        elif isinstance(out[0], Kick):
            self._kick[:] = (world.time, out[0].power, out[0].direction)
        return out

    def __getattr__(self, name):
        if name in ("brain", "known", "_release", "_kick"):     # not set yet (e.g. unpickling)
            raise AttributeError(name)
        return getattr(self.brain, name)


def _set_brain_attr(hold: _HoldBrain, name: str, value, index: int | None = None) -> None:
    """In a player process: ``hold.brain.<name> = value`` (a known skill by its index)."""
    setattr(hold.brain, name, hold.known[index] if index is not None else value)


class _RemoteBrain:
    """The parent's view of a player process's Brain: reads the inherited copy, forwards every
    attribute set (``sides.holds[0].brain.skill = skill``) to the child."""

    def __init__(self, hold: _HoldBrain, proc) -> None:
        object.__setattr__(self, "_hold", hold)
        object.__setattr__(self, "_proc", proc)

    def __getattr__(self, name):
        return getattr(self._hold.brain, name)

    def __setattr__(self, name, value) -> None:
        index = next((i for i, k in enumerate(self._hold.known) if k is value), None)
        self._proc.apply(_set_brain_attr, name, None if index is not None else value, index)
        setattr(self._hold.brain, name, value)


class _RemoteHold:
    """The parent's handle on the `_HoldBrain` of a player process: ``release_time`` is the
    shared one, ``brain`` a `_RemoteBrain`."""

    def __init__(self, hold: _HoldBrain, proc) -> None:
        self._release = hold._release
        self._kick = hold._kick
        self.brain = _RemoteBrain(hold, proc)

    release_time = value_property("_release")

    @property
    def last_kick(self) -> tuple[int, float, float]:
        """The shared `_HoldBrain.last_kick`."""
        return kick_of(self._kick)


def shared_kick():
    """(cycle, power, direction) of a kick in shared memory, seen by a process forked later."""
    import multiprocessing
    return multiprocessing.get_context("fork").RawArray("d", [-1.0, 0.0, 0.0])


def kick_of(shared) -> tuple[int, float, float]:
    t, power, direction = shared[:]
    return int(t), power, direction


def kick_in(hold, before: Frame) -> tuple[float, float] | None:
    """The dribbler's kick (power, direction) sent in the cycle of ``before``, if any."""
    t, power, direction = hold.last_kick
    return (power, direction) if before.time is not None and t == before.time else None


def use_processes() -> bool:
    """Whether our trial players (dribbler, ``player`` defender) play in processes of their
    own (`agent.player.PlayerProcess`, the default on Linux) rather than threads of this one
    (``RCSS_TRIAL_THREADS=1``)."""
    return os.environ.get("RCSS_TRIAL_THREADS", "") not in ("1", "true", "yes") and \
        hasattr(os, "fork")


class _HeliosDefender:
    """HELIOS base's goalie and one field player of the Defenders, as processes (own session,
    stopped by pid)."""

    def __init__(self, port: int, host: str, log_dir: Path | None = None) -> None:
        self.bin = helios_bin()
        self.procs: list[subprocess.Popen] = []
        self.stopped = False
        self.log_dir = Path(log_dir) if log_dir else None
        self._start(port, host, goalie=True)
        time.sleep(0.3)
        self._start(port, host, goalie=False)

    def _start(self, port: int, host: str, goalie: bool) -> None:
        args = [str(self.bin / "sample_player"), "--player-config", "player.conf", "--config_dir",
                "formations-dt", "-h", host, "-p", str(port), "-t", DEFENDERS] + (["-g"] if goalie else [])
        out = subprocess.DEVNULL
        if self.log_dir is not None:
            self.log_dir.mkdir(parents=True, exist_ok=True)
            out = open(self.log_dir / f"helios-{'goalie' if goalie else 'player'}.log", "wb")
        self.procs.append(subprocess.Popen(args, cwd=self.bin, stdin=subprocess.DEVNULL, stdout=out,
                                           stderr=subprocess.STDOUT, start_new_session=True))
        if out is not subprocess.DEVNULL:
            out.close()

    def stop_goalie(self) -> None:
        """Stop the goalie (it was needed only to make the field player a field player)."""
        g = self.procs[0]
        self.goalie_stopped = True
        if g.poll() is None:
            g.send_signal(signal.SIGTERM)
            try:
                g.wait(timeout=3)
            except subprocess.TimeoutExpired:
                g.kill()
                g.wait(timeout=3)

    goalie_stopped = False

    @property
    def error(self):
        """A HELIOS process that ended before `stop` (it exits with 1 on SIGTERM)."""
        if self.stopped:
            return None
        bad = [p for p in self.procs[1 if self.goalie_stopped else 0:] if p.poll() is not None]
        return RuntimeError(f"HELIOS base exited with {bad[0].returncode}") if bad else None

    def stop(self) -> None:
        self.stopped = True
        for p in reversed(self.procs):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in self.procs:
            try:
                p.wait(timeout=3)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=3)


class _Sides:
    """Trainer, our dribbler and the chosen defender, connected in that order (dribblers
    first: side l); `close` stops them all."""

    def __init__(self, skill: DribbleSkill, port: int, coach_port: int, host: str,
                 defender: str, brain_params: BrainParams, log_dir=None, skills=(),
                 processes: bool | None = None) -> None:
        if defender not in DEFENDER_KINDS:
            raise ValueError(f"defender must be one of {', '.join(DEFENDER_KINDS)}, got {defender!r}")
        self.kind = defender
        self.processes = use_processes() if processes is None else processes
        self.trainer = Trainer(coach_port, host)
        self.holds: list = []
        self.others: list = []
        self.helios = None
        self.goalie_unum = None
        self.checked_fullstate = False
        try:
            known = [skill] + [k for k in skills if k is not skill]
            self.me = self._player(DRIBBLERS, port, host, _HoldBrain(Brain(skill, brain_params), known))
            self.mu = self.me.unum            # a server keeps a departed player's number
            if defender == "player":
                de = self._player(DEFENDERS, port, host, _HoldBrain(Brain(DribbleSkill())))
                self.du = de.unum
            elif defender == "chaser":
                from agent.defenders.chaser import ChaserProcess, ChaserThread
                de = (ChaserProcess if self.processes else ChaserThread)(DEFENDERS, port, host)
                self.others.append(de)
                self.holds.append(de)
                self.du = de.unum
            else:
                self.helios = _HeliosDefender(port, host, log_dir)
                self.du = None
                deadline = time.monotonic() + 15
                while self.du is None:      # both HELIOS players in the see_global
                    seen = self.trainer.step(1)
                    mates = [p for p in seen.players if p.team == DEFENDERS]
                    field = [p for p in mates if not p.goalie]
                    if field and len(mates) >= 2:
                        self.du = field[0].unum
                        self.goalie_unum = next(p.unum for p in mates if p.goalie)
                        if os.environ.get("RCSS_HELIOS_GOALIE", "remove") == "remove":
                            self.helios.stop_goalie()
                            self.goalie_unum = None
                            for _ in range(50):     # until the server has dropped it
                                seen = self.trainer.step(1)
                                if sum(p.team == DEFENDERS for p in seen.players) == 1:
                                    break
                    elif time.monotonic() > deadline or self.helios.error is not None:
                        raise RuntimeError(f"HELIOS base did not connect (bin {self.helios.bin}): "
                                           f"{self.helios.error or 'no players after 15 s'}")
        except BaseException:
            self.close()
            raise

    def _player(self, team: str, port: int, host: str, brain: _HoldBrain):
        """One of our players, in a process of its own or a thread (``self.processes``)."""
        if self.processes:
            p = PlayerProcess(team, port, host, brain)
            self.others.append(p)
            self.holds.append(_RemoteHold(brain, p))
        else:
            p = PlayerThread(team, port, host, brain)
            self.others.append(p)
            self.holds.append(brain)
        return p

    def hold_until(self, t: int) -> None:
        for h in self.holds:
            h.release_time = t

    def place(self, pos, body_deg, vel, ob, to_me_deg, ball, ball_vel) -> None:
        tr = self.trainer
        tr.move_player(DRIBBLERS, self.mu, *pos, body_deg, *vel)
        tr.move_player(DEFENDERS, self.du, *ob, to_me_deg)
        if self.goalie_unum is not None:   # HELIOS base's goalie: on its goal line beside a post
            tr.move_player(DEFENDERS, self.goalie_unum, 52.0, -7.5, 180.0)
        tr.move_ball(*ball, *ball_vel)

    def check(self) -> None:
        errors = [p.error for p in self.others if p.error is not None]
        if self.helios is not None and self.helios.error is not None:
            errors.append(self.helios.error)
        if errors:
            raise RuntimeError(f"a trial player failed: {errors[0]!r}")

    def close(self) -> None:
        for p in self.others:
            try:
                p.stop()
            except Exception:
                pass
        if self.helios is not None:
            self.helios.stop()
        _close_trainer(self.trainer)


def _close_trainer(trainer: Trainer) -> None:
    """Leave the trainer port so that the next trainer is accepted at once. rcssserver 19 has
    no (bye) for the offline coach: it drops a trainer only when a message to it is refused
    (ECONNREFUSED after its socket closed), so the eye stays on (the server keeps sending
    see_global and think, and the first refused one frees the port). With the eye off
    (`Trainer.close`) nothing is ever sent, and the next trainer was refused with
    ``already_have_offline_coach`` now and then."""
    try:
        trainer.sock.close()
    except OSError:
        pass


def _start_trial(sides: _Sides, pos, vel, body, ball, ob, settle_cycles: int):
    """Place one trial and let everyone see it: our players hold while the trainer places
    (twice, for HELIOS base, which moves while it settles), released for the first trial
    cycle. Returns the see_global of the start."""
    tr = sides.trainer
    sides.check()           # a failed player process would leave the server waiting for it
    to_me = math.degrees(math.atan2(pos[1] - ob[1], pos[0] - ob[0]))
    # full stamina for both, as every simulated trial starts: else each trial inherits the
    # last one's fatigue, and the players' stamina capacity runs out within a few hundred
    # trials (then the defender slows: runs were not comparable, seed plan 9.6% in one and
    # 0.8% in the next)
    tr.recover()
    t0 = tr.seen.time if tr.seen is not None else 0
    sides.hold_until(t0 + 2 * settle_cycles + 1)
    seen = None
    for k in range(2):      # place, let all see, place again: an exact start
        sides.place(pos, math.degrees(body), vel, ob, to_me, ball, vel)
        if k == 1 and seen is not None:     # act from the start's cycle on, known in advance:
            sides.hold_until(seen.time + settle_cycles)     # no race with the players' decisions
        seen = tr.step(settle_cycles)
    sides.hold_until(seen.time)    # act from this cycle on (the state is the placed one)
    return seen


def _frame(seen, mu, du) -> Frame:
    return Frame.of(seen.ball, find(seen, DRIBBLERS, mu), find(seen, DEFENDERS, du), seen.time)


def run_trials(skill: DribbleSkill, obstacles, starts: StartStates, port: int, coach_port: int,
               host: str = "127.0.0.1", config: RolloutConfig = RolloutConfig(),
               settle_cycles: int = 2, brain_params: BrainParams = BrainParams(),
               defender: str = "player") -> list[RolloutResult]:
    """One RolloutResult per obstacle position, one trial per start state (S,), judged by
    `judge` (the simulator's rules) against ``defender`` (see the module docstring)."""
    sp = DEFAULT_SERVER_PARAMS
    area = DEFAULT_PLAYER_TYPE.player_size + DEFAULT_PLAYER_TYPE.kickable_margin + sp.ball_size
    sides = _Sides(skill, port, coach_port, host, defender, brain_params)
    results = []
    try:
        sides.trainer.step(3)
        sides.trainer.change_mode("play_on")
        for ob in obstacles:
            ob = np.asarray(ob, float)
            pos, vel, body, ball = start_arrays(starts, ob, sp)
            th = float(frame_angle(ob))
            axis = np.array([math.cos(th), math.sin(th)])
            S = len(starts)
            outcome, cause = np.full(S, TIMEOUT), np.zeros(S, dtype=int)
            cycles, progress = np.full(S, config.cycles), np.zeros(S)
            for i in range(S):
                seen = _start_trial(sides, pos[i], vel[i], body[i], ball[i], ob, settle_cycles)
                _check_fullstate(sides)
                x0 = np.array([seen.ball.x, seen.ball.y]) @ axis
                before = _frame(seen, sides.mu, sides.du)
                for t in range(1, config.cycles + 1):
                    now = _frame(sides.trainer.step(1), sides.mu, sides.du)
                    progress[i] = now.ball @ axis - x0
                    verdict = judge(before, now, axis, config, sp, area)
                    before = now
                    if verdict is not None:
                        outcome[i], cause[i], cycles[i] = verdict[0], verdict[1], t
                        break
            results.append(RolloutResult(outcome, cause, cycles, np.zeros(S), progress))
    finally:
        sides.close()
    sides.check()
    return results


def _check_fullstate(sides: _Sides) -> None:
    if sides.kind == "chaser" and not sides.checked_fullstate:
        if sides.others[1].fullstates() > 0:
            sides.checked_fullstate = True      # once is enough (a process is asked by a message)
            return
        raise RuntimeError("the chaser gets no fullstate: start the server with "
                           "server::fullstate_r=true (the dribblers are side l)")


def _start_duel(sides: _Sides, duels: Duels, i: int, settle_cycles: int, sp):
    """Place duel ``i`` (both rested) and let it settle: (its axis (2,), the trainer's view
    of the start)."""
    ob = np.asarray(duels.obstacles[i], float)
    one = StartStates(duels.starts.self_pos[i:i + 1], duels.starts.speed[i:i + 1],
                      duels.starts.ball_offset[i:i + 1])
    pos, vel, body, ball = (a[0] for a in start_arrays(one, ob, sp))
    seen = _start_trial(sides, pos, vel, body, ball, ob, settle_cycles)
    _check_fullstate(sides)
    return np.array([math.cos(body), math.sin(body)]), seen


def run_duels(skill: DribbleSkill, duels: Duels, port: int, coach_port: int,
              host: str = "127.0.0.1", defender: str = "chaser",
              config: DuelConfig = DuelConfig(), settle_cycles: int = 2,
              brain_params: BrainParams | None = None, log_dir=None) -> DuelResult:
    """The duel set on a running server (``server::coach=true``; synch mode advised; for the
    chaser ``server::fullstate_r=true``): one trial per duel, judged by `judge_duel` and
    `tackle_touched`."""
    return run_duel_set({"": skill}, duels, port, coach_port, host, defender, config,
                        settle_cycles, brain_params, log_dir)[""]


def run_duel_set(controllers: dict[str, DribbleSkill], duels: Duels, port: int, coach_port: int,
                 host: str = "127.0.0.1", defender: str = "chaser",
                 config: DuelConfig = DuelConfig(), settle_cycles: int = 2,
                 brain_params: BrainParams | None = None, log_dir=None) -> dict[str, DuelResult]:
    """`run_duels` for several controllers in one session (one trainer, dribbler and defender:
    the dribbler's skill is swapped between controllers), in the order given."""
    sp = DEFAULT_SERVER_PARAMS
    area = DEFAULT_PLAYER_TYPE.player_size + DEFAULT_PLAYER_TYPE.kickable_margin + sp.ball_size
    N = len(duels)
    out: dict[str, DuelResult] = {}
    first = next(iter(controllers.values()))
    if brain_params is None:     # a duel measures the dribble: near the goal no shot
        brain_params = DUEL_BRAIN
    sides = _Sides(first, port, coach_port, host, defender, brain_params, log_dir,
                   skills=list(controllers.values()))
    try:
        sides.trainer.step(3)
        sides.trainer.change_mode("play_on")
        for name, skill in controllers.items():
            sides.holds[0].brain.skill = skill
            outcome, cause = np.full(N, TIMEOUT), np.zeros(N, dtype=int)
            cycles, progress = np.full(N, config.cycles), np.zeros(N)
            touched = np.zeros(N, dtype=bool)
            for i in range(N):
                axis, seen = _start_duel(sides, duels, i, settle_cycles, sp)
                before = _frame(seen, sides.mu, sides.du)
                d0, x0 = before.defender.copy(), before.ball @ axis
                for t in range(1, config.cycles + 1):
                    now = _frame(sides.trainer.step(1), sides.mu, sides.du)
                    progress[i] = now.ball @ axis - x0
                    touched[i] |= tackle_touched(before, now, sp, config.touch_accel,
                                                 kick_in(sides.holds[0], before))
                    verdict = judge_duel(now, d0, axis, config, sp, area)
                    before = now
                    if verdict is not None:
                        outcome[i], cause[i], cycles[i] = verdict[0], verdict[1], t
                        break
            out[name] = DuelResult(outcome, cause, cycles, progress, touched)
    finally:
        sides.close()
    sides.check()
    return out
