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
#include "tiltrotor/util/errors.hpp"

namespace tiltrotor {

/// Load a vehicle file (e.g. configs/vehicles/tt1.yaml). Validated; throws ConfigError.
VehicleParams LoadVehicle(const std::filesystem::path& file);
/// Load a scenario file; `vehicle:` paths are relative to the scenario file. Throws ConfigError.
/// A closed-loop scenario has a `control:` section (docs/CONTROL.md); its controller is built once
/// while loading, so bad controller options fail here too.
Scenario LoadScenario(const std::filesystem::path& file);
/// Load a controller file (e.g. configs/controllers/lqr.yaml); its name defaults to the file stem.
/// The options are checked only when the controller is built (CheckController, RunScenario).
ControllerConfig LoadController(const std::filesystem::path& file);

/// Load a vehicle from YAML text (same schema and checks as LoadVehicle); `source` stands for the
/// file name in error messages (e.g. "<dict>"). Used by the Python bindings to build from dicts.
VehicleParams LoadVehicleFromText(const std::string& text, const std::string& source);
/// Load a scenario from YAML text; `vehicle:` and `control.controller:` paths are relative to `base_dir`. The default name is
/// the stem of `source`. Throws ConfigError.
Scenario LoadScenarioFromText(const std::string& text, const std::string& source,
                              const std::filesystem::path& base_dir);

}  // namespace tiltrotor
