"""Simulated dribbles: one dribbler, the ball and one defender on rcssserver 19's physics.

The dribbler is driven by the *same* `DribbleSkill.decide_batch` that plays online, so a plan
is scored by the controller that will use it. Rollouts are batched over individuals x start
states: every cycle is one `decide_batch`, one vectorised defender decision and one
`agent.physics.step_players` for all rollouts still running.

The defender tries to win the ball (the paper: "one who tries to harden the dribbling"): it
runs to the earliest point of the ball's predicted path it can reach (turning first when the
point is more than ``turn_threshold`` off its body, else dashing at full power towards it),
predicting from the ball as it was ``reaction_delay`` cycles ago (a real player sees every
second cycle and acts a cycle late; 0 makes it omniscient),
kicks the ball away as soon as it is kickable, and tackles when the tackle's success
probability reaches ``tackle_threshold`` (a failed tackle freezes it for tackle_cycles).

A rollout ends as:

- ``SUCCESS``: dribbler and ball both ``pass_distance`` past the defender along the plan axis
  (from the obstacle's start towards the opponent goal), the ball within ``control_distance``;
- ``LOST``: the defender kicked or tackled the ball, or the ball left the field;
- ``TIMEOUT``: neither within ``cycles``.

Noise is off by default (``seed=None``), which makes a rollout a pure function of the plan and
the start state: the GA then compares plans on equal terms. ``seed`` switches the server's
noise on (`agent.physics` noise model), as `offline.evaluate` does.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from plans import PlanLibrary, TrajectoryPlan
from plans.frames import frame_angle, plan_to_field

from agent import physics
from agent.params import DEFAULT_SERVER_PARAMS, ServerParams
from agent.physics import BallState, PlayerState
from agent.skills.dribble import DribbleBatch, DribbleParams, DribbleSkill
from agent.skills.intercept import go_to, intercept  # noqa: F401 (re-exported)

from .rollout_config import RolloutConfig  # noqa: F401 (its home; re-exported here)
from .sim_defender import believed_ball, move_command, view_ages

SUCCESS, LOST, TIMEOUT = 1, 2, 3
OUTCOMES = {SUCCESS: "success", LOST: "lost", TIMEOUT: "timeout"}
LOST_KICK, LOST_TACKLE, LOST_OUT = 1, 2, 3
LOSS_CAUSES = {LOST_KICK: "defender kick", LOST_TACKLE: "defender tackle", LOST_OUT: "ball out"}
_FIELD_MARGIN = 1.0   # start states are kept this far inside the lines (metres)


@dataclass(frozen=True)
class StartStates:
    """S start states in the plan frame of the obstacle (obstacle at the origin, +x to goal).

    ``self_pos`` (S, 2) m, ``speed`` (S,) m/cycle along +x, ``ball_offset`` (S, 2) ball
    position relative to the dribbler, m. The body faces +x."""

    self_pos: np.ndarray
    speed: np.ndarray
    ball_offset: np.ndarray

    def __len__(self) -> int:
        return len(self.speed)


def paper_starts(lateral=(-3.0, -1.0, 1.0, 3.0), speeds=(0.2, 0.4), behind: float = 12.0) -> StartStates:
    """The paper's starts (Fig. 2): dribbler ``behind`` m before the obstacle (x = -12) at
    several lateral offsets and speeds (0.4 m/cycle = the paper's 4 m/s), ball at the feet."""
    ys, vs = np.meshgrid(np.asarray(lateral, float), np.asarray(speeds, float), indexing="ij")
    n = ys.size
    pos = np.stack([np.full(n, -behind), ys.ravel()], axis=1)
    return StartStates(pos, vs.ravel(), np.tile([0.5, 0.0], (n, 1)))


def held_out_starts(n: int = 24, seed: int = 2024) -> StartStates:
    """Start states the GA never sees: random distance 7-13 m, lateral -4..4 m, speed 0-0.5
    m/cycle, ball 0.3-0.8 m ahead at up to +-40 deg (a fixed seed: the same set every time)."""
    rng = np.random.default_rng(seed)
    dist = rng.uniform(7.0, 13.0, n)
    lat = rng.uniform(-4.0, 4.0, n)
    ang = np.radians(rng.uniform(-40, 40, n))
    r = rng.uniform(0.3, 0.8, n)
    return StartStates(np.stack([-dist, lat], axis=1), rng.uniform(0.0, 0.5, n),
                       np.stack([r * np.cos(ang), r * np.sin(ang)], axis=1))


@dataclass
class RolloutResult:
    """Per rollout (R,): outcome (SUCCESS, LOST, TIMEOUT), loss cause (LOST_* or 0), cycles
    used, stamina spent, progress (m the ball advanced along the plan axis); and the traces
    (T+1, R, 2) of dribbler, defender and ball when recorded."""

    outcome: np.ndarray
    cause: np.ndarray
    cycles: np.ndarray
    stamina_spent: np.ndarray
    progress: np.ndarray
    traces: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def success(self) -> np.ndarray:
        return self.outcome == SUCCESS


def start_arrays(starts: StartStates, obstacle_xy, sp: ServerParams = DEFAULT_SERVER_PARAMS):
    """Field-frame dribbler position (S, 2), velocity (S, 2), body (S,), ball position (S, 2)
    for starts in the plan frame of an obstacle at ``obstacle_xy`` (2,). Positions are kept
    inside the field (``_FIELD_MARGIN`` from the lines)."""
    ob = np.asarray(obstacle_xy, float).reshape(2)
    th = float(frame_angle(ob))
    u = np.array([math.cos(th), math.sin(th)])
    me = plan_to_field(starts.self_pos, ob)
    ball = plan_to_field(starts.self_pos + starts.ball_offset, ob)
    lim = np.array([sp.pitch_half_length - _FIELD_MARGIN, sp.pitch_half_width - _FIELD_MARGIN])
    shift = np.clip(me, -lim, lim) - me                  # dribbler inside ...
    shift += np.clip(ball + shift, -lim, lim) - (ball + shift)   # ... and the ball too
    return me + shift, starts.speed[:, None] * u, np.full(len(starts), th), ball + shift


class Simulator:
    """Runs batched rollouts of a `DribbleSkill` against the defender."""

    def __init__(self, skill: DribbleSkill | None = None, config: RolloutConfig = RolloutConfig(),
                 server: ServerParams = DEFAULT_SERVER_PARAMS) -> None:
        self.skill = skill or DribbleSkill()
        self.config = config
        self.server = server

    def run(self, obstacle_xy, starts: StartStates, tables: np.ndarray | None = None,
            seed: int | None = None, record: bool = False) -> RolloutResult:
        """Rollouts for every (plan, start): ``tables`` (P, n, 5) node tables (one plan per
        individual; None: the skill's library) -> R = P * S rollouts, index p * S + s."""
        cfg, sp = self.config, self.server
        pt, dt = self.skill.player_type, cfg.defender_type
        rng = None if seed is None else np.random.default_rng(seed)
        P = 1 if tables is None else len(tables)
        S = len(starts)
        R = P * S
        me0, vel0, body0, ball0 = start_arrays(starts, obstacle_xy, sp)
        ob = np.asarray(obstacle_xy, float).reshape(2)
        th = float(frame_angle(ob))
        axis = np.array([math.cos(th), math.sin(th)])
        table_index = np.repeat(np.arange(P), S)

        me = PlayerState.create(np.tile(me0, (P, 1)), np.tile(vel0, (P, 1)), np.tile(body0, P),
                                sp=sp, ptype=pt)
        to_me = np.arctan2(me0[:, 1] - ob[1], me0[:, 0] - ob[0])
        de = PlayerState.create(np.tile(ob, (R, 1)), np.zeros((R, 2)), np.tile(to_me, P),
                                sp=sp, ptype=dt)
        ball = BallState.create(np.tile(ball0, (P, 1)), np.tile(vel0, (P, 1)))
        frozen = np.zeros(R, dtype=int)                   # defender tackle lock

        outcome = np.zeros(R, dtype=int)
        cause = np.zeros(R, dtype=int)
        cycles = np.full(R, cfg.cycles)
        stamina0 = me.stamina.copy()
        spent = np.zeros(R)
        ball_start = ball.pos @ axis
        progress = np.zeros(R)
        traces = {k: np.full((cfg.cycles + 1, R, 2), np.nan) for k in ("self", "defender", "ball")} \
            if record else {}
        active = np.arange(R)
        period = cfg.view_period
        seen = [ball] * (cfg.reaction_delay + period)      # the defender's view: ball k cycles ago
        phase = (rng.integers(0, period, R) if rng is not None else np.zeros(R, int)) \
            if period > 1 else None
        d_area = dt.player_size + dt.kickable_margin + sp.ball_size

        for t in range(cfg.cycles + 1):
            if record:
                traces["self"][t, active] = me.pos
                traces["defender"][t, active] = de.pos
                traces["ball"][t, active] = ball.pos
            # --- referee: end rollouts that are decided
            gap_b = (ball.pos - de.pos) @ axis
            gap_s = (me.pos - de.pos) @ axis
            near = np.hypot(*(ball.pos - me.pos).T) <= cfg.control_distance
            won = (gap_b >= cfg.pass_distance) & (gap_s >= cfg.pass_distance) & near
            out = ~physics.in_field(ball.pos, sp)
            d_kick = (np.hypot(*(ball.pos - de.pos).T) <= d_area) & (frozen == 0)
            p_tackle = physics.tackle_probability(de, ball, sp)
            try_tackle = (p_tackle >= cfg.tackle_threshold) & (frozen == 0) & ~d_kick
            if cfg.tackle_needs_owner:     # our player's rule: only at an opponent's ball
                owner = np.hypot(*(ball.pos - me.pos).T) <= \
                    pt.player_size + pt.kickable_margin + sp.ball_size + 0.2
                try_tackle &= owner
            if rng is None:
                tackled = try_tackle
            else:
                tackled = try_tackle & (rng.random(len(active)) < p_tackle)
            frozen = np.where(try_tackle & ~tackled, sp.tackle_cycles, np.maximum(frozen - 1, 0))
            lost = out | d_kick | tackled
            done = won | lost
            if t == cfg.cycles:
                done[:] = True
            if done.any():
                idx = active[done]
                outcome[idx] = np.where(won[done], SUCCESS, np.where(lost[done], LOST, TIMEOUT))
                cause[idx] = np.where(lost[done], np.where(out[done], LOST_OUT,
                                      np.where(d_kick[done], LOST_KICK, LOST_TACKLE)), 0)
                cycles[idx] = t
                spent[idx] = stamina0[idx] - me.stamina[done]
                progress[idx] = ball.pos[done] @ axis - ball_start[idx]
                keep = ~done
                active = active[keep]
                if active.size == 0:
                    break
                me, de, ball, frozen = me[keep], de[keep], ball[keep], frozen[keep]
                seen = [b[keep] for b in seen]
                if phase is not None:
                    phase = phase[keep]
            # --- dribbler: the online skill
            # the plan retrieved at the encounter: the obstacle's start (`Encounter`)
            batch = DribbleBatch(me.pos, me.vel, me.body, me.stamina, ball.pos, ball.vel,
                                 de.pos, de.vel, plan_obstacle=np.broadcast_to(ob, de.pos.shape))
            dec = self.skill.decide_batch(batch, tables, table_index[active] if tables is not None
                                          else None, effort=me.effort)
            me, m_acc, b_acc = physics.command_effects(me, ball, dec.kind, dec.arg1, dec.arg2, sp, pt,
                                                      rng)
            # --- defender
            # the ball it believes in: as seen reaction_delay cycles ago (plus, with a see every
            # `period` cycles, the cycles since the last one), carried along its free path
            ages = cfg.reaction_delay if phase is None else \
                view_ages(t, cfg.reaction_delay, period, phase)
            de, d_acc = self._defender(de, believed_ball(seen, ages, sp), ball, frozen, rng)
            (me, de), ball = physics.step_players([me, de], [pt, dt], ball, [m_acc, d_acc], b_acc,
                                                  sp, rng)
            seen = seen[1:] + [ball]
        return RolloutResult(outcome, cause, cycles, spent, progress, traces)

    def _defender(self, de: PlayerState, seen: BallState, ball: BallState, frozen: np.ndarray,
                  rng: np.random.Generator | None) -> tuple[PlayerState, np.ndarray]:
        """The defender's command effects: by ``defender_rule`` (`offline.sim_defender`),
        towards the ball it believes in (``seen``: as it saw it, carried forward along its free
        path); ``ball`` is the true ball."""
        cfg, sp, dt = self.config, self.server, self.config.defender_type
        kind, a1, a2 = move_command(cfg, de, seen, sp)
        kind = np.where(frozen > 0, 0, kind)
        de, acc, _ = physics.command_effects(de, ball, kind, a1, a2, sp, dt, rng)
        return de, acc


def rollout_score(result: RolloutResult, n_plans: int, n_starts: int, cycles: int) -> np.ndarray:
    """Fitness per plan (P,) from its S rollouts, higher is better: success rate first
    (a success scores 1 + 0.25 * the fraction of cycles left), then progress (a failure scores
    up to 0.3 for the metres the ball advanced, 12 m = full)."""
    succ = result.outcome == SUCCESS
    speed_bonus = 0.25 * (1.0 - result.cycles / cycles)
    partial = 0.3 * np.clip(result.progress / 12.0, 0.0, 1.0)
    per = np.where(succ, 1.0 + speed_bonus, partial)
    return per.reshape(n_plans, n_starts).mean(axis=1)


def genome_tables(genomes: np.ndarray) -> np.ndarray:
    """Node tables (P, n, 5) of genomes (P, n, 3) = accel, body_dir, ball_dir (radians)."""
    g = np.asarray(genomes, float)
    return np.stack([g[..., 0], np.cos(g[..., 1]), np.sin(g[..., 1]),
                     np.cos(g[..., 2]), np.sin(g[..., 2])], axis=-1)


class RolloutFitness:
    """The ``rollout`` fitness of a cell: genomes (P, n, 3) -> (P,) by `rollout_score`."""

    def __init__(self, nodes: np.ndarray, obstacle_xy, starts: StartStates | None = None,
                 config: RolloutConfig = RolloutConfig(), params: DribbleParams = DribbleParams(),
                 seed: int | None = None) -> None:
        nodes = np.asarray(nodes, float)
        dummy = TrajectoryPlan(nodes, np.ones(len(nodes)), np.zeros(len(nodes)), np.zeros(len(nodes)))
        self.skill = DribbleSkill(PlanLibrary([obstacle_xy], [dummy]), params)
        self.sim = Simulator(self.skill, config)
        self.obstacle_xy = np.asarray(obstacle_xy, float)
        self.starts = starts or paper_starts()
        self.seed = seed

    def __call__(self, genomes: np.ndarray) -> np.ndarray:
        g = np.asarray(genomes, float)
        res = self.sim.run(self.obstacle_xy, self.starts, genome_tables(g), seed=self.seed)
        return rollout_score(res, len(g), len(self.starts), self.sim.config.cycles)


TRAINING_STARTS_SEED = 1009   # "random" training starts: never the held-out set's seed
VALIDATION_STARTS_SEED = 1019  # the build's validation duels (`offline.evolve_cell`): never
                               # the held-out sets' seeds (2024, 1913) nor the training one


def _mixed_defender_fitness(nodes, obstacle_xy, seed, defenders: list, *, n_starts: int,
                            starts_seed: int, **options):
    """Duels against several fitted defenders: ``n_starts`` split evenly between them (at
    least one each), the k-th defender's starts drawn from ``starts_seed + k`` (its spread
    too), the fitness the mean of theirs, each weighted by its share of the duels."""
    if not defenders or len(set(defenders)) != len(defenders):
        raise ValueError(f"rollout defender list must name distinct defenders, got {defenders!r}")
    k = len(defenders)
    shares = [n_starts // k + (1 if i < n_starts % k else 0) for i in range(k)]
    if min(shares) < 1:
        raise ValueError(f"n_starts {n_starts} is fewer than the {k} defenders")
    parts = [make_rollout_fitness(nodes, obstacle_xy, seed, defender=d, n_starts=n,
                                  starts_seed=starts_seed + i, **options)
             for i, (d, n) in enumerate(zip(defenders, shares))]
    weights = np.array(shares, float) / float(sum(shares))

    def fitness(genomes: np.ndarray) -> np.ndarray:
        return sum(w * np.asarray(f(genomes), float) for w, f in zip(weights, parts))
    return fitness


def make_rollout_fitness(nodes, obstacle_xy, seed: int | None = None, *, cycles: int = 80,
                         starts: str = "paper", n_starts: int = 16, noise: bool = False,
                         defender: str | None = None, starts_seed: int = TRAINING_STARTS_SEED,
                         obstacle_spread=None, start_distance=None, start_lateral=None,
                         **params):
    """The factory `offline.fitness.make_fitness` calls for ``rollout`` and ``mixed``.

    ``cycles``: rollout length; ``starts``: ``"paper"`` (the paper's 8 starts at x = -12),
    ``"random"`` (``n_starts`` drawn like the held-out set but from another seed, so the GA
    never sees the evaluation's starts) or ``"held_out"`` (the evaluation's own, for tests);
    ``noise``: the server's noise on, with ``seed`` (the same noise for every plan of a call:
    comparable; off by default); other keywords are `DribbleParams` fields.

    ``defender``: ``"chaser"`` or ``"player"`` (or a list of both: ``n_starts`` split between
    them, the mean of their fitnesses) plays duels instead (`offline.sim_duels`:
    the real duel set's rules, our full player's brain, the defender fitted to real trials,
    ``RolloutConfig.chaser()`` / ``.player()``), ``n_starts`` duel starts drawn as the
    held-out duel set's but from the training seed (``starts`` and ``cycles`` then unused:
    the duel rules' 100 cycles); None (the default): the rollouts above.

    ``starts_seed``: the seed the drawn starts (``"random"``, duels) come from: the training
    seed by default, `VALIDATION_STARTS_SEED` for the build's validation.

    ``obstacle_spread`` (duels only): (sx, sy) metres, the duels' defenders spread around the
    cell (`offline.sim_duels.spread_obstacles`, offsets from ``starts_seed``); None or 0: all at
    the cell. The build gives half its grid's steps (``"cell"`` in its rollout options).

    ``start_distance`` (lo, hi) and ``start_lateral`` (duels only; metres): how far in front of
    the defender and how far to the side the dribbler starts (None: the held-out set's 6-10 m
    and 1 m, `offline.real.rules.duel_starts`)."""
    if isinstance(defender, (list, tuple)):
        return _mixed_defender_fitness(nodes, obstacle_xy, seed, list(defender), n_starts=n_starts,
                                       noise=noise, starts_seed=starts_seed,
                                       obstacle_spread=obstacle_spread, **params)
    if defender is not None:
        from .real.rules import HELD_OUT_DISTANCE, HELD_OUT_LATERAL, duel_starts
        from .sim_duels import DuelRolloutFitness
        presets = {"chaser": RolloutConfig.chaser, "player": RolloutConfig.player}
        if defender not in presets:
            raise ValueError(f"rollout defender must be 'chaser' or 'player', not {defender!r}")
        from .sim_duels import parse_spread, spread_obstacles
        obstacles = None
        if obstacle_spread is not None and np.any(np.asarray(obstacle_spread, float) != 0):
            obstacles = spread_obstacles(obstacle_xy, n_starts, parse_spread(obstacle_spread),
                                         seed=starts_seed + 1)
        drawn = duel_starts(n_starts, seed=starts_seed,
                            distance=HELD_OUT_DISTANCE if start_distance is None else start_distance,
                            lateral=HELD_OUT_LATERAL if start_lateral is None else start_lateral)
        return DuelRolloutFitness(nodes, obstacle_xy, drawn.starts,
                                  presets[defender](), DribbleParams(**params),
                                  seed=(seed if noise else None), obstacles=obstacles)
    if starts == "paper":
        st = paper_starts()
    elif starts == "random":
        st = held_out_starts(n_starts, seed=starts_seed)
    elif starts == "held_out":
        st = held_out_starts()
    else:
        raise ValueError(f"rollout starts must be 'paper', 'random' or 'held_out', not {starts!r}")
    return RolloutFitness(nodes, obstacle_xy, st, RolloutConfig(cycles=cycles), DribbleParams(**params),
                          seed=(seed if noise else None))
