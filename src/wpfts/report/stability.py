"""The critical-speed figure (paper Fig. 5): the leading wheelset's lateral displacement and its Hilbert
envelope against the speed of the decelerating run, and the quasi-linear model's least damping."""

from __future__ import annotations

import numpy as np

from wpfts.report.figures import new_figure, save


def plot_critical_speed(res, lin: dict | None, path, title: str = "") -> None:
    fig, axes = new_figure(
        2 if lin is not None else 1, 1, height=6.5 if lin is not None else 3.5, width=8.0, squeeze=False
    )
    ax = axes[0, 0]
    v = res.V * 3.6
    ax.plot(v, res.y * 1e3, lw=0.3, color="C0", label="y of wheelset 1")
    ax.plot(v, res.envelope * 1e3, lw=0.9, color="C1", label="Hilbert envelope")
    ax.axhline(res.settings.threshold_mm, color="k", lw=0.6, ls="--", label=f"{res.settings.threshold_mm} mm")
    if np.isfinite(res.vcr_kmh):
        ax.axvline(res.vcr_kmh, color="C3", lw=0.8, ls=":")
    ax.set_xlim(
        max(v.max(), res.settings.v0_kmh), min(v.min(), res.vcr_kmh if np.isfinite(res.vcr_kmh) else v.min()) - 5
    )
    ax.set_xlabel("speed (km/h), decreasing at %.2g m/s²" % -res.settings.accel)
    ax.set_ylabel("lateral displacement (mm)")
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"a  {title}: v_cr {res.bound} {res.vcr_kmh:.1f} km/h ({res.status})", fontsize=8, loc="left")
    ax.grid(True, lw=0.3)
    if lin is not None:
        ax = axes[1, 0]
        ax.plot(lin["speeds_kmh"], lin["real_part"], "o-", ms=3, lw=0.8)
        ax.axhline(0.0, color="k", lw=0.6)
        if lin["bound"] == "=":
            ax.axvline(lin["vcr_lin"], color="C3", lw=0.8, ls=":")
        ax.set_xlabel("speed (km/h)")
        ax.set_ylabel("max Re(λ) of the oscillatory modes (1/s)")
        ax.set_title(
            f"b  quasi-linear model (equivalent conicity at {res.settings.linear_amplitude_mm:g} mm): "
            f"linear critical speed {lin['bound']} {lin['vcr_lin']:.1f} km/h, "
            f"{lin['frequency_at_vcr_Hz']:.2f} Hz",
            fontsize=8,
            loc="left",
        )
        ax.grid(True, lw=0.3)
    save(fig, path)
