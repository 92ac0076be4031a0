"""EN 12299 ride comfort: frequency weightings Wb, Wc, Wd and the mean comfort index N_MV (paper Eq. 10).

Weightings: the analogue transfer functions of ISO 8041 / ISO 2631-4 (band limits, acceleration–velocity
transition, upward step), parameters from ``shared/reference/vehicle_contact.md`` §4.1 (Wb: f3 = f4 = 16 Hz,
Q4 = 0.55, f5 = 2.5 Hz, Q5 = 0.9, f6 = 4 Hz, Q6 = 0.95, K = 1.024; Wd: f3 = f4 = 2 Hz, Q4 = 0.63;
Wc: f3 = f4 = 8 Hz, Q4 = 0.63; band limits 0.4 and 100 Hz, Q = 1/√2). EN 12299's own table was not available;
the ISO 8041 set is used and stated. They are applied in the frequency domain (|H| and phase of the
analogue filter on the FFT grid), which avoids the bilinear transform's warping near 100 Hz. The transforms
are scipy.fft's: the same pocketfft as numpy.fft, bit for bit, but with its plans cached, which halves the
time of a record whose length is prime (the default case's 135 841 samples, Bluestein's algorithm each time).

N_MV = 6·√((a_XP95^Wd)² + (a_YP95^Wd)² + (a_ZP95^Wb)²): a_P95 is the 95th percentile of the weighted
floor accelerations' RMS values over consecutive, non-overlapping 5 s blocks (EN 12299 uses 60 blocks =
5 min; a shorter run uses the blocks it has, at least one).
"""

from __future__ import annotations

import numpy as np
from scipy import fft as sp_fft

from wpfts.errors import InputError

_Q = 1 / np.sqrt(2)
#: f1, Q1, f2, Q2, f3, f4, Q4, f5, Q5, f6, Q6, K  (None: that stage absent)
WEIGHTINGS = {
    "Wb": (0.4, _Q, 100.0, _Q, 16.0, 16.0, 0.55, 2.5, 0.9, 4.0, 0.95, 1.024),
    "Wc": (0.4, _Q, 100.0, _Q, 8.0, 8.0, 0.63, None, None, None, None, 1.0),
    "Wd": (0.4, _Q, 100.0, _Q, 2.0, 2.0, 0.63, None, None, None, None, 1.0),
}
BLOCK_S = 5.0


def weighting_response(name: str, f) -> np.ndarray:
    """Complex response H(j2πf) of weighting ``name`` at frequencies f (Hz)."""
    if name not in WEIGHTINGS:
        raise InputError(f"comfort weighting '{name}': unknown (known: {', '.join(WEIGHTINGS)})")
    f1, q1, f2, q2, f3, f4, q4, f5, q5, f6, q6, K = WEIGHTINGS[name]
    s = 2j * np.pi * np.asarray(f, dtype=float)
    w1, w2, w3, w4 = (2 * np.pi * v for v in (f1, f2, f3, f4))
    H = s**2 / (s**2 + w1 * s / q1 + w1**2)
    H = H * w2**2 / (s**2 + w2 * s / q2 + w2**2)
    H = H * (1 + s / w3) / (1 + s / (q4 * w4) + s**2 / w4**2)
    if f5 is not None:
        w5, w6 = 2 * np.pi * f5, 2 * np.pi * f6
        H = H * (s**2 + w5 * s / q5 + w5**2) / (s**2 + w6 * s / q6 + w6**2)
    return K * H


def weighted(signal, fs: float, name: str) -> np.ndarray:
    """The signal (m/s², sampled at fs Hz) filtered by weighting ``name`` in the frequency domain."""
    x = np.asarray(signal, dtype=float)
    if x.ndim != 1 or not np.all(np.isfinite(x)):
        raise InputError("comfort: the acceleration signal must be a finite 1-D array")
    if fs < 200:
        raise InputError(f"comfort: sampling rate {fs} Hz is too low for the 100 Hz band limit (>= 200 Hz)")
    X = sp_fft.rfft(x)
    f = np.fft.rfftfreq(x.size, 1 / fs)
    return sp_fft.irfft(X * weighting_response(name, f), n=x.size)


def block_rms(x, fs: float, block_s: float = BLOCK_S) -> np.ndarray:
    """RMS values of consecutive, non-overlapping blocks of ``block_s`` seconds (a partial last block dropped)."""
    n = int(round(block_s * fs))
    nb = len(x) // n
    if nb < 1:
        raise InputError(f"comfort: the run lasts {len(x) / fs:.2f} s, shorter than one {block_s:g} s block")
    return np.sqrt(np.mean(np.asarray(x[: nb * n]).reshape(nb, n) ** 2, axis=1))


def p95(x, fs: float, weighting: str) -> float:
    """95th percentile of the 5 s RMS values of the weighted signal (m/s²)."""
    return float(np.percentile(block_rms(weighted(x, fs, weighting), fs), 95))


def mean_comfort(ax, ay, az, fs: float) -> float:
    """N_MV of floor accelerations ax, ay (Wd) and az (Wb), m/s² at fs Hz (paper Eq. 10)."""
    return float(6.0 * np.sqrt(p95(ax, fs, "Wd") ** 2 + p95(ay, fs, "Wd") ** 2 + p95(az, fs, "Wb") ** 2))
