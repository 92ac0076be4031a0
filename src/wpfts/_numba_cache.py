"""Where numba keeps this package's compiled kernels.

numba's on-disk cache checks only the source file of the function it caches: a kernel that calls compiled
code in another file (every model's right-hand side under the one RK4 driver of ``wpfts.dynamics.rk4``, the
creep laws under both models) would keep stale machine code after that other file changed. So the cache
lives in a directory named by a hash of every source file of the package that imports numba, and of the
modules whose named tuples the kernels take (:data:`KERNEL_TYPES`: a reordered field there would read the wrong
array from a stale cache): any change to compiled code starts a fresh cache, unchanged sources (the workflow's
many jobs, the tests) share one. A file that only mentions numba (the CLI's first-run notice) is not in the key.

The directory is ``$WPFTS_NUMBA_CACHE`` if set, else ``$XDG_CACHE_HOME/wpfts/numba`` (default
``~/.cache/wpfts/numba``), then ``<version>-<hash>``. A ``NUMBA_CACHE_DIR`` set by the user is respected.
"""

from __future__ import annotations

import hashlib
import os
import re
import sys
from pathlib import Path

#: an import of numba at the start of a line (``import numba``, ``from numba import …``, ``from numba.x …``)
IMPORTS_NUMBA = re.compile(rb"^[ \t]*(?:import|from)[ \t]+numba\b", re.M)
#: modules without numba whose named tuples the compiled kernels take as arguments (paths below the package)
KERNEL_TYPES = ("dynamics/arrays.py",)


def source_hash(root: Path, compiled_only: bool = True, length: int = 16) -> str:
    """Hash of the package's source files, paths and contents: those that import numba and the
    :data:`KERNEL_TYPES` (``compiled_only``), else all of them."""
    h = hashlib.sha256()
    for p in sorted(root.rglob("*.py")):
        data = p.read_bytes()
        rel = p.relative_to(root).as_posix()
        if not compiled_only or IMPORTS_NUMBA.search(data) or rel in KERNEL_TYPES:
            h.update(rel.encode() + b"\0" + data)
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
