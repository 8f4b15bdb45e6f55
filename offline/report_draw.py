"""Matplotlib for `offline.report`: an Agg canvas per figure, saving, and the shared axes helpers.

Figures are drawn without pyplot or the global backend (`_mpl`, `_figure`) and saved as PNG and
reproducible SVG (`save_figure`); `accel_norm` is the one accel colour scale of a report, the
rest lays out plan-frame axes, legends, triangulations, grids and start labels.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from plans import TrajectoryPlan

from .report_data import Dribbles

MATPLOTLIB_HINT = "offline.report needs matplotlib: pip install 'rcss-dribble[plot]'"
FORMATS = ("png", "svg")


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
