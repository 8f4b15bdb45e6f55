"""``python -m offline.report``: every figure written from a tiny library, history handling,
errors (bad library, bad history, no matplotlib) and the data behind the figures."""
from __future__ import annotations

import sys

import numpy as np
import pytest

import plans
from plans import PlanLibrary

from agent.skills.dribble import DribbleParams, DribbleSkill
from agent.skills.duel import DuelParams

from offline import report
from offline.report import (FIGURES, MATPLOTLIB_HINT, ReportError, default_obstacle, fig2_starts,
                            history_path_for, read_history, simulate_dribbles)

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
CELLS = [(-20.0, -10.0), (-20.0, 10.0), (0.0, 0.0), (20.0, -10.0), (20.0, 10.0)]
FAST = ["--starts", "3", "--cycles", "30"]


def _needs_matplotlib():
    pytest.importorskip("matplotlib", reason="offline.report needs matplotlib (the 'plot' extra)")


def tiny_library() -> PlanLibrary:
    """Five cells: the seed plan with perturbed values (in range), one cell at the centre."""
    seed = plans.seed_plan()
    rng = np.random.default_rng(5)
    cells = []
    for _ in CELLS:
        n = len(seed)
        cells.append(seed.with_values(np.clip(seed.accel - rng.uniform(0, 0.4, n), 0, 1),
                                      np.clip(seed.body_dir + rng.normal(0, 0.3, n), -1.5, 1.5),
                                      np.clip(seed.ball_dir + rng.normal(0, 0.3, n), -1.5, 1.5)))
    return PlanLibrary(CELLS, cells, {"source": "test_report"})


def write_history(path, cells=5, generations=6) -> None:
    rows = ["cell,generation,best,mean,worst"]
    for c in range(cells):
        for g in range(generations):
            best = 0.3 + 0.05 * g + 0.01 * c
            rows.append(f"{c},{g},{best},{best - 0.1},{best - 0.2}")
    path.write_text("\n".join(rows) + "\n")


@pytest.fixture
def library_file(tmp_path):
    path = tmp_path / "lib.yaml"
    plans.save_library(tiny_library(), path)
    return path


def _assert_png(path):
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE, f"{path.name} is not a PNG"
    assert len(data) > 5000, f"{path.name} is only {len(data)} bytes"


def test_report_writes_every_figure(library_file, tmp_path, capsys):
    _needs_matplotlib()
    write_history(tmp_path / "lib.history.csv")
    out = tmp_path / "figs"
    assert report.main([str(library_file), "--out", str(out)] + FAST) == 0
    printed = capsys.readouterr().out.split()
    for name in FIGURES:
        _assert_png(out / f"{name}.png")
        svg = (out / f"{name}.svg").read_text()
        assert svg.startswith("<?xml") and "<svg" in svg and len(svg) > 5000
        assert str(out / f"{name}.png") in printed and str(out / f"{name}.svg") in printed
    assert len(printed) == 2 * len(FIGURES)


def test_missing_history_skips_only_the_fitness_figure(library_file, tmp_path, capsys):
    _needs_matplotlib()
    out = tmp_path / "figs"
    assert report.main([str(library_file), "--out", str(out)] + FAST) == 0
    err = capsys.readouterr().err
    assert "lib.history.csv" in err and "fitness.png skipped" in err
    assert not (out / "fitness.png").exists()
    for name in FIGURES:
        if name != "fitness":
            _assert_png(out / f"{name}.png")


@pytest.mark.parametrize("content", [None, "format: 1\nkind: library\ncells: []\n", "a: [1,\n"])
def test_bad_library_file_exits_1_naming_it(tmp_path, capsys, content):
    _needs_matplotlib()
    path = tmp_path / "broken.yaml"
    if content is not None:
        path.write_text(content)
    assert report.main([str(path), "--out", str(tmp_path / "figs")]) == 1
    err = capsys.readouterr().err
    assert str(path) in err and "error" in err and "Traceback" not in err
    assert not (tmp_path / "figs").exists()


def test_bad_history_exits_1_naming_file_and_line(library_file, tmp_path, capsys):
    _needs_matplotlib()
    bad = tmp_path / "h.csv"
    bad.write_text("cell,generation,best,mean,worst\n0,0,0.1,0.1,0.1\n0,1,x,0.2,0.1\n")
    out = str(tmp_path / "f")
    assert report.main([str(library_file), "--out", out, "--history", str(bad)]) == 1
    err = capsys.readouterr().err
    assert f"{bad}: line 3" in err
    assert report.main([str(library_file), "--out", str(tmp_path / "f"),
                        "--history", str(tmp_path / "none.csv")]) == 1
    assert "none.csv: no such file" in capsys.readouterr().err


def test_without_matplotlib_prints_the_hint_and_exits_1(library_file, tmp_path, capsys,
                                                        monkeypatch):
    for mod in ("matplotlib", "matplotlib.figure", "matplotlib.backends.backend_agg"):
        monkeypatch.setitem(sys.modules, mod, None)       # makes "import matplotlib" fail
    assert report.main([str(library_file), "--out", str(tmp_path / "figs")]) == 1
    captured = capsys.readouterr()
    assert MATPLOTLIB_HINT in captured.err and "Traceback" not in captured.err
    assert not (tmp_path / "figs").exists()


def test_read_history_averages_over_cells_with_min_max(tmp_path):
    path = tmp_path / "h.csv"
    path.write_text("cell,generation,best,mean,worst\n"
                    "0,0,1.0,0.5,0.0\n0,1,2.0,1.0,0.5\n"
                    "3,0,3.0,1.5,1.0\n3,1,4.0,2.0,1.5\n"
                    "7,0,5.0,2.5,2.0\n")                    # cell 7 stopped after generation 0
    h = read_history(path)
    assert list(h.cells) == [0, 3, 7] and list(h.generations) == [0, 1]
    s = h.summary()
    mean, lo, hi = s["best"]
    assert mean == pytest.approx([3.0, 3.0]) and list(lo) == [1.0, 2.0] and list(hi) == [5.0, 4.0]
    assert s["worst"][0] == pytest.approx([1.0, 1.0])
    assert s["mean"][2] == pytest.approx([2.5, 2.0])


HEADER = "cell,generation,best,mean,worst\n"


@pytest.mark.parametrize("text, where", [("cell,gen,best\n", "line 1: header"),
                                         (HEADER, "no data rows"),
                                         (HEADER + "0,0,1,2\n", "line 2: expected 5"),
                                         (HEADER + "-1,0,1,2,3\n", "line 2: cell and generation"),
                                         (HEADER + "0,0,1,2,3\n0,zero,1,2,3\n", "line 3")])
def test_read_history_rejects_bad_csv(tmp_path, text, where):
    path = tmp_path / "h.csv"
    path.write_text(text)
    with pytest.raises(ReportError, match=where) as exc:
        read_history(path)
    assert str(path) in str(exc.value)


def test_history_path_follows_the_build(tmp_path):
    lib = tiny_library()
    assert history_path_for(tmp_path / "lib.yaml", lib) == tmp_path / "lib.history.csv"
    named = PlanLibrary(lib.obstacle_positions, lib.plans, {"history": "other.history.csv"})
    assert history_path_for(tmp_path / "lib.yaml", named) == tmp_path / "other.history.csv"


def test_default_obstacle_is_the_cell_nearest_the_centre():
    assert list(default_obstacle(tiny_library())) == [0.0, 0.0]
    lib = PlanLibrary([(-45, -28), (30, 5), (45, 28)], [plans.seed_plan()] * 3)
    assert list(default_obstacle(lib)) == [30.0, 5.0]


def test_simulated_dribbles_are_in_the_plan_frame():
    starts = fig2_starts(3, speed=0.4, behind=12.0)
    # the plan executor alone (the duel's first dash would hide the start speed checked below)
    skill = DribbleSkill(plans.seed_plan(), DribbleParams(duel=DuelParams(enabled=False)))
    d = simulate_dribbles(skill, (10.0, 15.0), starts, 20, "seed")
    # the dribbler starts 12 m before the obstacle at its offsets, the defender at the origin
    assert d.self_pos[0] == pytest.approx(np.array([[-12.0, -4.0], [-12.0, 0.0], [-12.0, 4.0]]))
    assert d.defender[0] == pytest.approx(np.zeros((3, 2)), abs=1e-9)
    mid, speed = d.speeds()
    assert len(speed) == int(d.cycles.sum())
    assert np.all(speed >= 0) and speed.max() < 15.0           # m/s; player_speed_max is 10.5 m/s
    assert speed[:3] == pytest.approx(np.full(3, 4.0), rel=0.3)  # starts at 4 m/s


def test_write_report_rejects_an_obstacle_off_the_pitch(tmp_path):
    _needs_matplotlib()
    with pytest.raises(ReportError, match="not on the pitch"):
        report.write_report(tiny_library(), tmp_path, obstacle=(60.0, 0.0))


def test_plan_figure_draws_two_arrows_per_node_and_equal_aspect():
    _needs_matplotlib()
    from matplotlib.quiver import Quiver
    plan = tiny_library().plans[0]
    fig = report.plan_figure(plan, "t")
    ax = fig.axes[0]
    quivers = [c for c in ax.collections if isinstance(c, Quiver)]
    assert [q.N for q in quivers] == [len(plan), len(plan)]
    body, ball = quivers
    assert np.arctan2(body.V, body.U) == pytest.approx(plan.body_dir)
    ball_abs = plan.body_dir + plan.ball_dir
    assert np.arctan2(ball.V, ball.U) == pytest.approx(np.angle(np.exp(1j * ball_abs)))
    assert ax.get_aspect() == 1.0 and len(fig.axes) == 2          # plot + colourbar


def test_fitness_figure_plots_the_cell_average(tmp_path):
    _needs_matplotlib()
    write_history(tmp_path / "h.csv", cells=3, generations=4)
    h = read_history(tmp_path / "h.csv")
    ax = report.fitness_figure(h).axes[0]
    lines = {ln.get_label().split()[0]: ln for ln in ax.get_lines()}
    assert lines["best"].get_ydata() == pytest.approx(0.3 + 0.05 * np.arange(4) + 0.01)
    assert lines["worst"].get_ydata() == pytest.approx(0.1 + 0.05 * np.arange(4) + 0.01)
    assert "averaged over 3 cells" in ax.get_title()
