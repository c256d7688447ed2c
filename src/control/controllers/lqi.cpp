// SPDX-License-Identifier: GPL-3.0-or-later
// lqi: LQR with integral action on the position (x, y, z in the reference-heading frame) and the
// heading, designed by CARE on LqiAugment of the exact hover linearization. Anti-windup by
// conditional integration: the integrators hold while the command is saturated or the position
// error is clipped (position_error_limit_m). docs/control-lqr.md.
#include <cmath>
#include <numbers>

#include "tiltrotor/control/lqr.hpp"

#include "controllers.hpp"
#include "linear_feedback.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::controllers {
namespace {

/// The LQI gain [K_x K_ξ]: one row per actuator channel, 12 state + 4 integral columns.
using LqiGain = Eigen::Matrix<double, Eigen::Dynamic, 16, Eigen::ColMajor, kMaxInputs, 16>;

class Lqi final : public Controller {
 public:
  Lqi(const VehicleParams& vehicle, const LqiGain& K, const DesignPoint& trim, double period, const LqrWeights& w)
      : Controller("lqi"), layout_(vehicle), K_(K), u_trim_(trim.u), phi_trim_(trim.x[6]), theta_trim_(trim.x[7]),
        period_(period), position_limit_(w.position_error_limit), ff_(trim, w.Q, w.R) {}

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override { xi_.setZero(); }
  InputVector<double> DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) override {
    const ReferenceFeedForward::Offset ff = ff_.At(r);
    const Vector12<double> e = ff.Error(x, r, phi_trim_, theta_trim_, position_limit_);
    const InputVector<double> u_raw = u_trim_ + ff.du - K_.leftCols<12>() * e - K_.rightCols<4>() * xi_;
    const InputVector<double> u = Saturate(layout_, u_raw);
    if (u == u_raw) {  // anti-windup: integrate only while unsaturated and the position error is not clipped
      const Eigen::Vector3d dp = x.head<3>() - r.p_N;
      if (dp.head<2>().norm() <= position_limit_) xi_.head<2>() += period_ * e.head<2>();
      if (std::abs(dp.z()) <= position_limit_) xi_[2] += period_ * e[2];
      xi_[3] += period_ * e[8];
    }
    return u;
  }
  ActuatorLayout layout_;
  LqiGain K_;
  InputVector<double> u_trim_;
  double phi_trim_, theta_trim_, period_, position_limit_;
  ReferenceFeedForward ff_;
  Eigen::Vector4d xi_ = Eigen::Vector4d::Zero();
};

}  // namespace

ControllerType LqiType() {
  return {"lqi", "LQR with integral action on position and heading (conditional-integration anti-windup)",
          [](const ControllerSetup& setup, const ControllerOptions& options) -> std::unique_ptr<Controller> {
            const ActuatorLayout layout(setup.vehicle);
            const LqrWeights w = ReadLqrWeights(options, layout);
            const std::vector<double> pi = options.Numbers("max_position_integral_m_s", 3, {2.0, 2.0, 1.0}, 1e-6, 1e6);
            const double yi = options.Number("max_yaw_integral_deg_s", 40.0, 1e-6, 1e6) * kDegToRad;
            const DesignPoint p = HoverDesignPoint(setup, options);
            Eigen::MatrixXd C = Eigen::MatrixXd::Zero(4, 12);
            C(0, 0) = C(1, 1) = C(2, 2) = C(3, 8) = 1;
            const AugmentedSystem a = LqiAugment(p.A, p.B, C);
            Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(16, 16), N = Eigen::MatrixXd::Zero(16, layout.size());
            Q.topLeftCorner(12, 12) = w.Q;
            for (int i = 0; i < 3; ++i) Q(12 + i, 12 + i) = 1 / (pi[static_cast<std::size_t>(i)] * pi[static_cast<std::size_t>(i)]);
            Q(15, 15) = 1 / (yi * yi);
            N.topRows(12) = w.N;
            const RiccatiSolution s = Care(a.A, a.B, Q, w.R, N);
            return std::make_unique<Lqi>(setup.vehicle, LqiGain(s.K), p, 1.0 / setup.rate, w);
          }};
}

}  // namespace tiltrotor::controllers
