"""Rule track: the design layout and the irregularities (synthesised from a spectrum or read from a file)."""

import h5py
import numpy as np
import pandas as pd
from _helpers import run

from wpfts.files import H5_LOCKING, atomic_path
from wpfts.report.track import plot_irregularities, plot_layout
from wpfts.tables import write_csv_table
from wpfts.track.irregularities import configured_irregularities
from wpfts.track.layout import design_layout


def main(snakemake, log):
    p = snakemake.params
    layout = design_layout(p.curves, p.straight_m, p.transitions, p.directions)
    s = np.array(sorted({0.0, *[seg.start + seg.length for seg in layout.segments]}))
    k, h = layout.at(s)
    write_csv_table(
        pd.DataFrame({"s_m": s, "curvature_1pm": k, "cant_mm": h * 1e3}),
        snakemake.output.layout,
        header=f"design layout knots ({p.transitions} transitions): curvature + left, cant outer rail up; "
        "linear between knots",
    )
    irr_cfg = {
        "file": snakemake.input.irregularities or None,
        "spectrum": p.spectrum,
        "step_m": p.step_m,
        "wavelengths_m": p.wavelengths_m,
    }
    irr, spec = configured_irregularities(irr_cfg, layout.length, p.seed)
    with atomic_path(snakemake.output.irregularities) as tmp:
        with h5py.File(tmp, "w", locking=H5_LOCKING) as f:
            g = f.create_group("irregularities")
            for name in ("s", "y_left", "y_right", "z_left", "z_right"):
                g.create_dataset(name, data=getattr(irr, name)).attrs["units"] = "m"
            g.attrs["source"] = irr.source
            g.attrs["convention"] = "lateral + towards the right rail, vertical + down"
            g.attrs["layout_length_m"] = layout.length
    plot_irregularities(irr, snakemake.output.figure, spec, tuple(p.wavelengths_m))
    plot_layout(layout, snakemake.output.layout_figure)
    log.info(
        "layout %.1f m in %d segments; irregularities %s, RMS vertical %.2f mm",
        layout.length,
        len(layout.segments),
        irr.source,
        np.std(irr.components()["vertical"]) * 1e3,
    )


run(snakemake, main)  # noqa: F821
