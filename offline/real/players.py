"""Our trial players (the dribbler, the ``player`` defender): a `_HoldBrain` sends no body
command while the trainer places them (``release_time``), so a trial starts from exactly the
placed state, and records the dribbler's last kick for the strict judge (`kick_in`).
They play in processes of their own, forked from the trials' one
(`agent.process.PlayerProcess`: their decisions run beside the trainer's and the chaser's
threads instead of sharing one interpreter lock; each is stopped by its pid when the trials end
or fail, and a player that dies stops the trials at the next start); ``RCSS_TRIAL_THREADS=1``
plays them in threads of this process, as before (`use_processes`). The release cycle is shared
memory and is set before the last settling step, so a player in a process starts from the same
cycle as a thread did.
"""
from __future__ import annotations

import os

from agent.behaviours import Brain
from agent.commands import Kick, Turn
from agent.process import shared_int, value_property

from .rules import Frame


class _HoldBrain:
    """A Brain that sends no body command (a zero turn) while the server time is below
    ``release_time``; it still decides, so its view and neck keep working. ``release_time``
    lives in shared memory, so a player forked from here (`PlayerProcess`) sees every change;
    ``known`` are skills the child inherits (swapped by index, not pickled)."""

    def __init__(self, brain: Brain, known=()) -> None:
        self.brain = brain
        self.known = list(known)
        self._release = shared_int()
        self._kick = shared_kick()

    release_time = value_property("_release")

    def decide(self, world):
        out = self.brain.decide(world)
        if world.time < self._release.value:
            out = [Turn(0.0)] + [c for c in out if not getattr(c, "body", False)]
        elif isinstance(out[0], Kick):
            self._kick[:] = (world.time, out[0].power, out[0].direction)
        return out

    def __getattr__(self, name):
        if name in ("brain", "known", "_release", "_kick"):     # not set yet (e.g. unpickling)
            raise AttributeError(name)
        return getattr(self.brain, name)


def _set_brain_attr(hold: _HoldBrain, name: str, value, index: int | None = None) -> None:
    """In a player process: ``hold.brain.<name> = value`` (a known skill by its index)."""
    setattr(hold.brain, name, hold.known[index] if index is not None else value)


class _RemoteBrain:
    """The parent's view of a player process's Brain: reads the inherited copy, forwards every
    attribute set (``sides.holds[0].brain.skill = skill``) to the child."""

    def __init__(self, hold: _HoldBrain, proc) -> None:
        object.__setattr__(self, "_hold", hold)
        object.__setattr__(self, "_proc", proc)

    def __getattr__(self, name):
        return getattr(self._hold.brain, name)

    def __setattr__(self, name, value) -> None:
        index = next((i for i, k in enumerate(self._hold.known) if k is value), None)
        self._proc.apply(_set_brain_attr, name, None if index is not None else value, index)
        setattr(self._hold.brain, name, value)


class _RemoteHold:
    """The parent's handle on the `_HoldBrain` of a player process: ``release_time`` is the
    shared one, ``brain`` a `_RemoteBrain`."""

    def __init__(self, hold: _HoldBrain, proc) -> None:
        self._release = hold._release
        self._kick = hold._kick
        self.brain = _RemoteBrain(hold, proc)

    release_time = value_property("_release")


def shared_kick():
    """(cycle, power, direction) of a kick in shared memory, seen by a process forked later."""
    import multiprocessing
    return multiprocessing.get_context("fork").RawArray("d", [-1.0, 0.0, 0.0])


def kick_in(hold, before: Frame) -> tuple[float, float] | None:
    """The dribbler's kick (power, direction rad) sent in the cycle of ``before``, if any:
    ``hold`` a `_HoldBrain` or its `_RemoteHold`, whose shared ``_kick`` the trial brain
    writes (cycle, power, direction) with every kick it sends."""
    t, power, direction = hold._kick[:]
    return (power, direction) if before.time is not None and int(t) == before.time else None


def use_processes() -> bool:
    """Whether our trial players (dribbler, ``player`` defender) play in processes of their
    own (`agent.process.PlayerProcess`, the default on Linux) rather than threads of this one
    (``RCSS_TRIAL_THREADS=1``)."""
    return os.environ.get("RCSS_TRIAL_THREADS", "") not in ("1", "true", "yes") and \
        hasattr(os, "fork")
