"""Contact-geometry figures: contact lines (paper Figs. 6b, 11c–d, 13a–c), conicity curves (Figs. 11b,
13d, 17) and the rail comparison (Fig. 11)."""

from __future__ import annotations

import os
from typing import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np

from wpfts.geometry.contact import ContactTable
from wpfts.geometry.placement import PlacedRail
from wpfts.profiles.profile import Profile
from wpfts.report.figures import new_figure, save

WHEEL_LIFT = 6.0  # mm, the wheel is drawn this far above the rail so that the lines are visible


def draw_contact_lines(
    ax,
    table: ContactTable,
    wheel: Profile,
    rail: PlacedRail,
    b: float,
    r0: float,
    y_max: float = 0.010,
    step: float = 0.0005,
    title: str = "",
):
    """Right wheel (centred, lifted by WHEEL_LIFT) over the right rail, with a line from the contact point on
    the wheel to the contact point on the rail for each lateral displacement |y| <= y_max (m)."""
    mm = 1e3
    Y = rail.Y0 + rail.dY * np.arange(rail.Z.size)
    m = rail.Z < 0.020
    ax.plot(Y[m] * mm, -rail.Z[m] * mm, "k-", lw=1.2)
    z_c = np.interp(0.0, table.y, table["z"])
    wy = (b + wheel.y) * mm
    wz = -(z_c + r0 + wheel.z) * mm + WHEEL_LIFT
    keep = (wy > Y[m].min() * mm - 10) & (wy < Y[m].max() * mm + 10)
    ax.plot(wy[keep], wz[keep], color="0.3", lw=1.2)
    sel = np.flatnonzero(
        (np.abs(table.y) <= y_max + 1e-12) & (np.abs(np.round(table.y / step) * step - table.y) < 1e-9)
    )
    cmap = plt.get_cmap("coolwarm")
    for j in sel:
        s = table["s_right"][j]
        yc_rail = table["Y_right"][j]
        p_w = ((b + s) * mm, -(z_c + r0 + np.interp(s, wheel.y, wheel.z)) * mm + WHEEL_LIFT)
        p_r = (yc_rail * mm, -rail.z_at(yc_rail) * mm)
        ax.plot([p_w[0], p_r[0]], [p_w[1], p_r[1]], color=cmap(0.5 + 0.5 * table.y[j] / y_max), lw=0.6)
    ax.set_xlabel("Y, track frame (mm)")
    ax.set_ylabel("height (mm); wheel drawn %g mm up" % WHEEL_LIFT)
    ax.set_aspect("equal")
    ax.set_ylim(-16, 12)
    ax.set_title(title or f"contact lines, |y| ≤ {y_max * mm:g} mm every {step * mm:g} mm (blue −, red +)", fontsize=9)
    ax.grid(True, lw=0.3)


def plot_contact_lines(table, wheel, rail, b, r0, path, title="", y_max=0.010, step=0.0005) -> None:
    fig, ax = new_figure(1, 1, height=4.2)
    draw_contact_lines(ax, table, wheel, rail, b, r0, y_max, step, title)
    save(fig, path)


def draw_conicity(ax, curves: Mapping[str, tuple[np.ndarray, np.ndarray]], highlight: Sequence[str] = ()):
    for label, (amp, c) in curves.items():
        strong = label in highlight
        ax.plot(
            np.asarray(amp) * 1e3,
            c,
            lw=1.6 if strong else 0.5,
            alpha=1.0 if strong else 0.5,
            color=None if strong or len(curves) <= 10 else "0.6",
            label=label if strong or len(curves) <= 10 else None,
            zorder=3 if strong else 1,
        )
    ax.set_xlabel("amplitude ŷ (mm)")
    ax.set_ylabel("equivalent conicity tanγe (EN 15302 Annex B)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)


def plot_conicity(curves, path, title="", highlight=()) -> None:
    fig, ax = new_figure(1, 1, height=4.0)
    draw_conicity(ax, curves, highlight)
    ax.set_title(title, fontsize=9)
    save(fig, path)


def plot_rail_comparison(
    rails: Mapping[str, PlacedRail],
    tables: Mapping[str, ContactTable],
    curves: Mapping[str, tuple[np.ndarray, np.ndarray]],
    wheel: Profile,
    b: float,
    r0: float,
    path: str | os.PathLike,
    title: str = "",
) -> None:
    """The paper's Fig. 11: the rails, the conicity of the wheel on each, and the contact lines on each."""
    n = len(rails)
    fig, axes = new_figure(2, max(n, 2), height=7.5, width=10.0)
    ax = axes[0, 0]
    for name, r in rails.items():
        p = r.rail.profile
        m = p.z < 0.02
        ax.plot(p.y_mm[m], -p.z_mm[m], label=name)
    ax.set_aspect("equal")
    ax.set_xlabel("y, head frame (mm), gauge side < 0")
    ax.set_ylabel("height (mm)")
    ax.set_title("rail heads (uncanted)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, lw=0.3)
    draw_conicity(axes[0, 1], curves, highlight=list(curves))
    axes[0, 1].set_title(title, fontsize=9)
    for k, (name, r) in enumerate(rails.items()):
        draw_contact_lines(
            axes[1, k],
            tables[name],
            wheel,
            r,
            b,
            r0,
            y_max=0.005,
            step=0.0005,
            title=f"{wheel.name} on {name}: |y| ≤ 5 mm",
        )
    for k in range(n, axes.shape[1]):
        axes[1, k].set_visible(False)
    save(fig, path)
