"""Rule conicity_summary: EN 15302 equivalent conicity of every profile; curves and contact-line figures."""

from pathlib import Path

import numpy as np
import pandas as pd
from _helpers import run

from wpfts.assess.cci import gaussian_cci, tread_boundary_displacement
from wpfts.geometry.conicity import CURVE_AMPLITUDES, METHODS, nominal_conicity, nonlinearity_parameter
from wpfts.geometry.contact import read_table_h5
from wpfts.geometry.layout import track_geometry
from wpfts.profiles import read_profile
from wpfts.profiles.en13715 import TREAD_FLANGE_BOUNDARY_M
from wpfts.report.cci import plot_cci
from wpfts.report.geometry import plot_conicity, plot_contact_lines
from wpfts.tables import write_csv_table, write_parquet


def main(snakemake, log):
    design = pd.read_csv(snakemake.input.design, comment="#").set_index("sid")
    cci = snakemake.params.cci
    rows, long, curves, tables = [], [], {}, {}
    amp = CURVE_AMPLITUDES
    for path in snakemake.input.tables:
        pid = Path(path).stem
        t = tables[pid] = read_table_h5(path)
        vals = {name: fn(t.y, t["dr"], amp) for name, fn in METHODS.items()}
        long.append(pd.DataFrame({"pid": pid, "amplitude_mm": np.round(amp * 1e3, 3), **vals}))
        curves[pid] = (amp, vals["annex_b"])
        sid = -1 if pid == "baseline" else int(pid[1:])
        has_two = np.isfinite(t["gap2_right"]) & (t["gap2_right"] < 1e-4)
        flange = t["s_right"] < TREAD_FLANGE_BOUNDARY_M
        rows.append(
            {
                "pid": pid,
                "sid": sid,
                "alpha1": design.at[sid, "alpha1"] if sid >= 0 else np.nan,
                "alpha2": design.at[sid, "alpha2"] if sid >= 0 else np.nan,
                "conicity_3mm": nominal_conicity(t.y, t["dr"]),
                "nonlinearity_per_mm": nonlinearity_parameter(t.y, t["dr"]) * 1e-3,
                "dr_3mm_mm": float(np.interp(3e-3, t.y, t["dr"]) * 1e3),
                "flange_contact_y_mm": float(t.y[flange].min() * 1e3) if flange.any() else np.nan,
                "near_two_point_positions": int(has_two.sum()),
                "CCI_gauss_per_mm": gaussian_cci(t.y * 1e3, t["s_right"] * 1e3, cci["sigma_mm"], cci["window_mm"]),
                "y_b_mm": tread_boundary_displacement(t.y * 1e3, t["s_right"] * 1e3),
            }
        )
    table = pd.DataFrame(rows).sort_values("sid").reset_index(drop=True)
    tr = snakemake.params.track
    header = (
        f"EN 15302 equivalent conicity (Annex B) at 3 mm and nonlinearity parameter; rail {tr['rail']} "
        f"{tr['cant']}, gauge {tr['gauge_mm']} mm at {tr['gauge_depth_mm']} mm, flange-back {tr['flange_back_mm']} mm\n"
        f"flange_contact_y_mm: smallest y > 0 with the right wheel's contact at y_wheel < "
        f"{TREAD_FLANGE_BOUNDARY_M * 1e3:g} mm; "
        "near_two_point_positions: table rows with a secondary gap under 0.1 mm\n"
        f"CCI_gauss_per_mm: Polach's contact concentration index (paper Eq. 14), Gaussian sigma {cci['sigma_mm']} mm; "
        f"y_b_mm: displacement at which the right wheel's contact reaches {TREAD_FLANGE_BOUNDARY_M * 1e3:g} mm"
    )
    write_csv_table(table, snakemake.output.table, header=header)
    write_parquet(
        pd.concat(long, ignore_index=True),
        snakemake.output.curves,
        {"amplitude_mm": "mm", "annex_b": "1", "harmonic": "1", "regression": "1"},
    )
    plot_conicity(
        curves,
        snakemake.output.figure,
        highlight=["baseline"],
        title=f"{len(curves) - 1} candidates and the baseline on {tr['rail']} {tr['cant']}",
    )
    base = read_profile(snakemake.input.baseline)
    geo = track_geometry(base, **tr)
    tb = tables["baseline"]
    plot_contact_lines(
        tb,
        base,
        geo.rail_right,
        geo.wheelset.b,
        geo.wheelset.r0_right,
        snakemake.output.lines,
        title=f"{base.name} on {tr['rail']} {tr['cant']}: contact lines, |y| ≤ 10 mm",
    )
    plot_cci(
        tb.y * 1e3,
        tb["s_right"] * 1e3,
        snakemake.output.cci_figure,
        cci["sigma_mm"],
        title=f"{base.name} on {tr['rail']} {tr['cant']}",
        cci=float(table.CCI_gauss_per_mm.iloc[0]),
    )
    log.info(
        "conicity at 3 mm: baseline %.4f, candidates %.4f … %.4f",
        table.conicity_3mm.iloc[0],
        table.conicity_3mm.iloc[1:].min(),
        table.conicity_3mm.iloc[1:].max(),
    )


run(snakemake, main)  # noqa: F821
