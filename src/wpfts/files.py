"""File-boundary helpers: atomic output for every writer, one YAML reader for every input mapping.

Every output file is written under a temporary name in the same directory and renamed into place only when
complete (``os.replace`` is atomic on POSIX file systems), so a run killed at any moment leaves no
half-written file that looks finished; the finished file has the usual mode (0666 less the umask).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from typing import Iterator


def read_yaml(path: str | os.PathLike, what: str) -> dict:
    """A YAML file that must hold a mapping; :class:`InputError` naming ``what`` and the file otherwise
    (missing, unreadable, a syntax error, empty, or not a mapping)."""
    import yaml

    from wpfts.errors import InputError

    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except OSError as e:
        raise InputError(f"{what} '{path}': cannot be read ({e.strerror})") from e
    except yaml.YAMLError as e:
        raise InputError(f"{what} '{path}': not valid YAML ({e})") from e
    if raw is None:
        raise InputError(f"{what} '{path}': the file is empty")
    if not isinstance(raw, dict):
        raise InputError(f"{what} '{path}': holds a {type(raw).__name__}, a mapping of keys was expected")
    return raw


#: shipped inputs (the default configuration and its schema, vehicle, track, wheelset and OOR data): package data
RESOURCES = Path(__file__).resolve().parent / "resources"

#: h5py file locking: lock where the file system supports it, carry on where it does not (NFS, Lustre);
#: the environment variable HDF5_USE_FILE_LOCKING, if set, overrides it. One writer per file and writes to a
#: temporary name (atomic_path) keep readers safe without locks.
H5_LOCKING = "best-effort"


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success rename it to ``path``, on error delete it.

    The temporary name keeps the file's suffix, so writers that choose a format by suffix (matplotlib,
    pandas) still work.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=f".part{target.suffix}", dir=target.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        # mkstemp creates the file private (0600); the finished file gets the mode any new file would get,
        # 0666 less the umask, so that colleagues (the group) can read results
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp_path, 0o666 & ~mask)
        os.replace(tmp_path, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp_path.unlink()
        raise


def write_versioned_npz(path: Path, version: str, spec: dict, arrays: dict) -> None:
    """Write a generated data table (``arrays``) with the version and definition it was built from, atomically."""
    import numpy as np

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        np.savez_compressed(
            tmp,
            version=np.array(version),
            spec_keys=np.array(list(spec)),
            spec_values=np.array([str(spec[k]) for k in spec]),
            **arrays,
        )


def load_versioned_npz(path: Path, version: str, spec: dict, names: tuple, what: str, rebuild: str) -> list:
    """The float64 arrays ``names`` of a generated data table, refused unless it was built from this code's
    ``version`` and ``spec``; ``what`` names the table and ``rebuild`` the command that rebuilds it."""
    import numpy as np

    from wpfts.errors import InputError

    try:
        with np.load(path) as f:
            found = str(f["version"])
            found_spec = {str(k): str(v) for k, v in zip(f["spec_keys"], f["spec_values"])}
            arrays = [np.ascontiguousarray(f[n], dtype=np.float64) for n in names]
    except (OSError, KeyError, ValueError) as e:
        raise InputError(f"{what} '{path}': cannot be read ({e}); rebuild it with '{rebuild}'") from e
    expected = {k: str(v) for k, v in spec.items()}
    if found != version or found_spec != expected:
        raise InputError(
            f"{what} '{path}': version {found!r} with definition {found_spec} does not match the generator's "
            f"{version!r} {expected}; rebuild it with '{rebuild}'"
        )
    return arrays


def build_table_cli(argv, prog: str, description: str, default: Path, build, write, nodes) -> int:
    """The command line of a generated data table: ``--out FILE --workers N``; ``build(workers=N)`` makes the
    table, ``write(table, path)`` writes it, ``nodes(table)`` counts its nodes for the message."""
    import argparse
    import time

    ap = argparse.ArgumentParser(prog=prog, description=description)
    ap.add_argument("--out", default=str(default), help=f"output .npz [{default}]")
    ap.add_argument("--workers", type=int, default=1, help="processes [1]")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    table = build(workers=args.workers)
    write(table, Path(args.out))
    print(f"{args.out}: {nodes(table)} nodes in {time.perf_counter() - t0:.0f} s")
    return 0
