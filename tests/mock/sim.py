"""What the mock's player and trainer commands do to the world, and one simulation step.

The rules of acceptance (one body command per cycle, none while tackling, move only before
kick-off or after a goal, kick only when kickable and not in a stopped mode, the turn_neck and
change_view limits...) follow ``src/player.cpp``; every physical effect (dash acceleration and
stamina, turn, kick and tackle accelerations, movement, collisions, stamina recovery) is
computed by ``agent.physics``, the project's one physics model.

Angles on the wire are degrees; they are converted with the server's own ``Deg2Rad`` so the
integer degrees in the messages truncate where the real server's do.
"""
from __future__ import annotations

import math
import random
from collections.abc import Callable

import numpy as np

from agent import physics
from agent.params import DEFAULT_PLAYER_TYPE, PlayerType, stack_player_types
from .player_commands import _PlayerCommands
from .state import PLAY_MODES, Ball, Player, World
from .wire import deg2rad


class Simulator(_PlayerCommands):
    """Applies commands to a ``World`` and advances it by cycles.

    ``noise`` switches on rcssserver's motion noise (player_rand, ball_rand, kick_rand, turn
    noise), drawn from ``np_rng``; ``rng`` (a seeded ``random.Random``) draws the server's
    other random choices (tackle success). ``on_play_mode(mode)`` is called whenever the play
    mode changes (the server then sends the referee's hear messages). The player commands are
    in `tests.mock.player_commands` (mixed in).
    """

    def __init__(self, world: World, *, noise: bool = False, seed: int = 0,
                 auto_play_on: bool = False,
                 on_play_mode: Callable[[str], None] | None = None) -> None:
        self.world = world
        self.noise = noise
        self.rng = random.Random(seed)
        self.np_rng = np.random.default_rng(seed)
        self.auto_play_on = auto_play_on
        self.on_play_mode = on_play_mode
        self._types_key: tuple[int, ...] = ()
        self._types: PlayerType = DEFAULT_PLAYER_TYPE

    @property
    def _motion_rng(self) -> np.random.Generator | None:
        return self.np_rng if self.noise else None

    # ------------------------------------------------------------------ helpers
    def _pstate(self, p: Player, body: float | None = None) -> physics.PlayerState:
        return physics.PlayerState.create(
            (p.x, p.y), (p.vx, p.vy), p.body_c if body is None else body, p.stamina,
            p.effort, p.recovery, p.capacity, sp=self.world.sp, ptype=p.ptype)

    def _bstate(self) -> physics.BallState:
        b = self.world.ball
        return physics.BallState.create((b.x, b.y), (b.vx, b.vy))

    # ------------------------------------------------------------------ play mode
    def change_play_mode(self, mode: str) -> None:
        """``Stadium::changePlayMode``: set the mode and announce it (hear referee)."""
        if mode not in PLAY_MODES or not mode:
            raise ValueError(f"unknown play mode {mode!r}; known: {', '.join(PLAY_MODES[1:])}")
        self.world.play_mode = mode
        if self.on_play_mode is not None:
            self.on_play_mode(mode)

    # ------------------------------------------------------------------ trainer / hooks
    def move_ball(self, x: float, y: float, vx: float = 0.0, vy: float = 0.0) -> None:
        """Place the ball (field frame), velocity m/cycle, no pending acceleration."""
        self.world.ball = Ball(x, y, vx, vy)

    def move_player(self, p: Player, x: float, y: float, body: float | None = None,
                    vx: float | None = None, vy: float | None = None) -> None:
        """``Stadium::movePlayer`` / ``Player::place``: position (field frame), optional body
        direction (radians, global; sets both body copies) and velocity (m/cycle)."""
        p.x, p.y = x, y
        if body is not None:
            p.body = p.body_c = body
        if vx is not None:
            p.vx = vx
        if vy is not None:
            p.vy = vy

    def recover(self) -> None:
        """``(recover)``: every player's stamina, effort, recovery and capacity restored."""
        for p in self.world.players:
            if p.enabled:
                self.recover_player(p)

    def recover_player(self, p: Player) -> None:
        """``Player::recoverAll`` for one player."""
        p.stamina = self.world.sp.stamina_max
        p.recovery = 1.0
        p.effort = float(p.ptype.effort_max)
        p.capacity = self.world.sp.stamina_capacity

    # ------------------------------------------------------------------ the cycle
    def _batch(self, players: list[Player]) -> tuple[physics.PlayerState, PlayerType]:
        """The players as one ``agent.physics`` batch (shape (n,)) and their stacked types."""
        key = tuple(id(p.ptype) for p in players)
        if key != self._types_key:
            self._types_key = key
            self._types = stack_player_types([p.ptype for p in players])
        state = physics.PlayerState(
            np.array([(p.x, p.y) for p in players]), np.array([(p.vx, p.vy) for p in players]),
            np.array([p.body_c for p in players]), np.array([p.stamina for p in players]),
            np.array([p.effort for p in players]), np.array([p.recovery for p in players]),
            np.array([p.capacity for p in players]))
        return state, self._types

    def _dash_effects(self, active: list[Player]) -> dict[int, tuple[float, float]]:
        """``Player::applyDashEffect`` of every player: the cycle's dash accelerations (one
        batched ``physics.dash_accel`` call) and their stamina use."""
        w = self.world
        accels: dict[int, tuple[float, float]] = {}
        even: list[Player] = []
        for p in active:
            if p.leg_command_left != "dash" and p.leg_command_right != "dash":
                continue
            p.dash_count += 1
            legs = [leg for leg in (p.dash_left, p.dash_right) if leg is not None]
            if len(legs) == 2 and legs[0] == legs[1]:
                even.append(p)
                continue
            # bipedal dash with different legs: each leg's share of a full dash, averaged
            # (the rotation of asymmetric legs is not modelled)
            me = self._pstate(p)
            ax = ay = used = 0.0
            for power, direction in legs:
                eff = physics.dash_accel(me, power, deg2rad(direction), w.sp, p.ptype)
                ax += float(eff.accel[0]) / 2.0
                ay += float(eff.accel[1]) / 2.0
                used += (p.stamina - float(eff.stamina)) / 2.0
            p.stamina = max(0.0, p.stamina - used)
            accels[id(p)] = (ax, ay)
        if even:
            state, types = self._batch(even)
            power = np.array([p.dash_left[0] for p in even])  # type: ignore[index]
            direction = np.array([deg2rad(p.dash_left[1]) for p in even])  # type: ignore[index]
            eff = physics.dash_accel(state, power, direction, w.sp, types)
            for k, p in enumerate(even):
                p.stamina = float(eff.stamina[k])
                accels[id(p)] = (float(eff.accel[k, 0]), float(eff.accel[k, 1]))
        return accels

    def _reset_command_flags(self, p: Player) -> None:
        if p.kick_cycles >= 0:
            p.kick_cycles -= 1
        if p.dash_cycles >= 0:
            p.dash_cycles -= 1
        if p.tackle_cycles > 0:
            p.tackle_cycles -= 1
        if p.foul_cycles > 0:
            p.foul_cycles -= 1
        if p.kick_cycles <= 0 and p.tackle_cycles == 0 and p.foul_cycles == 0:
            p.command_done = False
        p.turn_neck_done = False
        p.done_received = False
        p.dash_left = p.dash_right = None
        p.leg_command_left = p.leg_command_right = None

    def step(self) -> None:
        """One ``Stadium::step``: dash effects, then before kick-off only the angles are
        committed (and velocities zeroed); otherwise every object moves (``agent.physics``)
        and the time advances; then stamina recovers."""
        w = self.world
        active = [p for p in w.players if p.enabled]
        accels = self._dash_effects(active)
        for p in w.players:
            self._reset_command_flags(p)
            p.arm.timer += 1
        if w.play_mode == "before_kick_off":
            for p in active:
                p.body_c, p.neck_c = p.body, p.neck
                p.vx = p.vy = 0.0
            self._recover_stamina(active)
        elif w.play_mode != "time_over":
            self._move_objects(active, accels)
            w.time += 1
        else:
            self._recover_stamina(active)

    def _recover_stamina(self, players: list[Player]) -> None:
        if not players:
            return
        state, types = self._batch(players)
        st = physics.update_stamina(state, self.world.sp, types)
        self._read_back(players, st, positions=False)

    @staticmethod
    def _read_back(players: list[Player], st: physics.PlayerState, positions: bool) -> None:
        for k, p in enumerate(players):
            if positions:
                p.x, p.y = float(st.pos[k, 0]), float(st.pos[k, 1])
                p.vx, p.vy = float(st.vel[k, 0]), float(st.vel[k, 1])
                p.body_c, p.neck_c = p.body, p.neck
            p.stamina, p.effort = float(st.stamina[k]), float(st.effort[k])
            p.recovery, p.capacity = float(st.recovery[k]), float(st.capacity[k])

    def _may_collide(self, active: list[Player], accels: dict[int, tuple[float, float]]
                     ) -> tuple[bool, list[Player], list[Player]]:
        """Split the objects into those that may touch another one this cycle and the rest.

        An object moves at most (|v| + |a|) * (1 + rand) (``MPObject::_inc``: the caps only
        shorten it, the noise adds at most rand * |v'|); two objects can collide only if their
        distance is below the sum of their sizes and of these reaches, plus a 1 m margin for
        the pushes of ``Stadium::collisions``. Returns (ball involved, colliding, free)."""
        sp = self.world.sp
        b = self.world.ball
        objs = [(b.x, b.y, sp.ball_size,
                 (math.hypot(b.vx, b.vy) + math.hypot(b.ax, b.ay)) * (1.0 + sp.ball_rand))]
        for p in active:
            ax, ay = accels.get(id(p), (0.0, 0.0))
            objs.append((p.x, p.y, float(p.ptype.player_size),
                         (math.hypot(p.vx, p.vy) + math.hypot(ax, ay)) * (1.0 + sp.player_rand)))
        near = [False] * len(objs)
        for i in range(len(objs)):
            xi, yi, ri, di = objs[i]
            for j in range(i + 1, len(objs)):
                xj, yj, rj, dj = objs[j]
                reach = ri + rj + di + dj + 1.0
                dx, dy = xi - xj, yi - yj
                if dx * dx + dy * dy < reach * reach:
                    near[i] = near[j] = True
        colliding = [p for k, p in enumerate(active) if near[k + 1]]
        free = [p for k, p in enumerate(active) if not near[k + 1]]
        return near[0], colliding, free

    def _move_objects(self, active: list[Player], accels: dict[int, tuple[float, float]]) -> None:
        """``Stadium::incMovableObjects`` + ``collisions`` + ``updateStamina`` through
        ``physics.step_players``: the objects that may collide in one exact call, the
        others (which cannot touch anything) batched in a second one with a far-off ball."""
        w = self.world
        b = w.ball
        rng = self._motion_rng
        _, colliding, free = self._may_collide(active, accels)
        ghost_state = physics.PlayerState.create((1.0e6, 1.0e6), sp=w.sp)
        states = [self._pstate(p) for p in colliding] or [ghost_state]
        types = [p.ptype for p in colliding] or [DEFAULT_PLAYER_TYPE]
        acc = [accels.get(id(p), (0.0, 0.0)) for p in colliding] or [(0.0, 0.0)]
        moved, ball = physics.step_players(states, types, self._bstate(), acc, (b.ax, b.ay),
                                           w.sp, rng)
        b.x, b.y = float(ball.pos[0]), float(ball.pos[1])
        b.vx, b.vy = float(ball.vel[0]), float(ball.vel[1])
        b.ax = b.ay = 0.0
        for p, st in zip(colliding, moved):
            p.x, p.y = float(st.pos[0]), float(st.pos[1])
            p.vx, p.vy = float(st.vel[0]), float(st.vel[1])
            p.stamina, p.effort = float(st.stamina), float(st.effort)
            p.recovery, p.capacity = float(st.recovery), float(st.capacity)
            p.body_c, p.neck_c = p.body, p.neck
        if free:
            state, ftypes = self._batch(free)
            facc = np.array([accels.get(id(p), (0.0, 0.0)) for p in free])
            far_ball = physics.BallState.create((-1.0e6, -1.0e6))
            (fmoved,), _ = physics.step_players([state], [ftypes], far_ball, [facc],
                                                (0.0, 0.0), w.sp, rng)
            self._read_back(free, fmoved, positions=True)
        self._collision_flags(colliding)

    def _collision_flags(self, active: list[Player]) -> None:
        """Mark the objects ``Stadium::collisions`` separated: after a collision two objects
        touch exactly (distance = sum of the sizes, up to 1e-6 m)."""
        b = self.world.ball
        bs = self.world.sp.ball_size
        for p in active:
            d = math.hypot(p.x - b.x, p.y - b.y)
            if abs(d - (bs + p.ptype.player_size)) < 1.0e-6:
                p.ball_collide = True
        for i, p in enumerate(active):
            for q in active[i + 1:]:
                d = math.hypot(p.x - q.x, p.y - q.y)
                if abs(d - (p.ptype.player_size + q.ptype.player_size)) < 1.0e-6:
                    p.player_collide = q.player_collide = True
