# The VTOL mission of vtol-mission.yaml, planned for still air (its speeds are ground speeds, the
# back-transition heads south-west, the hover and the landing face 198.8°), flown in a steady 8 m/s
# wind from the north: the transition and the first cruise leg into it at 24 m/s through the air (the
# airplane's top speed, VTOL_SPEC §7), the back-transition, the hover and the landing in a tailwind.
# lqr-corridor's airspeed governor slows the reference's clock to hold 90 % of the fastest trim's
# airspeed, and its weathervane turns the hover into the wind (docs/CONTROL.md); without either the
# hover departs in yaw and lands 133 m downwind. vtol-mission-planned-wind8 is the same wind planned for.
# The duration leaves room for the governor's delay (3.2 s here; 18.4 s in the 11.3 m/s north-east wind of
# configs/campaigns/vtol-mission-steady-winds.yaml, which flies this plan).
# `tiltrotor simulate configs/scenarios/vtol-mission-wind8-unplanned.yaml -o results/vtol-mission-wind8-unplanned`
name: vtol-mission-wind8-unplanned
description: "the still-air VTOL mission in an 8 m/s north wind: top speed into it, the hover in a tailwind"
vehicle: ../vehicles/tt1-vtol.yaml
duration_s: 190
initial_state: {z: -0.1}        # on the gear (its points are 10 cm below the CoM)
control:
  controller: ../controllers/lqr-corridor.yaml
  evaluate_with: [lqr-corridor]   # px4-style ends in a ground impact here (docs/CONTROL.md), which makes evaluate exit 1
  reference:
    type: mission
    start_m: [0, 0, -0.1]
    legs:
      - {type: takeoff, altitude_m: 20}
      - {type: hover, duration_s: 3}
      - {type: transition, airspeed_m_s: 16, heading_deg: 0}
      - {type: cruise, waypoints_m: [[400, 0], [400, 300]], bank_max_deg: 15}
      - {type: back-transition, to_m: [0, 300], bank_max_deg: 15, decel_m_s2: 0.8}
      - {type: land, altitude_m: 0.08}  # 2 cm below the CoM's height on the gear (0.1 m): it touches down, slowly, and sits
wind:
  constant_m_s: [-8, 0, 0]
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
