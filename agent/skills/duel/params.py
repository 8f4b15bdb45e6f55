"""The duel executor's knobs (`DuelParams`): metres, cycles, radians."""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class DuelParams:
    """The duel executor's knobs (metres, cycles, radians)."""

    enabled: bool = True
    threat_cycles: int = 14        # duel mode while the defender can reach the ball within this
    directions: int = 16           # kick courses' directions, evenly spaced around the body
    dash_counts: tuple[int, ...] = (1, 2, 3, 5, 8)
    side_dashes: tuple[float, ...] = (0.0, -45.0, 45.0, -90.0, 90.0)   # deg, no-kick dashes
    max_turns: int = 2             # courses needing more turn cycles are not generated
    trap_distance: float = 0.55    # m ahead of the body where a kick course meets the ball
    control_margin: float = 0.15   # m inside the kickable area where a no-kick course ends
    defender_reach: float | None = None   # m; None: the tackle's p >= 0.5 distance
    defender_turn: float = math.radians(25)   # the defender turns first beyond this angle
    tackle_area: bool = True       # also its tackle without turning, in the area as it is
    frozen_feet: bool = True       # a ball within its kickable area is in reach even while frozen
    safety_buffer: float = 0.3     # m taken off the defender's distance (noise, its view)
    min_margin: int = 1            # safe: the defender needs at least t + min_margin cycles
    dir_tolerance: float = math.radians(30)
    w_speed: float = 0.5
    w_margin: float = 0.5          # per (cycle short of margin_goal)^2
    margin_goal: int = 4           # the defender's slack a course should leave (cycles)
    w_progress: float = 2.0        # per metre the ball advances along the plan's direction
    candidates: int = 24           # the cheapest valid courses of a state checked cycle by cycle
    hold_directions: int = 12
    hold_distance: float = 0.65    # m from the body centre where a hold kick leaves the ball
    hold_closing: float = 0.05     # m/cycle: hold only while the defender closes in this fast
    counter: bool = True           # the tackle counter (`agent.skills.duel.counter`)
    counter_p: float = 0.5         # a tackle is expected from this success probability on
    counter_directions: int = 24   # the counter kick's directions, evenly spaced (field frame)
    counter_powers: tuple[float, ...] = (0.4, 0.7, 1.0)   # its powers, fractions of maxpower
    counter_horizon: int = 20      # cycles of the ball's path it follows
    counter_gap: float = 0.1       # m beyond the defender's kickable area the ball must stay
    counter_field_margin: float = 1.0   # m inside the lines the ball's free path must stay
    counter_late: int = 3          # cycles before the horizon's end the dribbler must control it
    counter_w_time: float = 0.02   # value lost per cycle until the dribbler controls the ball
    counter_w_progress: float = 0.03   # value per metre of the ball along the duel axis
    counter_w_slack: float = 0.05  # value lost per cycle of slack short of margin_goal
    counter_w_touched: float = 0.5  # the touched outcome's value, relative to the missed one
    rollout: bool = True           # no safe course: the chaser's rule played against each
                                   # (`agent.skills.duel.rollout`), the likeliest kept first
    fallback_plan_w: float = 2.0   # no safe course: per unit of a course's plan cost off its
                                   # score (100 x survival + slack cycles): the plan decides
                                   # between courses a few points of survival apart

    def __post_init__(self) -> None:
        if min(self.directions, self.hold_directions, self.counter_directions) < 1:
            raise ValueError("DuelParams.directions, hold_directions and counter_directions "
                             "must be at least 1")
        if not self.dash_counts or min(self.dash_counts) < 1:
            raise ValueError("DuelParams.dash_counts must list dash counts >= 1")
        if self.threat_cycles < 1 or self.max_turns < 0:
            raise ValueError("DuelParams.threat_cycles must be >= 1 and max_turns >= 0")
        if not 0.0 <= self.counter_w_touched <= 1.0:
            raise ValueError(f"DuelParams.counter_w_touched must be within [0, 1], "
                             f"got {self.counter_w_touched}")
