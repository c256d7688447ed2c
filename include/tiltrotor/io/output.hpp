// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writing results: every file is written to a temporary name in the same directory and renamed
/// into place when complete, so a reader never sees a half-written file.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {

/// Write `file` atomically: `writer` fills a temporary file next to it, which is then renamed.
/// Throws std::runtime_error (naming the file) on any I/O failure; the temporary is removed.
void WriteFileAtomic(const std::filesystem::path& file, const std::function<void(std::ostream&)>& writer);

/// CSV header of a trajectory: t, the 12 states, the 5 actual actuator positions, the 5 commands,
/// then qw qx qy qz, wind_x_N wind_y_N wind_z_N and per component <name>_{Fx,Fy,Fz,Mx,My,Mz}_B.
std::vector<std::string> TrajectoryColumns(const SimulationResult& result);

/// summary.json content: status, reason, t_final, final_state (12), steps, wall_time_s, and more.
nlohmann::json SimulationSummary(const SimulationResult& result);

/// Create `dir` if needed and write DIR/trajectory.csv and DIR/summary.json (each atomically).
/// `extra` is merged into the summary (e.g. the scenario name).
void WriteSimulationOutputs(const std::filesystem::path& dir, const SimulationResult& result,
                            const nlohmann::json& extra = nlohmann::json::object());

}  // namespace tiltrotor
