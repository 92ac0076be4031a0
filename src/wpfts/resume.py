"""Resuming an interrupted workflow run safely: ``make resume`` (``python -m wpfts.resume``).

A run killed mid-way leaves Snakemake's lock (the next run refuses to start until ``--unlock``) and, from
jobs killed while writing, temporary ``.*.part*`` files beside the results (never taken as results: every
writer renames its file into place only when complete, :func:`wpfts.files.atomic_path`). Unlocking while
another Snakemake still runs in the same directory would let two runs write the same files, so this
module unlocks only when no other Snakemake process has this directory as its working directory.

A job killed while it runs leaves Snakemake's incomplete marker on its outputs (``.snakemake/incomplete/``),
and ``--rerun-incomplete`` re-runs it, but Snakemake 9.27 looks at the markers only for the jobs of the DAG
it first builds: a job that enters the DAG later, through an input function on a checkpoint (here every
rule of the recommended profiles, the wear jobs among them), is not re-run if its outputs exist, whatever
its marker says (a minimal workflow shows it: a rule behind a checkpoint that writes its output, sleeps,
and is killed; docs/architecture.md). So before it continues, this module removes the files its markers
name (:func:`killed_outputs`): a missing output is re-run by every Snakemake. Every rule writes its outputs
only when it is done (a wear loop keeps its progress in its checkpoint, never in an output), so a marked
output is at most a leftover, never a result.
"""

from __future__ import annotations

import os
import subprocess
import sys
from base64 import urlsafe_b64decode
from pathlib import Path

from wpfts.launch import run_forwarding, snakemake_executable, workdir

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
    return _remove_while_idle(lambda: stale_parts(root), directory)


def _remove_while_idle(listing, directory) -> list[Path]:
    """Remove the files ``listing()`` gives, but only while no other Snakemake runs in ``directory`` (its
    running jobs' files are neither stale nor killed). Returns the files removed."""
    if running_snakemake(directory):
        return []
    files = listing()
    for f in files:
        f.unlink(missing_ok=True)
    return files


def _decoded(parts: list[str]) -> str | None:
    """The file name of Snakemake's record path ``parts`` (urlsafe base64, long names split in segments of
    which all but the last start with ``@``), or None if it is not one."""
    try:
        return urlsafe_b64decode("".join(p[1:] if p.startswith("@") else p for p in parts)).decode()
    except (ValueError, UnicodeDecodeError):
        return None


def killed_outputs(directory: str | os.PathLike = ".") -> list[Path]:
    """The outputs that Snakemake's incomplete markers in ``directory`` name (jobs started and never
    finished: killed, or still running), as paths under ``directory``; those that exist only."""
    root = Path(directory)
    marks = root / ".snakemake" / "incomplete"
    found = []
    for f in sorted(marks.rglob("*")) if marks.is_dir() else []:
        if not f.is_file() or f.name == "migration_underway":
            continue
        name = _decoded(list(f.relative_to(marks).parts))
        if name is None:
            continue
        path = Path(name) if Path(name).is_absolute() else root / name
        if path.is_file():
            found.append(path)
    return found


def remove_killed_outputs(directory: str | os.PathLike = ".") -> list[Path]:
    """Remove :func:`killed_outputs`, but only while no other Snakemake runs in ``directory`` (its running
    jobs' outputs are marked too). Returns the files removed."""
    return _remove_while_idle(lambda: killed_outputs(directory), directory)


def main(argv: list[str] | None = None) -> int:
    """Unlock (only if no other Snakemake runs here), remove stale temporary files and the outputs of killed
    jobs, continue the run (stop requests passed on to its jobs, :mod:`wpfts.launch`)."""
    args = list(sys.argv[1:] if argv is None else argv)
    snakemake = snakemake_executable()
    where = workdir(args)
    others = running_snakemake(where)
    if others:
        print(
            f"wpfts resume: another Snakemake runs in this directory (pid {', '.join(map(str, others))}); "
            "let it finish or stop it first — unlocking now would let two runs write the same files",
            file=sys.stderr,
        )
        return 2
    subprocess.run([snakemake, "--unlock", *args], check=True, stdout=subprocess.DEVNULL)
    parts = remove_stale_parts(where / "results", where)
    if parts:
        print(f"wpfts resume: removed {len(parts)} temporary file(s) of interrupted jobs", file=sys.stderr)
    killed = remove_killed_outputs(where)
    if killed:
        print(
            f"wpfts resume: removed {len(killed)} output(s) of killed jobs, to be made again: "
            + ", ".join(str(f.relative_to(where)) for f in killed),
            file=sys.stderr,
        )
    return run_forwarding([snakemake, "--rerun-incomplete", *args])


if __name__ == "__main__":
    sys.exit(main())
