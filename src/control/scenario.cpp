// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/scenario.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tiltrotor/util/errors.hpp"

namespace tiltrotor {

VehicleParams ControllerModel(const VehicleParams& plant, const ModelMismatch& mismatch) {
  const auto check = [](const char* field, double s) {
    if (!(s > 0 && std::isfinite(s)))
      throw ParameterError(field, fmt::format("value {} must be a finite factor > 0", s));
  };
  check("mass_scale", mismatch.mass_scale);
  check("inertia_scale", mismatch.inertia_scale);
  check("thrust_coefficient_scale", mismatch.thrust_coefficient_scale);
  check("lift_coefficient_scale", mismatch.lift_coefficient_scale);
  VehicleParams v = plant;
  v.mass *= mismatch.mass_scale;
  v.inertia *= mismatch.inertia_scale;
  for (RotorParams& r : v.rotors) r.ScaleThrust(mismatch.thrust_coefficient_scale);
  if (mismatch.lift_coefficient_scale != 1) {
    if (!v.wing)
      throw ParameterError("lift_coefficient_scale", fmt::format("value {} needs a vehicle with a wing (this one has none)",
                                                                 mismatch.lift_coefficient_scale));
    for (double* c : {&v.wing->C_L_0, &v.wing->C_L_alpha, &v.wing->C_L_q, &v.wing->C_L_eta})
      *c *= mismatch.lift_coefficient_scale;
  }
  v.Validate();
  return v;
}

void CheckController(const ControllerConfig& config, const VehicleParams& model, const EnvironmentParams& environment) {
  (void)BuildController(config, model, environment);
}

std::unique_ptr<Controller> BuildController(const ControllerConfig& config, const VehicleParams& model,
                                            const EnvironmentParams& environment) {
  ControllerSetup setup{model, ControllerEnvironment(environment), config.rate};
  try {
    return MakeController(config.type, setup, config.options);
  } catch (const ParameterError& e) {
    std::string key = e.field();
    if (const auto b = key.find('['); b != std::string::npos) key.resize(b);
    std::string message = e.what();
    if (message.rfind(e.field() + ": ", 0) == 0) message = message.substr(e.field().size() + 2);
    const auto it = config.option_locations.find(key);
    const SourceLocation& at = it != config.option_locations.end() ? it->second : config.location;
    throw ConfigError(at.file, at.line, at.column, it != config.option_locations.end() ? "options." + e.field() : "",
                      fmt::format("controller '{}' (type {}): {}", config.name, config.type, message));
  }
}

std::vector<ControllerTypeOptions> ControllerOptionDefaults(std::span<const VehicleParams> vehicles) {
  std::vector<ControllerTypeOptions> out;
  for (const ControllerType& type : ControllerTypes()) {
    ControllerTypeOptions& t = out.emplace_back();
    t.type = type.name;
    for (const VehicleParams& vehicle : vehicles) {
      if (type.needs_wing && !HasWingAndElevons(vehicle)) continue;
      const ControllerOptions none;
      (void)type.make(ControllerSetup{vehicle, ControllerEnvironment({}), 250}, none);
      for (auto& [key, value] : none.Resolved()) t.defaults[key] = std::move(value);
    }
  }
  return out;
}

EnvironmentParams ControllerEnvironment(const EnvironmentParams& plant) {
  EnvironmentParams e = plant;
  e.ground_altitude.reset();
  return e;
}

void CheckScenario(const Scenario& scenario) {
  if (!scenario.control) {
    (void)ResolvedInputs(scenario);
    return;
  }
  const ClosedLoopSpec& c = *scenario.control;
  CheckController(c.controller, ControllerModel(scenario.Nominal(), c.mismatch), scenario.environment);
}

ScenarioResult RunScenario(const Scenario& scenario) {
  ScenarioResult out;
  if (!scenario.control) {
    out.simulation = RunOpenLoop(scenario);
    return out;
  }
  const Model<double> model(scenario.vehicle, scenario.environment);
  const WindField wind(scenario.wind, scenario.options.duration);
  const ClosedLoopSpec& c = *scenario.control;
  const std::unique_ptr<Controller> controller =
      BuildController(c.controller, ControllerModel(scenario.Nominal(), c.mismatch), scenario.environment);
  const ActuatorLayout layout(scenario.vehicle);
  ClosedLoop loop(*controller, *c.reference, c.sensor, &wind, &layout);
  SimulationOptions options = scenario.options;
  options.input_rate = c.controller.rate;
  out.simulation = Simulate(model, scenario.initial, loop, wind, options);
  ClosedLoopOutcome& o = out.closed_loop.emplace();
  o.controller = c.controller.name;
  o.reference.reserve(out.simulation.samples.size());
  for (const Sample& s : out.simulation.samples) o.reference.push_back(loop.clock().Sample(*c.reference, s.t));
  o.stats = controller->stats();
  o.disarm_time = loop.disarm_time();
  if (!out.simulation.samples.empty()) o.reference_delay = loop.clock().Delay(out.simulation.samples.back().t);
  o.metrics = ComputeMetrics(out.simulation, o.reference, o.stats, model, c.metrics);
  if (const auto* mission = dynamic_cast<const MissionReference*>(c.reference.get()))
    o.mission = ComputeMissionMetrics(out.simulation, *mission, model, loop.clock());
  return out;
}

}  // namespace tiltrotor
