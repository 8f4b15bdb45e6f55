"""The duel set of issue 13 in the simulator, under the real trials' rules.

`simulate_duels(skill, duels, config)` plays every duel of an `offline.real.rules.Duels` set
(each with its own obstacle) in one batch on `agent.physics`, the dribbler driven as our full
player drives it (`brain_commands`: the skill's ``decide_batch`` with the ball kickable, a shot
near the goal, an intercept without the ball; on the exact state, the defender's body included), the defender
by `offline.sim_defender` with the RolloutConfig's defender parameters (see the presets
`offline.simulate.RolloutConfig.chaser` and ``.player``), and judges them as
`offline.real_trials.run_duel_set` does (`offline.real.rules.DuelConfig`):

- start: the defender standing at the obstacle facing the dribbler, the dribbler standing with
  the ball at its feet (`offline.simulate.start_arrays`), both rested;
- each cycle both decide on the current state (the defender on what it believes,
  `sim_defender.view_ages`), the commands act (kick, dash, turn; a defender tackle succeeds with
  its probability and pushes the ball, and freezes the defender for tackle_cycles - 1 further
  cycles either way), the world moves (noise with ``seed``, collisions);
- after each cycle: LOST (cause LOST_OUT) once the ball is out of the field, LOST (LOST_KICK)
  with the ball within the defender's kickable area, SUCCESS once the ball is ``beyond`` m past
  the defender's START along the duel axis with the dribbler within ``control_distance``;
  TIMEOUT after ``cycles``; ``touched`` when a defender tackle succeeded (touched the ball)
  before the end, so ``strict`` = success without a touch.

Without ``seed`` there is no noise and a tackle succeeds when its probability is at least 0.5.
The frames (N, T+1, F) have the columns of `offline.duel_traces.COLUMNS`, so the real traces'
analysis (`offline.fit_defender`) applies to simulated duels unchanged.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent import physics
from agent.behaviours import BrainParams
from agent.params import DEFAULT_SERVER_PARAMS, ServerParams
from agent.physics import KIND_NONE, BallState, PlayerState
from agent.skills.dribble import DribbleBatch, DribbleSkill
from agent.skills.intercept import go_to, intercept

from .duel_traces import COL, COLUMNS
from .real.rules import DUEL_BRAIN, DuelConfig, DuelResult, Duels
from .sim_defender import believed_ball, move_command, tackle_decision, view_ages
from .simulate import (LOST, LOST_KICK, LOST_OUT, SUCCESS, TIMEOUT, RolloutConfig, StartStates,
                       start_arrays)


@dataclass
class SimDuels:
    """A simulated duel set: the DuelResult and, when recorded, the frames (N, T+1, F) by
    `offline.duel_traces.COLUMNS` and their valid ``length`` (N,)."""

    result: DuelResult
    frames: np.ndarray | None = None
    length: np.ndarray | None = None


def duel_arrays(duels: Duels, sp: ServerParams = DEFAULT_SERVER_PARAMS):
    """Per duel: dribbler position (N, 2), velocity (N, 2), body (N,), ball (N, 2), the duel
    axis (N, 2) and the defender's body facing the dribbler (N,), as `run_duel_set` places
    them."""
    N = len(duels)
    pos, vel, body, ball = (np.zeros((N, 2)), np.zeros((N, 2)), np.zeros(N), np.zeros((N, 2)))
    for i in range(N):
        one = type(duels.starts)(duels.starts.self_pos[i:i + 1], duels.starts.speed[i:i + 1],
                                 duels.starts.ball_offset[i:i + 1])
        p, v, b, bl = start_arrays(one, duels.obstacles[i], sp)
        pos[i], vel[i], body[i], ball[i] = p[0], v[0], b[0], bl[0]
    axis = np.stack([np.cos(body), np.sin(body)], axis=1)
    ob = np.asarray(duels.obstacles, float)
    to_me = np.arctan2(pos[:, 1] - ob[:, 1], pos[:, 0] - ob[:, 0])
    return pos, vel, body, ball, axis, to_me


def _row(me: PlayerState, de: PlayerState, ball: BallState, tackling, kicked) -> np.ndarray:
    n = len(me.body)
    out = np.empty((n, len(COLUMNS)))
    out[:, COL["bx"]:COL["bvy"] + 1] = np.concatenate([ball.pos, ball.vel], axis=1)
    out[:, COL["ax"]:COL["avy"] + 1] = np.concatenate([me.pos, me.vel], axis=1)
    out[:, COL["abody"]] = me.body
    out[:, COL["dx"]:COL["dvy"] + 1] = np.concatenate([de.pos, de.vel], axis=1)
    out[:, COL["dbody"]] = de.body
    out[:, COL["dtackle"]] = tackling
    out[:, COL["akick"]] = kicked
    out[:, COL["dkick"]] = 0.0
    return out


def judge_arrays(ball_pos, dribbler_pos, defender_pos, start_defender, axis,
                 duel: DuelConfig = DuelConfig(), sp: ServerParams = DEFAULT_SERVER_PARAMS,
                 area: float | None = None):
    """`offline.real.rules.judge_duel` on arrays (B, 2): (out, kick, won), (B,) bool each;
    the verdict is LOST_OUT where out, else LOST_KICK where kick, else SUCCESS where won."""
    if area is None:
        from agent.params import DEFAULT_PLAYER_TYPE as _pt
        area = _pt.player_size + _pt.kickable_margin + sp.ball_size
    b = np.asarray(ball_pos, float)
    out = ~physics.in_field(b, sp)
    kick = np.hypot(*(b - defender_pos).T) <= area
    won = (np.einsum("ij,ij->i", b - start_defender, axis) >= duel.beyond) & \
        (np.hypot(*(b - dribbler_pos).T) <= duel.control_distance)
    return out, kick & ~out, won & ~out & ~kick


def brain_commands(skill: DribbleSkill, me: PlayerState, ball: BallState, de: PlayerState,
                   sp: ServerParams = DEFAULT_SERVER_PARAMS, brain: BrainParams = BrainParams(),
                   chase_ball: BallState | None = None, de_area: float | None = None,
                   obstacle_noise: float = 0.0, rng: np.random.Generator | None = None,
                   tables: np.ndarray | None = None, table_index: np.ndarray | None = None,
                   de_frozen: np.ndarray | None = None, plan_obstacle: np.ndarray | None = None):
    """The dribbler's body command (kind, arg1, arg2), (B,) each, as our full player
    (`agent.behaviours.Brain._attack`, play_on) gives it on the exact state: with the ball
    kickable, a full-power shot at (52.5, 5) within ``shoot_distance`` of the goal centre, else
    the skill (the defender as the obstacle within ``dribble_reach`` of the ball, else a virtual
    one ``free_space_ahead`` towards the goal); without it, intercept (the earliest reachable
    point of the ball's path, go_to at full power), facing the ball when there; towards
    ``chase_ball`` when given (the ball it believes in), else the true ball; or a tackle at the
    goal when the defender has the ball (within ``de_area`` + 0.2 m) and the tackle's success
    probability is at least ``brain.tackle_probability``. ``de_frozen`` (B,): the cycles the
    defender cannot act yet after its tackle, as our player tells from its tackle marker
    (`agent.world.ObjectState.frozen`). ``plan_obstacle`` (B, 2): where each duel's plan is
    retrieved (the defender's start, as `agent.skills.dribble.Encounter` keeps it for our
    player, whose duel begins there) when ``brain.plan_at_encounter``; the virtual obstacle's
    plan is read where it is. Returns kind, arg1, arg2, the tackle mask and its
    direction (B,) each (a tackle's kind is KIND_NONE)."""
    pt = skill.player_type
    B = len(me.body)
    kind = np.zeros(B, dtype=np.int64)
    a1, a2 = np.zeros(B), np.zeros(B)
    area = pt.player_size + pt.kickable_margin + sp.ball_size
    rel = ball.pos - me.pos
    kickable = np.hypot(rel[:, 0], rel[:, 1]) <= area
    goal = np.array([sp.pitch_half_length, 0.0])
    to_goal = goal - ball.pos
    shoot = kickable & (np.hypot(to_goal[:, 0], to_goal[:, 1]) < brain.shoot_distance)
    drib = kickable & ~shoot
    if drib.any():
        i = np.flatnonzero(drib)
        ob, ov, obody = de.pos[i].copy(), de.vel[i].copy(), de.body[i].copy()
        if obstacle_noise > 0.0 and rng is not None:     # what its own vision makes of it
            ob += rng.normal(0.0, obstacle_noise, ob.shape)
            ov += rng.normal(0.0, 0.25 * obstacle_noise, ov.shape)
        far = np.hypot(*(ob - ball.pos[i]).T) > brain.dribble_reach
        frozen = None if de_frozen is None else np.where(far, 0, de_frozen[i])
        if far.any():
            ahead = to_goal[i][far] / np.maximum(np.hypot(*to_goal[i][far].T), 1e-6)[:, None]
            ob[far] = ball.pos[i][far] + ahead * brain.free_space_ahead
            ov[far], obody[far] = 0.0, np.nan
        plan_ob = None
        if plan_obstacle is not None and brain.plan_at_encounter:
            plan_ob = np.where(far[:, None], ob, plan_obstacle[i])
        dec = skill.decide_batch(DribbleBatch(me.pos[i], me.vel[i], me.body[i], me.stamina[i],
                                              ball.pos[i], ball.vel[i], ob, ov, obody,
                                              frozen, plan_ob),
                                 tables, None if tables is None else table_index[i],
                                 effort=me.effort[i])
        kind[i], a1[i], a2[i] = dec.kind, dec.arg1, dec.arg2
    if shoot.any():
        i = np.flatnonzero(shoot)
        aim = np.array([sp.pitch_half_length, 5.0]) - ball.pos[i]
        kind[i], a1[i] = physics.KIND_KICK, 100.0
        a2[i] = physics.normalize_angle(np.arctan2(aim[:, 1], aim[:, 0]) - me.body[i])
    # without the ball: tackle when the defender has it (within its kickable area + 0.2 m) and
    # our tackle succeeds with p >= brain.tackle_probability (`Brain._should_tackle`), at the goal
    d_area = de_area if de_area is not None else area
    owner = ~kickable & (np.hypot(*(ball.pos - de.pos).T) <= d_area + 0.2)
    tackle = np.zeros(B, dtype=bool)
    if owner.any():
        tackle = owner & (physics.tackle_probability(me, ball, sp) >= brain.tackle_probability)
    chase = ~kickable & ~tackle
    if chase.any():
        i = np.flatnonzero(chase)
        cb = ball if chase_ball is None else chase_ball
        _, target = intercept(me.pos[i], cb[i], pt, 30, sp)
        k, x1, x2 = go_to(me.pos[i], me.vel[i], me.body[i], target, pt, arrive=0.0, power=100.0)
        there = k == KIND_NONE      # on the point: face the ball
        if there.any():
            r = cb.pos[i] - me.pos[i]
            ang = physics.normalize_angle(np.arctan2(r[:, 1], r[:, 0]) - me.body[i])
            face = np.abs(ang) > math.radians(10)
            k = np.where(there, np.where(face, physics.KIND_TURN, physics.KIND_DASH), k)
            x1 = np.where(there, np.where(face, ang, 0.0), x1)
            x2 = np.where(there, 0.0, x2)
        kind[i], a1[i], a2[i] = k, x1, x2
    tdir = physics.normalize_angle(np.arctan2(goal[1] - me.pos[:, 1], goal[0] - me.pos[:, 0]) - me.body)
    return kind, a1, a2, tackle, tdir


def simulate_duels(skill: DribbleSkill, duels: Duels, config: RolloutConfig | None = None,
                   duel: DuelConfig = DuelConfig(), seed: int | None = None, record: bool = False,
                   server: ServerParams = DEFAULT_SERVER_PARAMS,
                   brain: BrainParams = DUEL_BRAIN, tables: np.ndarray | None = None) -> SimDuels:
    """Every duel once (see the module docstring); ``config`` defaults to
    ``RolloutConfig.chaser()``; only its defender fields are used (the rules are ``duel``'s).
    ``tables`` (P, n, 5) node tables (one plan per individual, `offline.simulate.genome_tables`;
    None: the skill's library): every duel for every plan, P * N duels, index p * N + i."""
    cfg = RolloutConfig.chaser() if config is None else config
    sp = server
    pt, dt = skill.player_type, cfg.defender_type
    rng = None if seed is None else np.random.default_rng(seed)
    P = 1 if tables is None else len(tables)
    T = duel.cycles
    pos0, vel0, body0, ball0, axis, to_me = (np.concatenate([a] * P) for a in duel_arrays(duels, sp))
    ob = np.concatenate([np.asarray(duels.obstacles, float)] * P)
    N = len(ob)
    table_index = np.repeat(np.arange(P), len(duels))
    me = PlayerState.create(pos0, vel0, body0, sp=sp, ptype=pt)
    de = PlayerState.create(ob.copy(), np.zeros((N, 2)), to_me, sp=sp, ptype=dt)
    ball = BallState.create(ball0, vel0)
    area = dt.player_size + dt.kickable_margin + sp.ball_size
    frozen = np.zeros(N, dtype=int)
    m_frozen = np.zeros(N, dtype=int)         # our dribbler's own tackle lock
    tackling = np.zeros(N)
    phase = rng.integers(0, max(1, cfg.view_period), N) if rng is not None else np.zeros(N, int)
    depth = max(cfg.reaction_delay + max(1, cfg.view_period), cfg.dribbler_delay + 1)
    hist_ball = [ball] * depth            # ends with the current ball
    hist_me = [me.pos] * depth

    outcome, cause = np.full(N, TIMEOUT), np.zeros(N, dtype=int)
    cycles, progress = np.full(N, T), np.zeros(N)
    touched = np.zeros(N, dtype=bool)
    x0 = np.einsum("ij,ij->i", ball.pos, axis)
    frames = np.full((N, T + 1, len(COLUMNS)), np.nan) if record else None
    length = np.ones(N, dtype=int) * (T + 1)
    if record:
        frames[:, 0] = _row(me, de, ball, tackling, np.zeros(N))
    active = np.arange(N)
    for t in range(1, T + 1):
        # --- the dribbler: the online skill on the exact state
        chase = believed_ball(hist_ball, cfg.dribbler_delay, sp) if cfg.dribbler_delay else None
        mk, m1, m2, m_tackle, m_tdir = brain_commands(skill, me, ball, de, sp, brain, chase, area,
                                                      cfg.obstacle_noise, rng, tables,
                                                      table_index[active],
                                                      np.maximum(frozen - 1, 0), ob[active])
        m_frozen = np.maximum(m_frozen - 1, 0)
        if cfg.dribbler_miss > 0.0 and rng is not None:   # a cycle lost while chasing
            free = np.hypot(*(ball.pos - me.pos).T) > pt.player_size + pt.kickable_margin + sp.ball_size
            lost_cycle = free & (rng.random(len(active)) < cfg.dribbler_miss)
            m_tackle &= ~lost_cycle
            mk = np.where(lost_cycle, KIND_NONE, mk)
        m_tackle &= m_frozen == 0
        mk = np.where((m_frozen > 0) | m_tackle, KIND_NONE, mk)
        me_before = me
        me, m_acc, b_acc = physics.command_effects(me, ball, mk, m1, m2, sp, pt, rng)
        if m_tackle.any():       # our tackle: succeeds with its probability, freezes us
            pm = physics.tackle_probability(me_before, ball, sp)
            ok = m_tackle & ((rng.random(len(active)) < pm) if rng is not None else (pm >= 0.5))
            b_acc = b_acc + np.where(ok[:, None], physics.tackle_accel(me_before, ball, m_tdir, sp, pt, rng), 0.0)
            m_frozen = np.where(m_tackle, sp.tackle_cycles, m_frozen)
        kicked = (mk == physics.KIND_KICK).astype(float)
        # --- the defender: on the ball it believes in (frozen after a tackle)
        frozen = np.maximum(frozen - 1, 0)
        hold = np.zeros(len(active), dtype=bool)
        if t == 1 and cfg.start_miss > 0.0:       # released a cycle late
            hold = (rng.random(N) < cfg.start_miss) if rng is not None else \
                np.full(N, cfg.start_miss >= 0.5)
        ages = np.minimum(view_ages(t - 1, cfg.reaction_delay, cfg.view_period, phase[active]),
                          depth - 1)
        seen = believed_ball(hist_ball, ages, sp)
        seen_me = np.stack([hist_me[-1 - a][i] for i, a in enumerate(ages)]) if np.any(ages) \
            else hist_me[-1]
        kind, a1, a2 = move_command(cfg, de, seen, sp)
        wants, p, tdir = tackle_decision(cfg, de, ball, seen_me, seen, sp, pt)
        wants &= (frozen == 0) & ~hold
        kind = np.where((frozen > 0) | wants | hold, KIND_NONE, kind)
        de_before = de
        de, d_acc, _ = physics.command_effects(de, ball, kind, a1, a2, sp, dt, rng)
        if wants.any():
            ok = wants & ((rng.random(len(active)) < p) if rng is not None else (p >= 0.5))
            t_acc = physics.tackle_accel(de_before, ball, tdir, sp, dt, rng)
            b_acc = b_acc + np.where(ok[:, None], t_acc, 0.0)
            touched[active[ok]] = True
            frozen = np.where(wants, sp.tackle_cycles, frozen)
        tackling = (frozen > 0).astype(float)
        (me, de), ball = physics.step_players([me, de], [pt, dt], ball, [m_acc, d_acc], b_acc, sp, rng)
        hist_ball = hist_ball[1:] + [ball]
        hist_me = hist_me[1:] + [me.pos]
        if record:
            frames[active, t] = _row(me, de, ball, tackling, kicked)
        # --- the referee
        progress[active] = np.einsum("ij,ij->i", ball.pos, axis[active]) - x0[active]
        out, d_kick, won = judge_arrays(ball.pos, me.pos, de.pos, ob[active], axis[active], duel, sp, area)
        done = out | d_kick | won
        if done.any():
            idx = active[done]
            outcome[idx] = np.where(out[done] | d_kick[done], LOST, SUCCESS)
            cause[idx] = np.where(out[done], LOST_OUT, np.where(d_kick[done], LOST_KICK, 0))
            cycles[idx] = t
            length[idx] = t + 1
            keep = ~done
            active = active[keep]
            if active.size == 0:
                break
            me, de, ball = me[keep], de[keep], ball[keep]
            frozen, tackling, m_frozen = frozen[keep], tackling[keep], m_frozen[keep]
            hist_ball = [h[keep] for h in hist_ball]
            hist_me = [h[keep] for h in hist_me]
    return SimDuels(DuelResult(outcome, cause, cycles, progress, touched), frames, length)


def duel_score(result: DuelResult, n_plans: int, n_duels: int, cycles: int) -> np.ndarray:
    """Fitness per plan (P,) from its duels, as `offline.simulate.rollout_score`: a success
    scores 1 + 0.25 * the fraction of cycles left, a failure up to 0.3 for the metres the ball
    advanced along the duel axis (12 m = full)."""
    succ = result.outcome == SUCCESS
    per = np.where(succ, 1.0 + 0.25 * (1.0 - result.cycles / cycles),
                   0.3 * np.clip(result.progress / 12.0, 0.0, 1.0))
    return per.reshape(n_plans, n_duels).mean(axis=1)


def parse_spread(value) -> tuple[float, float]:
    """``obstacle_spread`` as (sx, sy) metres: a number for both or two numbers, >= 0."""
    try:
        v = np.atleast_1d(np.asarray(value, dtype=float))
    except (TypeError, ValueError):
        v = np.full(3, np.nan)                  # not numbers: the error below
    if v.shape == (1,):
        v = np.repeat(v, 2)
    if v.shape != (2,) or not np.isfinite(v).all() or (v < 0).any():
        raise ValueError(f"rollout obstacle_spread must be one or two numbers >= 0 (metres), "
                         f"got {value!r}")
    return float(v[0]), float(v[1])


def spread_obstacles(obstacle_xy, n: int, spread, seed: int) -> np.ndarray:
    """n defender field positions (n, 2) around a cell's ``obstacle_xy``: offsets uniform in
    [-sx, sx] x [-sy, sy] (``spread`` (sx, sy), metres; drawn from ``seed``: the same offsets
    for every cell), clipped to where the duel sets put the defender (`DUEL_X_RANGE`,
    `DUEL_Y_RANGE`). A plan plays wherever the library's blend gives it weight, not only at its
    cell: trained there, it is judged where it will play (and a cell beyond the duel sets'
    range, x = +-45, plays at their edge, not with a dribbler starting off the field)."""
    from .real.rules import DUEL_X_RANGE, DUEL_Y_RANGE
    sx, sy = (float(v) for v in spread)
    u = np.random.default_rng(seed).uniform(-1.0, 1.0, size=(n, 2))
    pos = np.asarray(obstacle_xy, float) + u * np.array([sx, sy])
    pos[:, 0] = np.clip(pos[:, 0], *DUEL_X_RANGE)
    pos[:, 1] = np.clip(pos[:, 1], *DUEL_Y_RANGE)
    return pos


class DuelRolloutFitness:
    """A cell's rollout fitness in duel mode: genomes (P, n, 3) -> (P,) by `duel_score` over
    duels against the obstacle at ``obstacle_xy`` with the real duel set's rules and a fitted
    defender (``config``: `RolloutConfig.chaser()` or ``.player()``). ``starts``: plan-frame
    duel starts, by default 16 drawn as `offline.real.rules.duel_starts` draws them but from
    the training seed (never the held-out set's). ``seed``: the noise (the same for every plan
    of a call). ``obstacles`` (N, 2): the duels' defender field positions (None: all at
    ``obstacle_xy``; see `spread_obstacles`)."""

    def __init__(self, nodes, obstacle_xy, starts: StartStates | None = None,
                 config: RolloutConfig | None = None, params=None, seed: int | None = None,
                 duel: DuelConfig = DuelConfig(), obstacles: np.ndarray | None = None) -> None:
        from plans import PlanLibrary, TrajectoryPlan
        from agent.skills.dribble import DribbleParams
        from .real.rules import duel_starts
        from .simulate import TRAINING_STARTS_SEED
        nodes = np.asarray(nodes, float)
        dummy = TrajectoryPlan(nodes, np.ones(len(nodes)), np.zeros(len(nodes)), np.zeros(len(nodes)))
        self.skill = DribbleSkill(PlanLibrary([obstacle_xy], [dummy]), params or DribbleParams())
        self.obstacle_xy = np.asarray(obstacle_xy, float)
        self.starts = starts if starts is not None else duel_starts(16, seed=TRAINING_STARTS_SEED).starts
        if obstacles is None:
            obstacles = np.tile(self.obstacle_xy, (len(self.starts), 1))
        obstacles = np.asarray(obstacles, float)
        if obstacles.shape != (len(self.starts), 2):
            raise ValueError(f"obstacles must be ({len(self.starts)}, 2) field positions, one a "
                             f"duel start, got shape {obstacles.shape}")
        self.duels = Duels(obstacles, self.starts)
        self.config = RolloutConfig.chaser() if config is None else config
        self.duel = duel
        self.seed = seed

    def __call__(self, genomes: np.ndarray) -> np.ndarray:
        from .simulate import genome_tables
        g = np.asarray(genomes, float)
        res = simulate_duels(self.skill, self.duels, self.config, self.duel, seed=self.seed,
                             tables=genome_tables(g)).result
        return duel_score(res, len(g), len(self.duels), self.duel.cycles)
