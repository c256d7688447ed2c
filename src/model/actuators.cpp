// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/model/actuators.hpp"

namespace tiltrotor {

ActuatorDynamics::ActuatorDynamics(const ActuatorLayout& layout) : n_(layout.size()) {
  for (int i = 0; i < n_; ++i) {
    const ActuatorChannel& c = layout[i];
    inv_tau_up_[i] = 1.0 / c.tau_up;
    inv_tau_down_[i] = 1.0 / c.tau_down;
    rate_max_[i] = c.rate_max;
  }
}

}  // namespace tiltrotor
