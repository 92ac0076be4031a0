"""Track figures: the irregularities of both rails and their PSDs against the spectrum (paper Fig. 3),
and the design layout (curvature and cant along the track)."""

from __future__ import annotations

import numpy as np
from scipy.signal import welch

from wpfts.report.figures import new_figure, save
from wpfts.track.irregularities import COMPONENTS, Irregularities, spectrum
from wpfts.track.layout import TrackLayout


def plot_irregularities(irr: Irregularities, path, spectrum_name: str | None = None, wavelengths=(2.0, 200.0)) -> None:
    fig, axes = new_figure(5, 1, height=10.0, width=8.0)
    km = irr.s / 1e3
    for ax, (label, v) in zip(
        axes[:4],
        (
            ("a  left rail, lateral", irr.y_left),
            ("b  right rail, lateral", irr.y_right),
            ("c  left rail, vertical (+ down)", irr.z_left),
            ("d  right rail, vertical (+ down)", irr.z_right),
        ),
    ):
        ax.plot(km, v * 1e3, lw=0.3)
        ax.set_ylabel("mm")
        ax.set_title(f"{label}: RMS {np.std(v) * 1e3:.2f} mm", fontsize=8, loc="left")
        ax.grid(True, lw=0.3)
    axes[3].set_xlabel("distance (km)")
    ax = axes[4]
    comp = irr.components()
    nper = min(4096, irr.s.size)
    for k, c in enumerate(COMPONENTS):
        f, p = welch(comp[c], fs=1 / irr.step, nperseg=nper)
        m = (f >= 1 / wavelengths[1]) & (f <= 1 / wavelengths[0])
        ax.loglog(f[m], p[m] * 1e6, lw=0.6, color=f"C{k}", label=f"{c} (Welch)")
        if spectrum_name:
            ax.loglog(f[m], spectrum(spectrum_name, c, f[m]) * 1e6, "--", lw=1.0, color=f"C{k}")
    ax.set_xlabel("spatial frequency (1/m)")
    ax.set_ylabel("PSD (mm²·m)")
    ax.set_title(f"e  PSDs{' (dashed: ' + spectrum_name + ')' if spectrum_name else ''}", fontsize=8, loc="left")
    ax.grid(True, which="both", lw=0.2)
    ax.legend(fontsize=6, ncol=2)
    fig.suptitle(irr.source, fontsize=9)
    save(fig, path)


def plot_layout(layout: TrackLayout, path) -> None:
    s = np.linspace(0, layout.length, 20001)
    k, h = layout.at(s)
    fig, (ax, bx) = new_figure(2, 1, height=5.0, sharex=True)
    with np.errstate(divide="ignore"):
        ax.plot(s / 1e3, k * 1e3, lw=0.8)
    ax.set_ylabel("curvature (1/km), + left")
    ax.grid(True, lw=0.3)
    bx.plot(s / 1e3, h * 1e3, lw=0.8, color="C1")
    bx.set_ylabel("cant (mm)")
    bx.set_xlabel("distance (km)")
    bx.grid(True, lw=0.3)
    ax.set_title(f"design layout, {layout.length / 1e3:.2f} km", fontsize=9)
    save(fig, path)
