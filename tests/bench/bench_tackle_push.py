"""Cost of the tackle counter's push models (`agent.skills.duel.tackle_push`) and of the
counter's decision with each, one state (the player's decide in a cycle where the defender
tackles). Run: PYTHONPATH=. python tests/bench/bench_tackle_push.py

No target of its own: it is part of the player's decide budget (< 500 us median) in the
cycles the counter decides; README states the figures.
"""
from __future__ import annotations

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from _timing import measure, report  # noqa: E402

from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP  # noqa: E402
from agent.skills.dribble import DribbleSkill, DribbleState  # noqa: E402
from agent.skills.duel.tackle_push import (PUSH_OUT_OF_REACH, PUSH_TOWARDS_GOAL,  # noqa: E402
                                           chaser_push, helios_push)


def main() -> None:
    one = [np.array([v], float) for v in (1.9, 20.1, math.pi, 0.5, 20.05, 0.0, 0.0, 0.0, 20.0,
                                          0.0, 0.0)]
    report("chaser_push, one state", measure(lambda: chaser_push(*one[:5], SP, PT), 3000))
    report("helios_push, one state", measure(lambda: helios_push(*one, SP, PT), 3000))
    skill = DribbleSkill()
    for name, model in (("chaser's", PUSH_TOWARDS_GOAL), ("HELIOS base's", PUSH_OUT_OF_REACH)):
        # the defender 1.9 m ahead facing us, its tackle at p ~ 0.88: the counter decides
        state = DribbleState((0.0, 20.0), (0.0, 0.0), 0.0, 8000.0, (0.5, 20.05), (0.0, 0.0),
                             (1.9, 20.1), (-0.3, 0.0), obstacle_body=math.pi,
                             obstacle_push_model=model)
        report(f"decide in a tackle cycle, the {name} push rule",
               measure(lambda: skill.decide(state), 1000), 500)


if __name__ == "__main__":
    main()
