"""Kalker's linear theory of rolling contact: creep coefficients C11, C22, C23, C33.

Table: Kalker, *Three-dimensional elastic bodies in rolling contact* (1990), Table E.3, as in CONTACT
``src/m_hertz.f90::linrol`` (C11, C22, C23) and OpenVSD ``WRcontForce.cpp`` (C33); C23 at a/b = 0.8,
ν = 0.25 is 1.25 (a copy with 1.15 is a typo) and at b/a = 0.9, ν = 0.25 is 1.59
(``shared/reference/vehicle_contact.md`` §2.2). Rows: g = a/b = 0.1 … 1.0, then b/a = 0.9 … 0.1;
columns ν = 0, 0.25, 0.5.

Interpolation as CONTACT's ``linrol``: linear between rows in g = min(a/b, b/a); in ν the parabola through
the three columns fitted on 1/C. Outside the table (g < 0.1) Kalker's asymptotes for C11, C22, C23; C33,
for which no asymptote is given in the sources, is held at its g = 0.1 value (it only enters the spin
moment of the linear theory). a is the semi-axis along the rolling direction.

Linear law (forces on the wheel, ``docs/conventions.md``): Fx = −G a b C11 ξ,
Fy = −G a b (C22 η + √(ab) C23 φ), Mz = −G a b (−√(ab) C23 η + a b C33 φ).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from wpfts.errors import InputError

_ROWS = np.array(
    [
        # C11 (ν=0, .25, .5), C22, C23, C33
        [2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731, 6.42, 8.28, 11.7],
        [2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809, 3.46, 4.27, 5.66],
        [2.68, 3.44, 4.80, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889, 2.49, 2.96, 3.72],
        [2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.720, 0.823, 0.977, 2.02, 2.32, 2.77],
        [2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07, 1.74, 1.93, 2.22],
        [2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.930, 1.03, 1.18, 1.56, 1.68, 1.86],
        [3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29, 1.43, 1.50, 1.60],
        [3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40, 1.34, 1.37, 1.42],
        [3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51, 1.27, 1.27, 1.27],
        [3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16],
        [3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77, 1.16, 1.11, 1.06],
        [3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94, 1.10, 1.04, 0.954],
        [3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18, 1.05, 0.965, 0.852],
        [4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50, 1.01, 0.892, 0.751],
        [4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96, 0.958, 0.819, 0.650],
        [4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70, 0.912, 0.747, 0.549],
        [5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01, 0.868, 0.674, 0.446],
        [6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89, 0.828, 0.601, 0.341],
        [10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0, 0.795, 0.526, 0.228],
    ]
)
TABLE = _ROWS.reshape(19, 4, 3)  # row, coefficient (C11, C22, C23, C33), ν column


@njit(cache=True)
def _nu_interp(c0, c25, c50, nu):
    inv = 8.0 * (nu - 0.25) * (nu - 0.5) / c0 - 16.0 * (nu - 0.5) * nu / c25 + 8.0 * nu * (nu - 0.25) / c50
    return 1.0 / inv


@njit(cache=True)
def kalker_kernel(a, b, nu, table):
    """(C11, C22, C23, C33) at semi-axes a (rolling direction), b and Poisson's ratio nu (a tuple: no array is
    allocated, this runs per contact inside the time loops)."""
    if a <= b:
        g = a / b
        pos = (g - 0.1) / 0.1
    else:
        g = b / a
        pos = 9.0 + (1.0 - g) / 0.1
    if pos < 0.0:
        pos = 0.0
    elif pos > 18.0:
        pos = 18.0
    i = min(int(pos), 17)
    t = pos - i
    c11 = _coefficient(table, i, t, 0, nu)
    c22 = _coefficient(table, i, t, 1, nu)
    c23 = _coefficient(table, i, t, 2, nu)
    c33 = _coefficient(table, i, t, 3, nu)
    if g < 0.1:
        if a <= b:  # a << b
            c11 = np.pi**2 / (4.0 * (1.0 - nu))
            c22 = np.pi**2 / 4.0
            c23 = np.pi * np.sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (np.log(16.0 / g) - 5.0))
        else:  # a >> b
            lam = np.log(16.0 / (g * g))
            c11 = 2.0 * np.pi / ((lam - 2.0 * nu) * g) * (1.0 + (3.0 - np.log(4.0)) / (lam - 2.0 * nu))
            den = (1.0 - nu) * lam + 2.0 * nu
            c22 = 2.0 * np.pi / g * (1.0 + (1.0 - nu) * (3.0 - np.log(4.0)) / den) / den
            c23 = 2.0 * np.pi / (3.0 * g**1.5 * ((1.0 - nu) * lam - 2.0 + 4.0 * nu))
    return c11, c22, c23, c33


@njit(cache=True, inline="always")
def _coefficient(table, i, t, c, nu):
    """Coefficient c of the table at row i + t, interpolated in ν between its 0, 0.25 and 0.5 columns."""
    v0 = table[i, c, 0] * (1 - t) + table[i + 1, c, 0] * t
    v1 = table[i, c, 1] * (1 - t) + table[i + 1, c, 1] * t
    v2 = table[i, c, 2] * (1 - t) + table[i + 1, c, 2] * t
    return _nu_interp(v0, v1, v2, nu)


def kalker_coefficients(a, b, nu: float = 0.28) -> tuple[float, float, float, float]:
    """Kalker's C11, C22, C23, C33 for semi-axes a (rolling direction), b (m) and Poisson's ratio ν."""
    if not (np.isfinite(a) and np.isfinite(b) and a > 0 and b > 0):
        raise InputError(f"Kalker coefficients: semi-axes must be positive, got a={a!r}, b={b!r}")
    if not 0 <= nu <= 0.5:
        raise InputError(f"Kalker coefficients: Poisson's ratio must be in [0, 0.5], got {nu!r}")
    c = kalker_kernel(float(a), float(b), float(nu), TABLE)
    return float(c[0]), float(c[1]), float(c[2]), float(c[3])
