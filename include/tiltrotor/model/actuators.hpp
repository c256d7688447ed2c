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

  /// u̇ of the actual actuator positions `u` driven by an already saturated command `cmd`:
  /// motors ω̇_i = (ω_cmd,i − ω_i)/τ (τ_up if ω_cmd,i > ω_i, else τ_down); servos
  /// ẏ = clamp((y_cmd − y)/τ, ±ẏ_max).
  template <typename T> InputVector<T> Rates(const InputVector<T>& u, const InputVector<double>& cmd) const {
    InputVector<T> ud(n_);
    for (int i = 0; i < n_; ++i) {
      const T e = cmd[i] - u[i];
      if (!rate_limited_[i]) {
        ud[i] = e * (ValueOf(e) > 0 ? inv_tau_up_[i] : inv_tau_down_[i]);
        continue;
      }
      const T rate = e * inv_tau_up_[i];
      const double rv = ValueOf(rate);
      ud[i] = rv > rate_max_[i] ? T(rate_max_[i]) : rv < -rate_max_[i] ? T(-rate_max_[i]) : rate;
    }
    return ud;
  }
  int size() const { return n_; }

 private:
  int n_ = 0;
  std::array<double, kMaxInputs> inv_tau_up_{}, inv_tau_down_{}, rate_max_{};
  std::array<bool, kMaxInputs> rate_limited_{};
};

}  // namespace tiltrotor
