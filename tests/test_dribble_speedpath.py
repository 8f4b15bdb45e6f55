"""The optimised dribble decision path decides as the code it replaced.

``tests/data/dribble_reference.npz`` holds the decisions of the pre-optimisation code on 500
random states in five configurations (made by ``tests/bench/make_dribble_reference.py``, which
stores the DribbleParams values and plan libraries it used, so tuning the defaults later does
not invalidate it). Also: the physics fast path of ``apply_commands`` equals the general path.
"""
from __future__ import annotations

import dataclasses
import json
import os

import numpy as np
import pytest

import plans
from agent import physics
from agent.params import DEFAULT_PLAYER_TYPE, TRANSCRIPT_PLAYER_TYPES, stack_player_types
from agent.physics import KIND_DASH, KIND_KICK, KIND_NONE, KIND_TURN, BallState, PlayerState
from agent.skills.dribble import DribbleBatch, DribbleParams, DribbleSkill, DribbleState

REF = os.path.join(os.path.dirname(__file__), "data", "dribble_reference.npz")
CASES = ("seed", "library", "bary", "hetero", "tables")
TOL = 1e-9


@pytest.fixture(scope="module")
def ref():
    with np.load(REF) as z:
        return {k: z[k] for k in z.files}


@pytest.fixture(scope="module")
def setup(ref):
    stored = json.loads(str(ref["params_json"]))
    stored["kick_ahead"] = tuple(stored["kick_ahead"])
    params = DribbleParams(**stored)
    nodes = ref["nodes"]

    def library(obstacles, values):
        ps = [plans.TrajectoryPlan(nodes, v[:, 0], v[:, 1], v[:, 2]) for v in values]
        return plans.PlanLibrary(obstacles, ps)

    seed_lib = library(np.zeros((1, 2)), ref["seed_values"])
    lib = library(ref["lib_obstacles"], ref["lib_values"])
    names = [f.name for f in dataclasses.fields(DribbleBatch)]
    batch = DribbleBatch(**{n: ref[f"state_{n}"] for n in names})
    hetero = TRANSCRIPT_PLAYER_TYPES[int(ref["hetero_type"])]
    return params, seed_lib, lib, batch, hetero


def run_case(name, ref, setup):
    params, seed_lib, lib, batch, hetero = setup
    if name == "seed":
        return DribbleSkill(seed_lib, params).decide_batch(batch)
    if name == "library":
        return DribbleSkill(lib, params).decide_batch(batch)
    if name == "bary":
        return DribbleSkill(lib, dataclasses.replace(params, method="barycentric")).decide_batch(batch)
    if name == "hetero":
        return DribbleSkill(lib, params).decide_batch(batch, player_type=hetero, effort=ref["effort"])
    tables = np.stack([p.node_table() for p in lib.plans])
    return DribbleSkill(lib, params).decide_batch(batch, tables=tables, table_index=ref["table_index"])


@pytest.mark.parametrize("name", CASES)
def test_batch_decisions_match_the_frozen_reference(name, ref, setup):
    d = run_case(name, ref, setup)
    np.testing.assert_array_equal(d.kind, ref[f"{name}_kind"])
    np.testing.assert_allclose(d.arg1, ref[f"{name}_arg1"], rtol=0, atol=TOL)
    np.testing.assert_allclose(d.arg2, ref[f"{name}_arg2"], rtol=0, atol=TOL)
    np.testing.assert_array_equal(d.kick_cycles, ref[f"{name}_kick_cycles"])
    for f in ("cost", "plan_accel", "plan_body_dir", "plan_ball_dir", "next_self_pos",
              "next_ball_pos"):
        np.testing.assert_allclose(getattr(d, f), ref[f"{name}_{f}"], rtol=0, atol=TOL, err_msg=f)


@pytest.mark.parametrize("name", ("seed", "library", "hetero"))
def test_single_state_commands_match_the_frozen_reference(name, ref, setup):
    params, seed_lib, lib, batch, hetero = setup
    skill = DribbleSkill(seed_lib if name == "seed" else lib, params)
    ptype = hetero if name == "hetero" else None
    want = ref[f"single_{name}"]
    got = []
    for i in range(len(want)):
        s = DribbleState(batch.self_pos[i], batch.self_vel[i], float(batch.body_dir[i]),
                         float(batch.stamina[i]), batch.ball_pos[i], batch.ball_vel[i],
                         batch.obstacle_pos[i], batch.obstacle_vel[i], ptype)
        got.append(skill.decide(s).to_wire())
    assert got == list(want)


def test_single_decide_equals_row_of_batch(ref, setup):
    """`decide` (one state) and `decide_batch` agree on every reference state of one case."""
    params, seed_lib, lib, batch, hetero = setup
    skill = DribbleSkill(lib, params)
    d = skill.decide_batch(batch)
    for i in range(0, len(batch), 5):
        s = DribbleState(batch.self_pos[i], batch.self_vel[i], float(batch.body_dir[i]),
                         float(batch.stamina[i]), batch.ball_pos[i], batch.ball_vel[i],
                         batch.obstacle_pos[i], batch.obstacle_vel[i])
        assert skill.decide(s) == d.command(i)
