# A passenger trailer wheelset for the flexible model (issue 9), SI units.
# No public drawing of the Manchester benchmark wheelset was found: the geometry below is an ASSUMED,
# typical solid-axle passenger wheelset (journals, wheel seats, body), with rigid wheels, two brake discs
# and the axleboxes lumped at the journals. The masses and inertias were chosen so that the whole
# wheelset matches the vehicle's wheelset (1813 kg; roll/yaw 1120 kg m², spin 112 kg m²,
# src/wpfts/resources/vehicle/manchester_vehicle1.yaml) within 2 %: tests/test_flexible.py checks it.
material: {E: 2.1e11, nu: 0.3, rho: 7850.0}
axle:                      # sections along the axle axis x (m): [x_start, x_end, outer diameter]
  - [-1.090, -0.900, 0.130]   # journal
  - [-0.900, -0.830, 0.160]   # dust guard / collar
  - [-0.830, -0.670, 0.194]   # wheel seat
  - [-0.670, 0.670, 0.170]    # body
  - [0.670, 0.830, 0.194]
  - [0.830, 0.900, 0.160]
  - [0.900, 1.090, 0.130]
lumped:                    # rigid bodies at axle stations: x, mass, polar (spin) inertia, diametral inertia
  - {name: wheel_left, x: -0.750, mass: 400.0, polar: 49.0, diametral: 24.5}
  - {name: wheel_right, x: 0.750, mass: 400.0, polar: 49.0, diametral: 24.5}
  - {name: disc_left, x: -0.350, mass: 110.0, polar: 6.2, diametral: 3.1}
  - {name: disc_right, x: 0.350, mass: 110.0, polar: 6.2, diametral: 3.1}
  - {name: axlebox_left, x: -1.045, mass: 209.0, polar: 0.0, diametral: 0.0}   # non-rotating
  - {name: axlebox_right, x: 1.045, mass: 209.0, polar: 0.0, diametral: 0.0}
