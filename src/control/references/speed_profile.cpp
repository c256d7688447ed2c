// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/references/speed_profile.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

using namespace references;

SpeedProfileReference::SpeedProfileReference(const SpeedProfileParams& params) : p_(params) {
  if (!p_.start_N.allFinite()) throw ParameterError("start", "expected a finite start position");
  CheckPositive(p_.speed, "speed", "a cruise speed [m/s]");
  CheckPositive(p_.accel, "accel", "an acceleration limit [m/s^2]");
  if (!(p_.cruise_time >= 0))
    throw ParameterError("cruise_time", fmt::format("expected a cruise time >= 0 s, got {:g}", p_.cruise_time));
  for (double x : {p_.speed, p_.accel, p_.cruise_time, p_.heading, p_.t_start, p_.psi})
    if (!std::isfinite(x)) throw ParameterError("speed_profile", "every parameter must be finite");
  ramp_ = 1.875 * p_.speed / p_.accel;  // max S' = 1.875 at σ = 1/2
}

ReferenceSample SpeedProfileReference::At(double t) const {
  const auto g = RampHoldRamp(t - p_.t_start, ramp_, p_.cruise_time);
  const Eigen::Vector3d u = Rotate(p_.heading, 1, 0);
  ReferenceSample r;
  r.p_N = p_.start_N + p_.speed * g[0] * u;
  r.v_N = p_.speed * g[1] * u;
  r.a_N = p_.speed * g[2] * u;
  r.j_N = p_.speed * g[3] * u;
  r.psi = p_.psi;
  return r;
}

}  // namespace tiltrotor
