// SPDX-License-Identifier: GPL-3.0-or-later
// The vehicle file's airplane keys (VTOL_SPEC §1, §3, §4, §7): configs/vehicles/tt1-vtol.yaml against
// the §7 table, and every new key's rejection with a ConfigError naming the file, the line, the key
// and the value as written (and nothing else: no ParameterError escaping, no vehicle returned); the
// actuator channels of a five-input vehicle in a scenario, and the CLI's --input count.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../cli/cli_support.hpp"
#include "../test_support.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/model/actuator_layout.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;
using test::ExpectConfigError;
constexpr double kDeg = std::numbers::pi / 180;

/// A seven-input vehicle with propellers, elevons and a wing; the line numbers are the error tests' anchors.
const char* const kVtolVehicle =
    "name: vtol-test\n"                                                                             // 1
    "mass_kg: 1.0\n"                                                                                // 2
    "inertia_kg_m2: {xx: 0.0165, yy: 0.025, zz: 0.0282, xz: 4.8e-5}\n"                              // 3
    "rotors:\n"                                                                                     // 4
    "  left:\n"                                                                                     // 5
    "    position_m: [0.12, -0.20, 0]\n"                                                            // 6
    "    propeller:\n"                                                                              // 7
    "      diameter_m: 0.1778\n"                                                                    // 8
    "      C_T: [0.1167, 0.0144, -0.1480]\n"                                                        // 9
    "      C_Q: [0.0088, 0.0129, -0.0216]\n"                                                        // 10
    "    spin: cw\n"                                                                                // 11
    "    omega_max_rad_s: 1171\n"                                                                   // 12
    "  right:\n"                                                                                    // 13
    "    position_m: [0.12, 0.20, 0]\n"                                                             // 14
    "    propeller: {diameter_m: 0.1778, C_T: [0.1167, 0.0144, -0.1480], C_Q: [0.0088, 0.0129, -0.0216]}\n"  // 15
    "    spin: ccw\n"                                                                               // 16
    "    omega_max_rad_s: 1171\n"                                                                   // 17
    "  back:\n"                                                                                     // 18
    "    position_m: [-0.24, 0, 0]\n"                                                               // 19
    "    propeller: {diameter_m: 0.1778, C_T: [0.1167, 0.0144, -0.1480], C_Q: [0.0088, 0.0129, -0.0216]}\n"  // 20
    "    spin: ccw\n"                                                                               // 21
    "    omega_max_rad_s: 1171\n"                                                                   // 22
    "tilt: {min_deg: -10, max_deg: 100}\n"                                                          // 23
    "elevons:\n"                                                                                    // 24
    "  max_deg: 30\n"                                                                               // 25
    "  tau_s: 0.05\n"                                                                               // 26
    "  rate_max_deg_s: 400\n"                                                                       // 27
    "wing:\n"                                                                                       // 28
    "  area_m2: 0.20\n"                                                                             // 29
    "  span_m: 0.76\n"                                                                              // 30
    "  efficiency: 0.8\n"                                                                           // 31
    "  C_L_alpha_per_rad: 3.3\n"                                                                    // 32
    "  C_D_p: 0.03\n"                                                                               // 33
    "  stall_rate_per_rad: 50\n"                                                                    // 34
    "  stall_angle_deg: 15\n"                                                                       // 35
    "  C_N_90: 1.2\n"                                                                               // 36
    "  C_L_0: 0.05\n"                                                                               // 37
    "components:\n"                                                                                 // 38
    "  wing: true\n";                                                                               // 39

/// kVtolVehicle with lines (1-based) replaced, each by the given text (which may hold several lines).
std::string VtolWithLines(const std::map<int, std::string>& replacements) {
  return test::ReplaceLines(kVtolVehicle, replacements);
}
std::string VtolWithLine(int line, const std::string& text) { return VtolWithLines({{line, text}}); }

class VtolConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("tiltrotor_config_vtol_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};


// ---- the shipped vehicle ---------------------------------------------------------------------------------

TEST(VtolConfigVehicle, Tt1VtolMatchesVtolSpecSection7) {
  const VehicleParams v = LoadVehicle(test::SourcePath("configs/vehicles/tt1-vtol.yaml"));
  const VehicleParams tt1 = LoadVehicle(test::SourcePath("configs/vehicles/tt1.yaml"));
  EXPECT_EQ(v.name, "TT-1 VTOL");
  // As TT-1: mass, inertia, positions, spin senses, motor lags, tilt servo (VEHICLE_DEFAULTS rows 1–5, 12, 15–17).
  EXPECT_EQ(v.mass, tt1.mass);
  EXPECT_EQ(v.inertia, tt1.inertia);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(kRotorNames[i]);
    const RotorParams& r = v.rotors[i];
    EXPECT_EQ(r.position_B, tt1.rotors[i].position_B);
    EXPECT_EQ(r.sigma, tt1.rotors[i].sigma);
    EXPECT_EQ(r.tau_up, tt1.rotors[i].tau_up);
    EXPECT_EQ(r.tau_down, tt1.rotors[i].tau_down);
    EXPECT_EQ(r.omega_min, 0.0);
    EXPECT_EQ(r.omega_max, 1171.0);
    EXPECT_EQ(r.inertia, 2.9e-5);
    ASSERT_TRUE(r.propeller.has_value());
    EXPECT_EQ(r.k_T, 0.0);
    EXPECT_EQ(r.k_Q, 0.0);
    EXPECT_EQ(r.propeller->diameter, 0.1778);
    EXPECT_EQ(r.propeller->C_T, (std::array<double, 3>{0.1167, 0.0144, -0.1480}));
    EXPECT_EQ(r.propeller->C_Q, (std::array<double, 3>{0.0088, 0.0129, -0.0216}));
  }
  EXPECT_EQ(v.tilt.delta_min, tt1.tilt.delta_min);
  EXPECT_EQ(v.tilt.delta_max, tt1.tilt.delta_max);
  EXPECT_EQ(v.tilt.tau, tt1.tilt.tau);
  EXPECT_EQ(v.tilt.rate_max, tt1.tilt.rate_max);
  // Elevon servos: η_max = 30°, τ_η = 0.05 s, η̇_max = 400 °/s.
  ASSERT_TRUE(v.elevons.has_value());
  EXPECT_DOUBLE_EQ(v.elevons->eta_max, 30 * kDeg);
  EXPECT_EQ(v.elevons->tau, 0.05);
  EXPECT_DOUBLE_EQ(v.elevons->rate_max, 400 * kDeg);
  // The wing.
  ASSERT_TRUE(v.wing.has_value());
  const WingParams& w = *v.wing;
  EXPECT_EQ(w.area, 0.20);
  EXPECT_EQ(w.span, 0.76);
  EXPECT_NEAR(w.chord(), 0.26316, 5e-6);
  EXPECT_NEAR(w.aspect_ratio(), 2.888, 5e-4);
  EXPECT_EQ(w.efficiency, 0.8);
  EXPECT_EQ(w.r_ac_B, Eigen::Vector3d::Zero());
  const std::pair<double, double> coefficients[] = {
      {w.C_L_0, 0.05},      {w.C_L_alpha, 3.3},   {w.C_L_q, 3.24},      {w.C_L_eta, 0.2},    {w.C_D_p, 0.03},
      {w.C_D_eta, 0.005},   {w.stall_rate, 50},   {w.C_N_90, 1.2},      {w.C_m_0, 0.02},     {w.C_m_alpha, -0.2},
      {w.C_m_q, -1.1},      {w.C_m_eta, -0.30},   {w.C_Y_beta, -0.318}, {w.C_Y_p, 0.078},    {w.C_Y_r, 0.288},
      {w.C_l_beta, -0.032}, {w.C_l_p, -0.207},    {w.C_l_r, 0.036},     {w.C_l_eta, 0.15},   {w.C_n_beta, 0.112},
      {w.C_n_p, -0.053},    {w.C_n_r, -0.104},    {w.C_n_eta, -0.0033}};
  for (std::size_t i = 0; i < std::size(coefficients); ++i) EXPECT_EQ(coefficients[i].first, coefficients[i].second) << i;
  EXPECT_DOUBLE_EQ(w.stall_angle, 15 * kDeg);
  // The lifting-line slope the table cites: 2πAR/(2 + √(AR² + 4)) = 3.29, 3.3 to the printed digits.
  const double AR = w.aspect_ratio();
  EXPECT_NEAR(2 * std::numbers::pi * AR / (2 + std::sqrt(AR * AR + 4)), 3.3, 0.05);  // 3.29: two digits
  // Body drag of the fuselage only.
  EXPECT_EQ(v.aero.area.cwiseProduct(v.aero.cd), Eigen::Vector3d(0.005, 0.03, 0.03));
  EXPECT_EQ(v.aero.wetted_area, Eigen::Vector3d(0.05, 0.05, 0.10));
  EXPECT_EQ(v.aero.reference_length, 0.45);
  EXPECT_EQ(v.aero.center_of_pressure_B, Eigen::Vector3d::Zero());
  for (const char* on : {"gravity", "rotor_thrust", "rotor_reaction", "rotor_gyroscopic", "aero_drag", "wing"})
    EXPECT_TRUE(v.components.On(on)) << on;
  EXPECT_FALSE(v.components.On("rotor_h_force"));
  const ActuatorLayout layout(v);
  EXPECT_EQ(layout.names(),
            (std::vector<std::string>{"omega_l", "omega_r", "omega_b", "delta_l", "delta_r", "eta_l", "eta_r"}));
  EXPECT_DOUBLE_EQ(layout[5].max, 30 * kDeg);
  EXPECT_DOUBLE_EQ(layout[6].min, -30 * kDeg);
}

TEST_F(VtolConfigTest, TheTestVehicleLoadsAndItsOptionalKeysDefault) {
  const VehicleParams v = LoadVehicle(Write("v.yaml", kVtolVehicle));
  ASSERT_TRUE(v.wing && v.elevons);
  EXPECT_EQ(v.wing->C_m_q, 0.0);  // not given: 0
  EXPECT_EQ(v.wing->C_L_0, 0.05);
  EXPECT_TRUE(v.components.On("wing"));
  EXPECT_EQ(ActuatorLayout(v).size(), 7);
  // The boundary values are accepted: e = 1, C_N90 = 0, α₀ just below 45°, η_max just below 90°.
  EXPECT_NO_THROW(LoadVehicle(Write("a.yaml", VtolWithLines({{31, "  efficiency: 1"}, {36, "  C_N_90: 0"},
                                                               {35, "  stall_angle_deg: 44.9"},
                                                               {25, "  max_deg: 89.9"}}))));
  // A wing block switches the wing on unless `components` says otherwise.
  const VehicleParams off = LoadVehicle(Write("off.yaml", VtolWithLine(39, "  wing: false")));
  EXPECT_FALSE(off.components.On("wing"));
  EXPECT_TRUE(off.wing.has_value());
  const VehicleParams implicit = LoadVehicle(Write("implicit.yaml", VtolWithLines({{38, "#"}, {39, "#"}})));
  EXPECT_TRUE(implicit.components.On("wing"));
  // Elevons without a wing: seven channels, the surfaces do nothing.
  std::map<int, std::string> no_wing;
  for (int l = 28; l <= 39; ++l) no_wing[l] = "#";
  const VehicleParams nw = LoadVehicle(Write("nw.yaml", VtolWithLines(no_wing)));
  EXPECT_FALSE(nw.wing.has_value());
  EXPECT_FALSE(nw.components.On("wing"));
  EXPECT_EQ(ActuatorLayout(nw).size(), 7);
}

// ---- rejections ------------------------------------------------------------------------------------------

struct Case {
  int line;  ///< the line replaced
  std::string text;
  int error_line;  ///< where the error must point
  std::string key;
  std::vector<std::string> pieces;
};

TEST_F(VtolConfigTest, WingNumbersOutOfRange) {
  const Case cases[] = {
      {29, "  area_m2: 0", 29, "wing.area_m2", {"value 0 is out of range", "S > 0 m^2"}},
      {29, "  area_m2: -0.2", 29, "wing.area_m2", {"value -0.2 is out of range"}},
      {29, "  area_m2: .nan", 29, "wing.area_m2", {"value .nan is not a finite number"}},
      {30, "  span_m: 0", 30, "wing.span_m", {"value 0 is out of range", "b > 0 m"}},
      {30, "  span_m: -1", 30, "wing.span_m", {"value -1 is out of range"}},
      {31, "  efficiency: 0", 31, "wing.efficiency", {"value 0 is out of range", "0 < e <= 1"}},
      {31, "  efficiency: -0.5", 31, "wing.efficiency", {"value -0.5 is out of range"}},
      {31, "  efficiency: 1.5", 31, "wing.efficiency", {"value 1.5 is invalid", "(0, 1]"}},
      {34, "  stall_rate_per_rad: 0", 34, "wing.stall_rate_per_rad", {"value 0 is out of range", "M > 0"}},
      {34, "  stall_rate_per_rad: -50", 34, "wing.stall_rate_per_rad", {"value -50 is out of range"}},
      {35, "  stall_angle_deg: 0", 35, "wing.stall_angle_deg", {"value 0 is out of range", "(0, 45) deg"}},
      {35, "  stall_angle_deg: -15", 35, "wing.stall_angle_deg", {"value -15 is out of range"}},
      {35, "  stall_angle_deg: 45", 35, "wing.stall_angle_deg", {"value 45 is invalid", "45 deg"}},
      {35, "  stall_angle_deg: 60", 35, "wing.stall_angle_deg", {"value 60 is invalid", "45 deg"}},
      {36, "  C_N_90: -0.1", 36, "wing.C_N_90", {"value -0.1 is out of range", ">= 0"}},
      {33, "  C_D_p: -0.03", 33, "wing.C_D_p", {"value -0.03 is out of range", ">= 0"}},
      {32, "  C_L_alpha_per_rad: .inf", 32, "wing.C_L_alpha_per_rad", {"value .inf is not a finite number"}},
      {37, "  C_L_0: [0.05]", 37, "wing.C_L_0", {"value [0.05] is a list"}},
      {31, "  efficiency: high", 31, "wing.efficiency", {"value high is not a number"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = Write("v.yaml", VtolWithLine(c.line, c.text));
    ExpectConfigError([&] { LoadVehicle(f); }, f, c.error_line, c.key, c.pieces);
  }
}

TEST_F(VtolConfigTest, WingRequiredKeysAndWingSwitch) {
  // A required key missing: reported at the wing mapping.
  const fs::path a = Write("a.yaml", VtolWithLine(30, "  # no span"));
  ExpectConfigError([&] { LoadVehicle(a); }, a, 29, "wing.span_m", {"required key 'span_m' is missing", "span"});
  const fs::path b = Write("b.yaml", VtolWithLine(35, "  # no stall angle"));
  ExpectConfigError([&] { LoadVehicle(b); }, b, 29, "wing.stall_angle_deg", {"required key 'stall_angle_deg' is missing"});
  // components.wing: true without a wing block.
  std::map<int, std::string> no_wing;
  for (int l = 28; l <= 37; ++l) no_wing[l] = "#";
  const fs::path c = Write("c.yaml", VtolWithLines(no_wing));
  ExpectConfigError([&] { LoadVehicle(c); }, c, 39, "components.wing", {"value true is invalid", "no wing"});
  // wing: as a scalar / list.
  no_wing[28] = "wing: 0.2";
  const fs::path d = Write("d.yaml", VtolWithLines(no_wing));
  ExpectConfigError([&] { LoadVehicle(d); }, d, 28, "wing", {"value 0.2 is not a mapping"});
}

TEST_F(VtolConfigTest, PropellerNumbersAndLists) {
  const Case cases[] = {
      {8, "      diameter_m: 0", 8, "rotors.left.propeller.diameter_m", {"value 0 is out of range", "diameter > 0 m"}},
      {8, "      diameter_m: -0.18", 8, "rotors.left.propeller.diameter_m", {"value -0.18 is out of range"}},
      {9, "      C_T: [0, 0.0144, -0.1480]", 9, "rotors.left.propeller.C_T", {"value [0, 0.0144, -0.1480] is invalid", "C_T0"}},
      {9, "      C_T: [-0.1, 0.0144, -0.1480]", 9, "rotors.left.propeller.C_T", {"is invalid", "> 0"}},
      {10, "      C_Q: [0, 0.0129, -0.0216]", 10, "rotors.left.propeller.C_Q", {"value [0, 0.0129, -0.0216] is invalid", "C_Q0"}},
      {9, "      C_T: [0.1167, 0.0144]", 9, "rotors.left.propeller.C_T", {"value [0.1167, 0.0144] has 2 elements", "3"}},
      {10, "      C_Q: [0.0088, 0.0129, -0.0216, 0.001]", 10, "rotors.left.propeller.C_Q", {"has 4 elements"}},
      {9, "      C_T: 0.1167", 9, "rotors.left.propeller.C_T", {"value 0.1167 is not a list"}},
      {9, "      C_T: [0.1167, .nan, -0.1480]", 9, "rotors.left.propeller.C_T[1]", {"value .nan is not a finite"}},
      {9, "      # no C_T", 8, "rotors.left.propeller.C_T", {"required key 'C_T' is missing"}},
      {15, "    propeller: {C_T: [0.1167, 0.0144, -0.1480], C_Q: [0.0088, 0.0129, -0.0216]}", 15,
       "rotors.right.propeller.diameter_m", {"required key 'diameter_m' is missing"}},
      {15, "    propeller: 0.1778", 15, "rotors.right.propeller", {"value 0.1778 is not a mapping"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = Write("v.yaml", VtolWithLine(c.line, c.text));
    ExpectConfigError([&] { LoadVehicle(f); }, f, c.error_line, c.key, c.pieces);
  }
}

TEST_F(VtolConfigTest, StaticCoefficientsTogetherWithAPropeller) {
  const fs::path a = Write("a.yaml", VtolWithLine(11, "    spin: cw\n    kT_N_s2: 3.75e-6"));
  ExpectConfigError([&] { LoadVehicle(a); }, a, 12, "rotors.left.kT_N_s2",
                    {"value 3.75e-6 is not allowed here", "propeller"});
  const fs::path b = Write("b.yaml", VtolWithLine(16, "    spin: ccw\n    kQ_N_m_s2: 5e-8"));
  ExpectConfigError([&] { LoadVehicle(b); }, b, 17, "rotors.right.kQ_N_m_s2", {"value 5e-8 is not allowed here"});
  // Neither: a rotor needs one or the other.
  const fs::path c = Write("c.yaml", VtolWithLines({{7, "#"}, {8, "#"}, {9, "#"}, {10, "#"}}));
  ExpectConfigError([&] { LoadVehicle(c); }, c, 6, "rotors.left.kT_N_s2",
                    {"required key 'kT_N_s2' is missing", "propeller"});
}

TEST_F(VtolConfigTest, ElevonLimits) {
  const Case cases[] = {
      {25, "  max_deg: 0", 25, "elevons.max_deg", {"value 0 is out of range", "> 0"}},
      {25, "  max_deg: -30", 25, "elevons.max_deg", {"value -30 is out of range"}},
      {25, "  max_deg: 90", 25, "elevons.max_deg", {"value 90 is invalid", "90 deg"}},
      {25, "  max_deg: 120", 25, "elevons.max_deg", {"value 120 is invalid", "90 deg"}},
      {25, "  max: 1.6", 25, "elevons.max", {"value 1.6 is invalid", "pi/2"}},
      {26, "  tau_s: 0", 26, "elevons.tau_s", {"value 0 is out of range", "> 0 s"}},
      {26, "  tau_s: -0.05", 26, "elevons.tau_s", {"value -0.05 is out of range"}},
      {27, "  rate_max_deg_s: 0", 27, "elevons.rate_max_deg_s", {"value 0 is out of range", "in deg/s"}},
      {27, "  rate_max_deg_s: -400", 27, "elevons.rate_max_deg_s", {"value -400 is out of range"}},
      {27, "  rate_max_deg_s: .inf", 27, "elevons.rate_max_deg_s", {"value .inf is not a finite number"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = Write("v.yaml", VtolWithLine(c.line, c.text));
    ExpectConfigError([&] { LoadVehicle(f); }, f, c.error_line, c.key, c.pieces);
  }
  const fs::path s = Write("s.yaml", VtolWithLines({{24, "elevons: 30"}, {25, "#"}, {26, "#"}, {27, "#"}}));
  ExpectConfigError([&] { LoadVehicle(s); }, s, 24, "elevons", {"value 30 is not a mapping"});
  // Both spellings of one limit.
  const fs::path g = Write("g.yaml", VtolWithLine(25, "  max_deg: 30\n  max: 0.5"));
  ExpectConfigError([&] { LoadVehicle(g); }, g, 26, "elevons.max", {"value 0.5 conflicts with 'elevons.max_deg'"});
}

TEST_F(VtolConfigTest, UnknownKeysSuggestTheNearestOne) {
  const Case cases[] = {
      {29, "  area: 0.2", 29, "wing.area", {"unknown key 'area'", "did you mean 'area_m2'?"}},
      {32, "  C_L_alpha: 3.3", 32, "wing.C_L_alpha", {"did you mean 'C_L_alpha_per_rad'?"}},
      {31, "  efficency: 0.8", 31, "wing.efficency", {"did you mean 'efficiency'?"}},
      {8, "      diameter: 0.1778", 8, "rotors.left.propeller.diameter", {"did you mean 'diameter_m'?"}},
      {9, "      CT: [0.1167, 0.0144, -0.1480]", 9, "rotors.left.propeller.CT", {"did you mean 'C_T'?"}},
      {7, "    propellor:", 7, "rotors.left.propellor", {"did you mean 'propeller'?"}},
      {25, "  max_degs: 30", 25, "elevons.max_degs", {"did you mean 'max_deg'?"}},
      {28, "wings:", 28, "wings", {"unknown key 'wings'", "did you mean 'wing'?"}},
      {24, "elevon:", 24, "elevon", {"did you mean 'elevons'?"}},
      {39, "  wings: true", 39, "components.wings", {"did you mean 'wing'?"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path f = Write("v.yaml", VtolWithLine(c.line, c.text));
    ExpectConfigError([&] { LoadVehicle(f); }, f, c.error_line, c.key, c.pieces);
  }
}

TEST_F(VtolConfigTest, AKeyWithoutItsUnitSuffixIsSuggestedWithIt) {
  // `tau` for `tau_s` (elevons, like the tilt block): the key as typed plus its unit suffix is the
  // obvious suggestion, and the loader makes it for longer keys (`mass` → `mass_kg`, test_config.cpp);
  // for this short key another key at the same edit distance 2 ('max') wins the tie.
  const fs::path f = Write("v.yaml", VtolWithLine(26, "  tau: 0.05"));
  ExpectConfigError([&] { LoadVehicle(f); }, f, 26, "elevons.tau", {"unknown key 'tau'", "did you mean 'tau_s'?"});
}

// ---- actuator channels of the two layouts in a scenario ---------------------------------------------------

TEST_F(VtolConfigTest, ElevonChannelsOfAFiveInputVehicleNameItsChannels) {
  fs::copy_file(test::SourcePath("configs/vehicles/tt1.yaml"), dir_ / "tt1.yaml");
  const std::string channels = "its channels are omega_l, omega_r, omega_b, delta_l, delta_r";
  const fs::path a = Write("a.yaml", "vehicle: tt1.yaml\nduration_s: 1\ninputs: {omega_l: 900, eta_l: 0.1}\n");
  ExpectConfigError([&] { LoadScenario(a); }, a, 3, "inputs.eta_l", {"no actuator channel 'eta_l'", channels});
  const fs::path b = Write("b.yaml", "vehicle: tt1.yaml\nduration_s: 1\ninputs:\n  eta_r_deg: {type: step, t_s: 1, value: 5}\n");
  ExpectConfigError([&] { LoadScenario(b); }, b, 4, "inputs.eta_r_deg", {"no actuator channel 'eta_r_deg'", channels});
  const fs::path c = Write("c.yaml", "vehicle: tt1.yaml\nduration_s: 1\n"
                                     "initial_actuators: {omega_l: 1, omega_r: 1, omega_b: 1, delta_l: 0, delta_r: 0, eta_l: 0}\n");
  ExpectConfigError([&] { LoadScenario(c); }, c, 3, "initial_actuators.eta_l", {"no actuator channel 'eta_l'", channels});
}

TEST_F(VtolConfigTest, ElevonChannelsOfASevenInputVehicle) {
  Write("vtol.yaml", kVtolVehicle);
  const Scenario s = LoadScenario(Write("s.yaml", "vehicle: vtol.yaml\nduration_s: 1\n"
                                                  "inputs: {omega_l: 900, eta_l_deg: 5, eta_r: -0.1}\n"
                                                  "initial_actuators: {omega_l: 1, omega_r: 1, omega_b: 1, delta_l: 0, "
                                                  "delta_r: 0, eta_l_deg: 2, eta_r: 0}\n"));
  const InputVector<double> u = s.inputs.Evaluate(0.5);
  ASSERT_EQ(u.size(), 7);
  EXPECT_EQ(u[0], 900);
  EXPECT_DOUBLE_EQ(u[5], 5 * kDeg);
  EXPECT_EQ(u[6], -0.1);
  ASSERT_TRUE(s.initial.actuators.has_value());
  EXPECT_DOUBLE_EQ((*s.initial.actuators)[5], 2 * kDeg);
  // Missing an elevon in initial_actuators; an elevon outside its range.
  const fs::path m = Write("m.yaml", "vehicle: vtol.yaml\nduration_s: 1\n"
                                     "initial_actuators: {omega_l: 1, omega_r: 1, omega_b: 1, delta_l: 0, delta_r: 0, eta_l: 0}\n");
  ExpectConfigError([&] { LoadScenario(m); }, m, 3, "initial_actuators.eta_r", {"required key 'eta_r' is missing"});
  const fs::path r = Write("r.yaml", "vehicle: vtol.yaml\nduration_s: 1\n"
                                     "initial_actuators: {omega_l: 1, omega_r: 1, omega_b: 1, delta_l: 0, delta_r: 0, "
                                     "eta_l_deg: 40, eta_r: 0}\n");
  ExpectConfigError([&] { LoadScenario(r); }, r, 3, "initial_actuators.eta_l_deg",
                    {"value 40 is out of range", "[-30, 30] deg"});
  const fs::path t = Write("t.yaml", "vehicle: vtol.yaml\nduration_s: 1\ninputs: {etal: 0.1}\n");
  ExpectConfigError([&] { LoadScenario(t); }, t, 3, "inputs.etal", {"did you mean 'eta_l'?"});
}

// ---- the CLI's --input --------------------------------------------------------------------------------------

TEST(VtolConfigCli, FiveInputsForTheSevenInputVehicleIsBadInput) {
  const std::string five = "900,900,900,0,0";
  const std::string names = "omega_l,omega_r,omega_b,delta_l,delta_r,eta_l,eta_r";
  const fs::path out = test::Scratch();
  const std::string commands[] = {
      "rhs --vehicle configs/vehicles/tt1-vtol.yaml --state 0,0,0,0,0,0,0,0,0,0,0,0 --input " + five,
      "simulate --vehicle configs/vehicles/tt1-vtol.yaml --state 0,0,-10,0,0,0,0,0,0,0,0,0 --duration 0.1 --input " +
          five + " -o '" + (out / "sim").string() + "'",
      "linearize --vehicle configs/vehicles/tt1-vtol.yaml --state 0,0,0,0,0,0,0,0,0,0,0,0 --input " + five,
  };
  for (const std::string& c : commands) {
    SCOPED_TRACE(c);
    const test::CliResult r = test::Cli(c);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("--input: expected 7 comma-separated numbers"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("got 5"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out / "sim" / "trajectory.csv"));  // nothing half-written
  // And seven for the five-input vehicle.
  const test::CliResult r =
      test::Cli("rhs --vehicle configs/vehicles/tt1.yaml --state 0,0,0,0,0,0,0,0,0,0,0,0 --input 900,900,900,0,0,0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("expected 5 comma-separated numbers (omega_l,omega_r,omega_b,delta_l,delta_r:"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace tiltrotor
