// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writing a conversion corridor (analysis/corridor.hpp): DIR/corridor.json (every airspeed with its
/// feasible tilt intervals and min-power trim, the grid points, the airplane speed limits) and
/// DIR/corridor.csv (one row per grid point), each atomically. Angles in degrees at this boundary,
/// with the unit in the key.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tiltrotor/analysis/corridor.hpp"

namespace tiltrotor {

/// corridor.json's content (docs/corridor.md lists the keys).
nlohmann::json CorridorJson(const Corridor& corridor);
/// Create `dir` if needed and write corridor.json and corridor.csv into it.
void WriteCorridorOutputs(const std::filesystem::path& dir, const Corridor& corridor);

}  // namespace tiltrotor
