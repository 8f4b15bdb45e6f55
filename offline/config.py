"""Settings of a plan-library build: the GA, the fitness, the grid of obstacle positions, the seed.

A settings file is YAML (read with ``yaml.safe_load``): one flat mapping whose keys are

- the GA parameters, the fields of `offline.ga.GAConfig` (``population_size``, ``generations``,
  ``selection``, ``parent_selection_probability``, ``crossover_probability``,
  ``crossover_weight_range``, ``mutation_coefficient``, ``initial_mutation_coefficient``,
  ``mutation_rate``, ``grn_sigma``, ``tournament_size``, ``rank_pressure``, ``keep_seed``,
  ``seed_rotations``, ``straight_headings``: lists of degrees);
- the fitness parameters, the fields of `offline.fitness.FitnessConfig` (``alpha_user``,
  ``beta_user``, ``rho``, ``alpha_sign``, ``w_paper``, ``w_rollout``, ``rollout``), and
  ``fitness`` (the kind: paper, rollout or mixed);
- the build: ``grid`` ("NXxNY" or [NX, NY]), ``x_range`` and ``y_range`` ([low, high], field
  frame, metres: the obstacle positions span them, ends included), ``seed``, and the
  validation of each cell's plan (`offline.evolve_cell`): ``validation_top`` (the GA's best
  re-scored with the seed plan; 0 = off) on ``validation_duels`` other duels.

Any other key is an error. Command-line flags override the file.
"""
from __future__ import annotations

import dataclasses
import difflib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import yaml

from .fitness import FITNESS_KINDS, FitnessConfig, FitnessError
from .ga import GAConfig, GAError

GA_KEYS = tuple(f.name for f in dataclasses.fields(GAConfig))
FITNESS_KEYS = tuple(f.name for f in dataclasses.fields(FitnessConfig))
BUILD_KEYS = ("grid", "x_range", "y_range", "fitness", "seed", "validation_top", "validation_duels")
CONFIG_KEYS = GA_KEYS + FITNESS_KEYS + BUILD_KEYS

DEFAULT_GRID = (7, 5)
DEFAULT_X_RANGE = (-45.0, 45.0)     # field frame, metres: the whole field, 7.5 m from the lines
DEFAULT_Y_RANGE = (-28.0, 28.0)


class ConfigError(ValueError):
    """A settings file or option is wrong; the message names the key and what is wrong."""


@dataclass(frozen=True)
class BuildConfig:
    """Everything that decides a build's output (so, its checkpoints' identity)."""

    ga: GAConfig = field(default_factory=GAConfig)
    fitness_kind: str = "mixed"
    fitness: FitnessConfig = field(default_factory=FitnessConfig)
    grid: tuple[int, int] = DEFAULT_GRID
    x_range: tuple[float, float] = DEFAULT_X_RANGE
    y_range: tuple[float, float] = DEFAULT_Y_RANGE
    seed: int = 0
    validation_top: int = 0          # the GA's best re-scored with the seed (`offline.evolve_cell`)
    validation_duels: int = 240      # on this many validation duels (rollout fitness kinds only)

    def obstacle_positions(self) -> np.ndarray:
        """The grid's obstacle field positions (NX * NY, 2), metres; cell i = ix * NY + iy."""
        nx, ny = self.grid
        xs = _axis(self.x_range, nx)
        ys = _axis(self.y_range, ny)
        return np.array([(x, y) for x in xs for y in ys], dtype=float)

    def cell_spread(self) -> tuple[float, float]:
        """Half the grid's steps along x and y (metres; 0 along an axis of one cell)."""
        (nx, ny), xr, yr = self.grid, self.x_range, self.y_range
        return ((xr[1] - xr[0]) / (nx - 1) / 2.0 if nx > 1 else 0.0,
                (yr[1] - yr[0]) / (ny - 1) / 2.0 if ny > 1 else 0.0)

    def cell_fitness(self) -> FitnessConfig:
        """The fitness config a cell runs: ``obstacle_spread: cell`` in the rollout options
        becomes `cell_spread` (the duels' defenders spread over the cell's share of the grid)."""
        rollout = dict(self.fitness.rollout)
        if rollout.get("obstacle_spread") != "cell":
            return self.fitness
        rollout["obstacle_spread"] = list(self.cell_spread())
        return dataclasses.replace(self.fitness, rollout=rollout)

    def to_dict(self) -> dict:
        """Plain types: the GA, fitness and build parameters (for metadata and checkpoints)."""
        return {"ga": self.ga.to_dict(), "fitness": self.fitness_kind,
                "fitness_parameters": self.fitness.to_dict(), "grid": list(self.grid),
                "x_range": list(self.x_range), "y_range": list(self.y_range), "seed": self.seed,
                "validation_top": self.validation_top, "validation_duels": self.validation_duels}


def _axis(rng: tuple[float, float], n: int) -> np.ndarray:
    lo, hi = rng
    return np.array([(lo + hi) / 2.0]) if n == 1 else np.linspace(lo, hi, n)


def parse_grid(text: Any) -> tuple[int, int]:
    """``"7x5"`` (or [7, 5]) -> (7, 5); both at least 1."""
    if isinstance(text, (list, tuple)) and len(text) == 2 and all(
            isinstance(v, int) and not isinstance(v, bool) for v in text):
        nx, ny = text
    else:
        m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", str(text))
        if not m:
            raise ConfigError(f"grid must look like NXxNY (e.g. 7x5), got {text!r}")
        nx, ny = int(m.group(1)), int(m.group(2))
    if nx < 1 or ny < 1:
        raise ConfigError(f"grid must have at least 1 cell along each axis, got {nx}x{ny}")
    return nx, ny


def load_config_file(path: str | Path) -> dict:
    """Read a settings file: a flat YAML mapping with known keys only (see module doc)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"config file {str(p)!r} does not exist") from None
    except OSError as exc:
        raise ConfigError(f"cannot read config file {str(p)!r}: {exc.strerror or exc}") from None
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        where = ""
        mark = getattr(exc, "problem_mark", None)
        if mark is not None:
            where = f" at line {mark.line + 1}, column {mark.column + 1}"
        problem = getattr(exc, "problem", None) or str(exc)
        raise ConfigError(f"config file {str(p)!r} is not valid YAML{where}: {problem}") from None
    if doc is None:
        return {}
    if not isinstance(doc, dict):
        raise ConfigError(f"config file {str(p)!r} must be a mapping of parameter: value, "
                          f"got a {type(doc).__name__}")
    unknown = [k for k in doc if k not in CONFIG_KEYS]
    if unknown:
        parts = []
        for k in unknown:
            close = difflib.get_close_matches(str(k), CONFIG_KEYS, n=1)
            parts.append(f"{k!r}" + (f" (did you mean {close[0]!r}?)" if close else ""))
        raise ConfigError(f"config file {str(p)!r}: unknown key{'s' if len(parts) > 1 else ''} "
                          f"{', '.join(parts)}; known keys: {', '.join(CONFIG_KEYS)}")
    return doc


def build_config(values: Mapping[str, Any] | None = None) -> BuildConfig:
    """A validated BuildConfig from flat settings (file values with flag overrides applied)."""
    v = dict(values or {})
    unknown = [k for k in v if k not in CONFIG_KEYS]
    if unknown:
        raise ConfigError(f"unknown setting(s) {', '.join(map(repr, unknown))}")
    ga_kw = {k: v[k] for k in GA_KEYS if k in v}
    if "crossover_weight_range" in ga_kw and isinstance(ga_kw["crossover_weight_range"], list):
        ga_kw["crossover_weight_range"] = tuple(ga_kw["crossover_weight_range"])
    try:
        ga = GAConfig(**ga_kw)
    except GAError as exc:
        raise ConfigError(str(exc)) from None
    fit_kw = {k: v[k] for k in FITNESS_KEYS if k in v}
    if fit_kw.get("rollout") is None:
        fit_kw.pop("rollout", None)
    try:
        fit = FitnessConfig(**fit_kw)
    except FitnessError as exc:
        raise ConfigError(str(exc)) from None
    spread = fit.rollout.get("obstacle_spread")
    if spread is not None and spread != "cell":
        from .sim_duels import parse_spread
        try:
            parse_spread(spread)
        except (TypeError, ValueError) as exc:
            raise ConfigError(f"{exc} (or 'cell': half the grid's steps)") from None
    _check_defender(fit.rollout.get("defender"))
    _check_start_set(fit.rollout)
    kind = v.get("fitness", "mixed")
    if kind not in FITNESS_KINDS:
        raise ConfigError(f"fitness must be one of {', '.join(FITNESS_KINDS)}, got {kind!r}")
    grid = parse_grid(v.get("grid", DEFAULT_GRID))
    xr = _range("x_range", v.get("x_range", DEFAULT_X_RANGE))
    yr = _range("y_range", v.get("y_range", DEFAULT_Y_RANGE))
    seed = v.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ConfigError(f"seed must be an integer >= 0, got {seed!r}")
    top, duels = v.get("validation_top", 0), v.get("validation_duels", 240)
    for name, value, low in (("validation_top", top, 0), ("validation_duels", duels, 1)):
        if isinstance(value, bool) or not isinstance(value, int) or value < low:
            raise ConfigError(f"{name} must be an integer >= {low}, got {value!r}")
    if top > 0:
        rollout = fit.rollout
        if kind == "paper":
            raise ConfigError("validation_top needs a rollout fitness (fitness rollout or mixed): "
                              "the paper fitness has no duels to validate on; set validation_top 0")
        if rollout.get("defender") is None and rollout.get("starts", "paper") != "random":
            raise ConfigError("validation_top needs drawn starts (rollout defender chaser or player, "
                              "or rollout starts random): the fixed starts "
                              f"{rollout.get('starts', 'paper')!r} would validate on the training "
                              "starts; set validation_top 0")
    for name, (n, r) in (("x", (grid[0], xr)), ("y", (grid[1], yr))):
        if n > 1 and r[0] == r[1]:
            raise ConfigError(f"{name}_range {list(r)} is a single point but the grid has {n} "
                              f"cells along {name}: obstacle positions would repeat")
    return BuildConfig(ga=ga, fitness_kind=kind, fitness=fit, grid=grid, x_range=xr,
                       y_range=yr, seed=seed, validation_top=top, validation_duels=duels)


ROLLOUT_DEFENDERS = ("chaser", "player")     # `offline.rollout_config.RolloutConfig` presets


def _check_defender(value: Any) -> None:
    """rollout ``defender``: None, a preset name, or a list of distinct preset names."""
    if value is None:
        return
    names = list(value) if isinstance(value, (list, tuple)) else [value]
    bad = [n for n in names if n not in ROLLOUT_DEFENDERS]
    if not names or bad or len(set(names)) != len(names):
        raise ConfigError(f"rollout defender must be one of {', '.join(ROLLOUT_DEFENDERS)} or a "
                          f"list of distinct ones, got {value!r}")


def _check_start_set(rollout: dict) -> None:
    """rollout ``start_distance`` ([low, high] m, 0 < low <= high) and ``start_lateral`` (m,
    >= 0): the duel starts' range (duels only)."""
    if rollout.get("start_distance") is not None:
        lo, hi = _range("rollout start_distance", rollout["start_distance"])
        if lo <= 0.0:
            raise ConfigError(f"rollout start_distance must be above 0 m, got "
                              f"{rollout['start_distance']!r}")
    lat = rollout.get("start_lateral")
    if lat is not None and (isinstance(lat, bool) or not isinstance(lat, (int, float))
                            or not math.isfinite(lat) or lat < 0):
        raise ConfigError(f"rollout start_lateral must be a number >= 0 (metres), got {lat!r}")
    if (rollout.get("start_distance") is not None or lat is not None) \
            and rollout.get("defender") is None:
        raise ConfigError("rollout start_distance and start_lateral need duels "
                          "(rollout defender chaser or player)")


def _range(name: str, value: Any) -> tuple[float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise ConfigError(f"{name} must be two numbers [low, high] (metres), got {value!r}")
    if any(isinstance(x, bool) for x in value):
        raise ConfigError(f"{name} must be two numbers [low, high] (metres), got {value!r}")
    try:
        lo, hi = (float(x) for x in value)
    except (TypeError, ValueError):
        raise ConfigError(f"{name} must be two numbers [low, high] (metres), got {value!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
        raise ConfigError(f"{name} must be finite with low <= high, got {value!r}")
    return lo, hi


__all__ = ["BUILD_KEYS", "BuildConfig", "CONFIG_KEYS", "ConfigError", "FITNESS_KEYS", "GA_KEYS",
           "build_config", "load_config_file", "parse_grid"]
