// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The setpoint reference (`reference: {type: setpoint}`, docs/references.md): hold one position and
/// heading.
#include "tiltrotor/control/reference.hpp"

namespace tiltrotor {

/// A constant setpoint (position and heading, at rest).
class SetpointReference final : public Reference {
 public:
  SetpointReference(const Eigen::Vector3d& p_N, double psi) {
    s_.p_N = p_N;
    s_.psi = psi;
  }
  ReferenceSample At(double /*t*/) const override { return s_; }
  double EndTime() const override { return 0; }

 private:
  ReferenceSample s_;
};

}  // namespace tiltrotor
