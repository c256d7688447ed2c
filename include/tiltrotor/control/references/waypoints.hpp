// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The waypoints reference (`reference: {type: waypoints}`, docs/references.md): min-jerk or
/// min-snap polynomials through timed points.
#include <vector>

#include "tiltrotor/control/reference.hpp"

namespace tiltrotor {

/// How a waypoint reference joins its points.
enum class Smoothing {
  kMinJerk,  ///< quintic rest-to-rest per segment: stops at every waypoint
  kMinSnap,  ///< degree-7 polynomials through all points minimizing ∫‖snap‖² (continuous to snap)
};

/// Smooth polynomial segments through waypoints (position and heading, ψ as a fourth coordinate).
/// The trajectory starts and ends at rest: v = a = 0 (and j = 0 for kMinSnap; a min-jerk quintic
/// starts and ends with a jerk of ±60 Δ/T³, so j jumps at its waypoints).
///
/// - kMinJerk: on [t_k, t_k+1], p = p_k + (p_k+1 − p_k)(10σ³ − 15σ⁴ + 6σ⁵), σ = (t − t_k)/T_k: the
///   minimum-jerk rest-to-rest motion; peak speed 1.875 d_k/T_k at the middle.
/// - kMinSnap: one degree-7 polynomial per segment; minimizes Σ ∫ ‖d⁴p/dt⁴‖² dt subject to passing
///   through the points at their times, rest at both ends and continuous v, a, j at interior points.
///   The equality-constrained QP is solved through its KKT linear system (Eigen LU); the optimum is
///   continuous up to the 6th derivative at interior points.
class WaypointReference final : public Reference {
 public:
  /// At least two points with strictly increasing times (ParameterError `points[k].t`).
  WaypointReference(std::vector<Setpoint> points, Smoothing smoothing);
  /// Times from a mean speed: t_0 = t_start, t_k+1 = t_k + ‖p_k+1 − p_k‖/speed (the points' own `t` is
  /// ignored). speed > 0; consecutive points must differ in position (ParameterError otherwise).
  static std::vector<Setpoint> TimedAtSpeed(std::vector<Setpoint> points, double speed, double t_start = 0);

  ReferenceSample At(double t) const override;
  double StartTime() const override { return times_.front(); }
  double EndTime() const override { return times_.back(); }
  /// The order-th time derivative (0 ≤ order ≤ 7) of [p_N; ψ] at t, from the segment that contains t
  /// (segment k covers [t_k, t_k+1)); zero outside [StartTime(), EndTime()] for order ≥ 1.
  Eigen::Vector4d Derivative(double t, int order) const;
  const std::vector<double>& times() const { return times_; }

 private:
  std::vector<double> times_;
  /// Per segment: coefficients of [x y z ψ] in σ = (t − t_k)/T_k, rows σ⁰..σ⁷.
  std::vector<Eigen::Matrix<double, 8, 4>> coefficients_;
};

}  // namespace tiltrotor
