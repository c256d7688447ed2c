// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/references/figure8.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

using namespace references;

Figure8Reference::Figure8Reference(const Figure8Params& params) : p_(params) {
  if (!p_.center_N.allFinite()) throw ParameterError("center", "expected a finite centre");
  CheckPositive(p_.length, "length", "a length [m]");
  CheckPositive(p_.width, "width", "a width [m]");
  CheckPositive(p_.speed, "speed", "a speed [m/s]");
  if (p_.laps < 1) throw ParameterError("laps", fmt::format("expected at least one lap, got {}", p_.laps));
  if (!(p_.ramp >= 0)) throw ParameterError("ramp", fmt::format("expected a ramp time >= 0 s, got {:g}", p_.ramp));
  for (double x : {p_.length, p_.width, p_.speed, p_.ramp, p_.heading, p_.t_start, p_.psi})
    if (!std::isfinite(x)) throw ParameterError("figure8", "every parameter must be finite");
  // Lap length: the trapezoid rule on a periodic analytic integrand converges geometrically.
  const double a = p_.length / 2, b = p_.width / 2;
  constexpr int kNodes = 4096;
  for (int i = 0; i < kNodes; ++i) {
    const double th = 2 * kPi * i / kNodes;
    lap_length_ += std::hypot(a * std::cos(th), 2 * b * std::cos(2 * th)) * (2 * kPi / kNodes);
  }
  omega_ = p_.peak_speed ? p_.speed / std::hypot(a, 2 * b) : 2 * kPi * p_.speed / lap_length_;
  ramp_ = p_.ramp > 0 ? p_.ramp : period() / 2;
  hold_ = 2 * kPi * p_.laps / omega_ - ramp_;  // θ_end = ω (ramp + hold) = 2π laps
  if (hold_ < 0)
    throw ParameterError("ramp", fmt::format("expected a ramp time <= {:g} s (laps x the lap period: the "
                                             "ramps alone would exceed the laps)",
                                             p_.laps * period()));
}

double Figure8Reference::peak_speed() const { return omega_ * std::hypot(p_.length / 2, p_.width); }

ReferenceSample Figure8Reference::At(double t) const {
  const auto [g, g1, g2, g3] = RampHoldRamp(t - p_.t_start, ramp_, hold_);
  const double th = omega_ * g, th1 = omega_ * g1, th2 = omega_ * g2, th3 = omega_ * g3;
  const double a = p_.length / 2, b = p_.width / 2;
  const double s1 = std::sin(th), c1 = std::cos(th), s2 = std::sin(2 * th), c2 = std::cos(2 * th);
  // Local curve and its θ-derivatives: (a sin θ, b sin 2θ).
  const Eigen::Vector2d d0(a * s1, b * s2), d1(a * c1, 2 * b * c2), d2(-a * s1, -4 * b * s2),
      d3(-a * c1, -8 * b * c2);
  const Eigen::Vector2d v = d1 * th1, acc = d2 * th1 * th1 + d1 * th2,
                        j = d3 * th1 * th1 * th1 + 3 * d2 * th1 * th2 + d1 * th3;
  ReferenceSample r;
  r.p_N = p_.center_N + Rotate(p_.heading, d0.x(), d0.y());
  r.v_N = Rotate(p_.heading, v.x(), v.y());
  r.a_N = Rotate(p_.heading, acc.x(), acc.y());
  r.j_N = Rotate(p_.heading, j.x(), j.y());
  r.psi = p_.psi;
  return r;
}

}  // namespace tiltrotor
