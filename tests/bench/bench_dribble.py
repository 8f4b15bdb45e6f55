"""Benchmarks of the physics model and the dribble skill. Run: python tests/bench/bench_dribble.py

Targets: `decide` for one state median < 200 us, p99 < 1 ms (measured on random states and on
states of a dribble in progress); `decide_batch` for 10,000 states < 100 ms; a physics step for
10,000 states < 5 ms.
"""
from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from _timing import measure, report  # noqa: E402

from agent import physics  # noqa: E402
from agent.physics import BallState, PlayerState  # noqa: E402
from agent.skills.dribble import DribbleBatch, DribbleSkill, DribbleState  # noqa: E402
from agent.skills.dribble_input import check_batch, check_state  # noqa: E402


def states(n: int, rng: np.random.Generator) -> list[DribbleState]:
    out = []
    for _ in range(n):
        me = rng.uniform([-40, -25], [40, 25])
        out.append(DribbleState(me, rng.uniform(-0.3, 0.5, 2), rng.uniform(-3, 3), 8000.0,
                                me + rng.uniform(-0.9, 0.9, 2), rng.uniform(-0.5, 0.5, 2),
                                me + rng.uniform([-2, -6], [10, 6]), rng.uniform(-0.3, 0.3, 2)))
    return out


def dribbling_states(n: int, rng: np.random.Generator) -> list[DribbleState]:
    """States of a dribble in progress: ball 0.4-0.8 m ahead within 30 deg of the body, the
    body within 30 deg of +x, moving along it at 0.1-0.6 m/cycle, the obstacle 3-10 m ahead.
    Harder for `decide` than `states`: the candidates' costs lie close together, so branch and
    bound skips fewer of them."""
    out = []
    for _ in range(n):
        me, body = rng.uniform([-40, -25], [40, 25]), rng.uniform(-0.5, 0.5)
        a = body + rng.uniform(-0.5, 0.5)
        ball = me + rng.uniform(0.4, 0.8) * np.array([np.cos(a), np.sin(a)])
        v = rng.uniform(0.1, 0.6) * np.array([np.cos(body), np.sin(body)])
        out.append(DribbleState(me, v, body, 8000.0, ball, v * 0.8, me + rng.uniform([3, -4], [10, 4]),
                                rng.uniform(-0.3, 0.3, 2)))
    return out


def fallback_states(n: int, rng: np.random.Generator, skill: DribbleSkill) -> list[DribbleState]:
    """Duel states with no safe course (where the duel executor plays the chaser's rule against
    its candidates, `agent.skills.duel.rollout`): the dribbler standing with the ball at its
    feet, the defender 2-4.5 m ahead coming at it; kept when the planner finds no safe course."""
    planner = skill._duel_planner(skill.player_type)   # the skill's own, cached
    seen = {}

    def spy(*args, **kw):                                # notes whether a course was safe
        out = type(planner).choose(planner, *args, **kw)
        seen["safe"] = bool(out[4][0])
        return out

    planner.choose = spy
    out = []
    while len(out) < n:
        me, body = rng.uniform([-40, -25], [40, 25]), rng.uniform(-0.5, 0.5)
        ball = me + 0.5 * np.array([np.cos(body), np.sin(body)])
        ob = me + np.array([rng.uniform(2.0, 4.5), rng.uniform(-1.5, 1.5)])
        state = DribbleState(me, (0.0, 0.0), body, 8000.0, ball, (0.0, 0.0), ob,
                             (-rng.uniform(0.1, 0.4), 0.0),
                             obstacle_body=float(np.arctan2(*(ball - ob)[::-1])))
        seen.clear()
        skill.decide(state)
        if seen.get("safe") is False:
            out.append(state)
    del planner.choose                                   # the class's method again
    return out


def main() -> None:
    rng = np.random.default_rng(0)
    skill = DribbleSkill()
    one = states(200, rng)
    it = iter(range(10 ** 9))
    report("decide, 1 state", measure(lambda: skill.decide(one[next(it) % 200]), 2000), 200)
    live = dribbling_states(200, np.random.default_rng(1))
    report("decide, 1 dribbling state", measure(lambda: skill.decide(live[next(it) % 200]), 2000), 200)
    # duel states with no safe course: the chaser's rule played against the candidates, beside
    # the same states without it (DuelParams(rollout=False)) in the same run
    from dataclasses import replace
    hard = fallback_states(100, np.random.default_rng(2), skill)
    plain = DribbleSkill(params=replace(skill.params, duel=replace(skill.params.duel, rollout=False)))
    report("decide, 1 duel state, no safe course", measure(lambda: skill.decide(hard[next(it) % 100]), 1000),
           None)
    report("  same states, rollout off", measure(lambda: plain.decide(hard[next(it) % 100]), 1000), None)
    # the input check alone (decide and decide_batch run it first; included in the lines above)
    report("  of which check_state, 1 dribbling state",
           measure(lambda: check_state(live[next(it) % 200], skill.server), 2000), None)
    big = DribbleBatch.of(states(10_000, rng))
    report("decide_batch, 10,000 states", measure(lambda: skill.decide_batch(big), 10, 2), 100_000, "ms")
    report("  of which check_batch, 10,000 states", measure(lambda: check_batch(big, skill.server), 200, 10),
           None, "ms")
    p = PlayerState.create(big.self_pos, big.self_vel, big.body_dir, big.stamina)
    b = BallState.create(big.ball_pos, big.ball_vel)
    acc = rng.uniform(-0.5, 0.5, (10_000, 2))
    report("physics.step, 10,000 states", measure(lambda: physics.step(p, b, acc, acc * 0.1), 50, 5), 5_000, "ms")
    kind = rng.integers(0, 4, 10_000)
    report("physics.apply_commands, 10,000 states",
           measure(lambda: physics.apply_commands(p, b, kind, 50.0, 0.3), 50, 5), None, "ms")


if __name__ == "__main__":
    main()
