"""`plans` (numpy, scipy) and the simulator, imported once, in a background thread at a cold start.

numpy and scipy take most of a cold start's CPU: the page, its first document and its first
view are answered without them (`offline.editor.quickdoc`, `lazylib`, `quickview`), and a
daemon thread imports them once the first view is out. A request that needs `plans` before
then imports it itself (`mods`).
"""
from __future__ import annotations

import threading
import time

_MODULES: dict = {}
_IMPORT_LOCK = threading.Lock()
FIRST_VIEW = threading.Event()
BACKGROUND = threading.Event()        # set: the background import is started (or not wanted)


def mods() -> dict:
    """``{"plans": plans, "doc": offline.editor.document}``, imported on the first call."""
    if not _MODULES:
        with _IMPORT_LOCK:
            if not _MODULES:
                import plans
                from . import document
                _MODULES.update(plans=plans, doc=document)
    return _MODULES


def quick() -> bool:
    """True while `plans` is not imported yet: the first requests are answered without it."""
    return not _MODULES


def start_background(wait: float = 3.0) -> None:
    """Import `plans`, then the simulator, in a daemon thread, 0.3 s after the first view is
    answered (or after ``wait`` s): not while the first requests are served (they would share
    the GIL with the imports) nor while the page draws them."""
    if BACKGROUND.is_set():
        return
    BACKGROUND.set()

    def imp() -> None:
        if FIRST_VIEW.wait(wait):
            time.sleep(0.3)             # the page draws the first view meanwhile (2 cores)
        mods()
        import offline.simulate  # noqa: F401
        import agent.skills.dribble  # noqa: F401
    threading.Thread(target=imp, daemon=True).start()


def first_view_out() -> None:
    """The first view is answered: start the imports (PLAY then answers without their wait)."""
    FIRST_VIEW.set()
    start_background()


class Module:
    """A module of `mods` by key, imported when an attribute is first asked for."""

    def __init__(self, key: str) -> None:
        self._key = key

    def __getattr__(self, name: str):
        return getattr(mods()[self._key], name)


plans = Module("plans")
docmod = Module("doc")
