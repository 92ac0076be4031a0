"""Compiled equations of motion of the rigid vehicle (numba, ``cache=True``, allocation-free): the bodies of
:mod:`wpfts.dynamics.bodies`, the wheel–rail patches of :mod:`wpfts.dynamics.patch`, integrated by
:func:`wpfts.dynamics.rk4.integrate`. The Python side (:mod:`wpfts.vehicle.model`, :mod:`wpfts.vehicle.simulate`)
packs the model into a :class:`RigidModel`. Equations and sign conventions: ``docs/model.md`` §15.

A wheelset whose pitch kind is PITCH_ROTOR turns in its axle bearings: its pitch slot holds β, its rotation
about the axle beyond the nominal V·t/r0, so that its rotation speed is Ω = V/r0 + β̇.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

from wpfts.contact.creep import creep_kernel
from wpfts.dynamics import rk4
from wpfts.dynamics.bodies import accelerations, suspension_forces, track_frames, wheelset_on_rails
from wpfts.dynamics.layout import (
    B_IY,
    B_PITCH,
    B_R0,
    CT_S,
    DERAILED,
    F_A,
    F_B,
    F_Q,
    F_S,
    F_TG,
    F_Y,
    NF,
    NQ,
    OK,
    P_ACC,
    P_G,
    P_S0,
    P_V0,
    P_VMIN,
    P_YMAX,
    TOO_SLOW,
    rigid_record,
)
from wpfts.dynamics.patch import (
    apply_to_wheelset,
    normal_force,
    patch_geometry,
    record_creep,
    semi_axes,
    slot_present,
    table_row,
    table_value,
    track_frame_force,
)

#: the rigid model: :class:`~wpfts.dynamics.arrays.VehicleArrays`, :class:`~wpfts.dynamics.arrays.TrackTable`,
#: :class:`~wpfts.dynamics.arrays.ContactTable`, :class:`~wpfts.contact.creep.ContactLaw` and the run parameters
#: ``par[NPAR]`` (P_*; the speed and start distance change when a run is rebased)
RigidModel = namedtuple("RigidModel", "vehicle track contact law par")


@njit(cache=True, inline="always")
def _contacts(x, V, s, model, work, rec, record):
    """The wheel–rail contact forces of every wheelset added to its force slots in ``work`` (and recorded),
    with the wheelsets' gyroscopic moments; returns the status (DERAILED when a wheelset leaves the contact
    table). One function for the whole loop: the creep law is called with the law received here."""
    bodies, ws, floor, trk, ctab = (
        model.vehicle.bodies,
        model.vehicle.wheelsets,
        model.vehicle.floor,
        model.track.table,
        model.contact.table,
    )
    contact, law, par, trk_ds = model.contact, model.law, model.par, model.track.ds
    nb, nw = bodies.shape[0], ws.shape[0]
    nbq = nb * NQ
    lay = rigid_record(nb, nw, floor.shape[0])
    for k in range(nw):
        b = ws[k]
        ib = b * NQ
        yrel, yreld, Dz, Dzd, Dp, Dpd, psit = wheelset_on_rails(x, b, s, V, bodies, trk, trk_ds, work)
        if record:
            rec[lay.y_rel + k] = yrel
        if not (abs(yrel) < par[P_YMAX]):
            return DERAILED
        i, tt = table_row(yrel, contact.y0, contact.dy, ctab.shape[0])
        if i < 0:
            return DERAILED
        r0 = bodies[b, B_R0]
        betad = x[nbq + ib + 3] if bodies[b, B_PITCH] > 1.5 else 0.0  # rotation speed beyond V / r0
        Om = V / r0 + betad
        yd, zd, phd, ps = x[nbq + ib], x[nbq + ib + 1], x[nbq + ib + 2], x[ib + 4]
        for side in range(2):
            sg_ = 1.0 if side == 0 else -1.0
            Dzw = Dz + contact.shift[2 * k + side]  # the wheel's height: the wheelset's (a replay's shift)
            for slot in range(2):
                if not slot_present(ctab, i, side, slot):
                    continue
                gap, gaps, arm, r, cg, sn = patch_geometry(ctab, i, tt, side, slot, contact.dy)
                delta = cg * (Dzw + sg_ * arm * Dp - gap) - sg_ * sn * r * Dp
                if delta <= 0.0:
                    continue
                deltad = cg * (Dzd + sg_ * arm * Dpd - gaps * yreld) - sg_ * sn * r * Dpd
                at = (i, tt, side, slot)
                N = normal_force(ctab, contact.damping, at, delta, deltad)
                if N <= 0.0:
                    continue
                a, bb = semi_axes(ctab, at, N)
                xi = (r0 - r) / r0 - r * betad / V - sg_ * arm * psit / V
                vy = yd - r * phd - V * ps
                vz = zd + sg_ * arm * phd
                eta = (vy * cg - sg_ * vz * sn) / V
                spin = (psit * cg - sg_ * Om * sn) / V
                Fx, Fc, Mc = creep_kernel(law, a, bb, N, law.mu, xi, eta, spin, V)
                Fy, Fz = track_frame_force(Fc, N, sg_, cg, sn)
                apply_to_wheelset(work, 6 * nb + ib, (Fx, Fy, Fz, Mc), sg_, arm, r, cg)
                work[6 * nb + ib + 3] -= r * Fx + sg_ * sn * Mc  # torque about the axle, rolling sense
                if record:
                    q = lay.contact + ((k * 2 + side) * 2 + slot) * NF
                    record_creep(rec, q, N, (Fx, Fc, Mc), (xi, eta, spin))
                    rec[q + F_S] = table_value(ctab, i, tt, side, slot, CT_S)
                    rec[q + F_A] = a
                    rec[q + F_B] = bb
                    rec[q + F_TG] = -(Fx * xi + Fc * eta + Mc * spin)
                    rec[q + F_Q] = -Fz
                    rec[q + F_Y] = -Fy
        # gyroscopic moments of the spinning wheelset (spin inertia Iy, angular speed Ω)
        Iy = bodies[b, B_IY]
        work[6 * nb + ib + 2] -= Iy * Om * psit
        work[6 * nb + ib + 4] += Iy * Om * phd
    return OK


@njit(cache=True, inline="always")
def _record_floor(x, dx, V, acc, g, floor, work, rec, lay):
    """Floor accelerations of the car body (body 0) as an accelerometer on the floor measures them, without
    the static 1 g: longitudinal, lateral and vertical, in the car body's frame (no longitudinal DOF: the
    longitudinal one is the imposed acceleration, the pitch acceleration at the floor's height below the
    centre of gravity and the pitch-tilted gravity)."""
    nbq = lay.qd - lay.q
    kap = work[0]
    pht = work[1]
    ac = V * V * kap
    for p in range(floor.shape[0]):
        px, pz = floor[p, 0], floor[p, 2]
        ay = dx[nbq + 0] - dx[nbq + 2] * pz + dx[nbq + 4] * px
        az = dx[nbq + 1] - dx[nbq + 3] * px
        fy = ay + ac * np.cos(pht) - g * np.sin(pht)
        fz = az - ac * np.sin(pht) - g * np.cos(pht)
        ax = acc + dx[nbq + 3] * pz
        rec[lay.floor + 3 * p] = ax - x[3] * fz
        rec[lay.floor + 3 * p + 1] = fy + x[2] * fz
        rec[lay.floor + 3 * p + 2] = fz - x[2] * fy + g


@njit(cache=True)
def rhs(t, x, dx, model, scratch, rec, record):
    """Time derivative of the state x (positions then velocities, NQ per body) into dx. Returns a status
    code; with ``record`` the output quantities of this state are written into ``rec`` (1-D).
    ``scratch``: the bodies' work array (:func:`wpfts.dynamics.bodies.work_size`)."""
    work = scratch
    par, v = model.par, model.vehicle
    bodies = v.bodies
    nb = bodies.shape[0]
    nbq = nb * NQ
    nw = v.wheelsets.shape[0]
    g = par[P_G]
    V = par[P_V0] + par[P_ACC] * t
    s = par[P_S0] + par[P_V0] * t + 0.5 * par[P_ACC] * t * t
    acc = par[P_ACC]
    if V < par[P_VMIN]:
        return TOO_SLOW
    track_frames(s, bodies, model.track.table, model.track.ds, work)
    suspension_forces(x, V, bodies, v.elements, v.element_data, v.rotational, v.bump_stops, work, work[:0])
    lay = rigid_record(nb, nw, v.floor.shape[0])
    if record:
        for k in range(nw * 4 * NF):
            rec[lay.contact + k] = 0.0
    st = _contacts(x, V, s, model, work, rec, record)
    if st != OK:
        return st
    accelerations(x, dx, V, acc, g, bodies, work)
    if record:
        rec[lay.t] = t
        rec[lay.s] = s
        rec[lay.V] = V
        for j in range(2 * nbq):
            rec[lay.q + j] = x[j]
        for j in range(nbq):
            rec[lay.qdd + j] = dx[nbq + j]
        _record_floor(x, dx, V, acc, g, v.floor, work, rec, lay)
    return OK


rk4.register(RigidModel, rhs)
