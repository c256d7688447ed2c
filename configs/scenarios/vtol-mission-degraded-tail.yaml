# The VTOL mission of vtol-mission.yaml in calm air with a degraded back rotor: its thrust law at 60 %
# of the vehicle's (a damaged propeller; the controllers keep the model as built). It hovers and
# climbs, but the forward transition's pitch demands on the tail are more than it can give:
# px4-style's quad-chute aborts to hover and lands where it aborted (docs/CONTROL.md); lqr-corridor,
# which tilts the rotors as the trims say and, with the back rotor at its top, lets the hover's nose
# rise (its pitch relief, docs/control-lqr.md), flies the mission.
# `tiltrotor simulate configs/scenarios/vtol-mission-degraded-tail.yaml -o results/vtol-mission-degraded-tail`
name: vtol-mission-degraded-tail
description: "the VTOL mission with the back rotor at 60 % thrust: px4-style aborts to hover and lands"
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
faults: {rotor_thrust_scale: [1, 1, 0.6]}   # left, right, back
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
