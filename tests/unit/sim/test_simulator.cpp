// SPDX-License-Identifier: GPL-3.0-or-later
// Integrator convergence, actuator responses in simulation, termination statuses, ZOH and output grid.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../test_support.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using test::SpecVehicle;

/// A nonlinear manoeuvre: from hover trim, left rotor +2 %, left tilt +0.1 rad, body rates set.
struct Manoeuvre {
  Model<double> model{SpecVehicle(), {}};
  InitialConditions init;
  Vector5d u;
  Manoeuvre() {
    const HoverTrim trim = SolveHoverTrim(model);
    u = trim.u;
    u[0] *= 1.02;
    u[3] += 0.1;
    init.x0 = trim.x;
    init.x0.tail<3>() << 0.3, -0.2, 0.5;
  }
  Vector12<double> Run(SimulationOptions o) const {
    InputSchedule in = InputSchedule::Constant(u);
    const SimulationResult r = Simulate(model, init, in, WindField(), o);
    EXPECT_EQ(r.status, SimStatus::kCompleted) << r.reason;
    return r.final_state;
  }
};

SimulationOptions FixedStep(IntegratorType type, double dt, bool ideal_actuators = true) {
  SimulationOptions o = test::TightOptions(1.0, 10);
  o.integrator.type = type;
  o.integrator.dt = dt;
  o.ideal_actuators = ideal_actuators;
  return o;
}

/// The observed order log2(e(2h)/e(h)) of a fixed-step method against the tight DOPRI reference.
double ObservedOrder(const Manoeuvre& m, IntegratorType type, double h, bool ideal_actuators) {
  SimulationOptions tight = test::TightOptions(1.0, 10);
  tight.ideal_actuators = ideal_actuators;
  const Vector12<double> ref = m.Run(tight);
  const double e1 = (m.Run(FixedStep(type, 2 * h, ideal_actuators)) - ref).norm();
  const double e2 = (m.Run(FixedStep(type, h, ideal_actuators)) - ref).norm();
  return std::log2(e1 / e2);
}

TEST(SimulatorRk4, FourthOrderConvergence) {
  const Manoeuvre m;
  const double order = ObservedOrder(m, IntegratorType::kRk4, 0.01, true);
  EXPECT_GT(order, 3.7);
  EXPECT_LT(order, 4.3);
}

// Heun (explicit trapezoidal): second order, with the actuator states integrated too (motor lag,
// servo lag and rate limit: the manoeuvre's +0.1 rad tilt step is rate-limited for 23 ms).
TEST(SimulatorHeun, SecondOrderConvergenceWithAndWithoutActuatorDynamics) {
  const Manoeuvre m;
  for (bool ideal : {true, false}) {
    const double order = ObservedOrder(m, IntegratorType::kHeun, 0.005, ideal);
    EXPECT_GT(order, 1.8) << "ideal actuators " << ideal;
    EXPECT_LT(order, 2.3) << "ideal actuators " << ideal;
  }
  EXPECT_STREQ(ToString(IntegratorType::kHeun), "heun");
  EXPECT_EQ(IntegratorTypeFromName("heun"), IntegratorType::kHeun);
}

TEST(SimulatorDopri, ErrorFollowsTolerance) {
  const Manoeuvre m;
  const Vector12<double> ref = m.Run(test::TightOptions(1.0, 10));
  double previous = std::numeric_limits<double>::infinity();
  for (double tol : {1e-5, 1e-7, 1e-9}) {
    SimulationOptions o = test::TightOptions(1.0, 10);
    o.integrator.rtol = o.integrator.atol = tol;
    const double err = (m.Run(o) - ref).lpNorm<Eigen::Infinity>();
    // Global error of a local-error-controlled method: within a modest factor of tol × |x| (|x| ≲ 10).
    EXPECT_LT(err, 100 * tol) << "tol " << tol;
    EXPECT_LT(err, previous / 10) << "tol " << tol;  // 100× tighter tolerance → well over 10× smaller error
    previous = err;
  }
}

TEST(SimulatorDopri, ZohRateDoesNotChangeConstantInputRun) {
  const Manoeuvre m;
  SimulationOptions a = test::TightOptions(1.0, 10), b = a;
  b.input_rate = 500;  // 500 restarts instead of 10
  EXPECT_LE((m.Run(a) - m.Run(b)).lpNorm<Eigen::Infinity>(), 1e-9);
}

/// Actuators only: all forces off so the airframe stays at rest.
Model<double> ActuatorTestModel() {
  VehicleParams v = SpecVehicle();
  for (std::string_view n : ComponentNames()) v.components.Set(n, false);
  return Model<double>(v, {});
}

TEST(SimulatorActuators, MotorFirstOrderLagUpAndDown) {
  const Model<double> m = ActuatorTestModel();
  const VehicleParams& v = m.vehicle();
  InitialConditions init;
  init.actuators = (Vector5d() << 500, 500, 500, 0, 0).finished();
  InputSchedule in = InputSchedule::Constant((Vector5d() << 600, 400, 500, 0, 0).finished());
  SimulationOptions o = FixedStep(IntegratorType::kRk4, 1e-4);
  o.ideal_actuators = false;
  o.duration = 0.1;
  o.output_rate = 1000;
  const SimulationResult r = Simulate(m, init, in, WindField(), o);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  for (const Sample& s : r.samples) {
    EXPECT_NEAR(s.u_actual[0], 600 - 100 * std::exp(-s.t / v.rotors[0].tau_up), 1e-7) << s.t;
    EXPECT_NEAR(s.u_actual[1], 400 + 100 * std::exp(-s.t / v.rotors[1].tau_down), 1e-7) << s.t;
    EXPECT_DOUBLE_EQ(s.u_actual[2], 500);
  }
}

TEST(SimulatorActuators, ServoRateLimitThenLagAndRange) {
  const Model<double> m = ActuatorTestModel();
  const TiltServoParams& sv = m.vehicle().tilt;
  InitialConditions init;
  init.actuators = Vector5d::Zero();
  InputSchedule in = InputSchedule::Constant((Vector5d() << 0, 0, 0, 1.0, 3.0).finished());
  SimulationOptions o = FixedStep(IntegratorType::kRk4, 1e-4);
  o.ideal_actuators = false;
  o.duration = 1.5;
  o.output_rate = 1000;
  const SimulationResult r = Simulate(m, init, in, WindField(), o);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  // Rate-limited ramp while (1 − δ)/τ > δ̇_max, i.e. until δ = 1 − τ δ̇_max; then the exponential lag.
  const double delta_switch = 1.0 - sv.tau * sv.rate_max, t_switch = delta_switch / sv.rate_max;
  for (const Sample& s : r.samples) {
    const double expected = s.t <= t_switch ? sv.rate_max * s.t
                                            : 1.0 - (1.0 - delta_switch) * std::exp(-(s.t - t_switch) / sv.tau);
    EXPECT_NEAR(s.u_actual[3], expected, 2e-4) << s.t;  // RK4 on a rate kink: O(dt) at the switch
    EXPECT_LE(s.u_actual[4], sv.delta_max + 1e-12);      // a 3 rad command is clamped to the range
  }
  EXPECT_NEAR(r.samples.back().u_actual[4], sv.delta_max, 1e-4);
  EXPECT_DOUBLE_EQ(r.samples.back().u_cmd[4], 3.0);  // the log keeps the command as given
}

TEST(SimulatorTermination, GroundImpactNanAndLimits) {
  const Model<double> m(SpecVehicle(), {});
  InitialConditions init;
  init.x0[2] = -10;
  InputSchedule off = InputSchedule::Constant(Vector5d::Zero());
  SimulationOptions o = FixedStep(IntegratorType::kRk4, 1e-3);
  o.duration = 3;
  o.input_rate = 100;
  o.termination.ground_altitude = 0.0;
  SimulationResult r = Simulate(m, init, off, WindField(), o);
  EXPECT_EQ(r.status, SimStatus::kGroundImpact);
  EXPECT_NEAR(r.t_final, std::sqrt(2 * 10 / 9.80665), 1e-3);  // within one step of the crossing
  EXPECT_NE(r.reason.find("ground impact"), std::string::npos);
  EXPECT_NEAR(r.samples.back().t, r.t_final, 1e-12);  // data up to the end

  o.termination.ground_altitude.reset();
  o.termination.max_speed = 5;
  r = Simulate(m, init, off, WindField(), o);
  EXPECT_EQ(r.status, SimStatus::kStateLimitExceeded);
  EXPECT_NEAR(r.t_final, 5 / 9.80665, 1e-3);

  struct NanAfterHalfSecond final : CommandSource {
    InputVector<double> Command(double t, const Vector12<double>&) override {
      return Vector5d::Constant(t < 0.5 ? 0.0 : std::nan(""));
    }
  } nan_source;
  o.termination.max_speed = 500;
  r = Simulate(m, init, nan_source, WindField(), o);
  EXPECT_EQ(r.status, SimStatus::kNanDetected);
  EXPECT_NE(r.reason.find("actuators ["), std::string::npos) << r.reason;  // both parts are listed
  EXPECT_NE(r.reason.find("nan"), std::string::npos) << r.reason;          // and the NaN among them
  EXPECT_NEAR(r.t_final, 0.5, 1.5e-3);
  EXPECT_TRUE(r.samples.back().x.allFinite());  // the last written sample is the last finite one
}

TEST(SimulatorTermination, StepSizeUnderflow) {
  const Manoeuvre m;
  SimulationOptions o = test::TightOptions(1.0, 10);
  o.integrator.dt_min = 0.05;  // the manoeuvre needs far smaller steps at rtol 1e-12
  InputSchedule in = InputSchedule::Constant(m.u);
  const SimulationResult r = Simulate(m.model, m.init, in, WindField(), o);
  EXPECT_EQ(r.status, SimStatus::kStepSizeUnderflow);
  EXPECT_NE(r.reason.find("dt_min"), std::string::npos);
}

TEST(SimulatorOutput, SampleGridAndCommandHold) {
  const Model<double> m = ActuatorTestModel();
  std::vector<std::vector<ScheduleTerm>> ch(5);
  ScheduleTerm ramp;
  ramp.type = ScheduleTerm::Type::kRamp;
  ramp.t_start = 0;
  ramp.t_end = 1;
  ramp.from = 0;
  ramp.to = 100;
  ch[0].push_back(ramp);
  InputSchedule in(ch);
  SimulationOptions o = FixedStep(IntegratorType::kRk4, 1e-3);
  o.duration = 1.0;
  o.input_rate = 4;  // command updates at 0, 0.25, 0.5, 0.75
  o.output_rate = 20;
  o.ideal_actuators = true;
  const SimulationResult r = Simulate(m, {}, in, WindField(), o);
  ASSERT_EQ(r.samples.size(), 21u);
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const Sample& s = r.samples[k];
    EXPECT_NEAR(s.t, 0.05 * static_cast<double>(k), 1e-12);
    const double held = 100 * std::min(std::floor(s.t * 4 + 1e-9), 3.0) / 4;  // ZOH of the ramp
    EXPECT_NEAR(s.u_cmd[0], held, 1e-9) << s.t;
    EXPECT_NEAR(s.u_actual[0], held, 1e-9) << s.t;
  }
  EXPECT_EQ(r.steps, 1000);
}

TEST(SimulatorOptions, RejectsBadValues) {
  SimulationOptions o;
  o.duration = -1;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = SimulationOptions{};
  o.integrator.dt = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = SimulationOptions{};
  o.output_rate = std::numeric_limits<double>::infinity();
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tiltrotor

namespace tiltrotor {
namespace {

TEST(SimulationStepper, HeldByHandItIsSimulateExactly) {
  // Simulate() is the Simulation stepper in a loop; driving it from outside with the same commands
  // at the same instants gives the same run to the last bit (what `tiltrotor sitl` relies on).
  const Manoeuvre m;
  SimulationOptions o;
  o.duration = 0.5;
  o.input_rate = 200;
  o.output_rate = 50;
  InputSchedule in = InputSchedule::Constant(m.u);
  const SimulationResult a = Simulate(m.model, m.init, in, WindField(), o);
  const WindField calm;
  Simulation sim(m.model, calm, o, m.init);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(sim.Hold(m.u, std::min((k + 1) / 200.0, o.duration)));
  EXPECT_DOUBLE_EQ(sim.time(), 0.5);
  const SimulationResult b = sim.Finish();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].t, b.samples[i].t);
    EXPECT_EQ(a.samples[i].x, b.samples[i].x) << i;
  }
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.final_state, b.final_state);
  EXPECT_THROW(Simulation(m.model, calm, o, m.init).Hold(m.u, 0.6), std::invalid_argument);  // beyond the duration
  EXPECT_THROW(Simulation(m.model, calm, o, m.init).Hold(m.u.head<4>(), 0.1), std::invalid_argument);  // 4 values
}

TEST(SimulationStepper, SpecificForceIsMinusGravityInTheHoverTrimAndFreeFallReadsZero) {
  // An accelerometer reads every force but gravity over the mass: −g along z_B in a steady hover
  // (thrust balances the weight; MODEL_SPEC §11's trim residual is ≤ 1e-12), 0 in free fall.
  const Model<double> model(SpecVehicle(), {});
  const HoverTrim trim = SolveHoverTrim(model);
  InitialConditions init;
  init.x0 = trim.x;
  SimulationOptions o;
  o.duration = 0.01;
  const WindField calm;
  Simulation hover(model, calm, o, init);
  ASSERT_TRUE(hover.Hold(trim.u, 0.001));
  const Eigen::Vector3d f = hover.SpecificForce_B();
  EXPECT_NEAR(f.x(), 0, 1e-9);
  EXPECT_NEAR(f.y(), 0, 1e-9);
  EXPECT_NEAR(f.z(), -model.environment().gravity, 1e-9);
  // Rotors stopped at once (ideal actuators; with motor lags they would spin down over the step).
  const Vector5d off = Vector5d::Zero();
  o.ideal_actuators = true;
  Simulation ideal_fall(model, calm, o, init);
  ASSERT_TRUE(ideal_fall.Hold(off, 0.001));
  EXPECT_LT(ideal_fall.SpecificForce_B().norm(), 1e-12);
}

TEST(SimulationProgress, ReportsTheSimulatedTimeEvery64UpdatesWithAZeroInterval) {
  const Manoeuvre m;
  SimulationOptions o = test::TightOptions(2.0);
  o.integrator.type = IntegratorType::kRk4;
  o.input_rate = 1000;
  o.progress_interval_s = 0;  // every 64 command updates
  std::vector<double> seen;
  o.progress = [&seen](double t) { seen.push_back(t); };
  InputSchedule in = InputSchedule::Constant(m.u);
  const SimulationResult r = Simulate(m.model, m.init, in, WindField(), o);
  ASSERT_EQ(r.status, SimStatus::kCompleted);
  ASSERT_EQ(seen.size(), 2000u / 64);
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_NEAR(seen[i], (64.0 * static_cast<double>(i + 1) - 1) / 1000, 1e-12);
}

}  // namespace
}  // namespace tiltrotor
