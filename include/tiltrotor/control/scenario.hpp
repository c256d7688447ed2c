// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A complete, resolved scenario (what a scenario YAML file becomes after loading): the plant, its
/// environment and initial state, and either an open-loop input schedule or a closed loop
/// (controller + reference + sensor + the controller's model mismatch + metric thresholds).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/metrics.hpp"
#include "tiltrotor/control/mission_metrics.hpp"
#include "tiltrotor/control/options.hpp"
#include "tiltrotor/control/reference.hpp"
#include "tiltrotor/model/params.hpp"
#include "tiltrotor/model/wind.hpp"
#include "tiltrotor/sim/input_schedule.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {

/// Where a setting was written (a config file's 1-based line and column; 0 if unknown), so errors
/// found later (e.g. when the controller is built) can point at it.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  ///< the dotted key path written there, if any
};

/// A configuration file as it was read (a scenario's provenance: summary.json records each).
struct SourceFile {
  std::string path;  ///< as the loader opened it (relative to the working directory, or absolute)
  std::string text;
};

/// A controller configuration (configs/controllers/NAME.yaml).
struct ControllerConfig {
  std::string name;         ///< shown in results: the file stem (e.g. "lqr")
  std::string type;         ///< the registered type (ControllerTypes())
  std::string description;
  double rate = 250;        ///< control rate [Hz]: the command is held (ZOH) for 1/rate
  ControllerOptions options;
  SourceLocation location;                             ///< the configuration itself
  SourceLocation rate_location;  ///< the rate_hz value (empty file: not given, the default)
  std::map<std::string, SourceLocation> option_locations;  ///< each option's key
};

/// The environment of a controller's own model: the plant's without the ground (the controllers'
/// models fly; ground contact is the plant's).
EnvironmentParams ControllerEnvironment(const EnvironmentParams& plant);

/// Build (design) the controller for the vehicle model `model` in the plant's `environment` (the
/// controller's own model has it without the ground: ControllerEnvironment) at config.rate; a bad
/// option becomes a ConfigError (util/errors.hpp) at its key in the controller file.
std::unique_ptr<Controller> BuildController(const ControllerConfig& config, const VehicleParams& model,
                                            const EnvironmentParams& environment);
/// BuildController, for its checks only.
void CheckController(const ControllerConfig& config, const VehicleParams& model, const EnvironmentParams& environment);

/// How the controller's model of the vehicle differs from the plant: the controller is designed
/// for mass × mass_scale, inertia × inertia_scale and every rotor's k_T × thrust_coefficient_scale.
struct ModelMismatch {
  double mass_scale = 1;
  double inertia_scale = 1;
  double thrust_coefficient_scale = 1;
};
/// The controller's vehicle model: `plant` scaled by `mismatch` (validated; ParameterError).
VehicleParams ControllerModel(const VehicleParams& plant, const ModelMismatch& mismatch);

/// The closed-loop part of a scenario.
struct ClosedLoopSpec {
  ControllerConfig controller;
  std::shared_ptr<const Reference> reference;  ///< never null once loaded
  SensorParams sensor;
  ModelMismatch mismatch;
  MetricOptions metrics;
  /// The controller's nominal vehicle model before `mismatch` (none: the plant). Campaigns set it
  /// to the base scenario's vehicle so that perturbing the plant does not move the model with it.
  std::optional<VehicleParams> model;
  /// The controllers (names of files in configs/controllers/) that `tiltrotor evaluate` flies this
  /// scenario with; empty: every one. A mission on the wing is flown by the mission controllers only.
  std::vector<std::string> evaluate_with;
};

struct Scenario {
  std::string name;                   ///< defaults to the file stem
  std::string description;
  VehicleParams vehicle;              ///< the plant
  EnvironmentParams environment;
  WindParams wind;
  InitialConditions initial;
  InputSchedule inputs;               ///< open loop: the schedule, SI, trims resolved to numbers
  std::optional<ClosedLoopSpec> control;  ///< closed loop (then `inputs` is unused)
  SimulationOptions options;          ///< closed loop: input_rate is the controller's rate
  /// The files it was loaded from, as read: the scenario, then its vehicle and controller files
  /// (those given by path; an inline mapping is in the scenario's text). Empty: built in code.
  std::vector<SourceFile> sources;
  /// Where its `vehicle:` and `control.controller:` paths were resolved (absolute; empty: built in
  /// code): with sources[0], what reloads it (Python's pickling).
  std::string base_dir;
};

/// The outcome of a closed-loop run.
struct ClosedLoopOutcome {
  std::string controller;                 ///< ControllerConfig::name
  std::vector<ReferenceSample> reference; ///< at the logged sample times
  ControllerStats stats;
  FlightMetrics metrics;
  std::optional<MissionMetrics> mission;  ///< for a mission reference (control/mission_metrics.hpp)
};

struct ScenarioResult {
  SimulationResult simulation;
  std::optional<ClosedLoopOutcome> closed_loop;  ///< set for closed-loop scenarios
};

/// Run a scenario: builds the model and the wind field, and for a closed loop the controller (from
/// its model of the vehicle) and the loop, then calls Simulate() and computes the metrics.
/// Throws ParameterError for a bad controller configuration.
ScenarioResult RunScenario(const Scenario& scenario);

}  // namespace tiltrotor
