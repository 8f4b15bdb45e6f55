"""What a player does each cycle, by play mode: the team behaviour around the dribble skill.

`Brain.decide(world)` returns the cycle's commands: exactly one body command (move, dash,
turn, kick, catch), plus a turn_neck and, when the view width should change, a change_view.
Our frame: every player attacks +x (the world model mirrors the right side); ``move``
coordinates are the server's own-side ones, which are the same thing.

- before kick-off and after a goal: ``move`` to the formation position once, then face the ball;
- play_on, ball kickable: the goalie catches a ball in its penalty area; in shooting range
  (``shoot_distance`` from the goal) shoot at the far post side; with an opponent within the
  plan's reach dribble past it with the plan skill; otherwise dribble on with the same skill
  (its plan is read far from any obstacle: straight and fast); the plan is retrieved where the
  opponent was met (`agent.skills.dribble.Encounter`: the paper's "by encountering any
  obstacle, desired trajectory plan will be retrieved") and kept for the duel
  (``plan_at_encounter``; False: re-blended at the opponent's position every cycle);
- play_on, ball not kickable: tackle when an opponent has the ball and the tackle would succeed
  with probability >= 0.8; otherwise the teammate who reaches the ball first (by the physics model's
  reach bound) intercepts it, the others hold their formation position (shifted with the ball);
  the goalie guards the goal mouth;
- set plays: our kick-off, kick-in, corner, goal kick, free kicks: the nearest player goes to
  the ball and kicks it forward; theirs: everyone holds formation, keeping 9.15 m off the ball.
- the view: narrow (a see every cycle) while dribbling, shooting or intercepting with an
  opponent within ``duel_reach`` of the ball (a duel), normal otherwise (also in a duel whose
  opponent, not seen for some cycles, is counted as near as it may have run since: looked
  for in the wider cone); the neck then follows
  `DribbleSkill.turn_neck` (the opponent in view, the ball near enough to be seen anyway), else
  looks at the ball.
- the opponent's tackles: how often each opponent tackles where its tackle would succeed is
  learned from what the player sees (`agent.world.tackle_rates.TackleRates`) and handed to
  the dribble skill (``DribbleState.obstacle_tackle_rate``), whose tackle counter bets on a
  tackle only as far as that opponent makes them; so is where its tackles send the ball
  (``DribbleState.obstacle_push_model``: the chaser's rule or HELIOS base's, by the pushes
  seen), which the counter kick answers.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent import physics
from agent.commands import Catch, ChangeView, Command, Dash, Kick, Move, Tackle, Turn, TurnNeck
from agent.physics import KIND_DASH, KIND_TURN, BallState, PlayerState
from agent.skills.dribble import DribbleSkill, DribbleState, Encounter
from agent.skills.intercept import go_to, intercept
from agent.world import ObjectState, WorldModel
from agent.world.tackle_rates import TackleRates
from agent.world.objects import FORGET_CONFIDENCE
from agent.world.see import HALF_VIEW

#: 4-4-2 kick-off positions (own half, our frame), by uniform number; 1 is the goalie.
FORMATION = {1: (-50.0, 0.0), 2: (-36.0, -20.0), 3: (-38.0, -7.0), 4: (-38.0, 7.0),
             5: (-36.0, 20.0), 6: (-22.0, -22.0), 7: (-24.0, -8.0), 8: (-24.0, 8.0),
             9: (-22.0, 22.0), 10: (-8.0, -6.0), 11: (-8.0, 6.0)}
GOAL = np.array([52.5, 0.0])
OWN_GOAL = np.array([-52.5, 0.0])
#: play modes that are a fault of the side they name (the other side gets the ball)
FAULT_MODES = ("offside", "foul_charge", "foul_push", "foul_multiple_attack", "foul_ballout",
               "back_pass", "free_kick_fault", "catch_fault", "illegal_defense")
STOP_MODES = ("before_kick_off", "time_over", "first_half_over", "pause", "human_judge")


@dataclass(frozen=True)
class BrainParams:
    """Team-behaviour knobs (metres unless said)."""

    shoot_distance: float = 20.0     # shoot when the goal centre is nearer than this
    dribble_reach: float = 14.0      # an opponent nearer than this to the ball is the obstacle
    free_space_ahead: float = 25.0   # the virtual obstacle ahead when no opponent is near
    set_play_kick_power: float = 70.0
    formation_ball_shift: float = 0.5   # formation x follows the ball by this fraction
    low_stamina: float = 3500.0      # below: holding players dash at half power
    tackle_probability: float = 0.8  # tackle an opponent's ball when at least this likely
    dribble_view: str = "narrow"     # view width while dribbling (narrow: a see every cycle)
    duel_reach: float = 6.0          # an opponent this near the ball we chase: a duel (see below)
    plan_at_encounter: bool = True   # the plan retrieved where the obstacle was met (see below)


def ball_owner_is_us(world: WorldModel) -> bool | None:
    """Whose ball the current set play is: True ours, False theirs, None no set play side."""
    mode = world.play_mode
    side = world.play_mode_side()
    if side is None:
        return None
    ours = side == "our"
    return (not ours) if mode.rsplit("_", 1)[0] in FAULT_MODES else ours


class Brain:
    """The per-cycle decision of one player (the world model does the seeing)."""

    def __init__(self, skill: DribbleSkill, params: BrainParams = BrainParams(),
                 goalie: bool = False) -> None:
        self.skill = skill
        self.params = params
        self.goalie = goalie
        self._moved_for: tuple[str, int] | None = None
        self._dribbled: DribbleState | None = None
        self.last_action = ""
        self._chasing_in_duel = False   # intercepting with an opponent within duel_reach
        self._looking_for = False       # ... only as far as it may have run unseen
        self.encounter = Encounter()    # where this duel's plan is retrieved
        self.tackle_rates = TackleRates()   # how often each opponent tackles where it could

    # ------------------------------------------------------------------ entry

    def decide(self, world: WorldModel) -> list[Command]:
        """The commands of this cycle (one body command first)."""
        self._chasing_in_duel = self._looking_for = False
        if world.play_mode == "play_on" and world.ball is not None:
            self.tackle_rates.observe(world)
        body = self._body(world)
        out = [body]
        neck = self._neck(world, body)
        if neck is not None:
            out.append(neck)
        duel = self.last_action in ("dribble", "shoot") or self._chasing_in_duel
        want = self.params.dribble_view if duel and not self._looking_for else "normal"
        if world.me.view_width != want and world.sense is not None:
            out.append(ChangeView(want))
        return out

    # ------------------------------------------------------------------ body

    def _body(self, world: WorldModel) -> Command:
        mode = world.play_mode
        unum = world.unum or 1
        if mode != "play_on":           # a stop or a set play ends the duel
            self.encounter.reset()
        if mode in STOP_MODES or mode.startswith("goal_l") or mode.startswith("goal_r"):
            key = (mode, world.score_ours + world.score_theirs)
            home = FORMATION[1] if self.goalie else FORMATION.get(unum, FORMATION[11])
            if self._moved_for != key or np.hypot(*(world.me.pos - home)) > 1.0:
                self._moved_for = key
                self.last_action = "move"
                return Move(*home)
            return self._face_ball(world)
        ball = world.ball
        if _lost(ball):
            self.last_action = "search"
            return Turn(math.radians(60))
        owner = ball_owner_is_us(world)
        if mode == "play_on" or mode == "drop_ball" or owner is True:
            return self._attack(world, set_play=(mode != "play_on" and owner is True))
        return self._hold(world, keep_off_ball=True)

    def _attack(self, world: WorldModel, set_play: bool) -> Command:
        me, ball, pt, sp = world.me, world.ball, world.player_type, world.server_params
        rel = ball.pos - me.pos
        dist = float(np.hypot(*rel))
        kickable = dist <= pt.player_size + pt.kickable_margin + sp.ball_size
        if self.goalie and not set_play and self._catchable(world, dist, rel):
            self.last_action = "catch"
            return Catch(_wrap(math.atan2(rel[1], rel[0]) - me.body))
        if kickable:
            if set_play:
                self.last_action = "set_play_kick"
                return self._kick_towards(world, GOAL, self.params.set_play_kick_power)
            if self.goalie:
                self.last_action = "clear"
                side = 1.0 if ball.y >= 0 else -1.0
                return self._kick_towards(world, np.array([ball.x + 30.0, side * 25.0]), 100.0)
            to_goal = GOAL - ball.pos
            if np.hypot(*to_goal) < self.params.shoot_distance:
                self.last_action = "shoot"
                return self._shoot(world)
            self.last_action = "dribble"
            self._dribbled = self._dribble_state(world)   # the neck looks by the same state
            return self.skill.decide(self._dribbled)
        if not set_play and self._should_tackle(world):
            self.last_action = "tackle"
            to_goal = GOAL - me.pos
            return Tackle(_wrap(math.atan2(to_goal[1], to_goal[0]) - me.body))
        target = self._first_to_ball(world)
        if target is not None or (set_play and self._nearest_to_ball(world)):
            self.last_action = "intercept"
            ob = world.obstacle(min_conf=0.1)
            duel = None if ob is None else self._duel(world, ob)
            if duel is not None:
                self._chasing_in_duel = True      # the neck keeps the opponent in view
                self._looking_for = duel == "unseen"
                self._dribbled = self._dribble_state(world)
            return self._intercept(world, target)
        return self._hold(world, keep_off_ball=False)

    def _duel(self, world: WorldModel, ob: ObjectState) -> str | None:
        """"near" when the opponent ``ob``'s estimate is within ``duel_reach`` of the ball;
        "unseen" when only the run it may have made since it was last seen (player_speed_max
        a cycle) brings it there: a defender unseen behind us (beyond visible_distance,
        outside the cone), to be looked for in the normal view's wider cone where the ball
        alone would keep it out of view for good; None otherwise."""
        d = float(np.hypot(*(ob.pos - world.ball.pos)))
        if d <= self.params.duel_reach:
            return "near"
        run = world.player_type.player_speed_max * ob.age(world.time)
        return "unseen" if d - run <= self.params.duel_reach else None

    def _should_tackle(self, world: WorldModel) -> bool:
        """An opponent has the ball within its kickable area and our tackle would succeed with
        probability >= ``tackle_probability``."""
        ball, sp = world.ball, world.server_params
        area = world.player_type.kickable_area(sp)
        if not any(np.hypot(*(p.pos - ball.pos)) <= area + 0.2 for p in world.opponents(0.3)):
            return False
        me = world.me
        player = PlayerState.create(me.pos, me.vel, me.body, sp=sp, ptype=world.player_type)
        p = float(physics.tackle_probability(player, BallState.create(ball.pos, ball.vel), sp))
        return p >= self.params.tackle_probability

    def _hold(self, world: WorldModel, keep_off_ball: bool) -> Command:
        """Go to (and face the ball at) the formation position shifted with the ball."""
        me, ball = world.me, world.ball
        target = self._formation_target(world)
        if keep_off_ball and ball is not None:
            away = target - ball.pos
            d = float(np.hypot(*away))
            if d < 9.5:
                target = ball.pos + (away / max(d, 1e-6)) * 9.5
        if self.goalie and ball is not None:
            target = np.array([-50.0, float(np.clip(ball.y * 0.25, -6.0, 6.0))])
        self.last_action = "hold"
        power = 50.0 if me.stamina < self.params.low_stamina else 80.0
        return self._go(world, target, power, arrive=1.5) or self._face_ball(world)

    # ------------------------------------------------------------------ pieces

    def _formation_target(self, world: WorldModel) -> np.ndarray:
        home = np.array(FORMATION.get(world.unum or 11, FORMATION[11]))
        if world.ball is None:
            return home
        shift = self.params.formation_ball_shift * world.ball.x
        return np.array([np.clip(home[0] + shift + 10.0, -50.0, 45.0), home[1] + 0.2 * world.ball.y])

    def _go(self, world: WorldModel, target: np.ndarray, power: float, arrive: float) -> Command | None:
        me = world.me
        kind, a1, a2 = go_to(me.pos[None], me.vel[None], np.array([me.body]), target[None],
                             world.player_type, arrive=arrive, power=power)
        if kind[0] == KIND_TURN:
            return Turn(float(a1[0]))
        if kind[0] == KIND_DASH:
            return Dash(float(a1[0]), float(a2[0]))
        return None

    def _face_ball(self, world: WorldModel) -> Command:
        me, ball = world.me, world.ball
        if ball is None:
            return Turn(math.radians(60))
        ang = _wrap(math.atan2(ball.y - me.y, ball.x - me.x) - me.body)
        return Turn(ang) if abs(ang) > math.radians(10) else Dash(0.0)

    def _intercept(self, world: WorldModel, target: np.ndarray | None = None) -> Command:
        """Go for the ball's interception point ``target`` (2,) (None: computed here)."""
        if target is None:
            _, target = self._reach_cycles(world, world.me.pos[None])
            target = target[0]
        return self._go(world, target, 100.0, arrive=0.0) or self._face_ball(world)

    def _reach_cycles(self, world: WorldModel, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The cycles (B,) players at ``pos`` (B, 2) need to intercept the ball, and where
        (B, 2) (`agent.skills.intercept.intercept`, 30 cycles)."""
        ball = world.ball
        b = BallState.create(np.repeat(ball.pos[None], len(pos), 0), np.repeat(ball.vel[None], len(pos), 0))
        return intercept(pos, b, world.player_type, 30, world.server_params)

    def _first_to_ball(self, world: WorldModel) -> np.ndarray | None:
        """Our interception point (2,) when no teammate (the goalie only for a goalie) gets
        the ball sooner, else None (a goalie: also None out of its catchable zone)."""
        if self.goalie and not self._catchable_zone(world):
            return None
        mates = [p.pos for p in world.teammates(min_conf=0.2) if not p.goalie or self.goalie]
        k, target = self._reach_cycles(world, np.array([world.me.pos] + mates))
        return target[0] if k[0] <= k.min() else None

    def _nearest_to_ball(self, world: WorldModel) -> bool:
        b = world.ball.pos
        mine = np.hypot(*(world.me.pos - b))
        return all(np.hypot(*(p.pos - b)) >= mine for p in world.teammates(min_conf=0.2))

    def _catchable_zone(self, world: WorldModel) -> bool:
        b = world.ball
        return b.x < -52.5 + 16.5 and abs(b.y) < 20.16

    def _catchable(self, world: WorldModel, dist: float, rel: np.ndarray) -> bool:
        sp = world.server_params
        return world.play_mode == "play_on" and self._catchable_zone(world) and \
            dist <= math.hypot(sp.catchable_area_l, sp.catchable_area_w / 2)

    def _kick_towards(self, world: WorldModel, target: np.ndarray, power: float) -> Kick:
        me = world.me
        d = target - world.ball.pos
        return Kick(power, _wrap(math.atan2(d[1], d[0]) - me.body))

    def _shoot(self, world: WorldModel) -> Kick:
        """Full power at the goal, 5 m off the centre on the side away from their goalie."""
        keeper = [p for p in world.opponents() if p.goalie]
        aim_y = 5.0 if not keeper or keeper[0].y < 0 else -5.0
        return self._kick_towards(world, np.array([52.5, aim_y]), 100.0)

    def _dribble_state(self, world: WorldModel) -> DribbleState:
        me, ball = world.me, world.ball
        ob = world.obstacle(min_conf=0.1)
        frozen, tackles, pushes = 0, 1.0, 0
        plan_ob = None
        if ob is not None and np.hypot(*(ob.pos - ball.pos)) <= self.params.dribble_reach:
            ob_pos, ob_vel, ob_body = ob.pos, ob.vel, ob.body
            frozen = ob.frozen(world.time, world.server_params.tackle_cycles)
            tackles = self.tackle_rates.rate(ob.unum, TackleRates.tackle_p(world, ob))
            pushes = self.tackle_rates.push_model(ob.unum)
            if self.params.plan_at_encounter:
                plan_ob = self.encounter.plan_obstacle(world.time, ob.pos, me.pos, ob.unum,
                                                       ob.seen_time)
        else:   # free space: a virtual obstacle far ahead, the plan reads straight and fast
            # (the encounter is kept: the same opponent met again within its gap is the same
            # duel; one lost from view for a few cycles comes back as the obstacle)
            ahead = GOAL - ball.pos
            ahead = ahead / max(np.hypot(*ahead), 1e-6)
            ob_pos, ob_vel = ball.pos + ahead * self.params.free_space_ahead, np.zeros(2)
            ob_body = None
        return DribbleState(me.pos, me.vel, me.body, me.stamina, ball.pos, ball.vel, ob_pos,
                            ob_vel, world.player_type, me.neck, ob_body, frozen, plan_ob,
                            tackles, pushes)

    # ------------------------------------------------------------------ neck

    def _neck(self, world: WorldModel, body: Command) -> TurnNeck | None:
        """This cycle's turn_neck, aimed from the body as ``body`` (this cycle's body command)
        leaves it: the neck is relative to the body, and a turn moves the view cone with it."""
        me, ball = world.me, world.ball
        sp = world.server_params
        if _lost(ball):     # not where it was thought: the estimate is no direction to look
            target = 0.0 if me.neck < 0 else -1.0   # sweep
            return TurnNeck(_clip(target * sp.maxneckang, sp) - me.neck)
        if self.last_action == "dribble" or self._chasing_in_duel:
            return self.skill.turn_neck(self._dribbled, 2.0 * HALF_VIEW[world.me.view_width], body)
        turned = physics.body_after(me.body, me.vx, me.vy, body, sp, world.player_type)
        ang = _wrap(math.atan2(ball.y - me.y, ball.x - me.x) - turned)
        return TurnNeck(_clip(ang, sp) - me.neck)


def _lost(ball: ObjectState | None) -> bool:
    """No ball, or one whose estimate says nothing any more (its confidence below
    FORGET_CONFIDENCE: unseen long, or missing from a see that should have shown it)."""
    return ball is None or ball.conf < FORGET_CONFIDENCE


def _clip(a: float, sp) -> float:
    return min(max(a, sp.minneckang), sp.maxneckang)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
