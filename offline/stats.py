"""Confidence intervals for the evaluation tables."""
from __future__ import annotations

import math

import numpy as np
from scipy import stats as _st


def wilson_interval(successes: int, trials: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of a success rate (better than the normal one near 0 and 1)."""
    if trials <= 0:
        return (math.nan, math.nan)
    z = float(_st.norm.ppf(0.5 + confidence / 2))
    p = successes / trials
    den = 1 + z * z / trials
    centre = (p + z * z / (2 * trials)) / den
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / den
    return (max(0.0, centre - half), min(1.0, centre + half))


def mean_interval(values, confidence: float = 0.95, lower: float = -math.inf) -> tuple[float, float, float]:
    """Mean and Student-t confidence interval of a sample: (mean, low, high), the low end no
    less than ``lower`` (e.g. 0 for counts); NaN when empty, NaN bounds for one value."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        return (math.nan, math.nan, math.nan)
    m = float(x.mean())
    if x.size == 1:
        return (m, math.nan, math.nan)
    half = float(_st.t.ppf(0.5 + confidence / 2, x.size - 1) * x.std(ddof=1) / math.sqrt(x.size))
    return (m, max(lower, m - half), m + half)

