"""The optimised dribble decision path decides as the code it replaced.

``tests/data/dribble_reference.npz`` holds the decisions of the pre-optimisation code on 500
random states in five configurations (made by ``tests/bench/make_dribble_reference.py``, which
stores the DribbleParams values and plan libraries it used, so tuning the defaults later does
not invalidate it). And every fast path equals the code it stands for, bit for bit: the
single-point interpolation (`PlanLibrary.query_one`, one-point `Triangulation.weights`)
against the array code, the
noiseless fast path of `physics.apply_commands` against its general path, chunked
`decide_batch` against one evaluation of the whole batch.
"""
from __future__ import annotations

import dataclasses
import json
import math
import os

import numpy as np
import pytest

import plans
from agent import physics
from agent.params import TRANSCRIPT_PLAYER_TYPES
from agent.physics import BallState, PlayerState
from agent.skills.dribble import _CHUNK, DribbleBatch, DribbleParams, DribbleSkill, DribbleState
from agent.skills.duel import DuelParams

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
    stored.setdefault("straight_kicks", True)       # the layout the reference was made with
    # the reference is the plan executor's alone, made before the duel executor existed
    stored.setdefault("duel", DuelParams(enabled=False))
    params = DribbleParams(**stored)
    nodes = ref["nodes"]

    def library(obstacles, values):
        ps = [plans.TrajectoryPlan(nodes, v[:, 0], v[:, 1], v[:, 2]) for v in values]
        return plans.PlanLibrary(obstacles, ps)

    seed_lib = library(np.zeros((1, 2)), ref["seed_values"])
    lib = library(ref["lib_obstacles"], ref["lib_values"])
    names = [f.name for f in dataclasses.fields(DribbleBatch) if f"state_{f.name}" in ref]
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
        bary = dataclasses.replace(params, method="barycentric")
        return DribbleSkill(lib, bary).decide_batch(batch)
    skill = DribbleSkill(lib, params)
    if name == "hetero":
        return skill.decide_batch(batch, player_type=hetero, effort=ref["effort"])
    tables = np.stack([p.node_table() for p in lib.plans])
    return skill.decide_batch(batch, tables=tables, table_index=ref["table_index"])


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


# ----------------------------------------------------------------- the fast paths, bit for bit

def random_dribble_states(n, rng, types=()):
    """Varied single states: ball at the feet, away, on the player; zeros; random types."""
    out = []
    for t in range(n):
        me = rng.uniform([-52, -34], [52, 34]) * rng.choice([0.0, 1.0], p=[0.1, 0.9])
        ball = me + rng.uniform(-1.5, 1.5, 2) * rng.choice([0.0, 0.1, 0.5, 1.0, 2.0])
        ob = me + rng.uniform([-3, -8], [12, 8]) * rng.choice([0.0, 0.2, 1.0], p=[0.05, 0.2, 0.75])
        out.append(DribbleState(
            me, rng.uniform(-0.6, 0.8, 2) * rng.choice([0.0, 1.0], p=[0.1, 0.9]),
            float(rng.uniform(-np.pi, np.pi) * rng.choice([0.0, 0.1, 1.0])),
            float(rng.choice([8000.0, 1500.0, 0.0, rng.uniform(0, 8000)])), ball,
            rng.uniform(-2, 2, 2) * rng.choice([0.0, 0.3, 1.0]), ob,
            rng.uniform(-0.4, 0.4, 2) * rng.choice([0.0, 1.0]),
            types[t % len(types)] if types and t % 3 == 0 else None))
    return out


def _numpy_math_is_libm() -> bool:
    """Whether numpy's float64 cos, sin, arctan2 and fmod give libm's (Python math's) values.
    The fast paths are bit-identical to the array code where they do (e.g. x86-64 without
    AVX-512); where numpy uses its own SIMD routines (AVX-512 SVML) they differ in the last
    bit, and the comparisons below allow 1e-12."""
    x = np.random.default_rng(0).uniform(-10, 10, 4096)
    y = x[::-1].copy()
    return (np.array_equal(np.cos(x), [math.cos(v) for v in x])
            and np.array_equal(np.sin(x), [math.sin(v) for v in x])
            and np.array_equal(np.arctan2(y, x), [math.atan2(b, a) for a, b in zip(x, y)])
            and np.array_equal(np.fmod(x, 2 * np.pi), [math.fmod(v, 2 * np.pi) for v in x]))


EXACT_MATH = _numpy_math_is_libm()


def bitwise_equal(a, b) -> bool:
    """Equal bit for bit (within 1e-12 where numpy's math is not libm's, see above)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return False
    if EXACT_MATH:
        return np.array_equal(a, b, equal_nan=True)
    return np.allclose(a, b, rtol=1e-12, atol=1e-12, equal_nan=True)


def test_decide_batch_in_chunks_equals_one_evaluation(setup):
    """decide_batch works in chunks of states; the decisions are those of evaluating the whole
    batch at once (the control test's reach uses the whole batch's mean effort)."""
    params, _, lib, _, _ = setup
    skill = DribbleSkill(lib, params)
    rng = np.random.default_rng(9)
    states = random_dribble_states(2 * _CHUNK + 300, rng)
    batch = DribbleBatch.of(states)
    effort = rng.uniform(0.6, 1.0, len(states))
    d = skill.decide_batch(batch, effort=effort)
    ev = skill._evaluate(batch, None, None, skill.player_type, effort)
    best = ev.cost.argmin(axis=0)
    cols = np.arange(len(states))
    np.testing.assert_array_equal(d.kind, ev.constants.kind[best])
    assert bitwise_equal(d.arg1, ev.arg1[best, cols]) and bitwise_equal(d.arg2, ev.arg2[best, cols])
    assert bitwise_equal(d.cost, ev.cost[best, cols])
    npx, npy, _, _, nbx, nby, _, _ = ev.next_state
    assert bitwise_equal(d.next_self_pos, np.stack([npx, npy], -1)[best, cols])
    assert bitwise_equal(d.next_ball_pos, np.stack([nbx, nby], -1)[best, cols])
    np.testing.assert_array_equal(d.kick_cycles, ev.constants.ahead[best])


def random_physics_batch(rng, B, C, pshape_full=False):
    pos = rng.uniform(-50, 50, (B, 1, 2))
    ball = pos + rng.uniform(-1.5, 1.5, (B, 1, 2)) * rng.choice([0.0, 0.05, 0.3, 1.0], (B, 1, 1))
    shape = (B, C) if pshape_full else (B, 1)
    if pshape_full:
        pos = np.broadcast_to(pos, shape + (2,)).copy()
    player = PlayerState(pos, rng.uniform(-1.2, 1.2, shape + (2,)), rng.uniform(-4, 4, shape),
                         rng.choice([0.0, 10.0, 2400.0, 8000.0], shape),
                         rng.uniform(0.5, 1.0, shape), rng.uniform(0.4, 1.0, shape),
                         rng.choice([0.0, 20.0, 130600.0], shape))
    return player, BallState(ball, rng.uniform(-3, 3, (B, 1, 2)))


@pytest.mark.parametrize("layout", ["sorted", "mixed", "player_full", "single_kind",
                                    "candidates_first"])
def test_apply_commands_noiseless_fast_path_equals_general_path(layout):
    """One kind row for all states (the fast path) == the same kinds as a full (B, C) array
    (the general, gathering path), bit for bit, collisions included. "candidates_first", the
    skill's layout (kinds (C, 1), states (1, B)), is compared with the transposed (B, C) fast
    path: the general path loses turns and dash stamina in that layout (its body and stamina
    copies of a batch broadcast along axis 0 are not C-ordered, so the flat writes miss)."""
    seeds = {"sorted": 1, "mixed": 2, "player_full": 3, "single_kind": 4, "candidates_first": 5}
    rng = np.random.default_rng(seeds[layout])
    collided = 0
    for trial in range(40):
        B, C = int(rng.integers(1, 30)), int(rng.integers(2, 16))
        pt = TRANSCRIPT_PLAYER_TYPES[trial % 18]
        player, ball = random_physics_batch(rng, B, C, layout == "player_full")
        row = rng.integers(0, 4, C)
        if layout == "sorted":
            row = np.sort(row)
        if layout == "single_kind":
            row = np.full(C, trial % 4)
        a1 = rng.uniform(-150, 150, (B, C)) * rng.choice([0.0, 1e-6, 1.0], (B, C))
        a2 = rng.uniform(-4, 4, (B, C))
        sp = physics.DEFAULT_SERVER_PARAMS
        if layout == "candidates_first":     # transposed: (C, B) commands, (1, B) states
            fast = physics.apply_commands(player[:, 0][None], ball[:, 0][None], row[:, None],
                                          a1.T.copy(), a2.T.copy(), sp, pt)
            fast = (PlayerState(*(np.swapaxes(getattr(fast[0], f), 0, 1)
                                  for f in ("pos", "vel", "body", "stamina", "effort",
                                            "recovery", "capacity"))),
                    BallState(np.swapaxes(fast[1].pos, 0, 1), np.swapaxes(fast[1].vel, 0, 1)))
            general = physics.apply_commands(player, ball, row, a1, a2, sp, pt)
        else:
            fast = physics.apply_commands(player, ball, row, a1, a2, sp, pt)
            general = physics.apply_commands(player, ball, np.broadcast_to(row, (B, C)).copy(),
                                             a1, a2, sp, pt)
        for f in ("pos", "vel", "body", "stamina", "effort", "recovery", "capacity"):
            assert bitwise_equal(getattr(fast[0], f), getattr(general[0], f)), f
        assert bitwise_equal(fast[1].pos, general[1].pos)
        assert bitwise_equal(fast[1].vel, general[1].vel)
        gap = np.hypot(*np.moveaxis(fast[1].pos - fast[0].pos, -1, 0))
        collided += np.count_nonzero(gap < pt.player_size + 0.085 + 1e-6)
    assert collided > 0                                  # ball-player collisions were resolved


@pytest.mark.parametrize("method", ["idw", "barycentric"])
def test_single_point_weights_and_query_equal_the_batch(method, setup):
    """`Triangulation.weights` / `PlanLibrary.query` for one point (plain-float path) == the
    batch path row by row, bit for bit: inside, at vertices, on edges, outside the hull."""
    params, seed_lib, lib, _, _ = setup
    rng = np.random.default_rng(12)
    nodes = seed_lib.node_positions
    for L in (seed_lib, lib):
        pts = np.concatenate([rng.uniform(-25, 25, (400, 2)), nodes, (nodes[:-1] + nodes[1:]) / 2])
        obs = rng.uniform(-60, 60, (len(pts), 2))
        obs[:20] = L.obstacle_positions[np.arange(20) % len(L)]
        for tri, q in ((L.node_triangulation, pts), (L.cell_triangulation, obs)):
            bi, bw = tri.weights(q, method)
            for k in range(len(q)):
                si, sw = tri.weights(q[k:k + 1], method)
                assert bitwise_equal(si[0], bi[k]) and bitwise_equal(sw[0], bw[k]), k
                assert not EXACT_MATH or np.array_equal(np.signbit(sw[0]), np.signbit(bw[k]))
        batch = L.query(obs, pts, method)
        for k in range(len(pts)):
            one = L.query_one(*obs[k], *pts[k], method)
            assert bitwise_equal(one, [batch.accel[k], batch.body_dir[k], batch.ball_dir[k]]), k


# ------------------------------------------------- one logic: floats (decide) = arrays (batch)

def float_evaluations(skill, states):
    """For each state the float path serves: (state, player type, candidate arg1, arg2, and
    the costs without and with pruning) from `decide`'s own functions."""
    from agent.skills.dribble import _candidates
    from agent.xp import FLOATS
    for st in states:
        pt = st.player_type or skill.player_type
        tc = skill._constants(pt)
        s = skill._situation_one(st, pt, tc)
        if s is None:
            continue
        a1, a2 = _candidates(FLOATS, s, tc, skill.params, skill.server, pt)
        yield (st, pt, a1, a2, skill._evaluate_one(s, a1, a2, tc, pt, prune=False),
               skill._evaluate_one(s, a1, a2, tc, pt, prune=True))


@pytest.mark.parametrize("straight", [True, False])
def test_float_costs_equal_the_batch_costs_for_every_candidate(straight, setup):
    """`decide` runs the batch's functions on Python floats (agent.xp.FLOATS): without
    pruning, every candidate's command arguments and cost equal the batch's, value for value
    (not only the chosen one), on varied states and player types, with and without the
    straight kicks."""
    params, _, lib, _, _ = setup
    skill = DribbleSkill(lib, dataclasses.replace(params, straight_kicks=straight))
    rng = np.random.default_rng(21)
    checked = 0
    for st, pt, a1, a2, costs, _ in float_evaluations(
            skill, random_dribble_states(300, rng, TRANSCRIPT_PLAYER_TYPES[1:6])):
        ev = skill._evaluate(DribbleBatch.of([st]), None, None, pt, None)
        assert bitwise_equal(a1, ev.arg1[:, 0]) and bitwise_equal(a2, ev.arg2[:, 0])
        assert bitwise_equal(costs, ev.cost[:, 0])
        checked += 1
    assert checked > 250


@pytest.mark.parametrize("straight", [True, False])
def test_pruning_keeps_the_argmin(straight, setup):
    """Branch and bound in `decide` (candidates scored in the order of a lower bound, the
    rest skipped once the bound exceeds the best) picks the candidate full scoring picks."""
    params, seed_lib, lib, _, _ = setup
    params = dataclasses.replace(params, straight_kicks=straight)
    rng = np.random.default_rng(22)
    pruned_some = 0
    for library in (seed_lib, lib):
        skill = DribbleSkill(library, params)
        for *_, full, fast in float_evaluations(
                skill, random_dribble_states(400, rng, TRANSCRIPT_PLAYER_TYPES[:4])):
            assert fast.index(min(fast)) == full.index(min(full))
            assert min(fast) == min(full)
            pruned_some += any(math.isinf(c) for c in fast)
    assert pruned_some > 100        # the bound does prune


@pytest.mark.parametrize("straight", [True, False])
def test_decide_without_the_float_path_agrees(straight, setup, monkeypatch):
    """Where floats cannot serve (a player type with array fields), `decide` runs a batch of
    one: the same command as the float path."""
    params, _, lib, _, _ = setup
    skill = DribbleSkill(lib, dataclasses.replace(params, straight_kicks=straight))
    rng = np.random.default_rng(23)
    states = random_dribble_states(60, rng)
    fast = [skill.decide(s) for s in states]
    monkeypatch.setattr(physics, "_scalar_type", lambda pt: False)
    assert [skill.decide(s) for s in states] == fast


def test_without_straight_kicks_the_candidates_are_the_rest(setup):
    """``straight_kicks=False`` drops the kicks that meet the ball straight ahead and nothing
    else: the other candidates keep their commands and costs, bit for bit."""
    params, _, lib, batch, _ = setup
    with_ = DribbleSkill(lib, dataclasses.replace(params, straight_kicks=True))
    without = DribbleSkill(lib, dataclasses.replace(params, straight_kicks=False))
    pt = with_.player_type
    a = with_._evaluate(batch, None, None, pt, None)
    b = without._evaluate(batch, None, None, pt, None)
    tc = with_._constants(pt)
    n_kicks = len(tc.kick_ahead)
    keep = list(range(tc.kicks.start)) + [tc.kicks.start + 2 * i for i in range(n_kicks)]
    assert b.cost.shape[0] == a.cost.shape[0] - n_kicks
    for x, y in ((a.arg1, b.arg1), (a.arg2, b.arg2), (a.cost, b.cost)):
        assert bitwise_equal(x[keep], y)
    assert without._constants(pt).ahead.tolist() == [0] * tc.kicks.start + list(tc.kick_ahead)


def test_the_pruning_bounds_are_lower_bounds(setup):
    """The bounds `decide` prunes by never exceed a candidate's full cost: a kick's
    (`_kick_bound`: the touch by its meeting cycle when the ball is in reach then) and the
    drifting candidates' (`_control_floor`: their shared cycle 0), on states with the ball at
    the feet, away and on the player, where both the in-reach and the not-in-reach branches
    occur."""
    from agent.skills.dribble import (KIND_KICK, _control_floor, _inc_ball, _kick_bound,
                                      _kick_effect, _move, _plan_cost, _turn_effect)
    from agent.skills.dribble import _inc_player
    from agent.xp import FLOATS
    params, _, lib, _, _ = setup
    skill = DribbleSkill(lib, dataclasses.replace(params, straight_kicks=False))
    sp, prm = skill.server, skill.params
    rng = np.random.default_rng(24)
    branches = set()
    for st, pt, a1, a2, full, _ in float_evaluations(skill, random_dribble_states(400, rng)):
        tc = skill._constants(pt)
        s = skill._situation_one(st, pt, tc)
        drift = _inc_player(FLOATS, s, 0.0, 0.0, sp, pt)
        still = _move(FLOATS, drift, _inc_ball(FLOATS, s, 0.0, 0.0, sp), sp, pt)
        floor = _control_floor(s, still, [], tc, prm, sp)
        for j, kind in enumerate(tc.kinds):
            slack = 1e-9 * (1.0 + abs(full[j]))
            if kind == KIND_KICK and s.can_kick:
                ball = _inc_ball(FLOATS, s, *_kick_effect(FLOATS, s, a1[j], a2[j], sp, pt), sp)
                nxt = _move(FLOATS, drift, ball, sp, pt)
                k0 = tc.ahead_list[j] - 1
                bound = _kick_bound(s, nxt, k0, tc)
                branches.add(bound > -s.tempo * len(tc.player_drift))
                plan = _plan_cost(FLOATS, s, nxt[2], nxt[3], s.body, tc, prm, pt)
                assert plan + bound <= full[j] + slack
            elif kind != KIND_KICK and j not in range(tc.dashes.start, tc.dashes.stop):
                body = _turn_effect(FLOATS, s, a1[j], sp, pt) if j in range(
                    tc.turns.start, tc.turns.stop) else s.body
                plan = _plan_cost(FLOATS, s, still[2], still[3], body, tc, prm, pt)
                assert plan + floor <= full[j] + slack
    assert branches == {True, False}
