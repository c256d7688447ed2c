// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Pieces shared by the pid, ndi and smc flight controllers (private to src/control/controllers;
/// docs/control-nonlinear.md §1). All vectors NED (inertial) or FRD (body), SI units.
///  * ThrustAndAttitude: a demanded rotor specific force f_N (what the rotors must give per unit mass,
///    i.e. a_des − g e3 − F_other/m) and a heading → desired attitude R_des and body force (Fx, Fz),
///    with the forward-force split between pitch and collective tilt.
///  * AttitudeError: the quaternion attitude error (wrapped: the shortest rotation, so yaw errors are
///    wrapped by construction).
///  * ActuatorEstimate: the controller's own estimate of the actual rotor speeds and tilts (the
///    actuators are not measured), propagated from its commands with its model's actuator lags.
///  * ModelWrench: the wrench of the controller model's components that the allocation does not
///    produce (rotor gyroscopics, body drag, H-force), evaluated at the measured state, zero wind.
#include <algorithm>
#include <string>

#include "tiltrotor/control/allocation.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/model/model.hpp"

namespace tiltrotor::controllers {

/// How a forward (body-x, heading-frame) acceleration is produced.
enum class ForwardForce {
  kTilt,   ///< collective tilt only: θ_des = 0, Fx = m f_x (the allocator drops Fx first if it saturates)
  kPitch,  ///< pitch only, quadrotor-like: Fx = 0, θ_des = −atan(f_x / −f_z)
  kBlend,  ///< collective tilt up to tilt_accel_max, the rest by pitch
};

/// Common outer-loop settings, read from the options by ReadFlightOptions.
struct FlightOptions {
  ForwardForce forward = ForwardForce::kPitch;
  double tilt_accel_max = 2.0;  ///< [m/s²] forward acceleration produced by collective tilt (kBlend)
  double tilt_max = 0.6109;     ///< largest tilt of the demanded thrust from vertical [rad] (35°)
  double thrust_min = 0.2;      ///< smallest vertical specific force, fraction of g (keeps thrust upward)
  double rate_max = 3.4907;     ///< limit of the attitude loop's rate setpoint [rad/s] (200°/s)
  /// Largest collective thrust demand −Fz as a fraction of Σ k_T ω_max² (keeps roll/pitch authority:
  /// the allocator drops the moments entirely if Fz alone is infeasible).
  double thrust_max_fraction = 0.85;
};
/// Reads forward_force (tilt|pitch|blend), tilt_accel_max_m_s2, tilt_max_deg, thrust_min_g,
/// rate_max_deg_s, thrust_max_fraction (defaults: the FlightOptions member defaults, or `forward_default`).
FlightOptions ReadFlightOptions(const ControllerOptions& o, const std::string& forward_default = "pitch");

struct ThrustAttitude {
  Eigen::Matrix3d R_des;  ///< desired R_NB
  double phi = 0, theta = 0, psi = 0;  ///< its Euler angles [rad]
  double Fx = 0, Fz = 0;  ///< body force demand of the rotors [N] (Fz < 0 is up)
};
/// f_N: rotor specific force demand [m/s²] (NED). The horizontal part is limited to tan(tilt_max)
/// times the vertical part and the vertical part to at least thrust_min·g upward. In the heading
/// frame H (Rz(ψ_des)ᵀ f_N = f_H), pitch θ_des is chosen by the forward-force mode; then in the pitched
/// frame g = Ry(θ)ᵀ f_H exactly: φ_des = atan2(g_y, −g_z), Fx = m g_x (the planned tilt force) and
/// Fz = m (R_NBᵀ f_N)_z (the projection on the current body z axis, standard for a thrust vector that
/// lags the attitude).
ThrustAttitude ThrustAndAttitude(const Eigen::Vector3d& f_N, double psi_des, const Eigen::Matrix3d& R_NB,
                                 double mass, double gravity, const FlightOptions& opt);

/// e_R = 2 sgn(q_w) q_vec of q_e = q_des⁻¹ ⊗ q (body axes): |e_R| = 2 sin(angle/2), the shortest way
/// (angle ≤ π: yaw errors wrapped). −K e_R turns the body towards R_des.
Eigen::Vector3d AttitudeError(const Eigen::Matrix3d& R_NB, const Eigen::Matrix3d& R_des);

/// Body angular velocity of the reference heading rate at the desired attitude, in current body
/// axes: Ω_d = R_NBᵀ R_des W(φ_d, θ_d)⁻¹ [0, 0, ψ̇].
Eigen::Vector3d HeadingRateFeedForward(const Eigen::Matrix3d& R_NB, const ThrustAttitude& d, double psi_rate);

/// The controller's estimate of the actual actuator positions u and their rates u̇ (first-order
/// motor lags, rate-limited servos of its vehicle model, exact discretisation over one period).
class ActuatorEstimate {
 public:
  explicit ActuatorEstimate(const VehicleParams& v) : layout_(v), dynamics_(layout_) {}
  /// Start from u0 (the hover trim), with u̇ = 0; the first Advance() sets u to the first command
  /// (the simulator starts the actuators at the first command).
  void Reset(const InputVector<double>& u0);
  /// The command `cmd` was just sent and will be held for dt.
  void Advance(const InputVector<double>& cmd, double dt);
  const InputVector<double>& u() const { return u_; }
  const InputVector<double>& u_dot() const { return u_dot_; }

 private:
  ActuatorLayout layout_;
  ActuatorDynamics dynamics_;
  InputVector<double> u_, u_dot_;
  bool first_ = true;
};

/// Sum of the controller model's feed-forward components' wrenches (ComponentType::feed_forward: rotor
/// gyroscopics, body drag, H-force, …) at the measured state x, estimated actuators (u, u̇) and zero
/// wind (the wind is not measured).
Wrench<double> ModelWrench(const Model<double>& model, const Vector12<double>& x, const InputVector<double>& u,
                           const InputVector<double>& u_dot);

/// Base of the three flight controllers: the controller's model, allocator, actuator estimate and
/// the last allocation; Allocate() is the common last step of every update.
class FlightController : public Controller {
 protected:
  FlightController(std::string name, const ControllerSetup& setup, double thrust_max_fraction);

  /// The measured state in the forms the laws use.
  struct Measured {
    Eigen::Vector3d p_N, v_N, v_B, w_B;
    Eigen::Matrix3d R_NB;
  };
  static Measured Measure(const Vector12<double>& x);
  /// Reset the actuator estimate (to the hover trim) and the saturation flag.
  void ResetFlight();
  /// Allocate W = [Fx, Fz, M] (body) with −Fz limited to thrust_max_fraction Σ k_T ω_max², record
  /// the saturation (the thrust limit counts: reduction = ‖W − achieved‖/‖W‖), advance the actuator
  /// estimate by one period; returns the command.
  InputVector<double> Allocate(double Fx, double Fz, const Eigen::Vector3d& M_B);
  /// The last step dropped part of the demand (thrust limit or allocation; for anti-windup).
  bool saturated() const { return last_.saturated; }
  const Allocation& last_allocation() const { return last_; }

  Model<double> model_;
  Allocator allocator_;
  ActuatorEstimate actuators_;
  InputVector<double> u_trim_;
  double dt_, mass_, gravity_;
  Eigen::Matrix3d J_;

 private:
  double thrust_max_ = 0;  ///< [N]
  Allocation last_;
};

/// Conditional integration: add dx to integral i unless the loop is saturated and dx would grow |i|;
/// the result is clamped to ±limit.
inline double ConditionalIntegrate(double i, double dx, bool saturated, double limit) {
  if (!saturated || dx * i < 0) i += dx;
  return std::clamp(i, -limit, limit);
}

/// Saturate a 3-vector's norm to max.
inline Eigen::Vector3d ClampNorm(const Eigen::Vector3d& v, double max) {
  const double n = v.norm();
  return n > max ? Eigen::Vector3d(v * (max / n)) : v;
}

/// sat(x) = clamp(x, −1, 1) (the boundary-layer switching function).
inline double Sat(double x) { return std::clamp(x, -1.0, 1.0); }

/// Numbers() for a 3-vector with a fallback 3-vector.
Eigen::Vector3d Vec3Option(const ControllerOptions& o, const std::string& key, const Eigen::Vector3d& fallback,
                           double min, double max);

}  // namespace tiltrotor::controllers
