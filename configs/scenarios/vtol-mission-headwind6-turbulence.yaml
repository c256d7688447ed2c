# The VTOL mission of vtol-mission.yaml (take-off to 20 m, transition north to 16 m/s, cruise 400 m
# north and 300 m east, back-transition south-west, landing) in a 6 m/s wind from the north, a
# headwind in the forward transition (22 m/s through the air at its end), a tailwind in the
# back-transition and the landing, with moderate Dryden turbulence (MIL-F-8785C at the cruise
# altitude). The mission's speeds are ground speeds; lqr-corridor schedules its trims on the
# airspeed, the reference's ground speed less the wind it measures.
# `tiltrotor simulate configs/scenarios/vtol-mission-headwind6-turbulence.yaml -o results/vtol-mission-headwind6-turbulence`
name: vtol-mission-headwind6-turbulence
description: "the VTOL mission in a 6 m/s north wind (a headwind in the transition) with moderate Dryden turbulence"
vehicle: ../vehicles/tt1-vtol.yaml
duration_s: 175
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
  constant_m_s: [-6, 0, 0]
  turbulence: {intensity: moderate, altitude_m: 20, seed: 11}
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
