"""The dribble scenario driven through the trainer port: on the mock, and on a real
rcssserver 19 when ``rcssserver`` is on PATH (skipped with a message otherwise).

Our player (team Dribblers) gets the ball 12 m before a defender of team Chasers (another of
our players: it intercepts the ball, i.e. a chasing defender); the trainer places them,
starts play and watches the exact state (see_global).
"""
from __future__ import annotations

import math

import pytest

pytest.register_assert_rewrite("realserver")

from test_player import ThreadPlayer  # noqa: E402
from agent.trainer import Trainer, find  # noqa: E402

pytest_plugins = ["realserver"]

#: cycles the dribbler must keep the ball (closer to it than the defender, within 2 m) against
#: a chasing, tackling player; measured 9-13 on the real server, 10-12 on the mock
KEPT = 8


def _scenario(player_port: int, trainer_port: int, cycles: int = 60) -> dict:
    trainer = Trainer(trainer_port)
    me = ThreadPlayer(player_port, team="Dribblers")
    de = ThreadPlayer(player_port, team="Chasers")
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


@pytest.mark.realserver
def test_scenario_on_the_real_server(real_server):
    r = _scenario(real_server.port, real_server.coach_port)
    print("real server scenario:", r)
    assert r["errors"] == [] and r["reached"], r
    assert r["kept"] >= KEPT, r
    assert r["missed"] == 0, r
