// SPDX-License-Identifier: GPL-3.0-or-later
// Component-level checks, double vs AutoDiff equality, rotations, actuators.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "../test_support.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/actuators.hpp"
#include "tiltrotor/sim/integrator_rhs.hpp"

namespace tiltrotor {
namespace {

using test::SpecVehicle;
constexpr double kPi = std::numbers::pi;

/// Every component on, aero included, and a random state/input/rate/wind away from any symmetry.
struct RandomPoint {
  Vector12<double> x;
  Vector5d u, ud;
  Eigen::Vector3d wind;
};
RandomPoint MakeRandomPoint(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  RandomPoint p;
  for (int i = 0; i < 12; ++i) p.x[i] = U(rng) * (i < 3 ? 50 : i < 6 ? 8 : i < 9 ? 1.2 : 2);
  p.x[2] = -100 + 20 * U(rng);
  for (int i = 0; i < 3; ++i) p.u[i] = 600 + 200 * U(rng);
  for (int i = 3; i < 5; ++i) p.u[i] = 0.6 * U(rng);
  for (int i = 0; i < 5; ++i) p.ud[i] = (i < 3 ? 500 : 2) * U(rng);
  p.wind << 5 * U(rng), 5 * U(rng), U(rng);
  return p;
}
VehicleParams FullVehicle() {
  VehicleParams v = SpecVehicle();
  v.components.Set("aero_drag", true);
  v.components.Set("rotor_h_force", true);
  for (RotorParams& r : v.rotors) r.k_drag = 8e-5;
  return v;
}

TEST(ModelDoubleVsAutoDiff, IdenticalValuesAtRandomPoints) {
  const VehicleParams v = FullVehicle();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  std::mt19937 rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    const RandomPoint p = MakeRandomPoint(rng);
    const Vector12<double> fd = md.EulerDerivative(p.x, p.u, p.ud, p.wind);
    const Vector12<AutoDiff16> fa = ma.EulerDerivative(p.x.cast<AutoDiff16>(), p.u.cast<AutoDiff16>(),
                                                       p.ud.cast<AutoDiff16>(), p.wind.cast<AutoDiff16>());
    // Same operations in the same order on the value parts: bit-identical is expected; allow 1 ulp-level.
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(fa[i].value(), fd[i], 1e-14 * (1 + std::abs(fd[i]))) << i;
  }
}

// AutoDiff16 gives the horizontal position no derivative direction (math/types.hpp): that is exact
// only because f does not read x or y. Shifting them by 10 km must leave f unchanged bit for bit,
// with every component on, wind and a non-zero u̇.
TEST(ModelJacobian, DerivativeIsInvariantUnderHorizontalTranslation) {
  const VehicleParams v = FullVehicle();
  const Model<double> md(v, {});
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const RandomPoint p = MakeRandomPoint(rng);
    Vector12<double> shifted = p.x;
    shifted[0] += 1.0e4 * (trial % 2 ? 1 : -1);
    shifted[1] -= 7.3e3;
    const Vector12<double> f = md.EulerDerivative(p.x, p.u, p.ud, p.wind);
    const Vector12<double> fs = md.EulerDerivative(shifted, p.u, p.ud, p.wind);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(f[i], fs[i]) << i;
  }
}

TEST(ModelJacobian, AutoDiffMatchesCentralDifferences) {
  const VehicleParams v = FullVehicle();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const RandomPoint p = MakeRandomPoint(rng);
    const Linearization lin = Linearize(ma, p.x, p.u, p.wind);
    // f is smooth here (no |u_j| kink: random components are far from zero); central differences
    // have O(h²) truncation and O(eps/h) rounding error, h = 1e-6 relative → ≈ 1e-7 relative agreement.
    for (int j = 0; j < 17; ++j) {
      Vector12<double> xp = p.x, xm = p.x;
      Vector5d up = p.u, um = p.u;
      const double base = j < 12 ? p.x[j] : p.u[j - 12];
      const double h = 1e-6 * std::max(1.0, std::abs(base));
      if (j < 12) { xp[j] += h; xm[j] -= h; } else { up[j - 12] += h; um[j - 12] -= h; }
      const Vector12<double> fd = (md.EulerDerivative(xp, up, Vector5d::Zero(), p.wind) -
                                   md.EulerDerivative(xm, um, Vector5d::Zero(), p.wind)) / (2 * h);
      const Vector12<double> ad = j < 12 ? Vector12<double>(lin.A.col(j)) : Vector12<double>(lin.B.col(j - 12));
      for (int i = 0; i < 12; ++i) EXPECT_NEAR(ad[i], fd[i], 1e-6 * (1 + std::abs(fd[i]))) << "d f" << i << "/d" << j;
    }
    EXPECT_LE((lin.f0 - md.EulerDerivative(p.x, p.u, Vector5d::Zero(), p.wind)).norm(), 1e-12);
  }
}

TEST(ModelForms, QuaternionAndEulerDerivativesAgree) {
  const Model<double> m(FullVehicle(), {});
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomPoint p = MakeRandomPoint(rng);
    const Vector12<double> fe = m.EulerDerivative(p.x, p.u, p.ud, p.wind);
    const Vector13<double> s = QuaternionStateFromEulerState(p.x);
    const Vector13<double> fq = m.QuaternionDerivative(s, p.u, p.ud, p.wind);
    EXPECT_LE((fq.head<6>() - fe.head<6>()).norm(), 1e-10);
    EXPECT_LE((fq.tail<3>() - fe.tail<3>()).norm(), 1e-10);
    // Euler rates from the quaternion rate: propagate R by a tiny step and compare angles.
    const double h = 1e-7;
    const Vector3<double> e1 = EulerFromRotation(RotationFromQuaternion<double>(s.segment<4>(6) + h * fq.segment<4>(6)));
    const Vector3<double> e0 = EulerFromRotation(RotationFromQuaternion<double>(s.segment<4>(6) - h * fq.segment<4>(6)));
    EXPECT_LE(((e1 - e0) / (2 * h) - fe.segment<3>(6)).norm(), 1e-5 * (1 + fe.segment<3>(6).norm()));
  }
}

TEST(ModelComponents, WrenchesSumToTheDerivative) {
  const Model<double> m(FullVehicle(), {});
  std::mt19937 rng(5);
  const RandomPoint p = MakeRandomPoint(rng);
  Wrench<double> total;
  std::vector<std::string> names;
  for (const Wrench<double>& w : m.ComponentWrenches(p.x, p.u, p.ud, p.wind)) total += w;
  for (const auto& c : m.components()) names.push_back(c->name());
  EXPECT_EQ(names, (std::vector<std::string>{"gravity", "rotor_thrust", "rotor_reaction", "rotor_gyroscopic",
                                             "aero_drag", "rotor_h_force"}));
  const Vector12<double> f = m.EulerDerivative(p.x, p.u, p.ud, p.wind);
  const Eigen::Vector3d v = p.x.segment<3>(3), w = p.x.tail<3>();
  const Eigen::Matrix3d& J = m.vehicle().inertia;
  EXPECT_LE((f.segment<3>(3) - (total.F_B / m.vehicle().mass - w.cross(v))).norm(), 1e-12);
  EXPECT_LE((J * f.tail<3>() + w.cross(J * w) - total.M_B).norm(), 1e-12);
}

TEST(ModelComponents, SwitchedOffComponentIsAbsent) {
  VehicleParams v = SpecVehicle();
  v.components.Set("rotor_gyroscopic", false);
  const Model<double> m(v, {});
  for (const auto& c : m.components()) EXPECT_NE(c->name(), "rotor_gyroscopic");
  EXPECT_EQ(m.RotorMomentum(Vector5d::Constant(500)).norm(), 0.0);
  EXPECT_THROW(v.components.Set("gyro", true), ParameterError);
  EXPECT_THROW((void)v.components.On("gyro"), ParameterError);
}

TEST(ModelComponents, HForceOpposesInPlaneAirflowOnly) {
  VehicleParams v = SpecVehicle();
  for (std::string_view n : ComponentNames()) v.components.Set(n, n == "rotor_h_force");
  for (RotorParams& r : v.rotors) {
    r.k_drag = 1e-4;
    r.position_B.setZero();
  }
  const Model<double> m(v, {});
  Vector12<double> x = Vector12<double>::Zero();
  x[3] = 2.0;  // forward at 2 m/s, axes vertical: all of it is in-plane
  x[5] = 3.0;  // axial flow: no H-force
  const Vector5d u = (Vector5d() << 500, 400, 300, 0, 0).finished();
  const auto w = m.ComponentWrenches(x, u, Vector5d::Zero(), Eigen::Vector3d::Zero()).front();
  EXPECT_NEAR(w.F_B.x(), -1e-4 * (500 + 400 + 300) * 2.0, 1e-15);
  EXPECT_NEAR(w.F_B.z(), 0.0, 1e-15);
}

TEST(ModelParams, ValidationNamesFieldAndConstraint) {
  VehicleParams v = SpecVehicle();
  v.mass = -1;
  try {
    v.Validate();
    FAIL() << "negative mass accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "mass");
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos);
  }
  v = SpecVehicle();
  v.inertia(0, 0) = 0.2;  // 0.2 > 0.04 + 0.06: violates the triangle inequality
  EXPECT_THROW(v.Validate(), ParameterError);
  v = SpecVehicle();
  v.tilt.delta_min = 1.0;
  v.tilt.delta_max = 0.5;
  EXPECT_THROW(v.Validate(), ParameterError);
  v = SpecVehicle();
  v.rotors[kBack].k_T = std::nan("");
  EXPECT_THROW(v.Validate(), ParameterError);
}

TEST(Rotation, EulerQuaternionRoundTripsIncludingGimbalLockAnd180) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d e(kPi * U(rng), 1.5 * U(rng), kPi * U(rng));
    const Eigen::Matrix3d R = RotationFromEuler(e[0], e[1], e[2]);
    const Vector4<double> q = QuaternionFromEuler(e[0], e[1], e[2]);
    EXPECT_LE((RotationFromQuaternion<double>(q) - R).norm(), 1e-14);
    EXPECT_LE((EulerFromRotation(R) - e).norm(), 1e-12);
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
  }
  // ψ = 180° and gimbal lock θ = 90°: R is still reproduced, though the angles are not unique there.
  for (const Eigen::Vector3d& e : {Eigen::Vector3d(0.3, 0.2, kPi), Eigen::Vector3d(0.4, kPi / 2, -0.7)}) {
    const Eigen::Matrix3d R = RotationFromEuler(e[0], e[1], e[2]);
    const Eigen::Vector3d back = EulerFromRotation(R);
    EXPECT_LE((RotationFromEuler(back[0], back[1], back[2]) - R).norm(), 1e-7);
  }
  EXPECT_DOUBLE_EQ(WrapAngle(3 * kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), kPi);
  EXPECT_NEAR(WrapAngle(-0.5 - 4 * kPi), -0.5, 1e-12);
}

TEST(Actuators, MotorLagAsymmetricAndServoRateLimited) {
  const VehicleParams v = SpecVehicle();
  const Vector5d u = (Vector5d() << 500, 500, 500, 0, 0).finished();
  Vector5d cmd = (Vector5d() << 600, 400, 500, 0.01, 1.5).finished();
  const ActuatorLayout layout(v);
  const Vector5d ud = ActuatorDynamics(layout).Rates<double>(u, layout.Saturate(cmd));
  EXPECT_DOUBLE_EQ(ud[0], 100 / v.rotors[0].tau_up);
  EXPECT_DOUBLE_EQ(ud[1], -100 / v.rotors[1].tau_down);
  EXPECT_DOUBLE_EQ(ud[2], 0);
  EXPECT_DOUBLE_EQ(ud[3], 0.01 / v.tilt.tau);         // small error: linear lag
  EXPECT_DOUBLE_EQ(ud[4], v.tilt.rate_max);           // large error: rate limit
  cmd << 1e5, -3, 500, 3.0, -3.0;
  const Vector5d s = layout.Saturate(cmd);
  EXPECT_EQ(s[0], v.rotors[0].omega_max);
  EXPECT_EQ(s[1], v.rotors[1].omega_min);
  EXPECT_EQ(s[3], v.tilt.delta_max);
  EXPECT_EQ(s[4], v.tilt.delta_min);
}

TEST(Actuators, RatesThroughViewsOfTheIntegratorState) {
  // The simulator's RHS reads u from its integrator state and writes u̇ into the derivative in place.
  const ActuatorLayout layout(SpecVehicle());
  const ActuatorDynamics dynamics(layout);
  IntegratorState s = IntegratorState::Zero(), ds = IntegratorState::Constant(7.0);
  s.segment(13, 5) << 500, 500, 500, 0, 0;
  const InputVector<double> cmd = layout.Saturate((InputVector<double>(5) << 600, 400, 500, 0.01, 1.5).finished());
  const InputView<double> u = s.segment(13, 5);
  EXPECT_EQ(u.data(), s.data() + 13);  // a view, not a copy
  dynamics.Rates<double>(u, cmd, ds.segment(13, 5));
  const InputVector<double> expected = dynamics.Rates<double>(InputVector<double>(s.segment(13, 5)), cmd);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(ds[13 + i], expected[i]) << i;
  EXPECT_EQ(ds[18], 7.0);  // only the layout's channels are written
}

}  // namespace
}  // namespace tiltrotor
