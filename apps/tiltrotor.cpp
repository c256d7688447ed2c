// SPDX-License-Identifier: GPL-3.0-or-later
// The `tiltrotor` command-line tool: parse, load, run, write. Each subcommand is one file in
// apps/commands/. Exit codes: 0 success, 1 a run that did not complete (ground impact, NaN,
// limits) or an unexpected failure, 2 bad input.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <string_view>
#include <vector>

#include "commands/common.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/mat.hpp"
#include "tiltrotor/io/provenance.hpp"
#include "tiltrotor/util/suggest.hpp"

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
                                          cli::RegisterSweepMerge(app), cli::RegisterSitl(app), cli::RegisterSchema(app),
                                          cli::RegisterCompletion(app)};
  // A mistyped subcommand: name it and the closest one (CLI11 would only say one is required).
  if (argc >= 2 && argv[1][0] != '-') {
    std::vector<std::string_view> names;
    for (const cli::Command& c : commands) names.push_back(c.app->get_name());
    const std::string_view given = argv[1];
    if (std::find(names.begin(), names.end(), given) == names.end()) {
      const auto best = Suggest(given, names);
      std::cerr << "tiltrotor: error: unknown command '" << given << "'"
                << (best ? " (did you mean '" + std::string(*best) + "'?)" : std::string()) << "; the commands are "
                << fmt::format("{}", fmt::join(names, ", ")) << " (tiltrotor --help)\n";
      return 2;
    }
  }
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
