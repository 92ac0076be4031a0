"""Rule rail_comparison: the baseline on each comparison rail (the paper's Fig. 11) and its conicity."""

import pandas as pd
from _helpers import run

from wpfts.assess.cci import gaussian_cci, tread_boundary_displacement
from wpfts.geometry.conicity import CURVE_AMPLITUDES, annex_b, nominal_conicity, nonlinearity_parameter
from wpfts.geometry.contact import lateral_grid
from wpfts.geometry.layout import track_geometry
from wpfts.profiles import read_profile
from wpfts.report.geometry import plot_rail_comparison
from wpfts.tables import write_csv_table


def main(snakemake, log):
    p = snakemake.params
    base = read_profile(snakemake.input.baseline)
    y = lateral_grid(p.range_mm, p.step_mm)
    amp = CURVE_AMPLITUDES
    rails, tables, curves, rows = {}, {}, {}, []
    for rail in p.rails:
        geo = track_geometry(base, **{**p.track, "rail": rail})
        t = geo.table(y=y, roll=p.roll)
        rails[rail], tables[rail] = geo.rail_right, t
        curves[f"{base.name} / {rail}"] = (amp, annex_b(t.y, t["dr"], amp))
        yc = t["s_right"][(t.y >= -5e-3) & (t.y <= 5e-3)]
        rows.append(
            {
                "rail": rail,
                "conicity_3mm": nominal_conicity(t.y, t["dr"]),
                "nonlinearity_per_mm": nonlinearity_parameter(t.y, t["dr"]) * 1e-3,
                "contact_band_width_mm_for_y_within_5mm": float((yc.max() - yc.min()) * 1e3),
                "CCI_gauss_per_mm": gaussian_cci(t.y * 1e3, t["s_right"] * 1e3, p.cci["sigma_mm"], p.cci["window_mm"]),
                "y_b_mm": tread_boundary_displacement(t.y * 1e3, t["s_right"] * 1e3),
            }
        )
        log.info("%s on %s: conicity(3 mm) = %.4f", base.name, rail, rows[-1]["conicity_3mm"])
    tr = p.track
    write_csv_table(
        pd.DataFrame(rows),
        snakemake.output.table,
        header=f"{base.name} on each rail at cant {tr['cant']}, gauge {tr['gauge_mm']} mm at "
        f"{tr['gauge_depth_mm']} mm, flange-back {tr['flange_back_mm']} mm, roll {p.roll}",
    )
    geo = track_geometry(base, **tr)
    plot_rail_comparison(
        rails,
        tables,
        curves,
        base,
        geo.wheelset.b,
        geo.wheelset.r0_right,
        snakemake.output.figure,
        title=f"cant {tr['cant']}, gauge {tr['gauge_mm']:g} mm, flange-back {tr['flange_back_mm']:g} mm",
    )


run(snakemake, main)  # noqa: F821
