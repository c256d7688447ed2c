// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/sim/scenario.hpp"

namespace tiltrotor {

SimulationResult RunScenario(const Scenario& scenario) {
  const Model<double> model(scenario.vehicle, scenario.environment);
  const WindField wind(scenario.wind, scenario.options.duration);
  InputSchedule inputs = scenario.inputs;
  return Simulate(model, scenario.initial, inputs, wind, scenario.options);
}

}  // namespace tiltrotor
