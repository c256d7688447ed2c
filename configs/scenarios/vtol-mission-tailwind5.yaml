# The VTOL mission of vtol-mission.yaml in a steady 5 m/s wind from the south: a tailwind in the
# forward transition (the airspeed is 5 m/s below the ground speed, 11 m/s at its end), a headwind
# in the back-transition.
# `tiltrotor simulate configs/scenarios/vtol-mission-tailwind5.yaml -o results/vtol-mission-tailwind5`
name: vtol-mission-tailwind5
description: "the VTOL mission with a 5 m/s tailwind in the forward transition (wind from the south)"
vehicle: ../vehicles/tt1-vtol.yaml
duration_s: 165
initial_state: {z: -0.1}        # on the gear (its points are 10 cm below the CoM)
control:
  controller: ../controllers/lqr-corridor.yaml
  evaluate_with: [lqr-corridor, px4-style]   # a wing-borne mission: the hover designs do not fly it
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
  constant_m_s: [5, 0, 0]
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
