"""A trainer (offline coach) client: places the ball and players, changes the play mode and
watches the exact state; the same code drives the mock's trainer port and a real rcssserver's
(``server::coach=true``). Used by the scenario tests and `offline.evaluate --real-server`.

Synch mode: once its eye is on, the trainer gets ``(think)`` every cycle and must answer
``(done)``; `Trainer.step` does that and returns the cycle's ``see_global`` (exact state).
"""
from __future__ import annotations

import socket
import time

from agent.protocol import SeeGlobal, parse


class Trainer:
    """One trainer connection on 127.0.0.1:port."""

    def __init__(self, port: int, host: str = "127.0.0.1", timeout: float = 5.0) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(timeout)
        self.timeout = timeout
        deadline = time.monotonic() + timeout
        while True:     # a trainer that just left may still hold the port for a moment
            self.sock.sendto(b"(init (version 19))\0", (host, port))
            data, self.addr = self.sock.recvfrom(65536)
            if data.startswith(b"(init ok)"):
                break
            if b"already_have_offline_coach" not in data or time.monotonic() > deadline:
                raise RuntimeError(f"trainer init refused: {data[:80]!r}")
            time.sleep(0.2)
        self.seen: SeeGlobal | None = None
        self.send("(eye on)")

    def send(self, text: str) -> None:
        self.sock.sendto(text.encode() + b"\0", self.addr)

    def step(self, n: int = 1) -> SeeGlobal:
        """Answer n ``(think)``s with ``(done)``; the newest see_global after them."""
        deadline = time.monotonic() + self.timeout * max(1, n)
        done = 0
        while done < n:
            self.sock.settimeout(max(0.05, deadline - time.monotonic()))
            data = self.sock.recvfrom(65536)[0].rstrip(b"\0").decode(errors="replace")
            if data.startswith("(see_global"):
                self.seen = parse(data)
            elif data == "(think)":
                self.send("(done)")
                done += 1
        return self.seen

    def change_mode(self, mode: str) -> None:
        self.send(f"(change_mode {mode})")

    def recover(self) -> None:
        """``(recover)``: every player's stamina, effort, recovery and stamina capacity back to
        their start-of-half values (``Stadium::recoveryPlayers``)."""
        self.send("(recover)")

    def move_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        """``(move (ball) x y 0 vx vy)``: global frame, m, m/cycle."""
        self.send(f"(move (ball) {x:.4f} {y:.4f} 0 {vx:.4f} {vy:.4f})")

    def move_player(self, team: str, unum: int, x: float, y: float, body_deg: float = 0.0,
                    vx: float = 0.0, vy: float = 0.0) -> None:
        """``(move (player T U) x y dir vx vy)``: global frame, m, degrees, m/cycle."""
        self.send(f"(move (player {team} {unum}) {x:.4f} {y:.4f} {body_deg:.2f} {vx:.4f} {vy:.4f})")

    def close(self) -> None:
        """Eye off and bye (the server then accepts another trainer)."""
        try:
            self.send("(eye off)")
            self.send("(bye)")
        finally:
            self.sock.close()


def find(seen: SeeGlobal, team: str, unum: int):
    """The see_global entry of a player (None if absent)."""
    return next((p for p in seen.players if p.team == team and p.unum == unum), None)
