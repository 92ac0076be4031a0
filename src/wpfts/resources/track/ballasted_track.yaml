# Ballasted track for the rigid–flexible model (issue 9), SI units, per rail.
# Every value: [value, status, source]. Status: V = one public source, M = remembered standard value
# (unverified here), A = assumed (no public source found; its effect is discussed in docs/model.md §17).
# Sources:
#   EN = EN 13674-1 section properties of the 60E1 (UIC60) rail (remembered; widely quoted)
#   H17 = Mathematical Problems in Engineering 2017, article 5872419, Table 1 ("Study on transmission
#         characteristics of vertical rail vibrations in ballast track"), https://www.hindawi.com/journals/mpe/2017/5872419/tab1/
#   H19 = Shock and Vibration 2019, article 2015465, Table 2 (fastener lateral stiffness/damping),
#         https://preview.hindawi.com/journals/sv/2019/2015465/tab2
# Loss factors η of H17 are turned into viscous dampers c = η k / (2π f_ref) at the frequency where each
# element works hardest: the ballast at the full-track resonance (f_ref = 100 Hz), the pad at the
# rail-on-pad resonance (f_ref = 500 Hz).
name: ballasted track, 60E1 rail on concrete monobloc sleepers
rail:
  E: [2.1e11, V, "H17"]
  G: [8.08e10, V, "H17"]
  mass_per_m: [60.21, M, "EN"]                 # kg/m
  I_vertical: [3.038e-5, M, "EN (H17: 3.217e-5)"]  # m^4, bending in the vertical plane
  I_lateral: [5.123e-6, M, "EN (H19: 5.20e-6)"]    # m^4, bending in the lateral plane
  area: [7.686e-3, M, "EN (H17: 7.745e-3)"]     # m^2
  shear_coefficient_vertical: [0.5329, V, "H17"]
  shear_coefficient_lateral: [0.5329, A, "assumed equal to the vertical one"]
sleepers:
  spacing: [0.55, V, "H17"]                    # m
  half_mass: [170.0, V, "H17"]                  # kg, the half sleeper under one rail
pad:                                            # per rail seat
  k_vertical: [225.0e6, V, "H17 (225 kN/mm)"]
  c_vertical: [17.9e3, V, "H17 loss factor 0.25 at 500 Hz"]
  k_lateral: [15.0e6, V, "H19"]
  c_lateral: [50.0e3, V, "H19"]
ballast:                                        # per half sleeper
  k_vertical: [20.0e6, V, "H17 (20 kN/mm)"]
  c_vertical: [31.8e3, V, "H17 loss factor 1 at 100 Hz"]
  k_lateral: [20.0e6, A, "assumed equal to the vertical one (sleeper lateral resistance)"]
  c_lateral: [31.8e3, A, "assumed equal to the vertical one"]
