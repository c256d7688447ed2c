// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Discretization (MODEL_SPEC §8): ZOH of an LTI pair via one augmented matrix exponential (Van
/// Loan), and the successive-linearization ("exponential Euler") step x⁺ = x + Γ f, Γ = ∫₀ᵀ e^{Aτ}dτ.
#include "tiltrotor/analysis/linearize.hpp"

namespace tiltrotor {

struct DiscreteLti {
  Eigen::MatrixXd A_d;  ///< e^{AT}
  Eigen::MatrixXd B_d;  ///< (∫₀ᵀ e^{Aτ}dτ) B
};

/// ZOH: expm([[A, B], [0, 0]] T) = [[A_d, B_d], [0, I]] (thesis [70]–[71] corrected).
DiscreteLti ZeroOrderHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T);

/// Γ = ∫₀ᵀ e^{Aτ}dτ (n×n), from the same augmented exponential with B = I.
Eigen::MatrixXd IntegratedExponential(const Eigen::MatrixXd& A, double T);

/// One exponential-Euler step of the 12-state model with u held: x⁺ = x + Γ(A_k) f(x_k, u_k),
/// computed as one (n+1)×(n+1) exponential of [[A_k, f_k], [0, 0]] T. Exact for affine systems.
Vector12<double> ExponentialEulerStep(const Model<AutoDiff17>& model, const Vector12<double>& x,
                                      const Vector5<double>& u, double T,
                                      const Eigen::Vector3d& wind_N = Eigen::Vector3d::Zero());

}  // namespace tiltrotor
