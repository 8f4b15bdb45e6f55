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
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
import time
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
SHIM_SOURCE = Path(__file__).resolve().with_name("bind_loopback.c")
SHIM_NAME = "libbind_loopback.so"
MANIFEST = "MANIFEST.json"
MANIFEST_FORMAT = 1
HASH_CHARS = 12

DEBIAN_BUILD_DEPS = ("g++", "make", "cmake", "flex", "bison", "libboost-dev",
                     "libboost-system-dev", "libboost-filesystem-dev", "zlib1g-dev")
BUILD_TOOLS = ("g++", "gcc", "make", "cmake", "flex", "bison")


class BuildError(RuntimeError):
    """A build step failed; the message names the step and its log (one line)."""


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


# ------------------------------------------------------------------ running steps

class Steps:
    """Runs the build steps of one entry, each with its own log file."""

    def __init__(self, log_dir: Path, quiet: bool = False) -> None:
        self.log_dir = log_dir
        self.quiet = quiet
        log_dir.mkdir(parents=True, exist_ok=True)

    def run(self, step: str, cmd: list[str], cwd: Path | None = None,
            env: dict | None = None) -> None:
        log = self.log_dir / f"{step}.log"
        t0 = time.monotonic()
        if not self.quiet:
            print(f"  {step}: {' '.join(cmd)}", flush=True)
        with open(log, "w") as f:
            f.write(f"$ {' '.join(cmd)}\n# cwd {cwd}\n")
            f.flush()
            try:
                # its own process group, so that an interrupt stops make and the compilers too
                proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                                        stdout=f, stderr=subprocess.STDOUT, start_new_session=True)
            except OSError as exc:
                raise BuildError(f"step {step!r} failed: {_one_line(exc)} (log: {log})") from None
            try:
                code = proc.wait()
            except BaseException:
                _kill_group(proc)
                raise
        if code != 0:
            raise BuildError(f"step {step!r} failed with exit code {code} (log: {log})")
        if not self.quiet:
            print(f"  {step}: ok ({time.monotonic() - t0:.0f} s)", flush=True)

    def call(self, step: str, fn) -> None:
        """A Python step (unpacking, copying); its exception becomes a BuildError."""
        log = self.log_dir / f"{step}.log"
        try:
            with open(log, "w") as f:
                fn(f)
        except BuildError:
            raise
        except Exception as exc:
            with open(log, "a") as f:
                f.write(f"error: {exc!r}\n")
            raise BuildError(f"step {step!r} failed: {_one_line(exc)} (log: {log})") from None


def _kill_group(proc: subprocess.Popen) -> None:
    """SIGTERM, then SIGKILL, to the step's process group (started with its own session)."""
    import signal
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            break
        try:
            proc.wait(timeout=5)
            break
        except subprocess.TimeoutExpired:
            continue
    time.sleep(0.2)
    try:
        os.killpg(proc.pid, signal.SIGKILL)   # anything the leader left behind
    except ProcessLookupError:
        pass


def _one_line(exc: BaseException, limit: int = 200) -> str:
    text = " ".join(str(exc).split())
    return text if len(text) <= limit else text[:limit] + "..."


def _unpack(src: Path, dest: Path, log) -> Path:
    """Unpack an archive (or copy a folder) into ``dest``; return the folder with CMakeLists.txt."""
    if src.is_dir():
        shutil.copytree(src, dest / "src", symlinks=True,
                        ignore=shutil.ignore_patterns(".git", "build"))
        top = dest / "src"
    else:
        with tarfile.open(src) as tf:
            members = tf.getmembers()
            for m in members:
                p = Path(m.name)
                if p.is_absolute() or ".." in p.parts:
                    raise BuildError(f"archive {src}: unsafe member path {m.name!r}")
            try:
                tf.extractall(dest / "src", filter="data")
            except TypeError:  # Python < 3.12 without extraction filters
                tf.extractall(dest / "src")
        tops = [p for p in (dest / "src").iterdir()]
        top = tops[0] if len(tops) == 1 and tops[0].is_dir() else dest / "src"
    if not (top / "CMakeLists.txt").exists():
        raise BuildError(f"source {src}: no CMakeLists.txt at its top")
    log.write(f"unpacked {src} into {top}\n")
    return top


def _jobs(jobs: int | None) -> str:
    return str(jobs or os.cpu_count() or 1)


def _cmake_build(steps: Steps, src: Path, build: Path, args: list[str], jobs: int | None,
                 destdir: Path | None) -> None:
    steps.run("configure", ["cmake", "-S", str(src), "-B", str(build), *args])
    steps.run("compile", ["cmake", "--build", str(build), "--parallel", _jobs(jobs)])
    if destdir is not None:
        env = dict(os.environ, DESTDIR=str(destdir))
        steps.run("install", ["cmake", "--install", str(build)], env=env)


def compile_shim(out: Path, source: Path = SHIM_SOURCE, log_path: Path | None = None) -> Path:
    """gcc the loopback shim into ``out`` (a .so path), atomically; BuildError on failure."""
    gcc = shutil.which("gcc") or shutil.which("cc")
    if gcc is None:
        raise BuildError("no C compiler (gcc) on PATH for the loopback shim")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + f".{os.getpid()}.tmp")
    res = subprocess.run([gcc, "-O2", "-shared", "-fPIC", "-o", str(tmp), str(source), "-ldl"],
                         capture_output=True, text=True)
    if log_path is not None:
        log_path.parent.mkdir(parents=True, exist_ok=True)
        log_path.write_text(res.stdout + res.stderr)
    if res.returncode != 0 or not tmp.is_file():
        tmp.unlink(missing_ok=True)
        where = f" (log: {log_path})" if log_path else f": {res.stderr.strip()}"
        raise BuildError(f"step 'shim' failed: gcc could not build {source}{where}")
    os.replace(tmp, out)
    return out


def _file_sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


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
