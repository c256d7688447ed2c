// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The simulator's integrator state and right-hand side (used by Simulate() and by the benchmarks).
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/wind.hpp"

namespace tiltrotor {

/// Integrator state: the 13-state rigid body [p_NB_N, v_NB_B, q_NB, w_NB_B] followed by the actual
/// actuator positions, one per channel of the vehicle's layout (m of the kMaxInputs slots; the others
/// stay 0). Fixed size, so that the integrators' stage algebra is fixed-size vector code (a runtime
/// size costs a copy call per stage vector: +8 % per RK4 step, docs/PERFORMANCE.md).
using IntegratorState = Eigen::Matrix<double, 13 + kMaxInputs, 1>;

/// ẋ of the integrator state with the (saturated) command held (ZOH).
struct IntegratorRhs {
  const Model<double>& model;
  const WindField& wind;
  bool ideal;            ///< ideal actuators: actual = command, u̇ = 0
  InputVector<double> cmd;   ///< saturated, held command

  /// The actual actuator positions of an integrator state.
  InputVector<double> Actuators(const IntegratorState& s) const { return s.segment(13, model.num_inputs()); }
  /// u̇ of the actuators (zero with ideal actuators).
  InputVector<double> ActuatorRate(const IntegratorState& s) const {
    return ideal ? InputVector<double>::Zero(cmd.size()) : model.actuators().Rates<double>(Actuators(s), cmd);
  }
  void operator()(const IntegratorState& s, IntegratorState& ds, double t) const {
    // The actuator rates are computed into ds, and the model reads u and u̇ in place (views of s and
    // ds): no runtime-size copies, which are memmove calls (docs/PERFORMANCE.md).
    const int m = model.num_inputs();
    const auto u = s.segment(13, m);
    auto ud = ds.segment(13, m);
    ds.tail<kMaxInputs>().setZero();
    if (!ideal) model.actuators().Rates<double>(u, cmd, ud);
    ds.head<13>() = model.QuaternionDerivative(s.head<13>(), u, ud, wind.At(t));
  }
};

}  // namespace tiltrotor
