"""The dribble skill's input: one state (`DribbleState`) or B of them as arrays (`DribbleBatch`),
field frame (attacking +x), metres, metres per cycle, radians; and their conversion to floats
(`_pair`) and checked arrays (`_checked`, `_batch_of_one`). The value checks are
`agent.skills.dribble_input`'s."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from agent.params import PlayerType

_Vec = Sequence[float] | np.ndarray


@dataclass(frozen=True)
class DribbleState:
    """What the skill needs to know, in the field frame (attacking +x), metres, m/cycle, radians.

    ``neck_angle`` (head relative to body) is used by `DribbleSkill.turn_neck` only.
    ``plan_obstacle``: the obstacle field position at which the library's plan is retrieved
    (blended, eq. (1)); the plan is still placed at ``obstacle_pos`` (its frame). The paper
    retrieves the plan "by encountering any obstacle": pass the obstacle's position at the
    encounter (`agent.skills.dribble.Encounter` tracks it); None: ``obstacle_pos`` (the plan
    re-blended every cycle). ``obstacle_tackle_rate``: the chance (0-1) that the obstacle
    tackles in a cycle where its tackle would succeed with p >= 0.5 (1: always, as the
    perfect-information chaser; `agent.world.TackleRates` learns it per opponent): the duel
    executor's tackle counter bets on that tackle only as far as it comes.
    ``obstacle_push_model``: where its tackle sends the ball, one of
    `agent.skills.duel.tackle_push.PUSH_MODELS` (0: towards its attacking direction, the
    chaser's rule, the tackler frozen after; 1: out of our reach to a touchline, HELIOS
    base's, a foul that leaves it free; `agent.world.TackleRates.push_model` tells them
    apart by the pushes it has seen)."""

    self_pos: _Vec
    self_vel: _Vec
    body_dir: float
    stamina: float
    ball_pos: _Vec
    ball_vel: _Vec
    obstacle_pos: _Vec
    obstacle_vel: _Vec = (0.0, 0.0)
    player_type: PlayerType | None = None
    neck_angle: float = 0.0
    obstacle_body: float | None = None    # the obstacle's body direction; None: unseen
    obstacle_frozen: int = 0              # cycles the obstacle cannot act yet (its tackle)
    plan_obstacle: _Vec | None = None     # where the plan is retrieved; None: obstacle_pos
    obstacle_tackle_rate: float = 1.0     # the chance it tackles where it would succeed
    obstacle_push_model: int = 0          # where its tackle sends the ball (PUSH_MODELS)


@dataclass(frozen=True)
class DribbleBatch:
    """B dribble states as arrays: positions and velocities (B, 2), body_dir and stamina (B,)."""

    self_pos: np.ndarray
    self_vel: np.ndarray
    body_dir: np.ndarray
    stamina: np.ndarray
    ball_pos: np.ndarray
    ball_vel: np.ndarray
    obstacle_pos: np.ndarray
    obstacle_vel: np.ndarray
    obstacle_body: np.ndarray | None = None   # (B,); None or NaN: unseen
    obstacle_frozen: np.ndarray | None = None  # (B,) cycles it cannot act yet; None: 0
    plan_obstacle: np.ndarray | None = None    # (B, 2) where each plan is retrieved; None:
                                               # obstacle_pos (see `DribbleState`)
    obstacle_tackle_rate: np.ndarray | None = None  # (B,) see `DribbleState`; None: 1
    obstacle_push_model: np.ndarray | None = None   # (B,) see `DribbleState`; None: 0

    @classmethod
    def of(cls, states: Sequence[DribbleState]) -> "DribbleBatch":
        """Stack single states into a batch."""
        def vec(name):
            return np.array([getattr(s, name) for s in states], dtype=float).reshape(len(states), 2)

        def scal(name):
            return np.array([getattr(s, name) for s in states], dtype=float).reshape(len(states))
        body = np.array([math.nan if s.obstacle_body is None else float(s.obstacle_body)
                         for s in states], dtype=float).reshape(len(states))
        plan_ob = None
        if any(s.plan_obstacle is not None for s in states):
            plan_ob = np.array([s.obstacle_pos if s.plan_obstacle is None else s.plan_obstacle
                                for s in states], dtype=float).reshape(len(states), 2)
        return cls(vec("self_pos"), vec("self_vel"), scal("body_dir"), scal("stamina"),
                   vec("ball_pos"), vec("ball_vel"), vec("obstacle_pos"), vec("obstacle_vel"),
                   body, scal("obstacle_frozen"), plan_ob, scal("obstacle_tackle_rate"),
                   np.array([s.obstacle_push_model for s in states]).reshape(len(states)))

    def __len__(self) -> int:
        return len(self.body_dir)



def _pair(v) -> tuple[float, float]:
    """A 2-vector (tuple, list or array) as two floats."""
    return float(v[0]), float(v[1])


def _checked(batch: DribbleBatch) -> tuple[np.ndarray, ...]:
    """The batch's arrays as floats, checked: vectors (B, 2), body_dir and stamina (B,)."""
    arrays = []
    n = None
    for f in _BATCH_FIELDS:
        a = np.asarray(getattr(batch, f), dtype=float)
        vec = f not in ("body_dir", "stamina")
        if n is None:
            n = a.shape[0] if a.ndim else -1
        want = (n, 2) if vec else (n,)
        if a.shape != want:
            raise ValueError(f"DribbleBatch.{f} must have shape (B, 2) for vectors or (B,) "
                             f"(B = {n} from self_pos), got {a.shape}")
        arrays.append(a)
    return tuple(arrays)


_BATCH_FIELDS = ("self_pos", "self_vel", "body_dir", "stamina", "ball_pos", "ball_vel",
                 "obstacle_pos", "obstacle_vel")


def _batch_of_one(state: DribbleState) -> DribbleBatch:
    """`DribbleBatch.of([state])` without the per-field stacking."""
    def vec(v):
        return np.array(v, dtype=float).reshape(1, 2)

    return DribbleBatch(vec(state.self_pos), vec(state.self_vel),
                        np.array([state.body_dir], dtype=float),
                        np.array([state.stamina], dtype=float), vec(state.ball_pos),
                        vec(state.ball_vel), vec(state.obstacle_pos), vec(state.obstacle_vel),
                        np.array([math.nan if state.obstacle_body is None
                                  else float(state.obstacle_body)]),
                        np.array([float(state.obstacle_frozen)]),
                        None if state.plan_obstacle is None
                        else vec(state.plan_obstacle),
                        np.array([float(state.obstacle_tackle_rate)]),
                        np.array([state.obstacle_push_model]))
