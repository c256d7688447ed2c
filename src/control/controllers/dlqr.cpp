// SPDX-License-Identifier: GPL-3.0-or-later
// dlqr: discrete LQR (DARE) on the ZOH discretization, at the control period, of the exact hover
// linearization; weights are the continuous ones times the period. docs/control-lqr.md.
#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/control/lqr.hpp"

#include "controllers.hpp"
#include "linear_feedback.hpp"

namespace tiltrotor::controllers {

ControllerType DlqrType() {
  return {"dlqr", "discrete LQR (DARE) on the ZOH hover model at the control rate",
          [](const ControllerSetup& setup, const ControllerOptions& options) -> std::unique_ptr<Controller> {
            const LqrWeights w = ReadLqrWeights(options, ActuatorLayout(setup.vehicle));
            const DesignPoint p = HoverDesignPoint(setup, options);
            const double T = 1.0 / setup.rate;
            const DiscreteLti d = ZeroOrderHold(p.A, p.B, T);
            const RiccatiSolution s = Dare(d.A_d, d.B_d, w.Q * T, w.R * T, w.N * T);
            return std::make_unique<StateFeedback>("dlqr", setup.vehicle, GainMatrix(s.K), p, w);
          }};
}

}  // namespace tiltrotor::controllers
