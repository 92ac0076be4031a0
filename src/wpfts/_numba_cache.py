"""Where numba keeps this package's compiled kernels.

numba's on-disk cache checks only the source file of the function it caches: a kernel that calls compiled
code in another file (every model's right-hand side under the one RK4 driver of ``wpfts.dynamics.rk4``, the
creep laws under both models) would keep stale machine code after that other file changed. So the cache
lives in a directory named by a hash of every source file of the package that uses numba: any change to
compiled code starts a fresh cache, unchanged sources (the workflow's many jobs, the tests) share one.

The directory is ``$WPFTS_NUMBA_CACHE`` if set, else ``$XDG_CACHE_HOME/wpfts/numba`` (default
``~/.cache/wpfts/numba``), then ``<version>-<hash>``. A ``NUMBA_CACHE_DIR`` set by the user is respected.
"""

from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path


def source_hash(root: Path, marker: bytes | None = b"numba", length: int = 16) -> str:
    """Hash of the package's source files that hold ``marker`` (None: all of them), paths and contents."""
    h = hashlib.sha256()
    for p in sorted(root.rglob("*.py")):
        data = p.read_bytes()
        if marker is None or marker in data:
            h.update(p.relative_to(root).as_posix().encode() + b"\0" + data)
    return h.hexdigest()[:length]


def configure(root: Path, version: str) -> str | None:
    """Point numba's cache at the directory of these sources (unless the user set NUMBA_CACHE_DIR); returns
    the directory, or None when the user's setting stands."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    base = os.environ.get("WPFTS_NUMBA_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "wpfts", "numba"
    )
    path = os.path.join(base, f"{version}-{source_hash(root)}")
    os.environ["NUMBA_CACHE_DIR"] = path  # for numba imported later, here and in child processes
    if "numba" in sys.modules:  # numba read its configuration already: the locator reads this at decoration
        sys.modules["numba"].config.CACHE_DIR = path
    return path
