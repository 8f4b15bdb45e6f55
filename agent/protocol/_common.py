"""Shared helpers of the message parsers: checked conversions of tree atoms, error positions."""
from __future__ import annotations

import math
import re

from agent.protocol.errors import ProtocolError
from agent.protocol.sexp import Quoted

#: Degrees (wire) -> radians (everywhere else).
D2R = math.pi / 180.0

def num(atom: object, kind: str, what: str, text: str) -> float:
    """float(atom), or ProtocolError naming ``what``."""
    if isinstance(atom, str) and not isinstance(atom, Quoted):
        try:
            v = float(atom)
        except ValueError:
            pass
        else:
            if v == v and v not in (math.inf, -math.inf):
                return v
    raise ProtocolError(f"{what}: expected a number, got {show(atom)}", kind=kind,
                        position=find(text, atom))


def integer(atom: object, kind: str, what: str, text: str) -> int:
    if isinstance(atom, str) and not isinstance(atom, Quoted):
        try:
            return int(atom)
        except ValueError:
            pass
    raise ProtocolError(f"{what}: expected an integer, got {show(atom)}", kind=kind,
                        position=find(text, atom))


def word(atom: object, kind: str, what: str, text: str) -> str:
    if isinstance(atom, str) and not isinstance(atom, Quoted):
        return atom
    raise ProtocolError(f"{what}: expected a word, got {show(atom)}", kind=kind,
                        position=find(text, atom))


def show(x: object) -> str:
    if isinstance(x, list):
        return "(" + " ".join(show(a) for a in x) + ")"
    if isinstance(x, Quoted):
        return f'"{x}"'
    return repr(x) if not isinstance(x, str) else f"'{x}'"


def unparse(x: object) -> str:
    if isinstance(x, list):
        return "(" + " ".join(unparse(a) for a in x) + ")"
    if isinstance(x, Quoted):
        return f'"{x}"'
    return str(x)


def find(text: str, atom: object) -> int | None:
    """Best-effort position of ``atom`` (an atom or a tree) in ``text``, for error messages:
    a whole-token match for an atom, the first occurrence of the unparsed text for a list."""
    if isinstance(atom, list):
        i = text.find(unparse(atom))
        return i if i >= 0 else None
    if isinstance(atom, Quoted):
        atom = f'"{atom}"'
    if not isinstance(atom, str) or not atom:
        return None
    mt = re.search(r"(?<![^\s(])" + re.escape(atom) + r"(?![^\s)])", text)
    return mt.start() if mt is not None else None


def arity(tree: list, kind: str, n: int | tuple[int, ...], text: str) -> None:
    ok = (len(tree) == n) if isinstance(n, int) else (len(tree) in n)
    if not ok:
        raise ProtocolError(f"expected {n} elements, got {len(tree)}: {show(tree)[:80]}",
                            kind=kind, position=find(text, tree[-1] if tree else None))


