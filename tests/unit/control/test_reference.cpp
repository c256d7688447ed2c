// SPDX-License-Identifier: GPL-3.0-or-later
// Reference trajectories (control/references/): derivative consistency of every type by central
// differences, closed forms (min-jerk and single-segment min-snap polynomials, Gerono's lemniscate, the
// speed-profile ramps), min-snap optimality conditions at interior waypoints, speeds and limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "tiltrotor/control/reference.hpp"
#include "tiltrotor/control/references/figure8.hpp"
#include "tiltrotor/control/references/setpoint.hpp"
#include "tiltrotor/control/references/speed_profile.hpp"
#include "tiltrotor/control/references/steps.hpp"
#include "tiltrotor/control/references/waypoints.hpp"
#include "tiltrotor/control/references/yaw.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

/// Checks v = dp/dt, a = dv/dt, j = da/dt and ψ̇ = dψ/dt by central differences at 600 times spread
/// over [t0, t1] (with 10% margins outside, where the reference holds), skipping times within 2h of
/// `kinks` (where a derivative jumps on purpose). With h = 1e-5 s the truncation error is h²/6 times
/// the next derivative (≲ 2e-11 · 1e4 for these references) and the rounding error ≈ 1e-16 · |p|/h ≲
/// 1e-9, so 2e-6 (scaled by the derivative's size) separates correct derivatives from wrong ones.
void ExpectConsistent(const Reference& r, double t0, double t1, const std::vector<double>& kinks = {}) {
  constexpr double h = 1e-5;
  const double margin = 0.1 * (t1 - t0) + 0.5;
  int checked = 0;
  for (int i = 0; i < 600; ++i) {
    // An irrational stride avoids landing on segment boundaries by construction.
    const double t = t0 - margin + (t1 - t0 + 2 * margin) * std::fmod(i * 0.6180339887498949, 1.0);
    if (std::any_of(kinks.begin(), kinks.end(), [&](double k) { return std::abs(t - k) < 2 * h; })) continue;
    const ReferenceSample m = r.At(t - h), c = r.At(t), p = r.At(t + h);
    const auto expect = [&](const Eigen::Vector3d& derivative, const Eigen::Vector3d& before,
                            const Eigen::Vector3d& after, const char* what) {
      const Eigen::Vector3d fd = (after - before) / (2 * h);
      EXPECT_LT((fd - derivative).norm(), 2e-6 * (1 + derivative.norm())) << what << " at t = " << t;
    };
    expect(c.v_N, m.p_N, p.p_N, "v");
    expect(c.a_N, m.v_N, p.v_N, "a");
    expect(c.j_N, m.a_N, p.a_N, "j");
    EXPECT_NEAR((p.psi - m.psi) / (2 * h), c.psi_rate, 2e-6 * (1 + std::abs(c.psi_rate))) << "psi at t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

/// v = a = 0, ψ̇ = 0 and (unless `jerk_free` is false: min-jerk segments start with a jerk) j = 0.
void ExpectAtRest(const ReferenceSample& s, double tol = 1e-12, bool jerk_free = true) {
  EXPECT_LE(s.v_N.norm(), tol);
  EXPECT_LE(s.a_N.norm(), tol);
  if (jerk_free) {
    EXPECT_LE(s.j_N.norm(), tol);
  }
  EXPECT_NEAR(s.psi_rate, 0, tol);
}

/// Max of f over [a, b] sampled at n + 1 points.
double MaxOver(double a, double b, int n, const std::function<double(double)>& f) {
  double m = -1e300;
  for (int i = 0; i <= n; ++i) m = std::max(m, f(a + (b - a) * i / n));
  return m;
}

// ---- setpoint and steps -----------------------------------------------------------------------------

TEST(Reference, SetpointIsConstantAtRest) {
  const SetpointReference r(Eigen::Vector3d(1, 2, -3), 0.5);
  for (double t : {-10.0, 0.0, 3.7, 1e6}) {
    EXPECT_EQ(r.At(t).p_N, Eigen::Vector3d(1, 2, -3));
    EXPECT_EQ(r.At(t).psi, 0.5);
    ExpectAtRest(r.At(t), 0);
  }
}

TEST(Reference, StepsHoldEachSetpointUntilTheNext) {
  const StepsReference r({{1, {0, 0, -2}, 0}, {4, {3, 0, -2}, kPi / 2}, {6, {3, 1, -5}, 4}});
  EXPECT_EQ(r.StartTime(), 1);
  EXPECT_EQ(r.EndTime(), 6);
  EXPECT_EQ(r.At(-5).p_N, Eigen::Vector3d(0, 0, -2));  // before the first: the first
  EXPECT_EQ(r.At(3.999).p_N, Eigen::Vector3d(0, 0, -2));
  EXPECT_EQ(r.At(4).p_N, Eigen::Vector3d(3, 0, -2));  // a step takes effect at its time
  EXPECT_EQ(r.At(4).psi, kPi / 2);
  EXPECT_EQ(r.At(100).p_N, Eigen::Vector3d(3, 1, -5));
  EXPECT_EQ(r.At(100).psi, 4);  // headings as given, not wrapped
  for (double t : {0.0, 2.0, 5.0, 7.0}) ExpectAtRest(r.At(t), 0);
  ExpectConsistent(r, 1, 6, {1, 4, 6});
}

TEST(Reference, StepsRejectNonIncreasingTimes) {
  try {
    StepsReference({{1, {0, 0, 0}, 0}, {1, {1, 0, 0}, 0}});
    FAIL() << "expected a ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "setpoints[1].t");
  }
  EXPECT_THROW(StepsReference({}), ParameterError);
}

// ---- waypoints ------------------------------------------------------------------------------------------

TEST(Reference, MinJerkSegmentMatchesTheClosedForm) {
  // Rest-to-rest quintic: p = p0 + Δ(10σ³ − 15σ⁴ + 6σ⁵); p(T/2) is the midpoint and the peak speed
  // 1.875 |Δ|/T is reached there.
  const Eigen::Vector3d p0(1, -2, -3), p1(5, 0, -7);
  const double t0 = 2, T = 4;
  const WaypointReference r({{t0, p0, 0.2}, {t0 + T, p1, 1.4}}, Smoothing::kMinJerk);
  const ReferenceSample mid = r.At(t0 + T / 2);
  EXPECT_LT((mid.p_N - (p0 + p1) / 2).norm(), 1e-12);
  EXPECT_NEAR(mid.psi, 0.8, 1e-12);
  EXPECT_NEAR(mid.v_N.norm(), 1.875 * (p1 - p0).norm() / T, 1e-12);
  EXPECT_NEAR(mid.psi_rate, 1.875 * 1.2 / T, 1e-12);
  const double peak = MaxOver(t0, t0 + T, 4000, [&](double t) { return r.At(t).v_N.norm(); });
  EXPECT_NEAR(peak, 1.875 * (p1 - p0).norm() / T, 1e-12);  // the grid includes the midpoint
  for (double s : {0.1, 0.37, 0.8}) {
    const double shape = s * s * s * (10 - 15 * s + 6 * s * s);
    EXPECT_LT((r.At(t0 + s * T).p_N - (p0 + (p1 - p0) * shape)).norm(), 1e-12);
  }
  // At rest at both ends, but the quintic starts and ends with a jerk ±60 Δ/T³.
  ExpectAtRest(r.At(t0), 1e-12, false);
  ExpectAtRest(r.At(t0 + T), 1e-11, false);
  EXPECT_LT((r.At(t0).j_N - 60 * (p1 - p0) / (T * T * T)).norm(), 1e-12);
  ExpectConsistent(r, t0, t0 + T, {t0, t0 + T});
}

TEST(Reference, MinJerkStopsAtEveryWaypoint) {
  const WaypointReference r({{0, {0, 0, -2}, 0}, {3, {6, 0, -2}, 0}, {5, {6, 4, -3}, kPi / 2}, {9, {0, 0, -2}, 0}},
                            Smoothing::kMinJerk);
  for (double t : r.times()) ExpectAtRest(r.At(t), 1e-11, false);
  EXPECT_LT((r.At(5).p_N - Eigen::Vector3d(6, 4, -3)).norm(), 1e-12);
  ExpectConsistent(r, 0, 9, r.times());  // the snap jumps at the waypoints
}

TEST(Reference, MinSnapSingleSegmentIsTheDegree7RestToRestPolynomial) {
  // One segment with p, v, a, j fixed at both ends: the unique degree-7 polynomial,
  // p0 + Δ(35σ⁴ − 84σ⁵ + 70σ⁶ − 20σ⁷).
  const Eigen::Vector3d p0(0, 1, -2), p1(3, -1, -6);
  const WaypointReference r({{1, p0, 0}, {4, p1, 2}}, Smoothing::kMinSnap);
  for (double s : {0.0, 0.15, 0.5, 0.77, 1.0}) {
    const double shape = std::pow(s, 4) * (35 - 84 * s + 70 * s * s - 20 * s * s * s);
    EXPECT_LT((r.At(1 + 3 * s).p_N - (p0 + (p1 - p0) * shape)).norm(), 1e-10) << s;
    EXPECT_NEAR(r.At(1 + 3 * s).psi, 2 * shape, 1e-10) << s;
  }
}

TEST(Reference, MinSnapPassesThroughWaypointsWithContinuousDerivativesUpToTheSixth) {
  // Only v, a, j continuity is imposed; the optimum of ∫ snap² (Euler–Lagrange: p⁽⁸⁾ = 0 on each
  // segment, natural conditions at free interior points) is continuous up to the 6th derivative, so
  // continuity of snap, crackle and pop checks that the KKT solve found the minimum.
  const std::vector<Setpoint> points = {{0, {0, 0, -2}, 0},   {2, {4, 1, -2}, 0.5},  {3.5, {6, 5, -3}, 1.5},
                                        {6, {2, 6, -3}, 3.0}, {7, {0, 3, -2}, 3.5}};
  const WaypointReference r(points, Smoothing::kMinSnap);
  for (const Setpoint& p : points) {
    const ReferenceSample s = r.At(p.t);
    EXPECT_LT((s.p_N - p.p_N).norm(), 1e-9);
    EXPECT_NEAR(s.psi, p.psi, 1e-9);
  }
  ExpectAtRest(r.At(0), 1e-9);
  ExpectAtRest(r.At(7), 1e-9);
  // The interior points are passed in motion (unlike min-jerk).
  EXPECT_GT(r.At(2).v_N.norm(), 0.5);
  constexpr double eps = 1e-10;  // σ = 1 − eps/T on the left: the shift changes a derivative by ≈ eps × the next
  bool seventh_jumps = false;
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const double t = points[k].t;
    for (int order = 1; order <= 7; ++order) {
      const Eigen::Vector4d left = r.Derivative(t - eps, order), right = r.Derivative(t, order);
      const double scale = 1 + right.norm();
      if (order <= 6) {
        EXPECT_LT((left - right).norm(), 1e-6 * scale) << "waypoint " << k << " order " << order;
      } else {
        seventh_jumps |= (left - right).norm() > 1e-3 * scale;  // a degree-7 spline is only C6
      }
    }
  }
  EXPECT_TRUE(seventh_jumps) << "the check above would not see a discontinuity";
  ExpectConsistent(r, 0, 7);
}

TEST(Reference, MinSnapCostsLessSnapThanMinJerk) {
  // The min-jerk path also satisfies all the min-snap constraints (rest at every point), so the
  // minimum must not cost more. Integrated with the midpoint rule on 20000 steps (relative error ~1e-8).
  const std::vector<Setpoint> points = {{0, {0, 0, -2}, 0}, {2, {4, 1, -2}, 0}, {4, {6, 5, -3}, 0}, {7, {0, 3, -2}, 0}};
  const WaypointReference snap(points, Smoothing::kMinSnap), jerk(points, Smoothing::kMinJerk);
  const auto cost = [](const WaypointReference& r) {
    double c = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) c += r.Derivative(7.0 * (i + 0.5) / n, 4).head<3>().squaredNorm() * 7.0 / n;
    return c;
  };
  EXPECT_LT(cost(snap), cost(jerk));
}

TEST(Reference, WaypointTimesFromAMeanSpeed) {
  const auto timed = WaypointReference::TimedAtSpeed({{0, {0, 0, -2}, 0}, {0, {3, 4, -2}, 0}, {0, {3, 4, -4}, 0}}, 2.0, 1.0);
  ASSERT_EQ(timed.size(), 3u);
  EXPECT_DOUBLE_EQ(timed[0].t, 1.0);
  EXPECT_DOUBLE_EQ(timed[1].t, 3.5);  // 5 m at 2 m/s
  EXPECT_DOUBLE_EQ(timed[2].t, 4.5);
  try {
    WaypointReference::TimedAtSpeed({{0, {1, 0, 0}, 0}, {0, {1, 0, 0}, 1}}, 2.0);
    FAIL() << "expected a ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "points[1].p");
  }
  EXPECT_THROW(WaypointReference({{0, {0, 0, 0}, 0}}, Smoothing::kMinSnap), ParameterError);
}

// ---- figure-8 -------------------------------------------------------------------------------------------

TEST(Reference, Figure8IsGeronosLemniscateAtTheMeanSpeed) {
  Figure8Params f;
  f.center_N = {2, -1, -5};
  f.length = 12;
  f.width = 6;  // Gerono: x⁴ = a²(x² − y²) with a = length/2
  f.heading = 30 * kDeg;
  f.speed = 3;
  f.laps = 2;
  f.t_start = 1;
  const Figure8Reference r(f);
  const double a = 6;
  const double t_full = f.t_start + r.ramp();  // full rate from here for at least one period
  ASSERT_GE(r.EndTime() - r.ramp() - t_full, r.period());
  double length = 0, peak = 0;
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double t = t_full + r.period() * i / n;
    const ReferenceSample s = r.At(t);
    const Eigen::Vector3d d = s.p_N - f.center_N;
    const double x = std::cos(f.heading) * d.x() + std::sin(f.heading) * d.y();
    const double y = -std::sin(f.heading) * d.x() + std::cos(f.heading) * d.y();
    EXPECT_NEAR(x * x * x * x, a * a * (x * x - y * y), 1e-9 * a * a * a * a);
    EXPECT_NEAR(d.z(), 0, 1e-12);
    if (i < n) length += s.v_N.norm() * r.period() / n;  // periodic: the rectangle rule is spectral
    peak = std::max(peak, s.v_N.norm());
  }
  EXPECT_NEAR(length / r.period(), 3.0, 1e-9);  // the mean speed over a lap is the configured one
  EXPECT_NEAR(r.mean_speed(), 3.0, 1e-12);
  // Peak at the crossing: ω √(a² + width²); the dense sampling finds it to ~(2π/n)² relative.
  EXPECT_NEAR(peak, r.omega() * std::hypot(a, 6.0), 1e-6);
  EXPECT_NEAR(peak, r.peak_speed(), 1e-6);
  // Starts and ends hovering at the centre.
  EXPECT_LT((r.At(f.t_start).p_N - f.center_N).norm(), 1e-12);
  ExpectAtRest(r.At(f.t_start), 1e-12);
  EXPECT_LT((r.At(r.EndTime()).p_N - f.center_N).norm(), 1e-9);
  ExpectAtRest(r.At(r.EndTime()), 1e-12);
  ExpectAtRest(r.At(r.EndTime() + 5), 0);
  EXPECT_EQ(r.At(7).psi, 0);  // Figure8Params::psi, constant
  ExpectConsistent(r, f.t_start, r.EndTime(),  // the snap jumps where the ramps start and end
                   {f.t_start, t_full, r.EndTime() - r.ramp(), r.EndTime()});
}

TEST(Reference, Figure8PeakSpeedOption) {
  Figure8Params f;
  f.length = 10;
  f.width = 4;
  f.speed = 3;
  f.peak_speed = true;
  f.laps = 3;
  f.ramp = 2;
  const Figure8Reference r(f);
  const double t_full = r.ramp();
  const double peak =
      MaxOver(t_full, t_full + r.period(), 40000, [&](double t) { return r.At(t).v_N.norm(); });
  EXPECT_NEAR(peak, 3.0, 1e-6);
  EXPECT_LT(r.mean_speed(), 3.0);
  // The ramps never exceed the full-rate peak speed.
  EXPECT_LE(MaxOver(0, t_full, 4000, [&](double t) { return r.At(t).v_N.norm(); }), 3.0 + 1e-9);
  f.ramp = 3 * r.period() + 0.1;
  try {
    Figure8Reference{f};
    FAIL() << "expected a ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "ramp");
  }
}

// ---- speed profile --------------------------------------------------------------------------------------

TEST(Reference, SpeedProfileReachesCruiseWithinTheAccelerationLimit) {
  SpeedProfileParams p;
  p.start_N = {0, 0, -10};
  p.heading = 60 * kDeg;
  p.speed = 8;
  p.accel = 2.5;
  p.cruise_time = 4;
  p.t_start = 1;
  const SpeedProfileReference r(p);
  const double T = r.ramp_time();
  EXPECT_NEAR(T, 1.875 * 8 / 2.5, 1e-12);
  const Eigen::Vector3d u(std::cos(p.heading), std::sin(p.heading), 0);
  for (double t : {p.t_start + T, p.t_start + T + 2, p.t_start + T + 4}) {
    EXPECT_LT((r.At(t).v_N - 8 * u).norm(), 1e-12) << t;  // the whole cruise at the cruise speed
    EXPECT_LT(r.At(t).a_N.norm(), 1e-12);
  }
  const double a_max = MaxOver(p.t_start - 1, r.EndTime() + 1, 20000, [&](double t) { return r.At(t).a_N.norm(); });
  EXPECT_LE(a_max, 2.5 * (1 + 1e-12));
  EXPECT_NEAR(r.At(p.t_start + T / 2).a_N.norm(), 2.5, 1e-12);  // the limit is used at mid-ramp
  // Distance: each speed change covers V T/2, the cruise V × cruise time.
  const double distance = (r.At(r.EndTime()).p_N - p.start_N).norm();
  EXPECT_NEAR(distance, 8 * T + 8 * 4, 1e-9);
  ExpectAtRest(r.At(p.t_start));
  ExpectAtRest(r.At(r.EndTime()), 1e-12);
  EXPECT_EQ(r.At(3).psi, 0);
  // The snap jumps where the ramps start and end.
  ExpectConsistent(r, p.t_start, r.EndTime(), {p.t_start, p.t_start + T, r.EndTime() - T, r.EndTime()});
}

// ---- yaw profiles ---------------------------------------------------------------------------------------

TEST(Reference, YawRampTurnsAtTheRateLimit) {
  // A 180° turn in hover at 45°/s takes 4 s.
  auto hover = std::make_shared<SetpointReference>(Eigen::Vector3d(0, 0, -3), 0.0);
  const YawReference r(hover, YawProfile::Ramp(2, kPi, 45 * kDeg));
  EXPECT_NEAR(r.EndTime(), 6, 1e-12);
  EXPECT_EQ(r.At(1).psi, 0);  // from the position reference's heading at t_start
  EXPECT_NEAR(r.At(4).psi, kPi / 2, 1e-12);
  EXPECT_NEAR(r.At(4).psi_rate, 45 * kDeg, 1e-12);
  EXPECT_NEAR(r.At(6).psi, kPi, 1e-12);
  EXPECT_NEAR(r.At(60).psi, kPi, 0);
  EXPECT_EQ(r.At(60).psi_rate, 0);
  const double rate = MaxOver(0, 8, 8000, [&](double t) { return std::abs(r.At(t).psi_rate); });
  EXPECT_NEAR(rate, 45 * kDeg, 1e-12);
  EXPECT_EQ(r.At(3).p_N, Eigen::Vector3d(0, 0, -3));  // the position is the position reference's
  ExpectConsistent(r, 2, 6, {2, 6});
}

TEST(Reference, YawRampWithAccelerationLimitHasContinuousRate) {
  auto hover = std::make_shared<SetpointReference>(Eigen::Vector3d(0, 0, -3), 0.0);
  // Trapezoid: 1 rad/s reached in 0.5 s (accel 2 rad/s²), −3 rad in 3 + 0.5 s.
  const YawReference trapezoid(hover, YawProfile::Ramp(0, -1, 1.0, 2.0, 2.0));
  EXPECT_NEAR(trapezoid.EndTime(), 3.5, 1e-12);
  EXPECT_NEAR(trapezoid.At(0.25).psi_rate, -0.5, 1e-12);
  EXPECT_NEAR(trapezoid.At(2).psi_rate, -1.0, 1e-12);
  EXPECT_NEAR(trapezoid.At(3.5).psi, -1, 1e-12);
  const double jump = MaxOver(0, 3.5, 35000, [&](double t) {
    return std::abs(trapezoid.At(t + 1e-4).psi_rate - trapezoid.At(t).psi_rate);
  });
  EXPECT_LE(jump, 2.0 * 1e-4 * (1 + 1e-9));  // |Δψ̇| ≤ accel × Δt: no jump
  ExpectConsistent(trapezoid, 0, 3.5, {0, 0.5, 3, 3.5});  // ψ̈ jumps there
  // Triangle: 0.2 rad at 2 rad/s² never reaches 1 rad/s: the rate peaks at √(0.2 × 2) mid-turn.
  const YawReference triangle(hover, YawProfile::Ramp(0, 0.2, 1.0, 2.0));
  EXPECT_NEAR(triangle.EndTime(), 2 * std::sqrt(0.2 / 2), 1e-12);
  EXPECT_NEAR(triangle.At(std::sqrt(0.1)).psi_rate, std::sqrt(0.2 * 2), 1e-12);
  EXPECT_NEAR(triangle.At(10).psi, 0.2, 1e-12);
  ExpectConsistent(triangle, 0, triangle.EndTime(), {0, std::sqrt(0.1), triangle.EndTime()});
}

TEST(Reference, YawStepAndConstant) {
  auto hover = std::make_shared<SetpointReference>(Eigen::Vector3d(0, 0, -3), 0.3);
  const YawReference step(hover, YawProfile::Step(5, 2));
  EXPECT_EQ(step.At(4.999).psi, 0.3);
  EXPECT_DOUBLE_EQ(step.At(5).psi, 2);
  EXPECT_EQ(step.At(5).psi_rate, 0);
  const YawReference constant(hover, YawProfile::Constant(-1));
  EXPECT_EQ(constant.At(10).psi, -1);
  EXPECT_THROW(YawReference(hover, YawProfile::Ramp(0, 1, -1)), ParameterError);
}

TEST(Reference, FaceVelocityOnAFigure8IsTheUnwrappedVelocityHeading) {
  Figure8Params f;
  f.length = 10;
  f.width = 5;
  f.speed = 3;
  f.laps = 2;
  auto fig = std::make_shared<Figure8Reference>(f);
  const YawReference r(fig, YawProfile::FaceVelocity(0.5));
  double previous = r.At(0).psi, lowest = previous, highest = previous;
  for (int i = 1; i <= 40000; ++i) {
    const double t = fig->EndTime() * i / 40000;
    const ReferenceSample s = r.At(t);
    EXPECT_LT(std::abs(s.psi - previous), 0.01) << "continuous at t = " << t;
    previous = s.psi;
    lowest = std::min(lowest, s.psi);
    highest = std::max(highest, s.psi);
    if (std::hypot(s.v_N.x(), s.v_N.y()) >= 0.5) {
      const double raw = std::atan2(s.v_N.y(), s.v_N.x());
      EXPECT_NEAR(std::remainder(s.psi - raw, 2 * kPi), 0, 1e-12) << t;
    }
  }
  EXPECT_GT(highest - lowest, kPi);  // the heading passes ±π without wrapping
  EXPECT_EQ(r.At(-1).psi_rate, 0);   // starts with zero yaw rate (quadratic lead-in from rest)
  EXPECT_NEAR(r.At(0).psi_rate, 0, 1e-12);
  EXPECT_NEAR(r.At(fig->EndTime()).psi_rate, 0, 1e-9);
  ExpectConsistent(r, 0, fig->EndTime());
}

TEST(Reference, FaceVelocityTurnsDuringMinJerkStops) {
  // Along north, stop, then east: ψ = 0 while moving north, π/2 moving east, a C¹ turn in between.
  auto path = std::make_shared<WaypointReference>(
      std::vector<Setpoint>{{0, {0, 0, -2}, 0}, {4, {8, 0, -2}, 0}, {8, {8, 8, -2}, 0}}, Smoothing::kMinJerk);
  const YawReference r(path, YawProfile::FaceVelocity(0.5));
  EXPECT_NEAR(r.At(2).psi, 0, 1e-12);
  EXPECT_NEAR(r.At(6).psi, kPi / 2, 1e-12);
  EXPECT_NEAR(r.At(0).psi, 0, 1e-12);
  EXPECT_GT(r.At(4).psi, 0.1);
  EXPECT_LT(r.At(4).psi, kPi / 2 - 0.1);
  ExpectConsistent(r, 0, 8);
  // A speed profile at 30°: constant heading, even at rest.
  SpeedProfileParams p;
  p.heading = 30 * kDeg;
  const YawReference straight(std::make_shared<SpeedProfileReference>(p), YawProfile::FaceVelocity());
  for (double t : {-1.0, 0.0, 3.0, 100.0}) EXPECT_NEAR(straight.At(t).psi, 30 * kDeg, 1e-12);
  // A reference that never moves keeps its own heading.
  const YawReference still(std::make_shared<StepsReference>(std::vector<Setpoint>{{0, {0, 0, 0}, 0.7}, {2, {1, 0, 0}, 0.9}}),
                           YawProfile::FaceVelocity());
  EXPECT_EQ(still.At(1).psi, 0.7);
  EXPECT_EQ(still.At(3).psi, 0.9);
  // An endless reference cannot be faced.
  class Endless final : public Reference {
    ReferenceSample At(double) const override { return {}; }
  };
  EXPECT_THROW(YawReference(std::make_shared<Endless>(), YawProfile::FaceVelocity()), ParameterError);
}

}  // namespace
}  // namespace tiltrotor
