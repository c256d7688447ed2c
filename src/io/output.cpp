// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/output.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "tiltrotor/model/model.hpp"

namespace tiltrotor {

void WriteFileAtomic(const std::filesystem::path& file, const std::function<void(std::ostream&)>& writer) {
  const std::filesystem::path tmp =
      file.parent_path() / fmt::format(".{}.tmp-{}", file.filename().string(), static_cast<long>(::getpid()));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error(fmt::format("cannot open '{}' for writing", tmp.string()));
      writer(out);
      out.flush();
      if (!out) throw std::runtime_error(fmt::format("write to '{}' failed", tmp.string()));
    }
    std::filesystem::rename(tmp, file);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

std::vector<std::string> TrajectoryColumns(const SimulationResult& result) {
  std::vector<std::string> c{"t"};
  for (const char* n : StateNames()) c.emplace_back(n);
  for (const char* n : InputNames()) c.emplace_back(n);
  for (const char* n : InputNames()) c.push_back(std::string("cmd_") + n);
  for (const char* n : {"qw", "qx", "qy", "qz", "wind_x_N", "wind_y_N", "wind_z_N"}) c.emplace_back(n);
  for (const std::string& comp : result.component_names)
    for (const char* q : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) c.push_back(fmt::format("{}_{}_B", comp, q));
  return c;
}

namespace {

void WriteTrajectory(std::ostream& os, const SimulationResult& r) {
  os << fmt::format("{}\n", fmt::join(TrajectoryColumns(r), ","));
  std::string line;
  for (const Sample& s : r.samples) {
    line.clear();
    auto out = std::back_inserter(line);
    fmt::format_to(out, "{}", s.t);
    for (double v : s.x) fmt::format_to(out, ",{}", v);
    for (double v : s.u_actual) fmt::format_to(out, ",{}", v);
    for (double v : s.u_cmd) fmt::format_to(out, ",{}", v);
    for (double v : s.q_NB) fmt::format_to(out, ",{}", v);
    for (double v : s.wind_N) fmt::format_to(out, ",{}", v);
    for (const Wrench<double>& w : s.wrenches) {
      for (double v : w.F_B) fmt::format_to(out, ",{}", v);
      for (double v : w.M_B) fmt::format_to(out, ",{}", v);
    }
    line.push_back('\n');
    os << line;
  }
}

}  // namespace

nlohmann::json SimulationSummary(const SimulationResult& r) {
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
  return j;
}

void WriteSimulationOutputs(const std::filesystem::path& dir, const SimulationResult& result,
                            const nlohmann::json& extra) {
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / "trajectory.csv", [&](std::ostream& os) { WriteTrajectory(os, result); });
  nlohmann::json summary = SimulationSummary(result);
  summary.update(extra);
  WriteFileAtomic(dir / "summary.json", [&](std::ostream& os) { os << summary.dump(2) << "\n"; });
}

}  // namespace tiltrotor
