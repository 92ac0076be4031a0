"""WPFTS-open: the wheel profile fine-tuning system as an open library.

The library is importable and testable without Snakemake; the workflow's scripts are thin wrappers around it.
SI units inside the library (m, N, s, rad, kg); profiles are in mm in files and plots only.
"""

from pathlib import Path as _Path

from wpfts import _numba_cache

__version__ = "0.1.0"
#: where numba caches the compiled kernels of these sources (see wpfts._numba_cache), or None
NUMBA_CACHE = _numba_cache.configure(_Path(__file__).parent, __version__)
