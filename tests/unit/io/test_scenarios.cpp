// SPDX-License-Identifier: GPL-3.0-or-later
// The shipped scenarios say what they claim (docs/thesis-open-loop.md).
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

TEST(Scenarios, ThesisOpenLoopUsesTheThesisZeroTiltTrim) {
  const Scenario sc = LoadScenario(test::SourcePath("configs/scenarios/thesis-open-loop.yaml"));
  VehicleParams thesis = sc.vehicle;
  thesis.components.Set("rotor_reaction", false);  // the thesis's model has no rotor drag torque
  const HoverTrim trim = SolveHoverTrim(Model<double>(thesis, sc.environment));
  const Vector5d u = sc.inputs.Evaluate(0.0);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(u[i], trim.u[i], 1e-9) << i;

  // With the reaction torque it is no equilibrium: the airframe spins up in yaw at ≈ 1.048 rad/s².
  const SimulationResult r = RunScenario(sc).simulation;
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  const Sample& one = r.samples.at(100);
  ASSERT_NEAR(one.t, 1.0, 1e-12);
  EXPECT_NEAR(one.x[11], 1.0484, 0.005);  // r(1 s) ≈ ṙ(0)·1 s; the coupling changes it by < 0.5 %
}

TEST(Scenarios, Tt1OpenLoopHoldsItsTrimUntilTheFirstInputChange) {
  const Scenario sc = LoadScenario(test::SourcePath("configs/scenarios/tt1-open-loop.yaml"));
  const SimulationResult r = RunScenario(sc).simulation;
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  for (const Sample& s : r.samples) {
    if (s.t > 1.0) break;
    EXPECT_LE((s.x - sc.initial.x0).lpNorm<Eigen::Infinity>(), 1e-9) << s.t;
  }
  // After the forward tilt pulse the vehicle has moved forward.
  EXPECT_GT(r.samples.at(300).x[0], 0.5);
}

}  // namespace
}  // namespace tiltrotor
