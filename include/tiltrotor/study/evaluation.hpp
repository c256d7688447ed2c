// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Controller × scenario evaluation (`tiltrotor evaluate`, docs/CONTROL.md): run each closed-loop
/// scenario with each controller in place of the scenario's own. The table's columns and files are
/// io's (tiltrotor/io/evaluation.hpp).
#include <optional>
#include <string>

#include "tiltrotor/control/mission_metrics.hpp"
#include "tiltrotor/control/scenario.hpp"

namespace tiltrotor {

/// One (controller, scenario) result.
struct EvaluationRow {
  std::string controller;
  std::string scenario;
  std::string status;        ///< SimStatus name, or "error" if the controller could not be built or run
  std::string error;         ///< the error message when status is "error"
  FlightMetrics metrics;     ///< meaningful unless status is "error" (then stable = false)
  std::optional<MissionMetrics> mission;  ///< a mission reference's metrics
};

/// Run `scenario` (which must have a `control:` section) with `controller` in place of its own
/// (designed for the scenario's controller model, i.e. with its mismatch). Errors (a controller that
/// cannot be built, a run that throws) become a row with status "error" and the message.
/// `result`, if given, receives the run for writing its outputs.
EvaluationRow EvaluateScenario(const Scenario& scenario, const ControllerConfig& controller,
                               ScenarioResult* result = nullptr);

}  // namespace tiltrotor
