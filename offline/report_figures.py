"""The figures of `offline.report`, one function each: plan, trajectories, field,
distributions, fitness and library (Figs. 2 and 4-7 of the paper, and the library map).

Each returns a matplotlib Figure on its own Agg canvas (`offline.report_draw`); saving is the
caller's (`offline.report_draw.save_figure`).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from plans import PlanLibrary, TrajectoryPlan
from plans.frames import angle_plan_to_field
from plans.triangulation import mean_angle

from agent import field as pitch

from .report_data import Dribbles, FitnessHistory
from .report_draw import (_figure, _from, _grid, _legend_below, _node_spacing, _plan_axes,
                          _triangulation, accel_norm)
from .simulate import LOST, SUCCESS, TIMEOUT

ACCEL_CMAP = "viridis"
_OUTCOME_STYLE = {SUCCESS: ("o", "tab:green", "success"), LOST: ("X", "tab:red", "lost"),
                  TIMEOUT: ("s", "tab:gray", "timeout")}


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
