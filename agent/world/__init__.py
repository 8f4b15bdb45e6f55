"""The player's world model: parameters, time, play mode, score, self, ball and players.

Feed it every parsed message (``WorldModel.update``) and tell it the commands sent
(``note_commands``); read ``self_state``, ``ball``, ``players``, ``obstacle()`` and
``dribble_inputs()``.

Frames and units (``agent`` conventions): our field frame, metres, m/cycle, radians. The server
reports landmarks under absolute names (``(f r t)`` is at (52.5, -34) for both teams), so the
localizer works in the absolute frame and a right-side player mirrors the result,
(x, y) -> (-x, -y) and directions + pi: inside the code every player attacks +x, and the
opponent goal is at +52.5 for both sides. ``(move x y)`` needs no mirroring (the server mirrors
the right side's moves itself, which is the same map).

Each cycle (synch mode): ``sense_body T`` advances the model from T-1 to T (objects by the
decay model, the own position by ``pos += vel / player_decay``, which is exact for the
server's ``pos += vel; vel *= decay``; an executed own kick or turn, seen from the sense_body
counters, is applied with ``agent.physics``), then ``see T`` (when due) re-localizes and
re-observes the ball and the players. Velocities of seen objects come from their distance and
direction changes plus our own velocity; confidence decays by ``CONF_DECAY`` per cycle unseen.

Modules, one job each (this package re-exports their public names):

- ``objects``: the state records ``SelfState``, ``ObjectState``, ``DribbleInputs`` and the
  confidence constants ``CONF_DECAY``, ``FORGET_CONFIDENCE``.
- ``messages``: message handlers for init, params, player types, score and the referee
  (``PLAY_MODES``); the parameter properties.
- ``update``: the time update (``_advance``) with the own-command model (the kicks, turns and
  moves executed, from the sense_body counters; ``note_commands``).
- ``see``: localization and seeing: ball and players from ``see`` (``MATCH_GATE``,
  ``MAX_FIX_CHI2``).
- ``queries``: ``obstacle()``, ``opponents()``, ``dribble_inputs()`` and the confidences.
- ``model``: ``WorldModel``, the state and the dispatch of messages to the handlers.
"""
from agent.world.messages import PLAY_MODES
from agent.world.model import WorldModel
from agent.world.objects import (CONF_DECAY, FORGET_CONFIDENCE, DribbleInputs, ObjectState,
                                 SelfState)
from agent.world.see import MATCH_GATE, MAX_FIX_CHI2

__all__ = ["CONF_DECAY", "FORGET_CONFIDENCE", "MATCH_GATE", "MAX_FIX_CHI2", "PLAY_MODES",
           "DribbleInputs", "ObjectState", "SelfState", "WorldModel"]
