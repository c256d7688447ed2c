# SPDX-License-Identifier: GPL-3.0-or-later
# How strong a turbulence lqr-corridor flies the VTOL mission in: vtol-mission-headwind6-turbulence
# (6 m/s from the north, MIL-F-8785C low-altitude turbulence at 20 m) with its turbulence's RMS
# intensities scaled (sigma ∝ W20, the mean wind at 20 ft; the scale lengths are the altitude's): x 1,
# the scenario's "moderate" (W20 = 15.4 m/s, the turbulence of a 19 m/s wind at 20 m); x 0.5,
# "light" (7.7 m/s); x 0.3136, that of the scenario's own 6 m/s wind (W20 = 4.83 m/s by the
# standard's mean-wind profile, docs/model.md). Each without and with lqr-corridor's gust margin
# (gust_margin_m_s 0.5: the trims' alpha a further atan(0.5 m/s / V) below the stall), 10 runs at
# each, each with its own turbulence seed. The pass criteria are issue 15's acceptance.
# docs/CONTROL.md ("What is not built yet") has the result.
# `tiltrotor sweep configs/campaigns/vtol-mission-turbulence-intensity.yaml -o results/turbulence-intensity`
name: vtol-mission-turbulence-intensity
description: the turbulent VTOL mission at the turbulence of its own 6 m/s wind, light and moderate, without and with a gust margin, 10 seeds each
base: ../scenarios/vtol-mission-headwind6-turbulence.yaml
runs: 60
seed: 1
parameters:
  wind.turbulence.sigma_scale: {dist: grid, values: [0.3136, 0.5, 1]}
  control.controller.options.gust_margin_m_s: {dist: grid, values: [0, 0.5]}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: back_transition_loss_m
