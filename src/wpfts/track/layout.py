"""Design layout of the virtual track: tangents, transitions with linear curvature and cant ramps, curves.

From the paper's Table 1 (``config/config.yaml`` ``track``): each curve has a radius, a transition length,
a circular length and a superelevation (cant, mm over the rail-centre distance 1500 mm); the straight's
length is divided equally into tangents before, between and after the curves.

``transitions``: ``shared`` (default) splits each listed transition length equally between the entry and
exit transitions of its curve, which gives the paper's total of about 15 km (15.1 km for Table 1);
``each`` gives every curve an entry and an exit transition of the listed length (17.1 km). Curve
directions alternate left, right, … by default (``directions``: a list of ``left``/``right``).

Signs: curvature κ > 0 for a curve to the left (in the running direction); cant is the height of the outer
rail above the inner one, ≥ 0; its angle is φ_t = arcsin(h / 1.5 m), positive tilting towards the curve centre.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wpfts.errors import InputError

RAIL_CENTRE_DISTANCE = 1.5  # m, over which cant is measured


@dataclass(frozen=True)
class Segment:
    kind: str  # tangent | transition | curve
    start: float  # m
    length: float  # m
    k0: float  # curvature at the start, 1/m (signed)
    k1: float
    h0: float  # cant at the start, m
    h1: float


@dataclass(frozen=True)
class TrackLayout:
    """The layout as segments; :meth:`at` gives curvature and cant at any distance."""

    segments: tuple[Segment, ...]

    @property
    def length(self) -> float:
        last = self.segments[-1]
        return last.start + last.length

    def at(self, s):
        """Curvature (1/m, > 0 to the left) and cant (m, outer rail up) at distances s (m), piecewise linear."""
        s = np.asarray(s, dtype=float)
        if np.any(s < 0) or np.any(s > self.length + 1e-9):
            raise InputError(f"track layout: distance outside 0 … {self.length:.1f} m")
        knots_s = [self.segments[0].start]
        knots_k = [self.segments[0].k0]
        knots_h = [self.segments[0].h0]
        for seg in self.segments:
            knots_s.append(seg.start + seg.length)
            knots_k.append(seg.k1)
            knots_h.append(seg.h1)
        return np.interp(s, knots_s, knots_k), np.interp(s, knots_s, knots_h)

    def cant_angle(self, s):
        """Cant angle (rad) at s: arcsin(h / 1.5 m), signed like the curvature (tilted towards the centre)."""
        k, h = self.at(s)
        return np.sign(k) * np.arcsin(np.clip(h / RAIL_CENTRE_DISTANCE, -1, 1))

    def balance_speed(self, radius: float, cant: float, g: float = 9.81) -> float:
        """Speed (m/s) at which cant balances the centripetal acceleration: v² = g R h / 1.5 m (small angle)."""
        return float(np.sqrt(g * radius * cant / RAIL_CENTRE_DISTANCE))


def design_layout(
    curves: list[dict], straight_m: float, transitions: str = "shared", directions: list[str] | None = None
) -> TrackLayout:
    """The layout of ``curves`` (dicts with radius_m, transition_m, circular_m, superelevation_mm) and a
    straight of ``straight_m`` divided into equal tangents before, between and after the curves."""
    if transitions not in ("shared", "each"):
        raise InputError(f"track.transitions '{transitions}': 'shared' or 'each'")
    if not np.isfinite(straight_m) or straight_m < 0:
        raise InputError(f"track.straight_m = {straight_m!r}: must be >= 0")
    n = len(curves)
    if directions is None:
        directions = ["left" if k % 2 == 0 else "right" for k in range(n)]
    if len(directions) != n or any(d not in ("left", "right") for d in directions):
        raise InputError(f"track.directions {directions}: one of 'left'/'right' per curve ({n} curves)")
    tangent = straight_m / (n + 1)
    segs: list[Segment] = []
    s = 0.0

    def add(kind, length, k0, k1, h0, h1):
        nonlocal s
        if length > 0:
            segs.append(Segment(kind, s, float(length), k0, k1, h0, h1))
            s += length

    add("tangent", tangent, 0.0, 0.0, 0.0, 0.0)
    for c, d in zip(curves, directions):
        R, Lt, Lc, h = c["radius_m"], c["transition_m"], c["circular_m"], c["superelevation_mm"] * 1e-3
        if not (R > 0 and Lt >= 0 and Lc >= 0 and 0 <= h < 0.2):
            raise InputError(f"track curve {c}: needs radius > 0, lengths >= 0 and 0 <= superelevation < 200 mm")
        if Lt == 0 and h > 0:
            raise InputError(f"track curve {c}: cant without a transition would step; give a transition length")
        k = (1.0 if d == "left" else -1.0) / R
        lt = 0.5 * Lt if transitions == "shared" else Lt
        add("transition", lt, 0.0, k, 0.0, h)
        add("curve", Lc, k, k, h, h)
        add("transition", lt, k, 0.0, h, 0.0)
        add("tangent", tangent, 0.0, 0.0, 0.0, 0.0)
    if not segs:
        raise InputError("track layout: no curves and no straight: the track has no length")
    return TrackLayout(tuple(segs))
