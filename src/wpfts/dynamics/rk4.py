"""The one integrator of the compiled models: classical RK4 with a fixed step, recording every
``rec_every``-th state. The right-hand side is the model's own, chosen by the type of the model's named tuple
when the driver compiles (a model module calls :func:`register` with its named-tuple class and its
compiled ``rhs(t, x, dx, model, scratch, rec, record) -> status``). Passing the right-hand side as an
argument would do the same, but numba cannot cache a function that takes another compiled function (the
cache key holds the callee's identity) or a closure over it: measured with numba 0.68, both recompile in
every process; the dispatch by type is cached.

The scratch is the model's (allocated by the caller, once per integration); the stages are allocated here
once per call. The right-hand side is compiled without numba's reference counting (``_nrt=False``): it
allocates nothing, so counting the references of the model's arrays (an atomic add and subtract each time
an array is taken from a named tuple or handed to a function) buys nothing and cost 13 % of the rigid
right-hand side (BENCHMARKS.md, 2026-12-18). A right-hand side that allocates does not compile; its arrays
belong to the caller, which holds them for the whole integration.

The right-hand side and the driver use numpy's error model (``error_model="numpy"``): a float division by
zero gives inf or NaN instead of raising, which the driver's finiteness check turns into DIVERGED. With
Python's error model every division carries a test and a branch to the exception; dropping them changed no
bit of a 3 km run and saved roughly a tenth of the rigid run (a noisy machine: whole 4 km bench process 0.92
paired; BENCHMARKS.md, 2026-12-20).
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numba.extending import overload

from wpfts.dynamics.layout import DIVERGED, OK

_RHS: dict = {}


def register(model_class, rhs) -> None:
    """Make ``rhs`` the right-hand side of models of the named-tuple class ``model_class``."""
    _RHS[model_class] = rhs


def model_rhs(t, x, dx, model, scratch, rec, record):
    """The registered right-hand side of ``model``'s type: the name the compiled driver calls; numba resolves it
    by the model's type when the driver compiles (:func:`_model_rhs`). Called from Python, it refuses."""
    raise TypeError("model_rhs is called inside the compiled driver only; call the model's own rhs from Python")


#: allocation-free: no reference counts; no division checks (module text)
@overload(model_rhs, jit_options={"_nrt": False, "error_model": "numpy"})
def _model_rhs(t, x, dx, model, scratch, rec, record):
    impl = _RHS.get(getattr(model, "instance_class", None))
    if impl is None:
        return None

    return impl.py_func


@njit(cache=True, error_model="numpy")
def integrate(x, k0, n_steps, dt, rec_every, rec, model, scratch):
    """RK4 with step dt for n_steps steps from step k0 of the run (time k0·dt), state x advanced in place; the
    state of every ``rec_every``-th step of this call (starting with its first) is recorded into rec[j].
    Returns (status, steps done, records made); a non-OK status of any stage, or a non-finite state, ends the
    integration. Step k is at time k·dt, whatever the chunks a run is integrated in: a run's numbers do not
    depend on how often its caller looks at it (an accumulated t0 + step·dt moved the last bits)."""
    n = x.size
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    xt = np.empty(n)
    dummy = np.empty(1)
    j = 0
    for step in range(n_steps):
        t = (k0 + step) * dt
        if step % rec_every == 0:
            st = model_rhs(t, x, k1, model, scratch, rec[j], True)
            j += 1
        else:
            st = model_rhs(t, x, k1, model, scratch, dummy, False)
        if st != OK:
            return st, step, j
        for q in range(n):
            xt[q] = x[q] + 0.5 * dt * k1[q]
        st = model_rhs(t + 0.5 * dt, xt, k2, model, scratch, dummy, False)
        for q in range(n):
            xt[q] = x[q] + 0.5 * dt * k2[q]
        st2 = model_rhs(t + 0.5 * dt, xt, k3, model, scratch, dummy, False)
        for q in range(n):
            xt[q] = x[q] + dt * k3[q]
        st3 = model_rhs(t + dt, xt, k4, model, scratch, dummy, False)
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
def derivative(t, x, model, scratch, rec):
    """One evaluation of the model's equations (for linearisation, static states and tests): (dx, status);
    with ``rec`` longer than 1 the outputs of this state are recorded into it."""
    dx = np.zeros(x.size)
    st = model_rhs(t, x, dx, model, scratch, rec, rec.size > 1)
    return dx, st
