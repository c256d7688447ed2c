// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What several reference types share (private to src/control/references): the quintic smoothstep
/// and the ramp-hold-ramp progress built on it (figure8, speed_profile), the checks of a point list's
/// times (steps, waypoints) and of positive parameters (all but steps), the rotation of a
/// horizontal vector into NED (figure8, speed_profile), and the 2π branch of a heading nearest
/// another (yaw, mission).
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "tiltrotor/control/reference.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor::references {

/// The quintic smoothstep S(σ) = 10σ³ − 15σ⁴ + 6σ⁵ (S(0) = 0, S(1) = 1, S' = S'' = 0 at both ends),
/// its integral and its first two derivatives.
inline double Smooth(double s) { return s * s * s * (10 + s * (-15 + 6 * s)); }
inline double SmoothIntegral(double s) { return s * s * s * s * (2.5 + s * (-3 + s)); }
inline double SmoothD1(double s) { return 30 * s * s * (1 + s * (-2 + s)); }
inline double SmoothD2(double s) { return 60 * s * (1 + s * (-3 + 2 * s)); }

/// [g, ġ, g̈, g⃛] of a unit-speed progress g(τ): ġ rises from 0 to 1 as S(τ/ramp), holds 1 for `hold`,
/// falls back to 0 as 1 − S; g(τ ≤ 0) = 0 and g(τ ≥ 2 ramp + hold) = ramp + hold.
inline std::array<double, 4> RampHoldRamp(double tau, double ramp, double hold) {
  if (tau <= 0) return {0, 0, 0, 0};
  if (tau >= 2 * ramp + hold) return {ramp + hold, 0, 0, 0};
  if (tau < ramp) {
    const double s = tau / ramp;
    return {ramp * SmoothIntegral(s), Smooth(s), SmoothD1(s) / ramp, SmoothD2(s) / (ramp * ramp)};
  }
  if (tau <= ramp + hold) return {ramp / 2 + (tau - ramp), 1, 0, 0};
  const double s = (tau - ramp - hold) / ramp;
  return {ramp / 2 + hold + ramp * (s - SmoothIntegral(s)), 1 - Smooth(s), -SmoothD1(s) / ramp,
          -SmoothD2(s) / (ramp * ramp)};
}

inline void CheckTimes(const std::vector<Setpoint>& points, const char* list) {
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!std::isfinite(points[k].t) || !points[k].p_N.allFinite() || !std::isfinite(points[k].psi))
      throw ParameterError(fmt::format("{}[{}]", list, k), "time, position and heading must be finite");
    if (k > 0 && !(points[k].t > points[k - 1].t))
      throw ParameterError(fmt::format("{}[{}].t", list, k),
                           fmt::format("times must be strictly increasing: expected a time > {:g} s (the "
                                       "previous one)",
                                       points[k - 1].t));
  }
}

inline void CheckPositive(double value, const char* field, const char* what) {
  if (!(value > 0) || std::isnan(value))
    throw ParameterError(field, fmt::format("expected {} > 0, got {:g}", what, value));
}

/// Rotate a horizontal vector (x along the heading, y to its right) into N.
inline Eigen::Vector3d Rotate(double heading, double x, double y, double z = 0) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * x - s * y, s * x + c * y, z};
}

/// The 2π branch of `angle` nearest to `near`.
inline double NearestBranch(double angle, double near) {
  return angle + 2 * std::numbers::pi * std::round((near - angle) / (2 * std::numbers::pi));
}

}  // namespace tiltrotor::references
