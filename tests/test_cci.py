"""Contact concentration index (paper Eqs. 11–15): analytic cases, step independence, the MBS variant."""

import numpy as np
import pytest
from scipy.special import erf

from wpfts.assess.cci import contact_movement, displacement_density, gaussian_cci, mbs_cci, tread_boundary_displacement
from wpfts.errors import InputError
from wpfts.geometry.layout import track_geometry
from wpfts.profiles import s1002


@pytest.mark.parametrize("k", [0.5, 1.0, 4.0])
def test_linear_contact_movement_has_the_analytic_cci(k):
    # y_C = −k y_WS: dy_C = k, CC = φ/k, CCI = erf(3/√2)/(6σk)
    y = np.arange(-1000, 1001) * 0.02
    sigma = 2.5
    c = gaussian_cci(y, -k * y, sigma)
    assert c == pytest.approx(erf(3 / np.sqrt(2)) / (6 * sigma * k), rel=1e-5)
    assert np.allclose(contact_movement(y, -k * y), k)


def test_tread_boundary_of_a_linear_movement():
    y = np.arange(-1000, 1001) * 0.02
    assert tread_boundary_displacement(y, 4.0 - 2.0 * y) == pytest.approx(15.0, abs=1e-9)  # 4 − 2·15 = −26


def test_gaussian_cci_independent_of_the_table_step():
    geo = track_geometry(s1002(), "60E2", "1:40")
    coarse = geo.table(y=np.round(np.arange(-300, 301) * 5e-5, 12))
    fine = geo.table(y=np.round(np.arange(-600, 601) * 2.5e-5, 12))
    a = gaussian_cci(coarse.y * 1e3, coarse["s_right"] * 1e3)
    b = gaussian_cci(fine.y * 1e3, fine["s_right"] * 1e3)
    assert a == pytest.approx(b, rel=0.01)


def test_mbs_cci_with_gaussian_displacements_equals_polachs():
    # linear movement with y_b = 3σ: the MBS form over ±y_b with Gaussian samples is Polach's CCI
    sigma, k = 2.5, 1.0
    y = np.arange(-1000, 1001) * 0.02
    yc = -26.0 + 3 * sigma * k - k * y  # reaches −26 mm at y = 3σ
    samples = np.random.default_rng(1).normal(0.0, sigma, 2_000_000)
    out = mbs_cci(y, yc, *displacement_density(samples))
    assert out["y_b"] == pytest.approx(3 * sigma, abs=1e-9)
    assert out["CCI"] == pytest.approx(gaussian_cci(y, yc, sigma), rel=0.01)
    assert out["CCI_right"] == pytest.approx(out["CCI_left"], rel=0.01)


def test_mbs_cci_of_a_uniform_distribution():
    # y_C = −26 + 2(5 − y_WS): dy_C = 2, y_b = 5 mm; displacements uniform on ±2 mm (density 1/4 per mm):
    # CCI = (1/2y_b)·∫_{−2}^{2} (1/4)/2 dy = (1/10)·(1/2) = 0.05 per mm, for both wheels
    y = np.arange(-1000, 1001) * 0.02
    centres = np.arange(-199.5, 200) * 0.1
    dens = np.where(np.abs(centres) < 2.0, 0.25, 0.0)
    out = mbs_cci(y, -26.0 + 2.0 * (5.0 - y), centres, dens)
    assert out["y_b"] == pytest.approx(5.0, abs=1e-9)
    assert out["CCI"] == pytest.approx(0.05, rel=0.01) and out["CCI_left"] == pytest.approx(0.05, rel=0.01)
    # a distribution on the right only: the right wheel sees its own movement, the left the mirrored one
    yc = np.where(y < 0, -26.0 + 2.0 * (5.0 - y), -26.0 + 4.0 * (2.5 - y))  # dy_C = 2 left of 0, 4 right
    one = np.where((centres > 0) & (centres < 2.0), 0.5, 0.0)
    out = mbs_cci(y, yc, centres, one)
    assert out["CCI_right"] == pytest.approx(1 / (2 * 2.5) * 1 / 4, rel=0.01)
    assert out["CCI_left"] == pytest.approx(1 / (2 * 2.5) * 1 / 2, rel=0.01)
    with pytest.raises(InputError, match="integrates to"):
        mbs_cci(y, yc, centres, 2 * one)


def test_contact_jump_and_stuck_contact_are_finite():
    y = np.arange(-500, 501) * 0.02
    yc = np.where(y < 0.0, 5.0, -5.0)  # a 10 mm jump at 0 and no movement elsewhere
    c = gaussian_cci(y, yc)
    assert np.isfinite(c) and c > 1.0  # stuck contact: the floor 1e-3 makes it very concentrated, not infinite


def test_bad_input():
    y = np.arange(-100, 101) * 0.05
    with pytest.raises(InputError, match="±3σ"):
        gaussian_cci(y, -y, 2.5)
    with pytest.raises(InputError, match="coarser than the difference window"):
        gaussian_cci(np.arange(-20, 21) * 0.5, np.zeros(41), 2.5)
    with pytest.raises(InputError, match="never reaches"):
        tread_boundary_displacement(y, np.zeros_like(y))
