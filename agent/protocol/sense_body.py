"""``sense_body``: one compiled expression for the server's canonical v17-v19 form, the strict
tree reader for anything else. Directions to radians here."""
from __future__ import annotations

import math
import re

from agent.protocol import messages as m
from agent.protocol._common import D2R as _D2R
from agent.protocol._common import arity as _arity
from agent.protocol._common import find as _find
from agent.protocol._common import integer as _int
from agent.protocol._common import num as _num
from agent.protocol._common import show as _show
from agent.protocol._common import word as _word
from agent.protocol.errors import ProtocolError
from agent.protocol.sexp import Quoted, read

_F = float

_V = r"([^\s()]+)"
_SENSE_BODY = re.compile(
    r"\(sense_body " + _V + r" \(view_mode (\w+) (\w+)\) \(stamina " + _V + " " + _V + " " + _V
    + r"\) \(speed " + _V + " " + _V + r"\) \(head_angle " + _V + r"\) \(kick " + _V
    + r"\) \(dash " + _V + r"\) \(turn " + _V + r"\) \(say " + _V + r"\) \(turn_neck " + _V
    + r"\) \(catch " + _V + r"\) \(move " + _V + r"\) \(change_view " + _V
    + r"\)(?: \(change_focus " + _V + r"\))? \(arm \(movable " + _V + r"\) \(expires " + _V
    + r"\) \(target " + _V + " " + _V + r"\) \(count " + _V + r"\)\) \(focus \(target (none|[lr] "
    + _V + r")\) \(count " + _V + r"\)\) \(tackle \(expires " + _V + r"\) \(count " + _V
    + r"\)\) \(collision (none|\(\w+\)(?: ?\(\w+\))*)\) \(foul \(charged " + _V
    + r"\) \(card (\w+)\)\)(?: \(focus_point " + _V + " " + _V + r"\))?\)"
)
_COLLISION_ATOM = re.compile(r"\((\w+)\)")


def parse_sense_body(text: str) -> m.SenseBody:
    g = _SENSE_BODY.fullmatch(text)
    if g is not None:
        try:
            (t, vq, vw, st, ef, cap, sa, sd, ha, kc, dc, tc, syc, tnc, cc, mc, cvc, cfc, amov,
             aexp, atd, ata, acnt, ftarget, _funum, fcnt, texp, tcnt, coll, foul, card, fpd,
             fpa) = g.groups()
            focus = None
            if ftarget != "none":
                side, un = ftarget.split()
                focus = (side, int(un))
            collisions = () if coll == "none" else tuple(_COLLISION_ATOM.findall(coll))
            sb = m.SenseBody(
                int(t), vq, vw, _F(st), _F(ef), _F(cap), _F(sa), _F(sd) * _D2R, _F(ha) * _D2R,
                int(kc), int(dc), int(tc), int(syc), int(tnc), int(cc), int(mc), int(cvc),
                int(cfc) if cfc is not None else 0, int(amov), int(aexp), _F(atd),
                _F(ata) * _D2R, int(acnt), focus, int(fcnt), int(texp), int(tcnt), collisions,
                int(foul), card, _F(fpd) if fpd is not None else 0.0,
                _F(fpa) * _D2R if fpa is not None else 0.0)
            if _finite_sb(sb):
                return sb
        except ValueError:
            pass
    return _parse_sense_body_tree(text)


def _finite_sb(sb: m.SenseBody) -> bool:
    s = (sb.stamina + sb.effort + sb.capacity + sb.speed_amount + sb.speed_dir + sb.head_angle
         + sb.arm_target_dist + sb.arm_target_dir + sb.focus_point_dist + sb.focus_point_dir)
    return s == s and s not in (math.inf, -math.inf)


_SB_REQUIRED = ("view_mode", "stamina", "speed", "head_angle", "kick", "dash", "turn", "say",
                "turn_neck", "catch", "move", "change_view")


def _parse_sense_body_tree(text: str) -> m.SenseBody:
    kind = "sense_body"
    tree = read(text, kind)
    if len(tree) < 2:
        raise ProtocolError("missing the time", kind=kind, position=len(text) - 1)
    time = _int(tree[1], kind, "time", text)
    groups: dict[str, list] = {}
    for g in tree[2:]:
        if not isinstance(g, list) or not g or isinstance(g[0], list) or isinstance(g[0], Quoted):
            raise ProtocolError(f"group {_show(g)[:60]} is not (name values...)", kind=kind,
                                position=_find(text, g))
        groups[g[0]] = g
    for name in _SB_REQUIRED:
        if name not in groups:
            raise ProtocolError(f"missing ({name} ...)", kind=kind)

    def one(name: str, conv, idx: int = 1, default=None):
        g = groups.get(name)
        if g is None:
            if default is None:
                raise ProtocolError(f"missing ({name} ...)", kind=kind)
            return default
        if len(g) <= idx:
            raise ProtocolError(f"({name} ...) has too few values", kind=kind,
                                position=_find(text, g))
        return conv(g[idx], kind, name, text)

    def sub(name: str) -> dict[str, list]:
        g = groups.get(name)
        out: dict[str, list] = {}
        if g is None:
            return out
        for s in g[1:]:
            if not isinstance(s, list) or not s or isinstance(s[0], list):
                raise ProtocolError(f"({name} ...) item {_show(s)} is not (name values...)",
                                    kind=kind, position=_find(text, g))
            out[s[0]] = s
        return out

    def subval(d: dict, group: str, name: str, conv, idx: int = 1, default=0):
        s = d.get(name)
        if s is None:
            return default
        if len(s) <= idx:
            raise ProtocolError(f"({group} ({name} ...)) has too few values", kind=kind,
                                position=_find(text, s))
        return conv(s[idx], kind, f"{group} {name}", text)

    vm = groups["view_mode"]
    _arity(vm, kind, 3, text)
    quality = _word(vm[1], kind, "view_mode quality", text)
    width = _word(vm[2], kind, "view_mode width", text)
    st = groups["stamina"]
    _arity(st, kind, (3, 4), text)
    sp = groups["speed"]
    _arity(sp, kind, 3, text)
    arm = sub("arm")
    focus = sub("focus")
    tackle = sub("tackle")
    foul = sub("foul")
    focus_target = None
    ft = focus.get("target")
    if ft is not None and not (len(ft) == 2 and ft[1] == "none"):
        if len(ft) != 3:
            raise ProtocolError(f"(focus (target ...)) is {_show(ft)}", kind=kind,
                                position=_find(text, ft))
        focus_target = (_word(ft[1], kind, "focus target side", text),
                        _int(ft[2], kind, "focus target unum", text))
    collisions: tuple[str, ...] = ()
    cg = groups.get("collision")
    if cg is not None and not (len(cg) == 2 and cg[1] == "none"):
        names = []
        for c in cg[1:]:
            if not isinstance(c, list) or len(c) != 1 or isinstance(c[0], list):
                raise ProtocolError(f"collision item {_show(c)} is not (ball)/(player)/(post)",
                                    kind=kind, position=_find(text, cg))
            names.append(str(c[0]))
        collisions = tuple(names)
    card = "none"
    cd = foul.get("card")
    if cd is not None:
        _arity(cd, kind, 2, text)
        card = _word(cd[1], kind, "foul card", text)
    fp = groups.get("focus_point")
    fpd = fpa = 0.0
    if fp is not None:
        _arity(fp, kind, 3, text)
        fpd = _num(fp[1], kind, "focus_point dist", text)
        fpa = _num(fp[2], kind, "focus_point dir", text) * _D2R
    return m.SenseBody(
        time=time, view_quality=quality, view_width=width,
        stamina=_num(st[1], kind, "stamina", text), effort=_num(st[2], kind, "effort", text),
        capacity=_num(st[3], kind, "capacity", text) if len(st) > 3 else 0.0,
        speed_amount=_num(sp[1], kind, "speed amount", text),
        speed_dir=_num(sp[2], kind, "speed dir", text) * _D2R,
        head_angle=one("head_angle", _num) * _D2R,
        kick_count=one("kick", _int), dash_count=one("dash", _int),
        turn_count=one("turn", _int), say_count=one("say", _int),
        turn_neck_count=one("turn_neck", _int), catch_count=one("catch", _int),
        move_count=one("move", _int), change_view_count=one("change_view", _int),
        change_focus_count=one("change_focus", _int, default=0),
        arm_movable=subval(arm, "arm", "movable", _int),
        arm_expires=subval(arm, "arm", "expires", _int),
        arm_target_dist=subval(arm, "arm", "target", _num, 1, 0.0),
        arm_target_dir=subval(arm, "arm", "target", _num, 2, 0.0) * _D2R,
        arm_count=subval(arm, "arm", "count", _int),
        focus_target=focus_target, focus_count=subval(focus, "focus", "count", _int),
        tackle_expires=subval(tackle, "tackle", "expires", _int),
        tackle_count=subval(tackle, "tackle", "count", _int),
        collisions=collisions, foul_charged=subval(foul, "foul", "charged", _int), card=card,
        focus_point_dist=fpd, focus_point_dir=fpa,
    )


