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
#include <optional>
#include <string_view>
#include <vector>

#include "common.hpp"
#include "tiltrotor/util/suggest.hpp"
#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::cli {
namespace {

struct TrimArgs {
  std::string vehicle, position, wind, output, mode;
  std::vector<std::string> fix;
  double speed = 0, climb_rate = 0, yaw_deg = 0, turn_rate_deg_s = 0;
  std::optional<double> tilt_deg;
};

nlohmann::json ToJson(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

/// Vehicles with a wing and elevons trim by min power (VTOL_SPEC §5), the others level.
bool Winged(const Model<double>& model) {
  return model.vehicle().wing && model.vehicle().components.On("wing") && model.layout().num_surfaces() == 2;
}

/// The margins of every actuator channel, {NAME: {to_min_UNIT, to_max_UNIT}}.
nlohmann::json MarginsJson(const Model<double>& model, const std::vector<ActuatorMargin>& margins) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < model.num_inputs(); ++i) {
    const ActuatorChannel& c = model.layout()[i];
    const char* unit = c.kind == ActuatorKind::kRotorSpeed ? "rad_s" : "rad";
    const ActuatorMargin& m = margins[static_cast<std::size_t>(i)];
    j[c.name] = {{fmt::format("to_min_{}", unit), m.to_min}, {fmt::format("to_max_{}", unit), m.to_max}};
  }
  return j;
}

/// A forward-flight trim (VTOL_SPEC §5) as JSON: the keys of the level trim plus the air data,
/// thrusts, shaft power, the rules' margins and whether the trim is feasible. Exit 1 if it is not.
int RunForwardTrim(const TrimArgs& a, const Model<double>& model, ForwardTrimMode mode) {
  if (!a.fix.empty()) throw UsageError(fmt::format("--fix: only with --mode level (not {})", ToString(mode)));
  if (a.turn_rate_deg_s != 0) throw UsageError(fmt::format("--turn-rate-deg-s: only with --mode level"));
  if (!a.wind.empty()) throw UsageError(fmt::format("--wind: only with --mode level (forward trims are in still air)"));
  if ((mode == ForwardTrimMode::kCorridor) != a.tilt_deg.has_value())
    throw UsageError(mode == ForwardTrimMode::kCorridor ? "--mode corridor needs --tilt-deg (the collective tilt)"
                                                        : "--tilt-deg: only with --mode corridor");
  if (a.speed < 0) throw UsageError(fmt::format("--airspeed: {} m/s must be >= 0 for a forward-flight trim", a.speed));
  ForwardTrimSpec spec;
  spec.mode = mode;
  spec.airspeed = a.speed;
  spec.climb_rate = a.climb_rate;
  spec.psi = a.yaw_deg * kDegToRad;
  if (a.tilt_deg) spec.collective_tilt = *a.tilt_deg * kDegToRad;
  if (!a.position.empty()) spec.p_NB_N = ParseVector("--position", a.position, 3);
  ForwardTrimSolver solver(model);
  const ForwardTrim t = solver.Solve(spec);
  const Eigen::Vector3d v_N(spec.airspeed * std::cos(spec.psi), spec.airspeed * std::sin(spec.psi), -spec.climb_rate);
  Vector12<double> x_dot = Vector12<double>::Zero();
  x_dot.head<3>() = v_N;
  nlohmann::json j;
  j["vehicle"] = model.vehicle().name;
  j["mode"] = ToString(mode);
  j["condition"] = {{"airspeed_m_s", spec.airspeed}, {"climb_rate_m_s", spec.climb_rate}, {"yaw_deg", a.yaw_deg},
                    {"position_m", ToJson(spec.p_NB_N)}};
  if (a.tilt_deg) j["condition"]["collective_tilt_deg"] = *a.tilt_deg;
  j["feasible"] = t.feasible;
  j["violations"] = t.violations;
  j["objective"] = mode == ForwardTrimMode::kAirplane ? "airplane: delta_l = delta_r = 90 deg, omega_b = 0"
                   : mode == ForwardTrimMode::kMinPower ? "minimum shaft power"
                                                        : "minimum shaft power at the collective tilt, eta_l = eta_r";
  j["state"] = ToJson(t.x);
  j["input_names"] = t.input_names;
  j["input"] = ToJson(t.u);
  j["xdot"] = ToJson(x_dot);
  j["alpha_deg"] = t.alpha * kRadToDeg;
  j["beta_deg"] = t.beta * kRadToDeg;
  j["airspeed_m_s"] = t.airspeed;
  j["thrust_N"] = t.thrust;
  j["shaft_power_W"] = t.shaft_power;
  j["residual"] = t.residual;
  j["margins"] = MarginsJson(model, t.margins);
  j["margins"]["theta_deg"] = t.theta_margin * kRadToDeg;
  j["margins"]["phi_deg"] = t.phi_margin * kRadToDeg;
  j["margins"]["stall_deg"] = t.stall_margin * kRadToDeg;
  j["wing_matters"] = t.wing_matters;
  j["solver"] = t.solver;
  j["iterations"] = t.iterations;
  const std::string text = j.dump(2) + "\n";
  if (a.output.empty()) std::cout << text;
  else WriteFileAtomic(a.output, [&text](std::ostream& out) { out << text; });
  if (t.feasible) return 0;
  std::cerr << fmt::format("tiltrotor: no feasible {} trim at {} m/s: {}\n", ToString(mode), spec.airspeed,
                           fmt::join(t.violations, "; "));
  return 1;
}

/// "NAME=VALUE" of --fix: NAME is a trim variable (SI value: rad, rad/s) or carries the unit suffix
/// _deg (angles) or _rpm (rotor speeds). Returns the variable name and the SI value.
std::pair<std::string, double> ParseFix(const std::string& text, const ActuatorLayout& layout) {
  const std::size_t eq = text.find('=');
  const std::vector<std::string> names = TrimVariableNames(layout);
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
  if (std::find(names.begin(), names.end(), name) == names.end() || (deg && is_speed) || (rpm && !is_speed)) {
    std::vector<std::string> spelled(names);  // with their unit-suffixed forms
    for (const std::string& n : names) spelled.push_back(n + (n.starts_with("omega_") ? "_rpm" : "_deg"));
    const std::vector<std::string_view> candidates(spelled.begin(), spelled.end());
    const auto best = Suggest(text.substr(0, eq), candidates);
    throw UsageError(fmt::format("--fix: unknown variable '{}' in '{}'{}; {}", text.substr(0, eq), text,
                                 best ? fmt::format(" (did you mean '{}'?)", *best) : "", valid));
  }
  if (deg) factor = kDegToRad;
  if (rpm) factor = kRpmToRadPerSecond;
  return {name, factor * ParseVector("--fix " + text.substr(0, eq), text.substr(eq + 1), 1)[0]};
}


int RunTrim(const TrimArgs& a) {
  const VehicleParams vehicle = LoadVehicle(a.vehicle);
  const Model<double> model(vehicle, EnvironmentParams{});
  const std::string mode = a.mode.empty() ? (Winged(model) && a.fix.empty() ? "min-power" : "level") : a.mode;
  if (mode != "level") return RunForwardTrim(a, model, ForwardTrimModeFromName(mode));
  if (a.tilt_deg) throw UsageError("--tilt-deg: only with --mode corridor");
  TrimSpec spec;
  spec.speed = a.speed;
  spec.climb_rate = a.climb_rate;
  spec.psi = a.yaw_deg * kDegToRad;
  spec.turn_rate = a.turn_rate_deg_s * kDegToRad;
  if (!a.position.empty()) spec.p_NB_N = ParseVector("--position", a.position, 3);
  if (!a.wind.empty()) spec.wind_N = ParseVector("--wind", a.wind, 3);
  for (const std::string& f : a.fix) {
    const auto [name, value] = ParseFix(f, model.layout());
    if (!spec.fixed.emplace(name, value).second) throw UsageError(fmt::format("--fix: {} is fixed twice", name));
  }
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
  for (const RotorLoads<double>& l : model.RotorLoadsAt(t.x, t.u, spec.wind_N)) thrust.push_back(l.thrust);
  j["input_names"] = model.layout().names();
  j["thrust_N"] = thrust;
  j["residual"] = t.residual;
  j["margins"] = MarginsJson(model, t.margins);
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
  trim->add_option("--mode", a->mode,
                   "level (hover, forward flight as a multicopter, climb, turn; --fix), airplane (delta = 90 deg, "
                   "tail stopped), min-power or corridor (with --tilt-deg); VTOL_SPEC §5. Default: min-power for a "
                   "vehicle with a wing and elevons, else level")
      ->check(CLI::IsMember({"level", "airplane", "min-power", "corridor"}));
  trim->add_option("--tilt-deg", a->tilt_deg, "Collective tilt (delta_l + delta_r)/2 of a corridor trim [deg]");
  trim->add_option("-o,--output", a->output, "Write the JSON to this file (atomically) instead of stdout");
  return {trim, [a] { return RunTrim(*a); }};
}

}  // namespace tiltrotor::cli
