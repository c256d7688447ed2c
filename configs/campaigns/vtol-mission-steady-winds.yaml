# SPDX-License-Identifier: GPL-3.0-or-later
# The VTOL mission planned for still air (vtol-mission-wind8-unplanned's plan: its speeds are ground
# speeds, the hover and the landing face 198.8°) flown by lqr-corridor in a steady wind from every
# direction: a 5 × 5 grid of the wind's north and east components, −8 to 8 m/s (up to 11.3 m/s from
# the diagonals), calm at the centre. The pass criteria are issue 15's acceptance, as in
# vtol-mission-turbulence-seeds.yaml. docs/CONTROL.md ("In wind, a gust, turbulence and a fault") has
# the result.
# `tiltrotor sweep configs/campaigns/vtol-mission-steady-winds.yaml -o results/steady-winds`
name: vtol-mission-steady-winds
description: the still-air VTOL mission in steady winds from every direction, issue 15's acceptance as the pass criteria
base: ../scenarios/vtol-mission-wind8-unplanned.yaml
runs: 25
seed: 1
parameters:
  wind.constant_m_s.x: {dist: grid, low: -8, high: 8, count: 5}
  wind.constant_m_s.y: {dist: grid, low: -8, high: 8, count: 5}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          cruise_energy_per_km_J, max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: landing_error_m
