"""Contact mechanics: Hertz, Kalker's coefficients, FASTSIM, Polach; limits, convergence, signs, a published
cross-check, bad input."""

import numpy as np
import pytest

from wpfts.contact import CREEP_MODELS, creep_forces, hertz_contact, hertz_mn, hertz_stiffness, kalker_coefficients
from wpfts.contact.kalker import TABLE
from wpfts.errors import InputError

G, NU, MU = 82e9, 0.28, 0.3


# ------------------------------------------------------------------------------------------- Hertz
@pytest.mark.parametrize(
    "theta,m,n", [(30, 2.731, 0.493), (60, 1.486, 0.717), (10, 6.6115, 0.3110), (45, 1.9265, 0.6038), (90, 1.0, 1.0)]
)
def test_hertz_coefficients_classical_table(theta, m, n):
    # classical Hertz tables (e.g. Johnson, Contact Mechanics; shared/reference/vehicle_contact.md §2.1)
    mm, nn = hertz_mn(np.radians(theta))
    assert mm == pytest.approx(m, abs=6e-4) and nn == pytest.approx(n, abs=6e-4)


def test_hertz_circle_analytic():
    # two spheres of effective radius R: a³ = 3NR/(4E*), δ = a²/R, p0 = 3N/(2πa²)
    E, R, N = 2.1e11, 0.5, 1e4
    es = E / (2 * (1 - NU**2))
    h = hertz_contact(1 / (2 * R), 1 / (2 * R), N, E, NU)
    a = (3 * N * R / (4 * es)) ** (1 / 3)
    assert h.a == pytest.approx(a, rel=1e-9) and h.b == pytest.approx(a, rel=1e-9)
    assert h.delta == pytest.approx(a * a / R, rel=1e-6)
    assert h.p0 == pytest.approx(3 * N / (2 * np.pi * a * a), rel=1e-9)


def test_hertz_wheel_on_rail_orientation_and_stiffness():
    # wheel r = 0.46 m with a flat tread (1/R'w = 0) on an R300 crown: A = 1/(2·0.46) > B = 1/(2·0.3)? no:
    # A = 1.087, B = 1.667 1/m: the smaller curvature is longitudinal, so the ellipse is longer along x
    A, B = 0.5 / 0.46, 0.5 / 0.3
    h = hertz_contact(A, B, 1e5)
    assert h.a > h.b
    # the other way round the major axis is lateral
    h2 = hertz_contact(B, A, 1e5)
    assert h2.b > h2.a and h2.b == pytest.approx(h.a) and h2.a == pytest.approx(h.b)
    # N = K δ^1.5 with K from the same geometry, independent of N
    K = hertz_stiffness(A, B)
    for N in (1e4, 1e5, 2e5):
        assert N == pytest.approx(K * hertz_contact(A, B, N).delta ** 1.5, rel=1e-9)


# ------------------------------------------------------------------------------------------ Kalker
def test_kalker_table_nodes_and_example():
    rows_g = [0.1 * (i + 1) for i in range(10)]
    for i, g in enumerate(rows_g):
        for j, nu in enumerate((0.0, 0.25, 0.5)):
            c = kalker_coefficients(g, 1.0, nu)
            assert np.allclose(c, TABLE[i, :, j], rtol=1e-12)
    for i, g in enumerate([0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1]):
        assert np.allclose(kalker_coefficients(1.0, g, 0.25), TABLE[10 + i, :, 1], rtol=1e-12)
    assert kalker_coefficients(0.8, 1.0, 0.25)[2] == pytest.approx(1.25)  # not the 1.15 typo
    # a/b = 1, ν = 0.28 (vehicle_contact.md §2.2, computed): 4.226, 3.705, 1.488
    assert np.allclose(kalker_coefficients(1.0, 1.0, 0.28)[:3], (4.226, 3.705, 1.488), atol=6e-4)


def test_kalker_asymptotes():
    # a << b: C11 → π²/(4(1−ν)), C22 → π²/4
    c = kalker_coefficients(0.01, 1.0, 0.28)
    assert c[0] == pytest.approx(np.pi**2 / (4 * 0.72)) and c[1] == pytest.approx(np.pi**2 / 4)
    # a >> b: the coefficients grow like 1/g; they exceed the table's last row
    assert kalker_coefficients(1.0, 0.05, 0.28)[0] > kalker_coefficients(1.0, 0.1, 0.28)[0]


# ------------------------------------------------------------------------------ creep-force models
BOUNDED = ["fastsim", "polach"]
SHAPES = [(5e-3, 5e-3), (6e-3, 3e-3), (3e-3, 7e-3)]


@pytest.mark.parametrize("model", BOUNDED + ["kalker"])
@pytest.mark.parametrize("a,b", SHAPES)
def test_small_creepage_is_kalker_linear(model, a, b):
    N = 5e4
    C11, C22, C23, _ = kalker_coefficients(a, b, NU)
    gab = G * a * b
    r = creep_forces(model, a, b, N, 1e-6, 0, 0, mu=MU, G=G, nu=NU)
    assert r.Fx[0] == pytest.approx(-gab * C11 * 1e-6, rel=0.01)
    r = creep_forces(model, a, b, N, 0, 1e-6, 0, mu=MU, G=G, nu=NU)
    assert r.Fy[0] == pytest.approx(-gab * C22 * 1e-6, rel=0.01)
    r = creep_forces(model, a, b, N, 0, 0, 1e-4, mu=MU, G=G, nu=NU)  # spin 1e-4 1/m
    assert r.Fy[0] == pytest.approx(-gab * np.sqrt(a * b) * C23 * 1e-4, rel=0.01)
    for bound in ("parabolic", "elliptic"):
        if model == "fastsim":
            r = creep_forces(model, a, b, N, 1e-6, 0, 0, mu=MU, G=G, nu=NU, bound=bound)
            assert r.Fx[0] == pytest.approx(-gab * C11 * 1e-6, rel=0.01)


@pytest.mark.parametrize("model", BOUNDED + ["fastsim_modified"])
def test_large_creepage_saturates_at_mu_n(model):
    N = 5e4
    # the modified FASTSIM's reduced creep slope (k0 = 0.54 falling to 0.02) saturates later
    scale = 10.0 if model == "fastsim_modified" else 1.0
    for xi, eta in ((0.05, 0.0), (0.0, 0.05), (0.03, 0.04)):
        r = creep_forces(model, 5e-3, 4e-3, N, scale * xi, scale * eta, 0, mu=MU, G=G, nu=NU)
        F = np.hypot(r.Fx[0], r.Fy[0])
        assert F == pytest.approx(MU * N, rel=0.01)
        # the force opposes the creepage
        assert np.dot([r.Fx[0], r.Fy[0]], [xi, eta]) < 0


def test_signs():
    for model in CREEP_MODELS:
        assert creep_forces(model, 5e-3, 4e-3, 5e4, 1e-3, 0, 0).Fx[0] < 0
        assert creep_forces(model, 5e-3, 4e-3, 5e4, 0, 1e-3, 0).Fy[0] < 0
        assert creep_forces(model, 5e-3, 4e-3, 5e4, 0, 0, 0.1).Fy[0] < 0  # spin: Kalker's −C23 φ
        assert creep_forces(model, 5e-3, 4e-3, 5e4, -1e-3, 0, 0).Fx[0] > 0


def test_fastsim_converges_with_the_grid():
    f = [creep_forces("fastsim", 5e-3, 4e-3, 5e4, 1e-3, 5e-4, 0.2, nx=n, ny=n).Fy[0] for n in (10, 20, 40, 80, 160)]
    d = np.abs(np.diff(f))
    assert np.all(d[1:] < d[:-1])
    assert d[-1] < 1e-3 * abs(f[-1])


def test_fastsim_work_tends_to_global_t_gamma():
    xi, eta, phi = 1e-3, 3e-4, 0.1
    errs = []
    for nx in (20, 80, 400):
        r = creep_forces("fastsim", 5e-3, 5e-3, 5e4, xi, eta, phi, G=80e9, nx=nx, ny=100, distributions=True)
        tg = -(r.Fx[0] * xi + r.Fy[0] * eta + r.Mz[0] * phi)
        errs.append(abs(r.t_gamma_patch - tg) / tg)
        assert np.all(r.w >= -1e-9)  # frictional power is never negative
    # first-order convergence: the residual is elastic energy left in the trailing elements
    assert errs[1] < 0.35 * errs[0] and errs[2] < 0.015


def test_fastsim_distributions_consistent():
    r = creep_forces("fastsim", 5e-3, 4e-3, 5e4, 1e-3, 2e-4, 0.0, distributions=True, nx=30, ny=25)
    assert r.px.shape == (25, 30)
    assert np.sum(r.px * r.dA) == pytest.approx(r.Fx[0], rel=1e-12)
    assert np.sum(r.py * r.dA) == pytest.approx(r.Fy[0], rel=1e-12)
    adh = (r.sx == 0) & (r.sy == 0)
    assert adh.any() and (~adh).any()  # both an adhesion and a slip zone at this creepage
    # slip zone at the trailing edge (x < 0): every slipping strip starts sliding behind its adhesion part
    assert r.x[~adh].mean() < r.x[adh].mean()


@pytest.mark.parametrize("xi", [1e-4, 2e-4])
def test_fastsim_trailing_edge_slip_is_set_by_the_bound_not_the_creepage(xi):
    """FASTSIM's slip where its traction follows the falling bound g = μ p_c (1 − x²/a²) at the trailing edge is
    ξ + L1·∂g/∂x = ξ + 16 μ p_c / (3 C11 G) (L1 = 8a / (3 C11 G)): about 5e-3 on a tread patch however small
    ξ is, 0.3 m/s of sliding at 200 km/h, Jendel's severe region. Kalker's exact theory slides there several
    times slower at these creepages (docs/model.md §18, bench/study_wear_slip.py). Tread patch of the default
    run: a = 5.5, b = 5.3 mm, N = 54.5 kN."""
    from wpfts.contact.exact import exact_rolling

    a, b, N, mu, G = 5.5e-3, 5.3e-3, 5.45e4, 0.3, 82e9
    edge = 16 * mu * (2 * N / (np.pi * a * b)) / (3 * kalker_coefficients(a, b, 0.28)[0] * G)
    r = creep_forces("fastsim", a, b, N, xi, 0.0, 0.0, mu=mu, G=G, distributions=True, nx=200, ny=21)
    assert np.hypot(r.sx, r.sy).max() == pytest.approx(xi + edge, rel=0.02)
    ex = exact_rolling(a, b, N, xi, 0.0, 0.0, mu=mu, G=G, nu=0.28, grid=(80, 80))
    assert np.hypot(ex.sx, ex.sy).max() < 0.5 * edge  # 0.21 and 0.34 of it measured


def test_cross_check_shen_hedrick_elkins():
    """Independent published result: for pure longitudinal creepage FASTSIM with the parabolic bound follows
    the Johnson–Vermeulen cubic saturation used by Shen, Hedrick & Elkins (1983),
    F = μN(u − u²/3 + u³/27), u = G ab C11 ξ/(μN) (u ≤ 3). Tolerance: 1.5 % of μN (the two differ in how
    the adhesion area shrinks over the ellipse, by under 1 % at these creepages)."""
    a = b = 5e-3
    N, mu, g = 5e4, 0.3, 80e9
    C11 = kalker_coefficients(a, b, NU)[0]
    for xi in (1e-4, 5e-4, 1e-3, 2e-3, 5e-3):
        u = g * a * b * C11 * xi / (mu * N)
        she = mu * N * (u - u * u / 3 + u**3 / 27) if u < 3 else mu * N
        fs = -creep_forces("fastsim", a, b, N, xi, 0, 0, mu=mu, G=g, nx=80, ny=80).Fx[0]
        assert fs == pytest.approx(she, abs=0.015 * mu * N)


def test_polach_2005_falling_friction():
    # at high slip velocity the force tends to μ0·A·N; with k_A = k_S = 1, A = 1 it is the 1999 method
    r = creep_forces("polach", 5e-3, 4e-3, 5e4, 0.2, 0, 0, mu=0.55, V=50.0, polach_extension="dry")
    assert abs(r.Fx[0]) == pytest.approx(0.55 * (0.6 * np.exp(-0.6 * 50 * 0.2) + 0.4) * 5e4, rel=0.02)
    small = creep_forces("polach", 5e-3, 4e-3, 5e4, 1e-6, 0, 0, mu=0.55, V=50.0, polach_extension="dry")
    lin = creep_forces("kalker", 5e-3, 4e-3, 5e4, 1e-6, 0, 0)
    # the 2005 law scales the initial slope by (k_A + k_S)/2 = 0.7
    assert small.Fx[0] == pytest.approx(0.7 * lin.Fx[0], rel=0.01)


def test_vectorised_equals_scalar():
    xi = np.linspace(-2e-3, 2e-3, 7)
    r = creep_forces("fastsim", 5e-3, 4e-3, 5e4, xi, 1e-4, 0.05)
    for k, x in enumerate(xi):
        assert r.Fx[k] == creep_forces("fastsim", 5e-3, 4e-3, 5e4, x, 1e-4, 0.05).Fx[0]


@pytest.mark.parametrize(
    "kw,match",
    [
        (dict(a=0.0), "a must be positive"),
        (dict(b=-1e-3), "b must be positive"),
        (dict(N=0.0), "N must be positive"),
        (dict(mu=0.0), "mu must be positive"),
        (dict(xi=float("nan")), "xi holds NaN"),
        (dict(phi=float("inf")), "phi holds NaN"),
        (dict(model="carter"), "unknown"),
    ],
)
def test_bad_input(kw, match):
    args = dict(model="fastsim", a=5e-3, b=4e-3, N=5e4, xi=1e-3, eta=0.0, phi=0.0)
    mu = kw.pop("mu", 0.3)
    args.update(kw)
    with pytest.raises(InputError, match=match):
        creep_forces(args.pop("model"), **args, mu=mu)


def test_modified_fastsim_initial_slope():
    # Spiryagin et al. (2013): at vanishing creepage k → k0 = 0.54 of Kalker's slope
    lin = creep_forces("kalker", 5e-3, 4e-3, 5e4, 1e-7, 0, 0).Fx[0]
    mod = creep_forces("fastsim_modified", 5e-3, 4e-3, 5e4, 1e-7, 0, 0).Fx[0]
    assert mod == pytest.approx(0.54 * lin, rel=0.01)


def test_cli_creep_json(capsys):
    import json

    from wpfts.cli import main

    assert (
        main(
            [
                "creep",
                "--a",
                "0.005",
                "--b",
                "0.004",
                "--normal",
                "50000",
                "--xi",
                "0.001",
                "--eta",
                "0",
                "--phi",
                "0",
                "--model",
                "polach",
                "--json",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    ref = creep_forces("polach", 5e-3, 4e-3, 5e4, 1e-3, 0, 0)
    assert set(out) == {"Fx", "Fy", "Mz"} and out["Fx"] == pytest.approx(ref.Fx[0])
    assert (
        main(
            [
                "creep",
                "--a",
                "-1",
                "--b",
                "0.004",
                "--normal",
                "5e4",
                "--xi",
                "0",
                "--eta",
                "0",
                "--phi",
                "0",
                "--model",
                "fastsim",
            ]
        )
        == 2
    )
    assert "a must be positive" in capsys.readouterr().err


def test_a_user_polach_set_is_taken_wherever_a_named_one_is(capsys):
    """contact.polach_extension as a user set {kA, kS, mu0, A, B}: the same forces as the named set with the
    same numbers, from the library and from `wpfts creep` (which took only the names), and the runs' friction
    is its μ0 (the wear loop's too: wpfts.contact.creep.friction)."""
    import json

    from wpfts.cli import main
    from wpfts.contact.creep import POLACH_2005, friction

    user = dict(zip(("kA", "kS", "mu0", "A", "B"), POLACH_2005["dry"]))
    args = ("polach", 5e-3, 4e-3, 5e4, 0.2, 0, 0)
    named = creep_forces(*args, mu=0.55, V=50.0, polach_extension="dry")
    mine = creep_forces(*args, mu=0.55, V=50.0, polach_extension=user)
    assert (mine.Fx, mine.Fy, mine.Mz) == (named.Fx, named.Fy, named.Mz)
    cli = ["creep", "--model", "polach", "--a", "5e-3", "--b", "4e-3", "--normal", "5e4", "--xi", "0.2"]
    cli += ["--eta", "0", "--phi", "0", "--mu", "0.55", "--speed", "50", "--json", "--polach-2005"]
    assert main([*cli, "dry"]) == 0
    by_name = json.loads(capsys.readouterr().out)
    assert main([*cli, ",".join(str(v) for v in POLACH_2005["dry"])]) == 0
    assert json.loads(capsys.readouterr().out) == by_name
    assert friction({"mu": 0.3, "polach_extension": user}) == 0.55
    assert friction({"mu": 0.3, "polach_extension": None}) == 0.3
