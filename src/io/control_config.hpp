// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reading controller files (configs/controllers/*.yaml) and a scenario's `control:` section
/// (private to src/io; schema: docs/CONTROL.md).
#include <filesystem>

#include "tiltrotor/control/scenario.hpp"
#include "yaml_reader.hpp"

namespace tiltrotor {

/// A controller configuration from a mapping; `default_name` names it if it has no `name:`.
ControllerConfig ReadControllerConfig(const YamlValue& value, const std::string& default_name);
/// The `control:` section of `scenario_file` (controller paths are relative to that file), read
/// and validated as data: the controller's design for the vehicle (`plant`, which validates the
/// model mismatch) is CheckScenario's (control/scenario.hpp), whose errors point at the option's key.
/// A controller file it reads is appended to `sources` (as read).
ClosedLoopSpec ReadControl(const YamlValue& value, const std::filesystem::path& scenario_file,
                           const VehicleParams& plant, std::vector<SourceFile>* sources);

}  // namespace tiltrotor
