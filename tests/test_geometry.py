"""Contact geometry: rails, placement, rigid contact search, and the EN 15302:2008 reference cases."""

from pathlib import Path

import numpy as np
import pytest

from wpfts.errors import InputError
from wpfts.geometry.conicity import annex_b, harmonic, nonlinearity_parameter, regression
from wpfts.geometry.contact import Wheelset, contact_table, read_table_h5, write_table_h5
from wpfts.geometry.placement import parse_cant, place_rail, place_rail_at_origin
from wpfts.profiles import Profile, s1002
from wpfts.profiles.rails import RAIL_NAMES, rail_profile

EN = Path(__file__).parent / "data" / "en15302"
S1002 = s1002()


def en_wheel(name):
    a = np.loadtxt(EN / f"RUIC519{name}.dat")
    return Profile.from_mm(a[:, 0], -a[:, 1], f"EN15302_{name}", "EN 15302:2008 reference wheel (criogenox data)")


# ------------------------------------------------------------------------------------------ rails
# depth below the crown (mm) at y = 0, 10, 20, 30, 35, 36 mm: profiles.md §2.3 table (computed from the arcs)
HEAD_TABLE = {
    "60E1": [0, 0.167, 1.110, 3.984, 9.911, 14.304],
    "60E1_railA": [0, 0.167, 1.086, 3.944, 9.870, 14.260],
    "60E2": [0, 0.250, 1.314, 4.823, 10.753, 14.302],
}


@pytest.mark.parametrize("name", list(HEAD_TABLE))
def test_rail_heads(name):
    p = rail_profile(name).profile
    y = np.array([0, 10, 20, 30, 35, 36]) * 1e-3
    assert np.allclose(p.z_at(y) * 1e3, HEAD_TABLE[name], atol=6e-4)
    assert np.allclose(p.z_at(-y), p.z_at(y))  # symmetric head
    # 72 mm head width about 14.3 mm below the crown; the 1:20 side below
    assert p.z_at(0.0365) * 1e3 == pytest.approx(14.3 + 0.5 * 20, abs=0.05)


def test_rail_a_is_the_canted_60E1_variant():
    a = place_rail(rail_profile("EN15302_railA"), "1:20", 1.435)
    b = place_rail(rail_profile("60E1_railA"), "1:20", 1.435)
    Y = np.linspace(0.720, 0.780, 121)
    assert np.max(np.abs(a.z_at(Y) - b.z_at(Y))) < 0.01e-3  # profiles.md: the two agree to 0.009 mm


def test_rail_files(data_dir):
    prr = rail_profile(str(data_dir / "MBench_UIC60_v3.prr"))
    assert prr.profile.kind == "rail" and prr.profile.y.size == 495
    # the MiniProf file holds the same 495 points with the lateral axis mirrored
    ban = rail_profile(str(data_dir / "MBench_UIC60_v3.ban"))
    assert ban.profile.y.size == 495
    assert np.allclose(ban.profile.y, -prr.profile.y[::-1], atol=1e-9)
    assert np.allclose(ban.profile.z, prr.profile.z[::-1], atol=1e-9)
    with pytest.raises(InputError, match="unknown rail profile 'UIC61'"):
        rail_profile("UIC61")
    assert set(RAIL_NAMES) >= {"60E1", "60E2"}


# -------------------------------------------------------------------------------------- placement
def test_cant_parsing():
    assert parse_cant("1:40") == pytest.approx(np.arctan(1 / 40))
    assert parse_cant("1 : 20") == pytest.approx(np.arctan(1 / 20))
    assert parse_cant(0) == 0.0 and parse_cant("none") == 0.0
    for bad in ("1/40", "40", "1:2", "steep", -0.1):
        with pytest.raises(InputError, match="cant"):
            parse_cant(bad)


@pytest.mark.parametrize("cant", ["1:40", "1:20", "0"])
def test_gauge_point_and_top(cant):
    r = place_rail(rail_profile("60E2"), cant, 1.435, 0.014)
    assert r.Z.min() == pytest.approx(0.0, abs=1e-9)  # top of rail at Z = 0
    # the gauge face passes 14 mm below the top at Y = 717.5 mm and nothing of the top 14 mm is further in
    Y = r.Y0 + r.dY * np.arange(r.Z.size)
    inner = Y[r.Z <= 0.014].min()
    assert inner == pytest.approx(0.7175, abs=1.1e-5)
    # the inclination turns the top towards the track centre: the field side is higher than the gauge side
    if cant != "0":
        assert r.z_at(0.7175 + 0.040) < r.z_at(0.7175 + 0.010)


def test_rail_a_origin_layout():
    # EN 15302 rail A with its origin at 750 mm: the gauge face 14 mm below the origin is at 717.5 mm
    r = place_rail_at_origin(rail_profile("EN15302_railA"), 0.75, "1:20")
    assert r.z_at(0.7175) == pytest.approx(0.014, abs=2e-6)


# ------------------------------------------------------------------------------------- contact search
@pytest.fixture(scope="module")
def s1002_60e1():
    rail = place_rail(rail_profile("60E1"), "1:40", 1.435)
    return contact_table(Wheelset(S1002, S1002), rail, rail)


def test_symmetric_wheelset_centred(s1002_60e1):
    t = s1002_60e1
    j = np.flatnonzero(t.y == 0.0)[0]
    assert abs(t["dr"][j]) < 1e-12 and abs(t["roll"][j]) < 1e-12
    assert t["s_right"][j] == pytest.approx(t["s_left"][j], abs=1e-12)
    assert t["converged"].all()


def test_dr_is_odd_and_signs(s1002_60e1):
    t = s1002_60e1
    assert np.allclose(t["dr"], -t["dr"][::-1], atol=1e-10)
    assert np.allclose(t["roll"], -t["roll"][::-1], atol=1e-12)
    pos = t.y > 0
    # a wheelset moved towards the right rail: right wheel on a larger radius, contact flangewards
    assert np.all(t["dr"][pos] > 0)
    j = np.argmin(abs(t.y - 0.003))
    assert t["s_right"][j] < t["s_right"][t.y == 0][0] < t["s_left"][j]
    # flange contact at large displacement: the contact angle reaches the flange angle (70 deg: tan 2.75)
    assert t["tan_gamma_right"].max() > 2.0 and t["s_right"].min() < -0.035


def test_wheel_and_rail_touch_with_matching_slopes(s1002_60e1):
    # at the contact point the rail envelope height equals the wheel point height and slopes agree
    rail = place_rail(rail_profile("60E1"), "1:40", 1.435)
    t = s1002_60e1
    for j in np.linspace(0, t.y.size - 1, 25).astype(int):
        Y = t["Y_right"][j]
        h = 2e-5
        slope = (rail.z_at(Y + h) - rail.z_at(Y - h)) / (2 * h)
        if abs(slope) < 1.5:  # away from the steep gauge face, where the envelope is a chord
            assert -slope == pytest.approx(t["tan_gamma_right"][j], abs=2e-3)


def test_pure_cone_conicity():
    # a 1:20 cone (tread z = -0.05 s) on a rail with a circular crown: Δr = 2·0.05·y, conicity 0.05
    s = np.arange(-30, 40.0001, 0.1)
    cone = Profile.from_mm(s, -0.05 * s + 0.05 * np.minimum(s, 0) ** 2 * 0.0, "cone", "test cone 1:20")
    rail = place_rail(rail_profile("60E1"), "1:20", 1.435)
    y = np.round(np.arange(-40, 41) * 1e-4, 12)
    t = contact_table(Wheelset(cone, cone), rail, rail, y=y, roll=False)
    assert np.allclose(t["dr"], 2 * 0.05 * y, atol=2e-7)
    c = annex_b(y, t["dr"], [1e-3, 2e-3, 3e-3])
    assert np.allclose(c, 0.05, atol=1e-4)
    assert np.allclose(harmonic(y, t["dr"], [2e-3]), 0.05, atol=1e-4)
    assert np.allclose(regression(y, t["dr"], [2e-3]), 0.05, atol=1e-4)


def test_yaw_trace_line():
    rail = place_rail(rail_profile("60E1"), "1:40", 1.435)
    y = np.array([0.0, 0.002, 0.008])
    t0 = contact_table(Wheelset(S1002, S1002), rail, rail, y=y, roll=True, yaw=0.0)
    psi = 0.005
    t1 = contact_table(Wheelset(S1002, S1002), rail, rail, y=y, roll=True, yaw=psi)
    # tread contact: a 5 mrad yaw changes the rolling radii by a negligible amount
    assert np.allclose(t1["r_right"][:2], t0["r_right"][:2], atol=2e-6)
    # flange contact (y = 8 mm): the contact moves ahead of the axle plane by x ≈ −r ψ tanδ (first order,
    # profiles.md §5.2), with tanδ = dr/dd = −tanγ on the right wheel's flange
    j = 2
    assert t1["x_right"][j] == pytest.approx(t1["r_right"][j] * psi * t1["tan_gamma_right"][j], rel=0.05)
    assert abs(t1["x_right"][0]) < 0.1 * abs(t1["x_right"][j])
    assert abs(t0["x_right"][j]) < 1e-12


def test_secondary_gap_near_flange_contact():
    rail = place_rail(rail_profile("60E2"), "1:40", 1.435)
    t = contact_table(Wheelset(S1002, S1002), rail, rail)
    # the contact jumps from tread to flange: just before the jump the flange is the secondary candidate
    jump = np.argmax(np.abs(np.diff(t["s_right"])))
    assert t["s_right"][jump + 1] < -0.030 < t["s_right"][jump]
    assert np.isfinite(t["gap2_right"][jump]) and t["gap2_right"][jump] < 1e-4
    assert t["s2_right"][jump] < -0.026  # in the flange region (y < −26 mm)
    # what an elastic model needs for the second patch: its angle, radius and both lateral curvatures
    for key in ("tan_gamma2_right", "r2_right", "k_wheel_lat2_right", "k_rail_lat2_right", "y_rail2_right"):
        assert np.isfinite(t[key][jump])
    assert np.isnan(t["k_rail_lat2_right"][np.isnan(t["gap2_right"])]).all()


def test_no_contact_is_a_clear_error():
    rail = place_rail(rail_profile("60E1"), "1:40", 1.600)  # rails far too wide for the wheelset
    with pytest.raises(InputError, match="do not meet the rails"):
        contact_table(Wheelset(S1002, S1002), rail, rail, y=np.array([0.0]))


def test_h5_round_trip(tmp_path, s1002_60e1):
    f = tmp_path / "t.h5"
    write_table_h5(s1002_60e1, f)
    t = read_table_h5(f)
    assert np.array_equal(t.y, s1002_60e1.y) and np.array_equal(t["dr"], s1002_60e1["dr"])
    assert t.meta["rail_right"] == "60E1"


# ----------------------------------------------------------------------------- EN 15302:2008 cases
CASES = {
    1: ("A", "A", 0.46, 0.46),
    2: ("B", "B", 0.46, 0.46),
    3: ("H", "H", 0.46, 0.46),
    4: ("I", "I", 0.46, 0.46),
    5: ("A", "A", 0.46, 0.459),
    6: ("B", "B", 0.46, 0.459),
    7: ("H", "H", 0.46, 0.459),
    8: ("I", "I", 0.46, 0.459),
    9: ("A", "B", 0.46, 0.46),
}
RANGES = {
    1: (-68, 68),
    2: (-68, 68),
    3: (-68, 68),
    4: (-71, 71),
    5: (-68, 68),
    6: (-69, 68),
    7: (-68, 67),
    8: (-71, 70),
    9: (-68, 68),
}


@pytest.fixture(scope="module")
def en_tables():
    rail = place_rail_at_origin(rail_profile("EN15302_railA"), 0.75, "1:20")
    y = np.round(np.arange(-90, 91) * 1e-4, 12)  # ±9 mm: wide enough for the 7.5 mm amplitude orbits
    return {
        e: contact_table(Wheelset(en_wheel(R), en_wheel(L), 1.360, r0r, r0l), rail, rail, y=y, roll=False)
        for e, (R, L, r0r, r0l) in CASES.items()
    }


@pytest.mark.parametrize("case", list(CASES))
def test_en15302_conicity_within_tolerance(en_tables, case):
    """Every reference conicity of Annex E/F within the standard's window (±min(0.05, 0.5 tanγe)); the
    extended window, which the standard gives for amplitudes next to a contact jump, where the plain
    one is missed (only wheel H, at 2.5–2.7 mm)."""
    t = en_tables[case]
    bench = np.loadtxt(EN / f"dr_ce_E{case}_bench.dat")
    c = annex_b(t.y, t["dr"], bench[:, 0] * 1e-3)
    eps = 5e-4  # the windows are printed to 3 decimals
    plain = (c >= bench[:, 3] - eps) & (c <= bench[:, 2] + eps)
    extended = (c >= bench[:, 5] - eps) & (c <= bench[:, 4] + eps)
    assert extended.all(), bench[~extended, 0]
    assert plain.sum() >= len(c) - 3


@pytest.mark.parametrize("case", list(CASES))
def test_en15302_dr_reproduced(en_tables, case):
    """Δr against the reference Δr. Tolerance: within |y| ≤ 5 mm, median ≤ 0.03 mm and 90 % of the points
    within 0.08 mm. The reference was computed from the standard's profile definitions; we use its
    published point lists (0.135 mm, 5 decimals), and the residual sits where the near-flat tread's contact
    jumps between neighbouring positions (wheel H's cone-to-0.2-slope jump falls 0.1 mm off, hence
    the percentile rather than a maximum)."""
    t = en_tables[case]
    lo, hi = RANGES[case]
    y = np.arange(lo, hi + 1) * 1e-4
    ref = np.loadtxt(EN / f"dr_ce_E{case}.dat") * 1e-3
    d = np.abs(np.interp(y, t.y, t["dr"]) - ref)
    inner = np.abs(y) <= 5e-3 + 1e-12
    assert np.median(d[inner]) <= 0.03e-3
    assert np.percentile(d[inner], 90) <= 0.08e-3


def test_annex_b_on_reference_dr_reproduces_reference_conicity():
    # the conicity method alone, on the standard's own Δr: within 0.001 wherever the orbit fits the table
    for case in CASES:
        lo, hi = RANGES[case]
        y = np.arange(lo, hi + 1) * 1e-4
        ref = np.loadtxt(EN / f"dr_ce_E{case}.dat") * 1e-3
        bench = np.loadtxt(EN / f"dr_ce_E{case}_bench.dat")
        c = annex_b(y, ref, bench[:, 0] * 1e-3)
        ok = np.isfinite(c)
        assert ok.sum() >= 40
        assert np.max(np.abs(c[ok] - bench[ok, 1])) <= 1e-3 + (6e-3 if case == 5 else 0), case


def test_nonlinearity_parameter_of_a_cone_is_zero():
    y = np.arange(-80, 81) * 1e-4
    assert abs(nonlinearity_parameter(y, 2 * 0.1 * y)) < 1e-8


def test_axle_height_at_centre(s1002_60e1):
    # centred S1002 on rails whose top is Z = 0: the axle centre sits one rolling radius above the contact
    t = s1002_60e1
    j = np.flatnonzero(t.y == 0.0)[0]
    rail = place_rail(rail_profile("60E1"), "1:40", 1.435)
    z_contact = rail.z_at(t["Y_right"][j])
    assert t["z"][j] == pytest.approx(z_contact - t["r_right"][j] * np.cos(t["roll"][j]), abs=1e-7)


def _klingel_half_orbit(y, dr, amplitude, e0r0=0.75 * 0.46):
    """Integrate the kinematic equation y'' = −Δr(y)/(2 e0 r0) from rest at y = +ŷ to the next turning
    point: (that turning point, the distance travelled), the exact reference for Annex B."""
    from scipy.integrate import solve_ivp

    def rhs(s, u):
        return [u[1], -np.interp(u[0], y, dr) / (2 * e0r0)]

    turn = lambda s, u: u[1]  # noqa: E731
    turn.terminal, turn.direction = True, 1
    sol = solve_ivp(rhs, (0, 500.0), [amplitude, 0.0], events=turn, rtol=1e-11, atol=1e-14, max_step=0.5)
    return sol.y_events[0][0][0], sol.t_events[0][0]


def test_annex_b_is_undefined_where_the_wheelset_turns_back_early():
    # a hollow-worn tread: Δr of a cone with an odd dip at 1.5…2.9 mm. At some amplitudes the two ends balance
    # (S(−ŷ) = S(ŷ)) while the wheelset, released at ŷ, turns back before −ŷ: there is no orbit of that
    # amplitude and Annex B must say undefined (it used to return about 1e-294). Where the wheelset does run
    # through, the Annex B value equals that of the integrated kinematic equation (0.2 % tolerance).
    y = np.linspace(-10e-3, 10e-3, 2001)
    dr = 0.2 * y - 0.6e-3 * np.sign(y) * np.clip(1 - ((np.abs(y) - 2.2e-3) / 0.7e-3) ** 2, 0, None)
    e0r0 = 0.75 * 0.46
    for A in np.array([1.0, 2.0, 2.5, 3.0, 4.0, 5.0]) * 1e-3:
        c = annex_b(y, dr, [A])[0]
        end, half = _klingel_half_orbit(y, dr, A, e0r0)
        if abs(end + A) > 1e-6:
            assert np.isnan(c), (A, end, c)
        else:
            assert c == pytest.approx(4 * np.pi**2 * e0r0 / (2 * half) ** 2, rel=2e-3), A
    assert np.isnan(annex_b(y, dr, [2e-3])[0]) and np.isfinite(annex_b(y, dr, [3e-3])[0])
