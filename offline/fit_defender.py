"""Fit the simulated defender to recorded real duels, and compare simulated with real outcomes.

``python -m offline.fit_defender --defender chaser --duels 120`` loads the real traces
(`offline.duel_traces`, ``--data`` folder, files ``<controller>-<defender>-<tag>.npz``), plays
the same duels in the simulator (`offline.sim_duels.simulate_duels`) with the defender preset
(``RolloutConfig.chaser()`` / ``.player()``, or ``--set key=value`` overrides; ``--before``: the
simulator's original defender, ``RolloutConfig()``) and prints:

- outcomes per controller: success (and strict) rate real vs simulated, per-start agreement
  of success/failure and of the outcome (success, lost, timeout), Cohen's kappa of success,
  and the ceiling: the same numbers between two real runs (tags r1 and r2);
- the defender's behaviour, real vs simulated, from the same frame columns: cycles until it is
  first within 2 m of the ball, its speed over the first cycles, turns, tackles (how many,
  their success probability at the tackle, how many touched the ball);
- with ``--match``: how often the simulated defender's rule, run on the real recorded state
  (ball information ``age`` cycles old), picks the command the real defender executed
  (turn or dash, and the dash direction), per age: the reaction delay the traces show;
- with ``--fit``: a grid over the named parameters, ranked by |success sim - real| and
  agreement (`fit_score`).

``start_miss`` (the trial harness releasing the defender a cycle late) is measured from the
traces (`start_miss_of`) unless ``--set`` gives it. What the recorded traces showed (300 duels x
3 controllers x 2 runs per defender, rcssserver 19): both real defenders follow their rules on
fresh information (the chaser exactly, our player in 92% of cycles); the simulator's original
defender (delay 2, tackle at 0.8, no tackle push, no freeze) made the duels far too easy
(70% simulated vs 16% real against the chaser); what remained after the exact defender was on
our dribbler's side (its own vision: after a tackle the real dribbler is slower to the ball and
kicks less often in the tackle cycle), absorbed by ``dribbler_delay`` and ``obstacle_noise``.
Per-start outcomes of two real runs agree barely above chance (Cohen's kappa about 0): a duel's
outcome is decided by noise, not by its start, so agreement is bounded by the rates.
"""
from __future__ import annotations

import argparse
import itertools
import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS
from agent.physics import KIND_DASH, KIND_TURN, BallState, PlayerState, normalize_angle

from .duel_traces import COL, DuelTraces, concat_traces, controllers_by_name, load_traces
from .real.rules import Duels
from .sim_defender import move_command
from .sim_duels import simulate_duels
from .simulate import LOST, SUCCESS, TIMEOUT, RolloutConfig, StartStates

PRESETS = {"chaser": RolloutConfig.chaser, "player": RolloutConfig.player}
DEFAULT_DATA = Path("/work/fitdata")


# ------------------------------------------------------------------ loading

def load_set(data, defender: str, controllers=None, tags=("r1", "r2"), duels: int | None = None
             ) -> dict[str, dict[str, DuelTraces]]:
    """{controller: {tag: DuelTraces}} from ``data`` (files ``<controller>-<defender>-<tag>.npz``),
    the first ``duels`` of each."""
    out: dict[str, dict[str, DuelTraces]] = {}
    for f in sorted(Path(data).glob(f"*-{defender}-*.npz")):
        ctrl, _, tag = f.stem.rsplit("-", 2)
        if (controllers and ctrl not in controllers) or tag not in tags:
            continue
        tr = load_traces(f)
        if duels is not None:
            tr = tr.subset(np.arange(min(duels, len(tr))))
        out.setdefault(ctrl, {})[tag] = tr
    return out


def duels_of(tr: DuelTraces) -> Duels:
    return Duels(tr.obstacles, StartStates(tr.starts.self_pos, tr.starts.speed, tr.starts.ball_offset))


# ------------------------------------------------------------------ outcome comparison

def kappa(a: np.ndarray, b: np.ndarray) -> float:
    """Cohen's kappa of two boolean vectors (agreement beyond chance; nan when undefined)."""
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    po = float((a == b).mean())
    pa, pb = a.mean(), b.mean()
    pe = pa * pb + (1 - pa) * (1 - pb)
    return math.nan if pe >= 1.0 else (po - pe) / (1.0 - pe)


def compare(real, sim) -> dict:
    """Rates and agreement of two DuelResults on the same duels."""
    rs, ss = real.outcome == SUCCESS, sim.outcome == SUCCESS
    return {"n": len(rs), "real": float(rs.mean()), "sim": float(ss.mean()),
            "real_strict": float(real.strict.mean()), "sim_strict": float(sim.strict.mean()),
            "agree": float((rs == ss).mean()), "agree3": float((real.outcome == sim.outcome).mean()),
            "kappa": kappa(rs, ss)}


def simulate_set(controllers: dict, duels: Duels, cfg: RolloutConfig, seeds=(1,), record=False):
    """{controller: [SimDuels per seed]}."""
    return {name: [simulate_duels(sk, duels, cfg, seed=s, record=record) for s in seeds]
            for name, sk in controllers.items()}


def outcome_rows(real: dict[str, dict[str, DuelTraces]], sims: dict[str, list],
                 tags=("r1", "r2")) -> list[dict]:
    """One row per controller: real (the first tag's run) vs simulated (mean over seeds), and
    the real ceiling (the first run vs the second) when both are there."""
    rows = []
    first, second = tags[0], (tags[1] if len(tags) > 1 else None)
    for name, runs in real.items():
        r1 = runs.get(first) or next(iter(runs.values()))
        cs = [compare(r1.result, s.result) for s in sims[name]]
        row = {k: float(np.mean([c[k] for c in cs])) for k in cs[0]}
        row["controller"] = name
        if second in runs and first in runs:
            c = compare(runs[first].result, runs[second].result)
            row.update(ceil_agree=c["agree"], ceil_agree3=c["agree3"], ceil_kappa=c["kappa"],
                       real2=c["sim"])
        rows.append(row)
    return rows


def outcome_table(rows, title="") -> str:
    pct = lambda v: "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{100 * v:.1f}"
    k2 = lambda v: "–" if v is None or math.isnan(v) else f"{v:.2f}"
    out = [title, "| controller | n | real success (r1 / r2) | sim success | diff | real strict | sim strict "
           "| agree (success) | agree (outcome) | kappa | real-real agree (success / outcome / kappa) |",
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        out.append(f"| {r['controller']} | {r['n']:.0f} | {pct(r['real'])} / {pct(r.get('real2'))} | "
                   f"{pct(r['sim'])} | {100 * (r['sim'] - r['real']):+.1f} | {pct(r['real_strict'])} | "
                   f"{pct(r['sim_strict'])} | {pct(r['agree'])} | {pct(r['agree3'])} | {k2(r['kappa'])} | "
                   f"{pct(r.get('ceil_agree'))} / {pct(r.get('ceil_agree3'))} / {k2(r.get('ceil_kappa', math.nan))} |")
    return "\n".join(out)


# ------------------------------------------------------------------ defender behaviour

def _valid(frames, length):
    T = frames.shape[1]
    return np.arange(T)[None, :] < np.asarray(length)[:, None]


def defender_profile(frames: np.ndarray, length: np.ndarray, speeds_upto: int = 12,
                     sp=DEFAULT_SERVER_PARAMS) -> dict:
    """The defender's behaviour in frames (N, T+1, F) (real or simulated, same columns)."""
    f = np.where(_valid(frames, length)[..., None], frames, np.nan)
    b = f[..., [COL["bx"], COL["by"]]]
    d = f[..., [COL["dx"], COL["dy"]]]
    dist = np.hypot(*(b - d).transpose(2, 0, 1))
    close = dist <= 2.0
    t_close = np.where(close.any(axis=1), close.argmax(axis=1), np.nan)
    speed = np.hypot(f[..., COL["dvx"]], f[..., COL["dvy"]])
    moved = speed > 0.05
    t_move = np.where(moved.any(axis=1), moved.argmax(axis=1), np.nan)
    dbody = np.abs(normalize_angle(np.diff(f[..., COL["dbody"]], axis=1)))
    turns = np.nansum(dbody > math.radians(1.0), axis=1)
    turned = dbody > math.radians(1.0)
    t_turn = np.where(turned.any(axis=1), turned.argmax(axis=1) + 1, np.nan)
    tk = np.nan_to_num(f[..., COL["dtackle"]]) > 0.5
    onset = tk[:, 1:] & ~tk[:, :-1]                     # marker on at t+1, off at t
    n_tackles = onset.sum(axis=1)
    ii, tt = np.nonzero(onset)
    bb = f[ii, tt]                                      # the state the tackle was judged on
    rel = np.stack([bb[:, COL["bx"]] - bb[:, COL["dx"]], bb[:, COL["by"]] - bb[:, COL["dy"]]], 1)
    c, s = np.cos(bb[:, COL["dbody"]]), np.sin(bb[:, COL["dbody"]])
    rx, ry = rel[:, 0] * c + rel[:, 1] * s, -rel[:, 0] * s + rel[:, 1] * c
    fail = np.where(rx > 0, (np.abs(rx) / sp.tackle_dist) ** sp.tackle_exponent, np.inf) + \
        (np.abs(ry) / sp.tackle_width) ** sp.tackle_exponent
    p = np.where(fail < 1.0, 1.0 - fail, 0.0)
    prof = {"duels": len(frames),
            "t_close_median": float(np.nanmedian(t_close)) if np.isfinite(t_close).any() else math.nan,
            "never_close": float(np.isnan(t_close).mean()),
            "t_move_median": float(np.nanmedian(t_move)) if np.isfinite(t_move).any() else math.nan,
            "t_turn_median": float(np.nanmedian(t_turn)) if np.isfinite(t_turn).any() else math.nan,
            "turns_per_duel": float(turns.mean()),
            "tackles_per_duel": float(n_tackles.mean()),
            "tackle_p_mean": float(p.mean()) if len(p) else math.nan,
            "tackle_p_min": float(p.min()) if len(p) else math.nan,
            "tackle_dist_mean": float(np.hypot(rx, ry).mean()) if len(p) else math.nan}
    for t in (1, 2, 3, 5, 8, speeds_upto):
        if t < speed.shape[1]:
            prof[f"speed_t{t}"] = float(np.nanmean(speed[:, t]))
    return prof


def profile_table(real_prof: dict, sim_prof: dict, title="") -> str:
    out = [title, "| defender behaviour | real | sim |", "| --- | --- | --- |"]
    for k in real_prof:
        a, b = real_prof[k], sim_prof.get(k, math.nan)
        out.append(f"| {k} | {a:.3f} | {b:.3f} |")
    return "\n".join(out)


# ------------------------------------------------------------------ command matching

def observed_commands(frames: np.ndarray, length: np.ndarray, pt=DEFAULT_PLAYER_TYPE):
    """What the real defender did between frames t and t+1: (i, t, kind, accel direction
    (field frame, rad), accel length) for the cycles where it was free to act (not tackling,
    ball not kickable); kind KIND_TURN when its body turned more than 0.5 deg, else KIND_DASH
    when it accelerated by more than 0.02 m/cycle^2 (its noise is below that at low speed),
    else 0 (no visible command)."""
    rows = []
    N = len(frames)
    for i in range(N):
        L = int(length[i])
        f = frames[i, :L]
        for t in range(L - 1):
            a, b = f[t], f[t + 1]
            if a[COL["dtackle"]] > 0.5 or b[COL["dtackle"]] > 0.5:
                continue
            dturn = abs(float(normalize_angle(b[COL["dbody"]] - a[COL["dbody"]])))
            acc = np.array([b[COL["dvx"]] / pt.player_decay - a[COL["dvx"]],
                            b[COL["dvy"]] / pt.player_decay - a[COL["dvy"]]])
            if dturn > math.radians(0.5):
                kind = KIND_TURN
            elif np.hypot(*acc) > 0.02:
                kind = KIND_DASH
            else:
                kind = 0
            rows.append((i, t, kind, math.atan2(acc[1], acc[0]), float(np.hypot(*acc))))
    return rows


def command_match(tr: DuelTraces, cfg: RolloutConfig, ages=(0, 1, 2, 3),
                  sp=DEFAULT_SERVER_PARAMS) -> dict[int, dict]:
    """For each information age: how often ``cfg``'s movement rule on the recorded state (the
    ball as recorded ``age`` cycles before, carried along its free path; the defender's own
    state current) gives the command the real defender executed: kind agreement (turn vs dash)
    and the median dash-direction error (deg) where both dash."""
    obs = observed_commands(tr.frames, tr.length, cfg.defender_type)
    obs = [o for o in obs if o[2] != 0]
    if not obs:
        return {}
    i = np.array([o[0] for o in obs])
    t = np.array([o[1] for o in obs])
    kind = np.array([o[2] for o in obs])
    adir = np.array([o[3] for o in obs])
    F = tr.frames
    de = PlayerState.create(F[i, t][:, [COL["dx"], COL["dy"]]], F[i, t][:, [COL["dvx"], COL["dvy"]]],
                            F[i, t][:, COL["dbody"]], sp=sp, ptype=cfg.defender_type)
    out = {}
    for age in ages:
        ta = np.maximum(t - age, 0)
        bpos, bvel = F[i, ta][:, [COL["bx"], COL["by"]]], F[i, ta][:, [COL["bvx"], COL["bvy"]]]
        k = (t - ta).astype(float)[:, None]
        bd = sp.ball_decay
        ball = BallState(bpos + bvel * (1 - bd ** k) / (1 - bd), bvel * bd ** k)
        mk, a1, a2 = move_command(cfg, de, ball, sp)
        same = mk == kind
        dash = (mk == KIND_DASH) & (kind == KIND_DASH)
        err = np.abs(normalize_angle(de.body + a2 - adir))[dash]
        out[age] = {"cycles": len(kind), "kind_agree": float(same.mean()),
                    "dash_dir_err_median_deg": float(np.degrees(np.median(err))) if err.size else math.nan,
                    "dash_dir_within_10deg": float((err < math.radians(10)).mean()) if err.size else math.nan,
                    "real_turn_share": float((kind == KIND_TURN).mean()),
                    "rule_turn_share": float((mk == KIND_TURN).mean())}
    return out


def start_miss_of(tr: DuelTraces) -> float:
    """The share of duels in which the real defender did nothing visible in the first cycle
    (released a cycle late by the trial harness): `RolloutConfig.start_miss`, measured."""
    f0, f1 = tr.frames[:, 0], tr.frames[:, 1]
    turned = np.abs(normalize_angle(f1[:, COL["dbody"]] - f0[:, COL["dbody"]])) > math.radians(0.5)
    moved = np.hypot(f1[:, COL["dvx"]], f1[:, COL["dvy"]]) > 0.02
    return float((~turned & ~moved).mean())


# ------------------------------------------------------------------ fitting

def fit_score(rows) -> float:
    """Lower is better: the largest |success sim - real| (points) over controllers, plus
    100 * (1 - the smallest agreement), each beyond its target (5 points, 70%) weighted 3x."""
    gap = max(abs(r["sim"] - r["real"]) * 100 for r in rows)
    agree = min(r["agree"] for r in rows) * 100
    return gap + 3 * max(0.0, gap - 5) + (100 - agree) + 3 * max(0.0, 70 - agree)


def grid(base: RolloutConfig, spec: dict[str, list]):
    keys = list(spec)
    for vals in itertools.product(*(spec[k] for k in keys)):
        yield dict(zip(keys, vals)), replace(base, **dict(zip(keys, vals)))


def _parse_value(v: str):
    if v.endswith("deg"):
        return math.radians(float(v[:-3]))
    if v in ("True", "False"):
        return v == "True"
    try:
        return int(v)
    except ValueError:
        try:
            return float(v)
        except ValueError:
            return v


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m offline.fit_defender", description=__doc__.split("\n")[0])
    ap.add_argument("--defender", default="chaser", choices=("chaser", "player"))
    ap.add_argument("--duels", type=int, default=120, help="the first N recorded duels")
    ap.add_argument("--data", default=str(DEFAULT_DATA), help="folder of the recorded traces")
    ap.add_argument("--controllers", default="lib,seed,straight")
    ap.add_argument("--seeds", type=int, default=2, help="simulated runs per duel (noise seeds)")
    ap.add_argument("--tags", default="r1,r2", help="the real runs: compared with the first, "
                    "the second for the real-real ceiling (h1: a held-out duel set, seed 77)")
    ap.add_argument("--before", action="store_true", help="the simulator's original defender")
    ap.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE",
                    help="RolloutConfig overrides (angles as 25deg)")
    ap.add_argument("--match", action="store_true", help="command matching per information age")
    ap.add_argument("--profile", action="store_true", help="the defender's behaviour, real vs sim")
    ap.add_argument("--fit", nargs="*", default=None, metavar="KEY=V1,V2",
                    help="grid over these parameters (e.g. reaction_delay=0,1,2 view_period=1,2)")
    args = ap.parse_args(argv)
    names = args.controllers.split(",")
    tags = tuple(args.tags.split(","))
    real = load_set(args.data, args.defender, names, tags=tags, duels=args.duels)
    if not real:
        print(f"error: no traces for {args.defender} in {args.data} "
              f"(record them: python -m offline.duel_traces --defender {args.defender} --out {args.data})",
              file=sys.stderr)
        return 1
    ctrl = controllers_by_name([n for n in names if n in real])
    r1 = {n: (t.get(tags[0]) or next(iter(t.values()))) for n, t in real.items()}
    duels = duels_of(next(iter(r1.values())))
    hashes = {t.meta.get("skill_hash") for tags in real.values() for t in tags.values()}
    from .duel_traces import skill_hash
    if hashes != {skill_hash()}:
        print(f"note: the skill's code changed since the recording ({', '.join(map(str, hashes))} "
              f"-> {skill_hash()}): simulated and real controllers may differ", file=sys.stderr)
    cfg = RolloutConfig() if args.before else PRESETS[args.defender]()
    over = dict(kv.split("=", 1) for kv in args.set)
    if not args.before and "start_miss" not in over:     # measured, not fitted
        cfg = replace(cfg, start_miss=round(float(np.mean([start_miss_of(t) for t in r1.values()])), 3))
    cfg = replace(cfg, **{k: _parse_value(v) for k, v in over.items()})
    print(f"config: {cfg}", file=sys.stderr)
    seeds = tuple(range(1, args.seeds + 1))
    label = "before (RolloutConfig())" if args.before else f"RolloutConfig.{args.defender}()"
    if args.fit is not None:
        spec = {kv.split("=")[0]: [_parse_value(v) for v in kv.split("=")[1].split(",")] for kv in args.fit}
        ranked = []
        for vals, c in grid(cfg, spec):
            rows = outcome_rows(real, simulate_set(ctrl, duels, c, seeds), tags)
            ranked.append((fit_score(rows), vals, rows))
            print(f"{fit_score(rows):7.1f}  {vals}  " + "  ".join(
                f"{r['controller']}: {100 * r['sim']:.1f} vs {100 * r['real']:.1f} agree {100 * r['agree']:.0f}"
                for r in rows), flush=True)
        ranked.sort(key=lambda x: x[0])
        print(f"\nbest: {ranked[0][1]}")
        print(outcome_table(ranked[0][2], f"\n{args.defender}, {len(duels)} duels, best of the grid"))
        return 0
    sims = simulate_set(ctrl, duels, cfg, seeds, record=args.profile)
    print(outcome_table(outcome_rows(real, sims, tags),
                        f"{args.defender}: real vs simulated ({label}; {len(duels)} duels, {len(seeds)} seeds)"))
    if args.profile:
        for n in ctrl:
            s = sims[n][0]
            print(profile_table(defender_profile(r1[n].frames, r1[n].length),
                                defender_profile(s.frames, s.length), f"\n{n}: the {args.defender}'s behaviour"))
    if args.match:
        for n in ctrl:
            print(f"\n{n}: the rule on the real state, per information age (cycles)")
            for age, m in command_match(r1[n], cfg).items():
                print(f"  age {age}: " + ", ".join(f"{k} {v:.3f}" for k, v in m.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
