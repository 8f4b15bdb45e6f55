"""The one exception the protocol layer raises."""
from __future__ import annotations


class ProtocolError(ValueError):
    """A message from the server could not be parsed.

    Attributes: ``reason`` (what is wrong), ``kind`` (the message kind, e.g. ``"see"``, or None
    when not even that could be read) and ``position`` (character offset into the message text,
    or None). ``str(err)`` says all three.
    """

    def __init__(self, reason: str, kind: str | None = None, position: int | None = None):
        self.reason = reason
        self.kind = kind
        self.position = position
        where = f" at position {position}" if position is not None else ""
        what = f"({kind} ...) message" if kind else "message"
        super().__init__(f"malformed {what}{where}: {reason}")
