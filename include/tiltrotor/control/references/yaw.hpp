// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The yaw profiles (`yaw:` of any reference, docs/references.md): a position reference with its
/// heading replaced.
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "tiltrotor/control/reference.hpp"

namespace tiltrotor {

/// A heading profile that replaces the heading of a position reference (see YawReference).
struct YawProfile {
  enum class Type {
    kConstant,      ///< ψ = psi
    kRamp,          ///< from psi_from to psi at `rate` from t_start (rate = ∞: a step at t_start)
    kFaceVelocity,  ///< ψ = direction of the horizontal velocity
  };
  Type type = Type::kConstant;
  double psi = 0;                  ///< kConstant: the heading; kRamp: the target heading [rad]
  std::optional<double> psi_from;  ///< kRamp: start heading [rad] (default: the position reference's at t_start)
  double t_start = 0;              ///< kRamp: start time [s]
  double rate = std::numeric_limits<double>::infinity();   ///< kRamp: turn rate [rad/s] (> 0)
  double accel = std::numeric_limits<double>::infinity();  ///< kRamp: yaw acceleration limit [rad/s²]
  double min_speed = 0.5;  ///< kFaceVelocity: horizontal speed [m/s] below which ψ is interpolated

  static YawProfile Constant(double psi);
  static YawProfile Step(double t, double psi_to, std::optional<double> psi_from = std::nullopt);
  static YawProfile Ramp(double t_start, double psi_to, double rate,
                         double accel = std::numeric_limits<double>::infinity(),
                         std::optional<double> psi_from = std::nullopt);
  static YawProfile FaceVelocity(double min_speed = 0.5);
};

/// A position reference with its heading replaced by a yaw profile.
///
/// - kRamp: ψ moves from psi_from to psi at the constant `rate` (the rate limit); with a finite
///   `accel` the rate ramps up and down at that acceleration (a trapezoid, or a triangle for a short
///   turn), so psi_rate is continuous. rate = ∞ is a step (ψ jumps at t_start, psi_rate = 0).
/// - kFaceVelocity: ψ = atan2(v_E, v_N) while the horizontal speed is ≥ min_speed, with
///   psi_rate = (v_N a_E − v_E a_N)/(v_N² + v_E²). While slower (a start or an end at rest, a stop at a
///   min-jerk waypoint), ψ is interpolated with continuous rate: a quadratic with zero rate at the
///   position reference's start (or end), a cubic Hermite between two moving phases (turning the short
///   way). If the reference never reaches min_speed, its own heading is kept. Needs a finite EndTime().
class YawReference final : public Reference {
 public:
  YawReference(std::shared_ptr<const Reference> position, const YawProfile& yaw);  ///< ParameterError
  ReferenceSample At(double t) const override;
  double StartTime() const override;
  double EndTime() const override;

 private:
  struct Ramp {
    double from = 0, sign = 1, distance = 0, rate = 0, accel = 0, t_accel = 0, duration = 0;
  };
  /// A phase of face-velocity where the horizontal speed is ≥ min_speed: [t.front(), t.back()] with the
  /// unwrapped heading at the sample times (to choose the 2π branch of atan2).
  struct MovingPhase {
    std::vector<double> t, psi;
    double rate_front = 0, rate_back = 0;  ///< psi_rate at t.front() and t.back()
  };
  void SetUpFaceVelocity();
  void FaceVelocityHeading(double t, const ReferenceSample& s, double* psi, double* psi_rate) const;
  double MovingHeading(const MovingPhase& phase, double t, const ReferenceSample& s, double* psi_rate) const;

  std::shared_ptr<const Reference> position_;
  YawProfile yaw_;
  Ramp ramp_;
  std::vector<MovingPhase> phases_;
};

}  // namespace tiltrotor
