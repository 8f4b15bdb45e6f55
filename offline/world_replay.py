"""Our player's world model against the server's exact state, on recorded traffic.

``record`` plays real duels (`offline.real_trials`) on a server that also sends our dribbler
the fullstate (``server::fullstate_l=true``), which the dribbler does not use (it plays from
its own vision), and records the dribbler's traffic (`agent.record`). ``report`` feeds a
recording to a world model again, every message and command in its order, and at each of the
dribbler's decisions (in play_on) sets the estimates against the same cycle's fullstate: the
ball relative to us and its velocity (by the true ball's distance: kickable, 1.1-3 m, 3-8 m),
and the defender (the opponent nearest the true ball, against the world model's obstacle:
its position, velocity and body direction, and, with it near the ball, whether its tackle
would succeed with p >= 0.5 as the executor judges it from the estimates).
The same recording replayed by two versions of the code compares two world models on the same
inputs, where two real runs differ by more than a world-model change does (the decisions stay
the recording's). A zero turn is not a decision (the trials' hold while they place the players).

    python -m offline.world_replay record --duels 200 --seed 437 --defender chaser rec.jsonl
    python -m offline.world_replay report rec.jsonl
"""
from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import numpy as np

from agent.commands import Command, Raw, Turn, parse_commands
from agent.physics import tackle_probability_from
from agent.localize import wrap
from agent.protocol import ProtocolError, parse
from agent.protocol.fullstate import FullState
from agent.record import read_recording
from agent.world import WorldModel

#: (label, lower, upper) bins of the true ball's distance from our player (m)
BALL_BINS = (("kickable", 0.0, 1.085), ("1.1-3 m", 1.085, 3.0), ("3-8 m", 3.0, 8.0))
#: (label, lower, upper) bins of the true defender's distance from our player (m)
DEFENDER_BINS = (("0-3 m", 0.0, 3.0), ("3-6 m", 3.0, 6.0))


def replay(path: str | Path, team: str | None = None
           ) -> Iterator[tuple[WorldModel, FullState | None, list[Command]]]:
    """Feed a recording to a new ``WorldModel(team, use_fullstate=False)`` (``team``: the
    recorded init's, else "Dribblers"): at each decision (a datagram of commands we sent, not
    a lone ``(done)`` or a zero turn) yields the world model as it decided, the fullstate of
    that cycle (None if none came) and the commands; the commands are noted afterwards, as
    the player notes them. A message that does not parse is skipped, as the player skips it."""
    world = WorldModel(team or "Dribblers", use_fullstate=False)
    fullstate: FullState | None = None
    for direction, text in read_recording(path):
        if direction == "out" and text.startswith("(init ") and team is None:
            world.team = text.split()[1]
            continue
        if direction == "in":
            try:
                msg = parse(text)
            except ProtocolError:
                continue
            if isinstance(msg, FullState):
                fullstate = msg
            world.update(msg)
            continue
        commands = parse_commands(text)
        if not commands or all(isinstance(c, Raw) for c in commands):
            continue
        if not (isinstance(commands[0], Turn) and commands[0].moment == 0.0):
            yield world, (fullstate if fullstate is not None and fullstate.time == world.time
                          else None), commands
        world.note_commands(commands)


#: m: the defender this near the true ball has its tackle judged (tackle_dist 2 plus the noise)
TACKLE_JUDGED = 2.2


@dataclass
class Errors:
    """Per decision: the true ball's distance from us (m), the ball's error relative to us
    (m), its velocity's error (m/cycle), the true defender's distance from us and its
    position error (m), velocity error (m/cycle) and body direction error (rad; nan without
    an estimate or a body), the true defender's distance from the true ball (m), and whether
    its tackle would succeed with p >= 0.5, true and estimated (1.0 / 0.0; nan without an
    estimate; an unknown body taken as facing the ball, as the executor takes it)."""

    ball_dist: np.ndarray
    ball_rel: np.ndarray
    ball_vel: np.ndarray
    defender_dist: np.ndarray
    defender_pos: np.ndarray
    defender_vel: np.ndarray
    defender_body: np.ndarray
    defender_ball: np.ndarray
    tackle_true: np.ndarray
    tackle_est: np.ndarray


def _tackle_ok(bx: float, by: float, px: float, py: float, body: float) -> float:
    """1.0 when a player at (px, py) facing ``body`` (rad) tackles the ball at (bx, by) with
    p >= 0.5 (the server's tackle model), else 0.0."""
    return float(tackle_probability_from(px, py, body, bx, by) >= 0.5)


def _defender_errors(w: WorldModel, d, s: float, me: tuple, ball: tuple) -> tuple:
    """(distance from us, position, velocity, body error, distance from the ball, tackle
    true, tackle estimated) of the true defender ``d`` (a fullstate player, the left's frame
    turned by ``s``; ``me`` and ``ball`` true, in our frame) against the world model's
    obstacle."""
    nan = math.nan
    dx, dy, dvx, dvy = s * d.x, s * d.y, s * d.vx, s * d.vy
    body = wrap(d.body + (math.pi if s < 0 else 0.0))
    true_tackle = _tackle_ok(ball[0], ball[1], dx, dy, body)
    ob = w.obstacle()
    dist = math.hypot(dx - me[0], dy - me[1])
    if ob is None:
        return dist, nan, nan, nan, math.hypot(dx - ball[0], dy - ball[1]), true_tackle, nan
    est_body = ob.body if ob.body is not None else math.atan2(w.ball.y - ob.y, w.ball.x - ob.x)
    body_err = nan if ob.body is None else abs(wrap(ob.body - body))
    return (dist, math.hypot(ob.x - dx, ob.y - dy), math.hypot(ob.vx - dvx, ob.vy - dvy),
            body_err, math.hypot(dx - ball[0], dy - ball[1]), true_tackle,
            _tackle_ok(w.ball.x, w.ball.y, ob.x, ob.y, est_body))


def errors(paths: list[str | Path]) -> Errors:
    """The world model's errors at every decision in play_on with a fullstate, over the
    recordings ``paths`` (ValueError naming a file that is no recording)."""
    rows = []
    for path in paths:
        for w, fs, _ in replay(path):
            if fs is None or w.play_mode != "play_on" or w.ball is None or w.side is None:
                continue
            mine = fs.player(w.side, w.unum)
            if mine is None or fs.ball is None:
                continue
            s = -1.0 if w.side == "r" else 1.0      # the fullstate is in the left's frame
            me = (s * mine.x, s * mine.y)
            ball = (s * fs.ball.x, s * fs.ball.y, s * fs.ball.vx, s * fs.ball.vy)
            rel = (ball[0] - me[0], ball[1] - me[1])
            est = (w.ball.x - w.me.x, w.ball.y - w.me.y)
            opp = [p for p in fs.players if p.side != w.side]
            if opp:
                d = min(opp, key=lambda p: (s * p.x - ball[0]) ** 2 + (s * p.y - ball[1]) ** 2)
                defender = _defender_errors(w, d, s, me, ball)
            else:
                defender = (math.nan,) * 7
            rows.append((math.hypot(*rel), math.hypot(est[0] - rel[0], est[1] - rel[1]),
                         math.hypot(w.ball.vx - ball[2], w.ball.vy - ball[3])) + defender)
    a = np.array(rows, dtype=float).reshape(-1, 10)
    return Errors(*a.T)


def report(e: Errors) -> str:
    """A markdown table of the errors by the true ball's and defender's distance."""
    lines = [f"{len(e.ball_dist)} decisions",
             "| ball | decisions | velocity error mean (m/cycle) | > 0.1 | p90 | "
             "relative position error mean (m) | > 0.3 |", "|---|---|---|---|---|---|---|"]
    for label, lo, hi in BALL_BINS:
        s = (e.ball_dist >= lo) & (e.ball_dist < hi)
        if s.any():
            v, r = e.ball_vel[s], e.ball_rel[s]
            lines.append(f"| {label} | {s.sum()} | {v.mean():.3f} | {np.mean(v > 0.1):.1%} | "
                         f"{np.percentile(v, 90):.3f} | {r.mean():.3f} | {np.mean(r > 0.3):.1%} |")
    lines += ["", "| defender from us | decisions | position error median (m) | mean | > 1 m | "
              "velocity error mean (m/cycle) | body > 30 deg off |", "|---|---|---|---|---|---|---|"]
    for label, lo, hi in DEFENDER_BINS:
        s = (e.defender_dist >= lo) & (e.defender_dist < hi) & np.isfinite(e.defender_pos)
        if s.any():
            d, body = e.defender_pos[s], e.defender_body[s]
            off = np.mean(body[np.isfinite(body)] > math.radians(30)) if np.isfinite(body).any() \
                else math.nan
            lines.append(f"| {label} | {s.sum()} | {np.median(d):.2f} | {d.mean():.2f} | "
                         f"{np.mean(d > 1.0):.1%} | {e.defender_vel[s].mean():.3f} | {off:.1%} |")
    s = (e.defender_ball < TACKLE_JUDGED) & np.isfinite(e.tackle_est)
    if s.any():
        t, est = e.tackle_true[s] == 1.0, e.tackle_est[s] == 1.0
        lines += ["", f"defender within {TACKLE_JUDGED:g} m of the ball: {s.sum()} decisions, its "
                  f"tackle at p >= 0.5 {t.mean():.1%}, judged so {est.mean():.1%}, misjudged "
                  f"{np.mean(t != est):.1%}"]
    return "\n".join(lines)


def record(out: Path, duels: int, seed: int, defender: str, controller: str) -> float:
    """Play ``duels`` real duels (`duel_starts(duels, seed)`) with ``controller`` against
    ``defender`` on a server started here, the dribbler's traffic recorded to ``out``;
    returns the success rate."""
    import plans
    from agent.skills.dribble import DribbleSkill
    from offline.evaluate import straight_skill
    from offline.rcss.server import running_real_server
    from offline.real.rules import SUCCESS, duel_starts
    from offline.real.sides import SERVER_ARGS
    from offline.real_trials import DuelSession
    skill = {"library": lambda: DribbleSkill(plans.default_library()),
             "seed": lambda: DribbleSkill(plans.seed_plan()), "straight": straight_skill}[controller]()
    tmp_out = out.with_name(out.name + ".part")
    with tempfile.TemporaryDirectory() as tmp, \
            running_real_server(Path(tmp), extra_args=SERVER_ARGS + ("server::fullstate_l=true",)) as srv:
        with DuelSession([skill], srv.port, srv.coach_port, srv.host, defender,
                         dribbler_fullstate=False, dribbler_record=tmp_out) as session:
            result = session.play({controller: skill}, duel_starts(duels, seed=seed))[controller]
    tmp_out.replace(out)
    return float(np.mean(result.outcome == SUCCESS))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m offline.world_replay", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    rec = sub.add_parser("record", help="play real duels, record the dribbler's traffic")
    rec.add_argument("out", type=Path)
    rec.add_argument("--duels", type=int, default=200)
    rec.add_argument("--seed", type=int, default=437)
    rec.add_argument("--defender", choices=("chaser", "player", "helios"), default="chaser")
    rec.add_argument("--controller", choices=("library", "seed", "straight"), default="library")
    rep = sub.add_parser("report", help="replay recordings through this code's world model")
    rep.add_argument("recordings", nargs="+", type=Path)
    args = ap.parse_args(argv)
    try:
        if args.cmd == "record":
            if args.duels < 1:
                raise ValueError(f"--duels must be >= 1, got {args.duels}")
            t0 = time.monotonic()
            rate = record(args.out, args.duels, args.seed, args.defender, args.controller)
            print(f"{args.out}: {args.duels} duels, success {rate:.1%}, "
                  f"{time.monotonic() - t0:.0f} s")
        else:
            print(report(errors(args.recordings)))
    except (OSError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
