// SPDX-License-Identifier: GPL-3.0-or-later
#include "linear_feedback.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::controllers {
namespace {

Eigen::VectorXd InverseSquares(const std::vector<double>& max, double scale) {
  Eigen::VectorXd w(static_cast<Eigen::Index>(max.size()));
  for (std::size_t i = 0; i < max.size(); ++i) w[static_cast<Eigen::Index>(i)] = 1.0 / (max[i] * scale * max[i] * scale);
  return w;
}

DesignPoint Linearized(const ControllerSetup& setup, const Vector12<double>& x, const InputVector<double>& u) {
  const Linearization lin = Linearize(Model<AutoDiff16>(setup.vehicle, setup.environment), x, u);
  return DesignPoint{x, u, lin.A, lin.B};
}

}  // namespace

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
  return Linearized(design, trim.x, trim.u);
}

DesignPoint ForwardFlightDesignPoint(const ControllerSetup& setup, double speed) {
  TrimSpec spec;
  spec.speed = speed;
  const TrimResult trim = SolveTrim(Model<double>(setup.vehicle, setup.environment), spec);
  return Linearized(setup, trim.x, trim.u);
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

StateFeedback::StateFeedback(std::string name, const VehicleParams& vehicle, const GainMatrix& K, const DesignPoint& trim,
                             double position_limit)
    : Controller(std::move(name)), layout_(vehicle), K_(K), u_trim_(trim.u), phi_trim_(trim.x[6]), theta_trim_(trim.x[7]),
      position_limit_(position_limit) {}

InputVector<double> StateFeedback::DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) {
  return Saturate(layout_, u_trim_ - K_ * StateError(x, r, phi_trim_, theta_trim_, position_limit_));
}

}  // namespace tiltrotor::controllers
