// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor rhs`: the 12-state derivative and every component's wrench at one point, as JSON.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/model/model.hpp"

namespace tiltrotor::cli {
namespace {

struct RhsArgs {
  std::string vehicle, state, input, input_rate, wind, disable;
};

int RunRhs(const RhsArgs& a) {
  VehicleParams v = LoadVehicle(a.vehicle);
  std::stringstream names(a.disable);
  for (std::string name; std::getline(names, name, ',');) {
    try {
      v.components.Set(name, false);
    } catch (const ParameterError& e) {
      throw UsageError(fmt::format("--disable: {}", e.what()));
    }
  }
  const Model<double> model(v, EnvironmentParams{});
  const Vector12<double> x = ParseVector("--state", a.state, 12);
  const InputVector<double> u = ParseInputs("--input", a.input, model.layout());
  const InputVector<double> ud =
      a.input_rate.empty() ? model.layout().Zero() : ParseInputs("--input-rate", a.input_rate, model.layout());
  const Eigen::Vector3d w =
      a.wind.empty() ? Eigen::Vector3d::Zero().eval() : Eigen::Vector3d(ParseVector("--wind", a.wind, 3));
  const Vector12<double> xd = model.EulerDerivative(x, u, ud, w);
  nlohmann::json j;
  j["xdot"] = std::vector<double>(xd.data(), xd.data() + 12);
  j["input_names"] = model.layout().names();
  j["wrenches"] = nlohmann::json::object();
  const std::vector<Wrench<double>> wrenches = model.ComponentWrenches(x, u, ud, w);
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    const Wrench<double>& wr = wrenches[i];
    j["wrenches"][model.components()[i]->name()] = {{"force_B", {wr.F_B.x(), wr.F_B.y(), wr.F_B.z()}},
                                                    {"moment_B", {wr.M_B.x(), wr.M_B.y(), wr.M_B.z()}}};
  }
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

Command RegisterRhs(CLI::App& parent) {
  auto a = std::make_shared<RhsArgs>();
  CLI::App* rhs = parent.add_subcommand("rhs", "Print the 12-state derivative and each component's wrench as JSON");
  rhs->add_option("--vehicle", a->vehicle, "Vehicle YAML file")->required();
  rhs->add_option("--state", a->state, "State: 12 comma-separated numbers (SI, rad)")->required();
  rhs->add_option("--input", a->input,
                  "Input: one value per actuator channel, omega_l,omega_r,omega_b,delta_l,delta_r[,eta_l,eta_r] "
                  "(rad/s, rad)")
      ->required();
  rhs->add_option("--input-rate", a->input_rate, "Input rates: one per channel, like --input (default 0)");
  rhs->add_option("--wind", a->wind, "Wind wx,wy,wz in NED [m/s]");
  rhs->add_option("--disable", a->disable, "Components to switch off, comma-separated");
  return {rhs, [a] { return RunRhs(*a); }};
}

}  // namespace tiltrotor::cli
