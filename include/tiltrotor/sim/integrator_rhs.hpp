// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The simulator's integrator state and right-hand side (used by Simulate() and by the benchmarks).
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/wind.hpp"

namespace tiltrotor {

/// Integrator state: the 13-state rigid body [p_NB_N, v_NB_B, q_NB, w_NB_B] followed by the 5 actual
/// actuator positions [ω_l ω_r ω_b δ_l δ_r].
using IntegratorState = Eigen::Matrix<double, 18, 1>;

/// ẋ of the integrator state with the (saturated) command held (ZOH).
struct IntegratorRhs {
  const Model<double>& model;
  const WindField& wind;
  bool ideal;            ///< ideal actuators: actual = command, u̇ = 0
  Vector5<double> cmd;   ///< saturated, held command

  /// u̇ of the actuators (zero with ideal actuators).
  Vector5<double> ActuatorRate(const IntegratorState& s) const {
    return ideal ? Vector5<double>::Zero() : model.actuators().Rates<double>(s.tail<5>(), cmd);
  }
  void operator()(const IntegratorState& s, IntegratorState& ds, double t) const {
    const Vector5<double> ud = ActuatorRate(s);
    ds.head<13>() = model.QuaternionDerivative(s.head<13>(), s.tail<5>(), ud, wind.At(t));
    ds.tail<5>() = ud;
  }
};

}  // namespace tiltrotor
