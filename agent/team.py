"""``python -m agent.team``: a whole team, one process per player, goalie first.

    python -m agent.team --team NAME [--players 11] [--host H] [--port P] [--plans FILE]
                         [--log-level LEVEL] [--trace-dir DIR]

Host, port and team default to $RCSS_HOST, $RCSS_PORT and $RCSS_TEAM (the Docker image sets
them). Each player connects before the next starts (so the goalie gets number 1). Ctrl-C, or
any player ending (the server went away or refused it), stops all of them cleanly (each says
bye). Exit code: the first non-zero exit code of a player, else 0.
"""
from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import time


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m agent.team", description="Start a team of players.")
    ap.add_argument("--team", default=os.environ.get("RCSS_TEAM", "Dribblers"),
                    help="team name (default $RCSS_TEAM or Dribblers)")
    ap.add_argument("--players", type=int, default=11, help="number of players, 1..11 (default 11)")
    ap.add_argument("--host", default=os.environ.get("RCSS_HOST", "127.0.0.1"))
    ap.add_argument("--port", type=int, default=int(os.environ.get("RCSS_PORT", "6000")))
    ap.add_argument("--plans", metavar="FILE", help="plan library YAML for every player")
    ap.add_argument("--log-level", default="warning", choices=("debug", "info", "warning", "error"))
    ap.add_argument("--trace-dir", metavar="DIR", help="write player_N.jsonl traces into DIR")
    ap.add_argument("--cycles", type=int, default=None,
                    help="players leave when the server's clock reaches cycle N")
    ap.add_argument("--no-goalie", action="store_true", help="do not connect player 1 as goalie")
    return ap


def player_command(args: argparse.Namespace, index: int) -> list[str]:
    """The command line of the index-th player (0 is the goalie)."""
    cmd = [sys.executable, "-m", "agent", "--team", args.team, "--host", args.host,
           "--port", str(args.port), "--log-level", args.log_level]
    if index == 0 and not args.no_goalie:
        cmd.append("--goalie")
    if args.plans:
        cmd += ["--plans", args.plans]
    if args.trace_dir:
        cmd += ["--trace", os.path.join(args.trace_dir, f"player_{index + 1}.jsonl")]
    if args.cycles is not None:
        cmd += ["--cycles", str(args.cycles)]
    return cmd


def _stop(procs: list[subprocess.Popen], grace: float = 3.0) -> None:
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGINT)     # the player says bye on KeyboardInterrupt
    deadline = time.monotonic() + grace
    for p in procs:
        try:
            p.wait(max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if not 1 <= args.players <= 11:
        print("error: --players must be between 1 and 11", file=sys.stderr)
        return 2
    if args.plans and not os.path.isfile(args.plans):
        print(f"error: {args.plans}: no such file", file=sys.stderr)
        return 1
    if args.trace_dir:
        os.makedirs(args.trace_dir, exist_ok=True)
    procs: list[subprocess.Popen] = []
    code = 0
    try:
        for i in range(args.players):
            procs.append(subprocess.Popen(player_command(args, i)))
            time.sleep(1.0 if i == 0 else 0.15)   # connect in order: the goalie is number 1
            if procs[-1].poll() not in (None, 0):
                code = procs[-1].returncode
                break
        while code == 0 and procs:
            ended = [p for p in procs if p.poll() is not None]
            if ended:
                code = next((p.returncode for p in ended if p.returncode), 0)
                break
            time.sleep(0.2)
    except KeyboardInterrupt:
        code = 0
    finally:
        _stop(procs)
    return code


if __name__ == "__main__":
    sys.exit(main())
