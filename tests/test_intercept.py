"""Interception and go-to, shared by the player and the simulator's defender."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent.params import DEFAULT_PLAYER_TYPE as PT
from agent.physics import KIND_DASH, KIND_NONE, KIND_TURN, BallState
from agent.skills.intercept import go_to, intercept, reach_table


def test_reach_table_from_rest():
    r = reach_table(PT, 3)
    # dash 100: accel 0.6, decay 0.4 -> steps 0.6, 0.84, 0.936
    np.testing.assert_allclose(r, [0.0, 0.6, 1.44, 2.376])


def test_intercept_ball_rolling_to_the_player_and_out_of_reach():
    ball = BallState.create([[0.0, 0.0], [0.0, 0.0]], [[1.0, 0.0], [0.0, 0.0]])
    k, at = intercept(np.array([[5.0, 0.0], [40.0, 0.0]]), ball, PT, horizon=20)
    assert k[0] <= 4 and at[0, 0] == pytest.approx(sum(0.94 ** i for i in range(k[0])), rel=1e-9)
    assert k[1] == 20                                 # 40 m away: not within 20 cycles


def test_go_to_turns_then_dashes_then_stops():
    pos = np.array([[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]])
    body = np.array([0.0, math.pi / 2, 0.0])
    target = np.array([[10.0, 0.0], [10.0, 0.0], [0.2, 0.0]])
    kind, a1, a2 = go_to(pos, np.zeros((3, 2)), body, target, PT)
    assert list(kind) == [KIND_DASH, KIND_TURN, KIND_NONE]
    assert a1[0] == 100.0 and a2[0] == 0.0
    assert a1[1] == pytest.approx(-math.pi / 2)
