"""Compiled equations of motion of the rigid vehicle and their fixed-step RK4 integration.

Everything here is numba-compiled (``cache=True``) and allocation-free in the time loop; the Python side
(:mod:`wpfts.vehicle.model`, :mod:`wpfts.vehicle.simulate`) packs the model into the arrays below.
Equations and sign conventions: ``docs/model.md`` §15 (track frame: X forward, Y right, Z down; forces
on the wheel; small rotations φ roll about X, χ pitch about Y, ψ yaw about Z).

Arrays
------
``bodies[nb, 10]``: mass, Ix, Iy, Iz, x offset ahead of the car-body centre, CG height above rail, constant
external vertical force (N, + down), pitch (PITCH_FIXED, PITCH_FREE, or PITCH_ROTOR: a wheelset turning in its
axle bearings, whose pitch slot holds β, its rotation angle about the axle in the rolling sense beyond the
nominal V·t/r0, so that its rotation speed is Ω = V/r0 + β̇; the suspension neither sees β nor acts on it),
reference rolling radius (wheelsets, else 0), static approach of the wheelset on the rails (m; the
wheelset's z is measured from its static equilibrium).
``ws[nw]``: body index of each wheelset (front to rear).
``eli[ne, 4]``: parent, child, kind (0 linear spring–damper, 1 lateral bump stop), longitudinal-yaw-only flag.
``elf[ne, 15]``: parent attachment (3), child attachment (3) relative to each body's CG in its own frame,
stiffness (3), damping (3), preload on the child (3, parent frame).
``rof[nr, 6]``: parent, child, roll stiffness, yaw stiffness, roll damping, yaw damping.
``bump[nb, 2]``: bump-stop table (deflection, force), symmetric in lateral deflection.
``trk[n, 7]``: track on a uniform grid of step ``trk_ds`` from s = 0: curvature (1/m, + to the right), cant
angle (rad, + lowers the right rail), heading θ, centreline lateral position Yc (fixed frame, small angle),
alignment (m, + right), vertical irregularity (m, + down), cross-level angle (rad, + right rail lower);
derivatives along s are the slopes of the linear look-up.
``ctab[ny, 2, 2, NCT]``: wheel–rail table per lateral displacement (uniform from ``ct_y0`` step ``ct_dy``),
side (0 right, 1 left), patch slot; columns CT_* (CT_GAP: the patch's rigid height, + down, relative to
the centred wheelset's; the table is at zero roll relative to the rails).
``par``: scalar parameters, indices P_*.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from wpfts.contact.creep import creep_kernel

# ---------------------------------------------------------------- layout constants
NQ = 5  # coordinates per body: y, z, roll, pitch, yaw
# contact table columns
CT_PRESENT, CT_GAP, CT_ARM, CT_R, CT_COS, CT_SIN, CT_KH, CT_A1, CT_B1, CT_S = range(10)
NCT = 10
# scalar parameters
(P_G, P_V0, P_ACC, P_S0, P_MU, P_GMOD, P_NU, P_MODEL, P_NX, P_NY, P_BOUND, P_EXT, P_HC_ALPHA, P_VMIN,
 P_YMAX) = range(15)
NPAR = 15
# recorded contact fields, per wheelset, side, patch
(F_N, F_FX, F_FY, F_MZ, F_XI, F_ETA, F_SPIN, F_S, F_A, F_B, F_TG, F_Q, F_Y) = range(13)
NF = 13
# status codes
OK, DERAILED, DIVERGED, TOO_SLOW = 0, 1, 2, 3
# pitch kinds of a body (bodies[:, 7])
PITCH_FIXED, PITCH_FREE, PITCH_ROTOR = 0, 1, 2


@njit(cache=True)
def _lookup(tab, ds, s, col):
    """Linear interpolation of column ``col`` of a uniform table at s: (value, slope)."""
    u = s / ds
    i = int(np.floor(u))
    n = tab.shape[0]
    if i < 0:
        i = 0
    elif i > n - 2:
        i = n - 2
    t = u - i
    v0 = tab[i, col]
    v1 = tab[i + 1, col]
    return v0 + t * (v1 - v0), (v1 - v0) / ds


@njit(cache=True, inline="always")
def table_value(ctab, i, tt, side, slot, col):
    """Column ``col`` of a patch slot, linearly interpolated between table rows i and i + 1 (fraction tt)."""
    return ctab[i, side, slot, col] + tt * (ctab[i + 1, side, slot, col] - ctab[i, side, slot, col])


@njit(cache=True, inline="always")
def patch_geometry(ctab, i, tt, side, slot, ct_dy):
    """A patch slot's rigid gap and its slope along y, lateral arm, rolling radius and the unit contact-angle
    cosine and sine, interpolated in the table."""
    gap = table_value(ctab, i, tt, side, slot, CT_GAP)
    gaps = (ctab[i + 1, side, slot, CT_GAP] - ctab[i, side, slot, CT_GAP]) / ct_dy
    arm = table_value(ctab, i, tt, side, slot, CT_ARM)
    r = table_value(ctab, i, tt, side, slot, CT_R)
    cg = table_value(ctab, i, tt, side, slot, CT_COS)
    sn = table_value(ctab, i, tt, side, slot, CT_SIN)
    nn = np.sqrt(cg * cg + sn * sn)
    return gap, gaps, arm, r, cg / nn, sn / nn


@njit(cache=True)
def rec_size(nb, nw, nf):
    return 3 + 3 * nb * NQ + nw + nw * 4 * NF + 3 * nf


@njit(cache=True, inline="always")
def _frames(s, bodies, trk, trk_ds, work):
    """Track frame of every body at distance s into work[6 b: 6 b + 6] (curvature, cant, heading, Yc,
    cant rate, curvature rate) and zeroed force slots work[6 nb + NQ b: …]."""
    nb = bodies.shape[0]
    fo = 6 * nb
    for b in range(nb):
        sb = s + bodies[b, 4]
        work[6 * b + 0], work[6 * b + 5] = _lookup(trk, trk_ds, sb, 0)
        work[6 * b + 1], work[6 * b + 4] = _lookup(trk, trk_ds, sb, 1)
        work[6 * b + 2], _ = _lookup(trk, trk_ds, sb, 2)
        work[6 * b + 3], _ = _lookup(trk, trk_ds, sb, 3)
        for j in range(NQ):
            work[fo + NQ * b + j] = 0.0


@njit(cache=True, inline="always")
def _suspension(x, V, bodies, eli, elf, rof, bump, work, elforce):
    """Forces and moments of the suspension elements on the bodies, added into work's force slots; with
    ``elforce`` of three entries per element, each element's force on its child (x, y, z; parent frame) is kept
    there (an empty array: nothing kept)."""
    nb = bodies.shape[0]
    nbq = nb * NQ
    fo = 6 * nb
    keep = elforce.size == 3 * eli.shape[0]
    for e in range(eli.shape[0]):
        P = eli[e, 0]
        C = eli[e, 1]
        kind = eli[e, 2]
        yawonly = eli[e, 3]
        pPx, pPy, pPz = elf[e, 0], elf[e, 1], elf[e, 2]
        pCx, pCy, pCz = elf[e, 3], elf[e, 4], elf[e, 5]
        iP = P * NQ
        iC = C * NQ
        yP, zP, fP, cP, sP = x[iP], x[iP + 1], x[iP + 2], x[iP + 3], x[iP + 4]
        vyP, vzP, wfP, wcP, wsP = x[nbq + iP], x[nbq + iP + 1], x[nbq + iP + 2], x[nbq + iP + 3], x[nbq + iP + 4]
        yC, zC, fC, cC, sC = x[iC], x[iC + 1], x[iC + 2], x[iC + 3], x[iC + 4]
        vyC, vzC, wfC, wcC, wsC = x[nbq + iC], x[nbq + iC + 1], x[nbq + iC + 2], x[nbq + iC + 3], x[nbq + iC + 4]
        rotP = bodies[P, 7] > 1.5  # a wheelset's rotation about its axle: not a suspension coordinate
        rotC = bodies[C, 7] > 1.5
        if rotP:
            cP = 0.0
            wcP = 0.0
        if rotC:
            cC = 0.0
            wcC = 0.0
        # attachment displacements u = (y, z) + θ × p (small rotations), and their rates
        if yawonly == 1:
            uPx = -sP * pPy
            vPx = -wsP * pPy
            uCx = -sC * pCy
            vCx = -wsC * pCy
        else:
            uPx = cP * pPz - sP * pPy
            vPx = wcP * pPz - wsP * pPy
            uCx = cC * pCz - sC * pCy
            vCx = wcC * pCz - wsC * pCy
        uPy = yP + sP * pPx - fP * pPz
        uPz = zP + fP * pPy - cP * pPx
        vPy = vyP + wsP * pPx - wfP * pPz
        vPz = vzP + wfP * pPy - wcP * pPx
        uCy = yC + sC * pCx - fC * pCz
        uCz = zC + fC * pCy - cC * pCx
        vCy = vyC + wsC * pCx - wfC * pCz
        vCz = vzC + wfC * pCy - wcC * pCx
        # the child's track frame seen from the parent's: lateral offset, yaw and roll (cant) differences
        dsCP = bodies[C, 4] - bodies[P, 4]
        kP, thP, YP = work[6 * P], work[6 * P + 2], work[6 * P + 3]
        kC, thC, YC = work[6 * C], work[6 * C + 2], work[6 * C + 3]
        Dy = YC - YP - thP * dsCP
        Dth = thC - thP
        Dph = work[6 * C + 1] - work[6 * P + 1]
        Dyd = V * (thC - thP - kP * dsCP)
        Dthd = V * (kC - kP)
        Dphd = V * (work[6 * C + 4] - work[6 * P + 4])
        qz = pCz - bodies[C, 5]  # attachment height relative to the child's frame origin (rail level)
        dX = uCx - Dth * pCy - uPx
        dY = uCy + Dy + Dth * pCx - Dph * qz - uPy
        dZ = uCz + Dph * pCy - uPz
        dXd = vCx - Dthd * pCy - vPx
        dYd = vCy + Dyd + Dthd * pCx - Dphd * qz - vPy
        dZd = vCz + Dphd * pCy - vPz
        if kind == 0:
            Fx = -elf[e, 6] * dX - elf[e, 9] * dXd + elf[e, 12]
            Fy = -elf[e, 7] * dY - elf[e, 10] * dYd + elf[e, 13]
            Fz = -elf[e, 8] * dZ - elf[e, 11] * dZd + elf[e, 14]
        else:  # lateral bump stop: force table beyond the clearance, symmetric
            ad = abs(dY)
            f = 0.0
            nbt = bump.shape[0]
            if ad > bump[0, 0]:
                if ad >= bump[nbt - 1, 0]:
                    f = bump[nbt - 1, 1] + (ad - bump[nbt - 1, 0]) * (bump[nbt - 1, 1] - bump[nbt - 2, 1]) / (
                        bump[nbt - 1, 0] - bump[nbt - 2, 0])
                else:
                    for k in range(nbt - 1):
                        if ad < bump[k + 1, 0]:
                            f = bump[k, 1] + (ad - bump[k, 0]) * (bump[k + 1, 1] - bump[k, 1]) / (
                                bump[k + 1, 0] - bump[k, 0])
                            break
            Fx = 0.0
            Fz = 0.0
            Fy = -f if dY > 0 else f
        if keep:
            elforce[3 * e] = Fx
            elforce[3 * e + 1] = Fy
            elforce[3 * e + 2] = Fz
        # forces and moments (displaced attachment points, so preloads give the gravitational stiffness)
        rx = pCx + (cC * pCz - sC * pCy)
        ry = pCy + (sC * pCx - fC * pCz)
        rz = pCz + (fC * pCy - cC * pCx)
        o = fo + iC
        work[o] += Fy
        work[o + 1] += Fz
        work[o + 2] += ry * Fz - rz * Fy
        if not rotC:
            work[o + 3] += rz * Fx - rx * Fz
        work[o + 4] += rx * Fy - ry * Fx
        rx = pPx + (cP * pPz - sP * pPy)
        ry = pPy + (sP * pPx - fP * pPz)
        rz = pPz + (fP * pPy - cP * pPx)
        o = fo + iP
        work[o] -= Fy
        work[o + 1] -= Fz
        work[o + 2] -= ry * Fz - rz * Fy
        if not rotP:
            work[o + 3] -= rz * Fx - rx * Fz
        work[o + 4] -= rx * Fy - ry * Fx
    # rotational elements (anti-roll bar, secondary yaw stiffness)
    for e in range(rof.shape[0]):
        P = int(rof[e, 0])
        C = int(rof[e, 1])
        iP = P * NQ
        iC = C * NQ
        Dth = work[6 * C + 2] - work[6 * P + 2]
        Dph = work[6 * C + 1] - work[6 * P + 1]
        Dthd = V * (work[6 * C] - work[6 * P])
        Dphd = V * (work[6 * C + 4] - work[6 * P + 4])
        Mx = -rof[e, 2] * (x[iC + 2] + Dph - x[iP + 2]) - rof[e, 4] * (x[nbq + iC + 2] + Dphd - x[nbq + iP + 2])
        Mz = -rof[e, 3] * (x[iC + 4] + Dth - x[iP + 4]) - rof[e, 5] * (x[nbq + iC + 4] + Dthd - x[nbq + iP + 4])
        work[fo + iC + 2] += Mx
        work[fo + iC + 4] += Mz
        work[fo + iP + 2] -= Mx
        work[fo + iP + 4] -= Mz


@njit(cache=True, inline="always")
def _accelerations(x, dx, V, acc, g, bodies, work):
    """Rigid-body accelerations from the forces in work (gravity, centripetal and track-frame terms); a
    rotor's pitch slot (β) takes its axle torque less the nominal rotation's own acceleration (acc / r0)."""
    nb = bodies.shape[0]
    nbq = nb * NQ
    fo = 6 * nb
    for b in range(nb):
        m = bodies[b, 0]
        kap = work[6 * b]
        pht = work[6 * b + 1]
        ac = V * V * kap
        ib = b * NQ
        o = fo + ib
        Fy = work[o] + m * (g * np.sin(pht) - ac * np.cos(pht))
        Fz = work[o + 1] + m * (g * np.cos(pht) + ac * np.sin(pht)) + bodies[b, 6]
        Mz = work[o + 4] - bodies[b, 3] * (V * V * work[6 * b + 5] + acc * kap)
        for j in range(NQ):
            dx[ib + j] = x[nbq + ib + j]
        dx[nbq + ib] = Fy / m
        dx[nbq + ib + 1] = Fz / m
        dx[nbq + ib + 2] = work[o + 2] / bodies[b, 1]
        if bodies[b, 7] > 1.5:  # rotor: Ω̇ = torque / Iy and Ω = V/r0 + β̇
            dx[nbq + ib + 3] = work[o + 3] / bodies[b, 2] - acc / bodies[b, 8]
        elif bodies[b, 7] > 0.5:
            dx[nbq + ib + 3] = work[o + 3] / bodies[b, 2]
        else:
            dx[ib + 3] = 0.0
            dx[nbq + ib + 3] = 0.0
        dx[nbq + ib + 4] = Mz / bodies[b, 3]


@njit(cache=True)
def rhs(t, x, dx, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0, ct_dy, par, polach_par,
        ktab, floor, work, rec, record):
    """Time derivative of the state x (positions then velocities, NQ per body) into dx. Returns a status
    code; with ``record`` the output quantities of this state are written into ``rec`` (1-D)."""
    nb = bodies.shape[0]
    nbq = nb * NQ
    g = par[P_G]
    V = par[P_V0] + par[P_ACC] * t
    s = par[P_S0] + par[P_V0] * t + 0.5 * par[P_ACC] * t * t
    acc = par[P_ACC]
    status = OK
    if V < par[P_VMIN]:
        return TOO_SLOW
    # work: per body [kappa, phit, theta, Yc, dphit, dkappa] then forces (NQ) per body
    fo = 6 * nb
    _frames(s, bodies, trk, trk_ds, work)
    _suspension(x, V, bodies, eli, elf, rof, bump, work, work[:0])
    # ------------------------------------------------------------ wheel–rail contacts
    ny = ctab.shape[0]
    nw = ws.shape[0]
    nf = floor.shape[0]
    rc = 3 + 3 * nbq + nw  # first contact field in rec
    if record:
        for k in range(nw * 4 * NF):
            rec[rc + k] = 0.0
    alpha = par[P_HC_ALPHA]
    for k in range(nw):
        b = ws[k]
        ib = b * NQ
        sb = s + bodies[b, 4]
        yi, dyi = _lookup(trk, trk_ds, sb, 4)
        zi, dzi = _lookup(trk, trk_ds, sb, 5)
        ri, dri = _lookup(trk, trk_ds, sb, 6)
        kap = work[6 * b]
        y, z, ph, ps = x[ib], x[ib + 1], x[ib + 2], x[ib + 4]
        yd, zd, phd, psd = x[nbq + ib], x[nbq + ib + 1], x[nbq + ib + 2], x[nbq + ib + 4]
        yrel = y - yi
        if record:
            rec[3 + 3 * nbq + k] = yrel
        if not (abs(yrel) < par[P_YMAX]):
            return DERAILED
        u = (yrel - ct_y0) / ct_dy
        i = int(np.floor(u))
        if i < 0 or i > ny - 2:
            return DERAILED
        tt = u - i
        yreld = yd - V * dyi
        Dz = z + bodies[b, 9] - zi  # wheelset height and roll relative to the rails
        Dzd = zd - V * dzi
        Dp = ph - ri
        Dpd = phd - V * dri
        r0 = bodies[b, 8]
        betad = x[nbq + ib + 3] if bodies[b, 7] > 1.5 else 0.0  # rotation speed beyond V / r0
        Om = V / r0 + betad
        psit = psd + V * kap
        for side in range(2):
            sg_ = 1.0 if side == 0 else -1.0
            for slot in range(2):
                if ctab[i, side, slot, CT_PRESENT] < 0.5 or ctab[i + 1, side, slot, CT_PRESENT] < 0.5:
                    continue
                gap, gaps, arm, r, cg, sn = patch_geometry(ctab, i, tt, side, slot, ct_dy)
                delta = cg * (Dz + sg_ * arm * Dp - gap) - sg_ * sn * r * Dp
                if delta <= 0.0:
                    continue
                deltad = cg * (Dzd + sg_ * arm * Dpd - gaps * yreld) - sg_ * sn * r * Dpd
                KH = table_value(ctab, i, tt, side, slot, CT_KH)
                N = KH * delta**1.5 * (1.0 + alpha * deltad)
                if N <= 0.0:
                    continue
                c3 = N ** (1.0 / 3.0)
                a = c3 * table_value(ctab, i, tt, side, slot, CT_A1)
                bb = c3 * table_value(ctab, i, tt, side, slot, CT_B1)
                xi = (r0 - r) / r0 - r * betad / V - sg_ * arm * psit / V
                vy = yd - r * phd - V * ps
                vz = zd + sg_ * arm * phd
                eta = (vy * cg - sg_ * vz * sn) / V
                spin = (psit * cg - sg_ * Om * sn) / V
                Fx, Fc, Mc = creep_kernel(int(par[P_MODEL]), a, bb, N, par[P_MU], par[P_GMOD], par[P_NU], xi, eta,
                                          spin, V, int(par[P_NX]), int(par[P_NY]), int(par[P_BOUND]), polach_par,
                                          par[P_EXT] > 0.5, ktab)
                Fy = Fc * cg - sg_ * N * sn
                Fz = -sg_ * Fc * sn - N * cg
                o = fo + ib
                work[o] += Fy
                work[o + 1] += Fz
                work[o + 2] += sg_ * arm * Fz - r * Fy
                work[o + 3] -= r * Fx + sg_ * sn * Mc  # torque about the axle, rolling sense
                work[o + 4] += -sg_ * arm * Fx + Mc * cg
                if record:
                    q = rc + ((k * 2 + side) * 2 + slot) * NF
                    rec[q + F_N] = N
                    rec[q + F_FX] = Fx
                    rec[q + F_FY] = Fc
                    rec[q + F_MZ] = Mc
                    rec[q + F_XI] = xi
                    rec[q + F_ETA] = eta
                    rec[q + F_SPIN] = spin
                    rec[q + F_S] = ctab[i, side, slot, CT_S] + tt * (ctab[i + 1, side, slot, CT_S]
                                                                   - ctab[i, side, slot, CT_S])
                    rec[q + F_A] = a
                    rec[q + F_B] = bb
                    rec[q + F_TG] = -(Fx * xi + Fc * eta + Mc * spin)
                    rec[q + F_Q] = -Fz
                    rec[q + F_Y] = -Fy
        # gyroscopic moments of the spinning wheelset (spin inertia Iy, angular speed Ω)
        Iy = bodies[b, 2]
        work[fo + ib + 2] -= Iy * Om * psit
        work[fo + ib + 4] += Iy * Om * phd
    _accelerations(x, dx, V, acc, g, bodies, work)
    if record:
        rec[0] = t
        rec[1] = s
        rec[2] = V
        for j in range(2 * nbq):
            rec[3 + j] = x[j]
        for j in range(nbq):
            rec[3 + 2 * nbq + j] = dx[nbq + j]
        # floor accelerations of the car body (body 0) as an accelerometer on the floor measures them,
        # without the static 1 g: longitudinal, lateral and vertical, in the car body's frame (no
        # longitudinal DOF: the longitudinal one is the imposed acceleration, the pitch acceleration at
        # the floor's height below the centre of gravity and the pitch-tilted gravity)
        ro = rc + nw * 4 * NF
        kap = work[0]
        pht = work[1]
        ac = V * V * kap
        for p in range(nf):
            px, pz = floor[p, 0], floor[p, 2]
            ay = dx[nbq + 0] - dx[nbq + 2] * pz + dx[nbq + 4] * px
            az = dx[nbq + 1] - dx[nbq + 3] * px
            fy = ay + ac * np.cos(pht) - g * np.sin(pht)
            fz = az - ac * np.sin(pht) - g * np.cos(pht)
            ax = acc + dx[nbq + 3] * pz
            rec[ro + 3 * p] = ax - x[3] * fz
            rec[ro + 3 * p + 1] = fy + x[2] * fz
            rec[ro + 3 * p + 2] = fz - x[2] * fy + g
    return status


@njit(cache=True)
def integrate(x, t0, n_steps, dt, rec_every, rec, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0,
              ct_dy, par, polach_par, ktab, floor):
    """Classical RK4 with fixed step dt from time t0 for n_steps steps; the state of every ``rec_every``-th
    step (starting with the first) is recorded into rec[j]. Returns (status, steps done, records made)."""
    n = x.size
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    xt = np.empty(n)
    work = np.empty(6 * bodies.shape[0] + NQ * bodies.shape[0])
    dummy = np.empty(1)
    j = 0
    t = t0
    for step in range(n_steps):
        t = t0 + step * dt
        if step % rec_every == 0:
            st = rhs(t, x, k1, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0, ct_dy, par, polach_par,
                     ktab, floor, work, rec[j], True)
            j += 1
        else:
            st = rhs(t, x, k1, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0, ct_dy, par, polach_par,
                     ktab, floor, work, dummy, False)
        if st != OK:
            return st, step, j
        for q in range(n):
            xt[q] = x[q] + 0.5 * dt * k1[q]
        st = rhs(t + 0.5 * dt, xt, k2, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0, ct_dy, par,
                 polach_par, ktab, floor, work, dummy, False)
        for q in range(n):
            xt[q] = x[q] + 0.5 * dt * k2[q]
        st2 = rhs(t + 0.5 * dt, xt, k3, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0, ct_dy, par,
                  polach_par, ktab, floor, work, dummy, False)
        for q in range(n):
            xt[q] = x[q] + dt * k3[q]
        st3 = rhs(t + dt, xt, k4, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0, ct_dy, par,
                  polach_par, ktab, floor, work, dummy, False)
        if st != OK or st2 != OK or st3 != OK:
            return max(st, max(st2, st3)), step, j
        fin = True
        for q in range(n):
            x[q] += dt / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q])
            if not np.isfinite(x[q]):
                fin = False
        if not fin:
            return DIVERGED, step, j
    return OK, n_steps, j


@njit(cache=True)
def derivative(t, x, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0, ct_dy, par, polach_par, ktab,
               floor, rec):
    """One evaluation of the equations of motion (for linearisation and tests); returns (dx, status)."""
    dx = np.zeros(x.size)
    work = np.empty(6 * bodies.shape[0] + NQ * bodies.shape[0])
    st = rhs(t, x, dx, bodies, ws, eli, elf, rof, bump, trk, trk_ds, ctab, ct_y0, ct_dy, par, polach_par, ktab,
             floor, work, rec, rec.size > 1)
    return dx, st
