"""``python -m offline.evaluate``: simulated dribbles against the defender, from held-out starts.

Compares, on the same obstacle positions and start states (`offline.simulate.held_out_starts`:
a fixed set the GA never sees), with the server's noise on:

- ``seed``: the hand-designed seed plan (`plans.seed_plan`);
- ``library``: the evolved library (``--library``, default the shipped one);
- ``straight``: a straight-dribble baseline, no plan: the same skill with every node saying
  "body towards the goal, ball straight ahead, full dash" and no danger term (kick ahead and run).

Writes a Markdown table and a CSV: success rate with its 95% Wilson interval, mean cycles of
the successful dribbles with a 95% t interval, and the causes of the failures. Then the duel set
in simulation (`offline.sim_duels`) against the defenders fitted to the real chaser and player
(``sim_duels_<defender>.md`` / ``.csv``), to set beside the real tables below.

Then the same controllers play the duel set of issue 13 on a real rcssserver 19: by default one
this command starts (the built one, `offline.rcss`, or ``rcssserver`` on PATH; 127.0.0.1, free
ports, synch mode, coach on, fullstate for the defenders; stopped when done; skipped with one
line when there is none; ``--no-real`` skips it), or with ``--real-server HOST:PORT:COACH_PORT``
a running one (started with ``server::coach=true``, synch mode advised,
``server::fullstate_r=true`` for the chaser), placed and watched through its trainer port
(`offline.real.rules.duel_starts` / `offline.real_trials.run_duels`: ``--real-starts``
held-out duels), against each ``--defender`` (``chaser``, ``player``, ``helios``; several at
once): one table per defender,
``real_results_<defender>.md`` / ``.csv``, with the success and the strict success rate (a
defender tackle that touched the ball also loses) and their 95% Wilson intervals.

``--start-distance LOW HIGH`` and ``--start-lateral M`` draw the duels (real and simulated)
from another range of starts than the held-out set's 6-10 m and 1 m, from the same seed (e.g.
``--start-distance 2 14 --start-lateral 4``: start states the GA was not trained on); each
real table then comes with the success rate by start distance in 2 m bins
(``real_by_distance_<defender>.md``).

``--exact-state``: our dribbler plays on the server's exact state instead of its own vision
(the server started here runs with ``server::fullstate_l=true``; `agent.world.fullstate`), and
the simulated tables give it the exact defender (``obstacle_noise`` 0): the simulator against
the server with perception out of the comparison, and the perception's cost against a run
without the flag.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

import plans
from plans import PlanError

from agent.skills.dribble import DribbleParams, DribbleSkill

from .duel_tables import (DuelRow, distance_bins, distance_markdown, duel_csv, duel_markdown,
                          csv_text, fmt_number, md_table, summarise_duels)
from .real.rules import HELD_OUT_DISTANCE, HELD_OUT_LATERAL
from .real.sides import SERVER_ARGS
from .simulate import (LOSS_CAUSES, LOST, SUCCESS, TIMEOUT, RolloutConfig, RolloutResult,
                       Simulator, held_out_starts)
from .stats import mean_interval, wilson_interval

DEFAULT_OBSTACLES = [(x, y) for x in (-30.0, -10.0, 10.0, 30.0) for y in (-20.0, 0.0, 20.0)]
REAL_OBSTACLES = [(-30.0, 10.0), (-10.0, -10.0), (0.0, 0.0), (10.0, 10.0), (30.0, 0.0)]


@dataclass
class Row:
    """One controller's results over all trials."""

    name: str
    trials: int
    successes: int
    success_low: float
    success_high: float
    cycles_mean: float
    cycles_low: float
    cycles_high: float
    causes: dict[str, int]

    @property
    def success_rate(self) -> float:
        return self.successes / self.trials if self.trials else float("nan")


def straight_skill(params: DribbleParams = DribbleParams()) -> DribbleSkill:
    """The no-plan baseline: straight towards the goal, ball ahead, full dash, no danger term."""
    seed = plans.seed_plan()
    n = len(seed)
    plan = seed.with_values(np.ones(n), np.zeros(n), np.zeros(n), {"source": "straight baseline"})
    return DribbleSkill(plan, replace(params, w_danger=0.0))


def summarise(name: str, results: list[RolloutResult]) -> Row:
    """A table row from the rollouts of one controller."""
    outcome = np.concatenate([r.outcome for r in results])
    cause = np.concatenate([r.cause for r in results])
    cycles = np.concatenate([r.cycles for r in results])
    n, k = len(outcome), int((outcome == SUCCESS).sum())
    lo, hi = wilson_interval(k, n)
    m, clo, chi = mean_interval(cycles[outcome == SUCCESS], lower=0.0)
    causes = {label: int(((outcome == LOST) & (cause == c)).sum()) for c, label in LOSS_CAUSES.items()}
    causes["timeout"] = int((outcome == TIMEOUT).sum())
    return Row(name, n, k, lo, hi, m, clo, chi, causes)


def evaluate(controllers: dict[str, DribbleSkill], obstacles, n_starts: int = 24,
             seed: int = 7, config: RolloutConfig = RolloutConfig()) -> list[Row]:
    """Run every controller from the same held-out starts at every obstacle position."""
    starts = held_out_starts(n_starts)
    rows = []
    for name, skill in controllers.items():
        sim = Simulator(skill, config)
        results = [sim.run(ob, starts, seed=seed + i) for i, ob in enumerate(obstacles)]
        rows.append(summarise(name, results))
    return rows


def evaluate_real(controllers: dict[str, DribbleSkill], obstacles, n_starts: int, host: str,
                  port: int, coach_port: int, defender: str = "player") -> list[Row]:
    """The simulator's comparison (its starts and rules) as trials on a running rcssserver
    against ``defender`` (see `offline.real_trials.run_trials`)."""
    from .real_trials import run_trials
    starts = held_out_starts(n_starts)
    return [summarise(name, run_trials(skill, obstacles, starts, port, coach_port, host,
                                       defender=defender))
            for name, skill in controllers.items()]


def evaluate_duels(controllers: dict[str, DribbleSkill], n_duels: int, host: str, port: int,
                   coach_port: int, defender: str = "chaser", distance=HELD_OUT_DISTANCE,
                   lateral: float = HELD_OUT_LATERAL) -> tuple[list[DuelRow], dict]:
    """Every controller on the same held-out duels against ``defender`` on a running server
    (the dribbler ``distance`` (lo, hi) m in front of the defender, up to ``lateral`` m aside:
    by default the held-out set's 6-10 m and 1 m): the table rows and each controller's
    DuelResult."""
    from .real.rules import duel_starts
    from .real_trials import run_duel_set
    res = run_duel_set(controllers, duel_starts(n_duels, distance=distance, lateral=lateral),
                       port, coach_port, host, defender)
    return [summarise_duels(name, defender, r) for name, r in res.items()], res


#: how often the simulated duel tables play each duel (noise seeds seed, seed + 1, ...): one
#: pass of 300 duels moves a controller's simulated rate by +-3-6 points from seed to seed
SIM_REPEATS = 4


def simulate_duel_rows(controllers: dict[str, DribbleSkill], n_duels: int, defender: str,
                       seed: int, repeats: int = SIM_REPEATS, exact_state: bool = False,
                       distance=HELD_OUT_DISTANCE, lateral: float = HELD_OUT_LATERAL
                       ) -> list[DuelRow]:
    """The same held-out duels in simulation (`offline.sim_duels`) against the defender
    fitted to the real ``defender`` (``RolloutConfig.chaser()`` / ``.player()``), each played
    ``repeats`` times with other noise seeds (trials = repeats x n_duels): the simulator's
    expected rate, to hold against one real run. ``exact_state``: our dribbler knows the
    defender exactly (``obstacle_noise`` 0), as on a server sending it fullstate.
    ``distance``, ``lateral``: the start set's range, as in `evaluate_duels`."""
    from .real.rules import DuelResult, duel_starts
    from .sim_duels import simulate_duels
    config = {"chaser": RolloutConfig.chaser, "player": RolloutConfig.player}[defender](
        **({"obstacle_noise": 0.0} if exact_state else {}))
    duels = duel_starts(n_duels, distance=distance, lateral=lateral)
    return [summarise_duels(name, f"{defender} (simulated)", DuelResult.concat(
                [simulate_duels(skill, duels, config, seed=seed + k).result
                 for k in range(repeats)]))
            for name, skill in controllers.items()]


def parse_server(text: str) -> tuple[str, int, int]:
    """``HOST:PORT:COACH_PORT`` -> (host, port, coach_port); ValueError naming the fault."""
    parts = text.rsplit(":", 2)
    if len(parts) != 3 or not parts[1].isdigit() or not parts[2].isdigit():
        raise ValueError(f"--real-server must be HOST:PORT:COACH_PORT (e.g. 127.0.0.1:6000:6001), "
                         f"got {text!r}")
    return parts[0], int(parts[1]), int(parts[2])


def markdown(rows: list[Row]) -> str:
    """The results as a Markdown table."""
    causes = list(rows[0].causes) if rows else []
    head = ["controller", "trials", "success rate (95% CI)", "mean cycles of successes (95% CI)"] + causes
    return md_table(head, [[r.name, str(r.trials),
                            f"{r.success_rate:.1%} ({r.success_low:.1%}-{r.success_high:.1%})",
                            f"{fmt_number(r.cycles_mean)} ({fmt_number(r.cycles_low)}-"
                            f"{fmt_number(r.cycles_high)})"] + [str(r.causes[c]) for c in causes]
                           for r in rows])


def to_csv(rows: list[Row]) -> str:
    """The results as CSV text."""
    causes = list(rows[0].causes) if rows else []
    return csv_text(["controller", "trials", "successes", "success_rate", "success_low",
                     "success_high", "cycles_mean", "cycles_low", "cycles_high"] + causes,
                    [[r.name, r.trials, r.successes, f"{r.success_rate:.4f}",
                      f"{r.success_low:.4f}", f"{r.success_high:.4f}", f"{r.cycles_mean:.2f}",
                      f"{r.cycles_low:.2f}", f"{r.cycles_high:.2f}"] + [r.causes[c] for c in causes]
                     for r in rows])



def _real_tables(tables: dict, controllers: dict[str, DribbleSkill], args, real,
                 where: str) -> bool:
    """Play the duel set on the server ``real`` (host, port, coach port) against each
    defender of ``args.defender``, adding a table each to ``tables``; True after an error
    (printed, naming the defender and the server)."""
    from .real.rules import duel_starts
    from .real.sides import HeliosUnavailable
    start = -duel_starts(args.real_starts, distance=args.start_distance,
                         lateral=args.start_lateral).starts.self_pos[:, 0]
    for defender in dict.fromkeys(args.defender):
        try:
            rows, res = evaluate_duels(controllers, args.real_starts, *real, defender=defender,
                                       distance=args.start_distance, lateral=args.start_lateral)
            tables[f"real_results_{defender}"] = rows
            tables[f"real_by_distance_{defender}"] = distance_markdown(
                res, start, distance_bins(args.start_distance))
        except HeliosUnavailable as exc:
            print(f"real-server trials against helios skipped: {exc}", file=sys.stderr)
        except (OSError, RuntimeError) as exc:
            print(f"error: real-server trials against {defender} on {where}: {exc}",
                  file=sys.stderr)
            return True
    return False


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m offline.evaluate", description=__doc__.splitlines()[0])
    ap.add_argument("--library", default=None, help="evolved library YAML (default: the shipped one)")
    ap.add_argument("--starts", type=int, default=24, help="held-out start states per obstacle (default 24)")
    ap.add_argument("--seed", type=int, default=7, help="noise seed (default 7)")
    ap.add_argument("--out", default=None, help="folder for results.md and results.csv (default: print)")
    ap.add_argument("--real-server", metavar="HOST:PORT:COACH_PORT", default=None,
                    help="play the duels on this running rcssserver (server::coach=true; the "
                    "chaser needs server::fullstate_r=true) instead of one started here")
    ap.add_argument("--no-real", action="store_true",
                    help="simulated dribbles only: no real-server duels (by default they run "
                    "on an rcssserver started here when one is built or on PATH)")
    ap.add_argument("--real-starts", type=int, default=40,
                    help="held-out duels for the real-server trials (default 40)")
    ap.add_argument("--exact-state", action="store_true",
                    help="our dribbler on the server's fullstate (server::fullstate_l=true on the "
                    "server started here), the simulated one on the exact defender")
    ap.add_argument("--defender", nargs="+", choices=("chaser", "player", "helios"),
                    default=["chaser"], help="the real-server defenders, one table each "
                    "(default chaser; the chaser needs server::fullstate_r=true)")
    ap.add_argument("--start-distance", type=float, nargs=2, metavar=("LOW", "HIGH"),
                    default=list(HELD_OUT_DISTANCE), help="the duels' start distance range, "
                    "dribbler to defender (m; default the held-out set's 6 10)")
    ap.add_argument("--start-lateral", type=float, default=HELD_OUT_LATERAL, metavar="M",
                    help="the dribbler up to M m to the side of the axis (default 1)")
    args = ap.parse_args(argv)
    if args.starts < 1 or args.real_starts < 1:
        ap.error("--starts and --real-starts must be at least 1")
    lo, hi = args.start_distance
    if not (0.0 < lo <= hi < 60.0) or not (0.0 <= args.start_lateral < 30.0):
        ap.error(f"--start-distance must be 0 < LOW <= HIGH < 60 and --start-lateral within "
                 f"[0, 30) (metres), got {lo:g} {hi:g} and {args.start_lateral:g}")
    if args.exact_state and (args.real_server or args.no_real):
        ap.error("--exact-state needs the server this command starts (not --real-server or "
                 "--no-real)")
    real = None
    if args.real_server:
        try:
            real = parse_server(args.real_server)
        except ValueError as exc:
            ap.error(str(exc))
    try:
        lib = plans.load_library(args.library) if args.library else plans.default_library()
    except PlanError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    obstacles = [tuple(o) for o in lib.obstacle_positions] if len(lib) > 1 else DEFAULT_OBSTACLES
    controllers = {"seed plan": DribbleSkill(plans.seed_plan()), "evolved library": DribbleSkill(lib),
                   "straight (no plan)": straight_skill()}
    tables = {"results": evaluate(controllers, obstacles, args.starts, args.seed)}
    for defender in dict.fromkeys(args.defender):
        if defender in ("chaser", "player"):      # HELIOS has no simulated counterpart
            tables[f"sim_duels_{defender}"] = simulate_duel_rows(
                controllers, args.real_starts, defender, args.seed, exact_state=args.exact_state,
                distance=args.start_distance, lateral=args.start_lateral)
    if real is not None:
        if _real_tables(tables, controllers, args, real, args.real_server):
            return 1
    elif not args.no_real:
        from .rcss.server import RealServerError, RealServerUnavailable, find_rcssserver, \
            running_real_server
        try:
            found = find_rcssserver()
        except RealServerUnavailable as exc:
            found, why = None, str(exc)
        else:
            why = "no rcssserver built or on PATH (python -m offline.rcss build)"
        if found is None:
            print(f"real-server duels skipped: {why}", file=sys.stderr)
        else:
            try:
                # fullstate for the chaser (the dribblers see as players do), the (done)s
                # polled every 200 us
                with tempfile.TemporaryDirectory(prefix="rcss-evaluate-") as tmp, \
                        running_real_server(Path(tmp), extra_args=SERVER_ARGS + (
                            ("server::fullstate_l=true",) if args.exact_state else ())) as srv:
                    where = f"the rcssserver started here ({srv.host}:{srv.port})"
                    if _real_tables(tables, controllers, args,
                                    (srv.host, srv.port, srv.coach_port), where):
                        return 1
            except (RealServerError, RealServerUnavailable) as exc:
                print(f"error: could not start rcssserver: {exc}", file=sys.stderr)
                return 1
    state = "our dribbler on the exact state" if args.exact_state else "our dribbler's own vision"
    starts = (f"start distance {lo:g}-{hi:g} m, up to {args.start_lateral:g} m aside"
              if (lo, hi, args.start_lateral) != (*HELD_OUT_DISTANCE, HELD_OUT_LATERAL)
              else "held-out duel set")
    for name, rows in tables.items():
        if name.startswith("real_by_distance_"):
            if args.out:
                Path(args.out).mkdir(parents=True, exist_ok=True)
                (Path(args.out) / f"{name}.md").write_text(rows)
                print(f"wrote {Path(args.out) / (name + '.md')}")
            print(f"\nsuccess by start distance against the {name[17:]} ({starts}):")
            print(rows, end="")
            continue
        duel = name.startswith(("real_results_", "sim_duels_"))
        md, text = (duel_markdown(rows), duel_csv(rows)) if duel else (markdown(rows), to_csv(rows))
        if args.out:
            out = Path(args.out)
            out.mkdir(parents=True, exist_ok=True)
            (out / f"{name}.md").write_text(md)
            (out / f"{name}.csv").write_text(text)
            print(f"wrote {out / (name + '.md')} and {out / (name + '.csv')}")
        if name.startswith("sim_duels_"):
            print(f"\nsimulated duels against the defender fitted to the real {name[10:]} "
                  f"(the same duels: {starts}, {args.real_starts} per controller; {state}):")
        elif duel:
            print(f"\nreal rcssserver duels against the {rows[0].defender if rows else name[13:]} "
                  f"({starts}, {args.real_starts} trials per controller; {state}):")
        print(md, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
