"""The S1002 wheel profile (S1002/h28/e32.5/6.7 %) from its piecewise analytic definition.

Definition: UIC 510-2 / EN 13715, the classic eight-section coefficient set (sections A–H) as
tabulated in ``shared/reference/profiles.md`` §1.2 (source: the DLR/Netter ``s1002`` function). It
reproduces the EN 13715:2020 tread tables C.1/C.2 to the tables' rounding (0.0005 mm) and the Manchester
contact benchmark file ``MBench_S1002_v3.prw`` to 1.6e-6 mm; both are checked in the tests.

Coordinates: EN 13715, in mm inside this module's formulas; :func:`s1002` returns a :class:`Profile` in m.
"""

from __future__ import annotations

import numpy as np

from wpfts.errors import InputError
from wpfts.profiles.profile import Profile

# Section breakpoints (mm), EN 13715 characteristic points: H2, H1, G1, F1, E1, D1, C1, B1, A end.
Y_H2 = -70.0
Y_H1 = -62.764705882
Y_G1 = -49.662510381
Y_F1 = -39.764473993
Y_E1 = -38.426669071
Y_D1 = -35.0
Y_C1 = -26.0
#: the method's flange/tread boundary: the wheel's lateral position of point C1 (Ye et al. 2021, C1*), m
TREAD_FLANGE_BOUNDARY_M = Y_C1 * 1e-3
Y_B1 = 32.15796
Y_END = 60.0

# Section B (tread, −26 … +32.158): z = Σ c_k y^k (signed coefficients)
_B = (0.0, -3.358537058e-2, 1.565681624e-3, -2.810427944e-5, 5.844240864e-8, -1.562379023e-8,
      5.309217349e-15, -5.957839843e-12, 2.646656573e-13)
# Section C (flange root polynomial, −35 … −26); large cancelling terms: Horner form in float64
_C = (-4.320221063e3, -1.038384026e3, -1.065501873e2, -6.051367875, -2.054332446e-1, -4.169739389e-3,
      -4.687195829e-5, -2.252755540e-7)
# Section A (outer 1:15 slope): z = AA - BA*y
_AA, _BA = 1.364323640, 0.066666667
# Section E (flange flank, tan 70°): z = -AE - BE*y
_AE, _BE = 93.576667419, 2.747477419
# Circular sections: (z-offset, radius, y-centre offset, sign): z = off + sign*sqrt(R² - (y + c)²)
_D = (16.446, 13.0, 26.210665, -1.0)  # flange root R13, centre (-26.210665, 16.446)
_F = (8.834924130, 20.0, 58.558326413, 1.0)  # R20, centre (-58.558326413, 8.834924130)
_G = (16.0, 12.0, 55.0, 1.0)  # flange tip R12, centre (-55, 16)
_H = (9.519259302, 20.5, 49.5, 1.0)  # flange back R20.5, centre (-49.5, 9.519259302)

SECTIONS = ("H", "G", "F", "E", "D", "C", "B", "A")
_EDGES = np.array([Y_H2, Y_H1, Y_G1, Y_F1, Y_E1, Y_D1, Y_C1, Y_B1, Y_END])


def _horner(coeffs, y):
    out = np.zeros_like(y)
    for c in reversed(coeffs):
        out = out * y + c
    return out


def _arc(par, y):
    off, r, c, sign = par
    return off + sign * np.sqrt(np.maximum(r * r - (y + c) ** 2, 0.0))


def s1002_section(y_mm) -> np.ndarray:
    """Section label ('A' … 'H') of each lateral position y (mm); the lower edge belongs to a section."""
    y_mm = np.asarray(y_mm, dtype=float)
    idx = np.clip(np.searchsorted(_EDGES, y_mm, side="right") - 1, 0, len(SECTIONS) - 1)
    return np.asarray(SECTIONS)[idx]


def s1002_z_mm(y_mm) -> np.ndarray:
    """S1002 height z (mm, EN 13715 sign: > 0 = larger radius) at lateral positions y (mm), −70 ≤ y ≤ 60."""
    scalar = np.ndim(y_mm) == 0
    y = np.atleast_1d(np.asarray(y_mm, dtype=float))
    if np.any(~np.isfinite(y)) or np.any(y < Y_H2 - 1e-9) or np.any(y > Y_END + 1e-9):
        raise InputError(f"S1002 is defined for -70 <= y <= 60 mm; got y in [{np.min(y)}, {np.max(y)}] mm")
    sec = s1002_section(y)
    z = np.empty_like(y)
    for name, fun in (
        ("A", lambda v: _AA - _BA * v),
        ("B", lambda v: _horner(_B, v)),
        ("C", lambda v: _horner(_C, v)),
        ("D", lambda v: _arc(_D, v)),
        ("E", lambda v: -_AE - _BE * v),
        ("F", lambda v: _arc(_F, v)),
        ("G", lambda v: _arc(_G, v)),
        ("H", lambda v: _arc(_H, v)),
    ):
        m = sec == name
        if m.any():
            z[m] = fun(y[m])
    return z[0] if scalar else z


def s1002(step: float = 1e-4) -> Profile:
    """S1002/h28/e32.5/6.7 % as a :class:`Profile` sampled every ``step`` m from y = −70 mm to +60 mm.

    The grid points are the multiples of ``step`` (y = 0 is a grid point, so z(0) = 0 exactly); the end
    points −70 and +60 mm are included.
    """
    if not (0 < step <= 2e-3):
        raise InputError(f"S1002 sampling step must be in (0, 2] mm, got {step * 1e3} mm")
    s_mm = step * 1e3
    k0, k1 = int(np.ceil(Y_H2 / s_mm - 1e-9)), int(np.floor(Y_END / s_mm + 1e-9))
    y = np.arange(k0, k1 + 1) * s_mm
    y = np.unique(np.concatenate(([Y_H2], y, [Y_END])))
    return Profile.from_mm(
        y,
        s1002_z_mm(y),
        name="S1002",
        source="S1002/h28/e32.5/6.7% piecewise analytic definition (UIC 510-2 / EN 13715), wpfts.profiles.en13715",
    )
