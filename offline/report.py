"""``python -m offline.report LIBRARY --out DIR``: the paper's figures for a plan library.

Writes PNG and SVG of each figure into DIR (matplotlib, the ``plot`` extra, Agg canvas):

- ``plan``, ``seed_plan``: a plan's nodes, their Delaunay triangulation, a body-direction and a
  ball-direction arrow per node and accel as node colour (Fig. 4a-d); the library blended at
  one obstacle position (default: the cell nearest the field centre) and the seed plan;
- ``trajectories``: simulated dribbles (dribbler and defender) from x = -12 m in the plan frame
  of that obstacle, seed plan beside library, outcome marked (Figs. 2 and 6);
- ``field``: the plan as a field, body direction arrows coloured by accel on a grid (Fig. 4f);
- ``distributions``: accel over the plane, dribbler speed over the plane and its histogram
  from simulated dribbles starting at x = -9 m with one common speed (Fig. 7);
- ``fitness``: best, mean and worst fitness per generation averaged over the library's cells
  (independent GA runs) with their min-max spread, from ``<stem>.history.csv`` (Fig. 5);
  skipped with a note when there is no history;
- ``library``: the pitch, the obstacle cells, their Delaunay triangulation, a mean body
  direction arrow per cell coloured by its mean accel, over the blended mean accel.

Plan frame: obstacle at the origin, +x towards the opponent goal, metres. Speeds are shown in
m/s (10 x m/cycle, as the paper does); angles are drawn as arrows.

The work is split by job: `offline.report_data` (simulated dribbles, fitness history),
`offline.report_draw` (matplotlib, Agg canvas, shared axes helpers) and
`offline.report_figures` (one function per figure); this module writes the report and is the
command line.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

import plans
from plans import PlanError, PlanLibrary, TrajectoryPlan

from agent import field as pitch
from agent.skills.dribble import DribbleSkill

from .report_data import (CYCLES_PER_SECOND, FitnessHistory, ReportError, default_obstacle,
                          fig2_starts, history_path_for, read_history, simulate_dribbles)
from .report_draw import MatplotlibMissing, _from, _mpl, accel_norm, save_figure
from .report_figures import (distributions_figure, field_figure, fitness_figure, library_figure,
                             plan_figure, trajectories_figure)
# Re-exported: they keep the old import paths (``from offline.report import X``) working.
from .report_data import HISTORY_COLUMNS, Dribbles  # noqa: F401
from .report_draw import FORMATS, MATPLOTLIB_HINT  # noqa: F401
from .report_figures import ACCEL_CMAP  # noqa: F401

FIGURES = ("plan", "seed_plan", "trajectories", "field", "distributions", "fitness", "library")


# ---------------------------------------------------------------- the report

def _cell_label(library: PlanLibrary, obstacle: np.ndarray) -> str:
    d = np.hypot(*(library.obstacle_positions - obstacle).T)
    i = int(np.argmin(d))
    at = f"obstacle ({obstacle[0]:g}, {obstacle[1]:g}) m"
    return f"{at}, cell {i}" if d[i] < 1e-9 else f"{at}, blended"


def write_report(library: PlanLibrary, out: str | Path, *, obstacle=None,
                 history: FitnessHistory | None = None, starts: int = 7, cycles: int = 80,
                 speed: float = 0.4, seed: TrajectoryPlan | None = None,
                 log: Callable[[str], None] = print) -> list[Path]:
    """Draw every figure of the report into ``out`` (created); the paths written.

    ``obstacle``: field position (m) of the plan shown (default `default_obstacle`);
    ``history``: the fitness history (None: fitness.png is skipped with a note); ``starts``:
    lateral start positions of the dribbles (Fig. 2: x = -12 m; Fig. 7: 2 x starts - 1 at
    x = -9 m); ``cycles``: rollout length; ``speed``: initial speed (m/cycle) of every start;
    ``seed``: the "before" plan (default `plans.seed_plan`)."""
    _mpl()
    if cycles < 1:
        raise ReportError(f"cycles must be at least 1, got {cycles}")
    if not (math.isfinite(speed) and speed >= 0):
        raise ReportError(f"speed must be a finite number >= 0 m/cycle, got {speed}")
    ob = default_obstacle(library) if obstacle is None else np.asarray(obstacle, float).reshape(2)
    half = np.array([pitch.PITCH_HALF_LENGTH, pitch.PITCH_HALF_WIDTH])
    if not (np.isfinite(ob).all() and (np.abs(ob) <= half).all()):
        raise ReportError(f"obstacle ({ob[0]:g}, {ob[1]:g}) is not on the pitch "
                          f"(|x| <= {pitch.PITCH_HALF_LENGTH}, |y| <= {pitch.PITCH_HALF_WIDTH})")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    seed = seed if seed is not None else plans.seed_plan()
    if not np.array_equal(seed.positions, library.node_positions):
        log("note: the seed plan's nodes differ from the library's; figures still compare them")
    plan = library.blend(ob)
    where = _cell_label(library, ob)
    norm = accel_norm(plan.accel, seed.accel)
    seed_skill, lib_skill = DribbleSkill(seed), DribbleSkill(library)
    written: list[Path] = []

    def emit(fig, name):
        written.extend(save_figure(fig, out, name))

    emit(plan_figure(plan, f"Library plan at {where}", norm), "plan")
    emit(plan_figure(seed, "Seed plan (hand-designed, before evolution)", norm), "seed_plan")

    st = fig2_starts(starts, speed, behind=12.0)
    before = simulate_dribbles(seed_skill, ob, st, cycles, "before: seed plan")
    after = simulate_dribbles(lib_skill, ob, st, cycles, "after: evolved library")
    emit(trajectories_figure(before, after, seed, plan,
                             f"Simulated dribbles {_from(before, 12.0)} at "
                             f"{speed * CYCLES_PER_SECOND:g} m/s against the defender, plan frame "
                             f"of the {where}; noise off, at most {cycles} cycles"), "trajectories")
    emit(field_figure(plan, f"Library plan at {where} as a field", norm=norm), "field")

    st9 = fig2_starts(2 * starts - 1, speed, behind=9.0, half_width=6.0)
    runs = [simulate_dribbles(seed_skill, ob, st9, cycles, "seed plan"),
            simulate_dribbles(lib_skill, ob, st9, cycles, "evolved library")]
    emit(distributions_figure(plan, runs, f"Library plan at {where}: acceleration and simulated "
                              f"dribbler speed (all starts at {speed * CYCLES_PER_SECOND:g} m/s)",
                              norm=norm), "distributions")
    if history is None:
        log("note: fitness.png skipped (no fitness history)")
    else:
        emit(fitness_figure(history), "fitness")
    emit(library_figure(library), "library")
    return written


def _load(path: str) -> PlanLibrary:
    obj = plans.load(path)
    if isinstance(obj, TrajectoryPlan):
        return PlanLibrary([[0.0, 0.0]], [obj], {"source": f"single plan {path}"})
    return obj


def main(argv: Sequence[str] | None = None) -> int:
    """Command line; returns the exit status (1 on a bad input or without matplotlib)."""
    ap = argparse.ArgumentParser(prog="python -m offline.report",
                                 description=__doc__.splitlines()[0].split(": ", 1)[-1])
    ap.add_argument("library", metavar="LIBRARY", help="plan library YAML (a plan file also works)")
    ap.add_argument("--out", required=True, help="folder for the figures (created)")
    ap.add_argument("--obstacle", nargs=2, type=float, metavar=("X", "Y"), default=None,
                    help="obstacle field position (m) of the plan shown (default: the cell "
                         "nearest the field centre)")
    ap.add_argument("--history", default=None,
                    help="fitness history CSV (default: the one beside LIBRARY, if any)")
    ap.add_argument("--starts", type=int, default=7,
                    help="lateral start positions of the simulated dribbles (default 7)")
    ap.add_argument("--cycles", type=int, default=80, help="rollout length in cycles (default 80)")
    ap.add_argument("--speed", type=float, default=0.4,
                    help="initial dribbler speed, m/cycle (default 0.4 = 4 m/s)")
    args = ap.parse_args(argv)
    err = sys.stderr
    try:
        _mpl()
    except MatplotlibMissing as exc:
        print(exc, file=err)
        return 1
    try:
        library = _load(args.library)
        if args.history is not None:
            history = read_history(args.history)
        else:
            hp = history_path_for(args.library, library)
            history = read_history(hp) if hp.exists() else None
            if history is None:
                print(f"note: no fitness history at {hp}", file=err)
        written = write_report(library, args.out, obstacle=args.obstacle, history=history,
                               starts=args.starts, cycles=args.cycles, speed=args.speed,
                               log=lambda m: print(m, file=err))
    except (PlanError, ReportError) as exc:
        print(f"{ap.prog}: error: {exc}", file=err)
        return 1
    except OSError as exc:
        print(f"{ap.prog}: error: cannot write {args.out}: {exc}", file=err)
        return 1
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
