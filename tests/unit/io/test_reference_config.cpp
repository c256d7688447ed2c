// SPDX-License-Identifier: GPL-3.0-or-later
// The `reference:` reader (src/io/reference_config.cpp): every type and yaw profile read into the same
// reference as the C++ constructors give, unit conversions, the rejection cases (file, line, key, value
// and expectation in the message) and every YAML example of docs/references.md.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "../../../src/io/reference_config.hpp"
#include "../test_support.hpp"
#include "tiltrotor/control/references/figure8.hpp"
#include "tiltrotor/control/references/setpoint.hpp"
#include "tiltrotor/control/references/speed_profile.hpp"
#include "tiltrotor/control/references/waypoints.hpp"
#include "tiltrotor/control/references/yaw.hpp"
#include "tiltrotor/io/config.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180;

class ReferenceConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("tiltrotor_reference_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  /// Writes `text` (a document with a top-level `reference:` key, line 1) and reads the reference.
  std::shared_ptr<const Reference> Read(const std::string& text) {
    file_ = dir_ / "scenario.yaml";
    std::ofstream(file_) << text;
    doc_ = ParseYamlFile(file_);
    const auto value = YamlValue::Root(doc_).Peek("reference");
    if (!value) throw std::runtime_error("no reference: key");
    return ReadReference(*value);
  }
  /// Expects Read(text) to throw a ConfigError at `line` about `key` whose message contains `pieces`.
  void ExpectError(const std::string& text, int line, const std::string& key, const std::vector<std::string>& pieces) {
    test::ExpectConfigError([&] { Read(text); }, dir_ / "scenario.yaml", line, key, pieces);
  }

  fs::path dir_, file_;
  YamlDocument doc_;
};

void ExpectSame(const Reference& a, const Reference& b, double t0, double t1) {
  for (int i = 0; i <= 200; ++i) {
    const double t = t0 + (t1 - t0) * i / 200;
    const ReferenceSample x = a.At(t), y = b.At(t);
    EXPECT_LT((x.p_N - y.p_N).norm(), 1e-12) << t;
    EXPECT_LT((x.v_N - y.v_N).norm(), 1e-12) << t;
    EXPECT_LT((x.a_N - y.a_N).norm(), 1e-12) << t;
    EXPECT_LT((x.j_N - y.j_N).norm(), 1e-12) << t;
    EXPECT_NEAR(x.psi, y.psi, 1e-12) << t;
    EXPECT_NEAR(x.psi_rate, y.psi_rate, 1e-12) << t;
  }
}

// ---- the types ------------------------------------------------------------------------------------------

TEST_F(ReferenceConfigTest, Setpoint) {
  const auto r = Read("reference:\n  type: setpoint\n  position_m: [1, 2, -3]\n  psi_deg: 90\n");
  EXPECT_EQ(r->At(5).p_N, Eigen::Vector3d(1, 2, -3));
  EXPECT_DOUBLE_EQ(r->At(5).psi, 90 * kDeg);
  EXPECT_EQ(Read("reference: {type: setpoint, position_m: [0, 0, -1], psi: 0.25}\n")->At(0).psi, 0.25);
}

TEST_F(ReferenceConfigTest, StepsDefaultToThePreviousPositionAndHeading) {
  const auto r = Read(
      "reference:\n"
      "  type: steps\n"
      "  points:\n"
      "    - {t_s: 0, position_m: [0, 0, -2]}\n"
      "    - {t_s: 3, psi_deg: 180}\n"
      "    - {t_s: 6, position_m: [4, 0, -2]}\n");
  EXPECT_EQ(r->At(1).p_N, Eigen::Vector3d(0, 0, -2));
  EXPECT_EQ(r->At(1).psi, 0);
  EXPECT_EQ(r->At(4).p_N, Eigen::Vector3d(0, 0, -2));
  EXPECT_DOUBLE_EQ(r->At(4).psi, std::numbers::pi);
  EXPECT_EQ(r->At(7).p_N, Eigen::Vector3d(4, 0, -2));
  EXPECT_DOUBLE_EQ(r->At(7).psi, std::numbers::pi);
}

TEST_F(ReferenceConfigTest, WaypointsTimedAndAtASpeed) {
  const std::string points =
      "  points:\n"
      "    - {t_s: 0, position_m: [0, 0, -2]}\n"
      "    - {t_s: 2, position_m: [3, 4, -2], psi_deg: 90}\n"
      "    - {t_s: 5, position_m: [3, 4, -5]}\n";
  const auto snap = Read("reference:\n  type: waypoints\n  smoothing: min-snap\n" + points);
  const WaypointReference expected({{0, {0, 0, -2}, 0}, {2, {3, 4, -2}, 90 * kDeg}, {5, {3, 4, -5}, 90 * kDeg}},
                                   Smoothing::kMinSnap);
  ExpectSame(*snap, expected, -1, 6);
  const auto jerk = Read("reference:\n  type: waypoints\n" + points);  // min-jerk by default
  EXPECT_LT(jerk->At(2).v_N.norm(), 1e-12);
  EXPECT_GT(snap->At(2).v_N.norm(), 0.1);
  const auto fast = Read(
      "reference:\n  type: waypoints\n  speed_m_s: 2.5\n  t_start_s: 1\n  points:\n"
      "    - {position_m: [0, 0, -2]}\n    - {position_m: [3, 4, -2]}\n");
  EXPECT_DOUBLE_EQ(fast->StartTime(), 1);
  EXPECT_DOUBLE_EQ(fast->EndTime(), 3);  // 5 m at 2.5 m/s
}

TEST_F(ReferenceConfigTest, Figure8) {
  const auto r = Read(
      "reference:\n  type: figure8\n  center_m: [0, 0, -5]\n  length_m: 10\n  mean_speed_m_s: 3\n"
      "  laps: 2\n  heading_deg: 45\n  t_start_s: 1\n");
  Figure8Params f;
  f.center_N = {0, 0, -5};
  f.length = 10;
  f.width = 5;  // default: length / 2
  f.speed = 3;
  f.laps = 2;
  f.heading = 45 * kDeg;
  f.psi = 45 * kDeg;  // default: the heading
  f.t_start = 1;
  const Figure8Reference expected(f);
  ExpectSame(*r, expected, 0, expected.EndTime() + 1);
  const auto peak = Read(
      "reference:\n  type: figure8\n  center_m: [0, 0, -5]\n  length_m: 10\n  width_m: 4\n"
      "  peak_speed_m_s: 3\n  ramp_s: 2\n  psi_deg: 10\n");
  f.width = 4;
  f.peak_speed = true;
  f.laps = 1;
  f.ramp = 2;
  f.heading = 0;
  f.psi = 10 * kDeg;
  f.t_start = 0;
  ExpectSame(*peak, Figure8Reference(f), 0, 20);
}

TEST_F(ReferenceConfigTest, SpeedProfile) {
  const auto r = Read(
      "reference:\n  type: speed-profile\n  start_m: [0, 0, -10]\n  heading_deg: 90\n  speed_m_s: 8\n"
      "  accel_m_s2: 2\n  cruise_s: 3\n");
  SpeedProfileParams p;
  p.start_N = {0, 0, -10};
  p.heading = 90 * kDeg;
  p.psi = 90 * kDeg;
  p.speed = 8;
  p.accel = 2;
  p.cruise_time = 3;
  const SpeedProfileReference expected(p);
  ExpectSame(*r, expected, -1, expected.EndTime() + 1);
}

TEST_F(ReferenceConfigTest, YawProfiles) {
  const std::string hover = "reference:\n  type: setpoint\n  position_m: [0, 0, -2]\n";
  const auto ramp = Read(hover + "  yaw: {type: ramp, to_deg: 180, rate_deg_s: 45}\n");
  EXPECT_DOUBLE_EQ(ramp->EndTime(), 4);
  EXPECT_DOUBLE_EQ(ramp->At(2).psi, 90 * kDeg);
  EXPECT_DOUBLE_EQ(ramp->At(2).psi_rate, 45 * kDeg);
  EXPECT_DOUBLE_EQ(ramp->At(9).psi, 180 * kDeg);
  auto base = std::make_shared<SetpointReference>(Eigen::Vector3d(0, 0, -2), 0.0);
  ExpectSame(*Read(hover + "  yaw: {type: ramp, t_start_s: 1, from: 0.5, to: -1, rate_rad_s: 1, accel_rad_s2: 4}\n"),
             YawReference(base, YawProfile::Ramp(1, -1, 1, 4, 0.5)), 0, 4);
  ExpectSame(*Read(hover + "  yaw: {type: ramp, to_deg: 30, rate_deg_s: 10, accel_deg_s2: 20}\n"),
             YawReference(base, YawProfile::Ramp(0, 30 * kDeg, 10 * kDeg, 20 * kDeg)), 0, 4);
  ExpectSame(*Read(hover + "  yaw: {type: step, t_s: 2, to_deg: 90}\n"), YawReference(base, YawProfile::Step(2, 90 * kDeg)),
             0, 4);
  ExpectSame(*Read(hover + "  yaw: {type: constant, psi_deg: -45}\n"), YawReference(base, YawProfile::Constant(-45 * kDeg)),
             0, 4);
  const auto face = Read(
      "reference:\n  type: speed-profile\n  start_m: [0, 0, -2]\n  heading_deg: 120\n  speed_m_s: 5\n"
      "  accel_m_s2: 2\n  cruise_s: 1\n  psi_deg: 0\n  yaw: {type: face-velocity, min_speed_m_s: 1}\n");
  EXPECT_NEAR(face->At(3).psi, 120 * kDeg, 1e-12);
}

// ---- rejections -----------------------------------------------------------------------------------------

TEST_F(ReferenceConfigTest, RejectsBadTypesAndKeys) {
  ExpectError("reference:\n  type: figure-8\n", 2, "reference.type",
              {"value figure-8 is not a valid reference type", "did you mean 'figure8'?",
               "expected one of setpoint, steps, waypoints, figure8, speed-profile"});
  ExpectError("reference:\n  position_m: [0, 0, 0]\n", 2, "reference.type", {"required key 'type' is missing"});
  ExpectError("reference: 3\n", 1, "reference", {"value 3 is not a mapping", "{type: setpoint"});
  ExpectError("reference:\n  type: figure8\n  center_m: [0, 0, -5]\n  lenght_m: 10\n", 4, "reference.lenght_m",
              {"unknown key 'lenght_m'", "did you mean 'length_m'?", "valid keys here: type, yaw, center_m"});
  ExpectError("reference:\n  type: setpoint\n  psi_deg: 3\n", 2, "reference.position_m",
              {"required key 'position_m' is missing", "expected a position: a list of 3 numbers"});
  ExpectError("reference:\n  type: setpoint\n  position_m: [0, 0]\n", 3, "reference.position_m",
              {"value [0, 0] has 2 elements", "[north, east, down] in m"});
  ExpectError("reference:\n  type: setpoint\n  position_m: [0, 0, 0]\n  psi: 1\n  psi_deg: 2\n", 5,
              "reference.psi_deg", {"conflicts with 'reference.psi'", "give only one of psi, psi_deg"});
}

TEST_F(ReferenceConfigTest, RejectsBadPointLists) {
  ExpectError(
      "reference:\n  type: waypoints\n  points:\n    - {t_s: 2, position_m: [0, 0, 0]}\n"
      "    - {t_s: 2, position_m: [1, 0, 0]}\n",
      5, "reference.points[1].t_s",
      {"value 2 is invalid", "times must be strictly increasing", "expected a time > 2 s"});
  ExpectError("reference:\n  type: waypoints\n  points:\n    - {t_s: 0, position_m: [0, 0, 0]}\n", 4,
              "reference.points", {"has 1 point", "expected a list of at least 2 point mappings"});
  ExpectError(
      "reference:\n  type: waypoints\n  speed_m_s: 2\n  points:\n    - {position_m: [0, 0, 0]}\n"
      "    - {t_s: 3, position_m: [1, 0, 0]}\n",
      6, "reference.points[1].t_s", {"value 3 is not allowed here", "'speed_m_s'"});
  ExpectError(
      "reference:\n  type: waypoints\n  speed_m_s: 2\n  points:\n    - {position_m: [0, 0, 0]}\n"
      "    - {position_m: [0, 0, 0]}\n",
      6, "reference.points[1].position_m", {"is invalid", "different from the previous point's"});
  ExpectError(
      "reference:\n  type: waypoints\n  t_start_s: 1\n  points:\n    - {t_s: 0, position_m: [0, 0, 0]}\n"
      "    - {t_s: 1, position_m: [1, 0, 0]}\n",
      3, "reference.t_start_s", {"value 1 is not allowed here", "only with 'speed_m_s'"});
  ExpectError("reference:\n  type: waypoints\n  speed_m_s: -1\n  points: []\n", 3, "reference.speed_m_s",
              {"value -1 is out of range", "expected a mean speed along the path > 0 m/s"});
  ExpectError("reference:\n  type: waypoints\n  smoothing: minsnap\n", 3, "reference.smoothing",
              {"did you mean 'min-snap'?", "expected one of min-jerk, min-snap"});
  ExpectError("reference:\n  type: steps\n  points:\n    - {t_s: 0}\n", 4, "reference.points[0].position_m",
              {"required key 'position_m' is missing"});
}

TEST_F(ReferenceConfigTest, RejectsBadFigure8AndSpeedProfile) {
  const std::string fig = "reference:\n  type: figure8\n  center_m: [0, 0, -5]\n  length_m: 10\n";
  ExpectError(fig, 2, "reference.mean_speed_m_s",
              {"required key 'mean_speed_m_s' is missing", "give one of mean_speed_m_s, peak_speed_m_s"});
  ExpectError(fig + "  mean_speed_m_s: 3\n  peak_speed_m_s: 4\n", 6, "reference.peak_speed_m_s",
              {"conflicts with 'reference.mean_speed_m_s'"});
  ExpectError(fig + "  mean_speed_m_s: 3\n  ramp_s: 100\n", 6, "reference.ramp_s",
              {"value 100 is invalid", "expected a ramp time <="});
  ExpectError(fig + "  mean_speed_m_s: 3\n  laps: 0\n", 6, "reference.laps", {"value 0 is out of range"});
  ExpectError(fig + "  mean_speed_m_s: 3\n  laps: 1.5\n", 6, "reference.laps",
              {"value 1.5 is not a non-negative integer"});
  ExpectError(fig + "  width_m: 0\n  mean_speed_m_s: 3\n", 5, "reference.width_m",
              {"value 0 is out of range", "> 0 m"});
  ExpectError(
      "reference:\n  type: speed-profile\n  start_m: [0, 0, -5]\n  speed_m_s: 8\n  accel_m_s2: 0\n  cruise_s: 1\n",
      5, "reference.accel_m_s2", {"value 0 is out of range", "expected an acceleration limit > 0 m/s^2"});
  ExpectError("reference:\n  type: speed-profile\n  start_m: [0, 0, -5]\n  speed_m_s: 8\n  accel_m_s2: 2\n", 2,
              "reference.cruise_s", {"required key 'cruise_s' is missing"});
}

TEST_F(ReferenceConfigTest, RejectsBadYawProfiles) {
  const std::string hover = "reference:\n  type: setpoint\n  position_m: [0, 0, -2]\n";
  ExpectError(hover + "  yaw: {type: face_velocity}\n", 4, "reference.yaw.type",
              {"not a valid yaw profile type", "did you mean 'face-velocity'?"});
  ExpectError(hover + "  yaw: {type: ramp, to_deg: 90}\n", 4, "reference.yaw.rate_rad_s",
              {"required key 'rate_rad_s' is missing", "give one of rate_rad_s, rate_deg_s"});
  ExpectError(hover + "  yaw: {type: ramp, to_deg: 90, rate_deg_s: -5}\n", 4, "reference.yaw.rate_deg_s",
              {"value -5 is out of range", "expected a turn rate > 0 in deg/s"});
  ExpectError(hover + "  yaw: {type: step, t_s: 1, to: 1, to_deg: 2}\n", 4, "reference.yaw.to_deg",
              {"conflicts with 'reference.yaw.to'"});
  ExpectError(hover + "  yaw: {type: constant, rate_deg_s: 3}\n", 4, "reference.yaw.rate_deg_s",
              {"unknown key 'rate_deg_s'", "valid keys here: type, psi, psi_deg"});
  ExpectError(hover + "  yaw: 90\n", 4, "reference.yaw", {"value 90 is not a mapping", "face-velocity"});
}

// ---- docs/references.md --------------------------------------------------------------------------------

TEST_F(ReferenceConfigTest, EveryExampleInTheDocsLoads) {
  std::ifstream in(std::string(TILTROTOR_SOURCE_DIR) + "/docs/references.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::regex block("```yaml\n([\\s\\S]*?)```");
  int examples = 0;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator(); ++it) {
    const std::string yaml = (*it)[1];
    SCOPED_TRACE(yaml);
    if (yaml.rfind("reference:", 0) != 0) continue;
    EXPECT_NO_THROW(Read(yaml));
    ++examples;
  }
  EXPECT_GE(examples, 10);  // one per reference type and per yaw profile at least
}

}  // namespace
}  // namespace tiltrotor
