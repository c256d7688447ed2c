// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The speed-profile reference (`reference: {type: speed-profile}`, docs/references.md): accelerate
/// along a heading, cruise, stop.
#include "tiltrotor/control/reference.hpp"

namespace tiltrotor {

/// Parameters of a speed profile.
struct SpeedProfileParams {
  Eigen::Vector3d start_N = Eigen::Vector3d::Zero();  ///< start position [m]
  double heading = 0;      ///< direction of travel from north [rad] (horizontal)
  double speed = 8;        ///< cruise speed [m/s] (> 0)
  double accel = 2;        ///< acceleration limit [m/s²] (> 0): the peak |a|
  double cruise_time = 5;  ///< time at cruise speed [s] (≥ 0)
  double t_start = 0;      ///< start time [s]
  double psi = 0;          ///< the vehicle's heading [rad]
};

/// Accelerate from hover along a horizontal heading to a cruise speed, hold it, decelerate back to
/// hover. Each speed change follows v = V(10σ³ − 15σ⁴ + 6σ⁵) over T = 1.875 V/accel, so the
/// acceleration is smooth (continuous, as is the jerk) and peaks at exactly `accel` at mid-change.
class SpeedProfileReference final : public Reference {
 public:
  explicit SpeedProfileReference(const SpeedProfileParams& params);  ///< ParameterError on bad values
  ReferenceSample At(double t) const override;
  double StartTime() const override { return p_.t_start; }
  double EndTime() const override { return p_.t_start + 2 * ramp_ + p_.cruise_time; }
  double ramp_time() const { return ramp_; }  ///< duration of each speed change [s]

 private:
  SpeedProfileParams p_;
  double ramp_ = 0;
};

}  // namespace tiltrotor
