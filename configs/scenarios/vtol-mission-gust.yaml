# The VTOL mission of vtol-mission.yaml, calm but for a (1 − cos) gust in the forward transition
# (which runs from t = 19 s to 39 s): 5 m/s from behind and 2 m/s down at its peak, over 4 s from
# t = 27 s, at 8 m/s ground speed, where the wing starts to carry the weight.
# `tiltrotor simulate configs/scenarios/vtol-mission-gust.yaml -o results/vtol-mission-gust`
name: vtol-mission-gust
description: "the VTOL mission with a 5 m/s tailwind gust and a 2 m/s downdraft in the forward transition"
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
  gusts:
    - {t_start_s: 27, duration_s: 4, amplitude_m_s: [5, 0, 2]}
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
