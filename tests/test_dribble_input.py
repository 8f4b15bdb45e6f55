"""The dribble skill's public API refuses what it cannot use (`agent.skills.dribble_input`):
`decide` and `decide_batch` raise a ValueError naming the field (and, in a batch, the first bad
index) for non-finite values, wrong shapes and out-of-range values."""
from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agent.commands import Dash, Kick, Turn
from agent.params import DEFAULT_SERVER_PARAMS
from agent.skills.dribble import DribbleBatch, DribbleSkill, DribbleState
from agent.skills.dribble_input import check_batch, check_state, limits

LIM = limits()
VECTORS = ("self_pos", "self_vel", "ball_pos", "ball_vel", "obstacle_pos", "obstacle_vel")
POSITIONS = ("self_pos", "ball_pos", "obstacle_pos")
SPEED = {"self_vel": LIM.self_speed, "ball_vel": LIM.ball_speed,
         "obstacle_vel": LIM.obstacle_speed}
NAN, INF = math.nan, math.inf

_SKILL: list[DribbleSkill] = []


def skill() -> DribbleSkill:
    """One shipped-library skill for the module (hypothesis does not take function fixtures)."""
    if not _SKILL:
        _SKILL.append(DribbleSkill())
    return _SKILL[0]


def good_state(**kw) -> DribbleState:
    """A dribble in progress: ball at the feet, defender 6 m ahead."""
    base = dict(self_pos=(10.0, 5.0), self_vel=(0.3, 0.0), body_dir=0.1, stamina=8000.0,
                ball_pos=(10.6, 5.05), ball_vel=(0.25, 0.0), obstacle_pos=(16.0, 5.0),
                obstacle_vel=(-0.2, 0.0), neck_angle=0.3)
    base.update(kw)
    return DribbleState(**base)


def good_batch(n: int = 40, seed: int = 0) -> DribbleBatch:
    rng = np.random.default_rng(seed)
    me = rng.uniform([-50, -32], [50, 32], (n, 2))
    return DribbleBatch(me, rng.uniform(-0.5, 0.5, (n, 2)), rng.uniform(-4, 4, n),
                        rng.uniform(0, 8000, n), me + rng.uniform(-0.9, 0.9, (n, 2)),
                        rng.uniform(-1, 1, (n, 2)), me + rng.uniform(-10, 10, (n, 2)),
                        rng.uniform(-0.5, 0.5, (n, 2)))


def is_command(cmd) -> bool:
    args = dataclasses.astuple(cmd)
    return isinstance(cmd, (Dash, Turn, Kick)) and all(math.isfinite(a) for a in args)


# --------------------------------------------------------------------------- the cases

def test_valid_states_pass_and_decide():
    check_state(good_state())
    assert is_command(skill().decide(good_state()))
    check_batch(good_batch())
    dec = skill().decide_batch(good_batch())
    assert np.isfinite(dec.arg1).all() and np.isfinite(dec.arg2).all()


def test_nan_position_is_refused_not_dash_zero():
    with pytest.raises(ValueError) as e:
        skill().decide(good_state(ball_pos=(NAN, 0.0)))
    assert str(e.value) == ("DribbleState.ball_pos must be 2 finite numbers (x, y) in metres, "
                            "got (nan, 0.0)")
    with pytest.raises(ValueError, match=r"DribbleState\.self_pos"):
        skill().decide(good_state(self_pos=(NAN, NAN)))


def test_infinite_body_dir_is_refused_without_warnings(recwarn):
    with pytest.raises(ValueError, match=r"^DribbleState\.body_dir must be a finite number"):
        skill().decide(good_state(body_dir=INF))
    assert not [w for w in recwarn if issubclass(w.category, RuntimeWarning)]


def test_negative_stamina_is_refused():
    with pytest.raises(ValueError, match=r"^DribbleState\.stamina is -5\.0: stamina must be >= 0$"):
        skill().decide(good_state(stamina=-5.0))
    b = good_batch()
    st_ = b.stamina.copy()
    st_[17] = -5.0
    with pytest.raises(ValueError) as e:
        skill().decide_batch(dataclasses.replace(b, stamina=st_))
    assert str(e.value) == "DribbleBatch.stamina[17] is -5.0: stamina must be >= 0"


def test_one_element_position_is_a_value_error_not_index_error():
    with pytest.raises(ValueError, match=r"^DribbleState\.self_pos must be 2 finite numbers"):
        skill().decide(good_state(self_pos=(1.0,)))


# --------------------------------------------------------------------------- one state, by field

BAD_VECTORS = [(NAN, 0.0), (0.0, NAN), (INF, 0.0), (0.0, -INF), (1.0,), (), (1.0, 2.0, 3.0),
               None, 1.0, "ab", "12", (None, 0.0), ("1", 0.0), (1j, 0.0),
               np.zeros((2, 1)), np.zeros((1, 2)), np.zeros(3), np.array([1 + 1j, 0]),
               np.array(["1", "2"]), [[0.0], [0.0]]]


@pytest.mark.parametrize("field", VECTORS)
@pytest.mark.parametrize("bad", BAD_VECTORS, ids=repr)
def test_state_vector_not_two_finite_numbers(field, bad):
    with pytest.raises(ValueError, match=rf"^DribbleState\.{field} must be 2 finite numbers"):
        skill().decide(good_state(**{field: bad}))


@pytest.mark.parametrize("field", POSITIONS)
@pytest.mark.parametrize("bad", [(LIM.x_max + 0.01, 0.0), (-LIM.x_max - 0.01, 0.0),
                                 (0.0, LIM.y_max + 0.01), (0.0, -LIM.y_max - 0.01), (1e300, 0.0)])
def test_state_position_beyond_twice_the_pitch(field, bad):
    with pytest.raises(ValueError, match=rf"^DribbleState\.{field} is .*: a position must lie "
                                         r"within \|x\| <= 105 m and \|y\| <= 68 m"):
        skill().decide(good_state(**{field: bad}))


@pytest.mark.parametrize("field", POSITIONS)
def test_state_position_off_the_pitch_within_the_bound_is_used(field):
    """Outside the pitch and the outer field but within twice the pitch: accepted, as given."""
    for xy in ((LIM.x_max, LIM.y_max), (-LIM.x_max, -LIM.y_max), (60.0, 0.0), (0.0, -40.0)):
        s = good_state(**{field: xy})
        check_state(s)
        assert is_command(skill().decide(s))


@pytest.mark.parametrize("field", SPEED)
def test_state_speed_above_the_bound(field):
    v = SPEED[field]
    check_state(good_state(**{field: (0.0, -v)}))          # at the bound: fine
    check_state(good_state(**{field: (v * 0.6, v * 0.8)}))
    for bad in ((v * 1.001, 0.0), (v * 0.6 * 1.001, -v * 0.8 * 1.001), (1e200, 1e200)):
        with pytest.raises(ValueError, match=rf"^DribbleState\.{field} is .*: speed .* m/cycle, "
                                             rf"must be <= {v:g} m/cycle"):
            skill().decide(good_state(**{field: bad}))


@pytest.mark.parametrize("field", ["body_dir", "neck_angle", "stamina"])
@pytest.mark.parametrize("bad", [NAN, INF, -INF, None, "1", (1.0, 2.0), np.array([1.0]), 1j],
                         ids=repr)
def test_state_scalar_not_a_finite_number(field, bad):
    with pytest.raises(ValueError, match=rf"^DribbleState\.{field} must be a finite number"):
        skill().decide(good_state(**{field: bad}))


@pytest.mark.parametrize("bad", [-1e-9, -5.0, LIM.stamina_max * 1.0001, 130600.0])
def test_state_stamina_out_of_range(bad):
    with pytest.raises(ValueError, match=r"^DribbleState\.stamina is .*: stamina must be [<>]="):
        skill().decide(good_state(stamina=bad))


def test_state_bounds_at_the_edges_pass():
    check_state(good_state(stamina=0.0))
    check_state(good_state(stamina=LIM.stamina_max))
    check_state(good_state(body_dir=1e300, neck_angle=-1e300))   # finite: normalised
    assert is_command(skill().decide(good_state(body_dir=-1e18)))


def test_state_accepts_arrays_lists_and_numpy_scalars():
    s = good_state(self_pos=np.array([10.0, 5.0]), self_vel=[0.3, 0], ball_pos=(np.float32(10.6),
                   np.float64(5.05)), body_dir=np.float64(0.1), stamina=np.int64(8000),
                   obstacle_pos=np.array([16, 5]))
    check_state(s)
    assert is_command(skill().decide(s))


def test_bounds_follow_the_server_parameters():
    sp = DEFAULT_SERVER_PARAMS.replace(ball_speed_max=4.0, stamina_max=4000.0)
    check_state(good_state(ball_vel=(10.0, 0.0)), sp)
    with pytest.raises(ValueError, match="stamina must be <= 8000"):
        check_state(good_state(stamina=9000.0), sp)
    with pytest.raises(ValueError, match="must be <= 12 m/cycle"):
        DribbleSkill(skill().library, server=sp).decide(good_state(ball_vel=(12.5, 0.0)))


def test_obstacle_body_if_the_skill_has_it():
    if "obstacle_body" not in {f.name for f in dataclasses.fields(DribbleState)}:
        pytest.skip("DribbleState has no obstacle_body")
    check_state(good_state(obstacle_body=None))
    check_state(good_state(obstacle_body=NAN))            # unseen
    check_state(good_state(obstacle_body=2.0))
    with pytest.raises(ValueError, match=r"^DribbleState\.obstacle_body"):
        check_state(good_state(obstacle_body=INF))
    b = good_batch()
    body = np.full(len(b), NAN)
    check_batch(dataclasses.replace(b, obstacle_body=body))
    body[5] = -INF
    with pytest.raises(ValueError, match=r"^DribbleBatch\.obstacle_body\[5\]"):
        check_batch(dataclasses.replace(b, obstacle_body=body))
    with pytest.raises(ValueError, match=r"^DribbleBatch\.obstacle_body must have shape"):
        check_batch(dataclasses.replace(b, obstacle_body=np.zeros(3)))


# --------------------------------------------------------------------------- a batch

def with_row(batch: DribbleBatch, field: str, i: int, value) -> DribbleBatch:
    a = np.array(getattr(batch, field), dtype=float)
    a[i] = value
    return dataclasses.replace(batch, **{field: a})


def bad_rows(field: str) -> list:
    if field in POSITIONS:
        return [(NAN, 0.0), (0.0, INF), (LIM.x_max + 1, 0.0), (0.0, -LIM.y_max - 1)]
    if field in SPEED:
        return [(NAN, 0.0), (-INF, 0.0), (SPEED[field] * 1.01, 0.0)]
    if field == "stamina":
        return [NAN, INF, -5.0, LIM.stamina_max + 1]
    return [NAN, INF, -INF]                                   # body_dir


BATCH_FIELDS = ("self_pos", "self_vel", "body_dir", "stamina", "ball_pos", "ball_vel",
                "obstacle_pos", "obstacle_vel")


@pytest.mark.parametrize("field", BATCH_FIELDS)
def test_batch_bad_value_names_field_and_first_index(field):
    b = good_batch()
    for bad in bad_rows(field):
        worse = with_row(with_row(b, field, 25, bad), field, 17, bad)
        with pytest.raises(ValueError, match=rf"^DribbleBatch\.{field}\[17\] is "):
            skill().decide_batch(worse)


@pytest.mark.parametrize("field", BATCH_FIELDS)
def test_batch_wrong_shape_names_field(field):
    b = good_batch(10)
    a = np.asarray(getattr(b, field))
    for bad in (a[:-1], a[..., None], np.zeros(()), np.concatenate([a, a[:1]])):
        # self_pos sets B: another length is then the next field's mismatch
        name = "self_vel" if field == "self_pos" and bad.ndim == 2 else field
        with pytest.raises(ValueError, match=rf"^DribbleBatch\.{name} must have shape"):
            skill().decide_batch(dataclasses.replace(b, **{field: bad}))
    if a.ndim == 2:
        with pytest.raises(ValueError, match=rf"^DribbleBatch\.{field} must have shape"):
            skill().decide_batch(dataclasses.replace(b, **{field: a.reshape(-1)[:len(a)]}))
        with pytest.raises(ValueError, match=rf"^DribbleBatch\.{field} must have shape"):
            skill().decide_batch(dataclasses.replace(b, **{field: np.zeros((len(a), 3))}))


@pytest.mark.parametrize("field", BATCH_FIELDS)
def test_batch_not_numbers_names_field(field):
    b = good_batch(4)
    a = np.asarray(getattr(b, field)).astype(object)
    a[2] = None if a.ndim == 1 else [None, 0.0]
    for bad in (a, np.asarray(getattr(b, field)) + 0j, "abc"):
        with pytest.raises(ValueError, match=rf"^DribbleBatch\.{field} must"):
            skill().decide_batch(dataclasses.replace(b, **{field: bad}))


def test_batch_reports_fields_in_order():
    b = with_row(with_row(good_batch(), "ball_vel", 3, (NAN, 0.0)), "stamina", 30, -1.0)
    with pytest.raises(ValueError, match=r"^DribbleBatch\.stamina\[30\]"):
        check_batch(b)


def test_batch_of_nothing_passes():
    b = good_batch(3)
    check_batch(DribbleBatch(*(np.asarray(getattr(b, f))[:0] for f in BATCH_FIELDS)))


def test_batch_bounds_equal_the_state_bounds():
    """Every row a state accepts, the batch accepts, and the other way round."""
    rng = np.random.default_rng(3)
    n = 2000
    scale = rng.choice([0.5, 0.99, 1.0, 1.01, 2.0], (n, 1))
    direction = rng.uniform(-np.pi, np.pi, (n, 1))
    unit = np.hstack([np.cos(direction), np.sin(direction)])
    b = good_batch(n)
    pos = rng.uniform(-1, 1, (n, 2)) * (LIM.x_max, LIM.y_max) * scale
    vel = unit * LIM.self_speed * scale
    for i in range(n):
        s = good_state(self_pos=tuple(pos[i]), self_vel=tuple(vel[i]))
        row = DribbleBatch(*(np.asarray(getattr(b, f))[:1] for f in BATCH_FIELDS))
        row = dataclasses.replace(row, self_pos=pos[i:i + 1], self_vel=vel[i:i + 1])
        try:
            check_state(s)
            ok_state = True
        except ValueError:
            ok_state = False
        try:
            check_batch(row)
            ok_batch = True
        except ValueError:
            ok_batch = False
        assert ok_state == ok_batch, (pos[i], vel[i])


# --------------------------------------------------------------------------- fuzz

def _finite(lo: float, hi: float):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def _vec(bound_x: float, bound_y: float):
    return st.tuples(_finite(-bound_x, bound_x), _finite(-bound_y, bound_y))


def _vel(vmax: float):
    return st.builds(lambda r, a: (r * math.cos(a), r * math.sin(a)),
                     _finite(0.0, vmax * 0.999), _finite(-4.0, 4.0))


@st.composite
def in_range_states(draw):
    """Finite in-range states, half of them a dribble (ball and obstacle near), half anywhere
    in the accepted box."""
    pos = _vec(LIM.x_max, LIM.y_max)
    me = draw(pos)
    if draw(st.booleans()):
        near = lambda r: st.tuples(_finite(-r, r), _finite(-r, r)).map(   # noqa: E731
            lambda d: (max(-LIM.x_max, min(LIM.x_max, me[0] + d[0])),
                       max(-LIM.y_max, min(LIM.y_max, me[1] + d[1]))))
        ball, ob = draw(near(1.2)), draw(near(12.0))
    else:
        ball, ob = draw(pos), draw(pos)
    return DribbleState(me, draw(_vel(LIM.self_speed)), draw(_finite(-1e6, 1e6)),
                        draw(_finite(0.0, LIM.stamina_max)), ball, draw(_vel(LIM.ball_speed)),
                        ob, draw(_vel(LIM.obstacle_speed)), None, draw(_finite(-10.0, 10.0)))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(in_range_states())
def test_fuzz_in_range_states_give_a_finite_command(state):
    check_state(state)
    cmd = skill().decide(state)
    assert is_command(cmd), cmd


def _corruptions(field: str):
    if field in VECTORS:
        bad_num = st.sampled_from([NAN, INF, -INF])
        out = [st.tuples(bad_num, _finite(-1, 1)), st.tuples(_finite(-1, 1), bad_num),
               st.lists(_finite(-1, 1), max_size=5).filter(lambda v: len(v) != 2).map(tuple),
               st.sampled_from([None, "xy", 0.5, (None, 1.0), (1j, 0.0)])]
        if field in POSITIONS:
            out.append(st.tuples(_finite(LIM.x_max * 1.0001, 1e300), _finite(-1, 1)))
            out.append(st.tuples(_finite(-1, 1), _finite(LIM.y_max * 1.0001, 1e300)
                                 .map(lambda y: -y)))
        else:
            out.append(st.builds(lambda r, a: (r * math.cos(a), r * math.sin(a)),
                                 _finite(SPEED[field] * 1.001, 1e100), _finite(-4, 4)))
        return st.one_of(out)
    out = [st.sampled_from([NAN, INF, -INF, None, "1", (1.0, 2.0)])]
    if field == "stamina":
        out += [_finite(-1e300, -1e-6), _finite(LIM.stamina_max * 1.0001, 1e300)]
    return st.one_of(out)


CORRUPTIBLE = VECTORS + ("body_dir", "stamina", "neck_angle")


@st.composite
def corrupted_states(draw):
    state = draw(in_range_states())
    field = draw(st.sampled_from(CORRUPTIBLE))
    return field, dataclasses.replace(state, **{field: draw(_corruptions(field))})


@settings(max_examples=300, deadline=None)
@given(corrupted_states())
def test_fuzz_one_corrupted_field_is_a_value_error_naming_it(case):
    field, state = case
    with pytest.raises(ValueError) as e:          # any other exception fails the test
        cmd = skill().decide(state)
        raise AssertionError(f"no error, returned {cmd}")   # pragma: no cover
    assert re.match(rf"DribbleState\.{field}\b", str(e.value)), str(e.value)


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_fuzz_batch_one_corrupted_row(data):
    n = data.draw(st.integers(1, 30))
    b = good_batch(n, seed=data.draw(st.integers(0, 10 ** 6)))
    field = data.draw(st.sampled_from(BATCH_FIELDS))
    i = data.draw(st.integers(0, n - 1))
    bad = data.draw(st.sampled_from(bad_rows(field)))
    with pytest.raises(ValueError, match=rf"^DribbleBatch\.{field}\[{i}\] is "):
        skill().decide_batch(with_row(b, field, i, bad))


def _refused_in_state_and_batch(field: str, bad, message: str, good, in_batch: bool) -> None:
    """``field`` = ``bad`` is refused with ``message`` in a state and (``in_batch``) at row 5
    of a batch, naming the field and index; ``good`` is taken in both."""
    with pytest.raises(ValueError, match=rf"^DribbleState\.{field} {message}"):
        skill().decide(good_state(**{field: bad}))
    if not in_batch:
        return
    b = good_batch()
    column = np.zeros(len(b))
    column[5] = bad
    with pytest.raises(ValueError, match=rf"^DribbleBatch\.{field}\[5\] is "):
        skill().decide_batch(dataclasses.replace(b, **{field: column}))
    assert is_command(skill().decide(good_state(**{field: good})))
    skill().decide_batch(dataclasses.replace(b, **{field: np.full(len(b), good)}))


@pytest.mark.parametrize("bad", [-1, 2, 0.5, NAN, True, "helios", None])
def test_an_unknown_obstacle_push_model_is_refused(bad):
    _refused_in_state_and_batch("obstacle_push_model", bad, r"must be one of \(0, 1\)", 1,
                                in_batch=not (isinstance(bad, (str, bool)) or bad is None))


@pytest.mark.parametrize("bad", [-1, 11, NAN, INF, "9"])
def test_obstacle_frozen_outside_its_cycles_is_refused(bad):
    _refused_in_state_and_batch("obstacle_frozen", bad,
                                r"must be a number of cycles in \[0, tackle_cycles = 10\]", 9,
                                in_batch=not isinstance(bad, str))
