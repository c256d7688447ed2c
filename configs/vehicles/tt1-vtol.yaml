# TT-1 VTOL: TT-1 (tt1.yaml) with its wing, two elevons and propellers in axial inflow: the winged
# tilt-rotor that hovers on its rotors and cruises on the wing (VTOL_SPEC.md §7). Every number cites
# its source: a VEHICLE_DEFAULTS.md row (#N) or VTOL_SPEC §7 with that table's source column.
# "estimate" marks the numbers to replace by identification. Body axes FRD, CoM at the origin;
# delta = front tilt from vertical (90 deg: airplane mode); eta = elevon, trailing edge down positive.
# Schema: docs/simulate.md; the airplane model and its limits: docs/airplane.md.
name: TT-1 VTOL
description: >-
  Convergence-class tilt-tricopter with a wing and elevons (VTOL_SPEC.md §7), built from public
  sources (vtolsim, ArduPilot SITL_Models, PX4); not system-identified.
mass_kg: 1.0                                   # row 1
inertia_kg_m2: {xx: 0.0165, yy: 0.025, zz: 0.0282,   # row 2
                xy: 0, xz: 4.8e-5, yz: 0}      # row 3 (J = [[xx, 0, -xz], [0, yy, 0], [-xz, 0, zz]])
rotors:
  left:
    position_m: [0.12, -0.20, 0]               # row 4
    propeller:                                 # row 10 (vtolsim front prop), VTOL_SPEC §7: all three props alike
      diameter_m: 0.1778                       # row 7 (7x6 in)
      C_T: [0.1167, 0.0144, -0.1480]           # coefficients of J^0, J^1, J^2
      C_Q: [0.0088, 0.0129, -0.0216]
    spin: cw                                   # row 17 (front-left CW)
    inertia_kg_m2: 2.9e-5                      # row 13
    omega_min_rad_s: 0                         # row 11
    omega_max_rad_s: 1171                      # row 11
    tau_up_s: 0.0125                           # row 12
    tau_down_s: 0.025                          # row 12
    k_drag_N_s_m: 8.06e-5                      # row 14 (used only with components.rotor_h_force)
  right:
    position_m: [0.12, 0.20, 0]                # row 4
    propeller:                                 # row 10
      diameter_m: 0.1778                       # row 7
      C_T: [0.1167, 0.0144, -0.1480]
      C_Q: [0.0088, 0.0129, -0.0216]
    spin: ccw                                  # row 17 (front-right CCW)
    inertia_kg_m2: 2.9e-5                      # row 13
    omega_min_rad_s: 0                         # row 11
    omega_max_rad_s: 1171                      # row 11
    tau_up_s: 0.0125                           # row 12
    tau_down_s: 0.025                          # row 12
    k_drag_N_s_m: 8.06e-5                      # row 14
  back:
    position_m: [-0.24, 0, 0]                  # row 5
    propeller:                                 # row 10 (identical props, row 7)
      diameter_m: 0.1778                       # row 7
      C_T: [0.1167, 0.0144, -0.1480]
      C_Q: [0.0088, 0.0129, -0.0216]
    spin: ccw                                  # row 17 (tail CCW)
    inertia_kg_m2: 2.9e-5                      # row 13
    omega_min_rad_s: 0                         # row 11
    omega_max_rad_s: 1171                      # row 11
    tau_up_s: 0.0125                           # row 12
    tau_down_s: 0.025                          # row 12
    k_drag_N_s_m: 8.06e-5                      # row 14
tilt:
  min_deg: -10                                 # row 15
  max_deg: 100                                 # row 15
  tau_s: 0.10                                  # row 16
  rate_max_deg_s: 250                          # row 16
elevons:                                       # VTOL_SPEC §7 "Elevon servos"
  max_deg: 30                                  # Gazebo tiltrotor +-0.53 rad
  tau_s: 0.05                                  # micro-servo class (estimate)
  rate_max_deg_s: 400                          # micro-servo class (estimate)
wing:                                          # VTOL_SPEC §7
  area_m2: 0.20                                # vtolsim's earlier Convergence value
  span_m: 0.76                                 # ArduPilot SITL_Models Convergence (c = S/b = 0.26316 m, AR = 2.888)
  efficiency: 0.8                              # low-AR estimate
  aerodynamic_center_m: [0, 0, 0]              # coefficients about the CoM, as vtolsim
  C_L_0: 0.05                                  # vtolsim
  C_L_alpha_per_rad: 3.3                       # lifting line 2 pi AR / (2 + sqrt(AR^2 + 4))
  C_L_q: 3.24                                  # vtolsim
  C_L_eta_per_rad: 0.2                         # vtolsim
  C_D_p: 0.03                                  # foam flying wing with fuselage (vtolsim's 0.003 is too low)
  C_D_eta_per_rad: 0.005                       # vtolsim
  stall_rate_per_rad: 50                       # vtolsim (M)
  stall_angle_deg: 15                          # vtolsim (alpha_0)
  C_N_90: 1.2                                  # Hoerner flat plate at AR ~ 3
  C_m_0: 0.02                                  # reflex estimate
  C_m_alpha_per_rad: -0.2                      # vtolsim
  C_m_q: -1.1                                  # vtolsim
  C_m_eta_per_rad: -0.30                       # vtolsim's Zagi block
  C_Y_beta_per_rad: -0.318                     # vtolsim (lateral block, all lines below)
  C_Y_p: 0.078
  C_Y_r: 0.288
  C_l_beta_per_rad: -0.032
  C_l_p: -0.207
  C_l_r: 0.036
  C_l_eta_per_rad: 0.15                        # vtolsim's Zagi block
  C_n_beta_per_rad: 0.112
  C_n_p: -0.053
  C_n_r: -0.104
  C_n_eta_per_rad: -0.0033                     # vtolsim's Zagi block
landing_gear:
  # Not in VTOL_SPEC §7 (an extension, for take-off and landing on the ground plane of a scenario's
  # termination.ground_altitude_m): two main legs under the front nacelles and a tail skid under the
  # back rotor, 10 cm below the CoM (estimate, Convergence-class). With the CoM at 1/3 of the way
  # from the front pair to the tail, each point carries m g / 3 = 3.27 N at rest.
  points_m: [[0.12, -0.20, 0.10], [0.12, 0.20, 0.10], [-0.24, 0, 0.10]]
  stiffness_N_m: 2000          # per point: a static sink of m g / (3 k) = 1.6 mm (estimate)
  damping_N_s_m: 36            # per point: heave damping ratio 3c / (2 sqrt(3 k m)) = 0.70 (estimate)
  friction: 0.5                # rubber feet on concrete or short grass (estimate)
  friction_speed_m_s: 0.01     # friction regularisation (numerical, not physical)
aero:
  # The fuselage only (the wing's drag is in the wing model): C_D*A = [0.005, 0.03, 0.03] m^2,
  # written as areas with C_D = 1 (VTOL_SPEC §7, estimate).
  area_m2: [0.005, 0.03, 0.03]
  cd: [1.0, 1.0, 1.0]
  wetted_area_m2: [0.05, 0.05, 0.10]           # as tt1.yaml (estimate): skin-friction areas
  reference_length_m: 0.45                     # as tt1.yaml (estimate)
  center_of_pressure_m: [0, 0, 0]              # at the CoM (VTOL_SPEC §7)
components:
  gravity: true
  rotor_thrust: true                           # with the propeller law (VTOL_SPEC §4)
  rotor_reaction: true
  rotor_gyroscopic: true
  aero_drag: true                              # the fuselage
  rotor_h_force: false                         # off, as TT-1 (row 14 is optional)
  wing: true
  ground_contact: true                         # the landing gear (only where a scenario has a ground)
