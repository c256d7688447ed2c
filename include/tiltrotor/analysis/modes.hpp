// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Modes of a linear model ẋ = A x (issue "Analysis" §4, MODEL_SPEC §6): eigenvalues, natural
/// frequency, damping, time constant, and state participation factors (which states each mode moves).
///
/// Participation factors (Pérez-Arriaga, Verghese, Schweppe 1982): for a simple eigenvalue λ_i with
/// right eigenvector v_i and left eigenvector w_i (w_i A = λ_i w_i), p_ki = |v_ki w_ik|, normalised
/// here so that Σ_k p_ki = 1. v_ki w_ik is the k-th diagonal entry of the spectral projector
/// P_i = v_i w_i / (w_i v_i), and that is how it is computed: A is block-diagonalized by
/// well-conditioned similarities (Bavely–Stewart, SLICOT MB03RD on the LAPACK real Schur form of the
/// balanced A), A X = X T with T block diagonal, and the projector of block c is X_c Y_c (Y = X⁻¹).
/// This extends to eigenvalues that cannot be separated: a repeated or defective eigenvalue (the hover
/// model has ten eigenvalues at 0 in integrator chains, where the eigenvector matrix is singular and
/// V⁻¹ is meaningless) becomes one "cluster" mode whose participation is |diag(P_c)| normalised, the
/// share of each state in the cluster's invariant subspace (Σ_k diag(P_c)_k = trace P_c = its
/// dimension). Participation factors are invariant under diagonal state scaling (units), so the
/// balancing does not change them.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace tiltrotor {

/// PMAX of MB03RD: the largest entry allowed in each elementary block-diagonalizing transformation
/// (their condition numbers are about PMAX²). Eigenvalues that cannot be separated within it are
/// merged into one cluster. 10³ is the value of SLICOT's own example.
inline constexpr double kModalPmax = 1e3;

/// Share of a mode above which a state is listed as dominant by DominantStates (5 %: a cluster of
/// ten equally shared states, 10 % each, lists all ten).
inline constexpr double kDominantShare = 0.05;

enum class ModeKind {
  kReal,         ///< one real eigenvalue (a 1×1 block)
  kOscillatory,  ///< a complex-conjugate pair (a 2×2 block), reported once
  kCluster,      ///< eigenvalues that no well-conditioned similarity separates (repeated/defective)
};
/// "real", "oscillatory", "cluster" (the JSON "kind" values).
const char* ToString(ModeKind kind);

/// One mode: a diagonal block of the block-diagonalized A.
struct Mode {
  ModeKind kind = ModeKind::kReal;
  /// λ [1/s]: the real eigenvalue; for a pair the member with Im λ > 0; for a cluster the member
  /// with the largest real part (the one that governs its long-term behaviour).
  std::complex<double> eigenvalue;
  std::vector<std::complex<double>> eigenvalues;  ///< all members: 1, both of a pair, or the cluster's
  int dimension = 1;                              ///< real dimension of the invariant subspace
  double natural_frequency = 0;  ///< ω_n = |λ| [rad/s]
  double damping_ratio = 0;      ///< ζ = −Re λ / |λ| (1 for a stable real mode); NaN when λ = 0
  /// τ = −1/Re λ [s]: > 0 decays by e in τ, < 0 grows by e in |τ|; +∞ when Re λ = 0.
  double time_constant = 0;
  Eigen::VectorXd participation;  ///< p_k ≥ 0 for each state k, Σ_k p_k = 1
};

struct ModalAnalysis {
  std::vector<Mode> modes;  ///< least stable first (Re λ descending), then by ω_n
  std::vector<std::complex<double>> eigenvalues;  ///< all n eigenvalues [1/s], Re descending, then Im descending
  /// cond₂(X) of the block-diagonalizing transformation of the balanced A (for distinct eigenvalues
  /// the eigenvector matrix): large values mean nearly parallel modes.
  double transform_condition = 1;
};

/// Eigenvalues and modes of the square matrix A (n ≥ 1). Throws std::invalid_argument if A is not
/// square, empty or not finite, std::runtime_error if LAPACK/SLICOT fail.
ModalAnalysis AnalyzeModes(const Eigen::MatrixXd& A, double pmax = kModalPmax);

/// λ as text with 6 significant digits: "-0.5", or "-0.5 ± 2i" for a complex λ (either member of a pair).
std::string FormatEigenvalue(std::complex<double> lambda);

/// Indices of the states with p_k ≥ share, largest first (at least the largest one).
std::vector<int> DominantStates(const Mode& mode, double share = kDominantShare);

}  // namespace tiltrotor
