# SPDX-License-Identifier: GPL-3.0-or-later
# The turbulent VTOL mission over many turbulence seeds: vtol-mission-headwind6-turbulence (6 m/s
# from the north, moderate Dryden turbulence) flown by lqr-corridor, each run with its own
# turbulence seed (docs/sweep.md, "Seeds and reproducibility") and nothing else changed. The pass
# criteria are issue 15's acceptance: completed (no ground impact), every transition losing at most
# 1.0 m, the forward-flight legs at least 3 deg from the stall, landed within 0.5 m of the point at
# no more than 0.5 m/s. docs/CONTROL.md ("What is not built yet") has the result.
# `tiltrotor sweep configs/campaigns/vtol-mission-turbulence-seeds.yaml -o results/turbulence-seeds`
name: vtol-mission-turbulence-seeds
description: the turbulent VTOL mission over 20 turbulence seeds, issue 15's acceptance as the pass criteria
base: ../scenarios/vtol-mission-headwind6-turbulence.yaml
runs: 20
seed: 1
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          cruise_energy_per_km_J, max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: landing_error_m
