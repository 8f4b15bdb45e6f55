"""A minimal S-expression reader for the mock and its tests (not the client's parser).

``parse("(see 3 ((f c) 9.6 20))")`` -> ``["see", "3", [["f", "c"], "9.6", "20"]]``: atoms
stay strings; a quoted string keeps its quotes.
"""
from __future__ import annotations

import re

_TOKEN = re.compile(r'\s*(?:(\()|(\))|("[^"]*")|([^\s()"]+))')


def parse(text: str) -> list:
    """Parse one S-expression; ``ValueError`` on unbalanced or trailing text."""
    stack: list[list] = []
    result: list | None = None
    pos = 0
    text = text.rstrip("\x00").strip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ValueError(f"unexpected text at {pos}: {text[pos:pos + 20]!r}")
        pos = m.end()
        lp, rp, quoted, atom = m.groups()
        if lp:
            stack.append([])
        elif rp:
            if not stack:
                raise ValueError(f"unbalanced ')' at {pos}")
            done = stack.pop()
            if stack:
                stack[-1].append(done)
            else:
                if result is not None:
                    raise ValueError("more than one expression")
                result = done
        else:
            if not stack:
                raise ValueError(f"atom outside a list at {pos}")
            stack[-1].append(quoted if quoted is not None else atom)
    if stack or result is None:
        raise ValueError("unbalanced '('")
    return result
