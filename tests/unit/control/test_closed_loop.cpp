// SPDX-License-Identifier: GPL-3.0-or-later
// The controller interface and the closed loop: a minimal altitude-hold controller written in the
// test (trim feed-forward plus PD on altitude through the allocation) must hold a setpoint, and the
// sensor's delay and noise must reach the controller as configured, and so must the pitot's airspeed.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "../test_support.hpp"
#include "tiltrotor/control/allocation.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/references/setpoint.hpp"

namespace tiltrotor {
namespace {

/// Fz = −m g − m (k_p e_z + k_d e_w), level attitude assumed (the test starts level, no torque).
class AltitudeHold final : public Controller {
 public:
  explicit AltitudeHold(const VehicleParams& v) : Controller("altitude-hold"), v_(v), alloc_(v) {}
  std::vector<Vector12<double>> seen;
  std::vector<double> airspeeds;

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override {
    seen.clear();
    airspeeds.clear();
  }
  InputVector<double> DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) override {
    seen.push_back(x);
    airspeeds.push_back(airspeed());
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

TEST(ClosedLoop, ThePitotAirspeedIsTheBodyXAirVelocityWithWindNoiseAndDelay) {
  // Closed form: heading east (ψ = 90°), 3 m/s forward; a 4 m/s wind towards the west (a headwind)
  // makes the air come at 7 m/s along x_B; the same wind towards the east (a tailwind) leaves −1 m/s,
  // which a pitot reads as 0; a side wind does not count.
  Vector12<double> x = Vector12<double>::Zero();
  x[3] = 3;
  x[8] = M_PI / 2;
  EXPECT_NEAR(PitotAirspeed(x, {0, -4, 0}), 7.0, 1e-12);
  EXPECT_EQ(PitotAirspeed(x, {0, 4, 0}), 0.0);
  EXPECT_NEAR(PitotAirspeed(x, {5, 0, 0}), 3.0, 1e-12);
  // Pitched up 90°, x_B points up: a 2 m/s downdraft (w_z = +2, towards the ground) is 2 m/s of
  // airspeed for a vehicle at rest.
  Vector12<double> up = Vector12<double>::Zero();
  up[7] = M_PI / 2;
  EXPECT_NEAR(PitotAirspeed(up, {0, 0, 2}), 2.0, 1e-12);

  // Through the loop: the plant's wind field at the measurement time, with noise and the same delay.
  const VehicleParams v = test::SpecVehicle();
  const Model<double> m(v, {});
  AltitudeHold ctrl(v);
  const SetpointReference ref(Eigen::Vector3d(0, 0, -10), 0.0);
  WindParams wp;
  wp.constant_N = {-6, 0, 0};  // a 6 m/s headwind for the vehicle heading north
  const WindField wind(wp, 1.0);
  InitialConditions init;
  init.x0[2] = -10;
  init.x0[3] = 2;  // 2 m/s forward
  SimulationOptions o = test::TightOptions(0.1, 10);
  o.input_rate = 100;
  ClosedLoop loop(ctrl, ref, {}, &wind);
  Simulate(m, init, loop, wind, o);
  ASSERT_EQ(ctrl.airspeeds.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(ctrl.airspeeds[k], 6 + ctrl.seen[k][3], 1e-9) << k;
  EXPECT_NEAR(ctrl.airspeeds[0], 8.0, 1e-12);

  SensorParams sensor;
  sensor.airspeed_noise_std = 0.5;
  sensor.delay_steps = 2;
  ClosedLoop noisy(ctrl, ref, sensor, &wind);
  Simulate(m, init, noisy, wind, o);
  ASSERT_EQ(ctrl.airspeeds.size(), 10u);
  EXPECT_EQ(ctrl.airspeeds[1], ctrl.airspeeds[0]);  // the first measurement until the pipeline fills
  double sum2 = 0;
  for (std::size_t k = 0; k < 10; ++k) sum2 += std::pow(ctrl.airspeeds[k] - 6 - ctrl.seen[k][3], 2);
  EXPECT_GT(std::sqrt(sum2 / 10), 0.05);  // σ = 0.5 on top of the true 8 m/s
  EXPECT_THROW(ClosedLoop(ctrl, ref, SensorParams{.airspeed_noise_std = -1}), ParameterError);
}

/// A reference in a land leg at rest (or in a hover) at 8 cm, for the land detector.
class LandedReference final : public Reference {
 public:
  explicit LandedReference(FlightPhase phase) : phase_(phase) {}
  ReferenceSample At(double) const override {
    ReferenceSample r;
    r.p_N = Eigen::Vector3d(0, 0, -0.08);
    r.phase = phase_;
    return r;
  }

 private:
  FlightPhase phase_;
};

// The land detector: on the gear (10 cm, at rest) in a land leg whose reference has come to rest, the
// loop disarms after kLandedTime — every rotor command at its range's low end, the servos held — and
// stays disarmed; a vertical speed above kLandedSpeed restarts the clock; a hover, or a loop without
// the vehicle's layout, never disarms.
TEST(ClosedLoop, TheLandDetectorDisarmsOnTheGroundInALandLegAfterItsTime) {
  const VehicleParams v = test::SpecVehicle();
  const ActuatorLayout layout(v);
  Vector12<double> on_gear = Vector12<double>::Zero();
  on_gear[2] = -0.1;
  Vector12<double> sinking = on_gear;
  sinking[5] = 1.5 * kLandedSpeed;  // body z down, level: a descent
  const auto run = [&](FlightPhase phase, const ActuatorLayout* l, double sink_until) {
    AltitudeHold ctrl(v);
    const LandedReference ref(phase);
    ClosedLoop loop(ctrl, ref, {}, nullptr, l);
    std::vector<InputVector<double>> u;
    for (int k = 0; k <= 300; ++k) {  // 3 s at 100 Hz
      const double t = 0.01 * k;
      u.push_back(loop.Command(t, t < sink_until ? sinking : on_gear));
    }
    return std::pair(loop.disarm_time(), u);
  };
  const auto [t_disarm, u] = run(FlightPhase::kLand, &layout, 0.0);
  ASSERT_TRUE(t_disarm.has_value());
  // Landed from the second command (the first resets the controller), disarmed kLandedTime later
  // (to within the command period: the times are sums of 0.01).
  EXPECT_GE(*t_disarm, 0.01 + kLandedTime - 1e-9);
  EXPECT_LE(*t_disarm, 0.02 + kLandedTime + 1e-9);
  const std::size_t k_disarm = static_cast<std::size_t>(std::lround(*t_disarm / 0.01));
  for (std::size_t k = k_disarm; k < u.size(); ++k) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(u[k][layout.omega(i)], layout[layout.omega(i)].min) << k;
    for (int j = 0; j < 2; ++j) EXPECT_EQ(u[k][layout.tilt(j)], u[k_disarm - 1][layout.tilt(j)]) << k;
  }
  EXPECT_GT(u[k_disarm - 1][layout.omega(0)], 100.0);  // armed until then: the hover's thrust
  // Sinking until 1 s: the clock starts when it stops.
  const auto [t_late, u_late] = run(FlightPhase::kLand, &layout, 1.0);
  ASSERT_TRUE(t_late.has_value());
  EXPECT_GE(*t_late, 1.0 + kLandedTime - 1e-9);
  EXPECT_LE(*t_late, 1.01 + kLandedTime + 1e-9);
  EXPECT_FALSE(run(FlightPhase::kHover, &layout, 0.0).first.has_value());
  EXPECT_FALSE(run(FlightPhase::kLand, nullptr, 0.0).first.has_value());
}

}  // namespace
}  // namespace tiltrotor

namespace tiltrotor {
namespace {

/// p(τ) = [τ³/6, sin τ, 0], ψ = 0.3 τ: every derivative known in closed form.
class CubicReference final : public Reference {
 public:
  ReferenceSample At(double tau) const override {
    ReferenceSample r;
    r.p_N = Eigen::Vector3d(tau * tau * tau / 6, std::sin(tau), 0);
    r.v_N = Eigen::Vector3d(tau * tau / 2, std::cos(tau), 0);
    r.a_N = Eigen::Vector3d(tau, -std::sin(tau), 0);
    r.j_N = Eigen::Vector3d(1, -std::cos(tau), 0);
    r.psi = 0.3 * tau;
    r.psi_rate = 0.3;
    return r;
  }
};

// The reference clock: the identity to the bit while the rate is 1; a piecewise-constant rate holds
// τ back by ∫(1 − λ) dt and FlightTime inverts it; with a rate that varies smoothly, the sample's
// velocity, acceleration and heading rate are the flight-time derivatives of its position, velocity
// and heading (central differences, to their O(h²) and the rate's O(period) steps).
TEST(ReferenceClock, IsTheIdentityAtRateOneAndTheChainRuleOtherwise) {
  const CubicReference ref;
  ReferenceClock identity;
  identity.Start(0);
  for (double t : {0.0, 0.37, 12.5, 1e3}) {
    EXPECT_EQ(identity.Tau(t), t);
    EXPECT_EQ(identity.FlightTime(t), t);
    EXPECT_EQ(identity.Delay(t), 0.0);
    const ReferenceSample a = identity.Sample(ref, t), b = ref.At(t);
    EXPECT_EQ(a.p_N, b.p_N);
    EXPECT_EQ(a.v_N, b.v_N);
    EXPECT_EQ(a.a_N, b.a_N);
    EXPECT_EQ(a.psi_rate, b.psi_rate);
  }

  ReferenceClock steps;
  steps.Start(0);
  steps.SetRate(1, 0.5);
  steps.SetRate(3, 1);
  EXPECT_DOUBLE_EQ(steps.Tau(0.5), 0.5);
  EXPECT_DOUBLE_EQ(steps.Tau(2), 1.5);
  EXPECT_DOUBLE_EQ(steps.Tau(4), 3);
  EXPECT_DOUBLE_EQ(steps.Delay(4), 1);
  EXPECT_DOUBLE_EQ(steps.FlightTime(1.5), 2);
  EXPECT_DOUBLE_EQ(steps.FlightTime(3), 4);
  EXPECT_DOUBLE_EQ(steps.Rate(2), 0.5);
  // At half the rate the velocity is half the reference's at τ.
  EXPECT_DOUBLE_EQ(steps.Sample(ref, 2).v_N.x(), 0.5 * ref.At(1.5).v_N.x());

  // λ(t) = 0.7 + 0.2 cos t set every 1 ms (a control period), as a governor would.
  ReferenceClock smooth;
  smooth.Start(0);
  const double period = 1e-3;
  for (int k = 0; k <= 6000; ++k) smooth.SetRate(k * period, 0.7 + 0.2 * std::cos(k * period));
  const double h = 0.05;
  for (double t : {1.0, 2.5, 4.0, 5.5}) {
    const ReferenceSample s = smooth.Sample(ref, t), before = smooth.Sample(ref, t - h), after = smooth.Sample(ref, t + h);
    const Eigen::Vector3d v = (after.p_N - before.p_N) / (2 * h), a = (after.v_N - before.v_N) / (2 * h);
    EXPECT_LT((s.v_N - v).norm(), 2e-3) << t;
    EXPECT_LT((s.a_N - a).norm(), 5e-3) << t;
    EXPECT_NEAR(s.psi_rate, (after.psi - before.psi) / (2 * h), 1e-3) << t;
    EXPECT_NEAR(smooth.FlightTime(smooth.Tau(t)), t, 1e-12) << t;
  }
}

// Above 1 the clock runs the reference ahead (a path follower's virtual target): τ passes t, the delay
// is negative, FlightTime still inverts τ, and the chain rule holds as below 1.
TEST(ReferenceClock, RunsTheReferenceAheadAtRatesAboveOne) {
  const CubicReference ref;
  ReferenceClock steps;
  steps.Start(0);
  steps.SetRate(1, 4);
  steps.SetRate(2, 1);
  EXPECT_DOUBLE_EQ(steps.Tau(1.5), 3);   // 1 + 4 × 0.5
  EXPECT_DOUBLE_EQ(steps.Tau(3), 6);     // 1 + 4 + 1
  EXPECT_DOUBLE_EQ(steps.Delay(3), -3);  // 3 s ahead
  EXPECT_DOUBLE_EQ(steps.FlightTime(3), 1.5);
  EXPECT_DOUBLE_EQ(steps.FlightTime(6), 3);
  EXPECT_DOUBLE_EQ(steps.FlightTime(0.5), 0.5);  // before the change: the identity
  // At four times the rate the velocity is four times the reference's at τ, the acceleration 16 times
  // plus λ̇ v, λ̇ = 3/s (the rate rose from 1 to 4 over the 1 s since its last change).
  EXPECT_DOUBLE_EQ(steps.Sample(ref, 1.5).v_N.x(), 4 * ref.At(3).v_N.x());
  EXPECT_DOUBLE_EQ(steps.Sample(ref, 1.5).a_N.x(), 16 * ref.At(3).a_N.x() + 3 * ref.At(3).v_N.x());

  // λ(t) = 3 + 2 cos t set every 1 ms, from 5 down to 1 and back up; central differences over ±10 ms
  // (at these rates the derivatives grow as λ⁴: over ±50 ms their O(h²) error is 2 % of a).
  ReferenceClock smooth;
  smooth.Start(0);
  const double period = 1e-3;
  for (int k = 0; k <= 6000; ++k) smooth.SetRate(k * period, 3 + 2 * std::cos(k * period));
  const double h = 0.01;
  for (double t : {1.0005, 2.5005, 4.0005, 5.5005}) {  // mid-period: t ± h on the same phase of the steps
    const ReferenceSample s = smooth.Sample(ref, t), before = smooth.Sample(ref, t - h), after = smooth.Sample(ref, t + h);
    const Eigen::Vector3d v = (after.p_N - before.p_N) / (2 * h), a = (after.v_N - before.v_N) / (2 * h);
    EXPECT_LT((s.v_N - v).norm() / s.v_N.norm(), 1e-3) << t;
    EXPECT_LT((s.a_N - a).norm() / s.a_N.norm(), 3e-3) << t;  // λ̇: the last period's difference, O(period)
    EXPECT_NEAR(s.psi_rate, (after.psi - before.psi) / (2 * h), 1e-3) << t;
    EXPECT_NEAR(smooth.FlightTime(smooth.Tau(t)), t, 1e-12) << t;
    EXPECT_LT(smooth.Delay(t), 0) << t;
  }
}

/// Asks for the reference's clock at `before` until t = 2 s and at `after` from then on.
class FixedPace final : public Controller {
 public:
  FixedPace(double before, double after) : Controller("fixed-pace"), before_(before), after_(after) {}
  std::vector<double> x_seen;

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override { x_seen.clear(); }
  InputVector<double> DoUpdate(double t, const Vector12<double>&, const ReferenceSample& r) override {
    x_seen.push_back(r.p_N.x());
    SetReferenceRate(t < 2 ? before_ : after_);
    return InputVector<double>::Zero(5);
  }
  double before_, after_;
};

/// p(τ) = (τ, 0, 0): the position says the reference time.
class Ramp final : public Reference {
 public:
  ReferenceSample At(double tau) const override {
    ReferenceSample r;
    r.p_N.x() = tau;
    r.v_N.x() = 1;
    return r;
  }
};

/// Flies FixedPace(before, after) for 4 s at 10-ms updates: the reference time it is given is
/// `before` × t until t = 2 s, then grows at `held` (the rate the clock's bounds leave of `after`),
/// and the loop's clock reports the delay t − τ.
void ExpectPace(double before, double after, double held) {
  FixedPace ctrl(before, after);
  const Ramp ramp;
  ClosedLoop loop(ctrl, ramp);
  for (int k = 0; k <= 400; ++k) loop.Command(0.01 * k, Vector12<double>::Zero());
  ASSERT_EQ(ctrl.x_seen.size(), 401u);
  EXPECT_DOUBLE_EQ(ctrl.x_seen[100], before);      // t = 1 s
  EXPECT_DOUBLE_EQ(ctrl.x_seen[200], 2 * before);  // t = 2 s
  EXPECT_NEAR(ctrl.x_seen[400], 2 * before + 2 * held, 1e-9);
  EXPECT_NEAR(loop.clock().Delay(4.0), 4.0 - (2 * before + 2 * held), 1e-9);
}

// The closed loop gives the controller the reference on the clock the controller asks for: at half
// pace the position a τ-ramp reaches at flight time t is that of t/2; from t = 2 s it asks for 0 and
// the floor kMinReferenceRate holds (a controller cannot stop the clock).
TEST(ClosedLoop, GivesTheControllerTheReferenceOnTheClockItAsksFor) { ExpectPace(0.5, 0.0, kMinReferenceRate); }

// Ahead of the flight time: at three times the pace the ramp's position at t is that of 3t; from
// t = 2 s it asks for 1000 and the ceiling kMaxReferenceRate holds; the delay is negative.
TEST(ClosedLoop, RunsTheReferenceAheadAsFastAsTheControllerAsksUpToTheCeiling) {
  ExpectPace(3.0, 1e3, kMaxReferenceRate);
}

}  // namespace
}  // namespace tiltrotor
