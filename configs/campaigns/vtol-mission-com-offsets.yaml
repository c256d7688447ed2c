# How far off the design's centre of mass lqr-corridor still flies the VTOL mission: the plant's CoM
# moved along x_B by -5 ... +5 cm (vehicle.com_offset_m.x: the rotors, the wing's aerodynamic centre
# and the centre of pressure move by -value; the controller keeps the nominal vehicle as its model),
# in calm air (vtol-mission) and in a 6 m/s wind from the north (the transition's headwind). On
# tt1-vtol the wing's neutral point is -C_malpha / C_Lalpha c = 1.6 cm behind the CoM, so from 1.6 cm
# aft the airframe is statically unstable on the wing, which the design does not know. Issue 15's
# acceptance as the pass criteria. 22 runs, ≈ 7 s of CPU.
# `tiltrotor sweep configs/campaigns/vtol-mission-com-offsets.yaml -o results/com-offsets`
name: vtol-mission-com-offsets
description: the calm VTOL mission and the same in a 6 m/s headwind with the plant's CoM 5 cm aft to 5 cm ahead of the design's
base: ../scenarios/vtol-mission.yaml
runs: 22
seed: 1
parameters:
  vehicle.com_offset_m.x: {dist: grid, values: [-0.05, -0.04, -0.03, -0.02, -0.01, 0, 0.01, 0.02, 0.03, 0.04, 0.05]}
  wind.constant_m_s.x: {dist: grid, values: [0, -6]}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s,
          max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
worst_by: transition_loss_m
