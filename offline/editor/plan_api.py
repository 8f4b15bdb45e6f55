"""The editor API's plan computations: ``/api/view``, ``/api/query``, ``/api/validate``,
``/api/play`` and ``/api/evolve`` on the page's document (`offline.editor.server` routes to
them; its module docstring has the API)."""
from __future__ import annotations

import hashlib
import time

from . import background as bg
from .background import docmod
from .firstview import quick_view
from .httpjson import DocumentError, Refused
from .jobs import EvolveJob


class PlanApiMixin:
    """``Handler``'s POST handlers that build the document's plan and compute on it."""

    @staticmethod
    def _doc(body: dict) -> dict:
        if "document" not in body:
            raise DocumentError("missing 'document'")
        docmod.kind_of(body["document"])
        return body["document"]

    @staticmethod
    def _where(body: dict):
        ob = body.get("obstacle")
        if ob is not None and (not isinstance(ob, list) or len(ob) != 2 or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) for v in ob)):
            raise DocumentError("obstacle must be [x, y] (field frame, metres)")
        return body.get("cell"), ob

    def _plan_for(self, body: dict, quick: bool = False):
        doc = self._doc(body)
        cell, ob = self._where(body)
        blend = bool(body.get("blend"))
        if doc["kind"] == "library" and not blend:
            return docmod.build_view_plan(doc, cell=cell if cell is not None else 0, quick=quick)
        return docmod.build_view_plan(doc, obstacle=ob if blend else None, quick=quick)

    def _view(self, body: dict) -> None:
        t0 = time.perf_counter()
        if bg.quick():
            out = quick_view(body, self.server.first_view())
            if out is not None:
                out["ms"] = round(1000 * (time.perf_counter() - t0), 2)
                self._json(200, out)
                bg.first_view_out()
                return
        docmod = bg.mods()["doc"]
        try:
            plan = self._plan_for(body, quick=True)
        except bg.mods()["plans"].PlanError as exc:
            return self._json(200, {"ok": False, "error": docmod.error_json(exc)})
        out = docmod.view(plan)
        out["ok"] = True
        bg.first_view_out()
        if body.get("blend"):
            out["nodes"] = docmod.node_rows(plan)
        out["ms"] = round(1000 * (time.perf_counter() - t0), 2)
        self._json(200, out)

    def _query(self, body: dict) -> None:
        pts = body.get("points")
        if not isinstance(pts, list) or not pts or not all(
                isinstance(p, list) and len(p) == 2 and all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) for v in p) for p in pts):
            raise DocumentError("points must be a non-empty list of [x, y]")
        doc = self._doc(body)
        if doc["kind"] == "library" and body.get("all_cells"):
            # one value per cell (a node inserted into a library gets each cell's own values)
            values = [docmod.query(docmod.build_view_plan(doc, cell=c), pts[:1])[0]
                      for c in range(len(doc["cells"]))]
            return self._json(200, {"values": values})
        self._json(200, {"values": docmod.query(self._plan_for(body), pts)})

    def _validate(self, body: dict) -> None:
        docmod = bg.mods()["doc"]
        try:
            docmod.build(self._doc(body))
        except bg.mods()["plans"].PlanError as exc:
            return self._json(200, {"ok": False, "error": docmod.error_json(exc)})
        self._json(200, {"ok": True})

    def _play(self, body: dict) -> None:
        from .play import parse_starts, play
        doc = self._doc(body)
        cell, ob = self._where(body)
        if doc["kind"] == "library" and not body.get("blend"):
            obj = docmod.build_view_plan(doc, cell=cell if cell is not None else 0)
        else:
            obj = docmod.build(doc)
        if ob is None:
            ob = [0.0, 0.0]
        t0 = time.perf_counter()
        cycles = body.get("cycles", 80)
        seed = body.get("seed")
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
            raise DocumentError(f"seed must be null or an integer >= 0, got {seed!r}")
        out = play(obj, ob, parse_starts(body.get("starts", "paper")),
                   str(body.get("defender", "simulator")), cycles, seed)
        out["ms"] = round(1000 * (time.perf_counter() - t0), 1)
        self._json(200, out)

    def _evolve(self, body: dict) -> None:
        doc = self._doc(body)
        cell, ob = self._where(body)
        if doc["kind"] == "library":
            c = cell if cell is not None else 0
            plan = docmod.build_view_plan(doc, cell=c)
            ob = ob if ob is not None else doc["cells"][c]["obstacle"]
        else:
            plan = docmod.build(doc)
            c = 0
            ob = ob if ob is not None else [0.0, 0.0]
        spec = {"plan": docmod.node_rows(plan), "obstacle": [float(ob[0]), float(ob[1])],
                "cell": int(c) if not isinstance(body.get("build_cell"), int) else body["build_cell"]}
        for key in ("generations", "population", "selection", "fitness", "seed"):
            if body.get(key) is not None:
                spec[key] = body[key]
        gens = spec.get("generations", 20)
        if isinstance(gens, bool) or not isinstance(gens, int) or not 1 <= gens <= 5000:
            raise DocumentError(f"generations must be an integer in [1, 5000], got {gens!r}")
        spec["generations"] = gens
        from .evolve_job import settings_for
        from offline.config import ConfigError
        try:
            settings_for(spec)
        except ConfigError as exc:
            raise DocumentError(str(exc)) from None
        with self.server.lock:
            running = [j for j in self.server.jobs.values() if j.state == "running"]
            if running:
                raise Refused(409, f"evolve job {running[0].id} is still running; stop it first")
            job_id = hashlib.sha1(f"{time.time()}{len(self.server.jobs)}".encode()).hexdigest()[:10]
            job = EvolveJob(job_id, spec)
            self.server.jobs[job_id] = job
        self._json(200, {"job": job_id, "spec": {k: v for k, v in spec.items() if k != "plan"}})
