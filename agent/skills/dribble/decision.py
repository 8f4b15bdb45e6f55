"""The dribble skill's output: `Decision` (B decisions as arrays, with the plan values and the
predicted next state) and `_command`, one decision as a wire command (radians inside, rounded as
the wire carries them)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.commands import Command, Dash, Kick, Turn
from agent.physics import KIND_DASH, KIND_KICK, KIND_TURN


@dataclass(frozen=True)
class Decision:
    """Batched decisions: ``kind`` (B,) of agent.physics KIND_*, ``arg1`` power or moment,
    ``arg2`` direction (radians, relative to the body), and the plan values that drove them."""

    kind: np.ndarray
    arg1: np.ndarray
    arg2: np.ndarray
    plan_accel: np.ndarray
    plan_body_dir: np.ndarray     # field frame
    plan_ball_dir: np.ndarray     # relative to the body
    cost: np.ndarray
    next_self_pos: np.ndarray     # (B, 2) predicted by the physics model, noise off
    next_ball_pos: np.ndarray     # (B, 2)
    kick_cycles: np.ndarray       # (B,) a kick's planned cycles to the next touch, else 0

    def command(self, i: int = 0) -> Command:
        """The i-th decision as a wire command."""
        return _command(int(self.kind[i]), float(self.arg1[i]), float(self.arg2[i]))


def _command(kind: int, arg1: float, arg2: float) -> Command:
    """A decision as a wire command (arguments rounded as the wire carries them)."""
    if kind == KIND_DASH:
        return Dash(_round_power(arg1), _round_dir(arg2))
    if kind == KIND_TURN:
        return Turn(_round_dir(arg1))
    if kind == KIND_KICK:
        return Kick(_round_power(arg1), _round_dir(arg2))
    return Dash(0.0, 0.0)


def _round_power(p: float) -> float:
    return round(float(p), 2)


def _round_dir(a: float) -> float:
    return math.radians(round(math.degrees(float(a)), 2))
