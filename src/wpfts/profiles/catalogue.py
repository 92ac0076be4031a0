"""Named profiles and the one entry point that turns a name or a file into a :class:`Profile`."""

from __future__ import annotations

from pathlib import Path

from wpfts.errors import InputError
from wpfts.profiles.en13715 import parse_family_name, s1002, s1002_family
from wpfts.profiles.formats import READERS, read_profile
from wpfts.profiles.profile import Profile, check_extent

#: named wheel profiles: name -> function(step_m) -> Profile
WHEEL_PROFILES = {"S1002": s1002}


def wheel_profile(spec: str, step: float = 1e-4) -> Profile:
    """A wheel profile from a name or a file path.

    Names: ``S1002`` (S1002/h28/e32.5/6.7 %) and the EN 13715 S1002 family ``S1002-h<h>-e<e>-<slope>``
    (e.g. ``S1002-h30-e30.5-6.7``: flange height 28–32 mm, flange thickness 28.5–32.5 mm, outer slope
    6.7–15 %). Files: .csv, SIMPACK .prw, MiniProf .whl. Raises :class:`InputError` naming ``spec`` if it
    is neither a known name nor a readable wheel profile file.
    """
    if spec in WHEEL_PROFILES:
        return WHEEL_PROFILES[spec](step)
    family = parse_family_name(spec)
    if family is not None:
        return s1002_family(*family, step=step)
    p = Path(spec)
    if p.suffix.lower() in READERS:
        prof = read_profile(p)
        if prof.kind != "wheel":
            raise InputError(f"profile file '{spec}' holds a {prof.kind} profile, a wheel profile was expected")
        check_extent(prof, f"profile file '{spec}'")
        if p.suffix.lower() == ".whl":  # a measurement: its uneven points onto the grid every profile uses
            return prof.resampled(step, source=f"{prof.source}, resampled every {step * 1e3:g} mm by a cubic spline")
        return prof
    raise InputError(
        f"unknown wheel profile '{spec}': not a named profile ({', '.join(sorted(WHEEL_PROFILES))}, or the S1002 "
        f"family S1002-h<28…32>-e<28.5…32.5>-<6.7…15>, e.g. S1002-h30-e30.5-6.7) nor a profile file "
        f"({', '.join(READERS)})"
    )
