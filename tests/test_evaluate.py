"""Evaluation statistics on synthetic cases with known answers, and the command."""
from __future__ import annotations

import numpy as np
import pytest

from offline.evaluate import main, markdown, summarise, to_csv
from offline.simulate import LOST, LOST_KICK, LOST_TACKLE, SUCCESS, TIMEOUT, RolloutResult
from offline.stats import mean_interval, wilson_interval


def test_wilson_interval_known_values():
    assert wilson_interval(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    lo, hi = wilson_interval(0, 10)
    assert lo == 0.0 and hi == pytest.approx(0.2775, abs=1e-4)
    assert wilson_interval(10, 10)[1] == pytest.approx(1.0)
    lo, hi = wilson_interval(30, 100, confidence=0.99)
    assert lo < 0.3 < hi and hi - lo > wilson_interval(30, 100)[1] - wilson_interval(30, 100)[0]


def test_mean_interval_known_values():
    m, lo, hi = mean_interval([1, 2, 3, 4, 5])
    assert m == 3.0
    assert (lo, hi) == pytest.approx((3 - 1.9632, 3 + 1.9632), abs=1e-3)
    assert np.isnan(mean_interval([])[0])


def test_summarise_counts_outcomes_and_causes():
    r = RolloutResult(np.array([SUCCESS, SUCCESS, LOST, LOST, LOST, TIMEOUT]),
                      np.array([0, 0, LOST_KICK, LOST_TACKLE, LOST_TACKLE, 0]),
                      np.array([20, 30, 5, 6, 7, 80]), np.zeros(6), np.zeros(6))
    row = summarise("x", [r, r])
    assert row.trials == 12 and row.successes == 4
    assert row.success_rate == pytest.approx(1 / 3)
    assert row.cycles_mean == pytest.approx(25.0)
    assert row.causes == {"defender kick": 2, "defender tackle": 4, "ball out": 0, "timeout": 2}
    md = markdown([row])
    assert "| x | 12 | 33.3% (" in md
    assert to_csv([row]).splitlines()[1].startswith("x,12,4,0.3333")


pytest_plugins = ["realserver"]


def test_evaluate_command_writes_table(tmp_path, capsys):
    assert main(["--starts", "2", "--out", str(tmp_path), "--no-real"]) == 0
    text = (tmp_path / "results.md").read_text()
    for name in ("seed plan", "evolved library", "straight (no plan)"):
        assert name in text
    assert (tmp_path / "results.csv").read_text().count("\n") == 4


def test_evaluate_bad_library_is_a_clear_error(tmp_path, capsys):
    bad = tmp_path / "lib.yaml"
    bad.write_text("format: 1\nkind: library\ncells: []\n")
    assert main(["--library", str(bad)]) == 1
    assert "cells: must be a non-empty list" in capsys.readouterr().err


@pytest.mark.realserver
def test_evaluate_starts_its_own_server_for_the_duels(loopback_shim, tmp_path, capsys):
    """Without --real-server the duels run on an rcssserver the command starts (and stops),
    each table with the success rate by start distance beside it."""
    assert main(["--starts", "1", "--real-starts", "2", "--defender", "chaser",
                 "--out", str(tmp_path)]) == 0
    text = (tmp_path / "real_results_chaser.md").read_text()
    for name in ("seed plan", "evolved library", "straight (no plan)"):
        assert f"| {name} | chaser | 2 |" in text
    out = capsys.readouterr().out
    assert "real rcssserver duels against the chaser (held-out duel set" in out
    by = (tmp_path / "real_by_distance_chaser.md").read_text()
    assert by.startswith("| controller | 6-8 m (") and "| evolved library |" in by


def test_distance_table_counts_each_duel_once_in_its_bin():
    from offline.duel_tables import distance_bins, distance_markdown
    from offline.real.rules import DuelResult
    assert distance_bins((2.0, 14.0)) == [(2, 4), (4, 6), (6, 8), (8, 10), (10, 12), (12, 14)]
    assert distance_bins((6.0, 10.0)) == [(6, 8), (8, 10)]
    assert distance_bins((6.0, 7.0)) == [(6, 7)] and distance_bins((5.0, 5.0)) == [(5, 5)]
    assert distance_bins((2.0, 7.0)) == [(2, 4), (4, 6), (6, 7)]
    d = np.array([2.0, 3.9, 4.0, 5.5, 6.0])            # 6.0: the last bin's upper edge
    res = DuelResult(np.array([SUCCESS, LOST, SUCCESS, SUCCESS, LOST]), np.zeros(5, int),
                     np.full(5, 30), np.zeros(5), np.zeros(5, bool))
    md = distance_markdown({"lib": res}, d, [(2.0, 4.0), (4.0, 6.0)])
    head, _, row = md.splitlines()
    assert head == "| controller | 2-4 m (2) | 4-6 m (3) |"
    assert row.startswith("| lib | 50.0% (") and "| 66.7% (" in row
    assert distance_markdown({"lib": res}, d, [(10.0, 12.0)]).splitlines()[2] == "| lib | - |"


def test_evaluate_draws_the_duels_from_the_start_range_asked(monkeypatch, capsys):
    """--start-distance / --start-lateral reach the duel set of the simulated (and real)
    tables; a range that cannot be drawn is refused with exit 2, naming the options."""
    from offline import evaluate
    from offline.real import rules
    seen = []
    real_draw = rules.duel_starts

    def spy(n, *a, **kw):
        seen.append((kw.get("distance"), kw.get("lateral")))
        return real_draw(n, *a, **kw)
    monkeypatch.setattr(rules, "duel_starts", spy)
    assert main(["--starts", "1", "--real-starts", "4", "--no-real",
                 "--start-distance", "2", "14", "--start-lateral", "4"]) == 0
    assert seen and all(s == ([2.0, 14.0], 4.0) for s in seen)
    assert "start distance 2-14 m, up to 4 m aside" in capsys.readouterr().out
    for bad in (["--start-distance", "5", "3"], ["--start-distance", "0", "3"],
                ["--start-lateral", "-1"]):
        with pytest.raises(SystemExit) as exc:
            main(["--no-real"] + bad)
        assert exc.value.code == 2
        assert "--start-distance must be 0 < LOW <= HIGH" in capsys.readouterr().err
    assert evaluate.HELD_OUT_DISTANCE == (6.0, 10.0)


def test_simulated_duel_tables_pool_several_noise_seeds():
    """Each controller's simulated duels are played SIM_REPEATS times with seeds seed, seed+1,
    ...: the trials add up, and so do the successes of the single passes."""
    from agent.skills.dribble import DribbleSkill
    from offline.evaluate import simulate_duel_rows
    from offline.real.rules import DuelResult, duel_starts
    from offline.sim_duels import simulate_duels
    from offline.simulate import RolloutConfig
    skill = DribbleSkill()
    rows = simulate_duel_rows({"lib": skill}, 12, "chaser", seed=5, repeats=3)
    assert rows[0].trials == 36 and rows[0].defender == "chaser (simulated)"
    singles = [simulate_duels(skill, duel_starts(12), RolloutConfig.chaser(), seed=5 + k).result
               for k in range(3)]
    assert rows[0].successes == sum(int((r.outcome == 1).sum()) for r in singles)
    both = DuelResult.concat(singles[:2])
    assert len(both.outcome) == 24 and both.strict.sum() == sum(r.strict.sum() for r in singles[:2])


def test_exact_state_needs_the_server_started_here(capsys):
    for extra in (["--no-real"], ["--real-server", "127.0.0.1:6000:6001"]):
        with pytest.raises(SystemExit) as exc:
            main(["--exact-state", *extra])
        assert exc.value.code == 2
        assert "--exact-state needs the server this command starts" in capsys.readouterr().err


def test_simulated_exact_state_gives_the_dribbler_the_exact_defender():
    """``exact_state``: the fitted preset with obstacle_noise 0 (the rest unchanged)."""
    from agent.skills.dribble import DribbleSkill
    from offline.evaluate import simulate_duel_rows
    from offline.real.rules import duel_starts
    from offline.sim_duels import simulate_duels
    from offline.simulate import RolloutConfig
    skill = DribbleSkill()
    for defender, preset in (("chaser", RolloutConfig.chaser), ("player", RolloutConfig.player)):
        assert preset().obstacle_noise > 0
        rows = simulate_duel_rows({"lib": skill}, 30, defender, seed=3, repeats=1,
                                  exact_state=True)
        exact = simulate_duels(skill, duel_starts(30), preset(obstacle_noise=0.0), seed=3).result
        assert rows[0].successes == int((exact.outcome == 1).sum())
