# SPDX-License-Identifier: GPL-3.0-or-later
# Planning the VTOL mission before flying it: how hard may the transition accelerate and the
# back-transition decelerate? lqr-corridor (docs/control-lqr.md) flies the calm mission of
# configs/scenarios/vtol-mission.yaml over a grid of its transition's acceleration limit and its
# back-transition's deceleration, with issue 15's acceptance as the pass criteria. Any numeric key of
# a mission leg is a parameter path: control.reference.legs[N].KEY, N the leg's index from 0, KEY
# in the mission file's unit (docs/sweep.md). Findings: docs/CONTROL.md "Planning the mission".
# `tiltrotor sweep configs/campaigns/vtol-mission-plan.yaml -o results/vtol-mission-plan`
name: vtol-mission-plan
description: the calm VTOL mission's transition acceleration x back-transition deceleration, flown by lqr-corridor
base: ../scenarios/vtol-mission.yaml
runs: 15
seed: 1
parameters:
  duration_s: 200                   # the slowest plan lands at 171 s, after the base scenario's 165 s
  control.reference.legs[2].accel_m_s2: {dist: grid, values: [0.8, 1.5, 2.5]}   # the transition (1.5: the default)
  control.reference.legs[4].decel_m_s2: {dist: grid, values: [0.6, 0.8, 1.2, 1.6, 2.0]}   # the back-transition (0.8: the mission's)
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: back_transition_loss_m
