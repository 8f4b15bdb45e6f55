"""The data behind `offline.report`'s figures: simulated dribbles and the GA's fitness history.

`Dribbles` are noise-free rollouts of a skill from a set of starts, turned into the plan frame
of one obstacle (`simulate_dribbles`, with Fig. 2's starts from `fig2_starts` and the default
obstacle from `default_obstacle`); `FitnessHistory` is the build's ``cell, generation, best,
mean, worst`` CSV (`read_history`, found by `history_path_for`). No matplotlib here.
"""
from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from plans import PlanLibrary
from plans.frames import field_to_plan

from agent.skills.dribble import DribbleSkill

from .simulate import RolloutConfig, Simulator, StartStates, paper_starts

CYCLES_PER_SECOND = 10.0            # one cycle is 100 ms: m/cycle x 10 = m/s


class ReportError(ValueError):
    """A report input (history CSV, obstacle, option) is wrong; the message names it."""


@dataclass(frozen=True)
class Dribbles:
    """Simulated dribbles in the plan frame of one obstacle: traces (T+1, R, 2) of dribbler,
    defender and ball (NaN after a rollout ended), outcome and cycles (R,)."""

    label: str
    obstacle: np.ndarray
    self_pos: np.ndarray
    defender: np.ndarray
    ball: np.ndarray
    outcome: np.ndarray
    cycles: np.ndarray

    def speeds(self) -> tuple[np.ndarray, np.ndarray]:
        """Dribbler speed per simulated cycle: midpoints (N, 2) plan frame, speeds (N,) m/s."""
        a, b = self.self_pos[:-1], self.self_pos[1:]
        ok = np.isfinite(a).all(axis=-1) & np.isfinite(b).all(axis=-1)
        mid = 0.5 * (a[ok] + b[ok])
        return mid, np.hypot(*(b[ok] - a[ok]).T) * CYCLES_PER_SECOND


def simulate_dribbles(skill: DribbleSkill, obstacle_xy, starts: StartStates, cycles: int,
                      label: str) -> Dribbles:
    """Noise-free rollouts of ``skill`` against the defender from ``starts`` (plan frame) for an
    obstacle at ``obstacle_xy`` (field frame, m); the traces turned into its plan frame."""
    ob = np.asarray(obstacle_xy, float).reshape(2)
    res = Simulator(skill, RolloutConfig(cycles=cycles)).run(ob, starts, record=True)
    tr = {k: field_to_plan(v, ob) for k, v in res.traces.items()}
    return Dribbles(label, ob, tr["self"], tr["defender"], tr["ball"], res.outcome, res.cycles)


def fig2_starts(n: int = 7, speed: float = 0.4, behind: float = 12.0,
                half_width: float = 4.0) -> StartStates:
    """Fig. 2's starts: ``n`` lateral offsets in [-half_width, half_width] m at x = -behind,
    one speed (m/cycle; 0.4 = the paper's 4 m/s), ball at the feet, body towards +x."""
    if n < 1:
        raise ReportError(f"the number of start positions must be at least 1, got {n}")
    lat = np.linspace(-half_width, half_width, n) if n > 1 else np.zeros(1)
    return paper_starts(lateral=tuple(lat), speeds=(speed,), behind=behind)


def default_obstacle(library: PlanLibrary) -> np.ndarray:
    """The library's cell nearest the field centre (field frame, m)."""
    ob = library.obstacle_positions
    return ob[int(np.argmin(np.hypot(ob[:, 0], ob[:, 1])))].copy()


@dataclass(frozen=True)
class FitnessHistory:
    """Fitness per cell and generation: ``best``, ``mean``, ``worst`` (C, G), NaN where a
    cell has no row; ``cells`` (C,) cell indices, ``generations`` (G,)."""

    path: Path
    cells: np.ndarray
    generations: np.ndarray
    best: np.ndarray
    mean: np.ndarray
    worst: np.ndarray

    def summary(self) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Per statistic: (mean over cells, min over cells, max over cells), each (G,)."""
        out = {}
        for name in ("best", "mean", "worst"):
            a = getattr(self, name)
            with np.errstate(invalid="ignore"):
                out[name] = (np.nanmean(a, axis=0), np.nanmin(a, axis=0), np.nanmax(a, axis=0))
        return out


HISTORY_COLUMNS = ("cell", "generation", "best", "mean", "worst")


def history_path_for(library_path: str | Path, library: PlanLibrary | None = None) -> Path:
    """Where the build put the fitness history: the library metadata's ``history`` name if
    any, else ``<stem>.history.csv``, beside the library file."""
    p = Path(library_path)
    name = (library.metadata.get("history") if library is not None else None)
    if isinstance(name, str) and name and Path(name).name == name:
        return p.with_name(name)
    return p.with_name(p.stem + ".history.csv")


def read_history(path: str | Path) -> FitnessHistory:
    """Read a ``cell, generation, best, mean, worst`` CSV; ReportError naming file and line."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ReportError(f"{p}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ReportError(f"{p}: cannot read: {exc}") from None
    rows = list(csv.reader(text.splitlines()))
    if not rows or [c.strip() for c in rows[0]] != list(HISTORY_COLUMNS):
        got = ", ".join(rows[0]) if rows else "nothing"
        raise ReportError(f"{p}: line 1: header must be {', '.join(HISTORY_COLUMNS)}; got {got}")
    data = []
    for lineno, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != 5:
            raise ReportError(f"{p}: line {lineno}: expected 5 values, got {len(row)}")
        try:
            c, g = int(row[0]), int(row[1])
            vals = [float(v) for v in row[2:]]
        except ValueError:
            raise ReportError(f"{p}: line {lineno}: cell and generation must be integers and "
                              f"best, mean, worst numbers; got {','.join(row)}") from None
        if c < 0 or g < 0:
            raise ReportError(f"{p}: line {lineno}: cell and generation must be >= 0")
        data.append((c, g, *vals))
    if not data:
        raise ReportError(f"{p}: no data rows")
    a = np.array(data, float)
    cells, ci = np.unique(a[:, 0].astype(int), return_inverse=True)
    gens, gi = np.unique(a[:, 1].astype(int), return_inverse=True)
    stats = np.full((3, len(cells), len(gens)), np.nan)
    stats[:, ci, gi] = a[:, 2:].T
    return FitnessHistory(p, cells, gens, stats[0], stats[1], stats[2])
