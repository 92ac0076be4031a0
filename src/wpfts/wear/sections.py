"""A shortened track that stands for the full one in the wear loop's runs (``wear.track_share``; issue 47, a
cheaper state).

Every curve of the track is kept with its full transitions (where the cant and the curvature ramp and the
wheelsets shift across the rails), and each curve's circular part and the straight are shortened to a share f
of their length; in the wear, each sample on a tangent or a circular part stands for 1/f times its own distance
(:func:`wpfts.wear.archard.run_wear`'s ``weight``), so that the run wears the profile as the full track would,
in every curve class, the transitions and the straight by its share of the mileage: the established practice
of wear prediction with a weighted set of simulations. The irregularities are the full track's, their first
kilometres. Measured in docs/model.md §18 (``bench/study_wear_sections.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wpfts.errors import InputError
from wpfts.track.layout import design_layout


@dataclass(frozen=True)
class ShortTrack:
    """The shortened track's config section (``track`` with the circular parts and the straight at ``share``)
    and the weight of a sample at distance s (m) on it."""

    track: dict
    ends: np.ndarray
    weights: np.ndarray

    def weight(self, s) -> np.ndarray:
        """1/share on the tangents and circular parts, 1 on the transitions, at distances ``s`` (m)."""
        i = np.minimum(np.searchsorted(self.ends, np.asarray(s, float)), self.weights.size - 1)
        return self.weights[i]


def short_track(track: dict, share: float) -> ShortTrack:
    """The track section ``track`` (the config's, complete) shortened to ``share`` of its circular parts and
    straight (0 < share ≤ 1; 1: the track itself, every weight 1)."""
    if not (np.isfinite(share) and 0 < share <= 1):
        raise InputError(f"wear.track_share = {share!r}: must lie in (0, 1]")
    curves = [{**c, "circular_m": c["circular_m"] * share} for c in track["curves"]]
    short = {**track, "curves": curves, "straight_m": track["straight_m"] * share}
    layout = design_layout(short["curves"], short["straight_m"], short["transitions"], short["directions"])
    ends = np.array([g.start + g.length for g in layout.segments])
    weights = np.array([1.0 if g.kind == "transition" else 1.0 / share for g in layout.segments])
    return ShortTrack(short, ends, weights)
