"""Carrying out the commands of players and of the trainer: each parsed command's effect
(through ``Simulator``) and the server's reply, error or warning to it (mixed into
``MockServer``)."""
from __future__ import annotations

from agent.params import TRANSCRIPT_PLAYER_TYPES
from . import see as see_mod
from .body import sense_body
from .commands import Cmd, IllegalCommand, TrainerCmd, parse_player, parse_trainer
from .session import _PlayerClient, _TrainerClient
from .state import PLAY_MODES, Player
from .wire import deg2rad


class CommandHandlers:
    """The command part of ``MockServer``: uses its ``world``, ``sim``, ``_players`` and
    ``_cstring`` / ``_record`` / ``_drop`` / ``_say``."""

    def _on_player(self, c: _PlayerClient, data: bytes) -> None:
        raw = c.decode(data)
        if not raw:  # a zero-length datagram (or broken zlib): nothing to parse
            return
        if raw[-1:] != b"\x00":
            c.send("(warning message_not_null_terminated)")
        text = self._cstring(raw)
        self._record("recv", c, text)
        try:
            for cmd in parse_player(text):
                self._apply_player_command(c, c.player, cmd)
                if c not in self._players:
                    return
        except IllegalCommand:
            c.send("(error illegal_command_form)")

    def _apply_player_command(self, c: _PlayerClient | None, p: Player, cmd: Cmd) -> None:
        sim, w, a = self.sim, self.world, cmd.args
        name = cmd.name
        body_cmd = name in ("dash", "dash_legs", "turn", "kick", "tackle", "move", "catch")
        if body_cmd and not p.enabled:
            return
        if name == "dash":
            sim.dash(p, a[0], a[1])
        elif name == "dash_legs":
            if not p.command_done:
                sim.dash_legs(p, a[0], a[1])
        elif name == "turn":
            sim.turn(p, a[0])
        elif name == "turn_neck":
            sim.turn_neck(p, a[0])
        elif name == "kick":
            sim.kick(p, a[0], a[1])
        elif name == "long_kick":
            pass  # Player::long_kick returns at once in rcssserver 19
        elif name == "tackle":
            sim.tackle(p, a[0], a[1])
        elif name == "move":
            warning = sim.move(p, a[0], a[1])
            if warning and c is not None:
                c.send(warning)
        elif name == "catch":
            sim.catch(p, a[0])
        elif name == "change_view":
            sim.change_view(p, a[0], a[1])
        elif name == "change_focus":
            sim.change_focus(p, a[0], a[1])
        elif name == "pointto":
            sim.pointto(p, a[0], a[1], a[2])
        elif name == "attentionto":
            sim.attentionto(p, *a)
        elif name == "say":
            self._say(p, a[0])
        elif name == "done":
            p.done_received = True
        elif c is None:
            return
        elif name == "sense_body":
            c.send(sense_body(p, w.time))
        elif name == "score":
            ours, theirs = (w.score_l, w.score_r) if p.side == "l" else (w.score_r, w.score_l)
            c.send(f"(score {w.time} {ours} {theirs})")
        elif name == "compression":
            if a[0] <= 9:
                c.send(f"(ok compression {a[0]})")
                c.compression = a[0]
        elif name == "bye":
            p.enabled = False
            p.command_done = True
            p.x = -(p.unum * 3 * p.sign)
            p.y = -w.sp.pitch_width / 2.0 - 3.0
            p.vx = p.vy = p.ax = p.ay = 0.0
            self._drop(c)
        elif name == "synch_see":
            p.synch_see = True
            p.set_view_width(p.view_width)
            c.send("(ok synch_see)")
        elif name == "gaussian_see":
            c.gaussian = True
            c.send("(ok gaussian_see)")
        elif name == "clang":
            c.clang = (a[0], a[1])
            c.send(f"(ok clang (ver {a[0]} {a[1]}))")
        elif name == "ear":
            self._ear(c, *a)

    def _ear(self, c: _PlayerClient, on: bool, team_side: str | None, team_name: str | None,
             mode: str | None) -> None:
        p, w = c.player, self.world
        if team_side == "our":
            sides = [p.side]
        elif team_side == "opp":
            sides = ["r" if p.side == "l" else "l"]
        elif team_side in ("l", "r"):
            sides = [team_side]
        elif team_name:
            s = w.side_of(team_name)
            if s is None:
                c.send(f"(error no team with name {team_name})")
                return
            sides = [s]
        else:
            sides = ["l", "r"]
        for s in sides:
            if mode in (None, "partial"):
                c.ear[s][0] = on
            if mode in (None, "complete"):
                c.ear[s][1] = on

    # ------------------------------------------------------------------ trainer
    def _on_trainer(self, t: _TrainerClient, data: bytes) -> None:
        raw = t.decode(data)
        if raw[-1:] != b"\x00":
            t.send("(warning message_not_null_terminated)")
        text = self._cstring(raw)
        self._record("recv", t, text)
        cmd = parse_trainer(text)
        if cmd.error:
            t.send(cmd.error)
            return
        self._apply_trainer_command(t, cmd)

    def _apply_trainer_command(self, t: _TrainerClient, cmd: TrainerCmd) -> None:
        w, sim, a = self.world, self.sim, cmd.args
        name = cmd.name
        if name == "done":
            t.done = True
        elif name in ("eye", "ear"):
            if a[0] not in ("on", "off"):
                t.send("(error illegal_command_form)")
                return
            setattr(t, name, a[0] == "on")
            t.send(f"(ok {name} {a[0]})")
        elif name == "look":
            t.send(see_mod.look(w))
        elif name == "team_names":
            parts = ["(ok team_names"]
            if w.team_l:
                parts.append(f" (team l {w.team_l})")
            if w.team_r:
                parts.append(f" (team r {w.team_r})")
            t.send("".join(parts) + ")\n")
        elif name == "check_ball":
            t.send(f"(ok check_ball {w.time} {self._ball_pos_info()})")
        elif name == "change_mode":
            if a[0] not in PLAY_MODES or not a[0]:
                t.send("(error illegal_mode)")
                return
            sim.change_play_mode(a[0])
            t.send("(ok change_mode)")
        elif name == "start":
            if w.play_mode == "before_kick_off":
                sim.change_play_mode("kick_off_l")
            t.send("(ok start)")
        elif name == "move_ball":
            v = a
            if len(v) == 5:
                sim.move_ball(v[0], v[1], v[3], v[4])
            else:
                sim.move_ball(v[0], v[1])
            t.send("(ok move)")
        elif name == "move_player":
            team, unum, v = a[0], a[1], a[2:]
            side = w.side_of(team)
            p = w.player(side, unum) if side else None
            if p is not None:
                body = deg2rad(max(-180.0, min(180.0, v[2]))) if len(v) >= 3 else None
                vx, vy = (v[3], v[4]) if len(v) == 5 else (None, None)
                sim.move_player(p, v[0], v[1], body, vx, vy)
            t.send("(ok move)")
        elif name == "recover":
            sim.recover()
            t.send("(ok recover)\n")
        elif name == "say":
            msg = a[0]
            t.send(f"(hear {w.time} referee \"{msg}\")")
            for c in self._players:
                c.audio_coach.append(msg)
            t.send("(ok say)")
        elif name == "change_player_type":
            team, unum, ptype = a
            side = w.side_of(team)
            if side is None:
                t.send("(warning no_team_found)")
                return
            if not 0 <= ptype < len(TRANSCRIPT_PLAYER_TYPES):
                t.send("(error out_of_range_player_type)")
                return
            p = w.player(side, unum)
            if p is None:
                t.send("(warning no_such_player)")
                return
            p.ptype = TRANSCRIPT_PLAYER_TYPES[ptype]
            self.sim.recover_player(p)
            for c in self._players:
                if c.player.side == side:
                    c.send(f"(change_player_type {unum} {ptype})")
                else:
                    c.send(f"(change_player_type {unum})")
            t.send(f"(ok change_player_type {team} {unum} {ptype})")
        elif name == "compression":
            if a[0] > 9:
                t.send("(error illegal_command_form)")
                return
            t.send(f"(ok compression {a[0]})")
            t.compression = a[0]

    def _ball_pos_info(self) -> str:
        b, sp = self.world.ball, self.world.sp
        hl, hw = sp.pitch_length / 2.0, sp.pitch_width / 2.0
        gw = sp.goal_width / 2.0 + sp.goal_post_radius / 2.0
        if abs(b.y) <= gw and -hl - sp.goal_depth - sp.ball_size <= b.x <= -hl - sp.ball_size:
            return "goal_l"
        if abs(b.y) <= gw and hl + sp.ball_size <= b.x <= hl + sp.goal_depth + sp.ball_size:
            return "goal_r"
        if abs(b.x) > hl + sp.ball_size or abs(b.y) > hw + sp.ball_size:
            return "out_of_field"
        return "in_field"
