"""Build rcssserver 19 (and, on request, librcsc + HELIOS base) from source archives into a cache.

    python -m offline.rcss build [--archive PATH_OR_DIR] [--cache DIR] [--helios]
                                 [--librcsc-archive P] [--helios-archive P] [--jobs N]

Each archive (a ``.tar.gz`` made by ``git archive`` or a source folder) is built once into
``<cache>/<name>-<sha256 prefix>/`` (``<cache>`` is ``--cache``, ``$RCSS_DRIBBLE_CACHE`` or
``~/.cache/rcss-dribble``): unpacked and configured in a temporary folder, installed with
``DESTDIR`` into a staging folder beside the entry, checked, given a ``MANIFEST.json`` and only then
renamed into place (one ``rename``), so an entry without a complete manifest is never used and
an interrupted build leaves nothing that looks finished. A second run finds the entry, checks
its files and prints the paths. Logs of every step go to ``<cache>/logs/<entry>/<step>.log``.

Entries: ``rcssserver-<sha>/`` (``bin/rcssserver``, its ``lib/``, and the project's loopback
shim ``lib/libbind_loopback.so`` compiled from ``offline/rcss/bind_loopback.c``);
``librcsc-<sha>/`` (an install prefix); ``helios-base-<sha>-<librcsc sha>/bin/`` (HELIOS base's
whole ``build/bin``: ``sample_player``, ``player.conf``, ``formations-dt/``, ``start.sh``, ...).
Nothing of theirs is ever written into this repository.

The work is split by job: `offline.rcss.sources` (the archives, their hashes, the cache's paths,
the manifests), `offline.rcss.steps` (subprocesses and their logs, unpacking, cmake, the shim);
this module has the cmake flags, the build dependencies, the builds and the lookups.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

# The sources (`offline.rcss.sources`) and the steps (`offline.rcss.steps`) live in their own
# modules; imported here, they keep the old import paths.
from .sources import (CACHE_ENV, DEFAULT_ARCHIVES, HASH_CHARS, MANIFEST,  # noqa: F401
                      MANIFEST_FORMAT, REPO_ROOT, VENDOR_DIR, BuildError, Source, _write_manifest,
                      cache_root, default_archive, read_manifest, resolve_source, source_hash)
from .steps import (SHIM_SOURCE, Steps, _cmake_build, _file_sha, _jobs,  # noqa: F401
                    _kill_group, _one_line, _unpack, compile_shim)

SHIM_NAME = "libbind_loopback.so"

DEBIAN_BUILD_DEPS = ("g++", "make", "cmake", "flex", "libfl-dev", "bison", "libboost-dev",
                     "libboost-system-dev", "libboost-filesystem-dev", "zlib1g-dev")
BUILD_TOOLS = ("g++", "gcc", "make", "cmake", "flex", "bison")


# ------------------------------------------------------------------ cmake flags (also docker/)

def rcssserver_cmake_args(prefix: str) -> list[str]:
    """rcssserver's configure flags. The install RPATH matters: without it the installed binary
    does not find its own libraries. docker/Dockerfile's server stage uses the same flags."""
    return ["-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_INSTALL_PREFIX={prefix}",
            f"-DCMAKE_INSTALL_RPATH={prefix}/lib"]


def librcsc_cmake_args(prefix: str) -> list[str]:
    """librcsc's flags: its netinet/in.h check fails on Debian without -DHAVE_NETINET_IN_H=ON."""
    return ["-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_INSTALL_PREFIX={prefix}",
            f"-DCMAKE_INSTALL_RPATH={prefix}/lib", "-DHAVE_NETINET_IN_H=ON"]


def helios_cmake_args(librcsc_prefix: str) -> list[str]:
    """HELIOS base's flags: where librcsc is installed (its start.sh puts <prefix>/lib on
    LD_LIBRARY_PATH, and the binaries carry it as their build RPATH)."""
    return ["-DCMAKE_BUILD_TYPE=Release", f"-DLIBRCSC_INSTALL_DIR={librcsc_prefix}"]


# ------------------------------------------------------------------ dependencies

def missing_debian_packages(packages=DEBIAN_BUILD_DEPS) -> list[str] | None:
    """Packages not installed (dpkg), or None without dpkg (not Debian: not checked)."""
    if shutil.which("dpkg-query") is None:
        return None
    missing = []
    for pkg in packages:
        res = subprocess.run(["dpkg-query", "-W", "-f=${Status}", pkg], capture_output=True, text=True)
        if res.returncode != 0 or "install ok installed" not in res.stdout:
            missing.append(pkg)
    return missing


def ensure_build_deps(log_dir: Path, quiet: bool = False) -> None:
    """Install the Debian build dependencies with apt-get when missing and running as root;
    otherwise a BuildError naming them."""
    missing = missing_debian_packages()
    if missing is None:
        absent = [t for t in BUILD_TOOLS if shutil.which(t) is None]
        if absent:
            raise BuildError(f"missing build tools {' '.join(absent)} (on Debian: apt-get install "
                             f"{' '.join(DEBIAN_BUILD_DEPS)})")
        return
    if not missing:
        return
    if os.geteuid() != 0 or shutil.which("apt-get") is None:
        raise BuildError(f"missing Debian build dependencies: {' '.join(missing)}; install them with "
                         f"`sudo apt-get install -y {' '.join(missing)}` and run again")
    if not quiet:
        print(f"installing build dependencies: {' '.join(missing)}", flush=True)
    steps = Steps(log_dir, quiet)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    steps.run("apt-get-update", ["apt-get", "update"], env=env)
    steps.run("apt-get-install", ["apt-get", "install", "-y", "--no-install-recommends", *missing],
              env=env)


# ------------------------------------------------------------------ builds

@dataclass(frozen=True)
class Built:
    """A complete cache entry."""

    entry: Path
    manifest: dict
    fresh: bool          # built by this call (False: found in the cache)

    def path(self, key: str) -> Path:
        return self.entry / self.manifest[key]


class _Stage:
    """A staging folder beside the entry (same file system) renamed into place at the end."""

    def __init__(self, root: Path, key: str) -> None:
        root.mkdir(parents=True, exist_ok=True)
        self.final = root / key
        self.dir = Path(tempfile.mkdtemp(prefix=f".stage-{key}-", dir=root))

    def commit(self) -> Path:
        if read_manifest(self.final) is not None:   # another build of the same source won
            self.discard()
            return self.final
        if self.final.exists():      # an incomplete leftover (complete ones are never rebuilt)
            trash = Path(tempfile.mkdtemp(prefix=f".trash-{self.final.name}-", dir=self.final.parent))
            os.replace(self.final, trash / "old")
            shutil.rmtree(trash, ignore_errors=True)
        os.replace(self.dir, self.final)
        return self.final

    def discard(self) -> None:
        shutil.rmtree(self.dir, ignore_errors=True)


def _check_ldd(binary: Path, log) -> None:
    if shutil.which("ldd") is None:
        return
    res = subprocess.run(["ldd", str(binary)], capture_output=True, text=True)
    log.write(res.stdout + res.stderr)
    if "not found" in res.stdout:
        raise BuildError(f"{binary} does not find its libraries: "
                         + "; ".join(l.strip() for l in res.stdout.splitlines() if "not found" in l))


def ensure_shim(built: Built, root: Path) -> None:
    """Rebuild the entry's shim in place when the project's shim source changed since."""
    shim = built.entry / "lib" / SHIM_NAME
    if built.manifest.get("shim_source_sha256") == _file_sha(SHIM_SOURCE) and shim.is_file():
        return
    compile_shim(shim, log_path=root / "logs" / built.entry.name / "shim.log")
    manifest = dict(built.manifest, shim_source_sha256=_file_sha(SHIM_SOURCE))
    manifest.pop("format", None), manifest.pop("complete", None)
    _write_manifest(built.entry, manifest)


def _staged_build(root: Path, key: str, what: str, source_path: Path, log_dir: Path,
                  jobs: int | None, quiet: bool, cmake_args: list[str], stage_files,
                  manifest: dict, install: bool = True, before_manifest=None) -> Path:
    """Unpack ``source_path``, build it with CMake (``cmake_args``), let ``stage_files(out,
    stage, log)`` move what it needs into a staging folder (``out``: the installed prefix with
    ``install``, else the build folder) as the step "stage", then ``before_manifest(stage)``,
    the manifest (``manifest`` plus the build time) and the rename into ``root / key``; the
    staging folder is removed on any failure. Returns the committed entry."""
    if not quiet:
        print(f"building {what} from {source_path} into {root / key} (logs: {log_dir})", flush=True)
    stage = _Stage(root, key)
    try:
        with tempfile.TemporaryDirectory(prefix="rcss-build-") as tmp:
            steps = Steps(log_dir, quiet)
            tmp = Path(tmp)
            src: list[Path] = []
            steps.call("unpack", lambda log: src.append(_unpack(source_path, tmp, log)))
            destdir = tmp / "destdir" if install else None
            _cmake_build(steps, src[0], tmp / "build", cmake_args, jobs, destdir)
            out = destdir / str(root / key).lstrip("/") if install else tmp / "build"
            steps.call("stage", lambda log: stage_files(out, stage.dir, log))
        if before_manifest is not None:
            before_manifest(stage.dir)
        _write_manifest(stage.dir, {**manifest, "built_at": time.strftime("%Y-%m-%dT%H:%M:%S")})
        return stage.commit()
    except BaseException:
        stage.discard()
        raise


def build_rcssserver(source: Source, root: Path, jobs: int | None = None,
                     quiet: bool = False) -> Built:
    """The rcssserver entry for ``source`` (built now when absent or incomplete)."""
    final = root / source.key
    manifest = read_manifest(final)
    if manifest is not None:
        built = Built(final, manifest, False)
        ensure_shim(built, root)
        return Built(final, read_manifest(final) or manifest, False)
    log_dir = root / "logs" / source.key
    ensure_build_deps(log_dir, quiet)

    def stage_files(installed: Path, stage: Path, log) -> None:
        for child in installed.iterdir():
            shutil.move(str(child), stage / child.name)
        exe = stage / "bin" / "rcssserver"
        if not exe.is_file() or not os.access(exe, os.X_OK):
            raise BuildError(f"step 'install' left no bin/rcssserver (log: {log_dir / 'install.log'})")

    entry = _staged_build(
        root, source.key, "rcssserver", source.path, log_dir, jobs, quiet,
        rcssserver_cmake_args(str(final)), stage_files, {
            "name": "rcssserver", "source": str(source.path), "source_sha256": source.sha256,
            "rcssserver": "bin/rcssserver", "shim": f"lib/{SHIM_NAME}",
            "shim_source_sha256": _file_sha(SHIM_SOURCE),
            "files": ["bin/rcssserver", f"lib/{SHIM_NAME}"],
            "cmake_args": rcssserver_cmake_args(str(final)),
        }, before_manifest=lambda stage: compile_shim(stage / "lib" / SHIM_NAME,
                                                      log_path=log_dir / "shim.log"))
    steps2 = Steps(log_dir, True)
    steps2.call("check", lambda log: _check_ldd(entry / "bin" / "rcssserver", log))
    return Built(entry, read_manifest(entry), True)


def build_librcsc(source: Source, root: Path, jobs: int | None = None, quiet: bool = False) -> Built:
    """The librcsc install prefix for ``source``."""
    final = root / source.key
    manifest = read_manifest(final)
    if manifest is not None:
        return Built(final, manifest, False)
    log_dir = root / "logs" / source.key
    ensure_build_deps(log_dir, quiet)

    def stage_files(installed: Path, stage: Path, log) -> None:
        for child in installed.iterdir():
            shutil.move(str(child), stage / child.name)
        if not list((stage / "lib").glob("librcsc.so*")):
            raise BuildError(f"step 'install' left no lib/librcsc.so (log: {log_dir / 'install.log'})")

    entry = _staged_build(
        root, source.key, "librcsc", source.path, log_dir, jobs, quiet,
        librcsc_cmake_args(str(final)), stage_files, {
            "name": "librcsc", "source": str(source.path), "source_sha256": source.sha256,
            "prefix": ".", "files": ["lib/librcsc.so", "include/rcsc/types.h"],
            "cmake_args": librcsc_cmake_args(str(final)),
        })
    return Built(entry, read_manifest(entry), True)


def helios_key(helios: Source, librcsc: Source) -> str:
    return f"{helios.key}-{librcsc.sha256[:HASH_CHARS]}"


def build_helios(helios: Source, librcsc: Built, librcsc_src: Source, root: Path,
                 jobs: int | None = None, quiet: bool = False) -> Built:
    """HELIOS base's build/bin (linked against the cached librcsc) as ``<entry>/bin``."""
    key = helios_key(helios, librcsc_src)
    final = root / key
    manifest = read_manifest(final)
    if manifest is not None:
        return Built(final, manifest, False)
    log_dir = root / "logs" / key

    def stage_files(build: Path, stage: Path, log) -> None:
        bin_dir = build / "bin"
        for need in ("sample_player", "player.conf", "formations-dt", "start.sh"):
            if not (bin_dir / need).exists():
                raise BuildError(f"step 'compile' left no build/bin/{need} "
                                 f"(log: {log_dir / 'compile.log'})")
        shutil.copytree(bin_dir, stage / "bin", symlinks=True)
        _check_ldd(stage / "bin" / "sample_player", log)

    entry = _staged_build(
        root, key, "HELIOS base", helios.path, log_dir, jobs, quiet,
        helios_cmake_args(str(librcsc.entry)), stage_files, {
            "name": "helios-base", "source": str(helios.path), "source_sha256": helios.sha256,
            "librcsc": str(librcsc.entry), "librcsc_sha256": librcsc_src.sha256,
            "bin_dir": "bin", "sample_player": "bin/sample_player", "start_sh": "bin/start.sh",
            "files": ["bin/sample_player", "bin/start.sh", "bin/player.conf", "bin/formations-dt"],
            "cmake_args": helios_cmake_args(str(librcsc.entry)),
        }, install=False)
    return Built(entry, read_manifest(entry), True)


# ------------------------------------------------------------------ lookups for other modules

def cached_rcssserver(cache: str | os.PathLike | None = None,
                      archive: str | os.PathLike | None = None) -> Built | None:
    """The complete rcssserver entry of ``archive`` (default: the vendored one); without that
    archive, the newest complete rcssserver entry in the cache. None when not built."""
    root = cache_root(cache)
    try:
        src = resolve_source("rcssserver", archive)
    except BuildError:
        src = None
    if src is not None:
        m = read_manifest(root / src.key)
        return Built(root / src.key, m, False) if m is not None else None
    if archive is not None:
        return None
    found = []
    for entry in root.glob("rcssserver-*"):
        m = read_manifest(entry)
        if m is not None:
            found.append((entry.stat().st_mtime, entry, m))
    if not found:
        return None
    _, entry, m = max(found)
    return Built(entry, m, False)


def cached_helios(cache: str | os.PathLike | None = None, helios_archive=None,
                  librcsc_archive=None) -> Built | None:
    """The complete HELIOS base entry of the given (default: vendored) archives, else the newest
    complete one in the cache; None when not built."""
    root = cache_root(cache)
    try:
        key = helios_key(resolve_source("helios-base", helios_archive),
                         resolve_source("librcsc", librcsc_archive))
        m = read_manifest(root / key)
        return Built(root / key, m, False) if m is not None else None
    except BuildError:
        if helios_archive is not None or librcsc_archive is not None:
            return None
    found = []
    for entry in root.glob("helios-base-*"):
        m = read_manifest(entry)
        if m is not None:
            found.append((entry.stat().st_mtime, entry, m))
    if not found:
        return None
    _, entry, m = max(found)
    return Built(entry, m, False)


def build(archive=None, cache=None, helios: bool = False, librcsc_archive=None,
          helios_archive=None, jobs: int | None = None, quiet: bool = False) -> dict[str, Built]:
    """Build (or find) everything asked for; a dict of ``rcssserver`` and with ``helios``
    also ``librcsc`` and ``helios``."""
    root = cache_root(cache)
    out = {"rcssserver": build_rcssserver(resolve_source("rcssserver", archive), root, jobs, quiet)}
    if helios:
        rsrc = resolve_source("librcsc", librcsc_archive)
        hsrc = resolve_source("helios-base", helios_archive)
        lib = build_librcsc(rsrc, root, jobs, quiet)
        out["librcsc"] = lib
        out["helios"] = build_helios(hsrc, lib, rsrc, root, jobs, quiet)
    return out


def main_build(args) -> int:
    t0 = time.monotonic()
    try:
        done = build(args.archive, args.cache, args.helios, args.librcsc_archive,
                     args.helios_archive, args.jobs, args.quiet)
    except BuildError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("error: build interrupted (nothing half-built was kept)", file=sys.stderr)
        return 130
    srv = done["rcssserver"]
    print(f"rcssserver: {srv.path('rcssserver')}")
    print(f"shim: {srv.path('shim')}")
    if "helios" in done:
        h = done["helios"]
        print(f"librcsc: {done['librcsc'].entry}")
        print(f"sample_player: {h.path('sample_player')}")
        print(f"helios bin: {h.path('bin_dir')}")
    fresh = [k for k, b in done.items() if b.fresh]
    print(f"({'built ' + ', '.join(fresh) if fresh else 'all cached'}; {time.monotonic() - t0:.1f} s)")
    return 0
