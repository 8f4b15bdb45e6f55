"""The dribble scenario driven through the trainer port: on the mock, and on a real
rcssserver 19 when ``rcssserver`` is on PATH (skipped with a message otherwise).

Our player (team Dribblers) gets the ball 12 m before a defender of team Chasers (another of
our players: it intercepts the ball, i.e. a chasing defender); the trainer places them,
starts play and watches the exact state (see_global).

Both play the hand-made seed plan, not the shipped library: this tests the stack (trainer,
player, protocol, skill) from one start, and a rebuilt library changes what one start does
(the seventh session's library kept the ball 5 cycles here on the mock, 5-22 in seven real
runs; the seed plan 15-22 and the library before 10-14). The libraries are compared on the
held-out duel sets (`offline.evaluate`), not here.
"""
from __future__ import annotations

import math

import pytest

import plans

pytest.register_assert_rewrite("realserver")

from test_player import ThreadPlayer  # noqa: E402
from agent.trainer import Trainer, find  # noqa: E402

pytest_plugins = ["realserver"]

#: cycles the dribbler must keep the ball (closer to it than the defender, within 2 m) against
#: a chasing, tackling player; with the seed plan measured 15-22 on the mock
KEPT = 8


def _scenario(player_port: int, trainer_port: int, cycles: int = 60) -> dict:
    trainer = Trainer(trainer_port)
    me = ThreadPlayer(player_port, team="Dribblers", plan=plans.seed_plan())
    de = ThreadPlayer(player_port, team="Chasers", plan=plans.seed_plan())
    try:
        trainer.step(3)
        trainer.change_mode("play_on")
        trainer.move_player("Dribblers", 1, -12.0, 2.0, 0.0)
        trainer.move_player("Chasers", 1, 0.0, 0.0, 180.0)
        trainer.move_ball(-11.4, 2.0)
        seen = trainer.step(2)
        start_x = seen.ball.x
        kept, best, past, reached = 0, 0, False, False
        for _ in range(cycles):
            seen = trainer.step(1)
            a, d, b = find(seen, "Dribblers", 1), find(seen, "Chasers", 1), seen.ball
            mine = math.hypot(b.x - a.x, b.y - a.y)
            theirs = math.hypot(b.x - d.x, b.y - d.y)
            reached |= mine < 1.1
            kept = kept + 1 if (mine < 2.0 and mine < theirs) else 0
            best = max(best, kept)
            past |= a.x > d.x + 2.0 and b.x > d.x + 2.0 and mine < 2.0
        return {"kept": best, "past": past, "reached": reached, "advance": seen.ball.x - start_x,
                "errors": [p.error for p in (me, de) if p.error is not None],
                "missed": me.player.stats.missed}
    finally:
        me.stop()
        de.stop()
        trainer.close()


def test_scenario_on_the_mock():
    from tests.mock import MockServer
    with MockServer() as m:
        r = _scenario(m.player_port, m.trainer_port)
    print("mock scenario:", r)
    assert r["errors"] == [] and r["reached"]
    assert r["kept"] >= KEPT, r


#: real-server attempts, each on a fresh server, one of which must keep the ball KEPT cycles:
#: one real run of the seed plan kept it 6, 14, 15, 15, 27 cycles in five (the server's noise);
#: a dribbler that loses the ball at once (kept <= 3) fails all three.
ATTEMPTS = 3


@pytest.mark.realserver
def test_scenario_on_the_real_server(real_server_factory):
    runs = []
    for _ in range(ATTEMPTS):
        server = real_server_factory()
        r = _scenario(server.port, server.coach_port)
        print("real server scenario:", r)
        assert r["errors"] == [] and r["reached"], r
        runs.append(r)
        if r["kept"] >= KEPT:
            break
    assert max(r["kept"] for r in runs) >= KEPT, runs
    assert r["missed"] == 0, r
