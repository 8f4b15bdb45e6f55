"""Fitness of trajectory plans, vectorised over a population (Section III.D of the paper).

A *fitness* is a callable ``fitness(genomes) -> scores``: ``genomes`` is a (P, n, 3) array of
node values per individual (columns ``accel`` fraction in [0, 1], ``body_dir`` and ``ball_dir``
in radians, the order of `GENOME_FIELDS`), node positions fixed; ``scores`` is (P,) floats,
higher is better. `make_fitness` builds one of three kinds for one cell (a node set and an
obstacle field position):

- ``"paper"``: eqs. (5)-(8) (`PaperFitness`);
- ``"rollout"``: simulated dribbles with the online skill, from ``offline.simulate``;
- ``"mixed"``: ``w_paper * paper / n_nodes + w_rollout * rollout``.

The simulator's side of the contract: ``offline.simulate.make_rollout_fitness(nodes, obstacle_xy,
*, seed, **options)`` returns a fitness for that cell (``nodes`` (n, 2) plan frame, metres;
``obstacle_xy`` (2,) field frame, metres; ``seed`` an int for its random start states and noise,
derived from the build seed and the cell; ``options`` the ``rollout`` mapping of the settings).
A ready callable can also be passed to `make_fitness` as ``rollout_fn``.

Reading of eqs. (5)-(8) (the paper is ambiguous; this is what is computed). Plan frame: the
obstacle at the origin, +x towards the opponent goal, metres. For a node at (x, y):

- ``dist = |(x, y)|`` (metres), in eq. (8);
- ``bodyRlObs = atan2(y, x)``: the direction from the obstacle to the node. Moving along it
  takes the dribbler radially away from the obstacle (the "spiral", safe motion); the term
  ``(bodyDir - bodyRlObs)`` is wrapped to [-pi, pi];
- ``ballRlObs`` in [0, pi]: the unsigned angle between the ball's direction from the dribbler
  (``bodyDir + ballDir``) and the direction from the dribbler to the obstacle
  (``atan2(-y, -x)``); ``(ballRlObs - pi)^2`` is smallest with the ball opposite the obstacle;
- all angles in radians inside the formula.

Sign of the alpha term: eq. (7) prints ``+alpha * bodyDir^2``, but the text says raising alpha
makes the motion smoother (straighter), which only holds with ``-alpha * bodyDir^2`` (a penalty
on turning away from +x, as ``-beta * ballDir^2`` is a penalty on the ball off the body axis).
The sign is the parameter ``alpha_sign``; the default ``-1`` follows the text, ``+1`` the
printed equation.

``rho`` (not given by the paper): default 2.0 rad. Eq. (5) is a sum of per-node terms and
exp is monotone, so each node's optimum does not depend on rho; rho sets how the plan fitness
weighs nodes far from their optimum, i.e. what the GA's selection sees. The desired function
(7) is a sum of squared angles (rad^2, at most 0 for ``alpha_sign=-1``), and
``exp(D / rho^2)`` maps it into (0, 1]. On the hand-made seed plan (69 nodes) the median D
is -6.8: with
rho = 1, 40 of its 69 nodes score below 0.01 and 300 generations leave the median D at -5.8;
with rho = 2 no node scores below 0.01 and 300 generations bring the median D to -0.5.
"""
from __future__ import annotations

import importlib
import math
from dataclasses import asdict, dataclass, field
from typing import Any, Callable, Mapping

import numpy as np

GENOME_FIELDS = ("accel", "body_dir", "ball_dir")
FITNESS_KINDS = ("paper", "rollout", "mixed")
SIMULATOR_MODULE = "offline.simulate"
ROLLOUT_FACTORY = "make_rollout_fitness"

_TWO_PI = 2.0 * math.pi
_ANGLE_MAX = math.pi / 2 + 1e-9

Fitness = Callable[[np.ndarray], np.ndarray]
"""(P, n, 3) genomes -> (P,) scores, higher is better."""


class FitnessError(ValueError):
    """A fitness cannot be built or evaluated: bad parameters, bad genomes, missing simulator."""


@dataclass(frozen=True)
class FitnessConfig:
    """Parameters of every fitness kind (Table I for alpha_user and beta_user).

    ``rho`` in radians (eq. 6); ``alpha_sign`` -1 or +1 (sign of the alpha term of eq. 7, see
    the module docstring); ``w_paper``, ``w_rollout``: weights of the ``mixed`` kind, applied to
    the paper fitness divided by the node count (per-node mean, in (0, 1] for alpha_sign -1) and
    to the rollout fitness as it comes; ``rollout``: keyword options passed to the simulator's
    rollout factory.
    """

    alpha_user: float = 0.66
    beta_user: float = 0.33
    rho: float = 2.0
    alpha_sign: int = -1
    w_paper: float = 0.5
    w_rollout: float = 0.5
    rollout: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in ("alpha_user", "beta_user", "rho", "w_paper", "w_rollout"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise FitnessError(f"{name} must be a finite number, got {v!r}")
        if self.alpha_user < 0 or self.beta_user < 0:
            raise FitnessError(f"alpha_user and beta_user must be >= 0, got "
                               f"{self.alpha_user!r} and {self.beta_user!r}")
        if self.rho <= 0:
            raise FitnessError(f"rho must be > 0 (radians), got {self.rho!r}")
        if self.alpha_sign not in (-1, 1) or isinstance(self.alpha_sign, bool):
            raise FitnessError(f"alpha_sign must be -1 or +1, got {self.alpha_sign!r}")
        if self.w_paper < 0 or self.w_rollout < 0 or self.w_paper + self.w_rollout == 0:
            raise FitnessError(f"w_paper and w_rollout must be >= 0 and not both 0, got "
                               f"{self.w_paper!r} and {self.w_rollout!r}")
        if not isinstance(self.rollout, Mapping):
            raise FitnessError(f"rollout options must be a mapping, got {self.rollout!r}")

    def to_dict(self) -> dict:
        """Plain types, for metadata."""
        d = asdict(self)
        d["rollout"] = dict(self.rollout)
        return d


class PaperFitness:
    """Eqs. (5)-(8) for one node set: ``planFitness = sum_i exp(desiredFunction(node_i) / rho^2)``.

    ``nodes`` (n, 2) plan frame, metres. Per-node geometry (dist, bodyRlObs, the direction to
    the obstacle, alpha and beta of eq. 8) is computed once; a call costs a few numpy passes
    over the (P, n) values.
    """

    def __init__(self, nodes, config: FitnessConfig | None = None) -> None:
        config = FitnessConfig() if config is None else config
        pos = _nodes(nodes)
        self.nodes = pos
        self.config = config
        x, y = pos[:, 0], pos[:, 1]
        dist = np.hypot(x, y)
        near = 0.1 + 50.0 * np.exp(-2.0 * dist)                      # eq. (8)
        self.dist = dist
        self.alpha = config.alpha_user * near
        self.beta = config.beta_user * near
        self.body_rl_obs = np.arctan2(y, x)                          # obstacle -> node
        self.to_obstacle = np.arctan2(-y, -x)                        # node -> obstacle
        self._signed_alpha = config.alpha_sign * self.alpha
        self._inv_rho2 = 1.0 / (config.rho * config.rho)

    def desired(self, genomes) -> np.ndarray:
        """Eq. (7) per node: (P, n), rad^2.

        Angles must lie in Table I's range [-pi/2, pi/2] (every GA individual does; others
        raise FitnessError): then both angle differences lie in [-2 pi, 2 pi], where the
        wrapped magnitude is ``min(|d|, 2 pi - |d|)``, which is what is computed.
        """
        g = _genomes(genomes, len(self.nodes))
        if g.size and (g.max() > _ANGLE_MAX or g.min() < -_ANGLE_MAX):
            raise FitnessError("genome angles must lie in [-90, 90] deg (Table I); got values up to "
                               f"{math.degrees(float(np.abs(g).max())):.6g} deg")
        body = g[..., 1]
        ball = g[..., 2]
        d = body - self.body_rl_obs                 # |wrap(bodyDir - bodyRlObs)|
        np.abs(d, out=d)
        t = _TWO_PI - d
        np.minimum(d, t, out=d)
        d *= d
        x = body + ball                             # ballRlObs = |wrap(ball dir - to obstacle)|
        x -= self.to_obstacle
        np.abs(x, out=x)
        np.subtract(_TWO_PI, x, out=t)
        np.minimum(x, t, out=x)
        x -= math.pi
        x *= x
        d += x
        out = body * body
        out *= self._signed_alpha
        out -= d
        np.multiply(ball, ball, out=t)
        t *= self.beta
        out -= t
        return out

    def node_scores(self, genomes) -> np.ndarray:
        """Eq. (6) per node: (P, n)."""
        d = self.desired(genomes)
        d *= self._inv_rho2
        return np.exp(d, out=d)

    def __call__(self, genomes) -> np.ndarray:
        """Eq. (5): (P,) plan fitness."""
        return self.node_scores(genomes).sum(axis=-1)


class MixedFitness:
    """``w_paper * paper / n_nodes + w_rollout * rollout``, both evaluated on the same genomes."""

    def __init__(self, paper: PaperFitness, rollout: Fitness, w_paper: float, w_rollout: float) -> None:
        self.paper = paper
        self.rollout = rollout
        self.w_paper = float(w_paper)
        self.w_rollout = float(w_rollout)
        self._n = len(paper.nodes)

    def __call__(self, genomes) -> np.ndarray:
        g = _genomes(genomes, self._n)
        p = self.paper(g) / self._n
        r = _checked_scores(self.rollout(g), len(g), "rollout")
        return self.w_paper * p + self.w_rollout * r


class _CheckedRollout:
    """Wraps a rollout callable so that a wrong shape or NaN is a clear FitnessError."""

    def __init__(self, fn: Fitness, n_nodes: int) -> None:
        self.fn = fn
        self._n = n_nodes

    def __call__(self, genomes) -> np.ndarray:
        g = _genomes(genomes, self._n)
        return _checked_scores(self.fn(g), len(g), "rollout")


def rollout_available() -> tuple[bool, str]:
    """Whether ``offline.simulate.make_rollout_fitness`` can be imported, and why not."""
    try:
        mod = importlib.import_module(SIMULATOR_MODULE)
    except ImportError as exc:
        return False, (f"the rollout fitness needs the simulator module {SIMULATOR_MODULE}, "
                       f"which is not importable ({exc}); use the 'paper' fitness (--fitness paper) "
                       "until it exists")
    if not callable(getattr(mod, ROLLOUT_FACTORY, None)):
        return False, (f"{SIMULATOR_MODULE} has no {ROLLOUT_FACTORY}(nodes, obstacle_xy, *, seed, "
                       f"**options); use the 'paper' fitness (--fitness paper) until it exists")
    return True, ""


def make_fitness(kind: str, nodes, obstacle_xy, config: FitnessConfig | None = None, *,
                 seed: int | None = None, rollout_fn: Fitness | None = None) -> Fitness:
    """Build the fitness of one cell.

    ``kind``: ``"paper"``, ``"rollout"`` or ``"mixed"``. ``nodes`` (n, 2) plan frame, metres;
    ``obstacle_xy`` (2,) the obstacle's field position, metres (unused by ``paper``, which is
    obstacle-centric; used by the rollouts). ``rollout_fn``: a ready rollout fitness
    ``(P, n, 3) -> (P,)`` for this cell; when None and the kind needs one, it is built by
    ``offline.simulate.make_rollout_fitness(nodes, obstacle_xy, seed=seed, **config.rollout)``,
    and a FitnessError says so clearly if that module or function is not there yet.
    """
    config = FitnessConfig() if config is None else config
    if kind not in FITNESS_KINDS:
        raise FitnessError(f"unknown fitness kind {kind!r}; choose one of {', '.join(FITNESS_KINDS)}")
    pos = _nodes(nodes)
    obs = np.asarray(obstacle_xy, dtype=float)
    if obs.shape != (2,) or not np.isfinite(obs).all():
        raise FitnessError("obstacle_xy must be two finite numbers (field frame, metres), "
                           f"got {obstacle_xy!r}")
    if kind == "paper":
        return PaperFitness(pos, config)
    if rollout_fn is None:
        ok, why = rollout_available()
        if not ok:
            raise FitnessError(f"fitness {kind!r}: {why}")
        factory = getattr(importlib.import_module(SIMULATOR_MODULE), ROLLOUT_FACTORY)
        rollout_fn = factory(pos, obs, seed=seed, **dict(config.rollout))
    if not callable(rollout_fn):
        raise FitnessError(f"rollout_fn must be callable (genomes (P, n, 3) -> (P,)), got {rollout_fn!r}")
    if kind == "rollout":
        return _CheckedRollout(rollout_fn, len(pos))
    return MixedFitness(PaperFitness(pos, config), rollout_fn, config.w_paper, config.w_rollout)


def _nodes(nodes) -> np.ndarray:
    pos = np.asarray(nodes, dtype=float)
    if pos.ndim != 2 or pos.shape[1] != 2 or len(pos) == 0:
        raise FitnessError("nodes must be a non-empty (n, 2) array of plan-frame positions, "
                           f"got shape {pos.shape}")
    if not np.isfinite(pos).all():
        raise FitnessError("nodes must be finite (plan frame, metres)")
    return pos


def _genomes(genomes, n: int) -> np.ndarray:
    g = np.asarray(genomes, dtype=float)
    if g.ndim != 3 or g.shape[1:] != (n, 3):
        raise FitnessError(f"genomes must have shape (P, {n}, 3) (accel, body_dir, ball_dir per node), "
                           f"got {g.shape}")
    return g


def _checked_scores(s, p: int, what: str) -> np.ndarray:
    s = np.asarray(s, dtype=float)
    if s.shape != (p,):
        raise FitnessError(f"{what} fitness returned shape {s.shape}, expected ({p},)")
    if not np.isfinite(s).all():
        i = int(np.argmax(~np.isfinite(s)))
        raise FitnessError(f"{what} fitness returned {float(s[i])!r} for individual {i}")
    return s


__all__ = ["FITNESS_KINDS", "GENOME_FIELDS", "Fitness", "FitnessConfig", "FitnessError",
           "MixedFitness", "PaperFitness", "make_fitness", "rollout_available"]
