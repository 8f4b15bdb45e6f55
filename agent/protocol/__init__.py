"""rcssserver protocol 19, sans-I/O: text in -> typed messages out; commands in -> bytes out.

* :func:`parse` (one message's text -> a :class:`Message`), :class:`ProtocolError`.
* :func:`decode_datagram` / :func:`encode_datagram` / :func:`encode_commands`: the UDP
  framing (NUL terminator, at most :data:`MAX_DATAGRAM_BYTES`), no socket.
* :class:`PlayerSession`: the player's protocol state machine (init/reconnect/bye bytes,
  datagram -> messages, malformed input logged once per kind); :mod:`agent.connection` gives
  it a socket.

Angles in messages are radians (converted from the wire's degrees by the parser); params are
raw wire values. See :mod:`agent.protocol.messages` for every kind and its units.
"""
from agent.protocol.errors import ProtocolError
from agent.protocol.messages import (
    ChangePlayerType,
    CoachInit,
    ErrorReply,
    GlobalObject,
    Hear,
    Init,
    Message,
    OkReply,
    ParamValue,
    PlayerParam,
    PlayerType,
    Reconnect,
    Score,
    See,
    SeeGlobal,
    SeenBall,
    SeenClose,
    SeenLandmark,
    SeenLine,
    SeenPlayer,
    SenseBody,
    ServerParam,
    Think,
    Unknown,
    WarningReply,
)
from agent.protocol.fullstate import FullState, FullStateBall, FullStatePlayer
from agent.protocol.parser import MAX_MESSAGE_CHARS, parse, parse_look
from agent.protocol.session import ERROR_MEANINGS, PlayerSession, explain_error
from agent.protocol.wire import (
    MAX_DATAGRAM_BYTES,
    decode_datagram,
    encode_commands,
    encode_datagram,
)

__all__ = [
    "ERROR_MEANINGS", "PlayerSession", "explain_error", "MAX_DATAGRAM_BYTES",
    "MAX_MESSAGE_CHARS", "ChangePlayerType", "CoachInit", "ErrorReply", "FullState", "FullStateBall",
    "FullStatePlayer",
    "GlobalObject", "Hear", "Init", "Message", "OkReply", "ParamValue", "PlayerParam",
    "PlayerType", "ProtocolError", "Reconnect", "Score", "See", "SeeGlobal", "SeenBall",
    "SeenClose", "SeenLandmark", "SeenLine", "SeenPlayer", "SenseBody", "ServerParam", "Think",
    "Unknown", "WarningReply", "decode_datagram", "encode_commands", "encode_datagram", "parse",
    "parse_look",
]
