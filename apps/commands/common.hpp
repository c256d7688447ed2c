// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared pieces of the `tiltrotor` subcommands: each command lives in one file under apps/commands/
// and registers itself with Register<Name>(CLI::App&), returning the function that runs it.
#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace tiltrotor::cli {

/// A bad command line: reported with exit code 2 (like a ConfigError).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parse "a,b,c" into exactly n finite numbers; `flag` names the option in the message.
Eigen::VectorXd ParseVector(const std::string& flag, const std::string& text, int n);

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
Command RegisterEvaluate(CLI::App& parent);
Command RegisterPlot(CLI::App& parent);
Command RegisterReport(CLI::App& parent);
Command RegisterSweep(CLI::App& parent);
Command RegisterSweepMerge(CLI::App& parent);

}  // namespace tiltrotor::cli
