"""rcssserver 19 physics, vectorised over leading batch axes.

One model for the online skill's look-ahead and the offline simulator. Every function takes
arrays with any leading batch shape: vectors are ``(..., 2)``, scalars per state ``(...)``;
``PlayerType`` fields may be floats or arrays broadcastable to the batch (heterogeneous types,
see ``agent.params.stack_player_types``). Field frame, metres, m/cycle, radians.

Reproduced from rcssserver 19.0.0 (commit ce87001, ``src/``):

- one cycle (``Stadium::step``): the commands of the cycle were parsed before it (a turn sets
  the body at once, ``Player::turn``; a kick pushes the ball, ``Player::kick`` ->
  ``Stadium::kickTaken``); then ``Player::applyLegsEffect`` pushes the dash acceleration and
  consumes stamina; ``Stadium::incMovableObjects`` runs ``MPObject::_inc`` for every object
  (accel cap -> vel += accel -> speed cap -> noise -> pos += vel -> vel *= decay) and then
  ``Stadium::collisions``; finally ``Player::updateStamina``.
- noise: ``MPObject::noise`` (a vector of length U(0, rand * |v|) in a uniform direction),
  the turn noise ``1 + U(-player_rand, player_rand)``, the kick and tackle noise. ``rng`` is a
  ``numpy.random.Generator``; ``rng=None`` switches all noise off (deterministic).

Not modelled: goal-post collisions in ``MPObject::_inc``, wind (``wind_rand`` 0 in the
defaults), ``slowness_on_top_*`` (1 in the defaults), the goalie catch, the asymmetric v19
bipedal dash ``(dash (l P D) (r P D))`` (a normal dash drives both legs alike, which is what is
modelled), and ball-player collisions outside play_on (``Stadium::calcBallCollisionPos``).

Modules, one job each (this package re-exports their public names, and the private cores the
dribble skill calls as ``physics._name``):

- ``state``: ``PlayerState``, ``BallState``, ``normalize_angle``, the shared helpers.
- ``dash``, ``turn``, ``kick``, ``tackle``: what each command does (``Player::dash``,
  ``Player::turn``, ``Player::kick``, ``Player::tackle``).
- ``stamina``: ``Player::updateStamina``.
- ``movement``: ``MPObject::_inc``; ``ball_trajectory``.
- ``collisions``: ``Stadium::collisions``.
- ``cycle``: one cycle after the commands (``step_players``, ``step``).
- ``commands``: the command kinds and ``command_effects`` (one command per state, batched).
- ``candidates``: ``apply_commands`` (commands and cycle) and its noiseless fast path.
- ``field``: ``in_field``, ``goal_crossed``.
"""
from __future__ import annotations

from agent.physics.candidates import apply_commands
from agent.physics.commands import KIND_DASH, KIND_KICK, KIND_NONE, KIND_TURN, command_effects
from agent.physics.dash import DashEffect, dash_accel, dash_dir_rate, normalize_dash
from agent.physics.field import goal_crossed, in_field
from agent.physics.kick import kick_accel, kick_power_rate, kickable
from agent.physics.movement import ball_trajectory
from agent.physics.stamina import update_stamina
from agent.physics.state import BallState, PlayerState, normalize_angle
from agent.physics.cycle import step, step_players
from agent.physics.tackle import (tackle_accel, tackle_probability, tackle_probability_at,
                                  tackle_probability_from)
from agent.physics.turn import body_after, turn_angle

# Re-exported for code that reaches them as ``physics.<name>``: the private cores
# `agent.skills.dribble` and `agent.skills.duel` call (float or array arguments, `agent.xp`),
# the collision factor and the default parameters (`agent.params`).
from agent.params import DEFAULT_PLAYER_TYPE as DEFAULT_PLAYER_TYPE
from agent.params import DEFAULT_SERVER_PARAMS as DEFAULT_SERVER_PARAMS
from agent.physics.collisions import COLLISION_VEL as COLLISION_VEL
from agent.physics.collisions import _ball_player_collision as _ball_player_collision
from agent.physics.collisions import _overlap as _overlap
from agent.physics.dash import _dash as _dash
from agent.physics.dash import _dash_dir_rate as _dash_dir_rate
from agent.physics.kick import _kick_args as _kick_args
from agent.physics.kick import _kick_factor as _kick_factor
from agent.physics.kick import _kick_push as _kick_push
from agent.physics.kick import _kick_terms as _kick_terms
from agent.physics.movement import _inc as _inc
from agent.physics.state import _scalar_type as _scalar_type
from agent.physics.turn import _turned_body as _turned_body

__all__ = [
    "KIND_NONE", "KIND_DASH", "KIND_TURN", "KIND_KICK",
    "PlayerState", "BallState", "DashEffect",
    "normalize_angle", "dash_dir_rate", "normalize_dash", "dash_accel", "turn_angle", "body_after",
    "kickable", "kick_power_rate", "kick_accel",
    "tackle_probability", "tackle_probability_at", "tackle_probability_from", "tackle_accel",
    "update_stamina", "step", "step_players", "apply_commands", "command_effects",
    "ball_trajectory",
    "in_field", "goal_crossed",
]
