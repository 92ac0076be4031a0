"""The vehicle parameter file and the static quantities it implies (shared/reference/vehicle_contact.md §1.2)."""

import pytest

from wpfts.errors import InputError
from wpfts.vehicle.parameters import DEFAULT_FILE, derived_quantities, load_vehicle


def test_manchester_vehicle_static_quantities():
    p = load_vehicle()
    d = derived_quantities(p)
    assert d["total_mass_kg"] == pytest.approx(44482.0)
    assert d["static_wheel_load_N"] == pytest.approx(54.55e3, rel=1e-3)  # Q0 = 54.55 kN
    assert d["track_shift_limit_N"] == pytest.approx(46.4e3, rel=2e-3)  # (ΣY)lim = 10 kN + P0/3, paper Eq. 9
    assert d["primary_static_deflection_m"] == pytest.approx(37.4e-3, abs=0.1e-3)
    assert d["secondary_static_deflection_m"] == pytest.approx(182.5e-3, abs=0.1e-3)
    assert d["carbody_bounce_Hz"] == pytest.approx(1.08, abs=0.01)
    assert d["carbody_lateral_Hz"] == pytest.approx(0.71, abs=0.01)
    assert 6.5 < d["bogie_bounce_Hz"] < 8.5  # ≈ 7.5 Hz, depending on the secondary's share
    assert "primary.ky" in p.single_source() and "masses.carbody" not in p.single_source()


def test_missing_or_bad_value_is_named(tmp_path):
    text = DEFAULT_FILE.read_text()
    f = tmp_path / "v.yaml"
    f.write_text(text.replace('  kz: [430.0e3, V2, "A, B"]\n', ""))
    with pytest.raises(InputError, match="missing value 'secondary.kz'"):
        load_vehicle(f)
    f.write_text(text.replace("[1813.0, V2", "[-1813.0, V2"))
    with pytest.raises(InputError, match="'masses.wheelset'"):
        load_vehicle(f)
    f.write_text(text.replace("[0.46, V2", "[0.46, maybe"))
    with pytest.raises(InputError, match="status 'maybe'"):
        load_vehicle(f)
