// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/provenance.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <linux/magic.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <cmath>
#include <stdexcept>

#include "tiltrotor/io/mat.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor {

void CheckOutputDirectory(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const auto fail = [&](std::string_view why) {
    throw OutputPathError(fmt::format("output directory '{}': {}: choose another output directory (-o DIR)",
                                      dir.string(), why));
  };
  if (dir.empty()) fail("the path is empty");
  std::error_code ec;
  const fs::path target = fs::absolute(dir, ec).lexically_normal();
  if (ec) fail(ec.message());
  fs::path existing = target;  // the nearest existing ancestor (or target itself)
  while (!fs::exists(existing, ec) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    fail(existing == target ? std::string("it is a file, not a directory")
                            : fmt::format("'{}' is a file, not a directory", existing.string()));
  struct statfs fsinfo {};
  if (::statfs(existing.c_str(), &fsinfo) == 0 &&
      (fsinfo.f_type == PROC_SUPER_MAGIC || fsinfo.f_type == SYSFS_MAGIC))
    fail(fmt::format("'{}' is on a virtual file system (/proc or /sys), which holds no files", existing.string()));
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    fail(fmt::format("'{}' is not writable ({})", existing.string(), std::strerror(errno)));
}

void CreateOutputDirectory(const std::filesystem::path& dir) {
  CheckOutputDirectory(dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw OutputPathError(fmt::format("output directory '{}': cannot create it ({}): choose another output "
                                      "directory (-o DIR)",
                                      dir.string(), ec.message()));
}

void WritePathAtomic(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path& tmp)>& writer) {
  const std::filesystem::path tmp =
      file.parent_path() / fmt::format(".{}.tmp-{}", file.filename().string(), static_cast<long>(::getpid()));
  try {
    writer(tmp);
    std::filesystem::rename(tmp, file);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

void WriteFileAtomic(const std::filesystem::path& file, const std::function<void(std::ostream&)>& writer) {
  WritePathAtomic(file, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot open '{}' for writing", tmp.string()));
    writer(out);
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("write to '{}' failed", tmp.string()));
  });
}

TrajectoryTable MakeTrajectoryTable(const ScenarioResult& result) {
  const SimulationResult& r = result.simulation;
  TrajectoryTable t;
  auto& c = t.columns;
  c.emplace_back("t");
  for (const char* n : StateNames()) c.emplace_back(n);
  for (const std::string& n : r.input_names) c.push_back(n);
  for (const std::string& n : r.input_names) c.push_back("cmd_" + n);
  for (const char* n : {"qw", "qx", "qy", "qz", "wind_x_N", "wind_y_N", "wind_z_N"}) c.emplace_back(n);
  for (const std::string& comp : r.component_names)
    for (const char* q : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) c.push_back(fmt::format("{}_{}_B", comp, q));
  const bool closed = result.closed_loop.has_value();
  if (closed)
    for (const char* n : {"ref_x_N", "ref_y_N", "ref_z_N", "ref_vx_N", "ref_vy_N", "ref_vz_N", "ref_psi"})
      c.emplace_back(n);
  t.data.resize(static_cast<Eigen::Index>(r.samples.size()), static_cast<Eigen::Index>(c.size()));
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const Sample& s = r.samples[i];
    auto row = t.data.row(static_cast<Eigen::Index>(i));
    Eigen::Index k = 0;
    const auto put = [&](const auto& v) {
      row.segment(k, v.size()) = v.transpose();
      k += v.size();
    };
    row[k++] = s.t;
    put(s.x);
    put(s.u_actual);
    put(s.u_cmd);
    put(s.q_NB);
    put(s.wind_N);
    for (const Wrench<double>& w : s.wrenches) {
      put(w.F_B);
      put(w.M_B);
    }
    if (closed) {
      const ReferenceSample& ref = result.closed_loop->reference[i];
      put(ref.p_N);
      put(ref.v_N);
      row[k++] = ref.psi;
    }
  }
  return t;
}

namespace {

void WriteCsv(std::ostream& os, const TrajectoryTable& t) {
  os << fmt::format("{}\n", fmt::join(t.columns, ","));
  std::string line;
  for (Eigen::Index i = 0; i < t.data.rows(); ++i) {
    line.clear();
    auto out = std::back_inserter(line);
    fmt::format_to(out, "{}", t.data(i, 0));
    for (Eigen::Index j = 1; j < t.data.cols(); ++j) fmt::format_to(out, ",{}", t.data(i, j));
    line.push_back('\n');
    os << line;
  }
}

/// NaN (e.g. "never settled") is written as null: JSON has no NaN.
nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json ScenarioSummary(const ScenarioResult& result) {
  const SimulationResult& r = result.simulation;
  nlohmann::json j;
  j["status"] = ToString(r.status);
  j["reason"] = r.reason;
  j["t_final"] = r.t_final;
  j["final_state"] = std::vector<double>(r.final_state.data(), r.final_state.data() + 12);
  j["state_names"] = std::vector<std::string>(StateNames().begin(), StateNames().end());
  j["steps"] = r.steps;
  j["wall_time_s"] = r.wall_time_s;
  j["samples"] = r.samples.size();
  j["components"] = r.component_names;
  if (const auto& c = result.closed_loop) {
    const FlightMetrics& m = c->metrics;
    j["controller"] = c->controller;
    nlohmann::json metrics = {
        {"stable", m.stable}, {"stable_criterion", m.stable_criterion}, {"unstable_reason", m.unstable_reason}};
    for (const FlightMetricField& f : FlightMetricFields()) metrics[std::string(f.name)] = Finite(m.*(f.member));
    j["metrics"] = metrics;
    j["controller_stats"] = {{"updates", c->stats.updates},
                             {"saturated_updates", c->stats.saturated_updates},
                             {"reference_delay_s", c->reference_delay}};
    if (!c->stats.modes.empty()) {
      nlohmann::json modes = nlohmann::json::array();
      for (const ModeChange& change : c->stats.modes) modes.push_back({{"t_s", change.t}, {"mode", change.mode}});
      j["mode_timeline"] = modes;
    }
    if (const auto& mm = c->mission) {
      nlohmann::json legs = nlohmann::json::array();
      for (const LegMetrics& L : mm->legs) {
        nlohmann::json l = {{"type", ToString(L.type)},
                            {"t_start_s", L.t_start},
                            {"t_end_s", L.t_end},
                            {"entry_altitude_m", L.entry_altitude_m},
                            {"altitude_loss_m", L.altitude_loss_m},
                            {"max_pitch_deg", L.max_pitch_deg},
                            {"max_alpha_deg", Finite(L.max_alpha_deg)},
                            {"stall_margin_deg", Finite(L.stall_margin_deg)},
                            {"energy_J", L.energy_J},
                            {"distance_m", L.distance_m},
                            {"mean_power_W", L.mean_power_W}};
        if (L.distance_m >= kMinEnergyPerKmDistance) l["energy_per_km_J"] = 1000 * L.energy_J / L.distance_m;
        legs.push_back(std::move(l));
      }
      j["mission"] = {{"legs", legs},
                      {"landing_error_m", Finite(mm->landing_error_m)},
                      {"touchdown_speed_m_s", Finite(mm->touchdown_speed_m_s)},
                      {"disarmed_at_s", c->disarm_time ? nlohmann::json(*c->disarm_time) : nlohmann::json(nullptr)}};
    }
  }
  return j;
}

nlohmann::json VehicleGeometryJson(const VehicleParams& vehicle) {
  nlohmann::json rotors = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = vehicle.rotors[static_cast<std::size_t>(i)];
    rotors.push_back({{"name", kRotorNames[static_cast<std::size_t>(i)]},
                      {"position_m", {r.position_B.x(), r.position_B.y(), r.position_B.z()}},
                      {"spin", r.sigma > 0 ? "ccw" : "cw"}});
  }
  nlohmann::json g = {{"rotors", rotors},
                      {"tilt_min_deg", vehicle.tilt.delta_min * kRadToDeg},
                      {"tilt_max_deg", vehicle.tilt.delta_max * kRadToDeg}};
  // Only for the vehicles that have them: five-input summaries keep their keys.
  if (const auto& w = vehicle.wing)
    g["wing"] = {{"span_m", w->span},
                 {"area_m2", w->area},
                 {"chord_m", w->chord()},
                 {"aerodynamic_center_m", {w->r_ac_B.x(), w->r_ac_B.y(), w->r_ac_B.z()}}};
  if (const auto& e = vehicle.elevons) g["elevons"] = {{"max_deg", e->eta_max * kRadToDeg}};
  return g;
}

nlohmann::json ScenarioDescriptionJson(const Scenario& scenario) {
  return {{"scenario", scenario.name},
          {"vehicle", scenario.vehicle.name},
          {"geometry", VehicleGeometryJson(scenario.vehicle)},
          {"integrator", ToString(scenario.options.integrator.type)},
          {"provenance", ScenarioProvenanceJson(scenario)}};
}

void WriteTrajectoryOutputs(const std::filesystem::path& dir, const TrajectoryTable& table,
                            const nlohmann::json& summary) {
  CreateOutputDirectory(dir);
  WriteFileAtomic(dir / "trajectory.csv", [&](std::ostream& os) { WriteCsv(os, table); });
  // trajectory.mat: one n×1 variable per CSV column, the whole table as `data` and the names as
  // `columns` (a 1×k cell), so `load trajectory.mat; plot(t, -z)` works in MATLAB/Octave.
  std::vector<MatField> vars;
  vars.reserve(table.columns.size() + 2);
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    vars.push_back({table.columns[c], Eigen::MatrixXd(table.data.col(static_cast<Eigen::Index>(c)))});
  vars.push_back({"columns", table.columns});
  vars.push_back({"data", table.data});
  WriteMatFile(dir / "trajectory.mat", vars);
  WriteFileAtomic(dir / "summary.json", [&](std::ostream& os) { os << summary.dump(2) << "\n"; });
}

void WriteScenarioOutputs(const std::filesystem::path& dir, const ScenarioResult& result, const nlohmann::json& extra) {
  nlohmann::json summary = ScenarioSummary(result);
  summary.update(extra);
  WriteTrajectoryOutputs(dir, MakeTrajectoryTable(result), summary);
}

TrajectoryColumns ReadTrajectoryCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("cannot read '{}'", path.string()));
  std::string line;
  if (!std::getline(in, line) || line.find_first_not_of(" \t\r") == std::string::npos)
    throw std::invalid_argument(fmt::format("{}: empty file (expected a trajectory.csv header)", path.string()));
  TrajectoryColumns t;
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
        throw std::invalid_argument(fmt::format("{}:{}: value {} '{}' is not a number", path.string(), lineno, k + 1,
                                     std::string(p, comma)));
      if (k < t.cols.size()) t.cols[k].push_back(v);
      if (comma == end) break;
      p = comma + 1;
    }
    if (k + 1 != t.names.size())
      throw std::invalid_argument(fmt::format("{}:{}: {} values but {} column names", path.string(), lineno, k + 1,
                                   t.names.size()));
    ++t.rows;
  }
  if (t.rows == 0) throw std::invalid_argument(fmt::format("{}: no samples", path.string()));
  std::vector<std::string> missing;
  for (const char* need : {"t", "x", "y", "z", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r", "omega_l", "omega_r",
                           "omega_b", "delta_l", "delta_r"})
    if (std::find(t.names.begin(), t.names.end(), need) == t.names.end()) missing.emplace_back(need);
  if (!missing.empty())
    throw std::invalid_argument(fmt::format("{}: missing column(s) {} (is this a `tiltrotor simulate` trajectory.csv?)",
                                 path.string(), fmt::join(missing, ", ")));
  return t;
}

}  // namespace tiltrotor
