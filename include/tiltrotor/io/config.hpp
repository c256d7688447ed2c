// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Loading and validating vehicle and scenario YAML files (schema: docs/simulate.md). Every error
/// names the file, line and column, the key, the value and what was expected.
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "tiltrotor/model/params.hpp"
#include "tiltrotor/control/scenario.hpp"

namespace tiltrotor {

/// A user/config error with its location. what() is "FILE:LINE:COL: key 'K': MESSAGE".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, int column, std::string key, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }      ///< 1-based; 0 if unknown
  int column() const { return column_; }  ///< 1-based; 0 if unknown
  const std::string& key() const { return key_; }

 private:
  std::string file_, key_;
  int line_, column_;
};

/// Load a vehicle file (e.g. configs/vehicles/tt1.yaml). Validated; throws ConfigError.
VehicleParams LoadVehicle(const std::filesystem::path& file);
/// Load a scenario file; `vehicle:` paths are relative to the scenario file. Throws ConfigError.
/// A closed-loop scenario has a `control:` section (docs/CONTROL.md); its controller is built once
/// while loading, so bad controller options fail here too.
Scenario LoadScenario(const std::filesystem::path& file);
/// Load a controller file (e.g. configs/controllers/lqr.yaml); its name defaults to the file stem.
/// The options are checked only when the controller is built (CheckController, RunScenario).
ControllerConfig LoadController(const std::filesystem::path& file);
/// Build (design) the controller for the vehicle model `model` in the plant's `environment` (the
/// controller's own model has it without the ground: ControllerEnvironment) at config.rate; a bad
/// option becomes a ConfigError at its key in the controller file.
std::unique_ptr<Controller> BuildController(const ControllerConfig& config, const VehicleParams& model,
                                            const EnvironmentParams& environment);
/// BuildController, for its checks only.
void CheckController(const ControllerConfig& config, const VehicleParams& model, const EnvironmentParams& environment);

/// Load a vehicle from YAML text (same schema and checks as LoadVehicle); `source` stands for the
/// file name in error messages (e.g. "<dict>"). Used by the Python bindings to build from dicts.
VehicleParams LoadVehicleFromText(const std::string& text, const std::string& source);
/// Load a scenario from YAML text; `vehicle:` and `control.controller:` paths are relative to `base_dir`. The default name is
/// the stem of `source`. Throws ConfigError.
Scenario LoadScenarioFromText(const std::string& text, const std::string& source,
                              const std::filesystem::path& base_dir);

}  // namespace tiltrotor
