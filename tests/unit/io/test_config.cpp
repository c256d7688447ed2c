// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the vehicle/scenario loader (src/io/config.cpp): the shipped vehicle files, every schedule
// term type, unit conversions, every rejection case (file, line, key and value in the message), and
// docs/simulate.md checked against the loader.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <numbers>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "../test_support.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/wind.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;
using test::ExpectConfigError;

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kRpm = 2 * std::numbers::pi / 60;

std::string SourcePath(const std::string& rel) { return std::string(TILTROTOR_SOURCE_DIR) + "/" + rel; }

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A vehicle file whose line numbers the error tests rely on (line N of the text is line N here).
const char* const kBaseVehicle =
    "name: test\n"                                                      // 1
    "mass_kg: 1.0\n"                                                    // 2
    "inertia_kg_m2: {xx: 0.0165, yy: 0.025, zz: 0.0282, xz: 4.8e-5}\n"  // 3
    "rotors:\n"                                                         // 4
    "  left:\n"                                                         // 5
    "    position_m: [0.12, -0.20, 0]\n"                                // 6
    "    kT_N_s2: 3.75e-6\n"                                            // 7
    "    spin: cw\n"                                                    // 8
    "    omega_max_rad_s: 1171\n"                                       // 9
    "  right:\n"                                                        // 10
    "    position_m: [0.12, 0.20, 0]\n"                                 // 11
    "    kT_N_s2: 3.75e-6\n"                                            // 12
    "    spin: ccw\n"                                                   // 13
    "    omega_max_rad_s: 1171\n"                                       // 14
    "  back:\n"                                                         // 15
    "    position_m: [-0.24, 0, 0]\n"                                   // 16
    "    kT_N_s2: 3.75e-6\n"                                            // 17
    "    spin: ccw\n"                                                   // 18
    "    omega_max_rad_s: 1171\n"                                       // 19
    "tilt: {min_deg: -10, max_deg: 100}\n";                             // 20

/// kBaseVehicle with the given lines (1-based) replaced, each by one line of text.
std::string VehicleWithLines(const std::map<int, std::string>& replacements) {
  return test::ReplaceLines(kBaseVehicle, replacements);
}
std::string VehicleWithLine(int line, const std::string& text) { return VehicleWithLines({{line, text}}); }

/// A fresh temporary directory per test, removed afterwards.
class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ =
        fs::temp_directory_path() /
        ("tiltrotor_config_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
         "_" + std::to_string(rd()));
    fs::create_directories(dir_);
    vehicle_ = Write("vehicle.yaml", kBaseVehicle);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  /// A scenario "vehicle: vehicle.yaml / duration_s: 2" plus `rest` (which starts at line 3).
  fs::path WriteScenario(const std::string& rest, const std::string& name = "scenario.yaml") {
    return Write(name, "vehicle: vehicle.yaml\nduration_s: 2\n" + rest);
  }

  fs::path dir_;
  fs::path vehicle_;
};


// ---- the shipped vehicle files --------------------------------------------------------------------------

TEST(ConfigVehicle, Tt1MatchesVehicleDefaults) {
  const VehicleParams v = LoadVehicle(SourcePath("configs/vehicles/tt1.yaml"));
  EXPECT_EQ(v.name, "TT-1");
  EXPECT_DOUBLE_EQ(v.mass, 1.0);
  Eigen::Matrix3d J;
  J << 0.0165, 0, -4.8e-5, 0, 0.025, 0, -4.8e-5, 0, 0.0282;
  EXPECT_EQ(v.inertia, J);
  const Eigen::Vector3d positions[3] = {{0.12, -0.20, 0}, {0.12, 0.20, 0}, {-0.24, 0, 0}};
  const int sigma[3] = {-1, +1, +1};  // left cw, right ccw, back ccw
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(kRotorNames[i]);
    const RotorParams& r = v.rotors[i];
    EXPECT_EQ(r.position_B, positions[i]);
    EXPECT_DOUBLE_EQ(r.k_T, 3.75e-6);
    EXPECT_DOUBLE_EQ(r.k_Q, 5.0e-8);
    EXPECT_EQ(r.sigma, sigma[i]);
    EXPECT_DOUBLE_EQ(r.inertia, 2.9e-5);
    EXPECT_DOUBLE_EQ(r.omega_min, 0);
    EXPECT_DOUBLE_EQ(r.omega_max, 1171);
    EXPECT_DOUBLE_EQ(r.tau_up, 0.0125);
    EXPECT_DOUBLE_EQ(r.tau_down, 0.025);
    EXPECT_DOUBLE_EQ(r.k_drag, 8.06e-5);
  }
  EXPECT_DOUBLE_EQ(v.tilt.delta_min, -10 * kDeg);
  EXPECT_DOUBLE_EQ(v.tilt.delta_max, 100 * kDeg);
  EXPECT_DOUBLE_EQ(v.tilt.tau, 0.10);
  EXPECT_DOUBLE_EQ(v.tilt.rate_max, 250 * kDeg);
  EXPECT_EQ(v.aero.area, Eigen::Vector3d(0.02, 0.02, 0.08));
  EXPECT_EQ(v.aero.cd, Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(v.aero.wetted_area, Eigen::Vector3d(0.05, 0.05, 0.10));
  EXPECT_DOUBLE_EQ(v.aero.reference_length, 0.45);
  EXPECT_EQ(v.aero.center_of_pressure_B, Eigen::Vector3d::Zero());
  EXPECT_TRUE(v.components.On("gravity"));
  EXPECT_TRUE(v.components.On("rotor_thrust"));
  EXPECT_TRUE(v.components.On("rotor_reaction"));
  EXPECT_TRUE(v.components.On("rotor_gyroscopic"));
  EXPECT_TRUE(v.components.On("aero_drag"));
  EXPECT_FALSE(v.components.On("rotor_h_force"));
  // VEHICLE_DEFAULTS row 11: TT-1 hovers at about 934 rad/s per rotor.
  const HoverTrim trim = SolveHoverTrim(Model<double>(v, EnvironmentParams{}));
  EXPECT_NEAR(trim.u[kBack], 934, 2);
}

TEST(ConfigVehicle, SpecExampleMatchesModelSpec) {
  const VehicleParams v = LoadVehicle(SourcePath("configs/vehicles/spec-example.yaml"));
  EXPECT_EQ(v.name, "spec-example");
  EXPECT_DOUBLE_EQ(v.mass, 2.0);
  EXPECT_DOUBLE_EQ(v.inertia(0, 0), 0.030);
  EXPECT_DOUBLE_EQ(v.inertia(1, 1), 0.040);
  EXPECT_DOUBLE_EQ(v.inertia(2, 2), 0.060);
  EXPECT_DOUBLE_EQ(v.inertia(0, 2), -0.002);
  EXPECT_DOUBLE_EQ(v.inertia(2, 0), -0.002);
  EXPECT_DOUBLE_EQ(v.inertia(0, 1), 0);
  EXPECT_DOUBLE_EQ(v.inertia(1, 2), 0);
  const Eigen::Vector3d positions[3] = {{0.10, -0.30, -0.05}, {0.10, 0.30, -0.05}, {-0.40, 0, -0.02}};
  const double kT[3] = {1.5e-5, 1.5e-5, 1.0e-5}, kQ[3] = {2.5e-7, 2.5e-7, 1.6e-7}, Ir[3] = {6e-5, 6e-5, 3e-5};
  const int sigma[3] = {+1, -1, +1};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(kRotorNames[i]);
    EXPECT_EQ(v.rotors[i].position_B, positions[i]);
    EXPECT_DOUBLE_EQ(v.rotors[i].k_T, kT[i]);
    EXPECT_DOUBLE_EQ(v.rotors[i].k_Q, kQ[i]);
    EXPECT_EQ(v.rotors[i].sigma, sigma[i]);
    EXPECT_DOUBLE_EQ(v.rotors[i].inertia, Ir[i]);
    EXPECT_DOUBLE_EQ(v.rotors[i].omega_max, 1500);
    EXPECT_DOUBLE_EQ(v.rotors[i].tau_up, 0.0125);
    EXPECT_DOUBLE_EQ(v.rotors[i].tau_down, 0.025);
  }
  EXPECT_DOUBLE_EQ(v.tilt.delta_min, -10 * kDeg);
  EXPECT_DOUBLE_EQ(v.tilt.delta_max, 100 * kDeg);
  EXPECT_DOUBLE_EQ(v.tilt.tau, 0.1);
  EXPECT_DOUBLE_EQ(v.tilt.rate_max, 250 * kDeg);
  EXPECT_EQ(v.aero.area, Eigen::Vector3d(0.04, 0.08, 0.20));
  EXPECT_EQ(v.aero.cd, Eigen::Vector3d(1.0, 1.1, 1.2));
  EXPECT_EQ(v.aero.wetted_area, Eigen::Vector3d(0.10, 0.10, 0.40));
  EXPECT_DOUBLE_EQ(v.aero.reference_length, 0.60);
  EXPECT_EQ(v.aero.center_of_pressure_B, Eigen::Vector3d::Zero());
  EXPECT_TRUE(v.components.On("aero_drag"));
  EXPECT_FALSE(v.components.On("rotor_h_force"));
}

TEST_F(ConfigTest, VehicleDefaultsForOmittedKeys) {
  const VehicleParams v = LoadVehicle(vehicle_);
  const VehicleParams d;
  EXPECT_EQ(v.name, "test");
  EXPECT_DOUBLE_EQ(v.rotors[kLeft].k_Q, 0);
  EXPECT_DOUBLE_EQ(v.rotors[kLeft].inertia, 0);
  EXPECT_DOUBLE_EQ(v.rotors[kLeft].omega_min, 0);
  EXPECT_DOUBLE_EQ(v.rotors[kLeft].tau_up, RotorParams{}.tau_up);
  EXPECT_DOUBLE_EQ(v.rotors[kLeft].tau_down, RotorParams{}.tau_down);
  EXPECT_DOUBLE_EQ(v.rotors[kLeft].k_drag, 0);
  EXPECT_DOUBLE_EQ(v.tilt.tau, d.tilt.tau);
  EXPECT_DOUBLE_EQ(v.tilt.rate_max, d.tilt.rate_max);
  EXPECT_EQ(v.aero.area, d.aero.area);
  EXPECT_DOUBLE_EQ(v.aero.reference_length, d.aero.reference_length);
  EXPECT_EQ(v.components.On("aero_drag"), d.components.On("aero_drag"));
  EXPECT_EQ(v.components.On("rotor_gyroscopic"), d.components.On("rotor_gyroscopic"));

  // Without name, omega_max and tilt: the struct defaults.
  const VehicleParams m = LoadVehicle(Write(
      "minimal.yaml", VehicleWithLines({{1, "#"}, {9, "    #"}, {14, "    #"}, {19, "    #"}, {20, "#"}})));
  EXPECT_EQ(m.name, "unnamed");
  EXPECT_DOUBLE_EQ(m.rotors[kBack].omega_max, RotorParams{}.omega_max);
  EXPECT_DOUBLE_EQ(m.tilt.delta_min, d.tilt.delta_min);
  EXPECT_DOUBLE_EQ(m.tilt.delta_max, d.tilt.delta_max);
}

TEST_F(ConfigTest, VehicleUnitVariantsAndProductsOfInertia) {
  std::string text =
      VehicleWithLine(3, "inertia_kg_m2: {xx: 1, yy: 2, zz: 2.5, xy: 0.1, xz: -0.2, yz: 0.3}") +
      "aero: {area_m2: [1, 2, 3], center_of_pressure_m: [0.1, 0, -0.1]}\n"
      "components: {rotor_h_force: true, gravity: false}\n";
  const std::string left_max = "omega_max_rad_s: 1171";  // the first one is the left rotor's
  text.replace(text.find(left_max), left_max.size(), "omega_max_rpm: 6000");
  const std::string tilt = "tilt: {min_deg: -10, max_deg: 100}";
  text.replace(text.find(tilt), tilt.size(), "tilt: {min: -0.5, max: 2.0, tau_s: 0.2, rate_max_rad_s: 3}");
  const VehicleParams v = LoadVehicle(Write("units.yaml", text));
  Eigen::Matrix3d J;
  J << 1, -0.1, 0.2, -0.1, 2, -0.3, 0.2, -0.3, 2.5;
  EXPECT_EQ(v.inertia, J);
  EXPECT_DOUBLE_EQ(v.rotors[kLeft].omega_max, 6000 * kRpm);
  EXPECT_DOUBLE_EQ(v.rotors[kRight].omega_max, 1171);
  EXPECT_DOUBLE_EQ(v.tilt.delta_min, -0.5);
  EXPECT_DOUBLE_EQ(v.tilt.delta_max, 2.0);
  EXPECT_DOUBLE_EQ(v.tilt.tau, 0.2);
  EXPECT_DOUBLE_EQ(v.tilt.rate_max, 3);
  EXPECT_EQ(v.aero.area, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(v.aero.center_of_pressure_B, Eigen::Vector3d(0.1, 0, -0.1));
  EXPECT_TRUE(v.components.On("rotor_h_force"));
  EXPECT_FALSE(v.components.On("gravity"));
  EXPECT_TRUE(v.components.On("rotor_thrust"));
}

// ---- scenarios -------------------------------------------------------------------------------------------

TEST_F(ConfigTest, ScenarioDefaults) {
  const Scenario s = LoadScenario(WriteScenario(""));
  const SimulationOptions d;
  EXPECT_EQ(s.name, "scenario");
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.vehicle.name, "test");
  EXPECT_DOUBLE_EQ(s.options.duration, 2);
  EXPECT_DOUBLE_EQ(s.options.input_rate, d.input_rate);
  EXPECT_DOUBLE_EQ(s.options.output_rate, d.output_rate);
  EXPECT_EQ(s.options.ideal_actuators, d.ideal_actuators);
  EXPECT_EQ(s.options.integrator.type, IntegratorType::kRk4);
  EXPECT_DOUBLE_EQ(s.options.integrator.dt, d.integrator.dt);
  EXPECT_FALSE(s.options.termination.ground_altitude.has_value());
  EXPECT_DOUBLE_EQ(s.options.termination.max_rate, d.termination.max_rate);
  EXPECT_DOUBLE_EQ(s.environment.gravity, 9.80665);
  EXPECT_EQ(s.initial.x0, Vector12<double>::Zero());
  EXPECT_FALSE(s.initial.actuators.has_value());
  EXPECT_EQ(s.wind.constant_N, Eigen::Vector3d::Zero());
  EXPECT_TRUE(s.wind.gusts.empty());
  EXPECT_FALSE(s.wind.turbulence.has_value());
  EXPECT_EQ(s.inputs.Evaluate(1.0), Vector5d::Zero());
}

TEST_F(ConfigTest, ScenarioEveryTermTypeAndUnit) {
  const Scenario s = LoadScenario(WriteScenario(
      "inputs:\n"
      "  rate_hz: 250\n"
      "  omega_l: 100\n"
      "  omega_r_rpm: [{type: constant, value: 600}, {type: step, t_s: 1, value: 60}, {type: step, t_s: 2, "
      "value: 60}]\n"
      "  omega_b: {type: ramp, t_start_s: 1, t_end_s: 3, from: 100, to: 300}\n"
      "  delta_l_deg: {type: table, t_s: [0, 1, 3], value: [0, 10, -10]}\n"
      "  delta_r_deg: [{type: sine, amplitude: 5, frequency_hz: 0.25, phase_deg: 90}, 2]\n"));
  EXPECT_DOUBLE_EQ(s.options.input_rate, 250);
  using Type = ScheduleTerm::Type;
  ASSERT_EQ(s.inputs.channels()[1].size(), 3u);
  EXPECT_EQ(s.inputs.channels()[1][1].type, Type::kStep);
  EXPECT_EQ(s.inputs.channels()[2][0].type, Type::kRamp);
  EXPECT_EQ(s.inputs.channels()[3][0].type, Type::kTable);
  EXPECT_EQ(s.inputs.channels()[4][0].type, Type::kSine);
  EXPECT_DOUBLE_EQ(s.inputs.channels()[4][0].phase, std::numbers::pi / 2);

  const Vector5d u0 = s.inputs.Evaluate(0);
  EXPECT_DOUBLE_EQ(u0[0], 100);
  EXPECT_NEAR(u0[1], 600 * kRpm, 1e-12);
  EXPECT_DOUBLE_EQ(u0[2], 100);
  EXPECT_DOUBLE_EQ(u0[3], 0);
  EXPECT_NEAR(u0[4], 7 * kDeg, 1e-15);

  const Vector5d u15 = s.inputs.Evaluate(1.5);
  EXPECT_NEAR(u15[1], 660 * kRpm, 1e-12);
  EXPECT_DOUBLE_EQ(u15[2], 150);
  EXPECT_NEAR(u15[3], 5 * kDeg, 1e-15);
  EXPECT_NEAR(u15[4], (5 * std::sin(2 * std::numbers::pi * 0.25 * 1.5 + std::numbers::pi / 2) + 2) * kDeg,
              1e-15);

  const Vector5d u2 = s.inputs.Evaluate(2);
  EXPECT_NEAR(u2[1], 720 * kRpm, 1e-12);
  EXPECT_DOUBLE_EQ(u2[2], 200);
  EXPECT_NEAR(u2[3], 0, 1e-15);

  const Vector5d u5 = s.inputs.Evaluate(5);
  EXPECT_DOUBLE_EQ(u5[2], 300);
  EXPECT_NEAR(u5[3], -10 * kDeg, 1e-15);

  // A phase in rad.
  const Scenario r = LoadScenario(WriteScenario(
      "inputs: {delta_l: {type: sine, amplitude: 0.1, frequency_hz: 1, phase: 0.5}}\n", "rad.yaml"));
  EXPECT_DOUBLE_EQ(r.inputs.Evaluate(0.1)[3], 0.1 * std::sin(2 * std::numbers::pi * 0.1 + 0.5));
}

TEST_F(ConfigTest, ScenarioTrimTermEqualsSolveHoverTrim) {
  const Scenario s =
      LoadScenario(WriteScenario("initial_state: {x: 5, y: -3, z: -20, psi_deg: 45}\n"
                                 "inputs:\n"
                                 "  omega_l: {type: trim}\n"
                                 "  omega_r: {type: trim}\n"
                                 "  omega_b_rpm: [{type: trim}, {type: step, t_s: 1, value: 100}]\n"
                                 "  delta_l_deg: {type: trim}\n"
                                 "  delta_r: [{type: trim}]\n"));
  const HoverTrim trim = SolveHoverTrim(Model<double>(LoadVehicle(vehicle_), EnvironmentParams{}), 45 * kDeg,
                                        Eigen::Vector3d(5, -3, -20));
  // Loaded as data: the terms are placeholders, each where the file has it, until the run resolves them.
  EXPECT_EQ(s.inputs.channels()[2][0].type, ScheduleTerm::Type::kTrim);
  EXPECT_EQ(s.inputs.channels()[2][0].where.key, "inputs.omega_b_rpm[0]");
  const InputSchedule inputs = ResolvedInputs(s);
  const Vector5d u0 = inputs.Evaluate(0);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(u0[i], trim.u[i]) << i;
  EXPECT_GT(trim.u[0], 900);  // a real hover speed, not a default
  EXPECT_DOUBLE_EQ(inputs.Evaluate(1)[2], trim.u[2] + 100 * kRpm);
  EXPECT_DOUBLE_EQ(s.initial.x0[8], 45 * kDeg);
}

TEST_F(ConfigTest, ScenarioAllSections) {
  const Scenario s = LoadScenario(Write(
      "all.yaml",
      "name: all-sections\n"
      "description: every section\n"
      "vehicle: vehicle.yaml\n"
      "duration_s: 3.5\n"
      "environment: {gravity_m_s2: 9.81, origin_altitude_m: 500}\n"
      "wind:\n"
      "  constant_m_s: [1, 2, 0]\n"
      "  gusts:\n"
      "    - {t_start_s: 1, duration_s: 0.5, amplitude_m_s: [0, 3, 0]}\n"
      "    - {t_start_s: 2, duration_s: 1, amplitude_m_s: [0, 0, -1]}\n"
      "  turbulence: {sigma_m_s: [1, 0.5, 0.25], scale_length_m: [100, 90, 20], airspeed_m_s: 8,\n"
      "               sample_rate_hz: 100, seed: 42}\n"
      "initial_state: {x: 1, y: 2, z: -30, u: 3, v: 4, w: 5, phi_deg: 10, theta: 0.1, psi_deg: -90,\n"
      "                p_deg_s: 30, q: 0.2, r_deg_s: -45}\n"
      "initial_actuators: {omega_l_rpm: 6000, omega_r: 500, omega_b: 400, delta_l_deg: 10, delta_r: 0.1}\n"
      "actuators: {ideal: true}\n"
      "integrator: {type: dopri5, dt_s: 0.002, rtol: 1e-6, atol: 1e-9, dt_min_s: 1e-10}\n"
      "output: {rate_hz: 50}\n"
      "termination: {ground_altitude_m: -5, max_speed_m_s: 80, max_rate_deg_s: 360, max_distance_m: "
      "2000}\n"));
  EXPECT_EQ(s.name, "all-sections");
  EXPECT_EQ(s.description, "every section");
  EXPECT_DOUBLE_EQ(s.options.duration, 3.5);
  EXPECT_DOUBLE_EQ(s.environment.gravity, 9.81);
  EXPECT_DOUBLE_EQ(s.environment.origin_altitude, 500);
  EXPECT_EQ(s.wind.constant_N, Eigen::Vector3d(1, 2, 0));
  ASSERT_EQ(s.wind.gusts.size(), 2u);
  EXPECT_DOUBLE_EQ(s.wind.gusts[0].t_start, 1);
  EXPECT_DOUBLE_EQ(s.wind.gusts[0].duration, 0.5);
  EXPECT_EQ(s.wind.gusts[0].amplitude_N, Eigen::Vector3d(0, 3, 0));
  EXPECT_EQ(s.wind.gusts[1].amplitude_N, Eigen::Vector3d(0, 0, -1));
  ASSERT_TRUE(s.wind.turbulence.has_value());
  EXPECT_EQ(s.wind.turbulence->sigma, Eigen::Vector3d(1, 0.5, 0.25));
  EXPECT_EQ(s.wind.turbulence->scale_length, Eigen::Vector3d(100, 90, 20));
  EXPECT_EQ(s.wind.turbulence->airspeed, 8.0);
  EXPECT_DOUBLE_EQ(s.wind.turbulence->sample_rate, 100);
  EXPECT_EQ(s.wind.turbulence->seed, 42u);
  Vector12<double> x0;
  x0 << 1, 2, -30, 3, 4, 5, 10 * kDeg, 0.1, -90 * kDeg, 30 * kDeg, 0.2, -45 * kDeg;
  for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(s.initial.x0[i], x0[i]) << i;
  ASSERT_TRUE(s.initial.actuators.has_value());
  EXPECT_DOUBLE_EQ((*s.initial.actuators)[0], 6000 * kRpm);
  EXPECT_DOUBLE_EQ((*s.initial.actuators)[1], 500);
  EXPECT_DOUBLE_EQ((*s.initial.actuators)[2], 400);
  EXPECT_DOUBLE_EQ((*s.initial.actuators)[3], 10 * kDeg);
  EXPECT_DOUBLE_EQ((*s.initial.actuators)[4], 0.1);
  EXPECT_TRUE(s.options.ideal_actuators);
  EXPECT_EQ(s.options.integrator.type, IntegratorType::kDopri5);
  EXPECT_DOUBLE_EQ(s.options.integrator.dt, 0.002);
  EXPECT_DOUBLE_EQ(s.options.integrator.rtol, 1e-6);
  EXPECT_DOUBLE_EQ(s.options.integrator.atol, 1e-9);
  EXPECT_DOUBLE_EQ(s.options.integrator.dt_min, 1e-10);
  EXPECT_DOUBLE_EQ(s.options.output_rate, 50);
  EXPECT_EQ(s.options.termination.ground_altitude, -5.0);
  EXPECT_DOUBLE_EQ(s.options.termination.max_speed, 80);
  EXPECT_DOUBLE_EQ(s.options.termination.max_rate, 360 * kDeg);
  EXPECT_DOUBLE_EQ(s.options.termination.max_distance, 2000);
}

TEST_F(ConfigTest, ScenarioTurbulenceIntensityClasses) {
  // Explicit altitude; and the default: initial height above the ground (-z0 - ground), at least 3 m.
  const Scenario a = LoadScenario(
      WriteScenario("wind: {turbulence: {intensity: moderate, altitude_m: 50, seed: 0}}\n", "a.yaml"));
  const TurbulenceParams ta = LowAltitudeTurbulence(15.4, 50);
  ASSERT_TRUE(a.wind.turbulence.has_value());
  EXPECT_EQ(a.wind.turbulence->sigma, ta.sigma);
  EXPECT_EQ(a.wind.turbulence->scale_length, ta.scale_length);
  EXPECT_EQ(a.wind.turbulence->seed, 0u);
  EXPECT_FALSE(a.wind.turbulence->airspeed.has_value());

  const Scenario b =
      LoadScenario(WriteScenario("initial_state: {z: -40}\ntermination: {ground_altitude_m: -10}\n"
                                 "wind: {turbulence: {intensity: severe}}\n",
                                 "b.yaml"));
  EXPECT_EQ(b.wind.turbulence->sigma, LowAltitudeTurbulence(23.1, 50).sigma);

  const Scenario c =
      LoadScenario(WriteScenario("initial_state: {z: -1}\nwind: {turbulence: {intensity: light}}\n"
                                 "termination: {ground_altitude_m: null}\n",
                                 "c.yaml"));
  EXPECT_EQ(c.wind.turbulence->sigma, LowAltitudeTurbulence(7.7, 3).sigma);
  EXPECT_FALSE(c.options.termination.ground_altitude.has_value());
  EXPECT_NE(c.wind.turbulence->sigma, LowAltitudeTurbulence(7.7, 50).sigma);

  // The class's own parameter, the wind at 20 ft: moderate is W20 = 15.4 m/s; and the W20 of a 6 m/s
  // wind at 20 m (docs/simulate.md): σ_w = 0.1 W20, σ_u = σ_v = σ_w / (0.177 + 0.000823 h[ft])^0.4.
  const Scenario d = LoadScenario(WriteScenario("wind: {turbulence: {w20_m_s: 15.4, altitude_m: 50}}\n", "d.yaml"));
  EXPECT_EQ(d.wind.turbulence->sigma, ta.sigma);
  EXPECT_EQ(d.wind.turbulence->scale_length, ta.scale_length);
  const Scenario e = LoadScenario(WriteScenario("wind: {turbulence: {w20_m_s: 4.83, altitude_m: 20}}\n", "e.yaml"));
  const double sigma_w = 0.483, sigma_u = sigma_w / std::pow(0.177 + 0.000823 * 20 / 0.3048, 0.4);
  EXPECT_NEAR(sigma_u, 0.868, 5e-4);
  EXPECT_NEAR(e.wind.turbulence->sigma.x(), sigma_u, 1e-12);
  EXPECT_NEAR(e.wind.turbulence->sigma.y(), sigma_u, 1e-12);
  EXPECT_NEAR(e.wind.turbulence->sigma.z(), sigma_w, 1e-12);
}

TEST_F(ConfigTest, ScenarioVehiclePathIsRelativeToTheScenario) {
  Write("vehicles/v.yaml", VehicleWithLine(1, "name: relative"));
  const Scenario s = LoadScenario(Write("scenarios/s.yaml", "vehicle: ../vehicles/v.yaml\nduration_s: 1\n"));
  EXPECT_EQ(s.vehicle.name, "relative");
  EXPECT_EQ(s.name, "s");
  const Scenario abs = LoadScenario(Write(
      "abs.yaml", "vehicle: " + SourcePath("configs/vehicles/spec-example.yaml") + "\nduration_s: 1\n"));
  EXPECT_DOUBLE_EQ(abs.vehicle.mass, 2.0);
}

TEST_F(ConfigTest, ScenarioInlineVehicle) {
  std::string text = "vehicle:\n";
  std::istringstream in(kBaseVehicle);
  for (std::string l; std::getline(in, l);) text += "  " + l + "\n";
  const Scenario s = LoadScenario(Write("inline.yaml", text + "duration_s: 1\n"));
  EXPECT_EQ(s.vehicle.name, "test");
  EXPECT_EQ(s.vehicle.rotors[kRight].sigma, +1);
  EXPECT_DOUBLE_EQ(s.vehicle.tilt.delta_max, 100 * kDeg);
}

// ---- rejections: every case names the file, the line, the key and the value -----------------------------

TEST_F(ConfigTest, ErrorMessageFormat) {
  // The documented example, exactly: line 7 column 10 is the value of `mass_kg: -1`.
  const fs::path f = Write("x.yaml", "name: x\n#\n#\n#\n#\n#\nmass_kg: -1\n");
  const std::string what = ExpectConfigError([&] { LoadVehicle(f); }, f, 7, "mass_kg", {});
  EXPECT_EQ(what, f.string() + ":7:10: key 'mass_kg': value -1 is out of range: expected a mass > 0 kg");
}

TEST_F(ConfigTest, ErrorMalformedYaml) {
  const fs::path f = WriteScenario("inputs: {omega_l: [1, 2}\n");
  try {
    LoadScenario(f);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), f.string());
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_GT(e.column(), 0);
    EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
  }
  const fs::path g = Write("indent.yaml", "mass_kg: 1\n  name: x\n");
  try {
    LoadVehicle(g);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find(g.string() + ":2:"), std::string::npos) << e.what();
  }
}

TEST_F(ConfigTest, ErrorUnknownKeys) {
  const fs::path a = Write("a.yaml", VehicleWithLine(2, "mass_gk: 1.0"));
  const std::string wa = ExpectConfigError([&] { LoadVehicle(a); }, a, 2, "mass_gk",
                                           {"unknown key 'mass_gk'", "did you mean 'mass_kg'?",
                                            "valid keys here: "
                                            "name, description"});
  const fs::path b = Write("b.yaml", VehicleWithLine(7, "    kT_N_s: 3.75e-6"));
  ExpectConfigError([&] { LoadVehicle(b); }, b, 7, "rotors.left.kT_N_s",
                    {"did you mean 'kT_N_s2'?", "position_m"});
  const fs::path c = Write("c.yaml", VehicleWithLine(20, "tilt: {min_deg: -10, max: 1.5, rate_max: 3}"));
  ExpectConfigError([&] { LoadVehicle(c); }, c, 20, "tilt.rate_max", {"did you mean 'rate_max_rad_s'?"});
  const fs::path d = WriteScenario("initial_state: {z: -3}\nwobble: 3\n");
  const std::string wd =
      ExpectConfigError([&] { LoadScenario(d); }, d, 4, "wobble", {"unknown key 'wobble'"});
  EXPECT_EQ(wd.find("did you mean"), std::string::npos) << wd;
  const fs::path e = WriteScenario("duration: 2\n");  // missing unit suffix
  ExpectConfigError([&] { LoadScenario(e); }, e, 3, "duration", {"did you mean 'duration_s'?"});
  const fs::path f =
      WriteScenario("wind:\n  gusts:\n    - {t_start_s: 1, duraton_s: 1, amplitude_m_s: [1, 0, 0]}\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 5, "wind.gusts[0].duraton_s",
                    {"did you mean 'duration_s'?"});
  const fs::path g = WriteScenario("inputs:\n  omega_l: {type: step, t_s: 1, value: 2, amplitude: 3}\n");
  ExpectConfigError([&] { LoadScenario(g); }, g, 4, "inputs.omega_l.amplitude",
                    {"unknown key 'amplitude'", "valid keys here: type, t_s, value"});
  const fs::path h = WriteScenario("inputs: {omega_left: 3}\n");
  ExpectConfigError([&] { LoadScenario(h); }, h, 3, "inputs.omega_left", {"did you mean 'omega_l'?"});
  const fs::path i = WriteScenario("duration_s: 3\n");  // given twice
  ExpectConfigError([&] { LoadScenario(i); }, i, 3, "duration_s", {"given twice", "line 2"});
}

TEST_F(ConfigTest, ErrorWrongTypes) {
  struct Case {
    int line;
    std::string text, key;
    std::vector<std::string> pieces;
  };
  const Case vehicle_cases[] = {
      {2, "mass_kg: \"1.0\"", "mass_kg", {"value \"1.0\" is a quoted string", "expected a mass > 0 kg"}},
      {2, "mass_kg: heavy", "mass_kg", {"value heavy is not a number", "expected a mass > 0 kg"}},
      {2, "mass_kg: [1, 2]", "mass_kg", {"value [1, 2] is a list", "expected a mass"}},
      {2, "mass_kg:", "mass_kg", {"no value given", "expected a mass"}},
      {6, "    position_m: 5", "rotors.left.position_m", {"value 5 is not a list", "3 numbers"}},
      {6, "    position_m: {x: 1}", "rotors.left.position_m", {"value {x: 1} is a mapping"}},
      {3, "inertia_kg_m2: [1, 2, 3]", "inertia_kg_m2", {"value [1, 2, 3] is a list", "expected a mapping"}},
      {8, "    spin: [cw]", "rotors.left.spin", {"value [cw] is a list", "ccw, cw"}},
      {20, "tilt: {min_deg: -10, max_deg: true}", "tilt.max_deg", {"value true is not a number", "in deg"}},
  };
  for (const Case& c : vehicle_cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = Write("v.yaml", VehicleWithLine(c.line, c.text));
    std::string what = ExpectConfigError([&] { LoadVehicle(f); }, f, c.line, c.key, {});
    for (const std::string& p : c.pieces) EXPECT_NE(what.find(p), std::string::npos) << p << " | " << what;
  }
  const fs::path r =
      Write("r.yaml", "name: x\nmass_kg: 1\ninertia_kg_m2: {xx: 1, yy: 1, zz: 1}\nrotors: 3\n");
  ExpectConfigError([&] { LoadVehicle(r); }, r, 4, "rotors",
                    {"value 3 is not a mapping", "left, right, back"});
  const fs::path b = Write("b.yaml", std::string(kBaseVehicle) + "components: {aero_drag: yes}\n");
  ExpectConfigError([&] { LoadVehicle(b); }, b, 21, "components.aero_drag", {"value yes is not a boolean"});
  const Case scenario_cases[] = {
      {3, "wind: {constant_m_s: 3}", "wind.constant_m_s", {"value 3 is not a list"}},
      {3, "wind: {gusts: {t_start_s: 1}}", "wind.gusts", {"is a mapping", "a list of gust mappings"}},
      {3, "inputs: {omega_l: trim}", "inputs.omega_l", {"value trim is not a number", "a term mapping"}},
      {3, "inputs: {omega_l: [[1]]}", "inputs.omega_l[0]", {"value [1] is a list"}},
      {3, "initial_actuators: [1]", "initial_actuators", {"value [1] is a list", "'commanded' or a mapping"}},
      {3, "name: [a]", "name", {"value [a] is a list"}},
      {3,
       "wind: {turbulence: {intensity: light, seed: 1.5}}",
       "wind.turbulence.seed",
       {"value 1.5 is not a non-negative integer"}},
      {3,
       "wind: {turbulence: {intensity: light, seed: -1}}",
       "wind.turbulence.seed",
       {"value -1 is out of range", "integer >= 0"}},
      {3,
       "termination: {ground_altitude_m: low}",
       "termination.ground_altitude_m",
       {"value low is not a number"}},
      {3, "actuators: {ideal: 1}", "actuators.ideal", {"value 1 is not a boolean"}},
  };
  for (const Case& c : scenario_cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = WriteScenario(c.text + "\n");
    std::string what = ExpectConfigError([&] { LoadScenario(f); }, f, c.line, c.key, {});
    for (const std::string& p : c.pieces) EXPECT_NE(what.find(p), std::string::npos) << p << " | " << what;
  }
}

TEST_F(ConfigTest, ErrorMissingRequiredFields) {
  // Reported at the mapping that should contain the key.
  const fs::path a = Write("a.yaml", VehicleWithLine(7, "    # no kT"));
  ExpectConfigError([&] { LoadVehicle(a); }, a, 6, "rotors.left.kT_N_s2",
                    {"required key 'kT_N_s2' is missing", "thrust coefficient"});
  const fs::path b = Write("b.yaml", VehicleWithLine(3, "inertia_kg_m2: {xx: 1, zz: 1}"));
  ExpectConfigError([&] { LoadVehicle(b); }, b, 3, "inertia_kg_m2.yy", {"required key 'yy' is missing"});
  const fs::path c = Write("c.yaml", "name: x\nmass_kg: 1\n");
  ExpectConfigError([&] { LoadVehicle(c); }, c, 1, "inertia_kg_m2",
                    {"required key 'inertia_kg_m2' is missing"});
  const fs::path d =
      Write("d.yaml", VehicleWithLines({{15, "  #"}, {16, "  #"}, {17, "  #"}, {18, "  #"}, {19, "  #"}}));
  ExpectConfigError([&] { LoadVehicle(d); }, d, 5, "rotors.back", {"required key 'back' is missing"});
  const fs::path e = Write("e.yaml", "vehicle: vehicle.yaml\nname: x\n");
  ExpectConfigError([&] { LoadScenario(e); }, e, 1, "duration_s", {"required key 'duration_s' is missing"});
  const fs::path f = Write("f.yaml", "duration_s: 1\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 1, "vehicle", {"required key 'vehicle' is missing"});
  const fs::path g = WriteScenario("inputs:\n  omega_b: {type: ramp, t_start_s: 1, t_end_s: 2, from: 1}\n");
  ExpectConfigError([&] { LoadScenario(g); }, g, 4, "inputs.omega_b.to", {"required key 'to' is missing"});
  const fs::path h = WriteScenario("inputs:\n  omega_b: {value: 3}\n");
  ExpectConfigError([&] { LoadScenario(h); }, h, 4, "inputs.omega_b.type",
                    {"required key 'type' is missing", "constant, trim, step, ramp, table, sine"});
  const fs::path i = WriteScenario("initial_actuators: {omega_l: 1, omega_r: 1, omega_b: 1, delta_l: 0}\n");
  ExpectConfigError([&] { LoadScenario(i); }, i, 3, "initial_actuators.delta_r",
                    {"required key 'delta_r' is missing", "delta_r_deg"});
  const fs::path j = WriteScenario("wind:\n  turbulence: {seed: 3}\n");
  ExpectConfigError([&] { LoadScenario(j); }, j, 4, "wind.turbulence.intensity",
                    {"'intensity', 'w20_m_s' or 'sigma_m_s'"});
  const fs::path k = Write("empty.yaml", "# nothing\n");
  try {
    LoadVehicle(k);
    FAIL() << "no error";
  } catch (const ConfigError& err) {
    EXPECT_EQ(err.file(), k.string());
    EXPECT_NE(std::string(err.what()).find("the document is empty"), std::string::npos) << err.what();
  }
}

TEST_F(ConfigTest, ErrorOutOfRange) {
  struct Case {
    int line;
    std::string text, key;
    std::vector<std::string> pieces;
  };
  const Case vehicle_cases[] = {
      {2, "mass_kg: 0", "mass_kg", {"value 0 is out of range", "> 0 kg"}},
      {3, "inertia_kg_m2: {xx: -1, yy: 0.025, zz: 0.0282}", "inertia_kg_m2.xx", {"value -1 is out of range"}},
      {3,
       "inertia_kg_m2: {xx: 0.01, yy: 0.01, zz: 0.01, xy: 0.02}",
       "inertia_kg_m2",
       {"value {xx: 0.01, yy: 0.01, zz: 0.01, xy: 0.02} is invalid", "not positive definite"}},
      {3, "inertia_kg_m2: {xx: 0.01, yy: 0.01, zz: 0.05}", "inertia_kg_m2", {"triangle inequality"}},
      {7, "    kT_N_s2: -3.75e-6", "rotors.left.kT_N_s2", {"value -3.75e-6 is out of range", ">= 0 N s^2"}},
      {9,
       "    omega_max_rad_s: 0",
       "rotors.left.omega_max_rad_s",
       {"value 0 is out of range", "> 0 in rad/s"}},
      // omega_min above the default omega_max (2000 rad/s) once the line giving omega_max is replaced.
      {9, "    omega_min_rpm: 20000", "rotors.left.omega_min_rpm", {"value 20000 is invalid", "omega_max"}},
      {14, "    omega_max_rpm: -5", "rotors.right.omega_max_rpm", {"value -5 is out of range", "in rpm"}},
      {20, "tilt: {min_deg: 50, max_deg: 20}", "tilt.min_deg", {"value 50 is invalid", "reversed"}},
      {20, "tilt: {max_deg: -20}", "tilt.max_deg", {"value -20 is invalid", "reversed"}},
      {20, "tilt: {tau_s: 0}", "tilt.tau_s", {"value 0 is out of range", "> 0 s"}},
      {20, "tilt: {rate_max_deg_s: -1}", "tilt.rate_max_deg_s", {"value -1 is out of range", "in deg/s"}},
  };
  for (const Case& c : vehicle_cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = Write("v.yaml", VehicleWithLine(c.line, c.text));
    std::string what = ExpectConfigError([&] { LoadVehicle(f); }, f, c.line, c.key, {});
    for (const std::string& p : c.pieces) EXPECT_NE(what.find(p), std::string::npos) << p << " | " << what;
  }
  const Case scenario_cases[] = {
      {3, "inputs: {rate_hz: 0}", "inputs.rate_hz", {"value 0 is out of range", "> 0 Hz"}},
      {3, "output: {rate_hz: -100}", "output.rate_hz", {"value -100 is out of range"}},
      {3, "integrator: {dt_s: 0}", "integrator.dt_s", {"value 0 is out of range", "time step > 0 s"}},
      {3, "integrator: {rtol: -1e-6}", "integrator.rtol", {"value -1e-6 is out of range"}},
      {3, "termination: {max_rate_deg_s: 0}", "termination.max_rate_deg_s", {"value 0 is out of range"}},
      {3,
       "wind: {gusts: [{t_start_s: 1, duration_s: 0, amplitude_m_s: [1, 0, 0]}]}",
       "wind.gusts[0].duration_s",
       {"value 0 is out of range", "gust duration > 0 s"}},
      {3,
       "wind: {turbulence: {sigma_m_s: [1, -1, 1]}}",
       "wind.turbulence.sigma_m_s[1]",
       {"value -1 is out of range"}},
      {3,
       "wind: {turbulence: {sigma_m_s: [1, 1, 1], scale_length_m: [1, 1, 0]}}",
       "wind.turbulence.scale_length_m[2]",
       {"value 0 is out of range"}},
      {3,
       "wind: {turbulence: {intensity: light, sample_rate_hz: 0}}",
       "wind.turbulence.sample_rate_hz",
       {"value 0 is out of range"}},
      {3, "environment: {gravity_m_s2: -9.8}", "environment.gravity_m_s2", {"value -9.8 is out of range"}},
      {3,
       "environment: {origin_altitude_m: 30000}",
       "environment.origin_altitude_m",
       {"value 30000 is invalid", "ISA"}},
      {3,
       "initial_state: {theta_deg: 90}",
       "initial_state.theta_deg",
       {"value 90 is out of range", "-90 and 90"}},
      {3,
       "initial_actuators: {omega_l: 1200, omega_r: 0, omega_b: 0, delta_l: 0, delta_r: 0}",
       "initial_actuators.omega_l",
       {"value 1200 is out of range", "[0, 1171] rad/s"}},
      {3,
       "initial_actuators: {omega_l: 0, omega_r: 0, omega_b: 0, delta_l_deg: -20, delta_r: 0}",
       "initial_actuators.delta_l_deg",
       {"value -20 is out of range", "[-10, 100] deg"}},
      {3,
       "inputs: {omega_l: {type: ramp, t_start_s: 2, t_end_s: 2, from: 0, to: 1}}",
       "inputs.omega_l.t_end_s",
       {"value 2 is out of range", "t_start_s = 2 s"}},
      {3,
       "inputs: {omega_l: {type: table, t_s: [0, 2, 1], value: [0, 1, 2]}}",
       "inputs.omega_l.t_s[2]",
       {"value 1 is out of range", "strictly increasing"}},
      {3,
       "inputs: {omega_l: {type: table, t_s: [0], value: [0]}}",
       "inputs.omega_l.t_s",
       {"value [0] has 1 element", ">= 2"}},
      {3,
       "inputs: {omega_l: {type: table, t_s: [0, 1, 2], value: [0, 1]}}",
       "inputs.omega_l.value",
       {"value [0, 1] has 2 elements", "3 values"}},
      {3,
       "inputs: {delta_r_deg: {type: sine, amplitude: 1, frequency_hz: -1}}",
       "inputs.delta_r_deg.frequency_hz",
       {"value -1 is out of range", ">= 0 Hz"}},
  };
  for (const Case& c : scenario_cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = WriteScenario(c.text + "\n");
    std::string what = ExpectConfigError([&] { LoadScenario(f); }, f, c.line, c.key, {});
    for (const std::string& p : c.pieces) EXPECT_NE(what.find(p), std::string::npos) << p << " | " << what;
  }
  const fs::path d = Write("d.yaml", "vehicle: vehicle.yaml\nduration_s: 0\n");
  ExpectConfigError([&] { LoadScenario(d); }, d, 2, "duration_s",
                    {"value 0 is out of range", "a duration > 0 s"});
}

TEST_F(ConfigTest, ErrorNanInfAndVectorLengths) {
  const fs::path a = Write("a.yaml", VehicleWithLine(2, "mass_kg: .nan"));
  ExpectConfigError([&] { LoadVehicle(a); }, a, 2, "mass_kg", {"value .nan is not a finite number"});
  const fs::path b = Write("b.yaml", VehicleWithLine(11, "    position_m: [0.12, .inf, 0]"));
  ExpectConfigError([&] { LoadVehicle(b); }, b, 11, "rotors.right.position_m[1]",
                    {"value .inf is not a finite"});
  const fs::path c = Write("c.yaml", VehicleWithLine(20, "tilt: {min_deg: -.Inf}"));
  ExpectConfigError([&] { LoadVehicle(c); }, c, 20, "tilt.min_deg", {"value -.Inf is not a finite number"});
  const fs::path d = Write("d.yaml", VehicleWithLine(2, "mass_kg: 1e999"));
  ExpectConfigError([&] { LoadVehicle(d); }, d, 2, "mass_kg", {"value 1e999 is not a finite number"});
  const fs::path e = Write("e.yaml", VehicleWithLine(16, "    position_m: [-0.24, 0]"));
  ExpectConfigError([&] { LoadVehicle(e); }, e, 16, "rotors.back.position_m",
                    {"value [-0.24, 0] has 2 elements", "a list of 3 numbers"});
  const fs::path f = WriteScenario("wind: {constant_m_s: [1, 2, 3, 4]}\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 3, "wind.constant_m_s",
                    {"value [1, 2, 3, 4] has 4 elements"});
  const fs::path g = WriteScenario("inputs:\n  omega_l: [1, {type: constant, value: .NaN}]\n");
  ExpectConfigError([&] { LoadScenario(g); }, g, 4, "inputs.omega_l[1].value",
                    {"value .NaN is not a finite"});
}

TEST_F(ConfigTest, ErrorBothUnitVariants) {
  const fs::path a = WriteScenario("initial_state:\n  phi: 0.1\n  phi_deg: 5\n");
  ExpectConfigError(
      [&] { LoadScenario(a); }, a, 5, "initial_state.phi_deg",
      {"value 5 conflicts with 'initial_state.phi' = 0.1 (line 4)", "give only one of phi, phi_deg"});
  const fs::path b = Write("b.yaml", VehicleWithLine(20, "tilt: {min_deg: -10, min: -0.1}"));
  ExpectConfigError([&] { LoadVehicle(b); }, b, 20, "tilt.min", {"value -0.1 conflicts with 'tilt.min_deg'"});
  const fs::path c = Write("c.yaml", VehicleWithLine(8, "    spin: cw\n    omega_max_rpm: 11000"));
  ExpectConfigError([&] { LoadVehicle(c); }, c, 10, "rotors.left.omega_max_rad_s",
                    {"value 1171 conflicts with 'rotors.left.omega_max_rpm' = 11000 (line 9)"});
  const fs::path d = WriteScenario("inputs: {omega_l: 100, omega_l_rpm: 1000}\n");
  ExpectConfigError([&] { LoadScenario(d); }, d, 3, "inputs.omega_l_rpm", {"value 1000 conflicts with"});
  const fs::path e = WriteScenario("termination: {max_rate_rad_s: 10, max_rate_deg_s: 500}\n");
  ExpectConfigError([&] { LoadScenario(e); }, e, 3, "termination.max_rate_deg_s",
                    {"value 500 conflicts with"});
  const fs::path f = WriteScenario("wind: {turbulence: {intensity: light, sigma_m_s: [1, 1, 1]}}\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 3, "wind.turbulence.sigma_m_s",
                    {"value [1, 1, 1] conflicts with 'wind.turbulence.intensity'"});
  const fs::path g = WriteScenario("wind: {turbulence: {intensity: light, scale_length_m: [1, 1, 1]}}\n");
  ExpectConfigError([&] { LoadScenario(g); }, g, 3, "wind.turbulence.scale_length_m",
                    {"only with 'sigma_m_s'"});
  const fs::path h = WriteScenario("wind: {turbulence: {sigma_m_s: [1, 1, 1], altitude_m: 10}}\n");
  ExpectConfigError([&] { LoadScenario(h); }, h, 3, "wind.turbulence.altitude_m", {"only with 'intensity'"});
  const fs::path i = WriteScenario("wind: {turbulence: {w20_m_s: 5, intensity: light}}\n");
  ExpectConfigError([&] { LoadScenario(i); }, i, 3, "wind.turbulence.intensity",
                    {"value light conflicts with 'wind.turbulence.w20_m_s' (line 3)"});
  const fs::path j = WriteScenario("wind: {turbulence: {w20_m_s: -1}}\n");
  ExpectConfigError([&] { LoadScenario(j); }, j, 3, "wind.turbulence.w20_m_s", {"a wind speed at 20 ft >= 0 m/s"});
}

TEST_F(ConfigTest, ErrorUnknownEnumValues) {
  const fs::path a = Write("a.yaml", VehicleWithLine(8, "    spin: clockwise"));
  ExpectConfigError([&] { LoadVehicle(a); }, a, 8, "rotors.left.spin",
                    {"value clockwise is not a valid spin sense", "expected one of ccw, cw"});
  const fs::path b = WriteScenario("integrator: {type: rk5}\n");
  ExpectConfigError([&] { LoadScenario(b); }, b, 3, "integrator.type",
                    {"value rk5 is not a valid integrator type (did you mean 'rk4'?)", "one of rk4, heun, dopri5"});
  const fs::path c = WriteScenario("wind:\n  turbulence: {intensity: strong}\n");
  ExpectConfigError([&] { LoadScenario(c); }, c, 4, "wind.turbulence.intensity",
                    {"value strong is not a valid turbulence intensity", "one of light, moderate, severe"});
  const fs::path d = WriteScenario("inputs:\n  delta_l: [0.1, {type: stepp, t_s: 1, value: 1}]\n");
  ExpectConfigError([&] { LoadScenario(d); }, d, 4, "inputs.delta_l[1].type",
                    {"value stepp is not a valid term type (did you mean 'step'?)", "constant, trim, step"});
  const fs::path e = WriteScenario("initial_actuators: first\n");
  ExpectConfigError([&] { LoadScenario(e); }, e, 3, "initial_actuators",
                    {"value first is not a valid", "commanded"});
  const fs::path f = Write("f.yaml", std::string(kBaseVehicle) + "components: {wing: true}\n");
  ExpectConfigError([&] { LoadVehicle(f); }, f, 21, "components.wing",
                    {"value true", "the wing component is on but the vehicle has no wing parameters"});
}

TEST_F(ConfigTest, ErrorFiles) {
  const fs::path missing = dir_ / "nope.yaml";
  try {
    LoadVehicle(missing);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  // A scenario naming a vehicle file that does not exist: at the scenario's `vehicle` key, naming the file.
  const fs::path a = Write("a.yaml", "duration_s: 1\nvehicle: ../vehicles/missing.yaml\n");
  ExpectConfigError(
      [&] { LoadScenario(a); }, a, 2, "vehicle",
      {"value ../vehicles/missing.yaml",
       (dir_.parent_path() / "vehicles" / "missing.yaml").lexically_normal().string(), "does not exist"});
  // An error inside the referenced vehicle file names the vehicle file and the scenario line.
  const fs::path bad = Write("bad_vehicle.yaml", VehicleWithLine(7, "    kT_N_s2: -1"));
  const fs::path b = Write("b.yaml", "duration_s: 1\nvehicle: bad_vehicle.yaml\n");
  ExpectConfigError([&] { LoadScenario(b); }, bad, 7, "rotors.left.kT_N_s2",
                    {"value -1 is out of range", "vehicle file referenced at " + b.string() + ":2:10"});
  const fs::path broken = Write("broken_vehicle.yaml", "mass_kg: [1\n");
  const fs::path c = Write("c.yaml", "duration_s: 1\nvehicle: broken_vehicle.yaml\n");
  try {
    LoadScenario(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), broken.string());
    EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.string() + ":2:10"), std::string::npos) << e.what();
  }
  // An inline vehicle: errors are in the scenario file with the `vehicle.` prefix.
  const fs::path d = Write("d.yaml", "duration_s: 1\nvehicle:\n  mass_kg: -2\n");
  ExpectConfigError([&] { LoadScenario(d); }, d, 3, "vehicle.mass_kg", {"value -2 is out of range"});
}

TEST_F(ConfigTest, ErrorTrimThatDoesNotExist) {
  std::string text = kBaseVehicle;
  for (std::size_t p; (p = text.find("omega_max_rad_s: 1171")) != std::string::npos;)
    text.replace(p, 21, "omega_max_rad_s: 500");
  Write("slow.yaml", text);
  const fs::path f = Write("s.yaml",
                           "vehicle: slow.yaml\nduration_s: 1\ninputs:\n  omega_l: 0\n"
                           "  omega_b: [100, {type: trim}]\n");
  // Read as data; the trim is solved (and fails, at the term) when the scenario is checked or run.
  const Scenario s = LoadScenario(f);
  ExpectConfigError([&] { CheckScenario(s); }, f, 5, "inputs.omega_b[1]",
                    {"value {type: trim} cannot be resolved", "omega_max"});
  ExpectConfigError([&] { (void)RunScenario(s); }, f, 5, "inputs.omega_b[1]", {"value {type: trim} cannot be resolved"});
}

TEST_F(ConfigTest, AControllerOptionTheDesignRefusesFailsTheCheckAtItsKey) {
  const fs::path c = Write("c.yaml", "type: lqr\noptions:\n  max_attitude_error_deg: [10, 10]\n");
  const fs::path f = WriteScenario("control:\n  controller: c.yaml\n  reference: {type: setpoint, position_m: [0, 0, -5]}\n");
  const Scenario s = LoadScenario(f);  // read as data: the controller is designed by the check and the run
  ASSERT_TRUE(s.control);
  for (const auto& check : std::vector<std::function<void()>>{[&] { CheckScenario(s); }, [&] { (void)RunScenario(s); }})
    ExpectConfigError(check, c, 3, "options.max_attitude_error_deg",
                      {"controller 'c' (type lqr): expected a list of 3 numbers, got 2"});
}

// ---- docs/simulate.md against the loader ----------------------------------------------------------------

/// The ```yaml block that follows `marker` in docs/simulate.md.
std::string DocBlock(const std::string& marker) {
  const std::string doc = ReadText(SourcePath("docs/simulate.md"));
  const std::size_t m = doc.find(marker);
  EXPECT_NE(m, std::string::npos) << marker;
  const std::size_t begin = doc.find("```yaml\n", m);
  const std::size_t end = doc.find("\n```", begin + 8);
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  return doc.substr(begin + 8, end - begin - 8 + 1);
}

TEST_F(ConfigTest, DocsExampleScenarioLoads) {
  // The example names ../vehicles/tt1.yaml: lay out the same tree in the temporary directory.
  fs::create_directories(dir_ / "vehicles");
  fs::copy_file(SourcePath("configs/vehicles/tt1.yaml"), dir_ / "vehicles" / "tt1.yaml");
  const Scenario s = LoadScenario(Write("scenarios/example.yaml", DocBlock("<!-- example-scenario -->")));
  EXPECT_EQ(s.name, "hover-step");
  EXPECT_EQ(s.vehicle.name, "TT-1");
  EXPECT_DOUBLE_EQ(s.options.duration, 5);
  EXPECT_DOUBLE_EQ(s.initial.x0[2], -10);
  EXPECT_DOUBLE_EQ(s.initial.x0[8], 30 * kDeg);
  EXPECT_FALSE(s.initial.actuators.has_value());
  const HoverTrim trim =
      SolveHoverTrim(Model<double>(s.vehicle, s.environment), 30 * kDeg, Eigen::Vector3d(0, 0, -10));
  const InputSchedule inputs = ResolvedInputs(s);
  const Vector5d u0 = inputs.Evaluate(0), u35 = inputs.Evaluate(3.5);
  EXPECT_DOUBLE_EQ(u0[0], trim.u[0]);
  EXPECT_DOUBLE_EQ(u0[2], trim.u[2]);
  EXPECT_DOUBLE_EQ(u35[2], trim.u[2] + 200 * kRpm);
  EXPECT_NEAR(u35[3], trim.u[3] + 2 * std::sin(2 * std::numbers::pi * 0.5 * 3.5) * kDeg, 1e-15);
  EXPECT_NEAR(u35[4], trim.u[4] + 2.5 * kDeg, 1e-15);
  EXPECT_EQ(s.wind.constant_N, Eigen::Vector3d(1, 0, 0));
  ASSERT_EQ(s.wind.gusts.size(), 1u);
  EXPECT_EQ(s.wind.gusts[0].amplitude_N, Eigen::Vector3d(3, 0, 0));
  ASSERT_TRUE(s.wind.turbulence.has_value());
  EXPECT_EQ(s.wind.turbulence->sigma, LowAltitudeTurbulence(7.7, 10).sigma);
  EXPECT_EQ(s.wind.turbulence->seed, 7u);
  EXPECT_EQ(s.options.termination.ground_altitude, 0.0);
  EXPECT_DOUBLE_EQ(s.options.termination.max_rate, 720 * kDeg);
  EXPECT_DOUBLE_EQ(s.options.termination.max_speed, 50);
}

TEST_F(ConfigTest, DocsExampleVehicleLoads) {
  const VehicleParams v = LoadVehicle(Write("minimal.yaml", DocBlock("<!-- example-vehicle -->")));
  EXPECT_EQ(v.name, "minimal");
  EXPECT_DOUBLE_EQ(v.inertia(0, 2), -4.8e-5);
  EXPECT_NEAR(v.rotors[kBack].omega_max, 1171, 0.1);
  EXPECT_EQ(v.rotors[kLeft].sigma, -1);
  EXPECT_DOUBLE_EQ(v.tilt.delta_max, 100 * kDeg);
}

/// Keys named in the reference tables of docs/simulate.md, by table kind ("Vehicle key",
/// "Scenario key"); term keys become `inputs.<channel>[TYPE].KEY` scenario keys.
std::map<std::string, std::set<std::string>> DocumentedKeys() {
  std::map<std::string, std::set<std::string>> keys;
  std::istringstream doc(ReadText(SourcePath("docs/simulate.md")));
  const std::regex code("`([^`]+)`");
  std::string kind;
  for (std::string line; std::getline(doc, line);) {
    if (line.empty() || line[0] != '|') {
      kind.clear();
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    const std::string first = cells.empty() ? "" : std::regex_replace(cells[0], std::regex("^ +| +$"), "");
    if (first == "Vehicle key" || first == "Scenario key" || first == "Term key") {
      kind = first;
      continue;
    }
    if (kind.empty() || first.rfind("---", 0) == 0) continue;
    std::vector<std::string> names;
    for (std::sregex_iterator it(cells[0].begin(), cells[0].end(), code), end; it != end; ++it)
      names.push_back((*it)[1]);
    if (kind == "Term key") {
      for (std::sregex_iterator it(cells[1].begin(), cells[1].end(), code), end; it != end; ++it)
        for (const std::string& n : names)
          keys["Scenario key"].insert("inputs.<channel>[" + (*it)[1].str() + "]." + n);
    } else {
      for (const std::string& n : names) keys[kind].insert(n);
    }
  }
  return keys;
}

/// The valid keys the loader lists when `probe` is put into the mapping at `node`.
std::vector<std::string> ValidKeys(const std::function<void()>& load) {
  try {
    load();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    const std::string marker = "valid keys here: ";
    const std::size_t at = what.find(marker);
    EXPECT_NE(what.find("unknown key 'zz_probe'"), std::string::npos) << what;
    if (at == std::string::npos) return {};
    std::vector<std::string> keys;
    std::stringstream list(what.substr(at + marker.size()));
    for (std::string k; std::getline(list, k, ',');) keys.push_back(k.substr(k.find_first_not_of(' ')));
    return keys;
  }
  ADD_FAILURE() << "the probe key was accepted";
  return {};
}

/// Both directions: every key the loader accepts is documented, every documented key is accepted.
void ExpectSameKeys(const std::set<std::string>& loader, const std::set<std::string>& documented) {
  EXPECT_GT(loader.size(), 20u);
  for (const std::string& k : loader)
    if (!documented.count(k)) ADD_FAILURE() << "accepted by the loader but not in docs/simulate.md: " << k;
  for (const std::string& k : documented)
    if (!loader.count(k)) ADD_FAILURE() << "in docs/simulate.md but not accepted by the loader: " << k;
}

TEST_F(ConfigTest, DocsReferenceTablesMatchTheLoader) {
  const auto documented = DocumentedKeys();
  ASSERT_TRUE(documented.count("Vehicle key") && documented.count("Scenario key"));

  // Put an unknown key into every mapping level of a valid file; the error lists that level's keys.
  // The base vehicle with every optional block, so that every level's keys are listed.
  const std::string full_vehicle =
      VehicleWithLine(7, "    propeller: {diameter_m: 0.1778, C_T: [0.1167, 0.0144, -0.148], C_Q: [0.0088, 0.0129, -0.0216]}") +
      "elevons: {max_deg: 30}\n"
      "wing: {area_m2: 0.2, span_m: 0.76, efficiency: 0.8, C_L_alpha_per_rad: 3.3, C_D_p: 0.03, "
      "stall_rate_per_rad: 50, stall_angle_deg: 15, C_N_90: 1.2}\n"
      "landing_gear: {points_m: [[0, 0, 0.1]], stiffness_N_m: 1000}\n";
  const YAML::Node vehicle_base = YAML::Load(full_vehicle);
  std::set<std::string> vehicle_keys;
  const std::vector<std::pair<std::string, std::vector<std::string>>> vehicle_levels = {
      {"", {}},
      {"inertia_kg_m2", {"inertia_kg_m2"}},
      {"rotors", {"rotors"}},
      {"rotors.<rotor>", {"rotors", "left"}},
      {"rotors.<rotor>.propeller", {"rotors", "left", "propeller"}},
      {"wing", {"wing"}},
      {"tilt", {"tilt"}},
      {"elevons", {"elevons"}},
      {"landing_gear", {"landing_gear"}},
      {"aero", {"aero"}},
      {"components", {"components"}}};
  for (const auto& [prefix, path] : vehicle_levels) {
    YAML::Node root = YAML::Clone(vehicle_base);
    YAML::Node n = root;
    for (const std::string& p : path) n.reset(n[p]);
    n["zz_probe"] = 1;
    const fs::path f = Write("probe_vehicle.yaml", YAML::Dump(root));
    for (const std::string& k : ValidKeys([&] { LoadVehicle(f); }))
      vehicle_keys.insert(prefix.empty() ? k : prefix + "." + k);
  }
  ExpectSameKeys(vehicle_keys, documented.at("Vehicle key"));

  Write("full_vehicle.yaml", full_vehicle);  // the scenario levels list the channels of a vehicle with elevons
  const YAML::Node scenario_base = YAML::Load(
      "vehicle: full_vehicle.yaml\nduration_s: 1\n"
      "wind: {gusts: [{t_start_s: 0, duration_s: 1, amplitude_m_s: [1, 0, 0]}], turbulence: {intensity: "
      "light}}\n");
  std::set<std::string> scenario_keys;
  struct Level {
    std::string prefix;             // as in the doc tables
    std::vector<std::string> path;  // mapping keys ("0": first list element) to the level
    std::string term_type;          // for a term level: the channel value is {type: term_type}
  };
  std::vector<Level> scenario_levels = {{"", {}, ""},
                                        {"environment", {"environment"}, ""},
                                        {"wind", {"wind"}, ""},
                                        {"wind.gusts[]", {"wind", "gusts", "0"}, ""},
                                        {"wind.turbulence", {"wind", "turbulence"}, ""},
                                        {"initial_state", {"initial_state"}, ""},
                                        {"initial_actuators", {"initial_actuators"}, ""},
                                        {"inputs", {"inputs"}, ""},
                                        {"actuators", {"actuators"}, ""},
                                        {"integrator", {"integrator"}, ""},
                                        {"output", {"output"}, ""},
                                        {"termination", {"termination"}, ""},
                                        {"faults", {"faults"}, ""}};
  for (const char* type : {"constant", "trim", "step", "ramp", "table", "sine"})
    scenario_levels.push_back({std::string("inputs.<channel>[") + type + "]", {"inputs", "omega_l"}, type});
  for (const Level& level : scenario_levels) {
    YAML::Node root = YAML::Clone(scenario_base);
    YAML::Node n = root;
    for (const std::string& p : level.path) {
      if (p == "0")
        n.reset(n[0]);
      else
        n.reset(n[p]);
    }
    if (!level.term_type.empty()) n["type"] = level.term_type;
    n["zz_probe"] = 1;
    const fs::path f = Write("probe_scenario.yaml", YAML::Dump(root));
    for (const std::string& k : ValidKeys([&] { LoadScenario(f); }))
      scenario_keys.insert(level.prefix.empty() ? k : level.prefix + "." + k);
  }
  ExpectSameKeys(scenario_keys, documented.at("Scenario key"));
}


// ---- closed-loop scenarios (control section, controller files) ------------------------------------------

TEST_F(ConfigTest, ControlSectionIsReadWithItsDefaults) {
  Write("lqr.yaml", "type: lqr\nrate_hz: 400\ndescription: test\n");
  const fs::path f = WriteScenario(
      "initial_state: {z: -10}\n"
      "control:\n"
      "  controller: lqr.yaml\n"
      "  reference: {type: setpoint, position_m: [1, 2, -10], psi_deg: 30}\n"
      "  sensor: {noise_std: [0, 0, 0.1, 0, 0, 0, 0, 0, 0, 0, 0, 0], airspeed_noise_m_s: 0.3, delay_steps: 2, seed: 9}\n"
      "  model_mismatch: {mass_scale: 1.1}\n"
      "  evaluate_with: [lqr, ndi]\n"
      "  metrics: {settle_yaw_deg: 10, final_window_s: 2}\n");
  const Scenario s = LoadScenario(f);
  ASSERT_TRUE(s.control.has_value());
  const ClosedLoopSpec& c = *s.control;
  EXPECT_EQ(c.controller.name, "lqr");
  EXPECT_EQ(c.controller.type, "lqr");
  EXPECT_EQ(c.controller.description, "test");
  EXPECT_DOUBLE_EQ(c.controller.rate, 400.0);
  EXPECT_DOUBLE_EQ(s.options.input_rate, 400.0);  // the command rate is the controller's
  const ReferenceSample r = c.reference->At(3.0);
  EXPECT_EQ(r.p_N, Eigen::Vector3d(1, 2, -10));
  EXPECT_DOUBLE_EQ(r.psi, 30 * (M_PI / 180));
  EXPECT_DOUBLE_EQ(c.sensor.noise_std[2], 0.1);
  EXPECT_DOUBLE_EQ(c.sensor.airspeed_noise_std, 0.3);
  EXPECT_EQ(c.sensor.delay_steps, 2);
  EXPECT_EQ(c.sensor.seed, 9u);
  EXPECT_EQ(c.evaluate_with, (std::vector<std::string>{"lqr", "ndi"}));
  EXPECT_DOUBLE_EQ(c.mismatch.mass_scale, 1.1);
  EXPECT_DOUBLE_EQ(c.mismatch.inertia_scale, 1.0);
  EXPECT_DOUBLE_EQ(c.metrics.settle_yaw, 10 * (M_PI / 180));
  EXPECT_DOUBLE_EQ(c.metrics.final_window, 2.0);
  EXPECT_DOUBLE_EQ(c.metrics.settle_position, MetricOptions{}.settle_position);
}

TEST_F(ConfigTest, ControlSectionErrorsPointAtTheirKeys) {
  Write("lqr.yaml", "type: lqr\n");
  const std::string ref = "  reference: {type: setpoint, position_m: [0, 0, -10]}\n";
  fs::path f = WriteScenario("inputs: {omega_l: 1}\ncontrol:\n  controller: lqr.yaml\n" + ref);
  ExpectConfigError([&] { LoadScenario(f); }, f, 5, "control", {"either 'inputs' (open loop) or 'control'"});
  f = WriteScenario("control:\n  controller: nope.yaml\n" + ref);
  ExpectConfigError([&] { LoadScenario(f); }, f, 4, "control.controller", {"which does not exist"});
  f = WriteScenario("control:\n  controller: lqr.yaml\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 4, "control.reference", {"required key 'reference' is missing"});
  f = WriteScenario("control:\n  controller: lqr.yaml\n" + ref + "  sensor: {noise_std: [1, 2]}\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 6, "control.sensor.noise_std", {"has 2 elements", "12 standard deviations >= 0"});
  f = WriteScenario("control:\n  controller: lqr.yaml\n" + ref + "  sensor: {airspeed_noise_m_s: -0.1}\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 6, "control.sensor.airspeed_noise_m_s", {"-0.1", "a standard deviation >= 0"});
  f = WriteScenario("control:\n  controller: lqr.yaml\n" + ref + "  evaluate_with: []\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 6, "control.evaluate_with", {"at least one controller name"});
  f = WriteScenario("control:\n  controller: lqr.yaml\n" + ref + "  evaluate_with: lqr\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 6, "control.evaluate_with", {"a list of controller names"});
  f = WriteScenario("control:\n  controller: lqr.yaml\n" + ref + "  model_mismatch: {mass_scale: -1}\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 6, "control.model_mismatch.mass_scale", {"a scale factor > 0"});
  f = WriteScenario("control:\n  controller: lqr.yaml\n" + ref + "  model_mismatch: {lift_coefficient_scale: 0.9}\n");
  ExpectConfigError([&] { LoadScenario(f); }, f, 6, "control.model_mismatch.lift_coefficient_scale",
                    {"0.9", "needs a vehicle with a wing"});
  f = WriteScenario("control:\n  controller: {type: lqx}\n" + ref);
  ExpectConfigError([&] { LoadScenario(f); }, f, 4, "control.controller.type", {"did you mean 'lqr'?"});
  f = WriteScenario("control:\n  controller: {type: lqr, rate_hz: 0}\n" + ref);
  ExpectConfigError([&] { LoadScenario(f); }, f, 4, "control.controller.rate_hz", {"a control rate > 0 Hz"});
}

}  // namespace
}  // namespace tiltrotor
