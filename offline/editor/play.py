"""PLAY: simulated dribbles of the plan being edited, and replays of recorded dribbles.

`play` runs `offline.simulate.Simulator` with `DribbleSkill(plan)` (the online skill) from
start states in the plan frame and returns the traces in the plan frame of the obstacle's
start (what the page draws over the plan). Defender models are the simulator's defender with
its settings (`DEFENDERS`) plus one that stands still.

`parse_trace` reads the player's ``--trace`` JSON lines (`agent.player.Player._trace`: cycle,
play_mode, self, body, vel, ball, obstacle, action, commands) for a replay on the field. Real
server trials (`offline.real_trials`) keep no per-cycle recording; a trial is replayed from its
player's ``--trace`` file, which has the same format.
"""
from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np

from .document import DocumentError

# The simulator (offline.simulate, agent) is imported on the first PLAY, not with this module:
# the page's first requests need only DEFENDERS, and the page should open fast.

from .defenders import DEFENDERS  # noqa: E402  (stdlib only: /api/info needs no numpy)

MAX_STARTS = 64
MAX_CYCLES = 300


def _standing_simulator():
    from agent import physics
    from offline.simulate import Simulator

    class StandingSimulator(Simulator):
        """The simulator with a defender that never moves (it still kicks and tackles)."""

        def _defender(self, de, seen, ball, frozen, rng):
            kind = np.zeros(len(de.pos), dtype=int)
            z = np.zeros(len(de.pos))
            de, acc, _ = physics.command_effects(de, ball, kind, z, z, self.server,
                                                 self.config.defender_type, rng)
            return de, acc
    return StandingSimulator


def _number(v, what: str, lo: float | None = None, hi: float | None = None) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise DocumentError(f"{what} must be a finite number, got {v!r}")
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        raise DocumentError(f"{what} must be in [{lo:g}, {hi:g}], got {v!r}")
    return float(v)


def parse_starts(spec):
    """``"paper"`` or a list of {x, y, speed?, ball?: [dx, dy]} in the plan frame (the body
    faces +x; speed m/cycle along +x, default 0.2; ball offset default [0.5, 0]): a
    `offline.simulate.StartStates`."""
    from offline.simulate import StartStates, paper_starts
    if spec is None or spec == "paper":
        return paper_starts()
    if not isinstance(spec, list) or not spec:
        raise DocumentError("starts must be 'paper' or a non-empty list of {x, y, speed}")
    if len(spec) > MAX_STARTS:
        raise DocumentError(f"at most {MAX_STARTS} starts at once, got {len(spec)}")
    pos, speed, ball = [], [], []
    for i, s in enumerate(spec):
        if not isinstance(s, dict):
            raise DocumentError(f"starts[{i}] must be an object with x and y")
        pos.append([_number(s.get("x"), f"starts[{i}].x", -120, 120),
                    _number(s.get("y"), f"starts[{i}].y", -120, 120)])
        speed.append(_number(s.get("speed", 0.2), f"starts[{i}].speed", 0.0, 1.05))
        b = s.get("ball", [0.5, 0.0])
        if not isinstance(b, list) or len(b) != 2:
            raise DocumentError(f"starts[{i}].ball must be [dx, dy] (metres from the dribbler)")
        ball.append([_number(b[0], f"starts[{i}].ball[0]", -5, 5),
                     _number(b[1], f"starts[{i}].ball[1]", -5, 5)])
    return StartStates(np.array(pos), np.array(speed), np.array(ball))


def play(plan, obstacle_xy, starts, defender: str = "simulator", cycles: int = 80,
         seed: int | None = None) -> dict:
    """Simulated dribbles of a plan or library from `StartStates`; traces (T+1, R, 2) in the
    plan frame of the obstacle's start."""
    from plans.frames import field_to_plan
    from agent.skills.dribble import DribbleSkill
    from offline.simulate import LOSS_CAUSES, OUTCOMES, RolloutConfig, Simulator
    if defender not in DEFENDERS:
        raise DocumentError(f"defender must be one of {', '.join(DEFENDERS)}, got {defender!r}")
    if isinstance(cycles, bool) or not isinstance(cycles, int) or not 1 <= cycles <= MAX_CYCLES:
        raise DocumentError(f"cycles must be an integer in [1, {MAX_CYCLES}], got {cycles!r}")
    ob = np.array([_number(obstacle_xy[0], "obstacle[0]", -60, 60),
                   _number(obstacle_xy[1], "obstacle[1]", -40, 40)])
    _, changes, moves = DEFENDERS[defender]
    config = replace(RolloutConfig(cycles=cycles), **changes)
    cls = Simulator if moves else _standing_simulator()
    sim = cls(DribbleSkill(plan), config)
    res = sim.run(ob, starts, seed=seed, record=True)
    T = int(res.cycles.max()) + 1
    out = {}
    for k, tr in res.traces.items():
        tr = tr[:T]
        flat = tr.reshape(-1, 2)
        ok = np.isfinite(flat).all(axis=1)
        pp = np.full_like(flat, np.nan)
        if ok.any():
            pp[ok] = field_to_plan(flat[ok], ob)
        pp = np.round(pp.reshape(tr.shape), 3)
        # per rollout, its own frames (cycles[r] + 1 of them): no NaN padding on the wire
        out[k] = [pp[: int(res.cycles[r]) + 1, r].tolist() for r in range(tr.shape[1])]
    return {"obstacle": ob.tolist(), "defender": defender, "cycles_max": cycles,
            "rollouts": [{"outcome": OUTCOMES[int(res.outcome[r])],
                          "cause": LOSS_CAUSES.get(int(res.cause[r]), ""),
                          "cycles": int(res.cycles[r]),
                          "progress": round(float(res.progress[r]), 3),
                          "start": {"x": float(starts.self_pos[r, 0]), "y": float(starts.self_pos[r, 1]),
                                    "speed": float(starts.speed[r])},
                          "self": out["self"][r], "ball": out["ball"][r],
                          "defender": out["defender"][r]}
                         for r in range(len(res.outcome))],
            "successes": int((res.outcome == 1).sum())}


MAX_TRACE_LINES = 200_000


def _point(v):
    if v is None:
        return None
    if (isinstance(v, list) and len(v) == 2
            and all(isinstance(c, (int, float)) and not isinstance(c, bool) and math.isfinite(c)
                    for c in v)):
        return [float(v[0]), float(v[1])]
    raise ValueError("must be [x, y] or null")


def parse_trace(text: str, name: str = "trace") -> dict:
    """A player ``--trace`` (JSON lines) as frames for a replay; ValueError naming the line."""
    frames = []
    for ln, line in enumerate(text.splitlines(), start=1):
        line = line.strip()
        if not line:
            continue
        if len(frames) >= MAX_TRACE_LINES:
            raise ValueError(f"{name}: more than {MAX_TRACE_LINES} lines")
        try:
            rec = json.loads(line)
        except json.JSONDecodeError as exc:
            raise ValueError(f"{name}: line {ln}: not JSON: {exc.msg}") from None
        if not isinstance(rec, dict):
            raise ValueError(f"{name}: line {ln}: must be a JSON object")
        fr = {}
        for key, alias in (("self", "dribbler"), ("ball", None), ("obstacle", "defender")):
            v = rec.get(key, rec.get(alias) if alias else None)
            try:
                fr[key] = _point(v)
            except ValueError as exc:
                raise ValueError(f"{name}: line {ln}: {key}: {exc}") from None
        if fr["self"] is None:
            raise ValueError(f"{name}: line {ln}: self: missing (a player --trace line has "
                             "cycle, self, body, ball, obstacle, action)")
        cyc = rec.get("cycle", len(frames))
        fr["cycle"] = cyc if isinstance(cyc, int) and not isinstance(cyc, bool) else len(frames)
        body = rec.get("body")
        fr["body"] = float(body) if isinstance(body, (int, float)) and not isinstance(body, bool) else None
        fr["play_mode"] = str(rec.get("play_mode", ""))
        fr["action"] = str(rec.get("action", "") or "")
        frames.append(fr)
    if not frames:
        raise ValueError(f"{name}: no trace lines (python -m agent --trace FILE writes them)")
    return {"name": name, "frames": frames}
