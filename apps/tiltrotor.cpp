// SPDX-License-Identifier: GPL-3.0-or-later
// The `tiltrotor` command-line tool: parse, load, run, write. Each subcommand is one file in
// apps/commands/. Exit codes: 0 success, 1 a run that did not complete (ground impact, NaN,
// limits) or an unexpected failure, 2 bad input.
#include <iostream>
#include <vector>

#include "commands/common.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/mat.hpp"
#include "tiltrotor/io/provenance.hpp"

int main(int argc, char** argv) {
  using namespace tiltrotor;
  CLI::App app{"tiltrotor: model, simulate, analyse and control tilt-rotor drones"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tiltrotor " + Version() + " (" + BuildId() + ")");
  SetCommandLine(std::vector<std::string>(argv, argv + argc));
  const std::vector<cli::Command> commands{cli::RegisterSimulate(app), cli::RegisterRhs(app), cli::RegisterLinearize(app),
                                          cli::RegisterAnalyze(app), cli::RegisterTrim(app), cli::RegisterCorridor(app),
                                          cli::RegisterEvaluate(app),
                                          cli::RegisterPlot(app), cli::RegisterReport(app), cli::RegisterSweep(app),
                                          cli::RegisterSweepMerge(app), cli::RegisterSitl(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    (void)MatHeaderText();  // an invalid SOURCE_DATE_EPOCH is refused before anything runs
    for (const cli::Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const cli::UsageError& e) {
    std::cerr << "tiltrotor: error: " << e.what() << "\n";
    return 2;
  } catch (const ConfigError& e) {
    std::cerr << "tiltrotor: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {  // includes ParameterError
    std::cerr << "tiltrotor: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tiltrotor: run failed: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
