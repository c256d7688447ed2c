// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A complete, resolved simulation scenario (what a scenario YAML file becomes after loading).
#include <filesystem>
#include <string>

#include "tiltrotor/model/params.hpp"
#include "tiltrotor/model/wind.hpp"
#include "tiltrotor/sim/input_schedule.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {

struct Scenario {
  std::string name;                   ///< defaults to the file stem
  std::string description;
  VehicleParams vehicle;
  EnvironmentParams environment;
  WindParams wind;
  InitialConditions initial;
  InputSchedule inputs;               ///< open-loop schedule, SI, trims resolved to numbers
  SimulationOptions options;
};

/// Run a scenario: builds the model and the wind field, then calls Simulate().
SimulationResult RunScenario(const Scenario& scenario);

}  // namespace tiltrotor
