"""The ball filter (`agent.world.ball_filter`): its covariance algebra against the textbook
Kalman filter in matrices, and the world model's ball velocity after our own noisy kicks on the
mock server (noise on), seen without velocity (the close circle)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent import physics
from agent import protocol as P
from agent.commands import Dash, Kick, Turn
from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP
from agent.world.ball_filter import (BallCovariance, ball_rand_var, kick_noise_var,
                                     seen_pos_var, seen_vel_var)
from agent.world.model import WorldModel


def test_the_covariance_is_the_kalman_filters_in_matrices():
    """Steps, velocity noise and position / velocity sightings in a random order: the
    per-axis covariance and gains equal P = F P F' + Q and K = P H' / (H P H' + R)."""
    rng = np.random.default_rng(1)
    decay = 0.94
    cov = BallCovariance.seen(0.01)
    p = np.diag([0.01, 0.25])
    for _ in range(200):
        op = rng.integers(3)
        if op == 0:
            q = float(rng.uniform(0, 0.01))
            cov.add_velocity_noise(q)
            cov.step(decay)
            f = np.array([[1.0, 1.0], [0.0, decay]])
            p = f @ (p + np.diag([0.0, q])) @ f.T
        else:
            r = float(rng.uniform(1e-4, 1e-2))
            h = np.array([[1.0, 0.0]]) if op == 1 else np.array([[0.0, 1.0]])
            k = p @ h.T / (h @ p @ h.T + r)
            got = cov.observe_position(r) if op == 1 else cov.observe_velocity(r)
            assert got == pytest.approx(tuple(k[:, 0]), rel=1e-9, abs=1e-15)
            p = (np.eye(2) - k @ h) @ p
        assert (cov.pp, cov.pv, cov.vv) == pytest.approx((p[0, 0], p[0, 1], p[1, 1]),
                                                         rel=1e-9, abs=1e-15)
        assert cov.pp > 0 and cov.vv > 0 and cov.pv * cov.pv <= cov.pp * cov.vv * (1 + 1e-9)


def test_the_noises_are_the_servers():
    """A kick's noise, ball_rand's, the sightings' rounding: their variances per axis, drawn
    as the server draws them (``Player::kick``, ``MPObject::noise``, ``QuantizeObservation``)."""
    rng = np.random.default_rng(2)
    n = 200_000
    r, a = rng.uniform(0, 0.15, n), rng.uniform(-math.pi, math.pi, n)
    assert np.var(r * np.cos(a)) == pytest.approx(kick_noise_var(0.15), rel=0.02)
    assert ball_rand_var(2.0, 0.05) == pytest.approx(kick_noise_var(0.1))
    # the distance of a ball 0.5-3 m away, rounded as the server rounds it
    d = rng.uniform(0.5, 3.0, n)
    qd = np.round(np.exp(np.round(np.log(d) / 0.1) * 0.1) / 0.1) * 0.1
    radial = (qd - d) ** 2
    for lo, hi in ((0.5, 1.0), (2.0, 3.0)):
        s = (d >= lo) & (d < hi)
        model = np.mean([2 * seen_pos_var(x) - (x * math.radians(1)) ** 2 / 12 for x in d[s][:2000]])
        assert radial[s].mean() == pytest.approx(model, rel=0.15)
    assert seen_vel_var(3.0, 0.5) > seen_vel_var(1.0, 0.5) > seen_vel_var(1.0, 0.0) > 0


def _kick_and_follow(noise: tuple[float, float], neck_deg: float, cycles: int = 5):
    """Our player (at rest at the origin, facing +x, its head turned ``neck_deg``) kicks the
    ball 0.6 m ahead with power 40 and the kick's noise ``noise`` (m/cycle, added to the
    acceleration as ``Player::kick`` adds it) and runs after it; the mock simulator's sense_body
    and see each cycle (the server's rounding, no other noise) feed our world model. Returns
    per cycle after the kick (the world model's ball velocity error, the noiseless kick's
    error: |noise| x decay^k, the ball felt without velocity)."""
    from tests.mock import body as body_mod, see as see_mod
    from tests.mock.sim import Simulator
    from tests.mock.state import Ball, Player, World
    import random
    world = World(play_mode="play_on")
    me = Player(side="l", unum=1, team="TeamA", ptype=PT)
    me.neck = me.neck_c = math.radians(neck_deg)
    world.players.append(me)
    world.ball = Ball(0.6, 0.0)
    sim = Simulator(world, noise=False)
    w = WorldModel("TeamA")
    w.update(P.Init("l", 1, "play_on"))
    rng = random.Random(0)
    out = []
    for t in range(3 + cycles):
        world.time = t
        w.update(P.parse(body_mod.sense_body(me, t)))
        see = P.parse(see_mod.see(world, me, rng))
        w.update(see)
        if t > 3:
            b = world.ball
            felt = (see.ball is None or see.ball.dist_chg is None) and \
                any(c.kind == "B" for c in see.close)
            out.append((math.hypot(w.ball.vx - b.vx, w.ball.vy - b.vy),
                        math.hypot(*noise) * SP.ball_decay ** (t - 3), felt))
        cmd = Kick(40.0, 0.0) if t == 3 else Dash(100.0) if t > 3 else Turn(0.0)
        if isinstance(cmd, Kick):
            sim.kick(me, cmd.power, math.degrees(cmd.direction))
            world.ball.ax += noise[0]
            world.ball.ay += noise[1]
        elif isinstance(cmd, Dash):
            sim.dash(me, cmd.power, 0.0)
        else:
            sim.turn(me, 0.0)
        w.note_commands([cmd])
        sim.step()
    return out


def test_own_noisy_kicks_felt_in_the_close_circle_are_corrected_by_the_sightings():
    """Kick noise the model could not predict (0.05 m/cycle, near the kick's bound, in 8
    directions): with the ball felt behind the head (the close circle: position, no velocity),
    the sightings take a share of it out of the velocity where the noiseless prediction would
    keep it all: on average under 0.85 of it after one sighting, under 0.6 after two to four
    (the distance's rounding, 0.1 m and 5%, is as large as the noise). In the view cone the
    seen velocity (its dist_chg scaled by the noisy distance) leaves under half."""
    felt, cone = [], []
    for a in np.radians(np.arange(0, 360, 45) + 10):
        noise = (0.05 * math.cos(a), 0.05 * math.sin(a))
        rows = _kick_and_follow(noise, 90.0)
        assert all(f for _, _, f in rows) and len(rows) == 4
        felt.append([err / free for err, free, _ in rows])
        rows = _kick_and_follow(noise, 0.0)
        assert not any(f for _, _, f in rows)
        cone.append([err / free for err, free, _ in rows])
    felt, cone = np.array(felt), np.array(cone)
    assert felt[:, 0].mean() < 0.85 and felt[:, 1:].mean() < 0.6
    assert cone.mean() < 0.5
