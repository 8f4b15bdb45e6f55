"""`DribbleSkill`: the plan library, the skill's params, server and player type, and what it
caches per player type; the decision paths are mixed in (`one_state`, `batch`,
`duel_override`)."""
from __future__ import annotations

import math

import numpy as np

import plans
from plans import PlanLibrary, TrajectoryPlan
from plans.frames import frame_angle, wrap_angle

from agent import physics
from agent.commands import Command, TurnNeck
from agent.params import DEFAULT_PLAYER_TYPE, DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.skills.dribble.batch import _BatchPath
from agent.skills.dribble.constants import _TypeConstants
from agent.skills.dribble.cost import _ControlTest
from agent.skills.dribble.decision import _round_dir
from agent.skills.dribble.duel_override import _DuelOverride
from agent.skills.dribble.one_state import _OneStatePath
from agent.skills.dribble.params import DribbleParams
from agent.skills.dribble.state import DribbleBatch, DribbleState
from agent.skills.intercept import reach_table


class DribbleSkill(_OneStatePath, _BatchPath, _DuelOverride):
    """Dribble by a plan library (`plans.PlanLibrary`, or a single `TrajectoryPlan`).

    ``DribbleSkill()`` uses the library shipped in the package."""

    def __init__(self, library: PlanLibrary | TrajectoryPlan | None = None,
                 params: DribbleParams = DribbleParams(),
                 server: ServerParams = DEFAULT_SERVER_PARAMS,
                 player_type: PlayerType = DEFAULT_PLAYER_TYPE) -> None:
        if library is None:
            library = plans.default_library()
        if isinstance(library, TrajectoryPlan):
            library = PlanLibrary([[0.0, 0.0]], [library], {"source": "single plan"})
        self.library = library
        self.params = params
        self.server = server
        self.player_type = player_type
        self._type_cache: dict[int, tuple[PlayerType, _TypeConstants]] = {}
        self._control_cache: dict[tuple, tuple[PlayerType, _ControlTest]] = {}
        self._constants(player_type)


    # ------------------------------------------------------------------ public

    def turn_neck(self, state: DribbleState, view_width: float = math.radians(60),
                  body: Command | None = None) -> TurnNeck:
        """A turn_neck (radians moment; the neck kept within [minneckang, maxneckang]) for the
        next see, with a view cone ``view_width`` wide (narrow: 60 deg): at the obstacle while
        the ball stays within the server's visible_distance (seen there in any direction, its
        velocity from the kick model), else between ball and obstacle when both fit the cone
        (5 deg inside each edge), else at the ball. Seeing the obstacle in the cone every cycle
        gives its body direction and velocity, which the duel executor's tackle reach needs.
        ``body``: this cycle's body command (from `decide`): the neck is relative to the body,
        so after a `Turn` it is aimed from the turned body (the turn's expected angle)."""
        sp = self.server
        vx, vy = (float(v) for v in state.self_vel)
        body_dir = physics.body_after(state.body_dir, vx, vy, body, sp,
                                      state.player_type or self.player_type)
        me = np.asarray(state.self_pos, float) + np.asarray(state.self_vel, float)
        b = np.asarray(state.ball_pos, float) + np.asarray(state.ball_vel, float) - me
        o = np.asarray(state.obstacle_pos, float) + np.asarray(state.obstacle_vel, float) - me
        a_b, a_o = math.atan2(b[1], b[0]), math.atan2(o[1], o[0])
        gap = float(wrap_angle(a_o - a_b))
        if math.hypot(b[0], b[1]) < sp.visible_distance - 0.5:
            target = a_o
        elif abs(gap) <= view_width - math.radians(10):
            target = a_b + 0.5 * gap
        else:
            target = a_b
        neck = float(wrap_angle(target - body_dir))
        neck = min(max(neck, sp.minneckang), sp.maxneckang)
        return TurnNeck(_round_dir(neck - state.neck_angle))

    def plan_values(self, batch: DribbleBatch, tables: np.ndarray | None = None,
                    table_index: np.ndarray | None = None) -> plans.PlanValues:
        """The plan at each dribbler: accel, body_dir (plan frame), ball_dir (relative to body).

        ``tables`` (T, n, 5) with ``table_index`` (B,) give each state its own plan (node tables
        as `TrajectoryPlan.node_table`, same node set as the library), bypassing the blend."""
        ob = np.asarray(batch.obstacle_pos, dtype=float)
        return self._plan_values(np.asarray(batch.self_pos, dtype=float), ob, frame_angle(ob),
                                 tables, table_index, batch.plan_obstacle)

    def _plan_values(self, me: np.ndarray, ob: np.ndarray, frame: np.ndarray,
                     tables: np.ndarray | None, table_index: np.ndarray | None,
                     plan_ob=None) -> plans.PlanValues:
        """`plan_values` for self positions ``me`` and obstacles ``ob`` (B, 2) whose plan-frame
        angles ``frame`` (B,) are known (``field_to_plan`` with the rotation done here); the
        library blended at ``plan_ob`` (B, 2; None: ``ob``), the plan placed at ``ob``."""
        method = self.params.method
        c, s = np.cos(frame), np.sin(frame)
        d = me - ob
        pp = np.empty(d.shape)
        pp[:, 0] = c * d[:, 0] + s * d[:, 1]
        pp[:, 1] = -s * d[:, 0] + c * d[:, 1]
        if tables is None:
            return self.library.query(ob if plan_ob is None else np.asarray(plan_ob, float),
                                      pp, method)
        ni, nw = self.library.node_triangulation.weights(pp, method)
        idx = np.zeros(len(me), dtype=np.intp) if table_index is None else np.asarray(table_index)
        v = tables[idx[:, None], ni]                                            # (B, 3, 5)
        s = np.einsum("bk,bkf->bf", nw, v)
        return plans.PlanValues(s[:, 0], np.arctan2(s[:, 2], s[:, 1]), np.arctan2(s[:, 4], s[:, 3]))


    # ------------------------------------------------------------------ constants

    def _constants(self, pt: PlayerType) -> "_TypeConstants":
        """The candidate layout and the look-ahead factors for player type ``pt`` (computed
        once per type; the params and server of the skill are fixed)."""
        hit = self._type_cache.get(id(pt))
        if hit is not None and hit[0] is pt:
            return hit[1]
        tc = _TypeConstants.build(self.params, self.server, pt, self._reach)
        self._type_cache[id(pt)] = (pt, tc)
        return tc

    def _reach(self, pt: PlayerType, effort: float, n: int) -> np.ndarray:
        """Distance (n+1,) a player of type pt covers from rest dashing at full power for
        0..n cycles (speed capped) at ``effort``: the reachability bound of the control test
        (`agent.skills.intercept.reach_table`)."""
        return reach_table(pt, n, effort, self.server)

    def _control(self, pt: PlayerType, effort: float) -> "_ControlTest":
        """The control test of type ``pt`` at ``effort``: the radius is the kickable area
        minus the control margin, the reach bound `_reach` over the K - 1 cycles after the
        next one (cached)."""
        key = (id(pt), effort)
        hit = self._control_cache.get(key)
        if hit is not None and hit[0] is pt:
            return hit[1]
        sp, prm = self.server, self.params
        radius = pt.player_size + pt.kickable_margin + sp.ball_size - prm.control_margin
        test = _ControlTest(sp, radius, self._reach(pt, effort, prm.control_cycles - 1))
        if len(self._control_cache) > 256:
            self._control_cache.clear()
        self._control_cache[key] = (pt, test)
        return test
