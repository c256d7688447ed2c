// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/propeller.hpp"

#include <fmt/format.h>

#include <cmath>

#include <algorithm>
#include <numbers>

#include "tiltrotor/model/params.hpp"
#include "tiltrotor/model/rotor.hpp"

namespace tiltrotor {

void PropellerParams::Validate(const std::string& prefix) const {
  if (!std::isfinite(diameter))
    throw ParameterError(prefix + "diameter", fmt::format("value {} is not a finite number", diameter));
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(C_T[i]))
      throw ParameterError(fmt::format("{}C_T[{}]", prefix, i), fmt::format("value {} is not a finite number", C_T[i]));
    if (!std::isfinite(C_Q[i]))
      throw ParameterError(fmt::format("{}C_Q[{}]", prefix, i), fmt::format("value {} is not a finite number", C_Q[i]));
  }
  if (!(diameter > 0)) throw ParameterError(prefix + "diameter", fmt::format("value {} m must be > 0", diameter));
  if (!(C_T[0] > 0))
    throw ParameterError(prefix + "C_T[0]",
                         fmt::format("value {} must be > 0 (the static thrust coefficient C_T0)", C_T[0]));
  if (!(C_Q[0] > 0))
    throw ParameterError(prefix + "C_Q[0]",
                         fmt::format("value {} must be > 0 (the static torque coefficient C_Q0)", C_Q[0]));
}

double RotorModel::SpeedForThrust(double thrust, double V_ax, double rho) const {
  if (!propeller_) return std::sqrt(thrust / k_T_);
  const PropellerParams& p = *propeller_;
  const double D = p.diameter, V_plus = std::max(V_ax, 0.0);
  const double a = rho * p.C_T[0] * D * D * D * D, b = rho * p.C_T[1] * D * D * D * V_ax;
  const double c = rho * p.C_T[2] * D * D * V_plus * V_plus - thrust;
  if (c >= 0) return 0.0;  // the inflow terms alone give at least T
  return 2 * std::numbers::pi * (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
}

}  // namespace tiltrotor
