"""The dribble skill's knobs (`DribbleParams`): control horizon, kick candidates, cost weights,
plan interpolation, and the duel executor's (`agent.skills.duel.DuelParams`)."""
from __future__ import annotations

import math
from dataclasses import dataclass

from agent.skills.duel import DuelParams


@dataclass(frozen=True)
class DribbleParams:
    """The skill's knobs (defaults chosen by simulated dribbles; see the README)."""

    control_cycles: int = 4        # the ball must be kickable again within this many cycles
    kick_ahead: tuple[int, ...] = (1, 2, 3, 4)   # kick so the ball is met again after n cycles
    # also kicks that meet the ball straight ahead of the body (4 more candidates): measured
    # no better in simulated dribbles (README "Choices"), so off
    straight_kicks: bool = False
    catch_distance: float = 0.6    # m, ball distance from the body centre when met again
    control_margin: float = 0.25   # m inside the kickable area counted as "kickable"
    turn_tolerance: float = math.radians(25)     # body error that weighs as much as a full dash
    ball_tolerance: float = math.radians(45)     # ball direction error that weighs 1
    w_ball: float = 0.5
    w_tempo: float = 0.4           # ball at the feet: reward per cycle until the next touch
    w_chase: float = 0.5           # ball away: cost per cycle until the next touch
    w_danger: float = 2.0          # per m^2 of obstacle reach into the ball's path
    obstacle_reach: float = 1.2    # m: the obstacle's kick/tackle reach around its body
    lost_cost: float = 50.0        # a candidate that loses control
    method: str = "idw"            # plan interpolation: "idw" (eq. 1) or "barycentric"
    # the opponent-aware courses while the defender threatens the ball (`agent.skills.duel`)
    duel: DuelParams = DuelParams()

    def __post_init__(self) -> None:
        if self.control_cycles < 1:
            raise ValueError("DribbleParams.control_cycles must be at least 1")
        if not self.kick_ahead or min(self.kick_ahead) < 1:
            raise ValueError("DribbleParams.kick_ahead must list cycle counts >= 1")
        if self.method not in ("idw", "barycentric"):
            raise ValueError(f"DribbleParams.method must be 'idw' or 'barycentric', not {self.method!r}")
