"""offline.build_plans: the library build, its checkpoints and resume, the command line."""
from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import plans
from offline import build_plans as bp
from offline.config import ConfigError, build_config, load_config_file, parse_grid

PY = sys.executable
REPO = Path(__file__).resolve().parents[1]


def small_seed() -> plans.TrajectoryPlan:
    """A 12-node plan: fast cells."""
    xs, ys = np.meshgrid(np.linspace(-6, 3, 4), np.linspace(-3, 3, 3), indexing="ij")
    pos = np.stack([xs.ravel(), ys.ravel() + 0.5], axis=1)
    n = len(pos)
    return plans.TrajectoryPlan(pos, np.full(n, 0.9), np.linspace(-0.3, 0.3, n), np.zeros(n))


def small_settings(**kw) -> bp.BuildConfig:
    values = {"grid": "2x2", "generations": 30, "population_size": 10, "fitness": "paper", "seed": 4}
    values.update(kw)
    return build_config(values)


def run_build(tmp: Path, name: str = "lib.yaml", **kw) -> tuple[Path, str]:
    out = tmp / name
    log = io.StringIO()
    workers = kw.pop("workers", 1)
    executor = kw.pop("executor", None)
    bp.build(small_settings(**kw), out, workers=workers, executor=executor, stream=log,
             live=False, seed_plan=small_seed())
    return out, log.getvalue()


def test_build_writes_a_loadable_library_with_metadata_and_history(tmp_path):
    out, log = run_build(tmp_path)
    lib = plans.load_library(out)
    assert len(lib) == 4
    np.testing.assert_allclose(lib.obstacle_positions, [[-45, -28], [-45, 28], [45, -28], [45, 28]])
    np.testing.assert_array_equal(lib.node_positions, small_seed().positions)
    m = lib.metadata
    assert m["fitness"] == "paper" and m["seed"] == 4 and m["grid"] == [2, 2]
    assert m["ga"]["population_size"] == 10 and m["ga"]["generations"] == 30
    assert m["ga"]["selection"] == "roulette" and m["fitness_parameters"]["rho"] == 2.0
    assert m["version"] == bp.package_version()
    text = out.read_text()
    assert "time" not in text.lower() and "date" not in text.lower()
    # every cell improved on the seed
    for plan in lib.plans:
        assert plan.metadata["best_fitness"] > plan.metadata["seed_fitness"]
    rows = (tmp_path / "lib.history.csv").read_text().splitlines()
    assert rows[0] == "cell,generation,best,mean,worst"
    assert len(rows) == 1 + 4 * 31
    data = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    for c in range(4):
        d = data[data[:, 0] == c]
        np.testing.assert_array_equal(d[:, 1], np.arange(31))
        assert (np.diff(d[:, 2]) >= 0).all()
        assert d[-1, 2] == pytest.approx(lib.plans[c].metadata["best_fitness"])
    assert not bp.cells_dir(out).exists()            # checkpoints removed once written
    assert log.count(" done (") == 4


def test_same_seed_same_bytes_whatever_the_worker_count(tmp_path):
    a, _ = run_build(tmp_path / "a")
    b, _ = run_build(tmp_path / "b", workers=2)     # a process pool
    assert a.read_bytes() == b.read_bytes()
    ha, hb = (tmp_path / d / "lib.history.csv" for d in "ab")
    assert ha.read_bytes() == hb.read_bytes()
    c, _ = run_build(tmp_path / "c", seed=5)
    assert c.read_bytes() != a.read_bytes()


def test_cell_seeds_depend_on_seed_and_index_only():
    a = bp.cell_seeds(3, 7)
    b = bp.cell_seeds(3, 7)
    assert a[1] == b[1] and a[0].generate_state(4).tolist() == b[0].generate_state(4).tolist()
    assert bp.cell_seeds(3, 8)[1] != a[1] and bp.cell_seeds(4, 7)[1] != a[1]


def test_resume_keeps_finished_cells_and_rejects_other_parameters(tmp_path):
    ref, _ = run_build(tmp_path / "ref")
    out = tmp_path / "run" / "lib.yaml"
    settings = small_settings()
    # a build that stopped after two cells: write their checkpoints as the build would
    seed = small_seed()
    ident = bp.build_identity(settings, seed.positions, seed.values())
    folder = bp.cells_dir(out)
    bp.prepare_checkpoints(folder, ident, resume=False, log=lambda s: None)
    for i, o in enumerate(settings.obstacle_positions()[:2]):
        task = bp.CellTask(i, tuple(o), seed.positions, seed.values(), settings.ga, "paper",
                           settings.fitness, settings.seed)
        bp.write_checkpoint(folder, bp.run_cell(task), ident["fingerprint"])
    (folder / ".cell_0002.npz.x.tmp").write_bytes(b"half a file")   # a write cut short
    with pytest.raises(ConfigError, match="other parameters.*ga"):
        bp.build(small_settings(generations=31), out, resume=True, stream=io.StringIO(),
                 seed_plan=seed)
    log = io.StringIO()
    bp.build(settings, out, resume=True, stream=log, live=False, seed_plan=seed)
    assert "2 of 4 cells already done" in log.getvalue()
    assert log.getvalue().count(" done (") == 2      # only the two missing cells ran
    assert out.read_bytes() == ref.read_bytes()


def test_without_resume_old_checkpoints_are_discarded(tmp_path):
    out = tmp_path / "lib.yaml"
    folder = bp.cells_dir(out)
    folder.mkdir()
    (folder / "cell_0000.npz").write_bytes(b"stale")
    _, log = run_build(tmp_path)
    assert "discarding 1 checkpoint" in log


def test_progress_live_line_and_log_lines():
    s = io.StringIO()
    p = bp.Progress(total=3, already=1, generations=100, stream=s, live=True)
    p.generation(1, 50, 12.5)
    assert "cells 1/3" in s.getvalue() and "generation 50/100" in s.getvalue() and "ETA" in s.getvalue()
    r = bp.CellResult(1, np.zeros((2, 3)), 20.0, np.zeros((100, 3)), np.array([10.0, 9.0, 8.0]), 1.5)
    p.cell_done(r, (0.0, 14.0))
    assert "cell 1 done (2/3): obstacle (0, 14), best fitness 20" in s.getvalue()
    s2 = io.StringIO()
    q = bp.Progress(total=2, already=0, generations=10, stream=s2, live=False)
    q.generation(0, 5, 1.0)
    assert s2.getvalue() == ""                        # no live line in a log
    q.cell_done(r, (0.0, 14.0))
    assert s2.getvalue().count("\n") == 1 and "\r" not in s2.getvalue()


# ---------------------------------------------------------------- killed build, resumed

def cli(*args: str) -> list[str]:
    return [PY, "-m", "offline.build_plans", *args]


def test_a_killed_build_resumes_to_the_same_library(tmp_path):
    args = ["--grid", "4x1", "--generations", "400", "--population", "16", "--fitness", "paper",
            "--seed", "9", "--workers", "1"]
    out = tmp_path / "killed" / "lib.yaml"
    folder = bp.cells_dir(out)
    proc = subprocess.Popen(cli(*args, "--out", str(out)), cwd=REPO, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not list(folder.glob("cell_*.npz")):
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
    done = len(list(folder.glob("cell_*.npz")))
    assert 1 <= done < 4, f"the build was not interrupted mid-way ({done} cells done)"
    assert not out.exists()
    assert bp.main([*args, "--out", str(out), "--resume"]) == 0
    ref = tmp_path / "ref" / "lib.yaml"
    assert bp.main([*args, "--out", str(ref)]) == 0
    assert out.read_bytes() == ref.read_bytes()
    assert (out.parent / "lib.history.csv").read_bytes() == (ref.parent / "lib.history.csv").read_bytes()


# ---------------------------------------------------------------- Dask

def test_dask_local_cluster_gives_the_same_library(tmp_path):
    distributed = pytest.importorskip("distributed", reason="dask[distributed] is not installed "
                                      "(extra 'dask'): the Dask executor is not tested")
    ref, _ = run_build(tmp_path / "ref")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        out = tmp_path / "dask" / "lib.yaml"
        with distributed.Client(cluster.scheduler_address) as client:
            bp.build(small_settings(), out, executor=client.get_executor(), stream=io.StringIO(),
                     seed_plan=small_seed())
        assert out.read_bytes() == ref.read_bytes()
        # and through the command line
        out2 = tmp_path / "dask2" / "lib.yaml"
        argv = ["--grid", "2x1", "--generations", "5", "--population", "6", "--fitness", "paper",
                "--dask", cluster.scheduler_address, "--out", str(out2)]
        assert bp.main(argv) == 0
        ref2 = tmp_path / "ref2" / "lib.yaml"
        assert bp.main(argv[:-4] + ["--workers", "1", "--out", str(ref2)]) == 0
        assert out2.read_bytes() == ref2.read_bytes()


# ---------------------------------------------------------------- the command line's errors

def bad(tmp_path: Path, capsys, *argv: str) -> str:
    out = tmp_path / "never.yaml"
    with pytest.raises(SystemExit) as exc:
        bp.main([*argv, "--out", str(out)])
    assert exc.value.code == 2
    assert not out.exists() and not bp.cells_dir(out).exists()
    err = capsys.readouterr().err
    assert "usage:" in err and "Traceback" not in err
    return err


@pytest.mark.parametrize("argv, message", [
    (["--grid", "7by5"], "grid must look like NXxNY"),
    (["--grid", "0x3"], "at least 1 cell"),
    (["--generations", "many"], "invalid int value"),
    (["--generations", "-1"], "generations must be an integer >= 0"),
    (["--population", "1"], "population_size must be an integer >= 2"),
    (["--selection", "best"], "invalid choice"),
    (["--fitness", "fast"], "invalid choice"),
    (["--workers", "0"], "--workers must be at least 1"),
    (["--seed", "-3"], "seed must be an integer >= 0"),
    (["--config", "/nonexistent/ga.yaml"], "does not exist"),
    (["--bogus"], "unrecognized arguments"),
])
def test_bad_options_exit_2_before_any_work(tmp_path, capsys, argv, message):
    err = bad(tmp_path, capsys, *argv, "--fitness", "paper") if "--fitness" not in argv \
        else bad(tmp_path, capsys, *argv)
    assert message in err


@pytest.mark.parametrize("text, message", [
    ("population_size: 20\nmutaton_coefficient: 3\n",
     "unknown key 'mutaton_coefficient' (did you mean 'mutation_coefficient'?)"),
    ("generations: [1, 2\n", "not valid YAML at line"),
    ("- 1\n- 2\n", "must be a mapping"),
    ("crossover_probability: 2\n", "crossover_probability must be in [0, 1]"),
    ("rho: -1\n", "rho must be > 0"),
    ("x_range: [10, -10]\n", "x_range must be finite with low <= high"),
    ("selection: !!python/object:os.system ls\n", "not valid YAML"),
])
def test_bad_config_files_exit_2(tmp_path, capsys, text, message):
    cfg = tmp_path / "ga.yaml"
    cfg.write_text(text)
    err = bad(tmp_path, capsys, "--config", str(cfg), "--fitness", "paper")
    assert message in err


def test_config_file_values_and_flag_overrides(tmp_path):
    cfg = tmp_path / "ga.yaml"
    cfg.write_text("population_size: 20\ngenerations: 7\nselection: tournament\ngrid: [3, 2]\n"
                   "rho: 1.5\nx_range: [-30, 30]\nfitness: paper\ncrossover_weight_range: [0.9, 1.1]\n")
    values = load_config_file(cfg)
    values.update(generations=9)
    s = build_config(values)
    assert s.ga.population_size == 20 and s.ga.generations == 9 and s.ga.selection == "tournament"
    assert s.ga.crossover_weight_range == (0.9, 1.1)
    assert s.grid == (3, 2) and s.fitness.rho == 1.5 and s.fitness_kind == "paper"
    np.testing.assert_allclose(s.obstacle_positions()[:, 0], [-30, -30, 0, 0, 30, 30])
    assert parse_grid("7x5") == (7, 5) and parse_grid(" 1X1 ") == (1, 1)
    # the command line: flags over the file
    out = tmp_path / "lib.yaml"
    assert bp.main(["--config", str(cfg), "--generations", "3", "--grid", "1x2", "--workers", "1",
                    "--out", str(out)]) == 0
    m = plans.load_library(out).metadata
    assert m["ga"]["generations"] == 3 and m["ga"]["population_size"] == 20 and m["grid"] == [1, 2]


def test_mixed_without_the_simulator_is_a_clear_usage_error(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "offline.simulate", None)
    err = bad(tmp_path, capsys)                       # the default fitness is mixed
    assert "fitness 'mixed'" in err and "offline.simulate" in err and "--fitness paper" in err


def test_resume_with_other_parameters_exits_2(tmp_path, capsys):
    out = tmp_path / "lib.yaml"
    seed = plans.seed_plan()
    s = build_config({"grid": "2x2", "generations": 5, "fitness": "paper"})
    ident = bp.build_identity(s, seed.positions, seed.values())
    bp.prepare_checkpoints(bp.cells_dir(out), ident, resume=False, log=lambda m: None)
    with pytest.raises(SystemExit) as exc:
        bp.main(["--grid", "2x2", "--generations", "6", "--fitness", "paper", "--out", str(out),
                 "--resume"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "other parameters" in err and "Traceback" not in err
    assert not out.exists()


def test_command_line_error_has_no_traceback_in_a_real_process(tmp_path):
    r = subprocess.run(cli("--grid", "3", "--fitness", "paper", "--out", str(tmp_path / "x.yaml")),
                       cwd=REPO, capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert "grid must look like NXxNY" in r.stderr and "Traceback" not in r.stderr
    h = subprocess.run(cli("--help"), cwd=REPO, capture_output=True, text=True, timeout=60)
    assert h.returncode == 0
    for flag in ("--grid", "--generations", "--population", "--selection", "--fitness", "--seed",
                 "--workers", "--dask", "--config", "--out", "--resume"):
        assert flag in h.stdout
