"""The plans package: model validation, interpolation (eq. 1 / barycentric), library, frames."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import plans
from plans import PlanError, PlanLibrary, TrajectoryPlan

SQUARE = np.array([[0.0, 0.0], [4.0, 0.0], [0.0, 3.0], [4.0, 3.0]])


def square_plan(accel=(0.1, 0.5, 0.9, 0.3), body=(0, 10, -20, 30), ball=(5, -5, 15, 0)):
    return TrajectoryPlan(SQUARE, accel, np.radians(body), np.radians(ball))


# ------------------------------------------------------------------ validation

@pytest.mark.parametrize("field,value,needle", [
    ("accel", 1.5, "node 2: accel = 1.5 is outside [0, 1]"),
    ("body_dir", math.radians(95), "node 2: body_dir = 95 deg is outside [-90, 90] deg"),
    ("ball_dir", math.nan, "node 2: ball_dir is not a finite number"),
])
def test_invalid_value_names_node_and_field(field, value, needle):
    vals = {"accel": [0.5] * 4, "body_dir": [0.0] * 4, "ball_dir": [0.0] * 4}
    vals[field][2] = value
    with pytest.raises(PlanError) as e:
        TrajectoryPlan(SQUARE, vals["accel"], vals["body_dir"], vals["ball_dir"])
    assert needle in str(e.value)
    assert e.value.node == 2 and e.value.field == field


def test_too_few_collinear_and_duplicate_nodes_rejected():
    with pytest.raises(PlanError, match="at least 3 nodes"):
        TrajectoryPlan(SQUARE[:2], [0, 0], [0, 0], [0, 0])
    with pytest.raises(PlanError, match="one line"):
        TrajectoryPlan([[0, 0], [1, 1], [2, 2], [5, 5]], [0] * 4, [0] * 4, [0] * 4)
    dup = SQUARE.copy()
    dup[3] = dup[1]
    with pytest.raises(PlanError, match="node 3: position \\(4, 0\\) repeats node 1") as e:
        TrajectoryPlan(dup, [0] * 4, [0] * 4, [0] * 4)
    assert e.value.node == 3
    with pytest.raises(PlanError, match="ball_dir has 3 values but there are 4 nodes"):
        TrajectoryPlan(SQUARE, [0] * 4, [0] * 4, [0] * 3)


# ------------------------------------------------------------------ interpolation

@pytest.mark.parametrize("method", ["idw", "barycentric"])
def test_exact_at_nodes(method):
    plan = plans.seed_plan()
    v = plan.query(plan.positions, method=method)
    np.testing.assert_allclose(v.accel, plan.accel, atol=1e-12)
    np.testing.assert_allclose(v.body_dir, plan.body_dir, atol=1e-12)
    np.testing.assert_allclose(v.ball_dir, plan.ball_dir, atol=1e-12)
    for k in (0, 17, 40):   # single-point path too
        a, b, c = plan.query_one(*plan.positions[k], method=method)
        assert (a, b, c) == pytest.approx((plan.accel[k], plan.body_dir[k], plan.ball_dir[k]), abs=1e-12)


def test_idw_is_equation_1_by_hand():
    plan = TrajectoryPlan([[0, 0], [4, 0], [0, 3]], [0.2, 0.8, 0.5], [0, 0, 0], [0, 0, 0])
    p = np.array([1.0, 1.0])
    d = [math.hypot(1, 1), math.hypot(3, 1), math.hypot(1, 2)]       # |Ps, Pa|, |Ps, Pb|, |Ps, Pc|
    want = (0.2 / d[0] + 0.8 / d[1] + 0.5 / d[2]) / (1 / d[0] + 1 / d[1] + 1 / d[2])
    assert plan.query([p]).accel[0] == pytest.approx(want, rel=1e-12)
    assert plan.query_one(1.0, 1.0)[0] == pytest.approx(want, rel=1e-12)


def test_barycentric_reproduces_a_linear_field():
    rng = np.random.default_rng(1)
    pos = rng.uniform(-10, 10, (40, 2))
    field = lambda p: 0.5 + 0.02 * p[:, 0] - 0.015 * p[:, 1]           # inside [0, 1] here
    plan = TrajectoryPlan(pos, field(pos), np.zeros(40), np.zeros(40))
    tri = plan.triangulation
    q = rng.uniform(-10, 10, (500, 2))
    inside = tri.find_simplex(q) >= 0
    assert inside.sum() > 200
    got = plan.query(q[inside], method="barycentric").accel
    np.testing.assert_allclose(got, field(q[inside]), atol=1e-12)


def test_outside_hull_takes_nearest_node():
    plan = square_plan()
    v = plan.query([[10.0, 2.9], [-5.0, -1.0]])
    np.testing.assert_allclose(v.accel, [plan.accel[3], plan.accel[0]])
    assert plan.query_one(10.0, 2.9)[0] == plan.accel[3]


def test_angle_wrap_blend_is_180_not_0():
    a = plans.mean_angle([0.5, 0.5], np.radians([179.0, -179.0]))
    assert abs(abs(math.degrees(a)) - 180.0) < 1e-9


def test_angles_interpolate_as_unit_vectors():
    plan = TrajectoryPlan([[0, 0], [2, 0], [0, 2]], [0.5] * 3, np.radians([80, 80, -80]), [0] * 3)
    b = plan.query([[0.0, 1.0]], method="barycentric").body_dir[0]
    # halfway between 80 and -80 deg as unit vectors is 0 deg (plain averaging agrees here) ...
    assert abs(b) < 1e-9
    plan2 = TrajectoryPlan([[0, 0], [2, 0], [0, 2]], [0.5] * 3, np.radians([90, 90, 90]), [0] * 3)
    assert plan2.query([[0.5, 0.5]]).body_dir[0] == pytest.approx(math.pi / 2)


def test_triangulation_shared_by_equal_node_sets():
    a, b = square_plan(), square_plan(accel=(0.2, 0.2, 0.2, 0.2))
    assert a.triangulation is b.triangulation


def test_grid_locator_agrees_with_scipy():
    plan = plans.seed_plan()
    tri = plan.triangulation
    q = np.random.default_rng(3).uniform(-15, 10, (20000, 2))
    np.testing.assert_array_equal(tri.find_simplex(q), tri._delaunay.find_simplex(q))


coords = st.floats(-14, 9, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(coords, coords), min_size=1, max_size=20),
       st.sampled_from(["idw", "barycentric"]))
def test_property_batch_equals_one_by_one_and_stays_in_vertex_range(points, method):
    plan = plans.seed_plan()
    q = np.array(points)
    batch = plan.query(q, method=method)
    idx, w = plan.triangulation.weights(q, method)
    for i, (x, y) in enumerate(points):
        one = plan.query_one(x, y, method=method)
        assert one == pytest.approx((batch.accel[i], batch.body_dir[i], batch.ball_dir[i]), abs=1e-9)
        for f, got in zip(("accel", "body_dir", "ball_dir"), one):
            vals = getattr(plan, f)[idx[i]]
            assert vals.min() - 1e-9 <= got <= vals.max() + 1e-9
        assert w[i].sum() == pytest.approx(1.0) and (w[i] >= 0).all()


# ------------------------------------------------------------------ library

def _library():
    base = plans.seed_plan()
    rng = np.random.default_rng(7)
    cells = [[-30, -20], [30, -20], [-30, 20], [30, 20], [0, 0]]
    ps = [base.with_values(np.clip(base.accel - rng.uniform(0, 0.3, len(base)), 0, 1),
                           np.clip(base.body_dir + rng.normal(0, 0.2, len(base)), -1.5, 1.5),
                           base.ball_dir) for _ in cells]
    return PlanLibrary(cells, ps, {"note": "test"})


def test_library_blend_exact_at_a_cell_and_len():
    lib = _library()
    assert len(lib) == 5
    for i, cell in enumerate(lib.obstacle_positions):
        got = lib.blend(cell)
        np.testing.assert_allclose(got.accel, lib[i].accel, atol=1e-12)
        np.testing.assert_allclose(got.body_dir, lib[i].body_dir, atol=1e-12)


def test_blending_identical_plans_gives_that_plan():
    p = plans.seed_plan()
    lib = PlanLibrary([[0, 0], [10, 0], [0, 10]], [p, p, p])
    got = lib.blend([3.0, 2.0])
    np.testing.assert_allclose(got.accel, p.accel, atol=1e-12)
    np.testing.assert_allclose(got.body_dir, p.body_dir, atol=1e-12)
    np.testing.assert_allclose(got.ball_dir, p.ball_dir, atol=1e-12)


def test_library_blend_is_eq1_over_obstacle_triangle_and_matches_batch():
    lib = _library()
    ob = np.array([5.0, -3.0])
    (i, j, k), w = lib.cell_triangulation.weights_one(*ob)
    want = w[0] * lib[i].accel + w[1] * lib[j].accel + w[2] * lib[k].accel
    np.testing.assert_allclose(lib.blend(ob).accel, want, atol=1e-12)
    acc, body, ball = lib.blend_arrays(np.array([ob, [100.0, 100.0]]))
    np.testing.assert_allclose(acc[0], want, atol=1e-12)
    np.testing.assert_allclose(body[0], lib.blend(ob).body_dir, atol=1e-12)
    np.testing.assert_allclose(acc[1], lib[3].accel)     # outside the hull: nearest cell


def test_library_rejects_mismatched_nodes_and_duplicate_cells():
    p = plans.seed_plan()
    q = square_plan()
    with pytest.raises(PlanError, match="cell 1: its plan's node positions differ"):
        PlanLibrary([[0, 0], [1, 1]], [p, q])
    with pytest.raises(PlanError, match="cell 1: obstacle position repeats cell 0"):
        PlanLibrary([[0, 0], [0, 0]], [p, p])


# ------------------------------------------------------------------ frames

def test_frames_round_trip_and_axis():
    ob = np.array([[10.0, 20.0], [-30.0, 5.0]])
    pts = np.array([[12.0, 18.0], [0.0, 0.0]])
    back = plans.plan_to_field(plans.field_to_plan(pts, ob), ob)
    np.testing.assert_allclose(back, pts, atol=1e-12)
    # a point between the obstacle and the goal centre lies on the plan frame's +x axis
    o = np.array([0.0, 20.0])
    p = o + 0.25 * (np.array([52.5, 0.0]) - o)
    pp = plans.field_to_plan(p, o)
    assert pp[1] == pytest.approx(0.0, abs=1e-12) and pp[0] > 0
    ang = plans.angle_field_to_plan(plans.frame_angle(o), o)
    assert ang == pytest.approx(0.0, abs=1e-12)
    a = np.array([0.3, -2.0, 3.0])
    np.testing.assert_allclose(plans.wrap_angle(plans.angle_plan_to_field(
        plans.angle_field_to_plan(a, o), o) - a), 0, atol=1e-12)


def test_library_query_equals_blend_then_query():
    lib = _library()
    rng = np.random.default_rng(5)
    obs = rng.uniform([-40, -30], [40, 30], (50, 2))
    pts = rng.uniform([-13, -8], [8, 8], (50, 2))
    got = lib.query(obs, pts)
    for i in range(50):
        one = lib.blend(obs[i]).query_one(*pts[i])
        assert one == pytest.approx((got.accel[i], got.body_dir[i], got.ball_dir[i]), abs=1e-12)
