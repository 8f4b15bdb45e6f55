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
    assert {"base", "build-plans", "team"} <= set(targets)
    for mod in re.findall(r'ENTRYPOINT \["python", "-m", "([\w.]+)"', text):
        assert importlib.util.find_spec(mod) is not None, mod
    for src in re.findall(r"^COPY (\S+) ", text, re.M):
        assert (ROOT / src).exists(), src
    assert "RCSS_HOST" in text and "RCSS_PORT" in text and "RCSS_TEAM" in text


def test_compose_runs_the_team_against_a_named_server_image():
    doc = yaml.safe_load((ROOT / "docker" / "compose.yaml").read_text())
    services = doc["services"]
    assert services["rcssserver"]["image"].startswith("${RCSSSERVER_IMAGE:?")
    team = services["team"]
    targets = re.findall(r"^FROM \S+ AS (\S+)$", (ROOT / "docker" / "Dockerfile").read_text(), re.M)
    assert team["build"]["target"] in targets and team["environment"]["RCSS_HOST"] == "rcssserver"
    assert services["build-plans"]["build"]["target"] in targets
    assert any(v.endswith(":/out") for v in services["build-plans"]["volumes"])


def test_player_reads_host_port_team_from_the_environment(monkeypatch):
    from agent.__main__ import parser
    monkeypatch.setenv("RCSS_HOST", "10.1.2.3")
    monkeypatch.setenv("RCSS_PORT", "6123")
    monkeypatch.setenv("RCSS_TEAM", "Envy")
    args = parser().parse_args([])
    assert (args.host, args.port, args.team) == ("10.1.2.3", 6123, "Envy")
