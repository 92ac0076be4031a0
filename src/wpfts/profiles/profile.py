"""The wheel/rail profile as a validated point list.

A :class:`Profile` holds a single-valued curve z(y) as points with strictly increasing y, in metres.
Coordinates for wheels follow EN 13715 (see ``docs/conventions.md``): y = 0 at the taping line (70 mm
from the wheel back face), y < 0 towards the flange, z > 0 = larger radius (r = r0 + z). Rails read from
files keep the file's frame (documented by the reader).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.interpolate import CubicSpline

from wpfts.errors import InputError

#: distance from the wheel back face to the taping line (EN 13715), m
TAPING_LINE_FROM_BACK = 0.070


def validated_points(y, z, what: str) -> tuple[np.ndarray, np.ndarray]:
    """Check and order a profile's points; return (y, z) as float arrays with strictly increasing y.

    Accepts points in increasing or decreasing y order. Raises :class:`InputError` naming ``what`` if the
    arrays differ in length, hold fewer than 4 points, hold NaN or infinities, or are not single-valued
    in y (y repeats or turns back).
    """
    y = np.asarray(y, dtype=float).ravel()
    z = np.asarray(z, dtype=float).ravel()
    if y.shape != z.shape:
        raise InputError(f"{what}: y and z have different lengths ({y.size} and {z.size})")
    if y.size < 4:
        raise InputError(f"{what}: a profile needs at least 4 points, got {y.size}")
    bad = ~(np.isfinite(y) & np.isfinite(z))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise InputError(f"{what}: {int(bad.sum())} point(s) hold NaN or infinity (first at point {i})")
    dy = np.diff(y)
    if np.all(dy < 0):
        y, z = y[::-1].copy(), z[::-1].copy()
        dy = -dy[::-1]
    if not np.all(dy > 0):
        i = int(np.flatnonzero(dy <= 0)[0]) if np.any(dy > 0) else int(np.flatnonzero(dy >= 0)[0])
        raise InputError(
            f"{what}: the profile is not single-valued in y: y does not increase (or decrease) strictly "
            f"between points {i} and {i + 1} (y = {y[i] * 1e3:.6g} mm and {y[i + 1] * 1e3:.6g} mm)"
        )
    return y, z


@dataclass(frozen=True, eq=False)
class Profile:
    """A single-valued profile z(y) in metres, with its name and source.

    Attributes
    ----------
    y, z : ndarray, shape (n,)
        Lateral and vertical coordinates, m; y strictly increasing.
    name : str
        Short name (``S1002``, ``S1002_rsft_a0.95_b1.00``, a file stem).
    source : str
        Where the points come from (definition, file, transformation), written into every file header.
    kind : {"wheel", "rail"}
    """

    y: np.ndarray
    z: np.ndarray
    name: str
    source: str
    kind: str = "wheel"

    def __post_init__(self):
        y, z = validated_points(self.y, self.z, f"profile '{self.name}'")
        if self.kind not in ("wheel", "rail"):
            raise InputError(f"profile '{self.name}': kind must be 'wheel' or 'rail', got {self.kind!r}")
        object.__setattr__(self, "y", y)
        object.__setattr__(self, "z", z)
        self.y.setflags(write=False)
        self.z.setflags(write=False)

    @classmethod
    def from_mm(cls, y_mm, z_mm, name: str, source: str, kind: str = "wheel") -> "Profile":
        """Build a profile from coordinates in mm (the file and plot unit)."""
        return cls(np.asarray(y_mm, float) * 1e-3, np.asarray(z_mm, float) * 1e-3, name, source, kind)

    @property
    def y_mm(self) -> np.ndarray:
        return self.y * 1e3

    @property
    def z_mm(self) -> np.ndarray:
        return self.z * 1e3

    @cached_property
    def spline(self) -> CubicSpline:
        """Not-a-knot cubic spline through the points, z(y) in m."""
        return CubicSpline(self.y, self.z)

    def z_at(self, y) -> np.ndarray:
        """z at lateral positions ``y`` (m) by cubic-spline interpolation; raises outside the profile."""
        y = np.asarray(y, dtype=float)
        if np.any(y < self.y[0] - 1e-12) or np.any(y > self.y[-1] + 1e-12):
            raise InputError(
                f"profile '{self.name}': y outside the profile's range "
                f"[{self.y[0] * 1e3:.3f}, {self.y[-1] * 1e3:.3f}] mm"
            )
        return self.spline(y)

    def resampled(self, step: float, name: str | None = None, source: str | None = None) -> "Profile":
        """The profile on a uniform grid of ``step`` (m) covering its range, grid points at multiples of step."""
        if not step > 0:
            raise InputError(f"profile '{self.name}': resampling step must be positive, got {step}")
        k0 = int(np.ceil(self.y[0] / step - 1e-9))
        k1 = int(np.floor(self.y[-1] / step + 1e-9))
        grid = np.arange(k0, k1 + 1) * step
        grid = np.clip(grid, self.y[0], self.y[-1])
        # A grid point within 1 nm of one of the profile's own points is that point (y and z bit for bit):
        # the spline interpolates the points anyway; this only removes the rounding of evaluating it there.
        i = np.clip(np.searchsorted(self.y, grid), 1, self.y.size - 1)
        i = np.where(np.abs(self.y[i - 1] - grid) < np.abs(self.y[i] - grid), i - 1, i)
        same = np.abs(self.y[i] - grid) < 1e-9
        grid[same] = self.y[i[same]]
        z = self.spline(grid)
        z[same] = self.z[i[same]]
        return Profile(grid, z, name or self.name, source or self.source, self.kind)


#: the lateral extent (mm) a wheel and a rail profile file is expected to cover: the unit sense check
EXTENT_MM = {"wheel": (60.0, 200.0), "rail": (20.0, 160.0)}


def check_extent(profile: Profile, what: str) -> Profile:
    """Refuse a profile whose lateral extent is not that of a wheel or rail in mm (e.g. a file in metres)."""
    lo, hi = EXTENT_MM[profile.kind]
    span = float(profile.y_mm[-1] - profile.y_mm[0])
    if not lo <= span <= hi:
        hint = " — is the file in metres? Profile files are in mm" if span < lo / 100 else ""
        raise InputError(
            f"{what}: the {profile.kind} profile spans {span:.4g} mm laterally; a {profile.kind} profile in mm "
            f"spans {lo:g} to {hi:g} mm{hint}"
        )
    return profile
