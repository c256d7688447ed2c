// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Exact linearization by forward-mode automatic differentiation of the same templated model the
/// simulator uses (issue "Analysis" §2–§3, MODEL_SPEC §6, thesis [64]–[69] with the Jacobians taken at
/// the stated point). The inputs are the vehicle's m actuator channels (Model::layout(): m = 5 for
/// [ω_l ω_r ω_b δ_l δ_r], 7 with the elevons [η_l η_r]). Two state forms:
///  * the thesis's 12-state Euler form x = [x y z u v w φ θ ψ p q r] with inputs u = the actual
///    actuator positions and u̇ = 0 (the default);
///  * the (12 + m)-state actuator form [x; u] with inputs = the commanded positions
///    (MODEL_SPEC §2 option (a)), whose u̇ = ActuatorDynamics::Rates(u, cmd) feeds the gyroscopic terms.
/// Derivatives are exact forward-mode AD in passes of 16 directions (math/types.hpp).
/// Any point may be used, an equilibrium or not: the affine term f0 = f(x0, u0) is reported, so
/// ẋ ≈ f0 + A (x − x0) + B (u − u0) and y ≈ y0 + C (x − x0) + D (u − u0). ψ is not wrapped.
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/model/model.hpp"

namespace tiltrotor {

using Matrix12d = Eigen::Matrix<double, 12, 12>;

/// The bare 12-state Jacobians (no names, on the stack: the hot path of ExponentialEulerStep).
struct Linearization {
  Matrix12d A;          ///< ∂f/∂x at (x0, u0)
  InputMatrix12d B;     ///< ∂f/∂u at (x0, u0), 12 × m
  Vector12<double> f0;  ///< f(x0, u0): the affine term (zero at an equilibrium)
};

/// A, B and f0 of the 12-state Euler form at (x0, u0), u̇ = 0, with wind w_N [m/s] (held constant).
/// The AD model must be built from the same parameters as the double model (Model<AutoDiff16>(vehicle, env)).
/// u0 has one value per actuator channel (std::invalid_argument otherwise).
Linearization Linearize(const Model<AutoDiff16>& model, const Vector12<double>& x0, const InputVector<double>& u0,
                        const Eigen::Vector3d& wind_N = Eigen::Vector3d::Zero());

/// Which state vector a LinearModel uses.
enum class LinearForm {
  kEuler,     ///< 12 states x; inputs = actual actuator positions u, u̇ = 0 (MODEL_SPEC §2, §6)
  kActuator,  ///< 12 + m states [x; u]; inputs = commanded actuator positions (MODEL_SPEC §2 option (a))
};
/// "euler" or "actuator" (the CLI's --form values and the JSON "form" key).
const char* ToString(LinearForm form);

/// Names of the selectable output sets, in the order of the table in docs/linearize.md:
///  * "state"            every state (C = I, D = 0): 12 or 12 + m outputs, named like the states;
///  * "altitude"         h = h_origin − z [m] (MODEL_SPEC §1; h_origin = EnvironmentParams::origin_altitude);
///  * "velocity_N"       v_NB_N = R_NB v_NB_B [m/s] (K1), outputs v_NB_{x,y,z}_N;
///  * "airspeed_B"       v_WB_B = v_NB_B − R_NBᵀ w_N [m/s] (§3.5), outputs v_WB_{x,y,z}_B;
///  * "euler"            φ, θ, ψ [rad];
///  * "rates"            p, q, r [rad/s];
///  * "specific_force_B" accelerometer reading (F − F_g)/m = V̇ + Ω × V − g R_NBᵀ e_z [m/s²] (N1), outputs
///                       specific_force_{x,y,z}_B (g is subtracted only if the gravity component is on).
const std::vector<std::string_view>& OutputSetNames();

/// A linear(ized) model with the names and SI units of its states, inputs and outputs.
/// Units are plain strings: "m", "m/s", "m/s^2", "rad", "rad/s".
struct LinearModel {
  LinearForm form = LinearForm::kEuler;
  Eigen::MatrixXd A;   ///< ∂f/∂x (n×n)
  Eigen::MatrixXd B;   ///< ∂f/∂u (n×m)
  Eigen::MatrixXd C;   ///< ∂y/∂x (p×n)
  Eigen::MatrixXd D;   ///< ∂y/∂u (p×m)
  Eigen::VectorXd f0;  ///< f(x0, u0) [state units per s]; zero at an equilibrium
  Eigen::VectorXd y0;  ///< y(x0, u0) [output units]
  Eigen::VectorXd x0;  ///< the state of the linearization point (n)
  Eigen::VectorXd u0;  ///< the input of the linearization point (m)
  std::vector<std::string> state_names, state_units;    ///< n each
  std::vector<std::string> input_names, input_units;    ///< m each
  std::vector<std::string> output_names, output_units;  ///< p each
};

/// The 12-state Euler form at (x0, u0) with u̇ = 0 and wind w_N: 10 + m AD directions (f does not depend
/// on x, y), one AutoDiff16 pass for the five-input vehicle, two with elevons.
/// `outputs` lists output-set names (OutputSetNames()); their C, D rows are stacked in that order.
/// Throws std::invalid_argument for an unknown or repeated output set, a non-finite point, or a
/// point where the Jacobian is not finite (θ = ±90°, where W(Φ) of (K2) is singular).
LinearModel LinearizeEuler(const Model<AutoDiff16>& model, const Vector12<double>& x0, const InputVector<double>& u0,
                           const std::vector<std::string>& outputs = {"state"},
                           const Eigen::Vector3d& wind_N = Eigen::Vector3d::Zero());

/// The (12 + m)-state actuator form at state [x0; u0] (u0: actual actuator positions) and command cmd0:
/// the Jacobian of [f(x, u, u̇); u̇], u̇ = ActuatorDynamics::Rates(u, cmd), over 10 + 2m directions.
/// The gyroscopic spin-up and tilt-rate terms (R4) enter through u̇, so B ≠ 0 in the rigid-body rows.
/// Non-smooth actuator laws: the Jacobian is that of the branch active at the point. At cmd = u
/// (every equilibrium) that is the small-signal branch: the tilt rate limit is inactive, and the
/// motor lag uses τ_down, the simulator's branch for cmd ≤ ω (τ_up applies only for cmd > ω).
/// cmd0 must lie in the actuator ranges (ActuatorChannel::min, max): outside, the simulator
/// saturates the command and the model has no input there (std::invalid_argument).
/// Other errors as for LinearizeEuler.
LinearModel LinearizeActuator(const Model<AutoDiff16>& model, const Vector12<double>& x0, const InputVector<double>& u0,
                              const InputVector<double>& cmd0, const std::vector<std::string>& outputs = {"state"},
                              const Eigen::Vector3d& wind_N = Eigen::Vector3d::Zero());

/// The values y(x, u, u̇) of the output sets `outputs` with the double model, as LinearModel::y0
/// stacks them ("state" gives x for kEuler and [x; u] for kActuator). For finite-difference checks
/// and for logging outputs of simulations. Throws std::invalid_argument for unknown names.
Eigen::VectorXd EvaluateOutputs(const Model<double>& model, LinearForm form, const Vector12<double>& x,
                                const InputVector<double>& u, const InputVector<double>& u_dot,
                                const std::vector<std::string>& outputs,
                                const Eigen::Vector3d& wind_N = Eigen::Vector3d::Zero());

}  // namespace tiltrotor
