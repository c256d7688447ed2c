# The calm VTOL mission's ground track flown as a multicopter (issue 15: the energy comparison): tt1-vtol
# with the hover LQR (rotors up, the body tilting; designed at hover, so the wing is a disturbance to
# it), take-off to 20 m, 5 m/s north, 400 m north and 300 m east, stop over the point, land. The
# cruise leg's energy per km (summary.json "mission") against vtol-mission's on the wing: docs/CONTROL.md.
# `tiltrotor simulate configs/scenarios/vtol-multicopter-5ms.yaml -o results/vtol-multicopter-5ms`
name: vtol-multicopter-5ms
description: "the VTOL mission's ground track at 5 m/s as a multicopter (hover LQR), calm air"
vehicle: ../vehicles/tt1-vtol.yaml
duration_s: 250
initial_state: {z: -0.1}        # on the gear (its points are 10 cm below the CoM)
control:
  controller: ../controllers/lqr.yaml
  evaluate_with: [lqr]            # the multicopter comparison for the VTOL mission
  reference:
    type: mission
    start_m: [0, 0, -0.1]
    legs:
      - {type: takeoff, altitude_m: 20}
      - {type: hover, duration_s: 3}
      - {type: transition, airspeed_m_s: 5, heading_deg: 0}   # to 5 m/s, as a multicopter
      - {type: cruise, waypoints_m: [[400, 0], [400, 300]], bank_max_deg: 15}
      - {type: back-transition, to_m: [380, 300], bank_max_deg: 15, decel_m_s2: 0.8}
      - {type: land, altitude_m: 0.08}  # 2 cm below the CoM's height on the gear (0.1 m): it touches down, slowly, and sits
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
