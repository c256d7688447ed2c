// SPDX-License-Identifier: GPL-3.0-or-later
// Smoke and contract tests of the `tiltrotor` command-line tool: every command, every shipped
// scenario, exit codes, outputs, and bad input leaving nothing behind.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../test_support.hpp"
#include "cli_support.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/provenance.hpp"

namespace tiltrotor {
namespace {

using namespace test;  // NOLINT: test helpers

const std::vector<std::string> kStateColumns{"t",     "x", "y", "z", "u", "v", "w", "phi",
                                             "theta", "psi", "p", "q", "r"};

/// trajectory.csv's contract: the time and the 12 states, the vehicle's actuator channels (the
/// thesis's five first, then any others, e.g. the elevons eta_l, eta_r), and their commands cmd_*.
void ExpectContract(const fs::path& dir) {
  const std::vector<std::string> h = CsvHeader(dir / "trajectory.csv");
  ASSERT_GE(h.size(), kStateColumns.size() + 10);
  EXPECT_EQ(std::vector<std::string>(h.begin(), h.begin() + 13), kStateColumns);
  std::vector<std::string> channels;
  for (std::size_t i = 13; i < h.size() && h[i].rfind("cmd_", 0) != 0; ++i) channels.push_back(h[i]);
  ASSERT_GE(channels.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(channels.begin(), channels.begin() + 5),
            (std::vector<std::string>{"omega_l", "omega_r", "omega_b", "delta_l", "delta_r"}));
  ASSERT_GE(h.size(), 13 + 2 * channels.size());
  for (std::size_t k = 0; k < channels.size(); ++k) EXPECT_EQ(h[13 + channels.size() + k], "cmd_" + channels[k]);
  const nlohmann::json s = nlohmann::json::parse(Slurp(dir / "summary.json"));
  for (const char* key : {"status", "reason", "t_final", "final_state", "steps", "wall_time_s"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["final_state"].size(), 12u);
  for (const auto& e : fs::directory_iterator(dir))  // no temporaries left behind
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Cli, HelpOnEveryCommand) {
  for (const char* c : {"--help", "simulate --help", "rhs --help"}) {
    const CliResult r = Cli(c);
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c;
  }
  EXPECT_EQ(Cli("").code, 2);
  const CliResult unknown = Cli("frobnicate");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'frobnicate'; the commands are simulate, rhs,"), std::string::npos)
      << unknown.err;
  const CliResult typo = Cli("simulat configs/scenarios/tt1-open-loop.yaml -o x");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("unknown command 'simulat' (did you mean 'simulate'?)"), std::string::npos) << typo.err;
}

TEST(Cli, BashCompletionCompletesCommandsAndEachCommandsOptions) {
  // The generated script, sourced by bash, asked as bash asks it (COMP_WORDS, COMP_CWORD).
  const auto complete = [](const std::string& words, int cword) {
    return Shell(fmt::format("bash -c 'source <(\"{}\" completion bash); COMP_WORDS=({}); COMP_CWORD={}; _tiltrotor; "
                             "echo \"${{COMPREPLY[*]}}\"'",
                             TILTROTOR_CLI, words, cword));
  };
  CliResult r = complete("tiltrotor sw", 1);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "sweep sweep-merge\n");
  r = complete("tiltrotor simulate --out", 2);
  EXPECT_EQ(r.out, "--output --output-rate\n");
  r = complete("tiltrotor sitl --phys", 2);
  EXPECT_EQ(r.out, "--physics-rate\n");
  r = complete("tiltrotor simulate configs/scenarios/tt1-open-l", 2);  // files otherwise
  EXPECT_EQ(r.out, "configs/scenarios/tt1-open-loop.yaml\n");
  EXPECT_EQ(Cli("completion zsh").code, 2);
}

TEST(Cli, EveryShippedScenarioRuns) {
  const fs::path scratch = Scratch();
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(TILTROTOR_SOURCE_DIR) / "configs/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const fs::path out = scratch / e.path().stem();
    const CliResult r = Cli(fmt::format("simulate '{}' -o '{}'", e.path().string(), out.string()));
    EXPECT_EQ(r.code, 0) << e.path() << "\n" << r.err;
    EXPECT_NE(r.out.find("trajectory.csv"), std::string::npos);
    ExpectContract(out);
    EXPECT_EQ(nlohmann::json::parse(Slurp(out / "summary.json"))["status"], "completed") << e.path();
    ++n;
  }
  EXPECT_GE(n, 2);
}

TEST(Cli, SummaryRecordsTheVersionCommandLineAndResolvedConfiguration) {
  const fs::path out = Scratch() / "run";
  const std::string scenario = "configs/scenarios/mismatch-plus20.yaml";
  const CliResult r = Cli(fmt::format("simulate {} --duration 0.5 -q -o '{}'", scenario, out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json p = nlohmann::json::parse(Slurp(out / "summary.json"))["provenance"];
  EXPECT_EQ(p["tiltrotor"]["version"], Version());
  EXPECT_EQ(p["tiltrotor"]["git_commit"], GitCommit());
  EXPECT_EQ(p["tiltrotor"]["build"], BuildId());
  EXPECT_EQ(p["command_line"], nlohmann::json({TILTROTOR_CLI, "simulate", scenario, "--duration", "0.5", "-q", "-o",
                                               out.string()}));
  EXPECT_EQ(fs::path(p["working_directory"].get<std::string>()), fs::path(TILTROTOR_SOURCE_DIR));
  const nlohmann::json& c = p["configuration"];
  // The files as read: the scenario, its vehicle and its controller.
  const fs::path src(TILTROTOR_SOURCE_DIR);
  const std::vector<std::string> files{scenario, "configs/vehicles/tt1.yaml", "configs/controllers/lqr.yaml"};
  ASSERT_EQ(c["files"].size(), files.size()) << c["files"];
  for (std::size_t i = 0; i < files.size(); ++i) {
    EXPECT_EQ(fs::path(c["files"][i]["path"].get<std::string>()).lexically_normal(), files[i]);
    EXPECT_EQ(c["files"][i]["text"], Slurp(src / files[i])) << files[i];
  }
  // Defaults filled in, SI: the command-line duration, the vehicle's numbers, the tilt range in
  // radians, and the controller's options that lqr.yaml leaves at their defaults.
  const Scenario loaded = LoadScenario(src / scenario);
  EXPECT_EQ(c["options"]["duration"], 0.5);
  EXPECT_EQ(c["options"]["integrator"]["type"], "rk4");
  EXPECT_EQ(c["vehicle"]["mass"], loaded.vehicle.mass);
  EXPECT_EQ(c["vehicle"]["tilt"]["delta_max"], loaded.vehicle.tilt.delta_max);
  EXPECT_EQ(c["vehicle"]["rotors"][2]["k_T"], loaded.vehicle.rotors[2].k_T);
  EXPECT_EQ(c["vehicle"]["inertia"][0][2], loaded.vehicle.inertia(0, 2));
  EXPECT_EQ(c["control"]["mismatch"]["mass_scale"], 1.2);
  EXPECT_EQ(c["control"]["controller"]["type"], "lqr");
  EXPECT_EQ(c["control"]["controller"]["options"]["max_position_error_m"], nlohmann::json({1.0, 1.0, 0.5}));
  EXPECT_EQ(c["control"]["controller"]["options"]["position_error_limit_m"], 2.0);
}

TEST(Cli, QuickRunHoldsInputWithoutStepAtStart) {
  const fs::path out = Scratch() / "quick";
  const Model<double> m(LoadVehicle(test::SourcePath("configs/vehicles/tt1.yaml")), {});
  const HoverTrim trim = SolveHoverTrim(m);
  const std::string u = fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", trim.u[0], trim.u[1], trim.u[2],
                                    trim.u[3], trim.u[4]);
  const CliResult r = Cli(fmt::format("simulate --vehicle configs/vehicles/tt1.yaml --state=0,0,-10,0,0,0,0,0,0,0,0,0 "
                                "--input={} --duration 2 --output-rate 50 -o '{}'", u, out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  ExpectContract(out);
  const auto rows = CsvRows(out / "trajectory.csv");
  ASSERT_EQ(rows.size(), 101u);
  for (const auto& row : rows) {
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(row[13 + i], trim.u[i], 1e-9 * (1 + trim.u[i]));  // actual = cmd
    EXPECT_NEAR(row[3], -10.0, 1e-9);  // the trim holds: z stays put
  }
}

TEST(Cli, QuickRunOptionsAndFailedRunExitCode) {
  const fs::path out = Scratch() / "fall";
  const CliResult r = Cli(fmt::format("simulate --vehicle configs/vehicles/spec-example.yaml --state=0,0,-1,0,0,0,0,0,0,0,0,0 "
                                "--input=0,0,0,0,0 --duration 2 --integrator dopri5 --rtol 1e-9 --atol 1e-9 "
                                "--ideal-actuators --wind=1,0,0 --ground-altitude 0 -o '{}'", out.string()));
  EXPECT_EQ(r.code, 1) << r.err;  // ground impact: a failed run, data still written
  ExpectContract(out);
  const nlohmann::json s = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(s["status"], "ground_impact");
  EXPECT_NEAR(s["t_final"].get<double>(), std::sqrt(2 / 9.80665), 0.02);  // drag slows the fall a little
  EXPECT_EQ(s["integrator"], "dopri5");
}

TEST(Cli, RhsMatchesTheLibraryAndReportsEachComponent) {
  const VehicleParams v = LoadVehicle(test::SourcePath("configs/vehicles/tt1.yaml"));
  const Model<double> m(v, {});
  Vector12<double> x;
  x << 1, 2, -30, 3, -0.5, 0.2, 0.1, -0.2, 0.3, 0.4, -0.1, 0.2;
  Vector5d u, ud;
  u << 900, 950, 930, 0.2, -0.1;
  ud << 100, -50, 20, 1.0, -0.5;
  const Eigen::Vector3d wind(2, -1, 0.5);
  const CliResult r = Cli("rhs --vehicle configs/vehicles/tt1.yaml --state=1,2,-30,3,-0.5,0.2,0.1,-0.2,0.3,0.4,-0.1,0.2 "
                    "--input=900,950,930,0.2,-0.1 --input-rate=100,-50,20,1.0,-0.5 --wind=2,-1,0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const Vector12<double> f = m.EulerDerivative(x, u, ud, wind);
  ASSERT_EQ(j["xdot"].size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(j["xdot"][i].get<double>(), f[i]) << i;
  const std::vector<Wrench<double>> ws = m.ComponentWrenches(x, u, ud, wind);
  ASSERT_EQ(ws.size(), m.components().size());
  for (std::size_t i = 0; i < ws.size(); ++i) {
    const std::string& name = m.components()[i]->name();
    const Wrench<double>& w = ws[i];
    ASSERT_TRUE(j["wrenches"].contains(name)) << name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(j["wrenches"][name]["force_B"][k].get<double>(), w.F_B[k]);
      EXPECT_DOUBLE_EQ(j["wrenches"][name]["moment_B"][k].get<double>(), w.M_B[k]);
    }
  }
  const CliResult d = Cli("rhs --vehicle configs/vehicles/tt1.yaml --state=0,0,0,0,0,0,0,0,0,0,0,0 --input=900,900,900,0,0 "
                    "--disable rotor_gyroscopic,aero_drag");
  ASSERT_EQ(d.code, 0) << d.err;
  const nlohmann::json jd = nlohmann::json::parse(d.out);
  EXPECT_FALSE(jd["wrenches"].contains("rotor_gyroscopic"));
  EXPECT_FALSE(jd["wrenches"].contains("aero_drag"));
  EXPECT_TRUE(jd["wrenches"].contains("rotor_thrust"));
}

TEST(Cli, BadInputExitsTwoWithAClearMessageAndWritesNothing) {
  const fs::path scratch = Scratch();
  const fs::path bad_yaml = scratch / "bad.yaml";
  std::ofstream(bad_yaml) << "vehicle: " << test::SourcePath("configs/vehicles/tt1.yaml") << "\nduration_s: -3\n";
  struct Case {
    std::string args, expect;
  };
  const std::string quick = "simulate --vehicle configs/vehicles/tt1.yaml --duration 1 ";
  const std::vector<Case> cases{
      {quick + "--state=0,0,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0", "--state: expected 12 comma-separated numbers, got 11"},
      {quick + "--state=0,0,0,0,0,0,0,0,0,0,0,0 --input=0,0,x,0,0", "--input: 'x' is not a finite number"},
      {quick + "--state=0,0,0,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0 --wind=1,2", "--wind: expected 3"},
      {quick + "--state=0,0,0,0,0,0,0,0,0,0,0,nan --input=0,0,0,0,0", "not a finite number"},
      {quick + "--state=0,0,0,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0 --dt -1", "integrator.dt: value -1 must be > 0"},
      {quick + "--state=0,0,0,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0 --integrator euler", "euler"},
      {"simulate --vehicle configs/vehicles/nope.yaml --state=0,0,0,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0 --duration 1",
       "nope.yaml"},
      {"simulate '" + bad_yaml.string() + "'", "bad.yaml:2:"},
      {"rhs --vehicle configs/vehicles/tt1.yaml --state=0,0,0,0,0,0,0,0,0,0,0,0 --input=0,0,0,0,0 --disable gyro",
       "valid components are gravity"},
  };
  for (const Case& c : cases) {
    const fs::path out = scratch / "out";
    const CliResult r = Cli(c.args + (c.args.rfind("simulate", 0) == 0 ? " -o '" + out.string() + "'" : ""));
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace tiltrotor
