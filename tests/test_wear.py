"""Long-term wheel wear: Archard with Jendel's map on the exact theory's (tabulated) or FASTSIM's slip field, the
profile update, the mileage loop."""

import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml

from wpfts.assess.usfd import STEEL_DENSITY
from wpfts.config import load as load_config
from wpfts.errors import InputError
from wpfts.geometry.conicity import nominal_conicity
from wpfts.geometry.layout import track_geometry, track_params
from wpfts.profiles import wheel_profile
from wpfts.profiles.dimensions import hollow_depth
from wpfts.profiles.profile import Profile
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.run import prepare_track_run
from wpfts.wear import archard as A
from wpfts.wear.evolution import WearSettings, crossing_km, reprofiling, smoothed_rate, wear_evolution, wear_rows
from wpfts.wear.update import arc_length, lowess, moving_average, smooth_wear, worn_profile

H = 2.75e9


def _patch(N=50e3, xi=0.05, eta=0.0, phi=0.0, a=6e-3, b=4e-3, V=50.0, sigma=0.05, ds=1.0, r=0.46, sign=1.0):
    row = np.zeros(A.NPW)
    row[
        [
            A.PW_WHEEL,
            A.PW_A,
            A.PW_B,
            A.PW_N,
            A.PW_XI,
            A.PW_ETA,
            A.PW_PHI,
            A.PW_SIGN,
            A.PW_SIGMA,
            A.PW_DS,
            A.PW_V,
            A.PW_MU,
            A.PW_R,
        ]
    ] = (0, a, b, N, xi, eta, phi, sign, sigma, ds, V, 0.3, r)
    return row[None, :]


def _wear(rows, law, n=2000, dsig=1e-4):
    out, vol = np.zeros((1, n)), np.zeros(1)
    mat, wmap = law.arrays()
    A.wear_kernel(rows, mat, wmap, law.tables(), 0.0, dsig, out, vol)
    return out[0], vol[0]


def test_jendel_map_regions():
    """k1 above 0.8 H whatever the velocity; below it k2 < 0.2 m/s ≤ k3 < 0.7 m/s ≤ k4."""
    law = A.WearLaw(k=(1.0, 2.0, 3.0, 4.0))
    _, wmap = law.arrays()
    assert A.jendel_k(0.81 * H, 0.01, wmap) == 1.0
    assert [A.jendel_k(1e9, v, wmap) for v in (0.0, 0.19, 0.2, 0.69, 0.7, 5.0)] == [2.0, 2.0, 3.0, 3.0, 4.0, 4.0]


def test_jendel_seizure_band_is_a_linear_transition():
    """With a transition band of 0.2 H around 0.8 H the coefficient is k2 up to 0.7 H, k1 from 0.9 H on, and
    between them the linear mix (at 0.8 H half of each, at 0.75 H a quarter of k1); it is continuous at both
    ends. Band 0 is Jendel's sharp boundary (k2 at exactly 0.8 H, k1 above)."""
    law = A.WearLaw(k=(65.0, 1.0, 3.0, 4.0), seizure_band_H=0.2)
    _, wmap = law.arrays()
    k = [A.jendel_k(f * H, 0.01, wmap) for f in (0.69, 0.7, 0.75, 0.8, 0.9, 0.91)]
    assert k == pytest.approx([1.0, 1.0, 17.0, 33.0, 65.0, 65.0], rel=1e-12)
    eps = 1e-9 * H
    for edge in (0.7 * H, 0.9 * H):
        assert A.jendel_k(edge + eps, 0.01, wmap) == pytest.approx(A.jendel_k(edge - eps, 0.01, wmap), rel=1e-6)
    _, sharp = A.WearLaw(k=(65.0, 1.0, 3.0, 4.0)).arrays()
    assert [A.jendel_k(f * H, 0.01, sharp) for f in (0.8, 0.8 + 1e-12)] == [1.0, 65.0]
    with pytest.raises(InputError, match="seizure_band_H"):
        A.WearLaw(seizure_band_H=1.7)


@pytest.mark.parametrize("slip", A.SLIPS)
def test_archard_full_sliding_by_hand(slip):
    """A patch in full sliding (ξ = 5 %, far above the ~0.3 % of saturation) with one wear coefficient: the
    volume removed per metre rolled is Archard's k N ξ / H (sliding distance ξ per metre, normal force N), by
    hand 1e-3 · 50 kN · 0.05 / 2.75 GPa = 9.09e-10 m³; within 1 %, on either slip field."""
    law = A.WearLaw(k=(1e-3,) * 4, hardness=H, slip=slip)
    _, vol = _wear(_patch(), law)
    assert vol == pytest.approx(1e-3 * 50e3 * 0.05 / H, rel=0.01)


@pytest.mark.parametrize("slip", A.SLIPS)
def test_worn_area_times_circumference_is_the_worn_mass(slip):
    """The depth spread on the profile, integrated across it and around the circumference 2πr, times the
    density, is the mass the cells removed (Jendel's map, partial slip with spin): within 1 %."""
    law = A.WearLaw(slip=slip)
    rows = np.vstack(
        [
            _patch(xi=x, eta=e, phi=p, ds=d)
            for x, e, p, d in ((1e-3, 5e-4, 0.1, 0.5), (3e-3, -1e-3, -0.3, 0.25), (2e-2, 0.0, 0.05, 0.25))
        ]
    )
    depth, vol = _wear(rows, law)
    mass_cells = vol * STEEL_DENSITY
    mass_profile = depth.sum() * 1e-4 * 2 * np.pi * 0.46 * STEEL_DENSITY
    assert mass_cells > 0
    assert mass_profile == pytest.approx(mass_cells, rel=0.01)


def test_wear_converges_with_the_fastsim_grid():
    """The cell slips are scaled to the patch's exact frictional work, so the worn volume does not depend on
    the grid: 10 × 10 against 60 × 40 within 3 % in partial slip with spin (unscaled: a factor 2)."""
    rows = _patch(xi=1.5e-3, eta=-8e-4, phi=0.15, V=55.0)
    v = [_wear(rows, A.WearLaw(nx=nx, ny=ny, slip="fastsim"))[1] for nx, ny in ((10, 10), (60, 40))]
    assert v[0] == pytest.approx(v[1], rel=0.03)


@pytest.mark.parametrize("slip", A.SLIPS)
def test_left_wheel_strip_goes_the_other_way(slip):
    """Spin makes the wear asymmetric across the patch; the left wheel's patch lies mirrored on its profile."""
    right, _ = _wear(_patch(xi=1e-3, phi=0.4, sign=1.0), A.WearLaw(slip=slip))
    left, _ = _wear(_patch(xi=1e-3, phi=0.4, sign=-1.0), A.WearLaw(slip=slip))
    c = int(round(0.05 / 1e-4))
    assert not np.allclose(right, left, atol=1e-3 * right.max())
    assert np.allclose(right[c - 60 : c + 61], left[c - 60 : c + 61][::-1], rtol=1e-9, atol=1e-18)


def test_smoothing_keeps_the_worn_area():
    """Moving average and LOWESS keep the worn area within 1 % on their own (the final scaling is then ~1)."""
    sig = np.arange(0, 0.14, 1e-4)
    rng = np.random.default_rng(1)
    d = np.exp(-0.5 * ((sig - 0.07) / 0.004) ** 2) * (1 + 0.3 * rng.standard_normal(sig.size)).clip(0)
    raw = lowess(moving_average(d, 11), 31)
    assert raw.sum() == pytest.approx(d.sum(), rel=0.01)
    out, factor = smooth_wear(d, 1e-4, 1.0, 3.0)
    assert factor == pytest.approx(1.0, abs=0.01) and out.sum() == pytest.approx(d.sum(), rel=1e-12)
    assert np.abs(np.diff(out)).max() < 0.2 * np.abs(np.diff(d)).max()


def test_hollow_wear_raises_the_conicity():
    """A profile worn hollow (0.6 mm deep band on the tread around the taping line) has a higher EN 15302
    equivalent conicity on 60E2 1:40 than the new S1002."""
    new = wheel_profile("S1002", 1e-4)
    sig = arc_length(new)
    s0 = float(np.interp(0.0, new.y, sig))
    grid = np.arange(0, sig[-1], 1e-4)
    worn = worn_profile(new, grid, 0.6e-3 * np.exp(-0.5 * ((grid - s0) / 0.008) ** 2), "hollow", "test")
    y = np.round(np.arange(-300, 301) * 5e-5, 12)
    c = [nominal_conicity(t.y, t["dr"]) for t in (track_geometry(p, "60E2").table(y=y) for p in (new, worn))]
    assert c[1] > c[0] + 0.01
    assert float(np.max(new.z_at(worn.y) - worn.z)) == pytest.approx(0.6e-3, rel=0.02)
    # the new tread falls monotonically to the field side: no hollow; the worn one has a groove at y ≈ 0,
    # less deep than the wear because the tread's cone lowers its field-side rim
    assert hollow_depth(new) == (0.0, pytest.approx(hollow_depth(new)[1]))
    h, y_h = hollow_depth(worn)
    assert 0.1e-3 < h < 0.6e-3 and abs(y_h) < 8e-3


def test_flank_wear_only_removes_material():
    """Wear concentrated on the steep flange face (0.1 mm a step in a band of 0.7 mm SD at the face's steepest
    point, 40 steps, the worn profile of each step worn again) of the steepest-flanged RSFT corner: the surface
    never rises and never folds back. A cubic spline through the moved points, which crowd together in y where
    the flank is steep, raised it by 0.5 mm (added material) and folded it back after 8 steps. The first
    step, while the band is resolved by the profile's points, keeps the worn area."""
    from wpfts.profiles import rsft, s1002

    new = rsft(s1002(), 1.05, 0.98, step=1e-4)
    p, rise = new, 0.0
    for k in range(40):
        sig = arc_length(p)
        face = np.flatnonzero((p.y > -0.045) & (p.y < -0.030))
        j = face[np.argmax(np.abs(p.spline(p.y[face], 1)))]
        depth = 1e-4 * np.exp(-0.5 * ((sig - sig[j]) / 0.7e-3) ** 2)
        q = worn_profile(p, sig, depth, "flank", "test")
        lost = p.z_at(q.y) - q.z
        rise = max(rise, float(-lost.min()))
        if k == 0:  # the points lie 0.34 mm apart along the arc there (slope 3.2): the band is resolved
            assert np.trapezoid(lost, q.y) == pytest.approx(np.trapezoid(depth, sig), rel=0.01)
        p = q
    assert rise < 1e-6  # m: interpolation error only (measured 0.2 µm)
    assert np.all(new.z_at(p.y) - p.z > -1e-6)


def test_wear_of_a_ridge_is_its_exact_offset():
    """A ridge z = h − |y| (a right-angled wedge of material) worn 1 mm deep everywhere: the offsets of its two
    flanks cross, and the worn surface is the wedge lowered by 1 mm · √2 exactly, the loop above the crossing
    removed (the update refused this profile before: it "turned back")."""
    y = np.round(np.arange(-100, 101) * 1e-4, 12)
    ridge = Profile(y, 0.02 - np.abs(y), "ridge", "test")
    worn = worn_profile(ridge, arc_length(ridge), np.full(y.size, 1e-3), "worn", "test")
    inner = np.abs(worn.y) < 8e-3  # away from the ends, whose points move along one flank's normal only
    assert worn.z[inner] == pytest.approx(0.02 - np.abs(worn.y[inner]) - 1e-3 * np.sqrt(2), abs=1e-11)


def test_hollow_depth_of_a_groove_by_hand():
    """A flat tread behind a flange, with a groove of depth d (Gaussian) and a false flange of height f on its
    field side: the hollow depth is d below the lower rim, the flat tread (f = 0) or the false flange's top."""
    y = np.arange(-0.040, 0.060, 1e-4)
    flange = 0.028 * np.exp(-0.5 * ((y + 0.030) / 0.004) ** 2)
    groove = -0.8e-3 * np.exp(-0.5 * ((y - 0.010) / 0.005) ** 2)
    for f in (0.0, 0.5e-3):
        z = flange + groove + f * np.exp(-0.5 * ((y - 0.030) / 0.003) ** 2)
        h, y_h = hollow_depth(Profile(y, z, "groove", "test"))
        assert h == pytest.approx(0.8e-3 + f, rel=2e-3) and y_h == pytest.approx(0.010, abs=2e-4)


def test_settings_reject_bad_input():
    for kw, word in (
        ({"threshold_mm": 0.0}, "threshold_mm"),
        ({"threshold_mm": -1}, "threshold_mm"),
        ({"total_km": 0.0}, "total_km"),
        ({"wheels": "front"}, "wheels"),
        ({"save_km": (2e5,)}, "save_km"),
    ):
        with pytest.raises(InputError, match=word):
            WearSettings(**kw)
    with pytest.raises(InputError, match="wear.law"):
        A.WearLaw(law="magic")
    with pytest.raises(InputError, match="wear.slip"):
        A.WearLaw(slip="cartoon")
    with pytest.raises(InputError, match="contact.nu"):
        A.WearLaw(nu=0.3).tables()


def test_each_state_records_the_conicity_function():
    """The loop's measure of a state (wpfts.wear.run.conicity_function): EN 15302 Annex B at 1–6 mm in 0.5 mm
    steps, the nominal value at 3 mm the same bits as nominal_conicity, its largest value over 2–4 mm and the
    nonlinearity parameter; on a Δr table with a step between 3 and 3.5 mm (a hollow tread's contact jump) the
    nominal value stays low while the largest over 2–4 mm sees the jump."""
    from wpfts.geometry.conicity import annex_b, nominal_conicity, nonlinearity_parameter
    from wpfts.wear.run import CONICITY_AMPLITUDES_MM, conicity_function

    y = np.linspace(-15e-3, 15e-3, 601)
    for dr in (0.1 * 2 * y, np.where(np.abs(y) < 3.2e-3, 0.04 * 2 * y, 2 * y * 0.04 + np.sign(y) * 0.8e-3)):
        f = conicity_function(y, dr)
        assert f["conicity_3mm"] == nominal_conicity(y, dr)
        assert f["conicity_np_per_m"] == pytest.approx(nonlinearity_parameter(y, dr), rel=1e-12, abs=1e-12)
        band = annex_b(y, dr, [2e-3, 2.5e-3, 3e-3, 3.5e-3, 4e-3])
        assert f["conicity_max_2_4mm"] == np.nanmax(band) >= f["conicity_3mm"]
        assert {f"conicity_{a:g}mm" for a in CONICITY_AMPLITUDES_MM if a != 3.0} <= set(f)
    conical = conicity_function(y, 0.1 * 2 * y)
    assert conical["conicity_3mm"] == pytest.approx(0.1, rel=1e-6) and abs(conical["conicity_np_per_m"]) < 1e-6
    assert f["conicity_max_2_4mm"] > 2 * f["conicity_3mm"]  # the stepped table: the jump, seen by the band only


def test_each_state_records_its_contact_jumps():
    """wpfts.geometry.contact.contact_jumps and the loop's record of them: on a table whose contact point steps
    by 5 mm between two displacements, the jump is found there on each wheel (the left one mirrored), with its
    size, and nothing where the contact line is smooth. On S1002/60E2 (1:40, with roll) both wheels jump at the
    same |y|, and Δr steps there (the rolling radius changes with the contact point)."""
    from wpfts.geometry.contact import contact_jumps
    from wpfts.wear.run import contact_jump_record

    class Table(dict):
        y = property(lambda self: self["y"])

    y = np.round(np.arange(-300, 301) * 0.05e-3, 12)
    s = -10 * y - 5e-3 * (y > 2.5e-3)  # 0.5 mm per step, then 5.5 mm between 2.50 and 2.55 mm
    t = Table(y=y, s_right=s, s_left=s[::-1], dr=0.2 * y)
    assert contact_jumps(t) == [(pytest.approx(2.525), pytest.approx(5.5)), (pytest.approx(2.525), pytest.approx(5.5))]
    rec = contact_jump_record(t)
    assert rec["contact_jumps_n"] == 2 and rec["contact_jump_y_mm"] == pytest.approx(2.525)
    assert rec["dr_3mm_mm"] == pytest.approx(0.6)
    smooth = contact_jump_record(Table(y=y, s_right=-10 * y, s_left=10 * y, dr=0.2 * y))
    assert smooth["contact_jumps_n"] == 0 and np.isnan(smooth["contact_jump_y_mm"])

    table = track_geometry(wheel_profile("S1002"), "60E2").table(y=y, roll=True)
    jumps = contact_jumps(table)
    assert len(jumps) == 2 and jumps[0][0] == pytest.approx(jumps[1][0], abs=1e-9)
    i = int(np.searchsorted(y * 1e3, jumps[0][0]))
    assert abs(table["dr"][i] - table["dr"][i - 1]) > 5 * abs(table["dr"][i - 1] - table["dr"][i - 2])


def test_reprofiling_mileage():
    rows = [
        {"km": 0, "Sh_mm": 28.0, "Sd_mm": 32.5, "qR_mm": 10.0, "conicity_3mm": 0.1},
        {"km": 1000, "Sh_mm": 30.0, "Sd_mm": 32.0, "qR_mm": 9.0, "conicity_3mm": 0.2},
        {"km": 2000, "Sh_mm": 38.0, "Sd_mm": 31.0, "qR_mm": 8.0, "conicity_3mm": 0.3},
    ]
    lim = {"Sh_mm": [27.5, 36.0], "Sd_mm": [22.0, 33.0], "qR_mm": [6.5, None]}
    assert reprofiling(rows, lim, None) == {"reprofiling_km": 1750.0, "reprofiling_reason": "Sh limit 27.5…36.0 mm"}
    assert reprofiling(rows, lim, 0.25)["reprofiling_km"] == pytest.approx(1500.0)
    assert reprofiling(rows[:2], lim, None)["reprofiling_km"] is None
    assert crossing_km([0, 10], [40.0, 41.0], None, 36.0) == 0.0  # worn past a limit before the first step
    # an undefined conicity (EN 15302 gives none on a falling Δr) is outside a conicity limit, at its state
    hollow = [dict(r) for r in rows[:2]] + [{**rows[1], "km": 1200, "conicity_3mm": np.nan}]
    assert reprofiling(hollow, lim, None)["reprofiling_km"] is None
    assert reprofiling(hollow, lim, 0.25) == {
        "reprofiling_km": 1200,
        "reprofiling_reason": "equivalent conicity at 3 mm undefined (EN 15302: Δr falls at small amplitudes)",
    }
    # the limit on the largest conicity over 2–4 mm (wear.conicity_measure max_2_4mm) instead of the nominal
    wide = [{**r, "conicity_max_2_4mm": c} for r, c in zip(rows, (0.1, 0.3, 0.35))]
    assert reprofiling(wide, {}, 0.25)["reprofiling_km"] == pytest.approx(1500.0)
    assert reprofiling(wide, {}, 0.25, conicity_measure="conicity_max_2_4mm") == {
        "reprofiling_km": pytest.approx(750.0),
        "reprofiling_reason": "equivalent conicity limit 0.25 (over 2–4 mm)",
    }
    # hollow depth and EN 14363 running instability (ΣY RMS over its limit, linear between states)
    for r, h, s in zip(rows, (0.0, 1.0, 3.0), (5.0, 10.0, 30.0)):
        r.update(hollow_mm=h, sumY_rms_kN=s, sumY_rms_limit_kN=20.0)
    assert reprofiling(rows, {}, None, 2.0)["reprofiling_km"] == pytest.approx(1500.0)
    assert reprofiling(rows, {}, None) == {
        "reprofiling_km": pytest.approx(1500.0),
        "reprofiling_reason": "EN 14363 running instability: ΣY RMS above (10 kN + 2Q0/3)/2",
    }


@pytest.fixture(scope="module")
def short_track(repo):
    cfg = load_config(repo / "config" / "test.yaml")
    tc = cfg["track"]
    layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], layout.length, cfg["seeds"]["irregularities"])

    def simulate(profile, state):
        return prepare_track_run(profile, track_params(cfg), tc, irr, cfg["contact"], cfg["vehicle"]).run()

    return cfg, simulate


@pytest.fixture(scope="module")
def per_state_track(repo, short_track):
    """The test track's runs with ``wear.realisations: per_state``: state k on its own realisation."""
    from wpfts.wear.realisations import configured_realisations

    cfg, _ = short_track
    tc = cfg["track"]
    layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], layout.length, cfg["seeds"]["irregularities"])
    states = configured_realisations("per_state", irr, tc["irregularities"], cfg["seeds"]["irregularities"])

    def simulate(profile, state):
        irr_k = states.of_state(state)
        return prepare_track_run(profile, track_params(cfg), tc, irr_k, cfg["contact"], cfg["vehicle"]).run()

    return simulate


def _measure(profile, run):
    return {"Sh_mm": 0.0}


def test_wear_rows_for_the_objective_table(tmp_path):
    """The worn quantities a weight case can name: the final depth and the reprofiling mileage; a profile
    that crosses no limit gets the mileage reached (flagged, a lower bound); a loop that ended early none."""
    from wpfts.assess.table import objective_table

    base = {"km": [0.0, 30000.0, 60000.0], "max_depth_mm": [0.0, 0.5, 1.2], "reason": ""}
    summaries = {
        "baseline": {**base, "status": "ok", "reprofiling_km": 45000.0},
        "s0": {**base, "status": "ok", "reprofiling_km": None},
        "s1": {**base, "status": "run derailed", "reason": "at 30000 km: flange climb", "reprofiling_km": None},
        "s2": {
            **base,
            "status": "reprofiled",
            "reason": "at 60000 km: reprofiling at 52000 km",
            "reprofiling_km": 52e3,
        },
    }
    paths = []
    for pid, s in summaries.items():
        (tmp_path / pid).mkdir()
        paths.append(tmp_path / pid / "summary.json")
        paths[-1].write_text(json.dumps(s))
    rows = wear_rows(paths).set_index("pid")
    assert rows.loc["baseline", "reprofiling_km"] == 45000.0 and not rows.loc["baseline", "reprofiling_beyond"]
    assert rows.loc["s0", "reprofiling_km"] == 60000.0 and rows.loc["s0", "reprofiling_beyond"]
    assert rows.loc["s0", "wear_depth"] == 1.2 and np.isnan(rows.loc["s1", "wear_depth"])
    # a loop ended at its reprofiling (wear.stop_at_reprofiling): its mileage counts, it has no final depth
    assert rows.loc["s2", "reprofiling_km"] == 52e3 and np.isnan(rows.loc["s2", "wear_depth"])
    profiles = pd.DataFrame({"sid": [-1, 0, 1, 2], "alpha1": 1.0, "alpha2": 1.0, "en15313_ok": True})
    t = objective_table(profiles, {"wear": rows.reset_index()}).set_index("sid")
    assert t.loc[0, "status"] == "ok" and t.loc[1, "status"].startswith("wear loop run derailed: at 30000 km")
    assert np.isnan(t.loc[1, "reprofiling_km"]) and t.loc[-1, "wear_depth"] == 1.2
    assert t.loc[2, "status"] == "ok" and t.loc[2, "reprofiling_km"] == 52e3


def test_loop_converges_in_the_threshold(short_track):
    """Halving the update threshold changes the largest depth at the end by less than 10 % (here over
    6000 km on the test track: about 5 against 10 steps)."""
    cfg, simulate = short_track
    wheel = wheel_profile("S1002", 1e-4)
    out = []
    for thr in (0.1, 0.05):
        s = WearSettings(total_km=6000.0, threshold_mm=thr, save_km=(6000.0,))
        h = wear_evolution(wheel, simulate, _measure, s, r0=0.46, mu=0.3, log=lambda m: None)
        assert h.status == "ok" and h.rows[-1]["km"] == pytest.approx(6000.0)
        out.append((h.depth.max(), len(h.rows)))
    assert out[1][1] > out[0][1] >= 4
    assert out[1][0] == pytest.approx(out[0][0], rel=0.10)


def test_step_control_makes_the_loop_independent_of_the_threshold(short_track):
    """With the step's local error held to wear.step_tolerance_mm = 0.01 mm, halving the threshold changes the
    largest depth at 6000 km on the test track by less than 2 % (measured 0.6 %; the paper's rule: 8 %, the
    test above), and both lie within 3 % of a loop held to 0.005 mm (measured 1.6 and 1.0 %). Every step taken
    keeps to the tolerance unless it was rejected MAX_REJECTIONS times; some are rejected."""
    from wpfts.wear.evolution import MAX_REJECTIONS

    cfg, simulate = short_track
    wheel = wheel_profile("S1002", 1e-4)

    def loop(thr, tol):
        s = WearSettings(total_km=6000.0, threshold_mm=thr, save_km=(6000.0,), step_tolerance_mm=tol)
        h = wear_evolution(wheel, simulate, _measure, s, r0=0.46, mu=0.3, log=lambda m: None)
        assert h.status == "ok" and h.rows[-1]["km"] == pytest.approx(6000.0)
        steps = [r for r in h.rows if "step_km" in r]
        assert all(r["step_error_mm"] <= tol or r["step_rejected"] == MAX_REJECTIONS for r in steps)
        return h.depth.max(), sum(r["step_rejected"] for r in steps)

    (d1, n1), (d2, n2), (ref, _) = loop(0.1, 0.01), loop(0.05, 0.01), loop(0.1, 0.005)
    assert n1 > 0 and n2 > 0
    assert d2 == pytest.approx(d1, rel=0.02)
    assert d1 == pytest.approx(ref, rel=0.03) and d2 == pytest.approx(ref, rel=0.03)


def test_implicit_step_solves_its_equation_on_a_self_relieving_band():
    """The implicit step's equation d = Δs · r(d) point by point (wpfts.wear.implicit.PointRoots) on a band whose
    rate falls with its own depth, r(d) = r0 exp(−d/δ) (a worn band relieving itself; δ a tenth of the explicit
    step's depth, where the explicit step over-wears the band 5.7 times): within six iterations its root (by
    bisection) to 1e-3 of the explicit step's depth; a point whose rate rises with its depth (the load a relieved
    neighbour sheds, here linearly) to its root as well; a point worn evenly keeps the explicit step exactly."""
    from wpfts.wear.implicit import PointRoots

    r0, dkm = np.array([1e-7, 2e-8, 5e-8]), 1000.0  # m/km: a band, a neighbour, a point worn evenly
    delta = 0.1 * r0[0] * dkm

    def rate(d):
        return np.array([r0[0] * np.exp(-d[0] / delta), r0[1] * (1 + 0.5 * d[1] / (dkm * r0[1])), r0[2]])

    roots, x = PointRoots(-dkm * r0), dkm * r0
    for _ in range(6):
        x = roots.next(x, x - dkm * rate(x))
    lo, hi = 0.0, dkm * r0[0]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mid - dkm * r0[0] * np.exp(-mid / delta) < 0 else (lo, mid)
    assert abs(x[0] - lo) < 1e-3 * dkm * r0[0]
    assert dkm * r0[0] / lo > 5  # the explicit step over-wears the band
    assert x[1] == pytest.approx(2.0 * dkm * r0[1], rel=1e-3)  # x = Δs r0 (1 + x / (2 Δs r0))
    assert x[2] == dkm * r0[2]


def test_implicit_step_control_gives_the_controlled_loops_depth_from_below(short_track):
    """The implicit step under the same local error control (wear.step_scheme: implicit, step_tolerance_mm
    0.005 mm) on the test track to 6000 km: thresholds 0.1 and 0.05 mm within 1.5 % in the largest depth
    (measured: the same 0.1685 mm, the tolerance decides every step), below the explicit controlled loop and
    within 8 % of it (0.1774 mm: 5.0 %; at 0.0025 mm 0.1746 against 0.1757 mm, 0.6 %: the two first-order
    schemes close in on one depth from either side). Every step's equation is solved to
    wear.implicit.tolerance_mm unless it was shortened MAX_REJECTIONS times."""
    from wpfts.wear.evolution import MAX_REJECTIONS

    cfg, simulate = short_track
    wheel = wheel_profile("S1002", 1e-4)

    def loop(thr, scheme):
        s = WearSettings(
            total_km=6000.0, threshold_mm=thr, save_km=(6000.0,), step_tolerance_mm=0.005, step_scheme=scheme
        )
        h = wear_evolution(wheel, simulate, _measure, s, r0=0.46, mu=0.3, log=lambda m: None)
        assert h.status == "ok" and h.rows[-1]["km"] == pytest.approx(6000.0)
        steps = [r for r in h.rows if "step_km" in r]
        if scheme == "implicit":
            assert all(
                r["step_residual_mm"] <= s.implicit_tolerance_mm or r["step_rejected"] == MAX_REJECTIONS for r in steps
            )
        return h.depth.max()

    d1, d2, explicit = loop(0.1, "implicit"), loop(0.05, "implicit"), loop(0.1, "explicit")
    assert d2 == pytest.approx(d1, rel=0.015)
    assert d1 < explicit and d2 < explicit
    assert d1 == pytest.approx(explicit, rel=0.08) and d2 == pytest.approx(explicit, rel=0.08)


def test_a_shortened_track_stands_for_the_whole_track():
    """wear.track_share (wpfts.wear.sections): the shortened paper's track's weights make up the whole track's
    length exactly (each tangent and circular part at 1/share, the transitions at 1); a weight of 2 on every
    sample doubles a run's wear and its distance and leaves its rate; and on the paper's track at a third
    (6.3 km of 15.1) the wear rate of S1002 new is the whole track's within 3 % in its largest value, 2 % in the
    worn area and 5 % in L1 across the profile (measured: +0.1 %, +0.8 %, 1.1 %; another irregularity seed on
    the whole track: +0.8 %, −0.5 %, 1.6 %)."""
    from wpfts.track.layout import design_layout
    from wpfts.wear.run import loop_vehicle
    from wpfts.wear.sections import short_track

    cfg = load_config()
    tc = cfg["track"]
    full = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"]).length
    short = short_track(tc, 1 / 3)
    lengths = np.diff(np.concatenate(([0.0], short.ends)))
    assert np.sum(lengths * short.weights) == pytest.approx(full, rel=1e-12)
    assert short.ends[-1] < 0.45 * full
    with pytest.raises(InputError, match="track_share"):
        short_track(tc, 1.5)

    layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], layout.length, cfg["seeds"]["irregularities"])
    veh = loop_vehicle(cfg["vehicle"], cfg["wear"])
    s = WearSettings()
    wheel = wheel_profile("S1002", 1e-4)

    def rate(track, weight):
        res = prepare_track_run(wheel, track_params(cfg), track, irr, cfg["contact"], veh, cfg["geometry"]).run()
        assert res.status == "ok"
        rw = A.run_wear(res.stored(), wheel, s.law, cfg["contact"]["mu"], 0.46, every=1, weight=weight)
        return rw, smoothed_rate(rw, s)[0]

    (rw1, whole), (rw2, twice) = rate(tc, None), rate(tc, lambda x: np.full(np.shape(x), 2.0))
    assert np.allclose(rw2.depth, 2 * rw1.depth, rtol=1e-12, atol=0) and rw2.distance == pytest.approx(2 * rw1.distance)
    assert np.allclose(twice, whole, rtol=1e-9, atol=1e-20)
    _, third = rate(short.track, short.weight)
    assert third.max() == pytest.approx(whole.max(), rel=0.03)
    assert third.sum() == pytest.approx(whole.sum(), rel=0.02)
    assert np.abs(third - whole).sum() < 0.05 * whole.sum()


def test_the_loop_runs_its_shortened_track(tmp_path, repo):
    """With wear.track_share the loop's first state is the shortened track's run, its samples weighed back:
    the rate on record is that of the same run and weights taken by hand, bit for bit (the test track at a
    half); the step the rate sets follows from it."""
    import types

    from wpfts.cli import configured_inputs
    from wpfts.wear.run import loop_vehicle, wear_of_config
    from wpfts.wear.sections import short_track

    cfg, wheel, irr, vehicle = configured_inputs(
        types.SimpleNamespace(config=repo / "config" / "test.yaml", wheel=None, rail=None)
    )
    wear = {**cfg["wear"], "track_share": 0.5, "total_km": 200.0, "save_km": [200.0]}
    wear_of_config(wheel, tmp_path, cfg, irregularities=irr, vehicle=vehicle, wear=wear, log=lambda m: None)
    first = pd.read_parquet(tmp_path / "evolution.parquet").iloc[0]
    short = short_track(cfg["track"], 0.5)
    veh = loop_vehicle(vehicle, wear)
    res = prepare_track_run(wheel, cfg["track_params"], short.track, irr, cfg["contact"], veh, cfg["geometry"]).run()
    s = WearSettings.from_config(wear, cfg["contact"])
    every = max(1, int(round(res.fs / s.sample_hz)))
    r0 = cfg["track_params"]["r0_mm"] * 1e-3
    rw = A.run_wear(res.stored(), wheel, s.law, cfg["contact"]["mu"], r0, every=every, weight=short.weight)
    assert first["max_rate_mm_per_10000km"] == smoothed_rate(rw, s)[0].max() * 1e7
    assert float(res.stored()["time/s"][-1]) < 0.8 * short_track(cfg["track"], 1.0).ends[-1]


def _rate_of_one_run(cfg, irr, profile, vehicle):
    """The loop's smoothed wear rate (mm per 10 000 km across the profile) of one run of ``profile``."""
    res = prepare_track_run(profile, track_params(cfg), cfg["track"], irr, cfg["contact"], vehicle).run()
    assert res.status == "ok"
    s = WearSettings()
    rw = A.run_wear(res.stored(), profile, s.law, 0.3, 0.46, every=int(round(res.fs / s.sample_hz)))
    return smoothed_rate(rw, s)[0] * 1e7


def test_wear_of_the_loops_runs_against_a_fine_step(short_track, repo):
    """The loop's runs take wear.dt_s = 1 ms and are recorded at wear.sample_hz (docs/model.md §18): one
    run's wear against 0.125 ms on the test track, on S1002 new (measured: largest rate 0.02 % apart, L1
    across the profile 0.04 %) and on a step-sensitive worn state of the Case I loops (the
    shape-stability recommendation at 150 000 km: largest rate −6.2 %, worn area −1.4 %, L1 3.8 %; at 0.5 ms
    −1.8 %, −1.6 %, 2.6 %); on the paper's 15 km track the same state gives −2.8 % in the largest rate
    (``bench/study_wear_step.py``). Recording only the samples the wear takes changes no bit of it."""
    from wpfts.config import load
    from wpfts.profiles import read_profile
    from wpfts.wear.run import loop_vehicle

    cfg, _ = short_track
    tc = cfg["track"]
    layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], layout.length, cfg["seeds"]["irregularities"])
    worn = read_profile(repo / "tests" / "data" / "worn_shape_stability_150000km.csv")
    loop_veh = loop_vehicle(cfg["vehicle"], load()["wear"])
    assert loop_veh["dt_s"] == 1e-3 and loop_veh["output_hz"] == 100.0
    tolerances = ((wheel_profile("S1002", 1e-4), 0.002, 0.002, 0.002), (worn, 0.1, 0.03, 0.06))
    for profile, tol_max, tol_area, tol_l1 in tolerances:
        fine = _rate_of_one_run(cfg, irr, profile, {**cfg["vehicle"], "dt_s": 1.25e-4})
        loop = _rate_of_one_run(cfg, irr, profile, loop_veh)
        assert loop.max() == pytest.approx(fine.max(), rel=tol_max)
        assert loop.sum() == pytest.approx(fine.sum(), rel=tol_area)
        assert np.abs(loop - fine).sum() < tol_l1 * np.abs(fine).sum()
    every_sample = _rate_of_one_run(cfg, irr, worn, {**loop_veh, "output_hz": 500.0})
    assert np.array_equal(every_sample, loop)


def test_the_loops_runs_take_their_own_step(repo):
    from wpfts.config import complete, load
    from wpfts.wear.run import loop_vehicle

    loop = loop_vehicle({"dt_s": 5e-4, "output_hz": 500.0, "speed_kmh": 200.0}, {"dt_s": 1e-3, "sample_hz": 100.0})
    assert loop == {"dt_s": 1e-3, "output_hz": 100.0, "speed_kmh": 200.0}
    assert loop_vehicle({"dt_s": 5e-4, "output_hz": 500.0}, {"dt_s": None, "sample_hz": 50.0})["dt_s"] == 5e-4
    with pytest.raises(InputError, match="wear.dt_s: missing"):  # a section by hand: every key, no default
        loop_vehicle({"dt_s": 5e-4, "output_hz": 500.0}, {"sample_hz": 50.0})
    assert load()["wear"]["dt_s"] == 1e-3
    cfg = load()
    cfg["wear"]["dt_s"] = 5e-3
    with pytest.raises(InputError, match="wear.dt_s"):
        complete(cfg)


def test_a_run_that_derails_is_run_again_at_a_finer_step():
    """The loop's run refines its step where the explicit step fails (derailed, diverged) and only there, down
    to the finest step, and takes the first step that runs halved once more; a run that still fails at the
    finest step is what the loop records."""
    from types import SimpleNamespace

    from wpfts.errors import StepTooLarge
    from wpfts.vehicle.step_guard import FINEST_STEP_S, run_refined

    def prepare(stable_below):  # a stand-in whose runs fail above a step
        def make(dt):
            status = "ok" if dt <= stable_below else "derailed"
            return SimpleNamespace(run=lambda **kw: SimpleNamespace(status=status, reason=f"at {dt}", meta={}))

        return make

    said = []
    res, dt, why = run_refined(prepare(6e-4), 1e-3, log=said.append)  # fails at 1 ms, runs at 0.5: taken at 0.25
    assert (res.status, dt, why, len(said)) == ("ok", 2.5e-4, None, 2)
    res, dt, why = run_refined(prepare(1.0), 1e-3, log=said.append)
    assert (res.status, dt, why, len(said)) == ("ok", 1e-3, None, 2)  # a stable run is not repeated
    res, dt, why = run_refined(prepare(2e-4), 1e-3, log=said.append)  # runs first at 0.125 ms, the finest
    assert (res.status, dt, why, len(said)) == ("ok", FINEST_STEP_S, None, 5)
    res, dt, why = run_refined(prepare(0.0), 1e-3, log=said.append)
    assert (res.status, dt, len(said)) == ("derailed", FINEST_STEP_S, 8) and why.startswith("derailed")
    # a run that ends ok but is suspect (its ΣY RMS above the limit, in the loop) is confirmed the same way
    ok_runs = prepare(1.0)
    res, dt, why = run_refined(
        ok_runs, 1e-3, log=said.append, suspect=lambda r: "high" if r.reason == "at 0.001" else None
    )
    assert (res.status, dt, why, len(said)) == ("ok", 2.5e-4, None, 10)
    # ... and one that stays suspect down to the finest step is taken there with its reason (a confirmed crossing)
    res, dt, why = run_refined(ok_runs, 1e-3, log=said.append, suspect=lambda r: "high")
    assert (res.status, dt, why) == ("ok", FINEST_STEP_S, "high")

    # a step the run's own check refuses as too large for its creep forces is refined the same way; refused
    # at the finest step too, the refusal is the loop's error
    def refused_above(limit):
        def make(dt):
            if dt > limit:
                raise StepTooLarge(f"wear.dt_s = {dt:g} s is too large")
            return SimpleNamespace(run=lambda **kw: SimpleNamespace(status="ok", reason=f"at {dt}", meta={}))

        return make

    res, dt, why = run_refined(refused_above(6e-4), 1e-3, log=said.append)
    assert (res.status, dt, why) == ("ok", 2.5e-4, None) and "refused" in said[-2]
    with pytest.raises(StepTooLarge, match="too large"):
        run_refined(refused_above(1e-4), 1e-3, log=said.append)

    # the creep forces' λ·dt over the run above the step limit: again at the step that brings it to the limit,
    # taken as it is (the limit has its margin); a run of the loop reports it as its creep_step_p999
    def creep_rate(lam):  # runs whose creep forces damp at lam (1/s): λ·dt = lam·dt
        def make(dt):
            meta = {"creep_step_p999": lam * dt}
            return SimpleNamespace(run=lambda **kw: SimpleNamespace(status="ok", reason=f"at {dt}", meta=meta))

        return make

    res, dt, why = run_refined(creep_rate(1340.0), 1e-3, log=said.append)  # 1.34 at 1 ms: 0.67 at 0.5 ms
    assert (dt, why, res.meta["creep_step_p999"]) == (5e-4, None, 0.67) and "λ·dt is 1.34" in said[-1]
    res, dt, why = run_refined(creep_rate(2200.0), 1e-3, log=said.append)  # 2.2 at 1 ms: straight to 0.25 ms
    assert (dt, why) == (2.5e-4, None) and said[-1].endswith("again at 0.00025 s")
    res, dt, why = run_refined(creep_rate(5e4), 1e-3, log=said.append)  # beyond the finest step: taken there
    assert dt == FINEST_STEP_S and "λ·dt is 6.25" in why


def test_a_state_starts_at_the_step_its_predecessors_creep_forces_allow():
    """A flange-wearing loop's states need a finer step than the loop's base for their creep forces (docs/model.md
    §15, §18); each state starts at the halving of the base step the previous state's creep rate allows, and
    at the base step again once the rate allows it."""
    from wpfts.vehicle.step_guard import FINEST_STEP_S, first_step

    base = 1e-3
    assert first_step(base, None) == first_step(base, {}) == base
    assert first_step(base, {"run_dt_s": 5e-4, "creep_step_p999": 0.4}) == base  # 0.8 at the base step
    assert first_step(base, {"run_dt_s": 5e-4, "creep_step_p999": 0.67}) == 5e-4  # 1.34 at the base step
    assert first_step(base, {"run_dt_s": 1e-3, "creep_step_p999": 2.71}) == 2.5e-4
    assert first_step(base, {"run_dt_s": 2.5e-4, "creep_step_p999": 1.36}) == FINEST_STEP_S  # 5.4: beyond it
    assert first_step(base, {"run_dt_s": 1e-3, "creep_step_p999": float("nan")}) == base  # a row without it


def test_a_resumed_loop_knows_the_crossing_a_finer_step_confirmed():
    """The loop confirms the first running instability at a finer step and no later one; a loop resumed from
    its checkpoint finds that state in the rows (each records its run's step), so it does not confirm another."""
    from wpfts.wear.run import confirmed_states

    rows = [
        {"km": 0.0, "run_dt_s": 1e-3, "sumY_rms_kN": 30.0},  # above the limit but never refined: not confirmed
        {"km": 500.0, "run_dt_s": 2.5e-4, "sumY_rms_kN": 8.0},  # refined, below the limit
        {"km": 900.0, "run_dt_s": 1.25e-4, "sumY_rms_kN": 40.0},  # refined and still above: the confirmed one
        {"km": 1200.0, "CCI": 0.1},  # a row without a run step (a loop from before 2026-12-21)
    ]
    assert confirmed_states(rows, 1e-3, 23.2) == ["900 km"]
    assert confirmed_states(rows[:2], 1e-3, 23.2) == []


def test_loop_keeps_the_steps_done_when_a_run_fails(short_track):
    cfg, simulate = short_track
    calls = []

    class Failed:
        status, reason = "derailed", "test"

    def flaky(profile, state):
        calls.append(profile.name)
        return simulate(profile, state) if len(calls) < 3 else Failed()

    seen = []
    h = wear_evolution(
        wheel_profile("S1002", 1e-4),
        flaky,
        _measure,
        WearSettings(total_km=1e5, threshold_mm=0.1, save_km=(1e5,)),
        r0=0.46,
        mu=0.3,
        on_step=lambda hist: seen.append(len(hist.rows)),
        log=lambda m: None,
    )
    assert h.status == "run derailed" and len(h.rows) == 3 and seen == [1, 2]
    assert h.rows[-1]["run_status"] == "derailed" and 1e-4 < h.depth.max() <= 2e-4 + 1e-12  # two steps of 0.1 mm


def test_cli_wear(tmp_path, repo):
    out = tmp_path / "w"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "wpfts.cli",
            "wear",
            "--config",
            str(repo / "config" / "test.yaml"),
            "--km",
            "1500",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    doc = json.loads((out / "summary.json").read_text())
    for k in ("km", "max_depth_mm", "Sh_mm", "Sd_mm", "qR_mm", "conicity_3mm"):
        assert len(doc[k]) == doc["steps"] + 1
    assert doc["km"][-1] == pytest.approx(1500.0) and doc["reprofiling_km"] is None and doc["wall_time_s"] > 0
    assert (out / "worn.csv").exists() and (out / "worn.prw").exists() and (out / "evolution.parquet").exists()
    # run again to a longer mileage, it goes on from the checkpoint: the 1500 km already done are kept
    more = subprocess.run(
        [sys.executable, "-m", "wpfts.cli", "wear", "--config", str(repo / "config" / "test.yaml"), "--km", "2500"]
        + ["--out", str(out)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert more.returncode == 0, more.stderr
    assert f"going on from {out / 'checkpoint.npz'} at 1500 km (step {doc['steps']})" in more.stderr
    longer = json.loads((out / "summary.json").read_text())
    assert longer["km"][-1] == pytest.approx(2500.0) and longer["km"][: len(doc["km"])] == doc["km"]
    assert longer["max_depth_mm"][: len(doc["km"])] == doc["max_depth_mm"]
    bad = subprocess.run(
        [sys.executable, "-m", "wpfts.cli", "wear", "--threshold", "0", "--out", str(out)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert bad.returncode != 0 and "--threshold 0.0: must be > 0" in bad.stderr
    # a profile outside a limit when new, with wear.stop_at_reprofiling: the loop ends at 0 km, recorded
    cfg = yaml.safe_load((repo / "config" / "test.yaml").read_text())
    cfg["wear"].update(conicity_limit=0.01, stop_at_reprofiling=True)
    (tmp_path / "stop.yaml").write_text(yaml.safe_dump(cfg))
    stop = subprocess.run(
        [
            sys.executable,
            "-m",
            "wpfts.cli",
            "wear",
            "--config",
            str(tmp_path / "stop.yaml"),
            "--out",
            str(tmp_path / "s"),
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert stop.returncode == 0, stop.stderr
    doc = json.loads((tmp_path / "s" / "summary.json").read_text())
    assert doc["status"] == "reprofiled" and doc["steps"] == 0 and doc["reprofiling_km"] == 0.0
    assert "equivalent conicity limit 0.01" in doc["reason"] and doc["sumY_rms_kN"][0] > 0


def _same_rows(a, b):
    """Rows equal bit for bit but for the wall times (NaN equal to NaN)."""
    drop = ["wall_time_s"]
    pd.testing.assert_frame_equal(
        pd.DataFrame(a).drop(columns=drop, errors="ignore"),
        pd.DataFrame(b).drop(columns=drop, errors="ignore"),
        check_exact=True,
    )


@pytest.mark.parametrize(
    "step",
    [
        {},
        {"step_tolerance_mm": 0.004},
        {"step_scheme": "implicit", "step_tolerance_mm": 0.004},
        {"realisations": "per_state", "step_tolerance_mm": 0.004},
    ],
)
def test_a_stopped_loop_goes_on_from_its_checkpoint_bit_for_bit(short_track, per_state_track, tmp_path, step):
    """A loop killed after its first step, resumed from the checkpoint, then taken from 1500 km on to
    3000 km, ends exactly where one loop over 3000 km does: rows, depth, worn and saved profiles; with the
    paper's step rule, with the step error control, with the implicit step (whose proposals read the
    previous step's row) and with a realisation of the irregularities per state (each state's from its
    number, its trials' the next state's)."""
    from wpfts.wear.checkpoint import fingerprint, load_checkpoint, save_checkpoint

    cfg, simulate = short_track
    if step.get("realisations") == "per_state":
        simulate = per_state_track
    wheel = wheel_profile("S1002", 1e-4)
    full = WearSettings(total_km=3000.0, threshold_mm=0.03, save_km=(1500.0, 3000.0), **step)
    half = WearSettings(total_km=1500.0, threshold_mm=0.03, save_km=(1500.0,), **step)
    key = fingerprint(wheel, full, track=cfg["track"])
    assert key == fingerprint(wheel, half, track=cfg["track"])  # the mileage is not part of it
    path = tmp_path / "checkpoint.npz"
    quiet = {"r0": 0.46, "mu": 0.3, "log": lambda m: None}
    ref = wear_evolution(wheel, simulate, _measure, full, **quiet)

    class Killed(Exception):
        pass

    def kill_after_first(h):
        save_checkpoint(path, h, key, half)
        raise Killed

    with pytest.raises(Killed):
        wear_evolution(wheel, simulate, _measure, half, on_step=kill_after_first, **quiet)
    for settings in (half, full):
        resume, why = load_checkpoint(path, key, settings)
        assert resume is not None, why
        h = wear_evolution(
            wheel,
            simulate,
            _measure,
            settings,
            resume=resume,
            on_step=lambda h: save_checkpoint(path, h, key, settings),
            **quiet,
        )
        save_checkpoint(path, h, key, settings)
    assert h.status == "ok" and h.step == ref.step >= 3 and h.km == ref.km
    _same_rows(h.rows, ref.rows)
    assert np.array_equal(h.depth, ref.depth) and np.array_equal(h.final.z, ref.final.z)
    assert sorted(h.saved) == sorted(ref.saved) == [1500, 3000]
    assert all(np.array_equal(h.saved[k].z, ref.saved[k].z) for k in ref.saved)
    # what cannot go on: another wheel or configuration, other stops before the checkpoint, a shorter mileage
    other = WearSettings(total_km=3000.0, threshold_mm=0.03, save_km=(1000.0, 3000.0), **step)
    for k, s, said in (
        (fingerprint(wheel, full, track=None), full, "another wheel, configuration"),
        (key, other, "stopped its steps at [1500.0, 3000.0] km, this loop would at [1000.0, 3000.0] km"),
        (key, half, "beyond wear.total_km = 1500"),
    ):
        resume, why = load_checkpoint(path, k, s)
        assert resume is None and said in why
    path.write_text("not a checkpoint")
    assert (
        load_checkpoint(path, key, full)[0] is None
        and "not a readable checkpoint" in load_checkpoint(path, key, full)[1]
    )


# patches of the paper's run (S1002, 200 km/h): the medians of a, b, N and of the creepages, their 90th percentiles,
# larger creepages (curving), a flange-like narrow patch with spin and a long one
_RUN_PATCHES = (
    (5.53e-3, 5.33e-3, 54.5e3, 7.4e-5, 9.2e-5, 0.059),
    (5.53e-3, 5.33e-3, 54.5e3, 3.5e-4, 4.3e-4, 0.10),
    (5.53e-3, 5.33e-3, 54.5e3, 1e-3, 0.0, 0.0),
    (5.53e-3, 5.33e-3, 54.5e3, 2e-3, -1e-3, 0.1),
    (3.0e-3, 8.0e-3, 40e3, -5e-4, 1.5e-3, 1.2),
    (8.0e-3, 3.5e-3, 60e3, 6e-4, 3e-4, -0.3),
)


@pytest.mark.parametrize("patch", _RUN_PATCHES)
def test_slip_table_gives_the_exact_theorys_wear(patch):
    """The wear kernel's tabulated exact slip field against the exact theory solved for the patch itself (80²
    elements, no table): the Jendel volume per metre rolled within 10 % (measured 0.5–6.4 %) and the lateral
    centroid of the wear within 0.1 b, on patches the vehicle reaches (between the table's nodes)."""
    from wpfts.wear.slip_table import direct_wear

    a, b, N, xi, eta, phi = patch
    law = A.WearLaw()
    mat, wmap = law.arrays()
    rows = _patch(N=N, xi=xi, eta=eta, phi=phi, a=a, b=b, V=55.6)
    tables = law.tables()
    depth = np.zeros(tables[0].shape[4])
    strips, points = np.zeros(tables[0].shape[4:]), A._level_points(tables)
    vol = A._strip_depths_exact(rows[0], mat, wmap, tables, strips, depth, points)
    ref, ref_rows, y, _, _ = direct_wear(a, b, N, xi, eta, phi, 55.6, 0.3, law.G, wmap, law.hardness)
    yt = -b + (np.arange(depth.size) + 0.5) * 2 * b / depth.size
    print(f"{patch}: table {vol:.4g}, direct {ref:.4g}, ratio {vol / ref:.3f}")
    assert vol == pytest.approx(ref, rel=0.10)
    assert np.sum(depth * yt) / np.sum(depth) == pytest.approx(np.sum(ref_rows * y) / np.sum(ref_rows), abs=0.1 * b)


def test_slip_table_symmetries():
    """All creepages reversed: the same |s| field; (ξ, −η, −φ): the field mirrored across the patch."""
    from wpfts.wear.slip_table import SPEC, load_table, slip_strips

    values, log_mean, par = load_table()
    out = [np.zeros(values.shape[4:]) for _ in range(3)]
    levels = [
        slip_strips(1.3, *c, values, log_mean, par, o)
        for o, c in zip(out, ((0.05, 0.12, 0.3), (-0.05, -0.12, -0.3), (0.05, -0.12, -0.3)))
    ]
    assert levels[0] > 0 and levels[0] == levels[1] == levels[2]
    assert np.array_equal(out[0], out[1])
    assert np.array_equal(out[0], out[2][::-1])
    nl = SPEC["n_level"]
    assert out[0][:, :nl].sum() == pytest.approx(1.0, abs=1e-6)  # the work by level, and by pressure
    assert out[0][:, nl:].sum() == pytest.approx(1.0, abs=1e-6)
    assert np.allclose(out[0][:, :nl].sum(axis=1), out[0][:, nl:].sum(axis=1), atol=1e-6)
    assert not np.allclose(out[0], out[0][::-1])


def test_slip_table_file_is_checked(tmp_path):
    """A slip table of another definition, or no file, is refused with the command that rebuilds it."""
    from wpfts.files import write_versioned_npz
    from wpfts.wear import slip_table as S

    bad = tmp_path / "slip_table.npz"
    write_versioned_npz(bad, S.VERSION, {**S.SPEC, "grid": 12}, {"values": np.zeros(2), "log_mean": np.zeros(2)})
    for path, said in ((bad, "does not match the generator"), (tmp_path / "missing.npz", "cannot be read")):
        with pytest.raises(InputError, match=said) as e:
            S.load_table(path)
        assert "python -m wpfts.wear.slip_table" in str(e.value)


def test_the_wear_rate_on_record_adds_up_to_the_worn_area(short_track):
    """Each state's worn-area rate (mm² per 10 000 km) times its mileage step is the worn area the step adds,
    to rounding; the tread and flange rates split the largest rate at y = −26 mm (EN 13715 C1*), the larger of
    the two being it."""
    cfg, simulate = short_track
    wheel = wheel_profile("S1002", 1e-4)
    s = WearSettings(total_km=3000.0, threshold_mm=0.05, save_km=(3000.0,))
    h = wear_evolution(wheel, simulate, _measure, s, r0=0.46, mu=0.3, log=lambda m: None)
    rows = pd.DataFrame(h.rows)
    assert len(rows) >= 3
    for k in range(len(rows) - 1):
        r = rows.iloc[k]
        added = rows.worn_area_mm2.iloc[k + 1] - r.worn_area_mm2
        assert r.area_rate_mm2_per_10000km * r.step_km / 1e4 == pytest.approx(added, rel=1e-9)
        top = max(r.tread_rate_mm_per_10000km, r.flange_rate_mm_per_10000km)
        assert top == pytest.approx(r.max_rate_mm_per_10000km, rel=1e-12)
    assert (rows.tread_rate_mm_per_10000km > 0).all()  # S1002 on the test track wears its tread


def test_each_states_realisation_has_the_tracks_spectrum_exactly(repo):
    """wear.realisations: per_state: state 0 runs on the track's own irregularities, state k on its own draw of
    the same spectrum: the same samples, and in each component (alignment, gauge, vertical, cross-level) the
    same amplitude at every frequency of the DFT to rounding, so the same mean square (Parseval: the synthesis
    sums cosines of fixed amplitudes on the DFT grid with random phases), while their phases are independent
    (the mean cosine of the phase differences, over the band's frequencies, the components and three states,
    within 0.06 of 0: five standard deviations). A measured irregularity file is one realisation: refused,
    naming the keys."""
    from wpfts.wear.realisations import configured_realisations

    cfg = load_config(repo / "config" / "test.yaml")
    tc = cfg["track"]
    layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    seed = cfg["seeds"]["irregularities"]
    irr, _ = configured_irregularities(tc["irregularities"], layout.length, seed)
    states = configured_realisations("per_state", irr, tc["irregularities"], seed)
    assert (
        states.of_state(0) is irr
        and configured_realisations("fixed", irr, tc["irregularities"], seed).of_state(5) is irr
    )
    own = irr.components()
    cosines = []
    for k in (1, 2, 7):
        draw = states.of_state(k)
        np.testing.assert_array_equal(draw.s, irr.s)
        for name, x in draw.components().items():
            assert np.mean(x**2) == pytest.approx(np.mean(own[name] ** 2), rel=1e-9), (k, name)
            X, O = np.fft.rfft(x), np.fft.rfft(own[name])
            np.testing.assert_allclose(np.abs(X), np.abs(O), rtol=0, atol=1e-9 * np.abs(O).max())
            band = np.abs(O) > 1e-9 * np.abs(O).max()  # the 2-200 m waves: 297 on the 600 m test track
            assert band.sum() > 250, (k, name)
            cosines.append(np.cos(np.angle(X[band]) - np.angle(O[band])))
    assert abs(np.mean(np.concatenate(cosines))) < 0.06  # 3564 phase differences: 5 standard deviations
    assert not np.array_equal(states.of_state(1).y_left, states.of_state(2).y_left)
    np.testing.assert_array_equal(states.of_state(3).z_right, states.of_state(3).z_right)  # a state's draw is its own
    measured = {**tc["irregularities"], "file": "measured.csv"}
    with pytest.raises(InputError, match="wear.realisations = per_state: track.irregularities.file"):
        configured_realisations("per_state", irr, measured, seed)
    with pytest.raises(InputError, match="wear.realisations"):
        WearSettings(realisations="every_state")


def test_the_loop_runs_each_state_on_its_own_realisation(tmp_path, repo):
    """With wear.realisations: per_state the loop's first state is the fixed loop's bit for bit (the track's
    own irregularities), and its second state's rate is that of the first worn profile run by hand on
    realisation 1 (not the track's own: the fixed loop's second state)."""
    import types

    from wpfts.cli import configured_inputs
    from wpfts.profiles import read_profile
    from wpfts.wear.realisations import configured_realisations
    from wpfts.wear.run import loop_vehicle, wear_of_config

    cfg, wheel, irr, vehicle = configured_inputs(
        types.SimpleNamespace(config=repo / "config" / "test.yaml", wheel=None, rail=None)
    )
    evo = {}
    for choice in ("fixed", "per_state"):
        wear = {**cfg["wear"], "realisations": choice, "total_km": 400.0, "save_km": [200.0, 400.0]}
        out = tmp_path / choice
        wear_of_config(wheel, out, cfg, irregularities=irr, vehicle=vehicle, wear=wear, log=lambda m: None)
        evo[choice] = pd.read_parquet(out / "evolution.parquet")
    fixed, per = evo["fixed"], evo["per_state"]
    assert per.iloc[0]["max_rate_mm_per_10000km"] == fixed.iloc[0]["max_rate_mm_per_10000km"]
    assert per.iloc[1]["max_depth_mm"] == fixed.iloc[1]["max_depth_mm"]  # the first step: the same state's rate
    assert per.iloc[1]["max_rate_mm_per_10000km"] != fixed.iloc[1]["max_rate_mm_per_10000km"]
    worn = read_profile(tmp_path / "per_state" / "worn_200km.csv")
    states = configured_realisations("per_state", irr, cfg["track"]["irregularities"], cfg["seeds"]["irregularities"])
    veh = loop_vehicle(vehicle, wear)
    res = prepare_track_run(
        worn, cfg["track_params"], cfg["track"], states.of_state(1), cfg["contact"], veh, cfg["geometry"]
    ).run()
    s = WearSettings.from_config(wear, cfg["contact"])
    every = max(1, int(round(res.fs / s.sample_hz)))
    rw = A.run_wear(res.stored(), worn, s.law, cfg["contact"]["mu"], cfg["track_params"]["r0_mm"] * 1e-3, every=every)
    by_hand = smoothed_rate(rw, s)[0].max() * 1e7
    # the worn profile read back from its CSV (rounded): within 1e-6, while the fixed loop's is another run
    assert per.iloc[1]["max_rate_mm_per_10000km"] == pytest.approx(by_hand, rel=1e-6)
    assert abs(fixed.iloc[1]["max_rate_mm_per_10000km"] / by_hand - 1) > 1e-4


def test_each_segments_draw_wears_exactly_its_segment(per_state_track):
    """wear.realisations: per_segment: the states of each wear.max_step_km of mileage run on that segment's
    draw, and the steps end at the segments' ends, so that every draw wears exactly its segment's mileage. Where
    the threshold cuts a step short, the next state runs the same draw on the relieved profile (per_state gives
    it the next draw, and the cut draw less mileage); where it cuts none, the loop is per_state's, bit for bit.
    With wear.segment_km longer than the bound, the states within a segment share its draw."""
    wheel = wheel_profile("S1002", 1e-4)
    quiet = {"r0": 0.46, "mu": 0.3, "log": lambda m: None}
    common = {"total_km": 500.0, "max_step_km": 250.0, "save_km": (500.0,)}

    def loop(realisations, threshold_mm, segment_km=None):
        draws = []

        def simulate(profile, k):
            draws.append(k)
            return per_state_track(profile, k)

        s = WearSettings(**common, threshold_mm=threshold_mm, realisations=realisations, segment_km=segment_km)
        return wear_evolution(wheel, simulate, _measure, s, **quiet).rows, draws

    whole, _ = loop("per_state", 1.0)
    same, draws = loop("per_segment", 1.0)
    assert [r["km"] for r in same] == [0.0, 250.0, 500.0] and draws == [0, 1, 2]
    for a, b in zip(whole, same):
        assert {k: v for k, v in a.items() if k != "wall_time_s"} == {k: v for k, v in b.items() if k != "wall_time_s"}
    rate0 = whole[0]["max_rate_mm_per_10000km"]
    cut = rate0 * 100.0 * 1e-4  # the first state's rate wears this in 100 km: its step is cut to 100 km
    rows, draws = loop("per_segment", cut)
    km = [r["km"] for r in rows]
    assert km[1] == pytest.approx(100.0, rel=1e-9) and draws[:2] == [0, 0]  # the cut draw goes on
    assert 250.0 in km and km[-1] == 500.0  # the segments' ends are states
    assert [r["realisation"] for r in rows] == draws == [int(np.floor(k / 250.0 + 1e-9)) for k in km]
    # no step crosses a segment's end
    assert all(r["step_km"] <= (r["realisation"] + 1) * 250.0 - r["km"] + 1e-9 for r in rows[:-1])
    rows, draws = loop("per_state", cut)
    assert draws[:2] == [0, 1] and [r["realisation"] for r in rows] == list(range(len(rows)))
    # wear.segment_km: the draws follow the mileage, not the steps: two 250 km states on each 500 km draw
    rows, draws = loop("per_segment", 1.0, segment_km=500.0)
    assert [r["km"] for r in rows] == [0.0, 250.0, 500.0] and draws == [0, 0, 1]
    assert rows[0] == {**rows[0], **{k: v for k, v in whole[0].items() if k != "wall_time_s"}}  # state 0 the same
    with pytest.raises(InputError, match="wear.segment_km"):
        WearSettings(realisations="per_state", max_step_km=250.0, segment_km=500.0)
    with pytest.raises(InputError, match="at least wear.max_step_km"):
        WearSettings(realisations="per_segment", max_step_km=250.0, segment_km=125.0)
    with pytest.raises(InputError, match="wear.max_step_km"):
        WearSettings(realisations="per_segment")
    with pytest.raises(InputError, match="step_tolerance_mm"):
        WearSettings(realisations="per_segment", max_step_km=250.0, step_tolerance_mm=0.01)


def _test_track_run(cfg, profile, wear=None):
    """The test track's simulation of ``profile`` as the loop makes it (its step and sampling)."""
    tc = cfg["track"]
    layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], layout.length, cfg["seeds"]["irregularities"])
    from wpfts.wear.run import loop_vehicle

    veh = loop_vehicle(cfg["vehicle"], cfg["wear"] if wear is None else wear)
    return prepare_track_run(profile, track_params(cfg), tc, irr, cfg["contact"], veh, cfg["geometry"])


def test_a_run_replayed_on_its_own_profile_is_the_run_and_on_an_evenly_worn_one_wears_the_same(short_track):
    """wpfts.vehicle.replay: a run's recorded states evaluated on another profile's contact table, each wheel
    settled onto its rail with the run's vertical load. On the run's own profile every wheel's shift is zero:
    the replay is the run, bit for bit. On S1002 worn 0.2 mm all round (the contact geometry the same, the
    radius smaller) the patches are the run's (measured: normal forces 6e-6, contact positions 5e-5, semi-axes
    3.5e-4 of their RMS; the creepages 0.7 %, through the wheelset's rolling kept against a smaller radius) and so
    is the wear (measured 0.17 % in worn area); on a profile worn in a band each wheel carries the run's load."""
    from wpfts.vehicle.replay import Q_TOLERANCE, replay_run

    cfg, _ = short_track
    wheel = wheel_profile("S1002", 1e-4)
    res = _test_track_run(cfg, wheel).run()
    same = replay_run(res, _test_track_run(cfg, wheel))
    assert np.array_equal(same.rec, res.rec) and same.meta["replayed"]["iterations"] == 0
    even = Profile(wheel.y, wheel.z - 2e-4, "even", "S1002 worn 0.2 mm all round")
    rp = replay_run(res, _test_track_run(cfg, even))
    for key, tol in (("N", 1e-4), ("s_wheel", 1e-3), ("a", 2e-3), ("b", 2e-3), ("xi", 0.02), ("spin", 0.01)):
        a, b = res.contact(key), rp.contact(key)
        assert np.abs(a - b).max() < tol * np.sqrt((a * a).mean()), key
    s = WearSettings()
    r = [smoothed_rate(A.run_wear(x.stored(), p, s.law, 0.3, 0.46), s)[0] for x, p in ((res, wheel), (rp, even))]
    assert r[1].sum() == pytest.approx(r[0].sum(), rel=5e-3) and r[1].max() == pytest.approx(r[0].max(), rel=5e-3)
    rw = A.run_wear(res.stored(), wheel, s.law, 0.3, 0.46)
    from wpfts.wear.evolution import _worn

    band, inc = _worn(wheel, rw.sigma, smoothed_rate(rw, s)[0], 2000.0, wheel, 0.0)
    assert inc.max() > 5e-5  # a band of tenths of a millimetre
    rb = replay_run(res, _test_track_run(cfg, band))
    q0 = _test_track_run(cfg, band).model.wheel_load
    loads = [x.contact("Q").sum(axis=3) for x in (res, rb)]
    assert np.abs(loads[1] - loads[0]).max() <= Q_TOLERANCE * q0 * (1 + 1e-9)
    assert not np.allclose(rb.contact("s_wheel"), res.contact("s_wheel"), rtol=0, atol=1e-5)  # the patches moved


def test_a_step_in_substeps_wears_each_at_the_rate_of_the_states_run_replayed_on_it(short_track):
    """wear.substep_km: the first sub-step at the state's rate, the next at the rate of the state's run replayed
    on the profile worn so far (taken by hand here, to rounding); a sub-step as long as the step is the loop
    without sub-steps, bit for bit; refused where a step is tried first."""
    from wpfts.vehicle.replay import replay_run
    from wpfts.wear.evolution import _worn

    cfg, simulate = short_track
    wheel = wheel_profile("S1002", 1e-4)
    quiet = {"r0": 0.46, "mu": 0.3, "log": lambda m: None}
    replayed = []

    def replay(res, profile, state):
        replayed.append(state)
        return replay_run(res, _test_track_run(cfg, profile, {**cfg["wear"], "dt_s": None}))

    def loop(substep_km):
        s = WearSettings(total_km=1000.0, save_km=(1000.0,), max_step_km=1000.0, substep_km=substep_km)
        return wear_evolution(wheel, simulate, _measure, s, replay=replay, **quiet)

    whole, one = loop(None), loop(1000.0)
    assert replayed == [] and np.array_equal(whole.depth, one.depth)
    assert [r["step_substeps"] for r in one.rows[:-1]] == [1]
    two = loop(500.0)
    assert replayed == [0] and two.rows[0]["step_substeps"] == 2
    s = WearSettings()
    res = simulate(wheel, 0)
    rw = A.run_wear(res.stored(), wheel, s.law, 0.3, 0.46, every=int(round(res.fs / s.sample_hz)))
    rate = smoothed_rate(rw, s)[0]
    half, inc1 = _worn(wheel, rw.sigma, rate, 500.0, wheel, 0.0)
    rp = replay_run(res, _test_track_run(cfg, half, {**cfg["wear"], "dt_s": None}))
    rw2 = A.run_wear(rp.stored(), half, s.law, 0.3, 0.46, every=int(round(res.fs / s.sample_hz)))
    _, inc2 = _worn(half, rw.sigma, smoothed_rate(rw2, s)[0], 500.0, wheel, 500.0)
    assert np.allclose(two.depth, inc1 + inc2, rtol=1e-12, atol=1e-18)
    assert not np.allclose(two.depth, whole.depth, rtol=1e-3, atol=0)
    with pytest.raises(InputError, match="substep_km"):
        WearSettings(substep_km=100.0, step_tolerance_mm=0.01)


def test_a_substep_whose_replay_wears_faster_ends_the_step_at_the_depth_threshold():
    """A replayed rate that would take the step past ``threshold_mm`` (a band growing within the step) ends
    the step where the step's depth first reaches the threshold, to rounding: the mileage by hand from the
    two rates; a replay wearing no faster leaves the step as proposed, in all its sub-steps."""
    import dataclasses

    from wpfts.wear.evolution import _Evaluated, _substepped

    wheel = wheel_profile("S1002", 1e-4)
    sigma = np.linspace(0.0, arc_length(wheel)[-1], 600)
    tread = 1e-6 * np.exp(-(((sigma - 0.5 * sigma[-1]) / 0.004) ** 2))  # m/km: 0.01 mm per 10 km at the peak
    flank = 2e-6 * np.exp(-(((sigma - 0.15 * sigma[-1]) / 0.002) ** 2))  # a band the state's run hardly wore
    cur = _Evaluated(wheel, None, None, rate=tread)
    settings = WearSettings(threshold_mm=0.1, max_step_km=250.0, substep_km=62.5)

    class Replays:  # the state's run replayed: the band worn at ``flank`` from the second sub-step on
        def __init__(self, grows):
            self.settings, self.grows, self.calls = settings, grows, 0

        def replayed(self, ev, profile):
            self.calls += 1
            return dataclasses.replace(ev, profile=profile, rate=tread + self.grows * flank)

    even = Replays(0.0)
    st = _substepped(cur, sigma, 80.0, wheel, 0.0, even)
    assert (st.km, st.substeps, even.calls) == (80.0, 2, 1)
    assert np.allclose(st.inc, tread * 80.0, rtol=1e-12, atol=0)
    grows = Replays(40.0)  # the band at 80e-6 m/km: 0.1 mm within 1.25 km of the second sub-step
    st = _substepped(cur, sigma, 250.0, wheel, 0.0, grows)
    fast = tread + 40.0 * flank
    by_hand = 62.5 + np.min((1e-4 - 62.5 * tread) / fast)
    assert st.substeps == 2 and grows.calls == 1 and st.km == pytest.approx(by_hand, rel=1e-12)
    assert st.inc.max() == pytest.approx(1e-4, rel=1e-12)
    assert sigma[np.argmax(st.inc)] == pytest.approx(0.15 * sigma[-1], abs=0.001)  # the band, not the tread
    assert st.next.profile is not wheel and st.next.res is None  # worn there; the next state a new run


def test_heuns_step_wears_the_mean_of_the_states_and_the_predictors_rate(short_track):
    """wear.step_scheme: heun: the first step's worn area is the step times the mean of the state's worn-area
    rate and that of the run on the explicit step's worn profile (the predictor: the explicit loop under error
    control runs that same profile as its trial, its next state), to rounding; the next state is run on the
    corrected profile, not the predictor's."""
    cfg, simulate = short_track
    wheel = wheel_profile("S1002", 1e-4)
    quiet = {"r0": 0.46, "mu": 0.3, "log": lambda m: None}
    common = {"total_km": 1000.0, "threshold_mm": 1.0, "max_step_km": 1000.0, "save_km": (1000.0,)}
    explicit = wear_evolution(wheel, simulate, _measure, WearSettings(**common, step_tolerance_mm=1.0), **quiet)
    heun = wear_evolution(wheel, simulate, _measure, WearSettings(**common, step_scheme="heun"), **quiet)
    (a0, a1), h = (r["area_rate_mm2_per_10000km"] for r in explicit.rows), heun.rows
    assert h[0]["area_rate_mm2_per_10000km"] == a0 and h[0]["step_km"] == 1000.0 and h[0]["step_runs"] == 2
    assert h[1]["worn_area_mm2"] == pytest.approx(1000.0 * 0.5 * (a0 + a1) * 1e-4, rel=1e-9)
    assert explicit.rows[1]["worn_area_mm2"] == pytest.approx(1000.0 * a0 * 1e-4, rel=1e-9)
    assert abs(a1 / a0 - 1) > 1e-3  # the predictor's rate is another's: the test can tell the schemes apart
    assert h[1]["area_rate_mm2_per_10000km"] not in (a0, a1)  # the corrected profile's own run
