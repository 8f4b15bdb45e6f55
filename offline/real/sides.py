"""The connected sides of a trial (`_Sides`): the trainer, our dribbler (team ``Dribblers``,
driven by the controller's `DribbleSkill` in a full player: connection, world model,
behaviours) and a defender (team ``Defenders``), connected to a running rcssserver 19.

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
send no body command while the trainer places them (``release_time``, `offline.real.players`),
so a trial starts from exactly the placed state; HELIOS base cannot be held and is placed again
after settling.
"""
from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

from agent.behaviours import Brain, BrainParams
from agent.player import PlayerThread
from agent.process import PlayerProcess
from agent.skills.dribble import DribbleSkill
from agent.trainer import Trainer

from .players import _HoldBrain, _RemoteHold, use_processes

DRIBBLERS, DEFENDERS = "Dribblers", "Defenders"
# rcssserver options for trials (a server the caller starts): the chaser's fullstate, and the
# server's poll interval while it waits for the cycle's (done)s (synch_micro_sleep, default 1 us:
# it then wakes every ~60 us and spent 0.8-1.7 ms of CPU a cycle, most of it polling, on the 2
# cores our clients need; at 200 us 0.5-0.8 ms, and the bench ran 1.3x faster under load, 100 us
# in between). Outcomes do not depend on it: it only sets how soon the server sees the (done)s.
SERVER_ARGS = ("server::fullstate_r=true", "server::synch_micro_sleep=200")
DEFENDER_KINDS = ("player", "chaser", "helios")
HELIOS_ENV = "RCSS_HELIOS_BIN"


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
                 processes: bool | None = None, dribbler_fullstate: bool = True,
                 dribbler_record: str | Path | None = None) -> None:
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
            self.me = self._player(DRIBBLERS, port, host, _HoldBrain(Brain(skill, brain_params), known),
                                   use_fullstate=dribbler_fullstate, record=dribbler_record)
            self.mu = self.me.unum            # a server keeps a departed player's number
            if defender == "player":
                # our own player as the defender plays from its own vision, although the
                # server sends its side fullstate (server::fullstate_r, for the chaser)
                de = self._player(DEFENDERS, port, host, _HoldBrain(Brain(DribbleSkill())),
                                  use_fullstate=False)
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

    def _player(self, team: str, port: int, host: str, brain: _HoldBrain,
                use_fullstate: bool = True, record: str | Path | None = None):
        """One of our players, in a process of its own or a thread (``self.processes``);
        ``use_fullstate``: it takes a fullstate the server sends (our dribbler: only with
        ``server::fullstate_l``, as ``offline.evaluate --exact-state``); ``record``: a file for
        its traffic (`agent.record`)."""
        if self.processes:
            p = PlayerProcess(team, port, host, brain, use_fullstate=use_fullstate, record=record)
            self.others.append(p)
            self.holds.append(_RemoteHold(brain, p))
        else:
            p = PlayerThread(team, port, host, brain, use_fullstate=use_fullstate, record=record)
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

