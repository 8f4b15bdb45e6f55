"""A regression test of the dribble on the real server: held-out duels against the chaser.

The bar comes from measured rates (real rcssserver 19.0.0, the duel set of `offline.real.rules`,
2026-12-17): with the tackle counter and the world's off-path ball velocity the shipped skill won
47-61% of 200-400 duels against the chaser in sixteen runs (each interval about +-5 points;
before them 24.5-37%), 37/80 and 40/80 of the duels here; the kick-and-run controller (the
no-plan baseline with the plan executor alone: kick ahead, run after it) 6/300 on a tuning set
and 2/80, 6/80 here (0-1% of 300 before the ball fix). Here 80 other duels of the set (220-299,
never used for tuning): at p = 0.45 the skill falls below 26 successes with probability ~1%;
the skill as it was before the counter (p ~ 0.3) would fall below it in about two runs of three;
kick-and-run at p = 0.075 passes 12 with probability ~0.3%, and the gap of at least 16 fails by
chance with probability ~0.2%. So the test fails when the skill loses what the counter gained,
and not by chance.
"""
from __future__ import annotations

from dataclasses import replace

import pytest

from agent.skills.dribble import DribbleSkill
from agent.skills.duel import DuelParams
from offline.evaluate import straight_skill
from offline.real.rules import Duels, duel_starts
from offline.real_trials import run_duel_set
from offline.simulate import SUCCESS, StartStates

pytest.register_assert_rewrite("realserver")
pytest_plugins = ["realserver"]

FIRST, COUNT = 220, 80


def held_out_duels() -> Duels:
    d = duel_starts(300)
    s = slice(FIRST, FIRST + COUNT)
    return Duels(d.obstacles[s], StartStates(d.starts.self_pos[s], d.starts.speed[s],
                                             d.starts.ball_offset[s]))


@pytest.mark.realserver
def test_the_skill_beats_kick_and_run_against_the_chaser(real_server_factory):
    srv = real_server_factory(synch_mode=True, extra_args=["server::fullstate_r=true"])
    base = straight_skill()
    kick_and_run = DribbleSkill(base.library, replace(base.params, duel=DuelParams(enabled=False)))
    out = run_duel_set({"skill": DribbleSkill(), "kick and run": kick_and_run}, held_out_duels(),
                       srv.port, srv.coach_port, defender="chaser")
    won = {name: int((r.outcome == SUCCESS).sum()) for name, r in out.items()}
    print(f"\nduels {FIRST}-{FIRST + COUNT - 1} against the chaser: "
          + ", ".join(f"{k} {v}/{COUNT}" for k, v in won.items()))
    assert won["skill"] >= 26, won
    assert won["kick and run"] <= 12, won
    assert won["skill"] - won["kick and run"] >= 16, won
