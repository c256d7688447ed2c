# The calm VTOL mission (vtol-mission) flown by lqr-corridor designed on a wrong wing: its model's
# attached-flow lift law (C_L0, C_Lalpha, C_Lq, C_Leta) is the plant's x 0.7 ... 1.3
# (control.model_mismatch.lift_coefficient_scale: its trims, gains, schedule and the gust pitch's
# observer all use the wrong wing), without and with the gust pitch (gust_pitch_max_deg 0 and 10:
# the observer reads the lift it does not predict as a gust), issue 15's acceptance as the pass
# criteria. 14 runs, a few seconds of CPU.
# `tiltrotor sweep configs/campaigns/vtol-mission-lift-mismatch.yaml -o results/lift-mismatch`
name: vtol-mission-lift-mismatch
description: the calm VTOL mission with lqr-corridor's wing lift 30 % below to 30 % above the plant's, without and with its gust pitch
base: ../scenarios/vtol-mission.yaml
runs: 14
seed: 1
parameters:
  control.controller.options.gust_pitch_max_deg: {dist: grid, values: [0, 10]}
  control.model_mismatch.lift_coefficient_scale: {dist: grid, values: [0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3]}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          cruise_energy_per_km_J, max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: back_transition_loss_m
