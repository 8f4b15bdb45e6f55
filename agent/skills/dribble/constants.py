"""What the dribble skill precomputes per player type (`_TypeConstants`): the candidate layout
and the look-ahead factors of the control and danger terms."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from agent.params import PlayerType, ServerParams
from agent.physics import KIND_DASH, KIND_KICK, KIND_NONE, KIND_TURN
from agent.skills.dribble.params import DribbleParams


@dataclass(frozen=True)
class _TypeConstants:
    """What `DribbleSkill` precomputes per player type: the candidate layout (C columns: one
    no-op, dashes, turns, kicks) and the look-ahead factors of the control and danger terms
    (Python floats: they multiply floats or arrays alike)."""

    kind: np.ndarray            # (C,) KIND_* per candidate column
    kinds: tuple                # the same as ints
    is_kick_col: np.ndarray     # (C, 1) bool
    ahead: np.ndarray           # (C,) a kick's cycles until the next touch, else 0
    ahead_list: tuple           # the same as ints
    scan_order: tuple           # the rows, the kicks longest first (decide's order among ties)
    n_candidates: int
    dashes: slice               # rows of the dashes, turns, kicks
    turns: slice
    kicks: slice
    n_max: int                  # the longest kick ahead (cycles)
    kick_ahead: tuple           # the kicks' cycles ahead, and the velocity needed per metre
    kick_scale: tuple           # to travel in that many cycles (and as an (N, 1, 1) array)
    kick_scale_col: np.ndarray
    max_acc: float
    ball_drift: tuple           # (K,) distance factors of a free ball, player, obstacle over
    player_drift: tuple         # the K cycles after the next one (0..K-1)
    obstacle_drift: tuple
    obstacle_reach: tuple       # (K,) the obstacle's reach then (m)
    tempo_max: float            # the largest reward of the control terms (w_tempo * K)
    half_length: float          # the field's half length and half width (m)
    half_width: float
    can_prune: bool             # every other weight non-negative: the lower bound is sound

    @classmethod
    def build(cls, prm: DribbleParams, sp: ServerParams, pt: PlayerType,
              reach) -> "_TypeConstants":
        """The constants for params ``prm``, server ``sp``, type ``pt``; ``reach`` is
        `DribbleSkill._reach`."""
        ns = np.asarray(prm.kick_ahead)
        per_n = 2 if prm.straight_kicks else 1
        n_dash, n_turn, n_kick = 4, 2, per_n * len(ns)
        kind = np.array([KIND_NONE] + [KIND_DASH] * n_dash + [KIND_TURN] * n_turn
                        + [KIND_KICK] * n_kick, dtype=np.int64)
        ahead = np.concatenate([np.zeros(1 + n_dash + n_turn, dtype=int), np.repeat(ns, per_n)])
        d = sp.ball_decay
        scale = (1.0 - d) / (1.0 - d ** ns)                                             # (N,)
        K = prm.control_cycles
        k = np.arange(K, dtype=float)                                  # cycles after next
        db, dp, do = sp.ball_decay, pt.player_decay, pt.player_decay
        fb, fp = (1 - db ** k) / (1 - db), (1 - dp ** k) / (1 - dp)
        fo = (1 - do ** (k + 1.0)) / (1 - do)
        o_reach = prm.obstacle_reach + reach(pt, pt.effort_max, K)[1:]
        return cls(
            kind=kind, kinds=tuple(int(v) for v in kind), is_kick_col=(kind == KIND_KICK)[:, None],
            ahead=ahead, ahead_list=tuple(int(n) for n in ahead),
            scan_order=tuple(sorted(range(len(kind)), key=lambda j: -ahead[j])),
            n_candidates=len(kind), dashes=slice(1, 1 + n_dash),
            turns=slice(1 + n_dash, 1 + n_dash + n_turn),
            kicks=slice(1 + n_dash + n_turn, len(kind)),
            n_max=int(ns.max()), kick_ahead=tuple(int(v) for v in ns),
            kick_scale=tuple(scale.tolist()), kick_scale_col=scale[:, None, None],
            max_acc=min(100.0 * pt.dash_power_rate * pt.effort_max, sp.player_accel_max),
            ball_drift=tuple(fb.tolist()), player_drift=tuple(fp.tolist()),
            obstacle_drift=tuple(fo.tolist()), obstacle_reach=tuple(o_reach.tolist()),
            tempo_max=prm.w_tempo * K,
            half_length=sp.pitch_half_length, half_width=sp.pitch_half_width,
            can_prune=min(prm.w_ball, prm.w_tempo, prm.w_chase, prm.w_danger,
                          prm.lost_cost) >= 0.0)
