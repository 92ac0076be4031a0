"""Every jump of a wear loop's nominal conicity between consecutive states, traced (issue 47: "every jump of
more than 0.05 explained"): what the step between the two states wore and what it did to the contact lines.

    .venv/bin/python bench/study_conicity_jumps.py DIR [DIR ...] [--jump 0.05] [--band 0.5]
    .venv/bin/python bench/study_conicity_jumps.py --pair BEFORE.csv AFTER.csv [--figure F.png]

Each DIR is one `wpfts wear --out DIR` (finished, or running: its checkpoint). For each jump the table gives the
state before it: its mileage, its step (and whether the depth threshold cut it below the bound: a draw that
wears a narrow band fast), its largest tread and flange rates; then, before → after, the contact jump nearest
3 mm (`contact_jump_y_mm`, mm of displacement; the contact point's move on the wheel, mm), the number of contact
jumps within 0–6 mm and Δr at 3 mm. A jump is put down to a **contact jump at the nominal amplitude** when a
contact jump lies within ``--band`` mm of 3 mm in either state (Annex B's wavelength is decided near the orbit's
turning points), and to **a band worn in one step** when its step was cut by the threshold; both can hold.
Needs the loop's contact-jump columns (`wpfts.wear.run.contact_jump_record`, since 2026-12-24).

``--pair``: the two states of one jump (their worn profiles, e.g. `worn.csv` of a loop stopped by
`wear.max_steps` before the jump and of the same loop one step on) on 60E2 1:40 with roll: their contact lines
(the contact point on each wheel against the displacement), Δr, where their profiles differ, their contact
jumps and their Annex B conicity at 2–4 mm; the figure draws the three.
"""

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from study_wear_path import rows_of


def jumps(e: pd.DataFrame, size: float, band: float) -> pd.DataFrame:
    """The states before each jump of ``conicity_3mm`` larger than ``size``, with the trace described above."""
    c = e.conicity_3mm.to_numpy()
    bound = float(np.nanmax(e.step_km.to_numpy()[:-1]))
    out = []
    for i in np.flatnonzero(np.abs(np.diff(c)) > size):
        a, b = e.iloc[i], e.iloc[i + 1]
        near = [abs(r.contact_jump_y_mm - 3.0) <= band for r in (a, b)]
        out.append(
            {
                "km": a.km,
                "dc3": b.conicity_3mm - a.conicity_3mm,
                "c3": f"{a.conicity_3mm:.3f} → {b.conicity_3mm:.3f}",
                "c_max_2_4": f"{a.conicity_max_2_4mm:.3f} → {b.conicity_max_2_4mm:.3f}",
                "step_km": a.step_km,
                "cut": bool(a.step_km < bound - 1e-6),
                "tread_rate": a.tread_rate_mm_per_10000km,
                "flange_rate": a.flange_rate_mm_per_10000km,
                "jump_y": f"{a.contact_jump_y_mm:.3f} → {b.contact_jump_y_mm:.3f}",
                "jump_mm": f"{a.contact_jump_mm:.1f} → {b.contact_jump_mm:.1f}",
                "jumps_n": f"{a.contact_jumps_n:.0f} → {b.contact_jumps_n:.0f}",
                "dr_3mm": f"{a.dr_3mm_mm:.3f} → {b.dr_3mm_mm:.3f}",
                "at_3mm": any(near),
            }
        )
    return pd.DataFrame(out)


def pair(before: Path, after: Path, figure: Path | None) -> None:
    """The trace of one jump from the two states' profiles (module text)."""
    from wpfts.geometry.conicity import annex_b
    from wpfts.geometry.contact import contact_jumps, lateral_grid
    from wpfts.geometry.layout import track_geometry
    from wpfts.profiles import read_profile

    y = lateral_grid(8.0, 0.05)
    states = {}
    for name, path in (("before", before), ("after", after)):
        prof = read_profile(path)
        states[name] = (prof, track_geometry(prof, "60E2").table(y=y, roll=True))
    amps = np.array([2.0, 2.5, 3.0, 3.5, 4.0])
    for name, (prof, t) in states.items():
        c = annex_b(t.y, t["dr"], amps * 1e-3)
        print(f"{name}: {before if name == 'before' else after}")
        print("  conicity " + ", ".join(f"{a:g} mm {v:.3f}" for a, v in zip(amps, c)))
        print(
            "  contact jumps (|y| mm, move on the wheel mm): "
            + ", ".join(f"{j:.3f}: {m:.1f}" for j, m in contact_jumps(t))
        )
    (pa, ta), (pb, tb) = states["before"], states["after"]
    ddr = (tb["dr"] - ta["dr"]) * 1e3
    inside = np.abs(y) <= 4e-3  # the orbits of 2-4 mm
    i = np.flatnonzero(inside)[int(np.argmax(np.abs(ddr[inside])))]
    at3 = np.interp(3e-3, y, ddr)
    print(f"  Δr after − before within ±4 mm: largest {ddr[i]:+.3f} mm at y = {y[i] * 1e3:.2f} mm; at 3 mm {at3:+.3f}")
    yy = np.linspace(max(pa.y.min(), pb.y.min()), min(pa.y.max(), pb.y.max()), 2001)
    dz = (np.interp(yy, pb.y, pb.z) - np.interp(yy, pa.y, pa.z)) * 1e3
    k = int(np.argmax(np.abs(dz)))
    print(f"  profile after − before: largest {dz[k]:+.4f} mm at y = {yy[k] * 1e3:.1f} mm (EN 13715)")
    if figure is None:
        return
    from wpfts.report.figures import new_figure, save

    fig, ax = new_figure(1, 3, height=3.2, width=10.0)
    for name, (prof, t), ls in zip(states, states.values(), ("-", "--")):
        ax[0].plot(y * 1e3, t["s_right"] * 1e3, ls=ls, color="k", lw=0.9, label=f"{name}: right wheel")
        ax[0].plot(y * 1e3, t["s_left"] * 1e3, ls=ls, color="C1", lw=0.9, label=f"{name}: left wheel")
        ax[1].plot(y * 1e3, t["dr"] * 1e3, ls=ls, color="k", lw=0.9, label=name)
    for a in (-3.0, 3.0):
        for axis in ax[:2]:
            axis.axvline(a, color="0.6", lw=0.6, ls=":")
    ax[2].plot(yy * 1e3, dz, color="k", lw=0.9)
    ax[0].set(xlabel="lateral displacement (mm)", ylabel="contact point on the wheel, EN 13715 y (mm)")
    ax[1].set(xlabel="lateral displacement (mm)", ylabel="Δr (mm)")
    ax[2].set(xlabel="wheel y, EN 13715 (mm)", ylabel="profile change over the step (mm)")
    for axis in ax:
        axis.grid(True, lw=0.3)
    ax[0].legend(fontsize=6)
    ax[1].legend(fontsize=6)
    save(fig, figure)
    print(f"wrote {figure}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="*", type=Path)
    ap.add_argument("--pair", nargs=2, type=Path, default=None, help="the worn profiles before and after a jump")
    ap.add_argument("--figure", type=Path, default=None, help="with --pair: the figure")
    ap.add_argument("--jump", type=float, default=0.05, help="a jump: |Δ conicity at 3 mm| above this [0.05]")
    ap.add_argument("--band", type=float, default=0.5, help="a contact jump within this of 3 mm, mm [0.5]")
    a = ap.parse_args()
    if a.pair:
        pair(*a.pair, a.figure)
    for d in a.dirs:
        e = pd.DataFrame(rows_of(d))
        if "contact_jump_y_mm" not in e:
            raise SystemExit(f"{d}: no contact-jump columns (a loop older than 2026-12-24)")
        t = jumps(e, a.jump, a.band)
        print(f"\n{d}: {len(e)} states to {e.km.iloc[-1]:.0f} km, {len(t)} jumps above {a.jump}")
        if t.empty:
            continue
        print("| " + " | ".join(t.columns) + " |\n|" + "---|" * len(t.columns))
        for _, r in t.iterrows():
            print("| " + " | ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in r) + " |")
        both = int((t.cut & t.at_3mm).sum())
        print(
            f"cut by the threshold: {int(t.cut.sum())}; a contact jump within {a.band} mm of 3 mm: "
            f"{int(t.at_3mm.sum())}; both: {both}; neither: {int((~t.cut & ~t.at_3mm).sum())}"
        )


if __name__ == "__main__":
    main()
