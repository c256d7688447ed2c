// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/evaluation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/mat.hpp"
#include "tiltrotor/io/output.hpp"

namespace tiltrotor {
namespace {

/// Shortest round-trip text of a metric; NaN as `nan`.
std::string Num(double v) { return std::isnan(v) ? "nan" : fmt::format("{}", v); }

/// CSV field quoting (RFC 4180) for the free-text columns.
std::string Quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

std::string Reason(const EvaluationRow& r) { return r.status == "error" ? r.error : r.metrics.unstable_reason; }

/// The numeric columns of EvaluationColumns() (after controller and scenario, before status): stable
/// as 1/0, then the metrics.
constexpr std::size_t kNumbers = 12;
std::array<double, kNumbers> Numbers(const EvaluationRow& r) {
  const FlightMetrics& m = r.metrics;
  return {m.stable ? 1.0 : 0.0,    m.settle_time_s,          m.rms_position_error_m, m.max_position_error_m,
          m.max_attitude_deg,      m.saturation_fraction,    m.overshoot_m,          m.final_position_error_m,
          m.rms_yaw_error_deg,     m.control_effort,         m.command_variation_per_s, m.energy_J};
}

}  // namespace

EvaluationRow EvaluateScenario(const Scenario& scenario, const ControllerConfig& controller, ScenarioResult* result) {
  EvaluationRow row{controller.name, scenario.name, "error", {}, {}};
  if (!scenario.control) {
    row.error = "the scenario is open loop (no 'control:' section)";
    return row;
  }
  try {
    Scenario s = scenario;
    s.control->controller = controller;
    CheckController(controller, ControllerModel(s.control->model ? *s.control->model : s.vehicle, s.control->mismatch),
                    s.environment);
    ScenarioResult r = RunScenario(s);
    row.status = ToString(r.simulation.status);
    row.metrics = r.closed_loop->metrics;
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
    for (double* x : {&m.settle_time_s, &m.overshoot_m, &m.rms_position_error_m, &m.max_position_error_m,
                      &m.final_position_error_m, &m.rms_yaw_error_deg, &m.max_attitude_deg, &m.saturation_fraction,
                      &m.max_saturation, &m.control_effort, &m.command_variation_per_s, &m.energy_J})
      *x = nan;
  }
  return row;
}

std::vector<std::string> EvaluationColumns() {
  return {"controller",           "scenario",          "stable",
          "settle_time_s",        "rms_position_error_m", "max_position_error_m",
          "max_attitude_deg",     "saturation_fraction",  "overshoot_m",
          "final_position_error_m", "rms_yaw_error_deg", "control_effort",
          "command_variation_per_s", "energy_J",         "status",
          "reason"};
}

void WriteEvaluation(const std::filesystem::path& dir, const std::vector<EvaluationRow>& rows) {
  CreateOutputDirectory(dir);
  const std::vector<std::string> columns = EvaluationColumns();  // controller, scenario, the numbers, status, reason
  if (columns.size() != kNumbers + 4) throw std::logic_error("WriteEvaluation: the columns and Numbers() disagree");
  WriteFileAtomic(dir / "evaluation.csv", [&](std::ostream& os) {
    os << fmt::format("{}\n", fmt::join(columns, ","));
    for (const EvaluationRow& r : rows) {
      const std::array<double, kNumbers> n = Numbers(r);
      os << fmt::format("{},{},{}", r.controller, r.scenario, r.metrics.stable ? "true" : "false");
      for (std::size_t i = 1; i < kNumbers; ++i) os << ',' << Num(n[i]);
      os << fmt::format(",{},{}\n", r.status, Quoted(Reason(r)));
    }
  });
  // evaluation.mat: the same table, one n×1 variable per CSV column (text columns as n×1 cells,
  // `stable` as 1/0, never-settled as NaN), and `columns`, the names in CSV order (docs/matlab.md).
  std::vector<MatField> vars;
  auto text = [&](const std::string& name, auto field) {
    MatCellColumn c;
    for (const EvaluationRow& r : rows) c.cells.push_back(field(r));
    vars.push_back({name, std::move(c)});
  };
  text(columns[0], [](const EvaluationRow& r) { return r.controller; });
  text(columns[1], [](const EvaluationRow& r) { return r.scenario; });
  Eigen::MatrixXd numbers(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(kNumbers));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::array<double, kNumbers> n = Numbers(rows[i]);
    numbers.row(static_cast<Eigen::Index>(i)) = Eigen::Map<const Eigen::RowVectorXd>(n.data(), kNumbers);
  }
  for (std::size_t j = 0; j < kNumbers; ++j)
    vars.push_back({columns[2 + j], Eigen::MatrixXd(numbers.col(static_cast<Eigen::Index>(j)))});
  text(columns[2 + kNumbers], [](const EvaluationRow& r) { return r.status; });
  text(columns[3 + kNumbers], Reason);
  vars.push_back({"columns", columns});
  WriteMatFile(dir / "evaluation.mat", vars);
  WriteFileAtomic(dir / "evaluation.md", [&](std::ostream& os) {
    os << "# Controller evaluation\n\nOne row per (controller, scenario); the stability criterion is at the end.\n\n";
    const auto errors = std::count_if(rows.begin(), rows.end(), [](const EvaluationRow& r) { return r.status == "error"; });
    if (errors > 0)
      os << fmt::format("**{} of {} rows are errors**: the run could not be built or failed (status `error`, every "
                        "metric NaN; the reasons are below).\n\n",
                        errors, rows.size());
    os << "| controller | scenario | stable | settle [s] | RMS pos. err. [m] | max pos. err. [m] | max attitude [deg] "
          "| saturation | status |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const EvaluationRow& r : rows) {
      const FlightMetrics& m = r.metrics;
      if (r.status == "error") {
        os << fmt::format("| {} | {} | **no** | – | – | – | – | – | error |\n", r.controller, r.scenario);
        continue;
      }
      os << fmt::format("| {} | {} | {} | {} | {:.3f} | {:.3f} | {:.1f} | {:.1f} % | {} |\n", r.controller, r.scenario,
                        m.stable ? "yes" : "**no**", std::isnan(m.settle_time_s) ? "never" : fmt::format("{:.2f}", m.settle_time_s),
                        m.rms_position_error_m, m.max_position_error_m, m.max_attitude_deg,
                        100 * m.saturation_fraction, r.status);
    }
    bool header = false;
    for (const EvaluationRow& r : rows) {
      if (r.metrics.stable) continue;
      if (!header) os << "\n## Why the failures failed\n\n";
      header = true;
      os << fmt::format("- **{} / {}**: {}\n", r.controller, r.scenario, Reason(r));
    }
    for (const EvaluationRow& r : rows)
      if (r.status != "error") {
        os << fmt::format("\nStability criterion (per scenario thresholds; e.g. {}): {}.\n", r.scenario,
                          r.metrics.stable_criterion);
        break;
      }
  });
}

}  // namespace tiltrotor
