"""``python -m agent``: one player against rcssserver 19.

    python -m agent --host 127.0.0.1 --port 6000 --team NAME [--goalie] [--plans FILE]
                    [--log-level info] [--trace FILE] [--record FILE] [--cycles N]

Exit codes: 0 after a game (the server went quiet or said bye), 1 a bad plan file or option,
3 no server answered, 4 the server refused the player.
"""
from __future__ import annotations

import argparse
import logging
import os
import sys

import plans
from plans import PlanError

from agent.behaviours import Brain
from agent.connection import ConnectionFailed, PlayerConnection
from agent.player import Player
from agent.record import open_recording
from agent.skills.dribble import DribbleSkill
from agent.world import WorldModel


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m agent", description="One rcssserver 19 player "
                                 "with the evolved-plan dribble skill.")
    ap.add_argument("--host", default=os.environ.get("RCSS_HOST", "127.0.0.1"),
                    help="server host (default $RCSS_HOST or 127.0.0.1)")
    ap.add_argument("--port", type=int, default=int(os.environ.get("RCSS_PORT", "6000")),
                    help="server player port (default $RCSS_PORT or 6000)")
    ap.add_argument("--team", default=os.environ.get("RCSS_TEAM", "Dribblers"),
                    help="team name (default $RCSS_TEAM or Dribblers)")
    ap.add_argument("--goalie", action="store_true", help="connect as the goalie")
    ap.add_argument("--plans", metavar="FILE", help="plan library or plan YAML (default: shipped)")
    ap.add_argument("--log-level", default="info", choices=("debug", "info", "warning", "error"))
    ap.add_argument("--no-fullstate", action="store_true",
                    help="play from vision even when the server sends fullstate (server::fullstate_l/_r)")
    ap.add_argument("--trace", metavar="FILE", help="write one JSON line per cycle to FILE")
    ap.add_argument("--record", metavar="FILE",
                    help="record every datagram in and out to FILE (JSON lines, agent.record; "
                         "python -m offline.world_replay report FILE replays it)")
    ap.add_argument("--cycles", type=int, default=None,
                    help="leave when the server's clock reaches cycle N (default: play on)")
    ap.add_argument("--init-timeout", type=float, default=1.0, help="seconds per init attempt")
    ap.add_argument("--init-attempts", type=int, default=3, help="init attempts before giving up")
    return ap


def load_skill(path: str | None) -> DribbleSkill:
    """The dribble skill with the library (or single plan) in ``path`` (PlanError if bad)."""
    if path is None:
        return DribbleSkill()
    return DribbleSkill(plans.load(path))


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    logging.basicConfig(level=getattr(logging, args.log_level.upper()),
                        format="%(asctime)s %(name)s %(levelname)s %(message)s")
    log = logging.getLogger("agent")
    try:
        skill = load_skill(args.plans)
    except PlanError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    trace = record = None
    try:
        if args.trace:
            trace = open(args.trace, "w", encoding="utf-8")
        conn = PlayerConnection(args.team, args.host, args.port, goalie=args.goalie,
                                init_timeout=args.init_timeout, init_attempts=args.init_attempts)
        if args.record:
            record = conn.record = open_recording(args.record)
        try:
            conn.connect()
        except ConnectionFailed as exc:
            print(f"error: {exc}", file=sys.stderr)
            return exc.exit_code
        except KeyboardInterrupt:
            return 0
        world = WorldModel(args.team, use_fullstate=not args.no_fullstate)
        player = Player(conn, world, Brain(skill, goalie=args.goalie), trace)
        try:
            stats = player.run(args.cycles)
        except KeyboardInterrupt:
            stats = player.stats
        finally:
            conn.close()
        log.info("played %d cycles, missed %d", stats.cycles, stats.missed)
        return 0
    except OSError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    finally:
        for f in (trace, record):
            if f is not None:
                f.close()


if __name__ == "__main__":
    sys.exit(main())
