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
    ax.set_title(
        f"a  wheelset 1, lateral displacement relative to the rails (+ right){' — ' + title if title else ''}",
        fontsize=8,
        loc="left",
    )
    for ax, v, lab in ((axes[1], Q, "Q (kN)"), (axes[2], Y, "Y (kN, + right)")):
        ax.plot(km, v[:, 0], lw=0.3, label="right wheel")
        ax.plot(km, v[:, 1], lw=0.3, label="left wheel", alpha=0.8)
        ax.set_ylabel(lab)
        ax.legend(fontsize=7, loc="upper right")
    axes[1].set_title(f"b  vertical wheel forces: {np.min(Q):.1f} … {np.max(Q):.1f} kN", fontsize=8, loc="left")
    axes[2].set_title(
        f"c  lateral wheel forces on the rails: {np.min(Y):.1f} … {np.max(Y):.1f} kN", fontsize=8, loc="left"
    )
    axes[2].set_xlabel("position of wheelset 1 along the track (km)")
    for ax in axes:
        ax.grid(True, lw=0.3)
    save(fig, path)


def plot_track_objectives(series: dict, obj: dict, dist, path, title: str = "") -> None:
    """The processing behind the eight track-run objectives of one run: Tγ of wheelset 1 on tread and flange,
    the 2 m sliding means of Y/Q and ΣY with their EN 14363 limits, the weighted 5 s floor RMS values
    (EN 12299) and the lateral displacement distribution."""
    if series is None:  # a run that did not complete: say so instead of plotting
        fig, ax = new_figure(1, 1, height=2.0, width=9.0)
        ax.text(0.5, 0.5, f"{title}: no track-run objectives", ha="center", va="center")
        ax.set_axis_off()
        save(fig, path)
        return
    fig, axes = new_figure(4, 1, height=10.0, width=9.0)
    km = series["s"] / 1e3
    ax = axes[0]
    ax.plot(km, series["tg_tread"], lw=0.3, label="tread (y ≥ −26 mm)")
    ax.plot(km, series["tg_flange"], lw=0.3, label="flange (y < −26 mm)")
    ax.set_ylabel("Tγ (N)")
    ax.set_xlabel("position of wheelset 1 (km)")
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(
        f"a  wear number of wheelset 1{' — ' + title if title else ''}: wt = {obj['wt'] / 1e3:.1f} kJ, "
        f"wf = {obj['wf'] / 1e3:.2f} kJ, fsu = {obj['fsu']:.1f} m",
        fontsize=8,
        loc="left",
    )
    ax = axes[1]
    k2 = series["s2m"] / 1e3
    ax.plot(k2, series["yq_right"], lw=0.4, label="Y/Q right wheel")
    ax.plot(k2, series["yq_left"], lw=0.4, label="Y/Q left wheel")
    ax.axhline(obj["fde_limit"], color="C3", lw=0.6, ls="--")
    ax.axhline(-obj["fde_limit"], color="C3", lw=0.6, ls="--")
    ax2 = ax.twinx()
    ax2.plot(k2, series["H"] / 1e3, lw=0.4, color="C2", label="ΣY (kN, right axis)")
    ax2.set_ylabel("ΣY (kN)")
    ax.set_ylabel("Y/Q (–)")
    ax.legend(fontsize=7, loc="upper left")
    ax2.legend(fontsize=7, loc="upper right")
    ax.set_title(
        f"b  2 m sliding means, EN 14363 (dashed: Y/Q limit {obj['fde_limit']}); fde = {obj['fde']:.3f}, "
        f"H = {obj['H'] / 1e3:.1f} kN (limit {obj['H_limit'] / 1e3:.1f}), Q = {obj['Q'] / 1e3:.1f} kN "
        f"(limit {obj['Q_limit'] / 1e3:.1f}), η = {obj['eta']:.3f}",
        fontsize=8,
        loc="left",
    )
    ax = axes[2]
    rms = series["rms"]
    for i, (p, lab) in enumerate((("bogie1", "above bogie 1"), ("centre", "car centre"), ("bogie2", "above bogie 2"))):
        for k, ls in (("ay", "-"), ("az", "--")):
            v = rms[(p, k)]
            ax.plot(
                (np.arange(v.size) + 0.5) * 5.0,
                v,
                ls,
                color=f"C{i}",
                lw=0.8,
                drawstyle="steps-mid",
                label=f"{lab}, {k}",
            )
    ax.set_xlabel("time (s)")
    ax.set_ylabel("5 s RMS (m/s²)")
    ax.legend(fontsize=6, ncol=3, loc="upper right")
    ax.set_title(
        f"c  weighted floor accelerations (ay Wd, az Wb), EN 12299: N_MV = {obj['Nmv_bogie1']:.2f} / "
        f"{obj['Nmv_centre']:.2f} / {obj['Nmv_bogie2']:.2f} (bogie 1 / centre / bogie 2)",
        fontsize=8,
        loc="left",
    )
    ax = axes[3]
    centres, dens = dist
    ax.bar(centres, dens, width=centres[1] - centres[0], color="C0")
    nz = np.flatnonzero(dens)
    if nz.size:
        ax.set_xlim(centres[nz[0]] - 1, centres[nz[-1]] + 1)
    ax.set_xlabel("lateral displacement of wheelset 1 relative to the rails (mm, + right)")
    ax.set_ylabel("density (1/mm)")
    ax.set_title(
        f"d  displacement distribution over the run (for the MBS-based CCI): RMS "
        f"{obj['y1_rms'] * 1e3:.2f} mm, max |y| {obj['y1_max'] * 1e3:.2f} mm",
        fontsize=8,
        loc="left",
    )
    for ax in axes:
        ax.grid(True, lw=0.3)
    save(fig, path)
