"""Checks of the dribble skill's inputs: refuse, with a `ValueError` naming the field, what the
skill cannot use.

`DribbleSkill.decide` and `DribbleSkill.decide_batch` call `check_state` / `check_batch` first.
A team passes the skill numbers from its own world model; without the check a NaN position
comes back as ``Dash(0, 0)``, an infinite body direction likewise, and a one-element position
as an ``IndexError``. What is refused (the bounds are generous: no state of a real world model
reaches them; they catch garbage and unit mistakes, e.g. m/s for m/cycle at full speed, or the
stamina capacity passed as stamina):

* a position (``self_pos``, ``ball_pos``, ``obstacle_pos``, ``plan_obstacle`` where given) or
  velocity (``*_vel``) that is not
  exactly 2 finite numbers; in a batch, arrays not of shape (B, 2), or (B,) for ``body_dir`` and
  ``stamina``, with one B (that of ``self_pos``);
* anything that is not numbers (None, strings, complex numbers, nested sequences) where numbers
  are expected;
* ``body_dir``, ``neck_angle`` (state only) and ``stamina`` that are not finite numbers; any
  finite angle is fine (the skill normalises it); ``obstacle_body``, where the skill has it,
  may also be None or NaN (unseen), not infinite; ``obstacle_frozen`` (cycles) outside
  [0, tackle_cycles]; ``obstacle_tackle_rate`` outside [0, 1]; ``obstacle_push_model`` not
  one of `agent.skills.duel.tackle_push.PUSH_MODELS`;
* ``stamina < 0`` or ``stamina > STAMINA_FACTOR * stamina_max`` (2 x 8000: the server's stamina
  never exceeds stamina_max; the stamina capacity, 130600, is refused);
* a speed above ``SPEED_FACTOR`` times the server's cap (rcssserver caps every step): the
  dribbler's ``|self_vel|`` and the ball's ``|ball_vel|`` above 3 x player_speed_max (3.15) /
  3 x ball_speed_max (9 m/cycle); the obstacle's ``|obstacle_vel|``, a world model's estimate
  of a player seen from up to tens of metres away (noisier), above 5 x player_speed_max
  (5.25 m/cycle);
* a position off the field beyond twice the pitch around its centre: ``|x| > pitch_length``
  (105 m) or ``|y| > pitch_width`` (68 m). Refused, not clipped: clipping one object would move
  it relative to the others and the skill would answer a state that is not the one it was
  given. Anything within is used as it is; the server's outer field (pitch + pitch_margin,
  57.5 x 39 m) lies well inside, and the skill's own control constraint keeps the ball in the
  field.

A batch names the first field (in the order of `DribbleBatch`'s fields) with a bad value and
that field's first bad index. The bounds come from the ``server`` parameters (the skill passes
its own; `agent.params.DEFAULT_SERVER_PARAMS` by default). Cost: `check_state` about 3 us per
state (2-3% of `decide`), `check_batch` about 0.1 ms for 10,000 states (whole-array max/min
passes, no loop over states; ~0.1% of `decide_batch`); ``python tests/bench/bench_dribble.py``
prints both.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from agent.params import DEFAULT_SERVER_PARAMS, ServerParams
from agent.skills.duel.tackle_push import PUSH_MODELS

if TYPE_CHECKING:  # the package agent.skills.dribble imports this module
    from agent.skills.dribble import DribbleBatch, DribbleState

__all__ = ["check_state", "check_batch", "limits", "Limits", "SPEED_FACTOR",
           "OBSTACLE_SPEED_FACTOR", "STAMINA_FACTOR", "FIELD_FACTOR"]

#: |self_vel| <= SPEED_FACTOR * player_speed_max, |ball_vel| <= SPEED_FACTOR * ball_speed_max
SPEED_FACTOR = 3.0
#: |obstacle_vel| <= OBSTACLE_SPEED_FACTOR * player_speed_max (an estimate of another player)
OBSTACLE_SPEED_FACTOR = 5.0
#: 0 <= stamina <= STAMINA_FACTOR * stamina_max
STAMINA_FACTOR = 2.0
#: |x| <= FIELD_FACTOR * pitch_half_length, |y| <= FIELD_FACTOR * pitch_half_width
FIELD_FACTOR = 2.0


class Limits(NamedTuple):
    """The bounds for one `ServerParams`: positions |x| <= x_max, |y| <= y_max (m); speeds
    (m/cycle) and their squares; stamina_max."""

    x_max: float
    y_max: float
    self_speed: float
    ball_speed: float
    obstacle_speed: float
    self_speed2: float
    ball_speed2: float
    obstacle_speed2: float
    stamina_max: float
    outer_x: float                  # the server's outer field, for the messages
    outer_y: float


_last: tuple = (None, None)     # (server, Limits) of the last call (one tuple: thread-safe)


def limits(server: ServerParams = DEFAULT_SERVER_PARAMS) -> Limits:
    """The bounds `check_state` and `check_batch` apply with the parameters ``server``."""
    global _last
    last = _last
    if last[0] is server:
        return last[1]
    x, y = FIELD_FACTOR * server.pitch_half_length, FIELD_FACTOR * server.pitch_half_width
    vs = SPEED_FACTOR * server.player_speed_max
    vb = SPEED_FACTOR * server.ball_speed_max
    vo = OBSTACLE_SPEED_FACTOR * server.player_speed_max
    lim = Limits(float(x), float(y), float(vs), float(vb), float(vo), vs * vs, vb * vb, vo * vo,
                 STAMINA_FACTOR * float(server.stamina_max),
                 float(server.pitch_half_length + server.pitch_margin),
                 float(server.pitch_half_width + server.pitch_margin))
    _last = (server, lim)
    return lim


# ---------------------------------------------------------------------------------- one state

def _real(v) -> float | None:
    """``v`` as a float if it is one real number (not a string, not a sized array)."""
    if type(v) is float:
        return v
    if isinstance(v, (str, bytes, complex, np.complexfloating)) or (
            isinstance(v, np.ndarray) and (v.ndim or v.dtype.kind not in "fiub")):
        return None
    try:
        return float(v)
    except (TypeError, ValueError, OverflowError):
        return None


def _xy(v) -> tuple[float, float] | None:
    """A 2-vector (tuple, list, 1-d array or other sequence of 2 real numbers) as two floats;
    None if it is not one."""
    t = type(v)
    try:
        if t is tuple or t is list:
            x, y = v
        elif t is np.ndarray:       # shape (2,) only: other shapes unpack to lists, or fail
            x, y = v.tolist()
        elif isinstance(v, (str, bytes)) or len(v) != 2:
            return None
        else:
            x, y = v[0], v[1]       # as the skill reads it
    except (TypeError, ValueError, IndexError, KeyError):
        return None
    if type(x) is not float:
        x = _real(x)
    if type(y) is not float:
        y = _real(y)
    if x is None or y is None:
        return None
    return x, y


def _show(v) -> str:
    """A value for a message: a sequence of numbers as (a, b, ...), else its repr (short)."""
    if isinstance(v, (str, bytes)):
        return repr(v)
    try:
        items = [_real(a) for a in (v.tolist() if isinstance(v, np.ndarray) else v)]
    except TypeError:
        items = None
    if items is not None and None not in items and len(items) <= 6:
        return "(" + ", ".join(repr(a) for a in items) + ")"
    if isinstance(v, np.ndarray):
        return f"an array of shape {v.shape}, dtype {v.dtype}"
    r = repr(v)
    return r if len(r) <= 80 else r[:77] + "..."


def _num(x: float) -> str:
    return f"{x:g}"


def _vec_error(where: str, raw, xy: tuple[float, float] | None, unit: str) -> ValueError | None:
    """The error of a vector that is not 2 finite numbers (None if it is)."""
    if xy is not None and math.isfinite(xy[0]) and math.isfinite(xy[1]):
        return None
    if "[" in where:                    # a batch's row: the value is known to be 2 numbers
        name = where.rsplit(".", 1)[-1].split("[")[0]
        return ValueError(f"{where} is {_show(raw)}: {name} must be 2 finite numbers {unit}")
    return ValueError(f"{where} must be 2 finite numbers {unit}, got {_show(raw)}")


def _pos_error(where: str, raw, xy: tuple[float, float] | None, lim: Limits) -> ValueError:
    return _vec_error(where, raw, xy, "(x, y) in metres") or ValueError(
        f"{where} is {_show(xy)}: a position must lie within |x| <= {_num(lim.x_max)} m and "
        f"|y| <= {_num(lim.y_max)} m (twice the pitch around its centre; the outer field ends "
        f"at |x| = {_num(lim.outer_x)}, |y| = {_num(lim.outer_y)})")


def _vel_error(where: str, raw, xy: tuple[float, float] | None, vmax: float,
               what: str) -> ValueError:
    return _vec_error(where, raw, xy, "(vx, vy) in metres per cycle") or ValueError(
        f"{where} is {_show(xy)}: speed {_num(math.hypot(*xy))} m/cycle, must be "
        f"<= {_num(vmax)} m/cycle ({what})")


def _speed_limit(name: str, lim: Limits) -> tuple[float, float, str]:
    """(square of the bound, bound, what it is) of the velocity field ``name``."""
    if name == "self_vel":
        return lim.self_speed2, lim.self_speed, f"{_num(SPEED_FACTOR)} x player_speed_max"
    if name == "ball_vel":
        return lim.ball_speed2, lim.ball_speed, f"{_num(SPEED_FACTOR)} x ball_speed_max"
    return (lim.obstacle_speed2, lim.obstacle_speed,
            f"{_num(OBSTACLE_SPEED_FACTOR)} x player_speed_max")


def _angle_error(where: str, v) -> ValueError:
    return ValueError(f"{where} must be a finite number (radians), got {_show(v)}")


def _stamina_error(where: str, v, lim: Limits) -> ValueError:
    s = _real(v)
    if s is None or not math.isfinite(s):
        if "[" in where:
            return ValueError(f"{where} is {_show(v)}: stamina must be a finite number "
                              "(server stamina units)")
        return ValueError(f"{where} must be a finite number (server stamina units), got {_show(v)}")
    if s < 0:
        return ValueError(f"{where} is {s!r}: stamina must be >= 0")
    return ValueError(f"{where} is {s!r}: stamina must be <= {_num(lim.stamina_max)} "
                      f"({_num(STAMINA_FACTOR)} x stamina_max)")


def check_state(state: "DribbleState", server: ServerParams = DEFAULT_SERVER_PARAMS) -> None:
    """Raise `ValueError` naming the field if ``state`` is not one the skill can use (see the
    module docstring for the rules); return None if it is."""
    lim = limits(server)
    xm, ym = lim.x_max, lim.y_max
    for name in ("self_pos", "ball_pos", "obstacle_pos"):
        v = getattr(state, name)
        xy = _xy(v)
        # the comparisons are False for NaN and refuse inf
        if xy is None or not (abs(xy[0]) <= xm and abs(xy[1]) <= ym):
            raise _pos_error("DribbleState." + name, v, xy, lim)
    for name, v2 in (("self_vel", lim.self_speed2), ("ball_vel", lim.ball_speed2),
                     ("obstacle_vel", lim.obstacle_speed2)):
        v = getattr(state, name)
        xy = _xy(v)
        if xy is None or not (xy[0] * xy[0] + xy[1] * xy[1] <= v2):
            _, vmax, what = _speed_limit(name, lim)
            raise _vel_error("DribbleState." + name, v, xy, vmax, what)
    for name in ("body_dir", "neck_angle"):
        a = _real(getattr(state, name))
        if a is None or not math.isfinite(a):
            raise _angle_error("DribbleState." + name, getattr(state, name))
    s = _real(state.stamina)
    if s is None or not (0.0 <= s <= lim.stamina_max):
        raise _stamina_error("DribbleState.stamina", state.stamina, lim)
    ob_body = getattr(state, "obstacle_body", None)      # optional; None or NaN: unseen
    if ob_body is not None:
        a = _real(ob_body)
        if a is None or math.isinf(a):
            raise ValueError("DribbleState.obstacle_body must be None or NaN (unseen) or a "
                             f"finite number (radians), got {_show(ob_body)}")
    plan_ob = getattr(state, "plan_obstacle", None)      # optional; None: obstacle_pos
    if plan_ob is not None:
        xy = _xy(plan_ob)
        if xy is None or not (abs(xy[0]) <= xm and abs(xy[1]) <= ym):
            raise _pos_error("DribbleState.plan_obstacle", plan_ob, xy, lim)
    frozen = _real(getattr(state, "obstacle_frozen", 0))
    if frozen is None or not (0.0 <= frozen <= server.tackle_cycles):
        raise ValueError("DribbleState.obstacle_frozen must be a number of cycles in "
                         f"[0, tackle_cycles = {server.tackle_cycles}], got "
                         f"{_show(getattr(state, 'obstacle_frozen', 0))}")
    rate = _real(getattr(state, "obstacle_tackle_rate", 1.0))
    if rate is None or not (0.0 <= rate <= 1.0):
        raise ValueError("DribbleState.obstacle_tackle_rate must be a chance in [0, 1], got "
                         f"{_show(getattr(state, 'obstacle_tackle_rate', 1.0))}")
    model = getattr(state, "obstacle_push_model", 0)
    if isinstance(model, bool) or model not in PUSH_MODELS:
        raise ValueError(f"DribbleState.obstacle_push_model must be one of {PUSH_MODELS} "
                         f"(agent.skills.duel.tackle_push), got {_show(model)}")


# ---------------------------------------------------------------------------------- a batch

_SQRT_HALF = math.sqrt(0.5)
_BATCH_FIELDS = ("self_pos", "self_vel", "body_dir", "stamina", "ball_pos", "ball_vel",
                 "obstacle_pos", "obstacle_vel")


def _array(batch: "DribbleBatch", name: str, n: int | None) -> np.ndarray:
    raw = getattr(batch, name)
    vec = name not in ("body_dir", "stamina", "obstacle_body", "obstacle_frozen",
                       "obstacle_tackle_rate", "obstacle_push_model")
    try:
        a = np.asarray(raw)
    except (TypeError, ValueError):     # e.g. ragged nested lists
        a = None
    if a is None or a.dtype.kind not in "fiub":
        raise ValueError(f"DribbleBatch.{name} must be an array of real numbers, got "
                         f"{_show(raw)}")
    if a.dtype != np.float64:
        a = a.astype(np.float64)
    if n is None:
        if a.ndim != 2 or a.shape[1] != 2:
            raise ValueError(f"DribbleBatch.{name} must have shape (B, 2), got {a.shape}")
        return a
    want = (n, 2) if vec else (n,)
    if a.shape != want:
        raise ValueError(f"DribbleBatch.{name} must have shape {'(B, 2)' if vec else '(B,)'} = "
                         f"{want} (B = {n} from self_pos), got {a.shape}")
    return a


def check_batch(batch: "DribbleBatch", server: ServerParams = DEFAULT_SERVER_PARAMS) -> None:
    """Raise `ValueError` naming the field and the first bad index if ``batch`` holds a state
    the skill cannot use (the rules of `check_state`, vectorised: whole-array reductions, with
    a search for the index only once a field is known to be bad); return None if it holds none."""
    lim = limits(server)
    me = _array(batch, "self_pos", None)
    n = len(me)
    arrays = [me] + [_array(batch, f, n) for f in _BATCH_FIELDS[1:]]
    ob_body = getattr(batch, "obstacle_body", None)      # optional; None or NaN: unseen
    if ob_body is not None:
        ob_body = _array(batch, "obstacle_body", n)
    if n == 0:
        return
    plan_ob = getattr(batch, "plan_obstacle", None)      # optional; None: obstacle_pos
    if plan_ob is not None:
        arrays.append(_array(batch, "plan_obstacle", n))
    frozen = getattr(batch, "obstacle_frozen", None)     # optional; None: 0
    if frozen is not None:
        frozen = _array(batch, "obstacle_frozen", n)
        bad = ~((frozen >= 0.0) & (frozen <= server.tackle_cycles))
        if n and bad.any():
            i = int(bad.argmax())
            raise ValueError(f"DribbleBatch.obstacle_frozen[{i}] is {float(frozen[i])!r}: "
                             "obstacle_frozen must be a number of cycles in [0, tackle_cycles "
                             f"= {server.tackle_cycles}]")
    rate = getattr(batch, "obstacle_tackle_rate", None)  # optional; None: 1
    if rate is not None:
        rate = _array(batch, "obstacle_tackle_rate", n)
        bad = ~((rate >= 0.0) & (rate <= 1.0))
        if bad.any():
            i = int(bad.argmax())
            raise ValueError(f"DribbleBatch.obstacle_tackle_rate[{i}] is {float(rate[i])!r}: "
                             "obstacle_tackle_rate must be a chance in [0, 1]")
    model = getattr(batch, "obstacle_push_model", None)  # optional; None: 0
    if model is not None:
        model = _array(batch, "obstacle_push_model", n)
        bad = ~np.isin(model, PUSH_MODELS)
        if bad.any():
            i = int(bad.argmax())
            raise ValueError(f"DribbleBatch.obstacle_push_model[{i}] is {model[i]!r}: "
                             f"obstacle_push_model must be one of {PUSH_MODELS}")
    if ob_body is not None and np.isinf(ob_body).any():
        i = int(np.isinf(ob_body).argmax())
        raise ValueError(f"DribbleBatch.obstacle_body[{i}] is {float(ob_body[i])!r}: "
                         "obstacle_body must be NaN (unseen) or a finite number (radians)")
    # Each field: the flat max and min (one fast pass each; NaN propagates, so the comparisons
    # are False) against the smaller bound of its two components, or |component| <= bound / sqrt
    # 2 for a speed; only a field that fails this goes on to the exact test and the index.
    for name, a in zip(_BATCH_FIELDS + ("plan_obstacle",), arrays):
        hi, lo = a.max(), a.min()
        if name.endswith("_pos") or name == "plan_obstacle":
            if hi <= lim.y_max and lo >= -lim.y_max:    # y_max < x_max
                continue
            ok = (np.abs(a) <= (lim.x_max, lim.y_max)).all(axis=1)
            if ok.all():
                continue
            i = int((~ok).argmax())
            xy = tuple(a[i].tolist())
            raise _pos_error(f"DribbleBatch.{name}[{i}]", xy, xy, lim)
        elif name.endswith("_vel"):
            v2, vmax, what = _speed_limit(name, lim)
            if hi <= vmax * _SQRT_HALF and lo >= -vmax * _SQRT_HALF:
                continue
            x, y = a[:, 0], a[:, 1]
            ok = x * x + y * y <= v2
            if ok.all():
                continue
            i = int((~ok).argmax())
            xy = tuple(a[i].tolist())
            raise _vel_error(f"DribbleBatch.{name}[{i}]", xy, xy, vmax, what)
        elif name == "stamina":
            if not (lo >= 0.0 and hi <= lim.stamina_max):
                i = int((~((a >= 0.0) & (a <= lim.stamina_max))).argmax())
                raise _stamina_error(f"DribbleBatch.stamina[{i}]", float(a[i]), lim)
        elif not (-math.inf < lo and hi < math.inf):    # body_dir
            i = int((~np.isfinite(a)).argmax())
            raise ValueError(f"DribbleBatch.body_dir[{i}] is {float(a[i])!r}: body_dir must be "
                             "a finite number (radians)")
