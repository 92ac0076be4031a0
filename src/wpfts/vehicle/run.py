"""One track run as configured: the profile pair on the placed rails, the vehicle, the layout and the
irregularities — one builder for the CLI (``wpfts simulate``) and the workflow (rules ``track_run``,
``critical_speed``)."""

from __future__ import annotations

from wpfts.geometry.contact import lateral_grid
from wpfts.geometry.layout import track_geometry
from wpfts.profiles.profile import Profile
from wpfts.track.irregularities import Irregularities
from wpfts.track.layout import design_layout
from wpfts.vehicle.contact_table import wheel_rail_table
from wpfts.vehicle.model import vehicle_model
from wpfts.vehicle.parameters import DEFAULT_FILE, load_vehicle
from wpfts.vehicle.simulate import RunSettings, Simulation, track_arrays


def settings_from_config(contact: dict, vehicle: dict) -> RunSettings:
    """Run settings from the config's ``contact`` and ``vehicle`` sections (units as in config)."""
    return RunSettings(
        creep_model=contact.get("creep_model", "table"),
        mu=contact.get("mu", 0.3),
        G=contact.get("G_GPa", 82.0) * 1e9,
        nu=contact.get("nu", 0.28),
        traction_bound=contact.get("traction_bound", "parabolic"),
        polach_extension=contact.get("polach_extension"),
        fastsim_grid=tuple(contact.get("fastsim_grid", (20, 20))),
        contact_damping=vehicle.get("contact_damping_kNs_per_m", 50.0) * 1e3,
        dt=vehicle.get("dt_s", 5e-4),
        output_hz=vehicle.get("output_hz", 500.0),
    )


def vehicle_on_rails(wheel: Profile, track_params: dict, contact: dict, vehicle: dict, geometry: dict | None = None):
    """(model, wheel–rail table, run settings) of ``wheel`` (both wheels) on the configured rails."""
    geo = track_geometry(wheel, **track_params)
    g = geometry or {}
    y = lateral_grid(g.get("range_mm", 15.0), g.get("step_mm", 0.05))
    E, nu = contact.get("E_GPa", 210.0) * 1e9, contact.get("nu", 0.28)
    model = vehicle_model(load_vehicle(vehicle.get("parameters") or DEFAULT_FILE))
    wrt = wheel_rail_table(geo, y=y, E=E, nu=nu, wheel_load=model.wheel_load)
    return model, wrt, settings_from_config(contact, vehicle)


def prepare_track_run(
    wheel: Profile,
    track_params: dict,
    track_cfg: dict,
    irregularities: Irregularities | None,
    contact: dict,
    vehicle: dict,
    geometry: dict | None = None,
) -> Simulation:
    """The simulation of ``wheel`` (both wheels) on the configured track (``track_params`` as the workflow's
    TRACK_PARAMS, mm; ``track_cfg`` the config's ``track`` section)."""
    model, wrt, settings = vehicle_on_rails(wheel, track_params, contact, vehicle, geometry)
    layout = design_layout(
        track_cfg["curves"],
        track_cfg["straight_m"],
        track_cfg.get("transitions", "shared"),
        track_cfg.get("directions"),
    )
    length = None if vehicle.get("length_km") is None else min(vehicle["length_km"] * 1e3, layout.length)
    track = track_arrays(layout, irregularities, length=length)
    return Simulation(model, wrt, track, vehicle.get("speed_kmh", 200.0) / 3.6, settings=settings)
