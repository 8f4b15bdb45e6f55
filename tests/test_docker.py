"""The Docker files are consistent with the package (no Docker engine runs here to build them)."""
from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def test_dockerfile_targets_and_entrypoints_exist():
    text = (ROOT / "docker" / "Dockerfile").read_text()
    targets = re.findall(r"^FROM \S+ AS (\S+)$", text, re.M)
    assert {"base", "build-plans", "team", "rcssserver-build", "rcssserver"} <= set(targets)
    for mod in re.findall(r'ENTRYPOINT \["python", "-m", "([\w.]+)"', text):
        assert importlib.util.find_spec(mod) is not None, mod
    for src in re.findall(r"^COPY (?!--from=)(\S+) ", text, re.M):
        assert (ROOT / src).exists(), src
    assert "RCSS_HOST" in text and "RCSS_PORT" in text and "RCSS_TEAM" in text


def test_compose_runs_the_team_against_the_server_built_from_source():
    doc = yaml.safe_load((ROOT / "docker" / "compose.yaml").read_text())
    services = doc["services"]
    targets = re.findall(r"^FROM \S+ AS (\S+)$", (ROOT / "docker" / "Dockerfile").read_text(), re.M)
    server = services["rcssserver"]
    assert server["build"]["target"] == "rcssserver"
    vendor = server["build"]["additional_contexts"]["vendor"]
    archive = server["build"]["args"]["RCSSSERVER_ARCHIVE"]
    from offline.rcss.build import DEFAULT_ARCHIVES, VENDOR_DIR
    assert archive == DEFAULT_ARCHIVES["rcssserver"]
    assert (ROOT / "docker" / vendor).resolve() == VENDOR_DIR.resolve()
    assert "server::auto_mode=true" in server["command"]
    team = services["team"]
    assert team["build"]["target"] in targets and team["environment"]["RCSS_HOST"] == "rcssserver"
    assert services["build-plans"]["build"]["target"] in targets
    assert any(v.endswith(":/out") for v in services["build-plans"]["volumes"])


def test_server_stage_builds_as_the_build_command_does():
    """The Dockerfile's rcssserver stage installs the build command's Debian dependencies and
    configures with its cmake flags (offline/rcss/build.py), for its prefix /opt/rcssserver."""
    from offline.rcss.build import DEBIAN_BUILD_DEPS, rcssserver_cmake_args
    text = (ROOT / "docker" / "Dockerfile").read_text()
    stage = text[text.index("AS rcssserver-build"):text.index("AS rcssserver\n")]
    install = re.search(r"apt-get install -y --no-install-recommends ([^\\&]+)", stage).group(1).split()
    assert set(DEBIAN_BUILD_DEPS) <= set(install)
    configure = re.search(r"cmake -S /src -B /build ([^;\n]+);", stage).group(1).split()
    assert configure == rcssserver_cmake_args("/opt/rcssserver")
    assert "cmake --build /build" in stage and "cmake --install /build" in stage
    assert "ARG RCSSSERVER_ARCHIVE=" in stage and "ARG RCSSSERVER_URL=" in stage


def test_player_reads_host_port_team_from_the_environment(monkeypatch):
    from agent.__main__ import parser
    monkeypatch.setenv("RCSS_HOST", "10.1.2.3")
    monkeypatch.setenv("RCSS_PORT", "6123")
    monkeypatch.setenv("RCSS_TEAM", "Envy")
    args = parser().parse_args([])
    assert (args.host, args.port, args.team) == ("10.1.2.3", 6123, "Envy")
