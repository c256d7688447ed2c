// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writing results: every file is written to a temporary name in the same directory and renamed
/// into place when complete, so a reader never sees a half-written file.
#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tiltrotor/control/scenario.hpp"

namespace tiltrotor {

/// An output directory that cannot hold results: an input error (the CLI's exit code 2).
struct OutputPathError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};
/// Check, before anything runs and without creating anything, that `dir` can become an output
/// directory: not empty, not a file, its nearest existing ancestor a writable directory on a real
/// file system (not /proc or /sys). Throws OutputPathError saying what is wrong and what to do.
void CheckOutputDirectory(const std::filesystem::path& dir);
/// CheckOutputDirectory, then create `dir` (and its parents); a failure is an OutputPathError.
void CreateOutputDirectory(const std::filesystem::path& dir);

/// Write `file` atomically: `writer` creates the file at the temporary path `tmp` next to it (e.g. with
/// a library that opens files by name), which is then renamed into place. Throws what `writer`
/// throws; the temporary is removed on failure.
void WritePathAtomic(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path& tmp)>& writer);
/// Write `file` atomically: `writer` fills a temporary file next to it, which is then renamed.
/// Throws std::runtime_error (naming the file) on any I/O failure; the temporary is removed.
void WriteFileAtomic(const std::filesystem::path& file, const std::function<void(std::ostream&)>& writer);

/// A run's trajectory as a table, one row per logged sample: t, the 12 states, the 5 actual
/// actuator positions, the 5 commands (cmd_*), qw qx qy qz, wind_x_N wind_y_N wind_z_N, per
/// component <name>_{Fx,Fy,Fz,Mx,My,Mz}_B and, for a closed loop, the reference ref_x_N ref_y_N
/// ref_z_N ref_vx_N ref_vy_N ref_vz_N ref_psi. The CSV (and MAT) writers print exactly this.
struct TrajectoryTable {
  std::vector<std::string> columns;
  Eigen::MatrixXd data;  ///< samples × columns
};
TrajectoryTable MakeTrajectoryTable(const ScenarioResult& result);

/// A trajectory.csv read back, column by column (`tiltrotor report`).
struct TrajectoryColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;  ///< cols[c][i]: column names[c] at sample i
  std::size_t rows = 0;
};
/// Read a trajectory.csv: a header, then one number per column on every line, at least one line,
/// and the state and actuator columns present. Throws std::invalid_argument "FILE[:LINE]: ..."
/// (the value, the column, the counts, or the missing columns) otherwise.
TrajectoryColumns ReadTrajectoryCsv(const std::filesystem::path& path);

/// summary.json content: status, reason, t_final, final_state (12), steps, wall_time_s, and more;
/// for a closed loop also "controller", "metrics" and "controller_stats" (docs/CONTROL.md).
nlohmann::json ScenarioSummary(const ScenarioResult& result);

/// The vehicle's layout for drawing it (`tiltrotor report`): {"rotors": [{"name", "position_m" (body FRD),
/// "spin" ("ccw"/"cw" seen from above)} for left, right, back], "tilt_min_deg", "tilt_max_deg"} and, for a
/// vehicle with a wing, "wing": {"span_m", "area_m2", "chord_m", "aerodynamic_center_m"}, and with elevons,
/// "elevons": {"max_deg"}.
nlohmann::json VehicleGeometryJson(const VehicleParams& vehicle);

/// What summary.json records about the scenario a run came from: "scenario" and "vehicle" (names),
/// "geometry" (VehicleGeometryJson of the vehicle flown), "integrator" and "provenance"
/// (ScenarioProvenanceJson: version, commit, command line, the configuration). Added by `tiltrotor simulate`,
/// `evaluate --runs`, `sweep --only` and Python's Result.write.
nlohmann::json ScenarioDescriptionJson(const Scenario& scenario);

/// Create `dir` if needed and write DIR/trajectory.csv and DIR/trajectory.mat from `table` (as
/// WriteScenarioOutputs describes) and DIR/summary.json, each atomically: for a run that adds columns
/// of its own (`tiltrotor sitl`: the PWM of every servo output).
void WriteTrajectoryOutputs(const std::filesystem::path& dir, const TrajectoryTable& table,
                            const nlohmann::json& summary);

/// Create `dir` if needed and write DIR/trajectory.csv, DIR/trajectory.mat (MAT v5: one n×1
/// variable per CSV column, `data` = the whole table, `columns` = the names as a cell) and
/// DIR/summary.json, each atomically.
/// `extra` is merged into the summary (e.g. the scenario name).
void WriteScenarioOutputs(const std::filesystem::path& dir, const ScenarioResult& result,
                          const nlohmann::json& extra = nlohmann::json::object());

}  // namespace tiltrotor
