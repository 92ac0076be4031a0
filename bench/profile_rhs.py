"""Where the rigid right-hand side's time goes: its parts timed in compiled loops on a state of the default
track run (S1002 on 60E2 1:40, 200 km/h, after 1.5 km), against one evaluation inside the RK4 driver.

    .venv/bin/python bench/profile_rhs.py [REPEAT]

Parts, each added to the ones before it (so the differences are each part's cost): the bodies' track frames,
the suspension forces, the wheel–rail contacts (geometry, normal force, semi-axes, creepages, the creep law)
and the rigid-body accelerations; then the configured creep law alone, called on the run's own patches. The
state is held fixed, so branches are perfectly predicted: the parts' sum is a lower bound of the evaluation's
cost in a run. Minimum of REPEAT timings each.
"""

import sys
import time

import numpy as np
from numba import njit

from wpfts.config import load as load_config
from wpfts.contact.creep import creep_kernel
from wpfts.dynamics import rk4
from wpfts.dynamics.bodies import accelerations, suspension_forces, track_frames
from wpfts.dynamics.layout import F_A, F_B, F_ETA, F_N, F_SPIN, F_XI, NF, P_ACC, P_G, P_S0, P_V0, rigid_record
from wpfts.geometry.layout import track_params
from wpfts.profiles import wheel_profile
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.equations import _contacts
from wpfts.vehicle.run import prepare_track_run


@njit(cache=True)
def parts(n, level, t, x, dx, model, work, rec):
    """n evaluations of the right-hand side's first ``level`` + 1 parts at time t."""
    par, v = model.par, model.vehicle
    V = par[P_V0] + par[P_ACC] * t
    s = par[P_S0] + par[P_V0] * t + 0.5 * par[P_ACC] * t * t
    st = 0
    for _ in range(n):
        track_frames(s, v.bodies, model.track.table, model.track.ds, work)
        if level >= 1:
            suspension_forces(x, V, v.bodies, v.elements, v.element_data, v.rotational, v.bump_stops, work, work[:0])
        if level >= 2:
            st += _contacts(x, V, s, model, work, rec, False)
        if level >= 3:
            accelerations(x, dx, V, par[P_ACC], par[P_G], v.bodies, work)
    return st


@njit(cache=True)
def creep_only(n, law, patches, V):
    """n calls of the creep law, cycling over the patches (rows N, a, b, ξ, η, φ)."""
    acc = 0.0
    m = patches.shape[0]
    for i in range(n):
        N, a, b, xi, eta, phi = patches[i % m]
        fx, fy, mz = creep_kernel(law, a, b, N, law.mu, xi, eta, phi, V)
        acc += fx + fy + mz
    return acc


def best_of(repeat, f, *args):
    n = args[0]
    f(10, *args[1:])
    walls = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f(*args)
        walls.append((time.perf_counter() - t0) / n)
    return min(walls)


def main():
    repeat = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    cfg = load_config(None)
    tc = cfg["track"]
    lay = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], lay.length, cfg["seeds"]["irregularities"])
    vehicle = {**cfg["vehicle"], "length_km": 3.0}
    sim = prepare_track_run(wheel_profile("S1002", 1e-4), track_params(cfg), tc, irr, cfg["contact"], vehicle)
    sim.run(distance=1500.0)
    m, x, work, t = sim.arrays, sim.state.copy(), sim.work, sim.t
    dx, rec = np.zeros_like(x), np.zeros(sim.record_size)
    # one evaluation inside the driver: RK4 steps on a copy of the state (4 evaluations a step)
    n_steps = 20000
    walls = []
    for _ in range(repeat):
        xs, out = x.copy(), np.zeros((1, sim.record_size))
        t0 = time.perf_counter()
        rk4.integrate(xs, sim.steps, n_steps, sim.settings.dt, n_steps + 1, out, m, work)
        walls.append((time.perf_counter() - t0) / (4 * n_steps))
    print(f"state of {x.size}, {m.vehicle.elements.shape[0]} suspension elements, {m.vehicle.wheelsets.size} wheelsets")
    print(f"one evaluation inside the RK4 driver: {min(walls) * 1e6:.3f} µs")
    before = 0.0
    for level, name in enumerate(("track frames", "suspension forces", "wheel-rail contacts", "accelerations")):
        w = best_of(repeat, parts, 200000, level, t, x, dx, m, work, rec)
        print(f"  + {name:20s} {(w - before) * 1e6:.3f} µs (cumulative {w * 1e6:.3f})")
        before = w
    rk4.derivative(t, x, m, work, rec)  # the patches of this state
    lay = rigid_record(m.vehicle.bodies.shape[0], m.vehicle.wheelsets.size, m.vehicle.floor.shape[0])
    p = rec[lay.contact : lay.contact + m.vehicle.wheelsets.size * 4 * NF].reshape(-1, NF)
    p = p[p[:, F_N] > 0][:, [F_N, F_A, F_B, F_XI, F_ETA, F_SPIN]].copy()
    w = best_of(repeat, creep_only, 2_000_000, m.law, p, float(m.par[P_V0]))
    print(
        f"  the creep law ({cfg['contact']['creep_model']}) alone: {w * 1e9:.1f} ns a patch, {p.shape[0]} patches in "
        f"contact: {w * p.shape[0] * 1e6:.3f} µs of the contacts"
    )


if __name__ == "__main__":
    main()
