// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor evaluate`'s runs (study/evaluation.hpp): one closed-loop scenario with another controller.
#include "tiltrotor/study/evaluation.hpp"

#include <exception>
#include <limits>
#include <utility>

namespace tiltrotor {

EvaluationRow EvaluateScenario(const Scenario& scenario, const ControllerConfig& controller, ScenarioResult* result) {
  EvaluationRow row{controller.name, scenario.name, "error", {}, {}, {}};
  if (!scenario.control) {
    row.error = "the scenario is open loop (no 'control:' section)";
    return row;
  }
  try {
    Scenario s = scenario;
    s.control->controller = controller;
    ScenarioResult r = RunScenario(s);  // a design the controller refuses: ConfigError at its option
    row.status = ToString(r.simulation.status);
    row.metrics = r.closed_loop->metrics;
    row.mission = r.closed_loop->mission;
    if (result) *result = std::move(r);
  } catch (const std::exception& e) {
    row.status = "error";
    row.error = e.what();
  }
  if (row.status == "error") {
    // Nothing was measured: every number is NaN (not 0, which would rank as the best run).
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    FlightMetrics& m = row.metrics;
    m.stable = false;
    m.unstable_reason = row.error;
    for (const FlightMetricField& f : FlightMetricFields()) m.*(f.member) = nan;
  }
  return row;
}

}  // namespace tiltrotor
