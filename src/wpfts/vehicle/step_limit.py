"""The step limit of the creep forces (docs/model.md §15): how fast the creep forces damp the wheelsets,
before a run at the centred position and over a run at the contacts it reached.

In Kalker's linear limit the creep forces of a wheelset's contact patches act as dampers: laterally
Σ G·a·b·C22 / V on the wheelset mass, in yaw Σ G·a·b·C11·arm² / V on its yaw inertia and about the axle
Σ G·a·b·C11·r² / V on its polar inertia (a rotating wheelset), the sums over the wheelset's patches. The
largest of these rates λ (1/s) is the fastest eigenvalue of the wheelsets' creep dynamics; the explicit RK4
step needs λ·dt well below 2.79, its stability limit on the real axis. Since the creep law saturates, a too
large step shows as a bounded spurious oscillation or a wrong result rather than a divergence.

At the centred position (the check before a run, :func:`creep_rate_coefficient`) the rotation about the axle
is the fastest mode (S1002/60E2: C = λ·V ≈ 39 000 m/s²). In flange contact on a worn flank the patches grow
and two-point contact adds a second one, and the rate can be 2-4 times that (:func:`creep_steps`: the rate at
every recorded sample of a run, from its own patches)."""

from __future__ import annotations

import numpy as np
from numba import njit

from wpfts.contact.kalker import TABLE, kalker_kernel
from wpfts.dynamics import layout as K


@njit(cache=True)
def _creep_rates(a, b, at, ctab, mass, iy, iz, rotor, G, nu, table):
    """C (m/s², rate λ = C / V) of the fastest creep-force damping of any wheelset at each sample: ``a``, ``b``
    (n, wheelset, side, slot) are the patches' semi-axes (0: no patch), ``at`` (n, wheelset) the index of the
    contact table ``ctab`` position whose patches' rolling radii and lateral arms are taken; ``mass``, ``iy``,
    ``iz``, ``rotor`` per wheelset."""
    n, nw = a.shape[0], a.shape[1]
    out = np.zeros(n)
    for i in range(n):
        best = 0.0
        for w in range(nw):
            k_lat, k_yaw, k_rot = 0.0, 0.0, 0.0
            for s in range(2):
                for p in range(2):
                    ai, bi = a[i, w, s, p], b[i, w, s, p]
                    if ai > 0.0 and bi > 0.0:
                        c11, c22, _, _ = kalker_kernel(ai, bi, nu, table)
                        gab = G * ai * bi
                        k_lat += gab * c22
                        k_yaw += gab * c11 * ctab[at[i, w], s, p, K.CT_ARM] ** 2
                        k_rot += gab * c11 * ctab[at[i, w], s, p, K.CT_R] ** 2
            c = max(k_lat / mass[w], k_yaw / iz[w])
            if rotor[w]:
                c = max(c, k_rot / iy[w])
            best = max(best, c)
        out[i] = best
    return out


def _wheelset_inertia(model):
    ws = np.asarray(model.ws, int)
    b = model.bodies[ws]
    return b[:, K.B_MASS].copy(), b[:, K.B_IY].copy(), b[:, K.B_IZ].copy(), b[:, K.B_PITCH] == K.PITCH_ROTOR


def creep_rate_coefficient(model, wrt, settings) -> float:
    """C (m/s²) of the fastest creep-force damping of the centred wheelsets at the static wheel load, rate
    λ = C / V (1/s): the check before a run (``Simulation._check_step``). Each wheel's first patch carries the
    whole wheel load; where a worn profile has two at the centred position, the load they share is not known
    before the run (the check over the run, :func:`creep_steps`, takes the patches as they were)."""
    i0 = int(np.argmin(np.abs(wrt.y)))
    c = wrt.ctab[i0]  # (side, slot, field) of the centred position
    present = c[..., K.CT_PRESENT] > 0.5
    present[:, 1:] = False  # the first patch of each wheel at the whole wheel load (a second one would share it)
    nw = len(model.ws)

    def every_wheelset(values):  # (1, wheelset, side, slot): the same centred patches on every wheelset
        return np.ascontiguousarray(np.broadcast_to(np.where(present, values, 0.0), (1, nw, 2, 2)))

    c3 = model.wheel_load ** (1.0 / 3.0)  # the semi-axes at the static wheel load
    a, b = every_wheelset(c3 * c[..., K.CT_A1]), every_wheelset(c3 * c[..., K.CT_B1])
    at = np.full((1, nw), i0, np.int64)
    C = _creep_rates(a, b, at, wrt.ctab, *_wheelset_inertia(model), settings.G, settings.nu, TABLE)
    return float(C[0])


def creep_steps(res, model, wrt, settings, start: int = 0) -> np.ndarray:
    """λ·dt of the fastest creep-force damping at each recorded sample of the run ``res`` (a ``RunResult``)
    from sample ``start`` on: from the patches' own semi-axes (their loads as the run had them), their rolling
    radii and arms taken from the contact table at the nearest tabulated position to each wheelset's lateral
    displacement. The samples are the record's (``vehicle.output_hz``), not every step: a statistic over many
    samples (the 99.9th percentile) is what the run's check uses."""
    if res.rec.shape[0] <= start:
        return np.zeros(0)
    a, b = np.ascontiguousarray(res.contact("a")[start:]), np.ascontiguousarray(res.contact("b")[start:])
    y_rel = res.y_rel[start:]
    at = np.clip(np.rint((y_rel - wrt.y0) / (wrt.y[1] - wrt.y[0])), 0, wrt.y.size - 1).astype(np.int64)
    C = _creep_rates(a, b, at, wrt.ctab, *_wheelset_inertia(model), settings.G, settings.nu, TABLE)
    return C / np.maximum(res.V[start:], 1e-9) * settings.dt


#: the largest λ·dt of the creep forces a run is to have: before it at the centred position (a run is refused
#: beyond it, ``RunSettings.max_creep_step``) and over it, except for the share below of its samples
STEP_LIMIT = 1.0

#: the share of a run's samples whose creep-force λ·dt may exceed the step limit: brief single-sample
#: excursions (a patch appearing) are harmless below RK4's stability limit of 2.79
CREEP_STEP_QUANTILE = 0.999


def creep_step_summary(res, model, wrt, settings) -> dict:
    """``{"creep_step_max", "creep_step_p999"}`` of :func:`creep_steps` over the run (NaN without samples)."""
    s = creep_steps(res, model, wrt, settings)
    if s.size == 0:
        return {"creep_step_max": float("nan"), "creep_step_p999": float("nan")}
    return {"creep_step_max": float(s.max()), "creep_step_p999": float(np.quantile(s, CREEP_STEP_QUANTILE))}


def creep_step_warning(meta: dict) -> str | None:
    """The warning for a run whose ``meta`` (a ``RunResult``'s) has the creep forces' λ·dt above
    :data:`STEP_LIMIT` over more than 0.1 % of its samples, else None."""
    p = meta.get("creep_step_p999", float("nan"))
    if not p > STEP_LIMIT:
        return None
    return (
        f"the creep forces' λ·dt exceeded the step limit {STEP_LIMIT:g} over more than 0.1 % of the run (99.9th "
        f"percentile {p:.2f}, largest {meta.get('creep_step_max', float('nan')):.2f} at the step "
        f"{meta.get('dt', float('nan')):g} s; flange contact on a conformal flank): its results depend on the "
        "step, take a smaller vehicle.dt_s (docs/model.md §15)"
    )
