# McCreary Airtrac 6.00-6, 8 ply: the tire tested on the rig in the thesis (docs/reference_vehicle_datasheet.yaml
# `test_tire`), data-sheet form (Deckhand tire file). Only the name, the nominal load (509 lb),
# the test loads (351/509/591 lb = 1561/2264/2629 N) and the unloaded radius are given there; every
# other value is an ASSUMPTION, scaled from the reference Seahawk tires (data/tires/seahawk_*.yaml)
# by the same ratios to Fz0, to the contact half-length a or to the cornering stiffness, so that
# the small tire behaves like a plausible small aircraft tire. Not measured values.
# The rig data in data/rig/ are generated from this file with the brush model:
#   deckhand tire rig --tire data/tires/airtrac_600_6.yaml --model brush --noise-N 20 --seed 1 --out rig.csv
name: airtrac_600_6
unloaded_radius_m: 0.222          # given (17.5 in outside diameter)
nominal_load_N: 2264.0            # given: the middle test load, Fz0
reference_mu: 0.90                # non-skid deck sample, as the deck (mu0)
wheel_spin_inertia_kgm2: 0.2      # ~8 kg wheel and tire, radius of gyration ~0.16 m
contact_half_length_m: 0.055      # 0.82 sqrt(2 r0 delta) at Fz0 (delta ~ 9.8 mm), as the Seahawk main tire
width_m: 0.12                     # tread width of a 6.00 in section
vertical_stiffness_N_per_m: 230000.0  # deflection ~ 10 mm at Fz0 (~4.4 % of r0, light test loads)
inflation_pressure_Pa: 262000.0   # 38 psi: Fz0 over the elliptic footprint pi a w ~ 0.0086 m^2 (rating is 50 psi)
lateral:
  cornering_stiffness_N_per_rad: 27168.0   # = 12 Fz0 per rad, as the Seahawk tires
  shape_C: 1.45
  curvature_E: -0.5
  camber_stiffness_N_per_rad: 1811.0       # = C_Falpha / 15, the Seahawk ratio
  carcass_stiffness_N_per_m: 90560.0       # C_Fy -> sigma_alpha0 = C_Falpha / C_Fy = 0.30 m (1.35 r0)
longitudinal:
  slip_stiffness_N: 33960.0                # = 15 Fz0
  shape_C: 1.65
  curvature_E: 0.0
  carcass_stiffness_N_per_m: 135840.0      # C_Fx -> sigma_kappa0 = 0.25 m
  rolling_resistance_coeff: 0.02           # small tire, as the Seahawk tail tire
aligning:
  trail_at_zero_slip_m: 0.0275             # = a / 2, the Seahawk ratio
  trail_shape_Ct: 1.2
  trail_Bt_per_rad: 8.0                    # trail falls off at similar slip angles (same C_Falpha / Fz0, mu)
  trail_Et: -1.0
  residual_torque_Nm: 0.0
  fx_moment_arm_m: 0.0
load_sensitivity:                 # C_Falpha(Fz) = c1 sin(2 atan(Fz / c2)); gives 27168 N/rad at Fz0
  c1_N_per_rad: 39390.0           # = C_Falpha(Fz0) / sin(2 atan(1 / 2.5))
  c2_N: 5660.0                    # = 2.5 Fz0: stiffness peaks near half the rated load (~10 kN)
turn_slip:
  lateral_peak_reduction_q: 1.5   # zeta = cos(atan(q r0 |phi|)) on the Fy peak
  turn_slip_stiffness_N_m: 498.0  # ~ C_Falpha a / 3
  spin_moment_saturation_Nm: 58.3 # = 0.52 a mu0 Fz0, the Seahawk ratio
  spin_moment_shape_q: 2.0
  torsional_stiffness_Nm_per_rad: 1950.0  # saturation reached at about 0.03 rad twist
  spin_relaxation_length_m: 0.2   # scaled with r0 from the Seahawk's 0.3 m
effects:                          # tire effects that are off by default (Seahawk values)
  ply_steer_deg: 0.6
  conicity_force_per_Fz: 0.01
  non_lagging_camber_fraction: 0.5
low_speed_damping_Ns_per_m: 9060.0    # = 0.1 s x C_Fy, the Seahawk tail tire's ratio
low_speed_damping_fade_mps: 0.5
