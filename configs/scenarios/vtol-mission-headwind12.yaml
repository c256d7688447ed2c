# The VTOL mission of vtol-mission.yaml, planned for a steady 12 m/s wind from the north: the vehicle
# hovers over the ground at 12 m/s airspeed (the wing already carries part of the weight), reaches the
# corridor's speeds early in the forward transition, cruises 400 m into the wind and back-transitions,
# still into it, to land there, as a pilot plans a strong-wind mission. The mission's speeds are
# ground speeds (docs/references.md): 6 m/s over the ground is 18 m/s through the air (the calm
# mission's 16 m/s would be 28 m/s, beyond the airplane's top speed of 24 m/s, VTOL_SPEC §7).
# `tiltrotor simulate configs/scenarios/vtol-mission-headwind12.yaml -o results/vtol-mission-headwind12`
name: vtol-mission-headwind12
description: "the VTOL mission in a 12 m/s north wind: the transition's airspeed arrives early"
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
      - {type: transition, airspeed_m_s: 6, heading_deg: 0}   # 18 m/s through the air
      - {type: cruise, waypoints_m: [[400, 0]]}
      - {type: back-transition, to_m: [450, 0], decel_m_s2: 0.8}
      - {type: land, altitude_m: 0.08}  # 2 cm below the CoM's height on the gear (0.1 m): it touches down, slowly, and sits
wind:
  constant_m_s: [-12, 0, 0]
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
