"""Equivalent conicity (EN 15302) from a rolling-radius-difference function Δr(y).

Methods, all on Δr tabulated on a uniform y grid (``shared/reference/profiles.md`` §4):

* **Annex B** (integration of the nonlinear kinematic equation): the Klingel equation
  y'' = −Δr(y)/(2 e0 r0) integrates once to ψ² = (C − S(y))/(e0 r0) with S(y) = ∫Δr dy. For an amplitude
  ŷ the turning points y_min, y_max = y_min + 2ŷ satisfy S(y_min) = S(y_max); the wavelength is
  λ = 2∫dy/ψ, evaluated with y = y_c + ŷ sin θ (smooth integrand, Gauss–Legendre in θ), and
  tanγe = 4π² e0 r0 / λ²; e0·r0 cancels, so the result depends on Δr only. Asymmetric Δr gives an orbit
  centre y_c ≠ 0; the root nearest the centred orbit is taken. S is integrated exactly from the linear
  interpolant of Δr, so contact jumps (steps in Δr) are handled without smoothing.
* **Harmonic linearisation** (describing function): tanγe = (1/(2ŷ))(1/π)∫₀^{2π} Δr(y_c + ŷ sin t) sin t dt,
  centred on the Annex B orbit centre y_c (0 for symmetric Δr).
* **Regression** (Annex C style): the least-squares line Δr ≈ k y + c over y_c ± ŷ, tanγe = k/2.

Derived values: the nominal conicity at ŷ = 3 mm, and the nonlinearity parameter
NP = (tanγe(4 mm) − tanγe(2 mm)) / 2 mm, the slope of the Annex B curve between 2 and 4 mm (Polach &
Nicklisch 2016; definition from memory, unverified against EN 15302:2021).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from wpfts.errors import InputError

_GL_X, _GL_W = np.polynomial.legendre.leggauss(200)

#: amplitudes (m) of the conicity curves in tables and figures: 1.0 … 7.0 mm every 0.1 mm
CURVE_AMPLITUDES = np.round(np.arange(10, 71) * 0.1, 3) * 1e-3


class _Primitive:
    """S(y) = ∫_{y0}^{y} Δr dη of the piecewise-linear Δr (exact, piecewise quadratic)."""

    def __init__(self, y, dr):
        self.y, self.dr = y, dr
        self.h = y[1] - y[0]
        self.S = np.concatenate(([0.0], np.cumsum(0.5 * (dr[1:] + dr[:-1]) * self.h)))

    def __call__(self, v):
        v = np.asarray(v, dtype=float)
        i = np.clip(np.floor((v - self.y[0]) / self.h).astype(int), 0, self.y.size - 2)
        t = v - self.y[i]
        slope = (self.dr[i + 1] - self.dr[i]) / self.h
        return self.S[i] + self.dr[i] * t + 0.5 * slope * t * t

    def dr_at(self, v):
        return np.interp(v, self.y, self.dr)


def _check(y, dr):
    y = np.asarray(y, dtype=float)
    dr = np.asarray(dr, dtype=float)
    if y.ndim != 1 or y.shape != dr.shape or y.size < 5:
        raise InputError("conicity: y and Δr must be 1-D arrays of the same length (at least 5 points)")
    if not (np.all(np.isfinite(y)) and np.all(np.isfinite(dr))):
        raise InputError("conicity: y or Δr holds NaN or infinity")
    h = np.diff(y)
    if not (np.all(h > 0) and np.allclose(h, h[0], rtol=1e-6, atol=1e-12)):
        raise InputError("conicity: y must be a uniform, increasing grid")
    return y, dr


def _balance(P: _Primitive, y_min: float, y_max: float, amplitude: float) -> tuple[np.ndarray, float]:
    """C − S(y) = S(y_min) − S(y) at the quadrature points y = y_c + ŷ sin θ of the orbit between the turning
    points, where :func:`annex_b` evaluates 1/ψ, and the rounding level of S (values within it are zero)."""
    yc = 0.5 * (y_min + y_max)
    return P(y_min) - P(yc + amplitude * np.sin(0.5 * np.pi * _GL_X)), 1e-12 * float(np.abs(P.S).max())


def _runs_through(P: _Primitive, y_min: float, y_max: float, amplitude: float) -> bool:
    """Whether the wheelset released at ``y_min`` reaches ``y_max``: C − S(y) nowhere below zero in between.
    Where Δr has a dip (a hollow-worn tread) the two ends can balance, S(y_min) = S(y_max), while ψ² turns
    negative in between: the wheelset turns back early, and there is no orbit of that amplitude."""
    cs, tol = _balance(P, y_min, y_max, amplitude)
    return bool(cs.min() >= -tol)


def annex_b_orbit(y, dr, amplitude):
    """Turning points (y_min, y_max) of the kinematic orbit of amplitude ŷ (m), or None if there is none
    inside the tabulated range."""
    y, dr = _check(y, dr)
    P = _Primitive(y, dr)
    lo, hi = y[0], y[-1] - 2 * amplitude
    if hi <= lo:
        return None
    f = lambda a: P(a + 2 * amplitude) - P(a)  # noqa: E731
    grid = np.linspace(lo, hi, max(int((hi - lo) / (0.05 * amplitude)) + 2, 50))
    fg = f(grid)
    roots = []
    for k in np.flatnonzero(np.sign(fg[:-1]) * np.sign(fg[1:]) <= 0):
        a = grid[k] if fg[k] == 0 else brentq(f, grid[k], grid[k + 1], xtol=1e-15)
        # a real orbit: Δr < 0 at its left turning point, > 0 at the right one (restoring), and the wheelset
        # moves all the way between them: C − S(y) >= 0 inside, or it would turn back before the other end
        if P.dr_at(a) <= 0 <= P.dr_at(a + 2 * amplitude) and _runs_through(P, a, a + 2 * amplitude, amplitude):
            roots.append(a)
    if not roots:
        return None
    a = min(roots, key=lambda r: abs(r + amplitude))
    return a, a + 2 * amplitude


def annex_b(y, dr, amplitudes) -> np.ndarray:
    """EN 15302 Annex B equivalent conicity at each amplitude (m); NaN where no orbit of that amplitude fits
    the table or exists (the wheelset released at one end turns back before the other), 0 where ψ = 0
    inside the orbit (no restoring over a band: infinite wavelength)."""
    y, dr = _check(y, dr)
    P = _Primitive(y, dr)
    out = []
    for A in np.atleast_1d(amplitudes):
        orb = annex_b_orbit(y, dr, A)
        if orb is None or not A > 0:
            out.append(np.nan)
            continue
        th = 0.5 * np.pi * _GL_X
        c_minus_s, tol = _balance(P, *orb, A)
        if np.any(c_minus_s[np.abs(_GL_X) < 0.9] <= tol):
            # ψ = 0 inside the orbit (Δr = 0 over a band, EN 15302 case E4): the wheelset drifts without
            # restoring, the wavelength is infinite and the conicity zero
            out.append(0.0)
            continue
        with np.errstate(invalid="ignore", divide="ignore"):
            integrand = A * np.cos(th) / np.sqrt(np.maximum(c_minus_s, 1e-300))
        lam = 2.0 * 0.5 * np.pi * np.sum(_GL_W * integrand)  # λ/sqrt(e0 r0)
        out.append(4.0 * np.pi**2 / lam**2)
    return np.asarray(out)


def _centre(y, dr, A):
    orb = annex_b_orbit(y, dr, A)
    return 0.0 if orb is None else 0.5 * (orb[0] + orb[1])


def harmonic(y, dr, amplitudes) -> np.ndarray:
    """Harmonic-linearisation equivalent conicity, centred on the Annex B orbit; NaN outside the table."""
    y, dr = _check(y, dr)
    t = np.linspace(0, 2 * np.pi, 2001)[:-1]
    out = []
    for A in np.atleast_1d(amplitudes):
        yc = _centre(y, dr, A)
        v = yc + A * np.sin(t)
        if v.min() < y[0] or v.max() > y[-1]:
            out.append(np.nan)
            continue
        out.append(np.mean(np.interp(v, y, dr) * np.sin(t)) / A)
    return np.asarray(out)


def regression(y, dr, amplitudes) -> np.ndarray:
    """Least-squares slope of Δr over the orbit centre ± ŷ, halved; NaN outside the table."""
    y, dr = _check(y, dr)
    out = []
    for A in np.atleast_1d(amplitudes):
        yc = _centre(y, dr, A)
        m = (y >= yc - A - 1e-12) & (y <= yc + A + 1e-12)
        if yc - A < y[0] - 1e-12 or yc + A > y[-1] + 1e-12 or m.sum() < 3:
            out.append(np.nan)
            continue
        k = np.polyfit(y[m], dr[m], 1)[0]
        out.append(0.5 * k)
    return np.asarray(out)


METHODS = {"annex_b": annex_b, "harmonic": harmonic, "regression": regression}


def nominal_conicity(y, dr, amplitude: float = 3e-3) -> float:
    """Annex B equivalent conicity at the nominal amplitude (3 mm)."""
    return float(annex_b(y, dr, [amplitude])[0])


def nonlinearity_parameter(y, dr) -> float:
    """NP = (tanγe(4 mm) − tanγe(2 mm)) / 2 mm, in 1/m (Annex B curve)."""
    c2, c4 = annex_b(y, dr, [2e-3, 4e-3])
    return float((c4 - c2) / 2e-3)
