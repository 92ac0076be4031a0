"""The virtual track: design layout (paper Table 1) and irregularities (spectra, synthesis, files)."""

import numpy as np
import pytest
import yaml

from wpfts.errors import InputError
from wpfts.track.irregularities import (
    COMPONENTS,
    band_rms,
    read_irregularities,
    spectrum,
    synthesise,
    write_irregularities_csv,
)
from wpfts.track.layout import design_layout

CFG = yaml.safe_load(open(__import__("pathlib").Path(__file__).parents[1] / "config" / "config.yaml"))


def test_table1_layout_lengths():
    t = CFG["track"]
    shared = design_layout(t["curves"], t["straight_m"], "shared")
    each = design_layout(t["curves"], t["straight_m"], "each")
    assert shared.length == pytest.approx(15117.0)  # "a 15-km virtual track"
    assert each.length == pytest.approx(17057.0)
    assert len(shared.segments) == 1 + 6 * 4


def test_ramps_and_directions():
    curves = [
        {"radius_m": 5000, "transition_m": 360, "circular_m": 600, "superelevation_mm": 120},
        {"radius_m": 8000, "transition_m": 340, "circular_m": 100, "superelevation_mm": 120},
    ]
    lay = design_layout(curves, 700.0)
    tr = lay.segments[1]
    assert tr.kind == "transition" and tr.length == 180.0
    s = tr.start + np.array([0, 45, 90, 135, 180])
    k, h = lay.at(s)
    assert np.allclose(k, np.linspace(0, 1 / 5000, 5)) and np.allclose(h, np.linspace(0, 0.12, 5))
    k2, _ = lay.at(lay.segments[6].start + 1.0)  # inside the second curve: to the right
    assert k2 == pytest.approx(-1 / 8000)
    assert lay.cant_angle(lay.segments[2].start + 1) == pytest.approx(np.arcsin(0.12 / 1.5))
    # balance speed of R5000 / 120 mm: v² = g R h / 1.5 → 62.6 m/s = 225 km/h
    assert lay.balance_speed(5000, 0.12) * 3.6 == pytest.approx(225.5, abs=0.5)


def test_bad_layouts():
    c = [{"radius_m": 5000, "transition_m": 0, "circular_m": 600, "superelevation_mm": 120}]
    with pytest.raises(InputError, match="cant without a transition"):
        design_layout(c, 100.0)
    c[0]["transition_m"] = 100
    with pytest.raises(InputError, match="directions"):
        design_layout(c, 100.0, directions=["left", "left"])
    with pytest.raises(InputError, match="transitions"):
        design_layout(c, 100.0, transitions="half")


# RMS over 2–200 m computed from the spectra (shared/reference/vehicle_contact.md §5): mm
REFERENCE_RMS = {
    "tbt3352": {"vertical": 1.22, "alignment": 0.67, "cross_level": 0.52, "gauge": 0.34},
    "german_low": {"vertical": 3.26, "alignment": 2.36, "cross_level": 1.23 * 1.5, "gauge": 0.34},
    "german_high": {"vertical": 5.33, "alignment": 4.02, "cross_level": 2.02 * 1.5, "gauge": 0.47},
}


@pytest.mark.parametrize("name", list(REFERENCE_RMS))
def test_spectrum_band_rms(name):
    for c, ref in REFERENCE_RMS[name].items():
        assert band_rms(name, c) * 1e3 == pytest.approx(ref, abs=0.011)


def test_tbt3352_is_continuous_at_its_breakpoints():
    for c in COMPONENTS:
        from wpfts.track.irregularities import _TBT

        for fb in _TBT[c][0][1:-1]:
            lo, hi = spectrum("tbt3352", c, [fb * (1 - 1e-9), fb * (1 + 1e-9)])
            assert hi == pytest.approx(lo, rel=0.004)  # within 0.4 % (profiles of the standard's rounding)


@pytest.mark.parametrize("name", ["tbt3352", "german_low"])
def test_synthesis_rms_and_band(name):
    irr = synthesise(name, 15000.0, 0.25, (2.0, 200.0), seed=3)
    comp = irr.components()
    for c in COMPONENTS:
        # the synthesised variance is the spectrum integrated over the band (within the 1/L frequency grid)
        assert np.std(comp[c]) == pytest.approx(band_rms(name, c), rel=0.02)
    # band-limited: nothing at wavelengths shorter than 2 m
    X = np.fft.rfft(comp["vertical"])
    f = np.fft.rfftfreq(comp["vertical"].size, irr.step)
    assert np.max(np.abs(X[f > 0.5 + 1e-3])) < 1e-9 * np.max(np.abs(X))


def test_synthesis_is_seeded():
    a = synthesise("tbt3352", 2000.0, seed=5)
    b = synthesise("tbt3352", 2000.0, seed=5)
    c = synthesise("tbt3352", 2000.0, seed=6)
    assert np.array_equal(a.z_left, b.z_left) and not np.allclose(a.z_left, c.z_left)


def test_rail_combination_signs():
    irr = synthesise("tbt3352", 1000.0, seed=1)
    comp = irr.components()
    assert np.allclose(irr.y_right - irr.y_left, comp["gauge"])
    assert np.allclose(irr.z_right - irr.z_left, comp["cross_level"])


def test_file_round_trip_and_errors(tmp_path):
    irr = synthesise("tbt3352", 500.0, seed=2)
    f = tmp_path / "irr.csv"
    write_irregularities_csv(irr, f)
    back = read_irregularities(f)
    assert np.allclose(back.z_right, irr.z_right, atol=1e-12) and back.step == pytest.approx(irr.step)
    rows = f.read_text().splitlines()
    head = [r for r in rows if r.startswith("#") or r.startswith("s_m")]
    data = [r for r in rows if r and not r.startswith("#") and not r.startswith("s_m")]
    gap = tmp_path / "gap.csv"
    gap.write_text("\n".join(head + data[:100] + data[110:]))
    with pytest.raises(InputError, match="not uniform"):
        read_irregularities(gap)
    metres = tmp_path / "m.csv"
    metres.write_text(
        "s_m,y_left_mm,y_right_mm,z_left_mm,z_right_mm\n"
        + "\n".join(f"{k * 0.25},{1e-4},{-1e-4},{2e-4},{0}" for k in range(50))
    )
    with pytest.raises(InputError, match="looks like it holds metres"):
        read_irregularities(metres)
    bad = tmp_path / "b.csv"
    bad.write_text("s,y_left,y_right,z_left,z_right\n0,0,0,0,0\n")
    with pytest.raises(InputError, match="missing column"):
        read_irregularities(bad)
