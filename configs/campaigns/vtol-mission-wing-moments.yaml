# The calm VTOL mission (vtol-mission) with the plant's wing pitching moment off the design's:
# vehicle.wing.C_m_0 (-0.02, 0.02 as built, 0.06) x vehicle.wing.C_m_alpha_per_rad (-0.5 ... +0.1;
# -0.2 as built, +0.1 statically unstable), the numbers a builder knows least (vtolsim's C_malpha,
# a reflex estimate of C_m0). lqr-corridor keeps the built wing as its model. Issue 15's acceptance
# as the pass criteria. 15 runs, ≈ 5 s of CPU.
# `tiltrotor sweep configs/campaigns/vtol-mission-wing-moments.yaml -o results/wing-moments`
name: vtol-mission-wing-moments
description: the calm VTOL mission with the plant's wing C_m0 and C_malpha off the design's
base: ../scenarios/vtol-mission.yaml
runs: 15
seed: 1
parameters:
  vehicle.wing.C_m_0: {dist: grid, values: [-0.02, 0.02, 0.06]}
  vehicle.wing.C_m_alpha_per_rad: {dist: grid, values: [-0.5, -0.3, -0.2, -0.1, 0.1]}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: back_transition_loss_m
