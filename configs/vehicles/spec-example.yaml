# spec-example: the illustrative 2 kg parameter set of MODEL_SPEC.md §2. Every acceptance value in
# MODEL_SPEC.md §11 was computed with it, so the tests use it (they switch aero_drag off in code where
# §11 says "aero off"). Schema: docs/simulate.md.
#
# MODEL_SPEC §2 publishes no actuator data. The limits and time constants below are NOT from the spec:
# omega_max 1500 rad/s, motor tau 12.5 ms up / 25 ms down, tilt -10..100 deg, servo tau 0.1 s and
# 250 deg/s are project choices (the motor and servo values match TT-1, VEHICLE_DEFAULTS rows 12, 15, 16).
name: spec-example
description: Illustrative parameter set of MODEL_SPEC.md section 2 (used by the acceptance tests).
mass_kg: 2.0
# J = [[0.030, 0, -0.002], [0, 0.040, 0], [-0.002, 0, 0.060]]: the product of inertia I_xz = +0.002.
inertia_kg_m2: {xx: 0.030, yy: 0.040, zz: 0.060, xy: 0, xz: 0.002, yz: 0}
rotors:
  left:
    position_m: [0.10, -0.30, -0.05]
    kT_N_s2: 1.5e-5
    kQ_N_m_s2: 2.5e-7
    spin: ccw                 # sigma = +1
    inertia_kg_m2: 6.0e-5
    omega_max_rad_s: 1500     # not in the spec (see above)
    tau_up_s: 0.0125          # not in the spec
    tau_down_s: 0.025         # not in the spec
  right:
    position_m: [0.10, 0.30, -0.05]
    kT_N_s2: 1.5e-5
    kQ_N_m_s2: 2.5e-7
    spin: cw                  # sigma = -1
    inertia_kg_m2: 6.0e-5
    omega_max_rad_s: 1500
    tau_up_s: 0.0125
    tau_down_s: 0.025
  back:
    position_m: [-0.40, 0, -0.02]
    kT_N_s2: 1.0e-5
    kQ_N_m_s2: 1.6e-7
    spin: ccw                 # sigma = +1
    inertia_kg_m2: 3.0e-5
    omega_max_rad_s: 1500
    tau_up_s: 0.0125
    tau_down_s: 0.025
tilt:                         # not in the spec (see above)
  min_deg: -10
  max_deg: 100
  tau_s: 0.10
  rate_max_deg_s: 250
aero:
  area_m2: [0.04, 0.08, 0.20]
  cd: [1.0, 1.1, 1.2]
  wetted_area_m2: [0.10, 0.10, 0.40]
  reference_length_m: 0.60
  center_of_pressure_m: [0, 0, 0]
components:
  gravity: true
  rotor_thrust: true
  rotor_reaction: true
  rotor_gyroscopic: true
  aero_drag: true
  rotor_h_force: false
