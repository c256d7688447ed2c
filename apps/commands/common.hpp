// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared pieces of the `tiltrotor` subcommands: each command lives in one file under apps/commands/
// and registers itself with Register<Name>(CLI::App&), returning the function that runs it.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "tiltrotor/model/model.hpp"

namespace tiltrotor::cli {

/// A bad command line: reported with exit code 2 (like a ConfigError).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parse "a,b,c" into exactly n finite numbers; `flag` names the option in the message.
Eigen::VectorXd ParseVector(const std::string& flag, const std::string& text, int n);
/// Parse one value per actuator channel of `layout` (SI: rad/s, rad); a wrong count names the channels.
InputVector<double> ParseInputs(const std::string& flag, const std::string& text, const ActuatorLayout& layout);

/// A linearization point named on the command line (`--at`): the level hover trim ("trim") or a
/// forward-flight trim of a winged vehicle ("airplane", "min-power", "corridor"; VTOL_SPEC §5) at
/// `airspeed` [m/s] (and the collective tilt `tilt_deg` for "corridor").
struct TrimPoint {
  Vector12<double> x;
  InputVector<double> u;
  std::string description;  ///< e.g. "airplane trim at 16 m/s"
};
/// Throws UsageError for an inconsistent request and std::runtime_error if the trim is not feasible.
TrimPoint ResolveTrimPoint(const Model<double>& model, const std::string& at, double airspeed,
                           const std::optional<double>& tilt_deg, double yaw_deg);
/// The `--at` names ResolveTrimPoint takes.
inline const std::vector<std::string> kTrimPointNames{"trim", "airplane", "min-power", "corridor"};

/// The installed data directory PREFIX/share/tiltrotor of this executable (PREFIX/bin/tiltrotor),
/// if it exists: the configs/, the plot script.
std::optional<std::filesystem::path> InstalledDataDirectory();
/// A default directory of shipped configuration files, configs/SUB ("controllers", "scenarios"):
/// ./configs/SUB when the working directory has one (the source tree, or a project of one's own),
/// else the installed PREFIX/share/tiltrotor/configs/SUB. `installed` says which; nullopt: neither.
std::optional<std::filesystem::path> DefaultConfigDirectory(const std::string& sub, bool* installed = nullptr);

/// A registered subcommand: the CLI11 app and the function that runs it (returns the exit code).
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command RegisterSimulate(CLI::App& parent);
Command RegisterRhs(CLI::App& parent);
Command RegisterLinearize(CLI::App& parent);
Command RegisterAnalyze(CLI::App& parent);
Command RegisterTrim(CLI::App& parent);
Command RegisterCorridor(CLI::App& parent);
Command RegisterEvaluate(CLI::App& parent);
Command RegisterPlot(CLI::App& parent);
Command RegisterReport(CLI::App& parent);
Command RegisterSweep(CLI::App& parent);
Command RegisterSweepMerge(CLI::App& parent);
Command RegisterSitl(CLI::App& parent);
Command RegisterSchema(CLI::App& parent);
Command RegisterCompletion(CLI::App& parent);

}  // namespace tiltrotor::cli
