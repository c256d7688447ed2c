// SPDX-License-Identifier: GPL-3.0-or-later
// place: robust pole placement (PlacePoles, KNV) on the exact hover linearization, done in
// Bryson-scaled coordinates (x̃ = x / max_state, ũ = u / max_input: the same weight options as lqr),
// so the eigenvector conditioning KNV optimises weighs rad, m and rad/s alike. Default poles: the
// closed-loop spectrum of the lqr design with the same weights; the eigenvectors start from the
// LQR ones (eigenstructure assignment), with optional KNV sweeps. docs/control-lqr.md.
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "tiltrotor/control/lqr.hpp"

#include "controllers.hpp"
#include "linear_feedback.hpp"

namespace tiltrotor::controllers {

ControllerType PlaceType() {
  return {"place", "pole placement (robust KNV, Bryson-scaled) on the exact hover linearization",
          [](const ControllerSetup& setup, const ControllerOptions& options) -> std::unique_ptr<Controller> {
            const LqrWeights w = ReadLqrWeights(options, ActuatorLayout(setup.vehicle));
            const DesignPoint p = HoverDesignPoint(setup, options);
            const RiccatiSolution lqr = Care(p.A, p.B, w.Q, w.R, w.N);
            const Eigen::VectorXcd& lqr_poles = lqr.E;
            std::vector<double> re(12), im(12);
            for (int i = 0; i < 12; ++i) {
              re[static_cast<std::size_t>(i)] = lqr_poles[i].real();
              im[static_cast<std::size_t>(i)] = lqr_poles[i].imag();
            }
            re = options.Numbers("poles_real_1_s", 12, re, -1e6, -1e-6);
            im = options.Numbers("poles_imag_1_s", 12, im, -1e6, 1e6);
            Eigen::VectorXcd poles(12);
            for (int i = 0; i < 12; ++i) poles[i] = {re[static_cast<std::size_t>(i)], im[static_cast<std::size_t>(i)]};
            const Eigen::VectorXd sx = w.Q.diagonal().cwiseSqrt().cwiseInverse();  // max state deviations
            const Eigen::VectorXd su = w.R.diagonal().cwiseSqrt().cwiseInverse();  // max input deviations
            const Eigen::MatrixXd A_s = sx.cwiseInverse().asDiagonal() * p.A * sx.asDiagonal();
            const Eigen::MatrixXd B_s = sx.cwiseInverse().asDiagonal() * p.B * su.asDiagonal();
            // Desired eigenvectors: those of the LQR closed loop (scaled), each wanted pole taking
            // the eigenvector of the nearest LQR pole; KNV sweeps (robust conditioning) on request.
            Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es((A_s - B_s * (su.cwiseInverse().asDiagonal() * lqr.K * sx.asDiagonal())).cast<std::complex<double>>());
            PlaceOptions po;
            po.max_sweeps = static_cast<int>(options.Number("knv_sweeps", 0, 0, 1000));
            po.desired_eigenvectors.resize(12, 12);
            std::vector<bool> taken(12, false);  // one-to-one, nearest first
            for (int j = 0; j < 12; ++j) {
              int best = -1;
              for (int i = 0; i < 12; ++i)
                if (!taken[static_cast<std::size_t>(i)] &&
                    (best < 0 || std::abs(es.eigenvalues()[i] - poles[j]) < std::abs(es.eigenvalues()[best] - poles[j])))
                  best = i;
              taken[static_cast<std::size_t>(best)] = true;
              po.desired_eigenvectors.col(j) = es.eigenvectors().col(best);
            }
            // Channels that do not act at the design point (the elevons in hover: their columns of B
            // are zero) make B rank-deficient. Then the poles are placed with the inputs B_s V_r that
            // span B's column space (V_r: the right singular vectors of B_s's nonzero singular
            // values) and mapped back, K_s = V_r K_r: no gain on what does nothing.
            const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B_s, Eigen::ComputeThinV);
            const bool deficient = svd.rank() < B_s.cols();
            const Eigen::MatrixXd V_r = svd.matrixV().leftCols(svd.rank());
            PolePlacement pp;
            try {
              pp = PlacePoles(A_s, deficient ? Eigen::MatrixXd(B_s * V_r) : B_s, poles, po);
            } catch (const std::invalid_argument& e) {
              throw ParameterError("poles_real_1_s", fmt::format("poles_real_1_s/poles_imag_1_s: {}", e.what()));
            }
            const Eigen::MatrixXd K_s = deficient ? Eigen::MatrixXd(V_r * pp.K) : pp.K;
            const GainMatrix K = su.asDiagonal() * K_s * sx.cwiseInverse().asDiagonal();
            return std::make_unique<StateFeedback>("place", setup.vehicle, K, p, w);
          }};
}

}  // namespace tiltrotor::controllers
