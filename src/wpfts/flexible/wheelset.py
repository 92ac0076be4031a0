"""Finite-element model of a wheelset: Timoshenko beam elements for the axle, rigid lumped wheels and discs.

The axle (axis x) is discretised into two-node beam elements with six degrees of freedom per node:
axial u, lateral bending v and its rotation θ_v, vertical bending w and its rotation θ_w, torsion φ.
Bending stiffness is Timoshenko's (shear parameter Φ = 12EI/(κGA L²), κ = 6(1 + ν)/(7 + 6ν) for a solid
circular section) with the consistent translational and rotary inertia of the cubic interpolation;
axial and torsional elements are linear. Wheels, brake discs and axleboxes are rigid bodies lumped at
axle nodes (mass in u, v, w; polar inertia in φ; diametral inertia in θ_v, θ_w). Simplification (stated
in ``docs/model.md``): the wheels are rigid, so the wheel-web (umbrella) modes are absent; they matter for
out-of-roundness above a few hundred hertz. The normal modes below a cut-off are returned mass-normalised,
for use in modal form.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.linalg import eigh
from threadpoolctl import threadpool_limits

from wpfts.errors import InputError
from wpfts.files import RESOURCES, read_yaml

DOF = 6  # u, v, th_v, w, th_w, phi
DEFAULT_FILE = RESOURCES / "wheelset" / "passenger_wheelset.yaml"


@dataclass(frozen=True)
class WheelsetFE:
    x: np.ndarray  # node positions, m
    K: np.ndarray
    M: np.ndarray
    lumped: tuple  # (name, node index, mass, polar, diametral)

    def modes(self, f_max: float = 1280.0, f_rigid: float = 1.0):
        """Elastic normal modes below f_max (Hz): (frequencies Hz, mass-normalised shapes (ndof, n))."""
        # one BLAS thread for the eigensolver and the products of the canonical basis alike: bitwise reproducible
        # (see flexible.track; the products alone moved the shapes by 8e-17 between one and two threads)
        with threadpool_limits(limits=1, user_api="blas"):
            w2, V = eigh(self.K, self.M)
            V = canonical_modes(w2, V, self.M)
        f = np.sqrt(np.clip(w2, 0, None)) / (2 * np.pi)
        keep = (f > f_rigid) & (f < f_max)
        return f[keep], V[:, keep]

    def rigid_properties(self) -> dict:
        """Mass and the inertias about the centre (x = 0) from the mass matrix: mass, spin, roll/yaw."""
        n = self.x.size
        ones_v = np.zeros(n * DOF)
        ones_v[1::DOF] = 1.0
        mass = ones_v @ self.M @ ones_v
        spin = np.zeros(n * DOF)
        spin[5::DOF] = 1.0
        # a rigid rotation about the vertical axis: v = x·θ, θ_v = θ
        yaw = np.zeros(n * DOF)
        yaw[1::DOF] = self.x
        yaw[2::DOF] = 1.0
        return {"mass": float(mass), "spin": float(spin @ self.M @ spin), "yaw": float(yaw @ self.M @ yaw)}


def canonical_modes(w2: np.ndarray, V: np.ndarray, M, rel_tol: float = 1e-9) -> np.ndarray:
    """Mode shapes (columns of V, M-orthonormal, eigenvalues ``w2`` ascending) in a basis fixed by the
    eigenspaces themselves rather than by the eigensolver.

    An eigensolver returns each shape up to its sign, and within a repeated eigenvalue (the axisymmetric
    wheelset's vertical and lateral bending, the two identical rails) any orthonormal basis of its eigenspace;
    which one depends on the LAPACK kernels the CPU runs (an Intel and an AMD machine gave different ones). Here
    each eigenspace (eigenvalues within ``rel_tol`` of each other) is spanned by the M-orthogonal projections of
    fixed vectors (seeded normal draws, the same on every machine) onto it, M-orthonormalised in order: a single
    mode gets the sign that makes its projection positive. So the modal coordinates, and a state written in
    them, mean the same on every machine. The physics does not depend on the basis."""
    n, m = V.shape
    U = np.random.default_rng(20261217).standard_normal((n, 4))
    # the fixed vectors' M-projections onto the modes, as coefficients: V has Vᵀ M V = I, so within an eigenspace
    # the M-inner products of its vectors V c are the plain ones of their coefficients c
    C = V.T @ (M @ U)
    out = np.empty((n, m))
    i = 0
    while i < m:
        j = i + 1
        while j < m and abs(w2[j] - w2[i]) <= rel_tol * max(abs(w2[i]), 1e-300):
            j += 1
        if j - i > U.shape[1]:
            raise ValueError(f"{j - i} modes share one eigenvalue ({w2[i]:.6g}): more than canonical_modes handles")
        Q = C[i:j, : j - i].copy()
        for k in range(j - i):  # Gram–Schmidt, in order
            Q[:, k] -= Q[:, :k] @ (Q[:, :k].T @ Q[:, k])
            Q[:, k] /= np.sqrt(Q[:, k] @ Q[:, k])
        out[:, i:j] = V[:, i:j] @ Q
        i = j
    return out


def _beam_plane(EI, kGA, rhoA, rhoI, L):
    phi = 12 * EI / (kGA * L * L)
    k = (
        EI
        / (L**3 * (1 + phi))
        * np.array(
            [
                [12, 6 * L, -12, 6 * L],
                [6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L],
                [-12, -6 * L, 12, -6 * L],
                [6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L],
            ]
        )
    )
    m = (
        rhoA
        * L
        / 420
        * np.array(
            [
                [156, 22 * L, 54, -13 * L],
                [22 * L, 4 * L * L, 13 * L, -3 * L * L],
                [54, 13 * L, 156, -22 * L],
                [-13 * L, -3 * L * L, -22 * L, 4 * L * L],
            ]
        )
    )
    m += (
        rhoI
        / (30 * L)
        * np.array(
            [
                [36, 3 * L, -36, 3 * L],
                [3 * L, 4 * L * L, -3 * L, -L * L],
                [-36, -3 * L, 36, -3 * L],
                [3 * L, -L * L, -3 * L, 4 * L * L],
            ]
        )
    )
    return k, m


def assemble(sections, lumped, E=2.1e11, nu=0.3, rho=7850.0, element_length=0.02) -> WheelsetFE:
    """FE model of an axle of circular ``sections`` [(x0, x1, d)] with rigid ``lumped`` bodies
    [(name, x, mass, polar, diametral)]; elements no longer than ``element_length``; nodes at every
    section end and lumped station."""
    if not sections:
        raise InputError("wheelset FE: no axle sections")
    G = E / (2 * (1 + nu))
    kappa = 6 * (1 + nu) / (7 + 6 * nu)
    stations = {round(s[0], 9) for s in sections} | {round(s[1], 9) for s in sections}
    stations |= {round(lb[1], 9) for lb in lumped}
    pts = sorted(stations)
    x = [pts[0]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(np.ceil((b - a) / element_length - 1e-9)))
        x.extend(np.linspace(a, b, n + 1)[1:])
    x = np.array(x)
    nn = x.size
    K = np.zeros((nn * DOF, nn * DOF))
    M = np.zeros_like(K)
    for e in range(nn - 1):
        xm = 0.5 * (x[e] + x[e + 1])
        sec = [s for s in sections if s[0] - 1e-12 <= xm <= s[1] + 1e-12]
        if not sec:
            raise InputError(f"wheelset FE: no axle section covers x = {xm:.4f} m")
        d = sec[0][2]
        A, I = np.pi * d * d / 4, np.pi * d**4 / 64
        J = 2 * I
        L = x[e + 1] - x[e]
        kb, mb = _beam_plane(E * I, kappa * G * A, rho * A, rho * I, L)
        idx = np.array([e * DOF, (e + 1) * DOF])
        for plane in ((1, 2), (3, 4)):  # (v, th_v) and (w, th_w)
            dofs = np.array([idx[0] + plane[0], idx[0] + plane[1], idx[1] + plane[0], idx[1] + plane[1]])
            K[np.ix_(dofs, dofs)] += kb
            M[np.ix_(dofs, dofs)] += mb
        for off, stiff, inert in ((0, E * A / L, rho * A * L), (5, G * J / L, rho * J * L)):
            dofs = idx + off
            K[np.ix_(dofs, dofs)] += stiff * np.array([[1, -1], [-1, 1]])
            M[np.ix_(dofs, dofs)] += inert / 6 * np.array([[2, 1], [1, 2]])
    placed = []
    for name, xl, m, ip, idm in lumped:
        i = int(np.argmin(np.abs(x - xl)))
        b = i * DOF
        for k_ in (0, 1, 3):
            M[b + k_, b + k_] += m
        M[b + 5, b + 5] += ip
        M[b + 2, b + 2] += idm
        M[b + 4, b + 4] += idm
        placed.append((name, i, m, ip, idm))
    return WheelsetFE(x, K, M, tuple(placed))


def load_wheelset(path: str | Path = DEFAULT_FILE, element_length: float = 0.02) -> WheelsetFE:
    """The wheelset FE model of a data file (``src/wpfts/resources/wheelset/passenger_wheelset.yaml``)."""
    path = Path(path)
    try:
        raw = read_yaml(path, "wheelset file")
        mat = raw["material"]
        sections = [tuple(float(v) for v in s) for s in raw["axle"]]
        lumped = [
            (str(b["name"]), float(b["x"]), float(b["mass"]), float(b["polar"]), float(b["diametral"]))
            for b in raw["lumped"]
        ]
    except InputError:
        raise
    except (KeyError, TypeError, ValueError) as e:
        raise InputError(f"wheelset file '{path}': cannot be read ({e!r})") from e
    return assemble(sections, lumped, float(mat["E"]), float(mat["nu"]), float(mat["rho"]), element_length)
