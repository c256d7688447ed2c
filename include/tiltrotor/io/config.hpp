// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Loading and validating vehicle and scenario YAML files (schema: docs/simulate.md). Every error
/// names the file, line and column, the key, the value and what was expected.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "tiltrotor/model/params.hpp"
#include "tiltrotor/sim/scenario.hpp"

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
Scenario LoadScenario(const std::filesystem::path& file);

}  // namespace tiltrotor
