// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Vehicle and environment parameters: plain SI `double` structs with defaults and a validator.
/// The same parameters build the model for `double` and for the AutoDiff scalar.
#include <array>
#include <stdexcept>
#include <string>

#include "tiltrotor/math/types.hpp"

namespace tiltrotor {

/// Thrown when a parameter set violates a physical constraint; the message names the field, the
/// value and the constraint. Config loaders add the file/line context.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string field, std::string message)
      : std::invalid_argument(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Rotor indices, the order of every per-rotor array: left front, right front, back (tail).
enum RotorIndex : int { kLeft = 0, kRight = 1, kBack = 2 };
inline constexpr std::array<const char*, 3> kRotorNames{"left", "right", "back"};

/// One rotor (propeller + motor).
struct RotorParams {
  Eigen::Vector3d position_B{0, 0, 0};  ///< r_i: hub (front: tilt-axis crossing) rel. CoM, B [m]
  double k_T = 0;                       ///< thrust coefficient, T = k_T ω² [N s²]
  double k_Q = 0;                       ///< drag-torque coefficient, Q = k_Q ω² [N m s²]
  int sigma = +1;  ///< spin sense: rotor angular velocity = σ ω n (σ=+1, n up: CCW seen from above)
  double inertia = 0;        ///< I_r, polar inertia of the spinning parts [kg m²]
  double omega_min = 0;      ///< motor speed range [rad/s]
  double omega_max = 2000;   ///< [rad/s]
  double tau_up = 0.0125;    ///< motor first-order time constant when spinning up [s]
  double tau_down = 0.025;   ///< when spinning down [s]
  double k_drag = 0;         ///< H-force coefficient, F_H = −k_d ω v_⊥ [N/((rad/s)(m/s))]
};

/// Front-rotor tilt servos (identical for both nacelles).
struct TiltServoParams {
  double delta_min = -0.17453292519943295;  ///< [rad] (−10°)
  double delta_max = 1.7453292519943295;    ///< [rad] (+100°)
  double tau = 0.10;                        ///< first-order time constant [s]
  double rate_max = 4.363323129985824;      ///< rate limit [rad/s] (250 °/s)
};

/// Body aerodynamic drag (MODEL_SPEC §3.5), per body axis x, y, z.
struct AeroParams {
  Eigen::Vector3d area{0, 0, 0};          ///< A_j, projected area ⟂ e_j [m²]
  Eigen::Vector3d cd{0, 0, 0};            ///< C_D,j form-drag coefficient
  Eigen::Vector3d wetted_area{0, 0, 0};   ///< S_wet,j, area in tangential flow for plane j [m²]
  double reference_length = 1.0;          ///< L_ref for the Reynolds number [m]
  Eigen::Vector3d center_of_pressure_B{0, 0, 0};  ///< r_cp (the same point for all planes) [m]
};

/// Which force/moment components the vehicle uses (each one file in model/components/).
struct ComponentSwitches {
  bool gravity = true;
  bool rotor_thrust = true;
  bool rotor_reaction = true;
  bool rotor_gyroscopic = true;
  bool aero_drag = false;
  bool rotor_h_force = false;
};

/// A complete tilt-rotor vehicle.
struct VehicleParams {
  std::string name = "unnamed";
  double mass = 1.0;                                ///< m [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  ///< J about the CoM, B [kg m²]
  std::array<RotorParams, 3> rotors{};              ///< left, right, back
  TiltServoParams tilt{};
  AeroParams aero{};
  ComponentSwitches components{};

  /// Throws ParameterError naming the first violated constraint.
  void Validate() const;
};

/// The environment the vehicle flies in (wind is time-varying and passed to the model separately).
struct EnvironmentParams {
  double gravity = 9.80665;       ///< g [m/s²], along +z_N
  double origin_altitude = 0.0;   ///< h_ground: altitude of the inertial origin above MSL [m]; h = h_ground − z
  /// If true, the air data stay at their ISA values at the origin altitude (a constant-density
  /// atmosphere, e.g. for wind-tunnel comparisons); otherwise ISA at the vehicle's altitude.
  bool constant_atmosphere = false;

  void Validate() const;
};

}  // namespace tiltrotor
