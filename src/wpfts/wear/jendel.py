"""Jendel's wear map (Jendel 2002, Wear 253): the wear coefficient of Archard's law by contact pressure and
sliding velocity, in one place for the wear kernel (:mod:`wpfts.wear.archard`) and the slip table's reference
(:func:`wpfts.wear.slip_table.direct_wear`).

``wmap`` is the kernel's array ``[k1, k2, k3, k4, p_seizure (Pa), v1 (m/s), v2 (m/s)]``
(:meth:`wpfts.wear.archard.WearLaw.arrays`): k1 above the seizure pressure (0.8 H by default) at any
velocity; below it k2 under v1, k3 between v1 and v2, k4 above v2.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True)
def jendel_seized(p, wmap):
    """Whether pressure p (Pa) lies in the seizure region of Jendel's map (coefficient k1 at any velocity)."""
    return p > wmap[4]


@njit(cache=True)
def jendel_k_sliding(v, wmap):
    """Wear coefficient of Jendel's map below the seizure pressure at sliding velocity v (m/s)."""
    if v < wmap[5]:
        return wmap[1]
    if v < wmap[6]:
        return wmap[2]
    return wmap[3]


@njit(cache=True)
def jendel_k(p, v, wmap):
    """Wear coefficient of Jendel's map at pressure p (Pa) and sliding velocity v (m/s)."""
    return wmap[0] if jendel_seized(p, wmap) else jendel_k_sliding(v, wmap)
