"""Wheel–rail contact mechanics: Hertz normal contact, Kalker's linear theory, FASTSIM, Polach."""

from wpfts.contact.creep import CREEP_MODELS, CreepResult, creep_forces
from wpfts.contact.hertz import HertzContact, hertz_contact, hertz_mn, hertz_stiffness
from wpfts.contact.kalker import kalker_coefficients

__all__ = [
    "CREEP_MODELS",
    "CreepResult",
    "HertzContact",
    "creep_forces",
    "hertz_contact",
    "hertz_mn",
    "hertz_stiffness",
    "kalker_coefficients",
]
