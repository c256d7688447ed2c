// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Flight metrics of a closed-loop run (docs/CONTROL.md "Metrics"), computed from the logged
/// samples and the reference at the same times. Errors are taken at the logged samples (the output
/// rate); angles are reported in degrees at this boundary (names say so).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/reference.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {

/// Thresholds of the metrics (scenario files: `control.metrics`).
struct MetricOptions {
  double settle_position = 0.1;        ///< settled: position error ≤ this [m] ...
  double settle_yaw = 0.0872664626;    ///< ... and heading error ≤ this (5°) [rad], from then on
  double stable_position = 1.0;        ///< stable: position error ≤ this over the final window [m]
  double stable_rate = 1.0;            ///< ... and |w_NB_B| ≤ this over the final window [rad/s]
  double stable_attitude = 1.3962634;  ///< ... and |φ|, |θ| ≤ this throughout (80°) [rad]
  double final_window = 1.0;           ///< the final window [s]
  /// Throws ParameterError naming the field if a threshold is not positive.
  void Validate() const;
};

struct FlightMetrics {
  bool stable = false;
  std::string stable_criterion;    ///< the criterion, in words with the thresholds
  std::string unstable_reason;     ///< empty if stable: the first criterion that failed, with numbers
  double settle_time_s = 0;        ///< NaN if the run never settles
  double overshoot_m = 0;          ///< largest position error after the error first fell below the band, along the initial error direction
  double rms_position_error_m = 0;
  double max_position_error_m = 0;
  double final_position_error_m = 0;
  double rms_yaw_error_deg = 0;
  double max_attitude_deg = 0;     ///< max(|φ|, |θ|) over the run
  double saturation_fraction = 0;  ///< fraction of control updates in which the command was cut
  double max_saturation = 0;       ///< largest fraction of a command that was cut
  double control_effort = 0;       ///< RMS of the command's deviation from the first command, normalised by the actuator ranges
  double command_variation_per_s = 0;  ///< total variation of the normalised commands per second (chattering)
  double energy_J = 0;             ///< rotor shaft energy ∫ Σ Q_i ω_i dt (the rotor model at the actual speeds)
};

/// One number of FlightMetrics: its name in every output (summary.json, evaluation.csv and .mat,
/// campaign metrics and pass rules), the member, and what it means with its unit. The one place a
/// metric is described: the writers and the campaigns read this table.
struct FlightMetricField {
  std::string_view name;
  double FlightMetrics::*member;
  std::string_view description;
};
/// Every numeric member of FlightMetrics, in the campaigns' order (`stable`, a bool, is apart).
std::span<const FlightMetricField> FlightMetricFields();
/// The row of `name`, or null.
const FlightMetricField* FindFlightMetric(std::string_view name);

/// The rotor shaft power Σ Q_i ω_i [W] at a logged sample: the rotor model at the actual speeds, at
/// the rotors' inflow and air density.
double ShaftPower(const Model<double>& plant, const Sample& sample);

/// Compute the metrics of a run of `plant`. `reference[i]` is the reference at `result.samples[i].t`.
FlightMetrics ComputeMetrics(const SimulationResult& result, const std::vector<ReferenceSample>& reference,
                             const ControllerStats& stats, const Model<double>& plant, const MetricOptions& options);

}  // namespace tiltrotor
