// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Exact linearization of the 12-state Euler model by forward-mode automatic differentiation of the
/// same templated model the simulator uses: A = ∂f/∂x, B = ∂f/∂u at (x0, u0), u̇ = 0.
#include "tiltrotor/model/model.hpp"

namespace tiltrotor {

using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix12x5d = Eigen::Matrix<double, 12, 5>;

struct Linearization {
  Matrix12d A;
  Matrix12x5d B;
  Vector12<double> f0;  ///< f(x0, u0): the affine term (zero at an equilibrium)
};

/// A, B and f0 at (x0, u0) with wind w_N (held constant). The AD model must be built from the
/// same parameters as the double model (Model<AutoDiff17>(vehicle, env)).
Linearization Linearize(const Model<AutoDiff17>& model, const Vector12<double>& x0, const Vector5<double>& u0,
                        const Eigen::Vector3d& wind_N = Eigen::Vector3d::Zero());

}  // namespace tiltrotor
