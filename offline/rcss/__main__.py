"""``python -m offline.rcss``: build the real server from source, or say where it is.

    python -m offline.rcss build [--archive PATH_OR_DIR] [--cache DIR] [--helios]
                                 [--librcsc-archive P] [--helios-archive P] [--jobs N] [--quiet]
    python -m offline.rcss where [--helios] [--cache DIR] [--archive P]

``build`` prints ``rcssserver: PATH`` and ``shim: PATH`` (with ``--helios`` also
``sample_player: PATH`` and ``helios bin: DIR``); a failed step exits 1 with one line naming the
step and its log. ``where`` prints the cached rcssserver binary (with ``--helios`` HELIOS base's
bin folder instead) and exits 0, or exits 1 with a message when it is not built.
"""
from __future__ import annotations

import argparse
import sys

from offline.rcss import build as _build


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m offline.rcss",
                                 description="Build rcssserver 19 (and HELIOS base) from source into a cache.")
    sub = ap.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build", help="build (or find in the cache) rcssserver and the loopback shim")
    b.add_argument("--archive", metavar="PATH_OR_DIR",
                   help=f"rcssserver source archive or folder (default ../shared/vendor/"
                        f"{_build.DEFAULT_ARCHIVES['rcssserver']})")
    b.add_argument("--cache", metavar="DIR",
                   help=f"cache folder (default ${_build.CACHE_ENV} or ~/.cache/rcss-dribble)")
    b.add_argument("--helios", action="store_true", help="also build librcsc and HELIOS base")
    b.add_argument("--librcsc-archive", metavar="P", help="librcsc source archive or folder")
    b.add_argument("--helios-archive", metavar="P", help="HELIOS base source archive or folder")
    b.add_argument("--jobs", type=int, default=None, help="parallel compile jobs (default: all cores)")
    b.add_argument("--quiet", action="store_true", help="print only the result lines")
    w = sub.add_parser("where", help="print the cached rcssserver (or HELIOS bin folder); exit 1 if not built")
    w.add_argument("--helios", action="store_true", help="print HELIOS base's bin folder instead")
    w.add_argument("--shim", action="store_true", help="print the loopback shim instead")
    w.add_argument("--cache", metavar="DIR")
    w.add_argument("--archive", metavar="PATH_OR_DIR")
    return ap


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.command == "build":
        return _build.main_build(args)
    if args.helios:
        h = _build.cached_helios(args.cache)
        if h is None:
            print("error: HELIOS base is not built; run `python -m offline.rcss build --helios`",
                  file=sys.stderr)
            return 1
        print(h.path("bin_dir"))
        return 0
    srv = _build.cached_rcssserver(args.cache, args.archive)
    if srv is None:
        print(f"error: rcssserver is not built in {_build.cache_root(args.cache)}; "
              f"run `python -m offline.rcss build`", file=sys.stderr)
        return 1
    print(srv.path("shim") if args.shim else srv.path("rcssserver"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
