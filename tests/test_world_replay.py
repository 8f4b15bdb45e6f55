"""Recorded traffic (`agent.record`) and its replay through a world model
(`offline.world_replay`): the commands back from their wire form, the recording's errors, the
replayed world model equal to the one that played, and a real-server recording set against
the server's fullstate."""
from __future__ import annotations

import json
import math
import time

import pytest

from agent.behaviours import Brain
from agent.commands import (Catch, ChangeView, Dash, Kick, Move, Raw, Tackle, Turn, TurnNeck,
                            parse_commands)
from agent.record import read_recording
from agent.skills.dribble import DribbleSkill
from offline.world_replay import errors, main, replay, report


def test_commands_come_back_from_their_wire_form():
    """Every command `to_wire` writes reads back as itself (to the wire's 0.01 rounding);
    others as Raw; a command that does not parse is named."""
    sent = [Dash(80.0, math.radians(-45)), Turn(math.radians(30.5)), Kick(60.25, math.radians(-20)),
            Tackle(math.radians(10), True), Move(-10.5, 3.0), Catch(math.radians(-5)),
            TurnNeck(math.radians(12.34)), ChangeView("narrow")]
    got = parse_commands("".join(c.to_wire() for c in sent) + "(say hi)(done)")
    assert [type(c) for c in got] == [type(c) for c in sent] + [Raw, Raw]
    for a, b in zip(sent, got):
        assert a.to_wire() == b.to_wire()
    assert got[-1].to_wire() == "(done)"
    with pytest.raises(ValueError, match=r"\(kick 60 x\)"):
        parse_commands("(dash 10 0)(kick 60 x)")


def test_a_bad_recording_is_named_with_its_line(tmp_path, capsys):
    path = tmp_path / "rec.jsonl"
    path.write_text(json.dumps({"in": "(think)"}) + "\n" + '{"sideways": "(think)"}\n')
    with pytest.raises(ValueError, match=r"rec.jsonl:2: not a recorded datagram"):
        list(read_recording(path))
    assert main(["report", str(path)]) == 1
    assert "rec.jsonl:2" in capsys.readouterr().err
    assert main(["report", str(tmp_path / "missing.jsonl")]) == 1


class _Watch:
    """A Brain that notes the world model's estimates at each decision."""

    def __init__(self, brain: Brain) -> None:
        self.brain, self.seen = brain, []

    def decide(self, world):
        out = self.brain.decide(world)
        b = world.ball
        self.seen.append((world.time, world.me.x, world.me.y, world.me.body,
                          None if b is None else (b.x, b.y, b.vx, b.vy)))
        return out

    def __getattr__(self, name):
        return getattr(self.brain, name)


def test_the_replayed_world_model_is_the_one_that_played(tmp_path):
    """A player on the mock server (its noise on) records its traffic; the recording replayed
    gives, decision by decision, the world model that decided (to the wire's rounding of our
    own commands: 0.01 degree, 0.01 of power)."""
    mock = pytest.importorskip("tests.mock.server")
    from agent.player import PlayerThread
    path = tmp_path / "rec.jsonl"
    with mock.MockServer(synch=True, noise=True, seed=5) as srv:
        watch = _Watch(Brain(DribbleSkill()))
        p = PlayerThread("TeamA", srv.player_port, brain=watch, record=path)
        try:
            srv.wait_for_players(1)
            srv.place_player("l", 1, -20.0, 5.0, body=0.0)
            srv.place_ball(-19.4, 5.0)
            srv.set_play_mode("play_on")
            deadline = time.monotonic() + 20
            while len(watch.seen) < 60 and time.monotonic() < deadline:
                time.sleep(0.05)
        finally:
            p.stop()
    live = {t: rest for t, *rest in watch.seen}
    replayed = [(w.time, w.me.x, w.me.y, w.me.body,
                 None if w.ball is None else (w.ball.x, w.ball.y, w.ball.vx, w.ball.vy))
                for w, _, _ in replay(path)]
    assert len(replayed) >= 55
    kicked = 0
    for t, x, y, body, ball in replayed:
        lx, ly, lbody, lball = live[t]
        assert (x, y, body) == pytest.approx((lx, ly, lbody), abs=1e-3), t
        assert (ball is None) == (lball is None)
        if ball is not None:
            assert ball == pytest.approx(lball, abs=1e-3), t
            kicked += ball[2] != 0.0
    assert kicked > 10        # the ball moved: our kicks were replayed


pytest_plugins = ["realserver"]


@pytest.mark.realserver
def test_a_real_recording_against_the_fullstate(real_server_factory, tmp_path):
    """Real duels with our dribbler on its own vision, the server sending it the fullstate it
    does not use: the recording's report finds the ball's velocity within 0.06 m/cycle on
    average when kickable and the defender within 0.3 m (median) within 3 m of us."""
    from offline.real.rules import SUCCESS, duel_starts
    from offline.real.sides import SERVER_ARGS
    from offline.real_trials import DuelSession
    import plans
    srv = real_server_factory(synch_mode=True, coach=True,
                              extra_args=[*SERVER_ARGS, "server::fullstate_l=true"])
    path = tmp_path / "rec.jsonl"
    skill = DribbleSkill(plans.default_library())
    with DuelSession([skill], srv.port, srv.coach_port, srv.host, "chaser",
                     dribbler_fullstate=False, dribbler_record=path) as session:
        result = session.play({"library": skill}, duel_starts(12, seed=3))["library"]
    assert (result.outcome == SUCCESS).any()
    e = errors([path])
    kickable = e.ball_dist < 1.085
    near = (e.defender_dist < 3.0) & (e.defender_pos == e.defender_pos)
    assert kickable.sum() > 30 and near.sum() > 30
    assert e.ball_vel[kickable].mean() < 0.06
    assert float(sorted(e.defender_pos[near])[near.sum() // 2]) < 0.3
    # its body, felt behind us without one, taken along its run (> 30 deg off in 31% of such
    # decisions when kept from the last full sighting, 9% along the run: 300 duels)
    body = e.defender_body[near & (e.defender_body == e.defender_body)]
    assert body.size > 30 and (body > math.radians(30)).mean() < 0.2
    assert e.defender_vel[near].mean() < 0.15
    text = report(e)
    assert "| kickable |" in text and "body > 30 deg off" in text and "misjudged" in text


def test_the_tackle_judgement_is_the_servers_p_at_least_half():
    """`_tackle_ok`: a ball 1 m ahead of a player facing it is tackled at p >= 0.5, the same
    ball behind it or 1.9 m ahead not (tackle_dist 2, exponent 6: p = 0.5 at 1.78 m)."""
    from offline.world_replay import _tackle_ok
    assert _tackle_ok(1.0, 0.0, 0.0, 0.0, 0.0) == 1.0
    assert _tackle_ok(-1.0, 0.0, 0.0, 0.0, 0.0) == 0.0
    assert _tackle_ok(1.9, 0.0, 0.0, 0.0, 0.0) == 0.0
    assert _tackle_ok(0.0, 1.0, 0.0, 0.0, math.pi / 2) == 1.0     # facing it, 1 m to its left


def test_the_player_records_its_traffic_from_the_command_line(mock_server, tmp_path):
    """``python -m agent --record FILE`` on the mock server: the file holds the server's
    messages (init, params, sense_body, see, think) and our commands, and the replay reads
    it (no fullstate: no decision to set against one)."""
    import subprocess
    import sys
    path = tmp_path / "rec.jsonl"
    proc = subprocess.Popen([sys.executable, "-m", "agent", "--port", str(mock_server.player_port),
                             "--record", str(path), "--cycles", "30", "--log-level", "warning"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        mock_server.wait_for_players(1, timeout=30)
        mock_server.set_play_mode("play_on")
        mock_server.step(35, timeout=60)
    finally:
        out, err = proc.communicate(timeout=60)
    assert proc.returncode == 0 and "Traceback" not in err, err[-2000:]
    recs = list(read_recording(path))
    ins = [t for d, t in recs if d == "in"]
    outs = [t for d, t in recs if d == "out"]
    assert ins[0].startswith("(init l 1 ") and any(t.startswith("(server_param") for t in ins)
    assert sum(t.startswith("(sense_body") for t in ins) >= 30
    assert sum(t == "(done)" for t in outs) >= 30
    assert outs[0].startswith("(init Dribblers (version 19)")
    decisions = list(replay(path))
    assert len(decisions) >= 25 and all(fs is None for _, fs, _ in decisions)
    assert decisions[-1][0].time >= 25 and decisions[-1][0].team == "Dribblers"
