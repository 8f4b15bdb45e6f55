"""The v19 player ``(see ...)`` and trainer ``(see_global ...)`` / ``(ok look ...)`` messages.

Computed from the true state the way ``VisualSenderPlayerV18`` does (high quality, the only
quality synch_see allows), operation for operation:

* direction = ``rint`` of the angle from the head, whole degrees; the cone is
  ``|dir| < visible_angle / 2`` (120 deg normal, 60 narrow, 180 wide);
* distance = ``Quantize(max(0, d - ((f - qf) + (d - qd)) / 2), 0.1)`` with
  ``qd = exp(Quantize(log(d + EPS), qstep))`` and ``f`` the distance to the focus point
  (qstep 0.1 for ball and players, 0.01 for flags, goals and lines);
* dist change ``= dist * Quantize(v_r / d, 0.02)``, dir change ``Quantize(deg, 0.1)``
  (relative velocity against the viewer's), given unless ``decide((dist - 20) / 20)``;
* players: no team name with probability ``(dist - 40) / 20``, no unum (and no velocity,
  body, head) with probability ``(dist - 20) / 20``; ``t`` tackling, ``k`` kicked;
* objects out of the cone but within ``visible_distance`` (3 m): ``(B)``, ``(F)``, ``(G)``,
  ``(P)`` with distance and direction only;
* one line (two when the viewer is off the pitch): distance along the line of sight and the
  angle between the sight and the line.

The random choices use the ``random.Random`` given (seeded by the server), so a run is
reproducible; ``exact_point_dir=False`` adds the server's pointing-direction noise.
"""
from __future__ import annotations

import math
import random

from agent.field import FLAGS, PITCH_HALF_LENGTH, PITCH_HALF_WIDTH
from .state import (
    TEAM_FAR_LENGTH,
    TEAM_TOO_FAR_LENGTH,
    UNUM_FAR_LENGTH,
    UNUM_TOO_FAR_LENGTH,
    Player,
    World,
)
from .wire import (
    EPS,
    RAD2DEG,
    normalize_angle,
    num,
    quantize,
    rad2ideg_round,
)

QSTEP = 0.1  # server_param quantize_step
QSTEP_L = 0.01  # quantize_step_l
DIR_QSTEP = 0.1
VISIBLE_DISTANCE = 3.0

#: (wire name, x, y, close name) of every landmark, in the server's order.
LANDMARKS: tuple[tuple[str, float, float, str], ...] = tuple(
    (f"({name})", x, y, "(G)" if name.startswith("g ") else "(F)")
    for name, (x, y) in FLAGS.items()
)

_HL = PITCH_HALF_LENGTH
_HW = PITCH_HALF_WIDTH


def _decide(prob: float, rng: random.Random) -> bool:
    if prob >= 1.0:
        return True
    if prob <= 0.0:
        return False
    return rng.random() < prob


def _no_vel_prob(d: float) -> float:
    return (d - UNUM_FAR_LENGTH) / (UNUM_TOO_FAR_LENGTH - UNUM_FAR_LENGTH)


def _no_team_prob(d: float) -> float:
    return (d - TEAM_FAR_LENGTH) / (TEAM_TOO_FAR_LENGTH - TEAM_FAR_LENGTH)


def observed_dist(actual: float, focus: float, qstep: float) -> float:
    """``QuantizeObservation::calcDistImpl``: the distance a see message reports (m)."""
    qd = math.exp(quantize(math.log(actual + EPS), qstep))
    qf = math.exp(quantize(math.log(focus + EPS), qstep))
    return quantize(max(0.0, actual - ((focus - qf) + (actual - qd)) / 2.0), 0.1)


def gaussian_dist(actual: float, focus: float, rate: float, focus_rate: float,
                  rng: random.Random) -> float:
    """``GaussianObservation::calcDistImpl`` (after ``(gaussian_see)``)."""
    return max(0.0, rng.gauss(actual, actual * rate + focus * focus_rate))


def _vel_changes(ovx: float, ovy: float, ox: float, oy: float, p: Player, actual: float,
                 noisy: float, gaussian: bool) -> tuple[float, float]:
    if actual == 0.0:
        return 0.0, 0.0
    vx, vy = ovx - p.vx, ovy - p.vy
    ex, ey = (ox - p.x) / actual, (oy - p.y) / actual
    dist_chg = vx * ex + vy * ey
    dir_chg = (vy * ex - vx * ey) / actual * RAD2DEG
    dir_chg = 0.0 if dir_chg == 0.0 else quantize(dir_chg, DIR_QSTEP)
    if gaussian:
        dist_chg = quantize(dist_chg * (noisy / actual), 0.01)
    else:
        dist_chg = noisy * quantize(dist_chg / actual, 0.02)
    return dist_chg, dir_chg


def _point_dir(viewer: Player, other: Player, rng: random.Random, exact: bool) -> int | None:
    """``VisualSenderPlayerV8::calcPointDir``: direction of ``other``'s pointing arm, degrees
    relative to the viewer's head; None when ``other`` is not pointing."""
    head = other.body_c + other.neck_c
    rel = other.arm.rel_dest(other.x, other.y, head)
    if rel is None:
        return None
    d = math.atan2(rel[1], rel[0]) + other.neck_c + other.body_c - viewer.body_c - viewer.neck_c
    if not exact:
        sigma = math.hypot(viewer.x - other.x, viewer.y - other.y) / TEAM_TOO_FAR_LENGTH
        sigma = sigma ** 4
        min_noise = math.radians(2.5) * 0.5
        sigma = sigma * (math.pi - min_noise) + min_noise
        d = rng.gauss(d, sigma)
    return rad2ideg_round(normalize_angle(d))


def player_name(viewer: Player, other: Player, level: int) -> str:
    """Short name of ``other`` as ``viewer`` sees it: level 0 full, 1 team only, 2 none."""
    if level == 2:
        return "(p)"
    if level == 1:
        return f'(p "{other.team}")'
    return f'(p "{other.team}" {other.unum}{" goalie" if other.goalie else ""})'


def _lines(p: Player, qstep: float) -> list[str]:
    out: list[str] = []
    inside = abs(p.x) < _HL and abs(p.y) < _HW
    max_count = 1 if inside else 2
    for name in ("l l", "l r", "l t", "l b"):
        if len(out) >= max_count:
            break
        if name == "l l":
            normal = 0.0 if p.x < -_HL else math.pi
            p2l, start, stop, vert = -_HL - p.x, -_HW, _HW, True
        elif name == "l r":
            normal = math.pi if p.x > _HL else 0.0
            p2l, start, stop, vert = _HL - p.x, -_HW, _HW, True
        elif name == "l t":
            normal = math.pi * 0.5 if p.y < -_HW else -math.pi * 0.5
            p2l, start, stop, vert = -_HW - p.y, -_HL, _HL, False
        else:
            normal = -math.pi * 0.5 if p.y > _HW else math.pi * 0.5
            p2l, start, stop, vert = _HW - p.y, -_HL, _HL, False
        sight = normalize_angle(normal - p.body_c - p.neck_c)
        if abs(sight) >= math.pi * 0.5:
            continue
        inter = p2l * math.tan(sight)
        inter = p.y - inter if vert else inter + p.x
        if inter < start or inter > stop:
            continue
        direction = rad2ideg_round(sight - math.pi * 0.5 if sight > 0 else sight + math.pi * 0.5)
        dist = quantize(math.exp(quantize(math.log(abs(p2l / math.cos(sight)) + EPS), qstep)),
                        0.1)
        out.append(f" (({name}) {num(dist)} {direction})")
    return out


def see(world: World, p: Player, rng: random.Random, *, gaussian: bool = False,
        exact_point_dir: bool = True) -> str:
    """The ``(see T ...)`` message player ``p`` gets now (field frame state, v19 format)."""
    half = p.visible_angle * 0.5
    fx, fy = p.focus_point()
    px, py, body, neck = p.x, p.y, p.body_c, p.neck_c
    pt = p.ptype
    parts = [f"(see {world.time}"]

    def dist_of(actual: float, ox: float, oy: float, landmark: bool) -> float:
        focus = math.sqrt((ox - fx) ** 2 + (oy - fy) ** 2)
        if gaussian:
            if landmark:
                return gaussian_dist(actual, focus, pt.land_dist_noise_rate,
                                     pt.land_focus_dist_noise_rate, rng)
            return gaussian_dist(actual, focus, pt.dist_noise_rate, pt.focus_dist_noise_rate,
                                 rng)
        return observed_dist(actual, focus, QSTEP_L if landmark else QSTEP)

    def rad_dir(ox: float, oy: float) -> float:
        return normalize_angle(normalize_angle(math.atan2(oy - py, ox - px) - body) - neck)

    land_max = pt.flag_max_observation_length
    for name, ox, oy, close in LANDMARKS:
        ang = rad_dir(ox, oy)
        actual = math.sqrt((ox - px) ** 2 + (oy - py) ** 2)
        noisy = dist_of(actual, ox, oy, True)
        if abs(ang) < half and actual < land_max:
            if _decide(_no_vel_prob(noisy), rng):
                parts.append(f" ({name} {num(noisy)} {rad2ideg_round(ang)})")
            else:
                dchg, achg = _vel_changes(0.0, 0.0, ox, oy, p, actual, noisy, gaussian)
                parts.append(f" ({name} {num(noisy)} {rad2ideg_round(ang)}"
                             f" {num(dchg)} {num(achg)})")
        elif actual <= VISIBLE_DISTANCE:
            parts.append(f" ({close} {num(noisy)} {rad2ideg_round(ang)})")

    b = world.ball
    ang = rad_dir(b.x, b.y)
    actual = math.sqrt((b.x - px) ** 2 + (b.y - py) ** 2)
    noisy = dist_of(actual, b.x, b.y, False)
    if abs(ang) < half and actual < pt.ball_max_observation_length:
        if _decide(_no_vel_prob(noisy), rng):
            parts.append(f" ((b) {num(noisy)} {rad2ideg_round(ang)})")
        else:
            dchg, achg = _vel_changes(b.vx, b.vy, b.x, b.y, p, actual, noisy, gaussian)
            parts.append(f" ((b) {num(noisy)} {rad2ideg_round(ang)} {num(dchg)} {num(achg)})")
    elif actual <= VISIBLE_DISTANCE:
        parts.append(f" ((B) {num(noisy)} {rad2ideg_round(ang)})")

    for o in world.ordered_players():
        if o is p:
            continue
        ang = rad_dir(o.x, o.y)
        actual = math.sqrt((o.x - px) ** 2 + (o.y - py) ** 2)
        noisy = dist_of(actual, o.x, o.y, False)
        if abs(ang) < half and actual < pt.player_max_observation_length:
            d = rad2ideg_round(ang)
            if _decide(_no_team_prob(noisy), rng):
                parts.append(f" ((p) {num(noisy)} {d})")
                continue
            suffix = " t" if o.tackling() else (" k" if o.kicked() else "")
            point = _point_dir(p, o, rng, exact_point_dir)
            point_s = "" if point is None else f" {point}"
            if _decide(_no_vel_prob(noisy), rng):
                parts.append(f" ({player_name(p, o, 1)} {num(noisy)} {d}{point_s}{suffix})")
                continue
            dchg, achg = _vel_changes(o.vx, o.vy, o.x, o.y, p, actual, noisy, gaussian)
            body_dir = rad2ideg_round(normalize_angle(o.body_c - body - neck))
            head_dir = rad2ideg_round(normalize_angle(o.neck_c + o.body_c - body - neck))
            parts.append(f" ({player_name(p, o, 0)} {num(noisy)} {d} {num(dchg)} {num(achg)}"
                         f" {body_dir} {head_dir}{point_s}{suffix})")
        elif actual <= VISIBLE_DISTANCE:
            parts.append(f" ((P) {num(noisy)} {rad2ideg_round(ang)})")

    parts.extend(_lines(p, QSTEP_L))
    parts.append(")")
    return "".join(parts)


def _coach_objects(world: World) -> str:
    b = world.ball
    parts = [" ((g r) 52.5 0) ((g l) -52.5 0)",
             f" ((b) {num(b.x)} {num(b.y)} {num(b.vx)} {num(b.vy)})"]
    for o in world.ordered_players():
        suffix = " t" if o.tackling() else (" k" if o.kicked() else
                                            (" f" if o.foul_cycles > 0 else ""))
        if o.card == "red":
            suffix += " r"
        elif o.card == "yellow":
            suffix += " y"
        point = ""
        rel = o.arm.rel_dest(o.x, o.y, o.body_c + o.neck_c)
        if rel is not None:
            point = " %d" % rad2ideg_round(normalize_angle(
                math.atan2(rel[1], rel[0]) + o.neck_c + o.body_c))
        parts.append(f" ({player_name(o, o, 0)} {num(o.x)} {num(o.y)} {num(o.vx)} {num(o.vy)}"
                     f" {rad2ideg_round(o.body_c)} {rad2ideg_round(o.neck_c)}{point}{suffix})")
    return "".join(parts)


def see_global(world: World) -> str:
    """The trainer's ``(see_global T ...)``: goals, ball x y vx vy, players x y vx vy body neck,
    global and unquantised (``VisualSenderCoachV13``)."""
    return f"(see_global {world.time}{_coach_objects(world)})"


def look(world: World) -> str:
    """The trainer's ``(ok look T ...)`` reply (same objects as see_global)."""
    return f"(ok look {world.time}{_coach_objects(world)})"
