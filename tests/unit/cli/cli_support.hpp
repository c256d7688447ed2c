// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers of the CLI tests: run the built `tiltrotor` binary, read what it wrote.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tiltrotor::test {

namespace fs = std::filesystem;

/// Exit code and captured output of one CLI run.
struct CliResult {
  int code;
  std::string out, err;
};

inline std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The scratch root of this build's CLI tests: one per build tree, so that two test suites running
/// at once (e.g. the sanitizer build's beside the normal one) never share a directory.
inline fs::path ScratchRoot() {
  return fs::temp_directory_path() / fmt::format("tiltrotor-cli-tests-{:016x}", std::hash<std::string>{}(TILTROTOR_CLI));
}

/// A fresh, empty scratch directory per test.
inline fs::path Scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = ScratchRoot() / (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Run a shell command from the source directory (so relative config paths work).
inline CliResult Shell(const std::string& command) {
  const fs::path d = ScratchRoot();
  fs::create_directories(d);
  const fs::path out = d / fmt::format("stdout-{}", ::getpid()), err = d / fmt::format("stderr-{}", ::getpid());
  const std::string cmd =
      fmt::format("cd '{}' && {{ {} ; }} >'{}' 2>'{}'", TILTROTOR_SOURCE_DIR, command, out.string(), err.string());
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, Slurp(out), Slurp(err)};
}

/// Run `tiltrotor ARGS` from the source directory.
inline CliResult Cli(const std::string& args) { return Shell(fmt::format("'{}' {}", TILTROTOR_CLI, args)); }

inline std::vector<std::string> CsvHeader(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, item;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream ss(line);
  while (std::getline(ss, item, ',')) cols.push_back(item);
  return cols;
}

inline std::vector<std::vector<double>> CsvRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, item;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    while (std::getline(ss, item, ',')) r.push_back(std::stod(item));
    rows.push_back(r);
  }
  return rows;
}

}  // namespace tiltrotor::test
