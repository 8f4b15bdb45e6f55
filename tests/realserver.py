"""A real rcssserver (19.x) for tests: the pytest fixtures ``loopback_shim``,
``real_server_factory`` and ``real_server``, over :mod:`offline.rcss.server` (whose names this
module re-exports for the tests that import them from here).

The server is found as :func:`offline.rcss.server.find_rcssserver` does: ``$RCSSSERVER``, the
build cache of ``python -m offline.rcss build``, then ``PATH``. Without one every test using the
fixtures is skipped with one line (``NOT_ON_PATH``), unless ``RCSS_REQUIRE_SERVER=1`` (CI, after
building it), which makes them fail instead.

Use in a test module::

    pytest_plugins = ["realserver"]          # registers the fixtures below
    pytestmark = pytest.mark.realserver

    def test_x(real_server):                 # synch_mode=True, coach (trainer) on
        sock.sendto(b"(init T (version 19))\\0", (real_server.host, real_server.port))

    @pytest.mark.parametrize("real_server", [{"synch_mode": False}], indirect=True)
    def test_y(real_server): ...

    def test_z(real_server_factory):
        srv = real_server_factory(synch_mode=True, coach=False, auto_mode=True,
                                  extra_args=["server::half_time=30"])
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Callable, Iterator, Sequence

import pytest

from offline.rcss.server import (BASE_FLAGS, DEFAULT_SHIM_SOURCE, LOOPBACK, NOT_ON_PATH,  # noqa: F401
                                 REQUIRE_ENV, SERVER_ENV, SHIM_SOURCE_ENV, RealServer,
                                 RealServerError, RealServerUnavailable, SocketAddress,
                                 _server_args, _wait_bound, build_loopback_shim, cached_shim,
                                 find_rcssserver, free_udp_ports, loopback_shim as _find_shim,
                                 non_loopback, process_socket_addresses, running_real_server,
                                 server_flags, shim_source, start_real_server, stop_all_servers)

REPO_ROOT = Path(__file__).resolve().parent.parent
FIXTURE_OPTIONS = ("synch_mode", "coach", "referee", "auto_mode", "extra_args")


def server_required() -> bool:
    """``$RCSS_REQUIRE_SERVER`` is set (and not 0): a missing server fails the test."""
    return os.environ.get(REQUIRE_ENV, "") not in ("", "0")


def skip_or_fail(reason: str) -> None:
    """Skip with ``reason``, or fail with it when a server is required."""
    if server_required():
        pytest.fail(f"{reason} (but ${REQUIRE_ENV} is set)", pytrace=False)
    pytest.skip(reason)


# ---------------------------------------------------------------- pytest fixtures

@pytest.fixture(scope="session")
def loopback_shim(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The loopback shim (the build cache's, else compiled once per session); skips without
    rcssserver, shim source or gcc."""
    try:
        if find_rcssserver() is None:
            skip_or_fail(NOT_ON_PATH)
        return _find_shim(tmp_path_factory.mktemp("rcss-shim"))
    except RealServerUnavailable as exc:
        skip_or_fail(str(exc))


@pytest.fixture
def real_server_factory(loopback_shim: Path, tmp_path_factory: pytest.TempPathFactory
                        ) -> Iterator[Callable[..., RealServer]]:
    """A callable ``(synch_mode=True, coach=True, referee=False, auto_mode=False,
    extra_args=()) -> RealServer``; every server it starts is stopped at teardown."""
    started: list[RealServer] = []

    def start(synch_mode: bool = True, extra_args: Sequence[str] = (), *, coach: bool = True,
              referee: bool = False, auto_mode: bool = False) -> RealServer:
        server = start_real_server(tmp_path_factory.mktemp("rcss-run"), loopback_shim,
                                   synch_mode=synch_mode, coach=coach, referee=referee,
                                   auto_mode=auto_mode, extra_args=extra_args)
        started.append(server)
        return server

    try:
        yield start
    finally:
        for server in started:
            server.stop()


@pytest.fixture
def real_server(request: pytest.FixtureRequest, real_server_factory: Callable[..., RealServer]) -> RealServer:
    """A fresh rcssserver on free loopback ports (synch_mode=True, trainer on, unless
    parametrized indirectly with a dict of ``FIXTURE_OPTIONS``, e.g. ``{"synch_mode": False,
    "extra_args": [...]}``); stopped at teardown."""
    options = dict(getattr(request, "param", None) or {})
    unknown = set(options) - set(FIXTURE_OPTIONS)
    if unknown:
        raise ValueError(f"real_server options are {', '.join(FIXTURE_OPTIONS)}, got {sorted(unknown)}")
    return real_server_factory(**options)
