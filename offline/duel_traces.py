"""Real-server duels recorded cycle by cycle: the trainer's exact state, for fitting the
simulated defender (`offline.fit_defender`).

`record_duel_set` plays the duel set of issue 13 exactly as `offline.real_trials.run_duel_set`
does (the same sides, placement, `judge_duel` and `tackle_touched`; its private helpers are
reused, not copied) and also keeps, for every duel, the trainer's see_global of every cycle
from the start (cycle 0, the placed state) to the verdict: ball position and velocity, both
players' position, velocity and body, the defender's tackle marker and the dribbler's and the
defender's kick markers. `DuelTraces` holds them as one padded array and saves/loads them as a
compressed ``.npz`` (`save_traces`, `load_traces`), with the duel indices into
`offline.real.rules.duel_starts`, the defender kind, the controller name and the DuelResult.

Columns of ``frames`` (N, T+1, F), NaN after a duel's end (``length`` frames are valid):
see `COLUMNS`.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from agent.behaviours import BrainParams
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS
from agent.skills.dribble import DribbleSkill
from agent.trainer import find

from .real.players import kick_in
from .real.rules import DuelConfig, DuelResult, Duels, judge_duel, tackle_touched
from .real.sides import DEFENDERS, DRIBBLERS, _Sides
from .real_trials import _frame, _start_duel
from .simulate import TIMEOUT, StartStates

COLUMNS = ("bx", "by", "bvx", "bvy",
           "ax", "ay", "avx", "avy", "abody",          # the dribbler (attacker)
           "dx", "dy", "dvx", "dvy", "dbody",          # the defender
           "dtackle", "akick", "dkick")                # markers: 1.0 on, 0.0 off
COL = {c: i for i, c in enumerate(COLUMNS)}


def _row(seen, mu, du) -> np.ndarray:
    b = seen.ball
    a = find(seen, DRIBBLERS, mu)
    d = find(seen, DEFENDERS, du)
    return np.array([b.x, b.y, b.vx, b.vy, a.x, a.y, a.vx, a.vy, a.body,
                     d.x, d.y, d.vx, d.vy, d.body,
                     float("t" in d.markers), float("k" in a.markers), float("k" in d.markers)])


@dataclass
class DuelTraces:
    """Recorded duels of one controller against one defender: ``index`` (N,) into the duel
    set they came from, ``obstacles`` (N, 2) and ``starts`` (the defenders' start positions
    and the plan-frame starts), ``frames`` (N, T+1, F) by `COLUMNS`, ``length`` (N,) valid
    frames, ``result`` the DuelResult, ``meta`` (controller, defender, skill hash, ...)."""

    index: np.ndarray
    obstacles: np.ndarray
    starts: StartStates
    frames: np.ndarray
    length: np.ndarray
    result: DuelResult
    meta: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.index)

    def col(self, name: str) -> np.ndarray:
        """One column (N, T+1)."""
        return self.frames[..., COL[name]]

    @property
    def duels(self) -> Duels:
        return Duels(self.obstacles, self.starts)

    def subset(self, sel) -> "DuelTraces":
        sel = np.asarray(sel)
        r = self.result
        return DuelTraces(self.index[sel], self.obstacles[sel],
                          StartStates(self.starts.self_pos[sel], self.starts.speed[sel],
                                      self.starts.ball_offset[sel]),
                          self.frames[sel], self.length[sel],
                          DuelResult(r.outcome[sel], r.cause[sel], r.cycles[sel], r.progress[sel],
                                     r.touched[sel]), dict(self.meta))


def skill_hash() -> str:
    """A short hash of the dribble skill's source (the modules of the packages
    agent/skills/dribble/, agent/skills/duel/ and agent/physics/) and the shipped library:
    recorded with the traces, so that a comparison can say when the controller changed since."""
    root = Path(__file__).resolve().parents[1]
    h = hashlib.sha256()
    dribble = sorted(str(f.relative_to(root)) for f in (root / "agent/skills/dribble").glob("*.py"))
    duel = sorted(str(f.relative_to(root)) for f in (root / "agent/skills/duel").glob("*.py"))
    physics = sorted(str(f.relative_to(root)) for f in (root / "agent/physics").glob("*.py"))
    for p in (*dribble, *duel, *physics,
              "plans/data/library.yaml", "plans/data/seed.yaml"):
        f = root / p
        if f.is_file():
            h.update(f.read_bytes())
    return h.hexdigest()[:12]


def record_duel_set(controllers: dict[str, DribbleSkill], duels: Duels, port: int, coach_port: int,
                    host: str = "127.0.0.1", defender: str = "chaser",
                    config: DuelConfig = DuelConfig(), settle_cycles: int = 2,
                    brain_params: BrainParams = BrainParams(), index=None,
                    log_dir=None) -> dict[str, DuelTraces]:
    """`offline.real_trials.run_duel_set` with every cycle kept: one DuelTraces per controller
    (in the order given; one session, the dribbler's skill swapped between controllers).
    ``index`` (N,): the duels' indices in their set (default 0..N-1)."""
    sp = DEFAULT_SERVER_PARAMS
    area = DEFAULT_PLAYER_TYPE.player_size + DEFAULT_PLAYER_TYPE.kickable_margin + sp.ball_size
    N = len(duels)
    index = np.arange(N) if index is None else np.asarray(index)
    out: dict[str, DuelTraces] = {}
    first = next(iter(controllers.values()))
    sides = _Sides(first, port, coach_port, host, defender, brain_params, log_dir)
    T = config.cycles
    code = skill_hash()     # now: the files may change while the trials run
    try:
        sides.trainer.step(3)
        sides.trainer.change_mode("play_on")
        for name, skill in controllers.items():
            sides.holds[0].brain.skill = skill
            outcome, cause = np.full(N, TIMEOUT), np.zeros(N, dtype=int)
            cycles, progress = np.full(N, config.cycles), np.zeros(N)
            touched = np.zeros(N, dtype=bool)
            frames = np.full((N, T + 1, len(COLUMNS)), np.nan)
            length = np.zeros(N, dtype=int)
            for i in range(N):
                axis, seen = _start_duel(sides, duels, i, settle_cycles, sp)
                frames[i, 0] = _row(seen, sides.mu, sides.du)
                before = _frame(seen, sides.mu, sides.du)
                d0, x0 = before.defender.copy(), before.ball @ axis
                t = 0
                for t in range(1, config.cycles + 1):
                    seen = sides.trainer.step(1)
                    frames[i, t] = _row(seen, sides.mu, sides.du)
                    now = _frame(seen, sides.mu, sides.du)
                    progress[i] = now.ball @ axis - x0
                    touched[i] |= tackle_touched(before, now, sp, config.touch_accel,
                                                 kick_in(sides.holds[0], before))
                    verdict = judge_duel(now, d0, axis, config, sp, area)
                    before = now
                    if verdict is not None:
                        outcome[i], cause[i], cycles[i] = verdict[0], verdict[1], t
                        break
                length[i] = t + 1
            res = DuelResult(outcome, cause, cycles, progress, touched)
            out[name] = DuelTraces(index, np.asarray(duels.obstacles, float), duels.starts, frames,
                                   length, res, {"controller": name, "defender": defender,
                                                 "skill_hash": code,
                                                 "config": vars(config).copy()})
    finally:
        sides.close()
    sides.check()
    return out


def save_traces(path, traces: DuelTraces) -> Path:
    """Write one DuelTraces as a compressed .npz (frames as float32, trimmed to the longest
    duel)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    T = int(traces.length.max()) if len(traces) else 1
    r = traces.result
    np.savez_compressed(
        path, index=traces.index, obstacles=traces.obstacles, self_pos=traces.starts.self_pos,
        speed=traces.starts.speed, ball_offset=traces.starts.ball_offset,
        frames=traces.frames[:, :T].astype(np.float32), length=traces.length,
        outcome=r.outcome, cause=r.cause, cycles=r.cycles, progress=r.progress, touched=r.touched,
        columns=np.array(COLUMNS), meta=np.array(json.dumps(traces.meta)))
    return path


def load_traces(path) -> DuelTraces:
    """A DuelTraces written by `save_traces`."""
    z = np.load(path, allow_pickle=False)
    cols = tuple(str(c) for c in z["columns"])
    if cols != COLUMNS:
        raise ValueError(f"{path}: columns {cols} are not {COLUMNS}")
    frames = z["frames"].astype(float)
    return DuelTraces(z["index"], z["obstacles"], StartStates(z["self_pos"], z["speed"], z["ball_offset"]),
                      frames, z["length"],
                      DuelResult(z["outcome"], z["cause"], z["cycles"], z["progress"], z["touched"]),
                      json.loads(str(z["meta"])))


def concat_traces(parts: list[DuelTraces]) -> DuelTraces:
    """Several DuelTraces of one controller and defender as one (frames padded with NaN)."""
    T = max(p.frames.shape[1] for p in parts)
    F = len(COLUMNS)

    def pad(f):
        out = np.full((len(f), T, F), np.nan)
        out[:, :f.shape[1]] = f
        return out
    cat = np.concatenate
    return DuelTraces(cat([p.index for p in parts]), cat([p.obstacles for p in parts]),
                      StartStates(cat([p.starts.self_pos for p in parts]),
                                  cat([p.starts.speed for p in parts]),
                                  cat([p.starts.ball_offset for p in parts])),
                      cat([pad(p.frames) for p in parts]), cat([p.length for p in parts]),
                      DuelResult(*(cat([getattr(p.result, k) for p in parts]) for k in
                                   ("outcome", "cause", "cycles", "progress", "touched"))),
                      dict(parts[0].meta))


# ------------------------------------------------------------------ command line

def controllers_by_name(names) -> dict[str, DribbleSkill]:
    """``lib`` (the shipped library), ``seed`` (the seed plan), ``straight`` (the no-plan
    baseline), each through the default DribbleParams."""
    import plans
    from .evaluate import straight_skill
    make = {"lib": lambda: DribbleSkill(), "seed": lambda: DribbleSkill(plans.seed_plan()),
            "straight": straight_skill}
    bad = [n for n in names if n not in make]
    if bad:
        raise SystemExit(f"error: unknown controller {bad[0]!r} (choose from {', '.join(make)})")
    return {n: make[n]() for n in names}


def main(argv=None) -> int:
    import argparse
    import tempfile
    import time
    from offline.rcss.server import running_real_server
    from .real.rules import duel_starts
    ap = argparse.ArgumentParser(prog="python -m offline.duel_traces",
                                 description="record real-server duels cycle by cycle")
    ap.add_argument("--defender", default="chaser", choices=("chaser", "player", "helios"))
    ap.add_argument("--duels", type=int, default=120, help="the first N of duel_starts(300)")
    ap.add_argument("--first", type=int, default=0, help="start at this duel index")
    ap.add_argument("--controllers", default="lib,seed,straight")
    ap.add_argument("--out", required=True, help="folder for <controller>-<defender>-<tag>.npz")
    ap.add_argument("--tag", default="r1")
    ap.add_argument("--set-seed", type=int, default=None,
                    help="draw the duels from this seed instead of the held-out set's (1913)")
    args = ap.parse_args(argv)
    names = args.controllers.split(",")
    ctrl = controllers_by_name(names)
    all_duels = duel_starts(300) if args.set_seed is None else \
        duel_starts(max(300, args.first + args.duels), seed=args.set_seed)
    sel = np.arange(args.first, min(len(all_duels), args.first + args.duels))
    duels = Duels(all_duels.obstacles[sel],
                  StartStates(all_duels.starts.self_pos[sel], all_duels.starts.speed[sel],
                              all_duels.starts.ball_offset[sel]))
    t0 = time.time()
    with running_real_server(tempfile.mkdtemp(prefix="duel-traces-"),
                             extra_args=["server::fullstate_r=true"]) as srv:
        rec = record_duel_set(ctrl, duels, srv.port, srv.coach_port, defender=args.defender,
                              index=sel)
    for name, tr in rec.items():
        tr.meta["tag"] = args.tag
        tr.meta["set_seed"] = 1913 if args.set_seed is None else args.set_seed
        p = save_traces(Path(args.out) / f"{name}-{args.defender}-{args.tag}.npz", tr)
        r = tr.result
        print(f"{name:9s} {args.defender}: success {int((r.outcome == 1).sum())}/{len(tr)} "
              f"strict {int(r.strict.sum())} -> {p}", flush=True)
    print(f"{time.time() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
