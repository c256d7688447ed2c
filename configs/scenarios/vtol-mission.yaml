# The VTOL mission on tt1-vtol (issue 15): take off from the gear to 20 m, hover, transition to
# 16 m/s (the airplane trim's speed, VTOL_SPEC §7), cruise level 400 m north and 300 m east with
# 15°-bank turns, back-transition to stop over a point, land on the gear there. Calm air.
# Flown by the project's mission controller, lqr-corridor (docs/control-lqr.md): one law from hover
# to cruise, scheduled on the measured airspeed along the conversion corridor's min-power trims.
# The other vtol-mission-* scenarios fly the same mission in wind.
# `tiltrotor simulate configs/scenarios/vtol-mission.yaml -o results/vtol-mission`
name: vtol-mission
description: "take-off, transition, cruise with turns, back-transition and landing on tt1-vtol, calm air"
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
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
