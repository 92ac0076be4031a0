"""A run's motions replayed on another wheel profile: the contact patches the recorded states would have on it.

The long-term wear loop's profile changes within one state's step by hundredths of a millimetre, and a band
worn that deep relieves itself (docs/model.md §18: its rate halves within about 0.01 mm of its own wear). A new
track run for every such change is what makes the loop slow; the replay is the cheap alternative: every
recorded state of the run (bodies' positions and velocities, unchanged) is evaluated once more with the
contact table of the worn profile, so that the patches move where the worn surface puts them, with their
creepages, semi-axes and creep forces from it.

*Kept from the run*: every body's motion, so each wheel's vertical load too. The one motion set back is each
wheel's height on its rail (a few µm): a worn band lowers the surface under the patch and the recorded height
would unload it (Hertz's 0.1 mm of approach against a hundredth of wear), where a wheel in service settles
within milliseconds. So each wheel gets its own height ``shift`` (:class:`wpfts.dynamics.arrays.ContactTable`)
at which its patches carry the run's vertical load of that wheel, ``Q`` summed over its patches (Newton's
iteration from the previous sample's shift, the slope Hertz's 1.5 Q/δ; to ``Q_TOLERANCE`` of the static wheel
load). On the run's own profile every shift is zero and the replay is the run, bit for bit.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from wpfts.dynamics import layout as K
from wpfts.dynamics.layout import F_Q, NF, NQ, OK, rigid_record
from wpfts.errors import InputError
from wpfts.vehicle.equations import rhs

#: each wheel's vertical load matched to this share of the static wheel load (0.05 N of 54.5 kN)
Q_TOLERANCE = 1e-6
#: Newton iterations at most per sample
MAX_ITERATIONS = 30


@njit(cache=True, inline="always")
def _wheel_loads(rec, lay, nw, out):
    """Each wheel's vertical load Q (N) of a record, summed over its patch slots, into ``out[2 nw]``."""
    for w in range(2 * nw):
        q = lay.contact + w * 2 * NF
        out[w] = rec[q + F_Q] + rec[q + NF + F_Q]


@njit(cache=True)
def _replay(ts, xs, targets, model, work, out, q_static, approach):
    """Every state ``xs[j]`` at time ``ts[j]`` evaluated on ``model`` with each wheel's height set so that it
    carries ``targets[j]`` (its vertical loads, N), its record into ``out[j]``. Returns (status, largest load
    mismatch left, N; the iterations taken over all samples)."""
    v = model.vehicle
    nb, nw = v.bodies.shape[0], v.wheelsets.shape[0]
    lay = rigid_record(nb, nw, v.floor.shape[0])
    shift = model.contact.shift
    dx = np.empty(2 * nb * NQ)
    q = np.empty(2 * nw)
    q_prev = np.empty(2 * nw)
    h_prev = np.empty(2 * nw)
    tol = Q_TOLERANCE * q_static
    worst, total = 0.0, 0
    for w in range(2 * nw):
        shift[w] = 0.0
    for j in range(ts.size):
        rec = out[j]
        for it in range(MAX_ITERATIONS + 1):
            st = rhs(ts[j], xs[j], dx, model, work, rec, True)
            if st != OK:
                return st, worst, total
            _wheel_loads(rec, lay, nw, q)
            done = True
            for w in range(2 * nw):
                err = q[w] - targets[j, w]
                if abs(err) > tol:
                    done = False
            if done or it == MAX_ITERATIONS:
                break
            total += 1
            for w in range(2 * nw):
                err = q[w] - targets[j, w]
                if abs(err) <= tol:
                    continue
                if it > 0 and q[w] != q_prev[w] and q_prev[w] > 0.0 and q[w] > 0.0:
                    slope = (q[w] - q_prev[w]) / (shift[w] - h_prev[w])  # secant
                else:  # Hertz: Q ∝ δ^1.5, δ ≈ approach (Q/Q0)^(2/3)
                    qq = max(q[w], 0.05 * q_static)
                    slope = 1.5 * qq / (approach * (qq / q_static) ** (2.0 / 3.0))
                q_prev[w], h_prev[w] = q[w], shift[w]
                step = -err / slope
                lim = 0.5 * approach  # a step at most half the static approach: Newton from a lifted wheel
                shift[w] += min(max(step, -lim), lim)
        for w in range(2 * nw):
            worst = max(worst, abs(q[w] - targets[j, w]))
    for w in range(2 * nw):
        shift[w] = 0.0
    return OK, worst, total


def replay_run(res, sim) -> "object":
    """The run ``res`` (a :class:`wpfts.vehicle.simulate.RunResult`) replayed on the simulation ``sim`` of another
    wheel profile on the same track and vehicle (:func:`wpfts.vehicle.run.prepare_track_run`): a ``RunResult``
    of the same samples whose contact channels are the worn profile's (module text), its ``meta`` the run's with
    ``replayed`` (the iterations, the largest load mismatch left, N) and the new table's ``r_ref``."""
    lay = res.layout
    nbq = res.nb * K.NQ
    if (sim.model.nb, sim.model.nw, sim.model.floor.shape[0]) != (res.nb, res.nw, res.nf) or sim.record_size != (
        res.rec.shape[1]
    ):
        raise InputError("replay: the simulation is not of the run's vehicle (bodies, wheelsets or floor differ)")
    if abs(sim.par[K.P_V0] - res.meta["speed0"]) > 1e-9 or abs(sim.par[K.P_S0] - res.meta["s_start"]) > 1e-9:
        raise InputError("replay: the simulation does not start where the run did (speed or start distance)")
    rec = np.ascontiguousarray(res.rec)
    ts = np.ascontiguousarray(rec[:, lay.t])
    xs = np.ascontiguousarray(rec[:, lay.q : lay.q + 2 * nbq])
    targets = np.ascontiguousarray(res.contact("Q").sum(axis=3).reshape(len(ts), -1))
    out = np.zeros_like(rec)
    st, worst, iters = _replay(ts, xs, targets, sim.arrays, sim.work, out, float(sim.model.wheel_load), float(sim.dz0))
    if st != OK:
        raise InputError(f"replay: a recorded state is {K.STATUS[st]} on the profile (outside its contact table)")
    meta = {**res.meta, "r_ref": sim.wrt.r_ref, "replayed": {"iterations": int(iters), "load_mismatch_N": worst}}
    return type(res)(out, res.nb, res.nw, res.nf, res.body_names, res.floor_names, res.status, res.reason, 0.0, meta)
