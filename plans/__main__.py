"""``python -m plans show|check [FILE]``: summarise or validate a plan or library file.

``show`` prints nodes, hull, value ranges and library cells (FILE defaults to the shipped seed
plan); ``check`` validates and exits 1 with the error on a bad file, 0 otherwise.
"""
from __future__ import annotations

import argparse
import sys

import numpy as np
from scipy.spatial import ConvexHull

from . import PlanError, PlanLibrary, TrajectoryPlan, data_path, load


def _plan_summary(plan: TrajectoryPlan, indent: str = "") -> list[str]:
    pos = plan.positions
    hull = ConvexHull(pos)
    deg = np.degrees
    return [
        f"{indent}nodes: {len(plan)} ({len(plan.triangulation.simplices)} Delaunay triangles)",
        f"{indent}hull: x [{pos[:, 0].min():g}, {pos[:, 0].max():g}] m, "
        f"y [{pos[:, 1].min():g}, {pos[:, 1].max():g}] m, area {hull.volume:.1f} m^2, "
        f"{len(hull.vertices)} hull nodes",
        f"{indent}accel: [{plan.accel.min():.3f}, {plan.accel.max():.3f}] of max dash",
        f"{indent}body_dir: [{deg(plan.body_dir.min()):.1f}, {deg(plan.body_dir.max()):.1f}] deg",
        f"{indent}ball_dir: [{deg(plan.ball_dir.min()):.1f}, {deg(plan.ball_dir.max()):.1f}] deg",
    ]


def show(path: str) -> str:
    """The summary text of a plan or library file."""
    obj = load(path)
    lines = [f"file: {path}"]
    if isinstance(obj, PlanLibrary):
        ob = obj.obstacle_positions
        lines += [f"kind: library, {len(obj)} cells",
                  f"obstacle positions: x [{ob[:, 0].min():g}, {ob[:, 0].max():g}] m, "
                  f"y [{ob[:, 1].min():g}, {ob[:, 1].max():g}] m "
                  f"({len(obj.cell_triangulation.simplices)} Delaunay triangles)"]
        lines += _plan_summary(obj.plans[0])[:2]
        acc = np.stack([p.accel for p in obj.plans])
        body = np.degrees(np.stack([p.body_dir for p in obj.plans]))
        ball = np.degrees(np.stack([p.ball_dir for p in obj.plans]))
        lines += [f"accel over cells: [{acc.min():.3f}, {acc.max():.3f}]",
                  f"body_dir over cells: [{body.min():.1f}, {body.max():.1f}] deg",
                  f"ball_dir over cells: [{ball.min():.1f}, {ball.max():.1f}] deg"]
        for i, (o, p) in enumerate(zip(ob, obj.plans)):
            fit = p.metadata.get("fitness")
            extra = f"  fitness {fit:.4g}" if isinstance(fit, (int, float)) else ""
            lines.append(f"  cell {i}: obstacle ({o[0]:g}, {o[1]:g}){extra}")
    else:
        lines.append("kind: plan")
        lines += _plan_summary(obj)
    meta = obj.metadata
    if meta:
        lines.append("metadata:")
        lines += [f"  {k}: {v}" for k, v in meta.items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m plans", description="Inspect trajectory-plan files.")
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("show", help="summarise a plan or library file")
    s.add_argument("file", nargs="?", default=None, help="plan or library YAML (default: the seed plan)")
    c = sub.add_parser("check", help="validate a plan or library file (exit 1 if invalid)")
    c.add_argument("file", help="plan or library YAML")
    args = ap.parse_args(argv)
    path = args.file or data_path("seed.yaml")
    try:
        if args.command == "show":
            print(show(path))
        else:
            obj = load(path)
            what = f"library of {len(obj)} cells" if isinstance(obj, PlanLibrary) else f"plan of {len(obj)} nodes"
            print(f"{path}: ok ({what})")
    except PlanError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
