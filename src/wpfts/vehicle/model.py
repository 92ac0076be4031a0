"""The rigid vehicle as arrays for the compiled equations of motion (:mod:`wpfts.vehicle.equations`); its
wheel–rail contact table is :mod:`wpfts.vehicle.contact_table`.

* :func:`vehicle_model` — the Manchester benchmark vehicle from its parameter file: car body, two bogies,
  four wheelsets; primary and secondary springs and dampers in three directions per axlebox and bogie side,
  secondary yaw stiffness and anti-roll bar, nonlinear lateral bump stops.
* :func:`single_wheelset` — one wheelset carrying a constant vertical load, no suspension (the classic
  kinematic-oscillation check).
Model description and its simplifications: ``docs/model.md`` §15.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wpfts.dynamics import layout as K
from wpfts.vehicle.parameters import G_ACC, VehicleParameters, load_vehicle


@dataclass
class VehicleModel:
    """Bodies, suspension elements and output points of a rigid vehicle (see :mod:`wpfts.vehicle.equations`)."""

    names: list[str]
    bodies: np.ndarray
    ws: np.ndarray
    eli: np.ndarray
    elf: np.ndarray
    rof: np.ndarray
    bump: np.ndarray
    floor: np.ndarray
    floor_names: list[str]
    wheel_load: float  # static vertical force per wheel, N
    parameters: VehicleParameters | None = None

    @property
    def nb(self) -> int:
        return self.bodies.shape[0]

    @property
    def nw(self) -> int:
        return self.ws.size


def _body(m, inertia, xoff, h, fz=0.0, pitch=K.PITCH_FREE, r0=0.0):
    return [m, inertia[0], inertia[1], inertia[2], xoff, h, fz, float(pitch), r0, 0.0]


def vehicle_model(params: VehicleParameters | None = None, floor_height: float | None = None) -> VehicleModel:
    """The four-axle vehicle of ``params`` (default: the Manchester benchmark vehicle)."""
    p = params or load_vehicle()
    g = G_ACC
    mw, mb, mc = p["masses.wheelset"], p["masses.bogie"], p["masses.carbody"]
    Iw, Ib, Ic = p["inertias.wheelset"], p["inertias.bogie"], p["inertias.carbody"]
    a, lb = p["geometry.bogie_semi_wheelbase"], p["geometry.bogie_semi_spacing"]
    d1, d2 = p["geometry.primary_semi_spacing"], p["geometry.secondary_semi_spacing"]
    hc, hb, hw = p["geometry.carbody_cg_height"], p["geometry.bogie_cg_height"], p["geometry.wheelset_cg_height"]
    h1, h2, hbs = p["geometry.primary_height"], p["geometry.secondary_height"], p["geometry.bump_stop_height"]
    r0 = p["geometry.wheel_radius"]
    hf = p["geometry.floor_height"] if floor_height is None else floor_height
    names = ["carbody", "bogie1", "bogie2", "wheelset1", "wheelset2", "wheelset3", "wheelset4"]
    xb = [lb, -lb]
    xw = [lb + a, lb - a, -lb + a, -lb - a]
    bodies = [_body(mc, Ic, 0.0, hc), _body(mb, Ib, xb[0], hb), _body(mb, Ib, xb[1], hb)]
    bodies += [_body(mw, Iw, x, hw, pitch=K.PITCH_ROTOR, r0=r0) for x in xw]
    eli, elf, rof = [], [], []
    pr, se = p.values["primary"], p.values["secondary"]
    for k in range(4):  # primary: per axlebox, bogie (parent) -> wheelset (child)
        j = 1 + k // 2
        for sgn in (1.0, -1.0):
            eli.append([j, 3 + k, 0, 1])
            elf.append(
                [
                    xw[k] - xb[k // 2],
                    sgn * d1,
                    hb - h1,
                    0.0,
                    sgn * d1,
                    hw - h1,
                    pr["kx"],
                    pr["ky"],
                    pr["kz"],
                    pr["cx"],
                    pr["cy"],
                    pr["cz"],
                    0.0,
                    0.0,
                    (mc + 2 * mb) * g / 8,
                ]
            )
    for j in range(2):  # secondary: per bogie side, car body (parent) -> bogie (child)
        for sgn in (1.0, -1.0):
            eli.append([0, 1 + j, 0, 0])
            elf.append(
                [
                    xb[j],
                    sgn * d2,
                    hc - h2,
                    0.0,
                    sgn * d2,
                    hb - h2,
                    se["kx"],
                    se["ky"],
                    se["kz"],
                    se["cx"],
                    se["cy"],
                    se["cz"],
                    0.0,
                    0.0,
                    mc * g / 4,
                ]
            )
        eli.append([0, 1 + j, 1, 0])  # lateral bump stop
        elf.append([xb[j], 0.0, hc - hbs, 0.0, 0.0, hb - hbs] + [0.0] * 9)
        rof.append([0, 1 + j, se["anti_roll"], se["yaw_stiffness"], 0.0, 0.0])
    bs = p.values["bump_stop"]
    bump = np.column_stack([bs["deflection"], bs["force"]])
    floor = np.array([[lb, 0.0, hc - hf], [0.0, 0.0, hc - hf], [-lb, 0.0, hc - hf]])
    M = mc + 2 * mb + 4 * mw
    return VehicleModel(
        names,
        np.array(bodies, float),
        np.arange(3, 7),
        np.array(eli, np.int64),
        np.array(elf, float),
        np.array(rof, float).reshape(-1, 6),
        bump,
        floor,
        ["bogie1", "centre", "bogie2"],
        M * g / 8,
        p,
    )


def single_wheelset(
    mass: float = 1813.0, inertia=(1120.0, 112.0, 1120.0), load_per_wheel: float = 54.55e3, r0: float = 0.46
) -> VehicleModel:
    """One free wheelset pressed on the rails by a constant load (no suspension, no car body)."""
    fz = 2 * load_per_wheel - mass * G_ACC
    bodies = np.array([_body(mass, inertia, 0.0, r0, fz=fz, pitch=K.PITCH_ROTOR, r0=r0)], float)
    return VehicleModel(
        ["wheelset1"],
        bodies,
        np.array([0]),
        np.zeros((0, 4), np.int64),
        np.zeros((0, 15)),
        np.zeros((0, 6)),
        np.array([[1.0, 0.0], [2.0, 0.0]]),
        np.zeros((0, 3)),
        [],
        load_per_wheel,
    )


# ------------------------------------------------------------------------ wheel–rail look-up table
