// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// JSON Schemas (draft 2020-12) of the config files, generated from the loaders' own key tables
/// (docs/editors.md): an editor with a YAML language server completes keys and marks a mistyped or
/// misplaced one as the loader would. They check the structure (keys, choices, lists and mappings);
/// the loader still checks values, ranges and units, and its messages name file, line and key.
/// A controller's `options:` list the options its type reads, with their defaults, when designed
/// for some vehicles (ControllerOptionDefaults, control/scenario.hpp); other option names are left
/// to the loader (a controller may read an option only when another has a value, or only for some
/// vehicles).
#include <nlohmann/json.hpp>

#include <span>
#include <string_view>

#include "tiltrotor/control/scenario.hpp"

namespace tiltrotor {

/// The kinds of config file: vehicle, scenario, controller, campaign.
enum class ConfigKind { kVehicle, kScenario, kController, kCampaign };
/// Their names, in ConfigKind order ("vehicle", "scenario", "controller", "campaign").
std::span<const std::string_view> ConfigKindNames();
/// The JSON Schema of one kind of file (self-contained: definitions it shares are in `$defs`); the
/// controllers' options are `controllers` (`tiltrotor schema`: ControllerOptionDefaults of the
/// shipped vehicles).
nlohmann::json ConfigSchema(ConfigKind kind, std::span<const ControllerTypeOptions> controllers);

}  // namespace tiltrotor
