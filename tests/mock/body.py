"""The v19 ``(sense_body ...)`` message (``BodySenderPlayerV18`` + ``SerializerPlayerStdv18``)."""
from __future__ import annotations

import math

from .state import Player
from .wire import normalize_angle, num, quantize, rad2deg, rad2ideg


def sense_body(p: Player, time: int) -> str:
    """``(sense_body T (view_mode ...) ... (focus_point D DIR))`` for player ``p`` at ``time``.

    Every field of protocol 19, in the server's order and number format: speed is the
    velocity's magnitude to 0.01 and its direction relative to the head, truncated to whole
    degrees; head_angle truncated; the arm target to 0.1 m and truncated degrees.
    """
    speed = quantize(math.hypot(p.vx, p.vy), 0.01)
    speed_dir = rad2ideg(normalize_angle(math.atan2(p.vy, p.vx) - p.body_c - p.neck_c))
    head = p.body_c + p.neck_c
    rel = p.arm.rel_dest(p.x, p.y, head)
    if rel is None:
        arm_dist, arm_head = 0.0, 0
    else:
        arm_dist = round(math.hypot(*rel) * 10.0) * 0.1
        arm_head = int(round(rad2deg(math.atan2(rel[1], rel[0])) * 10.0) * 0.1)
    if p.attention is None:
        focus = "none"
    else:
        focus = f"{p.attention[0]} {p.attention[1]}"
    collisions = "".join(name for flag, name in ((p.ball_collide, " (ball)"),
                                                 (p.player_collide, " (player)"),
                                                 (p.post_collide, " (post)")) if flag)
    return (
        f"(sense_body {time} (view_mode high {p.view_width})"
        f" (stamina {num(p.stamina)} {num(p.effort)} {num(p.capacity)})"
        f" (speed {num(speed)} {speed_dir}) (head_angle {rad2ideg(p.neck_c)})"
        f" (kick {p.kick_count}) (dash {p.dash_count}) (turn {p.turn_count})"
        f" (say {p.say_count}) (turn_neck {p.turn_neck_count}) (catch {p.catch_count})"
        f" (move {p.move_count}) (change_view {p.change_view_count})"
        f" (change_focus {p.change_focus_count})"
        f" (arm (movable {p.arm.cycles_till_movable()}) (expires {p.arm.cycles_till_expiry()})"
        f" (target {num(arm_dist)} {arm_head}) (count {p.arm.count}))"
        f" (focus (target {focus}) (count {p.attention_count}))"
        f" (tackle (expires {p.tackle_cycles}) (count {p.tackle_count}))"
        f" (collision{collisions or ' none'})"
        f" (foul (charged {p.foul_cycles}) (card {p.card}))"
        f" (focus_point {num(p.focus_dist)} {num(rad2deg(p.focus_dir))}))"
    )
