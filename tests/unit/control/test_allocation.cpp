// SPDX-License-Identifier: GPL-3.0-or-later
// Control allocation: exact inside the limits, documented priority when saturated.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "tiltrotor/control/allocation.hpp"

namespace tiltrotor {
namespace {

void ExpectWithinLimits(const VehicleParams& v, const Vector5d& u) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(u[i], v.rotors[i].omega_min);
    EXPECT_LE(u[i], v.rotors[i].omega_max);
  }
  for (int j = 3; j < 5; ++j) {
    EXPECT_GE(u[j], v.tilt.delta_min - 1e-12);
    EXPECT_LE(u[j], v.tilt.delta_max + 1e-12);
  }
}

TEST(Allocation, HoverWrenchGivesTheHoverTrim) {
  const VehicleParams v = test::SpecVehicle();
  const Allocator alloc(v);
  const HoverTrim trim = SolveHoverTrim(Model<double>(v, {}));
  Vector5d W;
  W << 0, -v.mass * 9.80665, 0, 0, 0;  // cancel gravity at level hover
  const Allocation a = alloc.Allocate(W);
  EXPECT_FALSE(a.saturated);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(a.u[i], trim.u[i], 1e-9 * (1 + trim.u[i])) << i;
  EXPECT_LE((a.wrench - W).norm(), 1e-12);
}

TEST(Allocation, ExactForAnyFeasibleWrench) {
  const VehicleParams v = test::SpecVehicle();
  const Allocator alloc(v);
  Vector5d W;
  W << 3.0, -22.0, 0.4, -0.3, 0.2;
  const Allocation a = alloc.Allocate(W);
  EXPECT_FALSE(a.saturated);
  EXPECT_LE((a.wrench - W).norm(), 1e-12);
  // The actuator command reproduces the wrench through the model's own components.
  VehicleParams thrust_only = v;
  for (std::string_view n : ComponentNames()) thrust_only.components.Set(n, n == "rotor_thrust" || n == "rotor_reaction");
  const Model<double> m(thrust_only, {});
  Wrench<double> total;
  for (const Wrench<double>& w : m.ComponentWrenches(Vector12<double>::Zero(), a.u, Vector5d::Zero(),
                                                     Eigen::Vector3d::Zero()))
    total += w;
  const Vector5d got = (Vector5d() << total.F_B.x(), total.F_B.z(), total.M_B.x(), total.M_B.y(),
                               total.M_B.z()).finished();
  EXPECT_LE((got - W).norm(), 1e-9);
  EXPECT_NEAR(total.F_B.y(), 0.0, 1e-12);
}

TEST(Allocation, ForwardForceIsDroppedBeforeYawAndAttitude) {
  VehicleParams v = test::SpecVehicle();
  v.tilt.delta_max = 0.3;  // a narrow tilt range makes Fx the binding demand
  const Allocator alloc(v);
  Vector5d W;
  W << 30.0, -20.0, 0.2, 0.1, 0.3;
  const Allocation a = alloc.Allocate(W);
  EXPECT_TRUE(a.saturated);
  EXPECT_GT(a.reduction, 0.1);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(a.wrench[i], W[i], 1e-9) << "priority-1/2 row " << i;
  EXPECT_LT(a.wrench[0], W[0]);
  EXPECT_GT(a.wrench[0], 0.0);
  EXPECT_TRUE(alloc.Feasible(a.v));
  ExpectWithinLimits(v, a.u);
}

TEST(Allocation, ThrustBeyondTheRotorsIsClampedWithinLimits) {
  const VehicleParams v = test::SpecVehicle();
  const Allocator alloc(v);
  Vector5d W;
  W << 0, -500.0, 5.0, 0, 0;  // far beyond three rotors at omega_max
  const Allocation a = alloc.Allocate(W);
  EXPECT_TRUE(a.saturated);
  EXPECT_TRUE(alloc.Feasible(a.v));
  ExpectWithinLimits(v, a.u);
  EXPECT_LT(a.wrench[1], -50.0);  // still pushing up hard
}

}  // namespace
}  // namespace tiltrotor
