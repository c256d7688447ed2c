// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Actuator dynamics: commanded vs actual rotor speeds and tilt angles (MODEL_SPEC §2 option (a)).
/// Motors: first-order lag on ω with separate spin-up / spin-down time constants and a speed range.
/// Tilt servos: first-order lag, rate limit and angle range.
#include <algorithm>
#include <array>

#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

/// The command clamped to the actuators' ranges: ω ∈ [ω_min, ω_max], δ ∈ [δ_min, δ_max].
Vector5<double> SaturateCommand(const VehicleParams& v, const Vector5<double>& cmd);

/// The actuator laws of one vehicle, built once (the reciprocal time constants precomputed: u̇ is
/// evaluated in every integrator stage). Immutable, so it can be shared by threads.
class ActuatorDynamics {
 public:
  explicit ActuatorDynamics(const VehicleParams& v);

  /// u̇ of the actual actuator positions `u` driven by an already saturated command `cmd`:
  /// ω̇_i = (ω_cmd,i − ω_i)/τ (τ_up if ω_cmd,i > ω_i, else τ_down) and
  /// δ̇_j = clamp((δ_cmd,j − δ_j)/τ_s, ±δ̇_max).
  template <typename T> Vector5<T> Rates(const Vector5<T>& u, const Vector5<double>& cmd) const {
    Vector5<T> ud;
    for (int i = 0; i < 3; ++i) {
      const T e = cmd[i] - u[i];
      ud[i] = e * (ValueOf(e) > 0 ? inv_tau_up_[i] : inv_tau_down_[i]);
    }
    for (int j = 3; j < 5; ++j) {
      const T rate = (cmd[j] - u[j]) * inv_tau_tilt_;
      const double rv = ValueOf(rate);
      ud[j] = rv > rate_max_ ? T(rate_max_) : rv < -rate_max_ ? T(-rate_max_) : rate;
    }
    return ud;
  }

 private:
  std::array<double, 3> inv_tau_up_{}, inv_tau_down_{};
  double inv_tau_tilt_ = 0, rate_max_ = 0;
};

}  // namespace tiltrotor
