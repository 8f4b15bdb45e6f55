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
"""
from __future__ import annotations

import argparse
import csv
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

import plans
from plans import PlanError, PlanLibrary, TrajectoryPlan
from plans.frames import angle_plan_to_field, field_to_plan
from plans.triangulation import mean_angle

from agent import field as pitch
from agent.skills.dribble import DribbleSkill

from .simulate import LOST, SUCCESS, TIMEOUT, RolloutConfig, Simulator, StartStates, paper_starts

MATPLOTLIB_HINT = "offline.report needs matplotlib: pip install 'rcss-dribble[plot]'"
FIGURES = ("plan", "seed_plan", "trajectories", "field", "distributions", "fitness", "library")
FORMATS = ("png", "svg")
CYCLES_PER_SECOND = 10.0            # one cycle is 100 ms: m/cycle x 10 = m/s
ACCEL_CMAP = "viridis"
_OUTCOME_STYLE = {SUCCESS: ("o", "tab:green", "success"), LOST: ("X", "tab:red", "lost"),
                  TIMEOUT: ("s", "tab:gray", "timeout")}


class ReportError(ValueError):
    """A report input (history CSV, obstacle, option) is wrong; the message names it."""


class MatplotlibMissing(ImportError):
    """matplotlib (the ``plot`` extra) is not installed."""


# ---------------------------------------------------------------- matplotlib, Agg only

def _mpl() -> tuple[Any, Any, Any]:
    """(matplotlib, Figure, FigureCanvasAgg); MatplotlibMissing when not installed.

    Figures are drawn on their own Agg canvas: pyplot and the global backend are not touched."""
    try:
        import matplotlib
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as exc:
        raise MatplotlibMissing(MATPLOTLIB_HINT) from exc
    return matplotlib, Figure, FigureCanvasAgg


def _figure(width: float, height: float):
    _, Figure, Canvas = _mpl()
    fig = Figure(figsize=(width, height), layout="constrained")
    Canvas(fig)
    return fig


def save_figure(fig, out: Path, name: str, formats: Sequence[str] = FORMATS) -> list[Path]:
    """Write ``fig`` as ``out/name.<format>`` for each format; the paths written.

    SVG output is byte-reproducible (fixed hash salt, no date)."""
    matplotlib, _, _ = _mpl()
    paths = []
    for fmt in formats:
        path = out / f"{name}.{fmt}"
        meta = {"Date": None} if fmt == "svg" else {}
        with matplotlib.rc_context({"svg.hashsalt": "offline.report"}):
            fig.savefig(path, format=fmt, dpi=110, metadata=meta)
        paths.append(path)
    return paths


# ---------------------------------------------------------------- data behind the figures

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


# ---------------------------------------------------------------- drawing helpers

def accel_norm(*values: np.ndarray, floor: float = 0.1):
    """The accel colour scale of a report: [lo, 1] with lo the smallest value rounded down to
    ``floor`` (so that plans near full dash still show contrast), the same for every figure."""
    from matplotlib.colors import Normalize
    lo = min((float(np.min(v)) for v in values if np.size(v)), default=0.0)
    lo = min(math.floor(max(lo, 0.0) / floor) * floor, 1.0 - floor)
    return Normalize(lo, 1.0)


def _node_spacing(plan: TrajectoryPlan) -> float:
    """Median Delaunay edge length of the plan's nodes (m)."""
    s = plan.triangulation.simplices
    if len(s) == 0:
        return 1.0
    p = plan.positions
    edges = np.concatenate([p[s[:, a]] - p[s[:, b]] for a, b in ((0, 1), (1, 2), (2, 0))])
    return float(np.median(np.hypot(edges[:, 0], edges[:, 1])))


def _plan_axes(ax, plan: TrajectoryPlan, pad: float = 1.5) -> None:
    """Equal aspect, the node box padded, plan-frame labels, the obstacle at the origin."""
    lo, hi = plan.positions.min(axis=0) - pad, plan.positions.max(axis=0) + pad
    lo, hi = np.minimum(lo, -pad), np.maximum(hi, pad)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m), plan frame: towards the opponent goal")
    ax.set_ylabel("y (m)")
    ax.plot([0], [0], "o", ms=11, mfc="black", mec="white", zorder=6, label="obstacle (defender)")


def _legend_below(ax, ncols: int) -> None:
    """The axes' legend in a row below the figure ("outside" needs matplotlib >= 3.7)."""
    kw = dict(ncols=ncols, fontsize=8, frameon=False)
    try:
        ax.figure.legend(*ax.get_legend_handles_labels(), loc="outside lower center", **kw)
    except (ValueError, KeyError):
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), **kw)


def _triangulation(ax, plan: TrajectoryPlan, **kw) -> None:
    s = plan.triangulation.simplices
    if len(s):
        ax.triplot(plan.positions[:, 0], plan.positions[:, 1], s, **kw)


def _grid(plan: TrajectoryPlan, step: float, pad: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """A regular grid (about ``step`` m apart) spanning the node box plus ``pad``, ends included."""
    lo, hi = plan.positions.min(axis=0) - pad, plan.positions.max(axis=0) + pad
    nx, ny = (np.maximum(np.round((hi - lo) / step), 1) + 1).astype(int)
    return np.meshgrid(np.linspace(lo[0], hi[0], nx), np.linspace(lo[1], hi[1], ny))


def _from(d: Dribbles, behind: float | None = None) -> str:
    """"from x = -12 m", saying so when the simulator moved the starts inside the field."""
    x0 = float(np.nanmean(d.self_pos[0, :, 0]))
    moved = behind is not None and abs(x0 + behind) > 0.25
    note = f" (moved from -{behind:g} m to stay on the field)" if moved else ""
    return f"from x = {x0:.0f} m{note}"


def _cell_label(library: PlanLibrary, obstacle: np.ndarray) -> str:
    d = np.hypot(*(library.obstacle_positions - obstacle).T)
    i = int(np.argmin(d))
    at = f"obstacle ({obstacle[0]:g}, {obstacle[1]:g}) m"
    return f"{at}, cell {i}" if d[i] < 1e-9 else f"{at}, blended"


# ---------------------------------------------------------------- the figures

def plan_figure(plan: TrajectoryPlan, title: str, norm=None):
    """Fig. 4a-d: nodes and their Delaunay triangulation, body and ball direction arrows per
    node, accel as node colour (colourbar), the obstacle at the origin; plan frame."""
    norm = norm or accel_norm(plan.accel)
    fig = _figure(9.0, 6.5)
    ax = fig.add_subplot()
    p = plan.positions
    _triangulation(ax, plan, color="0.75", lw=0.7, zorder=1)
    length = 0.8 * _node_spacing(plan)
    ball_abs = plan.body_dir + plan.ball_dir
    kw = dict(angles="xy", scale_units="xy", scale=1.0 / length, width=0.004, zorder=3)
    ax.quiver(p[:, 0], p[:, 1], np.cos(plan.body_dir), np.sin(plan.body_dir), color="tab:blue",
              label="body direction", **kw)
    ax.quiver(p[:, 0], p[:, 1], np.cos(ball_abs), np.sin(ball_abs), color="tab:orange",
              label="ball direction (body + ball_dir)", **kw)
    sc = ax.scatter(p[:, 0], p[:, 1], c=plan.accel, cmap=ACCEL_CMAP, norm=norm, s=42,
                    edgecolors="black", linewidths=0.5, zorder=4, label="node")
    _plan_axes(ax, plan, pad=length + 0.4)
    fig.colorbar(sc, ax=ax, shrink=0.8, label="accel (fraction of the maximum dash)")
    _legend_below(ax, 4)
    ax.set_title(f"{title}\n{len(plan)} nodes, {len(plan.triangulation.simplices)} Delaunay "
                 "triangles", fontsize=10)
    return fig


def _draw_dribbles(ax, d: Dribbles, colours) -> None:
    R = d.outcome.shape[0]
    for r in range(R):
        c = colours[r % len(colours)]
        ax.plot(d.self_pos[:, r, 0], d.self_pos[:, r, 1], "-", color=c, lw=1.6, zorder=3)
        ax.plot(d.defender[:, r, 0], d.defender[:, r, 1], "--", color=c, lw=1.0, zorder=3)
        ax.plot(d.self_pos[0, r, 0], d.self_pos[0, r, 1], "o", mfc="white", mec=c, ms=5, zorder=4)
        t = int(d.cycles[r])
        m, col, _ = _OUTCOME_STYLE[int(d.outcome[r])]
        ax.plot(d.self_pos[t, r, 0], d.self_pos[t, r, 1], m, color=col, mec="black", ms=9, zorder=5)


def trajectories_figure(before: Dribbles, after: Dribbles, before_plan: TrajectoryPlan,
                        after_plan: TrajectoryPlan, title: str):
    """Figs. 2 and 6: dribbler (solid) and defender (dashed) paths per start, before and after
    evolution side by side, end marked by outcome; plan frame of one obstacle."""
    from matplotlib.lines import Line2D
    fig = _figure(14.0, 6.0)
    axes = fig.subplots(1, 2, sharex=True, sharey=True)
    colours = [f"C{i}" for i in (0, 1, 4, 5, 6, 8, 9)]
    for ax, d, plan in ((axes[0], before, before_plan), (axes[1], after, after_plan)):
        _triangulation(ax, plan, color="0.88", lw=0.6, zorder=1)
        _draw_dribbles(ax, d, colours)
        _plan_axes(ax, plan)
        pts = np.concatenate([d.self_pos.reshape(-1, 2), d.defender.reshape(-1, 2)])
        pts = pts[np.isfinite(pts).all(axis=1)]
        if len(pts):
            x0, x1 = ax.get_xlim()
            y0, y1 = ax.get_ylim()
            ax.set_xlim(min(x0, pts[:, 0].min() - 1), max(x1, pts[:, 0].max() + 1))
            ax.set_ylim(min(y0, pts[:, 1].min() - 1), max(y1, pts[:, 1].max() + 1))
        k = int((d.outcome == SUCCESS).sum())
        ax.set_title(f"{d.label}: {k}/{len(d.outcome)} dribbles succeed", fontsize=10)
    handles = [Line2D([], [], color="k", lw=1.6, label="dribbler"),
               Line2D([], [], color="k", lw=1.0, ls="--", label="defender"),
               Line2D([], [], ls="", marker="o", mfc="white", mec="k", label="start")]
    handles += [Line2D([], [], ls="", marker=m, color=c, mec="black", ms=8, label=lab)
                for m, c, lab in _OUTCOME_STYLE.values()]
    handles.append(Line2D([], [], ls="", marker="o", ms=10, mfc="black", mec="white",
                          label="obstacle start"))
    axes[1].legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    axes[1].set_ylabel("")
    fig.suptitle(title, fontsize=11)
    return fig


def field_figure(plan: TrajectoryPlan, title: str, step: float = 0.8, norm=None):
    """Fig. 4f: the plan read on a regular grid (``step`` m): body direction arrows coloured by
    accel; the nodes faint; plan frame."""
    norm = norm or accel_norm(plan.accel)
    fig = _figure(9.0, 6.5)
    ax = fig.add_subplot()
    gx, gy = _grid(plan, step)
    v = plan.query(np.stack([gx.ravel(), gy.ravel()], axis=1))
    q = ax.quiver(gx.ravel(), gy.ravel(), np.cos(v.body_dir), np.sin(v.body_dir), v.accel,
                  cmap=ACCEL_CMAP, norm=norm, angles="xy", scale_units="xy",
                  scale=1.0 / (0.75 * step), pivot="mid", width=0.0035, zorder=3)
    ax.plot(plan.positions[:, 0], plan.positions[:, 1], ".", color="0.6", ms=3, zorder=2,
            label="plan nodes")
    _plan_axes(ax, plan, pad=0.8 * step + 0.3)
    fig.colorbar(q, ax=ax, shrink=0.8, label="accel (fraction of the maximum dash)")
    _legend_below(ax, 2)
    ax.set_title(f"{title}\nbody direction (arrows) and accel (colour) on a {step:g} m grid",
                 fontsize=10)
    return fig


def distributions_figure(plan: TrajectoryPlan, runs: Sequence[Dribbles], title: str,
                         step: float = 0.25, bin_size: float = 1.0, norm=None):
    """Fig. 7: (a) accel over the plane (the plan read on a ``step`` m grid); (b) mean dribbler
    speed per ``bin_size`` m bin of the last run's dribbles; (c) speed histograms of every run."""
    norm = norm or accel_norm(plan.accel)
    fig = _figure(16.0, 5.2)
    ax_a, ax_v, ax_h = fig.subplots(1, 3, width_ratios=[1.0, 1.0, 0.8])
    gx, gy = _grid(plan, step)
    acc = plan.query(np.stack([gx.ravel(), gy.ravel()], axis=1)).accel.reshape(gx.shape)
    im = ax_a.pcolormesh(gx, gy, acc, cmap=ACCEL_CMAP, norm=norm, shading="nearest",
                         rasterized=True)
    ax_a.plot(plan.positions[:, 0], plan.positions[:, 1], ".", color="white", ms=2.5)
    _plan_axes(ax_a, plan, pad=1.0)
    fig.colorbar(im, ax=ax_a, shrink=0.8, label="accel (fraction of the maximum dash)")
    ax_a.set_title("(a) acceleration over the xy-plane", fontsize=10)

    main = runs[-1]
    mid, sp = main.speeds()
    lo = np.floor(np.minimum(plan.positions.min(axis=0), mid.min(axis=0) if len(mid) else 0) - 1)
    hi = np.ceil(np.maximum(plan.positions.max(axis=0), mid.max(axis=0) if len(mid) else 0) + 1)
    bx = np.arange(lo[0], hi[0] + bin_size, bin_size)
    by = np.arange(lo[1], hi[1] + bin_size, bin_size)
    tot, _, _ = np.histogram2d(mid[:, 0], mid[:, 1], [bx, by], weights=sp)
    cnt, _, _ = np.histogram2d(mid[:, 0], mid[:, 1], [bx, by])
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(cnt > 0, tot / cnt, np.nan)
    vmax = max(float(np.nanmax(mean)) if np.isfinite(mean).any() else 0.0, 1e-6)
    im2 = ax_v.pcolormesh(bx, by, mean.T, cmap="magma", vmin=0.0, vmax=vmax, rasterized=True)
    _plan_axes(ax_v, plan, pad=1.0)
    ax_v.set_xlim(bx[0], bx[-1])
    ax_v.set_ylim(by[0], by[-1])
    fig.colorbar(im2, ax=ax_v, shrink=0.8, label="mean dribbler speed (m/s)")
    ax_v.set_title(f"(b) {main.label}: dribbler speed, {len(main.outcome)} dribbles "
                   f"{_from(main)}", fontsize=10)

    top = max([vmax] + [float(r.speeds()[1].max(initial=0.0)) for r in runs])
    bins = np.linspace(0.0, top + 0.5, 25)
    for i, r in enumerate(runs):
        s = r.speeds()[1]
        ax_h.hist(s, bins=bins, histtype="step", lw=1.8, color=f"C{i}",
                  label=f"{r.label} ({len(s)} cycles)")
    ax_h.set_xlabel("dribbler speed (m/s)")
    ax_h.set_ylabel("simulated cycles")
    ax_h.legend(fontsize=8)
    ax_h.set_title("(c) speed distribution", fontsize=10)
    fig.suptitle(title, fontsize=11)
    return fig


def fitness_figure(history: FitnessHistory):
    """Fig. 5: best, mean and worst fitness per generation, averaged over the cells (each an
    independent GA run) with the min-max band across cells."""
    fig = _figure(9.0, 5.5)
    ax = fig.add_subplot()
    g = history.generations
    colours = ("tab:green", "tab:blue", "tab:red")
    for (name, (m, lo, hi)), c in zip(history.summary().items(), colours):
        ax.fill_between(g, lo, hi, color=c, alpha=0.18, lw=0)
        ax.plot(g, m, "-", color=c, lw=1.8, label=f"{name} (mean over cells; band: min-max)")
    ax.set_xlabel("generation (0 = initial population)")
    from matplotlib.ticker import MaxNLocator
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylabel("fitness")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    n = len(history.cells)
    ax.set_title(f"Fitness per generation, averaged over {n} cell{'s' if n != 1 else ''} "
                 f"(independent GA runs), band = min-max across cells\n{history.path.name}",
                 fontsize=10)
    return fig


def _draw_pitch(ax) -> None:
    from matplotlib.patches import Circle, Rectangle
    hl, hw = pitch.PITCH_HALF_LENGTH, pitch.PITCH_HALF_WIDTH
    kw = dict(fill=False, ec="0.25", lw=1.0, zorder=2)
    ax.add_patch(Rectangle((-hl, -hw), 2 * hl, 2 * hw, **kw))
    ax.plot([0, 0], [-hw, hw], color="0.25", lw=1.0, zorder=2)
    ax.add_patch(Circle((0, 0), pitch.CENTER_CIRCLE_R, **kw))
    pl, pw = pitch.PENALTY_AREA_LENGTH, pitch.PENALTY_AREA_HALF_WIDTH
    gl, gw = pitch.GOAL_AREA_LENGTH, pitch.GOAL_AREA_WIDTH / 2
    for s in (-1, 1):
        ax.add_patch(Rectangle((s * hl - (pl if s > 0 else 0), -pw), pl, 2 * pw, **kw))
        ax.add_patch(Rectangle((s * hl - (gl if s > 0 else 0), -gw), gl, 2 * gw, **kw))
        goal_x = hl if s > 0 else -hl - pitch.GOAL_DEPTH
        ax.add_patch(Rectangle((goal_x, -pitch.GOAL_HALF_WIDTH), pitch.GOAL_DEPTH, pitch.GOAL_WIDTH,
                               fill=True, fc="0.3", ec="0.25", zorder=2))
    ax.text(hl + 3.5, 0, "opponent goal", rotation=90, va="center", ha="center", fontsize=8)


def library_figure(library: PlanLibrary, step: float = 1.0):
    """Which plan blends where: the pitch, the obstacle cells and their Delaunay triangulation,
    per cell an arrow of its plan's mean body direction (field frame), over the mean accel of
    the plan blended at each obstacle position (``step`` m grid; at a cell, the cell's own)."""
    from matplotlib.patches import Rectangle
    fig = _figure(12.0, 8.0)
    ax = fig.add_subplot()
    hl, hw = pitch.PITCH_HALF_LENGTH, pitch.PITCH_HALF_WIDTH
    ob = library.obstacle_positions
    cell_accel = np.array([p.accel.mean() for p in library.plans])
    cell_body = np.array([float(mean_angle(np.ones(len(p)), p.body_dir)) for p in library.plans])
    xs = np.arange(-hl, hl + 1e-9, step)
    ys = np.arange(-hw, hw + 1e-9, step)
    gx, gy = np.meshgrid(xs, ys)
    idx, w = library.cell_triangulation.weights(np.stack([gx.ravel(), gy.ravel()], axis=1))
    blended = (w * cell_accel[idx]).sum(axis=1).reshape(gx.shape)   # mean accel is linear
    norm = accel_norm(cell_accel, floor=0.05)
    im = ax.pcolormesh(gx, gy, blended, cmap=ACCEL_CMAP, norm=norm, shading="nearest",
                       rasterized=True, zorder=0)
    im.set_clip_path(Rectangle((-hl, -hw), 2 * hl, 2 * hw, transform=ax.transData))
    _draw_pitch(ax)
    s = library.cell_triangulation.simplices
    if len(s):
        ax.triplot(ob[:, 0], ob[:, 1], s, color="white", lw=1.0, zorder=3)
    spacing = 8.0
    if len(ob) > 1:
        d = np.hypot(*(ob[:, None] - ob[None]).transpose(2, 0, 1))
        d[d == 0] = np.inf
        spacing = float(np.median(d.min(axis=1)))
    length = min(0.45 * spacing, 10.0)
    field_dir = angle_plan_to_field(cell_body, ob)
    ax.quiver(ob[:, 0], ob[:, 1], np.cos(field_dir), np.sin(field_dir), color="white",
              angles="xy", scale_units="xy", scale=1.0 / length, width=0.005,
              edgecolor="black", linewidth=0.7, zorder=5)
    ax.plot(ob[:, 0], ob[:, 1], "o", ms=6, mfc="black", mec="white", zorder=6,
            label="obstacle cell (its plan's origin)")
    for i, (x, y) in enumerate(ob):
        ax.annotate(str(i), (x, y), xytext=(-4, -12), textcoords="offset points", fontsize=7,
                    color="white", zorder=7)
    pad = pitch.PITCH_MARGIN
    ax.set_xlim(-hl - pad, hl + pad)
    ax.set_ylim(-hw - pad, hw + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m), field frame: attacking +x")
    ax.set_ylabel("y (m)")
    ax.legend(loc="lower left", fontsize=8, framealpha=0.9)
    fig.colorbar(im, ax=ax, shrink=0.7, label="mean accel of the plan blended there "
                 "(fraction of the maximum dash)")
    ax.set_title(f"Plan library: {len(library)} cells, their Delaunay triangulation and the "
                 "blended mean accel;\narrow = the cell plan's mean body direction (field frame)",
                 fontsize=10)
    return fig


# ---------------------------------------------------------------- the report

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
