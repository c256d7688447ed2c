# The VTOL mission of vtol-mission.yaml in a steady 8 m/s wind from the north, planned for that wind
# (docs/references.md "mission"): the legs' 16 m/s are airspeeds along the track (10 m/s over the
# ground into the wind, 24 m/s downwind), the turns' radius that of the fastest ground speed, and the
# back-transition approaches the stop point heading north, into the wind, so that it hovers and lands
# facing it. Planned for still air (vtol-mission.yaml's plan in this wind), the back-transition ends
# downwind and the hover in an 8 m/s tailwind is beyond the yaw authority: it lands 134 m off the point.
# `tiltrotor simulate configs/scenarios/vtol-mission-planned-wind8.yaml -o results/vtol-mission-planned-wind8`
name: vtol-mission-planned-wind8
description: "the VTOL mission in an 8 m/s north wind, planned for it: airspeeds along the track, landing into the wind"
vehicle: ../vehicles/tt1-vtol.yaml
duration_s: 270
initial_state: {z: -0.1}        # on the gear (its points are 10 cm below the CoM)
control:
  controller: ../controllers/lqr-corridor.yaml
  evaluate_with: [lqr-corridor]   # px4-style crashes in its back-transition here (docs/CONTROL.md)
  reference:
    type: mission
    start_m: [0, 0, -0.1]
    planned_wind_m_s: [-8, 0]   # where the air goes: from the north
    legs:
      - {type: takeoff, altitude_m: 20}
      - {type: hover, duration_s: 3}
      - {type: transition, airspeed_m_s: 16, heading_deg: 0}
      - {type: cruise, waypoints_m: [[400, 0], [400, 300]], bank_max_deg: 15}
      - {type: back-transition, to_m: [0, 300], heading_deg: 0, bank_max_deg: 15, decel_m_s2: 0.8}
      - {type: land, altitude_m: 0.08}  # 2 cm below the CoM's height on the gear (0.1 m): it touches down, slowly, and sits
wind:
  constant_m_s: [-8, 0, 0]
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
