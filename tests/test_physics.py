"""agent.params / agent.physics against hand-computed rcssserver 19 formulas and the real
server's transcripts (rcss-transcripts: server_param, player_type, sense_body stamina and the
trainer's see_global positions)."""
from __future__ import annotations

import math
import os
import re
from pathlib import Path

import numpy as np
import pytest

from agent.params import (
    DEFAULT_PLAYER_TYPE,
    DEFAULT_SERVER_PARAMS,
    TRANSCRIPT_PLAYER_TYPES,
    PlayerType,
    ServerParams,
    stack_player_types,
)
from agent.physics import (
    KIND_DASH,
    KIND_KICK,
    KIND_NONE,
    KIND_TURN,
    BallState,
    PlayerState,
    apply_commands,
    ball_trajectory,
    dash_accel,
    dash_dir_rate,
    goal_crossed,
    in_field,
    kick_accel,
    kick_power_rate,
    kickable,
    normalize_angle,
    normalize_dash,
    step,
    step_players,
    tackle_accel,
    tackle_probability,
    turn_angle,
    update_stamina,
)

SP = DEFAULT_SERVER_PARAMS
PT = DEFAULT_PLAYER_TYPE
D = np.radians
ZERO2 = np.zeros(2)


def _transcripts() -> Path | None:
    for p in (os.environ.get("RCSS_TRANSCRIPTS"), "/work/shared/rcss-transcripts",
              str(Path(__file__).parent / "data" / "rcss-transcripts")):
        if p and (Path(p) / "player_A.txt").is_file():
            return Path(p)
    return None


TRANSCRIPTS = _transcripts()
needs_transcripts = pytest.mark.skipif(TRANSCRIPTS is None,
                                       reason="rcss-transcripts not found (set RCSS_TRANSCRIPTS)")
PAIR = re.compile(r"\((\w+) ([^()]+)\)")


def _params_line(prefix: str, name: str = "player_A.txt") -> list[str]:
    assert TRANSCRIPTS is not None
    lines = (TRANSCRIPTS / name).read_text().splitlines()
    return [ln for ln in lines if ln.startswith(prefix)]


def player(x=0.0, y=0.0, vx=0.0, vy=0.0, body=0.0, **kw) -> PlayerState:
    return PlayerState.create([x, y], [vx, vy], body, **kw)


def ball(x=5.0, y=0.0, vx=0.0, vy=0.0) -> BallState:
    return BallState.create([x, y], [vx, vy])


# ------------------------------------------------------------------ params

@needs_transcripts
def test_server_params_from_real_server_param_message():
    (line,) = _params_line("recv (server_param ")
    d = dict(PAIR.findall(line))
    assert len(d) > 190
    sp = ServerParams.from_dict(d)
    assert sp == DEFAULT_SERVER_PARAMS  # the defaults are the real server's values
    assert sp.ball_decay == 0.94 and sp.player_rand == 0.1 and sp.goal_width == 14.02
    assert sp.maxmoment == pytest.approx(math.pi) and sp.dash_angle_step == pytest.approx(D(1))
    assert sp.visible_angle == pytest.approx(D(90)) and sp.min_dash_power == 0.0
    assert isinstance(sp.tackle_cycles, int) and sp.tackle_cycles == 10


def test_server_params_from_dict_converts_degrees_and_ignores_unknown():
    sp = ServerParams.from_dict({"maxmoment": 90, "ball_decay": "0.9", "no_such_param": 3,
                                 "landmark_file": '"~/x.xml"'})
    assert sp.maxmoment == pytest.approx(math.pi / 2)
    assert sp.ball_decay == 0.9
    assert sp.player_decay == SP.player_decay
    with pytest.raises(ValueError, match="ball_decay"):
        ServerParams.from_dict({"ball_decay": "fast"})
    assert SP.replace(ball_decay=0.5).ball_decay == 0.5
    with pytest.raises(TypeError, match="ball_speed"):
        SP.replace(ball_speed=1.0)
    assert (SP.pitch_half_length, SP.pitch_half_width, SP.goal_half_width) == (52.5, 34.0, 7.01)


@needs_transcripts
def test_player_types_from_real_messages():
    lines = _params_line("recv (player_type ")
    assert len(lines) == 18
    types = [PlayerType.from_dict(dict(PAIR.findall(ln))) for ln in lines]
    assert tuple(types) == TRANSCRIPT_PLAYER_TYPES
    assert types[0] == DEFAULT_PLAYER_TYPE and types[0].id == 0
    assert types[17].id == 17 and types[17].player_decay == 0.433184
    with pytest.raises(ValueError, match="dash_power_rate"):
        PlayerType.from_dict({k: v for k, v in PAIR.findall(lines[0]) if k != "dash_power_rate"})


def test_player_type_derived_values():
    assert PT.kickable_area() == pytest.approx(0.3 + 0.7 + 0.085)
    assert PT.max_accel() == pytest.approx(0.6)
    assert PT.real_speed_max() == pytest.approx(1.0)  # 0.6 / (1 - 0.4) < 1.05
    t1 = TRANSCRIPT_PLAYER_TYPES[1]
    a1 = 100 * 0.00516687 * 0.88063
    assert t1.max_accel() == pytest.approx(a1)
    assert t1.real_speed_max() == pytest.approx(a1 / (1 - 0.459309))
    fast = PT.replace(dash_power_rate=0.02)  # 2.0 > player_accel_max
    assert fast.max_accel() == pytest.approx(1.0)
    assert fast.real_speed_max() == pytest.approx(1.05)
    stacked = stack_player_types(TRANSCRIPT_PLAYER_TYPES, np.array([[3], [5]]))
    assert stacked.player_decay.shape == (2, 1)
    assert stacked.player_decay[1, 0] == TRANSCRIPT_PLAYER_TYPES[5].player_decay
    with pytest.raises(ValueError, match="out of range"):
        stack_player_types(TRANSCRIPT_PLAYER_TYPES, [18])


# ------------------------------------------------------------------ dash

def test_dash_from_rest():
    p = player()
    eff = dash_accel(p, 100, 0.0)
    np.testing.assert_allclose(eff.accel, [0.6, 0.0])
    assert eff.stamina == 7900.0
    p1, _ = step(p.replace(stamina=eff.stamina), ball(), eff.accel, ZERO2)
    np.testing.assert_allclose(p1.pos, [0.6, 0.0])
    np.testing.assert_allclose(p1.vel, [0.24, 0.0])
    assert p1.stamina == 7945.0 and p1.capacity == 130600 - 45  # +45 recovery


def test_dash_direction_rates_and_normalisation():
    rate = dash_dir_rate(D(np.array([0, 45, 90, 135, 180, -30, -90, -180])))
    np.testing.assert_allclose(rate, [1.0, 0.7, 0.4, 0.55, 0.7, 0.8, 0.4, 0.7])
    p = player(body=D(90))
    acc = dash_accel(p, 100, D(-90)).accel  # side dash to the right of a body facing +y
    np.testing.assert_allclose(acc, [0.6 * 0.4, 0.0], atol=1e-12)
    acc = dash_accel(p, 100, D(180)).accel  # back dash direction
    np.testing.assert_allclose(acc, [0.0, -0.6 * 0.7], atol=1e-12)
    power, d = normalize_dash([150, -20, 50], D(np.array([30.4, 30.6, 200.0])))
    np.testing.assert_allclose(power, [100, 0, 50])  # min_dash_power is 0 in v19
    np.testing.assert_allclose(d, D(np.array([30.0, 31.0, 180.0])))
    np.testing.assert_allclose(dash_accel(player(), -20, 0.0).accel, [0, 0])


def test_dash_accel_capped_by_player_accel_max():
    pt = PT.replace(dash_power_rate=0.02)  # 2.0 m/cycle^2 asked for
    eff = dash_accel(player(), 100, 0.0, SP, pt)
    np.testing.assert_allclose(eff.accel, [2.0, 0.0])
    p1, _ = step(player(), ball(), eff.accel, ZERO2, SP, pt)
    np.testing.assert_allclose(p1.pos, [1.0, 0.0])  # player_accel_max 1 (< speed max 1.05)


def test_dash_stamina_limit_effort_and_back_dash():
    p = player(stamina=30.0, effort=0.8)
    eff = dash_accel(p, 100, 0.0)
    # consumed = min(100, stamina 30 + extra 50) = 80, accel = 80 * 0.006 * effort 0.8
    np.testing.assert_allclose(eff.accel, [80 * 0.006 * 0.8, 0.0])
    assert eff.stamina == 0.0
    sp = SP.replace(min_dash_power=-100.0)
    eff = dash_accel(player(), -50, 0.0, sp)  # backward: consumes 2 * 50
    np.testing.assert_allclose(eff.accel, [-50 * 0.006, 0.0])
    assert eff.stamina == 8000 - 100
    eff = dash_accel(player(stamina=10.0), -50, 0.0, sp)  # 2*50 limited to 10 + 50: power -30
    np.testing.assert_allclose(eff.accel, [-30 * 0.006, 0.0])


def test_stamina_recovery_thresholds():
    st = update_stamina(player(stamina=2400.0, effort=1.0, recovery=1.0))
    assert st.recovery == pytest.approx(0.998) and st.effort == pytest.approx(0.995)
    assert st.stamina == pytest.approx(2400 + 0.998 * 45)
    st = update_stamina(player(stamina=2401.0, effort=1.0, recovery=1.0))
    assert st.recovery == 1.0 and st.effort == 1.0 and st.stamina == 2446.0
    st = update_stamina(player(stamina=100.0, effort=0.6, recovery=0.5))  # floors
    assert st.recovery == 0.5 and st.effort == 0.6 and st.stamina == pytest.approx(122.5)
    st = update_stamina(player(stamina=4800.0, effort=0.9))  # effort_inc_thr 0.6 * 8000
    assert st.effort == pytest.approx(0.91)
    st = update_stamina(player(stamina=4799.0, effort=0.9))
    assert st.effort == 0.9
    st = update_stamina(player(stamina=4800.0, effort=0.995))
    assert st.effort == 1.0  # effort_max
    st = update_stamina(player(stamina=7990.0))  # never above stamina_max
    assert st.stamina == 8000.0 and st.capacity == 130600 - 10
    st = update_stamina(player(stamina=5000.0, capacity=12.0))
    assert st.stamina == 5012.0 and st.capacity == 0.0
    st = update_stamina(player(stamina=5000.0, capacity=0.0))
    assert st.stamina == 5000.0
    t7 = TRANSCRIPT_PLAYER_TYPES[7]  # effort_min 0.41156, stamina_inc_max 46.794
    st = update_stamina(player(stamina=100.0, effort=0.413, recovery=0.5), SP, t7)
    assert st.effort == pytest.approx(0.41156) and st.stamina == pytest.approx(100 + 0.5 * 46.794)


# ------------------------------------------------------------------ turn

def test_turn_at_speed_inertia():
    assert turn_angle(D(180), 0.0) == pytest.approx(D(180))
    assert turn_angle(D(180), 0.5) == pytest.approx(D(180) / 3.5)
    assert turn_angle(D(270), 0.0) == pytest.approx(D(180))  # maxmoment
    assert turn_angle(D(-60), 0.2, SP, TRANSCRIPT_PLAYER_TYPES[3]) == pytest.approx(
        D(-60) / (1 + 2.78206 * 0.2))
    p = player(vx=0.3, body=D(170))
    p1, _ = apply_commands(p, ball(), KIND_TURN, D(60), 0.0)
    assert p1.body == pytest.approx(normalize_angle(D(170) + D(60) / 2.5))
    assert p1.body < 0  # wrapped into [-pi, pi]
    np.testing.assert_allclose(p1.pos, [0.3, 0.0])  # a turn does not stop the player
    np.testing.assert_allclose(p1.vel, [0.12, 0.0])


# ------------------------------------------------------------------ kick

def test_kick_at_edge_of_kickable_area():
    ka = PT.kickable_area()
    p = player()
    edge = ball(ka, 0.0)
    assert kickable(p, edge) and not kickable(p, ball(ka + 1e-6, 0.0))
    # dist_ball = kickable_margin: rate = 0.027 * (1 - 0.25) at the edge
    assert kick_power_rate(p, edge) == pytest.approx(0.027 * 0.75)
    np.testing.assert_allclose(kick_accel(p, edge, 100, 0.0), [2.025, 0.0])
    mid = ball(0.3 + 0.085 + 0.35, 0.0)  # half the margin away
    assert kick_power_rate(p, mid) == pytest.approx(0.027 * (1 - 0.125))
    np.testing.assert_allclose(kick_accel(p, ball(ka + 0.01, 0.0), 100, 0.0), [0.0, 0.0])


def test_kick_direction_penalty():
    touching = 0.3 + 0.085
    p = player(body=D(30))
    side = ball(touching * math.cos(D(120)), touching * math.sin(D(120)))  # 90 deg off the body
    assert kick_power_rate(p, side) == pytest.approx(0.027 * (1 - 0.125))
    behind = ball(touching * math.cos(D(-150)), touching * math.sin(D(-150)))  # 180 deg
    assert kick_power_rate(p, behind) == pytest.approx(0.027 * 0.75)
    # direction relative to the body, power clipped to maxpower 100
    acc = kick_accel(p, side, 150, D(60))
    np.testing.assert_allclose(acc, [0.0, 100 * 0.027 * 0.875], atol=1e-12)
    het = TRANSCRIPT_PLAYER_TYPES[5]  # kickable_margin 0.794751
    b = ball(0.3 + 0.085 + 0.5, 0.0)
    assert kick_power_rate(player(), b, SP, het) == pytest.approx(
        0.027 * (1 - 0.25 * 0.5 / 0.794751))


def test_ball_accel_and_speed_caps():
    p = player()
    b = ball(0.385, 0.0, vx=1.0)  # touching, moving
    acc = kick_accel(p, b, 100, 0.0)
    np.testing.assert_allclose(acc, [2.7, 0.0])
    _, b1 = step(p, b, ZERO2, acc)
    np.testing.assert_allclose(b1.pos, [0.385 + 3.0, 0.0])  # 1 + 2.7 capped at 3
    np.testing.assert_allclose(b1.vel, [3.0 * 0.94, 0.0])
    _, b1 = step(p, ball(10.0, 0.0), ZERO2, [4.0, 3.0])  # accel 5 capped at 2.7
    np.testing.assert_allclose(b1.pos, [10 + 2.7 * 0.8, 2.7 * 0.6])


def test_player_speed_cap_only_when_accelerated():
    p = player(vx=1.0)
    eff = dash_accel(p, 100, 0.0)
    p1, _ = step(p, ball(), eff.accel, ZERO2)
    np.testing.assert_allclose(p1.pos, [1.05, 0.0])
    np.testing.assert_allclose(p1.vel, [1.05 * 0.4, 0.0])
    p1, _ = step(player(vx=1.5), ball(), ZERO2, ZERO2)  # MPObject::_inc: no accel, no cap
    np.testing.assert_allclose(p1.pos, [1.5, 0.0])


def test_decay_over_ten_cycles():
    p, b = player(vx=0.5, y=10.0), ball(vx=2.0)
    for _ in range(10):
        p, b = step(p, b, ZERO2, ZERO2)
    np.testing.assert_allclose(b.vel, [2.0 * 0.94 ** 10, 0.0])
    np.testing.assert_allclose(b.pos, [5.0 + 2.0 * (1 - 0.94 ** 10) / 0.06, 0.0])
    np.testing.assert_allclose(p.vel, [0.5 * 0.4 ** 10, 0.0])
    np.testing.assert_allclose(p.pos, [0.5 * (1 - 0.4 ** 10) / 0.6, 10.0])
    pos, vel = ball_trajectory(ball(vx=2.0), 10)
    assert pos.shape == (10, 2)
    np.testing.assert_allclose(pos[-1], b.pos)
    np.testing.assert_allclose(vel[-1], b.vel)


# ------------------------------------------------------------------ collisions

def test_ball_player_collision():
    p = player()
    b = ball(1.0, 0.0, vx=-0.8)
    p1, b1 = step(p, b, ZERO2, ZERO2)
    # after _inc the ball is at 0.2 (overlap < 0.385): both pushed from the midpoint 0.1
    half = (0.3 + 0.085) / 2 + 1e-10
    np.testing.assert_allclose(b1.pos, [0.1 + half, 0.0])
    np.testing.assert_allclose(p1.pos, [0.1 - half, 0.0])
    np.testing.assert_allclose(b1.vel, [-0.8 * 0.94 * -0.1, 0.0])
    np.testing.assert_allclose(p1.vel, [0.0, 0.0])
    # no collision when they only touch
    _, b2 = step(p, ball(1.0, 0.0, vx=-(1.0 - 0.39)), ZERO2, ZERO2)
    np.testing.assert_allclose(b2.vel, [-(0.61) * 0.94, 0.0])


def test_coincident_ball_and_player_are_separated():
    p1, b1 = step(player(1.0, 1.0), ball(1.0, 1.0), ZERO2, ZERO2)
    half = (0.3 + 0.085) / 2 + 1e-10  # noise off: the server's random angle is taken as 0
    np.testing.assert_allclose(b1.pos, [1.0 + half, 1.0])
    np.testing.assert_allclose(p1.pos, [1.0 - half, 1.0])
    p2, b2 = step(player(1.0, 1.0), ball(1.0, 1.0), ZERO2, ZERO2, rng=np.random.default_rng(0))
    assert np.linalg.norm(b2.pos - p2.pos) == pytest.approx(2 * half)


def test_player_player_collision_and_two_players():
    a = player(0.0, 0.0, vx=0.3)
    d = player(0.7, 0.0, vx=-0.2)
    (a1, d1), b1 = step_players([a, d], [PT, PT], ball(20.0, 0.0), [ZERO2, ZERO2], ZERO2)
    # after _inc: 0.3 and 0.5, overlap (< 0.6): pushed to mid 0.4 -+ 0.3
    np.testing.assert_allclose(a1.pos, [0.4 - 0.3 - 1e-10, 0.0])
    np.testing.assert_allclose(d1.pos, [0.4 + 0.3 + 1e-10, 0.0])
    np.testing.assert_allclose(a1.vel, [0.3 * 0.4 * -0.1, 0.0])
    np.testing.assert_allclose(d1.vel, [-0.2 * 0.4 * -0.1, 0.0])
    np.testing.assert_allclose(b1.pos, [20.0, 0.0])


# ------------------------------------------------------------------ tackle

def test_tackle_probability_and_accel():
    p = player(body=D(90))
    ahead = ball(0.0, 1.0)  # 1 m in front of the body
    assert tackle_probability(p, ahead) == pytest.approx(1 - 0.5 ** 6)
    off = ball(0.5, 1.0)  # (x, y) = (1, -0.5) in the body frame
    assert tackle_probability(p, off) == pytest.approx(1 - 0.5 ** 6 - 0.4 ** 6)
    assert tackle_probability(p, ball(0.0, -0.5)) == 0.0  # behind: tackle_back_dist 0
    assert tackle_probability(p, ball(0.0, 2.01)) == 0.0
    assert tackle_probability(p, ahead, foul=True) == pytest.approx(1 - 0.5 ** 10)
    sp = SP.replace(tackle_back_dist=1.0)
    assert tackle_probability(p, ball(0.0, -0.5), sp) == pytest.approx(1 - 0.5 ** 6)
    np.testing.assert_allclose(tackle_accel(p, ahead, 0.0), [0.0, 2.7], atol=1e-12)
    # angle 90: (0 + 100 * (1 - 0.5)) * 0.027; ball 90 deg off the body: * (1 - 0.25)
    np.testing.assert_allclose(tackle_accel(p, ahead, D(90)), [-1.35, 0.0], atol=1e-12)
    np.testing.assert_allclose(tackle_accel(p, ball(1.0, 0.0), 0.0), [0.0, 2.7 * 0.75],
                               atol=1e-12)


# ------------------------------------------------------------------ batches

def _random_batch(rng, n):
    types = stack_player_types(TRANSCRIPT_PLAYER_TYPES, rng.integers(0, 18, n))
    pl = PlayerState.create(rng.uniform(-1, 1, (n, 2)), rng.uniform(-0.5, 0.5, (n, 2)),
                            rng.uniform(-math.pi, math.pi, n), rng.uniform(0, 8000, n),
                            rng.uniform(0.6, 1.0, n), rng.uniform(0.5, 1.0, n),
                            rng.uniform(0, 130600, n))
    bl = BallState.create(pl.pos + rng.uniform(-1.2, 1.2, (n, 2)), rng.uniform(-1, 1, (n, 2)))
    kind = rng.integers(0, 4, n)
    a1 = np.where(kind == KIND_TURN, rng.uniform(-math.pi, math.pi, n), rng.uniform(-10, 110, n))
    a2 = rng.uniform(-math.pi, math.pi, n)
    return pl, bl, kind, a1, a2, types


def _type_at(types: PlayerType, i: int) -> PlayerType:
    return PlayerType(**{k: float(np.asarray(v)[i]) for k, v in vars(types).items()})


def test_batch_equals_one_by_one_with_heterogeneous_types():
    rng = np.random.default_rng(1)
    n = 64
    pl, bl, kind, a1, a2, types = _random_batch(rng, n)
    p1, b1 = apply_commands(pl, bl, kind, a1, a2, SP, types)
    assert p1.pos.shape == (n, 2) and p1.stamina.shape == (n,)
    collided = 0
    for i in range(n):
        pi, bi = apply_commands(pl[i], bl[i], int(kind[i]), a1[i], a2[i], SP, _type_at(types, i))
        for f in ("pos", "vel", "body", "stamina", "effort", "recovery", "capacity"):
            np.testing.assert_allclose(getattr(p1, f)[i], getattr(pi, f), rtol=0, atol=1e-12,
                                       err_msg=f"{f} of state {i}")
        np.testing.assert_allclose(b1.pos[i], bi.pos, atol=1e-12)
        np.testing.assert_allclose(b1.vel[i], bi.vel, atol=1e-12)
        collided += bool(np.dot(b1.vel[i], bl.vel[i]) < 0)
    assert collided > 0  # the batch exercised the collision path
    # the (B, C) candidate layout gives the same as the flat batch
    cand = apply_commands(pl[:, None], bl[:, None], np.stack([kind, kind], 1),
                          np.stack([a1, a1], 1), np.stack([a2, a2], 1), SP,
                          stack_player_types(TRANSCRIPT_PLAYER_TYPES,
                                             np.asarray(types.id, dtype=int)[:, None]))
    assert cand[0].pos.shape == (n, 2, 2)
    np.testing.assert_allclose(cand[0].pos[:, 1], p1.pos, atol=1e-12)
    np.testing.assert_allclose(cand[1].vel[:, 0], b1.vel, atol=1e-12)


def test_apply_commands_kinds_match_the_single_functions():
    p = player(vx=0.2, vy=0.1, body=D(20), stamina=5000.0)
    b = ball(0.6, 0.2, vx=0.3)
    kind = np.array([KIND_NONE, KIND_DASH, KIND_TURN, KIND_KICK])
    p1, b1 = apply_commands(p, b, kind, np.array([0.0, 70.0, D(40), 60.0]),
                            np.array([0.0, D(30), 0.0, D(-45)]))
    eff = dash_accel(p, 70, D(30))
    pd, bd = step(p.replace(stamina=eff.stamina), b, eff.accel, ZERO2)
    np.testing.assert_allclose(p1.pos[1], pd.pos)
    assert p1.stamina[1] == pd.stamina and p1.stamina[0] == update_stamina(p).stamina
    pk, bk = step(p, b, ZERO2, kick_accel(p, b, 60, D(-45)))
    np.testing.assert_allclose(b1.pos[3], bk.pos)
    np.testing.assert_allclose(b1.pos[0], b1.pos[1])  # no kick: the ball just rolls
    assert p1.body[2] == pytest.approx(D(20) + turn_angle(D(40), math.hypot(0.2, 0.1)))
    np.testing.assert_allclose(p1.body[[0, 1, 3]], D(20))
    with pytest.raises(ValueError, match="kind"):
        apply_commands(p, b, 4, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"\(\.\.\., 2\)"):
        BallState(np.zeros(3), np.zeros(3))


def test_noise_off_is_deterministic_noise_on_within_bounds():
    rng = np.random.default_rng(7)
    n = 2000
    pl, bl, kind, a1, a2, types = _random_batch(rng, n)
    bl = BallState.create(pl.pos + [5.0, 0.0], bl.vel)  # no collisions, no kicks
    kind = np.where(kind == KIND_KICK, KIND_DASH, kind)
    r1 = apply_commands(pl, bl, kind, a1, a2, SP, types)
    r2 = apply_commands(pl, bl, kind, a1, a2, SP, types)
    np.testing.assert_array_equal(r1[0].pos, r2[0].pos)
    np.testing.assert_array_equal(r1[1].pos, r2[1].pos)
    noisy = apply_commands(pl, bl, kind, a1, a2, SP, types, rng=np.random.default_rng(3))
    # MPObject::noise: |pos_noisy - pos_clean| <= rand * |vel before noise|
    pre_b = np.linalg.norm(bl.vel, axis=-1)
    db = np.linalg.norm(noisy[1].pos - r1[1].pos, axis=-1)
    assert np.all(db <= SP.ball_rand * pre_b + 1e-12)
    assert db.max() > 0.5 * SP.ball_rand * pre_b.max()
    pre_p = np.linalg.norm(r1[0].pos - pl.pos, axis=-1)  # |vel after accel and cap|
    dp = np.linalg.norm(noisy[0].pos - r1[0].pos, axis=-1)
    assert np.all(dp <= SP.player_rand * pre_p + 1e-12) and np.any(dp > 0.05 * pre_p)
    turned = kind == KIND_TURN
    dt = np.abs(normalize_angle(noisy[0].body - pl.body))
    ct = np.abs(normalize_angle(r1[0].body - pl.body))
    assert np.all(dt[turned] <= ct[turned] * (1 + SP.player_rand) + 1e-12)
    assert np.all(dt[turned] >= ct[turned] * (1 - SP.player_rand) - 1e-12)
    # kick noise: at most kick_rand * power/100 * (pos_rate + speed_rate) <= 2 * kick_rand
    p0 = player()
    b0 = BallState.create(np.broadcast_to([0.5, 0.0], (n, 2)), np.zeros((n, 2)))
    clean = kick_accel(p0, b0, 100, 0.0)
    dk = np.linalg.norm(kick_accel(p0, b0, 100, 0.0, rng=np.random.default_rng(5)) - clean, axis=-1)
    bound = 0.1 * (0.5 + 0.25 * 0.115 / 0.7 + 0.5)
    assert np.all(dk <= bound + 1e-12) and dk.max() > 0.9 * bound


# ------------------------------------------------------------------ field

def test_field_in_field_and_goal():
    pts = np.array([[52.5, 0], [52.5 + 0.085, 33.0], [52.6, 0.0], [0.0, -34.09], [0.0, 34.08]])
    np.testing.assert_array_equal(in_field(pts), [True, True, False, False, True])
    prev = np.array([[52.0, 0.0], [52.0, 6.0], [52.0, 8.0], [-52.0, -1.0], [52.0, 0.0]])
    cur = np.array([[53.0, 0.0], [53.0, 8.0], [53.0, 8.0], [-53.0, -1.0], [52.5, 0.0]])
    # second: y at the line x = 52.585 is 6 + 2 * 0.585 = 7.17 > 7.07 (post) -> no goal
    np.testing.assert_array_equal(goal_crossed(prev, cur), [1, 0, 0, -1, 0])
    prev2 = np.array([[52.0, 6.0]])
    cur2 = np.array([[53.0, 7.0]])  # y at the line: 6.585 <= 7.07
    np.testing.assert_array_equal(goal_crossed(prev2, cur2), [1])


# ------------------------------------------------------------------ the real server

SENSE_STAMINA = re.compile(r"recv \(sense_body (\d+) .*?\(stamina ([\d.e+-]+) ([\d.e+-]+) "
                           r"([\d.e+-]+)\)")


def _transcript_cycles():
    """Per cycle T: A's body command after sense_body T, A's (stamina, effort, capacity),
    the trainer's commands after see_global T, and see_global's ball and A."""
    cmds, stamina = {}, {}
    cur = None
    for ln in (TRANSCRIPTS / "player_A.txt").read_text().splitlines():
        m = SENSE_STAMINA.match(ln)
        if m:
            cur = int(m.group(1))
            stamina[cur] = tuple(float(v) for v in m.group(2, 3, 4))
        elif ln.startswith("send ") and cur is not None:
            for name, args in re.findall(r"\((\w+)([^()]*)\)", ln):
                if name in ("dash", "turn", "kick", "tackle", "move", "catch") and cur not in cmds:
                    cmds[cur] = (name, [float(v) for v in args.split()])
    trainer, world = {}, {}
    cur = None
    for ln in (TRANSCRIPTS / "trainer.txt").read_text().splitlines():
        m = re.match(r"recv \(see_global (\d+) ", ln)
        if m:
            cur = int(m.group(1))
            b = re.search(r"\(\(b\) ([^)]*)\)", ln).group(1).split()
            a = re.search(r'\(\(p "TeamA" 1\) ([^)]*)\)', ln).group(1).split()
            world[cur] = ([float(v) for v in b], [float(v) for v in a[:6]])
        elif ln.startswith("send ") and cur is not None and "(done)" not in ln:
            trainer.setdefault(cur, []).append(ln)
    return cmds, stamina, trainer, world


def _disturbed(t, cmds, trainer):
    trainer_acts = r"move|recover|change_mode|change_player_type"
    return (any(re.search(trainer_acts, c) for c in trainer.get(t, []))
            or cmds.get(t, ("",))[0] in ("tackle", "move", "catch"))


@needs_transcripts
def test_stamina_replays_the_real_server_exactly():
    cmds, stamina, trainer, _ = _transcript_cycles()
    first_tackle = min(t for t, c in cmds.items() if c[0] == "tackle")
    checked = dashes = 0
    for t in range(1, first_tackle):
        if t + 1 not in stamina or _disturbed(t, cmds, trainer):
            continue
        st, eff, cap = stamina[t]
        assert st > SP.recover_dec_thr * SP.stamina_max  # so recovery stayed 1
        p = player(-20.0, 0.0, stamina=st, effort=eff, capacity=cap)
        name, args = cmds.get(t, ("none", []))
        kind = {"dash": KIND_DASH, "turn": KIND_TURN, "kick": KIND_KICK}.get(name, KIND_NONE)
        a1 = args[0] if args else 0.0
        a1 = D(a1) if kind == KIND_TURN else a1
        a2 = D(args[1]) if len(args) > 1 else 0.0
        p1, _ = apply_commands(p, ball(20.0, 0.0), kind, a1, a2)
        np.testing.assert_allclose([p1.stamina, p1.effort, p1.capacity], stamina[t + 1],
                                   rtol=1e-5, err_msg=f"cycle {t} {name} {args}")
        checked += 1
        dashes += kind == KIND_DASH
    assert checked > 60 and dashes > 30


@needs_transcripts
def test_motion_matches_the_real_server_within_its_noise():
    cmds, stamina, trainer, world = _transcript_cycles()
    first_tackle = min(t for t, c in cmds.items() if c[0] == "tackle")
    n_player = n_ball = n_turn = n_kick = 0
    for t in range(1, first_tackle):
        if t + 1 not in world or _disturbed(t, cmds, trainer):
            continue
        (bx, by, bvx, bvy), (ax, ay, avx, avy, abody, _) = world[t]
        (bx1, by1, bvx1, bvy1), (ax1, ay1, avx1, avy1, abody1, _) = world[t + 1]
        if math.hypot(bx1 - ax1, by1 - ay1) < 0.6:
            continue  # a collision may have happened
        name, args = cmds.get(t, ("none", []))
        p = player(ax, ay, avx, avy, D(abody), effort=stamina[t][1])
        b = ball(bx, by, bvx, bvy)
        tol = 2e-4  # see_global prints 6 significant digits
        if name in ("none", "dash"):
            acc = dash_accel(p, args[0], D(args[1]) if len(args) > 1 else 0.0).accel \
                if name == "dash" else ZERO2
            # pos(t+1) - pos(t) = vel(t+1) / decay, exactly (noise enters before the move)
            np.testing.assert_allclose([ax1 - ax, ay1 - ay], np.array([avx1, avy1]) / 0.4,
                                       atol=tol * 3)
            pre = np.array([avx, avy]) + acc
            miss = math.hypot(ax1 - ax - pre[0], ay1 - ay - pre[1])
            # the body angle is printed in whole degrees: +-0.5 deg of the accel direction
            assert miss <= SP.player_rand * np.linalg.norm(pre) + 0.6 * D(0.5) + tol, (t, name)
            n_player += 1
        elif name == "turn":
            want = math.degrees(turn_angle(D(args[0]), math.hypot(avx, avy)))
            got = (abody1 - abody + 180) % 360 - 180
            assert abs(got - want) <= SP.player_rand * abs(want) + 1.0, (t, got, want)
            n_turn += 1
        kick = name == "kick"
        bacc = kick_accel(p, b, args[0], D(args[1])) if kick else ZERO2
        np.testing.assert_allclose([bx1 - bx, by1 - by], np.array([bvx1, bvy1]) / 0.94, atol=tol)
        pre = np.array([bvx, bvy]) + bacc
        miss = math.hypot(bx1 - bx - pre[0], by1 - by - pre[1])
        kick_noise = 2 * 0.1 * args[0] / 100 + 0.6 * D(0.5) if kick else 0.0
        assert miss <= SP.ball_rand * (np.linalg.norm(pre) + kick_noise) + kick_noise + tol, t
        n_ball += 1
        n_kick += kick
    assert n_player > 30 and n_ball > 40 and n_turn > 5 and n_kick >= 2


def test_tackle_probability_from_is_tackle_probability_on_floats():
    import numpy as np
    from agent import physics
    rng = np.random.default_rng(4)
    pos, ball = rng.uniform(-2, 2, (50, 2)), rng.uniform(-2, 2, (50, 2))
    body = rng.uniform(-3.2, 3.2, 50)
    want = physics.tackle_probability(physics.PlayerState.create(pos, body=body),
                                      physics.BallState.create(ball))
    got = [physics.tackle_probability_from(p[0], p[1], b, q[0], q[1])
           for p, b, q in zip(pos, body, ball)]
    assert np.allclose(got, want) and (np.asarray(want) > 0).sum() >= 5
