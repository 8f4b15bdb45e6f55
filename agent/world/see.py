"""The world model's seeing: localization from a ``see`` and the ball and player estimates
from its objects (matching seen players to the estimates, forgetting what should have been seen
and was not)."""
from __future__ import annotations

import logging
import math

from agent.localize import localize, wrap
from agent.protocol import messages as m
from agent.world.ball_filter import (GATE_CHI2, GATE_FLOOR_VAR, UNKNOWN_VEL_VAR, BallCovariance,
                                     seen_pos_var, seen_vel_var)
from agent.world.objects import FORGET_CONFIDENCE, ObjectState

log = logging.getLogger("agent.world")

#: A seen player without a uniform number joins an estimate of its team within this gate (m),
#: widened by 1.2 m per cycle of age.
MATCH_GATE = 3.0
#: m: a ball's step between sightings in consecutive cycles longer than ball_speed_max plus
#: this is no kick's: a placement by the referee or a trainer (the ball at rest)
BALL_OFF_PATH = 0.3
#: (m/cycle)^2 per axis added to a step's velocity variance (two sightings' own localization)
STEP_VEL_VAR = 0.05 ** 2
#: A ball estimate this many standard deviations of its position (per axis) plus FEEL_MARGIN
#: (m: our own localization and the see's rounding) inside visible_distance and missing from a
#: see is not there (`SeeMixin._should_feel`)
FEEL_SIGMAS = 3.0
FEEL_MARGIN = 0.3
#: A fix whose chi^2 per landmark is larger is not trusted (prediction kept instead).
MAX_FIX_CHI2 = 400.0

#: half the view cone of each view width (rad)
HALF_VIEW = {"narrow": math.radians(30), "normal": math.radians(60), "wide": math.radians(90)}


#: m a cycle: a longer step between two sightings is not one player's run (player_speed_max
#: 1.05 plus the sightings' noise)
PLAYER_STEP_MAX = 1.5
#: m/cycle: a player seen without its body direction (the close circle, outside the view
#: cone) that runs at least this fast is taken to face along its run. A player dashes mostly
#: ahead; on 300 real duels against the chaser (`offline.world_replay`), its body within 3 m of
#: us and outside our view cone was > 30 deg off in 29-43% of decisions when kept from its last
#: full sighting, its run's direction 8-12 deg off at the median (p90 23-34 deg).
BODY_FROM_RUN_SPEED = 0.15
#: rad: a last known body within this of the run's direction is kept (it was seen; the run's
#: direction is the rougher estimate)
BODY_RUN_TOLERANCE = math.radians(25)


class SeeMixin:
    """``WorldModel``'s localization and seeing (its state: ``agent.world.model``)."""

    # ------------------------------------------------------------------ see
    def _on_see(self, see: m.See) -> None:
        if see.time > self.time:
            self._advance(see.time, None)
        if self.fullstate_time == see.time:
            self.see_time = see.time
            return          # this cycle's fullstate is exact (agent.world.fullstate)
        me = self.me
        ball = self.ball
        pred_rel = None if ball is None else (ball.x - me.x, ball.y - me.y)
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
        self._see_ball(see, face, pred_rel)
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

    def _see_ball(self, see: m.See, face: float, pred_rel: tuple[float, float] | None) -> None:
        """The ball of this see into the ball filter (`agent.world.ball_filter`): blended with
        the prediction when it falls inside its gate (``pred_rel``: the predicted position
        relative to us, taken before this see's localization moved us), else the filter
        restarts from it."""
        sighting = _ball_sighting(see)
        if sighting is None:
            self._ball_not_seen(face)
            return
        direction, dist, dist_chg, dir_chg = sighting
        t = see.time
        x, y, vx, vy = self._observe(dist, direction, face, dist_chg, dir_chg)
        qstep = float(self.server_params.quantize_step)
        pos_var = seen_pos_var(dist, qstep, min(self.me.face_err, 0.1))
        vel = None if vx is None else (vx, vy, seen_vel_var(dist, dist_chg, qstep))
        last, self._ball_seen_at = self._ball_seen_at, (t, x, y)
        if self.ball is None or pred_rel is None or \
                not self._filter_ball(x, y, pos_var, vel, pred_rel, last, t):
            if self.ball is not None and pred_rel is not None and last is not None \
                    and last[0] == t - 1:
                # off the prediction one cycle after a sighting: pushed (a tackle, a
                # collision, another player's kick) by about this step
                self.ball_push = (t, x - self.me.x - pred_rel[0], y - self.me.y - pred_rel[1])
            self._restart_ball(x, y, pos_var, vel, last, t)
        self.ball.seen_time, self.ball.conf, self.ball.dist = t, 1.0, dist

    def _filter_ball(self, x: float, y: float, pos_var: float,
                     vel: tuple[float, float, float] | None, pred_rel: tuple[float, float],
                     last: tuple[int, float, float] | None, t: int) -> bool:
        """The Kalman update of the ball by a sighting at (x, y) (variance ``pos_var``) and,
        if seen, its velocity ``vel`` (vx, vy, variance); False (nothing changed) when the
        position is outside the gate. A seen velocity outside its gate (the ball pushed this
        cycle) is taken as it is."""
        me, ball, cov = self.me, self.ball, self.ball_cov
        ix, iy = x - me.x - pred_rel[0], y - me.y - pred_rel[1]
        if ix * ix + iy * iy > GATE_CHI2 * (cov.innovation_var(pos_var) + GATE_FLOOR_VAR):
            return False
        kp, kv = cov.observe_position(pos_var)
        bx, by = me.x + pred_rel[0] + kp * ix, me.y + pred_rel[1] + kp * iy
        bvx, bvy = ball.vx + kv * ix, ball.vy + kv * iy
        if last is not None and last[0] == t - 1:   # a step between consecutive sightings
            ball.vel_time = t
        if vel is not None:
            jx, jy = vel[0] - bvx, vel[1] - bvy
            if jx * jx + jy * jy <= GATE_CHI2 * (cov.vv + vel[2] + GATE_FLOOR_VAR):
                kp, kv = cov.observe_velocity(vel[2])
                bx, by = bx + kp * jx, by + kp * jy
                bvx, bvy = bvx + kv * jx, bvy + kv * jy
            else:
                bvx, bvy = vel[0], vel[1]
                cov.restart_velocity(vel[2])
            ball.vel_time = t
        ball.x, ball.y, ball.vx, ball.vy = bx, by, bvx, bvy
        return True

    def _restart_ball(self, x: float, y: float, pos_var: float,
                      vel: tuple[float, float, float] | None,
                      last: tuple[int, float, float] | None, t: int) -> None:
        """A new ball, or not the predicted one (a tackle, a collision, another player's kick,
        a placement): at the sighting, with its seen velocity, else its step from the last
        cycle's sighting (a step longer than ball_speed_max is a placement: the ball at rest),
        else the prediction's velocity, of unknown error."""
        old = self.ball
        vel_time = t
        if vel is not None:
            vx, vy, vel_var = vel
        elif last is not None and last[0] == t - 1:
            sx, sy = x - last[1], y - last[2]
            fast = math.hypot(sx, sy) > self.server_params.ball_speed_max + BALL_OFF_PATH
            vx, vy = (0.0, 0.0) if fast else (sx * self.ball_decay, sy * self.ball_decay)
            vel_var = 2.0 * pos_var + STEP_VEL_VAR
        elif old is not None:
            vx, vy, vel_time, vel_var = old.vx, old.vy, old.vel_time, UNKNOWN_VEL_VAR
        else:
            vx, vy, vel_time, vel_var = 0.0, 0.0, None, UNKNOWN_VEL_VAR
        self.ball_cov = BallCovariance.seen(pos_var, vel_var)
        if old is None:
            self.ball = ObjectState(x, y, vx, vy, t, vel_time)
        else:
            old.x, old.y, old.vx, old.vy, old.vel_time = x, y, vx, vy, vel_time

    def _ball_not_seen(self, face: float) -> None:
        self._ball_seen_at = None
        if self.ball is None:
            return
        if self._should_feel(self.ball):
            if self.ball.conf > 0.0 and self.ball.seen_time == self.time - 1:
                self.ball_push = (self.time, math.nan, math.nan)   # gone, unseen: pushed away
            self.ball.conf = 0.0
        elif self._should_see(self.ball, face):
            self.ball.conf = 0.0

    def _should_feel(self, obj: ObjectState) -> bool:
        """True if the ball estimate ``obj`` lies well inside visible_distance, where every
        see reports the ball in or out of the view cone (rcssserver's
        ``VisualSenderPlayer``: the close circle's ``(B)``), so a see without it says it is
        not there: its distance from us plus ``FEEL_MARGIN`` and ``FEEL_SIGMAS`` standard
        deviations of its position estimate short of visible_distance. A ball a tackle sent
        away while we kicked it, out of the view cone, is otherwise kept at our feet by its
        prediction (our kick applied), and kicked at where it is not for as long as its
        confidence lasts."""
        d = math.hypot(obj.x - self.me.x, obj.y - self.me.y)
        sigma = math.sqrt(max(self.ball_cov.pp, 0.0))
        return d + FEEL_MARGIN + FEEL_SIGMAS * sigma < self.server_params.visible_distance

    def _should_see(self, obj: ObjectState, face: float) -> bool:
        """True if the estimate lies well inside the view cone and range of this see (so its
        absence means it is not there): beyond visible_distance, nearer than 40 m, 10 deg
        inside the cone edge."""
        me = self.me
        dx, dy = obj.x - me.x, obj.y - me.y
        d = math.hypot(dx, dy)
        half = HALF_VIEW.get(me.view_width, math.radians(60))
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
                         p.dist, True))
        for c in see.close:
            if c.kind == "P" and c.dist is not None:
                x, y, _, _ = self._observe(c.dist, c.direction, face, None, None)
                seen.append((None, None, False, x, y, None, None, None, False, False, c.dist,
                             False))
        used: set[int] = set()
        for (side, unum, goalie, x, y, vx, vy, body, tackling, kicked, dist, marked) in seen:
            est = self._match(side, unum, x, y, t, used)
            if est is None:
                est = ObjectState(x, y, 0.0 if vx is None else vx, 0.0 if vy is None else vy,
                                  t, t if vx is not None else None, 1.0, dist, side, unum,
                                  goalie)
                self.players.append(est)
            else:
                if vx is None:      # no change values (the close circle, behind): its steps
                    vx, vy = self._stepped_velocity(est, x, y, t)
                    if body is None and vx is not None:
                        body = self._body_from_run(est, vx, vy)
                if vx is not None:  # else keep the predicted velocity
                    est.vx, est.vy, est.vel_time = vx, vy, t
                est.x, est.y, est.seen_time, est.conf, est.dist = x, y, t, 1.0, dist
                if side is not None:
                    est.side = side
                if unum is not None:
                    est.unum, est.goalie = unum, goalie
            if body is not None:
                est.body = body
            if marked:          # in the view cone: its markers (tackle, kick) are known;
                est.marked_time = t     # the close circle's (P) says nothing of them
                est.observe_tackle(tackling, t, self.server_params.tackle_cycles)
                est.kicked = kicked
            est.seen_at = (x, y)
            used.add(id(est))
        for p in self.players:
            if id(p) not in used and p.seen_time < t and self._should_see(p, face):
                p.conf = 0.0  # it is not where we thought: forget it
        self.players = [p for p in self.players if p.conf >= FORGET_CONFIDENCE]

    @staticmethod
    def _body_from_run(est: ObjectState, vx: float, vy: float) -> float | None:
        """The body direction (rad, our frame) of a player seen without one, from its run
        (vx, vy) m/cycle: its run's direction when it runs at least BODY_FROM_RUN_SPEED and
        its last known body is unknown or more than BODY_RUN_TOLERANCE off it; else None (the
        last known body kept)."""
        if math.hypot(vx, vy) < BODY_FROM_RUN_SPEED:
            return None
        run = math.atan2(vy, vx)
        if est.body is not None and abs(wrap(run - est.body)) <= BODY_RUN_TOLERANCE:
            return None
        return run

    def _stepped_velocity(self, est: ObjectState, x: float, y: float,
                          t: int) -> tuple[float | None, float | None]:
        """A player seen without velocity (within visible_distance outside the view cone: a
        defender chasing us from behind) whose last sighting was 1 or 2 cycles ago: the
        velocity of a steady run over those sightings, step / cycles x player_decay (what a
        player dashing each cycle carries after the decay); (None, None) otherwise, or when the
        step is longer than a player runs (another player, or a move)."""
        k = t - est.seen_time
        if est.seen_at is None or k not in (1, 2):
            return None, None
        sx, sy = (x - est.seen_at[0]) / k, (y - est.seen_at[1]) / k
        if math.hypot(sx, sy) > PLAYER_STEP_MAX:
            return None, None
        decay = float(self.server_params.player_decay)
        return sx * decay, sy * decay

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


def _ball_sighting(see: m.See) -> tuple[float, float, float | None, float | None] | None:
    """The ball of a see: (direction rad relative to the face, distance m, dist_chg,
    dir_chg; the changes None outside the view cone: the close circle's ``(B)``), or None."""
    b = see.ball
    if b is not None and b.dist is not None:
        return b.direction, b.dist, b.dist_chg, b.dir_chg
    for c in see.close:
        if c.kind == "B" and c.dist is not None:
            return c.direction, c.dist, None, None
    return None
