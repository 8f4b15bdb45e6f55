"""Hold kicks (librcsc ``Body_HoldBall``) for the duel executor: a kick that leaves the ball
within the dribbler's own kickable area next cycle, out of the defender's next-cycle reach, the
one farthest from it. Field frame, metres, radians."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from agent.skills.duel.courses import _wrap

if TYPE_CHECKING:
    from agent.skills.duel.reach import _Defender


class _Holds:
    """`DuelPlanner`'s hold methods (mixed in; they use its tables and `_DefenderReach`)."""

    def _kicks_to(self, tx, ty, nx, ny, bx, by, bvx, bvy, rate) -> tuple:
        """Kicks that put the ball on (tx, ty) (B, H) next cycle, the dribbler next at (nx, ny)
        (B, 1): ball acceleration (x, y), power and whether each can be played (within the
        power and acceleration limits, its straight way off the dribbler's next position, the
        target inside the field less 0.5 m), (B, H) each."""
        sp, pt = self.sp, self.pt
        ax_, ay_ = (tx - bx) - bvx, (ty - by) - bvy                 # there in one cycle
        acc = np.sqrt(ax_ * ax_ + ay_ * ay_)
        power = acc / np.maximum(rate, 1e-9)
        ok = (power <= sp.maxpower) & (acc <= sp.ball_accel_max)
        sx, sy = tx - bx, ty - by
        u = np.clip(((nx - bx) * sx + (ny - by) * sy) / np.maximum(sx * sx + sy * sy, 1e-12),
                    0.0, 1.0)
        cx, cy = bx + u * sx - nx, by + u * sy - ny
        ok &= cx * cx + cy * cy >= (pt.player_size + sp.ball_size + 0.05) ** 2
        ok &= (np.abs(tx) <= sp.pitch_half_length - 0.5) & (np.abs(ty) <= sp.pitch_half_width - 0.5)
        return ax_, ay_, power, ok

    def _hold(self, x, y, vx, vy, body, bx, by, bvx, bvy, rate, defender: "_Defender"):
        """Hold kicks, (B, 1) arrays in (``defender`` of the same B states): power,
        direction (relative to the body), whether one exists that the defender cannot reach
        next cycle, and its slack, each (B,)."""
        prm = self.params
        nx, ny = x + vx, y + vy                                     # the next position
        phi = self.hold_dirs[None, :]                               # (1, H) field angles
        tx, ty = nx + prm.hold_distance * np.cos(phi), ny + prm.hold_distance * np.sin(phi)
        ax_, ay_, power, ok = self._kicks_to(tx, ty, nx, ny, bx, by, bvx, bvy, rate)
        d = self._at(defender, 1, 2)
        d1 = self._cycles(tx, ty, d)                                # (B, H)
        ix, iy = d[0], d[1]
        room = np.sqrt((tx - ix) ** 2 + (ty - iy) ** 2)
        score = np.where(ok, room, -np.inf)
        best = score.argmax(axis=1)
        rows = np.arange(len(best))
        h_ok = ok[rows, best] & (d1[rows, best] >= 1 + prm.min_margin)
        h_dir = _wrap(np.arctan2(ay_[rows, best], ax_[rows, best]) - body[:, 0])
        return power[rows, best], h_dir, h_ok, d1[rows, best] - 1
