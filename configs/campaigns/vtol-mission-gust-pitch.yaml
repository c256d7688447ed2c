# The turbulent VTOL mission (vtol-mission-headwind6-turbulence: a 6 m/s north wind with moderate
# Dryden turbulence) over the same 20 turbulences without and with lqr-corridor's gust pitch
# (gust_pitch_max_deg 0 and 10: the nose follows the vertical gust its observer reads from the
# vertical acceleration the model does not predict; docs/control-lqr.md "The gust pitch"), issue
# 15's acceptance as the pass criteria. `wind.turbulence.seed` as a grid gives both settings the same
# turbulences (common random numbers): run i and run i + 20 differ only in the option. Seed 11 is the
# shipped scenario's (runs 10 and 30). 40 runs, ≈ 20 s of CPU.
# `tiltrotor sweep configs/campaigns/vtol-mission-gust-pitch.yaml -o results/gust-pitch`
name: vtol-mission-gust-pitch
description: the turbulent VTOL mission over 20 turbulences, lqr-corridor without and with its gust pitch
base: ../scenarios/vtol-mission-headwind6-turbulence.yaml
runs: 40
seed: 1
parameters:
  control.controller.options.gust_pitch_max_deg: {dist: grid, values: [0, 10]}
  wind.turbulence.seed: {dist: grid, low: 1, high: 20, count: 20}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          cruise_energy_per_km_J, max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: back_transition_loss_m
