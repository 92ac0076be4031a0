"""Profile figures: the RSFT steps (the paper's Fig. 2) and all candidates overlaid on the baseline.

Wheel profiles are drawn as engineers draw them: y = 0 at the taping line, flange on the left, the
radius increasing downwards (z axis inverted), so the flange points down towards the rail.
"""

from __future__ import annotations

import os
from typing import Sequence

import numpy as np

from wpfts.profiles.profile import Profile
from wpfts.profiles.rsft import rsft_steps
from wpfts.report.figures import new_figure, save


def _profile_axes(ax):
    ax.set_xlabel("y (mm), 0 = taping line, < 0 towards the flange")
    ax.set_ylabel("z (mm), larger radius downwards")
    ax.invert_yaxis()
    ax.grid(True, lw=0.3)


def plot_rsft_steps(baseline: Profile, alpha1: float, path: str | os.PathLike, alpha2: float = 1.0) -> None:
    """The rotation step and the empirical correction Ex of the RSFT method (paper Fig. 2)."""
    st = rsft_steps(baseline, alpha1, alpha2)
    fig, (ax, bx) = new_figure(2, 1, height=7.0, sharex=True)
    mm = 1e3
    ax.plot(st.y * mm, st.z * mm, "k-", lw=1.2, label="baseline z(y)")
    ax.plot(st.y1 * mm, st.z1 * mm, "C0-", lw=1.0, label="rotated z1 (Eq. 1)")
    ax.plot(st.y1 * mm, st.z2 * mm, "C0--", lw=1.0, label=f"scaled z2 = {alpha1:g}·z1 (Eq. 2)")
    ax.plot(st.y3 * mm, st.z3 * mm, "C2-", lw=1.0, label="rotated back z3 (Eq. 3)")
    ax.plot(st.y4 * mm, st.z4 * mm, "C3-", lw=1.0, label="corrected z4 (Eq. 4)")
    ax.plot([0, st.y_theta * mm], [0, st.z_max * mm], "k:", lw=0.8)
    ax.plot([st.y_theta * mm], [st.z_max * mm], "ko", ms=4)
    ax.annotate(
        "A (flange tip)", (st.y_theta * mm, st.z_max * mm), xytext=(8, -2), textcoords="offset points", fontsize=8
    )
    ax.annotate("O", (0, 0), xytext=(4, -10), textcoords="offset points")
    _profile_axes(ax)
    ax.set_title(f"RSFT of {baseline.name}: α1 = {alpha1:g}, θ = {np.degrees(st.theta):.2f}°", fontsize=10)
    ax.legend(fontsize=7, loc="lower right")
    bx.plot(st.y3 * mm, st.ex * mm, "r:", lw=1.5, label="empirical correction Ex (Eq. 5)")
    bx.plot(st.y * mm, (st.z3 - st.z) * mm, "C2-", lw=1.0, label="z3 − z (before correction)")
    bx.plot(st.y * mm, (st.z4 - st.z) * mm, "C3-", lw=1.0, label="z4 − z (after correction)")
    bx.axhline(0, color="k", lw=0.5)
    bx.set_xlabel("y (mm)")
    bx.set_ylabel("mm")
    bx.grid(True, lw=0.3)
    bx.legend(fontsize=7)
    save(fig, path)


def plot_profile_overlay(
    baseline: Profile, candidates: Sequence[Profile], path: str | os.PathLike, labels: Sequence[str] | None = None
) -> None:
    """All candidate profiles on the baseline, and their height difference from it."""
    fig, (ax, bx) = new_figure(2, 1, height=7.0, sharex=True)
    mm = 1e3
    for k, p in enumerate(candidates):
        lab = labels[k] if labels is not None and len(candidates) <= 10 else None
        ax.plot(p.y_mm, p.z_mm, lw=0.5, alpha=0.6, label=lab)
        lo, hi = max(p.y[0], baseline.y[0]), min(p.y[-1], baseline.y[-1])
        m = (p.y >= lo) & (p.y <= hi)
        bx.plot(p.y_mm[m], (p.z[m] - baseline.z_at(p.y[m])) * mm, lw=0.5, alpha=0.6)
    ax.plot(baseline.y_mm, baseline.z_mm, "k-", lw=1.4, label=f"baseline {baseline.name}")
    _profile_axes(ax)
    ax.set_title(f"{len(candidates)} RSFT candidates of {baseline.name}", fontsize=10)
    ax.legend(fontsize=7, loc="lower left")
    bx.axhline(0, color="k", lw=0.6)
    bx.set_xlabel("y (mm)")
    bx.set_ylabel("z − z_baseline at the same y (mm)")
    bx.grid(True, lw=0.3)
    save(fig, path)
