"""``WorldModel``: the state of the world model and the dispatch of each message to its
handler; the jobs live in the mixins (``messages``, ``update``, ``see``, ``queries``)."""
from __future__ import annotations

from agent.commands import Command
from agent.localize import Fix
from agent.params import DEFAULT_SERVER_PARAMS, PlayerType, ServerParams
from agent.protocol import messages as m
from agent.protocol.fullstate import FullState
from agent.world.ball_filter import BallCovariance
from agent.world.fullstate import FullstateMixin
from agent.world.messages import MessagesMixin
from agent.world.objects import ObjectState, SelfState
from agent.world.queries import QueriesMixin
from agent.world.see import SeeMixin
from agent.world.update import TimeUpdateMixin


class WorldModel(MessagesMixin, TimeUpdateMixin, SeeMixin, FullstateMixin, QueriesMixin):
    """Everything the player knows. ``team``: our team name (to tell teammates from opponents
    in see). Feed ``update(msg)`` with every parsed message, in arrival order.
    ``use_fullstate``: take a ``fullstate`` the server sends (``server::fullstate_l``/``_r``)
    as the exact state of everything (``agent.world.fullstate``); False: vision only."""

    def __init__(self, team: str | None = None, use_fullstate: bool = True):
        self.team = team
        self.use_fullstate = use_fullstate
        self.fullstate_time: int | None = None   # the cycle of the last fullstate taken
        self.side: str | None = None
        self.unum: int | None = None
        self.play_mode: str = "before_kick_off"
        self.score_ours = 0
        self.score_theirs = 0
        self.events: list[tuple[int, str]] = []  # referee messages that are not play modes
        self.server_param: dict[str, m.ParamValue] = {}
        self.player_param: dict[str, m.ParamValue] = {}
        self.server_params: ServerParams = DEFAULT_SERVER_PARAMS
        self.player_types: dict[int, PlayerType] = {}
        self.type_id = 0
        self.teammate_types: dict[int, int] = {}
        self.time = 0
        self.sense_time: int | None = None
        self.see_time: int | None = None
        self.missed_cycles = 0
        self.sense: m.SenseBody | None = None
        self.me = SelfState()
        self.ball: ObjectState | None = None
        self.ball_cov = BallCovariance.seen(1.0)    # the ball estimate's (agent.world.ball_filter)
        self._ball_seen_at: tuple[int, float, float] | None = None   # (time, x, y) last seen
        # (time, dx, dy): the ball seen off its prediction by (dx, dy) m one cycle after a
        # sighting, or missing from where every see would show it (dx, dy NaN): pushed
        self.ball_push: tuple[int, float, float] | None = None
        self.players: list[ObjectState] = []
        self.last_fix: Fix | None = None
        self.think_count = 0
        self._sent: dict[int, list[Command]] = {}
        self._quantize_step_l = 0.01

    # ------------------------------------------------------------------ dispatch
    def update(self, msg: m.Message) -> None:
        """Take one message into account (any kind; unknown kinds are ignored)."""
        h = _HANDLERS.get(type(msg))
        if h is not None:
            h(self, msg)


_HANDLERS = {
    m.Init: WorldModel._on_init,
    m.Reconnect: WorldModel._on_reconnect,
    m.ServerParam: WorldModel._on_server_param,
    m.PlayerParam: WorldModel._on_player_param,
    m.PlayerType: WorldModel._on_player_type,
    m.ChangePlayerType: WorldModel._on_change_player_type,
    m.Score: WorldModel._on_score,
    m.Think: WorldModel._on_think,
    m.Hear: WorldModel._on_hear,
    m.SenseBody: WorldModel._on_sense_body,
    m.See: WorldModel._on_see,
    FullState: WorldModel._on_fullstate,
}
