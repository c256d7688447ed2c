// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Discretization (MODEL_SPEC §8): ZOH of an LTI pair via one augmented matrix exponential (Van
/// Loan), the bilinear (Tustin) map with optional prewarping, and the successive-linearization
/// ("exponential Euler") step x⁺ = x + Γ f, Γ = ∫₀ᵀ e^{Aτ}dτ.
#include "tiltrotor/analysis/linearize.hpp"

namespace tiltrotor {

/// A discrete-time pair x⁺ = A_d x + B_d u (the ZOH leaves C and D unchanged).
struct DiscreteLti {
  Eigen::MatrixXd A_d;  ///< e^{AT}
  Eigen::MatrixXd B_d;  ///< (∫₀ᵀ e^{Aτ}dτ) B
};

/// ZOH: expm([[A, B], [0, 0]] T) = [[A_d, B_d], [0, I]] (thesis [70]–[71] corrected). T [s] > 0.
/// Throws std::invalid_argument for a non-square A, mismatched B or a T that is not finite and > 0.
DiscreteLti ZeroOrderHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T);

/// Γ = ∫₀ᵀ e^{Aτ}dτ (n×n), from the same augmented exponential with B = I.
Eigen::MatrixXd IntegratedExponential(const Eigen::MatrixXd& A, double T);

/// A discrete-time state-space model x⁺ = A_d x + B_d u, y = C_d x + D_d u with sample time T [s].
struct DiscreteStateSpace {
  Eigen::MatrixXd A_d, B_d, C_d, D_d;
  double T = 0;
};

/// Tustin (bilinear) discretization s = β (z − 1)/(z + 1), β = 2/T, or with prewarping at
/// ω₀ = `prewarp_rad_s` > 0, β = ω₀ / tan(ω₀T/2), so the frequency response matches exactly at ω₀
/// (requires ω₀ < π/T). Computed by SLICOT AB04MD (TYPE = 'C', α = 1), the routine and realization
/// Octave's c2d(sys, T, 'tustin' | 'prewarp') uses:
///   A_d = (βI − A)⁻¹(βI + A),  B_d = √(2β)(βI − A)⁻¹B,  C_d = √(2β) C(βI − A)⁻¹,  D_d = D + C(βI − A)⁻¹B.
/// The transfer function is the bilinear image of the continuous one; the discrete state is a
/// scaled coordinate (B_d and C_d share the √(2β) = √(4/T) factor), not x itself.
/// Throws std::invalid_argument for bad dimensions, T or ω₀, and std::runtime_error if βI − A is
/// singular (A has the eigenvalue β).
DiscreteStateSpace Tustin(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                          const Eigen::MatrixXd& D, double T, double prewarp_rad_s = 0);

/// One exponential-Euler step of the 12-state model with u held: x⁺ = x + Γ(A_k) f(x_k, u_k),
/// computed as one (n+1)×(n+1) exponential of [[A_k, f_k], [0, 0]] T. Exact for affine systems.
Vector12<double> ExponentialEulerStep(const Model<AutoDiff16>& model, const Vector12<double>& x,
                                      const InputVector<double>& u, double T,
                                      const Eigen::Vector3d& wind_N = Eigen::Vector3d::Zero());

}  // namespace tiltrotor
