"""The world model from ``fullstate``: the server's exact state of every object, sent to a
player when rcssserver runs with ``server::fullstate_l`` (or ``_r`` for the right side) on.

As librcsc's ``use_fullstate`` (on by default there too), a fullstate that arrives replaces
the estimates of our player, the ball and every other player with the exact values, and the
``see`` of the same cycle then changes nothing of them (its time is still noted). A server that
sends no fullstate leaves the model to its own vision; ``WorldModel(use_fullstate=False)``
ignores the fullstate. In synch mode the fullstate arrives after ``sense_body`` and before
``(think)``; a player that acts on ``sense_body`` (plain mode) decides on the previous cycle's.

Frames: the fullstate is in the server's absolute frame for both sides; a right-side player
mirrors it into our frame, (x, y) -> (-x, -y), (vx, vy) -> (-vx, -vy), directions + pi.
"""
from __future__ import annotations

import math

from agent.localize import wrap
from agent.protocol.fullstate import FullState, FullStatePlayer
from agent.world.ball_filter import BallCovariance
from agent.world.objects import ObjectState

#: the variance (per axis, m^2 and (m/cycle)^2) of a fullstate's ball: its rounding
EXACT_VAR = 1e-8


class FullstateMixin:
    """``WorldModel``'s fullstate handler (its state: ``agent.world.model``)."""

    def _on_fullstate(self, fs: FullState) -> None:
        if not self.use_fullstate or self.side is None or self.unum is None:
            return
        if fs.time > self.time:          # no sense_body of this cycle came first
            self._advance(fs.time, None)
        t = fs.time
        self.fullstate_time = t
        mirror = self.side == "r"
        me = self.me
        mine = fs.player(self.side, self.unum)
        if mine is not None:
            me.x, me.y, me.vx, me.vy = _our_frame(mine.x, mine.y, mine.vx, mine.vy, mirror)
            me.body = _our_dir(mine.body, mirror)
            me.neck = mine.neck
            me.stamina, me.effort, me.capacity = mine.stamina, mine.effort, mine.capacity
            me.pos_time, me.pos_err, me.face_err = t, 0.0, 0.0
        if fs.ball is not None:
            b = fs.ball
            x, y, vx, vy = _our_frame(b.x, b.y, b.vx, b.vy, mirror)
            self.ball = ObjectState(x, y, vx, vy, t, t, 1.0, math.hypot(x - me.x, y - me.y))
            self._ball_seen_at = (t, x, y)
            self.ball_cov = BallCovariance.seen(EXACT_VAR, EXACT_VAR)
        known = {(p.side, p.unum): p for p in self.players}
        self.players = [self._fullstate_player(p, t, mirror, known)
                        for p in fs.players if not (p.side == self.side and p.unum == self.unum)]

    def _fullstate_player(self, p: FullStatePlayer, t: int, mirror: bool,
                          known: dict) -> ObjectState:
        side = "our" if p.side == self.side else "their"
        x, y, vx, vy = _our_frame(p.x, p.y, p.vx, p.vy, mirror)
        me = self.me
        est = ObjectState(x, y, vx, vy, t, t, 1.0, math.hypot(x - me.x, y - me.y), side, p.unum,
                          p.goalie, _our_dir(p.body, mirror), kicked=p.state == "k")
        old = known.get((side, p.unum))
        if old is not None:             # its tackle goes on from the fullstate before
            est.tackling, est.tackle_since = old.tackling, old.tackle_since
        est.observe_tackle(p.tackling, t, self.server_params.tackle_cycles)
        return est


def _our_dir(direction: float, mirror: bool) -> float:
    return wrap(direction + (math.pi if mirror else 0.0))


def _our_frame(x: float, y: float, vx: float, vy: float,
               mirror: bool) -> tuple[float, float, float, float]:
    return (-x, -y, -vx, -vy) if mirror else (x, y, vx, vy)
