"""Wheel and rail profiles: S1002 (EN 13715), RSFT fine-tuning, EN 15313 dimensions, file formats."""

from wpfts.profiles.catalogue import WHEEL_PROFILES, wheel_profile
from wpfts.profiles.dimensions import FlangeDimensions, check_limits, flange_dimensions
from wpfts.profiles.en13715 import s1002
from wpfts.profiles.formats import read_profile, write_profile
from wpfts.profiles.profile import Profile
from wpfts.profiles.rsft import flange_tip, rsft, rsft_points, rsft_steps

__all__ = [
    "WHEEL_PROFILES",
    "FlangeDimensions",
    "Profile",
    "check_limits",
    "flange_dimensions",
    "flange_tip",
    "read_profile",
    "rsft",
    "rsft_points",
    "rsft_steps",
    "s1002",
    "wheel_profile",
    "write_profile",
]
