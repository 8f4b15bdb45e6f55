"""EVOLVE: `offline.build_plans`' cell evolution for one cell, from the edited plan.

Run by the editor as ``python -m offline.editor.evolve_job`` in a subprocess (so it can be
stopped, and the server stays responsive). It reads one JSON job from stdin::

    {"plan": [[x, y, accel, body_dir, ball_dir], ...],   # degrees, the edited plan
     "obstacle": [x, y], "cell": i,                        # field frame; the build's cell index
     "generations": N, "population": P, "selection": "...", "fitness": "mixed", "seed": 0}

builds the same `CellTask` as ``python -m offline.build_plans`` would for that cell (its
defaults: `BUILD_ROLLOUT`, the build's `BuildConfig`), with the edited plan as the seed, runs
`build_plans.run_cell`, and writes JSON lines to stdout: ``{"generation": g, "total": G,
"best": f}`` as it goes, then ``{"done": true, "values": [[accel, body_dir, ball_dir], ...],
"best_fitness": f, "seed_fitness": f, "history": [[best, mean, worst], ...], "seconds": s}``
or ``{"error": "..."}``.
"""
from __future__ import annotations

import json
import math
import sys

import numpy as np


def _emit(rec: dict) -> None:
    sys.stdout.write(json.dumps(rec) + "\n")
    sys.stdout.flush()


def settings_for(job: dict):
    """The build's settings for the job, as ``build_plans`` makes them from its flags."""
    from offline import build_plans
    from offline.config import build_config
    values = {"grid": "1x1"}
    for key, name in (("generations", "generations"), ("population", "population_size"),
                      ("selection", "selection"), ("fitness", "fitness"), ("seed", "seed")):
        if job.get(key) is not None:
            values[name] = job[key]
    return build_config(build_plans.with_build_defaults(values))


def run(job: dict) -> dict:
    from offline import build_plans
    from plans import TrajectoryPlan
    rows = np.asarray(job["plan"], float)
    seed = TrajectoryPlan(rows[:, :2], rows[:, 2], np.radians(rows[:, 3]), np.radians(rows[:, 4]))
    settings = settings_for(job)
    G = settings.ga.generations
    ob = (float(job["obstacle"][0]), float(job["obstacle"][1]))
    task = build_plans.CellTask(int(job.get("cell", 0)), ob, np.asarray(seed.positions, float),
                                seed.values(), settings.ga, settings.fitness_kind,
                                settings.cell_fitness(), settings.seed, settings.validation_top,
                                settings.validation_duels)

    def progress(cell: int, gen: int, best: float) -> None:
        _emit({"generation": gen, "total": G, "best": best})

    _emit({"generation": 0, "total": G, "best": None,
           "settings": {"generations": G, "population": settings.ga.population_size,
                        "selection": settings.ga.selection, "fitness": settings.fitness_kind,
                        "seed": settings.seed, "obstacle": list(ob), "cell": task.index}})
    r = build_plans.run_cell(task, progress)
    g = r.genome
    values = [[round(float(a), 6), round(math.degrees(b), 4), round(math.degrees(c), 4)]
              for a, b, c in g]
    return {"done": True, "values": values, "best_fitness": float(r.best_fitness),
            "seed_fitness": float(r.seed_fitness), "history": r.history.tolist(),
            "seconds": r.seconds, "generation": G, "total": G}


def main() -> int:
    try:
        job = json.loads(sys.stdin.read())
        _emit(run(job))
    except Exception as exc:          # reported to the page, not a traceback
        _emit({"error": f"{type(exc).__name__}: {exc}"})
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
