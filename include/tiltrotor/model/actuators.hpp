// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Actuator dynamics: commanded vs actual positions of every channel of the vehicle's actuator
/// layout (MODEL_SPEC §2 option (a), VTOL_SPEC §1). Motors: first-order lag on ω with separate
/// spin-up / spin-down time constants. Servos (tilts, control surfaces): first-order lag and a rate
/// limit. Ranges are applied to the command (ActuatorLayout::Saturate).
#include <array>

#include "tiltrotor/model/actuator_layout.hpp"

namespace tiltrotor {

/// The actuator laws of one vehicle, built once from its layout (the reciprocal time constants
/// precomputed: u̇ is evaluated in every integrator stage). Immutable, so it can be shared by threads.
class ActuatorDynamics {
 public:
  explicit ActuatorDynamics(const ActuatorLayout& layout);

  /// u̇ of the actual actuator positions `u` driven by an already saturated command `cmd`, one law for
  /// every channel: ẏ = clamp(e/τ, ±ẏ_max) with e = y_cmd − y and τ = τ_up if e > 0, else τ_down
  /// (motors: ẏ_max = +inf, no clamp; servos: τ_down = τ_up). Written to `ud`, so that the simulator
  /// computes the rates in its integrator state's derivative without a temporary vector.
  template <typename T>
  void Rates(const InputView<T>& u, const InputVector<double>& cmd,
             Eigen::Ref<Eigen::Matrix<T, Eigen::Dynamic, 1>> ud) const {
    for (int i = 0; i < n_; ++i) {
      const T e = cmd[i] - u[i];
      const T rate = e * (ValueOf(e) > 0 ? inv_tau_up_[i] : inv_tau_down_[i]);
      const double rv = ValueOf(rate);
      ud[i] = rv > rate_max_[i] ? T(rate_max_[i]) : rv < -rate_max_[i] ? T(-rate_max_[i]) : rate;
    }
  }
  /// The same rates as a new vector.
  template <typename T> InputVector<T> Rates(const InputView<T>& u, const InputVector<double>& cmd) const {
    InputVector<T> ud(n_);
    Rates<T>(u, cmd, ud);
    return ud;
  }
  int size() const { return n_; }

 private:
  int n_ = 0;
  std::array<double, kMaxInputs> inv_tau_up_{}, inv_tau_down_{}, rate_max_{};
};

}  // namespace tiltrotor
