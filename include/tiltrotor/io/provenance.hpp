// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Where a result came from (docs/outputs.md "Provenance"): the tiltrotor version, its build and git
/// commit, the command line and working directory, and the configuration the run used — every
/// parameter with its defaults filled in (SI units, the field names of the C++ structs) and the
/// configuration files as they were read. summary.json, evaluation.{md,mat}, aggregate.{json,md}
/// and campaign.json record it.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tiltrotor/control/scenario.hpp"

namespace tiltrotor {

/// This build of tiltrotor: version, compiler, build type, -march=native or not and the git commit
/// at configure time, e.g. "tiltrotor 0.1.0 GNU 12.2.0 Release native 06a28bb". Results of two
/// builds may differ in the last bits, so sweep-merge does not merge their shards.
const std::string& BuildId();
/// The tiltrotor version (CMake's project version, e.g. "0.1.0").
const std::string& Version();
/// The git commit the library was configured from (12 hex digits), or "no-git" outside a checkout.
const std::string& GitCommit();

/// The command line recorded in provenance (the CLI sets its argv; the Python module sys.argv).
/// Empty until set.
void SetCommandLine(std::vector<std::string> arguments);
std::vector<std::string> CommandLine();

/// {"tiltrotor": {"version", "build", "git_commit"}, "command_line": [...], "working_directory"}.
nlohmann::json ProvenanceJson();

/// A Markdown footer of a ProvenanceJson(): "Written by tiltrotor VERSION (commit C) in DIR: `COMMAND`".
std::string ProvenanceMarkdown(const nlohmann::json& provenance);

/// What the scenario's run used: its vehicle, environment, wind, initial conditions, options and
/// (closed loop) controller with every option it read (given or defaulted), sensor, model mismatch
/// and metric thresholds; SI units throughout (rad, m, s, kg), keyed by the C++ field names of
/// include/tiltrotor/model/params.hpp and friends. The reference and an open-loop schedule are in
/// the source files ("files": path and text of each file the scenario was loaded from).
nlohmann::json ScenarioConfigurationJson(const Scenario& scenario);

/// A vehicle as JSON: every field of VehicleParams (SI, the field names), as "configuration.vehicle".
nlohmann::json VehicleJson(const VehicleParams& vehicle);
/// The inverse of VehicleJson, validated (Python's pickling of a Vehicle). Throws std::invalid_argument
/// (a missing or mistyped field) or ParameterError.
VehicleParams VehicleFromJson(const nlohmann::json& json);

/// ProvenanceJson() with "configuration": ScenarioConfigurationJson(scenario).
nlohmann::json ScenarioProvenanceJson(const Scenario& scenario);

}  // namespace tiltrotor
