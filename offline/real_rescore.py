"""Each cell's finalists re-scored on a real rcssserver: ``build_plans --real-server``.

The simulator's validation (`offline.evolve_cell.validate`) plays the seed plan and the GA's
best on simulated duels and keeps the best; on the server a GA plan's simulated gain shows only
in part (README, Results). With ``--real-server`` the build plays the same candidates in real
duels against a real defender, in the cell's share of the grid (the defenders spread as in the
build's rollouts, `offline.sim_duels.spread_obstacles`), and keeps the best by real trials, in
two rounds (successive halving, so that the duels go where they can decide):

1. every candidate (the seed first, then the GA's ranks) plays the same ``duels`` duels;
2. the ``finalists`` with the most successes (the first in candidate order on a tie) play
   ``final_duels`` other duels; the cell keeps the finalist with the most successes over both
   rounds, the first in candidate order on a tie (so the seed plan stays unless beaten).

Every candidate is played alone (a one-cell library: its plan wherever the defender stands),
as the validation plays it. The duel starts are drawn as the held-out duel set's
(`offline.real.rules.duel_starts`) from seeds of their own (`REAL_STARTS_SEED`, + 1 for the
second round), never the held-out set's. The server is given by the caller as ``play``
(controllers, duels) -> results, e.g. `offline.real_trials.run_duel_set` on a running server.
"""
from __future__ import annotations

import hashlib
import json
import tempfile
import time
from contextlib import contextmanager
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Callable, ContextManager, Iterator

import numpy as np

from .evolve_cell import CellResult, candidate_name

#: the real duels' start seed (round 1; round 2 uses + 1): not the held-out set's (1913), the
#: GA's training or validation seeds, nor the tuning sets of the docs (101, 223, 406, 407)
REAL_STARTS_SEED = 5150
REAL_DEFENDERS = ("chaser", "player")

#: ``play(controllers, duels)``: every controller (name -> DribbleSkill) on the same duels,
#: name -> `offline.real.rules.DuelResult`
Play = Callable[[dict, object], dict]


class RealPhaseError(RuntimeError):
    """The real-server phase failed (the server, a duel player): the cells played are kept."""


@dataclass(frozen=True)
class RealRescore:
    """How the cells' candidates are re-scored on the server: ``duels`` real duels for every
    candidate, ``final_duels`` more for the ``finalists`` best, against ``defender``."""

    duels: int = 60
    finalists: int = 2
    final_duels: int = 120
    defender: str = "chaser"
    starts_seed: int = REAL_STARTS_SEED

    def __post_init__(self) -> None:
        if self.defender not in REAL_DEFENDERS:
            raise ValueError(f"real-server defender must be one of {', '.join(REAL_DEFENDERS)}, "
                             f"got {self.defender!r}")
        if self.duels < 1:
            raise ValueError(f"real-server duels must be at least 1, got {self.duels}")
        if self.finalists < 1 or self.final_duels < 0:
            raise ValueError(f"real-server finalists must be at least 1 and final duels at least "
                             f"0, got {self.finalists} and {self.final_duels}")

    def to_dict(self) -> dict:
        return asdict(self)

    def fingerprint(self, build_fingerprint: str) -> str:
        """What decides a cell's real scores: the build (its candidates) and these settings."""
        text = json.dumps({"build": build_fingerprint, **self.to_dict()}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()

    def duels_per_cell(self, n_candidates: int) -> int:
        """How many real duels one cell of ``n_candidates`` candidates plays."""
        return n_candidates * self.duels + min(self.finalists, n_candidates) * self.final_duels


@dataclass(frozen=True)
class RealScores:
    """A cell's real trials: per candidate (the seed first) the duels played and won, and the
    kept candidate (0 the seed, r the GA's rank r)."""

    trials: np.ndarray
    successes: np.ndarray
    chosen: int

    @property
    def kept(self) -> str:
        return candidate_name(self.chosen)


def cell_duels(obstacle_xy, n: int, spread, seed: int):
    """n real duels in a cell's share of the grid: starts as the held-out set's from ``seed``,
    the defenders spread around ``obstacle_xy`` by ``spread`` (sx, sy) metres (offsets from
    ``seed``, as the build's rollouts spread them). `offline.real.rules.Duels`."""
    from .real.rules import Duels, duel_starts
    from .sim_duels import spread_obstacles
    starts = duel_starts(n, seed=seed).starts
    return Duels(spread_obstacles(obstacle_xy, n, spread, seed), starts)


def candidate_skills(candidates: np.ndarray, obstacle_xy, seed_plan) -> dict:
    """One skill per candidate genome (K + 1, n, 3), each its plan alone (a one-cell
    library at the cell), named "0" (the seed) .. "K" (the GA's ranks)."""
    import plans
    from agent.skills.dribble import DribbleSkill
    out = {}
    for k, g in enumerate(np.asarray(candidates, float)):
        plan = seed_plan.with_values(g[:, 0], g[:, 1], g[:, 2])
        out[str(k)] = DribbleSkill(plans.PlanLibrary([obstacle_xy], [plan]))
    return out


def _wins(results: dict) -> dict[str, int]:
    from .simulate import SUCCESS
    return {name: int((r.outcome == SUCCESS).sum()) for name, r in results.items()}


def rescore_cell(result: CellResult, obstacle_xy, spread, settings: RealRescore, play: Play,
                 seed_plan, skills: dict | None = None) -> CellResult:
    """``result`` with its genome chosen by real trials (see the module); ``result.candidates``
    are those of the validation (``skills``: their `candidate_skills`, made here if None).
    Returns a copy with ``genome`` and ``real`` set."""
    if result.candidates is None or len(result.candidates) == 0:
        raise ValueError(f"cell {result.index}: no validation candidates to re-score on the "
                         "server (the build needs validation_top > 0)")
    K1 = len(result.candidates)
    if skills is None:
        skills = candidate_skills(result.candidates, obstacle_xy, seed_plan)
    trials, wins = np.zeros(K1, dtype=int), np.zeros(K1, dtype=int)
    first = _wins(play(skills, cell_duels(obstacle_xy, settings.duels, spread,
                                          settings.starts_seed)))
    for k in range(K1):
        trials[k], wins[k] = settings.duels, first[str(k)]
    order = sorted(range(K1), key=lambda k: -wins[k])       # stable: candidate order on ties
    finalists = sorted(order[:min(settings.finalists, K1)])
    if settings.final_duels > 0 and len(finalists) > 1:
        second = _wins(play({str(k): skills[str(k)] for k in finalists},
                            cell_duels(obstacle_xy, settings.final_duels, spread,
                                       settings.starts_seed + 1)))
        for k in finalists:
            trials[k] += settings.final_duels
            wins[k] += second[str(k)]
    chosen = max(finalists, key=lambda k: (wins[k], -k))
    return _with_real(result, RealScores(trials, wins, chosen))


def _with_real(result: CellResult, scores: RealScores) -> CellResult:
    """``result`` keeping the candidate its real ``scores`` chose."""
    return replace(result, genome=np.asarray(result.candidates[scores.chosen], float).copy(),
                   real=scores)


def rescore_cells(results: dict[int, CellResult], obstacles, spread, settings: RealRescore,
                  play: Play, seed_plan, done: dict[int, RealScores] | None = None,
                  on_cell: Callable[[CellResult, float], None] | None = None,
                  skills: dict[int, dict] | None = None) -> dict[int, CellResult]:
    """`rescore_cell` for every cell in index order; a cell in ``done`` (its real scores from a
    checkpoint) is not played again. ``on_cell(result, seconds)`` after each played cell;
    ``skills``: cell -> its `candidate_skills` (made per cell if None)."""
    out = {}
    for i in sorted(results):
        r = results[i]
        if done and i in done:
            out[i] = _with_real(r, done[i])
            continue
        t0 = time.perf_counter()
        out[i] = rescore_cell(r, tuple(obstacles[i]), spread, settings, play, seed_plan,
                              None if skills is None else skills[i])
        if on_cell is not None:
            on_cell(out[i], time.perf_counter() - t0)
    return out


def real_summary(r: CellResult) -> str:
    """One line of a re-scored cell: wins / trials per candidate and the kept one."""
    s = r.real
    each = " ".join(f"{'seed' if k == 0 else f'GA{k}'} {w}/{t}"
                    for k, (w, t) in enumerate(zip(s.successes, s.trials)))
    return f"{each}; kept {s.kept}"


def run_real_phase(results: dict[int, CellResult], obstacles, spread, settings: RealRescore,
                   open_play: Callable[[list], ContextManager[Play]], folder: Path,
                   build_fingerprint: str, seed_plan, log: Callable[[str], None]
                   ) -> dict[int, CellResult]:
    """The build's real-server phase: every cell re-scored (`rescore_cells`) on the server
    ``open_play(skills)`` opens for all the candidates' skills (only when a cell is left to
    play), each cell's scores checkpointed in ``folder`` as they come, so that ``--resume``
    plays only the cells left."""
    from .checkpoints import read_real_checkpoints, write_real_checkpoint
    missing = [i for i, r in results.items() if r.candidates is None]
    if missing:
        raise ValueError(f"cells {missing[:5]} have no validation candidates to re-score on the "
                         "server (the build needs validation_top > 0)")
    fp = settings.fingerprint(build_fingerprint)
    done = read_real_checkpoints(folder, fp, {i: len(r.candidates) for i, r in results.items()},
                                 log)
    left = [i for i in results if i not in done]
    per_cell = settings.duels_per_cell(len(next(iter(results.values())).candidates))
    log(f"real-server re-scoring against the {settings.defender}: {len(left)} of "
        f"{len(results)} cells to play, {per_cell} duels a cell ({settings.duels} for each "
        f"candidate, {settings.final_duels} more for the best {settings.finalists})"
        + (f"; {len(done)} done before" if done else ""))
    t0 = time.perf_counter()

    def on_cell(r: CellResult, seconds: float) -> None:
        write_real_checkpoint(folder, r.index, r.real, fp)
        o = obstacles[r.index]
        log(f"real cell {r.index} ({o[0]:g}, {o[1]:g}): {real_summary(r)} ({seconds:.0f} s)")

    if not left:                     # all from checkpoints: no server needed
        return {i: _with_real(r, done[i]) for i, r in results.items()}
    skills = {i: candidate_skills(results[i].candidates, tuple(obstacles[i]), seed_plan)
              for i in left}
    try:
        with open_play([k for i in left for k in skills[i].values()]) as play:
            out = rescore_cells(results, obstacles, spread, settings, play, seed_plan, done,
                                on_cell, skills)
    except (KeyboardInterrupt, RealPhaseError):
        raise
    except Exception as exc:         # the server or a duel player failed
        raise RealPhaseError(f"real-server re-scoring failed: {type(exc).__name__}: {exc}") \
            from exc
    log(f"real-server re-scoring done in {time.perf_counter() - t0:.0f} s")
    return out


@contextmanager
def _running_play(spec: str | None, defender: str, skills: list) -> Iterator[Play]:
    from .real.sides import SERVER_ARGS
    from .real_trials import DuelSession
    if spec is not None:
        from .evaluate import parse_server
        host, port, coach = parse_server(spec)
        try:
            session = DuelSession(skills, port, coach, host, defender)
        except (TimeoutError, ConnectionError) as exc:
            raise RealPhaseError(f"real-server re-scoring: no rcssserver answered at {spec} "
                                 f"({type(exc).__name__}: {exc}); is it running there in synch "
                                 "mode with server::coach=true?") from exc
        with session:
            yield session.play
        return
    from .rcss.server import running_real_server
    with tempfile.TemporaryDirectory(prefix="rcss-build-plans-") as tmp, \
            running_real_server(Path(tmp), extra_args=SERVER_ARGS) as srv, \
            DuelSession(skills, srv.port, srv.coach_port, srv.host, defender) as session:
        yield session.play


def server_play(spec: str | None, defender: str) -> Callable[[list], ContextManager[Play]]:
    """``open_play`` for `run_real_phase`: one duel session (`offline.real_trials.DuelSession`,
    every candidate's skill known from its start) on the running server ``spec``
    (``HOST:PORT:COACH_PORT``, synch mode, coach on, ``server::fullstate_r=true`` for the
    chaser), or with None on an rcssserver started here (`offline.rcss`, loopback only); all
    stopped when the phase ends."""
    return lambda skills: _running_play(spec, defender, skills)


def check_server_spec(spec: str | None) -> None:
    """ValueError now, before any cell runs, when ``spec`` is malformed or (None) no
    rcssserver is built or on PATH."""
    if spec is not None:
        from .evaluate import parse_server
        parse_server(spec)
        return
    from .rcss.server import RealServerUnavailable, find_rcssserver
    try:
        found = find_rcssserver()
    except RealServerUnavailable as exc:
        raise ValueError(f"--real-server: {exc}") from None
    if found is None:
        raise ValueError("--real-server: no rcssserver built or on PATH (python -m offline.rcss "
                         "build), or give a running one as HOST:PORT:COACH_PORT")
