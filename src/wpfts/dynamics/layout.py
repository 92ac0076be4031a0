"""The layout of the compiled models' arrays, in one place: the columns of the body, contact-table and
run-parameter arrays, the status codes, and the state and record layouts (name → offset) of the rigid and
the rigid–flexible model. The kernels and the Python result classes read offsets from the same functions
(compiled, callable from Python), so a new channel is added here and nowhere else.

Conventions (``docs/model.md``): track frame X forward, Y right, Z down; forces on the wheel; small
rotations φ roll about X, χ pitch about Y, ψ yaw about Z.
"""

from __future__ import annotations

from collections import namedtuple

from numba import njit

#: coordinates per body: y, z, roll, pitch, yaw
NQ = 5

# columns of ``bodies[nb, NB_COL]``: mass, inertias about X, Y, Z, x offset ahead of the car-body centre, CG
# height above rail, constant external vertical force (N, + down), pitch kind, reference rolling radius
# (wheelsets, else 0), static approach of the wheelset on the rails (m)
B_MASS, B_IX, B_IY, B_IZ, B_X, B_HEIGHT, B_FZ, B_PITCH, B_R0, B_APPROACH = range(10)
NB_COL = 10
#: pitch kinds of a body: fixed; free; a wheelset turning in its axle bearings (its pitch slot holds β, the
#: rotation about the axle beyond the nominal V·t/r0; the suspension neither sees β nor acts on it)
PITCH_FIXED, PITCH_FREE, PITCH_ROTOR = 0, 1, 2

# columns of the wheel–rail contact table ``ctab[ny, side, slot, NCT]`` (see wpfts.vehicle.contact_table)
CT_PRESENT, CT_GAP, CT_ARM, CT_R, CT_COS, CT_SIN, CT_KH, CT_A1, CT_B1, CT_S = range(10)
NCT = 10

# run parameters ``par[NPAR]``: gravity, initial speed, acceleration, start distance, lowest speed, derailment
# bound of the lateral displacement
P_G, P_V0, P_ACC, P_S0, P_VMIN, P_YMAX = range(6)
NPAR = 6

#: status codes of an evaluation or integration and their names
OK, DERAILED, DIVERGED, TOO_SLOW = 0, 1, 2, 3
STATUS = {OK: "ok", DERAILED: "derailed", DIVERGED: "diverged", TOO_SLOW: "stopped"}

# ------------------------------------------------------------------------------------------- rigid model
#: recorded fields of a contact patch of the rigid model, per wheelset, side, slot
(F_N, F_FX, F_FY, F_MZ, F_XI, F_ETA, F_SPIN, F_S, F_A, F_B, F_TG, F_Q, F_Y) = range(13)
NF = 13

RigidState = namedtuple("RigidState", "q qd size")
RigidRecord = namedtuple("RigidRecord", "t s V q qd qdd y_rel contact floor size")


@njit(cache=True, inline="always")
def rigid_state(nb):
    """Offsets of the rigid model's state: positions, then velocities (NQ per body)."""
    return RigidState(0, nb * NQ, 2 * nb * NQ)


@njit(cache=True, inline="always")
def rigid_record(nb, nw, nf):
    """Offsets of one record of the rigid model: t, s, V; q, q̇, q̈ (nb, NQ); each wheelset's lateral
    displacement relative to the rails; the contact fields (nw, side, slot, NF); the floor accelerations
    (nf, 3)."""
    q = 3
    y_rel = q + 3 * nb * NQ
    contact = y_rel + nw
    floor = contact + nw * 4 * NF
    return RigidRecord(0, 1, 2, q, q + nb * NQ, q + 2 * nb * NQ, y_rel, contact, floor, floor + 3 * nf)


# ------------------------------------------------------------------------------------- rigid–flexible model
#: recorded per wheel (wheelset, side): rail vertical and lateral displacement under it, Δr, y relative
W_WR, W_VR, W_DR, W_Y = range(4)
NW_F = 4
#: recorded per patch (wheelset, side, slot)
R_N, R_FX, R_FY, R_MZ, R_XI, R_ETA, R_SPIN, R_A, R_B, R_TG = range(10)
NR_F = 10
# the first seven patch fields are the same in both models (wpfts.dynamics.patch.record_creep writes them)
assert (R_N, R_FX, R_FY, R_MZ, R_XI, R_ETA, R_SPIN) == (F_N, F_FX, F_FY, F_MZ, F_XI, F_ETA, F_SPIN)

FlexState = namedtuple("FlexState", "q qd spin spin_rate modes mode_rates rail_v rail_v_rates rail_l rail_l_rates size")
FlexRecord = namedtuple("FlexRecord", "t s V spin wheel patch size")


@njit(cache=True, inline="always")
def flex_state(nb, nw, nm, ntv, ntl):
    """Offsets of the rigid–flexible state: the rigid vehicle (positions, velocities), the spin perturbation
    β of each wheelset and its rate, the wheelset modal coordinates (nw, nm) and rates, the vertical rail
    modes (right rail, left rail; ntv each) and rates, the lateral rail modes (ntl each) and rates."""
    spin = 2 * nb * NQ
    modes = spin + 2 * nw
    rail_v = modes + 2 * nw * nm
    rail_l = rail_v + 4 * ntv
    return FlexState(
        0,
        nb * NQ,
        spin,
        spin + nw,
        modes,
        modes + nw * nm,
        rail_v,
        rail_v + 2 * ntv,
        rail_l,
        rail_l + 2 * ntl,
        rail_l + 4 * ntl,
    )


@njit(cache=True, inline="always")
def flex_record(nw):
    """Offsets of one record of the rigid–flexible model: t, s, V; (β, β̇) per wheelset; the wheel fields
    (nw, side, NW_F); the patch fields (nw, side, slot, NR_F)."""
    wheel = 3 + 2 * nw
    patch = wheel + nw * 2 * NW_F
    return FlexRecord(0, 1, 2, 3, wheel, patch, patch + nw * 4 * NR_F)
