// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A complete scenario (what a scenario YAML file becomes after loading): the plant part
/// (sim/scenario.hpp: vehicle, environment, wind, initial state, an open-loop schedule) and, for a
/// closed loop, the controller + reference + sensor + the controller's model mismatch + metric
/// thresholds. RunScenario() composes the simulator and the controller.
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/metrics.hpp"
#include "tiltrotor/control/mission_metrics.hpp"
#include "tiltrotor/control/options.hpp"
#include "tiltrotor/control/reference.hpp"
#include "tiltrotor/model/params.hpp"
#include "tiltrotor/sim/scenario.hpp"
#include "tiltrotor/util/errors.hpp"

namespace tiltrotor {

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

/// The options a controller type reads, each with the default it got, when designed (with no option
/// given) for each of `vehicles` it flies; a later vehicle's default replaces an earlier one's.
struct ControllerTypeOptions {
  std::string type;
  std::map<std::string, ControllerOptions::Value> defaults;
};
/// ControllerTypeOptions of every registered type, in ControllerTypes() order (`tiltrotor schema`
/// lists them for the shipped vehicles). Throws what a design throws.
std::vector<ControllerTypeOptions> ControllerOptionDefaults(std::span<const VehicleParams> vehicles);

/// How the controller's model of the vehicle differs from the plant: the controller is designed
/// for mass × mass_scale, inertia × inertia_scale, every rotor's k_T × thrust_coefficient_scale and
/// the wing's attached-flow lift law (C_L0, C_Lα, C_Lq, C_Lη) × lift_coefficient_scale (its stall
/// blend and flat plate kept; a factor other than 1 needs a wing).
struct ModelMismatch {
  double mass_scale = 1;
  double inertia_scale = 1;
  double thrust_coefficient_scale = 1;
  double lift_coefficient_scale = 1;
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
  /// The controllers (names of files in configs/controllers/) that `tiltrotor evaluate` flies this
  /// scenario with; empty: every one. A mission on the wing is flown by the mission controllers only.
  std::vector<std::string> evaluate_with;
};

/// A scenario: the plant and either its open-loop schedule (`control` empty) or a closed loop. The
/// controller is designed for Nominal() (scaled by the mismatch), so that faults and a campaign's
/// perturbations of the plant do not move the controller's model with it.
struct Scenario : PlantScenario {
  std::optional<ClosedLoopSpec> control;  ///< closed loop (then `inputs` is unused)
};

/// The checks a loaded scenario needs its model for, so that they fail before anything runs: the
/// open loop's `{type: trim}` terms (ResolvedInputs) or the controller's design (CheckController).
/// Throws ConfigError at the term or the option.
void CheckScenario(const Scenario& scenario);

/// The outcome of a closed-loop run.
struct ClosedLoopOutcome {
  std::string controller;                 ///< ControllerConfig::name
  std::vector<ReferenceSample> reference; ///< at the logged sample times
  ControllerStats stats;
  FlightMetrics metrics;
  std::optional<MissionMetrics> mission;  ///< for a mission reference (control/mission_metrics.hpp)
  std::optional<double> disarm_time;      ///< when the land detector disarmed the loop [s] (ClosedLoop)
  /// How far the controller held the reference back by the end of the run [s] (ReferenceClock; 0: never;
  /// negative: it ran the reference ahead, a path follower).
  double reference_delay = 0;
};

struct ScenarioResult {
  SimulationResult simulation;
  std::optional<ClosedLoopOutcome> closed_loop;  ///< set for closed-loop scenarios
};

/// Run a scenario: an open loop is RunOpenLoop(); a closed loop builds the model, the wind field,
/// the controller (from its model of the vehicle) and the loop, then calls Simulate() and computes
/// the metrics. Throws ConfigError for a bad controller option or a trim term without a trim.
ScenarioResult RunScenario(const Scenario& scenario);

}  // namespace tiltrotor
