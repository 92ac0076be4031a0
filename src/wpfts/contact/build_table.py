"""Build the exact-theory creep table shipped with wpfts (:mod:`wpfts.contact.table`):
``python -m wpfts.contact.build_table [--workers 2] [--out FILE]`` (about 15 minutes on two cores)."""

from __future__ import annotations

from wpfts.contact.table import FILE, build_table, write_table
from wpfts.files import build_table_cli


def main(argv=None) -> int:
    return build_table_cli(
        argv,
        "python -m wpfts.contact.build_table",
        "Build the exact-theory creep table shipped with wpfts.",
        FILE,
        build_table,
        write_table,
        lambda t: t["values"].size // 3,
    )


if __name__ == "__main__":
    raise SystemExit(main())
