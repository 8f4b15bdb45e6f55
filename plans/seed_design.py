"""The hand design of the seed plan (``plans/data/seed.yaml``), written down as rules.

The paper's designers placed nodes by hand in DEdit (Fig. 2). Ours are placed on a grid around
the obstacle and given values by three rules a person would apply, written here so that the
seed is reproducible: ``python -m plans.seed_design [--out plans/data/seed.yaml]``.

Plan frame: obstacle at the origin, +x towards the opponent goal; the dribbler comes from -x.

- side: pass the obstacle on the side the dribbler is already on (``y >= 0``: the +y side);
- body_dir (straight when far, swerve when near): head for a point ``CLEARANCE`` metres beside
  the obstacle (beside it when more than 3 m in front, 3 m ahead of the dribbler when nearer);
  nodes already wider than the clearance go straight; past the obstacle the swerve fades out
  over about 3 m; limited to +-60 deg;
- ball_dir (ball on the side away from the obstacle): up to 45 deg away from the obstacle's
  bearing, strongest when the obstacle is beside the dribbler, fading beyond ~6 m;
- accel: full dash, easing to 0.85 close in front of the obstacle so the ball stays kickable.
"""
from __future__ import annotations

import argparse
import math

import numpy as np

from .io import save_plan
from .model import TrajectoryPlan

CLEARANCE = 3.0          # metres beside the obstacle to pass at
XS = (-12.0, -9.0, -6.0, -4.0, -2.5, -1.0, 0.5, 2.0, 4.0, 7.0)
YS = (-7.0, -4.0, -2.0, 2.0, 4.0, 7.0)
XS_CENTRE = (-12.0, -9.0, -6.0, -4.0, -2.5, -1.2, 1.5, 4.0, 7.0)

HEADER = """Seed trajectory plan: hand-designed, the role of the paper's Fig. 2 plan.
Plan frame: obstacle at (0, 0), +x towards the opponent goal, metres; angles in degrees.
accel: fraction of the maximum dash acceleration; body_dir: desired body direction;
ball_dir: desired ball direction relative to the body (Table I ranges: [-90, 90] deg).
Designed by the rules in plans/seed_design.py (python -m plans.seed_design):
pass on the side the dribbler is on, aiming 3 m beside the obstacle (straight when far or
already wide, swerve when near, straighten once past); ball up to 45 deg on the side away from
the obstacle when it is near; full dash except 0.85 just in front of the obstacle."""


def node_positions() -> np.ndarray:
    """The seed's 69 node positions (plan frame, metres)."""
    grid = [(x, y) for x in XS for y in YS]
    return np.array(grid + [(x, 0.0) for x in XS_CENTRE])


def design(positions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """accel, body_dir, ball_dir (radians) the rules give at plan-frame positions (n, 2)."""
    x, y = positions[:, 0], positions[:, 1]
    side = np.where(y >= 0, 1.0, -1.0)
    ahead = np.where(x < -3.0, -x, 3.0)                       # metres to the aim point along x
    body = np.arctan2(side * CLEARANCE - y, ahead)
    body = np.where(np.abs(y) >= CLEARANCE, 0.0, body)        # already wide: straight
    body = np.where(x > 0, body * np.exp(-x / 3.0), body)     # past: straighten out
    body = np.clip(body, -math.radians(60), math.radians(60))
    d = np.hypot(x, y)
    rel = (np.arctan2(-y, -x) - body + np.pi) % (2 * np.pi) - np.pi   # obstacle bearing from body
    strength = math.radians(45) * np.exp(-((d - 1.0) / 5.0) ** 2)
    ball = -strength * np.clip(2 * np.sin(rel), -1, 1)
    accel = np.where(x < 0, 0.85 + 0.15 * (1 - np.exp(-(d / 3.0) ** 2)), 1.0)
    # a person types round numbers
    return (np.round(accel, 2), np.radians(np.round(np.degrees(body), 1)),
            np.radians(np.round(np.degrees(ball), 1)))


def seed() -> TrajectoryPlan:
    """The seed plan the rules give."""
    pos = node_positions()
    accel, body, ball = design(pos)
    return TrajectoryPlan(pos, accel, body, ball,
                          {"source": "hand-designed seed (plans/seed_design.py)",
                           "clearance_m": CLEARANCE})


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m plans.seed_design", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="plans/data/seed.yaml", help="where to write the seed plan")
    args = ap.parse_args(argv)
    save_plan(seed(), args.out, header=HEADER)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
