// SPDX-License-Identifier: GPL-3.0-or-later
// The controller interface and the closed loop: a minimal altitude-hold controller written in the
// test (trim feed-forward plus PD on altitude through the allocation) must hold a setpoint, and the
// sensor's delay and noise must reach the controller as configured.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "tiltrotor/control/allocation.hpp"
#include "tiltrotor/control/controller.hpp"

namespace tiltrotor {
namespace {

/// Fz = −m g − m (k_p e_z + k_d e_w), level attitude assumed (the test starts level, no torque).
class AltitudeHold final : public Controller {
 public:
  explicit AltitudeHold(const VehicleParams& v) : Controller("altitude-hold"), v_(v), alloc_(v) {}
  std::vector<Vector12<double>> seen;

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override { seen.clear(); }
  InputVector<double> DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) override {
    seen.push_back(x);
    const double a_z = 4.0 * (r.p_N.z() - x[2]) + 4.0 * (r.v_N.z() - x[5]);  // ωn = 2 rad/s, ζ = 1
    VirtualVector W = VirtualVector::Zero();
    W[1] = v_.mass * (a_z - 9.80665);
    const Allocation a = alloc_.Allocate(W);
    RecordSaturation(a.saturated, a.reduction);
    return a.u;
  }
  VehicleParams v_;
  Allocator alloc_;
};

TEST(ClosedLoop, AltitudeHoldReachesTheSetpoint) {
  // Without attitude control, keep the moments exactly zero: ideal actuators (a motor lag would
  // change the thrust ratios transiently) and no rotor gyroscopics (the jump rule would kick Ω).
  VehicleParams v = test::SpecVehicle();
  v.components.Set("rotor_gyroscopic", false);
  const Model<double> m(v, {});
  AltitudeHold ctrl(v);
  const SetpointReference ref(Eigen::Vector3d(0, 0, -12), 0.0);
  ClosedLoop loop(ctrl, ref);
  InitialConditions init;
  init.x0[2] = -10;
  SimulationOptions o = test::TightOptions(8.0, 10);
  o.input_rate = 250;
  o.integrator.type = IntegratorType::kRk4;
  const SimulationResult r = Simulate(m, init, loop, WindField(), o);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  // Critically damped 2 rad/s loop: after 8 s the 2 m error is 2·(1 + 2·8)e^{−16} ≈ 4e-6 m; the
  // 4 ms ZOH delays the loop slightly: allow 1e-3 m.
  EXPECT_NEAR(r.final_state[2], -12.0, 1e-3);
  EXPECT_EQ(ctrl.stats().updates, 2000);
  EXPECT_EQ(ctrl.stats().saturated_updates, 0);
}

TEST(ClosedLoop, SensorDelayAndNoiseReachTheController) {
  const VehicleParams v = test::SpecVehicle();
  const Model<double> m(v, {});
  AltitudeHold ctrl(v);
  const SetpointReference ref(Eigen::Vector3d(0, 0, -10), 0.0);
  SensorParams sensor;
  sensor.delay_steps = 3;
  ClosedLoop delayed(ctrl, ref, sensor);
  InitialConditions init;
  init.x0[2] = -10;
  init.x0[5] = -1.0;  // climbing at 1 m/s
  SimulationOptions o = test::TightOptions(0.1, 10);
  o.input_rate = 100;
  const SimulationResult r = Simulate(m, init, delayed, WindField(), o);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  ASSERT_EQ(ctrl.seen.size(), 10u);
  // The controller sees the state of 3 periods ago (the first measurement until the pipeline fills).
  EXPECT_DOUBLE_EQ(ctrl.seen[3][2], ctrl.seen[0][2]);
  EXPECT_LT(ctrl.seen[4][2], ctrl.seen[3][2]);

  sensor = {};
  sensor.noise_std[2] = 0.5;
  sensor.seed = 7;
  ClosedLoop noisy(ctrl, ref, sensor);
  init.x0[5] = 0;
  Simulate(m, init, noisy, WindField(), o);
  double sum2 = 0;
  for (const auto& x : ctrl.seen) sum2 += (x[2] + 10) * (x[2] + 10);
  EXPECT_GT(std::sqrt(sum2 / 10), 0.1);  // 10 samples of σ = 0.5: RMS > 0.1 with probability ≈ 1
  EXPECT_THROW(ClosedLoop(ctrl, ref, SensorParams{.noise_std = -Vector12<double>::Ones()}), ParameterError);
}

}  // namespace
}  // namespace tiltrotor
