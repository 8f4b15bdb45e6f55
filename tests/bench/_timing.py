"""Tiny timing helpers shared by the plain benchmark scripts under tests/bench/."""
from __future__ import annotations

import time
from typing import Callable

import numpy as np


def measure(fn: Callable[[], object], repeat: int = 1000, warmup: int = 20) -> dict[str, float]:
    """Run ``fn`` ``repeat`` times; return median and 99th percentile in microseconds."""
    for _ in range(warmup):
        fn()
    ts = np.empty(repeat)
    clock = time.perf_counter
    for i in range(repeat):
        t0 = clock()
        fn()
        ts[i] = clock() - t0
    return {"median_us": float(np.median(ts) * 1e6), "p99_us": float(np.percentile(ts, 99) * 1e6),
            "n": repeat}


def report(name: str, stats: dict[str, float], target_us: float | None = None,
           unit: str = "us") -> str:
    """One line: name, median, p99, target and whether it is met."""
    scale = {"us": 1.0, "ms": 1e-3}[unit]
    med, p99 = stats["median_us"] * scale, stats["p99_us"] * scale
    line = f"{name:<48} median {med:9.2f} {unit}   p99 {p99:9.2f} {unit}"
    if target_us is not None:
        tgt = target_us * scale
        line += f"   target < {tgt:g} {unit}: {'ok' if stats['median_us'] < target_us else 'MISSED'}"
    print(line, flush=True)
    return line
