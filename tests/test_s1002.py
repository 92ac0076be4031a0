"""S1002 from its analytic definition against EN 13715 tables, the Manchester benchmark file and its
published dimensions (shared/reference/profiles.md §1.3)."""

import numpy as np
import pandas as pd
import pytest

from wpfts.profiles import en13715 as s1002_mod
from wpfts.profiles import flange_dimensions, read_profile, s1002
from wpfts.profiles.en13715 import s1002_z_mm

# (y, z) in mm from profiles.md §1.3, given to 5 decimals
VALUES = [
    (-70, 9.51926),
    (-55, 28.00000),
    (-37.5, 10.00000),
    (-32.5, 5.06153),
    (-10, 0.52276),
    (-5, 0.21067),
    (0, 0.0),
    (5, -0.13231),
    (10, -0.20840),
    (20, -0.31176),
    (30, -0.64623),
    (40, -1.30234),
    (60, -2.63568),
]


@pytest.mark.parametrize("y,z", VALUES)
def test_published_values(y, z):
    assert s1002_z_mm(y) == pytest.approx(z, abs=6e-6)


def test_en13715_tables(data_dir):
    t = pd.read_csv(data_dir / "EN13715_2020_S1002_tables_C1_C2.csv", comment="#", names=["table", "y_mm", "z_mm"])
    # the tables are rounded to 3 decimals
    assert np.max(np.abs(s1002_z_mm(t.y_mm.to_numpy()) - t.z_mm.to_numpy())) <= 0.0005 + 1e-9


def test_manchester_benchmark_file(data_dir):
    p = read_profile(data_dir / "MBench_S1002_v3.prw")
    assert p.kind == "wheel"
    assert p.y_mm[0] == pytest.approx(-69.612628) and p.y_mm[-1] > 59
    assert np.max(np.abs(p.z_mm - s1002_z_mm(p.y_mm))) < 1e-5


def test_continuity_at_breakpoints():
    for yb in (
        s1002_mod.Y_H1,
        s1002_mod.Y_G1,
        s1002_mod.Y_F1,
        s1002_mod.Y_E1,
        s1002_mod.Y_D1,
        s1002_mod.Y_C1,
        s1002_mod.Y_B1,
    ):
        h = 1e-7
        jump = s1002_z_mm(yb + h) - s1002_z_mm(yb - h)
        # one-sided slopes, each from points on its own side only
        d = 1e-5
        left = (s1002_z_mm(yb - d) - s1002_z_mm(yb - 2 * d)) / d
        right = (s1002_z_mm(yb + 2 * d) - s1002_z_mm(yb + d)) / d
        assert abs(jump) <= 1.2e-4, yb  # profiles.md §1.3: value jumps <= 1.1e-4 mm
        # slope jumps <= 1e-4 (profiles.md §1.3), plus the profile's curvature over 3d (at most 1.3 /mm, on the flank)
        assert abs(right - left) <= 1e-4 + 3 * d * 1.3, yb


def test_dimensions():
    d = flange_dimensions(s1002()).as_mm()
    assert d["Sh_mm"] == pytest.approx(28.0, abs=1e-6)
    assert d["Sd_mm"] == pytest.approx(32.5, abs=1e-4)  # the e32.5 of the designation
    assert d["qR_mm"] == pytest.approx(10.79, abs=0.01)  # profiles.md: 48.294 - 37.500
    assert d["y_tip_mm"] == pytest.approx(-55.0, abs=1e-6)


def test_grid_and_taping_line():
    p = s1002(1e-4)
    assert p.y_mm[0] == -70.0 and p.y_mm[-1] == 60.0
    assert p.y.size == 1301
    assert p.z[np.argmin(np.abs(p.y))] == 0.0


def test_out_of_range():
    from wpfts.errors import InputError

    with pytest.raises(InputError, match="S1002 is defined"):
        s1002_z_mm(61.0)
