"""Kalker's exact theory of steady-state rolling for Hertzian contact (Kalker 1990, ch. 2–3; as in CONTACT).

Model: two quasi-identical elastic half-spaces (combined shear modulus G, Poisson's ratio ν), so the normal
problem decouples and the pressure is Hertz's, p_n = p0 √(1 − x²/a² − y²/b²) (p0 = 3N / 2πab; a along the
rolling direction x, the leading edge at x = +a, as in :mod:`wpfts.contact.fastsim`). The tangential
problem is solved on a rectangular grid of nx × ny elements over [−a, a] × [−b, b]; the elements whose centre
lies inside the ellipse form the contact area, each with a piecewise-constant traction p = (p_x, p_y).

* Influence coefficients: the surface displacement difference of the two bodies at a point due to a uniform
  tangential traction on a rectangle, from the Boussinesq–Cerruti point-force solution (Johnson, *Contact
  Mechanics*, 1985, Eq. 3.86–3.87; Kalker 1990, Eq. 1.36): u_x = (1/πG) ∫∫ [((1 − ν)/R + ν X²/R³) p_x +
  ν X Y/R³ p_y] dA, u_y likewise with X ↔ Y; the rectangle integrals in closed form
  (∫∫ dA/R = X asinh(Y/|X|) + Y asinh(X/|Y|), ∫∫ X²/R³ dA = Y asinh(X/|Y|), ∫∫ XY/R³ dA = −R, at the corners).
* Steady rolling (Kalker's discretisation of the material derivative): the slip of the wheel over the rail
  divided by the rolling speed at element I is s_I = w_I + (u(x_I) − u(x_I + Δx)) / Δx, with the rigid slip
  w = (ξ − φ y, η + φ x) at the element centre; u at the point one element upstream is evaluated from the
  same (steady) tractions. So s = w − B p with B = (A' − A) / Δx. The scheme is first order in Δx: at
  100 × 100 elements C11, C22, C23 lie within 1 % of Kalker's table and C33 within 1–6 % (it converges as
  O(Δx): extrapolated from 100 and 200 elements along x it is within 1 %; evaluating w at the step's
  midpoint instead moves that error from C33 to C23, the coefficient that matters for the lateral force, so
  the centre is kept).
* Coulomb friction with traction bound g = μ p_n: |p| ≤ g; adhesion where |p| < g (s = 0), slip where
  |p| = g with p = −g s/|s|. Plain Gauss–Seidel over the elements diverges on this non-symmetric operator
  (an element's strong coupling to its upstream neighbour accumulates the lagged downstream errors along each
  line; spectral radius ≫ 1 measured at 20 × 20), so Coulomb's law is written in the proximal form
  F(p) = p − Π_g(p − r s(p)) = 0 (Π_g the projection on the disc |p| ≤ g, r = 1/|B_II|; Alart & Curnier
  1991) and solved by a semismooth Newton method, each linear system by GMRES with FFT products of B and a
  preconditioner that marches the element–upstream-neighbour part of B from the leading edge, with
  backtracking on |F|². Converged when max |F| ≤ ``tol`` (in μ p0).

The element pressures are scaled so that they sum to N exactly (the grid's ellipse is not the exact one);
so full slip gives |F| = μN exactly. Outputs: Fx, Fy (N) and Mz (N m, about the contact centre) of the rail
on the wheel, and the fields (traction, slip, adhesion flag). The problem depends only on a/b, ν and the
normalised creepages ξ* = Gξ/(μp0), η* = Gη/(μp0), φ* = Gφ√(ab)/(μp0) (Kalker's similarity), which is what
:mod:`wpfts.contact.table` tabulates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse.linalg as spla
from numba import njit
from scipy import fft as sp_fft

from wpfts.errors import InputError


@njit(cache=True)
def _xasinh(x, y):
    """x asinh(y/|x|), 0 at x = 0 (the limit)."""
    if x == 0.0:
        return 0.0
    return x * np.arcsinh(y / abs(x))


@njit(cache=True)
def _rect(X1, X2, Y1, Y2, nu):
    """(∫∫ ((1−ν)/R + ν X²/R³), ∫∫ ((1−ν)/R + ν Y²/R³), ∫∫ ν XY/R³) over [X1, X2] × [Y1, Y2] (field minus
    source coordinates)."""
    sxx = 0.0
    syy = 0.0
    sxy = 0.0
    for cx in range(2):
        X = X2 if cx == 1 else X1
        for cy in range(2):
            Y = Y2 if cy == 1 else Y1
            sg = 1.0 if cx == cy else -1.0
            fx = _xasinh(X, Y)  # ∫∫ Y²/R³ (and X asinh part of ∫∫ 1/R)
            fy = _xasinh(Y, X)  # ∫∫ X²/R³
            one = fx + fy
            sxx += sg * ((1.0 - nu) * one + nu * fy)
            syy += sg * ((1.0 - nu) * one + nu * fx)
            sxy += sg * (-nu * np.sqrt(X * X + Y * Y))
    return sxx, syy, sxy


@njit(cache=True)
def _rolling_operator(nx, ny, dx, dy, nu):
    """B = (A' − A)/Δx of the steady-rolling slip on offsets (di, dj) = (i_field − i_source, j_field −
    j_source), di in [−(nx−1), nx−1], dj in [−(ny−1), ny−1]; A in units of 1/(πG) per unit traction.
    Returns bxx, byy, bxy arrays of shape (2nx−1, 2ny−1)."""
    bxx = np.empty((2 * nx - 1, 2 * ny - 1))
    byy = np.empty_like(bxx)
    bxy = np.empty_like(bxx)
    for di in range(-(nx - 1), nx):
        for dj in range(-(ny - 1), ny):
            X = di * dx
            Y = dj * dy
            a0, b0, c0 = _rect(X - 0.5 * dx, X + 0.5 * dx, Y - 0.5 * dy, Y + 0.5 * dy, nu)
            a1, b1, c1 = _rect(X + 0.5 * dx, X + 1.5 * dx, Y - 0.5 * dy, Y + 0.5 * dy, nu)  # upstream point
            bxx[di + nx - 1, dj + ny - 1] = (a1 - a0) / dx
            byy[di + nx - 1, dj + ny - 1] = (b1 - b0) / dx
            bxy[di + nx - 1, dj + ny - 1] = (c1 - c0) / dx
    return bxx, byy, bxy


@njit(cache=True)
def _newton_parts(px, py, sx, sy, g, r, dxx, dyy, dxy, F):
    """Per element of the proximal form F(p) = p − Π_g(p − r s) of Coulomb's law: F (2, ny, nx) and the
    projection's derivative D (symmetric 2 × 2: dxx, dyy, dxy); Π_g is the projection on the disc |p| ≤ g."""
    ny, nx = px.shape
    for j in range(ny):
        for i in range(nx):
            zx = px[j, i] - r * sx[j, i]
            zy = py[j, i] - r * sy[j, i]
            zn = np.sqrt(zx * zx + zy * zy)
            gg = g[j, i]
            if zn <= gg:
                F[0, j, i] = px[j, i] - zx
                F[1, j, i] = py[j, i] - zy
                dxx[j, i] = 1.0
                dyy[j, i] = 1.0
                dxy[j, i] = 0.0
            else:
                f = gg / zn
                F[0, j, i] = px[j, i] - f * zx
                F[1, j, i] = py[j, i] - f * zy
                ux = zx / zn
                uy = zy / zn
                dxx[j, i] = f * (1.0 - ux * ux)
                dyy[j, i] = f * (1.0 - uy * uy)
                dxy[j, i] = -f * ux * uy


@njit(cache=True)
def _march(vx, vy, dxx, dyy, dxy, r, s0x, s0y, ux_, uy_, uxy, out):
    """Preconditioner: solve (I − D (I + r T)) x = v with T the part of B that couples an element to itself
    (s0) and to its upstream neighbour (u) along the rolling direction, by marching from the leading edge
    (T is block lower bidiagonal in that order)."""
    ny, nx = vx.shape
    for j in range(ny):
        qx = 0.0  # x of the upstream neighbour
        qy = 0.0
        for i in range(nx - 1, -1, -1):
            # row: x − D (x + r (S0 x + U q)) = v  ⇒  (I − D (I + r S0)) x = v + r D U q
            tx = ux_ * qx + uxy * qy
            ty = uxy * qx + uy_ * qy
            rx = vx[j, i] + r * (dxx[j, i] * tx + dxy[j, i] * ty)
            ry = vy[j, i] + r * (dxy[j, i] * tx + dyy[j, i] * ty)
            m11 = 1.0 - dxx[j, i] * (1.0 + r * s0x)
            m12 = -dxy[j, i] * (1.0 + r * s0y)
            m21 = -dxy[j, i] * (1.0 + r * s0x)
            m22 = 1.0 - dyy[j, i] * (1.0 + r * s0y)
            det = m11 * m22 - m12 * m21
            xx = (m22 * rx - m12 * ry) / det
            xy = (m11 * ry - m21 * rx) / det
            out[0, j, i] = xx
            out[1, j, i] = xy
            qx = xx
            qy = xy


class _Operator:
    """The steady-rolling operator B of one grid (normalised units), applied by FFT convolution."""

    def __init__(self, ab_ratio, nu, nx, ny):
        self.nx, self.ny = nx, ny
        self.ah = np.sqrt(ab_ratio)
        self.bh = 1.0 / self.ah
        self.dx, self.dy = 2 * self.ah / nx, 2 * self.bh / ny
        bxx, byy, bxy = _rolling_operator(nx, ny, self.dx, self.dy, nu)  # (2nx−1, 2ny−1), index di, dj
        self.shape = (2 * ny, 2 * nx)
        di = np.arange(-(nx - 1), nx) % (2 * nx)
        dj = np.arange(-(ny - 1), ny) % (2 * ny)
        self.k = []
        for kern in (bxx, byy, bxy):
            full = np.zeros(self.shape)
            full[np.ix_(dj, di)] = kern.T
            self.k.append(sp_fft.rfft2(full))
        c = (nx - 1, ny - 1)
        self.self_x, self.self_y = bxx[c], byy[c]
        up = (nx - 2, ny - 1)  # di = i_field − i_source = −1: the source one element upstream
        self.up_x, self.up_y, self.up_xy = bxx[up], byy[up], bxy[up]
        x = -self.ah + (np.arange(nx) + 0.5) * self.dx
        y = -self.bh + (np.arange(ny) + 0.5) * self.dy
        self.X, self.Y = np.meshgrid(x, y)
        q = 1 - (self.X / self.ah) ** 2 - (self.Y / self.bh) ** 2
        self.inside = q > 0
        g = np.sqrt(np.where(self.inside, q, 0.0))
        self.g = g * (2 * np.pi / 3) / (g.sum() * self.dx * self.dy)  # exact load: Σ g dA = N/(p0 c²)

    def apply(self, px, py):
        """(B p)_x, (B p)_y on the grid (tractions outside the contact must be zero)."""
        fx = sp_fft.rfft2(px, self.shape)
        fy = sp_fft.rfft2(py, self.shape)
        kxx, kyy, kxy = self.k
        bx = sp_fft.irfft2(kxx * fx + kxy * fy, self.shape)[: self.ny, : self.nx]
        by = sp_fft.irfft2(kxy * fx + kyy * fy, self.shape)[: self.ny, : self.nx]
        return bx, by


_OPERATORS: dict = {}


def _operator(ab_ratio, nu, nx, ny) -> _Operator:
    key = (float(ab_ratio), float(nu), int(nx), int(ny))
    op = _OPERATORS.get(key)
    if op is None:
        if len(_OPERATORS) > 64:
            _OPERATORS.clear()
        op = _OPERATORS[key] = _Operator(*key)
    return op


def solve_normalised(ab_ratio, nu, xs, es, ps, nx, ny, tol=1e-10, max_newton=60, start=None):
    """The steady rolling problem in normalised form (lengths in c = √(ab), tractions in μ p0, creepages
    ξ* = xs, η* = es, φ* = ps): semismooth Newton on F(p) = p − Π_g(p − r s(p)) = 0 with s = w − B p, each
    Newton system by GMRES (FFT products, line-marching preconditioner), backtracking on max |F|.
    Returns (fx, fy, mz, px, py, op, newton_iterations, residual): fx = Fx/(μN), fy = Fy/(μN), mz = Mz/(μNc)."""
    op = _operator(ab_ratio, nu, nx, ny)
    wx = np.pi * (xs - ps * op.Y)
    wy = np.pi * (es + ps * op.X)
    r = 1.0 / abs(op.self_x)
    if start is None:
        px, py = np.zeros((ny, nx)), np.zeros((ny, nx))
    else:
        px, py = start[0].copy(), start[1].copy()
    F = np.empty((2, ny, nx))
    dxx, dyy, dxy = np.empty((ny, nx)), np.empty((ny, nx)), np.empty((ny, nx))
    pre = np.empty((2, ny, nx))
    n = nx * ny

    def residual(px, py):
        bx, by = op.apply(px, py)
        _newton_parts(px, py, wx - bx, wy - by, op.g, r, dxx, dyy, dxy, F)
        return float(np.max(np.abs(F))), float(np.sum(F * F))

    res, merit = residual(px, py)
    it = 0
    while res > tol and it < max_newton:
        it += 1
        D = (dxx.copy(), dyy.copy(), dxy.copy())

        def jv(v, D=D):
            vx, vy = v[:n].reshape(ny, nx), v[n:].reshape(ny, nx)
            bx, by = op.apply(vx, vy)
            zx, zy = vx + r * bx, vy + r * by
            return np.concatenate([(vx - (D[0] * zx + D[2] * zy)).ravel(), (vy - (D[2] * zx + D[1] * zy)).ravel()])

        def mv(v, D=D):
            _march(
                v[:n].reshape(ny, nx),
                v[n:].reshape(ny, nx),
                D[0],
                D[1],
                D[2],
                r,
                op.self_x,
                op.self_y,
                op.up_x,
                op.up_y,
                op.up_xy,
                pre,
            )
            return pre.reshape(-1).copy()

        J = spla.LinearOperator((2 * n, 2 * n), matvec=jv)
        M = spla.LinearOperator((2 * n, 2 * n), matvec=mv)
        dp, _ = spla.gmres(J, -F.reshape(-1), M=M, rtol=min(1e-4, 0.1 * res), atol=0.0, restart=80, maxiter=30)
        lam = 1.0
        for _ in range(40):  # backtracking on the merit |F|² (Armijo with a small constant)
            nxp = px + lam * dp[:n].reshape(ny, nx)
            nyp = py + lam * dp[n:].reshape(ny, nx)
            new, new_merit = residual(nxp, nyp)
            if new_merit <= (1.0 - 1e-4 * lam) * merit or lam < 1e-8:
                break
            lam *= 0.5
        px, py, res, merit = nxp, nyp, new, new_merit
    dA = op.dx * op.dy / (2 * np.pi / 3)  # per μN: Σ t dA / Σ g dA
    fx = float(px.sum() * dA)
    fy = float(py.sum() * dA)
    mz = float((op.X * py - op.Y * px).sum() * dA)
    return fx, fy, mz, px, py, op, it, res


@dataclass
class ExactResult:
    """Forces of the rail on the wheel and the fields on the (ny, nx) grid (x along rolling, leading edge at
    +a; index [j, i] = (y_j, x_i))."""

    Fx: float
    Fy: float
    Mz: float
    x: np.ndarray
    y: np.ndarray
    px: np.ndarray  # Pa
    py: np.ndarray
    sx: np.ndarray  # slip velocity / V (–)
    sy: np.ndarray
    inside: np.ndarray  # bool
    adhesion: np.ndarray  # bool: in contact and |p| below the bound
    iterations: int  # Newton iterations
    residual: float


def _check(name, v, positive=True):
    v = float(v)
    if not np.isfinite(v) or (positive and not v > 0):
        raise InputError(
            f"exact rolling contact: {name} must be {'positive and ' if positive else ''}finite, got {v!r}"
        )
    return v


def exact_rolling(
    a, b, N, xi, eta, phi, mu=0.3, G=82e9, nu=0.28, grid=(50, 50), tol=1e-10, max_newton=60
) -> ExactResult:
    """Kalker's exact steady rolling solution of one Hertzian contact (see the module). ``grid`` = (nx, ny)
    elements along x (rolling) and y; ``tol``: largest residual of Coulomb's law per element, in μ p0."""
    a, b, N, mu, G = (_check(k, v) for k, v in (("a", a), ("b", b), ("N", N), ("mu", mu), ("G", G)))
    xi, eta, phi = (_check(k, v, False) for k, v in (("xi", xi), ("eta", eta), ("phi", phi)))
    if not 0 <= nu < 0.5:
        raise InputError(f"exact rolling contact: Poisson's ratio must lie in [0, 0.5), got {nu!r}")
    nx, ny = (int(v) for v in grid)
    if not (4 <= nx <= 400 and 4 <= ny <= 400):
        raise InputError(f"exact rolling contact: grid {grid} must have 4 … 400 elements each way")
    p0 = 3 * N / (2 * np.pi * a * b)
    c = np.sqrt(a * b)
    k = G / (mu * p0)
    xs, es, ps = k * xi, k * eta, k * phi * c
    fx, fy, mz, tx, ty, op, it, res = solve_normalised(a / b, nu, xs, es, ps, nx, ny, tol, max_newton)
    if not res <= tol:
        raise InputError(f"exact rolling contact: not converged after {it} Newton iterations (residual {res:.2e})")
    bx, by = op.apply(tx, ty)
    sx = np.where(op.inside, np.pi * (xs - ps * op.Y) - bx, 0.0)
    sy = np.where(op.inside, np.pi * (es + ps * op.X) - by, 0.0)
    adh = op.inside & (np.hypot(tx, ty) < op.g * (1 - 1e-6))
    unit = mu * p0 / (np.pi * G)  # the solver's slip unit
    return ExactResult(
        fx * mu * N,
        fy * mu * N,
        mz * mu * N * c,
        op.X[0] * c,
        op.Y[:, 0] * c,
        tx * mu * p0,
        ty * mu * p0,
        np.where(adh, 0.0, sx * unit),
        np.where(adh, 0.0, sy * unit),
        op.inside.copy(),
        adh,
        int(it),
        float(res),
    )
