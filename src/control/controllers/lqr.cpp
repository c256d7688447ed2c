// SPDX-License-Identifier: GPL-3.0-or-later
// lqr: continuous LQR (CARE) on the exact 12-state hover linearization of the controller's model,
// u = u* − K Δx about the hover trim placed at the reference. docs/control-lqr.md.
#include "tiltrotor/control/lqr.hpp"

#include "controllers.hpp"
#include "linear_feedback.hpp"

namespace tiltrotor::controllers {

ControllerType LqrType() {
  return {"lqr", "LQR (CARE) on the exact hover linearization, u = u* − K(x − x*)",
          [](const ControllerSetup& setup, const ControllerOptions& options) -> std::unique_ptr<Controller> {
            const LqrWeights w = ReadLqrWeights(options, ActuatorLayout(setup.vehicle));
            const DesignPoint p = HoverDesignPoint(setup, options);
            const RiccatiSolution s = Care(p.A, p.B, w.Q, w.R, w.N);
            return std::make_unique<StateFeedback>("lqr", setup.vehicle, GainMatrix(s.K), p, w);
          }};
}

}  // namespace tiltrotor::controllers
