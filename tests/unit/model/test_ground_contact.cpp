// SPDX-License-Identifier: GPL-3.0-or-later
// Ground contact (components/ground_contact.hpp) on tt1-vtol's landing gear: the resting sink against
// the closed form m g/(3k), a soft and a hard touchdown (termination), Coulomb sliding against
// v²/(2 μ g), no force without a ground, AutoDiff against central differences in contact, and the
// point farthest from the CoM touching (force and crash) at the edge of the checks' early-out.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/model.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;
constexpr double kG = 9.80665;

/// tt1-vtol with its rotors stopped, from `initial` (an initial_state mapping), on the ground plane z = 0.
Scenario OnTheGround(const std::string& name, const std::string& initial, double duration = 3) {
  const fs::path dir = fs::temp_directory_path() / ("tiltrotor-ground-contact-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / (name + ".yaml");
  std::ofstream(f) << "name: " << name << "\nvehicle: " << TILTROTOR_SOURCE_DIR << "/configs/vehicles/tt1-vtol.yaml\n"
                   << "duration_s: " << duration << "\ninitial_state: " << initial << "\n"
                   << "inputs: {omega_l: 0, omega_r: 0, omega_b: 0, delta_l: 0, delta_r: 0, eta_l: 0, eta_r: 0}\n"
                   << "integrator: {type: rk4, dt_s: 0.001}\noutput: {rate_hz: 100}\n"
                   << "termination: {ground_altitude_m: 0}\n";
  return LoadScenario(f);
}

TEST(GroundContact, TheVehicleComesToRestAtTheStaticSink) {
  // Dropped from 5 cm (touchdown at ≈ 1 m/s): it settles on its three points. With the CoM a third of
  // the way from the front pair to the tail each point carries m g/3, so every leg sinks by
  // m g/(3k) = 1.634 mm and the CoM rests at z = m g/(3k) − 0.10 m, level.
  const Scenario s = OnTheGround("rest", "{z: -0.15}");
  const LandingGearParams& gear = *s.vehicle.landing_gear;
  const ScenarioResult r = RunScenario(s);
  ASSERT_EQ(r.simulation.status, SimStatus::kCompleted) << r.simulation.reason;
  const Vector12<double>& x = r.simulation.final_state;
  const double sink = s.vehicle.mass * kG / (3 * gear.stiffness);
  EXPECT_NEAR(sink, 1.634e-3, 1e-6);
  EXPECT_NEAR(x[2], sink - 0.10, 1e-9);
  EXPECT_NEAR(x[6], 0, 1e-9);
  EXPECT_NEAR(x[7], 0, 1e-9);
  EXPECT_LT(x.segment<3>(3).norm(), 1e-6);
  EXPECT_LT(x.segment<3>(9).norm(), 1e-6);
  // Heave damping ratio 3c/(2√(3km)) = 0.70 (the vehicle file's comment).
  EXPECT_NEAR(3 * gear.damping / (2 * std::sqrt(3 * gear.stiffness * s.vehicle.mass)), 0.70, 0.005);
}

TEST(GroundContact, AHardLandingIsACrashAndASoftOneIsNot) {
  // From 1 m the gear meets the ground at ≈ 3.8 m/s (4.4 m/s in vacuum, less with the flat-plate wing
  // drag) > touchdown_speed_max = 2 m/s: ground impact, reason "hard landing".
  const ScenarioResult hard = RunScenario(OnTheGround("hard", "{z: -1.1}"));
  EXPECT_EQ(hard.simulation.status, SimStatus::kGroundImpact);
  EXPECT_NE(hard.simulation.reason.find("hard landing"), std::string::npos) << hard.simulation.reason;
  EXPECT_NEAR(hard.simulation.t_final, std::sqrt(2 * 1.0 / kG), 0.03);
  // Soft: the 5-cm drop of TheVehicleComesToRestAtTheStaticSink (≈ 1 m/s) completes. Upside down
  // above the ground the gear points up: the body (CoM and hubs, at the same height) lands on it.
  const ScenarioResult flipped = RunScenario(OnTheGround("flipped", "{z: -0.05, phi_deg: 180}", 0.5));
  EXPECT_EQ(flipped.simulation.status, SimStatus::kGroundImpact);
  const std::string& why = flipped.simulation.reason;
  EXPECT_TRUE(why.find("the CoM at altitude") != std::string::npos || why.find("hub touched") != std::string::npos)
      << why;
  EXPECT_NEAR(flipped.simulation.t_final, std::sqrt(2 * 0.05 / kG), 0.005) << "a free fall of 5 cm";
}

TEST(GroundContact, SlidingStopsAfterTheCoulombDistance) {
  // Resting on the gear and pushed to 1 m/s: friction μ m g decelerates it over v²/(2 μ g) = 0.102 m
  // (the wing and body drag take a little more; the regularisation a little less).
  const Scenario s = OnTheGround("slide", "{z: -0.0983655583, u: 1}");
  const ScenarioResult r = RunScenario(s);
  ASSERT_EQ(r.simulation.status, SimStatus::kCompleted) << r.simulation.reason;
  const double mu = s.vehicle.landing_gear->friction;
  EXPECT_NEAR(r.simulation.final_state[0], 1 / (2 * mu * kG), 0.01 / (2 * mu * kG));
  EXPECT_LT(std::abs(r.simulation.final_state[3]), 1e-3);
}

TEST(GroundContact, NoGroundNoForceAndAutoDiffEqualsCentralDifferences) {
  const Scenario s = OnTheGround("ad", "{z: -0.15}");
  const InputVector<double> u = InputVector<double>::Zero(7);
  // In contact: every leg 1 cm in the ground, rolled, pitched, sliding and rotating.
  Vector12<double> x;
  x << 0.3, -0.2, -0.09, 0.4, -0.3, 0.2, 0.05, -0.04, 0.3, 0.3, -0.2, 0.5;
  const Model<double> model(s.vehicle, s.environment);
  ASSERT_TRUE(s.environment.ground_altitude.has_value());
  const Model<AutoDiff16> ad(s.vehicle, s.environment);
  const Linearization lin = Linearize(ad, x, u);
  const Vector12<double> f = model.EulerDerivative(x, u, InputVector<double>::Zero(7), Eigen::Vector3d::Zero());
  EXPECT_LT((lin.f0 - f).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_GT(std::abs(f[5] - kG), 5.0) << "the legs push";
  for (int j = 0; j < 12; ++j) {
    const double h = 1e-6;
    Vector12<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const Vector12<double> cd = (model.EulerDerivative(xp, u, u, Eigen::Vector3d::Zero()) -
                                 model.EulerDerivative(xm, u, u, Eigen::Vector3d::Zero())) / (2 * h);
    for (int i = 0; i < 12; ++i)
      EXPECT_NEAR(lin.A(i, j), cd[i], 1e-6 * (1 + std::abs(cd[i]))) << "d f" << i << " / d x" << j;
  }
  // The same vehicle where no scenario gives a ground (trim, linearize, rhs): the gear never touches.
  EnvironmentParams no_ground = s.environment;
  no_ground.ground_altitude.reset();
  const Model<double> free(s.vehicle, no_ground);
  const Vector12<double> f_free = free.EulerDerivative(x, u, u, Eigen::Vector3d::Zero());
  VehicleParams off = s.vehicle;
  off.components.Set("ground_contact", false);
  EXPECT_EQ(f_free, Model<double>(off, no_ground).EulerDerivative(x, u, u, Eigen::Vector3d::Zero()));
}

TEST(GroundContact, ThePointFarthestFromTheCoMTouchesAtTheEdgeOfItsReach) {
  // The contact force and the crash check skip a state whose CoM is higher above the ground than the
  // farthest point (gear or hub) lies from it. tt1-vtol's tail skid, r = [−0.24, 0, 0.10] m, is that
  // point (|r| = 0.26 m; the front legs 0.254 m, the hubs 0.24 m): pitched up by atan(0.24/0.10) =
  // 67.4° it points straight down, so with the CoM 0.26 m − 0.1 mm above the ground it is 0.1 mm in
  // it and pushes k · 0.1 mm = 0.2 N, and a descent at 3 m/s there is a hard landing.
  const Scenario s = OnTheGround("reach", "{z: -0.15}");
  const Eigen::Vector3d skid = s.vehicle.landing_gear->points_B.back();
  ASSERT_NEAR(skid.norm(), 0.26, 1e-12);
  const double theta = std::atan2(-skid.x(), skid.z());
  Vector12<double> x = Vector12<double>::Zero();
  x[2] = -(skid.norm() - 1e-4);
  x[7] = theta;
  const Model<double> model(s.vehicle, s.environment);
  const std::vector<Wrench<double>> w =
      model.ComponentWrenches(x, InputVector<double>::Zero(7), InputVector<double>::Zero(7), Eigen::Vector3d::Zero());
  std::size_t index = 0;
  while (index < w.size() && model.components()[index]->name() != "ground_contact") ++index;
  ASSERT_LT(index, w.size());
  const Wrench<double>& ground = w[index];
  const Eigen::Vector3d F_N = RotationFromEuler(0.0, theta, 0.0) * ground.F_B;
  EXPECT_NEAR(F_N.z(), -s.vehicle.landing_gear->stiffness * 1e-4, 1e-9);
  EXPECT_NEAR(F_N.head<2>().norm(), 0, 1e-12);
  // 1 mm in the ground, descending at 3 m/s (> touchdown_speed_max 2 m/s): v_B = Rᵀ [0, 0, 3].
  const Eigen::Vector3d v_B = RotationFromEuler(0.0, theta, 0.0).transpose() * Eigen::Vector3d(0, 0, 3);
  const ScenarioResult r = RunScenario(OnTheGround(
      "reach-crash", fmt::format("{{z: {:.17g}, theta_deg: {:.17g}, u: {:.17g}, w: {:.17g}}}", -(skid.norm() - 1e-3),
                                 theta * 180 / M_PI, v_B.x(), v_B.z()),
      0.01));
  EXPECT_EQ(r.simulation.status, SimStatus::kGroundImpact);
  EXPECT_NE(r.simulation.reason.find("hard landing, gear point 2"), std::string::npos) << r.simulation.reason;
  EXPECT_EQ(r.simulation.t_final, 0.0) << "at the initial state";
}

}  // namespace
}  // namespace tiltrotor
