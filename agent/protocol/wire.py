"""UDP framing for rcssserver, sans-I/O: datagram bytes <-> message text, commands -> datagrams.

Every datagram we send ends in exactly one NUL and is at most :data:`MAX_DATAGRAM_BYTES`
bytes including it (rcssserver 19.0.0 crashes on an 8192-byte datagram without a NUL).
Server datagrams end in a NUL (two replies, ``(ok team_names ...)`` and ``(ok recover)``, end in
a newline before it); :func:`decode_datagram` strips both.
"""
from __future__ import annotations

from typing import Iterable, Union

from agent.commands import Command

#: Largest datagram we send, NUL included.
MAX_DATAGRAM_BYTES = 8191

CommandLike = Union[Command, str]


def decode_datagram(data: bytes) -> str:
    """Server datagram -> message text: cut at the first NUL, decode UTF-8 (bad bytes become
    U+FFFD, as in the transcripts), strip surrounding white space."""
    text = data.split(b"\0", 1)[0].decode("utf-8", errors="replace")
    return text.strip()


def encode_datagram(text: str) -> bytes:
    """One command text (or several concatenated) -> NUL-terminated bytes.

    Raises ValueError if the text holds a NUL, is not ASCII, or the datagram would exceed
    MAX_DATAGRAM_BYTES."""
    if "\0" in text:
        raise ValueError("a command must not contain a NUL character")
    try:
        data = text.encode("ascii") + b"\0"
    except UnicodeEncodeError as e:
        raise ValueError(f"command {text[:40]!r} is not ASCII: {e}") from None
    if len(data) > MAX_DATAGRAM_BYTES:
        raise ValueError(f"datagram of {len(data)} bytes exceeds {MAX_DATAGRAM_BYTES}")
    return data


def _wire(cmd: CommandLike) -> str:
    return cmd if isinstance(cmd, str) else cmd.to_wire()


def encode_commands(commands: Iterable[CommandLike]) -> list[bytes]:
    """Commands -> as few NUL-terminated datagrams as fit in MAX_DATAGRAM_BYTES each, in order.

    ``(done)`` always travels in a datagram of its own (synch mode wants it last and alone).
    An empty iterable gives []. Raises ValueError for a command too long for any datagram."""
    out: list[bytes] = []
    buf = ""
    for cmd in commands:
        w = _wire(cmd)
        if w == "(done)":
            if buf:
                out.append(encode_datagram(buf))
                buf = ""
            out.append(encode_datagram(w))
            continue
        if len(buf) + len(w) + 1 > MAX_DATAGRAM_BYTES:
            if buf:
                out.append(encode_datagram(buf))
            buf = ""
        buf += w
    if buf:
        out.append(encode_datagram(buf))
    return out
