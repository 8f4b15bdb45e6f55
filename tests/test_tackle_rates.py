"""How often an opponent tackles where it could (agent.world.tackle_rates), what the Brain
hands the skill of it, and what the tackle counter makes of it."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent.behaviours import Brain
from agent.commands import Kick
from agent.params import DEFAULT_PLAYER_TYPE as PT, DEFAULT_SERVER_PARAMS as SP
from agent.skills.dribble import DribbleBatch, DribbleParams, DribbleSkill, DribbleState
from agent.skills.duel import DuelParams, DuelPlanner
from agent.world import ObjectState, WorldModel
from agent.skills.duel.tackle_push import PUSH_OUT_OF_REACH, PUSH_TOWARDS_GOAL
from agent.world.tackle_rates import PRIOR, TackleRates

# the dribbler at the origin facing +x, the ball at its feet; the defender 1.9 m ahead facing
# it: its tackle would succeed with p ~ 0.88 (the 0.8-0.9 bin)
ME, BALL, DEF = (0.0, 0.0), (0.5, 0.05), (1.9, 0.1)


def world(t: int, tackling: bool = False, marked: bool = True, ball=BALL,
          push: tuple[float, float] | None = None) -> WorldModel:
    w = WorldModel("Us")
    if push is not None:                 # the ball seen off its prediction by this step
        w.ball_push = (t, push[0], push[1])
    w.side, w.unum, w.play_mode, w.time = "l", 7, "play_on", t
    w.me.x, w.me.y, w.me.body, w.me.pos_time = ME[0], ME[1], 0.0, t
    w.ball = ObjectState(ball[0], ball[1], seen_time=t)
    de = ObjectState(DEF[0], DEF[1], -0.3, 0.0, seen_time=t, side="their", unum=4, body=math.pi,
                     marked_time=t if marked else None)
    de.observe_tackle(tackling, t, SP.tackle_cycles)
    w.players = [de]
    return w


class Session:
    """One opponent followed over cycles: each cycle a fresh world, the opponent as seen."""

    def __init__(self) -> None:
        self.rates, self.t = TackleRates(), 10

    def cycle(self, **kw) -> None:
        self.t += 1
        self.rates.observe(world(self.t, **kw))


def test_an_opponent_not_yet_watched_is_taken_to_tackle():
    r = TackleRates()
    assert r.rate(4, 0.88) == 1.0 and r.rate(None, 0.88) == 1.0 and r.rate(4, 0.3) == 1.0
    assert TackleRates.tackle_p(world(0), world(0).players[0]) == pytest.approx(0.88, abs=0.02)


def test_opportunities_without_a_tackle_bring_the_rate_down_in_their_bin_only():
    s = Session()
    for _ in range(10):
        s.cycle()                      # an opportunity, resolved next cycle: no tackle
    assert s.rates.counts(4)[3] == (9, 0)           # the last one waits for its next cycle
    assert s.rates.rate(4, 0.85) == pytest.approx(PRIOR / (9 + PRIOR))
    assert s.rates.rate(4, 0.95) == 1.0 and s.rates.rate(4, 0.55) == 1.0
    assert s.rates.rate(5, 0.85) == 1.0             # another opponent


def test_a_tackle_marker_the_next_cycle_counts_as_a_tackle():
    s = Session()
    s.cycle()
    s.cycle(tackling=True)             # seen tackling: it tackled the cycle before
    assert s.rates.counts(4)[3] == (1, 1)
    assert s.rates.rate(4, 0.85) == 1.0


def test_what_is_not_an_opportunity_or_not_seen_is_not_counted():
    s = Session()
    s.cycle()
    s.cycle(marked=False)              # the next cycle out of the view cone: dropped
    s.cycle(ball=(3.0, 0.0))           # the ball not at our feet: no opportunity
    s.cycle()
    assert s.rates.counts(4)[3] == (0, 0)
    s.cycle(tackling=True)             # counted: tackled
    s.cycle(tackling=True)             # frozen by its tackle: no opportunity
    s.cycle()                          # ... so none to resolve here
    assert s.rates.counts(4)[3] == (1, 1)


def test_the_brain_hands_the_skill_the_rate_it_learned():
    b = Brain(DribbleSkill())
    for t in range(11, 31):
        w = world(t)
        b.decide(w)
    state = b._dribble_state(world(31))
    assert state.obstacle_tackle_rate == pytest.approx(PRIOR / (19 + PRIOR))
    assert Brain(DribbleSkill())._dribble_state(world(31)).obstacle_tackle_rate == 1.0


def test_the_counter_bets_on_a_tackle_only_as_far_as_it_comes():
    """An opponent that does not tackle: no counter kick, the courses decide (as with the
    counter off); one that always does: the counter as before; in a batch the same."""
    s = DribbleState(ME, (0.0, 0.0), 0.0, 8000.0, BALL, (0.0, 0.0), DEF, (-0.3, 0.0),
                     obstacle_body=math.pi)
    skill = DribbleSkill()
    off = DribbleSkill(params=DribbleParams(duel=DuelParams(counter=False)))
    always = skill.decide(s)
    assert isinstance(always, Kick) and always != off.decide(s)
    never = DribbleState(**{**s.__dict__, "obstacle_tackle_rate": 0.0})
    assert skill.decide(never) == off.decide(s)
    assert skill.decide(DribbleState(**{**s.__dict__, "obstacle_tackle_rate": 1.0})) == always
    batch = skill.decide_batch(DribbleBatch.of([s, never]))
    assert batch.command(0) == always and batch.command(1) == off.decide(s)
    pl = DuelPlanner(DuelParams(), SP, PT)
    d = pl._defender(np.array([DEF[0]]), np.array([DEF[1]]), np.array([-0.3]), np.zeros(1),
                     np.array([math.pi]))
    bx, by = np.array([BALL[0]]), np.array([BALL[1]])
    assert pl.tackle_expected(bx, by, d)[0][0]
    assert not pl.tackle_expected(bx, by, d, tackle_rate=np.array([0.5]))[0][0]


@pytest.mark.parametrize("bad", [-0.1, 1.5, float("nan"), float("inf"), None, "often"])
def test_a_bad_tackle_rate_is_refused_naming_the_field(bad):
    s = DribbleState(ME, (0.0, 0.0), 0.0, 8000.0, BALL, (0.0, 0.0), DEF,
                     obstacle_tackle_rate=bad)
    with pytest.raises(ValueError, match="obstacle_tackle_rate"):
        DribbleSkill().decide(s)
    if isinstance(bad, float):
        good = DribbleState(ME, (0.0, 0.0), 0.0, 8000.0, BALL, (0.0, 0.0), DEF)
        batch = DribbleBatch.of([good, good])
        batch = DribbleBatch(**{**batch.__dict__,
                                "obstacle_tackle_rate": np.array([1.0, bad])})
        with pytest.raises(ValueError, match=r"obstacle_tackle_rate\[1\]"):
            DribbleSkill().decide_batch(batch)


def _model_push(model: int) -> tuple[float, float]:
    """The push (m, one cycle's step) push model ``model`` gives at the test's geometry."""
    from agent.skills.duel.tackle_push import tackle_push
    one = [np.array([v], float) for v in (DEF[0], DEF[1], math.pi, BALL[0], BALL[1], 0.0, 0.0,
                                           ME[0], ME[1], 0.0, 0.0)]
    px, py = tackle_push(np.array([model]), *one, SP, PT, PT)
    return float(px[0]), float(py[0])


def test_a_push_of_the_ball_counts_as_a_tackle_even_without_a_marker():
    """A foul that touches leaves no tackle marker (the fouler is free at once): the ball's
    push the next cycle resolves the opportunity as a tackle, seen or not; a small step is
    no push."""
    s = Session()
    s.cycle()                                        # an opportunity (each one below too)
    s.cycle(marked=False, push=(-2.0, 1.0))
    assert s.rates.counts(4)[3] == (1, 1)
    s.cycle()
    s.cycle(marked=False, push=(-0.1, 0.1))          # not a push, not seen: dropped
    assert s.rates.counts(4)[3] == (1, 1)
    s.cycle()
    s.cycle(marked=False, push=(math.nan, math.nan))  # gone where every see would show it
    assert s.rates.counts(4)[3] == (2, 2)


@pytest.mark.parametrize("model", [PUSH_TOWARDS_GOAL, PUSH_OUT_OF_REACH])
def test_the_pushes_seen_tell_which_rule_the_opponents_tackles_follow(model):
    """Pushes along what one push model gives are fitted to it, and push_model then answers
    it; before any push (and on a tie) the chaser's rule."""
    s = Session()
    assert s.rates.push_model(4) == PUSH_TOWARDS_GOAL
    step = _model_push(model)
    other = _model_push(1 - model)
    assert abs(math.remainder(math.atan2(step[1], step[0]) - math.atan2(other[1], other[0]),
                              math.tau)) > math.radians(20)     # the rules differ here
    s.cycle()
    for _ in range(3):
        s.cycle(push=step)
    assert s.rates.push_model(4) == model and s.rates.fits(4)[model] == 3
    assert s.rates.push_model(5) == PUSH_TOWARDS_GOAL           # another opponent


def test_the_brain_hands_the_skill_the_opponents_push_model():
    b = Brain(DribbleSkill())
    step = _model_push(PUSH_OUT_OF_REACH)
    for t in range(11, 15):
        w = world(t, push=step if t > 11 else None)
        b.decide(w)
    assert b.tackle_rates.push_model(4) == PUSH_OUT_OF_REACH
    assert b._dribble_state(world(15)).obstacle_push_model == PUSH_OUT_OF_REACH
