"""The trajectory-plan model shared by the online player and the offline evolution.

A plan (Section III.B of the paper) is a set of nodes around an obstacle, in the obstacle's plan
frame, each with an acceleration, a body direction and a ball direction; Delaunay triangulation
and interpolation (eq. 1) read a plan anywhere. A library holds one plan per obstacle field
position and blends them the same way (Section IV).
"""
from __future__ import annotations

__version__ = "0.1.0"

import functools as _functools
from importlib import resources as _resources

from .errors import PlanError
from .frames import (angle_field_to_plan, angle_plan_to_field, field_to_plan, frame_angle,
                     plan_to_field, wrap_angle)
from .library import PlanLibrary
from .model import ACCEL_RANGE, ANGLE_RANGE, PlanValues, TrajectoryPlan
from .triangulation import Triangulation, mean_angle, triangulation_for
from .io import load, load_library, load_plan, save_library, save_plan


def data_path(name: str) -> str:
    """Path of a file shipped in plans/data (``seed.yaml``, ``library.yaml``)."""
    return str(_resources.files(__name__).joinpath("data", name))


@_functools.lru_cache(maxsize=1)
def seed_plan() -> TrajectoryPlan:
    """The hand-designed seed plan shipped in the package (the paper's Fig. 2 role).

    Loaded once; plans are immutable (their arrays are read-only), so it is shared."""
    return load_plan(data_path("seed.yaml"))


def default_library() -> PlanLibrary:
    """The library shipped in the package: the evolved one if present, else the seed plan alone."""
    import os
    path = data_path("library.yaml")
    if os.path.exists(path):
        return load_library(path)
    return PlanLibrary([[0.0, 0.0]], [seed_plan()], {"source": "seed plan only"})


__all__ = ["PlanError", "TrajectoryPlan", "PlanValues", "PlanLibrary", "Triangulation",
           "triangulation_for", "mean_angle", "load", "load_plan", "save_plan", "load_library",
           "save_library", "seed_plan", "default_library", "data_path", "field_to_plan",
           "plan_to_field", "angle_field_to_plan", "angle_plan_to_field", "frame_angle",
           "wrap_angle", "ACCEL_RANGE", "ANGLE_RANGE", "__version__"]
