"""Physics checks of the rigid vehicle model (docs/model.md §15): static loads, rest, kinematic wavelength,
balance speed and cant deficiency, eigenfrequencies, frictional power, step independence, bad input."""

import numpy as np
import pytest

from wpfts.assess.track_run import track_objectives
from wpfts.dynamics import layout as K
from wpfts.errors import InputError
from wpfts.geometry.conicity import harmonic
from wpfts.geometry.layout import track_geometry
from wpfts.profiles import wheel_profile
from wpfts.track.irregularities import synthesise
from wpfts.track.layout import Segment, TrackLayout, design_layout
from wpfts.vehicle.contact_table import wheel_rail_table
from wpfts.vehicle.model import single_wheelset, vehicle_model
from wpfts.vehicle.parameters import G_ACC, derived_quantities, load_vehicle
from wpfts.vehicle.simulate import RunSettings, Simulation, read_run, track_arrays, write_run

V200 = 200 / 3.6


@pytest.fixture(scope="module")
def geo60e2():
    return track_geometry(wheel_profile("S1002", 1e-4), "60E2", "1:40")


@pytest.fixture(scope="module")
def wrt(geo60e2):
    return wheel_rail_table(geo60e2)


@pytest.fixture(scope="module")
def model():
    return vehicle_model()


def _total_mass(m):
    return float(m.bodies[:, 0].sum())


def test_static_wheel_loads_equal_the_shared_weight(model, wrt):
    sim = Simulation(model, wrt, track_arrays(None, None, 200.0), V200)
    res = sim.run(50.0)
    Q = res.contact("Q").sum(axis=-1)  # (n, wheelset, side)
    expected = _total_mass(model) * G_ACC / 8
    assert expected == pytest.approx(derived_quantities(load_vehicle())["static_wheel_load_N"], rel=1e-12)
    assert np.max(np.abs(Q / expected - 1)) < 0.005  # every wheel, every sample: within 0.5 %


def test_nothing_moves_on_ideal_straight_track(model, wrt):
    sim = Simulation(model, wrt, track_arrays(None, None, 300.0), V200)
    res = sim.run(150.0)
    assert res.status == "ok"
    assert np.max(np.abs(res.q[:, :, [0, 1, 4]])) < 1e-7  # m / rad: no lateral, vertical or yaw motion
    assert np.max(np.abs(res.floor_acc)) < 1e-4


@pytest.fixture(scope="module")
def free_wheelset_run():
    """A free wheelset (no suspension) started 3 mm off centre on S1002/60E1 at 5 m/s."""
    wrt = wheel_rail_table(track_geometry(wheel_profile("S1002", 1e-4), "60E1", "1:40"))
    ws = single_wheelset()
    # 5 m/s: the creep forces damp the rotation about the axle at ~9100 1/s, so the step must be 0.1 ms
    sim = Simulation(ws, wrt, track_arrays(None, None, 400.0), 5.0, settings=RunSettings(dt=1e-4))
    sim.state[0] = 3e-3
    return wrt, ws, sim, sim.run(300.0)


def test_kinematic_wavelength_of_a_free_wheelset(free_wheelset_run):
    """Klingel: L = 2π √(r0 b0 / λ) with λ the equivalent conicity at the oscillation's amplitude. The free
    oscillation decays (creep damping), so each cycle is compared at its own amplitude: within 3 % for every
    cycle above 0.5 mm (measured: 1.1–1.4 % longer than Klingel's)."""
    wrt, _, _, res = free_wheelset_run
    y, s = res.y_rel[:, 0], res.s
    cross = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    sc = s[cross] - y[cross] * (s[cross + 1] - s[cross]) / (y[cross + 1] - y[cross])
    b0 = 0.5 * (wrt.ctab[wrt.y.size // 2, 0, 0, K.CT_ARM] + wrt.ctab[wrt.y.size // 2, 1, 0, K.CT_ARM])
    checked = 0
    for i in range(cross.size - 1):
        amp = 0.5 * np.ptp(y[cross[i] : cross[i + 1]])
        if amp < 5e-4:
            break
        lam = float(harmonic(wrt.y, _dr(wrt), [amp])[0])
        L_klingel = 2 * np.pi * np.sqrt(wrt.r_ref * b0 / lam)
        assert sc[i + 1] - sc[i] == pytest.approx(L_klingel, rel=0.03)
        checked += 1
    assert checked >= 10


def _whole_cycles(y):
    """Slice of a record from its first to its last upward zero crossing."""
    cross = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    return slice(cross[0], cross[-1])


def test_free_wheelset_rolls_without_net_longitudinal_creep(free_wheelset_run):
    """The wheelset turns freely about its axle (its rotation is a state), so over a kinematic cycle the two
    wheels' longitudinal creep forces cancel: their mean sum below 1 % of μN (with the rotation fixed at V/r0
    it is the rolling-radius difference's creep, not zero); and the rotation speed follows the rolling radii,
    Ω = V / r̄ with r̄ the mean of the two wheels' radii, within 0.05 % at every sample."""
    _, ws, sim, res = free_wheelset_run
    cyc = _whole_cycles(res.y_rel[:, 0])
    Fx = res.contact("Fx")[:, 0].sum(axis=(1, 2))
    assert np.all(res.contact("Fx")[:, 0, :, 1] == 0.0)  # tread contact only
    mu_N = sim.settings.mu * ws.wheel_load
    assert abs(np.mean(Fx[cyc])) < 0.01 * mu_N
    rel = res.omega[:, 0] * _radius(sim, res) / res.V - 1
    assert np.max(np.abs(rel[cyc])) < 5e-4
    assert np.ptp(res.omega[cyc, 0]) / res.omega[cyc, 0].mean() > 10 * np.max(np.abs(rel[cyc]))  # Ω does vary


def _radius(sim, res):
    """Mean rolling radius of the two wheels at each sample (from the contact table at y_rel)."""
    w = sim.wrt
    rr = np.interp(res.y_rel[:, 0], w.y, w.ctab[:, 0, 0, K.CT_R])
    rl = np.interp(res.y_rel[:, 0], w.y, w.ctab[:, 1, 0, K.CT_R])
    return 0.5 * (rr + rl)


def _dr(wrt):
    return wrt.ctab[:, 0, 0, K.CT_R] - wrt.ctab[:, 1, 0, K.CT_R]


def _curve_run(model, wrt, speed, radius=3000.0, cant_mm=100.0):
    lay = design_layout(
        [{"radius_m": radius, "transition_m": 300.0, "circular_m": 800.0, "superelevation_mm": cant_mm}],
        200.0,
        directions=["right"],
    )
    sim = Simulation(model, wrt, track_arrays(lay, None), speed)
    res = sim.run()
    # steady circular part: every body inside the circle
    x = np.array(model.bodies[:, 4])
    start = 100.0 + 150.0 + 50.0 - x.min()
    sel = (res.s > start) & (res.s < 100.0 + 150.0 + 800.0 - x.max() - 50.0)
    return lay, res, sel


def test_balance_speed_and_cant_deficiency(model, wrt):
    R, h = 3000.0, 0.1
    lay = design_layout(
        [{"radius_m": R, "transition_m": 300.0, "circular_m": 800.0, "superelevation_mm": 100.0}], 200.0
    )
    Vb = lay.balance_speed(R, h)
    M = _total_mass(model)
    P0 = M * G_ACC / 4
    for V in (Vb, Vb + 15.0):
        _, res, sel = _curve_run(model, wrt, V, R, 100.0)
        total = res.contact("Y")[sel].sum(axis=(1, 2, 3)).mean()  # all wheels, track lateral (+ right)
        phi = np.arcsin(h / 1.5)
        # a right-hand curve: the wheels push the rails outwards, towards −Y, by M·a_nc (cant deficiency)
        expected = -M * (V * V / R * np.cos(phi) - G_ACC * np.sin(phi))
        if V == Vb:
            assert abs(total) < 0.01 * P0
        else:
            assert total == pytest.approx(expected, rel=0.03)
            assert -expected > 0.05 * P0


def _jacobian(sim, eps=1e-7):
    x0 = np.zeros_like(sim.state)
    n = x0.size
    J = np.zeros((n, n))
    for k in range(n):  # test set-up: one column per state
        xp, xm = x0.copy(), x0.copy()
        xp[k] += eps
        xm[k] -= eps
        J[:, k] = (sim.derivative(xp, 0.0)[0] - sim.derivative(xm, 0.0)[0]) / (2 * eps)
    return J


def _sway_2dof(p, series: bool = False):
    """Car body on the secondary suspension (bogies fixed; with ``series`` the primary suspension in series
    for the lateral and roll stiffness): lateral y and roll φ about the CG."""
    mc, Ix = p["masses.carbody"], p["inertias.carbody"][0]
    d1, d2 = p["geometry.primary_semi_spacing"], p["geometry.secondary_semi_spacing"]
    h = p["geometry.carbody_cg_height"] - p["geometry.secondary_height"]
    ky = 4 * p["secondary.ky"]
    kr = 4 * p["secondary.kz"] * d2**2 + 2 * p["secondary.anti_roll"]
    if series:
        ky = 1 / (1 / ky + 1 / (8 * p["primary.ky"]))
        kr = 1 / (1 / kr + 1 / (8 * p["primary.kz"] * d1**2))
    kr -= mc * G_ACC * h
    Kmat = np.array([[ky, ky * h], [ky * h, ky * h * h + kr]])
    Mmat = np.diag([mc, Ix])
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(Mmat, Kmat)).real)
    return np.sqrt(w2) / (2 * np.pi)


def test_carbody_eigenfrequencies_lie_in_the_suspension_ranges(model, wrt):
    p = load_vehicle()
    sim = Simulation(model, wrt, track_arrays(None, None, 200.0), V200)
    J = _jacobian(sim)
    lam, vec = np.linalg.eig(J)
    nbq = model.nb * K.NQ
    f = np.abs(lam.imag) / (2 * np.pi)
    share = np.abs(vec[:nbq]) / np.maximum(np.abs(vec[:nbq]).sum(axis=0), 1e-300)
    osc = (lam.imag > 0) & (f > 0.2) & (f < 5.0)

    def mode(coord):
        i = np.flatnonzero(osc)[np.argmax(share[coord, osc])]
        return f[i]

    mc = p["masses.carbody"]
    f_sec = np.sqrt(4 * p["secondary.kz"] / mc) / (2 * np.pi)
    f_series = derived_quantities(p)["carbody_bounce_Hz"]
    assert 0.97 * f_series <= mode(1) <= 1.03 * f_sec  # bounce: secondary in series with primary … alone
    (lower, upper), (lower_s, upper_s) = _sway_2dof(p), _sway_2dof(p, series=True)
    # the full model adds the bogies' own roll and lateral freedom (mass and gravity on the primary level),
    # which the series estimate leaves out: 15 % allowance below it
    assert 0.85 * lower_s <= mode(0) <= 1.03 * lower  # lateral (lower sway)
    assert 0.85 * upper_s <= mode(2) <= 1.03 * upper  # roll (upper sway)


def test_frictional_power_never_negative_and_outputs_written(model, wrt, tmp_path):
    lay = design_layout(
        [{"radius_m": 2500.0, "transition_m": 200.0, "circular_m": 300.0, "superelevation_mm": 60.0}], 300.0
    )
    irr = synthesise("tbt3352", lay.length, 0.25, (2.0, 200.0), seed=3)
    sim = Simulation(model, wrt, track_arrays(lay, irr), V200)
    res = sim.run()
    assert res.status == "ok"
    Tg = res.contact("Tgamma")
    assert np.all(Tg >= -1e-9)
    assert Tg.max() > 0
    assert res.fs >= 500
    write_run(res, tmp_path / "run.h5")
    back = read_run(tmp_path / "run.h5", required=("contact/N", "floor/ay", "wheelsets/y_rel", "wheelsets/omega"))
    assert back["contact/N"].shape == (res.t.size, 4, 2, 2)
    # the wheelsets' rotation speed: about V / r0, never far from it (free rolling)
    assert np.allclose(back["wheelsets/omega"], res.V[:, None] / wrt.r_ref, rtol=0.01)
    assert back.attrs["status"] == "ok"
    with pytest.raises(InputError, match="missing channel"):
        read_run(tmp_path / "run.h5", required=("contact/nonexistent",))
    import h5py

    with h5py.File(tmp_path / "run.h5") as f:  # portable compression (not LZF, which only h5py reads)
        assert all(f[g][n].compression == "gzip" and f[g][n].shuffle for g in f for n in f[g])
    part = read_run(tmp_path / "run.h5", only=("contact/N", "time/t"))
    assert set(k for k in part.data if "@" not in k) == {"contact/N", "time/t"}
    assert np.array_equal(part["contact/N"], back["contact/N"]) and part.attrs["status"] == "ok"
    with pytest.raises(InputError, match="missing channel"):
        read_run(tmp_path / "run.h5", only=("contact/nonexistent",))
    # the run in memory at the file's precision is the file read back, bit for bit and dtype for dtype (what
    # rule track_run_objectives computes from instead of a file), every channel; at float64, float32's rounding
    whole = read_run(tmp_path / "run.h5")
    mem, mem64 = res.stored(as_written=True), res.stored()
    assert set(mem.data) == {k for k in whole.data if "@" not in k} == set(mem64.data)
    for k, a in mem.data.items():
        assert a.dtype == whole[k].dtype and np.array_equal(a, whole[k]), k
        assert np.allclose(mem64[k], a, rtol=1e-6, atol=1e-30 + 1e-6 * np.abs(a).max()), k
    assert set(res.stored(as_written=True, only=("contact/N", "time/t")).data) == {"contact/N", "time/t"}


def test_objectives_independent_of_the_default_step(model, wrt):
    """The paper's kind of curve (R 5000 m, 120 mm cant, TB/T 3352 irregularities, 200 km/h: tread contact
    only): the default step (0.5 ms) and half of it give the same EN objectives within 0.5 % (measured:
    < 0.03 %)."""
    lay = design_layout(
        [{"radius_m": 5000.0, "transition_m": 360.0, "circular_m": 600.0, "superelevation_mm": 120.0}], 200.0
    )
    irr = synthesise("tbt3352", lay.length, 0.25, (2.0, 200.0), seed=5)
    out = []
    for dt in (RunSettings().dt, RunSettings().dt / 2):
        res = Simulation(model, wrt, track_arrays(lay, irr), V200, settings=RunSettings(dt=dt)).run()
        o = track_objectives(res.stored(), model.wheel_load)
        out.append([o[k] for k in ("wt", "Q", "H", "fde", "eta", "Nmv")])
        # unpowered, unbraked wheelsets turning freely: each one's net longitudinal creep force stays below
        # 1 % of μ times the axle load in RMS (measured here 0.1–0.2 %; with the rotation fixed at V/r0: 4–10 %)
        net = res.contact("Fx").sum(axis=(2, 3))
        assert np.all(np.sqrt(np.mean(net**2, axis=0)) < 0.01 * RunSettings().mu * 2 * model.wheel_load)
    a, b = np.array(out)
    assert np.all(np.abs(a / b - 1) < 0.005)


def test_run_does_not_depend_on_its_chunks(model, wrt):
    """A run integrated in chunks of 0.05 s, 1 s (the CLI's and the wear loop's default) or 10 s (the
    workflow's) gives the same records bit for bit: step k is at time k·dt, not at an accumulated sum."""
    lay = design_layout(
        [{"radius_m": 5000.0, "transition_m": 100.0, "circular_m": 100.0, "superelevation_mm": 120.0}], 50.0
    )
    irr = synthesise("tbt3352", lay.length, 0.25, (2.0, 200.0), seed=5)
    recs = [Simulation(model, wrt, track_arrays(lay, irr), V200).run(chunk_s=c).rec for c in (0.05, 1.0, 10.0)]
    assert recs[0].shape[0] > 1000
    assert all(np.array_equal(recs[0], r) for r in recs[1:])


def test_flange_contact_results_independent_of_the_finer_step(model, wrt):
    """A tight curve in cant deficiency (R 2500 m, 60 mm at 200 km/h: flange contact) needs the finer step
    (docs/model.md §15): with the default (tabulated exact) creep law 0.125 ms and half of it agree within
    1 % on these run measures (measured ≤ 0.4 %; 0.25 ms against 0.125 ms: the one flange impact's peak Q
    differs by 9 %, everything else within 0.4 %)."""
    lay = design_layout(
        [{"radius_m": 2500.0, "transition_m": 200.0, "circular_m": 200.0, "superelevation_mm": 60.0}], 200.0
    )
    irr = synthesise("tbt3352", lay.length, 0.25, (2.0, 200.0), seed=5)
    out = []
    for dt in (1.25e-4, 6.25e-5):
        sim = Simulation(model, wrt, track_arrays(lay, irr), V200, settings=RunSettings(dt=dt))
        res = sim.run()
        Q = res.contact("Q")[:, 0].sum(-1)
        out.append(
            (np.std(res.y_rel[:, 0]), Q.max(), res.contact("Tgamma")[:, 0].sum(), np.std(res.floor_acc[:, 1, 1]))
        )
    a, b = np.array(out)
    assert np.all(np.abs(a / b - 1) < 0.01)  # stated tolerance: 1 % on these run measures


def test_step_too_large_for_the_creep_forces_is_refused(model, wrt):
    """The creep forces of the centred wheelset damp at λ = C/V (Kalker's linear limit); a step with
    λ·dt > 1 gives a bounded spurious oscillation (RK4 is unstable beyond 2.79, the creep law saturates), so
    the run is refused before it starts, naming the setting and the lowest admissible speed."""
    sim = Simulation(model, wrt, track_arrays(None, None, 300.0), V200, settings=RunSettings(dt=1e-3))
    v_limit = sim.creep_rate * 1e-3  # m/s at which λ·dt = 1 for a 1 ms step
    # C from the S1002/60E2 contact at 54.5 kN (a ≈ 5.5 mm, b ≈ 5.3 mm, C11 ≈ 4.4): the fastest is the
    # wheelset's rotation about its axle, 2·G·a·b·C11·r0² / Iy with Iy = 112 kg m² (lateral, C22 on the mass:
    # about 10 m/s for 1 ms)
    assert 35.0 < v_limit < 45.0
    assert sim.creep_rate / V200 * RunSettings().dt < 0.85  # the design speed at the default 1 ms step: inside 1
    slow = Simulation(model, wrt, track_arrays(None, None, 300.0), 0.9 * v_limit, settings=RunSettings(dt=1e-3))
    with pytest.raises(InputError, match=r"vehicle\.dt_s = 0\.001 s is too large"):
        slow.run(10.0)
    # a decelerating run is checked at the lowest speed it reaches
    dec = Simulation(
        model, wrt, track_arrays(None, None, 3000.0), 1.5 * v_limit, accel=-1.0, settings=RunSettings(dt=1e-3)
    )
    with pytest.raises(InputError, match="too large for a run down to"):
        dec.run(duration=25.0)
    dec.run(duration=1.0)  # still above the limit: runs


def test_creep_step_over_a_run_is_the_centred_one_on_a_straight_track(model, wrt):
    """The creep forces' λ·dt over a run, from the patches the run had (:mod:`wpfts.vehicle.step_limit`), is on
    a straight track without irregularities the centred wheelset's at the static load, the check before a run:
    the two computations agree within 1 % (the patches' loads move by the car body's settling only)."""
    from wpfts.vehicle.step_limit import creep_step_warning, creep_steps

    dt = RunSettings().dt
    sim = Simulation(model, wrt, track_arrays(None, None, 300.0), V200, settings=RunSettings(dt=dt))
    res = sim.run()
    steps = creep_steps(res, model, wrt, sim.settings)
    centred = sim.creep_rate / V200 * dt
    assert steps.shape == res.t.shape and 0.6 < centred < 0.8  # 0.70 at the default 1 ms
    assert np.all(np.abs(steps / centred - 1) < 0.01)
    assert res.meta["creep_step_p999"] == pytest.approx(np.quantile(steps, 0.999), rel=1e-12)
    assert creep_step_warning(res.meta) is None
    # a run above the limit is told, naming the setting
    assert "vehicle.dt_s" in creep_step_warning({**res.meta, "creep_step_p999": 1.3, "creep_step_max": 1.5})


def test_a_run_certain_to_fail_its_creep_check_stops_there_and_is_refined_as_the_whole_run_would_be(model, wrt):
    """The step guard's first attempt at a step its creep forces are too stiff for ends as soon as the check over
    the run is certain to fail (:class:`wpfts.vehicle.step_guard.CreepWatch`: more samples above the limit than
    the run's 99.9th percentile can have above it), with a lower bound of that percentile; the run the guard then
    takes is bit for bit the one it takes after the whole run (here the limit lowered to 0.5: the centred
    wheelsets' λ·dt is 0.70 at 1 ms, 0.35 at 0.5 ms)."""
    from wpfts.vehicle.step_guard import CreepWatch, run_refined

    def prepare(dt):
        return Simulation(model, wrt, track_arrays(None, None, 300.0), V200, settings=RunSettings(dt=dt))

    whole = prepare(1e-3).run(chunk_s=1.0)
    sim = prepare(1e-3)
    watch = CreepWatch(sim, 0.5)
    part = sim.run(chunk_s=1.0, stop=watch)
    assert part.status == "ok" and part.reason.startswith("stopped at t = 1.00 s") and part.t[-1] < 0.25 * whole.t[-1]
    assert 0.5 < watch.bound <= whole.meta["creep_step_p999"]
    said = []
    res, dt, why = run_refined(prepare, 1e-3, log=said.append, run_kw={"chunk_s": 1.0}, limit=0.5)
    assert (dt, why) == (5e-4, None) and "at least" in said[0] and "stopped at t = 1.00 s" in said[0]
    assert np.array_equal(res.rec, prepare(5e-4).run(chunk_s=1.0).rec)


def test_derailment_and_bad_track_are_reported(wrt):
    ws = single_wheelset()
    sim = Simulation(ws, wrt, track_arrays(None, None, 100.0), 10.0, settings=RunSettings(dt=1e-4))
    sim.state[0] = 0.02
    res = sim.run(50.0)
    assert res.status == "derailed" and "contact table" in res.reason
    open_layout = TrackLayout((Segment("curve", 0.0, 100.0, 1e-3, 1e-3, 0.0, 0.0),))
    with pytest.raises(InputError, match="does not close"):
        track_arrays(open_layout)
    short = synthesise("tbt3352", 50.0, 0.25, (2.0, 20.0), seed=1)
    with pytest.raises(InputError, match="irregularities cover"):
        track_arrays(None, short, 200.0)
    with pytest.raises(InputError, match="dt_s"):
        Simulation(ws, wrt, track_arrays(None, None, 100.0), 10.0, settings=RunSettings(dt=0.01))


def test_polach_2005_sets_from_config(model, wrt):
    """The 2005 extension with its own μ0: the published sets by name, a user set as a mapping; bad sets and
    the extension with another creep law are refused, naming the key."""
    track = track_arrays(None, None, 200.0)
    dry = Simulation(model, wrt, track, V200, settings=RunSettings(creep_model="polach", polach_extension="dry"))
    assert dry.law.mu == 0.55 and dry.law.extended
    user = {"kA": 0.8, "kS": 0.3, "mu0": 0.4, "A": 0.5, "B": 0.3}
    sim = Simulation(model, wrt, track, V200, settings=RunSettings(creep_model="polach", polach_extension=user))
    assert sim.law.mu == 0.4 and list(sim.law.polach) == [0.8, 0.3, 0.4, 0.5, 0.3]
    for bad, msg in (
        ({**user, "A": 2.0}, "0 < A <= 1"),
        ({"kA": 1.0}, "exactly the keys"),
        ("moist", "one of dry, wet"),
    ):
        with pytest.raises(InputError, match=msg):
            RunSettings(creep_model="polach", polach_extension=bad).check()
    with pytest.raises(InputError, match="only with contact.creep_model polach"):
        RunSettings(creep_model="table", polach_extension="dry").check()
