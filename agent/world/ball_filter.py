"""The ball's estimate as a Kalman filter of (position, velocity) on each axis, both axes
sharing one covariance (the noises below are isotropic or taken so); `agent.world.update`
predicts it, `agent.world.see` corrects it.

The model is the server's (`rcssserver` ``MPObject::_inc`` and ``Player::kick``): each cycle
``vel += accel + noise; pos += vel; vel *= ball_decay``. The process noise enters with the
velocity before the move: a kick's noise (length U(0, max_rand), direction uniform: a variance
of max_rand^2 / 6 per axis) and ``ball_rand``'s (length U(0, ball_rand * speed)). A see
observes the position relative to us (distance quantized in log steps of ``quantize_step``, then
to 0.1 m; direction to 1 degree) and, inside the view cone, the velocity (``dist_chg`` to 2% of
the distance, scaled by the noisy distance; ``dir_chg`` to 0.1 degree). Units: m, m/cycle;
variances per axis (m^2, m^2/cycle^2).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

#: (m/cycle)^2 per axis: the velocity variance of a ball whose velocity nobody has seen
UNKNOWN_VEL_VAR = 0.5 ** 2
#: (m/cycle)^2 per axis and cycle added to the velocity's variance for what the model leaves
#: out (touches by other players too small for the gate, the rounding of our own motion)
UNMODELLED_VEL_VAR = 0.005 ** 2
#: A sighting whose squared innovation (both axes summed) exceeds this many times its
#: variance per axis is not of the predicted ball (a tackle, a collision, another player's
#: kick, a placement): the filter restarts from it (chi^2 of 2 degrees of freedom: p ~ 0.0005
#: for a sighting of the predicted ball).
GATE_CHI2 = 15.0
#: (m^2, or (m/cycle)^2 for a velocity) added to the innovation's variance before the gate:
#: what the model leaves out (our own localization's jitter between sightings)
GATE_FLOOR_VAR = 0.05 ** 2


def kick_noise_var(max_rand: float) -> float:
    """Variance per axis (m^2/cycle^2) of a kick's noise whose length is U(0, max_rand)
    and direction uniform (``Player::kick``): E[r^2] / 2 = max_rand^2 / 6."""
    return max_rand * max_rand / 6.0


def ball_rand_var(speed: float, ball_rand: float) -> float:
    """Variance per axis of one cycle's ``ball_rand`` noise on a ball moving at ``speed``
    (m/cycle): length U(0, ball_rand * speed), direction uniform."""
    return kick_noise_var(ball_rand * speed)


def seen_pos_var(dist: float, quantize_step: float = 0.1, face_err: float = 0.0) -> float:
    """Variance per axis (m^2) of a ball's position seen at ``dist`` (m) relative to us: the
    radial error of the log quantization (+-(e^(step/2) - 1) x dist, uniform) and of the 0.1 m
    rounding, the tangential error of the 1 degree rounding and of our face (``face_err``, rad,
    1 sigma), averaged over the two axes."""
    rel = math.expm1(0.5 * quantize_step)
    radial = (rel * dist) ** 2 / 3.0 + 0.1 ** 2 / 12.0
    tangential = (dist * math.radians(1.0)) ** 2 / 12.0 + (dist * face_err) ** 2
    return 0.5 * (radial + tangential)


def seen_vel_var(dist: float, dist_chg: float, quantize_step: float = 0.1) -> float:
    """Variance per axis (m^2/cycle^2) of a velocity seen at ``dist`` (m) with ``dist_chg``
    (m/cycle): dist_chg is rounded to 2% of the distance and scaled by the noisy distance's
    relative error; dir_chg (0.1 degree) and our own velocity (sense_body's 0.01 m/cycle)
    add a little; averaged over the two axes."""
    rel = math.expm1(0.5 * quantize_step)
    radial = (0.02 * dist) ** 2 / 12.0 + (rel * dist_chg) ** 2 / 3.0 + 0.01 ** 2 / 12.0
    tangential = (dist * math.radians(0.1)) ** 2 / 12.0 + 0.01 ** 2 / 12.0
    return 0.5 * (radial + tangential)


@dataclass
class BallCovariance:
    """The per-axis covariance of the ball estimate: ``pp`` (position, m^2), ``pv``
    (position-velocity, m^2/cycle), ``vv`` (velocity, m^2/cycle^2)."""

    pp: float
    pv: float
    vv: float

    @classmethod
    def seen(cls, pos_var: float, vel_var: float = UNKNOWN_VEL_VAR) -> BallCovariance:
        """A ball just seen (position variance ``pos_var``), its velocity ``vel_var``."""
        return cls(pos_var, 0.0, vel_var)

    def add_velocity_noise(self, var: float) -> None:
        """Noise on the velocity (a kick's, ball_rand's) before this cycle's move."""
        self.vv += var

    def step(self, decay: float) -> None:
        """One cycle: pos += vel; vel *= decay."""
        pp, pv, vv = self.pp, self.pv, self.vv
        self.pp = pp + 2.0 * pv + vv
        self.pv = decay * (pv + vv)
        self.vv = decay * decay * vv

    def scale_velocity(self, factor: float) -> None:
        """The velocity multiplied by ``factor`` (a collision's -0.1)."""
        self.pv *= factor
        self.vv *= factor * factor

    def restart_velocity(self, vel_var: float) -> None:
        """The velocity taken from a sighting alone (variance ``vel_var``), unrelated to
        the position's error."""
        self.pv, self.vv = 0.0, vel_var

    def innovation_var(self, pos_var: float) -> float:
        """The variance per axis of a position sighting's innovation."""
        return self.pp + pos_var

    def observe_position(self, pos_var: float) -> tuple[float, float]:
        """A position sighting of variance ``pos_var`` taken in: the gains (position,
        velocity) to apply to its innovation."""
        return self._observe(self.pp, self.pv, self.pp + pos_var)

    def observe_velocity(self, vel_var: float) -> tuple[float, float]:
        """A velocity sighting of variance ``vel_var`` taken in: the gains (position,
        velocity) to apply to its innovation."""
        return self._observe(self.pv, self.vv, self.vv + vel_var)

    def _observe(self, c0: float, c1: float, s: float) -> tuple[float, float]:
        """The update by a sighting of one component: ``(c0, c1)`` = P h (the covariance's
        column of the observed component), ``s`` = h' P h + R; K = P h / s, P -= K (P h)'."""
        kp, kv = c0 / s, c1 / s
        self.pp -= kp * c0
        self.pv -= kp * c1
        self.vv -= kv * c1
        return kp, kv
