"""End to end against the mock rcssserver: a player, a team, the command line."""
from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import plans
from agent.behaviours import FORMATION, Brain
from agent.skills.dribble import DribbleSkill
from agent.player import PlayerThread


def ThreadPlayer(port: int, team: str = "Dribblers", goalie: bool = False, trace=None,
                 plan=None) -> PlayerThread:
    """A full player in a thread against the server at ``port`` (``plan``: its dribble plan or
    library; default the shipped library)."""
    brain = None if plan is None else Brain(DribbleSkill(plan), goalie=goalie)
    return PlayerThread(team, port, brain=brain, goalie=goalie, trace=trace)


@pytest.mark.mock_server(manual=True)
def test_player_moves_before_kickoff_intercepts_and_dribbles(mock_server):
    p = ThreadPlayer(mock_server.player_port)
    try:
        mock_server.wait_for_players(1)
        snap = mock_server.step(5)
        me = snap.players[("l", 1)]
        assert (me.x, me.y) == pytest.approx(FORMATION[1], abs=0.01)        # moved before kick-off
        mock_server.place_player("l", 1, -30.0, 5.0, body=0.0)
        mock_server.place_ball(-25.0, 2.0, 0.0, 0.0)
        mock_server.set_play_mode("play_on")
        got_ball, kept, best, start_x = None, 0, 0, None
        for t in range(120):
            snap = mock_server.step(1)
            me = snap.players[("l", 1)]
            bx, by = snap.ball[:2]
            d = math.hypot(bx - me.x, by - me.y)
            if got_ball is None and d < 1.1:
                got_ball, start_x = t, bx
            if got_ball is not None:
                kept = kept + 1 if d < 2.5 else 0
                best = max(best, kept)
        assert got_ball is not None and got_ball < 25, "did not intercept the ball"
        assert best >= 40, f"kept the ball only {best} cycles"
        assert snap.ball[0] > start_x + 15, "did not dribble forward"
        assert p.error is None and p.player.stats.missed == 0
    finally:
        p.stop()


KICKABLE = 1.085   # the default type's kickable area (m)


def _duel(port_server, y0: float) -> tuple[int, bool]:
    """Dribbler 12 m before a chasing, tackling mock defender: cycles it keeps the ball (until
    the defender has it within its kickable area, it leaves the field, or the dribbler falls
    behind the defender to it by more than 2 m: the duel set's rules, `offline.real.rules`) and
    whether it gets 2 m past the defender with the ball within 2 m of it."""
    m = port_server
    m.add_defender("r", 0.0, 0.0, body=math.pi, tackle=True)
    m.step(3)
    m.place_player("l", 1, -12.0, y0, body=0.0)
    m.place_ball(-11.5, y0)
    m.set_play_mode("play_on")
    kept = 0
    for _ in range(80):
        snap = m.step(1)
        me, de = snap.players[("l", 1)], snap.players[("r", 1)]
        bx, by = snap.ball[:2]
        mine, theirs = math.hypot(bx - me.x, by - me.y), math.hypot(bx - de.x, by - de.y)
        if theirs <= KICKABLE or abs(bx) > 52.5 or abs(by) > 34.0 or theirs + 2.0 < mine:
            return kept, False
        kept += 1
        if me.x > de.x + 2.0 and bx > de.x + 2.0 and mine <= 2.0:
            return kept, True
    return kept, False


def test_player_dribbles_past_a_chasing_defender():
    """From twelve starts 12 m before a chasing, tackling defender (lateral offsets -5.5..5.5 m),
    the player keeps the ball at least 8 cycles every time and gets past the defender with it
    from at least half of them. It plays the seed plan: the test is of the player, not of
    whichever library is shipped. (Deterministic since the mock's step waits for the think
    phase. Measured with the duel executor: it keeps the ball 9-73 cycles and passes from 8 of
    these 12 starts. The plan executor alone had passed from 8 too under the older rule that a
    ball more than 2 m from the dribbler was lost; the duel's kicks ahead send it farther, so
    the rule is now the duel set's: lost when the defender has it.)"""
    from tests.mock import MockServer
    results = []
    for y0 in np.arange(-5.5, 6.0, 1.0):
        with MockServer(manual=True) as m:
            p = ThreadPlayer(m.player_port, plan=plans.seed_plan())
            try:
                m.wait_for_players(1)
                results.append(_duel(m, float(y0)))
                assert p.error is None
            finally:
                p.stop()
    assert len(results) == 12
    assert all(kept >= 8 for kept, _ in results), results
    assert sum(past for _, past in results) >= 6, results


def test_team_of_11_plays_300_cycles_in_synch_mode(mock_server, tmp_path):
    proc = subprocess.Popen([sys.executable, "-m", "agent.team", "--team", "Dribblers",
                             "--port", str(mock_server.player_port), "--cycles", "330",
                             "--trace-dir", str(tmp_path), "--log-level", "warning"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        mock_server.wait_for_players(11, timeout=60)
        mock_server.step(5, timeout=60)
        mock_server.place_ball(0.0, 0.0)
        mock_server.set_play_mode("play_on")
        # the time stands still in before_kick_off (a cycle under way at the mode change may
        # not advance it) and the server thread may be a cycle on when a snapshot is read:
        # count from the first cycle in play_on, give or take that one
        t0 = mock_server.step(1, timeout=60).time
        snap = mock_server.step(300, timeout=300)
        assert 299 <= snap.time - t0 <= 301 and snap.time >= 300
        assert mock_server.missed_cycles == 0
    finally:
        proc.wait(60) if proc.poll() is None else None
        if proc.poll() is None:
            proc.kill()
        out, err = proc.communicate()
    assert "Traceback" not in err, err[-2000:]
    goalie = [json.loads(x) for x in (tmp_path / "player_1.jsonl").read_text().splitlines()]
    assert goalie[0]["commands"][0].startswith("(move")
    acted = {json.loads(x)["cycle"] for f in tmp_path.glob("player_*.jsonl")
             for x in f.read_text().splitlines()}
    assert max(acted) >= 300
    assert len(list(tmp_path.glob("player_*.jsonl"))) == 11


def test_cli_unreachable_server_and_bad_plan_file(tmp_path):
    r = subprocess.run([sys.executable, "-m", "agent", "--port", "9", "--init-timeout", "0.2",
                        "--init-attempts", "2"], capture_output=True, text=True, timeout=30)
    assert r.returncode == 3 and "cannot connect to rcssserver at 127.0.0.1:9" in r.stderr
    assert "Traceback" not in r.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: 1\nkind: plan\nnodes: 3\n")
    r = subprocess.run([sys.executable, "-m", "agent", "--plans", str(bad)], capture_output=True,
                       text=True, timeout=30)
    assert r.returncode == 1 and "nodes: must be a list of nodes" in r.stderr
    assert "Traceback" not in r.stderr


def _child_view(brain, tag=None):
    """Run in a `PlayerProcess` (by `apply`): its pid, and its brain's skill's class name."""
    import os
    if tag is not None:
        brain.tag = tag
    return os.getpid(), type(brain.skill).__name__, getattr(brain, "tag", None)


def test_player_process_plays_applies_and_stops():
    """`PlayerProcess`: a full player forked into a process of its own, connected when built;
    `apply` runs in the child (not here) and returns its result; `stop` says bye, brings the
    stats back and leaves no process."""
    import os
    from agent.process import _LIVE_PROCESSES, PlayerProcess
    from tests.mock import MockServer
    with MockServer() as m:
        p = PlayerProcess("Dribblers", m.player_port)
        try:
            assert p.unum == 1 and p.side == "l" and p.pid in _LIVE_PROCESSES
            m.step(5)
            pid, skill, tag = p.apply(_child_view, "set in the child")
            assert pid == p.pid != os.getpid() and skill == "DribbleSkill"
            assert p.apply(_child_view)[2] == "set in the child"
            assert p.error is None
        finally:
            p.stop()
    assert not p.process.is_alive() and p.process.exitcode == 0 and p.pid not in _LIVE_PROCESSES
    assert p.stats.cycles >= 3 and p.error is None
    with pytest.raises(ProcessLookupError):
        os.kill(p.pid, 0)


def test_player_process_reports_a_failure_and_a_killed_child():
    import os
    import signal
    from agent.process import PlayerProcess
    from tests.mock import MockServer
    with MockServer() as m:
        p = PlayerProcess("Dribblers", m.player_port)
        try:
            with pytest.raises(RuntimeError, match="apply failed: ZeroDivisionError"):
                p.apply(_divide_by_zero)
            os.kill(p.pid, signal.SIGKILL)
            p.process.join(5)
            assert "exited with -9" in str(p.error)
            with pytest.raises(RuntimeError, match="not running"):
                p.apply(_child_view)
        finally:
            p.stop()
    assert not p.process.is_alive()


def _divide_by_zero(brain):
    return 1 / 0
