// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor evaluate`: every controller × every closed-loop scenario → DIR/evaluation.{csv,mat,md}.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "common.hpp"
#include "progress.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/evaluation.hpp"
#include "tiltrotor/io/output.hpp"

namespace tiltrotor::cli {
namespace {

namespace fs = std::filesystem;

struct EvaluateArgs {
  /// The directories: given, or empty for the default (DefaultConfigDirectory).
  std::string controllers, scenarios, controllers_dir, scenarios_dir, output_dir;
  bool runs = false;
  bool quiet = false;
};

/// The YAML files of `dir` by stem, sorted.
std::map<std::string, fs::path> YamlFiles(const std::string& dir, const char* flag) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UsageError(fmt::format("evaluate: {} '{}' is not a directory", flag, dir));
  std::map<std::string, fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files[e.path().stem().string()] = e.path();
  return files;
}

/// The names selected by a comma list (all if empty); unknown names are a usage error listing the valid ones.
std::vector<std::string> Select(const std::map<std::string, fs::path>& files, const std::string& list,
                                const char* what, const char* dir) {
  std::vector<std::string> names;
  if (list.empty()) {
    for (const auto& [name, path] : files) names.push_back(name);
    return names;
  }
  std::string valid;
  for (const auto& [name, path] : files) valid += (valid.empty() ? "" : ", ") + name;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, end - start);
    if (!files.count(name))
      throw UsageError(fmt::format("evaluate: unknown {} '{}' (no {}/{}.yaml); valid: {}", what, name, dir, name, valid));
    names.push_back(name);
    start = end + 1;
  }
  return names;
}

/// `given`, or the default configs/SUB (saying so when it is the installed one).
std::string Directory(const std::string& given, const std::string& sub, const char* flag, bool quiet) {
  if (!given.empty()) return given;
  bool installed = false;
  const auto dir = DefaultConfigDirectory(sub, &installed);
  if (!dir)
    throw UsageError(fmt::format("evaluate: no configs/{} in the working directory and none installed beside the CLI "
                                 "(PREFIX/share/tiltrotor/configs/{}): give {} DIR",
                                 sub, sub, flag));
  if (installed && !quiet) std::cerr << fmt::format("evaluate: using the installed {} in {}\n", sub, dir->string());
  return dir->string();
}

int RunEvaluate(EvaluateArgs a) {
  a.controllers_dir = Directory(a.controllers_dir, "controllers", "--controllers-dir", a.quiet);
  a.scenarios_dir = Directory(a.scenarios_dir, "scenarios", "--scenarios-dir", a.quiet);
  const auto controller_files = YamlFiles(a.controllers_dir, "--controllers-dir");
  const auto scenario_files = YamlFiles(a.scenarios_dir, "--scenarios-dir");
  const std::vector<std::string> controllers =
      Select(controller_files, a.controllers, "controller", a.controllers_dir.c_str());
  std::vector<std::string> scenario_names = Select(scenario_files, a.scenarios, "scenario", a.scenarios_dir.c_str());

  std::vector<ControllerConfig> configs;
  for (const std::string& c : controllers) configs.push_back(LoadController(controller_files.at(c)));
  std::vector<Scenario> scenarios;
  for (const std::string& s : scenario_names) {
    Scenario sc = LoadScenario(scenario_files.at(s));
    if (!sc.control) {
      if (!a.scenarios.empty())
        throw UsageError(fmt::format("evaluate: scenario '{}' is open loop (no 'control:' section)", s));
      continue;  // the default selection skips open-loop scenarios
    }
    sc.name = s;  // rows are named after their files
    scenarios.push_back(std::move(sc));
  }
  if (scenarios.empty()) throw UsageError(fmt::format("evaluate: no closed-loop scenario in '{}'", a.scenarios_dir));
  CheckOutputDirectory(a.output_dir);

  // The pairs to fly: a scenario with `control.evaluate_with` only with the controllers it names; in
  // the default controller selection, one that needs a wing only on a vehicle with one (named with
  // --controllers, it is flown, and a wingless vehicle is its error row).
  const auto needs_wing = [&](const ControllerConfig& c) {
    const auto& types = ControllerTypes();
    const auto t = std::find_if(types.begin(), types.end(), [&](const ControllerType& x) { return x.name == c.type; });
    return t != types.end() && t->needs_wing;
  };
  const auto flies = [&](std::size_t c, const Scenario& s) {
    const auto& with = s.control->evaluate_with;
    if (!with.empty()) return std::find(with.begin(), with.end(), controllers[c]) != with.end();
    return !a.controllers.empty() || !needs_wing(configs[c]) || HasWingAndElevons(s.vehicle);
  };
  long pairs = 0;
  std::erase_if(scenarios, [&](const Scenario& s) {
    long n = 0;
    for (std::size_t c = 0; c < configs.size(); ++c) n += flies(c, s);
    if (n == 0 && !a.scenarios.empty())
      throw UsageError(fmt::format("evaluate: scenario '{}' is flown only by {} (its control.evaluate_with), none of "
                                   "them selected",
                                   s.name, fmt::join(s.control->evaluate_with, ", ")));
    pairs += n;
    return n == 0;  // the default selection skips it, as it skips open-loop scenarios
  });
  if (scenarios.empty())
    throw UsageError(fmt::format("evaluate: no scenario in '{}' is flown by the selected controllers", a.scenarios_dir));
  std::vector<EvaluationRow> rows;
  Progress progress(pairs, "runs", a.quiet);
  for (std::size_t ci = 0; ci < configs.size(); ++ci)
    for (const Scenario& s : scenarios) {
      if (!flies(ci, s)) continue;
      const ControllerConfig& c = configs[ci];
      ScenarioResult result;
      rows.push_back(EvaluateScenario(s, c, a.runs ? &result : nullptr));
      if (a.runs && rows.back().status != "error")
        WriteScenarioOutputs(fs::path(a.output_dir) / "runs" / c.name / s.name, result, ScenarioDescriptionJson(s));
      progress.Step(fmt::format("{} / {}: {}", c.name, s.name, rows.back().metrics.stable ? "stable" : "not stable"));
    }
  progress.Finish();
  WriteEvaluation(a.output_dir, rows);
  if (!a.quiet) {
    const long stable = std::count_if(rows.begin(), rows.end(), [](const EvaluationRow& r) { return r.metrics.stable; });
    std::cout << fmt::format("{} of {} runs stable; wrote {}/evaluation.md, evaluation.csv and evaluation.mat\n", stable,
                             rows.size(), a.output_dir);
  }
  // Exit codes (README): 2 if a row is an error (a controller or scenario that cannot be built, or a
  // run that threw: the table is written and says so), 1 if a run ended early, else 0.
  const auto error = std::find_if(rows.begin(), rows.end(), [](const EvaluationRow& r) { return r.status == "error"; });
  if (error != rows.end()) {
    const auto n = std::count_if(rows.begin(), rows.end(), [](const EvaluationRow& r) { return r.status == "error"; });
    std::cerr << fmt::format("tiltrotor: evaluate: {} of {} rows are errors (NaN metrics, status error), the first: "
                             "{} / {}: {}\n",
                             n, rows.size(), error->controller, error->scenario, error->error);
    return 2;
  }
  const bool early = std::any_of(rows.begin(), rows.end(), [](const EvaluationRow& r) { return r.status != "completed"; });
  return early ? 1 : 0;
}

}  // namespace

Command RegisterEvaluate(CLI::App& parent) {
  auto a = std::make_shared<EvaluateArgs>();
  CLI::App* ev = parent.add_subcommand(
      "evaluate", "Run controllers x closed-loop scenarios and tabulate the metrics (evaluation.csv, .mat, .md)");
  ev->add_option("-o,--output", a->output_dir, "Output directory")->required();
  ev->add_option("--controllers", a->controllers,
                 "Comma-separated controller names (files NAME.yaml in --controllers-dir; default: all)");
  ev->add_option("--scenarios", a->scenarios,
                 "Comma-separated scenario names (files NAME.yaml in --scenarios-dir; default: all closed-loop ones)");
  ev->add_option("--controllers-dir", a->controllers_dir,
                 "Directory of controller files (default: ./configs/controllers, else the installed "
                 "PREFIX/share/tiltrotor/configs/controllers)");
  ev->add_option("--scenarios-dir", a->scenarios_dir,
                 "Directory of scenario files (default: ./configs/scenarios, else the installed one)");
  ev->add_flag("--runs", a->runs, "Also write every run's trajectory.csv and summary.json to DIR/runs/CONTROLLER/SCENARIO/");
  ev->add_flag("-q,--quiet", a->quiet, "No progress and no summary line");
  return {ev, [a] { return RunEvaluate(*a); }};
}

}  // namespace tiltrotor::cli
