// SPDX-License-Identifier: GPL-3.0-or-later
// The plant scenario of the sim layer: `{type: trim}` terms resolved from the nominal vehicle's hover
// trim when the scenario runs, and an open-loop run without the control layer.
#include <gtest/gtest.h>

#include <stdexcept>

#include "../test_support.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/sim/scenario.hpp"
#include "tiltrotor/util/errors.hpp"

namespace tiltrotor {
namespace {

ScheduleTerm Trim(int line) {
  ScheduleTerm t;
  t.type = ScheduleTerm::Type::kTrim;
  t.where = {"s.yaml", line, 5, "inputs.omega_l"};
  return t;
}

ScheduleTerm Constant(double value) {
  ScheduleTerm t;
  t.value = value;
  return t;
}

/// SpecVehicle at 120 m above the origin, yawed 30°: every channel a trim term, the back rotor's
/// plus a 7 rad/s constant.
PlantScenario HoverScenario() {
  PlantScenario s;
  s.vehicle = test::SpecVehicle();
  s.initial.x0.setZero();
  s.initial.x0[2] = -120;
  s.initial.x0[8] = 0.5235987755982988;
  std::vector<std::vector<ScheduleTerm>> channels(5);
  for (int i = 0; i < 5; ++i) channels[static_cast<std::size_t>(i)].push_back(Trim(10 + i));
  channels[2].push_back(Constant(7.0));
  s.inputs = InputSchedule(std::move(channels));
  s.options = test::TightOptions(0.5, 10);
  return s;
}

TEST(PlantScenario, TrimTermsBecomeTheNominalVehiclesHoverTrim) {
  PlantScenario s = HoverScenario();
  EXPECT_THROW((void)s.inputs.Evaluate(0.0), std::logic_error);  // unresolved: not a silent zero
  // The plant is heavier than the vehicle as designed: the trim is of the design.
  s.nominal_vehicle = s.vehicle;
  s.vehicle.mass *= 1.3;
  const InputSchedule resolved = ResolvedInputs(s);
  const HoverTrim trim =
      SolveHoverTrim(Model<double>(*s.nominal_vehicle, s.environment), s.initial.x0[8], s.initial.x0.head<3>());
  const InputVector<double> u = resolved.Evaluate(3.0);
  ASSERT_EQ(u.size(), 5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(u[i], trim.u[i] + (i == 2 ? 7.0 : 0.0)) << i;  // the same solve: bit-equal
  // Without a nominal vehicle the trim is the plant's: more thrust for 1.3 × the mass.
  s.nominal_vehicle.reset();
  const InputVector<double> heavy = ResolvedInputs(s).Evaluate(0.0);
  EXPECT_GT(heavy[0], u[0] * 1.1);
}

TEST(PlantScenario, ATrimThatDoesNotExistIsAnErrorAtTheTerm) {
  PlantScenario s = HoverScenario();
  for (RotorParams& r : s.vehicle.rotors) r.omega_max = 100;  // far below the hover speed
  try {
    (void)ResolvedInputs(s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.line(), 10);  // the first trim term
    EXPECT_EQ(e.key(), "inputs.omega_l");
    EXPECT_NE(std::string(e.what()).find("value {type: trim} cannot be resolved: no level hover trim at psi = 30 deg"),
              std::string::npos)
        << e.what();
  }
}

TEST(PlantScenario, RunOpenLoopHoldsTheResolvedTrim) {
  PlantScenario s = HoverScenario();
  s.inputs = InputSchedule(std::vector<std::vector<ScheduleTerm>>(5, {Trim(1)}));
  s.initial.x0 = SolveHoverTrim(Model<double>(s.vehicle, s.environment), s.initial.x0[8], s.initial.x0.head<3>()).x;
  s.options.ideal_actuators = true;
  const SimulationResult r = RunOpenLoop(s);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  // At the exact trim the vehicle stays put: the drift is the trim residual's, far below a mm.
  EXPECT_LT((r.final_state.head<3>() - s.initial.x0.head<3>()).norm(), 1e-6);
}

}  // namespace
}  // namespace tiltrotor
