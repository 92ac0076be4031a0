"""Gaussian RBF network over (α1, α2) (paper Eqs. 19–20) with per-centre widths, a bias and honest
leave-one-out selection of its hyperparameters.

o(α) = Σ_j w_j exp(−‖α − c_j‖²/(2σ_j²)) + b, centres c_j at the samples (inputs scaled to [0, 1]² by the
design bounds); σ_j = k·(distance from c_j to its p-th nearest other centre); w, b by ridge least squares
with penalty λ on w only. (k, p, λ) minimise the leave-one-out RMSE where each left-out sample is removed
as data *and* as a centre, and the widths are recomputed without it (the hat-matrix shortcut would keep its
basis function and underestimate the error; ``shared/reference/workflow_surrogate.md`` §C.6).
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from itertools import product
from pathlib import Path

import numpy as np
from scipy.spatial.distance import cdist

from wpfts.errors import InputError
from wpfts.files import atomic_path

K_GRID = (0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0, 5.6, 8.0)
P_GRID = (1, 2, 4, 8)
LAMBDA_GRID = (1e-10, 1e-8, 1e-6, 1e-4, 1e-2)
MIN_SAMPLES = 10


def _widths(C, k, p):
    d = np.sort(cdist(C, C), axis=1)
    return k * d[:, min(p, C.shape[0] - 1)]


def _features(X, C, sig):
    return np.hstack([np.exp(-(cdist(X, C) ** 2) / (2 * sig[None, :] ** 2)), np.ones((X.shape[0], 1))])


def _fit(X, y, k, p, lam):
    sig = _widths(X, k, p)
    Phi = _features(X, X, sig)
    R = lam * np.eye(X.shape[0] + 1)
    R[-1, -1] = 0.0
    coef = np.linalg.solve(Phi.T @ Phi + R, Phi.T @ y)
    return sig, coef


def _loo_rmse(X, y, k, p, lam):
    err = np.empty(X.shape[0])
    idx = np.arange(X.shape[0])
    for i in idx:
        m = idx != i
        sig, coef = _fit(X[m], y[m], k, p, lam)
        err[i] = (_features(X[i : i + 1], X[m], sig) @ coef)[0] - y[i]
    return float(np.sqrt(np.mean(err**2)))


def _loo_rmse_batched(X, y, k, p, lams):
    """The leave-one-out RMSE of :func:`_loo_rmse` for every λ in ``lams`` at once: all n left-out fits as
    one batch. Leaving sample i out as data and as a centre is done by zeroing its row and its column of
    the design matrix (with the ridge penalty on it, its weight is then exactly 0 and decouples), and its
    neighbours' widths are taken from the sorted distances without it. ``y`` is one response (n,), giving
    an array of one RMSE per λ, or m responses (n, m) on the same samples, giving (len(lams), m): the design
    matrices depend on the samples only, so the responses share their products and factorisations."""
    n = X.shape[0]
    D = cdist(X, X)
    order = np.argsort(D, axis=1, kind="stable")
    Ds = np.take_along_axis(D, order, axis=1)
    rank = np.empty_like(order)
    np.put_along_axis(rank, order, np.arange(n)[None, :].repeat(n, axis=0), axis=1)
    pp = min(p, n - 2)
    # S[i, j]: width of centre j when sample i is left out
    S = k * np.where(rank.T <= pp, Ds[:, pp + 1][None, :], Ds[:, pp][None, :])
    F = np.exp(-(D[None, :, :] ** 2) / (2 * S[:, None, :] ** 2))  # [i, a, j]
    eye = np.eye(n, dtype=bool)
    idx = np.arange(n)
    Phi = np.concatenate([F, np.ones((n, n, 1))], axis=2)
    Phi[idx, idx, :] = 0.0  # row a = i
    Phi[idx, :, idx] = 0.0  # column j = i
    PhiT = np.ascontiguousarray(Phi.transpose(0, 2, 1))
    G = np.matmul(PhiT, Phi)
    Y = y.reshape(n, -1)
    h = np.matmul(PhiT, Y)  # [i, j, response]
    pred_row = np.concatenate([F[idx, idx, :], np.ones((n, 1))], axis=1)  # features of x_i
    pred_row[:, :n][eye] = 0.0
    out = np.empty((len(lams), Y.shape[1]))
    for m, lam in enumerate(lams):
        R = lam * np.eye(n + 1)
        R[-1, -1] = 0.0
        coef = np.linalg.solve(G + R[None], h)
        err = np.einsum("ij,ijr->ir", pred_row, coef) - Y
        out[m] = np.sqrt(np.mean(err**2, axis=0))
    return out if y.ndim == 2 else out[:, 0]


@dataclass(frozen=True)
class RBFNetwork:
    """A fitted network: centres (scaled inputs), widths, weights, bias, the input bounds, its LOO RMSE."""

    centres: np.ndarray
    widths: np.ndarray
    weights: np.ndarray
    bias: float
    lower: np.ndarray
    upper: np.ndarray
    k: float
    p: int
    lam: float
    loo_rmse: float

    def scale(self, A):
        return (np.atleast_2d(np.asarray(A, float)) - self.lower) / (self.upper - self.lower)

    def __call__(self, A) -> np.ndarray:
        """The response at design points A, shape (n, 2) in the original α units."""
        Phi = _features(self.scale(A), self.centres, self.widths)
        return Phi[:, :-1] @ self.weights + self.bias


def fit_rbf(A, y, bounds) -> RBFNetwork:
    """Fit the network to samples A (n, 2) and responses y (n,), choosing (k, p, λ) by honest LOO."""
    return fit_rbfs(A, np.asarray(y, float)[:, None], bounds)[0]


def fit_rbfs(A, Y, bounds) -> list[RBFNetwork]:
    """One network per column of Y (n, m) on the same samples A (n, 2), each with its own (k, p, λ) chosen by
    honest LOO as :func:`fit_rbf` chooses it; the leave-one-out fits of all columns run as one batch."""
    A = np.atleast_2d(np.asarray(A, float))
    Y = np.asarray(Y, float)
    if Y.ndim != 2 or A.shape[0] != Y.shape[0] or A.shape[1] != 2:
        raise InputError("RBF: design points must be (n, 2) with one response each")
    if A.shape[0] < MIN_SAMPLES:
        raise InputError(f"RBF: {A.shape[0]} samples; the network needs at least {MIN_SAMPLES}")
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(Y))):
        raise InputError("RBF: NaN in the design points or responses")
    lower = np.array([bounds["alpha1"][0], bounds["alpha2"][0]], float)
    upper = np.array([bounds["alpha1"][1], bounds["alpha2"][1]], float)
    X = (A - lower) / (upper - lower)
    best = [None] * Y.shape[1]
    for k, p in product(K_GRID, P_GRID):
        if p >= X.shape[0] - 1:
            continue
        for lam, errors in zip(LAMBDA_GRID, _loo_rmse_batched(X, Y, k, p, LAMBDA_GRID)):
            for c, e in enumerate(errors):
                if best[c] is None or e < best[c][0]:
                    best[c] = (float(e), k, p, lam)
    nets = []
    for (e, k, p, lam), y in zip(best, Y.T):
        sig, coef = _fit(X, y, k, p, lam)
        nets.append(RBFNetwork(X, sig, coef[:-1], float(coef[-1]), lower, upper, k, p, lam, e))
    return nets


_ARRAYS = ("centres", "widths", "weights", "lower", "upper")


def write_networks(nets: dict[str, RBFNetwork], path: str | os.PathLike, note: str = "") -> None:
    """Write fitted networks {name: network} as JSON (every number as Python's repr: read back exactly)."""
    doc = {
        "note": note,
        "networks": {
            k: {f: (v.tolist() if f in _ARRAYS else v) for f, v in asdict(n).items()} for k, n in nets.items()
        },
    }
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(doc, indent=1))


def read_networks(path: str | os.PathLike) -> dict[str, RBFNetwork]:
    """The networks written by :func:`write_networks`."""
    try:
        doc = json.loads(Path(path).read_text())
        return {
            k: RBFNetwork(**{f: (np.asarray(v, float) if f in _ARRAYS else v) for f, v in n.items()})
            for k, n in doc["networks"].items()
        }
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise InputError(f"surrogates file '{path}': cannot be read ({e})") from e
