"""numba's on-disk cache: keyed by the package's numba sources, and loaded (not recompiled) by a new
process — the workflow runs every job in its own process."""

import json
import subprocess
import sys

from wpfts._numba_cache import source_hash

RUN = """
import json
from wpfts.dynamics import rk4
from wpfts.geometry.layout import track_geometry
from wpfts.profiles import wheel_profile
from wpfts.vehicle.contact_table import wheel_rail_table
from wpfts.vehicle.model import vehicle_model
from wpfts.vehicle.simulate import Simulation, track_arrays

wrt = wheel_rail_table(track_geometry(wheel_profile("S1002", 1e-4), "60E2", "1:40"))
sim = Simulation(vehicle_model(), wrt, track_arrays(None, None, 120.0), 55.0)
res = sim.run(20.0)
st = rk4.integrate.stats
print(json.dumps({"status": res.status, "hits": sum(st.cache_hits.values()), "misses": sum(st.cache_misses.values())}))
"""


def test_a_new_process_loads_the_compiled_driver_from_the_cache():
    out = []
    for _ in range(2):  # the first may compile (a fresh cache), the second must load
        p = subprocess.run([sys.executable, "-c", RUN], capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, p.stderr[-2000:]
        out.append(json.loads(p.stdout.strip().splitlines()[-1]))
    assert out[1]["status"] == "ok"
    assert out[1]["misses"] == 0 and out[1]["hits"] >= 1, out


def test_the_cache_key_follows_the_numba_sources_only(tmp_path):
    (tmp_path / "kernel.py").write_text("from numba import njit\n")
    (tmp_path / "plain.py").write_text("x = 1\n")
    h0 = source_hash(tmp_path)
    (tmp_path / "plain.py").write_text("x = 2\n")
    assert source_hash(tmp_path) == h0  # a change outside compiled code keeps the cache
    (tmp_path / "kernel.py").write_text("from numba import njit\n# edited\n")
    h1 = source_hash(tmp_path)
    assert h1 != h0  # any change to a numba source starts a fresh one
    (tmp_path / "cli.py").write_text('print("numba compiles the kernels now")\n')
    assert source_hash(tmp_path) == h1  # a file that only mentions numba is not compiled code
    (tmp_path / "dynamics").mkdir()
    (tmp_path / "dynamics" / "arrays.py").write_text('M = namedtuple("M", "a b")\n')
    h2 = source_hash(tmp_path)
    assert h2 != h1  # the named tuples the kernels take are
    (tmp_path / "dynamics" / "arrays.py").write_text('M = namedtuple("M", "b a")\n')
    h3 = source_hash(tmp_path)
    assert h3 != h2
    (tmp_path / "sub.py").write_text("import numpy as np\n\ndef f():\n    from numba.core import types\n")
    h4 = source_hash(tmp_path)
    assert h4 != h3  # an import inside a function counts too
    (tmp_path / "notes.py").write_text("from numbat import x\n")
    assert source_hash(tmp_path) == h4  # another package whose name starts alike does not


def test_the_first_run_notice_looks_in_the_cache_directory(tmp_path):
    """The CLI's "numba compiles the kernels now" notice appears only when the cache of these sources is empty
    (it looked beside the modules, where the cache never is, so it showed on every run)."""
    import os
    from pathlib import Path

    import wpfts

    code = "from wpfts.cli import _numba_cache_present; print(_numba_cache_present())"
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["WPFTS_NUMBA_CACHE"] = str(tmp_path)

    def present():
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
        return p.stdout.strip()

    assert present() == "False"
    cache = tmp_path / f"{wpfts.__version__}-{source_hash(Path(wpfts.__file__).parent)}"
    cache.mkdir()
    (cache / "kernel.integrate-55.py311.nbi").write_bytes(b"")
    assert present() == "True"
