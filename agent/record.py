"""A player's traffic with the server, recorded: one JSON line per datagram, ``{"in": TEXT}``
for each the server sent, ``{"out": TEXT}`` for each the player sent (its init, its commands,
``(done)``; not the bye), in the order they passed. `python -m agent --record
FILE` writes it; `offline.world_replay` feeds a recording to a world model again (the same
messages and commands, so two world models can be compared on exactly the same inputs)."""
from __future__ import annotations

import json
from pathlib import Path
from typing import IO, Iterator

from agent.protocol.wire import decode_datagram


def open_recording(path: str | Path) -> IO[str]:
    """A new recording file (line-buffered: a process that ends without closing it loses no
    line)."""
    return open(path, "w", encoding="utf-8", buffering=1)


def record_datagram(out: IO[str], direction: str, data: bytes) -> None:
    """Write one datagram (``direction`` "in" or "out") as a JSON line."""
    out.write(json.dumps({direction: decode_datagram(data)}) + "\n")


def read_recording(path: str | Path) -> Iterator[tuple[str, str]]:
    """(direction, text) of each datagram of a recording, in order. ``ValueError`` names
    the file and line of one that is not a recorded datagram."""
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                rec = json.loads(line)
                (direction, text), = rec.items()
                if direction not in ("in", "out") or not isinstance(text, str):
                    raise ValueError
            except ValueError:
                raise ValueError(f"{path}:{n}: not a recorded datagram (a JSON object "
                                 f'{{"in": text}} or {{"out": text}}): {line[:80]!r}') from None
            yield direction, text
