"""Golden values of the compiled dynamics: the rigid and the rigid–flexible right-hand sides on fixed states,
a 600 m track run, the critical speed and RD of S1002 on 60E2 (default config) — recorded from the code as
it stands and compared bit for bit where the machine allows (column-scaled differences ≤ 1e-12 otherwise).

On a machine with another CPU than the one that recorded them (the file names it), rounding differs in the last
bit (numpy's SIMD kernels, LAPACK's), and a long integration carries that further; there each quantity has the
tolerance of :data:`OTHER_CPU`, set from an Intel-recorded file checked on an AMD machine: right-hand sides
1e-12 (measured: equal to 1e-12), the 600 m run 1e-8 (measured 1.8e-11), v_cr 1e-3 (measured 1.7e-4: the
deceleration method's envelope crossing moves with rounding), RD 1e-8 and its records 1e-7 (measured 1.7e-10
and 2.2e-9). A refactor that changes the arithmetic moves them by far more. A file recorded on a Zen 3 "AMD EPYC"
checked on an AVX-512 Zen 4 one (2026-12-20; the CPU is now named with the micro-architecture numba compiles
for): the same, except the rigid–flexible right-hand side on its fixed random state, 1.4e-7 (its records
3.9e-9). Its worst rows are the accelerations of the rail's first vertical modes, a near-degenerate pair (49.8754
Hz, 1e-5 Hz apart) whose eigenvectors LAPACK fixes only to rounding divided by that gap, and LAPACK's kernels
are chosen by CPU; RD, integrated on those modes, moved 1.5e-10. So flex_dx 1e-6 and flex_rec 1e-7 there.

A refactor of the kernels must not move them. A deliberate change of the physics moves them: regenerate
with ``WPFTS_WRITE_GOLDEN=1 pytest tests/test_golden_dynamics.py`` and say in the commit what moved and why.
"""

import os
import platform
from pathlib import Path

import numpy as np
import pytest

from wpfts.assess.stability import CriticalSpeedSettings, critical_speed
from wpfts.config import load as load_config
from wpfts.flexible.run import prepare_rd_run, rd_row
from wpfts.geometry.layout import track_params
from wpfts.profiles import wheel_profile
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.run import prepare_track_run, vehicle_on_rails

ROOT = Path(__file__).parents[1]
GOLDEN = Path(__file__).parent / "data" / "golden_dynamics.npz"
WRITE = os.environ.get("WPFTS_WRITE_GOLDEN") == "1"
TOL = 1e-12  # column-scaled: |a − b| ≤ TOL · max(|b| of the column, 1e-300)
#: column-scaled tolerances on another CPU than the recording one (module text)
OTHER_CPU = {
    "track_rec": 1e-8,
    "track_state": 1e-8,
    "vcr": 1e-3,
    "flex_dx": 1e-6,
    "flex_rec": 1e-7,
    "rd": 1e-8,
    "rd_rec": 1e-7,
}
_values: dict = {}


def cpu() -> str:
    """This machine's CPU model (Linux /proc/cpuinfo; the platform's processor string elsewhere) and the
    micro-architecture numba compiles for (LLVM's host CPU name): "AMD EPYC" alone names both a Zen 3 machine
    and an AVX-512 Zen 4 one, whose compiled kernels round differently."""
    import llvmlite.binding as llvm

    name = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                name = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{name} ({llvm.get_host_cpu_name()})"


@pytest.fixture(scope="module")
def cfg():
    cfg = load_config(ROOT / "config" / "config.yaml")  # the paper's case, the schema's defaults filled in
    cfg["vehicle"]["dt_s"] = 5e-4  # the step the golden values were recorded at (the default was 0.5 ms then)
    cfg["rd"]["dt_s"] = 8e-5  # ... and the rigid-flexible run's (the default was 8e-5 s then)
    return cfg


@pytest.fixture(scope="module")
def golden():
    if WRITE:
        yield _values
        np.savez_compressed(GOLDEN, cpu=np.array(cpu()), **_values)
        return
    if not GOLDEN.exists():
        pytest.fail(f"{GOLDEN} is missing: regenerate it with WPFTS_WRITE_GOLDEN=1")
    with np.load(GOLDEN) as z:
        yield dict(z)


def _check(golden, name, value):
    value = np.asarray(value, float)
    if WRITE:
        golden[name] = value
        return
    ref = golden[name]
    assert value.shape == ref.shape, f"{name}: shape {value.shape} != golden {ref.shape}"
    if np.array_equal(value, ref, equal_nan=True):
        return
    scale = (
        np.maximum(np.abs(ref).reshape(ref.shape[0], -1).max(axis=0), 1e-300)
        if ref.ndim > 1
        else np.maximum(np.abs(ref).max(), 1e-300)
    )
    diff = np.abs(value - ref).reshape(ref.shape[0], -1) if ref.ndim > 1 else np.abs(value - ref)
    worst = float(np.nanmax(diff / scale))
    recorded_on = str(golden.get("cpu", "unknown"))
    tol = TOL if recorded_on == cpu() else OTHER_CPU.get(name, TOL)
    assert worst <= tol, (
        f"{name}: column-scaled difference {worst:.3g} > {tol:g} (recorded on {recorded_on}, run on {cpu()})"
    )


def _perturbed(n, nq_pos, seed):
    """A fixed state: small seeded displacements (1e-3) and rates (1e-2) of every coordinate."""
    rng = np.random.default_rng(seed)
    x = np.zeros(n)
    x[:nq_pos] = 1e-3 * rng.standard_normal(nq_pos)
    x[nq_pos:] = 1e-2 * rng.standard_normal(n - nq_pos)
    return x


@pytest.fixture(scope="module")
def track_sim(cfg):
    tc = cfg["track"]
    lay = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], lay.length, cfg["seeds"]["irregularities"])
    return lambda: prepare_track_run(
        wheel_profile("S1002", 1e-4), track_params(cfg), tc, irr, cfg["contact"], cfg["vehicle"], cfg["geometry"]
    )


def test_rigid_right_hand_side(track_sim, golden):
    sim = track_sim()
    n = sim.state.size
    for seed, t in ((1, 0.0), (2, 3.7)):
        x = sim.state + _perturbed(n, n // 2, seed)
        x[5 * int(sim.model.ws[0])] += 6e-3  # the leading wheelset 6 mm right: flange contact
        dx, st, rec = sim.derivative(x, t, record=True)
        assert st == 0
        _check(golden, f"rigid_dx_{seed}", dx)
        _check(golden, f"rigid_rec_{seed}", rec)


def test_track_run_600_m(track_sim, golden):
    sim = track_sim()
    res = sim.run(600.0)
    assert res.status == "ok"
    _check(golden, "track_rec", res.rec[::50])
    _check(golden, "track_state", sim.state)


def test_critical_speed(cfg, golden):
    model, wrt, settings = vehicle_on_rails(
        wheel_profile("S1002", 1e-4), track_params(cfg), cfg["contact"], cfg["vehicle"], cfg["geometry"]
    )
    res = critical_speed(model, wrt, CriticalSpeedSettings.from_config(cfg["critical_speed"]), settings)
    _check(golden, "vcr", [res.vcr_kmh, res.frequency_Hz])


def test_radial_deviation(cfg, golden):
    rf = prepare_rd_run(
        wheel_profile("S1002", 1e-4), track_params(cfg), cfg["contact"], cfg["vehicle"], cfg["geometry"], cfg["rd"]
    )
    x = rf.state + _perturbed(rf.n_state, rf.n_state // 2, 3) * 1e-2
    dx, st, rec = rf.derivative(x, 0.01, record=True)
    assert st == 0
    _check(golden, "flex_dx", dx)
    _check(golden, "flex_rec", rec)
    row, res, _ = rd_row(rf)
    assert row["rd_status"] == "ok"
    _check(golden, "rd", [row["RD"], row["wear_mean_nm"]])
    _check(golden, "rd_rec", res.rec[::20])
