"""The world model's queries: self, opponents, teammates, the dribble's obstacle and inputs,
confidences."""
from __future__ import annotations

from agent.world.objects import CONF_DECAY, DribbleInputs, ObjectState, SelfState


class QueriesMixin:
    """``WorldModel``'s queries (its state: ``agent.world.model``)."""

    # ------------------------------------------------------------------ queries
    @property
    def self_state(self) -> SelfState:
        return self.me

    def confidence(self, obj: ObjectState | None) -> float:
        """obj.conf (0 for None)."""
        return 0.0 if obj is None else obj.conf

    def self_confidence(self) -> float:
        """CONF_DECAY ** cycles since the last localization (0 if never localized)."""
        if self.me.pos_time is None:
            return 0.0
        return CONF_DECAY ** max(0, self.time - self.me.pos_time)

    def opponents(self, min_conf: float = 0.0) -> list[ObjectState]:
        return [p for p in self.players if p.side == "their" and p.conf >= min_conf]

    def teammates(self, min_conf: float = 0.0) -> list[ObjectState]:
        return [p for p in self.players if p.side == "our" and p.conf >= min_conf]

    def obstacle(self, min_conf: float = 0.1) -> ObjectState | None:
        """The opponent nearest to the ball (the dribble's obstacle); players of unknown team
        only when no opponent is known. None without a ball or a candidate."""
        b = self.ball
        ref = (self.me.x, self.me.y) if b is None else (b.x, b.y)
        for cands in (self.opponents(min_conf),
                      [p for p in self.players if p.side is None and p.conf >= min_conf]):
            if cands:
                return min(cands, key=lambda p: (p.x - ref[0]) ** 2 + (p.y - ref[1]) ** 2)
        return None

    def dribble_inputs(self, min_conf: float = 0.1) -> DribbleInputs | None:
        """The dribble skill's inputs (None until we are localized and know the ball)."""
        b = self.ball
        if b is None or self.me.pos_time is None:
            return None
        me = self.me
        ob = self.obstacle(min_conf)
        return DribbleInputs(
            me.pos, me.vel, me.body, me.neck, me.stamina, b.pos, b.vel,
            None if ob is None else ob.pos, None if ob is None else ob.vel, self.player_type,
            self.time - me.pos_time, b.age(self.time), None if ob is None else ob.age(self.time),
            self.self_confidence(), b.conf, 0.0 if ob is None else ob.conf)
