"""One arithmetic, two number types: numpy arrays (a batch) or plain Python floats (one value).

The physics cores and the dribble skill's decision logic are written once against a namespace
``xp`` that is either `ARRAYS` (numpy: arrays of any shape) or `FLOATS` (the standard library:
Python floats and bools). Operators (``+ - * / < & |``, ``abs``) work on both as they are; the
functions below cover the rest with numpy's names. Why: numpy costs about a microsecond per
call whatever the array's size, so one state (15 candidate commands) runs ~10x faster on floats,
and a batch of 10,000 states needs arrays; one piece of code serves both.

The two give the same values: Python's math module and numpy's float64 ``cos``, ``sin``,
``arctan2``, ``sqrt``, ``fmod`` are libm's on the platforms this project runs on (x86-64
without AVX-512 SVML; `tests/test_dribble_speedpath.py` checks and otherwise allows 1e-12);
``searchsorted`` is the left insertion point in a sorted table (numpy's default side, the
standard library's ``bisect_left``); ``index`` truncates a non-negative value to an int index;
``minimum``/``maximum`` return the second argument on ties as numpy's do (signed zeros), for
finite values (the decision checks its inputs); ``rint`` rounds half to even and keeps the
sign as numpy's does (tested in tests/test_xp.py). Avoid ``hypot`` in shared code:
``math.hypot`` is not libm's.

Rules for shared code: no in-place writes, no fancy indexing, ``logical_not`` instead of ``~``
(``~True`` is -2), ``where`` instead of ``if`` on values (``any``/``all`` may guard optional
work, e.g. a cap that binds nowhere).
"""
from __future__ import annotations

import bisect
import math
import operator
from types import SimpleNamespace

import numpy as np

__all__ = ["ARRAYS", "FLOATS"]


def _np_clip(a, lo, hi):
    return np.minimum(np.maximum(a, lo), hi)


def _np_any(a) -> bool:
    return bool(np.count_nonzero(a))


def _np_all(a) -> bool:
    return np.count_nonzero(a) == np.size(a)


def _np_index(a):
    return a.astype(np.int64)


#: numpy: arrays of any shape (and numpy scalars).
ARRAYS = SimpleNamespace(
    sqrt=np.sqrt, cos=np.cos, sin=np.sin, arctan2=np.arctan2, fmod=np.fmod,
    where=np.where, minimum=np.minimum, maximum=np.maximum, rint=np.rint,
    logical_not=np.logical_not, clip=_np_clip, any=_np_any, all=_np_all,
    searchsorted=np.searchsorted, index=_np_index,
)


def _where(c, a, b):
    return a if c else b


def _minimum(a, b):
    return a if a < b else b      # numpy's: the second on ties (-0.0 vs 0.0)


def _maximum(a, b):
    return a if a > b else b


def _clip(a, lo, hi):
    a = a if a > lo else lo                       # _minimum(_maximum(a, lo), hi)
    return a if a < hi else hi


def _rint(a: float) -> float:
    # round() of a float: half to even, as numpy's rint; the sign kept (rint(-0.4) is -0.0)
    return math.copysign(float(round(a)), a)


#: Python floats and bools (one state).
FLOATS = SimpleNamespace(
    sqrt=math.sqrt, cos=math.cos, sin=math.sin, arctan2=math.atan2, fmod=math.fmod,
    where=_where, minimum=_minimum, maximum=_maximum, rint=_rint,
    logical_not=operator.not_, clip=_clip, any=bool, all=bool,
    searchsorted=bisect.bisect_left, index=int,
)
