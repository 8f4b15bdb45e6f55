"""The files of a plan-library build: per-cell checkpoints and the fitness history CSV.

A build writing ``<out>`` keeps each finished cell in ``<out>.cells/cell_NNNN.npz`` (atomically)
beside a ``build.yaml`` naming its parameters (`build_identity`, fingerprinted), so that
``--resume`` keeps the cells of a build with the same parameters (`prepare_checkpoints`,
`read_checkpoints`); a cell's real-server scores (``--real-server``) in ``real_NNNN.npz``
under their own fingerprint (`write_real_checkpoint`, `read_real_checkpoints`); the finished
build's history goes to ``<out stem>.history.csv`` (`write_history`).
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any, Callable

import numpy as np
import yaml

from plans.io import atomic_write

from .config import BuildConfig, ConfigError
from .evolve_cell import CellResult
from .real_rescore import RealScores

CHECKPOINT_FORMAT = 3


def cells_dir(out: Path) -> Path:
    """The checkpoint folder of a build writing ``out``."""
    return out.with_name(out.name + ".cells")


def history_path(out: Path) -> Path:
    """The fitness-history CSV beside the library ``out``."""
    return out.with_name(out.stem + ".history.csv")


def _atomic_write(path: Path, write: Callable[[Any], None], mode: str = "wb") -> None:
    atomic_write(path, write, mode)


def package_version() -> str:
    """The installed package's version (rcss-dribble), else plans.__version__."""
    try:
        from importlib.metadata import version
        return version("rcss-dribble")
    except Exception:
        import plans
        return str(getattr(plans, "__version__", "unknown"))


def build_identity(settings: BuildConfig, nodes: np.ndarray, seed_genome: np.ndarray) -> dict:
    """What decides a build's output, as plain data, with its sha256 fingerprint."""
    seed_hash = hashlib.sha256(np.ascontiguousarray(nodes, float).tobytes()
                               + np.ascontiguousarray(seed_genome, float).tobytes()).hexdigest()
    ident = {"format": CHECKPOINT_FORMAT, "version": package_version(),
             "seed_plan_sha256": seed_hash, **settings.to_dict()}
    ident["fingerprint"] = hashlib.sha256(json.dumps(ident, sort_keys=True).encode()).hexdigest()
    return ident


def _cell_file(folder: Path, index: int) -> Path:
    return folder / f"cell_{index:04d}.npz"


def write_checkpoint(folder: Path, result: CellResult, fingerprint: str) -> None:
    """One finished cell, atomically."""
    def write(f) -> None:
        validation = np.zeros(0) if result.validation is None else result.validation
        candidates = np.zeros((0, 0, 3)) if result.candidates is None else result.candidates
        np.savez(f, index=np.int64(result.index), genome=result.genome,
                 best_fitness=np.float64(result.best_fitness), history=result.history,
                 initial_stats=result.initial_stats, seconds=np.float64(result.seconds),
                 seed_fitness=np.float64(result.seed_fitness), validation=validation,
                 chosen=np.int64(result.chosen), candidates=candidates,
                 fingerprint=np.array(fingerprint))
    _atomic_write(_cell_file(folder, result.index), write)


def read_checkpoints(folder: Path, fingerprint: str, n_cells: int, n_nodes: int,
                     generations: int, log: Callable[[str], None]) -> dict[int, CellResult]:
    """The finished cells of the build with this fingerprint (unreadable files are redone)."""
    found: dict[int, CellResult] = {}
    for i in range(n_cells):
        p = _cell_file(folder, i)
        if not p.exists():
            continue
        try:
            with np.load(p, allow_pickle=False) as z:
                chosen = int(z["chosen"])
                candidates = z["candidates"].copy()
                r = CellResult(int(z["index"]), z["genome"].copy(), float(z["best_fitness"]),
                               z["history"].copy(), z["initial_stats"].copy(), float(z["seconds"]),
                               float(z["seed_fitness"]),
                               z["validation"].copy() if chosen >= 0 else None, chosen,
                               candidates if len(candidates) else None)
                fp = str(z["fingerprint"])
        except Exception as exc:  # a damaged file: redo the cell
            log(f"checkpoint {p.name} is unreadable ({exc}); cell {i} will be evolved again")
            continue
        if (fp != fingerprint or r.index != i or r.genome.shape != (n_nodes, 3)
                or r.history.shape != (generations, 3)):
            log(f"checkpoint {p.name} belongs to another build; cell {i} will be evolved again")
            continue
        found[i] = r
    return found


def _real_file(folder: Path, index: int) -> Path:
    return folder / f"real_{index:04d}.npz"


def write_real_checkpoint(folder: Path, index: int, scores: RealScores, fingerprint: str) -> None:
    """One cell's real-server scores, atomically."""
    def write(f) -> None:
        np.savez(f, index=np.int64(index), trials=np.asarray(scores.trials, np.int64),
                 successes=np.asarray(scores.successes, np.int64),
                 chosen=np.int64(scores.chosen), fingerprint=np.array(fingerprint))
    _atomic_write(_real_file(folder, index), write)


def read_real_checkpoints(folder: Path, fingerprint: str, candidates: dict[int, int],
                          log: Callable[[str], None]) -> dict[int, RealScores]:
    """The real scores of the cells ``candidates`` (index -> candidate count) re-scored with
    this fingerprint; others (damaged, another build or settings) are played again."""
    found = {}
    for i, k in candidates.items():
        p = _real_file(folder, i)
        if not p.exists():
            continue
        try:
            with np.load(p, allow_pickle=False) as z:
                s = RealScores(z["trials"].copy(), z["successes"].copy(), int(z["chosen"]))
                ok = (str(z["fingerprint"]) == fingerprint and int(z["index"]) == i
                      and s.trials.shape == (k,) and s.successes.shape == (k,)
                      and 0 <= s.chosen < k)
        except Exception as exc:
            log(f"checkpoint {p.name} is unreadable ({exc}); cell {i} is played again")
            continue
        if not ok:
            log(f"checkpoint {p.name} belongs to other real-server settings; cell {i} is "
                "played again")
            continue
        found[i] = s
    return found


def prepare_checkpoints(folder: Path, identity: dict, resume: bool,
                        log: Callable[[str], None]) -> None:
    """Check (with --resume) or reset (without) the checkpoint folder; write its build.yaml."""
    build_file = folder / "build.yaml"
    if resume and build_file.exists():
        try:
            old = yaml.safe_load(build_file.read_text(encoding="utf-8")) or {}
        except (OSError, yaml.YAMLError) as exc:
            raise ConfigError(f"cannot read {build_file}: {exc}") from None
        if old.get("fingerprint") != identity["fingerprint"]:
            diff = sorted(k for k in set(old) | set(identity)
                          if k != "fingerprint" and old.get(k) != identity.get(k))
            raise ConfigError(
                f"--resume: the checkpoints in {folder} come from a build with other parameters "
                f"(differing: {', '.join(diff) or 'unknown'}); rerun with the same parameters, "
                f"or without --resume to start afresh")
        return
    if not resume and folder.exists():
        old_cells = sorted(folder.glob("cell_*.npz")) + sorted(folder.glob("real_*.npz"))
        if old_cells:
            log(f"starting afresh: discarding {len(old_cells)} checkpoint(s) in {folder} "
                f"(use --resume to keep them)")
        for p in old_cells:
            p.unlink()
    text = yaml.safe_dump(identity, sort_keys=True)
    _atomic_write(build_file, lambda f: f.write(text), mode="w")


def write_history(path: Path, results: dict[int, CellResult], generations: int) -> None:
    """CSV: cell, generation, best, mean, worst (generation 0 = initial population), atomically."""
    lines = ["cell,generation,best,mean,worst"]
    for i in sorted(results):
        r = results[i]
        rows = np.vstack([r.initial_stats[None], r.history])
        for g, (b, m, w) in enumerate(rows):
            lines.append(f"{i},{g},{float(b)!r},{float(m)!r},{float(w)!r}")
    text = "\n".join(lines) + "\n"
    _atomic_write(path, lambda f: f.write(text), mode="w")
