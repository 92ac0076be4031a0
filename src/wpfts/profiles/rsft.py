"""Rotary-scaling fine-tuning (RSFT) of a baseline wheel profile: Module I of the method.

Implements Ye et al. (2021), *Railway wheel profile fine-tuning system for profile recommendation*,
Sect. 3.1, Eqs. (1)–(6) (the RSFT method of Ye et al. 2020):

1. rotate the profile about the taping-line origin O by θ = arctan(z_max / y_θ) so that the flange tip
   (vertex A = (y_θ, z_max), the point of largest z) lies on the horizontal axis (Eq. 1);
2. scale the rotated heights by α1 (Eq. 2) and rotate back (Eq. 3) → (y3, z3);
3. apply the empirical correction Ex = sin(π/2 · y3/|y_θ|)·(z3 − z) in the rotated frame and rotate back
   (Eqs. 4–5) → (y4, z4);
4. scale the lateral coordinate by α2 (Eq. 6) → (y5, z5).

Choices where the paper is silent (documented in ``docs/model.md``):

* (z3 − z) in Eq. (5) is taken point by point: z3 is the image of the point (y, z) ("the generated points
  (y3, z3) … corresponding to (y, z)"), not the baseline height at the same y3.
* The correction acts on the whole profile (no y-window). Its sine factor is smooth, vanishes at the
  taping line, and (z3 − z) vanishes on the line OA, so O and A stay where Eqs. (1)–(4) put them
  and the result is as smooth as the baseline; Eq. (6) then moves A to α2·y_θ and keeps O.
* The equations are evaluated in the algebraically identical displacement form
  (y4, z4) = (y, z) + (α1 − 1)·z1·(1 − cosθ·sin(π y3 / 2|y_θ|))·(−sinθ, cosθ), which returns the baseline
  bit for bit at α1 = 1 (the matrix form returns it to rounding); :func:`rsft_steps` keeps the literal
  matrix form for figures and for the test that the two agree.
* The transformed points are resampled onto the baseline's uniform grid by a cubic spline.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wpfts.errors import InputError
from wpfts.profiles.profile import Profile


def flange_tip(profile: Profile) -> tuple[float, float]:
    """Vertex A of a wheel profile: (y_θ, z_max) in m, the highest point refined on the profile's spline."""
    i = int(np.argmax(profile.z))
    if i == 0 or i == profile.y.size - 1:
        raise InputError(f"wheel profile '{profile.name}': its highest point lies at an end; no flange tip found")
    d = profile.spline.derivative()
    lo, hi = profile.y[i - 1], profile.y[i + 1]
    roots = [r for r in d.roots(extrapolate=False) if lo <= r <= hi]
    if not roots:
        return float(profile.y[i]), float(profile.z[i])
    y_tip = max(roots, key=lambda r: float(profile.spline(r)))
    return float(y_tip), float(profile.spline(y_tip))


def _check_alpha(alpha1: float, alpha2: float) -> None:
    for name, a in (("alpha1", alpha1), ("alpha2", alpha2)):
        if not (np.isfinite(a) and 0.5 < a < 1.5):
            raise InputError(f"RSFT {name} = {a!r}: must be a finite number near 1 (0.5 < {name} < 1.5)")


@dataclass(frozen=True)
class RsftSteps:
    """The intermediate curves of Eqs. (1)–(6), all in m, point by point against the baseline."""

    theta: float
    y_theta: float
    z_max: float
    y: np.ndarray
    z: np.ndarray
    y1: np.ndarray
    z1: np.ndarray
    z2: np.ndarray
    y3: np.ndarray
    z3: np.ndarray
    ex: np.ndarray
    y4: np.ndarray
    z4: np.ndarray
    y5: np.ndarray
    z5: np.ndarray


def rsft_steps(baseline: Profile, alpha1: float, alpha2: float) -> RsftSteps:
    """Evaluate Eqs. (1)–(6) literally, with the rotation matrices, on the baseline's points."""
    _check_alpha(alpha1, alpha2)
    y_t, z_max = flange_tip(baseline)
    theta = float(np.arctan(z_max / y_t))
    c, s = np.cos(theta), np.sin(theta)
    t1 = np.array([[c, s], [-s, c]])
    t2 = t1.T
    p = np.vstack([baseline.y, baseline.z])
    y1, z1 = t1 @ p  # Eq. (1)
    z2 = alpha1 * z1  # Eq. (2)
    y3, z3 = t2 @ np.vstack([y1, z2])  # Eq. (3)
    ex = np.sin(0.5 * np.pi * y3 / abs(y_t)) * (z3 - baseline.z)  # Eq. (5)
    y4, z4 = t2 @ np.vstack([y1, z2 - ex])  # Eq. (4)
    y5, z5 = alpha2 * y4, z4  # Eq. (6)
    return RsftSteps(theta, y_t, z_max, baseline.y, baseline.z, y1, z1, z2, y3, z3, ex, y4, z4, y5, z5)


def rsft_points(baseline: Profile, alpha1: float, alpha2: float) -> tuple[np.ndarray, np.ndarray]:
    """The RSFT image (y5, z5) of every baseline point, m, in the exact displacement form of Eqs. (1)–(6)."""
    _check_alpha(alpha1, alpha2)
    y_t, z_max = flange_tip(baseline)
    theta = np.arctan(z_max / y_t)
    c, s = np.cos(theta), np.sin(theta)
    y, z = baseline.y, baseline.z
    z1 = -s * y + c * z  # height above the line OA in the rotated frame, Eq. (1)
    d = (alpha1 - 1.0) * z1  # Eq. (2): z2 - z1
    y3 = y - s * d  # Eq. (3)
    shift = d * (1.0 - c * np.sin(0.5 * np.pi * y3 / abs(y_t)))  # Eqs. (4)-(5)
    y4 = y - s * shift
    z4 = z + c * shift
    return alpha2 * y4, z4  # Eq. (6)


def rsft(
    baseline: Profile, alpha1: float, alpha2: float, step: float | None = None, name: str | None = None
) -> Profile:
    """The RSFT profile of ``baseline`` for design variables (α1, α2), resampled on a uniform grid.

    Parameters
    ----------
    baseline : Profile
        Wheel profile in EN 13715 coordinates (m) with z(0) = 0 at the taping line.
    alpha1, alpha2 : float
        Design variables of Eqs. (2) and (6). α1 = α2 = 1 returns the baseline's points unchanged.
    step : float, optional
        Grid step (m) of the result; default: the baseline's smallest point spacing, rounded to 1 µm.
    name : str, optional
        Name of the result; default ``{baseline}_rsft_{alpha1:.4f}_{alpha2:.4f}``.
    """
    if baseline.kind != "wheel":
        raise InputError(f"RSFT baseline '{baseline.name}' is a {baseline.kind} profile, not a wheel profile")
    if baseline.y[0] > 0 or baseline.y[-1] < 0:
        raise InputError(f"RSFT baseline '{baseline.name}' does not contain the taping line y = 0")
    z0 = float(baseline.z_at(0.0))
    if abs(z0) > 1e-9:
        raise InputError(
            f"RSFT baseline '{baseline.name}': z at the taping line is {z0 * 1e3:.6f} mm; EN 13715 coordinates "
            "put the taping line at z = 0 (shift the profile so that it is)"
        )
    y5, z5 = rsft_points(baseline, alpha1, alpha2)
    if step is None:
        step = round(float(np.min(np.diff(baseline.y))), 6)
    name = name or f"{baseline.name}_rsft_{alpha1:.4f}_{alpha2:.4f}"
    source = f"RSFT (Ye et al. 2021, Eqs. 1-6) of '{baseline.name}' with alpha1={alpha1!r}, alpha2={alpha2!r}"
    raw = Profile(y5, z5, name, source, "wheel")  # validates single-valuedness of the transformed curve
    return raw.resampled(step, name, source)
