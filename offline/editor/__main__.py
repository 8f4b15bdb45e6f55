"""``python -m offline.editor [FILE] [--port N] [--browser]``: the plan editor."""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

# One BLAS thread (unless the user says otherwise), set before numpy loads: scipy's Delaunay
# computes its barycentric transforms with LAPACK, and OpenBLAS's thread pool on a busy machine
# turned a 0.5 ms transform for 200 nodes into 200-1600 ms (measured on this project's 2-core
# machine under load). The editor triangulates anew on every move of a node.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m offline.editor",
        description="Edit, play and evolve a trajectory plan or plan library in a local web page "
                    "(served on 127.0.0.1 only).")
    ap.add_argument("file", nargs="?", default="plan.yaml",
                    help="plan or library file (.yaml); it and files in its folder are the only "
                         "files served. Default plan.yaml: a new plan from the seed plan, written "
                         "on SAVE")
    ap.add_argument("--port", type=int, default=8765,
                    help="port on 127.0.0.1 (default 8765; 0: any free port)")
    ap.add_argument("--browser", action="store_true", help="open the page in the default browser")
    args = ap.parse_args(argv)
    if not 0 <= args.port <= 65535:
        ap.error(f"--port must be in [0, 65535], got {args.port}")
    from .server import EditorServer
    try:
        server = EditorServer(Path(args.file), args.port, quiet=True)
    except ValueError as exc:
        ap.error(str(exc))
    except OSError as exc:
        print(f"error: cannot listen on 127.0.0.1:{args.port}: {exc.strerror or exc}",
              file=sys.stderr)
        return 1
    print(f"plan editor: {server.url}  ({server.folder / server.opened}; Ctrl-C stops)",
          flush=True)
    if args.browser:
        import webbrowser
        webbrowser.open(server.url)
    try:
        server.serve_forever(poll_interval=0.2)
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
