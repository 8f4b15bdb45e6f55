"""How often each opponent tackles where it could: `TackleRates`, learned from what we see.

The duel executor's tackle counter (`agent.skills.duel.counter`) kicks in the cycle the
defender tackles, for both outcomes at once; it bets on that tackle. The reference chaser
tackles wherever its tackle succeeds with p >= 0.5; HELIOS base's player mostly does not (on
real recordings, with the ball at our dribbler's feet and its tackle at p >= 0.5: the chaser
in 193 of 193 such cycles, HELIOS base in 15 of 214, 2-4 m starts), and our own player only
at p >= 0.9. A counter kick that waits for a tackle which does not come sends the ball away
for nothing (against HELIOS base, 2-4 m in front of it, 30 of the 40 balls our dribbler
kicked out of the field were counter kicks).

`TackleRates.observe(world)`, once a cycle, counts an *opportunity* of the opponent nearest
the ball (`WorldModel.obstacle`) in a cycle where we have the ball within our kickable area,
the opponent is seen this cycle in the view cone (its body known), not frozen by a tackle,
without the ball in its own kickable area, and its tackle would succeed with p >= 0.5 (from
our estimates); the next cycle's sighting in the view cone says whether it tackled (its
tackle marker, `ObjectState.tackle_since`); without one the opportunity is dropped.
`rate(unum, p)` is the chance it tackles at success probability p: per uniform number and
per bin of p (0.5-0.6, ..., 0.9-1.0), (tackles + PRIOR) / (opportunities + PRIOR), so an
opponent not yet watched is taken to tackle (the chaser's rule, what the counter assumed
before). The rates persist for the player's life (a game, or a session of trials).

A tackle also shows as its push: the ball seen the next cycle off its prediction (our own
kick applied) by at least `PUSH_MIN`, or missing from where every see would show it
(`WorldModel.ball_push`). A foul that touches shows no other way: it leaves the fouler free
(no tackle marker: ``Player::tackle`` sets tackle_cycles 0 after a successful foul), and
HELIOS base fouls (on a recording of 200 duels 2-4 m from it, 100 of its 110 pushes of the
ball had no tackle marker). So an opportunity is resolved by the opponent's sighting in the
view cone or by a push, and a push counts as a tackle. Each push seen with its step also
says where the opponent's tackles send the ball: the step's direction against the two push
models of `agent.skills.duel.tackle_push` on the opportunity's estimates, the nearer one
scoring if within `PUSH_FIT` of it; `push_model(unum)` is the model of more such fits (the
chaser's on a tie, and before any push).
"""
from __future__ import annotations

import bisect
import math
from typing import TYPE_CHECKING

import numpy as np

from agent import physics
from agent.skills.duel.tackle_push import (PUSH_MODELS, PUSH_OUT_OF_REACH, PUSH_TOWARDS_GOAL,
                                           tackle_push)

if TYPE_CHECKING:
    from agent.world.model import WorldModel
    from agent.world.objects import ObjectState

#: lower edges of the p bins (the last bin runs to 1)
P_BINS = (0.5, 0.6, 0.7, 0.8, 0.9)
#: pseudo-opportunities per bin, all tackled: the rate before any observation is 1
PRIOR = 2.0
#: m: the ball this far off its prediction one cycle after the opportunity was pushed
PUSH_MIN = 0.5
#: rad: the push model nearer a push's direction fits it if within this
PUSH_FIT = math.radians(30.0)


def _bin(p: float) -> int | None:
    """The bin of success probability p (None below the first edge)."""
    k = bisect.bisect_right(P_BINS, p) - 1
    return k if k >= 0 else None


class TackleRates:
    """Per opponent (uniform number) and p bin: tackle opportunities and tackles seen."""

    def __init__(self) -> None:
        self._seen: dict[tuple[int, int], list[int]] = {}    # (unum, bin) -> [chances, tackles]
        self._pending: tuple | None = None    # (unum, bin, cycle, the estimates then)
        self._fits: dict[int, list[int]] = {}     # unum -> fits per push model

    def push_model(self, unum: int | None) -> int:
        """Where opponent ``unum``'s tackles send the ball (`PUSH_MODELS`): the model that
        fitted more of its pushes, `PUSH_TOWARDS_GOAL` on a tie."""
        fits = self._fits.get(unum) if unum is not None else None
        if fits is None or fits[PUSH_OUT_OF_REACH] <= fits[PUSH_TOWARDS_GOAL]:
            return PUSH_TOWARDS_GOAL
        return PUSH_OUT_OF_REACH

    def fits(self, unum: int) -> list[int]:
        """How many of ``unum``'s pushes each model of `PUSH_MODELS` fitted."""
        return list(self._fits.get(unum, [0] * len(PUSH_MODELS)))

    def rate(self, unum: int | None, p: float) -> float:
        """The chance (0-1) that opponent ``unum`` tackles where its tackle succeeds with
        probability ``p``; 1 below p = 0.5's bin is not asked (the counter needs p >= 0.5) and
        an unknown unum gets the prior, 1."""
        k = _bin(p)
        if unum is None or k is None:
            return 1.0
        n, t = self._seen.get((unum, k), (0, 0))
        return (t + PRIOR) / (n + PRIOR)

    def counts(self, unum: int) -> list[tuple[int, int]]:
        """(opportunities, tackles) of ``unum`` per bin of `P_BINS`."""
        return [tuple(self._seen.get((unum, k), (0, 0))) for k in range(len(P_BINS))]

    @staticmethod
    def tackle_p(world: "WorldModel", ob: "ObjectState") -> float:
        """The success probability of ``ob``'s tackle on the ball as we estimate it (an
        unseen body taken as facing the ball, as the duel executor takes it)."""
        bx, by = world.ball.x, world.ball.y
        body = math.atan2(by - ob.y, bx - ob.x) if ob.body is None else ob.body
        return physics.tackle_probability_from(ob.x, ob.y, body, bx, by, world.server_params)

    def observe(self, world: "WorldModel") -> None:
        """This cycle's part: the last cycle's opportunity resolved by this cycle's sighting,
        and this cycle's opportunity, if any, kept for the next."""
        now = world.time
        if self._pending is not None:
            unum, k, cycle, then = self._pending
            self._pending = None
            ob = _opponent(world, unum)
            push = world.ball_push if world.ball_push is not None and \
                world.ball_push[0] == now else None
            pushed = push is not None and not (math.hypot(push[1], push[2]) < PUSH_MIN)
            marked = ob is not None and ob.marked_time == now
            if cycle == now - 1 and (marked or pushed):
                counts = self._seen.setdefault((unum, k), [0, 0])
                counts[0] += 1
                counts[1] += int(pushed or (marked and ob.tackle_since == now - 1))
                if pushed and math.isfinite(push[1]):
                    self._fit(unum, then, push[1], push[2], world)
        ob = world.obstacle(min_conf=0.1)
        ball = world.ball
        if ob is None or ob.unum is None or ball is None or ob.marked_time != now:
            return
        sp, pt = world.server_params, world.player_type
        area = pt.kickable_area(sp)
        if math.hypot(ball.x - world.me.x, ball.y - world.me.y) > area:
            return
        if ob.frozen(now, sp.tackle_cycles) > 0 or math.hypot(ball.x - ob.x, ball.y - ob.y) <= area:
            return
        k = _bin(self.tackle_p(world, ob)) if ob.body is not None else None
        if k is not None:
            me = world.me
            self._pending = (ob.unum, k, now, (ob.x, ob.y, ob.body, ball.x, ball.y, ball.vx,
                                               ball.vy, me.x, me.y, me.vx, me.vy))

    def _fit(self, unum: int, then: tuple, dx: float, dy: float, world: "WorldModel") -> None:
        """Score the push models on a push of step (dx, dy) m after the estimates ``then``."""
        rows = [np.full(len(PUSH_MODELS), v, float) for v in then]   # one row per model
        px, py = tackle_push(np.array(PUSH_MODELS), *rows, world.server_params,
                             world.player_type, world.player_type)
        seen = math.atan2(dy, dx)
        off = [abs(math.remainder(math.atan2(py[m], px[m]) - seen, math.tau)) for m in PUSH_MODELS]
        best = min(PUSH_MODELS, key=lambda m: off[m])
        if off[best] <= PUSH_FIT:
            self._fits.setdefault(unum, [0] * len(PUSH_MODELS))[best] += 1


def _opponent(world: "WorldModel", unum: int) -> "ObjectState | None":
    return next((p for p in world.opponents(0.0) if p.unum == unum), None)
