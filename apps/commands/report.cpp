// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor report DIR`: one self-contained HTML file of a run directory (docs/report.md): the
// summary and metrics, interactive time plots and a 3D replay. The page's JavaScript and CSS (three.js,
// uPlot and web/src/, bundled at build time) are compiled into this executable and inlined into the
// file together with the run data (JSON), so the page opens offline, with no other file. The file is
// written atomically. Exit codes as the other commands: 2 bad input, 1 failure.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "common.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/provenance.hpp"
#include "tiltrotor/io/trajectory_columns.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/actuator_layout.hpp"
#include "report_bundle.hpp"

namespace tiltrotor::cli {
#ifdef TILTROTOR_HAVE_REPORT
constexpr bool kHaveReport = true;
#else
constexpr bool kHaveReport = false;
std::string ReportBundleJs() { return {}; }
std::string ReportBundleCss() { return {}; }
#endif
namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string dir, output, vehicle;
  long max_points = 5000;
  bool quiet = false;
};

/// trajectory.csv as columns.
using Table = TrajectoryColumns;

/// The run's trajectory.csv (io's reader), its errors as the report's.
Table ReadTable(const fs::path& path) {
  try {
    return ReadTrajectoryCsv(path);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("report: {}", e.what()));
  }
}

/// The columns the page shows: everything but the attitude quaternion, the wind and the per-component
/// forces (the page plots the moments), which would only make the file larger. A run with a `wing`
/// component keeps the wind: the page computes its air data (airspeed, α, β; VTOL_SPEC §2) from it.
bool Shown(const std::string& name, bool keep_wind) {
  static const std::set<std::string> kDropped{"qw", "qx", "qy", "qz"};
  const auto ends = [&](std::string_view s) { return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0; };
  return !kDropped.count(name) && (keep_wind || name.rfind("wind_", 0) != 0) && !ends("_Fx_B") && !ends("_Fy_B") &&
         !ends("_Fz_B");
}

/// The indices of the columns the page shows (Shown).
std::vector<std::size_t> ShownColumns(const Table& t) {
  const bool winged = std::find(t.names.begin(), t.names.end(), "wing_Mx_B") != t.names.end();
  std::vector<std::size_t> shown;
  for (std::size_t c = 0; c < t.names.size(); ++c)
    if (Shown(t.names[c], winged)) shown.push_back(c);
  return shown;
}

/// The actuators' ranges the plots draw, {"omega_l": [min, max], ...} in SI (rad/s, rad): the vehicle's
/// channels (ActuatorLayout: each rotor's speed, the tilts, the elevons if it has them).
nlohmann::json ActuatorLimitsJson(const VehicleParams& vehicle) {
  nlohmann::json limits = nlohmann::json::object();
  const ActuatorLayout layout(vehicle);  // (a named object: the loop must not outlive the layout it walks)
  for (const ActuatorChannel& c : layout.channels()) limits[c.name] = {c.min, c.max};
  return limits;
}

std::string HtmlEscape(const std::string& in) {
  std::string out;
  for (char ch : in) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

/// Runs before the bundle: collects every error (also those of the bundle itself) for the status block.
constexpr std::string_view kBootstrap = R"js(window.__reportErrors=[];(function(){function add(m){if(window.__reportOnError){window.__reportOnError(m);}else{window.__reportErrors.push(m);}if(document.body){document.body.setAttribute('data-report-status','error');}}
window.addEventListener('error',function(e){add('error: '+(e.message||String(e))+(e.filename?' ('+e.filename.split('/').pop()+':'+e.lineno+':'+e.colno+')':''));});
window.addEventListener('unhandledrejection',function(e){add('unhandled rejection: '+(e.reason&&e.reason.message?e.reason.message:String(e.reason)));});})();)js";

std::string SizeText(std::uintmax_t bytes) {
  if (bytes >= 1000000) return fmt::format("{:.1f} MB", static_cast<double>(bytes) / 1e6);
  return fmt::format("{:.0f} kB", static_cast<double>(bytes) / 1e3);
}

int RunReport(const ReportArgs& a) {
  std::error_code ec;
  if (!fs::is_directory(a.dir, ec))
    throw UsageError(fmt::format("report: '{}' is not a directory (expected a run directory from `tiltrotor simulate -o DIR`)", a.dir));
  const fs::path dir(a.dir);
  if (!fs::is_regular_file(dir / "trajectory.csv", ec))
    throw UsageError(fmt::format("report: '{}' has no trajectory.csv (expected a run directory from `tiltrotor simulate -o DIR`)", a.dir));
  if (!kHaveReport)
    throw std::runtime_error(
      "report: this tiltrotor was built without the report front-end (TILTROTOR_BUILD_REPORT=OFF, or no Node.js/npm "
      "at build time): rebuild with -DTILTROTOR_BUILD_REPORT=ON (docs/report.md)");
  Table table = ReadTable(dir / "trajectory.csv");
  AddPositionErrorColumns(&table);

  nlohmann::json summary = nlohmann::json::object();
  const fs::path summary_path = dir / "summary.json";
  const bool have_summary = fs::is_regular_file(summary_path, ec);
  if (have_summary) {
    std::ifstream in(summary_path);
    try {
      summary = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw UsageError(fmt::format("report: {}: not valid JSON ({})", summary_path.string(), e.what()));
    }
    if (!summary.is_object()) throw UsageError(fmt::format("report: {}: expected a JSON object", summary_path.string()));
  }
  const auto get = [&](const char* key) { return summary.contains(key) ? summary[key] : nlohmann::json(); };

  // The vehicle: --vehicle, else what `simulate` recorded (summary.json's geometry for the 3D model, its
  // provenance configuration for the actuator limits), else the page's default layout and no limits.
  nlohmann::json geometry, limits;
  if (!a.vehicle.empty()) {
    const VehicleParams vehicle = LoadVehicle(a.vehicle);
    geometry = VehicleGeometryJson(vehicle);
    if (vehicle.wing && !geometry.contains("wing")) {  // the wing the 3D model draws (VTOL_SPEC §7)
      const WingParams& w = *vehicle.wing;
      geometry["wing"] = {{"span_m", w.span}, {"area_m2", w.area}, {"chord_m", w.chord()},
                          {"aerodynamic_center_m", {w.r_ac_B.x(), w.r_ac_B.y(), w.r_ac_B.z()}}};
    }
    if (vehicle.elevons && !geometry.contains("elevons"))
      geometry["elevons"] = {{"max_deg", vehicle.elevons->eta_max * kRadToDeg}};
    geometry["source"] = fmt::format("--vehicle {}", a.vehicle);
    limits = {{"source", geometry["source"]}, {"channels", ActuatorLimitsJson(vehicle)}};
  } else {
    if (summary.contains("geometry") && summary["geometry"].is_object()) {
      geometry = summary["geometry"];
      geometry["source"] = "summary.json";
    }
    const nlohmann::json::json_pointer recorded("/provenance/configuration/vehicle");
    if (summary.contains(recorded)) {
      // A run of an older or other schema may not read back: the page then draws no limits, and says so here.
      try {
        limits = {{"source", "summary.json"}, {"channels", ActuatorLimitsJson(VehicleFromJson(summary.at(recorded)))}};
      } catch (const std::exception& e) {
        std::cerr << fmt::format("tiltrotor: warning: report: {}: provenance.configuration.vehicle cannot be read ({}): "
                                 "no actuator limits drawn (give --vehicle V.yaml)\n", summary_path.string(), e.what());
      }
    }
  }

  fs::path normal = fs::absolute(dir).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();  // "results/step/"
  const std::string name = get("scenario").is_string() ? get("scenario").get<std::string>() : normal.filename().string();
  nlohmann::json meta = {{"scenario", name},           {"run_dir", a.dir},
                         {"samples", table.rows},      {"generated_by", "tiltrotor 0.1.0 report"},
                         {"summary_json", have_summary}};
  for (const char* key : {"vehicle", "controller", "integrator", "status", "reason", "t_final", "steps", "wall_time_s",
                          "campaign", "run", "seed"})
    if (summary.contains(key)) meta[key] = summary[key];

  const std::vector<std::size_t> shown = ShownColumns(table);
  std::vector<std::size_t> decimated;  // the shown columns but the time, whose extremes the buckets keep
  std::copy_if(shown.begin(), shown.end(), std::back_inserter(decimated), [&](std::size_t c) { return table.names[c] != "t"; });
  DecimatedRows kept;
  try {
    kept = DecimateKeepingExtremes(table, decimated, static_cast<std::size_t>(a.max_points));
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("report: --max-points {} is too few for this run: {}", a.max_points, e.what()));
  }
  const std::vector<std::size_t>& idx = kept.idx;
  if (kept.buckets) meta["decimation"] = {{"max_points", a.max_points}, {"buckets", kept.buckets}};
  nlohmann::json head = {{"meta", meta},
                         {"metrics", get("metrics")},
                         {"controller_stats", get("controller_stats")},
                         {"mission", get("mission")},
                         {"mode_timeline", get("mode_timeline")},
                         {"final_state", get("final_state")},
                         {"geometry", geometry},
                         {"limits", limits}};
  // The run data, inlined as JSON in a <script> element: '<' only occurs inside JSON strings, where
  // "\u003c" is the same character and cannot end the element ("</script>") early.
  std::string data = head.dump(-1, ' ', true, nlohmann::json::error_handler_t::replace);
  data.pop_back();  // the closing brace: the columns follow
  data += ",\"columns\":" + TrajectoryColumnsJson(table, shown, idx) + "}";
  std::string safe;
  safe.reserve(data.size());
  for (char ch : data) {
    if (ch == '<') safe += "\\u003c";
    else safe += ch;
  }

  const fs::path out = a.output.empty() ? dir / "report.html" : fs::path(a.output);
  if (fs::is_directory(out, ec)) throw UsageError(fmt::format("report: the output '{}' is a directory", out.string()));
  if (!out.parent_path().empty() && !fs::is_directory(out.parent_path(), ec))
    throw UsageError(fmt::format("report: the output's directory '{}' does not exist", out.parent_path().string()));
  WriteFileAtomic(out, [&](std::ostream& os) {
    os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
          "<meta name=\"generator\" content=\"tiltrotor report\">\n"
       << "<title>" << HtmlEscape(name) << " – tiltrotor report</title>\n"
       << "<script>" << kBootstrap << "</script>\n"
       << "<style>\n" << ReportBundleCss() << "\n</style>\n</head>\n"
       << "<body data-report-status=\"loading\">\n"
          "<header class=\"report-head\"></header>\n"
          "<main>\n<section class=\"panel\" id=\"summary\"></section>\n"
          "<div>\n<section class=\"panel\" id=\"replay\"></section>\n"
          "<p class=\"hint\">Plots: hover for values, drag to zoom, wheel to zoom, shift+drag to pan, double-click to "
          "reset, click to set the replay time.</p>\n<div class=\"plots\" id=\"plots\"></div>\n</div>\n</main>\n"
          "<footer id=\"report-status\" data-plots=\"0\" data-webgl=\"pending\" data-replay-time=\"0\" data-errors=\"0\">"
          "Report status: <span id=\"status-text\">loading (needs JavaScript)</span><ul id=\"report-errors\"></ul>"
          "</footer>\n"
       << "<script type=\"application/json\" id=\"run-data\">" << safe << "</script>\n"
       << "<script>\n" << ReportBundleJs() << "\n</script>\n</body>\n</html>\n";
  });
  if (!a.quiet) {
    const std::uintmax_t bytes = fs::file_size(out, ec);
    std::cout << fmt::format("wrote {} ({}; {} of {} samples{})\n", out.string(), ec ? std::string("?") : SizeText(bytes),
                             idx.size(), table.rows,
                             kept.buckets ? fmt::format(", --max-points {}: each column's min and max in {} time bucket{}",
                                                        a.max_points, kept.buckets, kept.buckets == 1 ? "" : "s")
                                          : "");
  }
  return 0;
}

}  // namespace

Command RegisterReport(CLI::App& parent) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* report = parent.add_subcommand(
      "report", "One self-contained HTML file of a run directory: summary, metrics, interactive plots, 3D replay");
  report->add_option("dir", a->dir, "Run directory with trajectory.csv (from `tiltrotor simulate -o DIR`)")->required();
  report->add_option("-o,--output", a->output, "The HTML file to write (default DIR/report.html)");
  report->add_option("--max-points", a->max_points,
                     "Most samples shown (default 5000); a longer run keeps each time bucket's first, last, "
                     "minimum and maximum of every column")
      ->check(CLI::Range(2L, 10000000L));
  report->add_option("--vehicle", a->vehicle,
                     "Vehicle YAML for the 3D model's layout (default: the geometry summary.json records)");
  report->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return {report, [a] { return RunReport(*a); }};
}

}  // namespace tiltrotor::cli
