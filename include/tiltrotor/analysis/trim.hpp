// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Trim: hover via virtual inputs (MODEL_SPEC §4, §5) and general steady flight (forward flight,
/// climb/descent, coordinated turn, wind) by a Levenberg–Marquardt solve of the 12-state model with
/// an exact AutoDiff Jacobian. How to use it, every option and the failure messages: docs/trim.md.
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tiltrotor/model/model.hpp"

namespace tiltrotor {

using Matrix5d = Eigen::Matrix<double, 5, 5>;
/// Virtual input v = [X_l, Z_l, X_r, Z_r, T_b] (MODEL_SPEC §4): the body-x and −body-z thrust components
/// of the two front rotors and the tail thrust [N]; also a wrench [Fx, Fz, Mx, My, Mz] of the rotors.
using VirtualVector = Eigen::Matrix<double, 5, 1>;

/// Thrown when no trim exists; the message says why (e.g. which limit is exceeded).
class TrimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// B5: the map from virtual inputs v = [X_l, Z_l, X_r, Z_r, T_b] to [Fx, Fz, Mx, My, Mz] of thrust,
/// thrust moment and reaction torque (MODEL_SPEC §4; the Fy row is identically zero).
Matrix5d VirtualInputMatrix(const VehicleParams& vehicle);

/// Allocation: actuator positions u (one per channel of the vehicle's layout) producing the virtual
/// input v in hover (T_j = √(X_j² + Z_j²), δ_j = atan2(X_j, Z_j), ω from the rotor model's static law
/// T = k_T ω² at density ρ [kg/m³], no inflow; control surfaces 0). Limits are not applied.
InputVector<double> InputsFromVirtual(const VehicleParams& vehicle, const ActuatorLayout& layout,
                                      const VirtualVector& v, double rho);

struct HoverTrim {
  VirtualVector v;              ///< virtual input v* [N]
  InputVector<double> u;        ///< actuator input u* (rad/s, rad; control surfaces 0)
  Vector12<double> x;       ///< trim state (V = 0, Ω = 0, φ = 0)
  double residual = 0;      ///< ‖f(x*, u*)‖∞ of the 12-state model
};

/// Hover trim at heading psi, position p_N and pitch theta (MODEL_SPEC §5: φ = 0 and the 5×5 linear
/// solve B5 v = [m g sθ, −m g cθ, 0, 0, 0]). Requires no body drag at rest (true without wind).
/// Throws TrimError if the trim needs negative thrust (CoM not between the front rotors and the
/// tail), a tilt outside the servo range or a rotor speed beyond its limit.
HoverTrim SolveHoverTrim(const Model<double>& model, double psi = 0, const Eigen::Vector3d& p_N = Eigen::Vector3d::Zero(),
                         double theta = 0);

/// Names of the trim variables that TrimSpec::fixed may pin, in the solver's order: phi, theta [rad]
/// and the vehicle's actuator channels (omega_l, omega_r, omega_b [rad/s], delta_l, delta_r [rad], and
/// eta_l, eta_r [rad] with elevons).
std::vector<std::string> TrimVariableNames(const ActuatorLayout& layout);

/// A starting point for the trim solver instead of its virtual-input balance (e.g. a neighbouring trim).
struct TrimGuess {
  double phi = 0, theta = 0;  ///< [rad]
  InputVector<double> u;      ///< one per actuator channel
};

/// A steady flight condition (docs/trim.md). The inertial velocity is
/// v_NB_N = [V cψ, V sψ, −c]: horizontal speed V along the heading ψ plus the climb rate c, so the
/// vehicle flies nose-first over the ground; in still air V is the airspeed. The air-relative
/// velocity is v_NB_N − wind_N. A turn rate ψ̇ ≠ 0 makes it a steady coordinated turn (a helix if
/// c ≠ 0): Φ̇ = [0, 0, ψ̇], so Ω = W(Φ)⁻¹ Φ̇ = ψ̇ [−sθ, sφcθ, cφcθ] (MODEL_SPEC (K2)).
struct TrimSpec {
  double speed = 0;        ///< V: horizontal speed along the heading over the ground [m/s]; < 0 flies backwards
  double climb_rate = 0;   ///< c = −ż_N: vertical speed, up positive [m/s]
  double psi = 0;          ///< heading ψ [rad]
  double turn_rate = 0;    ///< ψ̇ [rad/s], > 0 turns right (clockwise seen from above); needs wind_N = 0
  Eigen::Vector3d p_NB_N = Eigen::Vector3d::Zero();  ///< position, NED [m] (its z sets the ISA density)
  Eigen::Vector3d wind_N = Eigen::Vector3d::Zero();  ///< constant wind, NED [m/s]
  /// Trim variables held at a value (names from TrimVariableNames(), SI values). The other
  /// variables are solved for; the model gives 6 equations (V̇ = 0, Ω̇ = 0) for the 2 + m variables
  /// (7 for the five-input vehicle: one fix makes the problem square). Empty: the default
  /// objective, level fuselage θ = 0 if that trim is within the actuator limits, otherwise the
  /// feasible pitch nearest to 0 within ±60°.
  std::map<std::string, double> fixed;
  double tolerance = 1e-10;  ///< accept a trim when ‖f − ẋ*‖∞ ≤ tolerance (mixed SI units), > 0
  int max_evaluations = 400; ///< model evaluations per solve (Levenberg–Marquardt maxfev), > 0
  /// If false, a converged trim outside the actuator limits is returned (its margins are negative)
  /// instead of being a TrimError: for the forward-flight trims, which judge feasibility by the
  /// rules of VTOL_SPEC §5 (SolveForwardTrim), and for finding where a limit starts to bind.
  bool enforce_limits = true;
  /// Start the solve here (fixed variables keep their fixed values); none: the virtual-input balance.
  std::optional<TrimGuess> guess;
};

/// Distance of one actuator position to its limits, in its unit (rad/s for ω, rad for δ); a
/// negative value is a violated limit.
struct ActuatorMargin {
  double to_min = 0;  ///< u − u_min (ω_min or δ_min)
  double to_max = 0;  ///< u_max − u (ω_max or δ_max)
};

/// Margins of u to every channel's range [min, max] (ActuatorLayout), in layout order.
std::vector<ActuatorMargin> ActuatorMargins(const ActuatorLayout& layout, const InputVector<double>& u);

/// A steady-flight trim (x*, u*) with f(x*, u*) = ẋ*.
struct TrimResult {
  Vector12<double> x;       ///< trim state [x y z u v w φ θ ψ p q r] (SI, rad)
  InputVector<double> u;    ///< trim input, one per actuator channel (rad/s, rad)
  VirtualVector v;          ///< virtual input [X_l, Z_l, X_r, Z_r, T_b] of u [N] (MODEL_SPEC §4)
  /// The steady derivative the trim satisfies: ẋ* = [v_NB_N, 0, 0, 0, 0, 0, ψ̇, 0, 0, 0] (zero at hover).
  /// Linearize() at (x, u) returns it as f0.
  Vector12<double> x_dot;
  double residual = 0;      ///< ‖f(x*, u*) − ẋ*‖∞ of the 12-state EulerDerivative (mixed SI units)
  std::vector<ActuatorMargin> margins;    ///< ActuatorMargins(u): all ≥ 0
  std::vector<std::string> input_names;   ///< the actuator channels of u and margins (layout order)
  std::map<std::string, double> fixed;    ///< the fixes used (the default objective's θ included)
  std::string objective;    ///< how the free direction was chosen (user fixes, level fuselage, nearest pitch)
  int iterations = 0;       ///< Jacobian evaluations (solver iterations), summed over all solves
};

/// General trim (docs/trim.md): solves V̇ = 0 and Ω̇ = 0 of the 12-state model (MODEL_SPEC §3.7)
/// for the free trim variables, with the position and attitude kinematics (K1), (K2) imposed
/// exactly (V = R(Φ)ᵀ v_NB_N, Ω from ψ̇), by Levenberg–Marquardt (Eigen NonLinearOptimization) with
/// the exact Jacobian from AutoDiff, starting from the virtual-input (B5) balance of gravity, drag
/// and centripetal force. Hover (V = c = ψ̇ = 0, no wind) starts at the 5×5 solution of
/// SolveHoverTrim, which it reproduces. Throws std::invalid_argument for a bad spec (non-finite
/// value, unknown fix name, wind in a turn) and TrimError when no trim exists or none is found: the
/// CoM is not between the front rotors and the tail rotor, the trim needs reverse tail thrust, a
/// rotor speed or tilt outside its limits (each violated limit is named with the thrust needed),
/// the solver left a residual (the largest one is named), or the fixes leave the trim not unique.
TrimResult SolveTrim(const Model<double>& model, const TrimSpec& spec = {});

}  // namespace tiltrotor
