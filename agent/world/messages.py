"""The world model's message handlers for everything but sense_body and see: init and
reconnect, the server and player params and types, score, think and the referee's play modes;
the parameter properties."""
from __future__ import annotations

import re

from agent.params import DEFAULT_PLAYER_TYPE, PlayerType, ServerParams
from agent.protocol import messages as m

PLAY_MODES = frozenset((
    "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l",
    "kick_in_r", "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l",
    "goal_kick_r", "goal_l", "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l",
    "penalty_kick_r", "first_half_over", "pause", "human_judge", "foul_charge_l",
    "foul_charge_r", "foul_push_l", "foul_push_r", "foul_multiple_attack_l",
    "foul_multiple_attack_r", "foul_ballout_l", "foul_ballout_r", "back_pass_l", "back_pass_r",
    "free_kick_fault_l", "free_kick_fault_r", "catch_fault_l", "catch_fault_r",
    "indirect_free_kick_l", "indirect_free_kick_r", "penalty_setup_l", "penalty_setup_r",
    "penalty_ready_l", "penalty_ready_r", "penalty_taken_l", "penalty_taken_r",
    "penalty_miss_l", "penalty_miss_r", "penalty_score_l", "penalty_score_r",
    "illegal_defense_l", "illegal_defense_r"))
_GOAL = re.compile(r"goal_([lr])_(\d+)")


class MessagesMixin:
    """``WorldModel``'s parameters, play mode and score (its state: ``agent.world.model``)."""

    # ------------------------------------------------------------------ parameters
    @property
    def player_type(self) -> PlayerType:
        """Our heterogeneous type (type 0 until the params and a change say otherwise)."""
        return self.player_types.get(self.type_id, DEFAULT_PLAYER_TYPE)

    @property
    def ball_decay(self) -> float:
        return float(self.server_params.ball_decay)

    @property
    def player_decay(self) -> float:
        """Our type's player_decay."""
        return float(self.player_type.player_decay)
    def _on_init(self, msg: m.Init) -> None:
        self.side, self.unum, self.play_mode = msg.side, msg.unum, msg.play_mode

    def _on_reconnect(self, msg: m.Reconnect) -> None:
        self.side, self.play_mode = msg.side, msg.play_mode

    def _on_server_param(self, msg: m.ServerParam) -> None:
        self.server_param = dict(msg.params)
        self.server_params = ServerParams.from_dict(msg.params)
        q = msg.params.get("quantize_step_l")
        if isinstance(q, (int, float)) and q > 0:
            self._quantize_step_l = float(q)

    def _on_player_param(self, msg: m.PlayerParam) -> None:
        self.player_param = dict(msg.params)

    def _on_player_type(self, msg: m.PlayerType) -> None:
        self.player_types[msg.id] = PlayerType.from_dict(msg.params)

    def _on_change_player_type(self, msg: m.ChangePlayerType) -> None:
        if msg.type_id is None:
            return  # an opponent changed; its type is not told
        self.teammate_types[msg.unum] = msg.type_id
        if msg.unum == self.unum:
            self.type_id = msg.type_id

    def _on_score(self, msg: m.Score) -> None:
        self.score_ours, self.score_theirs = msg.ours, msg.theirs

    def _on_think(self, msg: m.Think) -> None:
        self.think_count += 1

    def _on_hear(self, msg: m.Hear) -> None:
        if msg.sender != "referee" or msg.message is None:
            return
        mode = msg.message
        g = _GOAL.fullmatch(mode)
        if g is not None:
            ours = g.group(1) == self.side
            if ours:
                self.score_ours = int(g.group(2))
            else:
                self.score_theirs = int(g.group(2))
            self.play_mode = f"goal_{g.group(1)}"
        elif mode in PLAY_MODES:
            self.play_mode = mode
        else:
            self.events.append((msg.time, mode))
            del self.events[:-50]

    def play_mode_side(self) -> str | None:
        """``"our"`` / ``"their"`` for a play mode that names a side (``free_kick_l`` ...),
        else None."""
        if self.play_mode[-2:] in ("_l", "_r") and self.side is not None:
            return "our" if self.play_mode[-1] == self.side else "their"
        return None
