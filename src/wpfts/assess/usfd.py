"""The USFD wear function (Lewis & Dwyer-Joyce 2004; Braghin et al., Wear 261, 2006), R8T wheel on a
UIC60 900A rail: wear rate K (µg per metre rolled per mm² of contact) against the wear index Tγ/A (N/mm²).

    K1 = 5.3·Tγ/A            for Tγ/A < 10.4   (mild)
    K2 = 55.0                for 10.4 ≤ Tγ/A ≤ 77.2   (severe)
    K3 = 61.9·Tγ/A − 4778.7  for Tγ/A > 77.2   (catastrophic)

The published K3 line is discontinuous at its lower boundary (61.9·77.2 − 4778.7 ≈ 0, it reaches 55 only at
78.09); here K3 is taken as max(55, 61.9·Tγ/A − 4778.7), i.e. the severe plateau continues to 78.09 and the
function is continuous and non-decreasing (``shared/reference/vehicle_contact.md`` §3.2). K1 meets K2 within
0.2 % (5.3·10.4 = 55.12); it is capped at 55 over 10.38–10.4 for the same reason. Material removed:
Δm = K·(rolled distance) per mm² of the
surface swept; depth Δz = Δm/ρ with ρ = 7850 kg/m³ = 7.85e-3 g/mm³.
"""

from __future__ import annotations

import numpy as np

from wpfts.errors import InputError

STEEL_DENSITY = 7850.0  # kg/m^3


def usfd_wear_rate(tg_per_area) -> np.ndarray:
    """Wear rate K, µg/(m·mm²), at wear indices Tγ/A in N/mm² (>= 0)."""
    x = np.asarray(tg_per_area, dtype=float)
    if not np.all(np.isfinite(x)) or np.any(x < 0):
        raise InputError("USFD wear: Tγ/A must be finite and >= 0")
    return np.where(x < 10.4, np.minimum(5.3 * x, 55.0), np.where(x <= 77.2, 55.0, np.maximum(55.0, 61.9 * x - 4778.7)))


def wear_depth(tg_per_area, distance_m) -> np.ndarray:
    """Radial material loss (m) of a surface element that sees the wear index Tγ/A over ``distance_m`` of
    rolling: K (µg/(m·mm²)) × distance / ρ."""
    K = usfd_wear_rate(tg_per_area)  # µg per m per mm²
    mass_per_mm2_kg = K * np.asarray(distance_m, float) * 1e-9  # kg per mm²
    return mass_per_mm2_kg * 1e6 / STEEL_DENSITY  # kg/m² / (kg/m³) = m
