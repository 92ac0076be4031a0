"""Track irregularities: spectra, seeded synthesis, combination into the two rails, measured files.

Spectra (one-sided, as functions of the spatial frequency f in 1/m, returned in m²/(1/m)); sources and
computed RMS values in ``shared/reference/vehicle_contact.md`` §5:

* ``tbt3352``: the Chinese high-speed ballastless track spectrum TB/T 3352-2014, S(f) = A/fⁿ piecewise
  (mm²/(1/m)), valid for wavelengths 2–200 m; the default, as a measured-like high-speed line;
* ``german_low`` / ``german_high``: the German (ORE B176) low- and high-disturbance spectra in Ω = 2πf,
  S(Ω) = A Ω_c²/((Ω² + Ω_r²)(Ω² + Ω_c²)) and the cross-level/gauge forms, taken as one-sided in Ω
  (S(f) = 2π S(Ω)); the cross-level spectrum is of the angle and is converted to a height difference over
  2b = 1.5 m.

Synthesis: the random-phase trigonometric series x(s) = Σ_k √(2 S(f_k) Δf) cos(2π f_k s + φ_k) on the
harmonics f_k = k/L of the track length L, band-limited to [1/λ_max, 1/λ_min], evaluated by one inverse FFT;
phases from ``numpy.random.default_rng(seed)``, one stream per component in a fixed order. The variance
over the track is exactly Σ S Δf.

Rails (track frame, ``docs/conventions.md``): lateral irregularities y positive towards the right rail,
vertical z positive **down**; y_left = alignment − gauge/2, y_right = alignment + gauge/2,
z_left = vertical − cross-level/2, z_right = vertical + cross-level/2 (gauge > 0 widens the track,
cross-level > 0 lowers the right rail).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wpfts.config import keys_of
from wpfts.errors import InputError

COMPONENTS = ("vertical", "alignment", "cross_level", "gauge")
B_HALF = 0.75  # m, half the rail-centre distance, for the German cross-level angle

# TB/T 3352-2014: segment boundaries f (1/m), A (mm²/(1/m)·(1/m)^n), n
_TBT = {
    "vertical": (
        (0.005, 0.0187, 0.0474, 0.1533, 0.5),
        (1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4),
        (3.3891, 1.9271, 1.3643, 3.4516),
    ),
    "alignment": ((0.005, 0.0450, 0.1234, 0.5), (3.9513e-3, 1.1047e-2, 7.5633e-4), (1.8670, 1.5354, 2.8171)),
    "cross_level": ((0.005, 0.0258, 0.1163, 0.5), (3.6148e-3, 4.3685e-2, 4.5867e-3), (1.7278, 1.0461, 2.0939)),
    "gauge": ((0.005, 0.1090, 0.2938, 0.5), (5.4978e-2, 5.0701e-3, 1.8778e-4), (0.8282, 1.9037, 4.5948)),
}
# German spectra: Ω_c, Ω_r, Ω_s (rad/m), A_a, A_v, A_g (m·rad)
_GERMAN = {
    "german_low": (0.8246, 0.0206, 0.4380, 2.119e-7, 4.032e-7, 5.32e-8),
    "german_high": (0.8246, 0.0206, 0.4380, 6.125e-7, 1.080e-6, 1.032e-7),
}
SPECTRA = ("tbt3352", "german_low", "german_high")


def spectrum(name: str, component: str, f) -> np.ndarray:
    """One-sided PSD (m²/(1/m)) of ``component`` of spectrum ``name`` at spatial frequencies f (1/m)."""
    if name not in SPECTRA:
        raise InputError(f"irregularity spectrum '{name}': unknown (known: {', '.join(SPECTRA)})")
    if component not in COMPONENTS:
        raise InputError(f"irregularity component '{component}': unknown (known: {', '.join(COMPONENTS)})")
    f = np.asarray(f, dtype=float)
    if name == "tbt3352":
        edges, A, n = _TBT[component]
        out = np.zeros_like(f)
        for k in range(len(A)):
            m = (f >= edges[k]) & (f <= edges[k + 1]) if k == len(A) - 1 else (f >= edges[k]) & (f < edges[k + 1])
            out[m] = A[k] / f[m] ** n[k]
        # outside its validity range the spectrum is continued by its end segments
        lo, hi = f < edges[0], f > edges[-1]
        out[lo] = A[0] / f[lo] ** n[0]
        out[hi] = A[-1] / f[hi] ** n[-1]
        return out * 1e-6
    wc, wr, ws, Aa, Av, Ag = _GERMAN[name]
    w = 2 * np.pi * f
    base = wc**2 / ((w**2 + wr**2) * (w**2 + wc**2))
    if component == "vertical":
        s_w = Av * base
    elif component == "alignment":
        s_w = Aa * base
    elif component == "cross_level":
        s_w = (Av / B_HALF**2) * base * w**2 / (w**2 + ws**2) * (2 * B_HALF) ** 2  # angle → height over 2b
    else:
        s_w = Ag * base * w**2 / (w**2 + ws**2)
    return 2 * np.pi * s_w


def band_rms(name: str, component: str, wavelengths=(2.0, 200.0), n: int = 20001) -> float:
    """RMS (m) of a component over a wavelength band, from the integral of its spectrum."""
    f = np.geomspace(1 / wavelengths[1], 1 / wavelengths[0], n)
    return float(np.sqrt(np.trapezoid(spectrum(name, component, f), f)))


@dataclass(frozen=True)
class Irregularities:
    """Irregularities of the two rails on a uniform distance grid (m): lateral y (+ right), vertical z (+ down)."""

    s: np.ndarray
    y_left: np.ndarray
    y_right: np.ndarray
    z_left: np.ndarray
    z_right: np.ndarray
    source: str

    @property
    def step(self) -> float:
        return float(self.s[1] - self.s[0])

    def components(self) -> dict[str, np.ndarray]:
        """Alignment, gauge, vertical profile and cross-level from the two rails."""
        return {
            "alignment": 0.5 * (self.y_left + self.y_right),
            "gauge": self.y_right - self.y_left,
            "vertical": 0.5 * (self.z_left + self.z_right),
            "cross_level": self.z_right - self.z_left,
        }


def synthesise(
    name: str, length: float, step: float = 0.25, wavelengths=(2.0, 200.0), seed: int | tuple = 0
) -> Irregularities:
    """Seeded irregularities of spectrum ``name`` over ``length`` m sampled every ``step`` m (``seed``: an int, or
    a tuple of ints: numpy's seed sequence of its entries)."""
    if not (length > 0 and 0 < step <= 0.5 and 0 < wavelengths[0] < wavelengths[1] and step <= wavelengths[0] / 4):
        raise InputError(
            f"irregularities: length {length} m, step {step} m, wavelengths {wavelengths} m: need "
            "length > 0, 0 < step <= 0.5 m and step <= shortest wavelength / 4"
        )
    N = int(np.ceil(length / step)) + 1
    L = N * step
    k = np.arange(N // 2)
    f = k / L
    band = (f >= 1 / wavelengths[1]) & (f <= 1 / wavelengths[0]) & (k > 0)
    rng = np.random.default_rng(seed)
    comp = {}
    for c in COMPONENTS:  # fixed order: the same seed gives the same track
        phase = rng.uniform(0, 2 * np.pi, k.size)
        amp = np.zeros(k.size)
        amp[band] = np.sqrt(2 * spectrum(name, c, f[band]) / L)
        C = np.zeros(N, dtype=complex)
        C[: k.size] = amp * np.exp(1j * phase)
        comp[c] = (N * np.fft.ifft(C)).real
    s = np.arange(N) * step
    return Irregularities(
        s,
        comp["alignment"] - 0.5 * comp["gauge"],
        comp["alignment"] + 0.5 * comp["gauge"],
        comp["vertical"] - 0.5 * comp["cross_level"],
        comp["vertical"] + 0.5 * comp["cross_level"],
        f"{name} spectrum, {wavelengths[0]:g}-{wavelengths[1]:g} m, seed {_seed_text(seed)}",
    )


def _seed_text(seed) -> str:
    return str(seed) if isinstance(seed, (int, np.integer)) else str(list(seed))


FILE_COLUMNS = ("s_m", "y_left_mm", "y_right_mm", "z_left_mm", "z_right_mm")


def read_irregularities(path: str | os.PathLike) -> Irregularities:
    """A measured irregularity file: CSV with columns s_m, y_left_mm, y_right_mm, z_left_mm, z_right_mm
    (``#`` comments allowed), uniform distance step, lateral + right, vertical + down, mm."""
    import pandas as pd

    path = Path(path)
    try:
        df = pd.read_csv(path, comment="#")
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as e:
        raise InputError(f"irregularity file '{path}': cannot be read ({e})") from e
    missing = [c for c in FILE_COLUMNS if c not in df.columns]
    if missing:
        raise InputError(
            f"irregularity file '{path}': missing column(s) {', '.join(missing)}; expected "
            f"{', '.join(FILE_COLUMNS)} (distance in m, irregularities in mm)"
        )
    a = df[list(FILE_COLUMNS)].apply(pd.to_numeric, errors="coerce").to_numpy()
    if not np.all(np.isfinite(a)):
        row = int(np.flatnonzero(~np.isfinite(a).all(axis=1))[0])
        raise InputError(f"irregularity file '{path}': empty or non-numeric value in data row {row + 1}")
    s = a[:, 0]
    ds = np.diff(s)
    if s.size < 16 or np.any(ds <= 0):
        raise InputError(f"irregularity file '{path}': distances must increase (at least 16 rows)")
    if np.max(np.abs(ds - ds[0])) > 1e-6 * max(ds[0], 1e-9) + 1e-9:
        i = int(np.argmax(np.abs(ds - ds[0])))
        raise InputError(
            f"irregularity file '{path}': the distance step is not uniform (a gap between "
            f"s = {s[i]:.3f} and {s[i + 1]:.3f} m; step {ds[0]:.4g} m elsewhere)"
        )
    vals = a[:, 1:]
    peak = float(np.max(np.abs(vals)))
    if peak > 100.0:
        raise InputError(
            f"irregularity file '{path}': values up to {peak:.3g} mm are not track irregularities "
            "(wrong units? the columns are in mm)"
        )
    if 0 < peak < 0.05:
        raise InputError(
            f"irregularity file '{path}': the largest value is {peak:.3g} mm; the file looks like "
            "it holds metres in millimetre columns"
        )
    return Irregularities(s - s[0], *(vals[:, k] * 1e-3 for k in range(4)), f"file {path.name}")


def write_irregularities_csv(irr: Irregularities, path) -> None:
    """Write irregularities in the file format read by :func:`read_irregularities` (atomic)."""
    import pandas as pd

    from wpfts.tables import write_csv_table

    df = pd.DataFrame(
        {
            "s_m": irr.s,
            "y_left_mm": irr.y_left * 1e3,
            "y_right_mm": irr.y_right * 1e3,
            "z_left_mm": irr.z_left * 1e3,
            "z_right_mm": irr.z_right * 1e3,
        }
    )
    write_csv_table(
        df, path, header=f"track irregularities: {irr.source}\nlateral + towards the right rail, vertical + down; mm"
    )


def read_irregularities_h5(path: str | os.PathLike) -> Irregularities:
    """The irregularities written by the workflow's ``track`` rule (group ``irregularities``, m)."""
    import h5py

    from wpfts.files import H5_LOCKING

    try:
        with h5py.File(path, "r", locking=H5_LOCKING) as f:
            g = f["irregularities"]
            return Irregularities(
                *(g[k][()] for k in ("s", "y_left", "y_right", "z_left", "z_right")),
                str(g.attrs.get("source", Path(path).name)),
            )
    except (OSError, KeyError) as e:
        raise InputError(f"irregularity file '{path}': cannot be read as the track rule's HDF5 ({e})") from e


def configured_irregularities(irr_cfg: dict, length: float, seed: int) -> tuple[Irregularities, str | None]:
    """The irregularities of a config's ``track.irregularities`` section over ``length`` m: the measured
    file if one is named (it must cover the track), else synthesised from the spectrum with ``seed``.
    Returns them and the spectrum's name (None for a file)."""
    with keys_of("track.irregularities"):
        file, spec, step, band = irr_cfg["file"], irr_cfg["spectrum"], irr_cfg["step_m"], irr_cfg["wavelengths_m"]
    if file:
        irr = read_irregularities(file)
        if irr.s[-1] < length:
            raise InputError(f"irregularity file '{file}' covers {irr.s[-1]:.0f} m, the track is {length:.0f} m long")
        return irr, None
    return synthesise(spec, length, step, tuple(band), seed), spec
