"""Kalker's exact theory of steady rolling (docs/model.md §8): the linear limit against Kalker's published
coefficients, full slip, mesh convergence, the symmetries, the adhesion/slip fields and bad input; and the
tabulated law of the vehicle loop against the solver it was built from."""

import numpy as np
import pytest

from wpfts.contact import creep_forces
from wpfts.contact.exact import exact_rolling
from wpfts.contact.kalker import kalker_coefficients
from wpfts.errors import InputError

G, NU, MU, N = 82e9, 0.28, 0.3, 8e4


@pytest.mark.parametrize("ab", [0.5, 1.0, 2.0])
def test_linear_limit_gives_kalkers_coefficients(ab):
    """At small creepage (full adhesion) on a 100 × 100 grid: C11, C22, C23 within 1 % of Kalker's table
    (measured +0.2 … +0.5 %, +0.4 … +0.7 %, −0.2 … −0.8 %); C33 converges as O(Δx) in the rolling direction
    (first-order steady-rolling scheme): within 6 % at 100 × 100 (measured +1.1 … +5.5 %) and, extrapolated
    from 100 and 200 elements along x (Richardson, first order, 100 across), within 1 % (measured −0.9 …
    +0.1 %)."""
    a, b = 5e-3 * np.sqrt(ab), 5e-3 / np.sqrt(ab)
    k = kalker_coefficients(a, b, NU)
    e = 1e-6
    rx = exact_rolling(a, b, N, e, 0, 0, MU, G, NU, (100, 100))
    ry = exact_rolling(a, b, N, 0, e, 0, MU, G, NU, (100, 100))
    rs = exact_rolling(a, b, N, 0, 0, e, MU, G, NU, (100, 100))
    c11, c22 = -rx.Fx / (G * a * b * e), -ry.Fy / (G * a * b * e)
    c23, c33 = -rs.Fy / (G * (a * b) ** 1.5 * e), -rs.Mz / (G * (a * b) ** 2 * e)
    assert c11 == pytest.approx(k[0], rel=0.01) and c22 == pytest.approx(k[1], rel=0.01)
    assert c23 == pytest.approx(k[2], rel=0.01) and c33 == pytest.approx(k[3], rel=0.06)
    fine = -exact_rolling(a, b, N, 0, 0, e, MU, G, NU, (200, 100)).Mz / (G * (a * b) ** 2 * e)
    assert 2 * fine - c33 == pytest.approx(k[3], rel=0.01)
    # the reciprocity of the linear theory: Mz from η equals Fy from φ (both √(ab) C23)
    assert ry.Mz / (G * (a * b) ** 1.5 * e) == pytest.approx(c23, rel=0.01)
    assert rx.adhesion.sum() == rx.inside.sum()  # small creepage: no slip anywhere


def test_full_slip_and_symmetries():
    a, b = 6e-3, 4e-3
    for xi, eta in ((0.05, 0.0), (0.0, -0.05), (0.03, 0.04)):
        r = exact_rolling(a, b, N, xi, eta, 0.0, MU, G, NU, (40, 40))
        assert np.hypot(r.Fx, r.Fy) == pytest.approx(MU * N, rel=0.005)
        assert np.arctan2(-r.Fy, -r.Fx) == pytest.approx(np.arctan2(eta, xi), abs=1e-3)  # against the slip
        assert r.adhesion.sum() <= 0.02 * r.inside.sum()
    base = exact_rolling(a, b, N, 1e-3, 5e-4, 0.8, MU, G, NU, (40, 40))
    mirror = exact_rolling(a, b, N, 1e-3, -5e-4, -0.8, MU, G, NU, (40, 40))  # y → −y
    back = exact_rolling(a, b, N, -1e-3, -5e-4, -0.8, MU, G, NU, (40, 40))  # all creepages reversed
    assert (mirror.Fx, mirror.Fy, mirror.Mz) == pytest.approx((base.Fx, -base.Fy, -base.Mz), rel=1e-9)
    assert (back.Fx, back.Fy, back.Mz) == pytest.approx((-base.Fx, -base.Fy, -base.Mz), rel=1e-9)


def test_mesh_convergence_of_combined_cases():
    """Forces at 40 × 40 and 80 × 80 within 0.015 μN (combined creepage and spin, partial slip)."""
    a, b = 6e-3, 4e-3
    for cr in ((1e-3, 1e-3, 0.5), (2e-3, -1e-3, 2.0), (-5e-4, 2e-3, -1.0)):
        f = [exact_rolling(a, b, N, *cr, MU, G, NU, (n, n)) for n in (40, 80)]
        assert abs(f[0].Fx - f[1].Fx) < 0.015 * MU * N and abs(f[0].Fy - f[1].Fy) < 0.015 * MU * N


def test_partial_slip_fields():
    """Pure longitudinal creepage: adhesion at the leading edge (x = +a), slip at the trailing edge where the
    traction is at the bound and opposes the slip; the traction sums to the force."""
    a, b = 6e-3, 4e-3
    r = exact_rolling(a, b, N, 5e-4, 0.0, 0.0, MU, G, NU, (40, 40))
    mid = r.y.size // 2
    row = r.inside[mid]
    lead, trail = np.flatnonzero(row)[-1], np.flatnonzero(row)[0]
    assert r.adhesion[mid, lead] and not r.adhesion[mid, trail]
    slip = r.inside & ~r.adhesion
    assert slip.any() and r.adhesion.any()
    assert np.all(r.px[slip] * r.sx[slip] <= 0) and np.all(r.sx[r.adhesion] == 0)
    dA = (r.x[1] - r.x[0]) * (r.y[1] - r.y[0])
    assert r.px.sum() * dA == pytest.approx(r.Fx, rel=1e-9)
    # and FASTSIM (Kalker's simplified theory) is close: within 0.03 μN
    fs = creep_forces("fastsim", a, b, N, 5e-4, 0, 0)
    assert abs(fs.Fx[0] - r.Fx) < 0.03 * MU * N


def test_bad_input_is_named():
    with pytest.raises(InputError, match="N must be positive"):
        exact_rolling(6e-3, 4e-3, -1.0, 1e-3, 0, 0)
    with pytest.raises(InputError, match="b must be positive"):
        exact_rolling(6e-3, 0.0, N, 1e-3, 0, 0)
    with pytest.raises(InputError, match="eta must be finite"):
        exact_rolling(6e-3, 4e-3, N, 1e-3, float("nan"), 0)
    with pytest.raises(InputError, match="grid"):
        exact_rolling(6e-3, 4e-3, N, 1e-3, 0, 0, grid=(2, 500))


def _random_cases(n, seed):
    """Combined cases as the vehicle meets them: a/b 0.3–3, 10–120 kN, creepages to 1.5 × full slip, spin to
    2 /m (the distribution of bench/study_creep_laws.py)."""
    rng = np.random.default_rng(seed)
    ab = np.exp(rng.uniform(np.log(0.3), np.log(3.0), n))
    N = rng.uniform(10e3, 120e3, n)
    c = rng.uniform(3e-3, 7e-3, n)
    a, b = c * np.sqrt(ab), c / np.sqrt(ab)
    full = MU * 3 * N / (2 * np.pi * a * b) / G * 1.5
    return (a, b, N, rng.uniform(-1.5, 1.5, n) * full, rng.uniform(-1.5, 1.5, n) * full, rng.uniform(-2.0, 2.0, n))


def test_tabulated_law_reproduces_the_exact_theory():
    """The loop's table against the solver it was built from (its grid, 40 × 40 square elements) on 60 random
    combined cases: median error ≤ 0.01 μN, max ≤ 0.03 μN, no sign error of Fx, Fy where |F| > 0.02 μN."""
    from wpfts.contact.table import SPEC

    a, b, N_, xi, eta, phi = _random_cases(60, seed=2026)
    tab = creep_forces("table", a, b, N_, xi, eta, phi, mu=MU, G=G, nu=NU)
    err, sign = [], 0
    for k in range(a.size):
        ab = a[k] / b[k]
        grid = (int(round(SPEC["grid"] * np.sqrt(ab))), int(round(SPEC["grid"] / np.sqrt(ab))))
        ex = exact_rolling(a[k], b[k], N_[k], xi[k], eta[k], phi[k], MU, G, NU, grid)
        muN = MU * N_[k]
        for f_tab, f_ex in ((tab.Fx[k], ex.Fx), (tab.Fy[k], ex.Fy)):
            err.append(abs(f_tab - f_ex) / muN)
            sign += abs(f_ex) > 0.02 * muN and np.sign(f_tab) != np.sign(f_ex)
    assert np.median(err) <= 0.01 and max(err) <= 0.03 and sign == 0


def test_table_file_and_settings_are_checked(tmp_path):
    from wpfts.contact import table as T

    bad = tmp_path / "creep_table.npz"
    np.savez(
        bad,
        version=np.array("wpfts-creep-table-0"),
        values=np.zeros((2, 2, 2, 2, 3)),
        spec_keys=np.array(list(T.SPEC)),
        spec_values=np.array([str(v) for v in T.SPEC.values()]),
    )
    with pytest.raises(InputError, match="does not match the generator"):
        T.load_table(bad)
    with pytest.raises(InputError, match="cannot be read"):
        T.load_table(tmp_path / "missing.npz")
    with pytest.raises(InputError, match="Poisson's ratio 0.28"):
        creep_forces("table", 5e-3, 4e-3, 5e4, 1e-3, 0, 0, nu=0.3)
