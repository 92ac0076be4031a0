"""Track-run figures: the first wheelset's lateral displacement and its wheels' Q and Y along the track."""

from __future__ import annotations

import numpy as np

from wpfts.report.figures import new_figure, save


def plot_track_run(res, path, title: str = "") -> None:
    """Wheelset 1: lateral displacement relative to the rails, Q and Y of both wheels (sum of patches)."""
    fig, axes = new_figure(3, 1, height=8.0, width=9.0)
    km = res.s / 1e3 + res.meta["body_x"][res.meta["wheelset_bodies"][0]] / 1e3
    Q = res.contact("Q")[:, 0].sum(-1) / 1e3
    Y = res.contact("Y")[:, 0].sum(-1) / 1e3
    ax = axes[0]
    ax.plot(km, res.y_rel[:, 0] * 1e3, lw=0.3)
    ax.set_ylabel("y (mm)")
    ax.set_title(f"a  wheelset 1, lateral displacement relative to the rails (+ right){' — ' + title if title else ''}",
                 fontsize=8, loc="left")
    for ax, v, lab in ((axes[1], Q, "Q (kN)"), (axes[2], Y, "Y (kN, + right)")):
        ax.plot(km, v[:, 0], lw=0.3, label="right wheel")
        ax.plot(km, v[:, 1], lw=0.3, label="left wheel", alpha=0.8)
        ax.set_ylabel(lab)
        ax.legend(fontsize=7, loc="upper right")
    axes[1].set_title(f"b  vertical wheel forces: {np.min(Q):.1f} … {np.max(Q):.1f} kN", fontsize=8, loc="left")
    axes[2].set_title(f"c  lateral wheel forces on the rails: {np.min(Y):.1f} … {np.max(Y):.1f} kN", fontsize=8,
                      loc="left")
    axes[2].set_xlabel("position of wheelset 1 along the track (km)")
    for ax in axes:
        ax.grid(True, lw=0.3)
    save(fig, path)
