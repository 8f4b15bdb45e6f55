"""What a plan-library build shows while it runs: cells done, generation, best fitness, ETA.

`Progress` draws one live line on a terminal and writes log lines otherwise; `_fmt_seconds`
formats its durations.
"""
from __future__ import annotations

import math
import time
from typing import Sequence, TextIO

from .evolve_cell import CellResult


def _fmt_seconds(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = int(round(s))
    if s < 60:
        return f"{s}s"
    if s < 3600:
        return f"{s // 60}m{s % 60:02d}s"
    return f"{s // 3600}h{(s % 3600) // 60:02d}m"


class Progress:
    """Cells done, generation, best fitness, ETA: one live line on a terminal, log lines otherwise."""

    def __init__(self, total: int, already: int, generations: int, stream: TextIO,
                 live: bool | None = None) -> None:
        self.total = total
        self.done = already
        self.new_done = 0
        self.generations = max(generations, 1)
        self.stream = stream
        self.live = stream.isatty() if live is None else live
        self.partial: dict[int, int] = {}
        self.t0 = time.perf_counter()
        self._last_draw = 0.0
        self._line = ""

    def eta(self) -> float:
        work_done = self.new_done * self.generations + sum(self.partial.values())
        work_left = (self.total - self.done) * self.generations - sum(self.partial.values())
        if work_done <= 0 or time.perf_counter() - self.t0 < 2.0:
            return math.inf                   # too early to tell: shown as "?"
        return (time.perf_counter() - self.t0) * work_left / work_done

    def log(self, text: str) -> None:
        if self.live and self._line:
            self.stream.write("\r\x1b[K")
        self.stream.write(text + "\n")
        if self.live and self._line:
            self.stream.write(self._line)
        self.stream.flush()

    def generation(self, cell: int, gen: int, best: float) -> None:
        self.partial[cell] = gen
        if not self.live:
            return
        now = time.perf_counter()
        if now - self._last_draw < 0.1:
            return
        self._last_draw = now
        self._line = (f"cells {self.done}/{self.total} | cell {cell}: generation {gen}/"
                      f"{self.generations} best {best:.6g} | ETA {_fmt_seconds(self.eta())}")
        self.stream.write("\r\x1b[K" + self._line)
        self.stream.flush()

    def cell_done(self, r: CellResult, obstacle: Sequence[float]) -> None:
        self.partial.pop(r.index, None)
        self.done += 1
        self.new_done += 1
        seed = f" (seed {r.seed_fitness:.6g})" if math.isfinite(r.seed_fitness) else ""
        kept = ""
        if r.validation is not None:
            kept = (f", kept {r.kept} "
                    f"(validation {r.validation[r.chosen]:.4g}, seed {r.validation[0]:.4g})")
        msg = (f"cell {r.index} done ({self.done}/{self.total}): obstacle ({obstacle[0]:g}, "
               f"{obstacle[1]:g}), best fitness {r.best_fitness:.6g}{seed}{kept}, "
               f"{r.seconds:.1f}s; ETA {_fmt_seconds(self.eta()) if self.done < self.total else '0s'}")
        if self.live:
            self._line = f"cells {self.done}/{self.total} | ETA {_fmt_seconds(self.eta())}"
        self.log(msg)

    def close(self) -> None:
        if self.live and self._line:
            self.stream.write("\r\x1b[K")
            self.stream.flush()
            self._line = ""
