// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Shared pieces of the linear-optimal family (lqr, lqi, dlqr, place, lqr-scheduled; private to
/// src/control): the Bryson-style weight options, the design point (trim + exact 12-state
/// linearization of the controller's model) and the trim-relative state error. docs/control-lqr.md.
#include <string>

#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/control/controller.hpp"

namespace tiltrotor::controllers {

/// A state-feedback gain: one row per actuator channel, 12 columns (on the stack).
using GainMatrix = Eigen::Matrix<double, Eigen::Dynamic, 12, Eigen::ColMajor, kMaxInputs, 12>;

/// Q = diag(1/max_state²), R = diag(1/max_input²) and the cross term N, from the options
/// max_position_error_m, max_velocity_error_m_s, max_attitude_error_deg, max_rate_error_deg_s (3 each),
/// max_rotor_speed_change_rad_s (3), max_tilt_change_deg (2), max_elevon_change_deg (2; only for a
/// vehicle with elevons) and cross_weight (12 m numbers, N row by row in SI state × input units;
/// default 0), m = the number of actuator channels. Defaults fly configs/vehicles/tt1.yaml (docs/control-lqr.md).
/// Also position_error_limit_m: the position error the feedback sees is clipped to this norm
/// horizontally and vertically (large steps then fly at a bounded speed instead of saturating).
struct LqrWeights {
  Eigen::MatrixXd Q;  ///< 12×12
  Eigen::MatrixXd R;  ///< m×m
  Eigen::MatrixXd N;  ///< 12×m
  double position_error_limit = 2;  ///< [m]
};
LqrWeights ReadLqrWeights(const ControllerOptions& options, const ActuatorLayout& layout);

/// A trim of the controller's model and its exact Euler linearization there (heading ψ = 0).
struct DesignPoint {
  Vector12<double> x;      ///< trim state
  InputVector<double> u;   ///< trim input
  Matrix12d A;
  InputMatrix12d B;
};
/// Hover (SolveHoverTrim, ψ = 0) of setup.vehicle. With the option `design_model: thesis` (default
/// `full`) the design model is the thesis's: no rotor reaction torque and no rotor gyroscopics, so
/// its hover trim is the thesis's δ = 0 "hover" (docs/thesis-reproduction.md, "The thesis's
/// controllers, revisited"); the plant keeps its full model.
DesignPoint HoverDesignPoint(const ControllerSetup& setup, const ControllerOptions& options);
/// Level forward flight at `speed` [m/s] along ψ = 0 (SolveTrim with its default objective); throws TrimError.
DesignPoint ForwardFlightDesignPoint(const ControllerSetup& setup, double speed);
/// The design point at a given trim (x, u) of setup.vehicle: its exact Euler linearization.
DesignPoint LinearizedDesignPoint(const ControllerSetup& setup, const Vector12<double>& x, const InputVector<double>& u);

/// The state error x − x*(r) in the design frame: x* places the trim attitude (φ*, θ*) at the
/// reference (p_N, ψ, velocity v_B* = R(φ*, θ*, ψ)ᵀ v_N, Ω* = 0); the ψ error is wrapped to (−π, π]
/// and the position error is rotated into the reference-heading frame (Rz(ψ_ref)ᵀ Δp), which is
/// exactly the design at ψ_ref of a model linearized at ψ = 0 (yaw equivariance of the model).
/// The horizontal and the vertical position error are each clipped to `position_limit` [m].
Vector12<double> StateError(const Vector12<double>& x, const ReferenceSample& r, double phi_trim, double theta_trim,
                            double position_limit);

/// The reference's feed-forward for a linear design (A, B at a trim), the "state and input along the
/// reference": the offset of the attitude (φ, θ), the body rates and the inputs, at least cost in the
/// design's own weights (Σ Q_ii z_i² + Σ R_jj Δu_j²), whose linear-model derivative is the reference's:
/// the velocity rows give its acceleration (body axes at the trim attitude and the reference heading),
/// the Euler-angle rows its attitude rates (φ̇, θ̇ from its jerk through the same map, ψ̇ its heading
/// rate), the rate rows Ω̇ = 0. A setpoint (a = j = 0, ψ̇ = 0) has exactly none; the controllers then
/// act exactly as without it. The law becomes u = u* + Δu_ff − K (Δx − Δx_ff) (Offset::Error).
class ReferenceFeedForward {
 public:
  ReferenceFeedForward(const DesignPoint& p, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);
  struct Offset {
    Vector12<double> dx = Vector12<double>::Zero();  ///< φ, θ (6, 7) and body rates (9–11); the rest 0
    InputVector<double> du;
    /// Δx − Δx_ff: StateError about the trim attitude plus the offset (the body-axis velocity
    /// reference too), the rates less theirs.
    Vector12<double> Error(const Vector12<double>& x, const ReferenceSample& r, double phi_trim, double theta_trim,
                           double position_limit) const;
  };
  Offset At(const ReferenceSample& r) const;

 private:
  /// z = M b: z = [φ θ p q r Δu], b = [v̇_B (3), Euler rates (3), Ω̇ (3)].
  Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::ColMajor, 5 + kMaxInputs, 9> M_;
  double phi_, theta_;
  int m_;
};

/// Integral action on the position (x, y, z in the reference-heading frame) and the heading (lqi;
/// lqr-scheduled with `integral: on`). The gain [K_x K_ξ] is the CARE design on LqiAugment of a
/// design point, the integrals weighted by the options max_position_integral_m_s (3; default 2, 2, 1)
/// and max_yaw_integral_deg_s (default 40) as Bryson maxima.
using IntegralGain = Eigen::Matrix<double, Eigen::Dynamic, 16, Eigen::ColMajor, kMaxInputs, 16>;
/// The four integral maxima (SI) from the options.
Eigen::Vector4d ReadIntegralLimits(const ControllerOptions& options);
IntegralGain IntegralDesign(const DesignPoint& p, const LqrWeights& w, const Eigen::Vector4d& integral_limits);
/// The least damping ratio −Re λ / |λ| of the closed loop's eigenvalues faster than 1 rad/s when
/// u = u* − K (Δx, ξ) reaches the plant through the actuators' first-order lags (each channel's slower
/// time constant, ActuatorChannel::tau_up / tau_down; a channel without one as 0.1 ms): the design
/// model has no actuators, and a gain well damped without them can be poorly damped, or unstable,
/// with them. Negative: unstable. K has 12 columns (state feedback) or 16 (with the integrals of
/// IntegralDesign). 1 if no eigenvalue is faster than 1 rad/s.
double LaggedClosedLoopDamping(const DesignPoint& p, const IntegralGain& K, const ActuatorLayout& layout);
/// The four integrals ξ of the position and heading errors, with conditional-integration anti-windup:
/// they hold while the command is saturated; the horizontal (vertical) ones also while that
/// position error is clipped to position_limit.
class ErrorIntegrator {
 public:
  void Reset() { xi_.setZero(); }
  const Eigen::Vector4d& value() const { return xi_; }
  /// One control period of the StateError e at the measured state x and reference r.
  void Step(double period, const Vector12<double>& e, const Vector12<double>& x, const ReferenceSample& r,
            double position_limit, bool saturated);
  /// The heading the position errors are taken in turned by dpsi [rad]: the horizontal integrals turn
  /// with it the other way, so that what they have learnt stays the same vector in N.
  void TurnHeading(double dpsi);

 private:
  Eigen::Vector4d xi_ = Eigen::Vector4d::Zero();
};

/// u = u* + Δu_ff − K (Δx − Δx_ff) (Δx = StateError, the feed-forward of ReferenceFeedForward),
/// saturated (Controller::Saturate): lqr, dlqr, place.
class StateFeedback final : public Controller {
 public:
  StateFeedback(std::string name, const VehicleParams& vehicle, const GainMatrix& K, const DesignPoint& trim,
                const LqrWeights& weights);
  const GainMatrix& gain() const { return K_; }

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override {}
  InputVector<double> DoUpdate(double t, const Vector12<double>& x, const ReferenceSample& r) override;
  ActuatorLayout layout_;
  GainMatrix K_;
  InputVector<double> u_trim_;
  double phi_trim_, theta_trim_, position_limit_;
  ReferenceFeedForward ff_;
};

}  // namespace tiltrotor::controllers
