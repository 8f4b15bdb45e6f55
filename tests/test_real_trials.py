"""Trials through the trainer port: on the mock's trainer port, and on a real rcssserver 19 when
``rcssserver`` is on PATH (skipped with a message otherwise)."""
from __future__ import annotations

import pytest

pytest.register_assert_rewrite("realserver")

from agent.skills.dribble import DribbleSkill  # noqa: E402
from offline.evaluate import evaluate_real, main, markdown, parse_server  # noqa: E402
from offline.real_trials import run_trials  # noqa: E402
from offline.simulate import LOST, SUCCESS, TIMEOUT, RolloutConfig, held_out_starts  # noqa: E402

pytest_plugins = ["realserver"]


def _check(results, n):
    assert len(results) == 1
    r = results[0]
    assert len(r.outcome) == n and set(r.outcome) <= {SUCCESS, LOST, TIMEOUT}
    assert (r.cycles >= 1).all() and (r.cycles <= 40).all()


def test_trials_on_the_mock_trainer_port():
    from tests.mock import MockServer
    with MockServer() as m:
        res = run_trials(DribbleSkill(), [(0.0, 0.0)], held_out_starts(2), m.player_port,
                         m.trainer_port, config=RolloutConfig(cycles=40))
    _check(res, 2)


def test_real_server_option_is_validated(capsys):
    assert parse_server("127.0.0.1:6000:6001") == ("127.0.0.1", 6000, 6001)
    with pytest.raises(SystemExit):
        main(["--real-server", "localhost:6000"])
    assert "HOST:PORT:COACH_PORT" in capsys.readouterr().err


@pytest.mark.realserver
def test_trials_on_the_real_server(real_server):
    res = run_trials(DribbleSkill(), [(0.0, 0.0)], held_out_starts(3), real_server.port,
                     real_server.coach_port, config=RolloutConfig(cycles=40))
    _check(res, 3)
    rows = evaluate_real({"library": DribbleSkill()}, [(10.0, 5.0)], 2, "127.0.0.1",
                         real_server.port, real_server.coach_port)
    assert "| library | 2 |" in markdown(rows)
