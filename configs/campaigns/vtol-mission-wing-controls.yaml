# The calm VTOL mission (vtol-mission) with the plant's elevons and drag off the design's:
# vehicle.wing.C_m_eta_per_rad (-0.075, -0.15, -0.30 as built, -0.60: a quarter to twice the elevons'
# pitch authority) x vehicle.wing.C_D_p (0.02, 0.03 as built, 0.06, 0.10: the airframe's parasite
# drag), numbers a builder estimates (vtolsim's Zagi block; a foam wing with a fuselage).
# lqr-corridor keeps the built wing as its model. Issue 15's acceptance as the pass criteria, and
# the cruise's energy per km beside it. 16 runs, ≈ 5 s of CPU.
# `tiltrotor sweep configs/campaigns/vtol-mission-wing-controls.yaml -o results/wing-controls`
name: vtol-mission-wing-controls
description: the calm VTOL mission with the plant's elevon pitch effectiveness and parasite drag off the design's
base: ../scenarios/vtol-mission.yaml
runs: 16
seed: 1
parameters:
  vehicle.wing.C_m_eta_per_rad: {dist: grid, values: [-0.075, -0.15, -0.3, -0.6]}
  vehicle.wing.C_D_p: {dist: grid, values: [0.02, 0.03, 0.06, 0.1]}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          max_attitude_deg, cruise_energy_per_km_J]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: back_transition_loss_m
