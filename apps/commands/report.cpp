// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor report DIR`: one self-contained HTML file of a run directory (docs/report.md): the
// summary and metrics, interactive time plots and a 3D replay. The page's JavaScript and CSS (three.js,
// uPlot and web/src/, bundled at build time) are compiled into this executable and inlined into the
// file together with the run data (JSON), so the page opens offline, with no other file. The file is
// written atomically. Exit codes as the other commands: 2 bad input, 1 failure.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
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
#include "tiltrotor/math/units.hpp"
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
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  std::size_t rows = 0;
};

Table ReadTrajectoryCsv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw UsageError(fmt::format("report: cannot read '{}'", path.string()));
  std::string line;
  if (!std::getline(in, line) || line.find_first_not_of(" \t\r") == std::string::npos)
    throw UsageError(fmt::format("report: {}: empty file (expected a trajectory.csv header)", path.string()));
  Table t;
  auto strip = [](std::string& s) { if (!s.empty() && s.back() == '\r') s.pop_back(); };
  strip(line);
  for (std::size_t a = 0;;) {
    const std::size_t b = line.find(',', a);
    t.names.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  t.cols.resize(t.names.size());
  for (std::size_t lineno = 2; std::getline(in, line); ++lineno) {
    strip(line);
    if (line.empty()) continue;
    std::size_t k = 0;
    for (const char *p = line.data(), *end = line.data() + line.size();; ++k) {
      const char* comma = std::find(p, end, ',');
      double v = 0;
      const auto [ptr, ec] = std::from_chars(p, comma, v);
      if (ec != std::errc() || ptr != comma)
        throw UsageError(fmt::format("report: {}:{}: value {} '{}' is not a number", path.string(), lineno, k + 1,
                                     std::string(p, comma)));
      if (k < t.cols.size()) t.cols[k].push_back(v);
      if (comma == end) break;
      p = comma + 1;
    }
    if (k + 1 != t.names.size())
      throw UsageError(fmt::format("report: {}:{}: {} values but {} column names", path.string(), lineno, k + 1,
                                   t.names.size()));
    ++t.rows;
  }
  if (t.rows == 0) throw UsageError(fmt::format("report: {}: no samples", path.string()));
  std::vector<std::string> missing;
  for (const char* need : {"t", "x", "y", "z", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r", "omega_l", "omega_r",
                           "omega_b", "delta_l", "delta_r"})
    if (std::find(t.names.begin(), t.names.end(), need) == t.names.end()) missing.emplace_back(need);
  if (!missing.empty())
    throw UsageError(fmt::format("report: {}: missing column(s) {} (is this a `tiltrotor simulate` trajectory.csv?)",
                                 path.string(), fmt::join(missing, ", ")));
  return t;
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

/// At most `max_points` sample indices, evenly spread, always with the first and the last sample.
std::vector<std::size_t> KeptSamples(std::size_t rows, std::size_t max_points) {
  std::vector<std::size_t> idx;
  if (rows <= max_points) {
    for (std::size_t i = 0; i < rows; ++i) idx.push_back(i);
    return idx;
  }
  for (std::size_t k = 0; k < max_points; ++k)
    idx.push_back(static_cast<std::size_t>(std::llround(static_cast<double>(k) * static_cast<double>(rows - 1) /
                                                         static_cast<double>(max_points - 1))));
  return idx;
}

/// {"name": [v, ...] or v (constant), ...}: 6 significant digits (7 for t), null for a non-finite value.
std::string ColumnsJson(const Table& t, const std::vector<std::size_t>& idx) {
  std::string s = "{";
  bool first = true;
  const bool winged = std::find(t.names.begin(), t.names.end(), "wing_Mx_B") != t.names.end();
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    if (!Shown(t.names[c], winged)) continue;
    const std::vector<double>& col = t.cols[c];
    const bool time = t.names[c] == "t";
    auto num = [&](double v) { return !std::isfinite(v) ? std::string("null") : time ? fmt::format("{:.7g}", v) : fmt::format("{:.6g}", v); };
    s += fmt::format("{}{}:", first ? "" : ",", nlohmann::json(t.names[c]).dump());
    first = false;
    bool constant = !time;
    for (std::size_t i : idx) constant = constant && std::isfinite(col[i]) && col[i] == col[idx.front()];
    if (constant) {
      s += num(col[idx.front()]);
      continue;
    }
    s += '[';
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (k) s += ',';
      s += num(col[idx[k]]);
    }
    s += ']';
  }
  return s + "}";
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
  const Table table = ReadTrajectoryCsv(dir / "trajectory.csv");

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

  // Vehicle geometry for the 3D model: --vehicle, else what `simulate` recorded, else the page's default.
  nlohmann::json geometry;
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
  } else if (summary.contains("geometry") && summary["geometry"].is_object()) {
    geometry = summary["geometry"];
    geometry["source"] = "summary.json";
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

  const std::vector<std::size_t> idx = KeptSamples(table.rows, static_cast<std::size_t>(a.max_points));
  nlohmann::json head = {{"meta", meta},
                         {"metrics", get("metrics")},
                         {"controller_stats", get("controller_stats")},
                         {"mission", get("mission")},
                         {"mode_timeline", get("mode_timeline")},
                         {"final_state", get("final_state")},
                         {"geometry", geometry}};
  // The run data, inlined as JSON in a <script> element: '<' only occurs inside JSON strings, where
  // "\u003c" is the same character and cannot end the element ("</script>") early.
  std::string data = head.dump(-1, ' ', true, nlohmann::json::error_handler_t::replace);
  data.pop_back();  // the closing brace: the columns follow
  data += ",\"columns\":" + ColumnsJson(table, idx) + "}";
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
                             idx.size(), table.rows, idx.size() < table.rows ? ", --max-points" : "");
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
  report->add_option("--max-points", a->max_points, "Most samples shown (evenly spread; default 5000)")
      ->check(CLI::Range(2L, 10000000L));
  report->add_option("--vehicle", a->vehicle,
                     "Vehicle YAML for the 3D model's layout (default: the geometry summary.json records)");
  report->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return {report, [a] { return RunReport(*a); }};
}

}  // namespace tiltrotor::cli
