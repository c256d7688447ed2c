// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 14 "nothing crashes, hangs, lies or loses a result", at the command line: every count a run
// derives from user numbers is refused above its bound (docs/limits.md) at once, with exit 2, the
// file:line and key (or the flag), the value, the count and the bound, and nothing written; output
// directories that cannot hold results are input errors (exit 2); .mat files are reproducible.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <regex>
#include <thread>

#include "cli_support.hpp"

extern char** environ;

namespace tiltrotor {
namespace {

using namespace test;  // NOLINT: test helpers

const std::string kVehicle = std::string(TILTROTOR_SOURCE_DIR) + "/configs/vehicles/tt1.yaml";
const std::string kLqr = std::string(TILTROTOR_SOURCE_DIR) + "/configs/controllers/lqr.yaml";

/// A CLI run and the CPU time it took [s] (user + system of the finished children: unlike the wall
/// time it does not grow when the machine is busy).
std::pair<CliResult, double> TimedCli(const std::string& args) {
  const auto cpu = [] {
    rusage u{};
    ::getrusage(RUSAGE_CHILDREN, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  const double before = cpu();
  CliResult r = Cli(args);
  return {std::move(r), cpu() - before};
}

/// A refused run: exit 2 within 1 s of CPU (a run of the refused size would take hours or all the
/// memory), every `expect` in the message, nothing at `out`.
void ExpectRefused(const std::string& args, const fs::path& out, const std::vector<std::string>& expect) {
  const auto [r, cpu_seconds] = TimedCli(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  for (const std::string& e : expect) EXPECT_NE(r.err.find(e), std::string::npos) << args << "\nmissing: " << e << "\n" << r.err;
  EXPECT_FALSE(fs::exists(out)) << args;
  EXPECT_LT(cpu_seconds, 1.0) << args;
}

/// A scenario file `name` in `dir`: the TT-1 30 m up for `duration_s`, plus `extra` YAML lines.
fs::path WriteScenario(const fs::path& dir, const std::string& name, const std::string& duration_s,
                       const std::string& extra) {
  const fs::path f = dir / name;
  std::ofstream(f) << "vehicle: " << kVehicle << "\nduration_s: " << duration_s << "\ninitial_state: {z: -30}\n"
                   << extra;
  return f;
}

TEST(CliLimits, FlagsThatWouldOverflowOrHangAreRefusedAtOnce) {
  const fs::path d = Scratch(), out = d / "out";
  const std::string sim = "simulate configs/scenarios/tt1-open-loop.yaml -o '" + out.string() + "' ";
  // --duration 1e19 segfaulted (the sample count overflowed a long); the others ran for days or ate the memory.
  ExpectRefused(sim + "--duration 1e19", out,
                {"simulate: --duration 1e+19: input_rate: the command rate 500 Hz gives 5e+21 command updates over the "
                 "duration 1e+19 s; the limit is 1e+09"});
  ExpectRefused(sim + "--duration 1e15", out, {"--duration 1e+15", "5e+17 command updates", "the limit is 1e+09"});
  ExpectRefused(sim + "--output-rate 1e12", out,
                {"simulate: --output-rate 1e+12: output_rate: the output rate 1e+12 Hz gives 6e+12 output samples over "
                 "the duration 6 s; the limit is 1e+06"});
  ExpectRefused(sim + "--dt 1e-12", out,
                {"simulate: --dt 1e-12: integrator.dt: the step 1e-12 s gives 6e+12 integrator steps", "limit is 1e+09"});
  // --dt 1e-300 ran one step per input interval and said "completed" (EqualSteps' count overflowed).
  ExpectRefused(sim + "--dt 1e-300", out, {"--dt 1e-300", "6e+300 integrator steps", "limit is 1e+09"});
  ExpectRefused(sim + "--integrator successive-linearization --linearization-rate 1e15", out,
                {"--linearization-rate 1e+15", "6e+15 linearizations", "limit is 1e+09"});
  ExpectRefused(sim + "--input-rate 1e9", out, {"--input-rate 1e+09", "6e+09 command updates"});
  // Just under the bounds the same flags run (the bound is on the count, not on the number).
  const CliResult ok = Cli(sim + "--duration 0.5 --output-rate 1e5 -q");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(CsvRows(out / "trajectory.csv").size(), 50001u);
}

TEST(CliLimits, FileKeysThatWouldOverflowOrHangAreRefusedAtTheirKey) {
  const fs::path d = Scratch(), out = d / "out";
  struct Case {
    std::string name, duration, extra;
    std::vector<std::string> expect;
  };
  const std::string control = "control:\n  reference: {type: setpoint, position_m: [0, 0, -30]}\n";
  const fs::path ctrl = d / "fast.yaml";
  std::ofstream(ctrl) << "type: lqr\nrate_hz: 1e9\n";
  const std::vector<Case> cases{
      // A count over its bound whose rate was not given is reported at the duration.
      {"long.yaml", "1e17", "",
       {"long.yaml:2:13: key 'duration_s': value 1e17 is invalid: the command rate 500 Hz gives 5e+19 command updates",
        "the limit is 1e+09"}},
      {"samples.yaml", "1e5", "output: {rate_hz: 1e3}\n",
       {"samples.yaml:4:19: key 'output.rate_hz': value 1e3 is invalid: the output rate 1000 Hz gives 1e+08 output "
        "samples over the duration 100000 s; the limit is 1e+06"}},
      {"tiny-step.yaml", "6", "integrator: {dt_s: 1e-30}\n",
       {"tiny-step.yaml:4:20: key 'integrator.dt_s': value 1e-30 is invalid: the step 1e-30 s gives 6e+30 integrator "
        "steps"}},
      {"linearizations.yaml", "6", "integrator: {type: successive-linearization, linearization_rate_hz: 1e15}\n",
       {"key 'integrator.linearization_rate_hz': value 1e15 is invalid", "6e+15 linearizations", "limit is 1e+09"}},
      {"inputs.yaml", "10", "inputs: {rate_hz: 1e9}\n",
       {"inputs.yaml:4:19: key 'inputs.rate_hz'", "1e+10 command updates"}},
      {"controller-inline.yaml", "10", control + "  controller: {type: lqr, rate_hz: 1e9}\n",
       {"key 'control.controller.rate_hz': value 1e+09 is invalid: the command rate 1e+09 Hz gives 1e+10 command "
        "updates over the duration 10 s; the limit is 1e+09"}},
      {"controller-file.yaml", "10", control + "  controller: " + ctrl.string() + "\n",
       {"fast.yaml:2:10: key 'rate_hz': value 1e+09 is invalid", "1e+10 command updates"}},
      // std::bad_alloc, no key named: the delay buffer holds one state per control period.
      {"delay.yaml", "10", control + "  controller: " + kLqr + "\n  sensor: {delay_steps: 1000000000}\n",
       {"delay.yaml:7:25: key 'control.sensor.delay_steps': value 1000000000 is out of range: expected a whole number "
        "of control periods in [0, 1000000]"}},
      // The cap named a C++ field ("WindField duration × WindParams.turbulence.sample_rate").
      {"turbulence.yaml", "1e4", "wind:\n  turbulence: {intensity: light, sample_rate_hz: 1e5}\n",
       {"turbulence.yaml:5:50: key 'wind.turbulence.sample_rate_hz': value 1e5 is invalid: the turbulence sample "
        "rate 100000 Hz gives 1e+09 turbulence samples over the duration 10000 s; the limit is 1e+08"}},
  };
  for (const Case& c : cases) {
    const fs::path f = WriteScenario(d, c.name, c.duration, c.extra);
    ExpectRefused(fmt::format("simulate '{}' -o '{}'", f.string(), out.string()), out, c.expect);
  }
}

TEST(CliLimits, DerivedVehicleQuantitiesMustBeFinite) {
  const fs::path d = Scratch(), out = d / "out";
  // mass_kg: 1e308 was accepted and the hover trim came out NaN: the weight m g overflows.
  std::string vehicle = Slurp(kVehicle);
  const std::regex mass("mass_kg: [0-9.]+");
  ASSERT_TRUE(std::regex_search(vehicle, mass));
  std::ofstream(d / "heavy.yaml") << std::regex_replace(vehicle, mass, "mass_kg: 1e308");
  ExpectRefused(fmt::format("simulate --vehicle '{}' --state=0,0,-30,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0 "
                            "--duration 1 -o '{}'", (d / "heavy.yaml").string(), out.string()),
                out, {"heavy.yaml:", "key 'mass_kg': value 1e308 is invalid: value 1e+308 kg gives a weight m g0 = inf N"});
  ExpectRefused(fmt::format("trim --vehicle '{}'", (d / "heavy.yaml").string()), out, {"key 'mass_kg'", "inf N"});
}

TEST(CliLimits, OutputDirectoriesThatCannotHoldResultsAreInputErrors) {
  const fs::path d = Scratch();
  const fs::path file = d / "a-file";
  std::ofstream(file) << "keep me\n";
  const std::string sim = "simulate configs/scenarios/tt1-open-loop.yaml -q -o ";
  struct Case {
    std::string output, expect;
  };
  const std::vector<Case> cases{
      {"''", "output directory '': the path is empty: choose another output directory (-o DIR)"},
      {fmt::format("'{}'", file.string()), fmt::format("output directory '{}': it is a file, not a directory", file.string())},
      {fmt::format("'{}'", (file / "sub").string()), fmt::format("'{}' is a file, not a directory", file.string())},
      {"/proc/tiltrotor-out", "output directory '/proc/tiltrotor-out': '/proc' is on a virtual file system"},
  };
  for (const Case& c : cases) {
    for (const std::string& command : std::vector<std::string>{
             sim, "sweep configs/campaigns/tt1-open-loop-sweep.yaml --runs 2 -q -o ",
          "evaluate --controllers lqr --scenarios hover-recovery-roll30 -q -o "}) {
      const auto [r, cpu_seconds] = TimedCli(command + c.output);
      EXPECT_EQ(r.code, 2) << command << c.output << "\n" << r.err;  // was 1, a raw `filesystem error`
      EXPECT_NE(r.err.find(c.expect), std::string::npos) << command << c.output << "\n" << r.err;
      EXPECT_LT(cpu_seconds, 1.0) << "refused before the runs";
    }
  }
  EXPECT_EQ(Slurp(file), "keep me\n");
}

TEST(CliLimits, AReferencedPathThatIsADirectoryIsNamedSo) {
  const fs::path d = Scratch(), out = d / "out";
  fs::create_directories(d / "vehicle.yaml");
  fs::create_directories(d / "ctrl.yaml");
  const fs::path v = d / "v.yaml", c = d / "c.yaml";
  std::ofstream(v) << "vehicle: vehicle.yaml\nduration_s: 1\n";
  std::ofstream(c) << "vehicle: " << kVehicle << "\nduration_s: 1\ncontrol:\n  controller: ctrl.yaml\n"
                   << "  reference: {type: setpoint, position_m: [0, 0, -30]}\n";
  ExpectRefused(fmt::format("simulate '{}' -o '{}'", v.string(), out.string()), out,
                {fmt::format("v.yaml:1:10: key 'vehicle': value vehicle.yaml names the vehicle file '{}', which is a "
                             "directory, not a file", (d / "vehicle.yaml").string())});
  ExpectRefused(fmt::format("simulate '{}' -o '{}'", c.string(), out.string()), out,
                {fmt::format("c.yaml:4:15: key 'control.controller': value ctrl.yaml names the controller file '{}', "
                             "which is a directory, not a file", (d / "ctrl.yaml").string())});
}

TEST(CliLimits, DeepNestingIsNamedAsSuch) {
  const fs::path d = Scratch(), out = d / "out";
  // 200 000 nested lists: yaml-cpp stops at its depth limit and said "malformed YAML: bad file".
  std::ofstream(d / "deep.yaml") << "vehicle: " << std::string(200000, '[') << std::string(200000, ']') << "\n";
  ExpectRefused(fmt::format("simulate '{}' -o '{}'", (d / "deep.yaml").string(), out.string()), out,
                {"deep.yaml:1:", "malformed YAML: lists or mappings nest deeper than ", " levels here (the YAML reader's limit)"});
}

TEST(CliLimits, AnInterruptWritesWhatWasComputed) {
  const fs::path out = Scratch() / "out";
  // 20000 s of closed-loop flight (about 20 s of CPU), interrupted after 1 s.
  const std::string scenario = std::string(TILTROTOR_SOURCE_DIR) + "/configs/scenarios/hover-recovery-roll30.yaml";
  const std::string out_s = out.string();
  std::vector<const char*> argv{TILTROTOR_CLI, "simulate", scenario.c_str(), "--duration", "20000", "--output-rate", "10", "-q", "-o",
                                out_s.c_str(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, TILTROTOR_CLI, nullptr, nullptr, const_cast<char**>(argv.data()), environ), 0);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of ending the run";
  EXPECT_EQ(WEXITSTATUS(status), 1);  // a run that ended early, with its data
  const nlohmann::json summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_NE(summary["reason"].get<std::string>().find("interrupted at t = "), std::string::npos) << summary["reason"];
  const double t_final = summary["t_final"].get<double>();
  EXPECT_GT(t_final, 0.0);
  EXPECT_LT(t_final, 20000.0);
  const auto rows = CsvRows(out / "trajectory.csv");
  ASSERT_EQ(rows.size(), summary["samples"].get<std::size_t>());
  EXPECT_NEAR(rows.back()[0], t_final, 1e-9);  // the log ends where the run stopped
  EXPECT_TRUE(fs::exists(out / "trajectory.mat"));
}

TEST(CliLimits, MatFilesAreByteIdenticalWithSourceDateEpoch) {
  const fs::path d = Scratch();
  for (const char* run : {"a", "b"}) {
    const CliResult r = Shell(fmt::format("SOURCE_DATE_EPOCH=1700000000 '{}' simulate configs/scenarios/tt1-open-loop.yaml "
                                          "--duration 0.2 -q -o '{}'", TILTROTOR_CLI, (d / run).string()));
    ASSERT_EQ(r.code, 0) << r.err;
    if (std::string(run) == "a") std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // another second
  }
  const std::string a = Slurp(d / "a" / "trajectory.mat"), b = Slurp(d / "b" / "trajectory.mat");
  ASSERT_GT(a.size(), 128u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(Slurp(d / "a" / "trajectory.csv"), Slurp(d / "b" / "trajectory.csv"));
  EXPECT_NE(a.substr(0, 116).find("on Tue Nov 14 22:13:20 2023 UTC"), std::string::npos) << a.substr(0, 116);
  // Not a number of seconds: refused, naming the variable.
  const CliResult bad = Shell(fmt::format("SOURCE_DATE_EPOCH=yesterday '{}' simulate configs/scenarios/tt1-open-loop.yaml "
                                          "--duration 0.2 -q -o '{}'", TILTROTOR_CLI, (d / "c").string()));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("SOURCE_DATE_EPOCH 'yesterday' is not a whole number of seconds"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(d / "c"));
}

}  // namespace
}  // namespace tiltrotor
