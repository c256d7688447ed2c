// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reference trajectories fed to the controllers: position, velocity, acceleration and jerk in the
/// inertial NED frame, and the heading with its rate. Immutable after construction.
#include <memory>

#include "tiltrotor/math/types.hpp"

namespace tiltrotor {

/// One sample of a reference trajectory (SI, NED).
struct ReferenceSample {
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();  ///< position [m]
  Eigen::Vector3d v_N = Eigen::Vector3d::Zero();  ///< velocity [m/s]
  Eigen::Vector3d a_N = Eigen::Vector3d::Zero();  ///< acceleration [m/s²]
  Eigen::Vector3d j_N = Eigen::Vector3d::Zero();  ///< jerk [m/s³]
  double psi = 0;       ///< heading ψ [rad]
  double psi_rate = 0;  ///< ψ̇ [rad/s]
};

/// A reference trajectory r(t).
class Reference {
 public:
  virtual ~Reference() = default;
  /// The reference at time t [s] (t may lie before the start or after the end: held there).
  virtual ReferenceSample At(double t) const = 0;
};

/// A constant setpoint (position and heading, at rest).
class SetpointReference final : public Reference {
 public:
  SetpointReference(const Eigen::Vector3d& p_N, double psi) {
    s_.p_N = p_N;
    s_.psi = psi;
  }
  ReferenceSample At(double /*t*/) const override { return s_; }

 private:
  ReferenceSample s_;
};

}  // namespace tiltrotor
