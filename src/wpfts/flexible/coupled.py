"""The rigid–flexible run (paper Sect. 3.2.3, Fig. 7) and the wheel radial deviation RD.

:class:`RigidFlexibleRun` puts the rigid vehicle of :mod:`wpfts.vehicle` on four flexible wheelsets (their
normal modes below ``wheelset_f_max_hz``) and two flexible rails (modes below ``track_f_max_hz``), straight
track without irregularities, the wheels out of round from an OOR file, and integrates it (compiled RK4,
:mod:`wpfts.flexible.equations`) over a settling distance and then ``revolutions`` wheel revolutions.
:func:`circumferential_wear` turns the recorded contact into the radial material loss around each wheel
with the USFD wear function; RD is its largest deviation from its circumferential mean.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from wpfts.assess.usfd import STEEL_DENSITY, usfd_wear_rate
from wpfts.config import keys_of
from wpfts.dynamics import layout as K
from wpfts.dynamics import rk4
from wpfts.errors import InputError
from wpfts.flexible.equations import FlexModel, FlexParts, RailModes, new_scratch
from wpfts.flexible.oor import OOR
from wpfts.flexible.track import TrackParameters, track_plane
from wpfts.flexible.wheelset import DOF, WheelsetFE
from wpfts.vehicle.contact_table import WheelRailTable
from wpfts.vehicle.model import VehicleModel
from wpfts.vehicle.simulate import RunSettings, Simulation, track_arrays

STATUS = K.STATUS
SIDES = ("right", "left")


def wheel_field(rec: np.ndarray, nw: int, j: int) -> np.ndarray:
    """(n, wheelset, side) per-wheel field j (layout.W_*) of records rec (n, record size)."""
    o = K.flex_record(nw).wheel
    return rec[:, o : o + nw * 2 * K.NW_F].reshape(-1, nw, 2, K.NW_F)[..., j]


def patch_field(rec: np.ndarray, nw: int, j: int) -> np.ndarray:
    """(n, wheelset, side, slot) per-patch field j (layout.R_*) of records rec (n, record size)."""
    o = K.flex_record(nw).patch
    return rec[:, o : o + nw * 4 * K.NR_F].reshape(-1, nw, 2, 2, K.NR_F)[..., j]


#: RK4's stability limit on the imaginary axis, ω·dt: an undamped mode of ω (rad/s) needs dt below it / ω
RK4_IMAGINARY_LIMIT = 2.0 * np.sqrt(2.0)


@dataclass
class RDSettings:
    """Settings of the rigid–flexible run (config section ``rd``; SI here)."""

    speed: float = 200 / 3.6
    revolutions: float = 10.0
    settle_m: float = 4.0
    oor_ramp_m: float = 2.0
    dt: float = 1.6e-4
    wheelset_f_max: float = 1280.0
    track_f_max: float = 600.0
    wheelset_damping: float = 0.01
    contact_damping: float = 0.0
    bins: int = 720
    margin_m: float = 6.0
    record_every: int = 1

    @classmethod
    def from_config(cls, rd: dict, vehicle: dict) -> "RDSettings":
        """From the config's complete ``rd`` section (``speed_kmh`` null: the ``vehicle`` section's)."""
        with keys_of("vehicle"):
            speed = vehicle["speed_kmh"]
        with keys_of("rd"):
            return cls(
                speed=float(rd["speed_kmh"] or speed) / 3.6,
                revolutions=float(rd["revolutions"]),
                settle_m=float(rd["settle_m"]),
                oor_ramp_m=float(rd["oor_ramp_m"]),
                dt=float(rd["dt_s"]),
                wheelset_f_max=float(rd["wheelset_f_max_hz"]),
                track_f_max=float(rd["track_f_max_hz"]),
                wheelset_damping=float(rd["wheelset_damping_ratio"]),
                contact_damping=float(rd["contact_damping_kNs_per_m"]) * 1e3,
                bins=int(rd["bins"]),
                margin_m=float(rd["margin_m"]),
            )

    def check(self):
        bad = []
        if not self.speed > 1.0:
            bad.append(f"speed {self.speed * 3.6:g} km/h")
        if not (0 < self.revolutions <= 100):
            bad.append(f"revolutions {self.revolutions!r} (0 … 100)")
        if not (self.settle_m >= 0 and 0 <= self.oor_ramp_m <= self.settle_m):
            bad.append(f"settle_m {self.settle_m!r} / oor_ramp_m {self.oor_ramp_m!r} (0 <= ramp <= settle)")
        dt_max = RK4_IMAGINARY_LIMIT / (2 * np.pi * self.wheelset_f_max)
        if not (1e-6 <= self.dt <= dt_max):
            bad.append(
                f"dt_s {self.dt!r} (1e-6 s … RK4's stability limit 2√2/ω of the highest wheelset mode kept, "
                f"{dt_max:.3g} s at {self.wheelset_f_max:g} Hz)"
            )
        if not (self.wheelset_f_max > 0 and self.track_f_max > 0):
            bad.append("mode cut-offs must be > 0")
        if not (0 <= self.wheelset_damping < 1 and self.contact_damping >= 0):
            bad.append("damping ratio in [0, 1) and contact damping >= 0")
        if not (36 <= self.bins <= 100000):
            bad.append(f"bins {self.bins!r} (36 … 100000)")
        if not self.margin_m >= 2.0:
            bad.append(f"margin_m {self.margin_m!r} (>= 2 m from the rail ends)")
        if bad:
            raise InputError("rd settings: " + "; ".join(bad))
        return self


@dataclass
class RFResult:
    rec: np.ndarray
    nw: int
    r0: float
    s_start: float
    settings: RDSettings
    oor: np.ndarray  # (nw, 2, bins) m
    status: str
    reason: str
    wall_time: float
    meta: dict = field(default_factory=dict)

    @property
    def t(self):
        return self.rec[:, 0]

    @property
    def s(self):
        return self.rec[:, 1]

    @property
    def V(self):
        return self.rec[:, 2]

    @property
    def beta(self):
        return self.rec[:, 3 : 3 + 2 * self.nw : 2]

    def wheel(self, j: int) -> np.ndarray:
        """(n, wheelset, side) per-wheel field j (layout.W_*)."""
        return wheel_field(self.rec, self.nw, j)

    def patch(self, j: int) -> np.ndarray:
        """(n, wheelset, side, slot) per-patch field j (layout.R_*)."""
        return patch_field(self.rec, self.nw, j)


class RigidFlexibleRun:
    """The vehicle with flexible wheelsets on the flexible track, ready to integrate."""

    def __init__(
        self,
        model: VehicleModel,
        wrt: WheelRailTable,
        settings: RunSettings,
        rd: RDSettings,
        wheelset: WheelsetFE,
        track: TrackParameters,
        oor: OOR,
    ):
        self.rd = rd.check()
        self.model, self.wrt = model, wrt
        st = RunSettings(
            **{
                **settings.__dict__,
                "dt": rd.dt,
                "contact_damping": rd.contact_damping,
                "output_hz": 1.0 / (rd.dt * rd.record_every),
            }
        )
        xw = model.bodies[model.ws, K.B_X]
        self.r0 = float(wrt.r_ref)
        self.distance = rd.settle_m + rd.revolutions * 2 * np.pi * self.r0 * 1.01 + 0.2
        span = float(xw.max() - xw.min())
        L = 2 * rd.margin_m + span + self.distance
        s_start = rd.margin_m - float(xw.min())
        self.sim = Simulation(
            model, wrt, track_arrays(None, None, length=L + 2.0), rd.speed, settings=st, s_start=s_start
        )
        # the wheelsets' rotation is this model's own state (β, with the OOR angle): their pitch slot stays fixed
        self.sim.bodies[model.ws, K.B_PITCH] = K.PITCH_FIXED
        # wheelset modes and where the contacts and the primary suspension act on them
        f, Vm = wheelset.modes(rd.wheelset_f_max)
        if f.size == 0:
            raise InputError(f"wheelset: no elastic mode below {rd.wheelset_f_max:g} Hz")
        names = {n: i for n, i, *_ in wheelset.lumped}
        try:
            wn = [names["wheel_right"], names["wheel_left"]]
        except KeyError as e:
            raise InputError("wheelset file: needs lumped bodies named wheel_right and wheel_left") from e
        self.wsh = np.ascontiguousarray(np.stack([Vm[n * DOF : (n + 1) * DOF] for n in wn]))
        self.wom = 2 * np.pi * f
        ne = model.eli.shape[0]
        self.esh = np.zeros((ne, 3, f.size))
        self.elws = -np.ones(ne, np.int64)
        wsl = list(model.ws)
        for e in range(ne):
            c = int(model.eli[e, 1])
            if c in wsl:
                node = int(np.argmin(np.abs(wheelset.x - model.elf[e, 4])))
                self.elws[e] = wsl.index(c)
                self.esh[e, 0] = Vm[node * DOF + 1]  # X: longitudinal bending v
                self.esh[e, 1] = Vm[node * DOF + 0]  # Y: axial u
                self.esh[e, 2] = Vm[node * DOF + 3]  # Z: vertical bending w
        # the rails
        t0 = time.perf_counter()
        self.track_fe = {pl: track_plane(track, pl, L) for pl in ("vertical", "lateral")}
        self.track_modes = {pl: fe.modes(rd.track_f_max) for pl, fe in self.track_fe.items()}
        self.t_modes = time.perf_counter() - t0
        tv, tl = self.track_modes["vertical"], self.track_modes["lateral"]
        self.oor = np.ascontiguousarray(np.broadcast_to(oor.resampled(rd.bins), (model.nw, 2, rd.bins)))
        self.oor_source = oor.source
        self.wyn = np.array([wheelset.x[n] for n in wn])  # lateral positions of the wheel nodes (+ right)
        sa = self.sim.arrays
        flex = FlexParts(
            self.wsh,
            self.wyn,
            self.wom,
            rd.wheelset_damping,
            self.esh,
            self.elws,
            RailModes(tv.shapes, 2 * np.pi * tv.f, np.ascontiguousarray(tv.C)),
            RailModes(tl.shapes, 2 * np.pi * tl.f, np.ascontiguousarray(tl.C)),
            tv.h,
            self.oor,
            rd.oor_ramp_m,
        )
        self.arrays = FlexModel(sa.vehicle, sa.track, sa.contact, sa.law, sa.par, flex)
        self.scratch = new_scratch(self.arrays)
        self.layout = K.flex_state(model.nb, model.nw, f.size, tv.n, tl.n)
        self.n_state = self.layout.size
        self.state = np.zeros(self.n_state)
        self.steps = 0  # RK4 steps since the start: the time is steps · dt (rk4.integrate)
        self._static()

    @property
    def t(self) -> float:
        """Time since the start, s."""
        return self.steps * self.rd.dt

    def derivative(self, x=None, t=0.0, record=False):
        x = self.state if x is None else x
        rec = np.zeros(K.flex_record(self.model.nw).size if record else 1)
        dx, st = rk4.derivative(t, x, self.arrays, self.scratch, rec)
        return dx, st, rec

    def _static(self):
        """Static initial state: the modal coordinates take the static response (q = Q/ω²) to the wheel loads
        and axlebox forces of the rigid model's static state, and every body sinks with the rails so that the
        wheel loads stay those of the rigid static state: each wheelset as far as its two wheels need for that
        (secant iterations), each bogie and the car body by the mean of the wheelsets below them."""
        o = self.layout
        m = self.model
        nw, nm = m.nw, self.wom.size
        tv, tl = self.track_modes["vertical"], self.track_modes["lateral"]
        dx, st, rec0 = self.derivative(record=True)  # the rigid static state (all modal coordinates 0)
        if st != K.OK:
            raise InputError(f"rigid–flexible model: the static state is not in contact ({STATUS[st]})")
        for start, n, w in (
            (o.modes, nw * nm, np.tile(self.wom, nw)),
            (o.rail_v, 2 * tv.n, np.tile(2 * np.pi * tv.f, 2)),
            (o.rail_l, 2 * tl.n, np.tile(2 * np.pi * tl.f, 2)),
        ):
            self.state[start : start + n] = dx[start + n : start + 2 * n] / w**2
        # each wheelset's height such that its two wheels carry the rigid static loads again (secant
        # iterations; the rails' deflection and the axle's static bending and camber change the penetration)
        N0 = self._wheel_loads(rec0).sum(axis=1)
        wr = wheel_field(self.derivative(record=True)[2][None], nw, K.W_WR)[0].mean(axis=1)
        zk = np.zeros(nw)
        for k, b in enumerate(m.ws):
            iz = b * K.NQ + 1
            z0, z1 = wr[k], wr[k] + 1e-5
            self.state[iz] = z0
            f0 = self._wheel_loads(self.derivative(record=True)[2])[k].sum() - N0[k]
            for _ in range(30):
                self.state[iz] = z1
                f1 = self._wheel_loads(self.derivative(record=True)[2])[k].sum() - N0[k]
                if abs(f1) < 1e-6 * N0[k] or f1 == f0:
                    break
                z0, z1, f0 = z1, z1 - f1 * (z1 - z0) / (f1 - f0), f1
            zk[k] = self.state[iz]
        wsl = list(m.ws)
        below = {b: [] for b in range(m.nb)}
        for p, c in m.eli[:, :2]:
            if c in wsl:
                below[int(p)].append(zk[wsl.index(c)])
        for b in range(m.nb):
            if b not in m.ws:
                self.state[b * K.NQ + 1] = float(np.mean(below[b])) if below[b] else float(zk.mean())

    def _wheel_loads(self, rec) -> np.ndarray:
        """(wheelset, side) normal load of one record (both patches)."""
        return patch_field(rec[None], self.model.nw, K.R_N)[0].sum(axis=2)

    def run(self, chunk_s: float = 0.05, log=None) -> RFResult:
        rd = self.rd
        T = self.distance / rd.speed
        n_total = int(np.ceil(T / rd.dt))
        nrec = K.flex_record(self.model.nw).size
        rec = np.zeros((n_total // rd.record_every + 2, nrec))
        chunk = max(rd.record_every, int(round(chunk_s / rd.dt)) // rd.record_every * rd.record_every)
        done, j, status = 0, 0, K.OK
        t0 = time.perf_counter()
        while done < n_total:
            n = min(chunk, n_total - done)
            status, steps, made = rk4.integrate(
                self.state, self.steps, n, rd.dt, rd.record_every, rec[j:], self.arrays, self.scratch
            )
            j += made
            done += steps
            self.steps += steps
            if status != K.OK:
                break
            if log is not None:
                log(self.t)
        wall = time.perf_counter() - t0
        reason = "completed" if status == K.OK else f"{STATUS[status]} at t = {self.t:.4f} s"
        meta = dict(
            speed=rd.speed,
            dt=rd.dt,
            revolutions=rd.revolutions,
            settle_m=rd.settle_m,
            wheelset_modes=int(self.wom.size),
            wheelset_f_max=rd.wheelset_f_max,
            track_modes_vertical=int(self.track_modes["vertical"].n),
            track_modes_lateral=int(self.track_modes["lateral"].n),
            track_f_max=rd.track_f_max,
            track_length=float(self.track_fe["vertical"].x[-1]),
            n_state=int(self.n_state),
            oor_file=self.oor_source,
            track_modes_s=self.t_modes,
        )
        return RFResult(
            rec[:j], self.model.nw, self.r0, self.sim.s_start, rd, self.oor, STATUS[status], reason, wall, meta
        )


def circumferential_wear(res: RFResult) -> dict:
    """Radial material loss around every wheel over the configured revolutions after the settling distance.

    Per recorded step and patch the USFD wear rate K(Tγ/A) (µg per m rolled per mm² of contact) gives the
    mass removed, ṁ = K·A·V; it is spread uniformly over the arc of wheel surface that passes the contact
    in that step (rolling angle θ = (s − s0)/r0 + β) and binned around the wheel by exact overlap, over
    exactly ``revolutions`` turns; the depth of a bin is its mass over ρ·(band width 2b)·(arc length).
    Returns wear (nw, 2, bins) m, mass (nw, 2, bins) kg, the rate integral (nw, 2) kg, bin angles (rad)."""
    rd = res.settings
    nb_ = rd.bins
    dth = 2 * np.pi / nb_
    s_rel = res.s - res.s_start
    i0 = int(np.searchsorted(s_rel, rd.settle_m))
    if res.status != "ok" or i0 >= res.t.size - 2:
        raise InputError(f"rigid–flexible run ended early ({res.reason}): no wear can be computed")
    theta = s_rel[:, None] / res.r0 + res.beta  # (n, nw)
    dt = np.diff(res.t)
    N, a, b, tg = (res.patch(j) for j in (K.R_N, K.R_A, K.R_B, K.R_TG))
    A = np.pi * a * b  # m²
    with np.errstate(invalid="ignore", divide="ignore"):
        tga = np.where(A > 0, tg / (A * 1e6), 0.0)
    Kr = usfd_wear_rate(np.clip(np.nan_to_num(tga), 0.0, None))  # µg/(m mm²)
    mdot = np.where(N > 0, Kr * A * 1e6 * res.V[:, None, None, None], 0.0) * 1e-9  # kg/s
    with np.errstate(invalid="ignore", divide="ignore"):
        ddot = np.where(N > 0, mdot / (STEEL_DENSITY * 2 * b), 0.0)  # kg/s / (kg/m³ · m) = m²/s
    mass_step = (mdot[:-1].sum(axis=3)) * dt[:, None, None]  # (n-1, nw, 2)
    dep_step = (ddot[:-1].sum(axis=3)) * dt[:, None, None]
    nw = res.nw
    wear = np.zeros((nw, 2, nb_))
    mass = np.zeros((nw, 2, nb_))
    integral = np.zeros((nw, 2))
    n_edges = int(round(rd.revolutions * nb_))
    for k in range(nw):
        th = theta[:, k]
        e0 = np.ceil(th[i0] / dth)
        edges = (e0 + np.arange(n_edges + 1)) * dth
        if edges[-1] > th[-1]:
            raise InputError("rigid–flexible run too short for the configured revolutions")
        idx = ((e0 + np.arange(n_edges)) % nb_).astype(int)
        for side in range(2):
            for arr, out in ((mass_step[:, k, side], mass), (dep_step[:, k, side], wear)):
                cum = np.concatenate([[0.0], np.cumsum(arr)])  # at th[0..n-1]
                c_edges = np.interp(edges, th, cum)
                np.add.at(out[k, side], idx, np.diff(c_edges))
                if out is mass:  # the rate integral over exactly the revolutions
                    integral[k, side] = c_edges[-1] - c_edges[0]
    wear /= res.r0 * dth
    return dict(wear=wear, mass=mass, integral=integral, theta=dth * (np.arange(nb_) + 0.5))


def radial_deviation(res: RFResult) -> dict:
    """RD and its components from a run: per wheel the largest deviation of the circumferential wear from
    its mean (nm); RD = the largest over the eight wheels; its peak-to-peak, the mean wear depth (nm), the
    initial and final OOR (initial − wear deviation; µm) for the figure."""
    w = circumferential_wear(res)
    dev = w["wear"] - w["wear"].mean(axis=2, keepdims=True)
    rd_wheel = np.abs(dev).max(axis=2) * 1e9  # (nw, 2) nm
    k, side = np.unravel_index(int(np.argmax(rd_wheel)), rd_wheel.shape)
    final = res.oor - dev
    row = {
        "RD": float(rd_wheel.max()),
        "RD_mean": float(rd_wheel.mean()),
        "RD_pp": float((dev.max(axis=2) - dev.min(axis=2)).max() * 1e9),
        "RD_wheel": f"wheelset{k + 1}_{SIDES[side]}",
        "wear_mean_nm": float(w["wear"].mean() * 1e9),
        "oor_initial_um": float(np.abs(res.oor).max() * 1e6),
        "oor_final_um": float(np.abs(final).max() * 1e6),
        "mass_removed_mg": float(w["mass"].sum() * 1e6),
    }
    for kk in range(res.nw):
        for ss in range(2):
            row[f"RD_ws{kk + 1}_{SIDES[ss]}"] = float(rd_wheel[kk, ss])
    return dict(row=row, wear=w, deviation=dev, final=final, worst=(int(k), int(side)))


UNITS = {
    "RD": "nm",
    "RD_mean": "nm",
    "RD_pp": "nm",
    "wear_mean_nm": "nm",
    "oor_initial_um": "µm",
    "oor_final_um": "µm",
    "mass_removed_mg": "mg",
    "rd_wall_time": "s",
    **{f"RD_ws{k}_{s}": "nm" for k in range(1, 5) for s in SIDES},
}
