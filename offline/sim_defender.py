"""The simulated defender's decision, vectorised over rollouts (field frame, radians).

Two movement rules, chosen by `offline.simulate.RolloutConfig.defender_rule`:

- ``"intercept"`` (the simulator's original defender, and our own player's rule,
  `agent.behaviours.Brain._intercept`): `agent.skills.intercept.intercept` (the earliest point of
  the ball's free path reachable from rest, no drift, no turn cycle) then ``go_to`` (turn beyond
  ``turn_threshold``, else a full-power dash towards it, v19 direction);
- ``"chaser"``: `agent.defenders.chaser_rule.intercept_point` (own drift, one turn cycle first when the
  point is beyond ``turn_threshold`` off the body) and its ``go_to_one``, on arrays (`chaser_go`,
  tested equal to the chaser's own decision on random states).

What the defender knows: the ball (and the dribbler) as they were ``age`` cycles ago, carried
forward along the ball's free path (`view_ages`: ``reaction_delay`` plus, with ``view_period``
k > 1, the cycles since its last see, 0..k-1: a player in normal view sees every second cycle).

Tackles (`tackle_decision`): when its success probability reaches ``tackle_threshold`` (on the
true state: the server judges a tackle on the ball's real position), and with
``tackle_needs_owner`` only while the dribbler has the ball within its kickable area plus 0.2 m
(our player's rule, `Brain._should_tackle`, on what it saw); towards its own attacking
direction, -x (the dribblers attack +x): the chaser clips it to +-90 deg of its body, our player
does not. A tackle, successful or not, freezes the defender for tackle_cycles (``Player::tackle``
sets them every time).
"""
from __future__ import annotations

import math

import numpy as np

from agent import physics
from agent.defenders.chaser_rule import ChaserParams, ChaserRule
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics import BallState, PlayerState
from agent.skills.intercept import go_to, intercept


def chaser_go(pos: np.ndarray, vel: np.ndarray, body: np.ndarray, ball: BallState,
              pt: PlayerType = DEFAULT_PLAYER_TYPE, sp: ServerParams = DEFAULT_SERVER_PARAMS,
              turn_threshold: float = math.radians(25), horizon: int = 50,
              power: float = 100.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The chaser's movement command (kind, arg1, arg2), each (B,), for B players at ``pos``
    (B, 2) with ``vel`` (B, 2) and ``body`` (B,): `agent.defenders.chaser_rule.ChaserRule.go`
    (the earliest cycle k of the ball's free path at which |ball_k - drift_k| <= reach[k - turn]
    + kickable area, then turn towards, or dash at ``power`` towards, the ball then less the
    drift), its tables made once per type, server and knobs."""
    key = (id(pt), id(sp), float(turn_threshold), int(horizon), float(power))
    rule = _RULES.get(key)
    if rule is None or rule.pt is not pt or rule.sp is not sp:
        rule = _RULES[key] = ChaserRule(pt, sp, ChaserParams(turn_threshold=turn_threshold,
                                                             horizon=int(horizon),
                                                             dash_power=power))
    return rule.go(pos[:, 0], pos[:, 1], vel[:, 0], vel[:, 1], np.asarray(body, float),
                   ball.pos[:, 0], ball.pos[:, 1], ball.vel[:, 0], ball.vel[:, 1])


_RULES: dict[tuple, ChaserRule] = {}


def view_ages(t: int, reaction_delay: int, view_period: int, phase: np.ndarray | int = 0):
    """How old (cycles) the defender's information is in cycle ``t``: ``reaction_delay`` plus
    the cycles since its last see (a see every ``view_period`` cycles, at t = phase mod k)."""
    k = max(1, int(view_period))
    return reaction_delay + (t - np.asarray(phase)) % k


def believed_ball(history: list[BallState], ages: np.ndarray, sp: ServerParams) -> BallState:
    """The ball the defender believes in now: ``history[-1 - age]`` (per rollout) carried
    forward ``age`` cycles along its free path. ``history`` ends with the current ball."""
    ages = np.asarray(ages)
    if ages.ndim == 0 or np.all(ages == ages.flat[0]):
        a = int(ages.flat[0]) if ages.size else 0
        old = history[max(0, len(history) - 1 - a)]
        if a == 0:
            return old
        p, v = physics.ball_trajectory(old, a, sp)
        return BallState(p[-1], v[-1])
    pos = np.empty_like(history[-1].pos)
    vel = np.empty_like(history[-1].vel)
    for a in np.unique(ages):
        sel = ages == a
        old = history[max(0, len(history) - 1 - int(a))]
        if a == 0:
            pos[sel], vel[sel] = old.pos[sel], old.vel[sel]
        else:
            p, v = physics.ball_trajectory(BallState(old.pos[sel], old.vel[sel]), int(a), sp)
            pos[sel], vel[sel] = p[-1], v[-1]
    return BallState(pos, vel)


def move_command(cfg, de: PlayerState, seen_ball: BallState, sp: ServerParams = DEFAULT_SERVER_PARAMS):
    """The defender's movement command (kind, arg1, arg2) by ``cfg.defender_rule`` towards the
    ball it believes in."""
    dt = cfg.defender_type
    rule = getattr(cfg, "defender_rule", "intercept")
    if rule == "chaser":
        return chaser_go(de.pos, de.vel, de.body, seen_ball, dt, sp, cfg.turn_threshold,
                         max(cfg.intercept_horizon, 1))
    if rule != "intercept":
        raise ValueError(f"defender_rule must be 'intercept' or 'chaser', got {rule!r}")
    _, target = intercept(de.pos, seen_ball, dt, cfg.intercept_horizon, sp)
    return go_to(de.pos, de.vel, de.body, target, dt, cfg.turn_threshold, arrive=0.0)


def tackle_decision(cfg, de: PlayerState, ball: BallState, dribbler_pos_seen: np.ndarray,
                    ball_seen: BallState, sp: ServerParams = DEFAULT_SERVER_PARAMS,
                    pt_dribbler: PlayerType = DEFAULT_PLAYER_TYPE):
    """(wants (B,) bool, probability (B,), direction (B,) rad relative to the body): whether
    the defender tackles this cycle and towards where (see the module docstring). The
    probability is the server's, on the true ball."""
    p = physics.tackle_probability(de, ball, sp)
    wants = p >= cfg.tackle_threshold
    if getattr(cfg, "tackle_needs_owner", False):
        area = pt_dribbler.player_size + pt_dribbler.kickable_margin + sp.ball_size
        owner = np.hypot(*(ball_seen.pos - dribbler_pos_seen).T) <= area + 0.2
        p_seen = physics.tackle_probability(de, ball_seen, sp)
        wants = owner & (p_seen >= cfg.tackle_threshold) & (p > 0.0)
    if getattr(cfg, "tackle_clip", True):    # the chaser: towards -x within 90 deg of the body
        direction = np.clip(physics.normalize_angle(math.pi - de.body), -0.5 * math.pi, 0.5 * math.pi)
    else:                                    # our player: at its goal (-52.5, 0 for the dribbler)
        to = np.array([-sp.pitch_half_length, 0.0]) - de.pos
        direction = physics.normalize_angle(np.arctan2(to[:, 1], to[:, 0]) - de.body)
    return wants, p, direction
