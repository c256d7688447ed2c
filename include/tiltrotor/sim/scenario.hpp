// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A scenario's plant: what a scenario file describes apart from a controller — the vehicle, its
/// environment, the wind, the initial state, the simulation options and an open-loop input
/// schedule. RunOpenLoop() flies it without the control layer; a closed loop
/// (tiltrotor/control/scenario.hpp) adds a controller and a reference to it.
#include <optional>
#include <string>
#include <vector>

#include "tiltrotor/model/params.hpp"
#include "tiltrotor/model/wind.hpp"
#include "tiltrotor/sim/input_schedule.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {

/// A configuration file as it was read (a scenario's provenance: summary.json records each).
struct SourceFile {
  std::string path;  ///< as the loader opened it (relative to the working directory, or absolute)
  std::string text;
};

struct PlantScenario {
  std::string name;                   ///< defaults to the file stem
  std::string description;
  VehicleParams vehicle;              ///< the plant, with the scenario's faults
  /// The vehicle as designed, before the scenario's faults and a campaign's perturbations (none:
  /// `vehicle`): the `{type: trim}` input terms are its hover trim, and a controller is designed
  /// for it.
  std::optional<VehicleParams> nominal_vehicle;
  EnvironmentParams environment;
  WindParams wind;
  InitialConditions initial;
  /// Open loop: the schedule, SI; its `{type: trim}` terms are resolved when it runs
  /// (ResolvedInputs).
  InputSchedule inputs;
  SimulationOptions options;          ///< closed loop: input_rate is the controller's rate
  /// The files it was loaded from, as read: the scenario, then its vehicle and controller files
  /// (those given by path; an inline mapping is in the scenario's text). Empty: built in code.
  std::vector<SourceFile> sources;
  /// Where its `vehicle:` and `control.controller:` paths were resolved (absolute; empty: built in
  /// code): with sources[0], what reloads it (Python's pickling).
  std::string base_dir;

  const VehicleParams& Nominal() const { return nominal_vehicle ? *nominal_vehicle : vehicle; }
};

/// `scenario.inputs` with every `{type: trim}` term replaced by a constant: that channel's input of
/// the level hover trim of the nominal vehicle at the initial yaw and position (solved once, and only
/// if there is such a term). Throws ConfigError (util/errors.hpp) at the first such term if the
/// vehicle has no such trim.
InputSchedule ResolvedInputs(const PlantScenario& scenario);

/// Fly the open-loop schedule (trims resolved): builds the model and the wind field, then Simulate().
SimulationResult RunOpenLoop(const PlantScenario& scenario);

}  // namespace tiltrotor
