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


def _frame(ball, dribbler, defender, tackling=False):
    import numpy as np
    from offline.real.rules import Frame
    return Frame(np.array(ball, float), np.array(dribbler, float), np.array(defender, float),
                 tackling)


def test_judge_rules():
    """The per-cycle verdict of a real-server trial, on hand-made frames (axis +x)."""
    import numpy as np
    from offline.real.rules import judge
    from offline.simulate import LOST_KICK, LOST_OUT, LOST_TACKLE
    axis, cfg = np.array([1.0, 0.0]), RolloutConfig()
    quiet = _frame((0.0, 0.0), (-0.5, 0.0), (5.0, 0.0))
    assert judge(quiet, quiet, axis, cfg) is None
    assert judge(quiet, _frame((0.0, 34.2), (0.0, 33.0), (5.0, 0.0)), axis, cfg) == (LOST, LOST_OUT)
    assert judge(quiet, _frame((4.5, 0.0), (3.0, 0.0), (5.0, 0.0)), axis, cfg) == (LOST, LOST_KICK)
    # a tackle seen with the ball still near, and one whose ball already flew away
    near = _frame((3.5, 0.0), (2.0, 0.0), (5.0, 0.0))
    assert judge(near, _frame((3.6, 0.0), (2.1, 0.0), (5.0, 0.0), True), axis, cfg) == (LOST, LOST_TACKLE)
    assert judge(near, _frame((-1.0, 0.0), (2.1, 0.0), (5.0, 0.0), True), axis, cfg) == (LOST, LOST_TACKLE)
    # the marker of an earlier (failed) tackle with the ball far: no verdict
    far = _frame((0.0, 0.0), (-0.5, 0.0), (5.0, 0.0), True)
    assert judge(far, far, axis, cfg) is None
    # past the defender by 2 m with the ball under control
    assert judge(quiet, _frame((7.5, 0.0), (7.2, 0.0), (5.0, 0.0)), axis, cfg) == (SUCCESS, 0)
    assert judge(quiet, _frame((7.5, 0.0), (4.0, 0.0), (5.0, 0.0)), axis, cfg) is None


def test_trainer_recover_restores_stamina():
    """``Trainer.recover`` sends ``(recover)``: a tired player's stamina, effort, recovery and
    capacity are back to their start values."""
    from tests.mock import MockServer
    from agent.trainer import Trainer
    with MockServer() as m:
        side, unum = m.add_defender("r", 0.0, 0.0)
        with m._lock:
            p = next(p for p in m.world.players if (p.side, p.unum) == (side, unum))
            p.stamina, p.effort, p.recovery, p.capacity = 500.0, 0.6, 0.5, 100.0
        trainer = Trainer(m.trainer_port)
        try:
            trainer.step(2)
            tired = m.snapshot().players[(side, unum)]
            assert tired.stamina < 1000.0 and tired.effort < 0.7
            trainer.recover()
            trainer.step(2)
        finally:
            trainer.close()
        rested = m.snapshot().players[(side, unum)]
    sp = m.world.sp
    assert rested.stamina > sp.stamina_max - 300.0      # two cycles of chasing since
    assert rested.effort == pytest.approx(1.0) and rested.recovery == pytest.approx(1.0)
    assert rested.capacity > sp.stamina_capacity - 300.0


def test_every_trial_starts_rested(monkeypatch):
    """`run_trials` restores both players' stamina before each trial, as every simulated
    trial starts with it full (else trials inherit fatigue and the stamina capacity runs out)."""
    from tests.mock import MockServer
    with MockServer() as m:
        calls = []
        real = m.sim.recover
        monkeypatch.setattr(m.sim, "recover", lambda: (calls.append(m.world.time), real()))
        res = run_trials(DribbleSkill(), [(0.0, 0.0)], held_out_starts(3), m.player_port,
                         m.trainer_port, config=RolloutConfig(cycles=10))
    _check(res, 3)
    assert len(calls) == 3 and len(set(calls)) == 3        # one per trial, at its start


def _recorded_processes(monkeypatch) -> list:
    """Every `PlayerProcess` the trials start, recorded."""
    from agent.process import PlayerProcess
    made = []
    real = PlayerProcess.__init__

    def init(self, *a, **k):
        real(self, *a, **k)
        made.append(self)
    monkeypatch.setattr(PlayerProcess, "__init__", init)
    return made


def _gone(pid: int) -> bool:
    import os
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return False


def test_trial_players_in_processes_are_stopped_by_pid_when_a_trial_fails(monkeypatch):
    """Our trial players play in processes of their own (`PlayerProcess`); when a trial
    raises, every one of them is stopped (by its pid) before the error reaches the caller."""
    from offline import real_trials as rt
    from tests.mock import MockServer
    made = _recorded_processes(monkeypatch)
    calls = []

    def judge(*a, **k):
        calls.append(1)
        if len(calls) == 5:
            raise ValueError("a failing trial")
        return None
    monkeypatch.setattr(rt, "judge", judge)
    with MockServer() as m:
        with pytest.raises(ValueError, match="a failing trial"):
            run_trials(DribbleSkill(), [(0.0, 0.0)], held_out_starts(2), m.player_port,
                       m.trainer_port, config=RolloutConfig(cycles=20))
    assert len(made) == 2                               # the dribbler and the player defender
    assert all(not p.process.is_alive() and _gone(p.pid) for p in made)


def test_a_dead_trial_player_stops_the_trials(monkeypatch):
    """A player process that dies during a trial is reported at the next trial's start (the
    server would wait for its (done) every cycle)."""
    import os
    import signal
    from offline import real_trials as rt
    from tests.mock import MockServer
    made = _recorded_processes(monkeypatch)
    real_judge = rt.judge

    def judge(*a, **k):
        if made[0].process.is_alive():
            os.kill(made[0].pid, signal.SIGKILL)
            made[0].process.join(5)
        return real_judge(*a, **k)
    monkeypatch.setattr(rt, "judge", judge)
    with MockServer() as m:
        with pytest.raises(RuntimeError, match="exited with -9"):
            run_trials(DribbleSkill(), [(0.0, 0.0)], held_out_starts(3), m.player_port,
                       m.trainer_port, config=RolloutConfig(cycles=5))
    assert all(not p.process.is_alive() for p in made)


def _skill_tag(brain):
    """In the dribbler's process: the tag of its brain's skill."""
    return getattr(brain.brain.skill, "tag", None)


def test_skill_swaps_reach_the_player_process():
    """``sides.holds[0].brain.skill = skill`` (how a duel set swaps controllers) reaches the
    dribbler's process: a skill it inherited by index, another one pickled; the hold's
    release time is shared memory."""
    from agent.behaviours import BrainParams
    from agent.process import PlayerProcess
    from offline.real.sides import _Sides
    from tests.mock import MockServer
    a, b, c = DribbleSkill(), DribbleSkill(), DribbleSkill()
    a.tag, b.tag, c.tag = "a", "b", "c"
    with MockServer() as m:
        sides = _Sides(a, m.player_port, m.trainer_port, "127.0.0.1", "player",
                       BrainParams(), skills=[a, b], processes=True)
        try:
            assert isinstance(sides.me, PlayerProcess)
            assert sides.me.apply(_skill_tag) == "a"
            sides.holds[0].brain.skill = b
            assert sides.me.apply(_skill_tag) == "b"
            sides.holds[0].brain.skill = c
            assert sides.me.apply(_skill_tag) == "c"
            sides.hold_until(1234)
            assert sides.me.apply(_release) == 1234
        finally:
            sides.close()
    sides.check()


def _release(brain):
    return brain.release_time


def test_trials_in_threads_on_request(monkeypatch):
    """``RCSS_TRIAL_THREADS=1``: our trial players are threads of this process, as before."""
    from offline.real.players import use_processes
    from tests.mock import MockServer
    made = _recorded_processes(monkeypatch)
    monkeypatch.setenv("RCSS_TRIAL_THREADS", "1")
    assert not use_processes()
    with MockServer() as m:
        res = run_trials(DribbleSkill(), [(0.0, 0.0)], held_out_starts(2), m.player_port,
                         m.trainer_port, config=RolloutConfig(cycles=20))
    _check(res, 2)
    assert made == []
