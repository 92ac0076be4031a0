# Manchester benchmark passenger vehicle ("Vehicle 1"; Iwnicki, VSD 30(3-4):295-313, 1998).
# SI units. Every value: [value, status, source]. Status: V2 = two independent public sources agree,
# V = one public source (single-source values flagged), M = remembered, unverified.
# Sources (shared/reference/vehicle_contact.md §1.1):
#   A = public MATLAB parameter file Par_Vehicle_CRH380A, branch 'Manchester Benchmark' (most complete set)
#   B = DanielCanteroNTNU/TTB-2D TrainProp_Manchester_BenchMark.m (2-D vertical model citing Iwnicki 1998)
#   C = eve70a/CONTACT Manchester contact benchmark inputs
name: Manchester benchmark vehicle 1
masses:
  wheelset: [1813.0, V2, "A, B"]                 # kg
  bogie: [2615.0, V2, "A, B"]
  carbody: [32000.0, V2, "A, B"]
inertias:                                        # kg m^2: roll (x), pitch (y), yaw (z)
  wheelset: [[1120.0, 112.0, 1120.0], V, "A"]
  bogie: [[1722.0, 1476.0, 3067.0], V, "A (pitch also in B)"]
  carbody: [[56800.0, 1970000.0, 1970000.0], V, "A (pitch also in B)"]
geometry:                                        # m
  wheel_radius: [0.46, V2, "A, C"]
  flange_back: [1.360, V2, "A, C"]
  primary_semi_spacing: [1.0, V, "A (single source)"]
  secondary_semi_spacing: [1.0, V, "A (single source)"]
  bogie_semi_wheelbase: [1.28, V2, "A, B"]
  bogie_semi_spacing: [9.5, V2, "A, B"]
  carbody_cg_height: [1.8, V, "A (single source)"]
  bogie_cg_height: [0.6, V, "A (single source)"]
  wheelset_cg_height: [0.46, V, "A (= wheel radius)"]
  secondary_height: [0.8275, V, "A only; suspicious precision, to confirm"]
  primary_height: [0.46, V, "A"]
  bump_stop_height: [0.65, V, "A"]
  floor_height: [1.2, M, "assumed: not in the benchmark; a usual passenger-coach floor height, for the EN 12299 floor positions"]
primary:                                         # per axlebox: N/m, N s/m
  kx: [31.391e6, V, "A"]
  ky: [3.884e6, V, "A"]
  kz: [1.220e6, V, "A (B: 1.2e6, rounded)"]
  cx: [15.0e3, V, "A only; may not be in the original benchmark"]
  cy: [2.0e3, V, "A only; may not be in the original benchmark"]
  cz: [4.0e3, V2, "A, B"]
secondary:                                       # per bogie side: N/m, N s/m; yaw N m/rad
  kx: [160.0e3, V, "A"]
  ky: [160.0e3, V, "A"]
  kz: [430.0e3, V2, "A, B"]
  cx: [0.0, V, "A"]
  cy: [32.0e3, V, "A"]
  cz: [20.0e3, V2, "A, B"]
  yaw_stiffness: [10.5e3, V, "A only ('secondary bending stiffness', read as body-bogie yaw stiffness)"]
  anti_roll: [940.0e3, V, "A only (N m/rad, per bogie assumed)"]
bump_stop:                                       # lateral, symmetric: deflection m -> force N
  clearance: [0.025, V, "A"]
  deflection: [[0.025, 0.030, 0.035, 0.040, 0.045, 0.050, 0.055, 0.060, 0.065], V, "A"]
  force: [[0.0, 600.0, 1760.0, 3730.0, 6870.0, 11580.0, 17170.0, 29200.0, 230000.0], V, "A"]
