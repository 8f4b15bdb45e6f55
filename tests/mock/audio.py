"""What players and the trainer hear: the referee's play mode calls, ``(say)`` carried to the
players within ``AUDIO_CUT_DIST`` and their ``(hear ...)`` messages under the hear capacity
(mixed into ``MockServer``)."""
from __future__ import annotations

import math

from . import see as see_mod
from .session import _PlayerClient
from .state import Player
from .wire import normalize_angle, rad2ideg

SAY_MSG_SIZE = 10
AUDIO_CUT_DIST = 50.0


class Audio:
    """The audio part of ``MockServer``: uses its ``world``, ``_players``, ``_trainer`` and
    ``vision_rng``."""

    def _announce_play_mode(self, mode: str) -> None:
        t = self.world.time
        for c in self._players:
            c.send(f"(hear {t} referee {mode})")
        if self._trainer is not None and self._trainer.ear:
            self._trainer.send(f"(hear referee {t} {mode})")

    def _say(self, speaker: Player, msg: str) -> None:
        if len(msg) > SAY_MSG_SIZE:
            return
        speaker.say_count += 1
        for c in self._players:
            q = c.player
            if q is speaker:
                c.audio_self.append(msg)
            elif math.hypot(q.x - speaker.x, q.y - speaker.y) <= AUDIO_CUT_DIST:
                part, comp = c.ear[speaker.side]
                if part or comp:
                    c.audio_players.append((speaker, msg))
        t = self._trainer
        if t is not None and t.ear:
            t.send(f"(hear {self.world.time} {see_mod.player_name(speaker, speaker, 0)}"
                   f" \"{msg}\")")

    def _deliver_audio(self, c: _PlayerClient) -> None:
        t = self.world.time
        for msg in c.audio_coach:
            c.send(f"(hear {t} coach \"{msg}\")")
        for msg in c.audio_self:
            c.send(f"(hear {t} self \"{msg}\")")
        c.audio_coach.clear()
        c.audio_self.clear()
        me = c.player
        msgs = c.audio_players
        c.audio_players = []
        while msgs:
            speaker, msg = msgs.pop(self.vision_rng.randrange(len(msgs)) if len(msgs) > 1 else 0)
            key = "our" if speaker.side == me.side else "opp"
            part, comp = c.ear[speaker.side]
            if c.hear_cap[key] >= 1:
                if comp:
                    d = rad2ideg(normalize_angle(
                        math.atan2(speaker.y - me.y, speaker.x - me.x) - me.body_c))
                    if key == "our":
                        c.send(f"(hear {t} {d} our {speaker.unum} \"{msg}\")")
                    else:
                        c.send(f"(hear {t} {d} opp \"{msg}\")")
                    c.hear_cap[key] -= 1
            elif part:
                c.send(f"(hear {t} our {speaker.unum})" if key == "our" else f"(hear {t} opp)")
