"""The mock server's ports and the handshakes on them: player ``(init ...)`` and
``(reconnect ...)`` on the player port, the trainer's ``(init ...)`` on the trainer port, their
error replies, the parameter messages sent after them, and routing each datagram to the client
it is from (mixed into ``MockServer``)."""
from __future__ import annotations

import math
import re
import socket

from agent.params import TRANSCRIPT_PLAYER_TYPES
from .session import _Client, _PlayerClient, _TrainerClient
from .state import Player
from .wire import player_param_line, player_type_lines, server_param_line

MAX_PLAYER = 11
SUPPORTED_VERSIONS = (18.0, 20.0)  # [min, max): the v18/v19 message formats

_INIT_TEAM = re.compile(r"\s*\(\s*init\s*([+-_a-zA-Z0-9]{0,15})\s*")
_VERSION = re.compile(r"\s*\(\s*version\s+([+\-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+\-]?[0-9]+)?)"
                      r"\s*\)\s*")
_RECONNECT = re.compile(r"\s*\(\s*reconnect\s+(\S{1,127})\s+([+\-]?[0-9]+)")
_TRAINER_COM = re.compile(r"\s*\(\s*([-0-9a-zA-Z.+*/?<>_]+)")
_TRAINER_INIT = re.compile(r"\s*\(\s*init\s*\(\s*version\s+([+\-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)"
                           r"(?:[eE][+\-]?[0-9]+)?)\s*\)\s*\)")


class Connections:
    """The connection part of ``MockServer``: uses its ``world``, sockets, ``_players``,
    ``_by_addr``, ``_trainer``, ``_defenders``, ``synch`` and ``_bind`` / ``_record``, and
    hands each player's and the trainer's datagrams to ``_on_player`` / ``_on_trainer``."""

    def _new_player(self, side: str, unum: int, team: str, goalie: bool,
                    version: float) -> Player:
        p = Player(side=side, unum=unum, team=team, ptype=TRANSCRIPT_PLAYER_TYPES[0],
                   goalie=goalie, version=version)
        p.x = -(unum * 3 * p.sign)
        p.y = -self.world.sp.pitch_width / 2.0 - 3.0
        p.body_c = 0.0 if side == "l" else math.pi  # SideDirection; M_angle_body stays 0
        p.body = 0.0
        p.stamina = self.world.sp.stamina_max
        p.effort = float(p.ptype.effort_max)
        p.capacity = self.world.sp.stamina_capacity
        p.synch_see = True
        p.set_view_width("normal")
        self.world.players.append(p)
        return p

    def _dispatch(self, sock: socket.socket, data: bytes, addr: tuple[str, int]) -> None:
        if sock is self.player_sock:
            self._on_init_port(data, addr)
        elif sock is self.trainer_sock:
            self._on_trainer_port(data, addr)
        else:
            for c in self._players:
                if c.sock is sock:
                    if addr == c.addr:
                        self._on_player(c, data)
                    return
            t = self._trainer
            if t is not None and t.sock is sock and addr == t.addr:
                self._on_trainer(t, data)

    @staticmethod
    def _cstring(data: bytes) -> str:
        text = data.split(b"\x00", 1)[0].decode("latin-1")
        return text

    def _reply_from(self, sock: socket.socket, addr: tuple[str, int], text: str) -> None:
        try:
            sock.sendto(text.encode() + b"\x00", addr)
        except OSError:
            return
        if self.record:
            self.log.append((self.world.time, "send", f"{addr[0]}:{addr[1]}", text))

    def _on_init_port(self, data: bytes, addr: tuple[str, int]) -> None:
        known = self._by_addr.get(addr)
        if isinstance(known, _PlayerClient):
            known.send("(error only_init_allowed_on_init_port)")
            return
        if data.endswith(b"\n"):
            data = data[:-1]
        text = self._cstring(data)
        if text.startswith("(init "):
            self._init_player(text, addr)
        elif text.startswith("(reconnect "):
            self._reconnect_player(text, addr)
        else:
            self._reply_from(self.player_sock, addr, "(error unknown_command)")

    def _init_player(self, text: str, addr: tuple[str, int]) -> None:
        m = _INIT_TEAM.match(text)
        if m is None or not m.group(1):
            self._reply_from(self.player_sock, addr, "(error illegal_teamname)")
            return
        team = m.group(1)
        rest = text[m.end():]
        nxt = text[m.end(1):m.end(1) + 1]
        if nxt and nxt not in "()" and not nxt.isspace():
            self._reply_from(self.player_sock, addr,
                             "(error illegal_teamname_or_too_long_teamname)")
            return
        version, goalie = 3.0, False
        rest = rest[rest.find("("):] if "(" in rest else ""
        while rest and not rest.startswith(")"):
            mv = _VERSION.match(rest)
            if rest.startswith("(version "):
                if mv is None:
                    self._reply_from(self.player_sock, addr, "(error illegal_command_form)")
                    return
                version = float(mv.group(1))
                rest = rest[mv.end():]
            elif rest.startswith("(goalie)"):
                goalie = True
                rest = rest[len("(goalie)"):].lstrip()
            else:
                self._reply_from(self.player_sock, addr, "(error illegal_command_form)")
                return
        w = self.world
        if not w.team_l or w.team_l == team:
            side = "l"
        elif not w.team_r or w.team_r == team:
            side = "r"
        else:
            self._reply_from(self.player_sock, addr, "(error no_more_team)")
            return
        if side == "l":
            w.team_l = team
        else:
            w.team_r = team
        mates = w.team_players(side)
        if (len(mates) >= MAX_PLAYER or (goalie and any(q.goalie for q in mates))
                or not SUPPORTED_VERSIONS[0] <= version < SUPPORTED_VERSIONS[1]):
            self._reply_from(self.player_sock, addr,
                             "(error no_more_player_or_goalie_or_illegal_client_version)")
            return
        p = self._new_player(side, len(mates) + 1, team, goalie, version)
        c = _PlayerClient(self._bind(), addr, self, p)
        self._players.append(c)
        self._by_addr[addr] = c
        self._record("recv", c, text)
        c.send(f"(init {side} {p.unum} {w.play_mode})")
        self._send_params(c)
        c.send("(ok synch_see)")

    def _send_params(self, c: _Client) -> None:
        c.send(server_param_line(self.synch))
        c.send(player_param_line())
        for line in player_type_lines():
            c.send(line)

    def _reconnect_player(self, text: str, addr: tuple[str, int]) -> None:
        w = self.world
        if w.play_mode == "play_on":
            self._reply_from(self.player_sock, addr, "(error cannot_reconnect_while_playon)")
            return
        m = _RECONNECT.match(text)
        if m is None:
            self._reply_from(self.player_sock, addr, "(error illegal_command_form)")
            return
        team, unum = m.group(1).rstrip(")"), int(m.group(2))
        side = w.side_of(team)
        p = w.player(side, unum) if side else None
        scripted = any(p is q for q, _ in self._defenders)
        if p is None or scripted:
            self._reply_from(self.player_sock, addr, "(error no_such_team_or_player)")
            return
        for old in [c for c in self._players if c.player is p]:
            self._drop(old)
        p.enabled = True
        c = _PlayerClient(self._bind(), addr, self, p)
        self._players.append(c)
        self._by_addr[addr] = c
        c.send(f"(reconnect {p.side} {w.play_mode})")
        self._send_params(c)

    def _drop(self, c: _PlayerClient) -> None:
        if c in self._players:
            self._players.remove(c)
        self._by_addr.pop(c.addr, None)
        c.close()

    def _on_trainer_port(self, data: bytes, addr: tuple[str, int]) -> None:
        if data.endswith(b"\n"):
            data = data[:-1]
        text = self._cstring(data)
        if self._trainer is not None:
            if addr == self._trainer.addr:
                self._on_trainer(self._trainer, data)
            else:
                self._reply_from(self.trainer_sock, addr, "(error already_have_offline_coach)")
            return
        m = _TRAINER_COM.match(text)
        if m is None:
            self._reply_from(self.trainer_sock, addr, "(error illegal_command_form)")
            return
        if m.group(1) != "init":
            self._reply_from(self.trainer_sock, addr, "(error illegal_command_form)")
            return
        mv = _TRAINER_INIT.match(text)
        version = float(mv.group(1)) if mv else 3.0
        if (mv is None and not re.match(r"\s*\(\s*init\s*\)", text)) or version < 1.0:
            self._reply_from(self.trainer_sock, addr, "(error illegal_command_form)")
            return
        t = _TrainerClient(self._bind(), addr, self)
        self._trainer = t
        self._record("recv", t, text)
        t.send("(init ok)")
        self._send_params(t)
