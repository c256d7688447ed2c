// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/evaluation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "tiltrotor/control/mission_metrics.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/mat.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/provenance.hpp"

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

/// The numeric columns of EvaluationColumns() (after controller and scenario, before status), one
/// line each: stable as 1/0, then the metrics, then the mission's (NaN without one).
struct NumberColumn {
  std::string_view name;
  std::function<double(const EvaluationRow&)> value;
};

const std::vector<NumberColumn>& NumberColumns() {
  static const std::vector<NumberColumn> columns = [] {
    std::vector<NumberColumn> c{{"stable", [](const EvaluationRow& r) { return r.metrics.stable ? 1.0 : 0.0; }}};
    // The flight metrics (FlightMetricFields), in this table's order: the headline ones first.
    for (const char* name : {"settle_time_s", "rms_position_error_m", "max_position_error_m", "max_attitude_deg",
                             "saturation_fraction", "overshoot_m", "final_position_error_m", "rms_yaw_error_deg",
                             "control_effort", "command_variation_per_s", "energy_J"}) {
      const FlightMetricField* f = FindFlightMetric(name);
      if (!f) throw std::logic_error(fmt::format("evaluation: no flight metric '{}'", name));
      c.push_back({f->name, [member = f->member](const EvaluationRow& r) { return r.metrics.*member; }});
    }
    // The mission's (MissionSummaryFields; NaN without a mission reference).
    for (const MissionSummaryField& f : MissionSummaryFields())
      c.push_back({f.name, [value = f.value](const EvaluationRow& r) {
                     return r.mission ? value(*r.mission) : std::numeric_limits<double>::quiet_NaN();
                   }});
    return c;
  }();
  return columns;
}

}  // namespace

std::vector<std::string> EvaluationColumns() {
  std::vector<std::string> names{"controller", "scenario"};
  for (const NumberColumn& c : NumberColumns()) names.emplace_back(c.name);
  names.emplace_back("status");
  names.emplace_back("reason");
  return names;
}

void WriteEvaluation(const std::filesystem::path& dir, const std::vector<EvaluationRow>& rows) {
  CreateOutputDirectory(dir);
  const std::vector<std::string> columns = EvaluationColumns();  // controller, scenario, the numbers, status, reason
  const std::vector<NumberColumn>& number_columns = NumberColumns();
  const std::size_t kNumbers = number_columns.size();
  WriteFileAtomic(dir / "evaluation.csv", [&](std::ostream& os) {
    os << fmt::format("{}\n", fmt::join(columns, ","));
    for (const EvaluationRow& r : rows) {
      os << fmt::format("{},{},{}", r.controller, r.scenario, r.metrics.stable ? "true" : "false");
      for (std::size_t i = 1; i < kNumbers; ++i) os << ',' << Num(number_columns[i].value(r));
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
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < kNumbers; ++j)
      numbers(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = number_columns[j].value(rows[i]);
  for (std::size_t j = 0; j < kNumbers; ++j)
    vars.push_back({columns[2 + j], Eigen::MatrixXd(numbers.col(static_cast<Eigen::Index>(j)))});
  text(columns[2 + kNumbers], [](const EvaluationRow& r) { return r.status; });
  text(columns[3 + kNumbers], Reason);
  vars.push_back({"columns", columns});
  const nlohmann::json provenance = ProvenanceJson();
  vars.push_back({"provenance", provenance.dump()});  // JSON text: jsondecode(provenance) in MATLAB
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
    os << ProvenanceMarkdown(provenance);
  });
}

}  // namespace tiltrotor
