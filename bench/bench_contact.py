"""Benchmark: creep-force models per call, single core, inside the compiled batch loop (as the vehicle
model calls them) and through the checked Python entry point. Median of several runs."""

import statistics
import time

import numpy as np

from wpfts.contact import creep_forces
from wpfts.contact.creep import contact_law, creep_batch
from wpfts.contact.exact import exact_rolling


def batch_time(model, n, repeat=7, nx=20, ny=20):
    rng = np.random.default_rng(0)
    a = rng.uniform(3e-3, 7e-3, n)
    b = rng.uniform(3e-3, 7e-3, n)
    N = rng.uniform(3e4, 9e4, n)
    mu = np.full(n, 0.3)
    xi = rng.uniform(-3e-3, 3e-3, n)
    eta = rng.uniform(-3e-3, 3e-3, n)
    phi = rng.uniform(-0.5, 0.5, n)
    V = np.full(n, 55.0)
    out = np.empty((n, 3))
    args = (contact_law(model, 0.3, 82e9, 0.28, (nx, ny)), a, b, N, mu, xi, eta, phi, V, out)
    creep_batch(*args)  # warm-up
    runs = []
    for _ in range(repeat):
        t = time.perf_counter()
        creep_batch(*args)
        runs.append((time.perf_counter() - t) / n)
    return statistics.median(runs)


def python_call_time(model, repeat=2000):
    creep_forces(model, 5e-3, 4e-3, 5e4, 1e-3, 2e-4, 0.1)
    t = time.perf_counter()
    for _ in range(repeat):
        creep_forces(model, 5e-3, 4e-3, 5e4, 1e-3, 2e-4, 0.1)
    return (time.perf_counter() - t) / repeat


def exact_time(grid, repeat=5):
    """Kalker's exact theory, one combined case with partial slip and spin (median wall time, s)."""
    exact_rolling(6e-3, 4e-3, 8e4, 1e-3, 1e-3, 0.5, grid=(grid, grid))  # warm-up (compile, FFT plans)
    runs = []
    for _ in range(repeat):
        t = time.perf_counter()
        exact_rolling(6e-3, 4e-3, 8e4, 1e-3, 1e-3, 0.5, grid=(grid, grid))
        runs.append(time.perf_counter() - t)
    return statistics.median(runs)


def main():
    for g, rep in ((40, 7), (100, 3)):
        print(
            f"exact theory {g}x{g}, one combined case (xi 1e-3, eta 1e-3, phi 0.5 /m): "
            f"median {exact_time(g, rep):.3f} s"
        )
    t_tb = batch_time("table", 1000000)
    print(f"exact-theory table, compiled loop: median {t_tb * 1e6:.3f} us per call")
    t_fs = batch_time("fastsim", 20000)
    t_po = batch_time("polach", 1000000)
    t_ka = batch_time("kalker", 1000000)
    print(f"FASTSIM 20x20, compiled loop: median {t_fs * 1e6:.2f} us per call")
    print(f"Polach with spin, compiled loop: median {t_po * 1e6:.3f} us per call")
    print(f"Kalker linear (coefficient interpolation), compiled loop: median {t_ka * 1e6:.3f} us per call")
    print(
        f"Python entry point (input checks + dispatch), FASTSIM: {python_call_time('fastsim') * 1e6:.1f} us, "
        f"Polach: {python_call_time('polach') * 1e6:.1f} us per call"
    )


if __name__ == "__main__":
    main()
