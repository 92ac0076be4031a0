"""The paper's Case I check (Fig. 14) from `wpfts wear` output directories: the profiles compared at a common
mileage (the largest all of them reached, or --km), each quantity linear between the loop's states, and the
evolution figure (largest depth, worn area, equivalent conicity at 3 mm and its largest value over 2–4 mm, hollow
depth, MBS-based CCI, flange height and qR against km).

    .venv/bin/python bench/study_case1_wear.py DIR [DIR ...] [--km 50000] [--figure docs/figures/case1_wear.png]
    .venv/bin/python bench/study_case1_wear.py S1002=DIR S1002=DIR2 total_wear=DIR3 ... --at 50000 100000 150000

Prints a Markdown table (README, docs/model.md §18). Each DIR is one `wpfts wear --out DIR` (its
evolution table, or a running loop's checkpoint, so that a loop still running can be compared up to where it is).
Given as LABEL=DIR, the loops of one label are an ensemble (e.g. the same profile on other irregularity
seeds, `seeds.irregularities`): ``--at`` then prints, per label and mileage, the mean and the range of the
largest depth and the conicity over the members, and the figure draws every member in its label's colour.
"""

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from study_wear_path import rows_of

from wpfts.report.figures import new_figure, save

QUANTITIES = {
    "max_depth_mm": "largest depth (mm)",
    "conicity_3mm": "equivalent conicity at 3 mm",
    "CCI": "CCI, MBS-based (1/mm)",
    "Sh_mm": "flange height Sh (mm)",
}
#: the figure's panels: (axis label, the columns drawn: the first solid, the second dashed; Sd drawn less 20 mm)
PANELS = (
    ("largest depth (mm)", ("max_depth_mm",)),
    ("worn area (mm²)", ("worn_area_mm2",)),
    ("equivalent conicity: at 3 mm (solid), largest over 2–4 mm (dashed)", ("conicity_3mm", "conicity_max_2_4mm")),
    ("hollow depth (mm)", ("hollow_mm",)),
    ("CCI, MBS-based (1/mm)", ("CCI",)),
    ("flange height Sh (mm)", ("Sh_mm",)),
    ("qR (solid), Sd − 20 (dashed), mm", ("qR_mm", "Sd_mm")),
    ("ΣY RMS, worst wheelset (kN)", ("sumY_rms_kN",)),
)


def evolution(directory: Path) -> pd.DataFrame:
    """A finished loop's states, or a running one's from its checkpoint (``study_wear_path.rows_of``)."""
    e = pd.DataFrame(rows_of(directory))
    if e.empty:
        raise SystemExit(f"{directory}: no state yet")
    return e


def at_km(e: pd.DataFrame, km: float) -> dict:
    """Every quantity at ``km`` (linear between the states), the steps and mean step length up to it."""
    done = e[e.km <= km + 1e-6]
    return {
        **{q: float(np.interp(km, e.km, e[q])) for q in QUANTITIES},
        "steps": int(len(done) - 1),
        "mean_step_km": float(done.step_km.iloc[:-1].mean()) if len(done) > 1 else np.nan,
        "rate_new": float(e.max_rate_mm_per_10000km.iloc[0]),
    }


def figure(evos: dict, km: float, path, groups: dict | None = None) -> None:
    """The evolution of every loop (:data:`PANELS`); with ``groups`` (label: [names]) one colour and one legend
    entry a label."""
    groups = groups or {name: [name] for name in evos}
    fig, axes = new_figure(4, 2, height=9.0, width=8.5)
    for k, (label_, names) in enumerate(groups.items()):
        for j, name in enumerate(names):
            e = evos[name]
            for ax, (label, columns) in zip(axes.ravel(), PANELS):
                for q, ls in zip(columns, ("-", "--")):
                    if q not in e:
                        continue
                    ax.plot(
                        e.km * 1e-3,
                        e[q] - 20.0 if q == "Sd_mm" else e[q],
                        ls=ls,
                        lw=1.4 if k == 0 and len(names) == 1 else 0.9,
                        color="k" if k == 0 else f"C{k}",
                        label=label_ if j == 0 and ls == "-" else None,
                    )
                ax.set_ylabel(label, fontsize=6 if len(label) > 40 else 7)
    for ax in axes.ravel():
        ax.axvline(km * 1e-3, color="0.6", lw=0.6, ls="--")
        ax.set_xlabel("mileage (1000 km)", fontsize=7)
        ax.grid(True, lw=0.3)
    axes[0, 0].legend(fontsize=6)
    fig.suptitle("Long-term wear on the paper's track, 60E2 1:40, 200 km/h (Jendel's dry map)", fontsize=8)
    save(fig, path)


def ensemble_table(evos: dict, groups: dict, mileages) -> None:
    """Per label and mileage: the members' mean largest depth, Sh and conicity with their range."""
    print(
        "| profile | members | km | largest depth mm: mean (min–max) | Sh mm: mean (min–max) | "
        "conicity 3 mm: mean (min–max), undefined |"
    )
    print("|---|---|---|---|---|---|")
    for label, names in groups.items():
        for km in mileages:
            reached = [evos[n] for n in names if float(evos[n].km.iloc[-1]) >= km - 1e-6]
            if not reached:
                continue
            rows = [at_km(e, km) for e in reached]
            d, sh, c = (np.array([r[q] for r in rows]) for q in ("max_depth_mm", "Sh_mm", "conicity_3mm"))
            print(
                f"| {label} | {len(reached)} of {len(names)} | {km:.0f} | "
                f"{d.mean():.2f} ({d.min():.2f}–{d.max():.2f}) | {sh.mean():.2f} ({sh.min():.2f}–{sh.max():.2f}) | "
                f"{_spread(c)}, {int(np.isnan(c).sum())} |"
            )


def _spread(v) -> str:
    """Mean (min–max) of the defined values (EN 15302 Annex B leaves some worn states' conicity undefined)."""
    v = v[np.isfinite(v)]
    return f"{v.mean():.3f} ({v.min():.3f}–{v.max():.3f})" if v.size else "undefined"


def parse_members(args) -> tuple[dict, dict]:
    """``DIR`` or ``LABEL=DIR`` arguments: the evolution of each loop by a unique name, and the labels' loops."""
    evos, groups = {}, {}
    for arg in args:
        label, _, path = arg.partition("=") if "=" in arg else ("", "", arg)
        d = Path(path)
        name = d.name if not label else f"{label}:{d}"
        evos[name] = evolution(d)
        groups.setdefault(label or d.name, []).append(name)
    return evos, groups


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="+", help="DIR or LABEL=DIR (loops of one label: an ensemble)")
    ap.add_argument("--km", type=float, default=None, help="common mileage [the largest all reached]")
    ap.add_argument("--at", type=float, nargs="+", default=None, help="ensemble table at these mileages")
    ap.add_argument("--figure", type=Path, default=None)
    a = ap.parse_args()
    evos, groups = parse_members(a.dirs)
    if a.at:
        ensemble_table(evos, groups, a.at)
        if a.figure:
            figure(evos, max(a.at), a.figure, groups)
            print(f"\nwrote {a.figure}")
        return
    km = a.km if a.km is not None else min(float(e.km.iloc[-1]) for e in evos.values())
    rows = {name: at_km(e, km) for name, e in evos.items()}
    print(f"at {km:.0f} km (linear between the loop's states)\n")
    print(
        "| profile | largest depth mm | conicity 3 mm | CCI 1/mm | Sh mm | steps | mean step km | rate new mm/10⁴ km |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for name, r in rows.items():
        e0 = evos[name].iloc[0]
        print(
            f"| {name} | {r['max_depth_mm']:.3f} | {e0.conicity_3mm:.3f} → {r['conicity_3mm']:.3f} | "
            f"{e0.CCI:.3f} → {r['CCI']:.3f} | {e0.Sh_mm:.2f} → {r['Sh_mm']:.2f} | {r['steps']} | "
            f"{r['mean_step_km']:.0f} | {r['rate_new']:.2f} |"
        )
    if a.figure:
        figure(evos, km, a.figure, groups)
        print(f"\nwrote {a.figure}")


if __name__ == "__main__":
    main()
