# SPDX-License-Identifier: GPL-3.0-or-later
# Base scenario of px4-transition-tuning.yaml: the calm VTOL mission of configs/scenarios/vtol-mission.yaml
# (take-off to 20 m, transition north to 16 m/s, cruise 400 m north and 300 m east, back-transition,
# landing on the gear) flown by px4-style, PX4's mode machine, with the shipped file's parameters.
name: vtol-mission-px4
description: "the calm VTOL mission flown by px4-style"
vehicle: ../../vehicles/tt1-vtol.yaml
duration_s: 165
initial_state: {z: -0.1}
control:
  controller: ../../controllers/px4-style.yaml
  reference:
    type: mission
    start_m: [0, 0, -0.1]
    legs:
      - {type: takeoff, altitude_m: 20}
      - {type: hover, duration_s: 3}
      - {type: transition, airspeed_m_s: 16, heading_deg: 0}
      - {type: cruise, waypoints_m: [[400, 0], [400, 300]], bank_max_deg: 15}
      - {type: back-transition, to_m: [0, 300], bank_max_deg: 15, decel_m_s2: 0.8}
      - {type: land, altitude_m: 0.08}
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
