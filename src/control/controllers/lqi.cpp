// SPDX-License-Identifier: GPL-3.0-or-later
// lqi: LQR with integral action on the position (x, y, z in the reference-heading frame) and the
// heading, designed by CARE on LqiAugment of the exact hover linearization. Anti-windup by
// conditional integration: the integrators hold while the command is saturated or the position
// error is clipped (position_error_limit_m). docs/control-lqr.md.
#include "controllers.hpp"
#include "linear_feedback.hpp"

namespace tiltrotor::controllers {
namespace {

class Lqi final : public Controller {
 public:
  Lqi(const VehicleParams& vehicle, const IntegralGain& K, const DesignPoint& trim, double period, const LqrWeights& w)
      : Controller("lqi"), layout_(vehicle), K_(K), u_trim_(trim.u), phi_trim_(trim.x[6]), theta_trim_(trim.x[7]),
        period_(period), position_limit_(w.position_error_limit), ff_(trim, w.Q, w.R) {}

 private:
  void DoReset(double, const Vector12<double>&, const ReferenceSample&) override { xi_.Reset(); }
  InputVector<double> DoUpdate(double, const Vector12<double>& x, const ReferenceSample& r) override {
    const ReferenceFeedForward::Offset ff = ff_.At(r);
    const Vector12<double> e = ff.Error(x, r, phi_trim_, theta_trim_, position_limit_);
    const InputVector<double> u_raw = u_trim_ + ff.du - K_.leftCols<12>() * e - K_.rightCols<4>() * xi_.value();
    const InputVector<double> u = Saturate(layout_, u_raw);
    xi_.Step(period_, e, x, r, position_limit_, u != u_raw);
    return u;
  }
  ActuatorLayout layout_;
  IntegralGain K_;
  InputVector<double> u_trim_;
  double phi_trim_, theta_trim_, period_, position_limit_;
  ReferenceFeedForward ff_;
  ErrorIntegrator xi_;
};

}  // namespace

ControllerType LqiType() {
  return {"lqi", "LQR with integral action on position and heading (conditional-integration anti-windup)",
          [](const ControllerSetup& setup, const ControllerOptions& options) -> std::unique_ptr<Controller> {
            const LqrWeights w = ReadLqrWeights(options, ActuatorLayout(setup.vehicle));
            const Eigen::Vector4d limits = ReadIntegralLimits(options);
            const DesignPoint p = HoverDesignPoint(setup, options);
            return std::make_unique<Lqi>(setup.vehicle, IntegralDesign(p, w, limits), p, 1.0 / setup.rate, w);
          }};
}

}  // namespace tiltrotor::controllers
