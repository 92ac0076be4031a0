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
