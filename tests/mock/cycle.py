"""The mock server's cycle loop: waiting for datagrams, the synch and real-time loops, each
cycle's step and sense_body / hear / see / see_global, the think phase that waits for
``(done)``, and the scripted defenders' turns (mixed into ``MockServer``)."""
from __future__ import annotations

import select
import socket
import sys
import time as _time

from . import see as see_mod
from .body import sense_body
from .defender import ScriptedDefender
from .session import HEAR_MAX, _Client, _PlayerClient, _TrainerClient
from .state import Player

MAX_MESG = 8192


class Cycles:
    """The loop part of ``MockServer``: uses its sockets, ``world``, ``sim``, clients, lock,
    ``_stop`` and modes, and ``_dispatch`` / ``_deliver_audio`` / ``_apply_player_command``."""

    def _sockets(self) -> list[socket.socket]:
        socks = [self.player_sock, self.trainer_sock]
        socks += [c.sock for c in self._players]
        if self._trainer is not None:
            socks.append(self._trainer.sock)
        return socks

    def _poll(self, timeout: float) -> None:
        """Wait up to ``timeout`` s for datagrams and handle all that are there."""
        try:
            ready, _, _ = select.select(self._sockets(), [], [], max(0.0, timeout))
        except (OSError, ValueError):
            return
        for s in ready:
            while True:
                try:
                    data, addr = s.recvfrom(MAX_MESG)
                except (BlockingIOError, InterruptedError):
                    break
                except OSError:
                    break
                with self._lock:
                    self._dispatch(s, data, addr)

    def _run(self) -> None:
        try:
            if self.synch:
                self._run_synch()
            else:
                self._run_realtime()
        except BaseException as exc:  # reported by stop() / step()
            self._error = exc
            print(f"mock rcssserver thread failed: {exc!r}", file=sys.stderr)
        finally:
            with self._cycle_done:
                self._cycle_done.notify_all()

    def _run_synch(self) -> None:
        while not self._stop.is_set():
            if self.manual:
                while not self._stop.is_set():
                    with self._lock:
                        if self._requested > 0:
                            self._requested -= 1
                            break
                    self._poll(0.01)
                if self._stop.is_set():
                    return
            self._cycle_phase()
            self._think_phase()
            with self._cycle_done:
                self._finished += 1
                self._cycle_done.notify_all()
            if self.world.time <= 0 and self.before_kickoff_sleep > 0:
                self._poll(self.before_kickoff_sleep)

    def _run_realtime(self) -> None:
        next_tick = _time.monotonic() + self.step_seconds
        while not self._stop.is_set():
            self._poll(next_tick - _time.monotonic())
            if _time.monotonic() < next_tick:
                continue
            next_tick += self.step_seconds
            self._cycle_phase()
            with self._lock:
                for p, brain in self._defenders:
                    self._act_scripted(p, brain)
            with self._cycle_done:
                self._cycle_done.notify_all()

    def _cycle_phase(self) -> None:
        """Step, then sense_body, audio, see (when due) and see_global to everyone."""
        with self._lock:
            self.sim.step()
            self.cycles += 1
            for c in self._players:
                c.hear_cap = {k: min(HEAR_MAX, v + 1) for k, v in c.hear_cap.items()}
            w = self.world
            for c in self._players:
                if c.player.enabled:
                    c.send(sense_body(c.player, w.time))
            for c in self._players:
                self._deliver_audio(c)
            for p in w.players:
                p.ball_collide = p.player_collide = p.post_collide = False
            for c in self._players:
                p = c.player
                if not (p.enabled and p.synch_see):
                    continue
                p.send_count += 1
                if p.send_count >= p.visual_send_interval:
                    p.send_count = 0
                    c.send(see_mod.see(w, p, self.vision_rng, gaussian=c.gaussian,
                                       exact_point_dir=not self.noise))
            if self._trainer is not None and self._trainer.eye:
                self._trainer.send(see_mod.see_global(w))

    def _think_phase(self) -> None:
        with self._lock:
            waiting: list[_Client] = [c for c in self._players if c.player.enabled]
            if self._trainer is not None and self._trainer.eye:
                waiting.append(self._trainer)
            for c in waiting:
                if isinstance(c, _TrainerClient):
                    c.done = False
                c.send("(think)")
            for p, brain in self._defenders:
                self._act_scripted(p, brain)
        if not waiting:
            if self.idle_sleep > 0 and not self.manual:
                self._poll(self.idle_sleep)
            else:
                self._poll(0.0)
            return
        deadline = _time.monotonic() + self.think_timeout
        while not self._stop.is_set():
            with self._lock:
                pending = [c for c in waiting if self._is_pending(c)]
            if not pending:
                return
            left = deadline - _time.monotonic()
            if left <= 0:
                with self._lock:
                    if self.world.time > 0:
                        self.missed_cycles += 1
                        print(f"Someone missed a cycle at {self.world.time}", file=sys.stderr)
                return
            self._poll(min(left, 0.05))

    def _is_pending(self, c: _Client) -> bool:
        if isinstance(c, _PlayerClient):
            return c in self._players and c.player.enabled and not c.player.done_received
        return c is self._trainer and c.eye and not c.done  # type: ignore[attr-defined]

    def _act_scripted(self, p: Player, brain: ScriptedDefender) -> None:
        for cmd in brain.decide(self.world, p):
            self._apply_player_command(None, p, cmd)
