"""`RolloutConfig`: what a simulated dribble plays against (the defender's rule, its reaction
delay, turn and tackle thresholds, our dribbler's perception) and the rollout's rules, with
the presets fitted to the real reference defenders (`RolloutConfig.chaser`, `.player`).
Metres, cycles, radians. Used by `offline.simulate` and `offline.sim_duels`."""
from __future__ import annotations

import math
from dataclasses import dataclass

from agent.params import DEFAULT_PLAYER_TYPE, PlayerType


@dataclass(frozen=True)
class RolloutConfig:
    """Rollout settings. Distances in metres, probabilities in [0, 1]."""

    cycles: int = 80
    pass_distance: float = 2.0
    control_distance: float = 2.0
    tackle_threshold: float = 0.8
    reaction_delay: int = 2
    turn_threshold: float = math.radians(20)
    intercept_horizon: int = 30
    defender_type: PlayerType = DEFAULT_PLAYER_TYPE
    # the defender's rule (`offline.sim_defender`): "intercept" (the original one, our own
    # player's) or "chaser" (agent.defenders.chaser's, on arrays); a see every view_period
    # cycles (information 0..view_period-1 cycles older than reaction_delay); tackle only when
    # the dribbler has the ball (our player's rule); tackle direction clipped to +-90 deg of the
    # body (the chaser) or straight at its goal (our player)
    defender_rule: str = "intercept"
    view_period: int = 1
    tackle_needs_owner: bool = False
    tackle_clip: bool = True
    # duel mode only (`offline.sim_duels`): the chance that the defender loses the trial's first
    # cycle (0 in real trials since they wait for a tackle's freeze to pass: 0.14 and 0.06 were
    # measured while ~13% of the chaser's duels started with it frozen), and how old (cycles) our
    # dribbler's information on the ball is while it chases it (its own vision: a ball kicked
    # or tackled away is seen late)
    start_miss: float = 0.0
    dribbler_delay: int = 0
    dribbler_miss: float = 0.0       # chance per cycle without the ball that it sends nothing
    obstacle_noise: float = 0.0      # m: error of the defender's position it dribbles against
                                     # (velocity error a quarter of it per cycle)

    def __post_init__(self) -> None:
        if self.cycles < 1:
            raise ValueError("RolloutConfig.cycles must be at least 1")
        if self.reaction_delay < 0:
            raise ValueError("RolloutConfig.reaction_delay must be >= 0")
        if self.view_period < 1:
            raise ValueError("RolloutConfig.view_period must be >= 1")
        if self.defender_rule not in ("intercept", "chaser"):
            raise ValueError("RolloutConfig.defender_rule must be 'intercept' or 'chaser'")

    @classmethod
    def chaser(cls, **kw) -> "RolloutConfig":
        """The defender fitted to the real `agent.defenders.chaser` (perfect information),
        recorded on rcssserver 19 (`offline.fit_defender`): its own rule on arrays
        (`offline.sim_defender.chaser_go`; on the recorded states it picks the command the real
        chaser executed in 100% of 12,000 free cycles at information age 0, dash direction
        within 2.4 deg median), turn 25 deg, tackle at p >= 0.5, no delay. Duel mode only
        (`offline.sim_duels`), our dribbler's own vision, fitted to the outcomes: its
        information on a ball it chases fresh, the defender's position seen with 0.3 m of noise.
        Refitted (2026-12-17, sixth session: the trials now start with no player frozen by the
        duel before's tackle, which the earlier fits had taken for a defender released late,
        start_miss 0.14) on 200 real duels of `duel_starts(200, seed=101)` against 3
        controllers, two real runs each: simulated lib 57.3 / real 52.5 and 59.5, seed 56.7 /
        56.5 and 58.5, straight 56.0 / 56.0 and 58.0 (1 cycle old and 0.15 m: 56.9 / 53.8 /
        61.2; fresh and 0.15 m: 65.9 / 64.9 / 60.6)."""
        base = dict(defender_rule="chaser", reaction_delay=0, view_period=1,
                    turn_threshold=math.radians(25), tackle_threshold=0.5, intercept_horizon=50,
                    tackle_needs_owner=False, tackle_clip=True, start_miss=0.0, dribbler_delay=0,
                    obstacle_noise=0.3)
        base.update(kw)
        return cls(**base)

    @classmethod
    def player(cls, **kw) -> "RolloutConfig":
        """The defender fitted to our own player as the defender (``defender="player"`` in
        real trials: `agent.behaviours.Brain`, own vision), recorded on rcssserver 19
        (`offline.fit_defender`): intercept and go_to at 20 deg (the rule picks its executed
        command in 92% of free cycles at information age 0, 91% at age 1, 86% at 2), tackles
        only at the dribbler's ball, straight at its goal. Refitted (2026-12-18, tenth session)
        with perception out of the comparison: our dribbler on the exact state
        (``offline.evaluate --exact-state``) on 500 real tuning duels (`duel_starts(500,
        seed=433)`, library / seed / no plan 66.0 / 60.4 / 56.6%) against a grid of reaction
        delay 0-1, view period 2-3, tackle threshold 0.8-0.9 and turn threshold 20-30 deg, with
        the dribbler's ``obstacle_noise`` 0: information 0-2 cycles old (``view_period`` 3: the
        effective age of our player's own picture, its world model's errors folded in) and
        tackles at p >= 0.9 fit best (66.2 / 61.6 / 56.1%; the preset before, view period 2
        and p >= 0.8, 55.2 / 54.5 / 48.8%: too strong once the dribbler's noise was gone).
        Then the dribbler's vision as against the chaser, 0.3 m of noise on the defender's
        position (the same dribbler against either defender; before 0.1 m here, which had
        made up for the defender's strength): 60.6 / 58.8 / 51.1% against the real 56.0 /
        57.6 / 54.0% on the same duels. Refitted (2026-12-18, twelfth session) after our
        player's neck was aimed from the body its turn leaves, which made it a far better
        defender (real, 1,000 tuning duels of `duel_starts(1000, seed=466)`: 46.2 / 46.0 /
        37.7% against it, 60.8 / 57.1 / 49.9% before): ``view_period`` 2 (its picture 0-1
        cycles old, one fresher), the rest kept: simulated 50.5 / 46.6 / 42.3% (3 noise seeds;
        view period 3 62.9 / 60.9 / 51.0%, tackles at p >= 0.95 49.3 / 45.2 / 40.3%); on the
        held-out duels 50.2 / 46.1 / 41.6% against the real 46.7 / 42.3 / 44.0%."""
        base = dict(defender_rule="intercept", reaction_delay=0, view_period=2,
                    turn_threshold=math.radians(20), tackle_threshold=0.9, intercept_horizon=30,
                    tackle_needs_owner=True, tackle_clip=False, start_miss=0.0, dribbler_delay=0,
                    obstacle_noise=0.3)
        base.update(kw)
        return cls(**base)
