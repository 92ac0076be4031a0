"""Rule critical_speed: the nonlinear critical speed by the deceleration method and the linear one of the
quasi-linear model (paper Sect. 3.2.1.2); Parquet row and the figure (paper Fig. 5)."""

import pandas as pd
from _helpers import run

from wpfts.assess.stability import CriticalSpeedSettings, critical_speed, linear_critical_speed
from wpfts.profiles import read_profile
from wpfts.report.stability import plot_critical_speed
from wpfts.tables import write_parquet
from wpfts.vehicle.run import vehicle_on_rails

UNITS = {"vcr": "km/h", "vcr_lin": "km/h", "f_lin": "Hz", "wall_time": "s"}


def main(snakemake, log):
    p = snakemake.params
    pid = snakemake.wildcards.pid
    cs = CriticalSpeedSettings.from_config(p.critical_speed)
    wheel = read_profile(snakemake.input.profile)
    model, wrt, settings = vehicle_on_rails(wheel, p.track, p.contact, p.vehicle, p.geometry)
    res = critical_speed(model, wrt, cs, settings,
                         log=lambda t, v, e: log.info("t = %.0f s, V = %.1f km/h, envelope %.3f mm", t, v * 3.6, e * 1e3))
    lin = linear_critical_speed(model, wrt, cs.linear_amplitude_mm * 1e-3, cs.linear_speeds_kmh, settings)
    row = {"pid": pid, "vcr": res.vcr_kmh, "vcr_bound": res.bound, "vcr_status": res.status,
           "vcr_reason": res.reason, "vcr_lin": lin["vcr_lin"], "vcr_lin_bound": lin["bound"],
           "f_lin": lin["frequency_at_vcr_Hz"], "wall_time": res.wall_time}
    write_parquet(pd.DataFrame([row]), snakemake.output.row, UNITS)
    plot_critical_speed(res, lin, snakemake.output.figure, f"{wheel.name} on {p.track['rail']} {p.track['cant']}")
    log.info("%s: v_cr %s %.2f km/h (%s: %s); linear %s %.1f km/h at %.2f Hz; %.1f s wall", pid, res.bound,
             res.vcr_kmh, res.status, res.reason, lin["bound"], lin["vcr_lin"], lin["frequency_at_vcr_Hz"],
             res.wall_time)


run(snakemake, main)  # noqa: F821
