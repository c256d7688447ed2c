name: tail
base: /work/main/configs/scenarios/vtol-mission.yaml
runs: 18
seed: 1
parameters:
  control.controller.options.moment_observer_s: {dist: grid, values: [0, 1.0]}
  vehicle.rotors.back.kT_scale: {dist: grid, values: [0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1.0]}
metrics: [transition_loss_m, back_transition_loss_m, stall_margin_deg, landing_error_m, touchdown_speed_m_s, max_attitude_deg]
pass:
  transition_loss_m: {max: 1.0}
  back_transition_loss_m: {max: 1.0}
  stall_margin_deg: {min: 3}
  landing_error_m: {max: 0.5}
  touchdown_speed_m_s: {max: 0.5}
