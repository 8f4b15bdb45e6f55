"""Tables of duel results (`offline.real.rules.DuelResult`), real or simulated: one row per
controller with both success rates and their 95% Wilson intervals, the mean cycles of the
successes and the loss causes (`duel_markdown`, `duel_csv`), and the success rate by start
distance (`distance_markdown`: where in the start set a controller wins). Used by
`offline.evaluate`."""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass

import numpy as np

from .simulate import LOST, SUCCESS, TIMEOUT
from .stats import wilson_interval


def md_table(head: list[str], rows: list[list[str]]) -> str:
    """A Markdown table: the header cells ``head``, then one line per row of cells."""
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return "\n".join(lines + ["| " + " | ".join(cells) + " |" for cells in rows]) + "\n"


def fmt_number(v: float, spec: str = ".1f") -> str:
    """``v`` formatted by ``spec``; "-" for NaN (no successes to average)."""
    return "-" if v != v else format(v, spec)


@dataclass
class DuelRow:
    """One controller's duels against one defender (`offline.real.rules.DuelResult`)."""

    name: str
    defender: str
    trials: int
    successes: int
    success_low: float
    success_high: float
    strict: int
    strict_low: float
    strict_high: float
    cycles_mean: float
    causes: dict[str, int]


def summarise_duels(name: str, defender: str, res) -> DuelRow:
    """A duel table row: both rates with Wilson intervals, the mean cycles of the successes and
    the causes: the defender had the ball within its kickable distance, the ball out of the field
    (after a defender tackle touched it, or with no such tackle: the dribbler's doing), timeout (the
    non-strict outcome) and how many trials a defender tackle touched the ball in."""
    n, k, ks = len(res.outcome), int((res.outcome == SUCCESS).sum()), int(res.strict.sum())
    lo, hi = wilson_interval(k, n)
    slo, shi = wilson_interval(ks, n)
    cyc = res.cycles[res.outcome == SUCCESS]
    out = (res.outcome == LOST) & (res.cause == 3)
    causes = {"defender reached ball": int(((res.outcome == LOST) & (res.cause == 1)).sum()),
              "ball out after a touching tackle": int((out & res.touched).sum()),
              "ball out by the dribbler": int((out & ~res.touched).sum()),
              "timeout": int((res.outcome == TIMEOUT).sum()),
              "tackle touched ball": int(res.touched.sum())}
    return DuelRow(name, defender, n, k, lo, hi, ks, slo, shi,
                   float(cyc.mean()) if cyc.size else float("nan"), causes)




def duel_markdown(rows: list[DuelRow]) -> str:
    """The duel results as a Markdown table (the defender named in the first column)."""
    causes = list(rows[0].causes) if rows else []
    head = ["controller", "defender", "trials", "success (95% CI)", "strict success (95% CI)",
            "mean cycles of successes"] + causes
    return md_table(head, [[r.name, r.defender, str(r.trials),
                            f"{r.successes / r.trials:.1%} ({r.success_low:.1%}-{r.success_high:.1%})",
                            f"{r.strict / r.trials:.1%} ({r.strict_low:.1%}-{r.strict_high:.1%})",
                            fmt_number(r.cycles_mean)] + [str(r.causes[c]) for c in causes]
                           for r in rows])


def csv_text(head: list[str], rows: list[list]) -> str:
    """CSV text: the header ``head``, then one line per row."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(head)
    w.writerows(rows)
    return buf.getvalue()


def duel_csv(rows: list[DuelRow]) -> str:
    """The duel results as CSV text."""
    causes = list(rows[0].causes) if rows else []
    return csv_text(["controller", "defender", "trials", "successes", "success_low",
                     "success_high", "strict", "strict_low", "strict_high", "cycles_mean"] + causes,
                    [[r.name, r.defender, r.trials, r.successes, f"{r.success_low:.4f}",
                      f"{r.success_high:.4f}", r.strict, f"{r.strict_low:.4f}",
                      f"{r.strict_high:.4f}", f"{r.cycles_mean:.2f}"] + [r.causes[c] for c in causes]
                     for r in rows])


def distance_bins(distance: tuple[float, float], width: float = 2.0) -> list[tuple[float, float]]:
    """The start distance range (lo, hi) m cut into bins ``width`` m wide (the last one up to
    hi), at least one."""
    lo, hi = (float(v) for v in distance)
    edges = list(np.arange(lo, hi, width)) + [hi]
    if len(edges) < 2 or edges[-2] >= hi:
        edges = [lo, hi]
    return list(zip(edges[:-1], edges[1:]))


def distance_markdown(results: dict, start_distance: np.ndarray, bins) -> str:
    """The success rate of each controller (``results``: name -> DuelResult, one duel per
    start) by the duel's start distance (``start_distance`` (N,) m, dribbler to defender) in
    ``bins`` [(lo, hi), ...]: a Markdown table, a column per bin (trials and the rate with its
    95% Wilson interval). The last bin includes its upper edge."""
    d = np.asarray(start_distance, float)
    masks = [(d >= lo) & ((d < hi) | ((d == hi) & (k == len(bins) - 1)))
             for k, (lo, hi) in enumerate(bins)]
    head = ["controller"] + [f"{lo:g}-{hi:g} m ({int(m.sum())})" for (lo, hi), m in zip(bins, masks)]
    body = []
    for name, res in results.items():
        ok = np.asarray(res.outcome) == SUCCESS
        cells = [name]
        for m in masks:
            n, k = int(m.sum()), int(ok[m].sum())
            if n == 0:
                cells.append("-")
                continue
            lo, hi = wilson_interval(k, n)
            cells.append(f"{k / n:.1%} ({lo:.0%}-{hi:.0%})")
        body.append(cells)
    return md_table(head, body)
