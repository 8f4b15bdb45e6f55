"""Smoke test against a real rcssserver 19 (skipped unless one is found: $RCSSSERVER, the
build cache of ``python -m offline.rcss build``, PATH).

A raw UDP client connects as a v19 player (port ``server::port``) and as the trainer
(``server::coach_port``), checks the handshake lines seen in the shared transcripts, moves the
player with ``agent.commands.Move`` and checks the trainer's ``(look)`` reports that position.
The fixture's own checks (skip message, argument validation) run without a server.
"""
from __future__ import annotations

import re
import socket
import time

import pytest

pytest.register_assert_rewrite("realserver")

from agent.commands import Move  # noqa: E402
from realserver import (NOT_ON_PATH, LOOPBACK, RealServerUnavailable, non_loopback,
                        start_real_server)  # noqa: E402

pytest_plugins = ["realserver", "pytester"]

TIMEOUT_S = 3.0
N_PLAYER_TYPES = 18
_NUM = r"(-?[0-9.]+(?:e-?[0-9]+)?)"


def _send(sock: socket.socket, addr: tuple[str, int], text: str) -> None:
    sock.sendto(text.encode() + b"\0", addr)


def _recv(sock: socket.socket, deadline: float) -> tuple[str, tuple[str, int]]:
    sock.settimeout(max(0.01, deadline - time.monotonic()))
    data, addr = sock.recvfrom(16384)
    return data.rstrip(b"\0").decode(errors="replace"), addr


def _recv_until(sock: socket.socket, addr: tuple[str, int] | None, done, what: str) -> list[str]:
    """Receive until ``done(msg)``; answer ``(think)`` with ``(done)``. Returns all messages."""
    deadline = time.monotonic() + TIMEOUT_S
    got: list[str] = []
    while True:
        try:
            msg, _ = _recv(sock, deadline)
        except socket.timeout:
            pytest.fail(f"timed out waiting for {what}; got {[m[:60] for m in got]}")
        got.append(msg)
        if msg == "(think)" and addr is not None:
            _send(sock, addr, "(done)")
        if done(msg):
            return got


def _udp() -> socket.socket:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind((LOOPBACK, 0))
    return s


def _check_params(msgs: list[str], server, *, player: bool) -> None:
    params = [m for m in msgs if m.startswith("(server_param ")]
    assert len(params) == 1
    sp = params[0]
    assert f"(port {server.port})" in sp
    assert f"(coach_port {server.coach_port})" in sp
    assert f"(olcoach_port {server.olcoach_port})" in sp
    assert f"(synch_mode {int(server.synch_mode)})" in sp
    assert "(coach 1)" in sp
    assert sum(m.startswith("(player_param ") for m in msgs) == 1
    ids = [int(re.match(r"\(player_type \(id (\d+)\)", m).group(1)) for m in msgs
           if m.startswith("(player_type ")]
    assert ids == list(range(N_PLAYER_TYPES))
    assert (msgs[-1] == "(ok synch_see)") is player


@pytest.mark.realserver
@pytest.mark.parametrize("real_server", [{"synch_mode": True}, {"synch_mode": False}],
                         indirect=True, ids=["synch", "realtime"])
def test_player_and_trainer_handshake_move_and_look_agree(real_server) -> None:
    player, trainer = _udp(), _udp()
    try:
        # player: (init ...) to server::port, reply from a new ephemeral port
        _send(player, real_server.player_address, "(init Smoke (version 19))")
        first, p_addr = _recv(player, time.monotonic() + TIMEOUT_S)
        assert first == "(init l 1 before_kick_off)"
        assert p_addr[0] == LOOPBACK and p_addr[1] != real_server.port
        msgs = _recv_until(player, p_addr, lambda m: m == "(ok synch_see)", "(ok synch_see)")
        _check_params([m for m in msgs if m.startswith(("(server_param", "(player_param",
                                                         "(player_type", "(ok synch_see"))],
                      real_server, player=True)

        # trainer: (init (version 19)) to server::coach_port
        _send(trainer, real_server.trainer_address, "(init (version 19))")
        first, t_addr = _recv(trainer, time.monotonic() + TIMEOUT_S)
        assert first == "(init ok)"
        assert t_addr[0] == LOOPBACK and t_addr[1] != real_server.coach_port
        msgs = _recv_until(trainer, None, lambda m: m.startswith(f"(player_type (id {N_PLAYER_TYPES - 1})"),
                           "the last player_type")
        _check_params(msgs, real_server, player=False)

        # every socket of the server, per-client ones included, is on loopback
        addrs = real_server.bound_addresses()
        assert non_loopback(addrs) == []
        assert {real_server.port, real_server.coach_port, real_server.olcoach_port} <= {a.port for a in addrs}
        assert len([a for a in addrs if a.proto == "udp"]) >= 5  # 3 listen + player + trainer

        # move before kick-off, confirmed by the player's (move 1) counter
        x, y = -20.5, 7.25
        _send(player, p_addr, Move(x, y).to_wire())
        _send(player, p_addr, "(sense_body)")
        _recv_until(player, p_addr, lambda m: m.startswith("(sense_body ") and "(move 1)" in m,
                    "sense_body with (move 1)")

        _send(trainer, t_addr, "(look)")
        look = _recv_until(trainer, None, lambda m: m.startswith("(ok look "), "(ok look ...)")[-1]
        m = re.search(r'\(\(p "Smoke" 1\) ' + " ".join([_NUM] * 6) + r"\)", look)
        assert m, look
        px, py, vx, vy = (float(v) for v in m.groups()[:4])
        assert (px, py) == pytest.approx((x, y), abs=1e-6)
        assert (vx, vy) == (0.0, 0.0)
        assert re.search(r"\(\(b\) 0 0 0 0\)", look), look

        _send(player, p_addr, "(bye)")
        assert real_server.is_running()
    finally:
        player.close()
        trainer.close()


def _no_server_anywhere(monkeypatch, where) -> None:
    """No $RCSSSERVER, an empty build cache, nothing on PATH, no requirement of a server."""
    monkeypatch.delenv("RCSSSERVER", raising=False)
    monkeypatch.delenv("RCSS_REQUIRE_SERVER", raising=False)
    monkeypatch.setenv("RCSS_DRIBBLE_CACHE", str(where))
    monkeypatch.setenv("PATH", str(where))


def test_start_without_rcssserver_on_path_is_unavailable(tmp_path, monkeypatch) -> None:
    _no_server_anywhere(monkeypatch, tmp_path)
    with pytest.raises(RealServerUnavailable, match=re.escape(NOT_ON_PATH)):
        start_real_server(tmp_path, tmp_path / "libbind_loopback.so")


def test_fixture_skips_without_rcssserver_on_path(pytester, monkeypatch) -> None:
    empty = pytester.mkdir("emptybin")
    _no_server_anywhere(monkeypatch, empty)
    pytester.makepyfile(test_inner="""
        pytest_plugins = ["realserver"]
        def test_uses_server(real_server):
            raise AssertionError("must not run without rcssserver")
    """)
    result = pytester.runpytest_inprocess("-p", "no:cacheprovider", "-rs")
    result.assert_outcomes(skipped=1)
    result.stdout.fnmatch_lines([f"*{NOT_ON_PATH}*"])


@pytest.mark.parametrize("bad", ["server::port=6000", "server::coach_port=6001", "synch_mode=true",
                                 "server::half_time", "--verbose"])
def test_extra_args_are_validated(tmp_path, bad) -> None:
    with pytest.raises(ValueError, match="rcssserver"):
        start_real_server(tmp_path, tmp_path / "shim.so", extra_args=[bad],
                          executable=str(tmp_path / "no-such-rcssserver"))
