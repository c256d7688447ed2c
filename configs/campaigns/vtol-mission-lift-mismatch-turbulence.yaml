# The turbulent VTOL mission (vtol-mission-headwind6-turbulence) flown by lqr-corridor designed on a
# wing whose attached-flow lift law is the plant's x 0.8, 1.0 and 1.2
# (control.model_mismatch.lift_coefficient_scale), without and with the gust pitch, over the same 10
# turbulences (seeds 1-10: wind.turbulence.seed as a grid). The gust pitch's observer reads the
# vertical acceleration the controller's model does not predict: with a wrong wing, part of that is
# the model's own error. Issue 15's acceptance as the pass criteria. 60 runs, ≈ 25 s of CPU.
# `tiltrotor sweep configs/campaigns/vtol-mission-lift-mismatch-turbulence.yaml -o results/lift-mismatch-turbulence`
name: vtol-mission-lift-mismatch-turbulence
description: the turbulent VTOL mission with lqr-corridor's wing lift 20 % below and above the plant's, without and with its gust pitch, over 10 turbulences
base: ../scenarios/vtol-mission-headwind6-turbulence.yaml
runs: 60
seed: 1
parameters:
  control.controller.options.gust_pitch_max_deg: {dist: grid, values: [0, 10]}
  control.model_mismatch.lift_coefficient_scale: {dist: grid, values: [0.8, 1.0, 1.2]}
  wind.turbulence.seed: {dist: grid, low: 1, high: 10, count: 10}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          cruise_energy_per_km_J, max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: back_transition_loss_m
