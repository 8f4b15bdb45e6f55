"""The player's world model: parameters, time, play mode, score, self, ball and players.

Feed it every parsed message (``WorldModel.update``) and tell it the commands sent
(``note_commands``); read ``self_state``, ``ball``, ``players``, ``obstacle()`` and
``dribble_inputs()``.

Frames and units (``agent`` conventions): our field frame, metres, m/cycle, radians. The server
reports landmarks under absolute names (``(f r t)`` is at (52.5, -34) for both teams), so the
localizer works in the absolute frame and a right-side player mirrors the result,
(x, y) -> (-x, -y) and directions + pi: inside the code every player attacks +x, and the
opponent goal is at +52.5 for both sides. ``(move x y)`` needs no mirroring (the server mirrors
the right side's moves itself, which is the same map).

Each cycle (synch mode): ``sense_body T`` advances the model from T-1 to T (objects by the
decay model, the own position by ``pos += vel / player_decay``, which is exact for the
server's ``pos += vel; vel *= decay``; an executed own kick or turn, seen from the sense_body
counters, is applied with ``agent.physics``), then ``see T`` (when due) re-localizes and
re-observes the ball and the players. Velocities of seen objects come from their distance and
direction changes plus our own velocity; confidence decays by ``CONF_DECAY`` per cycle unseen.
"""
from __future__ import annotations

import logging
import math
import re
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from agent import physics
from agent.commands import Command, Dash, Kick, Move, Turn, TurnNeck
from agent.localize import Fix, localize, wrap
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.protocol import messages as m

log = logging.getLogger("agent.world")

#: Confidence factor per cycle without a sighting (ball, players, own position).
CONF_DECAY = 0.9
#: Players unseen so long are forgotten.
FORGET_CONFIDENCE = 0.05
#: A seen player without a uniform number joins an estimate of its team within this gate (m),
#: widened by 1.2 m per cycle of age.
MATCH_GATE = 3.0
#: A fix whose chi^2 per landmark is larger is not trusted (prediction kept instead).
MAX_FIX_CHI2 = 400.0

PLAY_MODES = frozenset((
    "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l",
    "kick_in_r", "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l",
    "goal_kick_r", "goal_l", "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l",
    "penalty_kick_r", "first_half_over", "pause", "human_judge", "foul_charge_l",
    "foul_charge_r", "foul_push_l", "foul_push_r", "foul_multiple_attack_l",
    "foul_multiple_attack_r", "foul_ballout_l", "foul_ballout_r", "back_pass_l", "back_pass_r",
    "free_kick_fault_l", "free_kick_fault_r", "catch_fault_l", "catch_fault_r",
    "indirect_free_kick_l", "indirect_free_kick_r", "penalty_setup_l", "penalty_setup_r",
    "penalty_ready_l", "penalty_ready_r", "penalty_taken_l", "penalty_taken_r",
    "penalty_miss_l", "penalty_miss_r", "penalty_score_l", "penalty_score_r",
    "illegal_defense_l", "illegal_defense_r"))
_GOAL = re.compile(r"goal_([lr])_(\d+)")


def _vec(x: float, y: float) -> np.ndarray:
    return np.array((x, y))


@dataclass
class SelfState:
    """Our own player, our frame. ``pos`` (2,) m, ``vel`` (2,) m/cycle, ``body`` rad,
    ``neck`` rad (head relative to body, from sense_body), stamina/effort/capacity;
    ``pos_time``: the cycle of the last localization (None: never), ``pos_err`` its 1-sigma m
    grown since by prediction, ``face_err`` rad."""

    x: float = 0.0
    y: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    body: float = 0.0
    neck: float = 0.0
    stamina: float = 8000.0
    effort: float = 1.0
    capacity: float = 130600.0
    view_quality: str = "high"
    view_width: str = "normal"
    pos_time: int | None = None
    pos_err: float = math.inf
    face_err: float = math.pi

    @property
    def pos(self) -> np.ndarray:
        return _vec(self.x, self.y)

    @property
    def vel(self) -> np.ndarray:
        return _vec(self.vx, self.vy)

    @property
    def face(self) -> float:
        """body + neck (rad): the direction of the view cone."""
        return wrap(self.body + self.neck)


@dataclass
class ObjectState:
    """A ball or player estimate, our frame: ``pos`` / ``vel`` (2,), m and m/cycle;
    ``seen_time`` (cycle of the last sighting), ``vel_time`` (of the last velocity
    observation or own-kick update, None if never), ``conf`` in [0, 1] (1 when just seen,
    x CONF_DECAY per cycle unseen, 0 when it should have been seen and was not). Players also: ``side`` ("our",
    "their" or None), ``unum``/``goalie`` when known, ``body`` rad (None unless seen),
    ``tackling``, ``kicked``; ``tackle_since``: the cycle of the tackle a player is seen
    frozen by (one before its first sighting with the tackle marker), None when not tackling."""

    x: float
    y: float
    vx: float = 0.0
    vy: float = 0.0
    seen_time: int = 0
    vel_time: int | None = None
    conf: float = 1.0
    dist: float = 0.0
    side: str | None = None
    unum: int | None = None
    goalie: bool = False
    body: float | None = None
    tackling: bool = False
    kicked: bool = False
    tackle_since: int | None = None

    @property
    def pos(self) -> np.ndarray:
        return _vec(self.x, self.y)

    @property
    def vel(self) -> np.ndarray:
        return _vec(self.vx, self.vy)

    def age(self, now: int) -> int:
        """Cycles since the last sighting."""
        return now - self.seen_time

    def frozen(self, now: int, tackle_cycles: int) -> int:
        """Cycles from ``now`` on (now included) in which the player cannot act yet after its
        tackle: the server refuses its commands for tackle_cycles - 1 cycles after the tackle's
        (0 when it is not known to be tackling)."""
        if self.tackle_since is None:
            return 0
        return max(0, tackle_cycles - (now - self.tackle_since))


@dataclass(frozen=True)
class DribbleInputs:
    """What ``agent.skills.dribble`` needs, our frame (attacking +x), m, m/cycle, rad; with the
    age (cycles since seen/localized) and confidence of each part. Obstacle fields are None
    when no opponent is known."""

    self_pos: np.ndarray
    self_vel: np.ndarray
    body_dir: float
    neck_angle: float
    stamina: float
    ball_pos: np.ndarray
    ball_vel: np.ndarray
    obstacle_pos: np.ndarray | None
    obstacle_vel: np.ndarray | None
    player_type: PlayerType
    self_age: int
    ball_age: int
    obstacle_age: int | None
    self_conf: float
    ball_conf: float
    obstacle_conf: float

    def state(self):
        """The ``agent.skills.dribble.DribbleState`` (ValueError if there is no obstacle)."""
        from agent.skills.dribble import DribbleState
        if self.obstacle_pos is None:
            raise ValueError("DribbleInputs.state: no obstacle (opponent) is known")
        return DribbleState(self.self_pos, self.self_vel, self.body_dir, self.stamina,
                            self.ball_pos, self.ball_vel, self.obstacle_pos,
                            self.obstacle_vel, self.player_type, self.neck_angle)


class WorldModel:
    """Everything the player knows. ``team``: our team name (to tell teammates from opponents
    in see). Feed ``update(msg)`` with every parsed message, in arrival order."""

    def __init__(self, team: str | None = None):
        self.team = team
        self.side: str | None = None
        self.unum: int | None = None
        self.play_mode: str = "before_kick_off"
        self.score_ours = 0
        self.score_theirs = 0
        self.events: list[tuple[int, str]] = []  # referee messages that are not play modes
        self.server_param: dict[str, m.ParamValue] = {}
        self.player_param: dict[str, m.ParamValue] = {}
        self.server_params: ServerParams = DEFAULT_SERVER_PARAMS
        self.player_types: dict[int, PlayerType] = {}
        self.type_id = 0
        self.teammate_types: dict[int, int] = {}
        self.time = 0
        self.sense_time: int | None = None
        self.see_time: int | None = None
        self.missed_cycles = 0
        self.sense: m.SenseBody | None = None
        self.me = SelfState()
        self.ball: ObjectState | None = None
        self.players: list[ObjectState] = []
        self.last_fix: Fix | None = None
        self.think_count = 0
        self._sent: dict[int, list[Command]] = {}
        self._quantize_step_l = 0.01

    # ------------------------------------------------------------------ parameters
    @property
    def player_type(self) -> PlayerType:
        """Our heterogeneous type (type 0 until the params and a change say otherwise)."""
        return self.player_types.get(self.type_id, DEFAULT_PLAYER_TYPE)

    @property
    def ball_decay(self) -> float:
        return float(self.server_params.ball_decay)

    @property
    def player_decay(self) -> float:
        """Our type's player_decay."""
        return float(self.player_type.player_decay)

    # ------------------------------------------------------------------ commands
    def note_commands(self, commands: Iterable[Command]) -> None:
        """The commands sent this cycle (their effect shows in the next sense_body's counters;
        an executed kick, turn or move is then applied to the estimates)."""
        self._sent[self.time] = [c for c in commands if isinstance(c, Command)]
        for t in [t for t in self._sent if t < self.time - 2]:
            del self._sent[t]

    # ------------------------------------------------------------------ dispatch
    def update(self, msg: m.Message) -> None:
        """Take one message into account (any kind; unknown kinds are ignored)."""
        h = _HANDLERS.get(type(msg))
        if h is not None:
            h(self, msg)

    def _on_init(self, msg: m.Init) -> None:
        self.side, self.unum, self.play_mode = msg.side, msg.unum, msg.play_mode

    def _on_reconnect(self, msg: m.Reconnect) -> None:
        self.side, self.play_mode = msg.side, msg.play_mode

    def _on_server_param(self, msg: m.ServerParam) -> None:
        self.server_param = dict(msg.params)
        self.server_params = ServerParams.from_dict(msg.params)
        q = msg.params.get("quantize_step_l")
        if isinstance(q, (int, float)) and q > 0:
            self._quantize_step_l = float(q)

    def _on_player_param(self, msg: m.PlayerParam) -> None:
        self.player_param = dict(msg.params)

    def _on_player_type(self, msg: m.PlayerType) -> None:
        self.player_types[msg.id] = PlayerType.from_dict(msg.params)

    def _on_change_player_type(self, msg: m.ChangePlayerType) -> None:
        if msg.type_id is None:
            return  # an opponent changed; its type is not told
        self.teammate_types[msg.unum] = msg.type_id
        if msg.unum == self.unum:
            self.type_id = msg.type_id

    def _on_score(self, msg: m.Score) -> None:
        self.score_ours, self.score_theirs = msg.ours, msg.theirs

    def _on_think(self, msg: m.Think) -> None:
        self.think_count += 1

    def _on_hear(self, msg: m.Hear) -> None:
        if msg.sender != "referee" or msg.message is None:
            return
        mode = msg.message
        g = _GOAL.fullmatch(mode)
        if g is not None:
            ours = g.group(1) == self.side
            if ours:
                self.score_ours = int(g.group(2))
            else:
                self.score_theirs = int(g.group(2))
            self.play_mode = f"goal_{g.group(1)}"
        elif mode in PLAY_MODES:
            self.play_mode = mode
        else:
            self.events.append((msg.time, mode))
            del self.events[:-50]

    def play_mode_side(self) -> str | None:
        """``"our"`` / ``"their"`` for a play mode that names a side (``free_kick_l`` ...),
        else None."""
        if self.play_mode[-2:] in ("_l", "_r") and self.side is not None:
            return "our" if self.play_mode[-1] == self.side else "their"
        return None

    # ------------------------------------------------------------------ time
    def _advance(self, t: int, sb: m.SenseBody | None) -> None:
        """Move every estimate from self.time to t (t > self.time): decay model, own motion
        from sense_body, and the executed own commands."""
        dt = t - self.time
        me = self.me
        sent = self._sent.get(self.time, ())
        prev = self.sense
        executed = _executed(sent, prev, sb) if sb is not None and dt == 1 else {}
        sp = self.server_params
        pt = self.player_type
        speed_then = math.hypot(me.vx, me.vy)
        ball = self.ball
        if ball is not None:
            bdec = self.ball_decay
            kick = executed.get("kick")
            vx, vy = ball.vx, ball.vy
            if kick is not None:
                ax, ay = self._kick_accel(kick, sp, pt)
                vx, vy = vx + ax, vy + ay
                s = math.hypot(vx, vy)
                if s > sp.ball_speed_max:
                    vx, vy = vx * sp.ball_speed_max / s, vy * sp.ball_speed_max / s
                ball.vel_time = t
            g, dn = _decay_sum(bdec, dt)
            ball.x += vx * g
            ball.y += vy * g
            ball.vx, ball.vy = vx * dn, vy * dn
            ball.conf *= CONF_DECAY ** dt
        pdec = float(sp.player_decay)
        g, dn = _decay_sum(pdec, dt)
        keep = []
        for p in self.players:
            p.x += p.vx * g
            p.y += p.vy * g
            p.vx *= dn
            p.vy *= dn
            p.conf *= CONF_DECAY ** dt
            if p.conf >= FORGET_CONFIDENCE:
                keep.append(p)
        self.players = keep
        turn = executed.get("turn")
        if turn is not None:
            me.body = wrap(me.body + float(physics.turn_angle(turn.moment, speed_then, sp, pt)))
        move = executed.get("move")
        if move is not None:
            me.x, me.y, me.vx, me.vy = float(move.x), float(move.y), 0.0, 0.0
            me.pos_err = 0.1
        elif sb is not None:
            face = me.body + sb.head_angle
            a = face + sb.speed_dir
            me.vx = sb.speed_amount * math.cos(a)
            me.vy = sb.speed_amount * math.sin(a)
            step = 1.0 / max(self.player_decay, 1e-6)
            me.x += me.vx * step * dt
            me.y += me.vy * step * dt
        else:
            me.x += me.vx * dt
            me.y += me.vy * dt
        me.pos_err = math.hypot(me.pos_err, 0.02 * dt) if me.pos_err < math.inf else math.inf
        self.time = t

    def _kick_accel(self, kick: Kick, sp: ServerParams, pt: PlayerType) -> tuple[float, float]:
        me, ball = self.me, self.ball
        assert ball is not None
        player = physics.PlayerState.create((me.x, me.y), (me.vx, me.vy), me.body, sp=sp,
                                            ptype=pt)
        bs = physics.BallState.create((ball.x, ball.y), (ball.vx, ball.vy))
        a = physics.kick_accel(player, bs, kick.power, kick.direction, sp, pt)
        ax, ay = float(a[0]), float(a[1])
        s = math.hypot(ax, ay)
        if s > sp.ball_accel_max:
            ax, ay = ax * sp.ball_accel_max / s, ay * sp.ball_accel_max / s
        return ax, ay

    def _on_sense_body(self, sb: m.SenseBody) -> None:
        if self.sense_time is not None and sb.time > self.sense_time + 1:
            n = sb.time - self.sense_time - 1
            self.missed_cycles += n
            log.warning("missed %d cycle(s) before %d (no sense_body)", n, sb.time)
        if sb.time > self.time:
            self._advance(sb.time, sb)
        else:  # the same cycle (time 0 before kick-off, an extra sense_body, see came first)
            me = self.me
            moved = _executed(self._sent.get(self.time, ()), self.sense, sb).get("move")
            if moved is not None:
                me.x, me.y, me.pos_err = float(moved.x), float(moved.y), 0.1
            face = me.body + sb.head_angle
            a = face + sb.speed_dir
            me.vx, me.vy = sb.speed_amount * math.cos(a), sb.speed_amount * math.sin(a)
        me = self.me
        me.neck = sb.head_angle
        me.stamina, me.effort, me.capacity = sb.stamina, sb.effort, sb.capacity
        me.view_quality, me.view_width = sb.view_quality, sb.view_width
        self.sense = sb
        self.sense_time = sb.time

    # ------------------------------------------------------------------ see
    def _on_see(self, see: m.See) -> None:
        if see.time > self.time:
            self._advance(see.time, None)
        me = self.me
        mirror = self.side == "r"
        hint = me.face + (math.pi if mirror else 0.0)
        fix = localize(see.landmarks, see.lines, face_hint=hint if me.pos_time is not None
                       else None, quantize_step_l=self._quantize_step_l)
        if fix is not None and fix.chi2 <= MAX_FIX_CHI2:
            x, y = fix.pos
            face = fix.face
            if mirror:
                x, y, face = -x, -y, wrap(face + math.pi)
            me.x, me.y = x, y
            me.body = wrap(face - me.neck)
            me.pos_time = see.time
            me.pos_err = fix.pos_err
            me.face_err = fix.face_err
            sb = self.sense
            if sb is not None and sb.time == see.time:  # velocity with the new face
                a = face + sb.speed_dir
                me.vx, me.vy = sb.speed_amount * math.cos(a), sb.speed_amount * math.sin(a)
            self.last_fix = fix
        elif fix is not None:
            log.warning("see %d: localization rejected (chi2 %.0f per landmark)", see.time,
                        fix.chi2)
        self.see_time = see.time
        face = me.face
        self._see_ball(see, face)
        self._see_players(see, face)

    def _observe(self, dist: float, direction: float, face: float, dist_chg: float | None,
                 dir_chg: float | None) -> tuple[float, float, float | None, float | None]:
        """Polar observation relative to the face -> field position and (if the changes are
        given) velocity, our frame."""
        me = self.me
        a = face + direction
        ca, sa = math.cos(a), math.sin(a)
        x, y = me.x + dist * ca, me.y + dist * sa
        if dist_chg is None or dir_chg is None:
            return x, y, None, None
        tang = dir_chg * dist
        return x, y, me.vx + dist_chg * ca - tang * sa, me.vy + dist_chg * sa + tang * ca

    def _see_ball(self, see: m.See, face: float) -> None:
        t = see.time
        b = see.ball
        obs = None
        if b is not None and b.dist is not None:
            obs = self._observe(b.dist, b.direction, face, b.dist_chg, b.dir_chg)
            dist = b.dist
        else:
            for c in see.close:
                if c.kind == "B" and c.dist is not None:
                    obs = self._observe(c.dist, c.direction, face, None, None)
                    dist = c.dist
                    break
        if obs is None:
            self._ball_not_seen(face)
            return
        x, y, vx, vy = obs
        old = self.ball
        if vx is None:  # no change values (far or behind): keep the predicted velocity
            if old is not None:
                vx, vy, vel_time = old.vx, old.vy, old.vel_time
            else:
                vx, vy, vel_time = 0.0, 0.0, None
        else:
            vel_time = t
        if old is None:
            self.ball = ObjectState(x, y, vx, vy, t, vel_time, 1.0, dist)
        else:
            old.x, old.y, old.vx, old.vy = x, y, vx, vy
            old.seen_time, old.vel_time, old.conf, old.dist = t, vel_time, 1.0, dist

    def _ball_not_seen(self, face: float) -> None:
        if self.ball is not None and self._should_see(self.ball, face):
            self.ball.conf = 0.0

    def _should_see(self, obj: ObjectState, face: float) -> bool:
        """True if the estimate lies well inside the view cone and range of this see (so its
        absence means it is not there): beyond visible_distance, nearer than 40 m, 10 deg
        inside the cone edge."""
        me = self.me
        dx, dy = obj.x - me.x, obj.y - me.y
        d = math.hypot(dx, dy)
        half = _HALF_VIEW.get(me.view_width, math.radians(60))
        return 3.0 < d < 40.0 and abs(wrap(math.atan2(dy, dx) - face)) < half - math.radians(10)

    def _see_players(self, see: m.See, face: float) -> None:
        t = see.time
        seen: list[tuple] = []
        for p in see.players:
            if p.dist is None:
                continue
            x, y, vx, vy = self._observe(p.dist, p.direction, face, p.dist_chg, p.dir_chg)
            side = None if p.team is None else ("our" if p.team == self.team else "their")
            body = None if p.body_dir is None else wrap(face + p.body_dir)
            seen.append((side, p.unum, p.goalie, x, y, vx, vy, body, p.tackling, p.kicked,
                         p.dist))
        for c in see.close:
            if c.kind == "P" and c.dist is not None:
                x, y, _, _ = self._observe(c.dist, c.direction, face, None, None)
                seen.append((None, None, False, x, y, None, None, None, False, False, c.dist))
        used: set[int] = set()
        for (side, unum, goalie, x, y, vx, vy, body, tackling, kicked, dist) in seen:
            est = self._match(side, unum, x, y, t, used)
            if est is None:
                est = ObjectState(x, y, 0.0 if vx is None else vx, 0.0 if vy is None else vy,
                                  t, t if vx is not None else None, 1.0, dist, side, unum,
                                  goalie)
                self.players.append(est)
            else:
                if vx is not None:  # else keep the predicted velocity
                    est.vx, est.vy, est.vel_time = vx, vy, t
                est.x, est.y, est.seen_time, est.conf, est.dist = x, y, t, 1.0, dist
                if side is not None:
                    est.side = side
                if unum is not None:
                    est.unum, est.goalie = unum, goalie
            if body is not None:
                est.body = body
            if not tackling:
                est.tackle_since = None
            elif (est.tackle_since is None or not est.tackling or
                  t - est.tackle_since >= self.server_params.tackle_cycles):
                est.tackle_since = t - 1        # a new tackle, commanded a cycle before
            est.tackling, est.kicked = tackling, kicked
            used.add(id(est))
        for p in self.players:
            if id(p) not in used and p.seen_time < t and self._should_see(p, face):
                p.conf = 0.0  # it is not where we thought: forget it
        self.players = [p for p in self.players if p.conf >= FORGET_CONFIDENCE]

    def _match(self, side: str | None, unum: int | None, x: float, y: float, t: int,
               used: set[int]) -> ObjectState | None:
        if side is not None and unum is not None:
            for p in self.players:
                if p.side == side and p.unum == unum and id(p) not in used:
                    return p
        best = None
        best_d = math.inf
        for p in self.players:
            if id(p) in used or p.seen_time >= t:
                continue
            if side is not None and p.side is not None and p.side != side:
                continue
            if unum is not None and p.unum is not None and p.unum != unum:
                continue
            d = math.hypot(p.x - x, p.y - y)
            gate = MATCH_GATE + 1.2 * (t - p.seen_time)
            if d < gate and d < best_d:
                best, best_d = p, d
        return best

    # ------------------------------------------------------------------ queries
    @property
    def self_state(self) -> SelfState:
        return self.me

    def confidence(self, obj: ObjectState | None) -> float:
        """obj.conf (0 for None)."""
        return 0.0 if obj is None else obj.conf

    def self_confidence(self) -> float:
        """CONF_DECAY ** cycles since the last localization (0 if never localized)."""
        if self.me.pos_time is None:
            return 0.0
        return CONF_DECAY ** max(0, self.time - self.me.pos_time)

    def opponents(self, min_conf: float = 0.0) -> list[ObjectState]:
        return [p for p in self.players if p.side == "their" and p.conf >= min_conf]

    def teammates(self, min_conf: float = 0.0) -> list[ObjectState]:
        return [p for p in self.players if p.side == "our" and p.conf >= min_conf]

    def obstacle(self, min_conf: float = 0.1) -> ObjectState | None:
        """The opponent nearest to the ball (the dribble's obstacle); players of unknown team
        only when no opponent is known. None without a ball or a candidate."""
        b = self.ball
        ref = (self.me.x, self.me.y) if b is None else (b.x, b.y)
        for cands in (self.opponents(min_conf),
                      [p for p in self.players if p.side is None and p.conf >= min_conf]):
            if cands:
                return min(cands, key=lambda p: (p.x - ref[0]) ** 2 + (p.y - ref[1]) ** 2)
        return None

    def dribble_inputs(self, min_conf: float = 0.1) -> DribbleInputs | None:
        """The dribble skill's inputs (None until we are localized and know the ball)."""
        b = self.ball
        if b is None or self.me.pos_time is None:
            return None
        me = self.me
        ob = self.obstacle(min_conf)
        return DribbleInputs(
            me.pos, me.vel, me.body, me.neck, me.stamina, b.pos, b.vel,
            None if ob is None else ob.pos, None if ob is None else ob.vel, self.player_type,
            self.time - me.pos_time, b.age(self.time), None if ob is None else ob.age(self.time),
            self.self_confidence(), b.conf, 0.0 if ob is None else ob.conf)


def _decay_sum(decay: float, n: int) -> tuple[float, float]:
    """(1 + d + ... + d^(n-1), d^n): n cycles of ``pos += vel; vel *= d`` move pos by
    vel * the first and leave vel * the second."""
    dn = decay ** n
    return (float(n) if decay == 1.0 else (1.0 - dn) / (1.0 - decay)), dn


_HALF_VIEW = {"narrow": math.radians(30), "normal": math.radians(60), "wide": math.radians(90)}


def _executed(sent: Sequence[Command], prev: m.SenseBody | None,
              now: m.SenseBody | None) -> dict[str, Command]:
    """The commands of ``sent`` whose sense_body counter rose from ``prev`` to ``now``."""
    if prev is None or now is None:
        return {}
    out: dict[str, Command] = {}
    for c in sent:
        if isinstance(c, Kick) and now.kick_count > prev.kick_count:
            out["kick"] = c
        elif isinstance(c, Turn) and now.turn_count > prev.turn_count:
            out["turn"] = c
        elif isinstance(c, Dash) and now.dash_count > prev.dash_count:
            out["dash"] = c
        elif isinstance(c, Move) and now.move_count > prev.move_count:
            out["move"] = c
        elif isinstance(c, TurnNeck) and now.turn_neck_count > prev.turn_neck_count:
            out["turn_neck"] = c
    return out


_HANDLERS = {
    m.Init: WorldModel._on_init,
    m.Reconnect: WorldModel._on_reconnect,
    m.ServerParam: WorldModel._on_server_param,
    m.PlayerParam: WorldModel._on_player_param,
    m.PlayerType: WorldModel._on_player_type,
    m.ChangePlayerType: WorldModel._on_change_player_type,
    m.Score: WorldModel._on_score,
    m.Think: WorldModel._on_think,
    m.Hear: WorldModel._on_hear,
    m.SenseBody: WorldModel._on_sense_body,
    m.See: WorldModel._on_see,
}
