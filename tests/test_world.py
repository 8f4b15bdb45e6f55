"""agent.localize and agent.world on the real rcssserver 19 transcripts, with the trainer's
see_global (exact positions per cycle) as ground truth, and against the mock server."""
from __future__ import annotations

import logging
import math
import re
import time
from pathlib import Path

import numpy as np
import pytest

from agent import protocol as P
from agent.commands import Command, Dash, Kick, Move, Turn, TurnNeck
from agent.field import FLAGS
from agent.localize import localize, wrap
from agent.world import CONF_DECAY, WorldModel

DATA = Path(__file__).parent / "data" / "transcripts"
_CMD = re.compile(r"\((\w+)((?: [^()\s]+)*)\)")


def _commands(text: str) -> list[Command]:
    """The player commands of one sent datagram as agent.commands objects (the rest dropped)."""
    out: list[Command] = []
    for name, args in _CMD.findall(text):
        try:
            a = [float(x) for x in args.split()]
            if name == "dash":
                out.append(Dash(a[0], math.radians(a[1]) if len(a) > 1 else 0.0))
            elif name == "turn":
                out.append(Turn(math.radians(a[0])))
            elif name == "kick":
                out.append(Kick(a[0], math.radians(a[1])))
            elif name == "move":
                out.append(Move(a[0], a[1]))
            elif name == "turn_neck":
                out.append(TurnNeck(math.radians(a[0])))
        except (IndexError, ValueError):
            pass
    return out


def _truth() -> dict[int, P.SeeGlobal]:
    out: dict[int, P.SeeGlobal] = {}
    for line in (DATA / "trainer.txt").read_text().splitlines():
        if line.startswith("recv (see_global"):
            g = P.parse(line[5:])
            out.setdefault(g.time, g)
    return out


TRUTH = _truth()


def replay(name: str, team: str, on_think=None, note: bool = True) -> WorldModel:
    """Feed a player transcript to a WorldModel: every received message in order, and the
    commands of each cycle (note_commands) when its (done) is sent."""
    w = WorldModel(team)
    pending: list[Command] = []
    for line in (DATA / name).read_text().splitlines():
        if line.startswith("send "):
            pending += _commands(line[5:].split("   [")[0])
            if "(done)" in line:
                if note:
                    w.note_commands(pending)
                pending = []
        elif line.startswith("recv "):
            msg = P.parse(line[5:].replace("\\n", "\n"))
            w.update(msg)
            if isinstance(msg, P.Think) and on_think is not None:
                on_think(w)
    return w


def _ours(g: P.SeeGlobal, team: str, side: str):
    """(x, y, body, vx, vy) of ``team``'s player 1 in the frame of a ``side`` player."""
    p = [q for q in g.players if q.team == team][0]
    s = -1.0 if side == "r" else 1.0
    return (s * p.x, s * p.y, wrap(p.body + (math.pi if s < 0 else 0.0)), s * p.vx, s * p.vy)


@pytest.mark.parametrize("name,team,side", [("player_A.txt", "TeamA", "l"),
                                            ("player_B.txt", "TeamB", "r")])
def test_localization_error_on_real_sees(name, team, side):
    errors = []

    def check(w: WorldModel):
        g = TRUTH.get(w.time)
        if g is None or w.time < 1 or w.see_time != w.time:
            return
        x, y, body, _, _ = _ours(g, team, side)
        errors.append((math.hypot(w.me.x - x, w.me.y - y), abs(wrap(w.me.body - body))))

    w = replay(name, team, check)
    assert w.side == side
    e = np.array(errors)
    assert len(e) >= 45
    assert e[:, 0].max() < 1.0 and math.degrees(e[:, 1].max()) < 5.0
    assert e[:, 0].mean() < 0.3  # measured: 0.04 (A) and 0.12 (B)


def test_right_side_is_mirrored():
    """B stands at (15, -5) in the server's frame facing +x (towards its own goal): in B's
    frame (attacking +x) that is (-15, 5) facing pi; its opponent A is at -(A's position)."""
    seen = {}

    def check(w):
        if w.time == 40 and w.see_time == 40:
            seen["me"] = (w.me.x, w.me.y, w.me.body)
            ob = w.obstacle()
            seen["obstacle"] = (ob.x, ob.y)

    w = replay("player_B.txt", "TeamB", check)
    x, y, body = seen["me"]
    assert (x, y) == pytest.approx((-15.0, 5.0), abs=0.3)
    assert abs(wrap(body - math.pi)) < math.radians(2)
    a = [p for p in TRUTH[40].players if p.team == "TeamA"][0]
    assert seen["obstacle"] == pytest.approx((-a.x, -a.y), abs=1.0)
    assert w.play_mode_side() is None and w.side == "r"


def test_localize_absolute_frame_directly():
    """localize() itself: the absolute frame for both sides, all transcript sees."""
    for name, team in [("player_A.txt", "TeamA"), ("player_B.txt", "TeamB")]:
        for line in (DATA / name).read_text().splitlines():
            if not line.startswith("recv (see "):
                continue
            see = P.parse(line[5:])
            if see.time < 1 or see.time not in TRUTH:
                continue
            p = [q for q in TRUTH[see.time].players if q.team == team][0]
            fix = localize(see.landmarks, see.lines)
            assert math.hypot(fix.pos[0] - p.x, fix.pos[1] - p.y) < 0.5
            assert abs(wrap(fix.face - p.body - p.neck)) < math.radians(1.5)
            assert fix.chi2 < 20 and fix.pos_err < 0.5 and fix.n_landmarks >= 8


def test_localize_edge_cases():
    assert localize([]) is None
    one = [P.SeenLandmark("f c", 10.0, 0.0)]
    assert localize(one) is None  # one flag, no line, no hint: undetermined
    fix = localize(one, face_hint=0.0)
    assert fix.pos == pytest.approx((-10.0, 0.0)) and fix.face == 0.0
    # one flag + the right line (A at (-10, 0) facing 0 sees (l r) at 90 deg)
    fix = localize(one, [P.SeenLine("l r", 62.8, math.radians(90))], face_hint=0.3)
    assert fix.face == pytest.approx(0.0, abs=1e-9) and fix.line == "l r"
    # the line's two readings: from inside the pitch (face -20 deg) or from beyond it
    fix = localize([P.SeenLandmark("g r", 62.2, math.radians(20)),
                    P.SeenLandmark("f r 0", 67.4, math.radians(20))],
                   [P.SeenLine("l r", 66.0, math.radians(-70))])
    assert math.degrees(fix.face) == pytest.approx(-20.0, abs=0.5) and fix.line == "l r"
    # unknown names and dist-less flags are ignored
    assert localize([P.SeenLandmark("f zz", 5.0, 0.0), P.SeenLandmark("f c", None, 0.0)]) is None


def test_localize_is_quantisation_aware_on_synthetic_sees():
    """Exact server quantisation of random poses: errors stay small, near flags weigh more."""
    rng = np.random.default_rng(3)
    names = list(FLAGS)
    errs = []
    for _ in range(200):
        x, y = rng.uniform(-50, 50), rng.uniform(-32, 32)
        face = rng.uniform(-math.pi, math.pi)
        lms = []
        for nme in names:
            fx, fy = FLAGS[nme]
            d = math.hypot(fx - x, fy - y)
            a = wrap(math.atan2(fy - y, fx - x) - face)
            if abs(a) >= math.radians(60) or d > 100:
                continue
            q = math.exp(round(math.log(d + 1e-10) / 0.01) * 0.01)
            lms.append(P.SeenLandmark(nme, round(q / 0.1) * 0.1, math.radians(round(
                math.degrees(a)))))
        if len(lms) < 3:
            continue
        fix = localize(lms)
        errs.append((math.hypot(fix.pos[0] - x, fix.pos[1] - y), abs(wrap(fix.face - face))))
    e = np.array(errs)
    assert len(e) > 150
    assert np.percentile(e[:, 0], 95) < 0.6 and e[:, 0].max() < 1.5
    assert math.degrees(np.percentile(e[:, 1], 95)) < 1.0


def test_tracks_the_kicked_ball():
    """Round 5: A kicks the ball (0.5 m ahead) with power 40, then runs after it. From the
    kick on, every cycle (see or prediction) follows the trainer's exact ball."""
    rows = []

    def check(w):
        g = TRUTH.get(w.time)
        if g is None or not 2 <= w.time <= 30:
            return
        b = w.ball
        rows.append((math.hypot(b.x - g.ball.x, b.y - g.ball.y),
                     math.hypot(b.vx - g.ball.vx, b.vy - g.ball.vy), b.conf, w.time - b.seen_time))

    replay("player_A.txt", "TeamA", check)
    r = np.array(rows)
    assert len(r) == 29
    assert r[:, 0].max() < 0.35 and r[:, 1].max() < 0.06  # measured 0.22 m, 0.03 m/cycle
    assert (r[:, 3] > 0).sum() >= 10  # many of these cycles had no see: predicted
    unseen = r[r[:, 3] == 1]
    assert np.allclose(unseen[:, 2], CONF_DECAY)


def test_own_kick_is_predicted_from_the_counters():
    """Time 2 has no see: the ball estimate there comes from the executed kick (kick counter
    rose) and agent.physics; without the noted commands it would stay at the kick spot."""
    got = {}

    def check(w):
        if w.time == 2:
            got["ball"] = (w.ball.x, w.ball.vx)

    replay("player_A.txt", "TeamA", check)
    with_kick = got.pop("ball")
    replay("player_A.txt", "TeamA", check, note=False)
    without = got["ball"]
    g = TRUTH[2].ball
    assert abs(with_kick[0] - g.x) < 0.1 and abs(with_kick[1] - g.vx) < 0.05
    assert abs(without[0] - g.x) > 0.8


def test_self_velocity_from_sense_body():
    errs = []

    def check(w):
        g = TRUTH.get(w.time)
        if g is None or w.time < 1:
            return
        _, _, _, vx, vy = _ours(g, "TeamA", "l")
        errs.append(math.hypot(w.me.vx - vx, w.me.vy - vy))

    replay("player_A.txt", "TeamA", check)
    assert max(errs) < 0.012  # the speed is quantised to 0.01 m/cycle and 1 deg


def test_prediction_between_sees_keeps_self_position():
    errs = []
    teleports = {49}  # the trainer moved A to (0, 0) before cycle 49 (no see there)

    def check(w):
        g = TRUTH.get(w.time)
        if g is None or w.time < 1 or w.time in teleports or w.see_time == w.time:
            return
        x, y, body, _, _ = _ours(g, "TeamA", "l")
        errs.append((math.hypot(w.me.x - x, w.me.y - y), abs(wrap(w.me.body - body))))

    replay("player_A.txt", "TeamA", check)
    e = np.array(errs)
    assert len(e) > 30
    assert e[:, 0].max() < 0.5 and math.degrees(e[:, 1].max()) < 5  # turns predicted too


def test_params_types_play_mode_and_score():
    a = replay("player_A.txt", "TeamA")
    b = replay("player_B.txt", "TeamB")
    for w in (a, b):
        assert w.server_params.ball_decay == 0.94 and len(w.server_param) == 200
        assert sorted(w.player_types) == list(range(18)) and w.player_param
        assert w.play_mode == "play_on" and (w.score_ours, w.score_theirs) == (0, 0)
        assert w.missed_cycles == 0 and w.unum == 1
    assert b.type_id == 3 and b.player_type.player_decay == b.player_types[3].player_decay
    assert a.type_id == 0  # A only heard that an opponent changed type
    w = WorldModel("TeamB")
    w.update(P.Init("r", 1, "before_kick_off"))
    w.update(P.Hear(71, "referee", "free_kick_l"))
    assert w.play_mode == "free_kick_l" and w.play_mode_side() == "their"
    w.update(P.Hear(80, "referee", "goal_r_1"))
    assert (w.score_ours, w.score_theirs, w.play_mode) == (1, 0, "goal_r")
    w.update(P.Hear(81, "referee", "yellow_card_l_5"))
    assert w.events[-1] == (81, "yellow_card_l_5") and w.play_mode == "goal_r"
    w.update(P.Score(90, 2, 1))
    assert (w.score_ours, w.score_theirs) == (2, 1)


def test_missed_cycles_are_detected(caplog):
    sb = P.parse([ln[5:] for ln in (DATA / "player_A.txt").read_text().splitlines()
                  if ln.startswith("recv (sense_body 3 ")][0])
    w = WorldModel("TeamA")
    caplog.set_level(logging.WARNING, logger="agent.world")
    for t in (1, 2, 5, 6, 9):
        w.update(P.SenseBody(**{**{f: getattr(sb, f) for f in sb.__slots__}, "time": t}))
    assert w.missed_cycles == 4 and w.time == 9
    assert sum("missed" in r.getMessage() for r in caplog.records) == 2


#: a plain sense_body of cycle 1, and three flags seen from (-10, 0) facing +x
_SENSE_BODY_1 = ("(sense_body 1 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) "
                 "(head_angle 0) (kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) "
                 "(move 0) (change_view 0) (change_focus 0) (arm (movable 0) (expires 0) "
                 "(target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) "
                 "(count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))")
_FLAGS = " ".join(f"((f {n}) {d} {a})" for n, d, a in [("c", 10, 0), ("r 0", 67.4, 0),
                                                       ("p r c", 46.1, 0)])

def test_confidence_decays_and_a_missing_ball_is_dropped():
    w = WorldModel("TeamA")
    w.update(P.Init("l", 1, "play_on"))
    sb = P.parse(_SENSE_BODY_1)
    w.update(sb)
    flags = _FLAGS
    w.update(P.parse(f"(see 1 {flags} ((b) 5 10 0.5 0) ((p \"TeamB\" 3) 8 -20 0 0 0 0))"))
    assert w.ball.conf == 1.0 and w.ball.pos == pytest.approx(
        (-10 + 5 * math.cos(math.radians(10)), 5 * math.sin(math.radians(10))), abs=0.05)
    assert w.ball.vel == pytest.approx((0.5 * math.cos(math.radians(10)),
                                        0.5 * math.sin(math.radians(10))), abs=1e-9)
    ob = w.obstacle()
    assert (ob.side, ob.unum) == ("their", 3) and ob.conf == 1.0
    x1, vx1 = w.ball.x, w.ball.vx
    for t in (2, 3, 4):
        w.update(P.SenseBody(**{**{f: getattr(sb, f) for f in sb.__slots__}, "time": t}))
    assert w.ball.conf == pytest.approx(CONF_DECAY ** 3) and w.ball.age(w.time) == 3
    assert w.ball.x == pytest.approx(x1 + vx1 * (1 + .94 + .94 ** 2))  # ball_decay 0.94
    assert w.ball.vx == pytest.approx(vx1 * .94 ** 3)
    # a see without the ball although the estimate lies in the middle of the view cone
    w.update(P.parse(f"(see 4 {flags})"))
    assert w.ball.conf == 0.0 and w.obstacle() is None


def test_dribble_inputs_feed_the_skill():
    got = {}

    def check(w):
        if w.time == 15:
            got["inputs"] = w.dribble_inputs()

    replay("player_A.txt", "TeamA", check)
    d = got["inputs"]
    g = TRUTH[15]
    assert d.self_pos == pytest.approx((g.players[0].x, g.players[0].y), abs=0.3)
    assert d.ball_pos == pytest.approx((g.ball.x, g.ball.y), abs=0.3)
    assert d.obstacle_pos == pytest.approx((g.players[1].x, g.players[1].y), abs=1.5)
    assert d.self_age == 0 and d.ball_age == 0 and d.ball_conf == 1.0
    assert d.player_type.id == 0
    state = d.state()
    assert state.body_dir == d.body_dir and tuple(state.obstacle_pos) == tuple(d.obstacle_pos)


def test_against_mock_server_both_sides():
    mock_server = pytest.importorskip("tests.mock.server")
    from agent.connection import PlayerConnection
    with mock_server.MockServer(synch=True) as srv:
        with PlayerConnection("TeamA", port=srv.player_port) as ca, \
                PlayerConnection("TeamB", port=srv.player_port) as cb:
            srv.wait_for_players(2)
            srv.place_player("l", 1, -20.0, 10.0, body=math.radians(30))
            srv.place_player("r", 1, 25.0, -8.0, body=math.radians(-150))
            worlds = {"l": WorldModel("TeamA"), "r": WorldModel("TeamB")}
            conns = {"l": ca, "r": cb}
            localized = {"l": 0, "r": 0}
            deadline = time.monotonic() + 10
            while min(localized.values()) < 3 and time.monotonic() < deadline:
                for side, conn in conns.items():
                    for msg in conn.recv_messages(timeout=0.02):
                        worlds[side].update(msg)
                        if isinstance(msg, P.See):
                            snap = srv.snapshot()
                            p = snap.players[(side, 1)]
                            s = -1.0 if side == "r" else 1.0
                            w = worlds[side]
                            if snap.time == msg.time and w.me.pos_time == msg.time:
                                assert math.hypot(w.me.x - s * p.x, w.me.y - s * p.y) < 1.0
                                assert abs(wrap(w.me.face - (p.body + p.neck + (
                                    math.pi if s < 0 else 0.0)))) < math.radians(5)
                                localized[side] += 1
                        if isinstance(msg, P.Think):
                            conn.done()
            assert min(localized.values()) >= 3


def test_a_tackling_opponent_is_known_frozen_until_its_tackle_cycles_are_over():
    """The tackle marker ``t`` on a seen opponent: frozen for tackle_cycles from the cycle
    before its first sighting with it (the tackle's cycle), counting down; a new tackle after
    a gap starts again; none without the marker."""
    w = WorldModel("TeamA")
    w.update(P.Init("l", 1, "play_on"))
    sb = P.parse(_SENSE_BODY_1)
    flags = _FLAGS
    tc = w.server_params.tackle_cycles

    def cycle(t, marker):
        w.update(P.SenseBody(**{**{f: getattr(sb, f) for f in sb.__slots__}, "time": t}))
        w.update(P.parse(f"(see {t} {flags} ((b) 5 10 0.5 0) "
                         f"((p \"TeamB\" 3) 3 -20 0 0 0 0{marker}))"))
        return w.obstacle()

    assert cycle(1, "").frozen(1, tc) == 0
    ob = cycle(2, " t")
    assert ob.tackling and ob.tackle_since == 1 and ob.frozen(2, tc) == tc - 1
    assert cycle(3, " t").frozen(3, tc) == tc - 2            # still the same tackle
    assert cycle(4, "").frozen(4, tc) == 0                   # the marker is gone
    assert cycle(30, " t").frozen(30, tc) == tc - 1          # a new tackle


def test_a_ball_pushed_off_its_path_unseen_takes_its_seen_step_as_velocity():
    """A ball felt behind us (``(B)``: within visible_distance outside the view cone, no
    velocity) keeps its predicted velocity while it stays on its path; when it is pushed off
    it (a defender's tackle), its velocity becomes its step between the two consecutive
    sightings times ball_decay, and the estimate follows it once it is out of sight."""
    w = WorldModel("TeamA")
    w.update(P.Init("l", 1, "play_on"))
    sb = P.parse(_SENSE_BODY_1)
    decay = w.server_params.ball_decay

    def cycle(t, ball):
        w.update(P.SenseBody(**{**{f: getattr(sb, f) for f in sb.__slots__}, "time": t}))
        w.update(P.parse(f"(see {t} {_FLAGS}{ball})"))
        return w.ball

    b = cycle(1, " ((B) 1.0 180)")
    spot = (b.x, b.y)
    b = cycle(2, " ((B) 1.0 180)")                       # on its path (at rest): kept
    assert (b.vx, b.vy) == (0.0, 0.0)
    b = cycle(3, " ((B) 2.6 180)")                       # 1.6 m further behind in a cycle
    step = np.array([b.x - spot[0], b.y - spot[1]])
    assert np.hypot(*step) == pytest.approx(1.6, abs=0.05)
    assert np.allclose([b.vx, b.vy], step * decay) and b.vel_time == 3
    there = np.array([b.x, b.y]) + np.array([b.vx, b.vy])
    b = cycle(4, "")                                     # out of sight: predicted on
    assert np.allclose([b.x, b.y], there)
    # a ball at rest felt in sightings that jitter by the distance's rounding (0.1 m): its
    # velocity stays within the sight noise, far from the 0.1 m steps
    w2 = WorldModel("TeamA")
    w2.update(P.Init("l", 1, "play_on"))
    w = w2
    for t, d in enumerate((1.0, 1.0, 1.1, 1.0, 1.1, 1.0, 1.0), 1):
        b = cycle(t, f" ((B) {d} 180)")
    assert math.hypot(b.vx, b.vy) < 0.01 and b.vel_time == 7
    # a step no kick can make (the ball placed elsewhere): at rest there
    w3 = WorldModel("TeamA")
    w3.update(P.Init("l", 1, "play_on"))
    w = w3
    cycle(1, " ((B) 0.5 180)")
    b = cycle(2, " ((B) 2.9 0)")
    assert (b.vx, b.vy) == (0.0, 0.0) and b.vel_time == 2


def test_the_own_kick_on_floats_equals_physics_kick_accel():
    """The world model predicts its own kick with the kick core on floats: the same
    acceleration as `agent.physics.kick_accel` (then capped at ball_accel_max)."""
    from agent import physics
    from agent.commands import Kick
    from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP
    from agent.world.objects import ObjectState
    w = WorldModel()
    rng = np.random.default_rng(5)
    for _ in range(200):
        w.me.x, w.me.y, w.me.vx, w.me.vy = *rng.uniform(-30, 30, 2), *rng.uniform(-0.5, 0.5, 2)
        w.me.body = float(rng.uniform(-math.pi, math.pi))
        a = rng.uniform(-math.pi, math.pi)
        off = rng.uniform(0.2, 1.1) * np.array([math.cos(a), math.sin(a)])
        w.ball = ObjectState(w.me.x + off[0], w.me.y + off[1], float(rng.uniform(-1, 1)),
                             float(rng.uniform(-1, 1)))
        kick = Kick(float(rng.uniform(-10, 110)), float(rng.uniform(-4, 4)))
        got = w._kick_accel(kick, SP, PT)
        player = physics.PlayerState.create((w.me.x, w.me.y), (w.me.vx, w.me.vy), w.me.body,
                                            sp=SP, ptype=PT)
        ball = physics.BallState.create((w.ball.x, w.ball.y), (w.ball.vx, w.ball.vy))
        ax, ay = (float(v) for v in physics.kick_accel(player, ball, kick.power, kick.direction,
                                                       SP, PT))
        s = math.hypot(ax, ay)
        if s > SP.ball_accel_max:
            ax, ay = ax * SP.ball_accel_max / s, ay * SP.ball_accel_max / s
        assert got[:2] == (ax, ay)


def test_the_own_kick_noise_bound_is_the_servers():
    """The world model's bound of its kick's noise (the ball filter's process noise) is the
    largest noise `agent.physics.kick_accel` draws (``Player::kick``): 4,000 noisy kicks
    reach it to 1% and never pass it."""
    from agent import physics
    from agent.commands import Kick
    from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP
    from agent.world.objects import ObjectState
    w = WorldModel()
    rng = np.random.default_rng(6)
    for off, bvel, power in (((0.5, 0.1), (0.0, 0.0), 100.0), ((-0.3, 0.6), (0.8, -0.4), 60.0),
                             ((0.9, -0.2), (-1.5, 0.2), 30.0)):
        w.me.x, w.me.y, w.me.body = 1.0, 2.0, 0.4
        w.ball = ObjectState(1.0 + off[0], 2.0 + off[1], *bvel)
        ax, ay, max_rand = w._kick_accel(Kick(power, 0.3), SP, PT)
        player = physics.PlayerState.create((1.0, 2.0), (0.0, 0.0), 0.4, sp=SP, ptype=PT)
        ball = physics.BallState.create(np.tile((w.ball.x, w.ball.y), (4000, 1)),
                                        np.tile(bvel, (4000, 1)))
        noisy = physics.kick_accel(player, ball, power, 0.3, SP, PT, rng=rng)
        r = np.hypot(noisy[:, 0] - ax, noisy[:, 1] - ay)
        assert 0.02 < max_rand and r.max() <= max_rand + 1e-12 and r.max() > 0.99 * max_rand


@pytest.mark.parametrize("me_vel, ball_pos, ball_vel", [
    ((0.3, 0.0), (0.55, 0.0), (0.0, 0.0)),        # we run into the ball at rest
    ((0.0, 0.0), (0.7, 0.05), (-0.5, 0.0)),       # the ball rolls into us
    ((0.25, 0.1), (0.45, 0.25), (0.0, -0.2))])
def test_a_collision_with_the_ball_is_applied_as_the_server_does(me_vel, ball_pos, ball_vel):
    """sense_body's ``(collision (ball))``: the predicted ball is pushed out to ball_size +
    player_size and its velocity scaled by -0.1, as `agent.physics.step` (the server's
    ``Stadium::collisions``) does; our own move before the push comes from the sense_body
    velocity (after the push it is -0.1 of the move)."""
    from agent import physics
    from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP
    from agent.world.objects import ObjectState
    w = WorldModel("TeamA")
    w.update(P.Init("l", 1, "play_on"))
    sb = P.parse(_SENSE_BODY_1)
    w.update(sb)
    w.me.x, w.me.y, w.me.body, w.me.vx, w.me.vy = 0.0, 0.0, 0.0, *me_vel
    w.ball = ObjectState(*ball_pos, *ball_vel, seen_time=1, vel_time=1)
    player = physics.PlayerState.create((0.0, 0.0), me_vel, 0.0, sp=SP, ptype=PT)
    ball = physics.BallState.create(ball_pos, ball_vel)
    p2, b2 = physics.step(player, ball, (0.0, 0.0), (0.0, 0.0), SP, PT)
    pv = np.asarray(p2.vel, float)
    assert np.hypot(*(np.asarray(b2.pos) - np.asarray(p2.pos))) == pytest.approx(
        SP.ball_size + PT.player_size)           # the server's push happened
    speed, direction = float(np.hypot(*pv)), math.degrees(math.atan2(pv[1], pv[0]))
    w.update(P.SenseBody(**{**{f: getattr(sb, f) for f in sb.__slots__}, "time": 2,
                            "speed_amount": speed, "speed_dir": math.radians(direction),
                            "collisions": ("ball",)}))
    assert np.allclose([w.me.x, w.me.y], np.asarray(p2.pos, float), atol=1e-9)
    assert np.allclose([w.ball.x, w.ball.y], np.asarray(b2.pos, float), atol=1e-9)
    assert np.allclose([w.ball.vx, w.ball.vy], np.asarray(b2.vel, float), atol=1e-9)
    # without the collision flag the ball would have been taken to roll on
    assert np.hypot(w.ball.vx, w.ball.vy) <= 0.1 * np.hypot(*ball_vel) * SP.ball_decay + 1e-9


def test_a_player_felt_behind_us_takes_the_velocity_of_its_steps():
    """A player within visible_distance outside the view cone (``(P)``: a position, no
    velocity) seen again 1 or 2 cycles later gets the velocity of a steady run over those
    sightings (step / cycles x player_decay), not its decayed prediction; a step no player can
    run leaves the prediction alone."""
    decay = WorldModel().server_params.player_decay

    def world():
        w = WorldModel("TeamA")
        w.update(P.Init("l", 1, "play_on"))
        return w

    def cycle(w, t, players):
        sb = P.parse(_SENSE_BODY_1)
        w.update(P.SenseBody(**{**{f: getattr(sb, f) for f in sb.__slots__}, "time": t}))
        w.update(P.parse(f"(see {t} {_FLAGS}{players})"))
        return w.players

    w = world()
    cycle(w, 1, " ((P) 2.0 180)")
    p, = cycle(w, 2, " ((P) 1.4 180)")                  # 0.6 m nearer, from behind (-x)
    assert p.seen_at == (pytest.approx(p.x), pytest.approx(p.y))
    assert p.vx == pytest.approx(0.6 * decay, abs=0.02) and p.vy == pytest.approx(0.0, abs=0.02)
    assert p.vel_time == 2
    w = world()
    cycle(w, 1, " ((P) 2.6 180)")
    cycle(w, 2, "")                                     # not seen in cycle 2
    p, = cycle(w, 3, " ((P) 1.4 180)")                  # 1.2 m in two cycles
    assert p.vx == pytest.approx(0.6 * decay, abs=0.02)
    w = world()
    cycle(w, 1, " ((P) 2.9 180)")
    p, = cycle(w, 2, " ((P) 0.5 180)")                  # 2.4 m in a cycle: not a run
    assert p.vx == pytest.approx(0.0) and p.vel_time is None


@pytest.mark.parametrize("seen_body, step, expect", [
    (90.0, 0.6, "run"),        # running 90 deg off its last seen body: it turned, face the run
    (10.0, 0.6, "seen"),       # its run within 25 deg of the body seen: the sighting is kept
    (90.0, 0.2, "seen"),       # too slow (0.08 m/cycle) for its run to say where it faces
])
def test_a_player_felt_behind_us_faces_along_its_run(seen_body, step, expect):
    """A player seen in the view cone (its body direction given) and then only felt in the
    close circle (``(P)``, no body direction) while it runs: its body is taken along its run
    when it runs at least BODY_FROM_RUN_SPEED and its last seen body is more than
    BODY_RUN_TOLERANCE off the run; else the last seen body is kept."""
    from agent.localize import wrap
    w = WorldModel("TeamA")
    w.update(P.Init("l", 1, "play_on"))

    def cycle(t, players):
        sb = P.parse(_SENSE_BODY_1)
        w.update(P.SenseBody(**{**{f: getattr(sb, f) for f in sb.__slots__}, "time": t}))
        w.update(P.parse(f"(see {t} {_FLAGS}{players})"))
        return w.players

    d0 = 2.0
    p, = cycle(1, f' ((p "TeamB" 5) {d0} 170 0 0 {seen_body:g} 0)')
    face = w.me.body + w.me.neck
    assert p.body == pytest.approx(wrap(face + math.radians(seen_body)))
    x0, y0 = p.x, p.y
    p, = cycle(2, f" ((P) {d0 - step:g} 170)")          # nearer along the same line: a run
    run = math.atan2(p.y - y0, p.x - x0)
    if expect == "run":
        assert p.body == pytest.approx(run)
    else:
        assert p.body == pytest.approx(wrap(face + math.radians(seen_body)))


def test_the_close_circle_says_nothing_of_a_players_tackle():
    """A player seen tackling in the view cone and then only felt in the close circle
    (``(P)``: no markers) stays known frozen; ``marked_time`` is the cycle of its last
    sighting in the cone (what `agent.world.tackle_rates` needs to tell a tackle from none)."""
    w = WorldModel("TeamA")
    w.update(P.Init("l", 1, "play_on"))
    tc = w.server_params.tackle_cycles

    def cycle(t, players):
        sb = P.parse(_SENSE_BODY_1)
        w.update(P.SenseBody(**{**{f: getattr(sb, f) for f in sb.__slots__}, "time": t}))
        w.update(P.parse(f"(see {t} {_FLAGS}{players})"))
        return w.players

    p, = cycle(1, ' ((p "TeamB" 5) 2.0 170 0 0 10 0 t)')
    assert p.marked_time == 1 and p.frozen(1, tc) == tc - 1
    p, = cycle(2, " ((P) 2.0 170)")
    assert p.marked_time == 1 and p.tackling and p.frozen(2, tc) == tc - 2
    p, = cycle(3, ' ((p "TeamB" 5) 2.0 170 0 0 10 0)')
    assert p.marked_time == 3 and not p.tackling and p.frozen(3, tc) == 0


def _sense_body(t: int, kick: int = 0, turn_neck: int = 0) -> P.SenseBody:
    """_SENSE_BODY_1 at time ``t`` with the kick and turn_neck counters given."""
    text = _SENSE_BODY_1.replace("(sense_body 1 ", f"(sense_body {t} ")
    text = text.replace("(kick 0)", f"(kick {kick})").replace("(turn_neck 0)",
                                                              f"(turn_neck {turn_neck})")
    return P.parse(text)


def _ball_at_feet(dist: float = 0.7) -> WorldModel:
    w = WorldModel("TeamA")
    w.update(P.Init("l", 1, "play_on"))
    w.update(_sense_body(1))
    w.update(P.parse(f"(see 1 {_FLAGS} ((b) {dist} 0 0 0))"))
    assert w.ball.conf == 1.0 and math.hypot(*(w.ball.pos - w.me.pos)) == pytest.approx(dist, abs=0.1)
    return w


def test_a_ball_missing_from_a_see_within_visible_distance_is_not_there():
    """Every see reports the ball within visible_distance (3 m), in or out of the view cone:
    an estimate well inside it that a see does not report is dropped (a tackle sent the ball
    away unseen); one at the edge, where the estimate's error could put it outside, is kept."""
    w = _ball_at_feet(1.0)
    w.update(_sense_body(2))
    assert w.ball.conf == pytest.approx(CONF_DECAY)
    w.update(P.parse(f"(see 2 {_FLAGS})"))
    assert w.ball.conf == 0.0
    edge = _ball_at_feet(2.9)
    edge.update(_sense_body(2))
    edge.update(P.parse(f"(see 2 {_FLAGS})"))
    assert edge.ball.conf == pytest.approx(CONF_DECAY)


@pytest.mark.parametrize("kick, turn_neck, dropped", [(0, 1, True), (1, 1, False), (0, 0, False)])
def test_a_kick_the_server_did_not_execute_says_the_ball_was_out_of_reach(kick, turn_neck, dropped):
    """A kick the server had (the turn_neck of its datagram counted) but did not count was
    a KICK_FAULT: the ball was not kickable, so the estimate at our feet is dropped; an
    executed kick moves it; with no counter risen (the datagram lost) nothing is judged."""
    w = _ball_at_feet(0.7)
    x0 = w.ball.x
    w.note_commands([Kick(60.0, 0.0), TurnNeck(0.1)])
    w.update(_sense_body(2, kick=kick, turn_neck=turn_neck))
    if dropped:
        assert w.ball.conf == 0.0
    else:
        assert w.ball.conf == pytest.approx(CONF_DECAY)
    assert (w.ball.x - x0 > 0.5) == bool(kick)


def test_a_ball_off_its_prediction_one_cycle_after_a_sighting_is_noted_as_pushed():
    """The next see shows the ball 2.4 m from where it was predicted (a tackle's push): the
    step is noted (`WorldModel.ball_push`), and so is a ball gone from where every see would
    show it (no step known: NaN); a ball where it was predicted is no push."""
    w = _ball_at_feet(0.7)
    w.update(_sense_body(2))
    w.update(P.parse(f"(see 2 {_FLAGS} ((b) 0.7 0 0 0))"))
    assert w.ball_push is None
    w.update(_sense_body(3))
    w.update(P.parse(f"(see 3 {_FLAGS} ((b) 2.5 60 0 0))"))
    t, dx, dy = w.ball_push
    seen = (2.5 * math.cos(math.radians(60)) - 0.7, 2.5 * math.sin(math.radians(60)))
    assert t == 3 and (dx, dy) == pytest.approx(seen, abs=0.15)
    gone = _ball_at_feet(0.7)
    gone.update(_sense_body(2))
    gone.update(P.parse(f"(see 2 {_FLAGS})"))
    assert gone.ball_push[0] == 2 and math.isnan(gone.ball_push[1])
