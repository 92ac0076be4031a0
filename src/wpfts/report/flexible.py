"""The wheel out-of-roundness figure (paper Fig. 7): the initial radial deviation of the worst wheel around
its circumference, the circumferential wear of every wheel after the revolutions (deviation from its mean),
and the worst wheel's wear deviation on a polar plot."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from wpfts.flexible.coupled import SIDES
from wpfts.report.figures import new_figure, save


def plot_rd(res, out: dict | None, path, title: str = "", reason: str = "") -> None:
    if out is None:
        fig, ax = new_figure(1, 1, height=2.0, width=8.5)
        ax.axis("off")
        ax.text(0.02, 0.5, f"{title}: no RD — the rigid–flexible run ended early\n{reason}", fontsize=9)
        save(fig, path)
        return
    th = np.degrees(out["wear"]["theta"])
    k, side = out["worst"]
    dev = out["deviation"] * 1e9
    fig, axd = plt.subplot_mosaic(
        [["a", "a"], ["b", "b"], ["c", "d"]],
        figsize=(8.5, 8.0),
        layout="constrained",
        per_subplot_kw={"c": {"projection": "polar"}},
    )
    ax1 = axd["a"]
    ax1.plot(th, res.oor[k, side] * 1e6, lw=0.9, color="C0")
    ax1.set_ylabel("initial Δr (µm)")
    ax1.set_xlim(0, 360)
    ax1.grid(True, lw=0.3)
    ax1.set_title(
        f"a  {title}: initial radial deviation of the worst wheel (wheelset {k + 1}, {SIDES[side]}), "
        f"from {Path(res.meta.get('oor_file', '')).name}",
        fontsize=8,
        loc="left",
    )
    ax2 = axd["b"]
    for kk in range(res.nw):
        for ss in range(2):
            ax2.plot(
                th,
                dev[kk, ss],
                lw=1.2 if (kk, ss) == (k, side) else 0.5,
                color="C3" if (kk, ss) == (k, side) else "0.6",
            )
    ax2.set_xlim(0, 360)
    ax2.set_xlabel("angle around the wheel (°)")
    ax2.set_ylabel("wear − mean (nm)")
    ax2.grid(True, lw=0.3)
    ax2.set_title(
        f"b  circumferential wear after {res.settings.revolutions:g} revolutions, every wheel "
        f"(worst in red): RD = {out['row']['RD']:.4g} nm, mean depth {out['row']['wear_mean_nm']:.4g} nm",
        fontsize=8,
        loc="left",
    )
    ax3 = axd["c"]
    r = dev[k, side]
    base = 1.2 * np.abs(r).max() if np.abs(r).max() > 0 else 1.0
    ax3.plot(np.radians(th), base + r, lw=0.9, color="C3")
    ax3.plot(np.radians(th), np.full_like(th, base), lw=0.5, color="0.5", ls="--")
    ax3.set_yticklabels([])
    ax3.set_title("c  worst wheel: wear deviation (polar,\nscaled; dashed = uniform wear)", fontsize=7)
    ax4 = axd["d"]
    spec = np.abs(np.fft.rfft(r)) / r.size * 2
    n = np.arange(spec.size)
    ax4.bar(n[1:31], spec[1:31], color="C3", width=0.7)
    ax4.set_xlabel("harmonic order (per revolution)")
    ax4.set_ylabel("wear amplitude (nm)")
    ax4.set_title("d  harmonic content of c", fontsize=7, loc="left")
    ax4.grid(True, lw=0.3)
    save(fig, path)
