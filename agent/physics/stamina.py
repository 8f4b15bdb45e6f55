"""The end-of-cycle stamina model, ``Player::updateStamina`` (stamina, recovery, effort,
capacity)."""
from __future__ import annotations

from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.physics.state import PlayerState, _new_player
from agent.xp import ARRAYS


def update_stamina(player: PlayerState, sp: ServerParams = DEFAULT_SERVER_PARAMS,
                   ptype: PlayerType = DEFAULT_PLAYER_TYPE) -> PlayerState:
    """End-of-cycle stamina model, ``Player::updateStamina``: recovery -= recover_dec (>=
    recover_min) when stamina <= recover_dec_thr * stamina_max; effort -= effort_dec (>=
    effort_min of the type) when stamina <= effort_dec_thr * stamina_max; effort +=
    effort_inc (<= effort_max) when stamina >= effort_inc_thr * stamina_max; then stamina +=
    min(recovery * stamina_inc_max, stamina_max - stamina, capacity) and capacity -= that
    (capacity limits only when server stamina_capacity >= 0)."""
    st, rec, eff, cap = _update_stamina(player.stamina, player.recovery, player.effort,
                                        player.capacity, sp, ptype)
    return _new_player(player.pos, player.vel, player.body, st, eff, rec, cap)


def _update_stamina(st, rec, eff, cap, sp, ptype, xp=ARRAYS):
    """Core of ``update_stamina`` (``xp``: `agent.xp` namespace of the arguments)."""
    smax = sp.stamina_max
    low = st <= sp.recover_dec_thr * smax
    if xp.any(low):
        rec = xp.where(low & (rec > sp.recover_min), rec - sp.recover_dec, rec)
        rec = xp.where(low & (rec < sp.recover_min), sp.recover_min, rec)
    emin, emax = ptype.effort_min, ptype.effort_max
    low = st <= sp.effort_dec_thr * smax
    if xp.any(low):
        eff = xp.where(low & (eff > emin), eff - sp.effort_dec, eff)
        eff = xp.where(low & (eff < emin), emin, eff)
    high = (st >= sp.effort_inc_thr * smax) & (eff < emax)
    if xp.any(high):
        eff = xp.where(high, xp.minimum(eff + sp.effort_inc, emax), eff)
    inc = xp.minimum(rec * ptype.stamina_inc_max, smax - st)
    if sp.stamina_capacity >= 0.0:
        inc = xp.minimum(inc, cap)
    st = xp.minimum(st + inc, smax)
    if sp.stamina_capacity >= 0.0:
        cap = xp.maximum(cap - inc, 0.0)
    return st, rec, eff, cap
