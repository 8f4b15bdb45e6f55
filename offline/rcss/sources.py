"""The sources of the rcssserver / librcsc / HELIOS base builds (`offline.rcss.build`): the
archives (the user's, else the vendored defaults), their hashes, the cache's paths and the
entries' manifests; and `BuildError`, what every build step raises."""
from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
VENDOR_DIR = REPO_ROOT.parent / "shared" / "vendor"
DEFAULT_ARCHIVES = {
    "rcssserver": "rcssserver-19.0.0.tar.gz",
    "librcsc": "librcsc-078d59f.tar.gz",
    "helios-base": "helios-base-66fd63d.tar.gz",
}
CACHE_ENV = "RCSS_DRIBBLE_CACHE"
MANIFEST = "MANIFEST.json"
MANIFEST_FORMAT = 1
HASH_CHARS = 12


class BuildError(RuntimeError):
    """A build step failed; the message names the step and its log (one line)."""


# ------------------------------------------------------------------ archives and cache paths

def cache_root(cache: str | os.PathLike | None = None) -> Path:
    """``cache``, else ``$RCSS_DRIBBLE_CACHE``, else ``~/.cache/rcss-dribble``."""
    if cache:
        return Path(cache).expanduser().resolve()
    env = os.environ.get(CACHE_ENV)
    if env:
        return Path(env).expanduser().resolve()
    return Path.home() / ".cache" / "rcss-dribble"


def default_archive(name: str) -> Path | None:
    """``../shared/vendor/<archive>`` relative to the repository root, when it exists."""
    p = VENDOR_DIR / DEFAULT_ARCHIVES[name]
    return p if p.exists() else None


def source_hash(path: Path) -> str:
    """sha256 of an archive file, or of a source folder's files (relative paths and contents,
    sorted; ``.git`` and ``build`` folders left out)."""
    h = hashlib.sha256()
    path = Path(path)
    if path.is_file():
        with open(path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        return h.hexdigest()
    if not path.is_dir():
        raise BuildError(f"source {path}: no such file or folder")
    for root, dirs, files in os.walk(path):
        dirs[:] = sorted(d for d in dirs if d not in (".git", "build"))
        for name in sorted(files):
            fp = Path(root) / name
            h.update(str(fp.relative_to(path)).encode() + b"\0")
            if fp.is_symlink():
                h.update(os.readlink(fp).encode())
            else:
                h.update(fp.read_bytes())
            h.update(b"\0")
    return h.hexdigest()


@dataclass(frozen=True)
class Source:
    """One source archive or folder and its cache entry name."""

    name: str           # rcssserver, librcsc, helios-base
    path: Path
    sha256: str

    @property
    def key(self) -> str:
        return f"{self.name}-{self.sha256[:HASH_CHARS]}"


def resolve_source(name: str, given: str | os.PathLike | None) -> Source:
    """The archive the user gave, else the vendored default; BuildError when there is none."""
    if given is not None:
        path = Path(given).expanduser().resolve()
        if path.is_dir() and not (path / "CMakeLists.txt").exists():
            # a folder of archives (e.g. ../shared/vendor): pick ours by its default name
            cand = path / DEFAULT_ARCHIVES[name]
            if cand.exists():
                path = cand
    else:
        path = default_archive(name)
        if path is None:
            raise BuildError(f"no {name} source: {VENDOR_DIR / DEFAULT_ARCHIVES[name]} does not "
                             f"exist; pass --{'archive' if name == 'rcssserver' else name.split('-')[0] + '-archive'} PATH")
    if not path.exists():
        raise BuildError(f"{name} source {path}: no such file or folder")
    return Source(name, path, source_hash(path))


def read_manifest(entry: Path) -> dict | None:
    """The entry's manifest when the entry is complete (manifest present, parsed, marked
    complete, every listed file present), else None."""
    try:
        data = json.loads((entry / MANIFEST).read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(data, dict) or data.get("format") != MANIFEST_FORMAT or not data.get("complete"):
        return None
    for rel in data.get("files", []):
        if not (entry / rel).exists():
            return None
    return data


def _write_manifest(entry: Path, data: dict) -> None:
    data = {"format": MANIFEST_FORMAT, "complete": True, **data}
    tmp = entry / (MANIFEST + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    os.replace(tmp, entry / MANIFEST)
