"""Study (docs/model.md §8): every creep law offered for the vehicle loop against Kalker's exact theory
(:mod:`wpfts.contact.exact`) on random combined cases (fixed seed): ξ and η up to beyond full slip, spin up to
2 /m, a/b 0.3–3, wheel–rail normal forces and contact sizes. Errors in units of μN; sign agreement of Fx, Fy
where the exact |F| > 0.02 μN. Usage: python bench/study_creep_laws.py [cases] [grid]"""

import sys
import time

import numpy as np

from wpfts.contact import creep_forces
from wpfts.contact.exact import exact_rolling

MU, G, NU = 0.3, 82e9, 0.28
LAWS = {
    "table": {},
    "polach": {},
    "fastsim": {"nx": 20, "ny": 20},
    "fastsim_modified": {"nx": 20, "ny": 20},
    "kalker": {},
}


def cases(n, seed=19):
    rng = np.random.default_rng(seed)
    ab = np.exp(rng.uniform(np.log(0.3), np.log(3.0), n))
    N = rng.uniform(10e3, 120e3, n)
    c = rng.uniform(3e-3, 7e-3, n)  # √(ab)
    a, b = c * np.sqrt(ab), c / np.sqrt(ab)
    p0 = 3 * N / (2 * np.pi * a * b)
    full = MU * p0 / G * 1.5  # a creepage of about full slip
    xi = rng.uniform(-1.5, 1.5, n) * full
    eta = rng.uniform(-1.5, 1.5, n) * full
    phi = rng.uniform(-2.0, 2.0, n)
    return a, b, N, xi, eta, phi


def main(n=200, grid=40):
    a, b, N, xi, eta, phi = cases(n)
    t0 = time.perf_counter()
    ex = np.array(
        [
            [r.Fx, r.Fy, r.Mz]
            for r in (exact_rolling(*k, mu=MU, G=G, nu=NU, grid=(grid, grid)) for k in zip(a, b, N, xi, eta, phi))
        ]
    )
    print(f"exact ({grid}x{grid}): {n} cases in {time.perf_counter() - t0:.1f} s")
    muN = MU * N
    print("| law | median error Fx, Fy (μN) | max error | sign errors Fx, Fy (|F| > 0.02 μN) |")
    print("|---|---|---|---|")
    for law, kw in LAWS.items():
        r = creep_forces(law, a, b, N, xi, eta, phi, mu=MU, G=G, nu=NU, **kw)
        err = np.abs(np.column_stack([r.Fx - ex[:, 0], r.Fy - ex[:, 1]])) / muN[:, None]
        big = np.abs(ex[:, :2]) > 0.02 * muN[:, None]
        sign = (np.sign(np.column_stack([r.Fx, r.Fy])) != np.sign(ex[:, :2])) & big
        print(
            f"| {law} | {np.median(err[:, 0]):.3f}, {np.median(err[:, 1]):.3f} | {err[:, 0].max():.3f}, "
            f"{err[:, 1].max():.3f} | {sign[:, 0].sum()}, {sign[:, 1].sum()} of {big[:, 0].sum()}, "
            f"{big[:, 1].sum()} |"
        )


if __name__ == "__main__":
    main(*(int(v) for v in sys.argv[1:3]))
