// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Actuator dynamics: commanded vs actual rotor speeds and tilt angles (MODEL_SPEC §2 option (a)).
/// Motors: first-order lag on ω with separate spin-up / spin-down time constants and a speed range.
/// Tilt servos: first-order lag, rate limit and angle range.
#include <algorithm>

#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

/// The command clamped to the actuators' ranges: ω ∈ [ω_min, ω_max], δ ∈ [δ_min, δ_max].
Vector5<double> SaturateCommand(const VehicleParams& v, const Vector5<double>& cmd);

/// u̇ of the actual actuator positions `u` driven by an already saturated command `cmd`:
/// ω̇_i = (ω_cmd,i − ω_i)/τ (τ_up if ω_cmd,i > ω_i, else τ_down) and
/// δ̇_j = clamp((δ_cmd,j − δ_j)/τ_s, ±δ̇_max).
template <typename T>
Vector5<T> ActuatorRates(const VehicleParams& v, const Vector5<T>& u, const Vector5<double>& cmd) {
  Vector5<T> ud;
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = v.rotors[i];
    const T e = cmd[i] - u[i];
    ud[i] = e / (ValueOf(e) > 0 ? r.tau_up : r.tau_down);
  }
  for (int j = 3; j < 5; ++j) {
    const T rate = (cmd[j] - u[j]) / v.tilt.tau;
    const double rv = ValueOf(rate);
    ud[j] = rv > v.tilt.rate_max ? T(v.tilt.rate_max) : rv < -v.tilt.rate_max ? T(-v.tilt.rate_max) : rate;
  }
  return ud;
}

}  // namespace tiltrotor
