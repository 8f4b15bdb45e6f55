"""Self localization from one ``see``: landmarks with known positions (and a field line).

Works in the server's absolute field frame (landmark names are absolute for both sides; the
world model mirrors the result for a right-side player). Radians, metres.

Method, for n >= 2 landmarks:

1. Each landmark i gives the relative vector r_i = d_i (cos a_i, sin a_i) in the face frame and
   its known position p_i. The face direction and position follow in closed form from a
   weighted 2-D Procrustes fit (rotation of the centred r_i onto the centred p_i).
2. Weights are quantisation-aware: the server reports a landmark at
   ``d' = quantize(exp(quantize(log(d + EPS), quantize_step_l)), 0.1)`` and the direction
   rounded to 1 degree, so a landmark's error is about ``d * quantize_step_l / sqrt(12)`` along
   the line of sight (plus the 0.1 m rounding) and ``d * 1deg / sqrt(12)`` across it. Weight =
   1 / variance: near landmarks count much more.
3. A seen line gives the face direction independently to the 1-degree rounding (its reported
   angle is between the line and the line of sight, see ``VisualSenderPlayerV1::sendLine``);
   the candidate nearest the Procrustes face (the line normal of either side) is blended with it
   by inverse variance, and the position is refitted with that face.

With one landmark the face must come from a line (or a hint), and the position from it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

from agent.field import FLAGS
from agent.protocol.messages import SeenLandmark, SeenLine

#: Outward-of-field normal direction of each line as seen from inside the pitch (rad).
LINE_NORMAL = {"l l": math.pi, "l r": 0.0, "l t": -math.pi / 2, "l b": math.pi / 2}

_SQRT12 = math.sqrt(12.0)
_DIR_STEP = math.radians(1.0)
_R0 = 0.1 / _SQRT12  # the final 0.1 m rounding
_TS = _DIR_STEP / _SQRT12  # direction rounding, per metre of distance
#: Standard deviation of a rounded line angle (uniform over +-0.5 deg).
LINE_FACE_SIGMA = _DIR_STEP / _SQRT12
#: A line face farther than this from the landmark face is not trusted (wrong side, outside).
MAX_LINE_DISAGREEMENT = math.radians(10.0)

_XY = {name: xy for name, xy in FLAGS.items()}


def wrap(a: float) -> float:
    """Angle to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True)
class Fix:
    """A localization result in the ABSOLUTE field frame: ``pos`` (x, y) m, ``face`` (body +
    neck) rad; ``pos_err`` m and ``face_err`` rad are 1-sigma estimates; ``n_landmarks`` used,
    ``line`` the line that set the face (or None); ``chi2`` the weighted squared residual per
    landmark (about 1 when the quantisation model explains the see; much larger means a
    landmark or the fix is wrong)."""

    pos: tuple[float, float]
    face: float
    pos_err: float
    face_err: float
    n_landmarks: int
    line: str | None
    chi2: float


def line_face_candidates(line: SeenLine) -> tuple[float, float] | None:
    """The two face directions (rad) a seen line allows: seen from inside the pitch and from
    outside it. None for an angle of 0 (the line would be parallel to the line of sight)."""
    a = line.direction
    if a == 0.0 or line.name not in LINE_NORMAL:
        return None
    s2l = a - math.pi / 2 if a > 0 else a + math.pi / 2  # line-of-sight vs line normal
    n = LINE_NORMAL[line.name]
    return wrap(n - s2l), wrap(n + math.pi - s2l)


def face_from_lines(lines: Sequence[SeenLine], hint: float) -> tuple[float, str] | None:
    """The face direction from the seen lines nearest to ``hint`` (rad), with the line's name."""
    best = None
    for ln in lines:
        cands = line_face_candidates(ln)
        if cands is None:
            continue
        for f in cands:
            e = abs(wrap(f - hint))
            if best is None or e < best[0]:
                best = (e, f, ln.name)
    return None if best is None else (best[1], best[2])


def localize(landmarks: Sequence[SeenLandmark], lines: Sequence[SeenLine] = (),
             face_hint: float | None = None, quantize_step_l: float = 0.01) -> Fix | None:
    """Position and face direction (absolute frame) from a see's landmarks and lines.

    ``face_hint`` (rad, absolute) resolves the line ambiguity with a single landmark and is the
    face when neither a second landmark nor a line is there. Returns None when the see does
    not determine a position (no landmark with a distance, or one landmark and no face).

    One pass of weighted sums over the landmarks (plain floats: for ~20 landmarks this is
    several times faster than numpy's per-call overhead)."""
    qs = quantize_step_l / _SQRT12
    W = Spx = Spy = Srx = Sry = Sdot = Scr = Srr = Spp = 0.0
    n = 0
    cos = math.cos
    sin = math.sin
    xy_of = _XY.get
    for lm in landmarks:
        xy = xy_of(lm.name)
        d = lm.dist
        if xy is None or d is None:
            continue
        a = lm.direction
        rx = d * cos(a)
        ry = d * sin(a)
        sr = _R0 + d * qs
        st = d * _TS
        w = 1.0 / (sr * sr + st * st + 1e-6)
        x, y = xy
        W += w
        Spx += w * x
        Spy += w * y
        Srx += w * rx
        Sry += w * ry
        Sdot += w * (rx * x + ry * y)
        Scr += w * (rx * y - ry * x)
        Srr += w * (rx * rx + ry * ry)
        Spp += w * (x * x + y * y)
        n += 1
    if n == 0:
        return None
    pcx = Spx / W
    pcy = Spy / W
    rcx = Srx / W
    rcy = Sry / W
    line_name = None
    if n >= 2:
        den = Sdot - W * (rcx * pcx + rcy * pcy)
        num = Scr - W * (rcx * pcy - rcy * pcx)
        face = math.atan2(num, den)
        lever = Srr - W * (rcx * rcx + rcy * rcy)
        face_var = 1.0 / lever if lever > 0 else math.inf
        lf = face_from_lines(lines, face)
        if lf is not None and abs(wrap(lf[0] - face)) <= MAX_LINE_DISAGREEMENT:
            lv = LINE_FACE_SIGMA * LINE_FACE_SIGMA
            if face_var == math.inf:
                face = lf[0]
                face_var = lv
            else:
                face = wrap(face + wrap(lf[0] - face) * face_var / (face_var + lv))
                face_var = face_var * lv / (face_var + lv)
            line_name = lf[1]
    else:
        lf = face_from_lines(lines, face_hint if face_hint is not None else 0.0)
        if lf is not None and (face_hint is not None or len(lines) == 1):
            face, line_name = lf
            face_var = LINE_FACE_SIGMA * LINE_FACE_SIGMA
        elif face_hint is not None:
            face = face_hint
            face_var = math.radians(10.0) ** 2
        else:
            return None
    c = cos(face)
    s = sin(face)
    gcx = c * rcx - s * rcy  # the weighted mean landmark vector, rotated to the field
    gcy = s * rcx + c * rcy
    x = pcx - gcx
    y = pcy - gcy
    # chi^2 per landmark of the residuals p_i - pos - R r_i (about 1 when the model holds)
    chi = (Spp + W * (x * x + y * y) + Srr - 2.0 * (x * Spx + y * Spy)
           - 2.0 * (c * Sdot + s * Scr) + 2.0 * W * (x * gcx + y * gcy))
    pos_err = math.sqrt(1.0 / W + face_var * (gcx * gcx + gcy * gcy))
    return Fix((x, y), wrap(face), pos_err, math.sqrt(face_var), n, line_name,
               max(0.0, chi) / n)
