"""Cost of `agent.skills.dribble.Encounter.plan_obstacle` per cycle (our player calls it every
cycle it dribbles near an opponent). Run: PYTHONPATH=. python tests/bench/bench_encounter.py

No target of its own: it is part of the player's decide budget (< 500 us median); README
states the figure.
"""
from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from _timing import measure, report  # noqa: E402

from agent.skills.dribble import Encounter  # noqa: E402


def main() -> None:
    e = Encounter()
    clock = [0]

    def one_cycle() -> None:             # a duel going on: the defender seen every other cycle
        t = clock[0] = clock[0] + 1
        seen = t - (t % 2)
        e.plan_obstacle(t, (10.0 - 0.01 * seen, 2.0), (0.01 * t, 0.0), unum=4, seen_time=seen)

    report("Encounter.plan_obstacle, one cycle of a duel", measure(one_cycle, 20000), 500)


if __name__ == "__main__":
    main()
