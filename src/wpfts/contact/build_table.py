"""Build the exact-theory creep table shipped with wpfts (:mod:`wpfts.contact.table`):
``python -m wpfts.contact.build_table [--workers 2] [--out FILE]`` (about 15 minutes on two cores)."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from wpfts.contact.table import FILE, build_table, write_table


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m wpfts.contact.build_table", description="Build the exact-theory creep table shipped with wpfts."
    )
    ap.add_argument("--out", default=str(FILE), help=f"output .npz [{FILE}]")
    ap.add_argument("--workers", type=int, default=1, help="processes [1]")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    table = build_table(workers=args.workers)
    write_table(table, Path(args.out))
    print(f"{args.out}: {table['values'].size // 3} nodes in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
