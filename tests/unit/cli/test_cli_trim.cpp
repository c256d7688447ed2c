// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor trim`: the JSON contract against the library, unit suffixes of --fix, the output file,
// and the exit codes (2 for bad input, 1 for a trim that does not exist).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numbers>

#include "../test_support.hpp"
#include "cli_support.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using namespace test;  // NOLINT: test helpers

template <int N> void ExpectJsonVector(const nlohmann::json& j, const Eigen::Matrix<double, N, 1>& v, const char* key) {
  ASSERT_EQ(j.size(), static_cast<std::size_t>(N)) << key;
  for (int i = 0; i < N; ++i) EXPECT_EQ(j[static_cast<std::size_t>(i)].get<double>(), v[i]) << key << "[" << i << "]";
}

TEST(CliTrim, JsonMatchesTheLibrary) {
  const CliResult r = Cli("trim --vehicle configs/vehicles/tt1.yaml --airspeed 5 --climb-rate 1 --yaw-deg 30 "
                          "--turn-rate-deg-s 10 --position 1,2,-30");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const VehicleParams v = LoadVehicle(SourcePath("configs/vehicles/tt1.yaml"));
  TrimSpec s;
  s.speed = 5;
  s.climb_rate = 1;
  s.psi = 30 * std::numbers::pi / 180;
  s.turn_rate = 10 * std::numbers::pi / 180;
  s.p_NB_N << 1, 2, -30;
  const TrimResult t = SolveTrim(Model<double>(v, {}), s);
  ExpectJsonVector<12>(j["state"], t.x, "state");  // JSON numbers round-trip exactly
  ExpectJsonVector<5>(j["input"], t.u, "input");
  ExpectJsonVector<12>(j["xdot"], t.x_dot, "xdot");
  ExpectJsonVector<5>(j["virtual_input_N"], t.v, "virtual_input_N");
  EXPECT_EQ(j["residual"].get<double>(), t.residual);
  EXPECT_LE(t.residual, 1e-10);
  EXPECT_EQ(j["iterations"].get<int>(), t.iterations);
  EXPECT_EQ(j["vehicle"], "TT-1");
  EXPECT_EQ(j["objective"], "level fuselage (theta = 0)");
  EXPECT_EQ(j["fixed"], nlohmann::json({{"theta", 0.0}}));
  EXPECT_EQ(j["condition"]["airspeed_m_s"].get<double>(), 5.0);
  EXPECT_EQ(j["condition"]["turn_rate_deg_s"].get<double>(), 10.0);
  ASSERT_EQ(j["thrust_N"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["thrust_N"][2].get<double>(), v.rotors[kBack].k_T * t.u[2] * t.u[2]);
  ASSERT_EQ(j["margins"].size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const std::string& name = t.input_names[i];
    const nlohmann::json& m = j["margins"][name];
    const std::string unit = i < 3 ? "rad_s" : "rad";
    EXPECT_EQ(m["to_min_" + unit].get<double>(), t.margins[i].to_min) << name;
    EXPECT_EQ(m["to_max_" + unit].get<double>(), t.margins[i].to_max) << name;
  }
  EXPECT_DOUBLE_EQ(j["margins"]["omega_l"]["to_max_rad_s"].get<double>(), 1171.0 - t.u[0]);
}

TEST(CliTrim, FixWithUnitSuffixesAndOutputFile) {
  const fs::path out = Scratch() / "trim.json";
  const CliResult r = Cli(fmt::format("trim --vehicle configs/vehicles/tt1.yaml --airspeed 4 --fix theta_deg=-3 "
                                      "-o '{}'", out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const nlohmann::json j = nlohmann::json::parse(Slurp(out));
  EXPECT_EQ(j["state"][7].get<double>(), -3 * (std::numbers::pi / 180));
  EXPECT_EQ(j["objective"], "user fixes");
  for (const auto& e : fs::directory_iterator(out.parent_path()))  // no temporaries left behind
    EXPECT_EQ(e.path().filename(), "trim.json");

  const CliResult rpm = Cli("trim --vehicle configs/vehicles/tt1.yaml --airspeed 4 --fix omega_b_rpm=8900");
  ASSERT_EQ(rpm.code, 0) << rpm.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(rpm.out)["input"][2].get<double>(), 8900 * std::numbers::pi / 30);
}

TEST(CliTrim, BadFixIsBadInputNamingTheValidNames) {
  for (const char* fix : {"thta=0", "theta", "omega_l_deg=3", "theta_rpm=1", "theta=abc"}) {
    const CliResult r = Cli(fmt::format("trim --vehicle configs/vehicles/tt1.yaml --fix {}", fix));
    EXPECT_EQ(r.code, 2) << fix;
    EXPECT_EQ(r.out, "") << fix;
    EXPECT_NE(r.err.find("--fix"), std::string::npos) << fix << ": " << r.err;
  }
  const CliResult r = Cli("trim --vehicle configs/vehicles/tt1.yaml --fix thta=0");
  EXPECT_NE(r.err.find("unknown variable 'thta' in 'thta=0' (did you mean 'theta'?)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("valid names: phi, theta, omega_l, omega_r, omega_b, delta_l, delta_r"), std::string::npos)
      << r.err;
  const CliResult twice = Cli("trim --vehicle configs/vehicles/tt1.yaml --fix theta=0 --fix theta_deg=1");
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("theta is fixed twice"), std::string::npos) << twice.err;
  const CliResult wind_turn =
      Cli("trim --vehicle configs/vehicles/tt1.yaml --airspeed 5 --turn-rate-deg-s 10 --wind 1,0,0");
  EXPECT_EQ(wind_turn.code, 2);
  EXPECT_NE(wind_turn.err.find("a steady turn exists only in still air"), std::string::npos) << wind_turn.err;
}

TEST(CliTrim, InfeasibleTrimIsAFailedRunWithTheReason) {
  const CliResult r = Cli("trim --vehicle configs/vehicles/tt1.yaml --airspeed 40");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("run failed: left rotor: thrust needed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exceeds the rotor limit 5.142 N"), std::string::npos) << r.err;
  EXPECT_EQ(Cli("trim --help").code, 0);
}

}  // namespace
}  // namespace tiltrotor
