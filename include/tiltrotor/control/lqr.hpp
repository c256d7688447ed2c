// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Linear-optimal and pole-placement design numerics (MATLAB / python-control conventions,
/// u = −K x): continuous and discrete algebraic Riccati equations with a cross term (SLICOT SB02MD,
/// falling back to SB02OD; residual checked), the integral-action augmentation, and robust MIMO pole
/// placement (Kautsky–Nichols–Van Dooren on Eigen, achieved eigenvalues verified). docs/control-lqr.md.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace tiltrotor {

/// The algorithm that solves a Riccati equation (requested, and recorded in RiccatiSolution).
enum class RiccatiSolver {
  /// Request only: the Hamiltonian Schur method when its result is accepted, else the generalized one.
  kAuto,
  /// SLICOT SB02MD (Laub): ordered real Schur form of the 2n×2n Hamiltonian (continuous) or
  /// symplectic (discrete) matrix, after removing N (A − BR⁻¹Nᵀ, Q − NR⁻¹Nᵀ, G = BR⁻¹Bᵀ with R
  /// Cholesky-factored). About twice as fast; Dare needs A − BR⁻¹Nᵀ invertible.
  kHamiltonianSchur,
  /// SLICOT SB02OD: ordered generalized Schur form of the (2n+m) extended pencil; never forms R⁻¹
  /// (as MATLAB/Octave lqr): the robust fallback.
  kGeneralizedSchur,
};

/// A Riccati design: gain, Riccati solution and closed-loop spectrum.
struct RiccatiSolution {
  Eigen::MatrixXd K;   ///< m×n gain of u = −K x
  Eigen::MatrixXd S;   ///< n×n stabilising solution (symmetric, ≥ 0)
  Eigen::VectorXcd E;  ///< n closed-loop eigenvalues eig(A − B K) (continuous [1/s] or discrete)
  double residual = 0; ///< relative Riccati residual ‖Res‖_F / (sum of the norms of its terms)
  double rcond = 0;    ///< the solver's reciprocal condition estimate of the system solved for S (U₁₁)
  RiccatiSolver solver = RiccatiSolver::kGeneralizedSchur;  ///< the algorithm that produced S (never kAuto)
  /// With RiccatiSolver::kAuto: why the Hamiltonian Schur result was not accepted and SB02OD ran
  /// ("" when it was accepted, or when another solver was requested). When SB02MD was rejected on
  /// rcond alone and SB02OD then failed, the SB02MD result is returned and this says so.
  std::string fallback_reason;
};

/// Largest relative Riccati residual Care/Dare accept.
inline constexpr double kRiccatiResidualTolerance = 1e-8;

/// RiccatiSolver::kAuto falls back to SB02OD when SB02MD's INFO ≠ 0, its closed loop is not stable,
/// its relative residual exceeds the caller's tolerance, or its reciprocal condition estimate of U₁₁
/// (S = U₂₁U₁₁⁻¹) is below this: S then carries errors up to ε/rcond ≳ 2e-10 relative, and on such
/// problems (a nearly uncontrollable unstable mode, ‖S‖ ≳ 1e6) SB02OD was measured 4–8× more
/// accurate (tests/unit/control/test_lqr.cpp). The hover model has rcond ≈ 3e-2. No test on cond(R):
/// with R = diag(1, 1e-10) SB02MD's residual was 3e-12 against SB02OD's 1.5e-8.
inline constexpr double kSchurMinRcond = 1e-6;

/// CARE (MATLAB lqr): AᵀS + SA − (SB + N) R⁻¹ (BᵀS + Nᵀ) + Q = 0, K = R⁻¹(BᵀS + Nᵀ).
/// N (n×m) may be empty (zero cross term). `solver` kAuto (default) tries SB02MD and falls back to
/// SB02OD (criteria: kSchurMinRcond); the result records which ran. Throws
/// std::invalid_argument for wrong sizes or non-finite entries, and std::runtime_error when: R is not
/// symmetric positive definite; [Q N; Nᵀ R] is not positive semidefinite (Q − N R⁻¹ Nᵀ ≱ 0); (A, B) is
/// not stabilisable (the uncontrollable unstable eigenvalues are listed); SB02OD fails (its INFO
/// explained; e.g. an unobservable mode of (Q, A) on the imaginary axis); the closed loop is not
/// stable; the relative residual exceeds `residual_tolerance`; or a forced kHamiltonianSchur is not
/// accepted (the reason is given).
RiccatiSolution Care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& N = {},
                     double residual_tolerance = kRiccatiResidualTolerance,
                     RiccatiSolver solver = RiccatiSolver::kAuto);

/// DARE (MATLAB dlqr): S = AᵀSA − (AᵀSB + N)(R + BᵀSB)⁻¹(BᵀSA + Nᵀ) + Q,
/// K = (R + BᵀSB)⁻¹(BᵀSA + Nᵀ); stable means |λ| < 1. Solvers and errors as for Care (SB02MD also
/// needs A − BR⁻¹Nᵀ invertible: a singular one, e.g. a pure delay, falls back to SB02OD).
RiccatiSolution Dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& N = {},
                     double residual_tolerance = kRiccatiResidualTolerance,
                     RiccatiSolver solver = RiccatiSolver::kAuto);

/// "SB02MD (Hamiltonian Schur)", "SB02OD (generalized Schur)" or "auto".
const char* RiccatiSolverName(RiccatiSolver solver);

/// The integral-augmented system for integral action on the outputs C_int x (k×n):
/// state [x; ξ] with ξ̇ = C_int x, A_a = [A 0; C_int 0], B_a = [B; 0]. A gain K_a = [K_x K_ξ] of
/// u = −K_a [x; ξ] regulates C_int x to zero with zero steady error under constant disturbances.
struct AugmentedSystem {
  Eigen::MatrixXd A;  ///< (n+k)×(n+k)
  Eigen::MatrixXd B;  ///< (n+k)×m
};
AugmentedSystem LqiAugment(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C_int);

/// A pole-placement design.
struct PolePlacement {
  Eigen::MatrixXd K;          ///< m×n gain, eig(A − B K) = the wanted poles
  Eigen::VectorXcd achieved;  ///< eig(A − B K), ordered to match the wanted poles
  double max_relative_error = 0;  ///< max |achieved − wanted| / max(|wanted|, 1)
  double eigenvector_condition = 0;  ///< cond₂ of the closed-loop eigenvector matrix X (robustness: small is good)
};

/// Relative tolerance PlacePoles accepts on each achieved eigenvalue.
inline constexpr double kPlacementTolerance = 1e-6;

struct PlaceOptions {
  double tolerance = kPlacementTolerance;  ///< relative error accepted on each achieved eigenvalue
  /// Optional n×n desired closed-loop eigenvectors, column j for poles[j] (e.g. those of an LQR
  /// design): each starting eigenvector is the projection of its column onto the admissible
  /// subspace (eigenstructure assignment). Empty: start from the subspaces' basis vectors.
  Eigen::MatrixXcd desired_eigenvectors;
  int max_sweeps = 100;  ///< KNV sweeps improving the conditioning of X (0: keep the starting vectors)
};

/// Robust MIMO pole placement (Kautsky, Nichols & Van Dooren 1985, method 0, as scipy.signal.place_poles'
/// "KNV0"; complex pairs handled by keeping conjugate eigenvectors): B = U [Z; 0] by QR, each
/// closed-loop eigenvector is chosen in its admissible subspace ker(U₁ᵀ(A − λI)) to keep the
/// eigenvector matrix X well conditioned, then K = Z⁻¹U₀ᵀ(A − XΛX⁻¹). Works for any m ≤ n
/// including the hover model's nine zero eigenvalues (where SLICOT SB01BD returns a useless gain,
/// NUMERICS.md). `poles` must be closed under conjugation; a pole may repeat at most rank(B) times.
/// Throws std::invalid_argument for bad sizes or poles, and std::runtime_error listing wanted and
/// achieved eigenvalues when any achieved one is off by more than options.tolerance, relative to
/// max(|λ_wanted|, 10⁻³ max|poles|).
PolePlacement PlacePoles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXcd& poles,
                         const PlaceOptions& options = {});

}  // namespace tiltrotor
