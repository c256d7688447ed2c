# The thesis's "simulation results without control" (Pessoa 2017, Appendix 2), redone on the
# corrected model. The thesis hovers with the tilt frozen at delta = 0 ([104]) and rotor speeds that
# balance weight and pitch only: with the MODEL_SPEC section 2 example vehicle that is
#   T_b = m g a/(a + c) = 3.92266 N  -> omega_b = sqrt(T_b/k_T,b) = 626.3114241334 rad/s
#   T_l = T_r = m g c/(2(a + c)) = 7.84532 N -> omega_l = omega_r = 723.2021386399 rad/s
# (a = 0.10 m front station, c = 0.40 m tail arm). tests/unit/io/test_scenarios.cpp checks these
# numbers against SolveHoverTrim with the reaction torque switched off. With the rotor reaction
# torque modelled, this "hover" is not an equilibrium: the uncancelled tail torque spins the
# airframe up in yaw at about 1.05 rad/s^2, and the gyroscopic coupling of the spinning rotors then
# tips it over. See docs/thesis-open-loop.md.
name: thesis-open-loop
description: "Thesis Appendix 2 open-loop run - the delta = 0 hover of the example vehicle, no controller"
vehicle: ../vehicles/spec-example.yaml
duration_s: 6
initial_state: {z: -50}
inputs:
  rate_hz: 100
  omega_l: 723.2021386399057
  omega_r: 723.2021386399057
  omega_b: 626.3114241333939
  delta_l: 0
  delta_r: 0
actuators: {ideal: true}          # the thesis has no actuator dynamics
integrator: {type: dopri5, rtol: 1.0e-10, atol: 1.0e-10}
output: {rate_hz: 100}
termination: {ground_altitude_m: 0}
