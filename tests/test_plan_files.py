"""Plan and library files: YAML round trip, atomic writes, error messages, the CLI."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import plans
from plans import PlanError, PlanLibrary
from plans.__main__ import main as cli

SEED = Path(plans.data_path("seed.yaml"))


def test_seed_plan_shape_and_design():
    p = plans.seed_plan()
    assert 30 <= len(p) <= 80
    assert np.abs(p.positions).max() <= 12.0
    assert p.positions[:, 0].min() <= -10 and p.positions[:, 0].max() > 0   # approach and pass-by
    # straight when far: the far nodes head within 15 deg of +x
    far = p.positions[:, 0] <= -12
    assert np.degrees(np.abs(p.body_dir[far])).max() < 15
    # swerve when near: a node 2.5 m in front of the obstacle turns left strongly
    near = int(np.argmin(np.hypot(p.positions[:, 0] + 2.5, p.positions[:, 1])))
    assert np.degrees(p.body_dir[near]) > 20
    # ball on the side away from the obstacle: obstacle to the right of the body, ball to the left
    assert p.ball_dir[near] > 0
    assert "designed" in SEED.read_text().splitlines()[0] or "hand-designed" in SEED.read_text()


def test_plan_round_trip_is_exact(tmp_path):
    p = plans.seed_plan()
    out = tmp_path / "p.yaml"
    plans.save_plan(p, out)
    q = plans.load_plan(out)
    assert q.equals(p)
    out2 = tmp_path / "p2.yaml"
    plans.save_plan(q, out2)
    assert out.read_bytes() == out2.read_bytes()


def test_library_round_trip_is_exact_and_deterministic(tmp_path):
    base = plans.seed_plan()
    rng = np.random.default_rng(0)
    cells = [[-20.0, -10.0], [20.0, -10.0], [0.0, 15.0]]
    ps = [base.with_values(np.round(rng.uniform(0, 1, len(base)), 6), base.body_dir, base.ball_dir,
                           metadata={"fitness": 1.5 + i}) for i in range(3)]
    lib = PlanLibrary(cells, ps, {"seed": 3, "ga": {"population": 50}})
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    plans.save_library(lib, a)
    plans.save_library(lib, b)
    assert a.read_bytes() == b.read_bytes()
    lib2 = plans.load_library(a)
    assert len(lib2) == 3 and lib2.metadata == {"seed": 3, "ga": {"population": 50}}
    np.testing.assert_array_equal(lib2.obstacle_positions, lib.obstacle_positions)
    for x, y in zip(lib.plans, lib2.plans):
        np.testing.assert_array_equal(x.accel, y.accel)
        np.testing.assert_allclose(x.body_dir, y.body_dir, atol=1e-6)
    assert lib2[1].metadata == {"fitness": 2.5}
    c = tmp_path / "c.yaml"
    plans.save_library(lib2, c)
    assert c.read_bytes() == a.read_bytes()
    assert "timestamp" not in a.read_text() and "date" not in a.read_text()


def test_write_is_atomic_no_partial_file(tmp_path, monkeypatch):
    out = tmp_path / "p.yaml"
    plans.save_plan(plans.seed_plan(), out)
    before = out.read_bytes()

    def boom(*a, **k):
        raise RuntimeError("disk on fire")
    monkeypatch.setattr(plans.io.os, "replace", boom)
    with pytest.raises(RuntimeError):
        plans.save_plan(plans.seed_plan().with_values(np.zeros(69), np.zeros(69), np.zeros(69)), out)
    assert out.read_bytes() == before
    assert [f.name for f in tmp_path.iterdir()] == ["p.yaml"]


def _doc():
    return yaml.safe_load(SEED.read_text())


def _write(tmp_path, doc, name="bad.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


@pytest.mark.parametrize("mutate,needle", [
    (lambda d: d["nodes"][12].__setitem__("ball_dir", 120), "nodes[12].ball_dir: 120 deg is outside [-90, 90] deg"),
    (lambda d: d["nodes"][3].__setitem__("accel", "fast"), "nodes[3].accel: must be a number, got 'fast'"),
    (lambda d: d["nodes"][5].__setitem__("speed", 1), "nodes[5].speed: unknown key"),
    (lambda d: d["nodes"][7].pop("body_dir"), "nodes[7].body_dir: missing"),
    (lambda d: d.__setitem__("colour", "red"), "colour: unknown key"),
    (lambda d: d.__setitem__("format", 9), "format: unsupported version 9"),
    (lambda d: d.__setitem__("kind", "library"), "nodes: unknown key (allowed: cells"),
    (lambda d: d.__setitem__("kind", "plot"), "kind: must be 'plan' or 'library', got 'plot'"),
    (lambda d: d.pop("format"), "format: missing"),
    (lambda d: d["nodes"][9].update(x=d["nodes"][2]["x"], y=d["nodes"][2]["y"]), "nodes[9].x: position"),
    (lambda d: d.__setitem__("nodes", d["nodes"][:2]), "nodes: a plan needs at least 3 nodes"),
    (lambda d: d["nodes"].__setitem__(4, [1, 2]), "nodes[4]: must be a mapping"),
])
def test_malformed_plan_file_messages(tmp_path, mutate, needle):
    doc = _doc()
    mutate(doc)
    path = _write(tmp_path, doc)
    with pytest.raises(PlanError) as e:
        plans.load(path)
    assert str(path) in str(e.value)
    assert needle in str(e.value)


def test_not_yaml_and_missing_file(tmp_path):
    p = tmp_path / "x.yaml"
    p.write_text("nodes: [1, 2\n  bad: : :")
    with pytest.raises(PlanError, match="not valid YAML at line"):
        plans.load_plan(p)
    with pytest.raises(PlanError, match="no such file"):
        plans.load_plan(tmp_path / "nope.yaml")
    p.write_text("!!python/object:os.system {}\n")
    with pytest.raises(PlanError, match="not valid YAML"):
        plans.load_plan(p)


def test_library_file_errors(tmp_path):
    lib = PlanLibrary([[0, 0], [10, 0]], [plans.seed_plan()] * 2)
    good = tmp_path / "lib.yaml"
    plans.save_library(lib, good)
    doc = yaml.safe_load(good.read_text())
    doc["cells"][1]["nodes"][4]["x"] = 99.0
    with pytest.raises(PlanError, match=r"cells\[1\]\.nodes\[4\]: node positions differ"):
        plans.load(_write(tmp_path, doc))
    doc = yaml.safe_load(good.read_text())
    doc["cells"][1]["obstacle"] = [1, "a"]
    with pytest.raises(PlanError, match=r"cells\[1\]\.obstacle: must be \[x, y\]"):
        plans.load(_write(tmp_path, doc))
    doc = yaml.safe_load(good.read_text())
    doc["cells"][0]["nodes"][2]["body_dir"] = -91
    with pytest.raises(PlanError, match=r"cells\[0\]\.nodes\[2\]\.body_dir: -91 deg is outside"):
        plans.load(_write(tmp_path, doc))


def test_cli_check_exit_codes_and_show(tmp_path, capsys):
    assert cli(["check", str(SEED)]) == 0
    assert "ok (plan of 69 nodes)" in capsys.readouterr().out
    doc = _doc()
    doc["nodes"][0]["accel"] = 2
    bad = _write(tmp_path, doc)
    assert cli(["check", str(bad)]) == 1
    err = capsys.readouterr().err
    assert "nodes[0].accel: 2 is outside [0, 1]" in err and "Traceback" not in err
    assert cli(["show"]) == 0
    out = capsys.readouterr().out
    assert "nodes: 69" in out and "hull:" in out and "body_dir:" in out


def test_cli_as_a_process(tmp_path):
    r = subprocess.run([sys.executable, "-m", "plans", "check", str(tmp_path / "none.yaml")],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "no such file" in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "plans", "show"], capture_output=True, text=True)
    assert r.returncode == 0 and "kind: plan" in r.stdout
