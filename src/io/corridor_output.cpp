// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/corridor_output.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "tiltrotor/io/output.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor {
namespace {

nlohmann::json OptionalNumber(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json TrimJson(const ForwardTrim& t) {
  nlohmann::json u = nlohmann::json::object();
  for (std::size_t i = 0; i < t.input_names.size(); ++i) {
    const bool speed = t.input_names[i].rfind("omega_", 0) == 0;
    const double v = t.u[static_cast<Eigen::Index>(i)];
    u[speed ? t.input_names[i] + "_rad_s" : t.input_names[i] + "_deg"] = speed ? v : v * kRadToDeg;
  }
  const auto channel = [&t](const char* name) {
    return t.u[std::find(t.input_names.begin(), t.input_names.end(), name) - t.input_names.begin()];
  };
  return {{"collective_tilt_deg", 0.5 * (channel("delta_l") + channel("delta_r")) * kRadToDeg},
          {"theta_deg", t.x[7] * kRadToDeg},
          {"phi_deg", t.x[6] * kRadToDeg},
          {"alpha_deg", t.alpha * kRadToDeg},
          {"shaft_power_W", t.shaft_power},
          {"thrust_N", t.thrust},
          {"input", u}};
}

}  // namespace

nlohmann::json CorridorJson(const Corridor& c) {
  nlohmann::json speeds = nlohmann::json::array();
  for (const CorridorSpeed& s : c.speeds) {
    nlohmann::json intervals = nlohmann::json::array();
    for (const auto& [lo, hi] : s.intervals) intervals.push_back({lo * kRadToDeg, hi * kRadToDeg});
    speeds.push_back({{"airspeed_m_s", s.airspeed},
                      {"feasible_tilt_intervals_deg", intervals},
                      {"min_power", s.min_power ? TrimJson(*s.min_power) : nlohmann::json(nullptr)}});
  }
  nlohmann::json airspeeds = nlohmann::json::array(), tilts = nlohmann::json::array();
  for (double v : c.spec.airspeeds) airspeeds.push_back(v);
  for (double d : c.spec.tilts) tilts.push_back(d * kRadToDeg);
  nlohmann::json feasible = nlohmann::json::array();  // [airspeed][tilt] as 0/1, for plotting
  const std::size_t nt = c.spec.tilts.size();
  for (std::size_t i = 0; i < c.speeds.size(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t j = 0; j < nt; ++j) row.push_back(c.points[i * nt + j].feasible ? 1 : 0);
    feasible.push_back(row);
  }
  return {{"vehicle", c.vehicle},
          {"airspeeds_m_s", airspeeds},
          {"tilts_deg", tilts},
          {"feasible", feasible},
          {"speeds", speeds},
          {"stall_speed_m_s", OptionalNumber(c.stall_speed)},
          {"top_speed_m_s", OptionalNumber(c.top_speed)},
          {"rules",
           {{"residual_max", c.spec.rules.residual_max},
            {"theta_max_deg", c.spec.rules.theta_max * kRadToDeg},
            {"phi_max_deg", c.spec.rules.phi_max * kRadToDeg},
            {"stall_margin_deg", c.spec.rules.stall_margin * kRadToDeg},
            {"wing_weight_fraction", c.spec.rules.wing_weight_fraction}}},
          {"scan_all", c.spec.scan_all},
          {"trims", c.trims},
          {"iterations", c.iterations},
          {"wall_time_s", c.wall_time_s}};
}

void WriteCorridorOutputs(const std::filesystem::path& dir, const Corridor& c) {
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / "corridor.json", [&](std::ostream& os) { os << CorridorJson(c).dump(2) << "\n"; });
  WriteFileAtomic(dir / "corridor.csv", [&](std::ostream& os) {
    os << "airspeed_m_s,tilt_deg,solved,feasible,theta_deg,alpha_deg,shaft_power_W,limit,reason\n";
    for (const CorridorPoint& p : c.points) {
      std::string reason = p.reason;
      for (char& ch : reason)
        if (ch == '"') ch = '\'';
      if (p.solved)
        os << fmt::format("{},{},1,{},{},{},{},{},\"{}\"\n", p.airspeed, p.tilt * kRadToDeg, p.feasible ? 1 : 0,
                          p.theta * kRadToDeg, p.alpha * kRadToDeg, p.shaft_power, p.limit, reason);
      else
        os << fmt::format("{},{},0,0,,,,,\"beyond the traced edge (not solved)\"\n", p.airspeed, p.tilt * kRadToDeg);
    }
  });
}

}  // namespace tiltrotor
