"""agent.connection (UDP) and agent.protocol.session (sans-I/O) against scripted fake servers,
the transcripts and the mock rcssserver."""
from __future__ import annotations

import logging
import math
import socket
import threading
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agent import protocol as P
from agent.commands import Dash, Move, Raw, TurnNeck
from agent.connection import ConnectionFailed, PlayerConnection

DATA = Path(__file__).parent / "data" / "transcripts"


def _free_udp_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def _recv_texts(name: str) -> list[str]:
    return [ln[5:] for ln in (DATA / name).read_text().splitlines() if ln.startswith("recv ")]


class FakeServer:
    """Init port + a per-player port, like rcssserver: answers the n-th init (``answer_on``)
    from a new socket with ``replies``, then records what the player sends there."""

    def __init__(self, replies: list[str], answer_on: int = 1, error: str | None = None):
        self.init_sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.init_sock.bind(("127.0.0.1", 0))
        self.init_sock.settimeout(0.05)
        self.player_sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.player_sock.bind(("127.0.0.1", 0))
        self.player_sock.settimeout(0.05)
        self.port = self.init_sock.getsockname()[1]
        self.player_port = self.player_sock.getsockname()[1]
        self.replies = replies
        self.answer_on = answer_on
        self.error = error
        self.inits: list[bytes] = []
        self.received: list[bytes] = []
        self.client: tuple[str, int] | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self) -> FakeServer:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(2)
        self.init_sock.close()
        self.player_sock.close()

    def push(self, text: str | bytes) -> None:
        data = text if isinstance(text, bytes) else text.encode() + b"\0"
        assert self.client is not None
        self.player_sock.sendto(data, self.client)

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                data, addr = self.init_sock.recvfrom(65536)
                self.inits.append(data)
                if self.error is not None:
                    self.init_sock.sendto(f"(error {self.error})".encode() + b"\0", addr)
                elif len(self.inits) == self.answer_on:
                    self.client = addr
                    for r in self.replies:
                        self.player_sock.sendto(r.encode() + b"\0", addr)
            except socket.timeout:
                pass
            try:
                data, addr = self.player_sock.recvfrom(65536)
                self.received.append(data)
            except socket.timeout:
                pass

    def wait_received(self, n: int, timeout: float = 2.0) -> list[bytes]:
        deadline = time.monotonic() + timeout
        while len(self.received) < n and time.monotonic() < deadline:
            time.sleep(0.005)
        return self.received


INIT_REPLIES = _recv_texts("player_A.txt")[:24]  # init, server_param, player_param, 18 types...


def test_no_server_gives_clear_error_within_timeout():
    port = _free_udp_port()
    conn = PlayerConnection("TeamA", port=port, init_timeout=0.2, init_attempts=2)
    t0 = time.monotonic()
    with pytest.raises(ConnectionFailed) as e:
        conn.connect()
    elapsed = time.monotonic() - t0
    assert elapsed < 0.2 * 2 + 0.5
    assert f"127.0.0.1:{port}" in str(e.value) and "2 attempt" in str(e.value)
    assert e.value.exit_code == 3 and e.value.server_error is None
    assert conn.sock is None  # nothing left open


def test_connect_switches_to_the_reply_port_and_says_bye():
    with FakeServer(INIT_REPLIES) as srv:
        with PlayerConnection("TeamA", port=srv.port, init_timeout=1.0) as conn:
            assert conn.server_addr == ("127.0.0.1", srv.player_port)
            assert (conn.side, conn.unum) == ("l", 1)
            assert srv.inits == [b"(init TeamA (version 19))\0"]
            msgs = []
            deadline = time.monotonic() + 2
            while len(msgs) < 23 and time.monotonic() < deadline:
                msgs += conn.recv_messages(timeout=0.2)
            assert isinstance(msgs[0], P.Init) and isinstance(msgs[1], P.ServerParam)
            assert [type(x).__name__ for x in msgs[3:21]] == ["PlayerType"] * 18
            assert conn.send([Dash(80.0), TurnNeck(math.radians(-20))]) == 1
            conn.done()
            assert srv.wait_received(2)[:2] == [b"(dash 80 0)(turn_neck -20)\0", b"(done)\0"]
        assert srv.wait_received(3)[2] == b"(bye)\0"
        assert not conn.connected


def test_bye_on_keyboard_interrupt():
    with FakeServer(INIT_REPLIES[:1]) as srv:
        with pytest.raises(KeyboardInterrupt):
            with PlayerConnection("TeamA", port=srv.port) as conn:
                conn.send(Move(-10, 0))
                raise KeyboardInterrupt
        assert srv.wait_received(2) == [b"(move -10 0)\0", b"(bye)\0"]


def test_init_is_retried_when_unanswered():
    with FakeServer(INIT_REPLIES[:1], answer_on=2) as srv:
        conn = PlayerConnection("TeamA", port=srv.port, init_timeout=0.3, init_attempts=3)
        init = conn.connect()
        assert init == P.Init("l", 1, "before_kick_off") and len(srv.inits) == 2
        conn.close()


@pytest.mark.parametrize("error", ["no_more_team", "illegal_teamname_or_too_long_teamname",
                                   "no_more_player_or_goalie_or_illegal_client_version"])
def test_error_reply_fails_at_once_with_the_reason(error):
    with FakeServer([], error=error) as srv:
        conn = PlayerConnection("TeamC", port=srv.port, init_timeout=1.0, init_attempts=3)
        t0 = time.monotonic()
        with pytest.raises(ConnectionFailed) as e:
            conn.connect()
        assert time.monotonic() - t0 < 0.9  # no waiting for a timeout, no retry
        assert len(srv.inits) == 1
        assert e.value.server_error == error and e.value.exit_code == 4
        assert f"(error {error})" in str(e.value) and str(srv.port) in str(e.value)
        assert P.explain_error(error) in str(e.value)


def test_recv_messages_skips_malformed_and_logs_once_per_kind(caplog):
    with FakeServer(INIT_REPLIES[:1]) as srv:
        with PlayerConnection("TeamA", port=srv.port) as conn:
            assert isinstance(conn.recv_messages()[0], P.Init)
            caplog.set_level(logging.WARNING, logger="agent.connection")
            for text in ["(see 3 ((f c) 1 x))", "(think)", "(see 4 ((f c) nan 2))", "garbage",
                         "(sense_body 1)", "(see 5 ((b) 1 2)", "(error illegal_command_form)",
                         "(error illegal_command_form)"]:
                srv.push(text)
            srv.push(b"(think)")  # no NUL at all: still one message
            got: list = []
            deadline = time.monotonic() + 2
            while len(got) < 4 and time.monotonic() < deadline:
                got += conn.recv_messages(timeout=0.2)
            assert [type(x).__name__ for x in got] == ["Think", "ErrorReply", "ErrorReply",
                                                       "Think"]
            assert conn.session.malformed == {"see": 3, "?": 1, "sense_body": 1}
            warnings = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
            assert sum("malformed" in w and "'see'" in w for w in warnings) == 1
            assert sum("illegal_command_form" in w for w in warnings) == 1


def test_recv_messages_waits_at_most_timeout():
    with FakeServer(INIT_REPLIES[:1]) as srv:
        with PlayerConnection("TeamA", port=srv.port) as conn:
            conn.recv_messages()
            t0 = time.monotonic()
            assert conn.recv_messages(timeout=0.15) == []
            assert 0.1 < time.monotonic() - t0 < 0.6


def test_session_init_forms_and_team_name_check():
    assert P.PlayerSession("TeamA").init_datagram() == b"(init TeamA (version 19))\0"
    assert P.PlayerSession("TeamA", goalie=True).init_datagram() == \
        b"(init TeamA (version 19) (goalie))\0"
    assert P.PlayerSession("TeamA", reconnect_unum=7).init_datagram() == \
        b"(reconnect TeamA 7)\0"
    for bad in ["Team-A!", "", "x" * 16, "a b"]:
        with pytest.raises(ValueError):
            P.PlayerSession(bad)
    s = P.PlayerSession("TeamA")
    assert s.command_datagrams([Dash(100), Raw("(done)")]) == [b"(dash 100 0)\0", b"(done)\0"]
    assert s.bye_datagram() == b"(bye)\0" and s.state == "closed"


@pytest.mark.parametrize("name,side", [("player_A.txt", "l"), ("player_B.txt", "r")])
def test_session_on_transcript_bytes(name, side):
    s = P.PlayerSession("TeamA" if side == "l" else "TeamB")
    msgs = []
    for text in _recv_texts(name):
        msgs += s.receive(text.replace("\\n", "\n").encode() + b"\0")
    assert s.state == "connected" and (s.side, s.unum, s.play_mode) == (side, 1,
                                                                        "before_kick_off")
    assert not s.malformed and len(msgs) == len(_recv_texts(name))


def test_against_mock_server():
    mock_server = pytest.importorskip("tests.mock.server")
    with mock_server.MockServer(synch=True) as srv:
        with PlayerConnection("TeamA", port=srv.player_port, init_timeout=1.0) as conn:
            kinds: set[str] = set()
            moved = False
            deadline = time.monotonic() + 5
            while time.monotonic() < deadline and not (moved and "see" in kinds):
                for msg in conn.recv_messages(timeout=0.1):
                    kinds.add(msg.KIND)
                    if isinstance(msg, P.Think):
                        if not moved:
                            conn.send(Move(-10, 5))
                            moved = True
                        conn.done()
            assert {"init", "server_param", "player_type", "sense_body", "see"} <= kinds
            assert not conn.session.malformed
            snap = srv.step(1, timeout=5)
            me = snap.players[("l", 1)]
            assert (me.x, me.y) == pytest.approx((-10, 5))


_SAMPLE_TEXTS = [t for n in ("player_A.txt", "player_B.txt") for t in _recv_texts(n)]


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(_SAMPLE_TEXTS), st.binary(max_size=40), st.integers(0, 10_000),
       st.booleans())
def test_receive_loop_never_raises(text, noise, cut, nul):
    """Whatever arrives (truncated, garbage bytes, bad UTF-8, no NUL), the session's receive
    returns a list of messages and counts the malformed ones; it never raises."""
    s = P.PlayerSession("TeamA")
    raw = text.encode()
    for data in (raw[:cut] + noise, noise + raw, raw + b"\0" + noise, noise):
        out = s.receive(data + (b"\0" if nul else b""))
        assert isinstance(out, list) and len(out) <= 1
        assert all(isinstance(x, P.Message) for x in out)
