// SPDX-License-Identifier: GPL-3.0-or-later
// The `tiltrotor` command-line tool: parse, load, run, write. Exit codes: 0 success, 1 a run that
// did not complete (ground impact, NaN, limits), 2 bad input.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/sim/scenario.hpp"

namespace {

using namespace tiltrotor;

/// A bad command line or config: reported with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parse "a,b,c" into exactly n finite numbers; `flag` names the option in the message.
Eigen::VectorXd ParseVector(const std::string& flag, const std::string& text, int n) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw UsageError(fmt::format("{}: '{}' is not a finite number (in '{}')", flag, item, text));
    values.push_back(v);
  }
  if (!text.empty() && text.back() == ',') throw UsageError(fmt::format("{}: trailing comma in '{}'", flag, text));
  if (static_cast<int>(values.size()) != n)
    throw UsageError(fmt::format("{}: expected {} comma-separated numbers, got {} in '{}'", flag, n, values.size(), text));
  return Eigen::Map<Eigen::VectorXd>(values.data(), n);
}

struct SimulateArgs {
  std::string scenario, vehicle, state, input, wind, output_dir;
  std::string integrator = "rk4";
  std::optional<double> duration, dt, rtol, atol, output_rate, input_rate, ground_altitude;
  bool ideal = false;
  bool quiet = false;
};

int RunSimulate(const SimulateArgs& a) {
  Scenario sc;
  if (!a.scenario.empty()) {
    if (!a.vehicle.empty() || !a.state.empty() || !a.input.empty())
      throw UsageError("simulate: give either SCENARIO.yaml or --vehicle/--state/--input, not both");
    sc = LoadScenario(a.scenario);
  } else {
    if (a.vehicle.empty() || a.state.empty() || a.input.empty() || !a.duration)
      throw UsageError("simulate: without a scenario file, --vehicle, --state, --input and --duration are required");
    sc.name = "cli";
    sc.vehicle = LoadVehicle(a.vehicle);
    sc.initial.x0 = ParseVector("--state", a.state, 12);
    sc.inputs = InputSchedule::Constant(ParseVector("--input", a.input, 5));
  }
  SimulationOptions& o = sc.options;
  if (a.duration) o.duration = *a.duration;
  if (a.scenario.empty() || a.integrator != "rk4")
    o.integrator.type = a.integrator == "dopri5" ? IntegratorType::kDopri5 : IntegratorType::kRk4;
  if (a.dt) o.integrator.dt = *a.dt;
  if (a.rtol) o.integrator.rtol = *a.rtol;
  if (a.atol) o.integrator.atol = *a.atol;
  if (a.output_rate) o.output_rate = *a.output_rate;
  if (a.input_rate) o.input_rate = *a.input_rate;
  if (a.ground_altitude) o.termination.ground_altitude = *a.ground_altitude;
  if (a.ideal) o.ideal_actuators = true;
  if (!a.wind.empty()) sc.wind.constant_N = ParseVector("--wind", a.wind, 3);
  try {
    o.Validate();
  } catch (const std::invalid_argument& e) {  // includes ParameterError
    throw UsageError(fmt::format("simulate: {}", e.what()));
  }
  const SimulationResult r = RunScenario(sc);
  WriteSimulationOutputs(a.output_dir, r,
                         {{"scenario", sc.name}, {"vehicle", sc.vehicle.name},
                          {"integrator", o.integrator.type == IntegratorType::kRk4 ? "rk4" : "dopri5"}});
  if (!a.quiet)
    std::cout << fmt::format("{}: {}\nwrote {}/trajectory.csv ({} samples) and {}/summary.json\n", ToString(r.status),
                             r.reason, a.output_dir, r.samples.size(), a.output_dir);
  return r.status == SimStatus::kCompleted ? 0 : 1;
}

struct RhsArgs {
  std::string vehicle, state, input, input_rate, wind, disable;
};

int RunRhs(const RhsArgs& a) {
  VehicleParams v = LoadVehicle(a.vehicle);
  if (!a.disable.empty()) {
    std::stringstream ss(a.disable);
    std::string name;
    while (std::getline(ss, name, ',')) {
      try {
        ComponentSwitch(v.components, name) = false;
      } catch (const ParameterError& e) {
        throw UsageError(fmt::format("--disable: {}", e.what()));
      }
    }
  }
  const Model<double> model(v, EnvironmentParams{});
  const Vector12<double> x = ParseVector("--state", a.state, 12);
  const Vector5<double> u = ParseVector("--input", a.input, 5);
  const Vector5<double> ud = a.input_rate.empty() ? Vector5<double>::Zero().eval()
                                                  : Vector5<double>(ParseVector("--input-rate", a.input_rate, 5));
  const Eigen::Vector3d w = a.wind.empty() ? Eigen::Vector3d::Zero().eval()
                                           : Eigen::Vector3d(ParseVector("--wind", a.wind, 3));
  const Vector12<double> xd = model.EulerDerivative(x, u, ud, w);
  nlohmann::json j;
  j["xdot"] = std::vector<double>(xd.data(), xd.data() + 12);
  j["wrenches"] = nlohmann::json::object();
  for (const auto& [name, wr] : model.ComponentWrenches(x, u, ud, w))
    j["wrenches"][name] = {{"force_B", {wr.F_B.x(), wr.F_B.y(), wr.F_B.z()}},
                           {"moment_B", {wr.M_B.x(), wr.M_B.y(), wr.M_B.z()}}};
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tiltrotor: model, simulate, analyse and control tilt-rotor drones"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tiltrotor 0.1.0");

  SimulateArgs sa;
  CLI::App* sim = app.add_subcommand("simulate", "Simulate a scenario file, or a constant input from the command line");
  sim->add_option("scenario", sa.scenario, "Scenario YAML file (see docs/simulate.md)");
  sim->add_option("-o,--output", sa.output_dir, "Output directory (trajectory.csv, summary.json)")->required();
  sim->add_option("--vehicle", sa.vehicle, "Vehicle YAML file (quick run without a scenario)");
  sim->add_option("--state", sa.state, "Initial state: 12 comma-separated numbers x,y,z,u,v,w,phi,theta,psi,p,q,r (SI, rad)");
  sim->add_option("--input", sa.input, "Constant input: omega_l,omega_r,omega_b,delta_l,delta_r (rad/s, rad)");
  sim->add_option("--duration", sa.duration, "Duration [s]");
  sim->add_option("--integrator", sa.integrator, "rk4 (fixed step) or dopri5 (adaptive)")
      ->check(CLI::IsMember({"rk4", "dopri5"}));
  sim->add_option("--dt", sa.dt, "RK4 step / DOPRI initial step [s]");
  sim->add_option("--rtol", sa.rtol, "DOPRI relative tolerance");
  sim->add_option("--atol", sa.atol, "DOPRI absolute tolerance");
  sim->add_option("--output-rate", sa.output_rate, "Logged sample rate [Hz]");
  sim->add_option("--input-rate", sa.input_rate, "Command update (ZOH) rate [Hz]");
  sim->add_option("--ground-altitude", sa.ground_altitude, "End the run when the altitude -z falls below this [m]");
  sim->add_option("--wind", sa.wind, "Constant wind wx,wy,wz in NED [m/s]");
  sim->add_flag("--ideal-actuators", sa.ideal, "Actual actuator positions = commanded (jump rule at updates)");
  sim->add_flag("-q,--quiet", sa.quiet, "Print nothing on success");

  RhsArgs ra;
  CLI::App* rhs = app.add_subcommand("rhs", "Print the 12-state derivative and each component's wrench as JSON");
  rhs->add_option("--vehicle", ra.vehicle, "Vehicle YAML file")->required();
  rhs->add_option("--state", ra.state, "State: 12 comma-separated numbers (SI, rad)")->required();
  rhs->add_option("--input", ra.input, "Input: omega_l,omega_r,omega_b,delta_l,delta_r")->required();
  rhs->add_option("--input-rate", ra.input_rate, "Input rates: 5 comma-separated numbers (default 0)");
  rhs->add_option("--wind", ra.wind, "Wind wx,wy,wz in NED [m/s]");
  rhs->add_option("--disable", ra.disable, "Components to switch off, comma-separated");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (sim->parsed()) return RunSimulate(sa);
    if (rhs->parsed()) return RunRhs(ra);
  } catch (const UsageError& e) {
    std::cerr << "tiltrotor: error: " << e.what() << "\n";
    return 2;
  } catch (const ConfigError& e) {
    std::cerr << "tiltrotor: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {  // includes ParameterError
    std::cerr << "tiltrotor: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tiltrotor: run failed: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
