"""Where a plan-library build's cells run: ``concurrent.futures`` executors for the build.

`InlineExecutor` runs each cell in this process (``--workers 1``), `available_cores` sizes the
process pool, `_dask_executor` connects to a Dask cluster (``--dask ADDRESS``).
"""
from __future__ import annotations

import concurrent.futures as cf
import os

from .config import ConfigError


class InlineExecutor(cf.Executor):
    """Runs each call at submit, in this process (``--workers 1``)."""

    def submit(self, fn, /, *args, **kwargs) -> cf.Future:
        fut: cf.Future = cf.Future()
        try:
            fut.set_result(fn(*args, **kwargs))
        except BaseException as exc:
            if isinstance(exc, (KeyboardInterrupt, SystemExit)):
                raise
            fut.set_exception(exc)
        return fut


def available_cores() -> int:
    """Cores this process may run on."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def _dask_executor(address: str):
    try:
        from distributed import Client
    except ImportError:
        raise ConfigError("--dask needs the 'dask' extra (pip install 'rcss-dribble[dask]'), "
                          "which is not installed") from None
    try:
        client = Client(address, timeout="10s")
    except Exception as exc:
        raise ConfigError(f"cannot reach the Dask scheduler at {address!r}: {exc}") from None
    return client
