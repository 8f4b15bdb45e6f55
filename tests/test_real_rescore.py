"""offline.real_rescore: each cell's validation candidates re-scored in real duels and the best
by real trials kept (``build_plans --real-server``): the two rounds, the choice, the duels, the
checkpoints, the errors; and a small build on the real rcssserver."""
from __future__ import annotations

import io
from contextlib import contextmanager
from dataclasses import replace

import numpy as np
import pytest

import plans
from offline import build_plans as bp
from offline import evolve_cell
from offline import real_rescore as rr
from offline.config import build_config
from offline.real.rules import DuelResult, duel_starts
from offline.simulate import SUCCESS, TIMEOUT

pytest.register_assert_rewrite("realserver")
pytest_plugins = ["realserver"]

SEED = plans.seed_plan()


def candidates(k: int = 4) -> np.ndarray:
    """k genomes told apart by their first node's accel (0.1 the seed's stand-in, 0.2, ...)."""
    pop = np.repeat(SEED.values()[None], k, axis=0)
    pop[:, 0, 0] = 0.1 * np.arange(1, k + 1)
    return pop


def cell(index: int = 0, k: int = 4) -> evolve_cell.CellResult:
    c = candidates(k)
    return evolve_cell.CellResult(index, c[1].copy(), 1.0, np.zeros((1, 3)), np.zeros(3), 0.1,
                                  0.5, np.linspace(0.5, 0.9, k), 1, c)


def mark(skill) -> int:
    """Which candidate a skill plays (its plan's first node's accel, 0.1 x (k + 1))."""
    return int(round(skill.library.plans[0].accel[0] * 10)) - 1


class FakeServer:
    """``play``: candidate k wins the first round(rates[k] x n) of any n duels; records calls."""

    def __init__(self, rates) -> None:
        self.rates, self.calls = list(rates), []

    def __call__(self, controllers: dict, duels) -> dict:
        self.calls.append((dict(controllers), duels))
        n, out = len(duels), {}
        for name, skill in controllers.items():
            k = mark(skill)
            assert name == str(k)                      # named by candidate
            outcome = np.full(n, TIMEOUT)
            outcome[:int(round(self.rates[k] * n))] = SUCCESS
            out[name] = DuelResult(outcome, np.zeros(n, int), np.full(n, 50), np.zeros(n),
                                   np.zeros(n, bool))
        return out


SETTINGS = rr.RealRescore(duels=10, finalists=2, final_duels=20)


def test_every_candidate_plays_then_the_best_two_play_more_and_the_best_is_kept():
    server = FakeServer([0.5, 0.3, 0.8, 0.6])
    r = rr.rescore_cell(cell(), (0.0, 0.0), (7.5, 7.0), SETTINGS, server, SEED)
    first, second = server.calls
    assert sorted(first[0]) == ["0", "1", "2", "3"] and len(first[1]) == 10
    assert sorted(second[0]) == ["2", "3"] and len(second[1]) == 20
    assert r.real.chosen == 2 and r.real.kept == "GA rank 2"
    np.testing.assert_array_equal(r.real.trials, [10, 10, 30, 30])
    np.testing.assert_array_equal(r.real.successes, [5, 3, 24, 18])
    np.testing.assert_array_equal(r.genome, candidates()[2])
    assert r.chosen == 1 and r.validation is not None       # the simulated choice is kept apart


def test_the_second_round_can_overturn_the_first():
    class Turning(FakeServer):
        def __call__(self, controllers, duels):
            self.rates = [0.5, 0.9, 0.3, 0.6] if len(self.calls) == 0 else [0.5, 0.2, 0.3, 0.9]
            return super().__call__(controllers, duels)
    r = rr.rescore_cell(cell(), (0.0, 0.0), (7.5, 7.0), SETTINGS, Turning([]), SEED)
    # round 1: 1 (9) and 3 (6) go on; round 2: 1 gets 4, 3 gets 18 -> 13 vs 24
    np.testing.assert_array_equal(r.real.successes, [5, 13, 3, 24])
    assert r.real.chosen == 3


def test_on_a_tie_the_seed_plan_stays():
    server = FakeServer([0.5, 0.5, 0.5, 0.5])
    r = rr.rescore_cell(cell(), (0.0, 0.0), (7.5, 7.0), SETTINGS, server, SEED)
    assert sorted(server.calls[1][0]) == ["0", "1"]
    assert r.real.chosen == 0 and r.real.kept == "seed"
    np.testing.assert_array_equal(r.genome, candidates()[0])


def test_one_round_when_there_are_no_final_duels():
    server = FakeServer([0.2, 0.3, 0.8, 0.6])
    r = rr.rescore_cell(cell(), (0.0, 0.0), (7.5, 7.0), replace(SETTINGS, final_duels=0),
                        server, SEED)
    assert len(server.calls) == 1 and r.real.chosen == 2
    assert SETTINGS.duels_per_cell(4) == 4 * 10 + 2 * 20


def test_the_real_duels_lie_in_the_cells_share_and_are_not_the_held_out_set():
    server = FakeServer([0.5, 0.3, 0.8, 0.6])
    rr.rescore_cell(cell(), (45.0, -28.0), (7.5, 7.0), SETTINGS, server, SEED)
    (_, d1), (_, d2) = server.calls
    for d in (d1, d2):
        ob = np.asarray(d.obstacles)
        assert (ob[:, 0] >= 37.5 - 1e-9).all() and (ob[:, 0] <= 40.0 + 1e-9).all()  # clipped
        assert (ob[:, 1] >= -28.0 - 1e-9).all() and (ob[:, 1] <= -21.0 + 1e-9).all()
    assert not np.allclose(d1.starts.self_pos[:10], d2.starts.self_pos[:10])
    held_out = duel_starts(300).starts.self_pos
    assert not np.isin(d1.starts.self_pos[:, 0], held_out[:, 0]).any()


def test_every_candidate_plays_its_own_plan_alone_at_the_cell():
    skills = rr.candidate_skills(candidates(3), (15.0, -14.0), SEED)
    assert list(skills) == ["0", "1", "2"]
    for k, s in skills.items():
        assert len(s.library) == 1
        np.testing.assert_allclose(s.library.obstacle_positions[0], (15.0, -14.0))
        np.testing.assert_allclose(s.library.plans[0].values(), candidates(3)[int(k)])


@pytest.mark.parametrize("kw, message", [
    ({"defender": "helios"}, "defender must be one of chaser, player"),
    ({"duels": 0}, "duels must be at least 1"),
    ({"finalists": 0}, "finalists must be at least 1"),
])
def test_bad_real_settings_are_clear_errors(kw, message):
    with pytest.raises(ValueError, match=message):
        rr.RealRescore(**kw)


def test_a_cell_without_candidates_is_refused():
    with pytest.raises(ValueError, match="cell 0: no validation candidates"):
        rr.rescore_cell(replace(cell(), candidates=None), (0.0, 0.0), (0, 0), SETTINGS,
                        FakeServer([0.5] * 4), SEED)


# ---------------------------------------------------------------- the build's real phase

def opener(server, opened: list):
    @contextmanager
    def open_play(skills):
        opened.append(len(skills))
        yield server
    return open_play


def test_the_real_phase_checkpoints_each_cell_and_a_resume_plays_only_what_is_left(tmp_path):
    results = {0: cell(0), 1: cell(1)}
    obstacles = [(0.0, 0.0), (15.0, 0.0)]
    log, opened = [], []
    server = FakeServer([0.5, 0.3, 0.8, 0.6])
    out = rr.run_real_phase(results, obstacles, (7.5, 7.0), SETTINGS, opener(server, opened),
                            tmp_path, "fp", SEED, log.append)
    assert opened == [8] and len(server.calls) == 4       # both cells' 4 candidates known
    assert sorted(p.name for p in tmp_path.glob("real_*.npz")) == ["real_0000.npz", "real_0001.npz"]
    assert all(o.real.chosen == 2 for o in out.values())
    assert any("real cell 1 (15, 0): seed 5/10 GA1 3/10 GA2 24/30 GA3 18/30; kept GA rank 2" in m
               for m in log)
    # resumed: nothing to play, the server is not even opened, the same choice
    again = rr.run_real_phase(results, obstacles, (7.5, 7.0), SETTINGS, opener(None, opened),
                              tmp_path, "fp", SEED, log.append)
    assert opened == [8]
    for i in (0, 1):
        np.testing.assert_array_equal(again[i].real.successes, out[i].real.successes)
        np.testing.assert_array_equal(again[i].genome, out[i].genome)
    # one cell's file lost, or other settings: played again
    (tmp_path / "real_0001.npz").unlink()
    server2 = FakeServer([0.5, 0.3, 0.8, 0.6])
    rr.run_real_phase(results, obstacles, (7.5, 7.0), SETTINGS, opener(server2, opened),
                      tmp_path, "fp", SEED, log.append)
    assert len(server2.calls) == 2 and {mark(s) for s in server2.calls[0][0].values()} == {0, 1, 2, 3}
    server3 = FakeServer([0.5, 0.3, 0.8, 0.6])
    rr.run_real_phase(results, obstacles, (7.5, 7.0), replace(SETTINGS, duels=12),
                      opener(server3, opened), tmp_path, "fp", SEED, log.append)
    assert len(server3.calls) == 4


def test_a_failing_server_keeps_the_cells_played(tmp_path):
    results = {0: cell(0), 1: cell(1)}

    class Dying(FakeServer):
        def __call__(self, controllers, duels):
            if len(self.calls) == 2:
                raise RuntimeError("the chaser gets no fullstate")
            return super().__call__(controllers, duels)
    with pytest.raises(rr.RealPhaseError, match="real-server re-scoring failed: RuntimeError: "
                                                "the chaser gets no fullstate"):
        rr.run_real_phase(results, [(0.0, 0.0), (15.0, 0.0)], (7.5, 7.0), SETTINGS,
                          opener(Dying([0.5, 0.3, 0.8, 0.6]), []), tmp_path, "fp", SEED,
                          lambda m: None)
    assert [p.name for p in tmp_path.glob("real_*.npz")] == ["real_0000.npz"]


def test_a_build_with_the_real_phase_writes_the_real_choice_in_the_library(tmp_path):
    settings = build_config({"grid": "2x1", "generations": 1, "population_size": 4,
                             "fitness": "rollout",
                             "rollout": {"defender": "chaser", "n_starts": 2, "noise": True},
                             "straight_headings": [30.0], "validation_top": 2,
                             "validation_duels": 2})
    rates = [0.2, 0.3, 0.8]                    # by candidate: the seed, the GA's ranks 1, 2

    def play(controllers, duels):               # (the GA's candidates carry no marks)
        out = {}
        for name in controllers:
            n = len(duels)
            outcome = np.full(n, TIMEOUT)
            outcome[:int(round(rates[int(name)] * n))] = SUCCESS
            out[name] = DuelResult(outcome, np.zeros(n, int), np.full(n, 50), np.zeros(n),
                                   np.zeros(n, bool))
        return out
    out = tmp_path / "lib.yaml"
    log = io.StringIO()
    lib = bp.build(settings, out, stream=log, live=False, seed_plan=SEED, real=SETTINGS,
                   real_play=opener(play, []))
    back = plans.load_library(out)
    for p in back.plans:
        m = p.metadata
        assert m["kept"] == "GA rank 2" and m["validation_kept"] in ("seed", "GA rank 1", "GA rank 2")
        assert m["real_trials"] == [10, 30, 30] and m["real_successes"] == [2, 3 + 6, 8 + 16]
    assert lib.metadata["real_server"] == SETTINGS.to_dict()
    assert "real-server re-scoring against the chaser: 2 of 2 cells" in log.getvalue()
    assert not (tmp_path / "lib.yaml.cells").exists()


def test_the_command_refuses_a_real_phase_it_cannot_run_before_any_cell(capsys, monkeypatch):
    for argv, message in [
        (["--fitness", "paper", "--real-server"], "--real-server re-scores the validation's"),
        (["--real-server", "nowhere"], "--real-server must be HOST:PORT:COACH_PORT"),
        (["--real-server", "--real-duels", "0"], "real-server duels must be at least 1"),
    ]:
        with pytest.raises(SystemExit) as exc:
            bp.main(["--grid", "1x1", *argv])
        assert exc.value.code == 2
        err = capsys.readouterr().err
        assert message in err and "Traceback" not in err
    monkeypatch.setattr("offline.rcss.server.find_rcssserver", lambda: None)
    with pytest.raises(SystemExit):
        bp.main(["--grid", "1x1", "--real-server"])
    assert "no rcssserver built or on PATH" in capsys.readouterr().err


@pytest.mark.realserver
def test_a_small_build_re_scored_on_the_real_server(real_server_factory, tmp_path):
    from offline.real.sides import SERVER_ARGS
    srv = real_server_factory(synch_mode=True, extra_args=list(SERVER_ARGS))
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text("grid: 2x1\ngenerations: 1\npopulation_size: 4\nvalidation_top: 1\n"
                   "validation_duels: 4\nseed_rotations: [30.0]\nstraight_headings: []\n"
                   "rollout: {defender: chaser, n_starts: 2, noise: true, obstacle_spread: cell}\n")
    out = tmp_path / "lib.yaml"
    rc = bp.main(["--config", str(cfg), "--out", str(out), "--workers", "1", "--real-server",
                  f"{srv.host}:{srv.port}:{srv.coach_port}", "--real-duels", "3"])
    assert rc == 0
    for p in plans.load_library(out).plans:
        m = p.metadata
        assert m["real_trials"] == [9, 9]            # 3 each, then 6 more for both finalists
        wins = m["real_successes"]
        assert all(0 <= w <= 9 for w in wins)
        best = 0 if wins[0] >= wins[1] else 1
        assert m["kept"] == ("seed" if best == 0 else "GA rank 1")


@pytest.mark.realserver
def test_one_duel_session_plays_more_sets_than_a_server_takes_players(real_server_factory):
    """A server takes 11 players a team in its life: the phase's ~70 duel sets share one
    session (a session per set failed at the 11th, seen in a build)."""
    from agent.skills.dribble import DribbleSkill
    from offline.real.sides import SERVER_ARGS
    from offline.real_trials import DuelSession
    srv = real_server_factory(synch_mode=True, extra_args=list(SERVER_ARGS))
    skills = [DribbleSkill(plans.seed_plan()), DribbleSkill(plans.seed_plan())]
    duels = duel_starts(1, seed=5)
    with DuelSession(skills, srv.port, srv.coach_port, srv.host, "chaser") as session:
        for k in range(12):
            res = session.play({"a": skills[k % 2]}, duels)
            assert len(res["a"].outcome) == 1
        with pytest.raises(ValueError, match="not one of the session's skills"):
            session.play({"b": DribbleSkill(plans.seed_plan())}, duels)


def test_a_running_server_that_does_not_answer_is_a_clear_error():
    from agent.skills.dribble import DribbleSkill
    from offline.rcss.server import free_udp_ports
    port, coach = free_udp_ports(2)
    spec = f"127.0.0.1:{port}:{coach}"
    with pytest.raises(rr.RealPhaseError, match=f"no rcssserver answered at {spec}.*coach=true"):
        with rr.server_play(spec, "chaser")([DribbleSkill(SEED)]):
            pass
