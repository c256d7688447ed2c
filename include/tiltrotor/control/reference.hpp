// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reference trajectories fed to the controllers: position, velocity, acceleration and jerk in the
/// inertial NED frame, and the heading with its rate. Immutable after construction.
///
/// Every reference is consistent: v = dp/dt, a = dv/dt, j = da/dt and psi_rate = dψ/dt wherever it is
/// differentiable (the steps reference and the yaw step jump on purpose). Outside [StartTime(),
/// EndTime()] it holds the values of the nearer end. The heading ψ is continuous and is not wrapped to
/// (−π, π]: a figure-8 flown facing the velocity, or a ramp from 170° to 190°, passes ±π smoothly,
/// so controllers must wrap their heading errors. docs/references.md describes every type and its YAML.
///
/// This header holds what every type shares (Reference, ReferenceSample, FlightPhase, Setpoint); each
/// type has its own header in tiltrotor/control/references/ (setpoint, steps, waypoints, figure8,
/// speed_profile, yaw, mission), to be included where that type is used.
#include <limits>

#include "tiltrotor/math/types.hpp"

namespace tiltrotor {

/// What a reference asks the vehicle to fly, for controllers that switch modes (px4-style) and the
/// closed loop's land detector, as a mission item tells an autopilot: a mission's legs set it
/// (take-off, hover: kHover; transition: kForwardTransition; cruise: kForward; back-transition:
/// kBackTransition; landing: kLand); every other reference is flown as a multicopter (kHover).
enum class FlightPhase { kHover, kForwardTransition, kForward, kBackTransition, kLand };
/// Flown as a multicopter: hover and landing.
inline bool IsMulticopterPhase(FlightPhase phase) { return phase == FlightPhase::kHover || phase == FlightPhase::kLand; }

/// One sample of a reference trajectory (SI, NED).
struct ReferenceSample {
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();  ///< position [m]
  Eigen::Vector3d v_N = Eigen::Vector3d::Zero();  ///< velocity [m/s]
  Eigen::Vector3d a_N = Eigen::Vector3d::Zero();  ///< acceleration [m/s²]
  Eigen::Vector3d j_N = Eigen::Vector3d::Zero();  ///< jerk [m/s³]
  double psi = 0;       ///< heading ψ [rad], continuous (not wrapped)
  double psi_rate = 0;  ///< ψ̇ [rad/s]
  FlightPhase phase = FlightPhase::kHover;
  /// The heading is the controller's to choose where the reference is at rest (a weathervane into the
  /// wind, as PX4's and ArduPilot's VTOL hover do): a mission's take-off, hover, back-transition and
  /// land legs after its last transition (docs/references.md). False elsewhere: psi is to be flown.
  bool heading_free = false;
  /// The reference's clock waits (rate 0) while the vehicle is farther than this from p_N
  /// horizontally, and goes on once it is within half of it (ClosedLoop): a mission's land leg
  /// descends over the point, as ArduPilot's VTOL landing does [m] (0: it never waits).
  double wait_within = 0;
};

/// A reference trajectory r(t).
class Reference {
 public:
  virtual ~Reference() = default;
  /// The reference at time t [s] (t may lie before the start or after the end: held there).
  virtual ReferenceSample At(double t) const = 0;
  /// The time [s] before which At(t) = At(StartTime()).
  virtual double StartTime() const { return 0; }
  /// The time [s] after which At(t) = At(EndTime()); +∞ if not known to end.
  virtual double EndTime() const { return std::numeric_limits<double>::infinity(); }
};

/// A position and heading that a steps or waypoint reference reaches at time t.
struct Setpoint {
  double t = 0;                                   ///< time [s] (steps, timed waypoints)
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();  ///< position [m]
  double psi = 0;                                 ///< heading [rad], taken as given (not wrapped)
};

}  // namespace tiltrotor
