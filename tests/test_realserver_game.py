"""Whole games on a real rcssserver 19: ``python -m agent.team`` against itself and, when the
HELIOS base build of ``python -m offline.rcss build --helios`` is in the cache, against HELIOS
base's ``start.sh`` team.

The server runs in synch mode with the referee on and in auto mode (kick-off, half time and the
end by themselves), 2 x 3000 cycles, no extra time and no penalties (a draw ends at 6000), short
waits before kick-off and after the end, results written to ``rcssserver.csv`` (the score).
Checked: the game reaches time over and the server exits by itself ("Game Over"); no "missed a
cycle" in the server's log; no traceback or exception in our players' output; each of our 11
players says ``(bye)`` and every process started here is gone afterwards (stopped by its own
pid or process group otherwise). The score and the durations are printed (``-s`` shows them).

Skipped without a server (one line; failed instead with ``RCSS_REQUIRE_SERVER=1``); the HELIOS
game also without the HELIOS build (failed instead with ``RCSS_REQUIRE_HELIOS=1``).
"""
from __future__ import annotations

import csv
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.register_assert_rewrite("realserver")

from offline.rcss.build import cached_helios  # noqa: E402
from realserver import REPO_ROOT  # noqa: E402

pytest_plugins = ["realserver"]
pytestmark = [pytest.mark.realserver, pytest.mark.slow]

GAME_FLAGS = [
    "server::kick_off_wait=20",       # cycles after all 22 connected (synch: 50 ms each at time 0)
    "server::connect_wait=1200",      # kick off anyway after ~60 s when a team is incomplete
    "server::game_over_wait=20",
    "server::nr_extra_halfs=0",
    "server::penalty_shoot_outs=false",
    "CSVSaver::save=true",
    "CSVSaver::filename=rcssserver.csv",
]
GAME_TIMEOUT_S = 1200.0
REQUIRE_HELIOS_ENV = "RCSS_REQUIRE_HELIOS"


def _pgid_members(pgid: int) -> list[int]:
    """Pids whose process group is ``pgid`` (from /proc/<pid>/stat)."""
    out = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / "stat").read_text()
        except OSError:
            continue
        fields = stat[stat.rfind(")") + 2:].split()
        if len(fields) > 2 and int(fields[2]) == pgid and fields[0] != "Z":
            out.append(int(d.name))
    return out


class Group:
    """A process started in its own session; stopped with its whole process group."""

    def __init__(self, cmd: list[str], log: Path, cwd: Path | None = None) -> None:
        self.cmd = cmd
        self.log_path = log
        with open(log, "wb") as f:
            self.proc = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=f,
                                         stderr=subprocess.STDOUT, start_new_session=True)
        self.pgid = self.proc.pid          # start_new_session: the leader's pid is the group id

    def text(self) -> str:
        return self.log_path.read_text(errors="replace")

    def wait(self, timeout_s: float) -> int | None:
        try:
            return self.proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return None

    def stop(self, grace_s: float = 5.0) -> list[int]:
        """SIGINT to the leader (our team stops its players cleanly), then SIGTERM and SIGKILL
        to the group; returns the pids still there after all that (should be none)."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            if self.wait(grace_s) is None:
                pass
        for sig in (signal.SIGTERM, signal.SIGKILL):
            if not _pgid_members(self.pgid):
                break
            try:
                os.killpg(self.pgid, sig)
            except ProcessLookupError:
                break
            deadline = time.monotonic() + grace_s
            while _pgid_members(self.pgid) and time.monotonic() < deadline:
                time.sleep(0.1)
        if self.proc.poll() is None:
            self.proc.wait(timeout=grace_s)
        return _pgid_members(self.pgid)


def _our_team(name: str, port: int, log: Path) -> Group:
    env_cmd = [sys.executable, "-m", "agent.team", "--team", name, "--host", "127.0.0.1",
               "--port", str(port), "--log-level", "info"]
    return Group(env_cmd, log, cwd=REPO_ROOT)


def _wait_connected(server, team: str, n: int, timeout_s: float) -> None:
    """Wait until the server's log shows player ``n`` of ``team`` connected."""
    deadline = time.monotonic() + timeout_s
    while f"({team} {n}) connected" not in server.read_log():
        if time.monotonic() > deadline or not server.is_running():
            pytest.fail(f"{team} {n} did not connect within {timeout_s:.0f} s:\n{server.read_log()[-2000:]}")
        time.sleep(0.2)


def _score(run_dir: Path) -> tuple[str, str, int, int]:
    rows = list(csv.reader((run_dir / "rcssserver.csv").read_text().splitlines(), skipinitialspace=True))
    last = rows[-1]
    return last[1].strip('"'), last[2].strip('"'), int(last[5]), int(last[6])


def _check_our_team(team: Group, name: str) -> dict:
    text = team.text()
    for bad in ("Traceback", "Exception", "decision failed", "error:"):
        assert bad not in text, f"{name}: {bad!r} in its output:\n{text[-3000:]}"
    byes = text.count("sent (bye)")
    assert byes == 11, f"{name}: {byes} players said (bye), not 11:\n{text[-3000:]}"
    played = [(int(c), int(m)) for c, m in re.findall(r"played (\d+) cycles, missed (\d+)", text)]
    assert len(played) == 11, f"{name}: {len(played)} players reported their cycles"
    return {"cycles": [c for c, _ in played], "missed": sum(m for _, m in played)}


def _play(real_server_factory, tmp_path: Path, right_team) -> dict:
    """One whole game: our team on the left, ``right_team(port, log_path)`` on the right."""
    t0 = time.monotonic()
    server = real_server_factory(synch_mode=True, coach=False, auto_mode=True, extra_args=GAME_FLAGS)
    groups: list[Group] = []
    try:
        left = _our_team("Dribblers", server.port, tmp_path / "left.log")
        groups.append(left)
        _wait_connected(server, "Dribblers", 11, 90.0)   # ours first: the left side
        right = right_team(server.port, tmp_path / "right.log")
        groups.append(right)
        code = server.wait(GAME_TIMEOUT_S)
        game_s = time.monotonic() - t0
        log = server.read_log()
        assert code is not None, f"the game did not end within {GAME_TIMEOUT_S:.0f} s:\n{log[-2000:]}"
        assert "Game Over" in log, log[-2000:]
        assert "missed a cycle" not in log, log[-2000:]
        # our players leave when the server has been silent for their timeout (10 s)
        for g in groups:
            if g.wait(60.0) is None and g is left:
                pytest.fail(f"our team did not leave after the server ended:\n{g.text()[-2000:]}")
        left_team, right_name, ls, rs = _score(server.run_dir)
        return {"game_s": game_s, "left": left, "right": right, "score": (left_team, right_name, ls, rs),
                "server_log": log}
    finally:
        leftovers = {g.log_path.stem: g.stop() for g in groups}   # pids still there, per side
        server.stop()
        assert all(not v for v in leftovers.values()), f"processes left over: {leftovers}"


def test_whole_game_against_ourselves(real_server_factory, tmp_path) -> None:
    res = _play(real_server_factory, tmp_path,
                lambda port, log: _our_team("Mirror", port, log))
    left = _check_our_team(res["left"], "Dribblers")
    right = _check_our_team(res["right"], "Mirror")
    l, r, ls, rs = res["score"]
    print(f"\nwhole game vs ourselves: {l} {ls} - {rs} {r}, {res['game_s']:.0f} s wall "
          f"({6000 / res['game_s']:.0f} cycles/s); players' missed cycles {left['missed']} + "
          f"{right['missed']}; cycles acted per player {min(left['cycles'] + right['cycles'])}-"
          f"{max(left['cycles'] + right['cycles'])}")
    assert (l, r) == ("Dribblers", "Mirror")


@pytest.fixture
def helios_bin() -> Path:
    built = cached_helios()
    if built is None:
        reason = "HELIOS base not built (python -m offline.rcss build --helios); HELIOS game skipped"
        if os.environ.get(REQUIRE_HELIOS_ENV, "") not in ("", "0"):
            pytest.fail(f"{reason} (but ${REQUIRE_HELIOS_ENV} is set)", pytrace=False)
        pytest.skip(reason)
    return built.path("bin_dir")


def test_whole_game_against_helios_base(real_server_factory, helios_bin, tmp_path) -> None:
    def helios(port: int, log: Path) -> Group:
        # -C: no online coach (the server's olcoach port is its own; our side has none either)
        return Group(["sh", str(helios_bin / "start.sh"), "-h", "127.0.0.1", "-p", str(port),
                      "-t", "HELIOS_base", "-C"], log, cwd=helios_bin)

    res = _play(real_server_factory, tmp_path, helios)
    ours = _check_our_team(res["left"], "Dribblers")
    l, r, ls, rs = res["score"]
    print(f"\nwhole game vs HELIOS base: {l} {ls} - {rs} {r}, {res['game_s']:.0f} s wall "
          f"({6000 / res['game_s']:.0f} cycles/s); our players' missed cycles {ours['missed']}")
    assert (l, r) == ("Dribblers", "HELIOS_base")
