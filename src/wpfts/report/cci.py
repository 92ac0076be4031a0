"""The contact-concentration figure (paper Fig. 6): contact position and its movement dy_C, the
displacement distribution, and the contact concentration CC against the lateral wheelset displacement."""

from __future__ import annotations

import numpy as np

from wpfts.assess.cci import TREAD_BOUNDARY_MM, contact_movement, tread_boundary_displacement
from wpfts.report.figures import new_figure, save


def plot_cci(
    y_mm,
    yc_mm,
    path,
    sigma_mm: float = 2.5,
    title: str = "",
    cci: float | None = None,
    distribution=None,
    mbs: dict | None = None,
) -> None:
    """Fig. 6: y_C, dy_C, the displacement distributions and CC. ``distribution`` (bin centres mm, density
    1/mm) and ``mbs`` (the result of :func:`wpfts.assess.cci.mbs_cci`) add the MBS-based variant."""
    y_mm, yc_mm = np.asarray(y_mm), np.asarray(yc_mm)
    dyc = contact_movement(y_mm, yc_mm)
    phi = np.exp(-0.5 * (y_mm / sigma_mm) ** 2) / (np.sqrt(2 * np.pi) * sigma_mm)
    fig, axes = new_figure(4, 1, height=9.0, sharex=True)
    axes[0].plot(y_mm, yc_mm, lw=0.9)
    axes[0].axhline(TREAD_BOUNDARY_MM, color="k", lw=0.5, ls="--")
    axes[0].set_ylabel("contact on wheel y_C (mm)")
    try:
        yb = tread_boundary_displacement(y_mm, yc_mm)
        for ax in axes:
            ax.axvline(yb, color="C3", lw=0.6, ls=":")
            ax.axvline(-yb, color="C3", lw=0.6, ls=":")
        axes[0].set_title(f"{title}  (y_b = {yb:.2f} mm, dotted)", fontsize=9)
    except ValueError:
        axes[0].set_title(title, fontsize=9)
    axes[1].semilogy(y_mm, dyc, lw=0.8, color="C1")
    axes[1].set_ylabel("dy_C (–)")
    axes[2].plot(y_mm, phi, lw=0.9, color="C2", label=f"Gaussian, σ = {sigma_mm} mm")
    m = np.abs(y_mm) <= 3 * sigma_mm
    axes[3].semilogy(y_mm[m], (phi / dyc)[m], lw=0.8, color="C4", label="Gaussian")
    if distribution is not None:
        c, d = (np.asarray(v, float) for v in distribution)
        axes[2].step(c, d, where="mid", lw=0.8, color="C0", label="simulated, wheelset 1 over the track")
        yb = mbs["y_b"]
        w = np.abs(y_mm) <= yb
        phi_s = np.interp(y_mm, c, d)
        with np.errstate(divide="ignore"):
            axes[3].semilogy(y_mm[w], (phi_s / dyc)[w], lw=0.8, color="C0", label="simulated (right wheel)")
        axes[3].legend(fontsize=7)
        axes[3].set_ylim(1e-4, None)
    axes[3].set_xlim(y_mm[0], y_mm[-1])
    axes[2].set_ylabel("φ (1/mm)")
    axes[2].legend(fontsize=7)
    axes[3].set_ylabel("CC = φ/dy_C (1/mm)")
    axes[3].set_xlabel("lateral wheelset displacement y_WS (mm), + towards the right rail")
    if cci is not None:
        text = f"Gaussian CCI = {cci:.4f} 1/mm (mean of CC over ±3σ)"
        if mbs is not None:
            text += (
                f"\nMBS-based CCI = {mbs['CCI']:.4f} 1/mm (mean of CC over ±y_b, right {mbs['CCI_right']:.4f}, "
                f"left {mbs['CCI_left']:.4f})"
            )
        axes[3].set_title(text, fontsize=8, loc="left")
    for ax in axes:
        ax.grid(True, lw=0.3)
    save(fig, path)
