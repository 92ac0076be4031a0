"""Resuming an interrupted workflow run safely: ``make resume`` (``python -m wpfts.resume``).

A run killed mid-way leaves Snakemake's lock (the next run refuses to start until ``--unlock``) and, from
jobs killed while writing, temporary ``.*.part*`` files beside the results (never taken as results: every
writer renames its file into place only when complete, :func:`wpfts.files.atomic_path`). Unlocking while
another Snakemake still runs in the same directory would let two runs write the same files, so this
module unlocks only when no other Snakemake process has this directory as its working directory.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

#: the temporary files of :func:`wpfts.files.atomic_path`: ``.<stem>.<random>.part<suffix>``
PART_GLOB = ".*.part*"


def running_snakemake(directory: str | os.PathLike = ".", exclude: set[int] | None = None) -> list[int]:
    """Process ids of Snakemake processes (other than ``exclude`` and this process's own ancestors) whose
    working directory is ``directory`` or that name it with ``--directory``. Linux (/proc) only; elsewhere
    an empty list."""
    target = Path(directory).resolve()
    skip = set(exclude or ()) | _ancestors()
    found = []
    for proc in Path("/proc").glob("[0-9]*"):
        pid = int(proc.name)
        if pid in skip:
            continue
        try:
            argv = (proc / "cmdline").read_bytes().split(b"\0")
            cwd = Path(os.readlink(proc / "cwd"))
        except OSError:
            continue
        args = [a.decode(errors="replace") for a in argv if a]
        if not any(Path(a).name == "snakemake" or a.endswith("/snakemake") for a in args[:3]):
            continue
        dirs = [Path(args[i + 1]) for i, a in enumerate(args[:-1]) if a in ("--directory", "-d")]
        where = [(cwd / d).resolve() for d in dirs] or [cwd.resolve()]
        if target in where:
            found.append(pid)
    return sorted(found)


def _ancestors() -> set[int]:
    pids, pid = {os.getpid()}, os.getpid()
    while pid > 1:
        try:
            stat = Path(f"/proc/{pid}/stat").read_text()
        except OSError:
            break
        pid = int(stat.rsplit(")", 1)[1].split()[1])
        pids.add(pid)
    return pids


def stale_parts(root: str | os.PathLike) -> list[Path]:
    """The temporary files that interrupted writers left under ``root``."""
    root = Path(root)
    return sorted(p for p in root.rglob(PART_GLOB) if p.is_file()) if root.is_dir() else []


def remove_stale_parts(root: str | os.PathLike, directory: str | os.PathLike = ".") -> list[Path]:
    """Remove the stale temporary files under ``root``, but only while no other Snakemake runs in
    ``directory`` (its jobs' temporary files are not stale). Returns the files removed."""
    if running_snakemake(directory):
        return []
    parts = stale_parts(root)
    for p in parts:
        p.unlink(missing_ok=True)
    return parts


def main(argv: list[str] | None = None) -> int:
    """Unlock (only if no other Snakemake runs here), remove stale temporary files, continue the run."""
    args = list(sys.argv[1:] if argv is None else argv)
    snakemake = str(Path(sys.executable).parent / "snakemake")
    others = running_snakemake(".")
    if others:
        print(
            f"wpfts resume: another Snakemake runs in this directory (pid {', '.join(map(str, others))}); "
            "let it finish or stop it first — unlocking now would let two runs write the same files",
            file=sys.stderr,
        )
        return 2
    subprocess.run([snakemake, "--unlock", *args], check=True, stdout=subprocess.DEVNULL)
    parts = remove_stale_parts("results")
    if parts:
        print(f"wpfts resume: removed {len(parts)} temporary file(s) of interrupted jobs", file=sys.stderr)
    return subprocess.run([snakemake, "--rerun-incomplete", *args]).returncode


if __name__ == "__main__":
    sys.exit(main())
