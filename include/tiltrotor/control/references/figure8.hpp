// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The figure-8 reference (`reference: {type: figure8}`, docs/references.md).
#include "tiltrotor/control/reference.hpp"

namespace tiltrotor {

/// Parameters of a figure-8.
struct Figure8Params {
  Eigen::Vector3d center_N = Eigen::Vector3d::Zero();  ///< the crossing point [m] (and start and end)
  double length = 10;   ///< extent along the main axis [m] (> 0)
  double width = 5;     ///< extent across it [m] (> 0); length/2 gives Gerono's lemniscate
  double heading = 0;   ///< direction of the main axis from north [rad]
  double speed = 3;     ///< the speed on the laps at full rate [m/s] (> 0), mean or peak:
  bool peak_speed = false;  ///< false: `speed` is the mean speed along the path; true: the peak speed
  int laps = 1;             ///< number of laps (≥ 1), ramps included
  double ramp = 0;          ///< ramp-in and ramp-out time [s] (0: half a lap period)
  double t_start = 0;       ///< start time [s]
  double psi = 0;           ///< the vehicle's heading [rad]
};

/// A figure-8 in the horizontal plane (a Lissajous 1:2 curve; Gerono's lemniscate when width =
/// length/2): in axes rotated by `heading` about the centre,
///   x = (length/2) sin θ,  y = (width/2) sin 2θ,
/// with the phase θ(t) = ω g(t − t_start): g ramps smoothly from rest (ġ = 10σ³ − 15σ⁴ + 6σ⁵ over
/// `ramp`), holds ġ = 1 and ramps back to rest, so the figure starts and ends hovering at the centre
/// with zero velocity, acceleration and jerk, after θ = 2π·laps. At full rate the speed is ω‖dp/dθ‖:
/// its peak ω·√((length/2)² + width²) is at the crossing, its mean over a lap ω·S/(2π) (S: lap length).
class Figure8Reference final : public Reference {
 public:
  /// ParameterError on bad values (e.g. `ramp` longer than laps × the lap period).
  explicit Figure8Reference(const Figure8Params& params);
  ReferenceSample At(double t) const override;
  double StartTime() const override { return p_.t_start; }
  double EndTime() const override { return p_.t_start + 2 * ramp_ + hold_; }
  double omega() const { return omega_; }             ///< full phase rate ω [rad/s]
  double period() const { return 2 * kPi / omega_; }  ///< lap period at full rate [s]
  double lap_length() const { return lap_length_; }   ///< S [m]
  double mean_speed() const { return omega_ * lap_length_ / (2 * kPi); }
  double peak_speed() const;
  double ramp() const { return ramp_; }  ///< ramp time [s]

 private:
  static constexpr double kPi = 3.14159265358979323846;
  Figure8Params p_;
  double omega_ = 0, lap_length_ = 0, ramp_ = 0, hold_ = 0;
};

}  // namespace tiltrotor
