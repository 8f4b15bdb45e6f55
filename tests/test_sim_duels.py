"""The simulator's duel mode (offline.sim_duels), the simulated chaser (offline.sim_defender)
and the fitting code (offline.fit_defender) on a small recorded sample of real duels."""
import math
from pathlib import Path

import numpy as np
import pytest

from agent.commands import Dash, Turn
from agent.defenders.chaser import ChaserParams, ChaserState, decide
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS
from agent.physics import KIND_DASH, KIND_TURN, BallState
from agent.skills.dribble import DribbleParams, DribbleSkill
from agent.skills.duel import DuelParams
from offline import fit_defender as fd
from offline.duel_traces import COL, COLUMNS, load_traces, save_traces
from offline.real.rules import DuelConfig, Duels, Frame, judge_duel
from offline.sim_defender import chaser_go, view_ages
from offline.sim_duels import duel_arrays, judge_arrays, simulate_duels
from offline.simulate import LOST, LOST_KICK, LOST_OUT, SUCCESS, RolloutConfig, StartStates, start_arrays

SAMPLE = Path(__file__).parent / "data" / "duel_traces_sample.npz"
SP, PT = DEFAULT_SERVER_PARAMS, DEFAULT_PLAYER_TYPE


def _one_duel(obstacle, self_pos, ball_offset):
    return Duels(np.array([obstacle], float),
                 StartStates(np.array([self_pos], float), np.zeros(1), np.array([ball_offset], float)))


def test_chaser_go_is_the_chasers_decision():
    rng = np.random.default_rng(3)
    B = 400
    pos = rng.uniform(-20, 20, (B, 2))
    vel = rng.uniform(-0.5, 0.5, (B, 2))
    body = rng.uniform(-math.pi, math.pi, B)
    bp, bv = pos + rng.uniform(-10, 10, (B, 2)), rng.uniform(-2, 2, (B, 2))
    kind, a1, a2 = chaser_go(pos, vel, body, BallState(bp, bv), turn_threshold=ChaserParams().turn_threshold,
                             horizon=ChaserParams().horizon)
    checked = 0
    for i in range(B):
        c = decide(ChaserState(tuple(pos[i]), tuple(vel[i]), body[i], tuple(bp[i]), tuple(bv[i]), math.pi))
        if isinstance(c, Dash):
            assert kind[i] == KIND_DASH and a1[i] == pytest.approx(c.power) and a2[i] == pytest.approx(c.direction)
        elif isinstance(c, Turn):
            assert kind[i] == KIND_TURN and a1[i] == pytest.approx(c.moment)
        else:
            continue        # kick / tackle: decided elsewhere
        checked += 1
    assert checked > B // 2


def test_judge_arrays_is_judge_duel():
    rng = np.random.default_rng(5)
    n = 3000
    ball = rng.uniform([-56, -37], [56, 37], (n, 2))
    me = ball + rng.uniform(-3, 3, (n, 2))
    de = ball + rng.uniform(-3, 3, (n, 2))
    d0 = ball + rng.uniform(-9, 3, (n, 2))
    th = rng.uniform(-math.pi, math.pi, n)
    axis = np.stack([np.cos(th), np.sin(th)], 1)
    out, kick, won = judge_arrays(ball, me, de, d0, axis)
    assert out.any() and kick.any() and won.any()
    for i in range(n):
        v = judge_duel(Frame(ball[i], me[i], de[i], False), d0[i], axis[i])
        want = None if v is None else v
        got = (LOST, LOST_OUT) if out[i] else (LOST, LOST_KICK) if kick[i] else (SUCCESS, 0) if won[i] else None
        assert got == want, i


def test_duel_arrays_place_as_the_real_trials():
    from offline.real.rules import duel_starts
    d = duel_starts(10)
    pos, vel, body, ball, axis, to_me = duel_arrays(d)
    for i in range(10):
        one = StartStates(d.starts.self_pos[i:i + 1], d.starts.speed[i:i + 1], d.starts.ball_offset[i:i + 1])
        p, v, b, bl = start_arrays(one, d.obstacles[i])
        assert np.allclose(pos[i], p[0]) and np.allclose(ball[i], bl[0]) and body[i] == pytest.approx(b[0])
        assert np.allclose(axis[i], [math.cos(b[0]), math.sin(b[0])])
        rel = p[0] - d.obstacles[i]
        assert to_me[i] == pytest.approx(math.atan2(rel[1], rel[0]))


def test_view_ages():
    assert view_ages(5, 0, 1) == 0
    assert [int(view_ages(t, 1, 2)) for t in range(4)] == [1, 2, 1, 2]


def test_a_chaser_tackle_touches_pushes_and_freezes():
    # the ball 1.3 m in front of the chaser (p = 0.92 >= 0.5), outside its kickable area: it
    # tackles in the first cycle; without noise a tackle of p >= 0.5 succeeds
    duels = _one_duel((0.0, 0.0), (-1.6, 0.0), (0.3, 0.0))
    no_counter = DribbleSkill(params=DribbleParams(duel=DuelParams(counter=False)))
    sim = simulate_duels(no_counter, duels, RolloutConfig.chaser(), record=True)
    assert sim.result.touched[0]
    tk = sim.frames[0, :sim.length[0], COL["dtackle"]]
    assert tk[0] == 0 and tk[1] == 1
    n_on = int(np.argmin(tk[1:])) if (tk[1:] == 0).any() else len(tk) - 1
    assert n_on >= min(SP.tackle_cycles, sim.length[0] - 1) - 1 or sim.length[0] - 1 <= SP.tackle_cycles
    # the ball was pushed: faster than any dribble kick from the feet
    v1 = np.hypot(*sim.frames[0, 1, [COL["bvx"], COL["bvy"]]])
    assert v1 > 0.8
    # the tackle counter's kick in that cycle takes most of the push off
    countered = simulate_duels(DribbleSkill(), duels, RolloutConfig.chaser(), record=True)
    assert countered.result.touched[0] and countered.frames[0, 1, COL["akick"]] == 1
    assert np.hypot(*countered.frames[0, 1, [COL["bvx"], COL["bvy"]]]) < 0.5 * v1


def test_strict_needs_no_touch_and_rules_end_duels():
    from offline.real.rules import duel_starts
    d = duel_starts(24)
    sim = simulate_duels(DribbleSkill(), d, RolloutConfig.chaser(), seed=3, record=True)
    r = sim.result
    assert set(np.unique(r.outcome)) <= {1, 2, 3}
    assert not (r.strict & r.touched).any()
    for i in range(len(d)):
        f = sim.frames[i, sim.length[i] - 1]
        b, a, de = f[[0, 1]], f[[COL["ax"], COL["ay"]]], f[[COL["dx"], COL["dy"]]]
        th = duel_arrays(Duels(d.obstacles[i:i + 1], StartStates(d.starts.self_pos[i:i + 1],
                                                                 d.starts.speed[i:i + 1],
                                                                 d.starts.ball_offset[i:i + 1])))[4][0]
        v = judge_duel(Frame(b, a, de, False), d.obstacles[i], th)
        if r.outcome[i] == 3:
            assert v is None and r.cycles[i] == DuelConfig().cycles
        else:
            assert v == ((SUCCESS, 0) if r.outcome[i] == SUCCESS else (LOST, int(r.cause[i])))


def test_no_noise_is_deterministic():
    from offline.real.rules import duel_starts
    d = duel_starts(6)
    a = simulate_duels(DribbleSkill(), d, RolloutConfig.player()).result
    b = simulate_duels(DribbleSkill(), d, RolloutConfig.player()).result
    assert (a.outcome == b.outcome).all() and (a.cycles == b.cycles).all()


# ------------------------------------------------------------------ the fitting code

def test_sample_loads_and_round_trips(tmp_path):
    tr = load_traces(SAMPLE)
    assert len(tr) == 6 and tr.frames.shape[2] == len(COLUMNS)
    assert tr.meta["defender"] == "chaser"
    p = save_traces(tmp_path / "x.npz", tr)
    again = load_traces(p)
    assert np.array_equal(again.length, tr.length)
    assert np.allclose(again.frames, tr.frames, equal_nan=True)
    assert (again.result.outcome == tr.result.outcome).all()


def test_the_real_chaser_follows_its_rule_at_age_zero():
    tr = load_traces(SAMPLE)
    m = fd.command_match(tr, RolloutConfig.chaser(), ages=(0, 2))
    assert m[0]["kind_agree"] > 0.95
    assert m[0]["dash_dir_err_median_deg"] < 6.0
    assert m[0]["kind_agree"] >= m[2]["kind_agree"]


def test_profile_and_compare_on_the_sample():
    tr = load_traces(SAMPLE)
    prof = fd.defender_profile(tr.frames, tr.length)
    assert prof["duels"] == 6 and prof["tackles_per_duel"] > 0
    assert 0.5 <= prof["tackle_p_min"] <= 1.0          # the chaser tackles at p >= 0.5
    assert 0.0 <= fd.start_miss_of(tr) <= 1.0
    sims = fd.simulate_set({"lib": DribbleSkill()}, fd.duels_of(tr), RolloutConfig.chaser(), seeds=(1,),
                           record=True)
    rows = fd.outcome_rows({"lib": {"r1": tr, "r2": tr}}, sims)
    assert rows[0]["ceil_agree"] == 1.0 and rows[0]["n"] == 6
    assert 0.0 <= rows[0]["agree"] <= 1.0
    table = fd.outcome_table(rows)
    assert "| lib | 6 |" in table
    sprof = fd.defender_profile(sims["lib"][0].frames, sims["lib"][0].length)
    assert set(sprof) == set(prof)
    assert fd.fit_score(rows) >= 0.0


def test_kappa():
    a = np.array([1, 1, 0, 0], bool)
    assert fd.kappa(a, a) == pytest.approx(1.0)
    assert fd.kappa(a, ~a) == pytest.approx(-1.0)


def test_plan_tables_batch_equals_single_and_the_duel_fitness():
    import plans
    from offline.simulate import genome_tables
    from offline.sim_duels import DuelRolloutFitness
    seed = plans.seed_plan()
    g = np.stack([seed.accel, seed.body_dir, seed.ball_dir], -1)
    g2 = g.copy()
    g2[:, 1] = np.clip(g2[:, 1] + 0.3, -np.pi / 2, np.pi / 2)
    ob = (10.0, 5.0)
    fit = DuelRolloutFitness(seed.positions, ob, config=RolloutConfig.chaser())
    d = fit.duels
    skill = DribbleSkill(plans.PlanLibrary([ob], [seed]))
    both = simulate_duels(skill, d, RolloutConfig.chaser(), tables=genome_tables(np.stack([g, g2]))).result
    one = simulate_duels(skill, d, RolloutConfig.chaser(), tables=genome_tables(g2[None])).result
    lib = simulate_duels(skill, d, RolloutConfig.chaser()).result
    n = len(d)
    np.testing.assert_array_equal(both.outcome[n:], one.outcome)
    np.testing.assert_array_equal(both.cycles[n:], one.cycles)
    np.testing.assert_array_equal(both.outcome[:n], lib.outcome)     # the seed's own table
    scores = fit(np.stack([g, g2]))
    assert scores.shape == (2,) and np.isfinite(scores).all() and (scores >= 0).all()


def test_make_rollout_fitness_plays_duels_when_asked():
    import plans
    from offline.simulate import make_rollout_fitness
    from offline.sim_duels import DuelRolloutFitness
    seed = plans.seed_plan()
    fit = make_rollout_fitness(seed.positions, (0.0, 0.0), seed=3, defender="player", n_starts=4, noise=True)
    assert isinstance(fit, DuelRolloutFitness) and len(fit.duels) == 4 and fit.seed == 3
    assert fit.config.tackle_needs_owner
    with pytest.raises(ValueError):
        make_rollout_fitness(seed.positions, (0.0, 0.0), defender="helios")


def test_fit_defender_command_on_the_sample(tmp_path, capsys):
    import shutil
    shutil.copy(SAMPLE, tmp_path / "lib-chaser-r1.npz")
    assert fd.main(["--data", str(tmp_path), "--duels", "3", "--seeds", "1", "--controllers", "lib",
                    "--profile", "--match"]) == 0
    out = capsys.readouterr().out
    assert "| lib | 3 |" in out and "tackles_per_duel" in out and "age 0" in out
    assert fd.main(["--data", str(tmp_path), "--defender", "player", "--controllers", "lib"]) == 1


def test_the_presets_run_in_the_builds_simulator():
    from offline.simulate import Simulator, held_out_starts
    for cfg in (RolloutConfig.chaser(), RolloutConfig.player()):
        a = Simulator(config=cfg).run((0.0, 0.0), held_out_starts(6), seed=2)
        b = Simulator(config=cfg).run((0.0, 0.0), held_out_starts(6), seed=2)
        np.testing.assert_array_equal(a.outcome, b.outcome)
        np.testing.assert_array_equal(a.progress, b.progress)
