"""Rigid wheel–rail contact search and contact tables against lateral wheelset displacement.

Method (``shared/reference/profiles.md`` §5.1–5.2): for a wheelset at lateral displacement y (positive
towards the right rail), roll φ and yaw ψ, each wheel touches its rail where the vertical gap between the
rail and the wheel's trace line is smallest. The roll angle follows from the two-wheel contact
condition (both smallest gaps equal: the quasi-static equilibrium of a rigid wheelset on rigid rails);
the EN 15302 variant keeps φ = 0. Each wheel's contact is refined on a 0.005 mm station grid with a
parabolic vertex; a second local gap minimum behind a ridge (a tread/flange two-point candidate) is
reported with its gap.

Sign conventions (``docs/conventions.md``): y > 0 towards the right rail; Δr = r_right − r_left (a wheelset
moved towards the right rail has Δr > 0); φ > 0 lowers the right wheel (the right-rail side of the axle
goes down: Z is down); contact angles tanγ > 0 when the contact normal tilts towards the track centre on
the flange side (the usual conicity sign, both wheels). Lateral positions on the wheel are in the wheel's
EN 13715 coordinate s (< 0 towards the flange); on the rail, in the rail's head frame (gauge side < 0).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import h5py
import numpy as np

from wpfts.errors import InputError
from wpfts.files import H5_LOCKING, atomic_path
from wpfts.geometry import _kernels as K
from wpfts.geometry._kernels import (  # noqa: F401  (public here: the vehicle's contact table uses them)
    RailEnvelope,
    WheelStations,
    interpenetration_region,
)
from wpfts.geometry.placement import PlacedRail
from wpfts.profiles.profile import TAPING_LINE_FROM_BACK, Profile

STATION = 5e-6  # m, wheel station step of the contact search


def lateral_grid(range_mm: float = 15.0, step_mm: float = 0.05) -> np.ndarray:
    """Symmetric lateral displacements −range … +range (mm in, m out) with 0 on the grid."""
    if not (0 < step_mm <= 1.0 and 0 < range_mm <= 20.0):
        raise InputError(f"lateral range {range_mm} mm / step {step_mm} mm: need 0 < range <= 20, 0 < step <= 1")
    n = int(round(range_mm / step_mm))
    return np.round(np.arange(-n, n + 1) * step_mm * 1e-3, 12)


#: a contact point that moves across the wheel by more than this between neighbouring displacements of a
#: table (0.05 mm apart by default) jumps: a smooth contact line moves < 0.5 mm there on new and worn S1002
CONTACT_JUMP_MM = 2.0


def contact_jumps(table, up_to_mm: float = 6.0) -> list[tuple[float, float]]:
    """Contact jumps of a table within lateral displacements ±``up_to_mm``: (|y|, how far the contact point
    moves on the wheel), both mm, of either wheel on either side (a hollow tread's jumps are as often on the
    wheel that runs on its field side as on the one that runs towards its flange), nearest the centre first. A
    jump is where the contact point moves by more than :data:`CONTACT_JUMP_MM` between two neighbouring
    displacements; |y| is the middle of the two."""
    y = np.asarray(table["y"]) * 1e3
    mid = 0.5 * np.abs(y[1:] + y[:-1])
    out = []
    for side in ("right", "left"):
        ds = np.abs(np.diff(np.asarray(table[f"s_{side}"]) * 1e3))
        hit = (mid > 0) & (mid <= up_to_mm) & (ds > CONTACT_JUMP_MM)
        out += zip(mid[hit].round(6).tolist(), ds[hit].tolist())
    return sorted(out)


COARSE = 20  # coarse scan every COARSE stations (0.1 mm)


@dataclass(frozen=True)
class Wheelset:
    """Two wheel profiles (EN 13715 coordinates), the back-to-back (flange-back) distance and the nominal
    rolling radii at the taping lines (m)."""

    right: Profile
    left: Profile
    flange_back: float = 1.360
    r0_right: float = 0.460
    r0_left: float = 0.460

    def __post_init__(self):
        for name, p in (("right", self.right), ("left", self.left)):
            if p.kind != "wheel":
                raise InputError(f"wheelset {name} profile '{p.name}' is a {p.kind} profile")
        if not (1.2 < self.flange_back < 1.6):
            raise InputError(f"flange-back distance {self.flange_back!r} m: expected 1.2 to 1.6 m")
        for name, r in (("r0_right", self.r0_right), ("r0_left", self.r0_left)):
            if not (0.1 < r < 1.0):
                raise InputError(f"wheelset {name} = {r!r} m: expected a wheel radius of 0.1 to 1 m")

    @property
    def b(self) -> float:
        """Half distance between the taping lines, m."""
        return 0.5 * self.flange_back + TAPING_LINE_FROM_BACK


@dataclass
class Stations:
    s: np.ndarray
    z: np.ndarray
    dz: np.ndarray
    d2z: np.ndarray

    @classmethod
    def of(cls, p: Profile) -> "Stations":
        n = int(np.floor((p.y[-1] - p.y[0]) / STATION)) + 1
        s = p.y[0] + STATION * np.arange(n)
        sp = p.spline
        return cls(s, sp(s), sp(s, 1), sp(s, 2))

    def at(self, f):
        """Values at fractional station indices f (linear interpolation)."""
        i = np.clip(np.floor(f).astype(int), 0, self.s.size - 2)
        t = f - i
        lerp = lambda a: a[i] * (1 - t) + a[i + 1] * t  # noqa: E731
        return lerp(self.s), lerp(self.z), lerp(self.dz), lerp(self.d2z)


@dataclass
class ContactTable:
    """Contact quantities against lateral displacement ``y`` (m), one array each (SI units).

    Per wheel (suffix ``_right``/``_left``): ``s`` contact position on the wheel (EN 13715 y), ``Y``
    lateral contact position in the track frame, ``y_rail`` on the rail head, ``r`` rolling radius,
    ``tan_gamma`` contact angle, ``x`` longitudinal position of the contact ahead of the axle plane (wheelset
    frame; non-zero with yaw), ``k_wheel_lat`` /
    ``k_rail_lat`` lateral profile curvatures at the contact (convex > 0), ``k_wheel_long`` rolling-direction
    curvature cosγ/r, ``gap2`` / ``s2`` / ``tan_gamma2`` / ``r2`` / ``y_rail2`` / ``k_wheel_lat2`` /
    ``k_rail_lat2`` the secondary gap minimum (NaN if none).
    Wheelset: ``dr`` = r_right − r_left, ``roll``, ``z`` vertical axle position (Z down), ``converged``.
    """

    y: np.ndarray
    data: dict[str, np.ndarray]
    meta: dict = field(default_factory=dict)

    def __getitem__(self, key):
        return self.y if key == "y" else self.data[key]

    def keys(self):
        return ["y", *self.data]


def _side_outputs(st: Stations, sigma, b, r0, yw, phi, psi, rail: PlacedRail, f):
    s, z, dz, d2z = st.at(np.atleast_1d(f))
    X = np.empty(s.size)
    Y = np.empty(s.size)
    Zc = np.empty(s.size)
    tg = np.empty(s.size)
    for k in range(s.size):  # a handful of points per call (one per table row, outside the hot loop)
        X[k], Y[k], Zc[k] = K.trace_point(s[k], z[k], dz[k], sigma, b, r0, phi[k], psi)
        h = STATION
        _, Ym, Zm = K.trace_point(s[k] - h, z[k] - h * dz[k], dz[k] - h * d2z[k], sigma, b, r0, phi[k], psi)
        _, Yp, Zp = K.trace_point(s[k] + h, z[k] + h * dz[k], dz[k] + h * d2z[k], sigma, b, r0, phi[k], psi)
        slope = (Zp - Zm) / (Yp - Ym)
        tg[k] = -slope if sigma > 0 else slope
    Yc = Y + yw
    r = r0 + z
    lead = np.cos(psi) * X + np.sin(psi) * Y  # ahead of the axle plane, in the wheelset frame
    return dict(s=s, Y=Yc, r=r, tan_gamma=tg, x=lead, k_wheel_lat=-d2z / (1 + dz * dz) ** 1.5, Zc=Zc, dz=dz)


#: a centred wheelset whose contact lies steeper than this (rad) is in flange contact: it does not fit the track
FLANGE_AT_CENTRE = np.radians(45.0)


def _check_fits(y, data, wheelset) -> None:
    """Refuse a wheelset whose flanges touch both rails when it is centred (too thick flanges for the gauge)."""
    i = np.flatnonzero(np.abs(y) < 1e-12)
    if i.size == 0:
        return
    k = int(i[0])
    angles = {s: float(np.degrees(np.arctan(abs(data[f"tan_gamma_{s}"][k])))) for s in ("right", "left")}
    if max(angles.values()) > np.degrees(FLANGE_AT_CENTRE):
        raise InputError(
            f"contact table: the centred wheelset ({wheelset.right.name} / {wheelset.left.name}, back-to-back "
            f"{wheelset.flange_back * 1e3:g} mm) touches the rails on its flanges (contact angles right "
            f"{angles['right']:.0f}°, left {angles['left']:.0f}°): its flanges do not fit the track gauge. Check "
            "the wheel's flange thickness Sd (wpfts dimensions), the back-to-back distance and the gauge."
        )


def wheel_stations(st: Stations, sigma: float, r0: float) -> WheelStations:
    """The compiled search's view of one wheel: its stations, its side (``sigma`` +1 right, −1 left) and r0 (m)."""
    return WheelStations(st.s, st.z, st.dz, float(sigma), float(r0))


def rail_envelope(rail: PlacedRail, mirror: bool) -> RailEnvelope:
    """The compiled search's view of one placed rail (``mirror`` for the left rail, given in right-rail
    orientation)."""
    return RailEnvelope(float(rail.Y0), float(rail.dY), rail.Z, bool(mirror))


def contact_table(
    wheelset: Wheelset, rail_right: PlacedRail, rail_left: PlacedRail, y=None, roll: bool = True, yaw: float = 0.0
) -> ContactTable:
    """Rigid contact quantities for the lateral displacements ``y`` (m; default −15 … 15 mm step 0.05 mm).

    ``rail_left`` is given in right-rail orientation (as returned by ``place_rail``) and used mirrored.
    With ``roll=False`` the wheelset keeps φ = 0 and each wheel takes its own smallest gap (EN 15302).
    """
    if y is None:
        y = lateral_grid()
    y = np.asarray(y, dtype=float)
    if y.ndim != 1 or not np.all(np.isfinite(y)):
        raise InputError("contact table: lateral displacements must be a finite 1-D array")
    if not np.isfinite(yaw) or abs(yaw) > 0.05:
        raise InputError(f"contact table: yaw {yaw!r} rad outside ±0.05 rad")
    R, L = Stations.of(wheelset.right), Stations.of(wheelset.left)
    b = wheelset.b
    order = np.argsort(np.abs(y), kind="stable")  # from the centre outwards: each roll seeds the next
    phi, ok, gR, fR, gL, fL, g2R, f2R, g2L, f2L = K.table_kernel(
        y,
        order,
        bool(roll),
        wheel_stations(R, 1.0, wheelset.r0_right),
        rail_envelope(rail_right, mirror=False),
        wheel_stations(L, -1.0, wheelset.r0_left),
        rail_envelope(rail_left, mirror=True),
        b,
        float(yaw),
        COARSE,
    )
    if np.any(gR > 0.5 * K.BIG) or np.any(gL > 0.5 * K.BIG):
        bad = y[(gR > 0.5 * K.BIG) | (gL > 0.5 * K.BIG)]
        raise InputError(
            f"contact table: the wheels do not meet the rails at lateral displacement(s) {bad[:3] * 1e3} mm "
            "(rails too far apart or lateral range too large)"
        )
    data: dict[str, np.ndarray] = {}
    for side, st, sigma, r0, f, g2, f2, rail in (
        ("right", R, 1.0, wheelset.r0_right, fR, g2R, f2R, rail_right),
        ("left", L, -1.0, wheelset.r0_left, fL, g2L, f2L, rail_left),
    ):
        o = _side_outputs(st, sigma, b, r0, y, phi, yaw, rail, f)
        Zc = o["Zc"] + (gR if side == "right" else gL)  # contact point height: the wheelset lowered onto the rail
        Yh = o["Y"] if side == "right" else -o["Y"]
        yh, _ = rail.to_head(Yh, Zc)
        data[f"s_{side}"] = o["s"]
        data[f"Y_{side}"] = o["Y"]
        data[f"y_rail_{side}"] = yh
        data[f"r_{side}"] = o["r"]
        data[f"tan_gamma_{side}"] = o["tan_gamma"]
        data[f"x_{side}"] = o["x"]
        data[f"k_wheel_lat_{side}"] = o["k_wheel_lat"]
        data[f"k_rail_lat_{side}"] = rail.head_curvature(yh)
        data[f"k_wheel_long_{side}"] = np.cos(np.arctan(o["tan_gamma"])) / o["r"]
        has2 = f2 >= 0
        o2 = _side_outputs(st, sigma, b, r0, y, phi, yaw, rail, np.where(has2, f2, 0.0))
        data[f"gap2_{side}"] = np.where(has2, g2 - (gR if side == "right" else gL), np.nan)
        data[f"s2_{side}"] = np.where(has2, o2["s"], np.nan)
        data[f"tan_gamma2_{side}"] = np.where(has2, o2["tan_gamma"], np.nan)
        data[f"r2_{side}"] = np.where(has2, o2["r"], np.nan)
        Z2 = o2["Zc"] + g2
        yh2, _ = rail.to_head(o2["Y"] if side == "right" else -o2["Y"], np.where(has2, Z2, 0.0))
        data[f"y_rail2_{side}"] = np.where(has2, yh2, np.nan)
        data[f"k_wheel_lat2_{side}"] = np.where(has2, o2["k_wheel_lat"], np.nan)
        data[f"k_rail_lat2_{side}"] = np.where(has2, rail.head_curvature(np.where(has2, yh2, 0.0)), np.nan)
    _check_fits(y, data, wheelset)
    data["dr"] = data["r_right"] - data["r_left"]
    data["roll"] = phi
    data["z"] = 0.5 * (gR + gL)  # Z of the axle centre (down; about −r0): the wheelset lowered onto the rails
    data["converged"] = ok
    meta = dict(
        right=wheelset.right.name,
        left=wheelset.left.name,
        rail_right=rail_right.rail.name,
        rail_left=rail_left.rail.name,
        flange_back=wheelset.flange_back,
        r0_right=wheelset.r0_right,
        r0_left=wheelset.r0_left,
        roll=bool(roll),
        yaw=float(yaw),
    )
    return ContactTable(y, data, meta)


# ------------------------------------------------------------------------------------------- files
def write_table_h5(table: ContactTable, path: str | os.PathLike, attrs: dict | None = None) -> None:
    """Write a contact table to HDF5 (one dataset per quantity, SI units in each dataset's ``units``)."""
    units = {"y": "m", "dr": "m", "roll": "rad", "z": "m", "converged": "1"}
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w", locking=H5_LOCKING) as f:
            g = f.create_group("contact_table")
            for key in table.keys():
                v = table[key]
                ds = g.create_dataset(key, data=v)
                base = key.rsplit("_", 1)[0] if key.endswith(("_right", "_left")) else key
                ds.attrs["units"] = units.get(
                    key,
                    {
                        "s": "m",
                        "Y": "m",
                        "y_rail": "m",
                        "r": "m",
                        "x": "m",
                        "tan_gamma": "1",
                        "k_wheel_lat": "1/m",
                        "k_rail_lat": "1/m",
                        "k_wheel_long": "1/m",
                        "gap2": "m",
                        "s2": "m",
                        "tan_gamma2": "1",
                        "r2": "m",
                        "y_rail2": "m",
                        "k_wheel_lat2": "1/m",
                        "k_rail_lat2": "1/m",
                    }.get(base, ""),
                )
            for k, v in {**table.meta, **(attrs or {})}.items():
                g.attrs[k] = v


def read_table_h5(path: str | os.PathLike) -> ContactTable:
    with h5py.File(path, "r", locking=H5_LOCKING) as f:
        g = f["contact_table"]
        data = {k: g[k][()] for k in g if k != "y"}
        return ContactTable(g["y"][()], data, dict(g.attrs))
