"""Build the plan library: one evolved plan per cell of a grid of obstacle field positions.

``python -m offline.build_plans [--grid 7x5] [--generations N] ... [--out plans/data/library.yaml]``

Each cell's plan is evolved from the hand-made seed plan (`plans.seed_plan`) by the GA of
`offline.ga`, scored by the fitness of `offline.fitness` for that obstacle position. Cells run
in parallel: in-process for ``--workers 1``, in a process pool otherwise, or on a Dask cluster
with ``--dask ADDRESS``; all three through the ``concurrent.futures.Executor`` interface.

Reproducible: cell i's random numbers come from ``SeedSequence([seed, i])``, so the library is
the same bytes whatever the worker count or executor. Resumable: each finished cell is written
to ``<out>.cells/cell_NNNN.npz`` (atomically) beside a ``build.yaml`` naming the parameters;
``--resume`` keeps the finished cells of a build with the same parameters (a different one is
an error). When every cell is done the library is written atomically by `plans.save_library`
with its parameters in the metadata (no timestamp), the fitness history beside it as
``<out stem>.history.csv`` (cell, generation, best, mean, worst; generation 0 is the initial
population), and the checkpoint folder is removed.

The work is split by job: `offline.evolve_cell` (one cell's task, result and GA run),
`offline.checkpoints` (the checkpoint files and the fitness history CSV),
`offline.build_progress` (the progress display) and `offline.build_executors` (where the cells
run); this module runs the build and is the command line.
"""
from __future__ import annotations

import argparse
import concurrent.futures as cf
import copy
import multiprocessing
import os
import queue as queue_mod
import shutil
import sys
import time
from collections import deque
from pathlib import Path
from typing import Sequence, TextIO

import numpy as np

from .build_executors import InlineExecutor, _dask_executor, available_cores
from .build_progress import Progress, _fmt_seconds
from .checkpoints import (build_identity, cells_dir, history_path, prepare_checkpoints,
                          read_checkpoints, write_checkpoint, write_history)
from .config import CONFIG_KEYS, BuildConfig, ConfigError, build_config, load_config_file
from .evolve_cell import CellTask, _init_worker, run_cell
from .fitness import rollout_available
from .real_rescore import (REAL_DEFENDERS, RealPhaseError, RealRescore, check_server_spec,
                           run_real_phase, server_play)
from .ga import SELECTIONS
# Re-exported: they keep the old import paths (``from offline.build_plans import X``) working.
from .checkpoints import CHECKPOINT_FORMAT, package_version  # noqa: F401
from .evolve_cell import CellResult, cell_seeds  # noqa: F401

DEFAULT_OUT = "plans/data/library.yaml"


# ---------------------------------------------------------------- the build

def load_seed_plan():
    """The hand-made seed plan (plans.seed_plan), or a ConfigError saying why not."""
    try:
        import plans
        return plans.seed_plan()
    except Exception as exc:
        raise ConfigError(f"cannot load the seed plan (plans.seed_plan): {exc}") from None


def build(settings: BuildConfig, out: str | os.PathLike, *, workers: int = 1,
          executor: cf.Executor | None = None, resume: bool = False,
          stream: TextIO | None = None, live: bool | None = None, seed_plan=None,
          real: RealRescore | None = None, real_play=None):
    """Evolve every cell and write the library, its history CSV; returns the PlanLibrary.

    ``executor``: any concurrent.futures Executor (e.g. a Dask client's); when None, an
    in-process one for ``workers == 1`` or a process pool of ``workers``. Finished cells are
    checkpointed; ``resume`` keeps those of an earlier run with the same parameters. With
    ``real``, every cell's validation candidates are then re-scored on a real server and the
    best by real trials kept (`offline.real_rescore`): the one ``real_play`` opens
    (`offline.real_rescore.server_play`; None: an rcssserver started here).
    """
    import plans

    out = Path(out)
    stream = sys.stderr if stream is None else stream
    seed = load_seed_plan() if seed_plan is None else seed_plan
    nodes = np.asarray(seed.positions, float)
    seed_genome = seed.values()
    obstacles = settings.obstacle_positions()
    identity = build_identity(settings, nodes, seed_genome)
    folder = cells_dir(out)
    G = settings.ga.generations

    def log(text: str) -> None:
        stream.write(text + "\n")
        stream.flush()

    prepare_checkpoints(folder, identity, resume, log)
    results = read_checkpoints(folder, identity["fingerprint"], len(obstacles), len(nodes), G, log) \
        if resume else {}
    if resume:
        log(f"resuming: {len(results)} of {len(obstacles)} cells already done")
    tasks = [CellTask(i, (float(o[0]), float(o[1])), nodes, seed_genome, settings.ga,
                      settings.fitness_kind, settings.cell_fitness(), settings.seed,
                      settings.validation_top, settings.validation_duels)
             for i, o in enumerate(obstacles)]
    progress = Progress(len(tasks), len(results), G, stream, live)
    log(f"building {len(tasks)} cells ({settings.grid[0]}x{settings.grid[1]}), "
        f"{settings.ga.population_size} individuals x {G} generations, fitness "
        f"{settings.fitness_kind}, selection {settings.ga.selection}, seed {settings.seed}")

    own = executor is None
    q = None
    if own:
        if workers <= 1:
            executor = InlineExecutor()
        else:
            ctx = multiprocessing.get_context()
            q = ctx.Queue()
            executor = cf.ProcessPoolExecutor(max_workers=max(1, min(workers, len(tasks))),
                                              mp_context=ctx, initializer=_init_worker,
                                              initargs=(q,))
    inline = isinstance(executor, InlineExecutor)
    in_flight = 1 if inline else max(2 * workers, 1) if own else len(tasks)
    todo = deque(t for t in tasks if t.index not in results)
    pending: dict[cf.Future, int] = {}

    def drain() -> None:
        if q is None:
            return
        while True:
            try:
                c, g, b = q.get_nowait()
            except (queue_mod.Empty, OSError, EOFError):
                return
            progress.generation(c, g, b)

    try:
        while todo or pending:
            while todo and len(pending) < in_flight:
                t = todo.popleft()
                if inline:
                    fut = executor.submit(run_cell, t, progress.generation)
                else:
                    fut = executor.submit(run_cell, t)
                pending[fut] = t.index
            done, _ = cf.wait(pending, timeout=0.2, return_when=cf.FIRST_COMPLETED)
            drain()
            for fut in sorted(done, key=lambda f: pending[f]):
                i = pending.pop(fut)
                try:
                    r = fut.result()
                except Exception as exc:
                    raise BuildError(f"cell {i} at obstacle ({obstacles[i][0]:g}, "
                                     f"{obstacles[i][1]:g}) failed: {type(exc).__name__}: {exc}") from exc
                write_checkpoint(folder, r, identity["fingerprint"])
                results[i] = r
                progress.cell_done(r, obstacles[i])
    except BaseException:
        for fut in pending:
            fut.cancel()
        if own:
            executor.shutdown(wait=False, cancel_futures=True)
        progress.close()
        raise
    if own:
        executor.shutdown(wait=True)
    progress.close()
    if real is not None:
        results = run_real_phase(results, obstacles, settings.cell_spread(), real,
                                 real_play or server_play(None, real.defender), folder,
                                 identity["fingerprint"], seed, log)

    lib_plans = []
    for i in range(len(tasks)):
        r = results[i]
        lib_plans.append(seed.with_values(
            r.genome[:, 0], r.genome[:, 1], r.genome[:, 2], metadata=cell_metadata(r)))
    meta = {"generator": "offline.build_plans", "version": identity["version"],
            **settings.to_dict(), "seed_plan_sha256": identity["seed_plan_sha256"],
            "cell_order": "cell i = ix * NY + iy (x-major)",
            "history": history_path(out).name}
    if real is not None:
        meta["real_server"] = real.to_dict()
    lib = plans.PlanLibrary(obstacles, lib_plans, meta)
    header = (f"Plan library: {len(tasks)} cells evolved from the seed plan by "
              f"python -m offline.build_plans\n(parameters in metadata; fitness history in "
              f"{history_path(out).name})")
    plans.save_library(lib, out, header=header)
    write_history(history_path(out), results, G)
    shutil.rmtree(folder, ignore_errors=True)
    log(f"wrote {out} ({len(tasks)} cells) and {history_path(out)} in "
        f"{_fmt_seconds(time.perf_counter() - progress.t0)}")
    return lib


def cell_metadata(r: CellResult) -> dict:
    """A library cell's metadata: its index, the GA's best and the seed's fitness (training
    duels), and with validation the kept plan (``kept``: "seed" or "GA rank r") with its and
    the seed's validation scores. Re-scored on a real server, ``kept`` is the real trials'
    choice, ``validation_kept`` the simulated validation's, and ``real_trials`` /
    ``real_successes`` list each candidate's real duels and successes (the seed first)."""
    meta = {"cell": r.index, "best_fitness": float(r.best_fitness)}
    if np.isfinite(r.seed_fitness):
        meta["seed_fitness"] = float(r.seed_fitness)
    if r.validation is not None:
        meta["kept"] = r.kept
        meta["validation_score"] = float(r.validation[r.chosen])
        meta["seed_validation_score"] = float(r.validation[0])
    if r.real is not None:
        meta["validation_kept"], meta["kept"] = r.kept, r.real.kept
        meta["real_trials"] = [int(v) for v in r.real.trials]
        meta["real_successes"] = [int(v) for v in r.real.successes]
    return meta


class BuildError(RuntimeError):
    """A cell failed while evolving."""


# ---------------------------------------------------------------- command line

#: The build's default generation count and population. Each evaluated plan plays duels against
#: the simulated chaser (below), ~50 ms a plan with 24 duels in a batch of 35 plans (the duel
#: executor weighs ~100 courses a decision): 20 individuals x 12 generations, with the
#: validation, keep the default 7x5 build within 10 minutes on 2 cores (7 min here). Fewer
#: duels for more generations found worse plans (`docs/duel-executor.md`, seventh session).
#: `offline.ga.GAConfig` keeps Table I's 1000 generations (population 50).
BUILD_GENERATIONS = 12
BUILD_POPULATION = 20

#: The build's default rollout options: duels against the simulated defender fitted to the real
#: chaser (`RolloutConfig.chaser`, `offline.sim_duels`: the real duel set's rules, our player's
#: brain), 24 duel starts drawn as the held-out duel set's but from the training seed, the
#: server's noise on (the same noise for every plan of a generation), the duels' defenders
#: spread over the cell's share of the grid (``obstacle_spread: cell``: up to half a grid step
#: from the cell, within the duel sets' range). A config file's ``rollout`` replaces it; with
#: ``defender: [chaser, player]`` the duels are split between both fitted defenders (measured:
#: no gain against either, simulated or real, and a 9 min 15 s build; `docs/duel-executor.md`).
BUILD_ROLLOUT = {"defender": "chaser", "n_starts": 24, "noise": True, "obstacle_spread": "cell"}

#: The build's initial population (`offline.ga`'s heading variants): the seed turned by these
#: angles and straight plans at these headings (degrees), then mutants of the seed.
BUILD_SEED_ROTATIONS = [-60.0, -45.0, -30.0, -15.0, 15.0, 30.0, 45.0, 60.0]
BUILD_STRAIGHT_HEADINGS = [-60.0, -30.0, 0.0, 30.0, 60.0]

#: The build's validation (`offline.evolve_cell.validate`): the seed and the GA's 5 best on
#: 240 other duels, the best of them kept.
BUILD_VALIDATION_TOP = 5
BUILD_VALIDATION_DUELS = 240



def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m offline.build_plans",
        description="Evolve one trajectory plan per cell of a grid of obstacle field positions "
                    "(GA of Section III.C from the hand-made seed plan) and write the plan library.",
        epilog="Settings file keys: " + ", ".join(CONFIG_KEYS) + ". Flags override the file.")
    ap.add_argument("--grid", metavar="NXxNY",
                    help="cells along x and y of the obstacle-position grid over the field "
                         "(x in [-45, 45], y in [-28, 28] m unless the config says otherwise); "
                         "default 7x5")
    ap.add_argument("--generations", type=int, metavar="N",
                    help=f"generation count per cell (default {BUILD_GENERATIONS}: the rollout "
                         "fitness fits the whole grid in 10 minutes on 2 cores; Table I's 1000 "
                         "with --generations 1000)")
    ap.add_argument("--population", type=int, metavar="N",
                    help=f"population size (default {BUILD_POPULATION})")
    ap.add_argument("--selection", choices=SELECTIONS,
                    help="parent selection: roulette wheel (Table I), rank, stochastic universal "
                         "sampling, tournament")
    ap.add_argument("--fitness", choices=("paper", "rollout", "mixed"),
                    help="paper: eqs. (5)-(8); rollout: simulated dribbles (needs offline.simulate); "
                         "mixed: weighted sum of both (default mixed)")
    ap.add_argument("--seed", type=int, metavar="N",
                    help="build seed; cell i uses SeedSequence([seed, i]) (default 0)")
    ap.add_argument("--workers", type=int, metavar="N",
                    help=f"parallel worker processes (default: all cores, {available_cores()} here); "
                         "1 runs in this process; ignored with --dask")
    ap.add_argument("--dask", metavar="ADDRESS",
                    help="run the cells on the Dask cluster whose scheduler is at ADDRESS "
                         "(e.g. tcp://scheduler-host:8786; needs the 'dask' extra)")
    ap.add_argument("--config", metavar="FILE",
                    help="YAML file of GA, fitness and grid parameters (unknown keys are an error)")
    ap.add_argument("--out", metavar="FILE", default=DEFAULT_OUT,
                    help=f"library file to write (default {DEFAULT_OUT}); checkpoints go to "
                         "FILE.cells/, the fitness history to <FILE stem>.history.csv")
    ap.add_argument("--resume", action="store_true",
                    help="keep the finished cells of an interrupted build with the same parameters")
    ap.add_argument("--real-server", nargs="?", const="here", metavar="HOST:PORT:COACH_PORT",
                    help="then re-score each cell's validation candidates (the seed and the GA's "
                         "best) in real duels and keep the best by real trials: on an rcssserver "
                         "started here (alone), or on a running one (synch mode, coach on, "
                         "server::fullstate_r=true for the chaser); 600 duels a cell, about 17 min "
                         "for the 7x5 grid here")
    ap.add_argument("--real-duels", type=int, metavar="N", default=RealRescore.duels,
                    help=f"real duels for every candidate (default {RealRescore.duels}); the best "
                         f"{RealRescore.finalists} play twice as many more")
    ap.add_argument("--real-defender", choices=REAL_DEFENDERS, default=RealRescore.defender,
                    help=f"the real-server defender (default {RealRescore.defender})")
    return ap


def settings_from_args(args: argparse.Namespace) -> BuildConfig:
    """The file's settings with the flags applied on top (ConfigError when wrong)."""
    values = load_config_file(args.config) if args.config else {}
    flags = {"grid": args.grid, "generations": args.generations,
             "population_size": args.population, "selection": args.selection,
             "fitness": args.fitness, "seed": args.seed}
    values.update({k: v for k, v in flags.items() if v is not None})
    return build_config(with_build_defaults(values))


def with_build_defaults(values: dict) -> dict:
    """``values`` (flat settings) with the build's defaults for what they leave out: the
    generations, population and rollout options, and with a rollout fitness the heading
    variants and the validation (the constants above). Changes and returns ``values``."""
    values.setdefault("generations", BUILD_GENERATIONS)
    values.setdefault("population_size", BUILD_POPULATION)
    values.setdefault("rollout", copy.deepcopy(BUILD_ROLLOUT))
    if values.get("fitness", "mixed") == "paper":
        return values
    values.setdefault("seed_rotations", list(BUILD_SEED_ROTATIONS))
    values.setdefault("straight_headings", list(BUILD_STRAIGHT_HEADINGS))
    rollout = values["rollout"] if isinstance(values["rollout"], dict) else {}
    if rollout.get("defender") is not None or rollout.get("starts") == "random":
        values.setdefault("validation_top", BUILD_VALIDATION_TOP)     # drawn starts only
        values.setdefault("validation_duels", BUILD_VALIDATION_DUELS)
    return values


def real_settings(args: argparse.Namespace, settings: BuildConfig):
    """(RealRescore, open_play) for ``--real-server``, else (None, None); ConfigError for a
    build with no validation candidates, a bad server or duel count, before any cell runs."""
    if args.real_server is None:
        return None, None
    if settings.validation_top < 1:
        raise ConfigError("--real-server re-scores the validation's candidates: the build needs "
                          "validation_top >= 1 (a rollout or mixed fitness with duels)")
    spec = None if args.real_server == "here" else args.real_server
    try:
        real = RealRescore(duels=args.real_duels, final_duels=2 * args.real_duels,
                           defender=args.real_defender)
        check_server_spec(spec)
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    return real, server_play(spec, real.defender)


def main(argv: Sequence[str] | None = None) -> int:
    """Command line; returns the exit status (2 for bad options, before any work)."""
    ap = _parser()
    args = ap.parse_args(argv)
    try:
        settings = settings_from_args(args)
        if args.workers is not None and args.workers < 1:
            raise ConfigError(f"--workers must be at least 1, got {args.workers}")
        if settings.fitness_kind != "paper":
            ok, why = rollout_available()
            if not ok:
                raise ConfigError(f"fitness {settings.fitness_kind!r}: {why}")
        out = Path(args.out)
        if out.is_dir():
            raise ConfigError(f"--out {args.out!r} is a directory; give a file name")
        seed = load_seed_plan()
        real, real_play = real_settings(args, settings)
        client = _dask_executor(args.dask) if args.dask else None
    except ConfigError as exc:
        ap.error(str(exc))
    workers = args.workers or available_cores()
    try:
        try:
            build(settings, out, workers=workers, resume=args.resume, seed_plan=seed,
                  executor=client.get_executor() if client is not None else None,
                  real=real, real_play=real_play)
        except ConfigError as exc:          # a --resume mismatch, found before any cell runs
            ap.error(str(exc))
        except (BuildError, RealPhaseError) as exc:
            print(f"{ap.prog}: error: {exc}; finished cells are kept, rerun with --resume",
                  file=sys.stderr)
            return 1
        except OSError as exc:
            print(f"{ap.prog}: error: {exc}", file=sys.stderr)
            return 1
        except KeyboardInterrupt:
            print(f"\n{ap.prog}: interrupted; finished cells are kept in {cells_dir(out)}, "
                  "rerun with --resume", file=sys.stderr)
            return 130
    finally:
        if client is not None:
            client.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
