// SPDX-License-Identifier: GPL-3.0-or-later
// The controllers' estimators (src/control/controllers/observers.hpp): the actuators' estimate
// against its closed form, and the gust observer on its own model, flown open loop through a
// vertical gust from a 16 m/s min-power trim of tt1-vtol.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "../../../src/control/controllers/observers.hpp"
#include "../test_support.hpp"
#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/math/rotation.hpp"

namespace tiltrotor::controllers {
namespace {

constexpr double kPeriod = 0.002;  // 500 Hz, lqr-corridor's rate

VehicleParams Vtol() { return LoadVehicle(test::SourcePath("configs/vehicles/tt1-vtol.yaml")); }

TEST(ActuatorEstimate, AdvancesEachChannelByItsLagAndRateLimit) {
  const VehicleParams vehicle = Vtol();
  const ActuatorLayout layout(vehicle);
  ActuatorEstimate estimate(layout, kPeriod);
  InputVector<double> u0 = InputVector<double>::Zero(layout.size());
  for (int i = 0; i < layout.size(); ++i) u0[i] = 0.5 * (layout[i].min + layout[i].max);
  // The first command is where the actuators sit: the mean over the period is the command itself.
  EXPECT_EQ(estimate.Advance(u0), u0);
  // A step of 10 rad/s on the left rotor rises by 1 − exp(−T/τ_up) of it over the period (the mean:
  // half that), a 40° step of the left tilt by its rate limit, which binds (400°/s × 2 ms = 0.8°,
  // against the lag's 40° (1 − exp(−2 ms / 50 ms)) = 1.57°).
  InputVector<double> u1 = u0;
  const int omega = layout.omega(0), tilt = layout.tilt(0);
  u1[omega] += 10;
  u1[tilt] += 40 * M_PI / 180;
  const InputVector<double> mean = estimate.Advance(u1);
  EXPECT_NEAR(mean[omega] - u0[omega], 0.5 * 10 * -std::expm1(-kPeriod / layout[omega].tau_up), 1e-12);
  ASSERT_TRUE(std::isfinite(layout[tilt].rate_max));
  EXPECT_NEAR(mean[tilt] - u0[tilt], 0.5 * layout[tilt].rate_max * kPeriod, 1e-12);
  for (int i = 0; i < layout.size(); ++i) {
    if (i != omega && i != tilt) {
      EXPECT_EQ(mean[i], u0[i]) << i;
    }
  }
  // Reset forgets the positions: the next command is taken as reached.
  estimate.Reset();
  EXPECT_EQ(estimate.Advance(u1), u1);
}

/// The 16 m/s min-power trim of tt1-vtol (the wing carries the weight).
ForwardTrim CruiseTrim(const Model<double>& model) {
  ForwardTrimSolver solver(model);
  ForwardTrimSpec spec;
  spec.mode = ForwardTrimMode::kMinPower;
  spec.airspeed = 16;
  ForwardTrim trim = solver.Solve(spec);
  EXPECT_TRUE(trim.feasible) << trim.message;
  return trim;
}

/// ∂ẇ/∂w at (x, u) in calm air, by central differences of the model [1/s].
double WdotByW(const Model<double>& model, const Vector12<double>& x, const InputVector<double>& u) {
  const InputVector<double> zero = InputVector<double>::Zero(u.size());
  Vector12<double> up = x, down = x;
  up[5] += 1e-4;
  down[5] -= 1e-4;
  return (model.EulerDerivative(up, u, zero, Eigen::Vector3d::Zero())[5] -
          model.EulerDerivative(down, u, zero, Eigen::Vector3d::Zero())[5]) / 2e-4;
}

/// Flies `plant` open loop at the inputs u from x0 through the wind wind_N(t) (RK4, 1 ms) for
/// `duration` [s]; every control period the observer measures the state and predicts the next one,
/// with the pitot's reading and no horizontal wind estimate; `check(t, true vertical wind, estimate)`.
void FlyThrough(const Model<double>& plant, GustObserver& observer, const Vector12<double>& x0,
                const InputVector<double>& u, double dwdot_dw, double duration,
                const std::function<Eigen::Vector3d(double)>& wind_N,
                const std::function<void(double, double, double)>& check) {
  const InputVector<double> zero = InputVector<double>::Zero(u.size());
  const auto f = [&](double t, const Vector12<double>& x) { return plant.EulerDerivative(x, u, zero, wind_N(t)); };
  Vector12<double> x = x0;
  constexpr double h = 0.001;
  const int steps = static_cast<int>(std::lround(duration / h));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * h;
    if (k % 2 == 0) {
      const double estimate = observer.Measure(x);
      const Eigen::Matrix3d R = RotationFromEuler(x[6], x[7], x[8]);
      const double pitot = std::max(0.0, (x.segment<3>(3) - R.transpose() * wind_N(t)).x());
      observer.Predict(x, u, Eigen::Vector2d::Zero(), pitot, dwdot_dw);
      check(t, wind_N(t).z(), estimate);
    }
    const Vector12<double> k1 = f(t, x), k2 = f(t + h / 2, x + h / 2 * k1), k3 = f(t + h / 2, x + h / 2 * k2),
                           k4 = f(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
}

TEST(GustObserver, FollowsAVerticalGustOnTheWing) {
  // A (1 − cos) updraft of 1 m/s peak over 2 s from t = 0.5 s, flown open loop from the 16 m/s trim
  // (the wing carries the weight: ∂ẇ/∂w ≈ −7 /s). The observer (τ = 0.05 s, both poles at −1/τ)
  // reads none before it, follows it with the lag of its error dynamics, λ² + 2λ/τ + 1/τ², behind a
  // ramp of rate ġ: 2τ ġ, at the gust's largest rate (π/2 m/s²) 0.157 m/s, and lets it go after.
  const VehicleParams vehicle = Vtol();
  const Model<double> model(vehicle, EnvironmentParams{});
  const ForwardTrim trim = CruiseTrim(model);
  const double s = WdotByW(model, trim.x, trim.u);
  EXPECT_LT(s, -5.0);
  GustObserver observer({vehicle, EnvironmentParams{}, 1 / kPeriod}, 0.05, 20, kPeriod);
  const auto gust = [](double t) {
    const double a = t < 0.5 || t > 2.5 ? 0.0 : 0.5 * (1 - std::cos(M_PI * (t - 0.5)));  // 2-s window
    return Eigen::Vector3d(0, 0, -a);  // up: −z
  };
  double before = 0, during = 0, after = 0, peak = 0;
  FlyThrough(model, observer, trim.x, trim.u, s, 3.5, gust, [&](double t, double truth, double estimate) {
    if (t < 0.5) before = std::max(before, std::abs(estimate));
    else if (t > 0.6 && t < 2.5) during = std::max(during, std::abs(estimate - truth));
    else if (t > 3.0) after = std::max(after, std::abs(estimate));
    peak = std::min(peak, estimate);
  });
  EXPECT_LT(before, 1e-6);  // the trim is the model's: nothing to explain
  EXPECT_NEAR(during, 2 * 0.05 * M_PI / 2, 0.015);
  EXPECT_NEAR(peak, -1.0, 0.05);
  EXPECT_LT(after, 0.1);  // the high-pass's memory of the gust: ~1/20 of its mean over 2 s
}

TEST(GustObserver, AStationaryModelErrorFadesWithTheHighPass) {
  // The observer's model 10 % heavier than the plant, which holds its trim: the vertical force the
  // model expects and the plant does not show reads as an updraft, at once (τ = 0.05 s), and fades
  // over the high-pass's 20 s: e^−1 of it after 20 s, e^−3 after 60 s.
  const VehicleParams vehicle = Vtol();
  const Model<double> plant(vehicle, EnvironmentParams{});
  const ForwardTrim trim = CruiseTrim(plant);
  VehicleParams heavier = vehicle;
  heavier.mass *= 1.1;
  GustObserver observer({heavier, EnvironmentParams{}, 1 / kPeriod}, 0.05, 20, kPeriod);
  const double s = WdotByW(plant, trim.x, trim.u);
  double at1 = 0, at20 = 0, at60 = 0;
  for (int k = 0; k <= 30000; ++k) {  // 60 s at 500 Hz: the plant stays at its trim
    const double estimate = observer.Measure(trim.x);
    observer.Predict(trim.x, trim.u, Eigen::Vector2d::Zero(), trim.x[3], s);
    if (k == 500) at1 = estimate;
    if (k == 10000) at20 = estimate;
    if (k == 30000) at60 = estimate;
  }
  // The steady reading: the weight's 10 % as a vertical acceleration over the sensitivity, upward.
  const double steady = -0.1 * 9.80665 / -s;
  EXPECT_LT(at1, 0.0);
  EXPECT_NEAR(at1, steady * std::exp(-1.0 / 20), 0.05 * std::abs(steady));
  EXPECT_NEAR(at20, steady * std::exp(-1.0), 0.05 * std::abs(steady));
  EXPECT_NEAR(at60, steady * std::exp(-3.0), 0.02 * std::abs(steady));
}

TEST(GustObserver, InTheHoverTheGustIsNotObserved) {
  // At rest the wing carries nothing and ∂ẇ/∂w is far below kMinSensitivity (0.045 /s: the rotors'
  // inflow and the flat plate's drag): a 1 m/s updraft is not read as a gust, and the estimate stays
  // at zero.
  const VehicleParams vehicle = Vtol();
  const Model<double> model(vehicle, EnvironmentParams{});
  const ForwardTrim hover = [&] {
    ForwardTrimSolver solver(model);
    ForwardTrimSpec spec;
    spec.mode = ForwardTrimMode::kMinPower;
    spec.airspeed = 0;
    return solver.Solve(spec);
  }();
  ASSERT_TRUE(hover.feasible) << hover.message;
  const double s = WdotByW(model, hover.x, hover.u);
  EXPECT_LT(std::abs(s), 0.2 * GustObserver::kMinSensitivity);
  GustObserver observer({vehicle, EnvironmentParams{}, 1 / kPeriod}, 0.05, 20, kPeriod);
  double largest = 0;
  FlyThrough(model, observer, hover.x, hover.u, s, 1.0, [](double) { return Eigen::Vector3d(0, 0, -1); },
             [&](double, double, double estimate) { largest = std::max(largest, std::abs(estimate)); });
  EXPECT_EQ(largest, 0.0);
}

TEST(GustObserver, ItsTimeConstantSpansFourControlPeriods) {
  // Its discrete error dynamics, λ² − (2 − 2h − h²) λ + 1 − 2h with h = T/τ, ring from h = 0.5 and
  // diverge from h = 0.83: lqr-scheduled refuses a τ under 4 control periods where the gust pitch is
  // on, naming the option, and says nothing of it where the gust pitch is off.
  const ControllerSetup setup{Vtol(), EnvironmentParams{}, 100};  // T = 10 ms
  ControllerOptions on;
  on.Set("gust_pitch_max_deg", 10.0);
  on.Set("gust_observer_s", 0.03);
  try {
    (void)MakeController("lqr-scheduled", setup, on);
    ADD_FAILURE() << "gust_observer_s 0.03 at 100 Hz was accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "gust_observer_s");
    EXPECT_NE(std::string(e.what()).find("less than 4 control periods (0.04 s at rate_hz 100)"), std::string::npos)
        << e.what();
  }
  on.Set("gust_observer_s", 0.04);
  EXPECT_NO_THROW((void)MakeController("lqr-scheduled", setup, on));
  ControllerOptions off;
  off.Set("gust_observer_s", 0.03);
  EXPECT_NO_THROW((void)MakeController("lqr-scheduled", setup, off));
}

}  // namespace
}  // namespace tiltrotor::controllers
