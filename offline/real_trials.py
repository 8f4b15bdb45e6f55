"""Dribble trials on a running rcssserver 19, placed and watched through its trainer port.

The server must run with ``server::coach=true`` (the trainer may place players and change the
play mode); synch mode keeps it fast. For every start state the trainer puts our dribbler
(team ``Dribblers``, driven by the controller's `DribbleSkill` in a full player: connection,
world model, behaviours) and a defender (team ``Defenders``: our own player, which intercepts
the ball and tackles it) where the simulator would (`offline.simulate.start_arrays`), starts
play and reads the exact state every cycle (see_global). `run_trials` judges them with the
simulator's rules (`offline.real.rules.judge`); `run_duels` and `run_duel_set` play the 1-vs-1
duel set of issue 13 (`offline.real.rules.duel_starts`, judged by `judge_duel` and
`tackle_touched`).

This module holds the trial loops: placing a trial (`_start_trial`, `_start_duel`) and
watching it. The rest lives by job in `offline.real`: `offline.real.rules` (Frame, the judges,
the duel set and its results), `offline.real.sides` (the trainer, dribbler and defender
connected: the defender kinds, HELIOS base, `SERVER_ARGS`) and `offline.real.players` (our held
trial players, in processes of their own or threads: ``RCSS_TRIAL_THREADS=1``). Their names are
also importable from here.
"""
from __future__ import annotations

import math

import numpy as np

from agent.behaviours import BrainParams
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS
from agent.skills.dribble import DribbleSkill
from agent.trainer import find
from plans.frames import frame_angle

from .real.players import kick_in
from .real.rules import (DUEL_BRAIN, DuelConfig, DuelResult, Duels, Frame, judge, judge_duel,
                         tackle_touched)
from .real.sides import DEFENDERS, DRIBBLERS, _Sides
from .simulate import TIMEOUT, RolloutConfig, RolloutResult, StartStates, start_arrays

# the names this module had before the split: importers may still take them from here (a patch
# takes effect in the module that uses the name: `offline.real.sides._close_trainer`, ...)
from agent.player import PlayerThread  # noqa: F401
from agent.process import PlayerProcess  # noqa: F401
from .real.players import (_HoldBrain, _RemoteBrain, _RemoteHold, _set_brain_attr,  # noqa: F401
                           shared_kick, use_processes)
from .real.rules import KICK_NOISE, _ball_lost, duel_starts, own_kick_accel  # noqa: F401
from .real.sides import (DEFENDER_KINDS, HELIOS_ENV, SERVER_ARGS, HeliosUnavailable,  # noqa: F401
                         _close_trainer, _HeliosDefender, helios_bin)
from .simulate import LOST, LOST_KICK, LOST_OUT, LOST_TACKLE, SUCCESS  # noqa: F401


def _wait_tackles_over(sides: _Sides, limit: int | None = None) -> int:
    """Step (players held) until no player shows the tackle marker: a tackle in the last
    cycles of a trial freezes its player for ``tackle_cycles`` (10) more, which the next trial
    would inherit (13% of the duels vs the chaser started with it frozen for 1-6 cycles; a
    move does not end the freeze). At most ``limit`` cycles (tackle_cycles + foul_cycles + 2);
    returns the cycles waited."""
    tr = sides.trainer
    if limit is None:
        sp = DEFAULT_SERVER_PARAMS
        limit = sp.tackle_cycles + sp.foul_cycles + 2
    waited = 0
    while tr.seen is not None and waited < limit and \
            any("t" in p.markers for p in tr.seen.players):
        sides.hold_until(tr.seen.time + 2)
        tr.step(1)
        waited += 1
    return waited


def _start_trial(sides: _Sides, pos, vel, body, ball, ob, settle_cycles: int):
    """Place one trial and let everyone see it: our players hold while the trainer places
    (twice, for HELIOS base, which moves while it settles; between the two, until no player is
    still frozen by a tackle of the last trial), released for the first trial cycle. Returns
    the see_global of the start."""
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
        if k == 0 and _wait_tackles_over(sides):    # placed far from the ball: no new tackle
            seen = tr.seen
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
    with DuelSession(list(controllers.values()), port, coach_port, host, defender, config,
                     settle_cycles, brain_params, log_dir) as session:
        return session.play(controllers, duels)


class DuelSession:
    """One trainer, dribbler and defender connected to a running server for any number of duel
    sets (`play`): a server takes 11 players a team in its life (it keeps a departed player's
    number), so a caller playing many sets keeps one session. ``skills``: every skill `play`
    will be given (a dribbler in a process of its own inherits them at the start). `close`
    (or leaving the ``with``) stops the players and checks that none failed.
    ``dribbler_fullstate``: the dribbler takes a fullstate the server sends (False: its own
    vision, whatever the server sends); ``dribbler_record``: a file for its traffic
    (`agent.record`, as `offline.world_replay` records)."""

    def __init__(self, skills: list[DribbleSkill], port: int, coach_port: int,
                 host: str = "127.0.0.1", defender: str = "chaser",
                 config: DuelConfig = DuelConfig(), settle_cycles: int = 2,
                 brain_params: BrainParams | None = None, log_dir=None,
                 dribbler_fullstate: bool = True, dribbler_record=None) -> None:
        if not skills:
            raise ValueError("a duel session needs at least one skill")
        self.config, self.settle_cycles = config, settle_cycles
        self.known = list(skills)
        # a duel measures the dribble: near the goal no shot
        self.sides = _Sides(self.known[0], port, coach_port, host, defender,
                            DUEL_BRAIN if brain_params is None else brain_params, log_dir,
                            skills=self.known, dribbler_fullstate=dribbler_fullstate,
                            dribbler_record=dribbler_record)
        try:
            self.sides.trainer.step(3)
            self.sides.trainer.change_mode("play_on")
        except BaseException:
            self.sides.close()
            raise
        self.closed = False

    def __enter__(self) -> "DuelSession":
        return self

    def __exit__(self, kind, exc, tb) -> None:
        self.close(check=kind is None)

    def close(self, check: bool = True) -> None:
        """Stop the players (once); then, with ``check``, raise if one of them failed."""
        if not self.closed:
            self.closed = True
            self.sides.close()
            if check:
                self.sides.check()

    def play(self, controllers: dict[str, DribbleSkill], duels: Duels) -> dict[str, DuelResult]:
        """Every controller (each one of the session's skills) on all of ``duels``, in the
        order given: name -> DuelResult."""
        if any(not any(k is skill for skill in self.known) for k in controllers.values()):
            raise ValueError("play: a controller that is not one of the session's skills")
        sides, config, sp = self.sides, self.config, DEFAULT_SERVER_PARAMS
        area = DEFAULT_PLAYER_TYPE.player_size + DEFAULT_PLAYER_TYPE.kickable_margin + sp.ball_size
        N = len(duels)
        out: dict[str, DuelResult] = {}
        for name, skill in controllers.items():
            sides.holds[0].brain.skill = skill
            outcome, cause = np.full(N, TIMEOUT), np.zeros(N, dtype=int)
            cycles, progress = np.full(N, config.cycles), np.zeros(N)
            touched = np.zeros(N, dtype=bool)
            for i in range(N):
                axis, seen = _start_duel(sides, duels, i, self.settle_cycles, sp)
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
        return out
