"""Compiled equations of motion of the rigid–flexible model: the rigid vehicle's bodies
(:mod:`wpfts.dynamics.bodies`) with four flexible wheelsets (normal modes of :mod:`wpfts.flexible.wheelset`
plus a free spin perturbation) on two flexible rails (modes of :mod:`wpfts.flexible.track`, vertical and
lateral), and the wheels' out-of-roundness; integrated by :func:`wpfts.dynamics.rk4.integrate`. State and
record layout: :func:`wpfts.dynamics.layout.flex_state`, :func:`~wpfts.dynamics.layout.flex_record`.

Contact kinematics per wheel (docs/model.md §17): the wheel node's elastic displacement moves the contact
point by (X: v + r φ, Y: u − r θ_w, Z: w) and yaws the wheel by −θ_v (FE axle axis x along the vehicle's
Y, u axial, v/θ_v longitudinal bending, w/θ_w vertical bending, φ torsion about +Y); the rail under the
wheel is displaced by (v_r, w_r) at the contact's track position. The wheel's radius at the contact is the
profile's plus its out-of-roundness Δr(θ) at the rolling angle θ = (s − s0)/r0 + β. The contact forces act
on the rigid wheelset as in the rigid model, on the spin (torque −r0·Fx), on the wheelset modes through
the same kinematic map, and (reversed) on the rail modes; the primary suspension forces act on the modes
at the axlebox nodes.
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
    B_R0,
    B_X,
    DERAILED,
    NQ,
    NR_F,
    NW_F,
    OK,
    P_ACC,
    P_G,
    P_S0,
    P_V0,
    P_YMAX,
    R_A,
    R_B,
    R_TG,
    W_DR,
    W_VR,
    W_WR,
    W_Y,
    flex_record,
    flex_state,
)
from wpfts.dynamics.patch import (
    apply_to_wheelset,
    normal_force,
    patch_geometry,
    record_creep,
    semi_axes,
    slot_present,
    table_row,
    track_frame_force,
)

#: the modes of one rail plane (right and left rail alike): nodal shapes ``shapes[node, 0/1 (displacement,
#: slope), mode]`` on the grid of the parts' ``rail_h``, circular frequencies ω and the modal damping matrix
RailModes = namedtuple("RailModes", "shapes omega damping")

#: the flexible parts: ``wheel_shapes[side, DOF, mode]`` (wheel-node mode shapes), ``wheel_y[side]`` (wheel-node
#: lateral positions, + right), ``wheel_omega[mode]`` (wheelset ω), ``wheel_zeta`` (modal damping ratio),
#: ``axlebox_shapes[element, 3, mode]`` and ``element_wheelset[element]`` (−1: not on a wheelset), the vertical
#: and lateral :class:`RailModes`, the rail node spacing ``rail_h`` (m), ``oor[nw, side, bins]`` (m) and the
#: out-of-roundness fade-in length ``oor_ramp`` (m)
FlexParts = namedtuple(
    "FlexParts",
    "wheel_shapes wheel_y wheel_omega wheel_zeta axlebox_shapes element_wheelset rail_v rail_l rail_h oor oor_ramp",
)

#: the rigid–flexible model: the rigid model's parts (see :class:`wpfts.vehicle.equations.RigidModel`) and
#: the :class:`FlexParts`
FlexModel = namedtuple("FlexModel", "vehicle track contact law par flex")


@njit(cache=True)
def scratch_size(nb, ne, nw, nm, ntv, ntl):
    """Length of the scratch of :func:`rhs` (allocated once per integration, not per evaluation)."""
    return 6 * nb + NQ * nb + 3 * ne + nw + nw * nm + 4 * ntv + 4 * ntl


def new_scratch(model) -> np.ndarray:
    """The scratch of :func:`rhs` for ``model``."""
    f, v = model.flex, model.vehicle
    return np.empty(
        scratch_size(
            v.bodies.shape[0],
            v.elements.shape[0],
            v.wheelsets.shape[0],
            f.wheel_omega.size,
            f.rail_v.omega.size,
            f.rail_l.omega.size,
        )
    )


@njit(cache=True)
def _rail_shape(sh, h, x, phi, dphi):
    """Mode shapes (and slopes) of all rail modes at x into phi, dphi: cubic Hermite interpolation of the
    nodal displacements and slopes ``sh[node, 0/1, mode]`` on the grid x_j = j·h."""
    nn = sh.shape[0]
    e = int(np.floor(x / h))
    if e < 0:
        e = 0
    elif e > nn - 2:
        e = nn - 2
    u = x / h - e
    u2 = u * u
    u3 = u2 * u
    n0, n1, n2, n3 = 1 - 3 * u2 + 2 * u3, h * (u - 2 * u2 + u3), 3 * u2 - 2 * u3, h * (-u2 + u3)
    d0, d1, d2, d3 = (-6 * u + 6 * u2) / h, 1 - 4 * u + 3 * u2, (6 * u - 6 * u2) / h, -2 * u + 3 * u2
    for j in range(sh.shape[2]):
        a0, a1, a2, a3 = sh[e, 0, j], sh[e, 1, j], sh[e + 1, 0, j], sh[e + 1, 1, j]
        phi[j] = n0 * a0 + n1 * a1 + n2 * a2 + n3 * a3
        dphi[j] = d0 * a0 + d1 * a1 + d2 * a2 + d3 * a3


@njit(cache=True, inline="always")
def _wheel_point(x, lay, nw, nm, k, side, wsh, r0):
    """The elastic motion of wheel (k, side) at its contact from the wheelset modes: lateral and vertical
    displacement, longitudinal, lateral and vertical velocity, elastic yaw, camber and camber rate."""
    uy = 0.0
    uz = 0.0
    vx = 0.0
    vy_ = 0.0
    vz = 0.0
    pse = 0.0
    cam = 0.0
    camd = 0.0
    for j in range(nm):
        q = x[lay.modes + k * nm + j]
        qd = x[lay.mode_rates + k * nm + j]
        cx = wsh[side, 1, j] + r0 * wsh[side, 5, j]
        cz = wsh[side, 3, j]
        uy += wsh[side, 0, j] * q
        uz += cz * q
        vx += cx * qd
        vy_ += (wsh[side, 0, j] - r0 * wsh[side, 4, j]) * qd
        vz += cz * qd
        pse -= wsh[side, 2, j] * q
        cam += wsh[side, 4, j] * q
        camd += wsh[side, 4, j] * qd
    return uy, uz, vx, vy_, vz, pse, cam, camd


@njit(cache=True, inline="always")
def _rail_under_wheel(x, o, o_rate, n, side, phi, dphi):
    """One plane's rail displacement under a wheel, its material rate and its slope along the track, from the
    rail modes (positions from x[o], rates from x[o_rate]; right rail then left) and their shapes there."""
    w = 0.0
    wt = 0.0
    wx = 0.0
    for j in range(n):
        w += phi[j] * x[o + side * n + j]
        wt += phi[j] * x[o_rate + side * n + j]
        wx += dphi[j] * x[o + side * n + j]
    return w, wt, wx


@njit(cache=True, inline="always")
def _oor_fade(s, s0, V, ramp):
    """The out-of-roundness fades in over the first ``ramp`` metres (cosine ramp) from the round static
    state: (factor, its time rate)."""
    fac = 1.0
    dfac = 0.0
    if ramp > 0.0:
        ur = (s - s0) / ramp
        if ur < 1.0:
            ur = max(ur, 0.0)
            fac = 0.5 * (1.0 - np.cos(np.pi * ur))
            dfac = 0.5 * np.pi * np.sin(np.pi * ur) / ramp * V
    return fac, dfac


@njit(cache=True, inline="always")
def _radius_deviation(oor, k, side, theta, fac, dfac, Om):
    """Out-of-roundness Δr of wheel (k, side) at rolling angle θ (linear between bins) and its rate."""
    nbins = oor.shape[2]
    uu = (theta / (2 * np.pi)) % 1.0 * nbins
    ii = int(np.floor(uu))
    if ii >= nbins:
        ii = nbins - 1
    ff = uu - ii
    i2 = (ii + 1) % nbins
    dr0 = oor[k, side, ii] + ff * (oor[k, side, i2] - oor[k, side, ii])
    return fac * dr0, fac * (oor[k, side, i2] - oor[k, side, ii]) * nbins / (2 * np.pi) * Om + dfac * dr0


@njit(cache=True, inline="always")
def _axlebox_forces(elforce, flex, Qw, nm):
    """Primary suspension forces on the wheelset modes at the axlebox nodes."""
    esh, elws = flex.axlebox_shapes, flex.element_wheelset
    for e in range(elws.size):
        k = elws[e]
        if k < 0:
            continue
        for j in range(nm):
            Qw[k * nm + j] += (
                elforce[3 * e] * esh[e, 0, j] + elforce[3 * e + 1] * esh[e, 1, j] + elforce[3 * e + 2] * esh[e, 2, j]
            )


@njit(cache=True, inline="always")
def _modal_equations(x, dx, lay, flex, bodies, ws, Qsp, Qw, Qtv, Qtl):
    """The spin perturbations, the wheelset modes (q̈ = Q − 2ζω q̇ − ω² q) and both planes' rail modes."""
    nw = ws.shape[0]
    wom, wzeta = flex.wheel_omega, flex.wheel_zeta
    nm = wom.size
    for k in range(nw):
        dx[lay.spin + k] = x[lay.spin_rate + k]
        dx[lay.spin_rate + k] = Qsp[k] / bodies[ws[k], B_IY]
    for k in range(nw):
        for j in range(nm):
            iq = lay.modes + k * nm + j
            iv = iq + nw * nm
            dx[iq] = x[iv]
            dx[iv] = Qw[k * nm + j] - 2 * wzeta * wom[j] * x[iv] - wom[j] * wom[j] * x[iq]
    _rail_modes(x, dx, lay.rail_v, flex.rail_v.omega, flex.rail_v.damping, Qtv)
    _rail_modes(x, dx, lay.rail_l, flex.rail_l.omega, flex.rail_l.damping, Qtl)


@njit(cache=True, inline="always")
def _rail_modes(x, dx, o, w, C, Q):
    """Modal equations of one plane's rail modes, right then left rail (positions from x[o], rates after
    them): q̈ = Q − C q̇ − ω² q."""
    n = w.size
    for side in range(2):
        v = x[o + 2 * n + side * n : o + 3 * n + side * n]  # this rail's mode rates
        for j in range(n):
            iq = o + side * n + j
            iv = iq + 2 * n
            dx[iq] = x[iv]
            dx[iv] = Q[side * n + j] - w[j] * w[j] * x[iq] - _row_dot(C, j, v)


@njit(cache=True, inline="always")
def _row_dot(A, j, v):
    """Σ_m A[j, m] v[m] in eight interleaved partial sums: eight independent chains of additions instead of one
    (the damping matrix is dense: this product was most of the rigid–flexible right-hand side), in a fixed
    order, so the same bits on every run and machine."""
    n = v.size
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    s4 = 0.0
    s5 = 0.0
    s6 = 0.0
    s7 = 0.0
    n8 = n - n % 8
    for m in range(0, n8, 8):
        s0 += A[j, m] * v[m]
        s1 += A[j, m + 1] * v[m + 1]
        s2 += A[j, m + 2] * v[m + 2]
        s3 += A[j, m + 3] * v[m + 3]
        s4 += A[j, m + 4] * v[m + 4]
        s5 += A[j, m + 5] * v[m + 5]
        s6 += A[j, m + 6] * v[m + 6]
        s7 += A[j, m + 7] * v[m + 7]
    for m in range(n8, n):
        s0 += A[j, m] * v[m]
    return ((s0 + s1) + (s2 + s3)) + ((s4 + s5) + (s6 + s7))


@njit(cache=True, inline="always")
def _scratch_views(scratch, nb, ne, nw, nm, ntv, ntl):
    """The views of the scratch: bodies' work, element forces, generalised forces (spin, wheelset, vertical
    and lateral rail modes; zeroed) and the rail mode shapes and slopes under the current wheelset."""
    o = 6 * nb + NQ * nb
    work = scratch[:o]  # track frames and force slots, set by track_frames
    elforce = scratch[o : o + 3 * ne]  # every entry written by suspension_forces
    o += 3 * ne
    Q = scratch[o : o + nw + nw * nm + 2 * ntv + 2 * ntl]
    Q[:] = 0.0
    o += Q.size
    Qs = (Q[:nw], Q[nw : nw + nw * nm], Q[nw + nw * nm : nw + nw * nm + 2 * ntv], Q[nw + nw * nm + 2 * ntv :])
    shapes = (
        scratch[o : o + ntv],
        scratch[o + ntv : o + 2 * ntv],
        scratch[o + 2 * ntv : o + 2 * ntv + ntl],
        scratch[o + 2 * ntv + ntl : o + 2 * ntv + 2 * ntl],
    )
    return work, elforce, Qs, shapes


@njit(cache=True, inline="always")
def _modal_loads(F, k, side, arms, wsh, phv, phl, Qw, Qtv, Qtl):
    """A patch's force F = (Fx, Fy, Fz) (on the wheel, track frame) as generalised forces on the modes of wheelset
    k at its wheel ``side`` (through the wheel's mode shapes ``wsh``; ``arms`` = (r0, contact radius r, lever
    about the wheel centre)) and, with the opposite sign, on the vertical and lateral rail modes under it
    (shapes ``phv``, ``phl`` at the wheel)."""
    Fx, Fy, Fz = F
    r0, r, lever = arms
    nm, ntv, ntl = wsh.shape[2], phv.size, phl.size
    for j in range(nm):
        Qw[k * nm + j] += (
            Fx * (wsh[side, 1, j] + r0 * wsh[side, 5, j])
            + Fy * (wsh[side, 0, j] - r * wsh[side, 4, j])
            + Fz * (wsh[side, 3, j] + lever * wsh[side, 4, j])
        )
    for j in range(ntv):
        Qtv[side * ntv + j] -= Fz * phv[j]
    for j in range(ntl):
        Qtl[side * ntl + j] -= Fy * phl[j]


@njit(cache=True, inline="always")
def _contacts(x, V, s, model, work, Qs, shapes, rec, record):
    """The contacts of every wheel: forces on the rigid wheelsets (``work``), their spin, their modes and the
    rail modes (``Qs``), recorded with ``record``, and the wheelsets' gyroscopic moments; returns the status.
    One function for the loop: the creep law is called with the law taken out here once."""
    bodies, flex, law = model.vehicle.bodies, model.flex, model.law
    contact, ctab = model.contact, model.contact.table
    Qsp, Qw, Qtv, Qtl = Qs
    phv, phl = shapes[0], shapes[2]
    wsh = flex.wheel_shapes
    nb, nw, nm = bodies.shape[0], model.vehicle.wheelsets.shape[0], flex.wheel_omega.size
    ntv, ntl = flex.rail_v.omega.size, flex.rail_l.omega.size
    nbq = nb * NQ
    lay, rl = flex_state(nb, nw, nm, ntv, ntl), flex_record(nw)
    trk, oor = model.track.table, flex.oor
    fac, dfac = _oor_fade(s, model.par[P_S0], V, flex.oor_ramp)
    for k in range(nw):
        b = model.vehicle.wheelsets[k]
        ib = b * NQ
        sb = s + bodies[b, B_X]
        _rail_shape(flex.rail_v.shapes, flex.rail_h, sb, shapes[0], shapes[1])
        _rail_shape(flex.rail_l.shapes, flex.rail_h, sb, shapes[2], shapes[3])
        if record:
            rec[rl.spin + 2 * k] = x[lay.spin + k]
            rec[rl.spin + 2 * k + 1] = x[lay.spin_rate + k]
        r0 = bodies[b, B_R0]
        betad = x[lay.spin_rate + k]
        yd, zd, phd, ps = x[nbq + ib], x[nbq + ib + 1], x[nbq + ib + 2], x[ib + 4]
        Om = V / r0 + betad
        theta = (s - model.par[P_S0]) / r0 + x[lay.spin + k]  # rolling angle
        y0, yd0, Dz, Dzd, Dp, Dpd, psit = wheelset_on_rails(x, b, s, V, bodies, trk, model.track.ds, work)
        for side in range(2):
            sg_ = 1.0 if side == 0 else -1.0
            # the wheel's elastic motion at its contact, the rails under it and its out-of-roundness there
            uy, uz, vx, vy_, vz, pse, cam, camd = _wheel_point(x, lay, nw, nm, k, side, wsh, r0)
            wr, wrt, wrx = _rail_under_wheel(x, lay.rail_v, lay.rail_v_rates, ntv, side, shapes[0], shapes[1])
            vr, vrt, vrx = _rail_under_wheel(x, lay.rail_l, lay.rail_l_rates, ntl, side, shapes[2], shapes[3])
            dr, drd = _radius_deviation(oor, k, side, theta, fac, dfac, Om)
            yrel = y0 + uy - vr
            yreld = yd0 + vy_ - (vrt + V * vrx)
            Dzs = Dz + uz - wr + dr
            Dzsd = Dzd + vz - (wrt + V * wrx) + drd
            if record:
                q0 = rl.wheel + (k * 2 + side) * NW_F
                rec[q0 + W_WR] = wr
                rec[q0 + W_VR] = vr
                rec[q0 + W_DR] = dr
                rec[q0 + W_Y] = yrel
            if not (abs(yrel) < model.par[P_YMAX]):
                return DERAILED
            i, tt = table_row(yrel, contact.y0, contact.dy, ctab.shape[0])
            if i < 0:
                return DERAILED
            for slot in range(2):
                if not slot_present(ctab, i, side, slot):
                    continue
                gap, gaps, arm, r, cg, sn = patch_geometry(ctab, i, tt, side, slot, contact.dy)
                # the wheel's elastic camber turns it about its own centre (lateral position wheel_y): like
                # the rigid roll, through the contact's lever about that centre and its radius
                lever = sg_ * arm - flex.wheel_y[side]
                delta = cg * (Dzs + sg_ * arm * Dp - gap) - sg_ * sn * r * Dp + cg * lever * cam - sg_ * sn * r * cam
                if delta <= 0.0:
                    continue
                deltad = (
                    cg * (Dzsd + sg_ * arm * Dpd - gaps * yreld)
                    - sg_ * sn * r * Dpd
                    + cg * lever * camd
                    - sg_ * sn * r * camd
                )
                at = (i, tt, side, slot)
                N = normal_force(ctab, contact.damping, at, delta, deltad)
                if N <= 0.0:
                    continue
                a, bb = semi_axes(ctab, at, N)
                xi = (r0 - (r + dr)) / r0 - sg_ * arm * psit / V + (vx - r0 * betad) / V
                vyc = yd - r * phd - V * ps + vy_ - V * pse - vrt
                vzc = zd + sg_ * arm * phd + vz - wrt
                eta = (vyc * cg - sg_ * vzc * sn) / V
                spin = (psit * cg - sg_ * Om * sn) / V
                Fx, Fc, Mc = creep_kernel(law, a, bb, N, law.mu, xi, eta, spin, V)
                Fy, Fz = track_frame_force(Fc, N, sg_, cg, sn)
                apply_to_wheelset(work, 6 * nb + ib, (Fx, Fy, Fz, Mc), sg_, arm, r, cg)
                Qsp[k] -= r0 * Fx
                _modal_loads((Fx, Fy, Fz), k, side, (r0, r, lever), wsh, phv, phl, Qw, Qtv, Qtl)
                if record:
                    q0 = rl.patch + ((k * 2 + side) * 2 + slot) * NR_F
                    record_creep(rec, q0, N, (Fx, Fc, Mc), (xi, eta, spin))
                    rec[q0 + R_A] = a
                    rec[q0 + R_B] = bb
                    rec[q0 + R_TG] = -(Fx * xi + Fc * eta + Mc * spin)
        Iy = bodies[b, B_IY]
        work[6 * nb + ib + 2] -= Iy * (V / r0) * psit
        work[6 * nb + ib + 4] += Iy * (V / r0) * phd
    return OK


@njit(cache=True)
def rhs(t, x, dx, model, scratch, rec, record):
    """Time derivative of the rigid–flexible state into dx; returns a status code; with ``record`` the
    output quantities are written into ``rec``. ``scratch``: of :func:`scratch_size`."""
    bodies, ws, flex, par = model.vehicle.bodies, model.vehicle.wheelsets, model.flex, model.par
    nb, nw, nm = bodies.shape[0], ws.shape[0], flex.wheel_omega.size
    ntv, ntl = flex.rail_v.omega.size, flex.rail_l.omega.size
    lay = flex_state(nb, nw, nm, ntv, ntl)
    V = par[P_V0] + par[P_ACC] * t
    s = par[P_S0] + par[P_V0] * t + 0.5 * par[P_ACC] * t * t
    work, elforce, Qs, shapes = _scratch_views(scratch, nb, model.vehicle.elements.shape[0], nw, nm, ntv, ntl)
    v = model.vehicle
    track_frames(s, bodies, model.track.table, model.track.ds, work)
    suspension_forces(x, V, bodies, v.elements, v.element_data, v.rotational, v.bump_stops, work, elforce)
    _axlebox_forces(elforce, flex, Qs[1], nm)
    if record:
        for q in range(rec.size):
            rec[q] = 0.0
        rec[0] = t
        rec[1] = s
        rec[2] = V
    st = _contacts(x, V, s, model, work, Qs, shapes, rec, record)
    if st != OK:
        return st
    accelerations(x, dx, V, par[P_ACC], par[P_G], bodies, work)
    _modal_equations(x, dx, lay, flex, bodies, ws, Qs[0], Qs[1], Qs[2], Qs[3])
    return OK


rk4.register(FlexModel, rhs)
