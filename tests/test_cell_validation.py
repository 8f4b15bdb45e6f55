"""offline.evolve_cell's validation (the seed and the GA's best re-scored on other duels, the
best kept) and the build's defaults that go with it (heading variants, validation)."""
from __future__ import annotations

import argparse
import io

import numpy as np
import pytest

import plans
from offline import build_plans as bp
from offline import evolve_cell
from offline.config import ConfigError, build_config
from offline.fitness import FitnessConfig
from offline.ga import GAConfig, GAResult
from offline.real.rules import duel_starts
from offline.sim_duels import DuelRolloutFitness
from offline.simulate import TRAINING_STARTS_SEED, VALIDATION_STARTS_SEED


def task(**kw) -> evolve_cell.CellTask:
    seed = plans.seed_plan()
    values = dict(index=3, obstacle=(0.0, 0.0), nodes=seed.positions, seed_genome=seed.values(),
                  ga=GAConfig(population_size=4, generations=1), fitness_kind="rollout",
                  fitness=FitnessConfig(rollout={"defender": "chaser", "n_starts": 2, "noise": True}),
                  seed=0, validation_top=2, validation_duels=3)
    values.update(kw)
    return evolve_cell.CellTask(**values)


def ga_result(population: np.ndarray) -> GAResult:
    return GAResult(best_genome=population[0], best_fitness=1.0, history=np.zeros((0, 3)),
                    initial_stats=np.zeros(3), population=population,
                    fitness=np.zeros(len(population)), evaluations=len(population))


def marked_population(t: evolve_cell.CellTask, k: int = 4) -> np.ndarray:
    """k genomes told apart by their first node's accel (0.1, 0.2, ...)."""
    pop = np.repeat(np.asarray(t.seed_genome, float)[None], k, axis=0)
    pop[:, 0, 0] = 0.1 * np.arange(1, k + 1)
    return pop


def test_validation_keeps_the_best_candidate_and_the_seed_unless_beaten():
    t = task()
    pop = marked_population(t)
    seen = []

    def by_accel(scores):
        def f(g):
            seen.append(g.copy())
            return np.asarray(scores, float)
        return f

    genome, scores, chosen = evolve_cell.validate(t, ga_result(pop), by_accel([0.5, 0.4, 0.9]))
    assert len(seen[0]) == 3                                    # the seed and the GA's 2 best
    np.testing.assert_array_equal(seen[0][0], t.seed_genome)
    np.testing.assert_array_equal(seen[0][1:], pop[:2])
    assert chosen == 2 and genome[0, 0] == pytest.approx(0.2)
    np.testing.assert_array_equal(scores, [0.5, 0.4, 0.9])
    # a tie with the seed keeps the seed; a GA plan below it too
    for s in ([0.5, 0.5, 0.5], [0.6, 0.5, 0.1]):
        genome, _, chosen = evolve_cell.validate(t, ga_result(pop), by_accel(s))
        assert chosen == 0 and np.array_equal(genome, t.seed_genome)
    with pytest.raises(ValueError, match="cell 3: the validation fitness returned"):
        evolve_cell.validate(t, ga_result(pop), by_accel([0.1, float("nan"), 0.2]))


def test_the_validation_duels_are_not_the_training_duels():
    t = task(validation_duels=5)
    duels = evolve_cell.validation_fitness(t).fn          # the rollout alone, checked
    assert isinstance(duels, DuelRolloutFitness)
    want = duel_starts(5, seed=VALIDATION_STARTS_SEED).starts
    np.testing.assert_array_equal(duels.starts.self_pos, want.self_pos)
    train = duel_starts(5, seed=TRAINING_STARTS_SEED).starts
    assert not np.array_equal(duels.starts.self_pos, train.self_pos)
    _, rollout_seed = evolve_cell.cell_seeds(t.seed, t.index)
    assert duels.seed == evolve_cell.validation_seed(t.seed, t.index) != rollout_seed
    assert evolve_cell.validation_seed(0, 4) != evolve_cell.validation_seed(0, 3)


def test_a_validated_cell_runs_and_checkpoints_its_choice(tmp_path):
    t = task()
    r = evolve_cell.run_cell(t)
    assert r.validation.shape == (3,) and 0 <= r.chosen <= 2
    assert r.chosen == int(np.argmax(r.validation))
    assert np.isfinite(r.seed_fitness)
    folder = tmp_path / "cells"
    folder.mkdir()
    bp.write_checkpoint(folder, r, "fp")
    back = bp.read_checkpoints(folder, "fp", 4, len(t.nodes), 1, lambda m: None)[3]
    np.testing.assert_array_equal(back.validation, r.validation)
    assert back.chosen == r.chosen and back.seed_fitness == r.seed_fitness
    np.testing.assert_array_equal(back.genome, r.genome)
    assert r.candidates.shape == (3, len(t.nodes), 3)            # the seed and the GA's 2 best
    np.testing.assert_array_equal(r.candidates[0], t.seed_genome)
    np.testing.assert_array_equal(r.candidates[r.chosen], r.genome)
    np.testing.assert_array_equal(back.candidates, r.candidates)  # for --real-server on resume
    meta = bp.cell_metadata(r)
    assert meta["validation_score"] == pytest.approx(r.validation[r.chosen])
    assert meta["seed_validation_score"] == pytest.approx(r.validation[0])
    assert meta["kept"] == ("seed" if r.chosen == 0 else f"GA rank {r.chosen}")
    plain = evolve_cell.run_cell(task(validation_top=0, fitness_kind="paper"))
    assert plain.validation is None and plain.chosen == -1
    assert "kept" not in bp.cell_metadata(plain)
    bp.write_checkpoint(folder, plain, "fp")
    back = bp.read_checkpoints(folder, "fp", 4, len(t.nodes), 1, lambda m: None)[3]
    assert back.validation is None and back.candidates is None


def args(**kw) -> argparse.Namespace:
    values = dict(config=None, grid=None, generations=None, population=None, selection=None,
                  fitness=None, seed=None)
    values.update(kw)
    return argparse.Namespace(**values)


def test_the_build_defaults_add_heading_variants_and_validation_to_rollout_builds():
    s = bp.settings_from_args(args())
    assert s.ga.seed_rotations == tuple(bp.BUILD_SEED_ROTATIONS)
    assert s.ga.straight_headings == tuple(bp.BUILD_STRAIGHT_HEADINGS)
    assert (s.validation_top, s.validation_duels) == (bp.BUILD_VALIDATION_TOP, bp.BUILD_VALIDATION_DUELS)
    assert s.to_dict()["validation_top"] == bp.BUILD_VALIDATION_TOP
    paper = bp.settings_from_args(args(fitness="paper"))
    assert paper.ga.seed_rotations == () and paper.ga.straight_headings == ()
    assert paper.validation_top == 0
    # fixed rollout starts: heading variants, no validation (it would re-use the training starts)
    fixed = build_config(bp.with_build_defaults({"rollout": {"starts": "paper"}}))
    assert fixed.validation_top == 0 and fixed.ga.seed_rotations


def test_a_population_too_small_for_the_heading_variants_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exc:
        bp.main(["--population", "6", "--grid", "1x1"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "13 heading variants, more than population_size 6" in err and "Traceback" not in err


@pytest.mark.parametrize("values, message", [
    ({"fitness": "paper", "validation_top": 2}, "validation_top needs a rollout fitness"),
    ({"rollout": {"starts": "paper"}, "validation_top": 2}, "validation_top needs drawn starts"),
    ({"validation_top": -1}, "validation_top must be an integer >= 0"),
    ({"validation_top": 1.5}, "validation_top must be an integer >= 0"),
    ({"validation_duels": 0}, "validation_duels must be an integer >= 1"),
    ({"validation_duels": True}, "validation_duels must be an integer >= 1"),
])
def test_bad_validation_settings_are_clear_errors(values, message):
    with pytest.raises(ConfigError, match=message):
        build_config(values)


def test_a_small_validated_build_writes_the_choice_in_the_library(tmp_path):
    seed = plans.seed_plan()
    settings = build_config({"grid": "1x1", "generations": 1, "population_size": 4, "fitness": "rollout",
                             "rollout": {"defender": "chaser", "n_starts": 2, "noise": True},
                             "straight_headings": [30.0], "validation_top": 2, "validation_duels": 2})
    out = tmp_path / "lib.yaml"
    log = io.StringIO()
    lib = bp.build(settings, out, stream=log, live=False, seed_plan=seed)
    meta = plans.load_library(out).plans[0].metadata
    assert meta["kept"] in ("seed", "GA rank 1", "GA rank 2")
    assert "validation" in log.getvalue() and "kept" in log.getvalue()
    assert lib.metadata["validation_top"] == 2 and lib.metadata["ga"]["straight_headings"] == [30.0]


# ---------------------------------------------------------------- duels spread over the cell

def test_spread_obstacles_cover_the_cell_within_the_duel_range():
    from offline.real.rules import DUEL_X_RANGE, DUEL_Y_RANGE
    from offline.sim_duels import spread_obstacles
    pos = spread_obstacles((0.0, 0.0), 400, (7.5, 7.0), seed=5)
    assert pos.shape == (400, 2)
    assert np.abs(pos[:, 0]).max() <= 7.5 and np.abs(pos[:, 1]).max() <= 7.0
    assert np.abs(pos[:, 0]).max() > 7.0 and np.abs(pos[:, 1]).max() > 6.5      # all of it
    np.testing.assert_array_equal(pos, spread_obstacles((0.0, 0.0), 400, (7.5, 7.0), seed=5))
    np.testing.assert_allclose(spread_obstacles((10.0, 0.0), 400, (7.5, 7.0), seed=5) - (10.0, 0.0), pos,
                               atol=1e-12)               # the same offsets for every cell
    edge = spread_obstacles((45.0, -28.0), 400, (7.5, 7.0), seed=5)       # a cell beyond the range
    assert edge[:, 0].max() == DUEL_X_RANGE[1] and edge[:, 1].min() == DUEL_Y_RANGE[0]
    assert (edge[:, 0] >= 37.5).all() and (edge[:, 1] <= -21.0).all()


def test_the_rollout_duels_spread_only_when_asked():
    from offline.simulate import make_rollout_fitness
    seed = plans.seed_plan()
    kw = dict(seed=1, defender="chaser", n_starts=6, noise=True)
    at = make_rollout_fitness(seed.positions, (0.0, 0.0), **kw)
    np.testing.assert_array_equal(at.duels.obstacles, np.zeros((6, 2)))
    for none in (None, 0, [0, 0]):
        f = make_rollout_fitness(seed.positions, (0.0, 0.0), obstacle_spread=none, **kw)
        np.testing.assert_array_equal(f.duels.obstacles, np.zeros((6, 2)))
    f = make_rollout_fitness(seed.positions, (0.0, 0.0), obstacle_spread=[7.5, 7.0], **kw)
    assert (np.abs(f.duels.obstacles) > 0).all() and (np.abs(f.duels.obstacles[:, 0]) <= 7.5).all()
    np.testing.assert_array_equal(f.starts.self_pos, at.starts.self_pos)   # the same starts
    with pytest.raises(ValueError, match="obstacle_spread must be one or two numbers >= 0"):
        make_rollout_fitness(seed.positions, (0.0, 0.0), obstacle_spread=[-1, 2], **kw)


def test_the_rollout_duels_start_where_asked():
    """rollout start_distance / start_lateral: the training duels' starts drawn over that range
    (the dribbler's plan-frame x is minus the distance); unset: the held-out set's 6-10 m, 1 m,
    the same draws as before the options existed."""
    from offline.simulate import make_rollout_fitness
    seed = plans.seed_plan()
    kw = dict(seed=1, defender="chaser", n_starts=200, noise=True)
    held = make_rollout_fitness(seed.positions, (0.0, 0.0), **kw)
    np.testing.assert_array_equal(held.starts.self_pos,
                                  duel_starts(200, seed=TRAINING_STARTS_SEED).starts.self_pos)
    assert (-held.starts.self_pos[:, 0] >= 6.0).all() and (-held.starts.self_pos[:, 0] <= 10.0).all()
    wide = make_rollout_fitness(seed.positions, (0.0, 0.0), start_distance=[2, 14],
                                start_lateral=4, **kw)
    d, lat = -wide.starts.self_pos[:, 0], wide.starts.self_pos[:, 1]
    assert d.min() >= 2.0 and d.max() <= 14.0 and d.min() < 4.0 and d.max() > 12.0
    assert np.abs(lat).max() <= 4.0 and np.abs(lat).max() > 3.0
    with pytest.raises(ValueError, match="duel start distance must be 0 < low <= high"):
        duel_starts(5, distance=(4.0, 2.0))


@pytest.mark.parametrize("rollout, message", [
    ({"defender": "chaser", "start_distance": [0, 4]}, "start_distance must be above 0 m"),
    ({"defender": "chaser", "start_distance": [5, 3]}, "low <= high"),
    ({"defender": "chaser", "start_distance": "near"}, "start_distance must be two numbers"),
    ({"defender": "chaser", "start_lateral": -1}, "start_lateral must be a number >= 0"),
    ({"start_distance": [2, 14]}, "need duels"),
])
def test_a_bad_start_range_is_a_config_error(rollout, message):
    with pytest.raises(ConfigError, match=message):
        build_config({"rollout": rollout})


def test_the_build_spreads_each_cells_duels_over_half_a_grid_step():
    s = bp.settings_from_args(args())
    assert s.fitness.rollout["obstacle_spread"] == "cell"
    assert s.cell_spread() == (7.5, 7.0)                    # 7x5 over [-45, 45] x [-28, 28]
    assert s.cell_fitness().rollout["obstacle_spread"] == [7.5, 7.0]
    assert bp.settings_from_args(args(grid="1x3")).cell_spread() == (0.0, 14.0)
    plain = build_config({"rollout": {"defender": "chaser"}})
    assert plain.cell_fitness() is plain.fitness
    with pytest.raises(ConfigError, match="obstacle_spread must be one or two numbers.*'cell'"):
        build_config({"rollout": {"defender": "chaser", "obstacle_spread": "wide"}})


def test_a_defender_list_splits_the_duels_and_averages_the_fitnesses():
    """rollout defender [chaser, player]: n_starts split between them (the k-th from
    starts_seed + k), the fitness their duel-weighted mean, exactly."""
    from offline.simulate import make_rollout_fitness
    seed = plans.seed_plan()
    g = np.stack([seed.values(), seed.values() * [0.5, 1.0, 1.0]])
    common = dict(noise=True, obstacle_spread=(7.5, 7.0))
    both = make_rollout_fitness(seed.positions, (15.0, 0.0), 3, defender=["chaser", "player"],
                                n_starts=5, starts_seed=40, **common)(g)
    chaser = make_rollout_fitness(seed.positions, (15.0, 0.0), 3, defender="chaser",
                                  n_starts=3, starts_seed=40, **common)(g)
    player = make_rollout_fitness(seed.positions, (15.0, 0.0), 3, defender="player",
                                  n_starts=2, starts_seed=41, **common)(g)
    np.testing.assert_allclose(both, 0.6 * chaser + 0.4 * player, rtol=1e-12)
    for bad in ([], ["chaser", "chaser"], ["chaser", "goalie"]):
        with pytest.raises(ValueError, match="defender"):
            make_rollout_fitness(seed.positions, (15.0, 0.0), 3, defender=bad, n_starts=4)
    with pytest.raises(ValueError, match="fewer than the 2 defenders"):
        make_rollout_fitness(seed.positions, (15.0, 0.0), 3, defender=["chaser", "player"],
                             n_starts=1)


def test_a_build_can_evolve_against_both_fitted_defenders():
    s = build_config(bp.with_build_defaults({"rollout": {"defender": ["chaser", "player"],
                                                          "n_starts": 4, "noise": True,
                                                          "obstacle_spread": "cell"}}))
    assert s.cell_fitness().rollout["defender"] == ["chaser", "player"]
    assert s.validation_top == bp.BUILD_VALIDATION_TOP      # drawn starts: validated
    # the defaults are copied, not shared with the build that took them
    d = bp.with_build_defaults({})
    d["rollout"]["n_starts"] = 1
    assert bp.BUILD_ROLLOUT["n_starts"] == 24


@pytest.mark.parametrize("defender", ["goalie", [], ["chaser", "chaser"], ["chaser", "goalie"]])
def test_an_unknown_rollout_defender_is_refused_before_any_cell_runs(defender):
    with pytest.raises(ConfigError, match="rollout defender must be one of chaser, player"):
        build_config({"rollout": {"defender": defender}})
