"""The player's side of the rcssserver protocol as a sans-I/O state machine.

:class:`PlayerSession` knows what to send (init, reconnect, commands, done, bye, all as
NUL-terminated bytes) and turns received datagrams into typed messages; it owns no socket.
:class:`agent.connection.PlayerConnection` drives it over UDP; tests drive it with bytes.
"""
from __future__ import annotations

import logging
import re
from collections import Counter
from typing import Iterable

from agent.protocol import messages as m
from agent.protocol.errors import ProtocolError
from agent.protocol.parser import parse
from agent.protocol.wire import CommandLike, decode_datagram, encode_commands, encode_datagram

#: rcssserver reads the team name with ``%15[+-_a-zA-Z0-9]``; we accept the safe subset.
TEAM_NAME = re.compile(r"[A-Za-z0-9_-]{1,15}")

#: What the server's ``(error ...)`` replies mean (rcssserver 19 ``src/stadium.cpp``,
#: ``src/player.cpp``; ``rcss-transcripts/extra/connection_errors.txt``).
ERROR_MEANINGS: dict[str, str] = {
    "no_more_team_or_player_or_goalie": "the team is full or already has a goalie",
    "no_more_player_or_goalie_or_illegal_client_version":
        "the team is full, already has a goalie, or the protocol version is not supported",
    "no_more_team": "two other teams are already connected",
    "illegal_teamname": "the team name is empty or has illegal characters",
    "illegal_teamname_or_too_long_teamname": "the team name is too long or has illegal characters",
    "illegal_client_version": "the protocol version is not supported",
    "goalie_already_exists": "the team already has a goalie",
    "conflict_with_fixed_teamname": "the server fixes another team name for this side",
    "unknown_command": "the server did not understand the message (e.g. not an init on the init "
                       "port)",
    "no_such_team_or_player": "reconnect: there is no such team or player",
    "cannot_reconnect_while_playon": "reconnect is refused during play_on",
    "reconnect": "reconnect refused",
    "illegal_command_form": "a command sent was malformed",
    "only_init_allowed_on_init_port": "a command was sent to the init port instead of the "
                                      "player's own port",
    "red_carded_player": "the player has a red card",
    "connection_failed": "the server could not set up the connection",
    "socket_open_failed": "the server could not open a socket for the client",
}

def explain_error(reason: str) -> str:
    """A human sentence for an ``(error REASON)`` reply."""
    return ERROR_MEANINGS.get(reason, "unknown error")


class PlayerSession:
    """Protocol state of one player: ``"new"`` -> ``"connected"`` (after ``(init ...)``) ->
    ``"closed"`` (after bye).

    ``team`` must be 1-15 characters of ``[A-Za-z0-9_-]``; ``goalie`` asks for the goalie;
    ``reconnect_unum`` sends ``(reconnect TEAM UNUM)`` instead of an init.
    Malformed datagrams are logged once per message kind (counted in ``malformed``) and
    skipped; :meth:`receive` never raises for server input.
    """

    def __init__(self, team: str, *, version: int = 19, goalie: bool = False,
                 reconnect_unum: int | None = None, logger: logging.Logger | None = None):
        if not isinstance(team, str) or not TEAM_NAME.fullmatch(team):
            raise ValueError(f"team name {team!r}: 1-15 characters of A-Z a-z 0-9 _ - needed")
        if reconnect_unum is not None and not 1 <= int(reconnect_unum) <= 11:
            raise ValueError(f"reconnect unum must be 1..11, got {reconnect_unum}")
        self.team = team
        self.version = version
        self.goalie = goalie
        self.reconnect_unum = reconnect_unum
        self.log = logger or logging.getLogger("agent.connection")
        self.state = "new"
        self.init: m.Init | None = None
        self.side: str | None = None
        self.unum: int | None = reconnect_unum
        self.play_mode: str | None = None
        self.malformed: Counter[str] = Counter()
        self.errors: Counter[str] = Counter()

    # ------------------------------------------------------------------ outgoing
    def init_datagram(self) -> bytes:
        """``(init TEAM (version 19) [(goalie)])`` or ``(reconnect TEAM UNUM)``, NUL-terminated."""
        if self.reconnect_unum is not None:
            return encode_datagram(f"(reconnect {self.team} {int(self.reconnect_unum)})")
        goalie = " (goalie)" if self.goalie else ""
        return encode_datagram(f"(init {self.team} (version {self.version}){goalie})")

    def command_datagrams(self, commands: Iterable[CommandLike]) -> list[bytes]:
        """Commands -> NUL-terminated datagrams (see :func:`agent.protocol.encode_commands`)."""
        if self.state == "closed":
            raise RuntimeError("the session is closed")
        return encode_commands(commands)

    def done_datagram(self) -> bytes:
        """``(done)``: ends the cycle's commands in synch mode."""
        return encode_datagram("(done)")

    def bye_datagram(self) -> bytes:
        """``(bye)``; the session is closed afterwards."""
        self.state = "closed"
        return encode_datagram("(bye)")

    # ------------------------------------------------------------------ incoming
    def receive(self, data: bytes) -> list[m.Message]:
        """One datagram -> its message (a list of 0 or 1 messages). Malformed input is logged
        (once per kind) and dropped; ``(init ...)`` / ``(reconnect ...)`` connect the session;
        ``(error ...)`` is logged with its meaning and passed on."""
        text = decode_datagram(data)
        try:
            msg = parse(text)
        except ProtocolError as e:
            key = e.kind or "?"
            self.malformed[key] += 1
            if self.malformed[key] == 1:
                self.log.warning("skipping malformed server message (first of kind %r; later "
                                 "ones are counted silently): %s | %.120s", key, e, text)
            return []
        if isinstance(msg, m.Init):
            self.init = msg
            self.side, self.unum, self.play_mode = msg.side, msg.unum, msg.play_mode
            self.state = "connected"
            self.log.info("connected as %s %d on side %s, play mode %s", self.team, msg.unum,
                          msg.side, msg.play_mode)
        elif isinstance(msg, m.Reconnect):
            self.side, self.play_mode = msg.side, msg.play_mode
            self.state = "connected"
            self.log.info("reconnected as %s %s on side %s, play mode %s", self.team,
                          self.unum, msg.side, msg.play_mode)
        elif isinstance(msg, m.ErrorReply):
            self.errors[msg.reason] += 1
            n = self.errors[msg.reason]
            level = logging.WARNING if n == 1 else logging.DEBUG
            self.log.log(level, "server error reply (error %s) #%d: %s", msg.reason, n,
                         explain_error(msg.reason))
        elif isinstance(msg, m.WarningReply):
            self.log.warning("server warning (warning %s)", msg.reason)
        return [msg]
