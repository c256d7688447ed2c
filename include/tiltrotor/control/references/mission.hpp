// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The VTOL mission reference (`reference: {type: mission, legs: [...]}`, docs/references.md): a
/// sequence of legs — take-off, hover, transition, cruise (waypoints or a loiter circle, with
/// coordinated turns), back-transition, land — each starting where and how the one before ended.
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/control/reference.hpp"

namespace tiltrotor {

/// One leg of a mission. Angles SI (rad), speeds m/s; which fields a leg reads is stated per type.
struct MissionLeg {
  enum class Type { kTakeoff, kHover, kTransition, kCruise, kBackTransition, kLand };
  Type type = Type::kHover;
  /// kTakeoff: the altitude to climb to; kLand: the altitude to descend to (the ground, 0 by default);
  /// kCruise: an altitude to climb or descend to at the start of the leg (none: keep it) [m, up].
  std::optional<double> altitude;
  double vertical_speed = 1.5;  ///< kTakeoff, kCruise: the climb (or descent) rate limit [m/s] (> 0)
  double descent_speed = 0.5;   ///< kLand: the descent rate limit [m/s] (> 0)
  double vertical_accel = 1.0;  ///< kTakeoff, kLand, kCruise: the vertical acceleration limit [m/s²] (> 0)
  /// kLand: the descent waits while the vehicle is farther than this from the point horizontally,
  /// until it is within half of it (ReferenceSample::wait_within) [m] (≥ 0; 0: it never waits).
  double descend_within = 0.0;
  double duration = 0;          ///< kHover: how long [s] (≥ 0)
  double airspeed = 0;          ///< kTransition: the speed to reach; kCruise: the cruise speed (0: keep) [m/s]
  double heading = 0;           ///< kTransition: the direction of flight from north [rad]
  /// kBackTransition: the track heading on the final approach to the stop point (e.g. into the wind:
  /// the direction it blows from) [rad]; none: a turn toward the point, then straight to it.
  std::optional<double> approach_heading;
  double accel = 1.5;           ///< kTransition, kCruise, kBackTransition: the along-track acceleration limit [m/s²]
  double yaw_rate = std::numbers::pi / 4;   ///< kTransition: the rate of the turn in place to the heading [rad/s] (45°/s)
  double yaw_accel = std::numbers::pi / 2;  ///< kTransition: its acceleration limit [rad/s²] (90°/s²)
  double bank_max = std::numbers::pi / 6;   ///< kCruise, kBackTransition: the bank of a coordinated turn at speed [rad] (30°)
  /// kCruise: waypoints [north, east] [m] flown in order (straight lines, turns of the bank_max radius
  /// cut the corners); kBackTransition: at most one, the point to stop over.
  std::vector<Eigen::Vector2d> waypoints;
  /// kCruise: instead of waypoints, a loiter circle that starts where the vehicle is, tangent to its
  /// heading: `loiter_turns` turns (> 0) of radius `loiter_radius` (0: the bank_max radius), clockwise
  /// seen from above if `loiter_clockwise`.
  double loiter_turns = 0;
  double loiter_radius = 0;
  bool loiter_clockwise = true;
};

/// The name of a leg type as in mission files: "takeoff", "hover", "transition", "cruise",
/// "back-transition", "land".
const char* ToString(MissionLeg::Type type);

/// A numeric key of a leg type as mission files spell it (the unit in its name) and what it sets:
/// the keys a campaign's `control.reference.legs[N].KEY` varies (docs/sweep.md).
struct MissionLegNumber {
  std::string_view key;
  double to_si;                               ///< the key's unit in SI (deg → rad)
  void (*set)(MissionLeg& leg, double si);
};
/// The numeric keys of a leg type: those of its mission-file mapping less the structured ones
/// (type, waypoints_m, to_m, loiter).
std::span<const MissionLegNumber> MissionLegNumbers(MissionLeg::Type type);

/// Where a mission starts: hovering (or standing) at `p_N` with heading `psi` at time `t_start`.
struct MissionStart {
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();
  double psi = 0;
  double t_start = 0;
  double gravity = 9.80665;  ///< for the turn radius of a coordinated turn, V²/(g tan bank) [m/s²]
  /// The horizontal wind the mission is planned for [north, east] [m/s] (where the air goes). The
  /// legs' airspeeds are then speeds through the air along the track: the ground speed is the
  /// airspeed plus this wind's component along the track (zero: still air, airspeed = ground speed).
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();
};

/// The mission: position, velocity, acceleration and jerk are continuous except where a turn begins
/// or ends (the acceleration steps to V²/R: a coordinated turn rolls in at once) and at the
/// joins of speed changes in jerk; the heading is the track's in forward flight (ψ̇ = V/R in turns)
/// and held in hover. Every leg's motion is a rest-to-rest or speed-change profile with the
/// quintic smoothstep of SpeedProfileReference (peak acceleration exactly the leg's limit).
class MissionReference final : public Reference {
 public:
  /// Validates the legs and their order (ParameterError `legs[k].FIELD`): a leg that needs forward
  /// flight (cruise, back-transition) after one that ends hovering, a take-off below the current
  /// altitude, a waypoint too close to turn to at the leg's radius, a stop point nearer than the
  /// deceleration distance, … each named with the leg and what would fit.
  MissionReference(const MissionStart& start, std::vector<MissionLeg> legs);
  ~MissionReference() override;
  MissionReference(const MissionReference&) = delete;
  MissionReference& operator=(const MissionReference&) = delete;

  ReferenceSample At(double t) const override;
  double StartTime() const override;
  double EndTime() const override;

  /// When each leg runs (for the per-leg metrics and the report's leg timeline).
  struct Span {
    MissionLeg::Type type;
    double t_start = 0, t_end = 0;
  };
  const std::vector<Span>& spans() const;
  /// What it was built from (a campaign builds a run's mission from the base's with a leg changed).
  const MissionStart& start() const;
  const std::vector<MissionLeg>& legs() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace tiltrotor
