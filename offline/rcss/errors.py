"""The real-server errors of `offline.rcss` (raised by `offline.rcss.server` and
`offline.rcss.loopback`)."""
from __future__ import annotations


class RealServerUnavailable(RuntimeError):
    """rcssserver, the shim source or gcc is missing: real-server runs cannot happen here."""


class RealServerError(RuntimeError):
    """rcssserver was found but did not start, or bound a non-loopback address."""
