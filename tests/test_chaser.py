"""The chaser reference defender (agent.defenders.chaser): its decision on plain states, and one
run against a real rcssserver 19 with fullstate (skipped without a server)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent import physics
from agent.commands import Dash, Kick, Tackle, Turn
from agent.defenders.chaser import (ChaserParams, ChaserState, decide, intercept_point,
                                    state_of, tackle_probability)
from agent.params import DEFAULT_PLAYER_TYPE as PT
from agent.params import DEFAULT_SERVER_PARAMS as SP
from agent.skills.intercept import reach_table

pytest.register_assert_rewrite("realserver")
pytest_plugins = ["realserver"]

AREA = PT.player_size + PT.kickable_margin + SP.ball_size     # 1.085 m


def _s(ball, body=math.pi, pos=(0.0, 0.0), vel=(0.0, 0.0), ball_vel=(0.0, 0.0), attack=math.pi):
    return ChaserState(pos, vel, body, ball, ball_vel, attack)


def test_kicks_at_full_power_towards_its_attack_when_kickable():
    cmd = decide(_s((-0.9, 0.3), body=math.radians(150)))
    assert isinstance(cmd, Kick) and cmd.power == 100.0
    assert cmd.direction == pytest.approx(math.radians(30))         # pi - 150 deg
    cmd = decide(_s((0.5, 0.0), body=0.0, attack=0.0))               # a left-side chaser
    assert isinstance(cmd, Kick) and cmd.direction == pytest.approx(0.0)


def test_tackle_probability_is_the_exponent_6_rule():
    for rx, ry in [(1.0, 0.0), (1.5, 0.5), (1.9, 0.2), (0.3, 1.1), (1.2, -0.9), (2.1, 0.0)]:
        want = 1.0 - ((rx / 2.0) ** 6 + (abs(ry) / 1.25) ** 6)
        assert tackle_probability(rx, ry) == pytest.approx(max(want, 0.0))
    assert tackle_probability(-1.0, 0.0) == 0.0                     # tackle_back_dist 0
    assert tackle_probability(-1.0, 0.0, SP.replace(tackle_back_dist=1.5)) == \
        pytest.approx(1.0 - (1.0 / 1.5) ** 6)
    # the same numbers as agent.physics on arrays
    me = physics.PlayerState.create([0.0, 0.0], body=0.3)
    for b in [(1.2, 0.4), (1.7, -0.2), (0.2, 1.2)]:
        ball = physics.BallState.create(b)
        rx = b[0] * math.cos(0.3) + b[1] * math.sin(0.3)
        ry = -b[0] * math.sin(0.3) + b[1] * math.cos(0.3)
        assert tackle_probability(rx, ry) == pytest.approx(float(physics.tackle_probability(me, ball)))


def test_tackles_at_half_probability_and_not_below():
    # ball straight ahead (body pi: ahead is -x), beyond the kickable area
    x50 = 2.0 * 0.5 ** (1 / 6)                       # p = 0.5 exactly at 1.782 m
    cmd = decide(_s((-(x50 - 0.01), 0.0)))
    assert isinstance(cmd, Tackle) and cmd.direction == pytest.approx(0.0)
    assert not isinstance(decide(_s((-(x50 + 0.02), 0.0))), Tackle)
    # sideways: |y| 1.1 at x 1.2 -> p = 1 - (0.6^6 + 0.88^6) = 0.49: no tackle
    assert tackle_probability(1.2, 1.1) < 0.5 and not isinstance(decide(_s((-1.2, 1.1))), Tackle)
    assert tackle_probability(1.2, 0.95) > 0.5 and isinstance(decide(_s((-1.2, 0.95))), Tackle)
    # behind the body: never (tackle_back_dist 0), even close
    assert not isinstance(decide(_s((1.3, 0.0))), Tackle)
    # the tackle goes towards its attack as far as its front half allows
    cmd = decide(_s((1.5, 0.0), body=0.0))           # faces +x, attacks -x
    assert isinstance(cmd, Tackle) and cmd.direction == pytest.approx(math.pi / 2)


def test_turns_beyond_25_degrees_dashes_within():
    for deg, want in [(10, Dash), (24, Dash), (26, Turn), (90, Turn), (-30, Turn), (-20, Dash)]:
        a = math.pi + math.radians(deg)
        cmd = decide(_s((10 * math.cos(a), 10 * math.sin(a))))
        assert isinstance(cmd, want), (deg, cmd)
        if want is Dash:     # full power, v19 dash direction towards the point
            assert cmd.power == 100.0 and cmd.direction == pytest.approx(math.radians(deg), abs=1e-9)
        else:                # the moment corrected for inertia (standing: none)
            assert cmd.moment == pytest.approx(math.radians(deg), abs=1e-9)
    # the threshold is a parameter
    assert isinstance(decide(_s((-10.0, 3.0)), params=ChaserParams(turn_threshold=math.radians(10))), Turn)


def test_intercept_point_is_the_earliest_reachable_point_of_the_free_path():
    s = _s((-8.0, 0.0), ball_vel=(1.0, 0.0))          # ball rolling at it from 8 m
    ic = intercept_point(s)
    reach = reach_table(PT, 50)
    pos, _ = physics.ball_trajectory(physics.BallState.create((-8.0, 0.0), (1.0, 0.0)), 50)
    d = np.hypot(pos[:, 0], pos[:, 1])
    k = int(np.argmax(d <= reach[1:] + AREA)) + 1      # no turn needed: facing it
    assert ic.k == k and ic.reachable and not ic.turn_first
    assert ic.point == pytest.approx(tuple(pos[k - 1]))
    # the same ball behind the chaser: a turn cycle first, so one cycle less of dashing
    back = intercept_point(_s((8.0, 0.0), ball_vel=(-1.0, 0.0)))
    assert back.turn_first
    d2 = np.hypot(*(physics.ball_trajectory(physics.BallState.create((8.0, 0.0), (-1.0, 0.0)),
                                            50)[0] - 0.0).T)
    k2 = next(k for k in range(1, 51) if d2[k - 1] <= reach[k - 1] + AREA)
    assert back.k == k2
    # a ball too fast to catch: the horizon, not reachable
    far = intercept_point(_s((-5.0, 0.0), ball_vel=(-3.0, 0.0)), params=ChaserParams(horizon=10))
    assert far.k == 10 and not far.reachable


def test_the_dash_is_aimed_for_its_own_drift():
    """Moving sideways, the chaser aims at the point less its drift (it would pass it)."""
    s = _s((-10.0, 0.0), vel=(0.0, 0.5))
    ic = intercept_point(s)
    assert ic.aim[1] < ic.point[1]                  # aims to the -y side of the ball
    cmd = decide(s)
    assert isinstance(cmd, Dash) and cmd.direction > 0.0   # body pi: -y is to its right (+dir)


def test_state_of_a_captured_fullstate():
    from pathlib import Path
    from agent.protocol import parse
    text = next(ln for ln in (Path(__file__).parent / "data" / "fullstate_v19.txt").read_text()
                .splitlines() if ln.startswith("(fullstate 2 ") and "(movable 4)" in ln)
    s = state_of(parse(text), "r", 2)
    assert s.pos == (10.0, 5.0) and s.attack == math.pi
    assert s.body == pytest.approx(math.radians(-150)) and s.ball_pos == (8.34426, 3.8938)
    assert state_of(parse(text), "r", 7) is None


def test_decide_is_fast():
    import time
    s = _s((-8.0, 2.0), ball_vel=(0.6, 0.1), vel=(-0.2, 0.0))
    t0 = time.perf_counter()
    for _ in range(200):
        decide(s)
    assert (time.perf_counter() - t0) / 200 < 2e-3     # ~0.1 ms here; a loose bound for CI


@pytest.mark.realserver
def test_chaser_on_the_real_server_wins_a_standing_ball(real_server_factory):
    """A chaser (side r, fullstate on) and a ball 6 m in front of it: it runs there and kicks
    it towards -x; synch mode, no missed cycle, bye on stop."""
    from agent.defenders.chaser import ChaserThread
    from agent.trainer import Trainer, find
    srv = real_server_factory(synch_mode=True, extra_args=["server::fullstate_r=true"])
    trainer = Trainer(srv.coach_port)
    # a left-side player first, silent (the chaser is then side r)
    import socket
    left = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    left.bind(("127.0.0.1", 0))
    left.settimeout(2.0)
    left.sendto(b"(init Dribblers (version 19))\0", (srv.host, srv.port))
    _, left_addr = left.recvfrom(65536)
    left.setblocking(False)
    ch = ChaserThread("Defenders", srv.port)
    try:
        assert ch.chaser.side == "r"
        trainer.step(2)
        trainer.move_player("Dribblers", 1, -30.0, 20.0)
        trainer.move_player("Defenders", ch.chaser.unum, 0.0, 0.0, 180.0)
        trainer.move_ball(-6.0, 1.0)
        trainer.change_mode("play_on")
        kicked = None
        for _ in range(40):
            try:
                while True:
                    if left.recvfrom(65536)[0].startswith(b"(think)"):
                        left.sendto(b"(done)\0", left_addr)
            except BlockingIOError:
                pass
            seen = trainer.step(1)
            if seen.ball.vx < -1.0:
                kicked = seen
                break
        assert kicked is not None, "the chaser did not kick the ball away"
        me = find(kicked, "Defenders", ch.chaser.unum)
        assert math.hypot(me.x + 6.0, me.y - 1.0) < 2.0
        assert ch.chaser.stats.fullstates > 0 and ch.chaser.synch
        assert ch.chaser.stats.missed == 0
    finally:
        ch.stop()
        trainer.close()
        left.close()
    assert ch.error is None and not ch.thread.is_alive()


def test_go_to_one_is_go_to():
    """The float form gives go_to's command (arrive 0) on random states."""
    from agent.defenders.chaser import go_to_one
    from agent.physics import KIND_DASH, KIND_TURN
    from agent.skills.intercept import go_to
    rng = np.random.default_rng(5)
    for _ in range(300):
        pos, vel, tgt = rng.uniform(-30, 30, 2), rng.uniform(-0.6, 0.6, 2), rng.uniform(-30, 30, 2)
        body = float(rng.uniform(-4, 4))
        kind, a1, a2 = go_to(pos[None], vel[None], np.array([body]), tgt[None], PT,
                             math.radians(25), arrive=0.0)
        cmd = go_to_one(tuple(pos), tuple(vel), body, tuple(tgt), PT, math.radians(25))
        if kind[0] == KIND_TURN:
            assert isinstance(cmd, Turn) and cmd.moment == pytest.approx(a1[0], abs=1e-9)
        else:
            assert kind[0] == KIND_DASH and isinstance(cmd, Dash)
            assert (cmd.power, cmd.direction) == (pytest.approx(a1[0]), pytest.approx(a2[0], abs=1e-9))


def test_chaser_process_is_stopped_by_pid():
    """`ChaserProcess`: the chaser in a process of its own; ``release_time`` is shared with
    it, ``fullstates()`` asks it, ``stop()`` ends it (stats back, no process left)."""
    import os
    from agent.defenders.chaser import ChaserProcess
    from tests.mock import MockServer
    with MockServer() as m:
        ch = ChaserProcess("Defenders", m.player_port)
        try:
            assert ch.unum == 1 and ch.pid != os.getpid()
            ch.release_time = 77
            assert ch.process.apply(_release_of) == 77
            m.step(3)
            assert ch.fullstates() >= 0 and ch.error is None
        finally:
            ch.stop()
    assert not ch.process.process.is_alive() and ch.process.process.exitcode == 0
    with pytest.raises(ProcessLookupError):
        os.kill(ch.pid, 0)


def _release_of(chaser):
    return chaser.release_time
