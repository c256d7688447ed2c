// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Vehicle and environment parameters: plain SI `double` structs with defaults and a validator.
/// The same parameters build the model for `double` and for the AutoDiff scalar.
#include <array>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>
#include <string_view>

#include "tiltrotor/math/types.hpp"

namespace tiltrotor {

/// Thrown when a parameter set violates a physical constraint; the message names the field, the
/// value and the constraint. Config loaders add the file/line context.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string field, std::string message)
      : std::invalid_argument(field + ": " + message), field_(std::move(field)), message_(std::move(message)) {}
  const std::string& field() const { return field_; }
  /// what() without the leading "field: ".
  const std::string& message() const { return message_; }

 private:
  std::string field_;
  std::string message_;
};

/// Rotor indices, the order of every per-rotor array: left front, right front, back (tail).
enum RotorIndex : int { kLeft = 0, kRight = 1, kBack = 2 };
inline constexpr std::array<const char*, 3> kRotorNames{"left", "right", "back"};

/// One propeller (VTOL_SPEC §4, §7).
struct PropellerParams {
  double diameter = 0;            ///< D [m]; > 0
  std::array<double, 3> C_T{};    ///< C_T(J) = C_T[0] + C_T[1] J + C_T[2] J² [-]; C_T[0] > 0
  std::array<double, 3> C_Q{};    ///< C_Q(J) = C_Q[0] + C_Q[1] J + C_Q[2] J² [-]; C_Q[0] > 0

  /// k_T = ρ C_T0 D⁴/(4π²) [N s²]: the static law T = k_T ω² this propeller gives at V_ax = 0.
  double StaticThrustCoefficient(double rho) const {
    const double D2 = diameter * diameter;
    return rho * C_T[0] * D2 * D2 / (4 * std::numbers::pi * std::numbers::pi);
  }
  /// k_Q = ρ C_Q0 D⁵/(4π²) [N m s²]: the static law Q = k_Q ω² at V_ax = 0.
  double StaticTorqueCoefficient(double rho) const {
    const double D2 = diameter * diameter;
    return rho * C_Q[0] * D2 * D2 * diameter / (4 * std::numbers::pi * std::numbers::pi);
  }

  /// Throws ParameterError naming the field (`prefix` + name, e.g. "C_T[0]"), its value and the
  /// constraint: every number finite; D > 0; positive static thrust and torque, C_T[0], C_Q[0] > 0.
  void Validate(const std::string& prefix = "") const;
};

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
  /// A propeller in axial inflow (VTOL_SPEC §4) instead of the static k_T, k_Q (which are then 0):
  /// thrust and torque depend on the inflow and the air density (RotorModel).
  std::optional<PropellerParams> propeller;

  /// Scale the thrust law by `s` (k_T, or every C_T coefficient of the propeller): model mismatch
  /// and campaigns perturb a rotor's thrust the same way for both kinds of rotor.
  void ScaleThrust(double s);
  /// Scale the torque law by `s` (k_Q, or every C_Q coefficient).
  void ScaleTorque(double s);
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

/// Elevon servos (VTOL_SPEC §1; identical for both surfaces): range ±eta_max, first-order lag and
/// a rate limit, like the tilt servos. Deflection η trailing edge down positive.
struct ElevonServoParams {
  double eta_max = 0.5235987755982988;   ///< |η| limit [rad] (30°)
  double tau = 0.05;                     ///< first-order time constant [s]
  double rate_max = 6.981317007977318;   ///< rate limit [rad/s] (400 °/s)
};

/// Wing and elevon parameters (VTOL_SPEC §3, §7), plain SI doubles. The coefficients are about the
/// aerodynamic reference point r_ac_B. Rates enter Beard's non-dimensional form, e.g. C_Lq·c q/(2V).
/// Default-constructed, every number is 0 and Validate() rejects it until area, span, efficiency,
/// stall_rate and stall_angle are set.
struct WingParams {
  // Geometry
  double area = 0;        ///< S, reference (planform) area [m²]; > 0
  double span = 0;        ///< b, span [m]; > 0
  double efficiency = 0;  ///< e, Oswald span efficiency of the induced drag [-]; 0 < e ≤ 1
  Eigen::Vector3d r_ac_B{0, 0, 0};  ///< r_ac, aerodynamic reference point relative to the CoM, B [m]
  // Lift
  double C_L_0 = 0;      ///< C_L0, lift coefficient at α = 0 [-]
  double C_L_alpha = 0;  ///< C_Lα, lift-curve slope [1/rad]
  double C_L_q = 0;      ///< C_Lq, pitch-rate derivative (of c q/(2V)) [-]
  double C_L_eta = 0;    ///< C_Lη, elevator (mean elevon η_e) derivative [1/rad]
  // Drag
  double C_D_p = 0;    ///< C_Dp, parasitic drag coefficient [-]
  double C_D_eta = 0;  ///< C_Dη, drag per elevon deflection, applied to (|η_l| + |η_r|)/2 [1/rad]
  // Stall (Beard eq. 4.10)
  double stall_rate = 0;   ///< M, transition rate of the stall blend σ(α) [1/rad]; > 0
  double stall_angle = 0;  ///< α₀, stall angle of attack, centre of the blend [rad]; 0 < α₀ < π/4
  double C_N_90 = 0;       ///< C_N90, flat-plate normal-force coefficient post stall [-]; ≥ 0
  // Pitching moment (about r_ac, positive nose up)
  double C_m_0 = 0;      ///< C_m0, pitching-moment coefficient at α = 0 [-]
  double C_m_alpha = 0;  ///< C_mα [1/rad]
  double C_m_q = 0;      ///< C_mq, pitch damping (of c q/(2V)) [-]
  double C_m_eta = 0;    ///< C_mη, elevator derivative (trailing edge down: nose down, so < 0) [1/rad]
  // Side force
  double C_Y_beta = 0;  ///< C_Yβ [1/rad]
  double C_Y_p = 0;     ///< C_Yp (of b p/(2V)) [-]
  double C_Y_r = 0;     ///< C_Yr (of b r/(2V)) [-]
  // Rolling moment
  double C_l_beta = 0;  ///< C_lβ, dihedral effect [1/rad]
  double C_l_p = 0;     ///< C_lp, roll damping (of b p/(2V)) [-]
  double C_l_r = 0;     ///< C_lr (of b r/(2V)) [-]
  double C_l_eta = 0;   ///< C_lη, aileron (η_a) derivative [1/rad]
  // Yawing moment
  double C_n_beta = 0;  ///< C_nβ, weathercock stability [1/rad]
  double C_n_p = 0;     ///< C_np (of b p/(2V)) [-]
  double C_n_r = 0;     ///< C_nr, yaw damping (of b r/(2V)) [-]
  double C_n_eta = 0;   ///< C_nη, adverse yaw of the aileron [1/rad]

  /// c = S/b, mean aerodynamic chord [m] (derived, VTOL_SPEC §7).
  double chord() const { return area / span; }
  /// AR = b²/S, aspect ratio [-].
  double aspect_ratio() const { return span * span / area; }

  /// Throws ParameterError naming the field (`prefix` + name, e.g. "wing.area"), its value and the
  /// violated constraint: every number finite; S, b > 0; 0 < e ≤ 1; M > 0; 0 < α₀ < 45°; C_N90 ≥ 0.
  void Validate(const std::string& prefix = "") const;
};

/// A number of a vehicle file's wing block: its key as the file spells it (the unit in the name,
/// VTOL_SPEC §3 symbols), the WingParams field, the factor from the key's unit to SI, whether the
/// file must give it, its sign and what an error says is expected. The vehicle loader reads these;
/// a campaign's `vehicle.wing.KEY` sets one on the plant.
struct WingNumber {
  enum class Sign { kAny, kPositive, kNonNegative };
  std::string_view key;
  double WingParams::*field;
  bool required;
  Sign sign;
  std::string_view expected;
  double to_si = 1.0;
};
/// Every number of the wing block, in the file's documented order.
std::span<const WingNumber> WingNumbers();
/// The entry of `key` (e.g. "C_m_alpha_per_rad"), or null.
const WingNumber* FindWingNumber(std::string_view key);
/// The ParameterError field of a wing key, "wing." + WingParams' member name ("wing.area" for area_m2).
std::string WingField(std::string_view key);

/// Landing gear (the ground_contact component): contact points, each a spring–damper that only
/// pushes, along the ground normal, with regularised Coulomb friction in the ground plane.
struct LandingGearParams {
  std::vector<Eigen::Vector3d> points_B;  ///< contact points relative to the CoM, B (FRD) [m]; ≥ 1
  double stiffness = 0;      ///< k per point [N/m], > 0
  double damping = 0;        ///< c per point [N s/m], ≥ 0
  double friction = 0.5;     ///< Coulomb coefficient μ [-], ≥ 0
  double friction_speed = 0.05;  ///< v_ε of F_t = −μ F_n v_t/√(|v_t|² + v_ε²) [m/s], > 0

  /// Throws ParameterError naming the field (`prefix` + name), its value and the violated constraint.
  void Validate(const std::string& prefix = "") const;
};

/// Which force/moment components the vehicle uses, by name (the registry of model/components.cpp:
/// ComponentNames(); each component is one file in model/components/). Default-constructed: every
/// component at its registry default.
class ComponentSwitches {
 public:
  ComponentSwitches();
  /// Whether component `name` is on; throws ParameterError listing the valid names if unknown.
  bool On(std::string_view name) const;
  /// Switch component `name` on or off; throws ParameterError listing the valid names if unknown.
  void Set(std::string_view name, bool on);
  bool operator==(const ComponentSwitches&) const = default;

 private:
  std::array<bool, 16> on_{};
};

/// A complete tilt-rotor vehicle.
struct VehicleParams {
  std::string name = "unnamed";
  double mass = 1.0;                                ///< m [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  ///< J about the CoM, B [kg m²]
  std::array<RotorParams, 3> rotors{};              ///< left, right, back
  TiltServoParams tilt{};
  /// Elevons (VTOL_SPEC §1): if present the actuator layout has seven channels,
  /// [ω_l ω_r ω_b δ_l δ_r η_l η_r]; otherwise the thesis's five.
  std::optional<ElevonServoParams> elevons;
  /// The wing (VTOL_SPEC §3), used with components.wing.
  std::optional<WingParams> wing;
  /// Landing gear, used with components.ground_contact.
  std::optional<LandingGearParams> landing_gear;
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
  /// The ground plane for ground contact: its height above the inertial origin [m] (up positive, the
  /// plane z_N = −ground_altitude); none: no ground (landing gear never touches). A scenario sets it
  /// from `termination.ground_altitude_m`.
  std::optional<double> ground_altitude;

  /// The ISA air density at NED height z_N [kg/m³]: at the origin's altitude with a constant
  /// atmosphere, else at origin_altitude − z_N (what the propeller law and the wing see there).
  double AirDensity(double z_N) const;
  void Validate() const;
};

}  // namespace tiltrotor
