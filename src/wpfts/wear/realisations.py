"""Which irregularities a wear state's run takes (``wear.realisations``; issue 47, path independence).

``fixed`` (the paper's): every state runs on the track's own irregularities, one realisation of the spectrum
repeated over the whole mileage, so that whatever that realisation wears more than the spectrum's mean (a
burst, a band a few millimetres wide) is worn in at every state, coherently, for 150 000 km.

``per_state``: state 0 runs on the track's own irregularities, and state k ≥ 1 on its own realisation of the
same spectrum, band and sampling over the same length (seeded by the pair (``seeds.irregularities``, k)). A
wheel in service does not run one 15 km realisation ten thousand times; the loop's rate at a state is then an
unbiased draw of the spectrum's mean rate, and the profile after many states is worn by their mean: a Monte
Carlo over the irregularities along the mileage, at the cost of one run a state as before. Measured in
docs/model.md §18.

``per_segment``: the same draws, one for each segment of ``wear.max_step_km`` of mileage (segment j, from
j·max_step_km, on draw j; the first on the track's own). The steps end at the segments' ends, so each draw wears
exactly its segment's mileage: where the depth threshold cuts a step short (a draw that wears a narrow band
fast), the next state runs the same draw on the relieved profile for the rest of the segment, instead of a new
draw standing for a whole step. ``per_state`` gives such a draw less mileage than the others (the rest of its
step goes to the next draw), an under-weighting of the draws that wear fastest; ``per_segment`` does not. Where
the threshold never cuts a step, the two are the same loop. ``wear.segment_km`` sets the segment's mileage apart
from the step's bound (at least the bound; null: the bound): the draws are then a function of the mileage alone,
so that loops stepped differently (250 and 125 km states) run the same draw over the same mileage and their
comparison holds the step alone, not the draws' sequence as well.

A measured irregularity file is one realisation: ``per_state`` and ``per_segment`` need a spectrum.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from wpfts.config import keys_of
from wpfts.errors import InputError
from wpfts.track.irregularities import Irregularities, synthesise

CHOICES = ("fixed", "per_state", "per_segment")


@dataclass(frozen=True)
class Realisations:
    """The irregularities of each draw k (a state's, or its segment's: ``WearSettings.draw``): ``track``'s own
    at k = 0 (and at every k when ``spectrum`` is None), else realisation k of ``spectrum`` over ``track``'s
    length and sampling, band ``wavelengths`` (m)."""

    track: Irregularities
    spectrum: str | None = None
    wavelengths: tuple = (2.0, 200.0)
    seed: int = 0
    #: the last state's draw (a state's trial runs take the same draw): {k: irregularities}
    _last: dict = field(default_factory=dict, compare=False, repr=False)

    def of_state(self, k: int) -> Irregularities:
        if self.spectrum is None or k == 0:
            return self.track
        if k not in self._last:
            self._last.clear()
            self._last[k] = self._draw(k)
        return self._last[k]

    def _draw(self, k: int) -> Irregularities:
        step = self.track.step
        # a length half a sample short of the track's last point: the same number of points, so the same
        # frequency grid and the same spectral amplitudes as the track's own
        length = float(self.track.s[-1]) - 0.5 * step
        return synthesise(self.spectrum, length, step, self.wavelengths, (self.seed, k))


def configured_realisations(choice: str, track: Irregularities, irr_cfg: dict, seed: int) -> Realisations:
    """The states' irregularities as ``wear.realisations`` = ``choice`` asks, from the track's own ``track``
    (synthesised from the config's ``track.irregularities`` section ``irr_cfg`` with ``seed``, or read from its
    file)."""
    if choice not in CHOICES:
        raise InputError(f"wear.realisations = {choice!r}: one of {', '.join(CHOICES)}")
    if choice == "fixed":
        return Realisations(track)
    with keys_of("track.irregularities"):
        file, spec, band = irr_cfg["file"], irr_cfg["spectrum"], irr_cfg["wavelengths_m"]
    if file:
        raise InputError(
            f"wear.realisations = {choice}: track.irregularities.file '{file}' is one measured realisation; "
            "the states' realisations are drawn from a spectrum (track.irregularities.spectrum, no file)"
        )
    return Realisations(track, spec, tuple(float(w) for w in band), int(seed))
