"""A small, strict S-expression reader for rcssserver messages.

The server's messages are S-expressions of atoms (``see``, ``12.5``, ``-0``), double-quoted
strings (``"TeamA"``) and lists. :func:`read` turns one message into nested Python lists of
:class:`str` atoms; a quoted string becomes a :class:`Quoted` (a ``str`` subclass without the
quotes), so a team called ``goalie`` is never taken for the goalie marker.

The reader is one regular-expression scan (no per-character Python loop); nesting is tracked
with an explicit stack, so deeply nested input cannot exhaust the interpreter's recursion limit.
Every defect raises :class:`~agent.protocol.errors.ProtocolError` with the character position.
The typed message parsers use faster special-purpose expressions for the hot messages (``see``,
``sense_body``) and fall back to this reader for everything else and for precise error positions.
"""
from __future__ import annotations

import re
from typing import Union

from agent.protocol.errors import ProtocolError

#: Nesting deeper than this is not something the server sends (its deepest is 4).
MAX_DEPTH = 32


class Quoted(str):
    """An atom that was a double-quoted string on the wire (quotes removed)."""

    __slots__ = ()


SExp = Union[str, list]  # an atom (str or Quoted) or a list of SExp

_TOKEN = re.compile(r'(\()|(\))|"([^"]*)"|([^\s()"]+)|(\s+)|(")')


def read(text: str, kind: str | None = None) -> list:
    """Read one S-expression list from ``text`` (leading/trailing white space allowed).

    Returns the top-level list. ``kind`` names the message in error messages.
    Raises ProtocolError on unbalanced parentheses, an unterminated string, trailing data,
    nesting deeper than :data:`MAX_DEPTH`, or when the text is not a list.
    """
    stack: list[list] = []
    result: list | None = None
    for m in _TOKEN.finditer(text):
        op, cl, quoted, atom, _space, badquote = m.groups()
        if _space is not None:
            continue
        pos = m.start()
        if result is not None:
            raise ProtocolError("trailing data after the message", kind=kind, position=pos)
        if op is not None:
            if len(stack) >= MAX_DEPTH:
                raise ProtocolError(f"nesting deeper than {MAX_DEPTH}", kind=kind, position=pos)
            new: list = []
            if stack:
                stack[-1].append(new)
            stack.append(new)
        elif cl is not None:
            if not stack:
                raise ProtocolError("unbalanced ')'", kind=kind, position=pos)
            done = stack.pop()
            if not stack:
                result = done
        elif badquote is not None:
            raise ProtocolError("unterminated string", kind=kind, position=pos)
        else:
            if not stack:
                raise ProtocolError("an atom outside any list (a message starts with '(')",
                                    kind=kind, position=pos)
            stack[-1].append(Quoted(quoted) if quoted is not None else atom)
    if stack:
        raise ProtocolError("unbalanced '(' (message ends inside a list)", kind=kind,
                            position=len(text))
    if result is None:
        raise ProtocolError("empty message", kind=kind, position=0)
    return result


def first_error(text: str, kind: str | None = None) -> ProtocolError | None:
    """The ProtocolError :func:`read` would raise for ``text``, or None if it reads cleanly."""
    try:
        read(text, kind)
    except ProtocolError as e:
        return e
    return None


def to_number(atom: str) -> int | float:
    """An atom as int if it is an integer literal, else float. Raises ValueError otherwise."""
    try:
        return int(atom)
    except ValueError:
        return float(atom)
