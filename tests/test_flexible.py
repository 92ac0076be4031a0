"""Flexible wheelset: the beam elements against analytic beams, the wheelset against the vehicle's
wheelset and a two-disc torsion estimate."""

import numpy as np
import pytest

from wpfts.flexible.wheelset import assemble, load_wheelset
from wpfts.vehicle.parameters import load_vehicle

E, NU, RHO = 2.1e11, 0.3, 7850.0
G = E / (2 * (1 + NU))


def test_free_free_uniform_beam_bending():
    # Euler–Bernoulli free-free beam: f_n = (β_n L)²/(2π L²) √(EI/ρA), β1 L = 4.7300, β2 L = 7.8532;
    # a slender beam (L/d = 40): Timoshenko shear and rotary inertia lower them by well under 1 %
    L, d = 2.0, 0.05
    fe = assemble([(-1.0, 1.0, d)], [], E, NU, RHO, element_length=0.02)
    f, _ = fe.modes(f_max=2000.0)
    A, I = np.pi * d * d / 4, np.pi * d**4 / 64
    c = np.sqrt(E * I / (RHO * A)) / (2 * np.pi * L * L)
    bending = np.sort(f)[[0, 2]]  # each bending mode appears twice (two planes)
    assert bending[0] == pytest.approx(4.7300**2 * c, rel=0.01) and bending[0] < 4.7300**2 * c
    assert bending[1] == pytest.approx(7.8532**2 * c, rel=0.01)


def test_shaft_with_two_discs_torsion():
    # ω² = (GJ/L)(1/I1 + 1/I2) with the shaft's own inertia added by Rayleigh (a third of each half)
    L, d, Id = 1.5, 0.17, 50.0
    fe = assemble([(-0.75, 0.75, d)], [("a", -0.75, 1.0, Id, 0.0), ("b", 0.75, 1.0, Id, 0.0)], E, NU, RHO)
    f, V = fe.modes(f_max=500.0)
    J = np.pi * d**4 / 32
    I_eff = Id + RHO * J * (L / 2) / 3
    f_est = np.sqrt(G * J / L * 2 / I_eff) / (2 * np.pi)
    torsion = [fk for fk, v in zip(f, V.T) if np.abs(v[5::6]).max() > 0.5 * np.abs(v).max()]
    assert torsion[0] == pytest.approx(f_est, rel=0.005)


def test_wheelset_matches_the_vehicle_and_its_modes():
    fe = load_wheelset()
    veh = load_vehicle()
    rp = fe.rigid_properties()
    assert rp["mass"] == pytest.approx(veh["masses.wheelset"], rel=0.01)
    assert rp["spin"] == pytest.approx(veh["inertias.wheelset"][1], rel=0.02)
    assert rp["yaw"] == pytest.approx(veh["inertias.wheelset"][2], rel=0.01)
    f, V = fe.modes(f_max=1280.0)
    assert 10 <= f.size <= 40 and np.all(np.diff(f) >= -1e-9)
    # mass-normalised shapes
    assert np.allclose(V.T @ fe.M @ V, np.eye(f.size), atol=1e-8)
    # first torsion against two wheels (with the discs' inertia) on the axle between the wheel planes
    J = lambda d: np.pi * d**4 / 32  # noqa: E731
    kt = 1 / (2 * 0.08 / (G * J(0.194)) + 1.34 / (G * J(0.17)))
    f_est = np.sqrt(kt * 2 / (49.0 + 6.2)) / (2 * np.pi)
    torsion = [fk for fk, v in zip(f, V.T) if np.abs(v[5::6]).max() > 0.5 * np.abs(v).max()]
    assert torsion[0] == pytest.approx(f_est, rel=0.10)
    # first bending (two planes, equal): a plausibility range for a passenger wheelset, not a published value
    assert 40 < f[0] < 120 and f[1] == pytest.approx(f[0], rel=1e-6)


# ------------------------------------------------------------------------------------------ flexible track
from dataclasses import replace  # noqa: E402

from scipy.signal import find_peaks  # noqa: E402

from wpfts.errors import InputError  # noqa: E402
from wpfts.flexible.track import load_track, track_plane, winkler_deflection  # noqa: E402


def _two_dof(par, plane):
    """Rail mass of one bay on the pad over the half sleeper on the ballast: the discretely supported
    track's cut-on frequencies at zero wavenumber (the rail and sleepers move alike in every bay)."""
    kp, kb = par.pad[plane][0], par.ballast[plane][0]
    K2 = np.array([[kp, -kp], [-kp, kp + kb]])
    M2 = np.diag([par.mass_per_m * par.spacing, par.sleeper_mass])
    return np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(M2, K2)).real)) / (2 * np.pi)


def test_track_receptance_peaks_at_the_two_dof_cut_on_frequencies():
    # with the damping scaled down 100 times, the point receptance above a sleeper peaks where the rail and
    # sleepers move in phase (full-track resonance) and in antiphase (rail on the pads), within 3 %
    par = load_track()
    light = replace(
        par,
        pad={k: (v[0], v[1] / 100) for k, v in par.pad.items()},
        ballast={k: (v[0], v[1] / 100) for k, v in par.ballast.items()},
    )
    fe = track_plane(light, "vertical", 40.0)
    x0 = fe.x[fe.sleeper_nodes[fe.sleeper_nodes.size // 2]]
    f = np.arange(20.0, 700.0, 0.5)
    r = np.abs(fe.receptance(f, x0))
    pk = f[find_peaks(r)[0]]
    f1, f2 = _two_dof(par, "vertical")
    assert pk[0] == pytest.approx(f1, rel=0.03)
    assert np.min(np.abs(pk - f2)) / f2 < 0.03
    # with the real damping, the peaks lie in the ranges reported for ballasted track (full-track
    # resonance 40–300 Hz, rail-on-pad resonance 300–1200 Hz; Knothe & Grassie, VSD 22, 1993)
    fe = track_plane(par, "vertical", 40.0)
    r = np.abs(fe.receptance(f, x0))
    pk = f[find_peaks(r)[0]]
    assert 40 <= pk[0] <= 300 and np.any((pk > 300) & (pk < 1200))


@pytest.mark.parametrize("plane", ["vertical", "lateral"])
def test_track_static_deflection_winkler_and_modal_truncation(plane):
    # the discretely supported rail against the smeared Winkler beam (Euler, pad and ballast in series):
    # within 6 %; the modes below 600 Hz reproduce the full model's static deflection within 6 %
    par = load_track()
    fe = track_plane(par, plane, 40.0)
    j = fe.sleeper_nodes[fe.sleeper_nodes.size // 2]
    w = fe.static_deflection(fe.x[j], 1.0)[j]
    assert w == pytest.approx(winkler_deflection(par, plane, 1.0), rel=0.06)
    m = fe.modes(600.0)
    wm = float((m.shapes[j, 0, :] ** 2 / (2 * np.pi * m.f) ** 2).sum())
    assert wm == pytest.approx(w, rel=0.06) and wm < w
    assert np.allclose(np.diag(m.C), np.diag(m.C).clip(0)) and m.f.max() < 600.0


def test_track_bad_input():
    par = load_track()
    with pytest.raises(InputError, match="plane"):
        track_plane(par, "diagonal", 10.0)
    with pytest.raises(InputError, match="bays"):
        track_plane(par, "vertical", 0.5)
    with pytest.raises(InputError, match="track file"):
        load_track("/nonexistent/track.yaml")


# ------------------------------------------------------------------------------------------ coupled run
from wpfts.dynamics import layout as FK  # noqa: E402
from wpfts.flexible.coupled import RDSettings, RigidFlexibleRun, circumferential_wear, radial_deviation  # noqa: E402
from wpfts.flexible.oor import OOR, read_oor  # noqa: E402


@pytest.fixture(scope="module")
def rigid():
    from wpfts.config import schema_defaults
    from wpfts.geometry.layout import track_params
    from wpfts.profiles import wheel_profile
    from wpfts.vehicle.run import vehicle_on_rails

    d = schema_defaults()  # S1002 on 60E2 1:40, gauge 1435 mm, the schema's contact and vehicle
    return vehicle_on_rails(wheel_profile("S1002", 1e-4), track_params(d), d["contact"], d["vehicle"])


def _run(rigid, oor, revolutions=3.0):
    model, wrt, st = rigid
    rf = RigidFlexibleRun(model, wrt, st, RDSettings(revolutions=revolutions), load_wheelset(), load_track(), oor)
    return rf, rf.run()


def _harmonic(order, amp):
    th = np.radians(np.arange(0.0, 360.0, 0.5))
    return OOR(th, np.vstack([amp * np.cos(order * th), amp * np.cos(order * th)]), f"order {order}")


@pytest.fixture(scope="module")
def oor_run(rigid):
    return _run(rigid, read_oor())


def test_static_state_carries_the_static_wheel_loads(oor_run):
    # the static initialisation: at t = 0 (round wheels, the OOR fades in later) every wheel carries the
    # vehicle's static wheel load within 1 %, and the rails are pressed down (the track's static deflection)
    rf, res = oor_run
    N0 = res.patch(FK.R_N)[0].sum(axis=2)
    assert np.allclose(N0, rf.model.wheel_load, rtol=0.01)
    assert np.all(res.wheel(FK.W_WR)[0] > 3e-4)


def test_oor_order_excites_the_wheel_load_at_its_passing_frequency(rigid):
    # a pure 10th-order OOR of 5 µm makes the wheel load fluctuate at 10·V/(2π r0) (≈ 192 Hz at 200 km/h)
    rf, res = _run(rigid, _harmonic(10, 5e-6))
    i0 = np.searchsorted(res.s - res.s_start, rf.rd.settle_m)
    N = res.patch(FK.R_N)[i0:, 0, 0].sum(axis=1)
    fs = 1 / np.diff(res.t).mean()
    spec = np.abs(np.fft.rfft((N - N.mean()) * np.hanning(N.size)))
    fr = np.fft.rfftfreq(N.size, 1 / fs)
    f_exp = 10 * rf.rd.speed / (2 * np.pi * rf.r0)
    band = (fr > 60) & (fr < 1000)
    assert fr[band][np.argmax(spec[band])] == pytest.approx(f_exp, rel=0.03)


def test_round_wheel_gives_almost_no_rd(rigid, oor_run):
    # an ideally round wheel on the ideal straight track: the circumferential wear is uniform but for the
    # sleeper-passing modulation, RD below 5 % of the out-of-round wheel's
    _, res_round = _run(rigid, _harmonic(1, 0.0))
    rd_round = radial_deviation(res_round)["row"]["RD"]
    rd_oor = radial_deviation(oor_run[1])["row"]["RD"]
    assert rd_oor > 0 and rd_round < 0.05 * rd_oor


def test_wear_mass_balance(oor_run):
    # the material binned around the wheels equals the time integral of the wear rate K·A·V over the
    # revolutions, integrated independently of the binning (trapezoid over the records) within 0.5 %
    rf, res = oor_run
    w = circumferential_wear(res)
    from wpfts.assess.usfd import usfd_wear_rate

    A = np.pi * res.patch(FK.R_A) * res.patch(FK.R_B)
    with np.errstate(invalid="ignore", divide="ignore"):
        tga = np.where(A > 0, res.patch(FK.R_TG) / (A * 1e6), 0.0)
    mdot = (usfd_wear_rate(np.clip(tga, 0, None)) * A * 1e6 * res.V[:, None, None, None]).sum(axis=3) * 1e-9
    s_rel = res.s - res.s_start
    theta = s_rel[:, None] / res.r0 + res.beta
    for k in range(res.nw):
        i0 = np.searchsorted(s_rel, rf.rd.settle_m)
        th0 = np.ceil(theta[i0, k] / (2 * np.pi / rf.rd.bins)) * 2 * np.pi / rf.rd.bins
        sel = (theta[:, k] >= th0) & (theta[:, k] <= th0 + 2 * np.pi * rf.rd.revolutions)
        for side in range(2):
            ref = np.trapezoid(mdot[sel, k, side], res.t[sel])
            assert w["mass"][k, side].sum() == pytest.approx(ref, rel=0.005)
            assert w["mass"][k, side].sum() == pytest.approx(w["integral"][k, side], rel=1e-9)
    # the depth: mass over density, band width 2b and arc, within 2 % using the mean band width
    b_mean = res.patch(FK.R_B)[:, :, :, 0].mean(axis=0)
    arc = res.r0 * 2 * np.pi / rf.rd.bins
    depth_from_mass = w["mass"].sum(axis=2) / (7850.0 * 2 * b_mean * arc)
    assert np.allclose(w["wear"].sum(axis=2), depth_from_mass, rtol=0.02)


def test_rd_settings_and_oor_bad_input(tmp_path):
    with pytest.raises(InputError, match="dt_s"):
        RDSettings(dt=1e-3).check()
    with pytest.raises(InputError, match="revolutions"):
        RDSettings(revolutions=0).check()
    bad = tmp_path / "oor.csv"
    bad.write_text("theta_deg,right_mm\n0,0\n")
    with pytest.raises(InputError, match="right_mm, left_mm"):
        read_oor(bad)
    bad.write_text("theta_deg,right_mm,left_mm\n" + "".join(f"{t},{20.0},{0}\n" for t in range(0, 360, 30)))
    with pytest.raises(InputError, match="5 mm"):
        read_oor(bad)


def test_mode_basis_is_fixed_by_the_eigenspaces_not_the_solver():
    """The axisymmetric wheelset has repeated eigenvalues (vertical and lateral bending): any rotation within
    such an eigenspace, and any sign, is an equally valid answer of an eigensolver, and CPUs differ in which they
    return. canonical_modes gives the same basis from every one of them (to rounding), and it is still an
    M-orthonormal set of eigenvectors."""
    from scipy.linalg import eigh

    from wpfts.flexible.wheelset import canonical_modes

    fe = load_wheelset()
    w2, V = eigh(fe.K, fe.M)
    ref = canonical_modes(w2, V, fe.M)
    # another solver answer: each sign flipped at random and each repeated pair rotated by an arbitrary angle
    rng = np.random.default_rng(5)
    V2 = V * rng.choice([-1.0, 1.0], V.shape[1])
    pairs = [i for i in range(w2.size - 1) if abs(w2[i + 1] - w2[i]) <= 1e-9 * abs(w2[i])]
    assert len(pairs) >= 4  # the bending pairs are there
    for i in pairs:
        c, s = np.cos(0.7 + i), np.sin(0.7 + i)
        V2[:, [i, i + 1]] = V2[:, [i, i + 1]] @ np.array([[c, -s], [s, c]])
    other = canonical_modes(w2, V2, fe.M)
    assert np.max(np.abs(other - ref)) < 1e-9 * np.max(np.abs(ref))
    assert np.allclose(ref.T @ fe.M @ ref, np.eye(w2.size), atol=1e-9)
    assert np.allclose(fe.K @ ref, fe.M @ ref * w2, rtol=0, atol=1e-6 * np.max(np.abs(fe.K @ ref)))


def test_rail_damping_product_equals_the_exact_sum():
    """The rail modes' damping product in interleaved partial sums (``_row_dot``) is the row's dot product to
    rounding, whatever the length's remainder modulo the eight sums (the model's 188 and 239 modes: 4 and 7)."""
    import math

    from wpfts.flexible.equations import _row_dot

    rng = np.random.default_rng(7)
    for n in (1, 7, 8, 9, 188, 239):
        A = rng.standard_normal((3, n))
        v = rng.standard_normal(n)
        for j in range(3):
            exact = math.fsum(A[j] * v)  # the products are exact in the comparison's precision to 1 ulp each
            scale = float(np.abs(A[j] * v).sum())
            assert abs(_row_dot(A, j, v) - exact) <= 1e-15 * n * scale, (n, j)
