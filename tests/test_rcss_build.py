"""``python -m offline.rcss``: the build command's cache, manifests and failures, and the
project's loopback shim, without compiling rcssserver (that is ``.ci/run``'s job)."""
from __future__ import annotations

import io
import json
import os
import shutil
import subprocess
import sys
import tarfile
from pathlib import Path

import pytest

from offline.rcss import build as b
from offline.rcss.__main__ import main

ROOT = Path(__file__).resolve().parents[1]


def _tar(path: Path, files: dict[str, str], top: str = "proj") -> Path:
    with tarfile.open(path, "w:gz") as tf:
        for name, text in files.items():
            data = text.encode()
            info = tarfile.TarInfo(f"{top}/{name}")
            info.size = len(data)
            tf.addfile(info, io.BytesIO(data))
    return path


def test_cache_root_and_keys(tmp_path, monkeypatch):
    monkeypatch.setenv(b.CACHE_ENV, str(tmp_path / "c"))
    assert b.cache_root() == (tmp_path / "c").resolve()
    assert b.cache_root(tmp_path / "d") == (tmp_path / "d").resolve()
    monkeypatch.delenv(b.CACHE_ENV)
    assert b.cache_root() == Path.home() / ".cache" / "rcss-dribble"
    arc = _tar(tmp_path / "a.tar.gz", {"CMakeLists.txt": "x"})
    src = b.resolve_source("rcssserver", arc)
    assert src.key == "rcssserver-" + src.sha256[:12] and len(src.sha256) == 64
    # a folder hashes its files: same content, same key; other content, another key
    (tmp_path / "f").mkdir()
    (tmp_path / "f" / "CMakeLists.txt").write_text("x")
    k1 = b.resolve_source("rcssserver", tmp_path / "f").key
    (tmp_path / "f" / "CMakeLists.txt").write_text("y")
    assert b.resolve_source("rcssserver", tmp_path / "f").key != k1
    # a folder of archives: ours by its default name
    vend = tmp_path / "vendor"
    vend.mkdir()
    _tar(vend / b.DEFAULT_ARCHIVES["rcssserver"], {"CMakeLists.txt": "x"})
    assert b.resolve_source("rcssserver", vend).path.name == b.DEFAULT_ARCHIVES["rcssserver"]


def test_an_entry_without_a_complete_manifest_is_never_taken(tmp_path):
    entry = tmp_path / "rcssserver-abc"
    (entry / "bin").mkdir(parents=True)
    (entry / "bin" / "rcssserver").write_text("")
    assert b.read_manifest(entry) is None                      # no manifest: half-built
    (entry / b.MANIFEST).write_text("{not json")
    assert b.read_manifest(entry) is None
    good = {"format": b.MANIFEST_FORMAT, "complete": True, "files": ["bin/rcssserver", "lib/x.so"],
            "rcssserver": "bin/rcssserver", "shim": "lib/x.so"}
    (entry / b.MANIFEST).write_text(json.dumps(good))
    assert b.read_manifest(entry) is None                      # a listed file is missing
    (entry / "lib").mkdir()
    (entry / "lib" / "x.so").write_text("")
    assert b.read_manifest(entry)["rcssserver"] == "bin/rcssserver"
    (entry / b.MANIFEST).write_text(json.dumps(dict(good, complete=False)))
    assert b.read_manifest(entry) is None


def test_where_without_a_build_exits_1(tmp_path, capsys):
    assert main(["where", "--cache", str(tmp_path)]) == 1
    assert "python -m offline.rcss build" in capsys.readouterr().err


def test_a_failed_step_names_itself_and_its_log_and_leaves_no_entry(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(b, "ensure_build_deps", lambda *a, **k: None)
    bad = tmp_path / "bad.tar.gz"
    bad.write_bytes(b"not an archive")
    cache = tmp_path / "cache"
    assert main(["build", "--archive", str(bad), "--cache", str(cache), "--quiet"]) == 1
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "Traceback" not in err
    assert err.startswith("error: step 'unpack' failed") and "unpack.log" in err
    log = Path(err.split("(log: ")[1].rstrip(")"))
    assert log.is_file()
    key = b.resolve_source("rcssserver", bad).key
    assert not (cache / key).exists()
    assert [p.name for p in cache.iterdir()] == ["logs"]      # no staging folder left either


@pytest.mark.skipif(shutil.which("cmake") is None, reason="cmake not on PATH")
def test_a_failing_configure_is_reported(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(b, "ensure_build_deps", lambda *a, **k: None)
    arc = _tar(tmp_path / "p.tar.gz", {"CMakeLists.txt": "message(FATAL_ERROR \"no\")\n"})
    assert main(["build", "--archive", str(arc), "--cache", str(tmp_path / "c"), "--quiet"]) == 1
    err = capsys.readouterr().err
    assert "step 'configure' failed" in err and "configure.log" in err


def test_missing_dependencies_are_named_when_not_root(tmp_path, monkeypatch):
    monkeypatch.setattr(b, "missing_debian_packages", lambda packages=b.DEBIAN_BUILD_DEPS: ["cmake", "flex"])
    monkeypatch.setattr(os, "geteuid", lambda: 1000)
    with pytest.raises(b.BuildError, match="missing Debian build dependencies: cmake flex"):
        b.ensure_build_deps(tmp_path)


def test_the_shim_source_is_package_data():
    text = (ROOT / "pyproject.toml").read_text()
    assert '"offline.rcss" = ["*.c"]' in text
    assert b.SHIM_SOURCE.is_file() and b.SHIM_SOURCE.parent == ROOT / "offline" / "rcss"


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not on PATH")
def test_the_shim_moves_a_wildcard_bind_to_loopback(tmp_path):
    shim = b.compile_shim(tmp_path / b.SHIM_NAME)
    probe = ("import socket\n"
             "s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(('0.0.0.0', 0))\n"
             "t = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); t.bind(('127.0.0.1', 0))\n"
             "print(s.getsockname()[0], t.getsockname()[0])\n")
    env = dict(os.environ, LD_PRELOAD=str(shim))
    out = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == ["127.0.0.1", "127.0.0.1"]
    plain = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                           check=True).stdout.split()
    assert plain == ["0.0.0.0", "127.0.0.1"]
