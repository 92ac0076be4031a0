"""Time-domain runs of the rigid vehicle on the virtual track, and their HDF5 output.

:func:`track_arrays` turns a design layout and irregularities into the track table of the compiled model;
:func:`simulate` integrates the model (fixed-step RK4, compiled) in chunks of one second of simulated time,
so a derailment, a divergence or a caller's stop condition ends the run with a recorded reason;
:func:`write_run` / :func:`read_run` store a run with every channel named and its units.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field

import h5py
import numpy as np
from scipy.interpolate import CubicSpline

from wpfts.contact.creep import MODEL_ID, check_table_nu, contact_law, polach_set
from wpfts.dynamics import layout as K
from wpfts.dynamics import rk4
from wpfts.dynamics.arrays import ContactTable, TrackTable, VehicleArrays
from wpfts.dynamics.bodies import work_size
from wpfts.errors import InputError, StepTooLarge
from wpfts.files import H5_LOCKING, atomic_path
from wpfts.track.irregularities import B_HALF, Irregularities
from wpfts.track.layout import TrackLayout
from wpfts.vehicle.contact_table import WheelRailTable, static_penetration
from wpfts.vehicle.equations import RigidModel
from wpfts.vehicle.model import VehicleModel
from wpfts.vehicle.parameters import G_ACC
from wpfts.vehicle.step_limit import STEP_LIMIT, creep_rate_coefficient, creep_step_summary

CONTACT_FIELDS = ("N", "Fx", "Fy", "Mz", "xi", "eta", "spin", "s_wheel", "a", "b", "Tgamma", "Q", "Y")
CONTACT_UNITS = ("N", "N", "N", "N m", "1", "1", "1/m", "m", "m", "m", "N", "N", "N")
STATUS = K.STATUS


@dataclass(frozen=True)
class TrackInput:
    """The track table of the compiled model (see :class:`wpfts.dynamics.arrays.TrackTable`) and its length."""

    table: np.ndarray
    ds: float
    length: float
    description: str


def track_arrays(
    layout: TrackLayout | None = None,
    irregularities: Irregularities | None = None,
    length: float | None = None,
    ds: float = 0.05,
    ramp_m: float = 100.0,
    ramp_start_m: float = 25.0,
) -> TrackInput:
    """Track table from a layout (default: straight) and irregularities (default: none) over ``length`` m.

    The layout's signs (curvature + to the left) are turned into the model's (Y to the right); the
    irregularities are zero up to ``ramp_start_m`` (longer than the vehicle, which starts there) and fade
    in over the next ``ramp_m`` metres (cosine ramp), so that the run starts in the static equilibrium. The
    irregularities are interpolated by cubic splines onto the
    fine grid ``ds``: the compiled look-up is linear, and a linear interpolation of the coarser irregularity
    grid (0.25 m) has slope kinks that excite the wheelset on its contact stiffness at V/0.25 m (≈ 220 Hz at
    200 km/h; measured: 6 kN RMS of spurious wheel-load noise, gone with the spline).
    """
    if layout is not None:
        L = layout.length if length is None else float(length)
        if L > layout.length + 1e-6:
            raise InputError(f"track run: length {L:.0f} m exceeds the layout's {layout.length:.0f} m")
        kl0, h0 = layout.at([0.0, layout.length])
        if np.any(np.abs(kl0) > 1e-12) or np.any(np.abs(h0) > 1e-9):
            raise InputError(
                "track layout does not close: the track must begin and end on level straight track "
                "(zero curvature and cant), so that the vehicle starts and stops in equilibrium"
            )
    else:
        if length is None or not length > 0:
            raise InputError("track run: a straight track needs a length > 0")
        L = float(length)
    n = int(np.ceil(L / ds)) + 2
    s = np.arange(n) * ds
    tab = np.zeros((n, 7))
    if layout is not None:
        sc = np.minimum(s, layout.length)
        k, _ = layout.at(sc)
        tab[:, 0] = -k
        tab[:, 1] = -layout.cant_angle(sc)
        th = np.concatenate([[0.0], np.cumsum(0.5 * (tab[1:, 0] + tab[:-1, 0]) * ds)])
        tab[:, 2] = th
        tab[:, 3] = np.concatenate([[0.0], np.cumsum(0.5 * (th[1:] + th[:-1]) * ds)])
    desc = "straight" if layout is None else f"layout {layout.length:.0f} m"
    if irregularities is not None:
        irr = irregularities
        if irr.s[-1] < L - 1e-6:
            raise InputError(f"irregularities cover {irr.s[-1]:.0f} m; the run needs {L:.0f} m")
        c = irr.components()
        u = np.clip((s - ramp_start_m) / max(ramp_m, 1e-9), 0.0, 1.0)
        ramp = 0.5 * (1 - np.cos(np.pi * u))
        sc = np.minimum(s, irr.s[-1])
        tab[:, 4] = ramp * CubicSpline(irr.s, c["alignment"])(sc)
        tab[:, 5] = ramp * CubicSpline(irr.s, c["vertical"])(sc)
        tab[:, 6] = ramp * CubicSpline(irr.s, c["cross_level"])(sc) / (2 * B_HALF)
        desc += f", irregularities: {irr.source} (gauge variation not used)"
    return TrackInput(tab, ds, L, desc)


@dataclass
class RunSettings:
    """Numerical and contact settings of a run (SI)."""

    creep_model: str = "table"
    mu: float = 0.3
    G: float = 82e9
    nu: float = 0.28
    traction_bound: str = "parabolic"
    fastsim_grid: tuple[int, int] = (20, 20)
    polach_extension: str | dict | None = None  # Polach 2005 set: 'dry', 'wet' or {kA, kS, mu0, A, B}
    contact_damping: float = 50e3  # N s/m per wheel at the static load (Hunt–Crossley form)
    dt: float = 1e-3
    output_hz: float = 500.0
    y_max: float = 0.0149  # m: lateral displacement beyond which the run counts as derailed (table edge)
    v_min: float = 0.5
    max_creep_step: float = STEP_LIMIT  # largest creep damping rate × dt of a run (RK4 is stable to 2.79)

    def check(self):
        if self.creep_model not in MODEL_ID:
            raise InputError(f"creep model '{self.creep_model}': one of {', '.join(MODEL_ID)}")
        check_table_nu(self.creep_model, self.nu)
        if self.polach_extension is not None:
            if self.creep_model != "polach":
                raise InputError("contact.polach_extension: only with contact.creep_model polach")
            polach_set(self.polach_extension)
        if not (1e-6 <= self.dt <= 2e-3):
            raise InputError(f"vehicle.dt_s = {self.dt!r}: the explicit step must lie in 1e-6 … 2e-3 s")
        if not (self.output_hz * self.dt <= 1.0 and self.output_hz >= 100):
            raise InputError(f"vehicle.output_hz = {self.output_hz!r}: at least 100 Hz and at most 1/dt")
        if not (0 < self.mu < 1.5 and self.G > 0 and 0 <= self.nu < 0.5 and self.contact_damping >= 0):
            raise InputError("contact settings: need 0 < mu < 1.5, G > 0, 0 <= nu < 0.5, damping >= 0")


@dataclass
class RunResult:
    """Recorded channels of a run and how it ended."""

    rec: np.ndarray
    nb: int
    nw: int
    nf: int
    body_names: list[str]
    floor_names: list[str]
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
    def layout(self) -> K.RigidRecord:
        return K.rigid_record(self.nb, self.nw, self.nf)

    def _block(self, o):
        return self.rec[:, o : o + self.nb * K.NQ].reshape(-1, self.nb, K.NQ)

    @property
    def q(self):
        return self._block(self.layout.q)

    @property
    def qd(self):
        return self._block(self.layout.qd)

    @property
    def qdd(self):
        return self._block(self.layout.qdd)

    @property
    def omega(self):
        """(n, wheelset) rotation speed of each wheelset about its axle, rad/s (rolling sense): V/r0 + β̇."""
        ws = np.asarray(self.meta["wheelset_bodies"], int)
        return self.V[:, None] / float(self.meta["r_ref"]) + self.qd[:, ws, 3]

    @property
    def y_rel(self):
        o = self.layout.y_rel
        return self.rec[:, o : o + self.nw]

    def contact(self, name: str) -> np.ndarray:
        """(n, wheelset, side [right, left], patch slot) array of contact field ``name``."""
        j = CONTACT_FIELDS.index(name)
        o = self.layout.contact
        c = self.rec[:, o : o + self.nw * 4 * K.NF].reshape(-1, self.nw, 2, 2, K.NF)
        return c[..., j]

    @property
    def floor_acc(self):
        """(n, position, [longitudinal, lateral, vertical]) floor accelerations, m/s²."""
        o = self.layout.floor
        return self.rec[:, o : o + 3 * self.nf].reshape(-1, self.nf, 3)

    @property
    def fs(self) -> float:
        return float(self.meta["output_hz"])

    def channels(self) -> dict:
        """The run file's datasets: {"group/name": (array, units, file dtype)}. Bodies' states, contact and
        floor channels are stored as float32 (7 significant digits, well past the model's accuracy), time and
        wheelset channels as float64."""
        return {
            "time/t": (self.t, "s", "f8"),
            "time/s": (self.s, "m", "f8"),
            "time/V": (self.V, "m/s", "f8"),
            "bodies/q": (self.q, "m, m, rad, rad, rad", "f4"),
            "bodies/qd": (self.qd, "per s", "f4"),
            "bodies/qdd": (self.qdd, "per s^2", "f4"),
            "wheelsets/y_rel": (self.y_rel, "m", "f8"),
            "wheelsets/omega": (self.omega, "rad/s", "f8"),
            **{f"contact/{k}": (self.contact(k), u, "f4") for k, u in zip(CONTACT_FIELDS, CONTACT_UNITS)},
            **{f"floor/{k}": (self.floor_acc[:, :, j], "m/s^2", "f4") for j, k in enumerate(("ax", "ay", "az"))},
        }

    def stored(self, as_written: bool = False, only=None) -> "StoredRun":
        """The run as :func:`read_run` would return it from its file (same channel names), without the file.
        With ``as_written`` each channel has the file's precision (float32 where the file stores float32), so
        that what is computed from it equals, bit for bit, what is computed from the file read back; else the
        integration's float64. ``only``: just these channels."""
        data = {
            k: np.asarray(a, dtype) if as_written else a
            for k, (a, _, dtype) in self.channels().items()
            if only is None or k in only
        }
        return StoredRun(data, {**self.meta, "status": self.status, "reason": self.reason})

    @property
    def real_time_factor(self) -> float:
        """Simulated time over wall time."""
        return float(self.t[-1] - self.t[0]) / self.wall_time if self.wall_time > 0 and self.t.size else 0.0


def _pars(V0, acc, s0, v_min, y_max):
    """The run parameters ``par[NPAR]`` of the compiled model."""
    par = np.zeros(K.NPAR)
    par[K.P_G] = G_ACC
    par[K.P_V0] = V0
    par[K.P_ACC] = acc
    par[K.P_S0] = s0
    par[K.P_VMIN] = v_min
    par[K.P_YMAX] = y_max
    return par


def run_law(settings: RunSettings):
    """The compiled creep law of ``settings`` (with Polach's 2005 extension, its own μ0 at zero slip
    velocity replaces μ)."""
    ext = settings.polach_extension
    return contact_law(
        settings.creep_model,
        settings.mu,
        settings.G,
        settings.nu,
        settings.fastsim_grid,
        settings.traction_bound,
        polach_set(ext) if ext else None,
    )


class Simulation:
    """A model on a track with its contact table, ready to integrate; the state can be set and stepped."""

    def __init__(
        self,
        model: VehicleModel,
        wrt: WheelRailTable,
        track: TrackInput,
        speed: float,
        accel: float = 0.0,
        settings: RunSettings | None = None,
        s_start: float | None = None,
    ):
        self.settings = settings or RunSettings()
        self.settings.check()
        if not speed > self.settings.v_min:
            raise InputError(f"vehicle speed {speed!r} m/s must be > {self.settings.v_min} m/s")
        self.model, self.wrt, self.track = model, wrt, track
        self.bodies = model.bodies.copy()
        self.bodies[model.ws, K.B_R0] = wrt.r_ref
        self.dz0 = static_penetration(wrt, model.wheel_load)
        self.bodies[model.ws, K.B_APPROACH] = self.dz0
        x = model.bodies[:, K.B_X]
        self.s_start = float(-x.min() + 1.0) if s_start is None else float(s_start)
        self.available = track.length - 1.0 - x.max() - self.s_start
        if self.available <= 0:
            raise InputError(f"track of {track.length:.0f} m is too short for the vehicle")
        alpha = self.settings.contact_damping / model.wheel_load
        # derailment bound: the configured one, inside the table's lateral range
        self.y_max = min(self.settings.y_max, abs(wrt.y[0]) - wrt.dy, wrt.y[-1] - wrt.dy)
        self.par = _pars(speed, accel, self.s_start, self.settings.v_min, self.y_max)
        self.law = run_law(self.settings)
        self.arrays = RigidModel(
            VehicleArrays(self.bodies, model.ws, model.eli, model.elf, model.rof, model.bump, model.floor),
            TrackTable(track.table, track.ds),
            ContactTable(wrt.ctab, wrt.y0, wrt.dy, alpha, np.zeros(2 * model.nw)),
            self.law,
            self.par,
        )
        self.work = np.empty(work_size(model.nb))
        self.creep_rate = creep_rate_coefficient(model, wrt, self.settings)
        self.state = np.zeros(2 * model.nb * K.NQ)
        self.compile_s = 0.0  # wall time of the last run's kernel warm-up (compilation or cache load)
        self.steps = 0  # RK4 steps since the time origin: the time is steps · dt (rk4.integrate)
        self.rec_every = max(1, int(round(1.0 / (self.settings.output_hz * self.settings.dt))))
        self._settle()

    def _settle(self):
        """Static approach of the wheelsets including the spin creep forces of the centred running state
        (secant iterations on the first wheelset's vertical acceleration), so the run starts at rest."""
        nbq = self.model.nb * K.NQ
        iz = nbq + self.model.ws[0] * K.NQ + 1

        def zacc(dz):
            self.bodies[self.model.ws, K.B_APPROACH] = dz
            return self.derivative(np.zeros_like(self.state), 0.0)[0][iz]

        x0, x1 = self.dz0, self.dz0 * 1.001
        f0, f1 = zacc(x0), zacc(x1)
        for _ in range(30):
            if f1 == f0 or abs(f1) < 1e-10:
                break
            x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
            f1 = zacc(x1)
        self.dz0 = x1
        self.bodies[self.model.ws, K.B_APPROACH] = x1

    @property
    def t(self) -> float:
        """Time since the origin (the start, or the last :meth:`rebase`), s."""
        return self.steps * self.settings.dt

    @property
    def record_size(self) -> int:
        return K.rigid_record(self.model.nb, self.model.nw, self.model.floor.shape[0]).size

    def derivative(self, x=None, t=None, record: bool = False):
        x = self.state if x is None else np.asarray(x, float)
        rec = np.zeros(self.record_size if record else 1)
        dx, st = rk4.derivative(self.t if t is None else t, x, self.arrays, self.work, rec)
        return (dx, st, rec) if record else (dx, st)

    def rebase(self, speed: float, accel: float = 0.0) -> None:
        """Continue from the current state at ``speed`` (m/s) and ``accel``: the time origin moves to now and
        the distance run so far is kept (for constant-speed runs started from a decelerating one's state)."""
        if not speed > self.settings.v_min:
            raise InputError(f"vehicle speed {speed!r} m/s must be > {self.settings.v_min} m/s")
        s_now = self.par[K.P_S0] + self.par[K.P_V0] * self.t + 0.5 * self.par[K.P_ACC] * self.t**2
        self.available -= s_now - self.par[K.P_S0]
        self.par[K.P_S0], self.par[K.P_V0], self.par[K.P_ACC] = s_now, speed, accel
        self.s_start = float(s_now)
        self.steps = 0

    def _check_step(self, v_lowest: float) -> None:
        """Refuse a run whose lowest speed makes the fixed step too large for the creep forces."""
        dt, lim = self.settings.dt, self.settings.max_creep_step
        rate = self.creep_rate / v_lowest
        if rate * dt > lim:
            raise StepTooLarge(
                f"vehicle.dt_s = {dt:g} s is too large for a run down to {v_lowest * 3.6:.1f} km/h: the creep forces "
                f"damp the wheelsets at {rate:.0f} 1/s there and the explicit RK4 step needs rate × dt <= {lim:g}; "
                f"use vehicle.dt_s <= {lim / rate:.2g} s, or run above {self.creep_rate * dt / lim * 3.6:.1f} km/h"
            )

    def distance_to_time(self, distance: float) -> float:
        V0, a = self.par[K.P_V0], self.par[K.P_ACC]
        if a == 0:
            return distance / V0
        disc = V0 * V0 + 2 * a * distance
        if disc <= 0:  # decelerates to a stop first
            return -V0 / a
        return (-V0 + np.sqrt(disc)) / a

    def run(
        self, distance: float | None = None, chunk_s: float = 1.0, stop=None, log=None, duration: float | None = None
    ) -> RunResult:
        """Integrate over ``distance`` m from the start (default: to the end of the track), or, with
        ``duration``, for that many seconds from the current time (a run continued in segments).
        ``stop(result_so_far)`` may return a reason string to end the run early (checked after every chunk)."""
        st_ = self.settings
        if duration is not None:
            T = float(duration)
            s_end = self.s_start + self.par[K.P_V0] * (self.t + T) + 0.5 * self.par[K.P_ACC] * (self.t + T) ** 2
            if s_end - self.s_start > self.available + 1e-6:
                raise InputError(f"run to {s_end:.0f} m exceeds the {self.available:.0f} m the track allows")
        else:
            dist = self.available if distance is None else float(distance)
            if dist > self.available + 1e-6:
                raise InputError(f"run distance {dist:.0f} m exceeds the {self.available:.0f} m the track allows")
            T = self.distance_to_time(dist)
        self._check_step(
            max(
                min(self.par[K.P_V0] + self.par[K.P_ACC] * (self.t + T), self.par[K.P_V0] + self.par[K.P_ACC] * self.t),
                st_.v_min,
            )
        )
        rec_every = self.rec_every
        n_total = int(np.floor(T / st_.dt))
        nrec = self.record_size
        rec = np.zeros((n_total // rec_every + 2, nrec))
        self.planned_records = rec.shape[0]  # at least the samples the whole run records (a stop callback's bound)
        chunk = max(rec_every, int(round(chunk_s / st_.dt)) // rec_every * rec_every)
        done, j, status, reason = 0, 0, K.OK, "completed"
        self.compile_s = self._warm_up(rec)
        t0 = time.perf_counter()
        while done < n_total:
            n = min(chunk, n_total - done)
            status, steps, made = rk4.integrate(
                self.state, self.steps, n, st_.dt, rec_every, rec[j:], self.arrays, self.work
            )
            j += made
            done += steps
            self.steps += steps
            if status != K.OK:
                break
            if stop is not None:
                why = stop(self._result(rec[:j], time.perf_counter() - t0, "ok", ""))
                if why:
                    reason = str(why)
                    break
            if log is not None:
                log(self.t, self.s_start + self.par[K.P_V0] * self.t + 0.5 * self.par[K.P_ACC] * self.t**2)
        wall = time.perf_counter() - t0
        if status == K.DERAILED:
            o = K.rigid_record(self.model.nb, self.model.nw, self.model.floor.shape[0]).y_rel
            yr = rec[max(j - 1, 0), o : o + self.model.nw]
            reason = (
                f"derailed at t = {self.t:.3f} s: a wheelset's lateral displacement relative to the rails "
                f"left the contact table (|y| > {self.y_max * 1e3:.1f} mm; last recorded "
                f"{np.round(yr * 1e3, 2).tolist()} mm)"
            )
        elif status == K.DIVERGED:
            reason = f"diverged at t = {self.t:.3f} s: the state became non-finite (step {st_.dt:g} s too large?)"
        elif status == K.TOO_SLOW:
            reason = f"stopped at t = {self.t:.3f} s: speed fell below {st_.v_min} m/s"
        res = self._result(rec[:j], wall, STATUS[status], reason)
        res.meta.update(creep_step_summary(res, self.model, self.wrt, st_))  # the step limit over the run, §15
        return res

    def _warm_up(self, rec) -> float:
        """Compile the integrator (or load it from numba's cache) before the clock starts: a call of zero
        steps. Returns its wall time, s (microseconds when this process has it already), so that the run's wall
        time and real-time factor are the integration's alone."""
        t0 = time.perf_counter()
        rk4.integrate(self.state.copy(), self.steps, 0, self.settings.dt, self.rec_every, rec, self.arrays, self.work)
        return time.perf_counter() - t0

    def _result(self, rec, wall, status, reason):
        m = self.model
        meta = dict(
            output_hz=1.0 / (self.rec_every * self.settings.dt),
            dt=self.settings.dt,
            creep_model=self.settings.creep_model,
            mu=self.settings.mu,
            speed0=float(self.par[K.P_V0]),
            accel=float(self.par[K.P_ACC]),
            s_start=self.s_start,
            static_approach=self.dz0,
            wheel_load=m.wheel_load,
            r_ref=self.wrt.r_ref,
            track=self.track.description,
            contact_damping=self.settings.contact_damping,
            body_x=m.bodies[:, K.B_X].tolist(),
            wheelset_bodies=m.ws.tolist(),
            compile_s=self.compile_s,
            **{f"table_{k}": str(v) for k, v in self.wrt.meta.items()},
        )
        return RunResult(rec, m.nb, m.nw, m.floor.shape[0], m.names, m.floor_names, status, reason, wall, meta)


# ----------------------------------------------------------------------------------------- files
def write_run(res: RunResult, path: str | os.PathLike, attrs: dict | None = None) -> None:
    """Write a run to HDF5: time, bodies, wheelsets, contact (n, wheelset, side, patch) and floor groups
    (:meth:`RunResult.channels`), every dataset gzip level 1 with shuffle, which MATLAB, HDFView and h5dump
    read."""
    group_attrs = {
        "bodies": {
            "names": res.body_names,
            "coordinates": ["y", "z", "roll", "pitch", "yaw"],
            "pitch_of_wheelsets": "rotation about the axle beyond V t / r0 (rolling sense)",
        },
        "wheelsets": {
            "description": "y_rel: lateral displacement relative to the rails (+ right); omega: rotation "
            "speed about the axle (rolling sense); front to rear"
        },
        "contact": {
            "layout": "(sample, wheelset front to rear, side [right, left], patch slot [0, 1])",
            "convention": "forces on the wheel in the contact plane (Fx, Fy, Mz); Q, Y the wheel's force "
            "on the rail in the track frame (Q + down, Y + right); Tgamma = frictional "
            "work per distance, frictional power = Tgamma * V",
        },
        "floor": {"positions": res.floor_names},
    }
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w", locking=H5_LOCKING) as f:
            for key, (data, units, dtype) in res.channels().items():
                d = f.create_dataset(
                    key, data=np.asarray(data, dtype=dtype), compression="gzip", compression_opts=1, shuffle=True
                )
                d.attrs["units"] = units
            for g, ga in group_attrs.items():
                f[g].attrs.update(ga)
            for k, v in {**res.meta, **(attrs or {})}.items():
                f.attrs[k] = v
            f.attrs["status"] = res.status
            f.attrs["reason"] = res.reason
            f.attrs["wall_time_s"] = res.wall_time
            f.attrs["real_time_factor"] = res.real_time_factor


@dataclass
class StoredRun:
    """A run read back from HDF5: ``data[group/name]`` arrays and the file's attributes."""

    data: dict
    attrs: dict

    def __getitem__(self, key):
        return self.data[key]


def read_run(path: str | os.PathLike, required=(), only=None) -> StoredRun:
    """Read a track run; ``required`` channel names ('group/name') that are missing raise InputError. With
    ``only`` (channel names), just those channels are read (those missing raise InputError too); the
    attributes are always read."""
    if only is not None:
        required = tuple(required) + tuple(only)
    try:
        with h5py.File(path, "r", locking=H5_LOCKING) as f:
            data = {}
            for gname, g in f.items():
                for name, d in g.items():
                    if only is None or f"{gname}/{name}" in only:
                        data[f"{gname}/{name}"] = d[()]
                data.update({f"{gname}@{k}": v for k, v in g.attrs.items()})
            attrs = dict(f.attrs)
    except OSError as e:
        raise InputError(f"track run '{path}': cannot be read ({e})") from e
    missing = [r for r in required if r not in data]
    if missing:
        raise InputError(f"track run '{path}': missing channel(s) {', '.join(missing)}")
    return StoredRun(data, attrs)
