# SPDX-License-Identifier: GPL-3.0-or-later
# An open-loop campaign (no controller needed): how far does TT-1 drift from its hover trim within
# the tt1-open-loop scenario's 6 s when mass, thrust coefficients, CoM and wind are off?
# The trim inputs stay those of the nominal vehicle (the base scenario's, not each run's perturbed one).
name: tt1-open-loop-sweep
description: TT-1 open-loop drift under mass, k_T, CoM and wind errors
base: ../scenarios/tt1-open-loop.yaml
runs: 100
seed: 2026
parameters:
  vehicle.mass_scale: {dist: normal, mean: 1.0, sigma: 0.03, low: 0.9, high: 1.1}
  vehicle.kT_scale: {dist: uniform, low: 0.97, high: 1.03}
  vehicle.com_offset_m.x: {dist: uniform, low: -0.005, high: 0.005}
  wind.constant_m_s.x: {dist: normal, mean: 0, sigma: 1}
  wind.constant_m_s.y: {dist: choice, values: [-1, 0, 1]}
metrics: [t_final_s, final_distance_m]
pass:
  final_distance_m: {max: 40}
worst_by: final_distance_m
