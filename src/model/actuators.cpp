// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/actuators.hpp"

namespace tiltrotor {

Vector5<double> SaturateCommand(const VehicleParams& v, const Vector5<double>& cmd) {
  Vector5<double> s;
  for (int i = 0; i < 3; ++i) s[i] = std::clamp(cmd[i], v.rotors[i].omega_min, v.rotors[i].omega_max);
  for (int j = 3; j < 5; ++j) s[j] = std::clamp(cmd[j], v.tilt.delta_min, v.tilt.delta_max);
  return s;
}

ActuatorDynamics::ActuatorDynamics(const VehicleParams& v)
    : inv_tau_tilt_(1.0 / v.tilt.tau), rate_max_(v.tilt.rate_max) {
  for (int i = 0; i < 3; ++i) {
    inv_tau_up_[i] = 1.0 / v.rotors[i].tau_up;
    inv_tau_down_[i] = 1.0 / v.rotors[i].tau_down;
  }
}

}  // namespace tiltrotor
