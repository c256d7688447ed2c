# TT-1: a 1.0 kg tilt-tricopter of the E-flite Convergence class, the default vehicle for users.
# Every number cites its row (#N) in VEHICLE_DEFAULTS.md, which names the public source. Body axes FRD,
# CoM at the origin; delta = front tilt from vertical, positive forward. Schema: docs/simulate.md.
name: TT-1
description: >-
  Convergence-class tilt-tricopter built from public sources (vtolsim, ArduPilot, PX4);
  not system-identified. See VEHICLE_DEFAULTS.md.
mass_kg: 1.0                                   # row 1
inertia_kg_m2: {xx: 0.0165, yy: 0.025, zz: 0.0282,   # row 2
                xy: 0, xz: 4.8e-5, yz: 0}      # row 3 (J = [[xx, 0, -xz], [0, yy, 0], [-xz, 0, zz]])
rotors:
  left:
    position_m: [0.12, -0.20, 0]               # row 4
    kT_N_s2: 3.75e-6                           # row 8
    kQ_N_m_s2: 5.0e-8                          # row 9
    spin: cw                                   # row 17 (front-left CW)
    inertia_kg_m2: 2.9e-5                      # row 13
    omega_min_rad_s: 0
    omega_max_rad_s: 1171                      # row 11
    tau_up_s: 0.0125                           # row 12
    tau_down_s: 0.025                          # row 12
    k_drag_N_s_m: 8.06e-5                      # row 14 (used only with components.rotor_h_force)
  right:
    position_m: [0.12, 0.20, 0]                # row 4
    kT_N_s2: 3.75e-6                           # row 8
    kQ_N_m_s2: 5.0e-8                          # row 9
    spin: ccw                                  # row 17 (front-right CCW)
    inertia_kg_m2: 2.9e-5                      # row 13
    omega_min_rad_s: 0
    omega_max_rad_s: 1171                      # row 11
    tau_up_s: 0.0125                           # row 12
    tau_down_s: 0.025                          # row 12
    k_drag_N_s_m: 8.06e-5                      # row 14
  back:
    position_m: [-0.24, 0, 0]                  # row 5
    kT_N_s2: 3.75e-6                           # row 8 (identical props, row 7)
    kQ_N_m_s2: 5.0e-8                          # row 9
    spin: ccw                                  # row 17 (tail CCW)
    inertia_kg_m2: 2.9e-5                      # row 13
    omega_min_rad_s: 0
    omega_max_rad_s: 1171                      # row 11
    tau_up_s: 0.0125                           # row 12
    tau_down_s: 0.025                          # row 12
    k_drag_N_s_m: 8.06e-5                      # row 14
tilt:
  min_deg: -10                                 # row 15
  max_deg: 100                                 # row 15
  tau_s: 0.10                                  # row 16
  rate_max_deg_s: 250                          # row 16
aero:
  # Row 19: C_D*A ~ 0.02 m^2 front and side, ~ 0.08 m^2 planform, written as A with C_D = 1.
  area_m2: [0.02, 0.02, 0.08]                  # row 19
  cd: [1.0, 1.0, 1.0]                          # row 19
  wetted_area_m2: [0.05, 0.05, 0.10]           # estimate (not in VEHICLE_DEFAULTS): skin-friction areas
  reference_length_m: 0.45                     # estimate: fuselage length scale for the Reynolds number
  center_of_pressure_m: [0, 0, 0]              # row 19 gives none: at the CoM
components:
  gravity: true
  rotor_thrust: true
  rotor_reaction: true
  rotor_gyroscopic: true
  aero_drag: true                              # TT-1 is for users: body drag matters in forward flight
  rotor_h_force: false                         # row 14 is optional; off by default
