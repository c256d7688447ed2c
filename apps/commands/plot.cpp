// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor plot DIR`: PNG and SVG figures of a run directory (trajectory.csv) or of a conversion
// corridor (corridor.json, from `tiltrotor corridor -o DIR`), drawn by the matplotlib script tiltrotor_plot.py (scripts/ in the source tree, share/tiltrotor/ when
// installed) run with /usr/bin/python3. Exit codes as the other commands: 2 bad input, 1 failure.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common.hpp"

namespace tiltrotor::cli {
namespace {

struct PlotArgs {
  std::string dir, output;
  bool quiet = false;
};

/// TILTROTOR_PLOT_SCRIPT if set; else the installed copy beside the executable
/// (PREFIX/bin/../share/tiltrotor/); else the source tree's scripts/tiltrotor_plot.py.
std::filesystem::path PlotScript() {
  if (const char* env = std::getenv("TILTROTOR_PLOT_SCRIPT")) return env;
  std::error_code ec;
  if (const auto data = InstalledDataDirectory())
    if (std::filesystem::is_regular_file(*data / "tiltrotor_plot.py", ec)) return *data / "tiltrotor_plot.py";
  return TILTROTOR_PLOT_SCRIPT_SOURCE;
}

int RunPlot(const PlotArgs& a) {
  std::error_code ec;
  constexpr const char* kExpected =
      "expected a run directory from `tiltrotor simulate -o DIR` or `tiltrotor corridor -o DIR`";
  if (!std::filesystem::is_directory(a.dir, ec))
    throw UsageError(fmt::format("plot: '{}' is not a directory ({})", a.dir, kExpected));
  const std::filesystem::path dir(a.dir);
  if (!std::filesystem::is_regular_file(dir / "trajectory.csv", ec) && !std::filesystem::is_regular_file(dir / "corridor.json", ec))
    throw UsageError(fmt::format("plot: '{}' has no trajectory.csv and no corridor.json ({})", a.dir, kExpected));
  const char* env_python = std::getenv("TILTROTOR_PYTHON");
  const std::string python = env_python ? env_python : "/usr/bin/python3";
  const std::filesystem::path script = PlotScript();
  if (!std::filesystem::is_regular_file(python, ec))
    throw std::runtime_error(fmt::format("plot needs Python 3 with matplotlib: '{}' does not exist (set TILTROTOR_PYTHON)", python));
  if (!std::filesystem::is_regular_file(script, ec))
    throw std::runtime_error(fmt::format("the plot script '{}' does not exist (set TILTROTOR_PLOT_SCRIPT)", script.string()));

  std::vector<std::string> args{python, script.string(), a.dir};
  if (!a.output.empty()) args.insert(args.end(), {"-o", a.output});
  if (a.quiet) args.emplace_back("-q");
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("plot: cannot start Python (fork failed)");
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("plot: waitpid failed");
  if (!WIFEXITED(status)) throw std::runtime_error(fmt::format("plot: {} was killed by signal {}", script.string(), WTERMSIG(status)));
  const int code = WEXITSTATUS(status);
  if (code == 127) throw std::runtime_error(fmt::format("plot: cannot run '{}'", python));
  return code == 0 ? 0 : (code == 2 ? 2 : 1);  // the script reports its own errors on stderr
}

}  // namespace

Command RegisterPlot(CLI::App& parent) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* plot = parent.add_subcommand(
      "plot", "PNG and SVG figures of a run directory (position, velocity, attitude, rates, actuators, air data, "
              "moments, 3D path) or of a conversion corridor");
  plot->add_option("dir", a->dir,
                   "Run directory with trajectory.csv (from `tiltrotor simulate -o DIR`) and/or corridor.json (from "
                   "`tiltrotor corridor -o DIR`)")
      ->required();
  plot->add_option("-o,--output", a->output, "Directory for the figures (default DIR/plots)");
  plot->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return {plot, [a] { return RunPlot(*a); }};
}

}  // namespace tiltrotor::cli
