"""``Stadium::collisions`` in play_on: overlapping ball-player and player-player pairs pushed
apart (``Stadium::calcCollisionPos``), the velocities of those that collided scaled
(``MPObject::updateCollisionVel``). The general loop for any number of players and the exact
shortcut for the ball and one player."""
from __future__ import annotations

import math

import numpy as np

from agent.physics.state import EPS, _uniform
from agent.xp import ARRAYS


def _collision_pos(ax, ay, bx, by, half, rng, xp=ARRAYS):
    """``Stadium::calcCollisionPos``: both objects moved apart from their midpoint to
    (size_a + size_b)/2 + EPS each (then grown by 0.01 % while still overlapping)
    (``xp``: `agent.xp` namespace of the arguments; ``rng`` with arrays only)."""
    mx = (ax + bx) / 2.0
    my = (ay + by) / 2.0
    max_, may = ax - mx, ay - my
    mbx, mby = bx - mx, by - my
    ra = xp.sqrt(max_ * max_ + may * may)
    rb = xp.sqrt(mbx * mbx + mby * mby)
    same = ((ax == bx) & (ay == by)) | ((ra < EPS) & (rb < EPS))
    length = half + EPS
    fa = length / xp.maximum(ra, EPS)
    fb = length / xp.maximum(rb, EPS)
    max_, may, mbx, mby = max_ * fa, may * fa, mbx * fb, mby * fb
    if xp.any(same):
        ang = (math.pi * (2.0 * _uniform(rng, same.shape) - 1.0) if rng is not None else 0.0)
        ca, sa = length * xp.cos(ang), length * xp.sin(ang)
        max_, may = xp.where(same, ca, max_), xp.where(same, sa, may)
        mbx, mby = xp.where(same, -ca, mbx), xp.where(same, -sa, mby)
    pax, pay, pbx, pby = mx + max_, my + may, mx + mbx, my + mby
    dist2 = (2.0 * half) ** 2
    for _ in range(10):
        close = (pax - pbx) ** 2 + (pay - pby) ** 2 < dist2
        if not xp.any(close):
            break
        ra = xp.sqrt(max_ * max_ + may * may)
        rb = xp.sqrt(mbx * mbx + mby * mby)
        fa = xp.where(close, ra * 1.0001 / xp.maximum(ra, EPS), 1.0)
        fb = xp.where(close, rb * 1.0001 / xp.maximum(rb, EPS), 1.0)
        max_, may, mbx, mby = max_ * fa, may * fa, mbx * fb, mby * fb
        pax, pay, pbx, pby = mx + max_, my + may, mx + mbx, my + mby
    return pax, pay, pbx, pby


def _collisions(xs, ys, vxs, vys, sizes, rng):
    """``Stadium::collisions`` in play_on for objects 0 (the ball) .. M-1 (players), all 1-D
    arrays of one length. Modifies the lists in place."""
    m = len(xs)
    pairs = [(0, j) for j in range(1, m)] + [(i, j) for i in range(1, m) for j in range(i + 1, m)]
    n = xs[0].shape[0]
    collided = [np.zeros(n, dtype=bool) for _ in range(m)]
    for _ in range(10):  # max_loop
        sx = [np.zeros(n) for _ in range(m)]
        sy = [np.zeros(n) for _ in range(m)]
        cnt = [np.zeros(n) for _ in range(m)]
        col_any = False
        for a, b in pairs:
            limit = sizes[a] + sizes[b]
            col = (xs[a] - xs[b]) ** 2 + (ys[a] - ys[b]) ** 2 < limit * limit
            if not np.count_nonzero(col):
                continue
            col_any = True
            pax, pay, pbx, pby = _collision_pos(xs[a], ys[a], xs[b], ys[b], 0.5 * limit, rng)
            for k, px, py in ((a, pax, pay), (b, pbx, pby)):
                sx[k] += np.where(col, px, 0.0)
                sy[k] += np.where(col, py, 0.0)
                cnt[k] += col
        if not col_any:
            break
        for k in range(m):
            hit = cnt[k] > 0
            c = np.where(hit, cnt[k], 1.0)
            xs[k] = np.where(hit, sx[k] / c, xs[k])
            ys[k] = np.where(hit, sy[k] / c, ys[k])
            collided[k] |= hit
    for k in range(m):
        f = np.where(collided[k], COLLISION_VEL, 1.0)  # MPObject::updateCollisionVel
        vxs[k] = vxs[k] * f
        vys[k] = vys[k] * f


def _resolve_collisions(bx, by, bvx, bvy, players_xy, sp, ptypes, shape, rng):
    """Find overlapping states cheaply, run the exact collision loop only on those."""
    def size(pt):
        return pt.player_size if isinstance(pt.player_size, float) else \
            np.broadcast_to(pt.player_size, shape)

    limit2 = [(size(pt) + sp.ball_size) ** 2 for pt in ptypes]
    hit = np.zeros(shape, dtype=bool)
    for (px, py, _, _), l2 in zip(players_xy, limit2):
        hit |= (bx - px) ** 2 + (by - py) ** 2 < l2
    for i in range(len(players_xy)):
        for j in range(i + 1, len(players_xy)):
            pi, pj = players_xy[i], players_xy[j]
            lim = size(ptypes[i]) + size(ptypes[j])
            hit |= (pi[0] - pj[0]) ** 2 + (pi[1] - pj[1]) ** 2 < lim * lim
    if not np.count_nonzero(hit):
        return bx, by, bvx, bvy, players_xy
    idx = np.flatnonzero(hit)

    def sub(a):
        return np.broadcast_to(a, shape).reshape(-1)[idx]

    xs = [sub(bx)] + [sub(p[0]) for p in players_xy]
    ys = [sub(by)] + [sub(p[1]) for p in players_xy]
    vxs = [sub(bvx)] + [sub(p[2]) for p in players_xy]
    vys = [sub(bvy)] + [sub(p[3]) for p in players_xy]
    sizes = [np.full(idx.shape, sp.ball_size)] + [sub(pt.player_size) for pt in ptypes]
    _collisions(xs, ys, vxs, vys, sizes, rng)

    def put(a, v):
        out = np.array(np.broadcast_to(a, shape), dtype=float)  # copy
        out.reshape(-1)[idx] = v
        return out

    bx, by, bvx, bvy = put(bx, xs[0]), put(by, ys[0]), put(bvx, vxs[0]), put(bvy, vys[0])
    players_xy = [(put(p[0], xs[k + 1]), put(p[1], ys[k + 1]), put(p[2], vxs[k + 1]),
                   put(p[3], vys[k + 1])) for k, p in enumerate(players_xy)]
    return bx, by, bvx, bvy, players_xy


def _collide_ball_player(bx, by, bvx, bvy, px, py, pvx, pvy, limit, xp=ARRAYS):
    """``_collisions`` for the two objects ball (0) and one player (1): the 8 values after it
    (``xp``: `agent.xp` namespace of the arguments); ``limit`` = ball_size + player_size. The
    same operations as the general loop for M = 2: every sum there has a single term, so the
    positions are simply replaced."""
    collided = False
    for _ in range(10):  # max_loop
        col = _overlap(bx, by, px, py, limit)
        if not xp.any(col):
            break
        pax, pay, pbx, pby = _collision_pos(bx, by, px, py, 0.5 * limit, None, xp)
        bx, by = xp.where(col, pax, bx), xp.where(col, pay, by)
        px, py = xp.where(col, pbx, px), xp.where(col, pby, py)
        collided = collided | col
    if xp.any(collided):  # MPObject::updateCollisionVel
        f = COLLISION_VEL
        bvx, bvy = xp.where(collided, bvx * f, bvx), xp.where(collided, bvy * f, bvy)
        pvx, pvy = xp.where(collided, pvx * f, pvx), xp.where(collided, pvy * f, pvy)
    return bx, by, bvx, bvy, px, py, pvx, pvy


#: ``MPObject::updateCollisionVel``: an object that collided in a cycle keeps this factor of
#: its velocity (every overlapping ball-player pair collides: with one player, exactly the
#: pair that overlaps after the moves, `_overlap`).
COLLISION_VEL = -0.1


def _overlap(bx, by, px, py, limit):
    """Whether ball and player overlap (``limit`` = ball_size + player_size): the collision
    test of ``Stadium::collisions``."""
    return (bx - px) ** 2 + (by - py) ** 2 < limit * limit


def _ball_player_collision(bx, by, bvx, bvy, px, py, pvx, pvy, limit, xp=ARRAYS):
    """``Stadium::collisions`` in play_on for the ball and one player after their ``_inc``:
    the 8 values (ball x, y, vx, vy, player x, y, vx, vy) with the overlapping elements
    resolved by ``_collide_ball_player``. ``limit`` = ball_size + player_size. Arrays
    (``xp`` = ARRAYS) must all have one shape and are modified in place (the collision is
    computed on the overlapping elements only)."""
    hit = _overlap(bx, by, px, py, limit)
    if not xp.any(hit):
        return bx, by, bvx, bvy, px, py, pvx, pvy
    values = (bx, by, bvx, bvy, px, py, pvx, pvy)
    if xp is not ARRAYS:
        return _collide_ball_player(*values, limit, xp)
    idx = np.flatnonzero(hit)
    arrays = [a.reshape(-1) for a in values]
    sub = _collide_ball_player(*(a[idx] for a in arrays), limit)
    for a, s in zip(arrays, sub):
        a[idx] = s
    return values
