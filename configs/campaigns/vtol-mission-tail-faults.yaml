# SPDX-License-Identifier: GPL-3.0-or-later
# How weak may the back rotor be? lqr-corridor (docs/control-lqr.md) flies the calm VTOL mission of
# configs/scenarios/vtol-mission.yaml with the back rotor's thrust law from 50 % to 100 % of the
# vehicle's (the controller's model keeps it as built), without and with its pitch relief
# (back_rotor_top_max_pitch_error_deg 0: none; 10: the shipped controller's), issue 15's acceptance
# as the pass criteria. Below 65.9 % the back rotor cannot carry its share of a level hover (3.27 N
# of its 4.96 N at full speed): the hover then needs the nose up, the back rotor at its top speed.
# Findings: docs/CONTROL.md "A weaker back rotor".
# `tiltrotor sweep configs/campaigns/vtol-mission-tail-faults.yaml -o results/vtol-mission-tail-faults`
name: vtol-mission-tail-faults
description: the calm VTOL mission with the back rotor at 50-100 % thrust, lqr-corridor without and with its pitch relief
base: ../scenarios/vtol-mission.yaml
runs: 14
seed: 1
parameters:
  control.controller.options.back_rotor_top_max_pitch_error_deg: {dist: grid, values: [0, 10]}
  vehicle.rotors.back.kT_scale: {dist: grid, values: [0.5, 0.55, 0.6, 0.65, 0.7, 0.8, 1.0]}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: back_transition_loss_m
