# The default scenario: TT-1 (configs/vehicles/tt1.yaml) open loop, with real actuators.
# It starts in the exact hover trim 30 m up (MODEL_SPEC section 5: differential tilt cancels the
# tail's reaction torque), holds it for 1 s, then tilts both front rotors forward by 4 degrees for
# 1.5 s (the tilt-rotor's way to accelerate without pitching) and adds a 3-degree differential
# tilt pulse (yaw). With no controller the vehicle drifts away from the trim: the run shows what a
# controller has to fight (issue: flight control).
name: tt1-open-loop
description: TT-1 open loop from hover trim - forward tilt pulse and a yaw pulse, no controller
vehicle: ../vehicles/tt1.yaml
duration_s: 6
initial_state: {z: -30}
inputs:
  rate_hz: 500
  omega_l: {type: trim}
  omega_r: {type: trim}
  omega_b: {type: trim}
  delta_l_deg:
    - {type: trim}
    - {type: table, t_s: [1.0, 1.2, 2.3, 2.5], value: [0, 4, 4, 0]}
    - {type: table, t_s: [3.0, 3.2, 3.6, 3.8], value: [0, 3, 3, 0]}
  delta_r_deg:
    - {type: trim}
    - {type: table, t_s: [1.0, 1.2, 2.3, 2.5], value: [0, 4, 4, 0]}
    - {type: table, t_s: [3.0, 3.2, 3.6, 3.8], value: [0, -3, -3, 0]}
actuators: {ideal: false}
integrator: {type: rk4, dt_s: 0.001}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
