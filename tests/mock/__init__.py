"""A mock rcssserver 19 (protocol 19, UDP on loopback) for the test suite.

``MockServer`` (``tests.mock.server``) runs in a background thread; ``tests/conftest.py``
provides it as the ``mock_server`` fixture. The message formats are in ``see``, ``body`` and
``wire``; command parsing in ``commands``; the effects of commands and the simulation step
(via ``agent.physics``) in ``sim``; the scripted opponent in ``defender``.
"""
from .server import MockServer, PlayerSnapshot, WorldSnapshot, running

__all__ = ["MockServer", "PlayerSnapshot", "WorldSnapshot", "running"]
