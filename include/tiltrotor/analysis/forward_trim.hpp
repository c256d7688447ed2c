// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Forward-flight trims of a winged tilt-rotor (VTOL_SPEC §5) and the conversion corridor (§6).
///
/// A level trim at airspeed V: no wind, Ω = 0, the ground velocity V horizontal along the heading ψ
/// (plus a climb rate c), trim variables θ, φ and every actuator channel; six equations V̇ = 0,
/// Ω̇ = 0. Three kinds:
///  * airplane: δ_l = δ_r = 90°, ω_b = 0; θ, φ, ω_l, ω_r, η_l, η_r solved (Newton / LM, 6 × 6);
///  * min-power: the shaft power P = Σ Q_i ω_i minimised over all nine variables subject to the six
///    equations and the rules (Ipopt, in s_i = ω_i² so that a stopped rotor keeps its constraint column);
///  * corridor(δ_c): min-power with (δ_l + δ_r)/2 = δ_c and η_l = η_r.
/// A trim is feasible when it meets every rule of TrimRules; an infeasible trim is still returned
/// (with the rules it breaks) when the equations have a solution, so that the corridor and the stall
/// speed can be found. Docs: docs/airplane.md, docs/corridor.md.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {

/// The feasibility rules of VTOL_SPEC §5 (defaults: the spec's values).
struct TrimRules {
  double residual_max = 1e-9;           ///< ‖[V̇, Ω̇]‖∞ at the trim (SI)
  double theta_max = 0.5235987755982988;  ///< |θ| ≤ 30° [rad]
  double phi_max = 0.08726646259971647;   ///< |φ| ≤ 5° [rad]
  double stall_margin = 0.05235987755982988;  ///< α ≤ α₀ − 3° where the wing matters [rad]
  /// The wing matters where ½ρV²S·C_L,max ≥ this fraction of the weight m g.
  double wing_weight_fraction = 0.2;
  /// Every control surface (elevon) stays this far inside its range [rad]; 0: the range itself (the
  /// spec's rule). A controller designed at the trims keeps that much of the surface for itself.
  double surface_margin = 0;
  void Validate() const;
};

enum class ForwardTrimMode { kAirplane, kMinPower, kCorridor };
/// "airplane", "min-power", "corridor".
const char* ToString(ForwardTrimMode mode);
/// Inverse of ToString; std::invalid_argument naming the valid modes.
ForwardTrimMode ForwardTrimModeFromName(const std::string& name);

struct ForwardTrimSpec {
  ForwardTrimMode mode = ForwardTrimMode::kMinPower;
  double airspeed = 0;     ///< V ≥ 0 [m/s]: horizontal speed along ψ (still air: the airspeed)
  double climb_rate = 0;   ///< c = −ż [m/s], up positive
  double psi = 0;          ///< heading ψ [rad]
  Eigen::Vector3d p_NB_N = Eigen::Vector3d::Zero();  ///< position, NED [m] (its z sets the ISA density)
  double collective_tilt = 0;  ///< δ_c [rad] (kCorridor)
  TrimRules rules;
};

/// A forward-flight trim and everything the rules and the user look at.
struct ForwardTrim {
  ForwardTrimMode mode = ForwardTrimMode::kMinPower;
  bool converged = false;   ///< the equations were solved (residual ≤ rules.residual_max)
  bool feasible = false;    ///< converged and every rule met
  std::vector<std::string> violations;  ///< each broken rule, with its numbers (empty: feasible)
  /// The broken rules by name, in the order of `violations`: "solver" (no solution found),
  /// "residual", "<channel>_min", "<channel>_max" (e.g. "omega_l_max"), "theta", "phi", "stall".
  std::vector<std::string> broken_rules;
  Vector12<double> x = Vector12<double>::Zero();  ///< trim state
  InputVector<double> u;    ///< trim input (actuator-layout order)
  std::vector<std::string> input_names;
  double residual = 0;      ///< ‖[V̇, Ω̇]‖∞
  double alpha = 0, beta = 0;   ///< angle of attack and sideslip [rad] (VTOL_SPEC §2)
  double airspeed = 0;      ///< V_a [m/s]
  std::array<double, 3> thrust{};  ///< T_i [N] (left, right, back)
  double shaft_power = 0;   ///< P = Σ Q_i ω_i [W]
  std::vector<ActuatorMargin> margins;  ///< to every actuator limit (layout order)
  double theta_margin = 0;  ///< θ_max − |θ| [rad]
  double phi_margin = 0;    ///< φ_max − |φ| [rad]
  bool wing_matters = false;
  double stall_margin = 0;  ///< α₀ − stall_margin − α [rad] (a rule only where the wing matters)
  std::string solver;       ///< "levenberg-marquardt" or "ipopt"
  int iterations = 0;
  /// Ipopt's final multipliers [λ (constraints); z_L; z_U (bounds)]: a neighbouring trim of the same
  /// mode and rules warm-starts from them (empty for the airplane trim).
  Eigen::VectorXd multipliers;
  std::array<bool, 3> stopped{};  ///< rotors the min-power solver held at ω = 0 (left, right, back)
  std::string message;      ///< why it did not converge (solver status), or empty
};

/// Forward-flight trims of one vehicle: holds what every trim of it needs (its AD model, C_L,max, the
/// channel indices), so that a sweep of trims (the corridor) pays for it once. One thread at a time.
class ForwardTrimSolver {
 public:
  /// Throws ParameterError for a vehicle that cannot fly such trims: without a wing (component on
  /// and parameters given) or without elevons.
  explicit ForwardTrimSolver(const Model<double>& model);
  ~ForwardTrimSolver();
  ForwardTrimSolver(const ForwardTrimSolver&) = delete;
  ForwardTrimSolver& operator=(const ForwardTrimSolver&) = delete;

  /// Solve one trim. `warm` (a neighbouring trim of the same vehicle) seeds the solver. Throws
  /// std::invalid_argument for a bad spec; a trim whose equations have no solution is returned with
  /// converged = false and the solver's message.
  ForwardTrim Solve(const ForwardTrimSpec& spec, const ForwardTrim* warm = nullptr);
  /// The trim quantities of VTOL_SPEC §5 at (x, u): air data, thrusts, power, margins, the rules.
  ForwardTrim Evaluate(const ForwardTrimSpec& spec, const Vector12<double>& x, const InputVector<double>& u) const;

  /// C_L,max of the wing (VTOL_SPEC §5) and the angle where it occurs [rad].
  double lift_coefficient_max() const { return cl_max_; }
  double alpha_at_lift_max() const { return alpha_cl_max_; }
  /// The share of the weight the wing can carry at airspeed V [m/s] at the position p_NB_N (its
  /// altitude sets the ISA density): ½ρV²S C_L,max / (m g), 1 at the wing's stall speed. The wing
  /// matters where it reaches TrimRules::wing_weight_fraction.
  double WingCapacity(double airspeed, const Eigen::Vector3d& p_NB_N) const;

 private:
  struct Nlp;
  /// A start for the airplane trim from the lift and drag balance.
  TrimGuess AirplaneGuess(const ForwardTrimSpec& spec) const;
  /// A min-power or corridor trim by Ipopt, from `warm` or (nullptr) from the multicopter trim.
  ForwardTrim SolveByIpopt(const ForwardTrimSpec& spec, const ForwardTrim* warm);
  /// A cold corridor trim by continuation in δ_c from the min-power trim; `direct` (the failed direct
  /// solve) is returned if that fails too.
  ForwardTrim CorridorByContinuation(const ForwardTrimSpec& spec, ForwardTrim direct);
  /// The start of a cold min-power trim where the wing matters: the airplane trim, if it converges.
  std::optional<ForwardTrim> AirplaneStart(const ForwardTrimSpec& spec, bool wing_matters);
  /// Ipopt did not converge, or the result is not a trim.
  static bool SolverFailed(const ForwardTrim& t);
  /// One Ipopt solve from variables z0 (warm multipliers optional) with the rotors `stopped` held at 0,
  /// at most `max_iterations` iterations.
  ForwardTrim Attempt(const ForwardTrimSpec& spec, const Eigen::VectorXd& z0, const struct NlpMultipliers* warm,
                      const std::array<bool, 3>& stopped, int max_iterations);
  const Model<double>& model_;
  Model<AutoDiff16> ad_;
  double cl_max_ = 0, alpha_cl_max_ = 0;
  std::unique_ptr<Nlp> nlp_;  ///< the min-power problem and its Ipopt solver (built on first use)
};

/// One trim (ForwardTrimSolver(model).Solve(spec)).
ForwardTrim SolveForwardTrim(const Model<double>& model, const ForwardTrimSpec& spec);

}  // namespace tiltrotor
