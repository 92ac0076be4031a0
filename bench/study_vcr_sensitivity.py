"""Study (not a timing benchmark): how far the critical speed of S1002/60E2 (default config) depends on
modelling choices — the friction coefficient, the in-loop creep law, Polach's 2005 dry/wet sets, the normal
contact damping and the step — and what mode the limit cycle near v_cr is. Prints one line per variant;
docs/model.md §16 quotes them. Usage: python bench/study_vcr_sensitivity.py [variant ...]"""

import sys

from wpfts.assess.stability import CriticalSpeedSettings, critical_speed
from wpfts.config import load as load_config
from wpfts.geometry.layout import track_params
from wpfts.profiles import wheel_profile
from wpfts.vehicle.run import vehicle_on_rails

VARIANTS = {
    "default": {},
    "mu0.2": {"contact": {"mu": 0.2}},
    "mu0.4": {"contact": {"mu": 0.4}},
    "fastsim": {"contact": {"creep_model": "fastsim"}},
    "kalker_linear": {"contact": {"creep_model": "kalker"}},
    "polach": {"contact": {"creep_model": "polach"}},
    "polach2005_dry": {"contact": {"creep_model": "polach", "polach_extension": "dry"}},
    "polach2005_wet": {"contact": {"creep_model": "polach", "polach_extension": "wet"}},
    "no_contact_damping": {"vehicle": {"contact_damping_kNs_per_m": 0.0}},
    "no_contact_damping_dt0.25ms": {"vehicle": {"contact_damping_kNs_per_m": 0.0, "dt_s": 2.5e-4}},
    "no_contact_damping_dt0.125ms": {"vehicle": {"contact_damping_kNs_per_m": 0.0, "dt_s": 1.25e-4}},
    "dt0.25ms": {"vehicle": {"dt_s": 2.5e-4}},
    "contact_damping25": {"vehicle": {"contact_damping_kNs_per_m": 25.0}},
    "contact_damping100": {"vehicle": {"contact_damping_kNs_per_m": 100.0}},
}


def main(names):
    cfg = load_config(None)
    wheel = wheel_profile("S1002", 1e-4)
    cs = CriticalSpeedSettings.from_config(cfg["critical_speed"])
    for name in names or VARIANTS:
        over = VARIANTS[name]
        contact = {**cfg["contact"], **over.get("contact", {})}
        vehicle = {**cfg["vehicle"], **over.get("vehicle", {})}
        model, wrt, settings = vehicle_on_rails(wheel, track_params(cfg), contact, vehicle, cfg["geometry"])
        r = critical_speed(model, wrt, cs, settings)
        amp = r.cycle.get("amplitudes_mm", {})
        print(
            f"{name}: v_cr {r.bound} {r.vcr_kmh:.1f} km/h ({r.status}); mode {r.mode or '-'} at "
            f"{r.frequency_Hz:.2f} Hz; amplitudes wheelset1 {amp.get('wheelset1', float('nan')):.2f}, bogie1 "
            f"{amp.get('bogie1', float('nan')):.2f}, carbody {amp.get('carbody', float('nan')):.2f} mm; "
            f"{r.reason}; wall {r.wall_time:.1f} s",
            flush=True,
        )


if __name__ == "__main__":
    main(sys.argv[1:])
