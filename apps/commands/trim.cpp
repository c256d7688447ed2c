// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor trim`: a steady-flight trim (hover, forward flight, climb, coordinated turn) as JSON
// (docs/trim.md). A trim that does not exist is a failed analysis (exit 1, reason on stderr), not
// bad input.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string_view>
#include <vector>

#include "common.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::cli {
namespace {

struct TrimArgs {
  std::string vehicle, position, wind, output;
  std::vector<std::string> fix;
  double speed = 0, climb_rate = 0, yaw_deg = 0, turn_rate_deg_s = 0;
};

/// "NAME=VALUE" of --fix: NAME is a trim variable (SI value: rad, rad/s) or carries the unit suffix
/// _deg (angles) or _rpm (rotor speeds). Returns the variable name and the SI value.
std::pair<std::string, double> ParseFix(const std::string& text) {
  const std::size_t eq = text.find('=');
  const auto& names = TrimVariableNames();
  const std::string valid = fmt::format(
      "valid names: {} (SI: rad, rad/s), or with the unit suffix _deg for an angle (theta_deg) or _rpm for a rotor "
      "speed (omega_b_rpm)",
      fmt::join(names, ", "));
  if (eq == std::string::npos) throw UsageError(fmt::format("--fix: expected NAME=VALUE, got '{}'; {}", text, valid));
  std::string name = text.substr(0, eq);
  double factor = 1;
  const auto strip = [&name](std::string_view suffix) {
    if (name.size() > suffix.size() && name.ends_with(suffix)) {
      name.resize(name.size() - suffix.size());
      return true;
    }
    return false;
  };
  const bool deg = strip("_deg"), rpm = !deg && strip("_rpm");
  const bool is_speed = name.starts_with("omega_");
  if (std::find(names.begin(), names.end(), name) == names.end() || (deg && is_speed) || (rpm && !is_speed))
    throw UsageError(fmt::format("--fix: unknown variable '{}' in '{}'; {}", text.substr(0, eq), text, valid));
  if (deg) factor = kDegToRad;
  if (rpm) factor = kRpmToRadPerSecond;
  return {name, factor * ParseVector("--fix " + text.substr(0, eq), text.substr(eq + 1), 1)[0]};
}

nlohmann::json ToJson(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

int RunTrim(const TrimArgs& a) {
  const VehicleParams vehicle = LoadVehicle(a.vehicle);
  TrimSpec spec;
  spec.speed = a.speed;
  spec.climb_rate = a.climb_rate;
  spec.psi = a.yaw_deg * kDegToRad;
  spec.turn_rate = a.turn_rate_deg_s * kDegToRad;
  if (!a.position.empty()) spec.p_NB_N = ParseVector("--position", a.position, 3);
  if (!a.wind.empty()) spec.wind_N = ParseVector("--wind", a.wind, 3);
  for (const std::string& f : a.fix) {
    const auto [name, value] = ParseFix(f);
    if (!spec.fixed.emplace(name, value).second) throw UsageError(fmt::format("--fix: {} is fixed twice", name));
  }
  const Model<double> model(vehicle, EnvironmentParams{});
  const TrimResult t = SolveTrim(model, spec);

  nlohmann::json j;
  j["vehicle"] = vehicle.name;
  j["condition"] = {{"airspeed_m_s", spec.speed},
                    {"climb_rate_m_s", spec.climb_rate},
                    {"yaw_deg", a.yaw_deg},
                    {"turn_rate_deg_s", a.turn_rate_deg_s},
                    {"position_m", ToJson(spec.p_NB_N)},
                    {"wind_m_s", ToJson(spec.wind_N)}};
  j["objective"] = t.objective;
  j["fixed"] = t.fixed;
  j["state"] = ToJson(t.x);
  j["input"] = ToJson(t.u);
  j["xdot"] = ToJson(t.x_dot);
  j["virtual_input_N"] = ToJson(t.v);
  std::vector<double> thrust;
  for (int i = 0; i < 3; ++i) thrust.push_back(vehicle.rotors[i].k_T * t.u[i] * t.u[i]);
  j["thrust_N"] = thrust;
  j["residual"] = t.residual;
  j["margins"] = nlohmann::json::object();
  for (int i = 0; i < 5; ++i) {
    const char* unit = i < 3 ? "rad_s" : "rad";
    const ActuatorMargin& m = t.margins[static_cast<std::size_t>(i)];
    j["margins"][InputNames()[static_cast<std::size_t>(i)]] = {{fmt::format("to_min_{}", unit), m.to_min},
                                                               {fmt::format("to_max_{}", unit), m.to_max}};
  }
  j["iterations"] = t.iterations;
  const std::string text = j.dump(2) + "\n";
  if (a.output.empty()) std::cout << text;
  else WriteFileAtomic(a.output, [&text](std::ostream& out) { out << text; });
  return 0;
}

}  // namespace

Command RegisterTrim(CLI::App& parent) {
  auto a = std::make_shared<TrimArgs>();
  CLI::App* trim = parent.add_subcommand(
      "trim", "Solve a steady-flight trim (hover, forward flight, climb, turn) and print it as JSON (docs/trim.md)");
  trim->add_option("--vehicle", a->vehicle, "Vehicle YAML file")->required();
  trim->add_option("--airspeed", a->speed,
                   "Horizontal speed along the heading [m/s], over the ground (the airspeed in still air); default 0");
  trim->add_option("--climb-rate", a->climb_rate, "Vertical speed, up positive [m/s]; default 0");
  trim->add_option("--yaw-deg", a->yaw_deg, "Heading psi [deg]; default 0");
  trim->add_option("--turn-rate-deg-s", a->turn_rate_deg_s,
                   "Coordinated turn: heading rate [deg/s], > 0 turns right; default 0 (straight)");
  trim->add_option("--position", a->position, "Position x,y,z in NED [m] (z sets the air density); default 0,0,0");
  trim->add_option("--wind", a->wind, "Constant wind wx,wy,wz in NED [m/s] (straight flight only); default 0,0,0");
  trim->add_option("--fix", a->fix,
                   "Hold a trim variable: NAME=VALUE, repeatable. Names: phi, theta, omega_l, omega_r, omega_b, "
                   "delta_l, delta_r (rad, rad/s), or with _deg / _rpm. Default: theta = 0 if feasible");
  trim->add_option("-o,--output", a->output, "Write the JSON to this file (atomically) instead of stdout");
  return {trim, [a] { return RunTrim(*a); }};
}

}  // namespace tiltrotor::cli
