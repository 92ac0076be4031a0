"""The named arrays of a compiled model (numba takes named tuples of arrays as one argument; the fields say
what they hold). Layouts of the columns: :mod:`wpfts.dynamics.layout`."""

from __future__ import annotations

from collections import namedtuple

#: the vehicle: ``bodies[nb, NB_COL]``; ``wheelsets[nw]`` body index of each wheelset (front to rear);
#: ``elements[ne, 4]`` parent, child, kind (0 linear spring–damper, 1 lateral bump stop), longitudinal-yaw-only
#: flag; ``element_data[ne, 15]`` parent attachment (3), child attachment (3) relative to each body's CG in its
#: own frame, stiffness (3), damping (3), preload on the child (3, parent frame); ``rotational[nr, 6]`` parent,
#: child, roll stiffness, yaw stiffness, roll damping, yaw damping; ``bump_stops[n, 2]`` (deflection, force),
#: symmetric in lateral deflection; ``floor[nf, 3]`` the car body's floor points (x, y, z from its CG)
VehicleArrays = namedtuple("VehicleArrays", "bodies wheelsets elements element_data rotational bump_stops floor")

#: the track on a uniform grid of step ``ds`` from s = 0, ``table[n, 7]``: curvature (1/m, + to the right),
#: cant angle (rad, + lowers the right rail), heading θ, centreline lateral position Yc (fixed frame, small
#: angle), alignment (m, + right), vertical irregularity (m, + down), cross-level angle (rad, + right rail
#: lower); derivatives along s are the slopes of the linear look-up
TrackTable = namedtuple("TrackTable", "table ds")

#: the elastic wheel–rail contact: ``table[ny, side (0 right, 1 left), slot, NCT]`` per lateral displacement
#: (uniform from ``y0``, step ``dy``), at zero roll relative to the rails (CT_GAP: the patch's rigid height,
#: + down, relative to the centred wheelset's); ``damping``: the Hunt–Crossley factor α (s/m) of the normal
#: force N = K_H δ^1.5 (1 + α δ̇); ``shift[2 nw]``: a height (m, + down) added to each wheel's (wheelset k's right
#: wheel at 2k, its left at 2k + 1) in its penetration: zero in a simulation, where a replay of recorded motions
#: on another profile sets each wheel back onto its rail (:mod:`wpfts.vehicle.replay`)
ContactTable = namedtuple("ContactTable", "table y0 dy damping shift")
