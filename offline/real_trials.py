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
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from agent.behaviours import Brain, BrainParams
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS
from agent.player import PlayerThread
from agent.skills.dribble import DribbleSkill
from agent.trainer import Trainer, find
from plans.frames import frame_angle

from .simulate import (LOST, LOST_KICK, LOST_OUT, LOST_TACKLE, SUCCESS, TIMEOUT, RolloutConfig,
                       RolloutResult, StartStates, start_arrays)

DRIBBLERS, DEFENDERS = "Dribblers", "Defenders"


class Frame(NamedTuple):
    """One observed cycle of a trial: ball, dribbler and defender positions (2,) in metres,
    field frame, and whether the defender shows the tackle marker."""

    ball: np.ndarray
    dribbler: np.ndarray
    defender: np.ndarray
    tackling: bool

    @classmethod
    def of(cls, ball, dribbler, defender) -> "Frame":
        """From the trainer's ball and the two players' see_global entries."""
        return cls(np.array([ball.x, ball.y]), np.array([dribbler.x, dribbler.y]),
                   np.array([defender.x, defender.y]), "t" in defender.markers)


def judge(before: Frame, now: Frame, axis: np.ndarray, config: RolloutConfig,
          sp=DEFAULT_SERVER_PARAMS, area: float | None = None) -> tuple[int, int] | None:
    """The outcome after the observed cycle ``now`` (``before`` the one before it), with the
    simulator's rules: (LOST, LOST_OUT) once the ball is out of the field; (LOST, LOST_KICK)
    with the ball within the defender's kickable ``area``; (LOST, LOST_TACKLE) when the
    defender tackles with the ball within tackle_dist of it, seen now or, as a tackle sends the
    ball away at once, in the cycle before its tackle marker appeared; (SUCCESS, 0) with ball
    and dribbler ``pass_distance`` past the defender along ``axis`` and the ball within
    ``control_distance`` of the dribbler; None while undecided."""
    if area is None:
        area = DEFAULT_PLAYER_TYPE.player_size + DEFAULT_PLAYER_TYPE.kickable_margin + sp.ball_size
    b, a, d = now.ball, now.dribbler, now.defender
    if abs(b[0]) > sp.pitch_half_length + sp.ball_size or \
            abs(b[1]) > sp.pitch_half_width + sp.ball_size:
        return LOST, LOST_OUT
    if np.hypot(*(b - d)) <= area:
        return LOST, LOST_KICK
    if now.tackling and (np.hypot(*(b - d)) <= sp.tackle_dist or (
            not before.tackling and np.hypot(*(before.ball - before.defender)) <= sp.tackle_dist)):
        return LOST, LOST_TACKLE
    if ((b - d) @ axis >= config.pass_distance and (a - d) @ axis >= config.pass_distance
            and np.hypot(*(b - a)) <= config.control_distance):
        return SUCCESS, 0
    return None


def run_trials(skill: DribbleSkill, obstacles, starts: StartStates, port: int, coach_port: int,
               host: str = "127.0.0.1", config: RolloutConfig = RolloutConfig(),
               settle_cycles: int = 2, brain_params: BrainParams = BrainParams()) -> list[RolloutResult]:
    """One RolloutResult per obstacle position, one trial per start state (S,)."""
    sp = DEFAULT_SERVER_PARAMS
    area = DEFAULT_PLAYER_TYPE.player_size + DEFAULT_PLAYER_TYPE.kickable_margin + sp.ball_size
    trainer = Trainer(coach_port, host)
    me = PlayerThread(DRIBBLERS, port, host, Brain(skill, brain_params))
    de = PlayerThread(DEFENDERS, port, host)
    results = []
    mu, du = me.conn.unum, de.conn.unum   # a server keeps a departed player's number
    try:
        trainer.step(3)
        trainer.change_mode("play_on")
        for ob in obstacles:
            ob = np.asarray(ob, float)
            pos, vel, body, ball = start_arrays(starts, ob, sp)
            th = float(frame_angle(ob))
            axis = np.array([math.cos(th), math.sin(th)])
            S = len(starts)
            outcome, cause = np.full(S, TIMEOUT), np.zeros(S, dtype=int)
            cycles, progress = np.full(S, config.cycles), np.zeros(S)
            for i in range(S):
                to_me = math.degrees(math.atan2(pos[i, 1] - ob[1], pos[i, 0] - ob[0]))
                # full stamina for both, as every simulated trial starts: else each trial
                # inherits the last one's fatigue, and the players' stamina capacity runs out
                # within a few hundred trials (then the defender slows: runs were not
                # comparable, seed plan 9.6% in one and 0.8% in the next)
                trainer.recover()
                for _ in range(2):      # place, let both see, place again: an exact start
                    trainer.move_player(DRIBBLERS, mu, *pos[i], math.degrees(body[i]), *vel[i])
                    trainer.move_player(DEFENDERS, du, *ob, to_me)
                    trainer.move_ball(*ball[i], *vel[i])
                    seen = trainer.step(settle_cycles)
                x0 = np.array([seen.ball.x, seen.ball.y]) @ axis
                before = Frame.of(seen.ball, find(seen, DRIBBLERS, mu), find(seen, DEFENDERS, du))
                for t in range(1, config.cycles + 1):
                    seen = trainer.step(1)
                    now = Frame.of(seen.ball, find(seen, DRIBBLERS, mu), find(seen, DEFENDERS, du))
                    progress[i] = now.ball @ axis - x0
                    verdict = judge(before, now, axis, config, sp, area)
                    before = now
                    if verdict is not None:
                        outcome[i], cause[i], cycles[i] = verdict[0], verdict[1], t
                        break
            results.append(RolloutResult(outcome, cause, cycles, np.zeros(S), progress))
    finally:
        me.stop()
        de.stop()
        trainer.close()
    errors = [p.error for p in (me, de) if p.error is not None]
    if errors:
        raise RuntimeError(f"a trial player failed: {errors[0]!r}")
    return results
