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
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "tiltrotor/math/types.hpp"

namespace tiltrotor {

/// One sample of a reference trajectory (SI, NED).
/// What a reference asks the vehicle to fly, for controllers that switch modes (px4-style), as a
/// mission item tells an autopilot: a mission's legs set it (take-off, hover, landing: kHover;
/// transition: kForwardTransition; cruise: kForward; back-transition: kBackTransition); every other
/// reference is flown as a multicopter (kHover).
enum class FlightPhase { kHover, kForwardTransition, kForward, kBackTransition };

struct ReferenceSample {
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();  ///< position [m]
  Eigen::Vector3d v_N = Eigen::Vector3d::Zero();  ///< velocity [m/s]
  Eigen::Vector3d a_N = Eigen::Vector3d::Zero();  ///< acceleration [m/s²]
  Eigen::Vector3d j_N = Eigen::Vector3d::Zero();  ///< jerk [m/s³]
  double psi = 0;       ///< heading ψ [rad], continuous (not wrapped)
  double psi_rate = 0;  ///< ψ̇ [rad/s]
  FlightPhase phase = FlightPhase::kHover;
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

/// A position and heading that a steps or waypoint reference reaches at time t.
struct Setpoint {
  double t = 0;                                   ///< time [s] (steps, timed waypoints)
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();  ///< position [m]
  double psi = 0;                                 ///< heading [rad], taken as given (not wrapped)
};

/// Piecewise-constant setpoints: setpoints[k] from setpoints[k].t until the next one (the first also
/// before its time). The derivatives are zero; p and ψ jump at the step times.
class StepsReference final : public Reference {
 public:
  /// At least one setpoint, strictly increasing times (ParameterError `setpoints[k].t` otherwise).
  explicit StepsReference(std::vector<Setpoint> setpoints);
  ReferenceSample At(double t) const override;
  double StartTime() const override { return setpoints_.front().t; }
  double EndTime() const override { return setpoints_.back().t; }

 private:
  std::vector<Setpoint> setpoints_;
};

/// How a waypoint reference joins its points.
enum class Smoothing {
  kMinJerk,  ///< quintic rest-to-rest per segment: stops at every waypoint
  kMinSnap,  ///< degree-7 polynomials through all points minimizing ∫‖snap‖² (continuous to snap)
};

/// Smooth polynomial segments through waypoints (position and heading, ψ as a fourth coordinate).
/// The trajectory starts and ends at rest: v = a = 0 (and j = 0 for kMinSnap; a min-jerk quintic
/// starts and ends with a jerk of ±60 Δ/T³, so j jumps at its waypoints).
///
/// - kMinJerk: on [t_k, t_k+1], p = p_k + (p_k+1 − p_k)(10σ³ − 15σ⁴ + 6σ⁵), σ = (t − t_k)/T_k: the
///   minimum-jerk rest-to-rest motion; peak speed 1.875 d_k/T_k at the middle.
/// - kMinSnap: one degree-7 polynomial per segment; minimizes Σ ∫ ‖d⁴p/dt⁴‖² dt subject to passing
///   through the points at their times, rest at both ends and continuous v, a, j at interior points.
///   The equality-constrained QP is solved through its KKT linear system (Eigen LU); the optimum is
///   continuous up to the 6th derivative at interior points.
class WaypointReference final : public Reference {
 public:
  /// At least two points with strictly increasing times (ParameterError `points[k].t`).
  WaypointReference(std::vector<Setpoint> points, Smoothing smoothing);
  /// Times from a mean speed: t_0 = t_start, t_k+1 = t_k + ‖p_k+1 − p_k‖/speed (the points' own `t` is
  /// ignored). speed > 0; consecutive points must differ in position (ParameterError otherwise).
  static std::vector<Setpoint> TimedAtSpeed(std::vector<Setpoint> points, double speed, double t_start = 0);

  ReferenceSample At(double t) const override;
  double StartTime() const override { return times_.front(); }
  double EndTime() const override { return times_.back(); }
  /// The order-th time derivative (0 ≤ order ≤ 7) of [p_N; ψ] at t, from the segment that contains t
  /// (segment k covers [t_k, t_k+1)); zero outside [StartTime(), EndTime()] for order ≥ 1.
  Eigen::Vector4d Derivative(double t, int order) const;
  const std::vector<double>& times() const { return times_; }

 private:
  std::vector<double> times_;
  /// Per segment: coefficients of [x y z ψ] in σ = (t − t_k)/T_k, rows σ⁰..σ⁷.
  std::vector<Eigen::Matrix<double, 8, 4>> coefficients_;
};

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
