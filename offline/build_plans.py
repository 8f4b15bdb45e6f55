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
"""
from __future__ import annotations

import argparse
import concurrent.futures as cf
import hashlib
import json
import math
import multiprocessing
import os
import queue as queue_mod
import shutil
import sys
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence, TextIO

import numpy as np
import yaml

from plans.io import atomic_write

from .config import CONFIG_KEYS, BuildConfig, ConfigError, build_config, load_config_file
from .fitness import FitnessConfig, make_fitness, rollout_available
from .ga import GAConfig, SELECTIONS, evolve

DEFAULT_OUT = "plans/data/library.yaml"
CHECKPOINT_FORMAT = 1


# ---------------------------------------------------------------- one cell (runs in a worker)

@dataclass(frozen=True)
class CellTask:
    """What a worker needs to evolve one cell's plan (picklable)."""

    index: int
    obstacle: tuple[float, float]        # field frame, metres
    nodes: np.ndarray                    # (n, 2) plan frame, metres
    seed_genome: np.ndarray              # (n, 3) accel, body_dir, ball_dir (radians)
    ga: GAConfig
    fitness_kind: str
    fitness: FitnessConfig
    seed: int


@dataclass(frozen=True)
class CellResult:
    """An evolved cell: best genome (n, 3), its fitness, history (G, 3), initial stats (3,)."""

    index: int
    genome: np.ndarray
    best_fitness: float
    history: np.ndarray
    initial_stats: np.ndarray
    seconds: float


_PROGRESS_QUEUE: Any = None              # set in pool workers by _init_worker


def _init_worker(q) -> None:
    global _PROGRESS_QUEUE
    _PROGRESS_QUEUE = q


def cell_seeds(seed: int, index: int) -> tuple[np.random.SeedSequence, int]:
    """Cell ``index``'s GA seed sequence and rollout seed, from the build seed only."""
    ga_ss, rollout_ss = np.random.SeedSequence([seed, index]).spawn(2)
    return ga_ss, int(rollout_ss.generate_state(1)[0])


def run_cell(task: CellTask, progress: Callable[[int, int, float], None] | None = None) -> CellResult:
    """Evolve one cell's plan. ``progress(cell, generation, best)`` is called now and then."""
    t0 = time.perf_counter()
    ga_ss, rollout_seed = cell_seeds(task.seed, task.index)
    fitness = make_fitness(task.fitness_kind, task.nodes, np.asarray(task.obstacle, float),
                           task.fitness, seed=rollout_seed)
    report = progress
    if report is None and _PROGRESS_QUEUE is not None:
        q = _PROGRESS_QUEUE
        report = lambda c, g, b: q.put((c, g, b))   # noqa: E731
    on_gen = None
    if report is not None:
        last = [0.0]
        total = task.ga.generations

        def on_gen(g: int, stats: np.ndarray) -> None:
            now = time.perf_counter()
            if now - last[0] >= 0.25 or g == total:
                last[0] = now
                report(task.index, g, float(stats[0]))
    res = evolve(task.seed_genome, fitness, task.ga, np.random.default_rng(ga_ss), on_generation=on_gen)
    return CellResult(task.index, res.best_genome, res.best_fitness, res.history,
                      res.initial_stats, time.perf_counter() - t0)


# ---------------------------------------------------------------- checkpoints

def cells_dir(out: Path) -> Path:
    """The checkpoint folder of a build writing ``out``."""
    return out.with_name(out.name + ".cells")


def history_path(out: Path) -> Path:
    """The fitness-history CSV beside the library ``out``."""
    return out.with_name(out.stem + ".history.csv")


def _atomic_write(path: Path, write: Callable[[Any], None], mode: str = "wb") -> None:
    atomic_write(path, write, mode)


def build_identity(settings: BuildConfig, nodes: np.ndarray, seed_genome: np.ndarray) -> dict:
    """What decides a build's output, as plain data, with its sha256 fingerprint."""
    seed_hash = hashlib.sha256(np.ascontiguousarray(nodes, float).tobytes()
                               + np.ascontiguousarray(seed_genome, float).tobytes()).hexdigest()
    ident = {"format": CHECKPOINT_FORMAT, "version": package_version(),
             "seed_plan_sha256": seed_hash, **settings.to_dict()}
    ident["fingerprint"] = hashlib.sha256(json.dumps(ident, sort_keys=True).encode()).hexdigest()
    return ident


def _cell_file(folder: Path, index: int) -> Path:
    return folder / f"cell_{index:04d}.npz"


def write_checkpoint(folder: Path, result: CellResult, fingerprint: str) -> None:
    """One finished cell, atomically."""
    def write(f) -> None:
        np.savez(f, index=np.int64(result.index), genome=result.genome,
                 best_fitness=np.float64(result.best_fitness), history=result.history,
                 initial_stats=result.initial_stats, seconds=np.float64(result.seconds),
                 fingerprint=np.array(fingerprint))
    _atomic_write(_cell_file(folder, result.index), write)


def read_checkpoints(folder: Path, fingerprint: str, n_cells: int, n_nodes: int,
                     generations: int, log: Callable[[str], None]) -> dict[int, CellResult]:
    """The finished cells of the build with this fingerprint (unreadable files are redone)."""
    found: dict[int, CellResult] = {}
    for i in range(n_cells):
        p = _cell_file(folder, i)
        if not p.exists():
            continue
        try:
            with np.load(p, allow_pickle=False) as z:
                r = CellResult(int(z["index"]), z["genome"].copy(), float(z["best_fitness"]),
                               z["history"].copy(), z["initial_stats"].copy(), float(z["seconds"]))
                fp = str(z["fingerprint"])
        except Exception as exc:  # a damaged file: redo the cell
            log(f"checkpoint {p.name} is unreadable ({exc}); cell {i} will be evolved again")
            continue
        if (fp != fingerprint or r.index != i or r.genome.shape != (n_nodes, 3)
                or r.history.shape != (generations, 3)):
            log(f"checkpoint {p.name} belongs to another build; cell {i} will be evolved again")
            continue
        found[i] = r
    return found


def prepare_checkpoints(folder: Path, identity: dict, resume: bool,
                        log: Callable[[str], None]) -> None:
    """Check (with --resume) or reset (without) the checkpoint folder; write its build.yaml."""
    build_file = folder / "build.yaml"
    if resume and build_file.exists():
        try:
            old = yaml.safe_load(build_file.read_text(encoding="utf-8")) or {}
        except (OSError, yaml.YAMLError) as exc:
            raise ConfigError(f"cannot read {build_file}: {exc}") from None
        if old.get("fingerprint") != identity["fingerprint"]:
            diff = sorted(k for k in set(old) | set(identity)
                          if k != "fingerprint" and old.get(k) != identity.get(k))
            raise ConfigError(
                f"--resume: the checkpoints in {folder} come from a build with other parameters "
                f"(differing: {', '.join(diff) or 'unknown'}); rerun with the same parameters, "
                f"or without --resume to start afresh")
        return
    if not resume and folder.exists():
        old_cells = sorted(folder.glob("cell_*.npz"))
        if old_cells:
            log(f"starting afresh: discarding {len(old_cells)} checkpoint(s) in {folder} "
                f"(use --resume to keep them)")
        for p in old_cells:
            p.unlink()
    text = yaml.safe_dump(identity, sort_keys=True)
    _atomic_write(build_file, lambda f: f.write(text), mode="w")


# ---------------------------------------------------------------- executors and progress

class InlineExecutor(cf.Executor):
    """Runs each call at submit, in this process (``--workers 1``)."""

    def submit(self, fn, /, *args, **kwargs) -> cf.Future:
        fut: cf.Future = cf.Future()
        try:
            fut.set_result(fn(*args, **kwargs))
        except BaseException as exc:
            if isinstance(exc, (KeyboardInterrupt, SystemExit)):
                raise
            fut.set_exception(exc)
        return fut


def _fmt_seconds(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = int(round(s))
    if s < 60:
        return f"{s}s"
    if s < 3600:
        return f"{s // 60}m{s % 60:02d}s"
    return f"{s // 3600}h{(s % 3600) // 60:02d}m"


class Progress:
    """Cells done, generation, best fitness, ETA: one live line on a terminal, log lines otherwise."""

    def __init__(self, total: int, already: int, generations: int, stream: TextIO,
                 live: bool | None = None) -> None:
        self.total = total
        self.done = already
        self.new_done = 0
        self.generations = max(generations, 1)
        self.stream = stream
        self.live = stream.isatty() if live is None else live
        self.partial: dict[int, int] = {}
        self.t0 = time.perf_counter()
        self._last_draw = 0.0
        self._line = ""

    def eta(self) -> float:
        work_done = self.new_done * self.generations + sum(self.partial.values())
        work_left = (self.total - self.done) * self.generations - sum(self.partial.values())
        if work_done <= 0 or time.perf_counter() - self.t0 < 2.0:
            return math.inf                   # too early to tell: shown as "?"
        return (time.perf_counter() - self.t0) * work_left / work_done

    def log(self, text: str) -> None:
        if self.live and self._line:
            self.stream.write("\r\x1b[K")
        self.stream.write(text + "\n")
        if self.live and self._line:
            self.stream.write(self._line)
        self.stream.flush()

    def generation(self, cell: int, gen: int, best: float) -> None:
        self.partial[cell] = gen
        if not self.live:
            return
        now = time.perf_counter()
        if now - self._last_draw < 0.1:
            return
        self._last_draw = now
        self._line = (f"cells {self.done}/{self.total} | cell {cell}: generation {gen}/"
                      f"{self.generations} best {best:.6g} | ETA {_fmt_seconds(self.eta())}")
        self.stream.write("\r\x1b[K" + self._line)
        self.stream.flush()

    def cell_done(self, r: CellResult, obstacle: Sequence[float]) -> None:
        self.partial.pop(r.index, None)
        self.done += 1
        self.new_done += 1
        msg = (f"cell {r.index} done ({self.done}/{self.total}): obstacle ({obstacle[0]:g}, "
               f"{obstacle[1]:g}), best fitness {r.best_fitness:.6g} (seed {r.initial_stats[0]:.6g}), "
               f"{r.seconds:.1f}s; ETA {_fmt_seconds(self.eta()) if self.done < self.total else '0s'}")
        if self.live:
            self._line = f"cells {self.done}/{self.total} | ETA {_fmt_seconds(self.eta())}"
        self.log(msg)

    def close(self) -> None:
        if self.live and self._line:
            self.stream.write("\r\x1b[K")
            self.stream.flush()
            self._line = ""


# ---------------------------------------------------------------- the build

def available_cores() -> int:
    """Cores this process may run on."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def package_version() -> str:
    """The installed package's version (rcss-dribble), else plans.__version__."""
    try:
        from importlib.metadata import version
        return version("rcss-dribble")
    except Exception:
        import plans
        return str(getattr(plans, "__version__", "unknown"))


def load_seed_plan():
    """The hand-made seed plan (plans.seed_plan), or a ConfigError saying why not."""
    try:
        import plans
        return plans.seed_plan()
    except Exception as exc:
        raise ConfigError(f"cannot load the seed plan (plans.seed_plan): {exc}") from None


def build(settings: BuildConfig, out: str | os.PathLike, *, workers: int = 1,
          executor: cf.Executor | None = None, resume: bool = False,
          stream: TextIO | None = None, live: bool | None = None, seed_plan=None):
    """Evolve every cell and write the library, its history CSV; returns the PlanLibrary.

    ``executor``: any concurrent.futures Executor (e.g. a Dask client's); when None, an
    in-process one for ``workers == 1`` or a process pool of ``workers``. Finished cells are
    checkpointed; ``resume`` keeps those of an earlier run with the same parameters.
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
                      settings.fitness_kind, settings.fitness, settings.seed)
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

    lib_plans = []
    for i in range(len(tasks)):
        r = results[i]
        lib_plans.append(seed.with_values(
            r.genome[:, 0], r.genome[:, 1], r.genome[:, 2],
            metadata={"cell": i, "best_fitness": float(r.best_fitness),
                      "seed_fitness": float(r.initial_stats[0])}))
    meta = {"generator": "offline.build_plans", "version": identity["version"],
            **settings.to_dict(), "seed_plan_sha256": identity["seed_plan_sha256"],
            "cell_order": "cell i = ix * NY + iy (x-major)",
            "history": history_path(out).name}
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


def write_history(path: Path, results: dict[int, CellResult], generations: int) -> None:
    """CSV: cell, generation, best, mean, worst (generation 0 = initial population), atomically."""
    lines = ["cell,generation,best,mean,worst"]
    for i in sorted(results):
        r = results[i]
        rows = np.vstack([r.initial_stats[None], r.history])
        for g, (b, m, w) in enumerate(rows):
            lines.append(f"{i},{g},{float(b)!r},{float(m)!r},{float(w)!r}")
    text = "\n".join(lines) + "\n"
    _atomic_write(path, lambda f: f.write(text), mode="w")


class BuildError(RuntimeError):
    """A cell failed while evolving."""


# ---------------------------------------------------------------- command line

#: The build's default generation count and population. Each evaluated plan plays duels against
#: the simulated chaser (below), which costs ~40 ms a plan (the duel executor weighs ~100
#: courses a decision): 20 individuals x 30 generations keep the default 7x5 build within 10
#: minutes on 2 cores. `offline.ga.GAConfig` keeps Table I's 1000 generations (population 50).
BUILD_GENERATIONS = 30
BUILD_POPULATION = 20

#: The build's default rollout options: duels against the simulated defender fitted to the real
#: chaser (`RolloutConfig.chaser`, `offline.sim_duels`: the real duel set's rules, our player's
#: brain), 6 duel starts drawn as the held-out duel set's but from the training seed, the
#: server's noise on (the same noise for every plan of a generation). A config file's
#: ``rollout`` replaces it.
BUILD_ROLLOUT = {"defender": "chaser", "n_starts": 6, "noise": True}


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
    return ap


def settings_from_args(args: argparse.Namespace) -> BuildConfig:
    """The file's settings with the flags applied on top (ConfigError when wrong)."""
    values = load_config_file(args.config) if args.config else {}
    flags = {"grid": args.grid, "generations": args.generations,
             "population_size": args.population, "selection": args.selection,
             "fitness": args.fitness, "seed": args.seed}
    values.update({k: v for k, v in flags.items() if v is not None})
    values.setdefault("generations", BUILD_GENERATIONS)
    values.setdefault("population_size", BUILD_POPULATION)
    values.setdefault("rollout", dict(BUILD_ROLLOUT))
    return build_config(values)


def _dask_executor(address: str):
    try:
        from distributed import Client
    except ImportError:
        raise ConfigError("--dask needs the 'dask' extra (pip install 'rcss-dribble[dask]'), "
                          "which is not installed") from None
    try:
        client = Client(address, timeout="10s")
    except Exception as exc:
        raise ConfigError(f"cannot reach the Dask scheduler at {address!r}: {exc}") from None
    return client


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
        client = _dask_executor(args.dask) if args.dask else None
    except ConfigError as exc:
        ap.error(str(exc))
    workers = args.workers or available_cores()
    try:
        try:
            build(settings, out, workers=workers, resume=args.resume, seed_plan=seed,
                  executor=client.get_executor() if client is not None else None)
        except ConfigError as exc:          # a --resume mismatch, found before any cell runs
            ap.error(str(exc))
        except BuildError as exc:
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
