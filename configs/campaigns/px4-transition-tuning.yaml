# SPDX-License-Identifier: GPL-3.0-or-later
# Tuning PX4's front transition before flying it: px4-style (PX4's tilt-rotor mode machine,
# docs/control-px4-style.md) on the calm VTOL mission over a grid of two of its parameters, the
# airspeed at which P1 hands over to P2 (VT_ARSP_TRANS) and the time the tilt takes to reach
# VT_TILT_TRANS (VT_F_TRANS_DUR), with issue 15's acceptance as the pass criteria. Any numeric
# option of the base scenario's controller is a parameter path: control.controller.options.KEY
# (docs/sweep.md). The stall speed of tt1-vtol is 10.5 m/s (VTOL_SPEC §7).
# `tiltrotor sweep configs/campaigns/px4-transition-tuning.yaml -o results/px4-transition-tuning`
name: px4-transition-tuning
description: px4-style's VT_ARSP_TRANS x VT_F_TRANS_DUR on the calm VTOL mission, issue 15's acceptance as the pass criteria
base: bases/vtol-mission-px4.yaml
runs: 27
seed: 1
parameters:
  control.controller.options.vt_arsp_trans_m_s: {dist: grid, values: [11, 13, 15]}
  control.controller.options.vt_f_trans_dur_s: {dist: grid, values: [3, 5, 8]}
  control.controller.options.vt_bt_tilt_dur_s: {dist: grid, values: [1, 2, 4]}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: transition_loss_m
