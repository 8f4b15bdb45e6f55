"""EVOLVE jobs of the editor: one `offline.editor.evolve_job` subprocess each, its progress
streamed to the page as Server-Sent Events."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path


class EvolveJob:
    """One `offline.editor.evolve_job` subprocess and what it reported."""

    def __init__(self, job_id: str, spec: dict) -> None:
        self.id = job_id
        self.spec = spec
        self.events: list[dict] = []
        self.state = "running"
        self.result: dict | None = None
        self.error: str | None = None
        self.cond = threading.Condition()
        root = str(Path(__file__).resolve().parents[2])
        env = dict(os.environ)
        env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        self.proc = subprocess.Popen([sys.executable, "-m", "offline.editor.evolve_job"],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, env=env)
        self.proc.stdin.write(json.dumps(spec))
        self.proc.stdin.close()
        self.t0 = time.monotonic()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.proc.stdout:
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue
            with self.cond:
                if rec.get("done"):
                    self.result, self.state = rec, "done"
                elif "error" in rec:
                    self.error, self.state = rec["error"], "error"
                rec["elapsed"] = round(time.monotonic() - self.t0, 2)
                self.events.append(rec)
                self.cond.notify_all()
        rc = self.proc.wait()
        err = self.proc.stderr.read()
        with self.cond:
            if self.state == "running":
                self.state = "stopped" if rc < 0 else "error"
                self.error = self.error or ("stopped" if rc < 0 else
                                            f"the evolution ended with exit status {rc}: "
                                            f"{err.strip().splitlines()[-1] if err.strip() else ''}")
                self.events.append({"error": self.error, "state": self.state})
            self.cond.notify_all()

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()

    def status(self) -> dict:
        with self.cond:
            last = next((e for e in reversed(self.events) if "generation" in e), {})
            return {"job": self.id, "state": self.state, "generation": last.get("generation", 0),
                    "total": last.get("total", self.spec.get("generations")),
                    "best": last.get("best"), "error": self.error, "result": self.result,
                    "events": len(self.events)}


def stream_events(handler, job: EvolveJob) -> None:
    """Send ``job``'s events to ``handler``'s client as Server-Sent Events until it ends."""
    handler.send_response(200)
    handler.send_header("Content-Type", "text/event-stream")
    handler.send_header("Cache-Control", "no-store")
    handler.send_header("X-Content-Type-Options", "nosniff")
    handler.send_header("Connection", "close")
    handler.end_headers()
    handler.close_connection = True
    i = 0
    while True:
        with job.cond:
            while i >= len(job.events) and job.state == "running":
                job.cond.wait(15.0)
                if i >= len(job.events) and job.state == "running":
                    break           # keep-alive comment below
            new = job.events[i:]
            i = len(job.events)
            finished = job.state != "running" and i >= len(job.events)
        try:
            if not new:
                handler.wfile.write(b": keep-alive\n\n")
            for e in new:
                handler.wfile.write(f"data: {json.dumps(e)}\n\n".encode())
            handler.wfile.flush()
        except OSError:
            return
        if finished:
            try:
                handler.wfile.write(f"event: end\ndata: {json.dumps(job.status())}\n\n".encode())
                handler.wfile.flush()
            except OSError:
                pass
            return
