"""The build's steps (`offline.rcss.build`): subprocesses with their logs, unpacking an
archive, a cmake configure / build / install, compiling the loopback shim."""
from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tarfile
import time
from pathlib import Path

from .sources import BuildError

SHIM_SOURCE = Path(__file__).resolve().with_name("bind_loopback.c")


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
