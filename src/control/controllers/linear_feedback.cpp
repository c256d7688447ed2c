// SPDX-License-Identifier: GPL-3.0-or-later
#include "linear_feedback.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/control/lqr.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::controllers {
namespace {

Eigen::VectorXd InverseSquares(const std::vector<double>& max, double scale) {
  Eigen::VectorXd w(static_cast<Eigen::Index>(max.size()));
  for (std::size_t i = 0; i < max.size(); ++i) w[static_cast<Eigen::Index>(i)] = 1.0 / (max[i] * scale * max[i] * scale);
  return w;
}

}  // namespace

DesignPoint LinearizedDesignPoint(const ControllerSetup& setup, const Vector12<double>& x, const InputVector<double>& u) {
  const Linearization lin = Linearize(Model<AutoDiff16>(setup.vehicle, setup.environment), x, u);
  return DesignPoint{x, u, lin.A, lin.B};
}

LqrWeights ReadLqrWeights(const ControllerOptions& o, const ActuatorLayout& layout) {
  const int m = layout.size();
  Eigen::VectorXd q(12), r(m);
  q << InverseSquares(o.Numbers("max_position_error_m", 3, {1.0, 1.0, 0.5}, 1e-6, 1e6), 1),
      InverseSquares(o.Numbers("max_velocity_error_m_s", 3, {1.0, 1.0, 0.5}, 1e-6, 1e6), 1),
      InverseSquares(o.Numbers("max_attitude_error_deg", 3, {10.0, 10.0, 20.0}, 1e-6, 1e6), kDegToRad),
      InverseSquares(o.Numbers("max_rate_error_deg_s", 3, {60.0, 60.0, 60.0}, 1e-6, 1e6), kDegToRad);
  r.head(5) << InverseSquares(o.Numbers("max_rotor_speed_change_rad_s", 3, {150.0, 150.0, 150.0}, 1e-6, 1e6), 1),
      InverseSquares(o.Numbers("max_tilt_change_deg", 2, {15.0, 15.0}, 1e-6, 1e6), kDegToRad);
  if (layout.num_surfaces() > 0)
    r.tail(layout.num_surfaces()) = InverseSquares(
        o.Numbers("max_elevon_change_deg", static_cast<std::size_t>(layout.num_surfaces()),
                  std::vector<double>(static_cast<std::size_t>(layout.num_surfaces()), 10.0), 1e-6, 1e6),
        kDegToRad);
  const std::size_t n_cross = static_cast<std::size_t>(12 * m);
  const std::vector<double> n = o.Numbers("cross_weight", n_cross, std::vector<double>(n_cross, 0.0));
  LqrWeights w{q.asDiagonal(), r.asDiagonal(), Eigen::MatrixXd(12, m),
               o.Number("position_error_limit_m", 2.0, 1e-3, 1e6)};
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < m; ++j) w.N(i, j) = n[static_cast<std::size_t>(m * i + j)];
  return w;
}

DesignPoint HoverDesignPoint(const ControllerSetup& setup, const ControllerOptions& options) {
  ControllerSetup design = setup;
  if (options.Choice("design_model", {"full", "thesis"}, "full") == "thesis") {
    design.vehicle.components.Set("rotor_reaction", false);
    design.vehicle.components.Set("rotor_gyroscopic", false);
  }
  const HoverTrim trim = SolveHoverTrim(Model<double>(design.vehicle, design.environment));
  return LinearizedDesignPoint(design, trim.x, trim.u);
}

DesignPoint ForwardFlightDesignPoint(const ControllerSetup& setup, double speed) {
  TrimSpec spec;
  spec.speed = speed;
  const TrimResult trim = SolveTrim(Model<double>(setup.vehicle, setup.environment), spec);
  return LinearizedDesignPoint(setup, trim.x, trim.u);
}

Vector12<double> StateError(const Vector12<double>& x, const ReferenceSample& r, double phi_trim, double theta_trim,
                            double position_limit) {
  const double c = std::cos(r.psi), s = std::sin(r.psi);
  Eigen::Vector3d dp = x.head<3>() - r.p_N;
  const double h = dp.head<2>().norm();
  if (h > position_limit) dp.head<2>() *= position_limit / h;
  dp.z() = std::clamp(dp.z(), -position_limit, position_limit);
  const Eigen::Vector3d v_B = r.v_N.isZero(0) ? Eigen::Vector3d::Zero()  // a setpoint: no rotation needed
                                              : Eigen::Vector3d(RotationFromEuler(phi_trim, theta_trim, r.psi).transpose() * r.v_N);
  Vector12<double> e;
  e << c * dp.x() + s * dp.y(), -s * dp.x() + c * dp.y(), dp.z(), x.segment<3>(3) - v_B, x[6] - phi_trim,
      x[7] - theta_trim, WrapAngle(x[8] - r.psi), x.tail<3>();
  return e;
}

ReferenceFeedForward::ReferenceFeedForward(const DesignPoint& p, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R)
    : phi_(p.x[6]), theta_(p.x[7]), m_(static_cast<int>(p.B.cols())) {
  // The unknowns: φ, θ, p, q, r (state columns 6, 7, 9, 10, 11) and the m inputs; the constraints:
  // the model rows of v̇ (3–5), of the Euler rates (6–8) and of Ω̇ (9–11).
  constexpr int kCols[] = {6, 7, 9, 10, 11};
  const int n = 5 + m_;
  Eigen::MatrixXd C(9, n);
  Eigen::VectorXd w_inv(n);
  for (int r = 0; r < 9; ++r) {
    for (int c = 0; c < 5; ++c) C(r, c) = p.A(3 + r, kCols[c]);
    for (int j = 0; j < m_; ++j) C(r, 5 + j) = p.B(3 + r, j);
  }
  for (int c = 0; c < 5; ++c) w_inv[c] = 1 / Q(kCols[c], kCols[c]);
  for (int j = 0; j < m_; ++j) w_inv[5 + j] = 1 / R(j, j);
  // Least cost subject to C z = b: z = W⁻¹ Cᵀ (C W⁻¹ Cᵀ)⁺ b (the pseudo-inverse: a reference the
  // vehicle cannot follow in some direction gets the least-squares offset).
  const Eigen::MatrixXd WC = w_inv.asDiagonal() * C.transpose();
  M_ = WC * (C * WC).completeOrthogonalDecomposition().pseudoInverse();
}

ReferenceFeedForward::Offset ReferenceFeedForward::At(const ReferenceSample& r) const {
  Offset o;
  o.du = InputVector<double>::Zero(m_);
  if (r.a_N.isZero(0) && r.j_N.isZero(0) && r.psi_rate == 0) return o;  // a setpoint: exactly none
  const Eigen::Matrix3d Rt = RotationFromEuler(phi_, theta_, r.psi).transpose();
  Eigen::Matrix<double, 9, 1> b = Eigen::Matrix<double, 9, 1>::Zero();
  b.head<3>() = Rt * r.j_N;  // first the attitude rates: the attitude's response to the jerk
  const Eigen::Vector2d att_rate = (M_ * b).head<2>();
  b.head<3>() = Rt * r.a_N;
  b.segment<3>(3) << att_rate, r.psi_rate;
  const Eigen::VectorXd z = M_ * b;
  o.dx[6] = z[0];
  o.dx[7] = z[1];
  o.dx.tail<3>() = z.segment<3>(2);
  o.du = z.tail(m_);
  return o;
}

Vector12<double> ReferenceFeedForward::Offset::Error(const Vector12<double>& x, const ReferenceSample& r, double phi_trim,
                                                     double theta_trim, double position_limit) const {
  // The reference attitude is the trim's plus the offset, also for the body-axis velocity reference.
  Vector12<double> e = StateError(x, r, phi_trim + dx[6], theta_trim + dx[7], position_limit);
  e.tail<3>() -= dx.tail<3>();
  return e;
}

StateFeedback::StateFeedback(std::string name, const VehicleParams& vehicle, const GainMatrix& K, const DesignPoint& trim,
                             const LqrWeights& weights)
    : Controller(std::move(name)), layout_(vehicle), K_(K), u_trim_(trim.u), phi_trim_(trim.x[6]), theta_trim_(trim.x[7]),
      position_limit_(weights.position_error_limit), ff_(trim, weights.Q, weights.R) {}

InputVector<double> StateFeedback::DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) {
  const ReferenceFeedForward::Offset ff = ff_.At(r);
  return Saturate(layout_, u_trim_ + ff.du - K_ * ff.Error(x, r, phi_trim_, theta_trim_, position_limit_));
}

Eigen::Vector4d ReadIntegralLimits(const ControllerOptions& options) {
  const std::vector<double> pi = options.Numbers("max_position_integral_m_s", 3, {2.0, 2.0, 1.0}, 1e-6, 1e6);
  return {pi[0], pi[1], pi[2], options.Number("max_yaw_integral_deg_s", 40.0, 1e-6, 1e6) * kDegToRad};
}

namespace {
/// The integrals' outputs (ErrorIntegrator): x, y, z and ψ.
AugmentedSystem IntegralAugment(const DesignPoint& p) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(4, 12);
  C(0, 0) = C(1, 1) = C(2, 2) = C(3, 8) = 1;
  return LqiAugment(p.A, p.B, C);
}
}  // namespace

IntegralGain IntegralDesign(const DesignPoint& p, const LqrWeights& w, const Eigen::Vector4d& integral_limits) {
  const AugmentedSystem a = IntegralAugment(p);
  const Eigen::Index m = p.B.cols();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(16, 16), N = Eigen::MatrixXd::Zero(16, m);
  Q.topLeftCorner(12, 12) = w.Q;
  for (int i = 0; i < 4; ++i) Q(12 + i, 12 + i) = 1 / (integral_limits[i] * integral_limits[i]);
  N.topRows(12) = w.N;
  return IntegralGain(Care(a.A, a.B, Q, w.R, N).K);
}

double LaggedClosedLoopDamping(const DesignPoint& p, const IntegralGain& K, const ActuatorLayout& layout) {
  const AugmentedSystem a = K.rightCols<4>().isZero() ? AugmentedSystem{p.A, p.B} : IntegralAugment(p);
  const Eigen::Index n = a.A.rows(), m = a.B.cols();
  // z = (Δx, ξ, Δa): ż = [A B; −T⁻¹K −T⁻¹] z, T the lags (an ideal channel: 0.1 ms, which is one).
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = a.A;
  M.topRightCorner(n, m) = a.B;
  for (Eigen::Index i = 0; i < m; ++i) {
    const ActuatorChannel& c = layout[static_cast<int>(i)];
    const double tau = std::max({c.tau_up, c.tau_down, 1e-4});
    M.block(n + i, 0, 1, n) = -K.row(i).leftCols(n) / tau;
    M(n + i, n + i) = -1 / tau;
  }
  double least = 1;
  for (const std::complex<double>& l : Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues())
    if (std::abs(l) > 1) least = std::min(least, -l.real() / std::abs(l));
  return least;
}

void ErrorIntegrator::Step(double period, const Vector12<double>& e, const Vector12<double>& x,
                           const ReferenceSample& r, double position_limit, bool saturated) {
  if (saturated) return;
  const Eigen::Vector3d dp = x.head<3>() - r.p_N;
  if (dp.head<2>().norm() <= position_limit) xi_.head<2>() += period * e.head<2>();
  if (std::abs(dp.z()) <= position_limit) xi_[2] += period * e[2];
  xi_[3] += period * e[8];
}

void ErrorIntegrator::TurnHeading(double dpsi) {
  const double c = std::cos(dpsi), s = std::sin(dpsi);
  xi_.head<2>() = Eigen::Vector2d(c * xi_[0] + s * xi_[1], -s * xi_[0] + c * xi_[1]);
}

}  // namespace tiltrotor::controllers
