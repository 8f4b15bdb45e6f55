"""Shared fixtures: ``mock_server`` (a started ``tests.mock.MockServer``, stopped after the
test) and ``raw_client`` (a factory of ``tests.mock.client.RawClient`` bound to it).

Options of the server come from ``@pytest.mark.mock_server(**kwargs)`` on the test (or class /
module), e.g. ``@pytest.mark.mock_server(manual=True, seed=3)``, or from indirect
parametrisation ``@pytest.mark.parametrize("mock_server", [{"synch": False}], indirect=True)``.
"""
from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

_ROOT = str(Path(__file__).resolve().parent.parent)
if _ROOT not in sys.path:  # so that "tests.mock" imports however pytest is started
    sys.path.insert(0, _ROOT)

from tests.mock import MockServer  # noqa: E402
from tests.mock.client import RawClient  # noqa: E402


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers", "mock_server(**kwargs): keyword arguments of the mock_server fixture's "
                   "MockServer (synch, manual, noise, seed, think_timeout, step_seconds, ...)")


@pytest.fixture
def mock_server(request: pytest.FixtureRequest) -> Iterator[MockServer]:
    """A running mock rcssserver 19 on 127.0.0.1 (ephemeral ports ``player_port`` and
    ``trainer_port``); stopped, sockets closed, after the test."""
    kw: dict = {}
    marker = request.node.get_closest_marker("mock_server")
    if marker is not None:
        kw.update(marker.kwargs)
    kw.update(getattr(request, "param", None) or {})
    server = MockServer(**kw).start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture
def raw_client(mock_server: MockServer) -> Iterator[Callable[..., RawClient]]:
    """``raw_client(port=None)`` -> a ``RawClient`` aimed at the mock's player port (or
    ``port``, e.g. ``mock_server.trainer_port``); all are closed after the test."""
    made: list[RawClient] = []

    def make(port: int | None = None, timeout: float = 3.0) -> RawClient:
        c = RawClient("127.0.0.1", mock_server.player_port if port is None else port, timeout)
        made.append(c)
        return c

    yield make
    for c in made:
        c.close()
