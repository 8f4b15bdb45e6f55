"""agent.xp: the float namespace gives numpy's values, so one piece of code decides alike on
floats (one state) and arrays (a batch)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS
from agent.physics.collisions import _ball_player_collision
from agent.physics.dash import _dash_xy, _normalize_dash
from agent.physics.kick import _kick_xy
from agent.physics.movement import _inc
from agent.physics.stamina import _update_stamina
from agent.xp import ARRAYS, FLOATS

VALUES = [-3.5, -2.5, -1.0, -0.5, -0.0, 0.0, 0.5, 1.5, 2.5, 1e-9, 7.25, math.pi, -math.pi]


@pytest.mark.parametrize("name", ["sqrt", "cos", "sin", "rint"])
def test_unary_functions_agree(name):
    for v in VALUES:
        if name == "sqrt" and v < 0:
            continue
        want = float(getattr(ARRAYS, name)(np.float64(v)))
        got = getattr(FLOATS, name)(v)
        assert type(got) is float
        assert got == want and math.copysign(1, got) == math.copysign(1, want), (name, v)


def test_rint_rounds_half_to_even_like_numpy():
    assert [FLOATS.rint(v) for v in (0.5, 1.5, 2.5, -0.5, -1.5)] == [0.0, 2.0, 2.0, -0.0, -2.0]


@pytest.mark.parametrize("name", ["arctan2", "fmod", "minimum", "maximum"])
def test_binary_functions_agree(name):
    for a in VALUES:
        for b in VALUES:
            if name == "fmod" and b == 0.0:
                continue
            want = float(getattr(ARRAYS, name)(np.float64(a), np.float64(b)))
            got = getattr(FLOATS, name)(a, b)
            assert got == want and math.copysign(1, got) == math.copysign(1, want), (name, a, b)


def test_where_clip_any_all_logical_not():
    assert FLOATS.where(True, 1.0, 2.0) == 1.0 and FLOATS.where(False, 1.0, 2.0) == 2.0
    for v in VALUES:
        assert FLOATS.clip(v, -1.0, 2.0) == float(ARRAYS.clip(np.float64(v), -1.0, 2.0))
    assert FLOATS.any(True) and not FLOATS.any(False) and FLOATS.all(True)
    assert FLOATS.logical_not(False) is True and FLOATS.logical_not(True) is False
    a = np.array([True, False])
    assert ARRAYS.any(a) and not ARRAYS.all(a) and ARRAYS.logical_not(a).tolist() == [False, True]


def test_searchsorted_and_index_agree():
    table = np.array([0.0, 0.6, 1.44, 2.376, 2.376, 3.35])
    for v in [-1.0, 0.0, 0.3, 0.6, 0.61, 2.376, 3.35, 3.36, 99.0]:
        want = int(ARRAYS.searchsorted(table, np.float64(v)))
        assert FLOATS.searchsorted(table, v) == want, v
    for v in [0.0, 0.4, 0.999999, 1.0, 7.5, 1234.9]:
        assert FLOATS.index(v) == int(ARRAYS.index(np.array([v]))[0]), v
    assert ARRAYS.index(np.array([2.7])).dtype == np.int64


def test_physics_cores_give_the_same_values_on_floats_and_arrays():
    """The generic physics cores (dash, kick, turn, movement, stamina, collision) on floats
    equal the same cores on arrays, element by element."""
    rng = np.random.default_rng(3)
    sp, pt = DEFAULT_SERVER_PARAMS, DEFAULT_PLAYER_TYPE
    n = 200
    body = rng.uniform(-4, 4, n)
    power, direction = rng.uniform(-120, 120, n), rng.uniform(-4, 4, n)
    stamina, effort = rng.choice([0.0, 30.0, 8000.0], n), rng.uniform(0.6, 1.0, n)
    px, py, bx, by = (rng.uniform(-1, 1, n) for _ in range(4))
    vx, vy, ax, ay = (rng.uniform(-2, 2, n) for _ in range(4))

    def dash(xp, i=None):
        g = (lambda a: a) if i is None else (lambda a: float(a[i]))
        p, d = _normalize_dash(g(power), g(direction), sp, xp)
        return _dash_xy(g(body), g(stamina), g(effort), p, d, pt.extra_stamina,
                        pt.dash_power_rate, sp, xp)

    def kick(xp, i=None):
        g = (lambda a: a) if i is None else (lambda a: float(a[i]))
        return _kick_xy(g(px), g(py), g(body), g(bx), g(by), g(vx), g(vy),
                        xp.clip(g(power), sp.minpower, sp.maxpower), g(direction),
                        pt.player_size, pt.kickable_margin, pt.kick_power_rate,
                        pt.kick_rand, sp, None, xp)

    def move(xp, i=None):
        g = (lambda a: a) if i is None else (lambda a: float(a[i]))
        return _inc(g(px), g(py), g(vx), g(vy), g(ax), g(ay), sp.player_accel_max,
                    pt.player_speed_max, sp.player_rand, pt.player_decay, None, xp)

    def stamina_update(xp, i=None):
        g = (lambda a: a) if i is None else (lambda a: float(a[i]))
        return _update_stamina(g(stamina), g(effort), g(effort), g(stamina) * 10,
                               sp, pt, xp)

    def collide(xp, i=None):
        g = (lambda a: a.copy()) if i is None else (lambda a: float(a[i]))
        return _ball_player_collision(g(bx) * 0.3, g(by) * 0.3, g(vx), g(vy), g(px) * 0.3,
                                      g(py) * 0.3, g(ax), g(ay),
                                      sp.ball_size + pt.player_size, xp)

    for core in (dash, kick, move, stamina_update, collide):
        arrays = [np.broadcast_to(a, (n,)) for a in core(ARRAYS)]
        for i in range(n):
            floats = core(FLOATS, i)
            assert [float(a[i]) for a in arrays] == [float(f) for f in floats], (core.__name__, i)
