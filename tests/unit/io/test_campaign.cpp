// SPDX-License-Identifier: GPL-3.0-or-later
// Campaign files: validation before any run, seeds, sampling, CSV round trip, aggregate statistics.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "tiltrotor/control/mission_metrics.hpp"
#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/schema.hpp"
#include "tiltrotor/model/rotor.hpp"
#include "tiltrotor/model/wind.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;

fs::path Dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  // One directory per process: two test suites at once (the sanitizer build's) do not share it.
  const fs::path d = fs::temp_directory_path() / ("tiltrotor-campaign-tests-" + std::to_string(::getpid())) / info->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

constexpr const char* kOpenLoop = "configs/scenarios/tt1-open-loop.yaml";

/// A campaign file on the scenario `base` (the open-loop TT-1 one by default) with `body` appended
/// from its line 4.
fs::path WriteCampaign(const fs::path& dir, const std::string& body, long runs = 10, const std::string& base = kOpenLoop) {
  const fs::path f = dir / "c.yaml";
  std::ofstream(f) << "base: " << TILTROTOR_SOURCE_DIR << "/" << base << "\n"
                   << "runs: " << runs << "\nseed: 7\n"
                   << body;
  return f;
}

/// The ConfigError message of loading `body` on `base`, or "" if it loads.
std::string LoadError(const std::string& body, const std::string& base = kOpenLoop) {
  try {
    LoadCampaign(WriteCampaign(Dir(), body, 10, base));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Campaign, BadDistributionsAreConfigErrorsAtTheirKey) {
  // sigma < 0: the checked number reader rejects it at the sigma key (line 5 of the file).
  std::string e = LoadError("parameters:\n  wind.constant_m_s.x: {dist: normal, mean: 0, sigma: -1}\n");
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("parameters.wind.constant_m_s.x.sigma"), std::string::npos) << e;
  // low > high.
  e = LoadError("parameters:\n  vehicle.mass_scale: {dist: uniform, low: 1.2, high: 0.8}\n");
  EXPECT_NE(e.find("low 1.2 > high 0.8"), std::string::npos) << e;
  // Unknown path, with a suggestion.
  e = LoadError("parameters:\n  vehicle.mass_scal: {dist: uniform, low: 0.9, high: 1.1}\n");
  EXPECT_NE(e.find("unknown parameter path 'vehicle.mass_scal'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'vehicle.mass_scale'"), std::string::npos) << e;
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  // A path to a non-numeric field.
  e = LoadError("parameters:\n  vehicle.name: {dist: choice, values: [1, 2]}\n");
  EXPECT_NE(e.find("'vehicle.name' is not a number"), std::string::npos) << e;
  // A scale must stay > 0: an untruncated normal could draw <= 0.
  e = LoadError("parameters:\n  vehicle.inertia_scale: {dist: normal, mean: 1, sigma: 0.1}\n");
  EXPECT_NE(e.find("must be > 0: give low:"), std::string::npos) << e;
  // Closed-loop-only things on an open-loop base.
  e = LoadError("parameters:\n  control.model_mismatch.mass_scale: 1.1\n");
  EXPECT_NE(e.find("needs a closed-loop base scenario"), std::string::npos) << e;
  e = LoadError("parameters:\n  control.model_mismatch.lift_coefficient_scale: 0.9\n", "configs/scenarios/mismatch-plus20.yaml");
  EXPECT_NE(e.find("needs a base vehicle with a wing"), std::string::npos) << e;
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  e = LoadError("metrics: [stable]\n");
  EXPECT_NE(e.find("metric 'stable' needs a closed-loop"), std::string::npos) << e;
  // A key that does not belong to the distribution.
  e = LoadError("parameters:\n  wind.constant_m_s.x: {dist: uniform, low: 0, high: 1, sigma: 2}\n");
  EXPECT_NE(e.find("'sigma' does not apply to dist uniform"), std::string::npos) << e;
  // An impossible truncation: [10, 11] sigma-units away holds no probability mass in double.
  e = LoadError("parameters:\n  wind.constant_m_s.x: {dist: normal, mean: 0, sigma: 0.1, low: 100, high: 101}\n");
  EXPECT_NE(e.find("holds probability"), std::string::npos) << e;
  // A valid file loads.
  EXPECT_EQ(LoadError("parameters:\n  vehicle.mass_scale: {dist: uniform, low: 0.9, high: 1.1}\n"), "");
}

TEST(Campaign, RunSeedIsTheSplitMix64Stream) {
  // Reference values of SplitMix64 seeded with 0 (Vigna's splitmix64.c): the first three outputs.
  EXPECT_EQ(RunSeed(0, 0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(RunSeed(0, 1), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(RunSeed(0, 2), 0x06C45D188009454FULL);
  EXPECT_NE(RunSeed(1, 0), RunSeed(0, 0));
}

TEST(Campaign, SamplesFollowTheirDistributions) {
  const fs::path d = Dir();
  const Campaign c = LoadCampaign(WriteCampaign(d,
                                                "parameters:\n"
                                                "  vehicle.mass_scale: {dist: uniform, low: 0.8, high: 1.2}\n"
                                                "  wind.constant_m_s.x: {dist: normal, mean: 2, sigma: 0.5}\n"
                                                "  wind.constant_m_s.y: {dist: normal, mean: 0, sigma: 1, low: 0, high: 0.5}\n"
                                                "  vehicle.kT_scale: {dist: log-uniform, low: 0.5, high: 2}\n"
                                                "  initial_state.z: {dist: choice, values: [-30, -20]}\n"
                                                "  initial_state.psi_deg: {dist: grid, low: 0, high: 90, count: 4}\n",
                                                4000));
  ASSERT_EQ(c.parameters.size(), 6u);
  double sum_u = 0, sum_n = 0, sum_n2 = 0, sum_log = 0;
  long choice20 = 0;
  for (long i = 0; i < c.runs; ++i) {
    const auto v = SampleParameters(c, i);
    EXPECT_GE(v[0], 0.8);
    EXPECT_LT(v[0], 1.2);
    EXPECT_GE(v[2], 0.0);
    EXPECT_LE(v[2], 0.5);
    EXPECT_GE(v[3], 0.5);
    EXPECT_LE(v[3], 2.0);
    EXPECT_TRUE(v[4] == -30 || v[4] == -20);
    // The grid is the run index's last mixed-radix digit: 0, 30, 60, 90, 0, ...
    EXPECT_DOUBLE_EQ(v[5], 30.0 * static_cast<double>(i % 4));
    sum_u += v[0];
    sum_n += v[1];
    sum_n2 += (v[1] - 2) * (v[1] - 2);
    sum_log += std::log(v[3]);
    choice20 += v[4] == -20;
  }
  const double n = static_cast<double>(c.runs);
  // 4000 samples: standard errors uniform mean 0.4/sqrt(12 n) = 0.0018, normal mean 0.5/sqrt(n) =
  // 0.0079, log-uniform mean of ln (width ln 4) 0.022; tolerances are about 4 standard errors.
  EXPECT_NEAR(sum_u / n, 1.0, 0.008);
  EXPECT_NEAR(sum_n / n, 2.0, 0.032);
  EXPECT_NEAR(std::sqrt(sum_n2 / n), 0.5, 0.025);
  EXPECT_NEAR(sum_log / n, 0.0, 0.09);
  EXPECT_NEAR(static_cast<double>(choice20) / n, 0.5, 0.032);
  // Reproducible: the same index gives the same values.
  EXPECT_EQ(SampleParameters(c, 123), SampleParameters(c, 123));
  EXPECT_NE(SampleParameters(c, 123), SampleParameters(c, 124));
}

TEST(Campaign, ParametersChangeTheRunScenario) {
  const fs::path d = Dir();
  const Campaign c = LoadCampaign(WriteCampaign(d,
                                                "parameters:\n"
                                                "  vehicle.mass_scale: 1.1\n"
                                                "  vehicle.rotors.back.kT_scale: 0.9\n"
                                                "  vehicle.kT_scale: 1.2\n"
                                                "  vehicle.com_offset_m.x: 0.01\n"
                                                "  wind.constant_m_s.y: 3\n"
                                                "  initial_state.theta_deg: 10\n"));
  const Scenario s = MakeRunScenario(c, SampleParameters(c, 0), 99);
  EXPECT_DOUBLE_EQ(s.vehicle.mass, c.base.vehicle.mass * 1.1);
  // vehicle.kT_scale applies first whatever the file order, then the back rotor's own factor.
  EXPECT_DOUBLE_EQ(s.vehicle.rotors[kBack].k_T, c.base.vehicle.rotors[kBack].k_T * 1.2 * 0.9);
  EXPECT_DOUBLE_EQ(s.vehicle.rotors[kLeft].k_T, c.base.vehicle.rotors[kLeft].k_T * 1.2);
  for (int i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(s.vehicle.rotors[i].position_B.x(), c.base.vehicle.rotors[i].position_B.x() - 0.01);
  EXPECT_EQ(s.wind.constant_N.y(), 3.0);
  EXPECT_DOUBLE_EQ(s.initial.x0[7], 10 * M_PI / 180);
}

TEST(Campaign, WingNumbersChangeThePlantsWingOnly) {
  // vehicle.wing.KEY in the key's unit as in vehicle files (deg here), on the plant; the
  // controller's model is the base's vehicle (the run's nominal_vehicle).
  const std::string base = "configs/scenarios/vtol-mission.yaml";
  const Campaign c = LoadCampaign(WriteCampaign(Dir(),
                                                "parameters:\n"
                                                "  vehicle.wing.stall_angle_deg: 12\n"
                                                "  vehicle.wing.C_m_alpha_per_rad: {dist: grid, values: [-0.4, 0.1]}\n"
                                                "  vehicle.com_offset_m.x: 0.01\n",
                                                2, base));
  ASSERT_TRUE(c.base.vehicle.wing);
  for (long i = 0; i < 2; ++i) {
    const Scenario s = MakeRunScenario(c, SampleParameters(c, i), 99);
    ASSERT_TRUE(s.vehicle.wing && s.nominal_vehicle && s.nominal_vehicle->wing);
    EXPECT_DOUBLE_EQ(s.vehicle.wing->stall_angle, 12 * M_PI / 180);
    EXPECT_DOUBLE_EQ(s.vehicle.wing->C_m_alpha, i == 0 ? -0.4 : 0.1);
    EXPECT_DOUBLE_EQ(s.vehicle.wing->r_ac_B.x(), c.base.vehicle.wing->r_ac_B.x() - 0.01);  // the fixed paths too
    EXPECT_DOUBLE_EQ(s.vehicle.wing->C_L_alpha, c.base.vehicle.wing->C_L_alpha);          // the others kept
    EXPECT_DOUBLE_EQ(s.nominal_vehicle->wing->C_m_alpha, c.base.vehicle.wing->C_m_alpha);
    EXPECT_DOUBLE_EQ(s.nominal_vehicle->wing->stall_angle, c.base.vehicle.wing->stall_angle);
  }
  // Errors at the parameter's line (5): an unknown number (with a did-you-mean), a value that breaks
  // the wing's constraints at an end of its distribution, a normal that could draw a non-positive
  // area, a negative drag, a base without a wing.
  std::string e = LoadError("parameters:\n  vehicle.wing.C_m_alpha: -0.3\n", base);
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("the wing has no number 'C_m_alpha' (did you mean 'C_m_alpha_per_rad'?)"), std::string::npos) << e;
  e = LoadError("parameters:\n  vehicle.wing.stall_angle_deg: {dist: uniform, low: 10, high: 50}\n", base);
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("vehicle.wing.stall_angle_deg at 50: wing.stall_angle:"), std::string::npos) << e;
  EXPECT_NE(e.find("must be in (0, 45 deg)"), std::string::npos) << e;
  e = LoadError("parameters:\n  vehicle.wing.area_m2: {dist: normal, mean: 0.2, sigma: 0.01}\n", base);
  EXPECT_NE(e.find("vehicle.wing.area_m2 must be > 0: give low:"), std::string::npos) << e;
  e = LoadError("parameters:\n  vehicle.wing.C_D_p: {dist: grid, values: [0, -0.01]}\n", base);
  EXPECT_NE(e.find("vehicle.wing.C_D_p at -0.01: wing.C_D_p: value -0.01 is out of range"), std::string::npos) << e;
  EXPECT_EQ(LoadError("parameters:\n  vehicle.wing.C_D_p: {dist: grid, values: [0, 0.05]}\n", base), "");
  e = LoadError("parameters:\n  vehicle.wing.C_m_0: 0.01\n");
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("'vehicle.wing.C_m_0' needs a base vehicle with a wing"), std::string::npos) << e;
  // Every number of the wing block is a path of the campaign schema.
  const std::string json = ConfigSchema(ConfigKind::kCampaign, {}).dump();
  for (const WingNumber& n : WingNumbers())
    EXPECT_NE(json.find(fmt::format("\"vehicle.wing.{}\"", n.key)), std::string::npos) << n.key;
}

TEST(Campaign, TurbulenceSigmaScaleScalesTheBasesIntensities) {
  // σ ∝ W20 in the low-altitude model (its scale lengths depend on the altitude only): moderate's
  // intensities (W20 = 15.4 m/s) at half are light's (7.7 m/s) at the same altitude.
  const fs::path d = Dir();
  const std::string base = "configs/scenarios/wind-5ms-turbulence.yaml";
  const Campaign c = LoadCampaign(WriteCampaign(d, "parameters:\n  wind.turbulence.sigma_scale: 0.5\n", 2, base));
  ASSERT_TRUE(c.base.wind.turbulence);
  const Scenario s = MakeRunScenario(c, SampleParameters(c, 0), 99);
  const double h = -c.base.initial.x0[2] - c.base.options.termination.ground_altitude.value_or(0);
  EXPECT_EQ(c.base.wind.turbulence->sigma, LowAltitudeTurbulence(15.4, std::max(h, 3.0)).sigma);
  EXPECT_LT((s.wind.turbulence->sigma - LowAltitudeTurbulence(7.7, std::max(h, 3.0)).sigma).norm(), 1e-15);
  EXPECT_EQ(s.wind.turbulence->scale_length, c.base.wind.turbulence->scale_length);
  // A base without turbulence: an error at the parameter's line (5).
  const std::string e = LoadError("parameters:\n  wind.turbulence.sigma_scale: 0.5\n");
  EXPECT_NE(e.find(":5:"), std::string::npos) << e;
  EXPECT_NE(e.find("needs a base scenario with turbulence"), std::string::npos) << e;
}

TEST(Campaign, ATurbulenceSeedParameterGivesEverySettingTheSameTurbulences) {
  // wind.turbulence.seed replaces the run's own seed (SubSeed of the run seed), so that a grid of
  // seeds crossed with another grid flies the same turbulences at each of its values; the sensor
  // noise keeps the run's own. Only listed integers in [0, 2^53], at the parameter's line (5).
  const std::string base = "configs/scenarios/wind-5ms-turbulence.yaml";
  const Campaign c = LoadCampaign(WriteCampaign(
      Dir(),
      "parameters:\n  vehicle.mass_scale: {dist: grid, values: [1, 1.1]}\n"
      "  wind.turbulence.seed: {dist: grid, values: [7, 8]}\n",
      4, base));
  std::vector<std::uint64_t> seeds;
  for (long i = 0; i < 4; ++i) seeds.push_back(MakeRunScenario(c, SampleParameters(c, i), RunSeed(c.seed, i)).wind.turbulence->seed);
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{7, 8, 7, 8}));
  const Campaign plain = LoadCampaign(WriteCampaign(Dir(), "parameters:\n  vehicle.mass_scale: 1.1\n", 2, base));
  EXPECT_EQ(MakeRunScenario(plain, SampleParameters(plain, 0), 99).wind.turbulence->seed,
            SubSeed(99, "wind.turbulence.seed"));
  const auto error = [&](const std::string& distribution) {
    return LoadError("parameters:\n  wind.turbulence.seed: " + distribution + "\n", base);
  };
  std::string e = error("{dist: uniform, low: 1, high: 5}");
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("a seed is not sampled from a range"), std::string::npos) << e;
  e = error("{dist: grid, values: [3, 4.5]}");
  EXPECT_NE(e.find("seed 4.5 is not an integer in [0, 2^53]"), std::string::npos) << e;
  e = error("{dist: choice, values: [-1]}");
  EXPECT_NE(e.find("seed -1 is not an integer"), std::string::npos) << e;
  EXPECT_NE(LoadError("parameters:\n  wind.turbulence.seed: {dist: grid, values: [1]}\n").find(
                "needs a base scenario with turbulence"),
            std::string::npos);
}

TEST(Campaign, ControllerOptionsAreParametersCheckedBeforeAnyRun) {
  // control.controller.options.KEY sets that numeric option of the base scenario's controller (lqr
  // here): a PX4 user sweeps vt_arsp_trans_m_s the same way.
  const std::string base = "configs/scenarios/hover-recovery-yaw90.yaml";
  const auto body = [](const std::string& parameter) { return "parameters:\n  " + parameter + "\n"; };
  const Campaign c = LoadCampaign(WriteCampaign(
      Dir(), body("control.controller.options.position_error_limit_m: {dist: grid, values: [1, 3]}"), 2, base));
  for (long i = 0; i < 2; ++i) {
    const Scenario s = MakeRunScenario(c, SampleParameters(c, i), 99);
    EXPECT_DOUBLE_EQ(s.control->controller.options.Number("position_error_limit_m", 0), i == 0 ? 1.0 : 3.0);
  }
  EXPECT_FALSE(c.base.control->controller.options.Has("position_error_limit_m"));  // the base is left alone
  const auto error = [&](const std::string& parameter) { return LoadError(body(parameter), base); };
  // Every error at the parameter's line (5), naming the controller and the value tried.
  std::string e = error("control.controller.options.position_error_limit: 1");
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("of controller 'lqr' (type lqr) at 1: unknown option (did you mean 'position_error_limit_m'?)"),
            std::string::npos) << e;
  e = error("control.controller.options.position_error_limit_m: {dist: uniform, low: 0, high: 2}");
  EXPECT_NE(e.find("at 0: value 0 is out of range"), std::string::npos) << e;
  e = error("control.controller.options.max_position_error_m: 0.5");
  EXPECT_NE(e.find("expected a list of 3 numbers"), std::string::npos) << e;
  e = error("control.controller.type: 1");
  EXPECT_NE(e.find("'control.controller.type' is not a number"), std::string::npos) << e;
  // An open-loop base has no controller.
  EXPECT_NE(LoadError("parameters:\n  control.controller.options.rate_hz: 100\n").find("needs a closed-loop base"),
            std::string::npos);
}

TEST(Campaign, MissionLegKeysAreParametersCheckedBeforeAnyRun) {
  // control.reference.legs[N].KEY sets a numeric key of the base mission's leg N, in the key's unit.
  const std::string base = "configs/scenarios/vtol-mission.yaml";
  const auto body = [](const std::string& parameter) { return "parameters:\n  duration_s: 220\n  " + parameter + "\n"; };
  const Campaign c = LoadCampaign(WriteCampaign(
      Dir(),
      body("control.reference.legs[4].decel_m_s2: {dist: grid, values: [0.8, 1.6]}\n"
           "  control.reference.legs[3].bank_max_deg: 20\n  control.reference.legs[2].heading_deg: 90"),
      2, base));
  const auto* base_mission = dynamic_cast<const MissionReference*>(c.base.control->reference.get());
  ASSERT_NE(base_mission, nullptr);
  for (long i = 0; i < 2; ++i) {
    const Scenario s = MakeRunScenario(c, SampleParameters(c, i), 99);
    const auto* mission = dynamic_cast<const MissionReference*>(s.control->reference.get());
    ASSERT_NE(mission, nullptr);
    EXPECT_DOUBLE_EQ(s.options.duration, 220);
    const std::vector<MissionLeg>& legs = mission->legs();
    EXPECT_DOUBLE_EQ(legs[4].accel, i == 0 ? 0.8 : 1.6);  // the back-transition's decel_m_s2 is its accel
    EXPECT_DOUBLE_EQ(legs[3].bank_max, 20 * std::numbers::pi / 180);  // deg in the file, rad inside
    EXPECT_DOUBLE_EQ(legs[2].heading, std::numbers::pi / 2);
    // The rest of the mission is the base's: the take-off, and the cruise's waypoints.
    EXPECT_EQ(legs[0].altitude, base_mission->legs()[0].altitude);
    EXPECT_EQ(legs[3].waypoints, base_mission->legs()[3].waypoints);
    EXPECT_EQ(mission->start().p_N, base_mission->start().p_N);
  }
  // The harder stop (1.6 m/s²) ends the mission earlier: the reference was rebuilt from the changed leg.
  const auto end = [&](long i) { return MakeRunScenario(c, SampleParameters(c, i), 1).control->reference->EndTime(); };
  EXPECT_LT(end(1), end(0) - 1);
  EXPECT_EQ(base_mission->legs()[4].accel, 0.8);  // the base is left alone
  // Every error at the parameter's line (6), naming the leg and what fits.
  const auto error = [&](const std::string& parameter) {
    const std::string e = LoadError(body(parameter), base);
    EXPECT_NE(e.find("c.yaml:6:"), std::string::npos) << e;
    return e;
  };
  std::string e = error("control.reference.legs[6].airspeed_m_s: 14");
  EXPECT_NE(e.find("the base mission has no leg 6: its 6 legs are legs[0] takeoff, legs[1] hover, legs[2] transition, "
                   "legs[3] cruise, legs[4] back-transition, legs[5] land"),
            std::string::npos) << e;
  e = error("control.reference.legs[4].decel_m_s: 1");
  EXPECT_NE(e.find("legs[4] is a back-transition leg, which has no numeric key 'decel_m_s' (did you mean "
                   "'decel_m_s2'?); its numeric keys: heading, heading_deg, decel_m_s2, bank_max_deg"),
            std::string::npos) << e;
  e = error("control.reference.legs[1].altitude_m: 30");  // a hover has none
  EXPECT_NE(e.find("its numeric keys: duration_s"), std::string::npos) << e;
  e = error("control.reference.legs[4].decel_m_s2: {dist: uniform, low: 0.5, high: 1}");
  EXPECT_NE(e.find("legs[4] (back-transition) decel_m_s2 at 0.5: the stop point is 471.4 m along the track; "
                   "decelerating from 16 m/s at 0.5 m/s² takes 480 m"),
            std::string::npos) << e;
  e = error("control.reference.legs[0].altitude_m: -5");
  EXPECT_NE(e.find("at -5: -5 m is not above the vehicle's 0.1 m here"), std::string::npos) << e;
  e = error("control.reference.legs[x].airspeed_m_s: 1");
  EXPECT_NE(e.find("is not a mission-leg path: expected control.reference.legs[N].KEY"), std::string::npos) << e;
  // A slower transition pushes the landing past the run's end: an error, not NaN landing metrics.
  e = LoadError("parameters:\n  control.reference.legs[2].accel_m_s2: {dist: grid, values: [0.8, 1.5]}\n", base);
  EXPECT_NE(e.find("at 0.8 the mission ends at 168.0 s, after the run (165 s): its last legs would not be flown; "
                   "lengthen the runs with duration_s"),
            std::string::npos) << e;
  EXPECT_EQ(LoadError("parameters:\n  duration_s: 200\n  control.reference.legs[2].accel_m_s2: 0.8\n", base), "");
  // A duration is checked as the scenario's is: the steps at the base's 1 ms are bounded.
  e = LoadError("parameters:\n  duration_s: 1e7\n", base);
  EXPECT_NE(e.find("c.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("at 1e+07 s: "), std::string::npos) << e;
  // A base without a mission.
  e = LoadError("parameters:\n  control.reference.legs[0].altitude_m: 5\n", "configs/scenarios/hover-recovery-yaw90.yaml");
  EXPECT_NE(e.find("needs a base scenario whose reference is a mission"), std::string::npos) << e;
}

TEST(Campaign, MissionLegNumbersAreTheMissionFilesKeys) {
  // Each leg type's numeric keys (MissionLegNumbers, what a campaign varies) are its keys in the
  // scenario schema (the mission reader's key table) less the structured ones ...
  const nlohmann::json schema = ConfigSchema(ConfigKind::kScenario, {});
  const nlohmann::json* mission = nullptr;
  for (const auto& branch : schema["properties"]["control"]["properties"]["reference"]["allOf"])
    if (branch["then"]["properties"]["type"].value("const", "") == "mission") mission = &branch["then"];
  ASSERT_NE(mission, nullptr);
  using T = MissionLeg::Type;
  int types = 0;
  for (const auto& branch : (*mission)["properties"]["legs"]["items"]["allOf"]) {
    const std::string name = branch["then"]["properties"]["type"]["const"];
    std::set<std::string> keys, numbers;
    for (const auto& [key, value] : branch["then"]["properties"].items())
      if (key != "type" && key != "waypoints_m" && key != "to_m" && key != "loiter") keys.insert(key);
    for (const T type : {T::kTakeoff, T::kHover, T::kTransition, T::kCruise, T::kBackTransition, T::kLand})
      if (name == ToString(type)) {
        ++types;
        for (const MissionLegNumber& n : MissionLegNumbers(type)) numbers.insert(std::string(n.key));
      }
    EXPECT_EQ(keys, numbers) << name;
  }
  EXPECT_EQ(types, 6);
  // ... and read from a mission file they give the same leg as set through the table: the same
  // member, the same unit.
  const fs::path d = Dir();
  for (const T type : {T::kTakeoff, T::kHover, T::kTransition, T::kCruise, T::kBackTransition, T::kLand}) {
    // The mission's context for the leg: forward flight before a cruise or back-transition.
    const bool forward = type == T::kCruise || type == T::kBackTransition;
    std::string leg = fmt::format("{{type: {}", ToString(type));
    std::vector<std::pair<MissionLegPath, double>> values;  // (key, value in the file's unit)
    const std::size_t at = forward || type == T::kLand ? 1 : 0;  // the leg's index
    double v = 1.5;
    for (const MissionLegNumber& n : MissionLegNumbers(type)) {
      if (n.key == "heading") continue;  // the radian spelling of heading_deg: one of the two
      v += 0.25;
      const double given = n.key == "altitude_m" ? (type == T::kLand ? 1.0 : 30.0) : v;
      leg += fmt::format(", {}: {}", n.key, given);
      values.push_back({MissionLegPath{at, n.key}, given});
    }
    if (type == T::kBackTransition) leg += ", to_m: [1000, 0]";
    if (type == T::kCruise) leg += ", waypoints_m: [[1000, 0]]";
    leg += "}";
    // Before and after it, what makes a mission: a transition before forward flight, a back-transition
    // and a landing after it, a take-off before a landing.
    const std::string before = forward ? "{type: transition, airspeed_m_s: 12, heading_deg: 0}, "
                                       : (type == T::kLand ? "{type: takeoff, altitude_m: 15}, " : "");
    const std::string after = type == T::kTransition || type == T::kCruise ? ", {type: back-transition}, {type: land}"
                              : type == T::kBackTransition                 ? ", {type: land}"
                                                                           : "";
    const std::string legs = "[" + before + leg + after + "]";
    const fs::path f = d / "s.yaml";
    std::ofstream(f) << "vehicle: " << TILTROTOR_SOURCE_DIR << "/configs/vehicles/tt1-vtol.yaml\nduration_s: 1\n"
                     << "initial_state: {z: -10}\ncontrol:\n  controller: " << TILTROTOR_SOURCE_DIR
                     << "/configs/controllers/lqr-corridor.yaml\n  reference: {type: mission, start_m: [0, 0, -10], legs: "
                     << legs << "}\n";
    const Scenario s = LoadScenario(f);
    const auto& read = dynamic_cast<const MissionReference&>(*s.control->reference);
    // Each value set through the table on a leg of the type's defaults.
    MissionLeg b;
    b.type = type;
    for (const auto& [path, value] : values)
      for (const MissionLegNumber& n : MissionLegNumbers(type))
        if (n.key == path.key) n.set(b, value * n.to_si);
    const MissionLeg& a = read.legs()[at];
    EXPECT_EQ(a.altitude, b.altitude) << leg;
    for (const auto member : {&MissionLeg::vertical_speed, &MissionLeg::descent_speed, &MissionLeg::vertical_accel,
                              &MissionLeg::duration, &MissionLeg::airspeed, &MissionLeg::heading, &MissionLeg::accel,
                              &MissionLeg::yaw_rate, &MissionLeg::yaw_accel, &MissionLeg::bank_max})
      EXPECT_DOUBLE_EQ(a.*member, b.*member) << leg;
    EXPECT_EQ(a.approach_heading.has_value(), b.approach_heading.has_value()) << leg;
    if (a.approach_heading && b.approach_heading) {
      EXPECT_DOUBLE_EQ(*a.approach_heading, *b.approach_heading) << leg;
    }
  }
}

TEST(Campaign, ThrustScaleAndCoMShiftOfAPropellerVehicleWithAWing) {
  // tt1-vtol: kT_scale scales the propeller's C_T(J) (its k_T is 0), kQ_scale its C_Q(J), and a CoM
  // shift moves the wing's r_ac with the rotors.
  const fs::path d = Dir();
  const fs::path base = d / "vtol.yaml";
  std::ofstream(base) << "name: vtol\nvehicle: " << TILTROTOR_SOURCE_DIR << "/configs/vehicles/tt1-vtol.yaml\n"
                      << "duration_s: 1\ninitial_state: {z: -30}\n"
                      << "inputs: {omega_l: {type: trim}, omega_r: {type: trim}, omega_b: {type: trim},"
                      << " delta_l: {type: trim}, delta_r: {type: trim}, eta_l: 0, eta_r: 0}\n";
  const fs::path f = d / "c.yaml";
  std::ofstream(f) << "base: " << base.string() << "\nruns: 2\nseed: 1\nparameters:\n"
                   << "  vehicle.kT_scale: 1.2\n  vehicle.kQ_scale: 0.9\n  vehicle.rotors.back.kT_scale: 0.5\n"
                   << "  vehicle.com_offset_m.x: 0.01\n";
  const Campaign c = LoadCampaign(f);
  const Scenario s = MakeRunScenario(c, SampleParameters(c, 0), 5);
  ASSERT_TRUE(s.vehicle.wing && c.base.vehicle.wing);
  for (int i = 0; i < 3; ++i) {
    const PropellerParams& p = *s.vehicle.rotors[i].propeller;
    const PropellerParams& b = *c.base.vehicle.rotors[i].propeller;
    const double kT = i == kBack ? 1.2 * 0.5 : 1.2;
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(p.C_T[static_cast<std::size_t>(k)], b.C_T[static_cast<std::size_t>(k)] * kT) << i << k;
      EXPECT_DOUBLE_EQ(p.C_Q[static_cast<std::size_t>(k)], b.C_Q[static_cast<std::size_t>(k)] * 0.9) << i << k;
    }
  }
  EXPECT_DOUBLE_EQ(s.vehicle.wing->r_ac_B.x(), c.base.vehicle.wing->r_ac_B.x() - 0.01);
  EXPECT_DOUBLE_EQ(s.vehicle.wing->r_ac_B.z(), c.base.vehicle.wing->r_ac_B.z());
  // The rotor model sees it: the static thrust at ω = 500 rad/s is 1.2 times the base's.
  EXPECT_NEAR(RotorModel(s.vehicle.rotors[kLeft]).Thrust(500.0, 0.0, 1.225),
              1.2 * RotorModel(c.base.vehicle.rotors[kLeft]).Thrust(500.0, 0.0, 1.225), 1e-12);
}

TEST(Campaign, CsvRowsReadBackExactly) {
  CampaignHeader h;
  h.name = "t";
  h.runs = 3;
  h.parameters = {"a", "b"};
  h.metrics = {"stable", "x"};
  h.boolean_metrics = {true, false};
  h.worst_by = "x";
  RunRecord r{2, 0xFFFFFFFFFFFFFFFFULL, {0.1, 1.0 / 3.0}, "completed", {1, std::nan("")}, true, ""};
  const std::string line = CsvRowLine(h, r);
  EXPECT_EQ(line, "2,0.1,0.3333333333333333,completed,1,nan,true,18446744073709551615");
  const RunRecord back = ParseCsvRowLine(h, line);
  EXPECT_EQ(back.run, 2);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.parameters, r.parameters);  // bit-exact
  EXPECT_TRUE(std::isnan(back.metrics[1]));
  EXPECT_TRUE(back.pass);
  EXPECT_THROW(ParseCsvRowLine(h, "2,0.1,completed"), std::runtime_error);
}

TEST(Campaign, AggregateWilsonIntervalAndPercentiles) {
  CampaignHeader h;
  h.name = "t";
  h.runs = 20;
  h.metrics = {"x"};
  h.boolean_metrics = {false};
  h.worst_by = "x";
  std::vector<RunRecord> runs;
  for (long i = 0; i < 20; ++i)
    runs.push_back({i, 0, {}, "completed", {static_cast<double>(i)}, i < 15, ""});
  const nlohmann::json a = AggregateRuns(h, runs);
  EXPECT_EQ(a["passed"], 15);
  EXPECT_DOUBLE_EQ(a["success_rate"].get<double>(), 0.75);
  // Wilson 95 % for 15/20, from the closed form (e.g. R: prop.test(15, 20, correct = FALSE)):
  // [0.5313, 0.8881].
  EXPECT_NEAR(a["success_rate_wilson95"][0].get<double>(), 0.531299, 1e-5);
  EXPECT_NEAR(a["success_rate_wilson95"][1].get<double>(), 0.888138, 1e-5);
  // Type-7 percentiles of 0..19: p5 = 0.95, p50 = 9.5, p95 = 18.05.
  EXPECT_DOUBLE_EQ(a["metrics"]["x"]["p5"].get<double>(), 0.95);
  EXPECT_DOUBLE_EQ(a["metrics"]["x"]["p50"].get<double>(), 9.5);
  EXPECT_DOUBLE_EQ(a["metrics"]["x"]["p95"].get<double>(), 18.05);
  // Worst: the failed runs 15..19 first, largest x first.
  EXPECT_EQ(a["worst_runs"][0]["run"], 19);
  EXPECT_EQ(a["worst_runs"][4]["run"], 15);
  EXPECT_EQ(a["worst_runs"][5]["run"], 14);
}

}  // namespace
}  // namespace tiltrotor

namespace tiltrotor {
namespace {

TEST(Campaign, PlantPerturbationsLeaveTheControllersModelNominal) {
  const fs::path d = Dir();
  const fs::path f = d / "c.yaml";
  std::ofstream(f) << "base: " << TILTROTOR_SOURCE_DIR << "/configs/campaigns/bases/tt1-hover-pid.yaml\n"
                   << "runs: 4\nparameters:\n  vehicle.mass_scale: 1.2\n  vehicle.com_offset_m.y: 0.02\n"
                   << "  control.model_mismatch.inertia_scale: 0.9\n";
  const Campaign c = LoadCampaign(f);
  ASSERT_TRUE(c.base.control);
  const Scenario s = MakeRunScenario(c, SampleParameters(c, 0), RunSeed(c.seed, 0));
  ASSERT_TRUE(s.control && s.nominal_vehicle);
  EXPECT_DOUBLE_EQ(s.vehicle.mass, 1.2 * c.base.vehicle.mass);
  EXPECT_EQ(s.nominal_vehicle->mass, c.base.vehicle.mass);  // the controller still designs for the nominal vehicle
  EXPECT_EQ(s.nominal_vehicle->rotors[kLeft].position_B, c.base.vehicle.rotors[kLeft].position_B);
  EXPECT_DOUBLE_EQ(s.vehicle.rotors[kLeft].position_B.y(), c.base.vehicle.rotors[kLeft].position_B.y() - 0.02);
  EXPECT_EQ(s.control->mismatch.inertia_scale, 0.9);
  EXPECT_EQ(s.control->sensor.seed, SubSeed(RunSeed(c.seed, 0), "control.sensor.seed"));
  // The default closed-loop metrics, and a run that records them.
  EXPECT_EQ(c.metrics.front(), "stable");
  const RunRecord r = RunCampaignIndex(c, 0);
  EXPECT_EQ(r.status, "completed") << r.reason;
  ASSERT_EQ(r.metrics.size(), c.metrics.size());
  for (std::size_t k = 0; k < r.metrics.size(); ++k) {  // settle_time_s is NaN if the run never settles
    if (c.metrics[k] != "settle_time_s") {
      EXPECT_TRUE(std::isfinite(r.metrics[k])) << c.metrics[k];
    }
  }
  EXPECT_EQ(r.metrics[0], 1.0);  // stable
  // No pass criteria: pass = completed.
  EXPECT_TRUE(r.pass);
}

}  // namespace
}  // namespace tiltrotor

namespace tiltrotor {
namespace {

TEST(Campaign, ShippedLqrHoverCampaignRuns) {
  const Campaign c = LoadCampaign(fs::path(TILTROTOR_SOURCE_DIR) / "configs/campaigns/lqr-hover-robustness.yaml");
  EXPECT_EQ(c.runs, 500);
  EXPECT_EQ(c.parameters.size(), 9u);
  ASSERT_TRUE(c.base.control);
  EXPECT_EQ(c.base.control->controller.type, "lqr");
  // Run 0 is reproducible and, with a few-percent plant error, the LQR holds the hover.
  const RunRecord a = RunCampaignIndex(c, 0), b = RunCampaignIndex(c, 0);
  EXPECT_EQ(a.status, "completed") << a.reason;
  // Bit-identical: the rows print the shortest round-trip text (settle_time_s is NaN: the LQR has no
  // integral action, the wind leaves an offset above the 0.1-m band).
  EXPECT_EQ(CsvRowLine(MakeHeader(c), a), CsvRowLine(MakeHeader(c), b));
  EXPECT_TRUE(std::isnan(a.metrics[1]));
  EXPECT_EQ(a.metrics[0], 1.0) << "stable";
}

}  // namespace
}  // namespace tiltrotor

namespace tiltrotor {
namespace {

/// A shipped campaign (configs/campaigns/`file`) whose runs a test checks one by one.
struct ShippedCampaign {
  Campaign c;
  explicit ShippedCampaign(const std::string& file)
      : c(LoadCampaign(fs::path(TILTROTOR_SOURCE_DIR) / "configs/campaigns" / file)) {}
  /// Run `index`, which has the parameters `want` and completes.
  RunRecord Run(long index, const std::vector<double>& want, ScenarioResult* result = nullptr) const {
    const RunRecord r = RunCampaignIndex(c, index, result);
    EXPECT_EQ(r.parameters, want) << index;
    EXPECT_EQ(r.status, "completed") << index << ": " << r.reason;
    return r;
  }
  /// The metric `name` of a run (one the campaign lists).
  double Metric(const RunRecord& r, std::string_view name) const {
    const auto it = std::find(c.metrics.begin(), c.metrics.end(), name);
    EXPECT_NE(it, c.metrics.end()) << name;
    return it == c.metrics.end() ? std::nan("") : r.metrics[static_cast<std::size_t>(it - c.metrics.begin())];
  }
};

// The turbulent mission over turbulence seeds (docs/CONTROL.md): a campaign's mission metrics are
// those of the run's own mission (MissionMetrics of its ScenarioResult, to the bit), each run flies
// its own turbulence, and a campaign without a mission has NaN there.
TEST(Campaign, ShippedTurbulenceSeedsCampaignReportsTheMissionMetrics) {
  const ShippedCampaign shipped("vtol-mission-turbulence-seeds.yaml");
  const Campaign& c = shipped.c;
  EXPECT_EQ(c.runs, 20);
  EXPECT_TRUE(c.parameters.empty());
  ASSERT_TRUE(c.base.control);
  EXPECT_EQ(c.base.control->controller.name, "lqr-corridor");
  std::vector<double> losses;
  for (long i : {0L, 1L}) {
    ScenarioResult result;
    const RunRecord r = shipped.Run(i, {}, &result);
    ASSERT_TRUE(result.closed_loop && result.closed_loop->mission) << r.reason;
    const MissionMetrics& m = *result.closed_loop->mission;
    for (const MissionSummaryField& f : MissionSummaryFields()) {
      const double want = f.value(m), got = shipped.Metric(r, f.name);
      if (std::isnan(want)) EXPECT_TRUE(std::isnan(got)) << f.name;
      else EXPECT_EQ(got, want) << f.name;
    }
    losses.push_back(shipped.Metric(r, "transition_loss_m"));
  }
  EXPECT_NE(losses[0], losses[1]);  // two turbulence seeds, two flights
  const Campaign hover = LoadCampaign(fs::path(TILTROTOR_SOURCE_DIR) / "configs/campaigns/lqr-hover-robustness.yaml");
  EXPECT_EQ(FindCampaignMetric("landing_error_m")->closed_loop, true);
  Campaign with_mission_column = hover;
  with_mission_column.metrics.push_back("landing_error_m");
  EXPECT_TRUE(std::isnan(RunCampaignIndex(with_mission_column, 0).metrics.back()));
}

// docs/CONTROL.md ("What is not built yet"): in the turbulence of the scenario's own 6 m/s wind
// (sigma x 0.3136, W20 = 4.83 m/s) the gust margin keeps the wing off the stall. Runs 0 and 1 are
// that level without and with it (different seeds: a campaign's runs each have their own).
TEST(Campaign, ShippedTurbulenceIntensityCampaignShowsWhatTheGustMarginDoes) {
  const ShippedCampaign shipped("vtol-mission-turbulence-intensity.yaml");
  EXPECT_EQ(shipped.c.runs, 60);
  const RunRecord without = shipped.Run(0, {0.3136, 0});
  const RunRecord with = shipped.Run(1, {0.3136, 0.5});
  // Without: 1.15 deg from the stall (an updraft at the low-speed end of a transition); with: 7.55.
  EXPECT_LT(shipped.Metric(without, "stall_margin_deg"), 3);
  EXPECT_GT(shipped.Metric(with, "stall_margin_deg"), 5);
  EXPECT_TRUE(with.pass) << "1.0 m per transition, 3 deg from the stall, 0.5 m and 0.5 m/s at the landing";
  EXPECT_LT(shipped.Metric(with, "transition_loss_m"), 1.0);
  EXPECT_LT(shipped.Metric(with, "back_transition_loss_m"), 1.0);
}

TEST(Campaign, ShippedPx4TransitionTuningShowsWhatTheParametersDo) {
  // docs/control-px4-style.md ("Tuning the transition before flying it"): four of its 27 runs.
  const ShippedCampaign shipped("px4-transition-tuning.yaml");
  EXPECT_EQ(shipped.c.runs, 27);
  ASSERT_EQ(shipped.c.parameters.size(), 3u);
  EXPECT_EQ(shipped.c.base.control->controller.type, "px4-style");
  // Run index = 9 arsp + 3 f_trans + bt_tilt over the grids [11, 13, 15] × [3, 5, 8] × [1, 2, 4].
  // The shipped file's (13 m/s, 5 s, 1 s): lands on the point; the back transition loses 1.8 m
  // (measured; px4-style's mode switch, over the acceptance's 1.0 m).
  RunRecord r = shipped.Run(12, {13, 5, 1});
  EXPECT_LT(shipped.Metric(r, "landing_error_m"), 0.5);
  EXPECT_GT(shipped.Metric(r, "back_transition_loss_m"), 1.0);
  EXPECT_LT(shipped.Metric(r, "back_transition_loss_m"), 2.5);
  EXPECT_GT(shipped.Metric(r, "stall_margin_deg"), 3.0);  // measured 3.7°
  // VT_F_TRANS_DUR 3 s: the rotors tilt before the airspeed builds, the wing near its stall.
  r = shipped.Run(9, {13, 3, 1});
  EXPECT_LT(shipped.Metric(r, "stall_margin_deg"), 1.0);  // measured 0.4°
  // VT_BT_TILT_DUR 4 s: the slower tilt back loses more (measured 5.75 m).
  EXPECT_GT(shipped.Metric(shipped.Run(14, {13, 5, 4}), "back_transition_loss_m"), 4.0);
  // VT_ARSP_TRANS 15 m/s is not reached within VT_TRANS_TIMEOUT: the quad-chute lands it where it
  // aborted, ~320 m from the mission's point.
  EXPECT_GT(shipped.Metric(shipped.Run(21, {15, 5, 1}), "landing_error_m"), 100.0);
}

TEST(Campaign, ShippedVtolMissionPlanShowsWhatThePlanDoes) {
  // docs/CONTROL.md ("Planning the mission"): three corners of its 3 x 5 grid, flown by lqr-corridor.
  const ShippedCampaign shipped("vtol-mission-plan.yaml");
  EXPECT_EQ(shipped.c.runs, 15);
  ASSERT_EQ(shipped.c.parameters.size(), 3u);  // duration_s, then the transition's accel and the back-transition's decel
  EXPECT_EQ(shipped.c.base.control->controller.name, "lqr-corridor");
  // Run index = 5 accel + decel over [0.8, 1.5, 2.5] x [0.6, 0.8, 1.2, 1.6, 2.0].
  const RunRecord gentle = shipped.Run(0, {200, 0.8, 0.6}), hard_stop = shipped.Run(4, {200, 0.8, 2.0}),
                  hard = shipped.Run(14, {200, 2.5, 2.0});
  for (const RunRecord* r : {&gentle, &hard_stop, &hard}) EXPECT_TRUE(r->pass) << r->run;  // the acceptance
  // The transition loses more the harder it accelerates (measured 0.09 and 0.34 m) ...
  EXPECT_LT(shipped.Metric(gentle, "transition_loss_m"), 0.15);
  EXPECT_GT(shipped.Metric(hard, "transition_loss_m"), 0.25);
  EXPECT_LT(shipped.Metric(hard, "transition_loss_m"), 0.5);
  // ... and the back-transition the harder it stops (0.12 and 0.21 m), with less stall margin
  // (7.2 and 5.6 deg: the pitch-up of the deceleration).
  EXPECT_GT(shipped.Metric(hard_stop, "back_transition_loss_m"), shipped.Metric(gentle, "back_transition_loss_m") + 0.05);
  EXPECT_LT(shipped.Metric(hard_stop, "stall_margin_deg"), shipped.Metric(gentle, "stall_margin_deg") - 0.5);
  EXPECT_LT(shipped.Metric(hard_stop, "stall_margin_deg"), 6.0);
}

TEST(Campaign, ShippedGustPitchCampaignFliesTheSameTurbulencesWithAndWithout) {
  // docs/CONTROL.md ("A gust pitch"): the turbulent mission over seeds 1-20 without and with the gust
  // pitch; run index = 20 option + seed. Seed 11 is the shipped scenario's: run 10 is that scenario
  // with the gust pitch off, flown alone, to the bit; run 30 has it on: the back-transition loses
  // 0.45 m instead of 1.98 m.
  const ShippedCampaign shipped("vtol-mission-gust-pitch.yaml");
  EXPECT_EQ(shipped.c.runs, 40);
  const RunRecord without = shipped.Run(10, {0, 11}), with = shipped.Run(30, {10, 11});
  Scenario alone = LoadScenario(fs::path(TILTROTOR_SOURCE_DIR) / "configs/scenarios/vtol-mission-headwind6-turbulence.yaml");
  alone.control->controller.options.Set("gust_pitch_max_deg", 0.0);
  const ScenarioResult r = RunScenario(alone);
  ASSERT_TRUE(r.closed_loop && r.closed_loop->mission);
  for (const MissionSummaryField& f : MissionSummaryFields()) {
    if (f.name == std::string_view("back_transition_loss_m")) {
      EXPECT_EQ(shipped.Metric(without, f.name), f.value(*r.closed_loop->mission));
    }
  }
  EXPECT_GT(shipped.Metric(without, "back_transition_loss_m"), 1.5);  // measured 1.98 m
  EXPECT_LE(shipped.Metric(with, "back_transition_loss_m"), 1.0);     // measured 0.45 m
  EXPECT_LE(shipped.Metric(with, "transition_loss_m"), 1.0);          // measured 0.87 m
  EXPECT_LT(shipped.Metric(with, "stall_margin_deg"), 3.0);           // measured 1.1°: not the acceptance
}

TEST(Campaign, ShippedLiftMismatchCampaignMeetsTheAcceptanceOnAWrongWing) {
  // docs/CONTROL.md ("A wrong wing"): four of its 14 runs, lqr-corridor on the calm mission designed
  // on a wing whose lift law is the plant's x 0.7 ... 1.3; run index = 7 gust pitch + lift over
  // [0, 10] x [0.7, 0.8, ..., 1.3].
  const ShippedCampaign shipped("vtol-mission-lift-mismatch.yaml");
  EXPECT_EQ(shipped.c.runs, 14);
  const RunRecord low = shipped.Run(0, {0, 0.7}), high = shipped.Run(6, {0, 1.3}), low_gust = shipped.Run(7, {10, 0.7}),
                  high_gust = shipped.Run(13, {10, 1.3});
  for (const RunRecord* r : {&low, &high, &low_gust, &high_gust}) {
    EXPECT_TRUE(r->pass) << r->run;  // the acceptance, 30 % off the wing's lift either way
    EXPECT_GT(shipped.Metric(*r, "stall_margin_deg"), 4.0) << r->run;  // measured 4.5-5.3 deg
  }
  // A model that expects more lift schedules less rotor thrust for the same airspeed, so the
  // forward transition sags more (measured 0.36 m at x 1.3, 0.02 m at x 0.7; 0.20 m matched) ...
  EXPECT_GT(shipped.Metric(high, "transition_loss_m"), shipped.Metric(low, "transition_loss_m") + 0.25);
  // ... and the gust pitch's observer reads the lift that is missing as a downdraft and raises the
  // nose: it gives back a third of that sag (measured 0.24 m).
  EXPECT_LT(shipped.Metric(high_gust, "transition_loss_m"), shipped.Metric(high, "transition_loss_m") - 0.08);
}

TEST(Campaign, ShippedComOffsetsCampaignFliesTheMissionWithTheCoMOffTheDesigns) {
  // docs/CONTROL.md ("The centre of mass off the design's"): four of its 22 runs, lqr-corridor on the
  // calm mission and in a 6 m/s headwind with the plant's CoM moved along x_B; run index = 2 offset
  // + wind over [-0.05, -0.04, ..., 0.05] x [0, -6].
  const ShippedCampaign shipped("vtol-mission-com-offsets.yaml");
  EXPECT_EQ(shipped.c.runs, 22);
  // 3 cm aft the airframe is statically unstable on the wing (the neutral point is 1.6 cm behind the
  // design's CoM), which the design does not know; 5 cm ahead it is over-stable. Both fly the
  // mission to the acceptance in either wind (measured: forward transitions 0.11-0.83 m, least
  // stall margins 6.3-8.5 deg).
  for (const auto& [index, want] : std::vector<std::pair<long, std::vector<double>>>{
           {4, {-0.03, 0}}, {5, {-0.03, -6}}, {20, {0.05, 0}}, {21, {0.05, -6}}}) {
    const RunRecord r = shipped.Run(index, want);
    EXPECT_TRUE(r.pass) << index;
    EXPECT_GT(shipped.Metric(r, "stall_margin_deg"), 5.0) << index;
  }
}

TEST(Campaign, ShippedWingMomentsCampaignMeetsTheAcceptanceOffTheDesignsWing) {
  // docs/CONTROL.md ("The centre of mass off the design's"): two corners of its 3 x 5 grid, the
  // plant's wing C_m0 x C_malpha over [-0.02, 0.02, 0.06] x [-0.5, -0.3, -0.2, -0.1, 0.1];
  // run index = 5 C_m0 + C_malpha.
  const ShippedCampaign shipped("vtol-mission-wing-moments.yaml");
  EXPECT_EQ(shipped.c.runs, 15);
  // The most nose-down, most stable wing, and the most nose-up, statically unstable one (+0.1/rad:
  // the neutral point 0.8 cm ahead of the CoM): both meet the acceptance (measured forward
  // transitions 0.37 and 0.11 m, back-transitions 0.09 and 0.48 m).
  const RunRecord down = shipped.Run(0, {-0.02, -0.5}), up = shipped.Run(14, {0.06, 0.1});
  for (const RunRecord* r : {&down, &up}) EXPECT_TRUE(r->pass) << r->run;
  // With the more nose-up wing the forward transition loses less and the back-transition more.
  EXPECT_GT(shipped.Metric(down, "transition_loss_m"), shipped.Metric(up, "transition_loss_m") + 0.15);
  EXPECT_GT(shipped.Metric(up, "back_transition_loss_m"), shipped.Metric(down, "back_transition_loss_m") + 0.2);
}

TEST(Campaign, ShippedWingControlsCampaignMeetsTheAcceptanceWithTheElevonsAndDragOffTheDesigns) {
  // docs/CONTROL.md ("Elevons and drag off the design's"): the corners of its 4 x 4 grid and the two
  // drags between them as built, the plant's C_m_eta x C_D_p over [-0.075, -0.15, -0.3, -0.6] x
  // [0.02, 0.03, 0.06, 0.1]; run index = 4 C_m_eta + C_D_p.
  const ShippedCampaign shipped("vtol-mission-wing-controls.yaml");
  EXPECT_EQ(shipped.c.runs, 16);
  // A quarter to twice the elevons' pitch authority, two thirds to three times the drag, unknown to
  // the design: each meets the acceptance (measured least stall margins 6.5-7.5 deg, the built
  // vehicle's 7.0).
  for (const auto& [index, want] : std::vector<std::pair<long, std::vector<double>>>{
           {0, {-0.075, 0.02}}, {3, {-0.075, 0.1}}, {12, {-0.6, 0.02}}, {15, {-0.6, 0.1}}}) {
    const RunRecord r = shipped.Run(index, want);
    EXPECT_TRUE(r.pass) << index;
    EXPECT_GT(shipped.Metric(r, "stall_margin_deg"), 5.5) << index;
  }
  // The cruise pays for the drag: per metre of the 16 m/s calm cruise the air takes ½ρV²S ΔC_D more
  // work, and the shaft delivers it through propellers of efficiency η ≤ 1 (and above 0.5 for these;
  // measured 0.72): the energy per km rises by at least that work and by less than twice it.
  const RunRecord low = shipped.Run(8, {-0.3, 0.02}), high = shipped.Run(11, {-0.3, 0.1});
  const PlantScenario& base = shipped.c.base;
  const double drag_work_J_km = 0.5 * base.environment.AirDensity(-20) * 16 * 16 * base.vehicle.wing->area * (0.1 - 0.02) * 1000;
  const double extra = shipped.Metric(high, "cruise_energy_per_km_J") - shipped.Metric(low, "cruise_energy_per_km_J");
  EXPECT_GT(extra, drag_work_J_km);      // 3502 J/km against 2508
  EXPECT_LT(extra, 2 * drag_work_J_km);
}

TEST(Campaign, ShippedTailFaultsCampaignShowsWhatThePitchReliefDoes) {
  // docs/CONTROL.md ("A weaker back rotor"): nine of its 14 runs, lqr-corridor on the calm mission.
  const ShippedCampaign shipped("vtol-mission-tail-faults.yaml");
  EXPECT_EQ(shipped.c.runs, 14);
  // Run index = 7 relief + fault over [0, 10] x [0.5, 0.55, 0.6, 0.65, 0.7, 0.8, 1.0].
  // As built the relief never acts: the two flights are the same.
  const RunRecord built = shipped.Run(6, {0, 1.0}), built_relief = shipped.Run(13, {10, 1.0});
  EXPECT_TRUE(built.pass);
  EXPECT_EQ(shipped.Metric(built, "back_transition_loss_m"), shipped.Metric(built_relief, "back_transition_loss_m"));
  // At 65 % both meet the acceptance, the relief's back-transition losing less (0.29 against 0.79 m).
  const RunRecord at65 = shipped.Run(3, {0, 0.65}), at65_relief = shipped.Run(10, {10, 0.65});
  EXPECT_TRUE(at65.pass);
  EXPECT_TRUE(at65_relief.pass);
  EXPECT_LT(shipped.Metric(at65_relief, "back_transition_loss_m"), shipped.Metric(at65, "back_transition_loss_m") - 0.2);
  // At 60 %, below the level hover's 65.9 %, only the relief meets it (0.78 m against 1.90 m) ...
  const RunRecord at60 = shipped.Run(2, {0, 0.6}), at60_relief = shipped.Run(9, {10, 0.6});
  EXPECT_FALSE(at60.pass);
  EXPECT_GT(shipped.Metric(at60, "back_transition_loss_m"), 1.5);
  EXPECT_TRUE(at60_relief.pass);
  // ... and at 55 % neither, the relief's back-transition losing a fifth as much (1.16 against 5.74 m).
  const RunRecord at55 = shipped.Run(1, {0, 0.55}), at55_relief = shipped.Run(8, {10, 0.55});
  EXPECT_GT(shipped.Metric(at55, "back_transition_loss_m"), 3.0);
  EXPECT_LT(shipped.Metric(at55_relief, "back_transition_loss_m"), 1.5);
  for (const RunRecord* r : {&at60, &at60_relief, &at55, &at55_relief}) EXPECT_LE(shipped.Metric(*r, "landing_error_m"), 0.5);
  // At 50 % the relief's pitch bound (back_rotor_top_max_pitch_deg 50, fading out from 40°) holds the
  // attitude below 45° (measured 43.9°; 49.2° without the bound), and it lands near the point
  // (measured 0.51 m; 0.48 m before the gust pitch).
  const RunRecord at50_relief = shipped.Run(7, {10, 0.5});
  EXPECT_LT(shipped.Metric(at50_relief, "max_attitude_deg"), 45.0);
  EXPECT_LE(shipped.Metric(at50_relief, "landing_error_m"), 0.6);
}

// The still-air mission in the 25 steady winds of vtol-mission-steady-winds.yaml (docs/CONTROL.md): a
// 5 × 5 grid of the wind's north and east components, calm at its centre; lqr-corridor meets the
// acceptance in most of them (measured: 21, 19 before the moment observer; the margin allows one marginal case to flip with another
// compiler's floating-point contraction), in calm air and in 8 m/s from the north (the weathervane and
// the governor), and not at take-off in 11.3 m/s from the south-west (a ground impact).
TEST(Campaign, ShippedSteadyWindsCampaignMeetsTheAcceptanceInMostWinds) {
  const Campaign c = LoadCampaign(fs::path(TILTROTOR_SOURCE_DIR) / "configs/campaigns/vtol-mission-steady-winds.yaml");
  ASSERT_EQ(c.runs, 25);
  int passed = 0;
  for (long i = 0; i < c.runs; ++i) {
    const RunRecord r = RunCampaignIndex(c, i);
    ASSERT_EQ(r.parameters.size(), 2u);
    passed += r.pass;
    if (r.parameters[0] == 0 && r.parameters[1] == 0) {
      EXPECT_TRUE(r.pass) << "calm";
    }
    if (r.parameters[0] == -8 && r.parameters[1] == 0) {
      EXPECT_TRUE(r.pass) << "8 m/s from the north";
    }
    if (r.parameters[0] == 8 && r.parameters[1] == 8) {
      EXPECT_EQ(r.status, "ground_impact");
    }
  }
  EXPECT_GE(passed, 20);
}

}  // namespace
}  // namespace tiltrotor
