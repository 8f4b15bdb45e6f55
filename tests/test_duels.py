"""The duel trial set of issue 13 (offline.real.rules.duel_starts / offline.real_trials.run_duels / judge_duel /
tackle_touched) and its tables in offline.evaluate; real-server runs skip without a server."""
from __future__ import annotations

import math

import numpy as np
import pytest

pytest.register_assert_rewrite("realserver")

from offline.duel_tables import duel_markdown, summarise_duels  # noqa: E402
from offline.evaluate import main  # noqa: E402
from offline.real.rules import (DuelConfig, DuelResult, Frame, duel_starts, judge_duel,  # noqa: E402
                                tackle_touched)
from offline.real.sides import HeliosUnavailable, helios_bin  # noqa: E402
from offline.real_trials import run_duel_set, run_duels  # noqa: E402
from offline.simulate import LOST, LOST_KICK, LOST_OUT, LOST_TACKLE, SUCCESS, TIMEOUT, start_arrays  # noqa: E402

pytest_plugins = ["realserver"]


def test_duel_starts_are_fixed_and_as_described():
    a, b = duel_starts(300), duel_starts(300)
    assert np.array_equal(a.obstacles, b.obstacles) and len(a) == 300
    assert not np.array_equal(a.obstacles, duel_starts(300, seed=1).obstacles)
    d = -a.starts.self_pos[:, 0]
    assert (d >= 6).all() and (d <= 10).all() and (np.abs(a.starts.self_pos[:, 1]) <= 1).all()
    assert (a.starts.speed == 0).all()
    r = np.hypot(*a.starts.ball_offset.T)
    assert (r >= 0.4).all() and (r <= 0.6).all()
    assert (np.abs(a.obstacles[:, 0]) <= 40).all() and (np.abs(a.obstacles[:, 1]) <= 28).all()
    for i in range(0, 300, 37):     # the dribbler and ball stay in the field, unshifted
        one = type(a.starts)(a.starts.self_pos[i:i + 1], a.starts.speed[i:i + 1],
                             a.starts.ball_offset[i:i + 1])
        pos, _, _, ball = start_arrays(one, a.obstacles[i])
        assert np.hypot(*(pos[0] - a.obstacles[i])) == pytest.approx(np.hypot(*a.starts.self_pos[i]))


def _f(ball, dribbler, defender, tackling=False, ball_vel=(0.0, 0.0), body=math.pi, kicked=False):
    return Frame(np.array(ball, float), np.array(dribbler, float), np.array(defender, float),
                 tackling, np.array(ball_vel, float), body, kicked)


def test_judge_duel_rules():
    d0, axis, cfg = np.array([0.0, 0.0]), np.array([1.0, 0.0]), DuelConfig()
    assert judge_duel(_f((-5, 0), (-5.5, 0), (0, 0)), d0, axis, cfg) is None
    assert judge_duel(_f((-5, 34.2), (-5, 33), (0, 0)), d0, axis, cfg) == (LOST, LOST_OUT)
    assert judge_duel(_f((-1.0, 0), (-2, 0), (0, 0)), d0, axis, cfg) == (LOST, LOST_KICK)
    assert judge_duel(_f((-1.2, 0), (-2, 0), (0, 0)), d0, axis, cfg) is None      # 1.2 > 1.085
    # 6 m beyond the defender's start, dribbler within 2 m: success; the defender has moved on
    assert judge_duel(_f((6.1, 3), (4.5, 3), (-3, 0)), d0, axis, cfg) == (SUCCESS, 0)
    assert judge_duel(_f((6.1, 3), (3.9, 3), (-3, 0)), d0, axis, cfg) is None      # 2.2 m off
    assert judge_duel(_f((5.9, 3), (5.5, 3), (-3, 0)), d0, axis, cfg) is None      # not 6 m yet
    # the axis need not be +x
    ax = np.array([0.0, -1.0])
    assert judge_duel(_f((1, -6.5), (1, -5.5), (9, 9)), d0, ax, cfg) == (SUCCESS, 0)


def test_tackle_touched():
    # defender at 0 facing -x (body pi), ball 1.5 m ahead: p = 1 - 0.75^6 = 0.82
    before = _f((-1.5, 0.0), (-2.5, 0.0), (0, 0), ball_vel=(0.5, 0.0))
    free = 0.5 * 0.94            # the ball's velocity one free cycle later
    # the marker appears and the ball took a push: touched
    assert tackle_touched(before, _f((-2.0, 0), (-2.5, 0), (0, 0), True, ball_vel=(-1.5, 0)))
    # the marker appears but the ball rolled on freely (a failed tackle): not touched
    assert not tackle_touched(before, _f((-1.0, 0), (-2.5, 0), (0, 0), True, ball_vel=(free, 0.0)))
    # no new marker (an old tackle), or no marker at all: not touched
    old = before._replace(tackling=True)
    assert not tackle_touched(old, _f((-2.0, 0), (-2.5, 0), (0, 0), True, ball_vel=(-1.5, 0)))
    assert not tackle_touched(before, _f((-2.0, 0), (-2.5, 0), (0, 0), False, ball_vel=(-1.5, 0)))
    # the ball behind the tackler (no back tackle) or out of reach: no chance, not touched
    behind = _f((1.0, 0.0), (2.5, 0.0), (0, 0))
    assert not tackle_touched(behind, _f((0, 0), (2.5, 0), (0, 0), True, ball_vel=(-1.5, 0)))
    # the dribbler kicked in the same cycle: p >= 0.5 decides
    assert tackle_touched(before, _f((-2.0, 0), (-2.5, 0), (0, 0), True, ball_vel=(free, 0.0), kicked=True))
    edge = _f((-1.9, 0.0), (-2.5, 0.0), (0, 0))   # p = 1 - 0.95^6 = 0.26
    assert not tackle_touched(edge, _f((-2.0, 0), (-2.5, 0), (0, 0), True, ball_vel=(-1.5, 0), kicked=True))


def test_tackle_touched_takes_the_dribblers_own_kick_off():
    """With the dribbler's kick of that cycle known, its acceleration (the physics' kick on the
    frame before) is taken off: a failed tackle beside a kick is no touch, a push on top of the
    kick is; the kick in the frame's cycle is found in the shared record of the dribbler."""
    from agent.params import DEFAULT_SERVER_PARAMS as SP
    from offline.real.players import _HoldBrain, kick_in
    from offline.real.rules import own_kick_accel
    # the dribbler at (-2.2, 0) facing +x, the ball 0.7 m ahead of it, 1.5 m ahead of the tackler
    before = _f((-1.5, 0.0), (-2.2, 0.0), (0, 0), ball_vel=(0.1, 0.0))._replace(
        dribbler_body=0.0, time=40)
    kick = (60.0, math.radians(80))                       # sideways, off the tackler
    acc = own_kick_accel(before, *kick, SP)
    assert 0.5 < np.hypot(*acc) < 2.7 and acc[1] > 0.5
    kicked = (np.array([0.1, 0.0]) + acc) * SP.ball_decay
    missed = _f((-1.4, 0.9), (-2.2, 0.0), (0, 0), True, ball_vel=tuple(kicked), kicked=True)
    assert tackle_touched(before, missed)                       # unknown kick: p >= 0.5
    assert not tackle_touched(before, missed, own_kick=kick)    # known: nothing else pushed
    push = (np.array([0.1, 0.0]) + acc + (-1.6, 0.0)) * SP.ball_decay
    hit = _f((-2.9, 0.9), (-2.2, 0.0), (0, 0), True, ball_vel=tuple(push), kicked=True)
    assert tackle_touched(before, hit, own_kick=kick)

    class Brain:
        def decide(self, world):
            return [__import__("agent.commands", fromlist=["Kick"]).Kick(*kick)]
    hold = _HoldBrain(Brain())
    assert kick_in(hold, before) is None
    hold.decide(type("W", (), {"time": 40})())
    assert kick_in(hold, before) == pytest.approx(kick)
    assert kick_in(hold, before._replace(time=41)) is None


def test_duel_result_strict_and_rows():
    res = DuelResult(np.array([SUCCESS, SUCCESS, LOST, TIMEOUT, LOST, LOST]),
                     np.array([0, 0, LOST_KICK, 0, LOST_OUT, LOST_OUT]),
                     np.array([20, 30, 5, 100, 9, 12]), np.zeros(6),
                     np.array([False, True, True, False, True, False]))
    assert res.strict.tolist() == [True, False, False, False, False, False]
    strict = res.as_rollouts(strict=True)
    assert strict.outcome.tolist() == [SUCCESS, LOST, LOST, TIMEOUT, LOST, LOST]
    assert strict.cause.tolist() == [0, LOST_TACKLE, LOST_KICK, 0, LOST_OUT, LOST_OUT]
    row = summarise_duels("library", "chaser", res)
    assert (row.trials, row.successes, row.strict) == (6, 2, 1)
    assert row.causes == {"defender reached ball": 1, "ball out after a touching tackle": 1,
                          "ball out by the dribbler": 1, "timeout": 1, "tackle touched ball": 3}
    md = duel_markdown([row])
    assert "| library | chaser | 6 | 33.3% (" in md and "| 16.7% (" in md
    assert "strict success (95% CI)" in md


def test_defender_option(capsys):
    with pytest.raises(SystemExit):
        main(["--defender", "nobody"])
    assert "invalid choice" in capsys.readouterr().err


def test_helios_missing_is_a_clear_message(monkeypatch, tmp_path):
    monkeypatch.setenv("RCSS_HELIOS_BIN", str(tmp_path))
    with pytest.raises(HeliosUnavailable, match="offline.rcss build --helios"):
        helios_bin()


def test_unknown_defender_is_refused():
    with pytest.raises(ValueError, match="defender must be one of"):
        run_duels(None, duel_starts(1), 1, 1, defender="goalkeeper")


def _summary(r: DuelResult, n: int):
    assert len(r.outcome) == n and set(r.outcome) <= {SUCCESS, LOST, TIMEOUT}
    assert (r.cycles >= 1).all()


@pytest.mark.realserver
def test_duels_on_the_real_server_against_the_chaser_and_player(real_server_factory, monkeypatch):
    from dataclasses import replace
    import offline.real_trials as rt
    from agent.skills.dribble import DribbleSkill
    from agent.skills.duel import DuelParams
    from offline.evaluate import straight_skill
    starts, start_duel = [], rt._start_duel

    def recorded(*a, **k):
        out = start_duel(*a, **k)
        starts.append(out[1])
        return out
    monkeypatch.setattr(rt, "_start_duel", recorded)
    srv = real_server_factory(synch_mode=True, extra_args=["server::fullstate_r=true"])
    duels = duel_starts(4)
    base = straight_skill()      # the no-plan baseline runs the duel executor (~49% of duels):
    kick_and_run = DribbleSkill(base.library, replace(base.params, duel=DuelParams(enabled=False)))
    out = run_duel_set({"library": DribbleSkill(), "kick and run": kick_and_run}, duels,
                       srv.port, srv.coach_port, defender="chaser", config=DuelConfig(cycles=60))
    for r in out.values():
        _summary(r, 4)
    # the chaser wins standing duels against kick-and-run (2-7.5% of duels won: more than 2 of 4
    # by chance with probability < 0.2%)
    assert (out["kick and run"].outcome == SUCCESS).sum() <= 2
    # every duel starts rested: no player still frozen by a tackle of the duel before
    assert len(starts) == 8 and not any("t" in p.markers for s in starts for p in s.players)
    _summary(run_duels(DribbleSkill(), duel_starts(2), srv.port,
                       srv.coach_port, defender="player", config=DuelConfig(cycles=40)), 2)


@pytest.mark.realserver
def test_chaser_needs_fullstate(real_server_factory):
    from agent.skills.dribble import DribbleSkill
    srv = real_server_factory(synch_mode=True)
    with pytest.raises(RuntimeError, match="fullstate_r=true"):
        run_duels(DribbleSkill(), duel_starts(1), srv.port, srv.coach_port, defender="chaser")


@pytest.mark.realserver
def test_duels_against_helios(real_server_factory):
    try:
        helios_bin()
    except HeliosUnavailable as exc:
        pytest.skip(str(exc))
    from agent.skills.dribble import DribbleSkill
    srv = real_server_factory(synch_mode=True)
    _summary(run_duels(DribbleSkill(), duel_starts(3), srv.port, srv.coach_port,
                       defender="helios", config=DuelConfig(cycles=60)), 3)


class _FrozenTrainer:
    """A trainer whose see_global shows the defender's tackle marker for ``frozen`` cycles."""

    def __init__(self, frozen: int) -> None:
        from types import SimpleNamespace as NS
        self._ns, self.frozen, self.time = NS, frozen, 100
        self.seen = self._see()

    def _see(self):
        marks = ("t",) if self.frozen > 0 else ()
        return self._ns(time=self.time, players=[self._ns(team="Dribblers", unum=1, markers=()),
                                                 self._ns(team="Defenders", unum=1, markers=marks)])

    def step(self, n: int = 1):
        self.time += n
        self.frozen -= n
        self.seen = self._see()
        return self.seen


class _FrozenSides:
    def __init__(self, frozen: int) -> None:
        self.trainer, self.released = _FrozenTrainer(frozen), []

    def hold_until(self, t: int) -> None:
        self.released.append(t)


def test_a_trial_waits_until_the_last_trials_tackle_freeze_is_over():
    from offline.real_trials import _wait_tackles_over
    sides = _FrozenSides(4)          # the defender tackled in the last trial's last cycles
    assert _wait_tackles_over(sides) == 4
    assert not any("t" in p.markers for p in sides.trainer.seen.players)
    assert sides.released and all(t > sides.trainer.time - 4 for t in sides.released)   # held
    assert _wait_tackles_over(_FrozenSides(0)) == 0
    assert _wait_tackles_over(_FrozenSides(50)) == 10 + 5 + 2    # tackle + foul cycles + 2 at most
    assert _wait_tackles_over(_FrozenSides(50), limit=3) == 3


def test_a_foul_that_touched_is_a_touch_though_the_fouler_shows_no_tackle_marker():
    """A successful foul leaves the fouler free (no tackle marker) and freezes the dribbler,
    whose foul-charged marker turns on: touched (strict success lost); the marker already on,
    or never on, is no new touch."""
    before = _f((-1.5, 0.0), (-2.5, 0.0), (0, 0), ball_vel=(0.0, 0.0))
    fouled = _f((-3.5, 1.0), (-2.5, 0.0), (0, 0), ball_vel=(-2.0, 1.0))._replace(
        dribbler_fouled=True)
    assert tackle_touched(before, fouled)
    assert not tackle_touched(before._replace(dribbler_fouled=True), fouled)
    assert not tackle_touched(before, fouled._replace(dribbler_fouled=False))
