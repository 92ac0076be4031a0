"""The S1002 wheel profile (S1002/h28/e32.5/6.7 %) from its piecewise analytic definition.

Definition: UIC 510-2 / EN 13715, the classic eight-section coefficient set (sections A–H) as
tabulated in ``shared/reference/profiles.md`` §1.2 (source: the DLR/Netter ``s1002`` function). It
reproduces the EN 13715:2020 tread tables C.1/C.2 to the tables' rounding (0.0005 mm) and the Manchester
contact benchmark file ``MBench_S1002_v3.prw`` to 1.6e-6 mm; both are checked in the tests.

Coordinates: EN 13715, in mm inside this module's formulas; :func:`s1002` returns a :class:`Profile` in m.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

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
_B = (
    0.0,
    -3.358537058e-2,
    1.565681624e-3,
    -2.810427944e-5,
    5.844240864e-8,
    -1.562379023e-8,
    5.309217349e-15,
    -5.957839843e-12,
    2.646656573e-13,
)
# Section C (flange root polynomial, −35 … −26); large cancelling terms: Horner form in float64
_C = (
    -4.320221063e3,
    -1.038384026e3,
    -1.065501873e2,
    -6.051367875,
    -2.054332446e-1,
    -4.169739389e-3,
    -4.687195829e-5,
    -2.252755540e-7,
)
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


# ----------------------------------------------------------------------------------- the S1002 family
# EN 13715:2020 Annex A defines the parametric S1002 (flange height h 28…32 mm, flange thickness e 28.5…32.5
# mm, outer slope 6.7…15 %) by characteristic points (transcribed in rohrbecka/EN13715, profiles.md §1.4):
# every point of the flange face moves by −(32.5 − e); the back and the tip arcs rise with h; the flank arc
# (radius Rfa = 20 + 0.75 (h − 28), centre Fm) joins the tip arc (R12, centre REm) at G1 and the 70° flank
# at F1. The standard tabulates F1, G1 and Fm at h = 28, 30 and 32. Here they are constructed as the arc
# tangent to both (the tests check the construction against the table within 0.011 mm, the table's
# rounding), so that every h in the range gives a profile with tangent joints.
FLANK_ANGLE = np.radians(70.0)
#: valid ranges of the family's parameters (EN 13715:2020)
FAMILY_RANGES = {"h": (28.0, 32.0), "e": (28.5, 32.5), "slope": (6.7, 15.0)}
FAMILY_NAME = re.compile(r"^S1002[-/]h(\d+(?:\.\d+)?)[-/]e(\d+(?:\.\d+)?)[-/](\d+(?:\.\d+)?)%?$")


@dataclass(frozen=True)
class S1002Points:
    """Characteristic points (y, z) in mm of one member of the S1002 family, and its arc radii."""

    h: float
    e: float
    slope: float

    @property
    def de(self) -> float:
        return 32.5 - self.e

    @property
    def flank_radius(self) -> float:
        """Rfa, the radius of the arc G1–F1 (mm)."""
        return 20.0 + 0.75 * (self.h - 28.0)

    def _flank_arc(self, e1: np.ndarray, rem: np.ndarray):
        """Centre Fm and tangent points G1 (with the R12 tip arc) and F1 (with the 70° flank through E1)."""
        r = self.flank_radius
        t = np.tan(FLANK_ANGLE)
        u = np.array([1.0, -t]) / np.hypot(1.0, t)  # along the flank, towards the tread
        n = np.array([t, 1.0]) / np.hypot(1.0, t)  # its normal, out of the wheel
        base = e1 - r * n  # centres at distance r inside the flank line: base + s u
        d = base - rem
        b, c = 2.0 * d @ u, d @ d - (r - 12.0) ** 2  # |base + s u − REm| = r − 12 (internal tangency)
        s = (-b + np.sqrt(b * b - 4.0 * c)) / 2.0  # the root on the flange's side of the tip
        fm = base + s * u
        g1 = fm + r * (rem - fm) / np.linalg.norm(rem - fm)
        return fm, g1, fm + r * n

    @property
    def points(self) -> dict[str, tuple[float, float]]:
        de, dh = self.de, self.h - 28.0
        e1, rem = np.array([-38.427 - de, 12.0]), np.array([-55.0 - de, 16.0 + dh])
        fm, g1, f1 = self._flank_arc(e1, rem)
        return {
            "H2": (-70.0, 9.519 + dh),
            "Hm": (-49.5, 9.519 + dh),
            "H1": (-62.765, 25.149 + dh),
            "RIm": (-55.0, 16.0 + dh),
            "REm": tuple(rem),
            "S": (-55.0 - de / 2, self.h - tip_reduction(self.e)),
            "G1": tuple(g1),
            "Fm": tuple(fm),
            "F1": tuple(f1),
            "E1": tuple(e1),
            "Dm": (-26.211 - de, 16.446),
            "D1": (-35.0 - de, 6.867),
        }


def tip_reduction(e: float) -> float:
    """δ(e): how far the flange tip S lies below h (mm), piecewise linear in e as EN 13715 tabulates it."""
    for e_hi, base, rate in ((31.5, 0.0, 0.01), (30.5, 0.01, 0.032), (29.5, 0.042, 0.052)):
        if e > e_hi:
            return base + (e_hi + 1.0 - e) * rate
    return 0.094 + (29.5 - e) * 0.074


def parse_family_name(spec: str) -> tuple[float, float, float] | None:
    """(h, e, slope %) of a name such as ``S1002-h30-e30.5-6.7`` (or ``S1002/h30/e30.5/6.7%``); None if it is
    not such a name. Raises :class:`InputError` naming ``spec`` for a parameter outside EN 13715's range."""
    m = FAMILY_NAME.match(spec.strip())
    if not m:
        return None
    vals = dict(zip(("h", "e", "slope"), (float(g) for g in m.groups())))
    for key, (lo, hi) in FAMILY_RANGES.items():
        if not (lo <= vals[key] <= hi):
            raise InputError(
                f"wheel profile '{spec}': {key} = {vals[key]:g} is outside EN 13715's range {lo:g} … {hi:g} "
                "(flange height h 28–32 mm, flange thickness e 28.5–32.5 mm, outer slope 6.7–15 %)"
            )
    return vals["h"], vals["e"], vals["slope"]


def _upper(centre, r, y):
    return centre[1] + np.sqrt(np.maximum(r * r - (y - centre[0]) ** 2, 0.0))


def s1002_family_z_mm(y_mm, h: float, e: float, slope: float) -> np.ndarray:
    """Height z (mm) of S1002/h/e/slope at lateral positions y (mm), −70 ≤ y ≤ 60 (EN 13715 Annex A).

    Flange: R20.5 (Hm) from H2 to H1, R12 (RIm) to the tip S, R12 (REm) to G1, Rfa (Fm) to F1, the 70°
    flank to E1, R13 (Dm) to D1. Tread: the S1002 tread moved by −(32.5 − e) from D1 to y = −0.5 − (32.5 − e),
    a straight line from there to the taping line (y = 0, z = 0), the S1002 tread to B1 and then the outer
    slope. For h = 28, e = 32.5 this is S1002 built from the standard's rounded points (the tests compare it
    with the polynomial definition).
    """
    p = S1002Points(h, e, slope)
    pt, de = p.points, p.de
    y = np.atleast_1d(np.asarray(y_mm, dtype=float))
    if np.any(y < Y_H2 - 1e-9) or np.any(y > Y_END + 1e-9):
        raise InputError(f"S1002 family profile is defined for -70 <= y <= 60 mm; got y in [{y.min()}, {y.max()}] mm")
    (f1y, f1z), (e1y, e1z) = pt["F1"], pt["E1"]
    y_bridge = -0.5 - de
    z_bridge = float(s1002_z_mm(-0.5))
    out_slope = 1.0 / 15.0 if slope == 6.7 else slope / 100.0  # 6.7 % is the name of the 1:15 slope
    z_b1 = float(s1002_z_mm(Y_B1))
    pieces = [
        (pt["H1"][0], lambda v: _upper(pt["Hm"], 20.5, v)),
        (pt["S"][0], lambda v: _upper(pt["RIm"], 12.0, v)),
        (pt["G1"][0], lambda v: _upper(pt["REm"], 12.0, v)),
        (f1y, lambda v: _upper(pt["Fm"], p.flank_radius, v)),
        (e1y, lambda v: f1z + (e1z - f1z) * (v - f1y) / (e1y - f1y)),
        (pt["D1"][0], lambda v: pt["Dm"][1] - np.sqrt(np.maximum(169.0 - (v - pt["Dm"][0]) ** 2, 0.0))),
        (y_bridge if de > 0 else 0.0, lambda v: s1002_z_mm(np.clip(v + de, Y_D1, Y_B1))),
        (0.0, lambda v: z_bridge * v / y_bridge if de > 0 else np.zeros_like(v)),
        (Y_B1, lambda v: s1002_z_mm(np.clip(v, 0.0, Y_B1))),
        (np.inf, lambda v: z_b1 - out_slope * (v - Y_B1)),
    ]
    z = np.empty_like(y)
    lo = -np.inf
    for hi, fun in pieces:
        m = (y >= lo) & (y < hi)
        if m.any():
            z[m] = fun(y[m])
        lo = hi
    return z


def s1002_family(h: float, e: float, slope: float, step: float = 1e-4) -> Profile:
    """S1002/h/e/slope (EN 13715 Annex A) as a :class:`Profile` on the grid of :func:`s1002`."""
    base = s1002(step)
    name = f"S1002-h{h:g}-e{e:g}-{slope:g}"
    return Profile(
        base.y,
        s1002_family_z_mm(base.y_mm, h, e, slope) * 1e-3,
        name=name,
        source=f"S1002/h{h:g}/e{e:g}/{slope:g}% from the EN 13715:2020 Annex A characteristic points "
        "(profiles.md §1.4), wpfts.profiles.en13715",
    )
