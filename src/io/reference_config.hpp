// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The checked reader of a `reference:` mapping (private to src/io): the reference types of
/// include/tiltrotor/control/references/ with an optional `yaw:` profile. The schema is
/// docs/references.md.
#include <memory>
#include <span>
#include <string_view>

#include "tiltrotor/control/reference.hpp"
#include "yaml_reader.hpp"

namespace tiltrotor {

/// The reference described by `value` (a mapping with `type: setpoint | steps | waypoints | figure8 |
/// speed-profile | mission`). Throws ConfigError at the offending key (values, keys and cross-checks such as
/// increasing times).
std::shared_ptr<const Reference> ReadReference(const YamlValue& value);

/// The keys of a `type: mission` mapping and its reader (src/io/mission_config.cpp), a row of
/// ReadReference's table; ParameterErrors of the mission (`legs[k].FIELD`) are located by
/// `locations`.
std::span<const std::string_view> MissionKeys();
std::shared_ptr<const Reference> ReadMission(const YamlMap& m, FieldLocations* locations);

}  // namespace tiltrotor
