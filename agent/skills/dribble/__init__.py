"""The plan dribble skill: trajectory plan -> one dash, turn or kick per cycle.

Importable by a team code base; it opens no socket. Each cycle (Section IV of the paper):

1. blend the library for the obstacle position (``plan_obstacle``: where the obstacle was met,
   `Encounter`) and read the plan, placed at the obstacle, at the dribbler's plan-frame
   position (Delaunay twice, eq. 1): ``accel`` (fraction of the maximum dash acceleration),
   ``body_dir`` (plan frame) and ``ball_dir`` (relative to the body);
2. build a small set of candidate body commands: dashes (powers x directions), turns (to the
   plan's body direction, to the ball) and kicks that put the ball where the plan wants it
   relative to the body when the dribbler, dashing as the plan asks, meets it again 1..N cycles
   later ("kick ahead, then dash");
3. predict the next state of every candidate with the rcssserver physics model (the cores of
   `agent.physics`, combined as `agent.physics.apply_commands` combines them) and score it
   against the plan: body direction error, acceleration error, ball direction at the next touch; a kick earns a tempo reward per cycle
   the ball runs ahead; control is a hard constraint (the ball must be kickable again within
   ``control_cycles``, judged by a reachability bound, and stay in the field), danger a soft
   one (the obstacle's reach to the ball before the next touch);
4. return the cheapest candidate.

`decide_batch` does this for B states at once (the offline simulator uses it); `decide` does it
for one state. Both run the same functions (`_candidates`, `_dash_effect`, `_turn_effect`,
`_kick_effect`, `_inc_player`, `_inc_ball`, `_move`, `_plan_cost`, `_ball_cycle`,
`_control_cost`, and the physics cores they call), written once against an
`agent.xp` namespace: numpy arrays (C candidates x B states) for a batch, Python floats (one
candidate at a time) for one state, where numpy's per-call cost would dominate. The drivers
differ only in how they lay the candidates out; the values are the same (tested). Field frame,
metres, metres per cycle, radians.

The modules, by job (each imports only those above it):

- `state`: the input, `DribbleState` and `DribbleBatch`; `params`: `DribbleParams`;
  `encounter`: `Encounter`, where the plan is retrieved (per player, kept by the team code);
  `decision`: the output, `Decision` and the wire command;
- `constants`: what is precomputed per player type (`_TypeConstants`);
- the shared logic, floats or arrays: `situation` (what a decision knows of a state),
  `candidates` (the candidate commands), `predict` (one cycle of the physics model), `cost`
  (plan and control terms, the pruning bounds);
- the drivers, mixed into `DribbleSkill` (`skill`): `one_state` (`decide`), `batch`
  (`decide_batch`), `duel_override` (the duel executor's hand-over, `agent.skills.duel`).

The input checks are `agent.skills.dribble_input`'s.
"""
from agent.skills.dribble.decision import Decision
from agent.skills.dribble.encounter import Encounter
from agent.skills.dribble.params import DribbleParams
from agent.skills.dribble.skill import DribbleSkill
from agent.skills.dribble.state import DribbleBatch, DribbleState

# what the tests reach for (tests/test_dribble_speedpath.py), importable from here as it was
# from the single module agent/skills/dribble.py
from agent.physics import KIND_DASH, KIND_KICK, KIND_NONE, KIND_TURN  # noqa: F401
from agent.skills.dribble.batch import _CHUNK  # noqa: F401
from agent.skills.dribble.candidates import _candidates  # noqa: F401
from agent.skills.dribble.cost import _control_floor, _kick_bound, _plan_cost  # noqa: F401
from agent.skills.dribble.predict import (_inc_ball, _inc_player, _kick_effect,  # noqa: F401
                                          _move, _turn_effect)

__all__ = ["DribbleSkill", "DribbleParams", "DribbleState", "DribbleBatch", "Decision",
           "Encounter"]
