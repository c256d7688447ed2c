// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Structural analysis of a linear model ẋ = A x + B u, y = C x (issue "Analysis" §4, MODEL_SPEC §6):
/// controllability and observability by the orthogonal staircase (SLICOT AB01ND) and by the PBH
/// eigenvalue test, both on the balanced pair, the raw Kalman rank with its tolerance, the modes
/// (modes.hpp) and the controllability Gramian where A is Hurwitz.
///
/// Do not trust a raw rank(ctrb) alone: its columns B, AB, …, A^{n−1}B span many orders of magnitude.
/// On a chain of 12 integrators with gain 50 per stage rank(ctrb) says 9 while the staircase and PBH
/// say 12 (docs: NUMERICS "Controllability", docs/analyze.md).
///
/// Balancing ("scaled pair"): SLICOT TB01ID applies a diagonal similarity D of powers of 2 to
/// [A B; C 0] (A ← D⁻¹AD, B ← D⁻¹B) so that its rows and columns have comparable 1-norms. A
/// similarity changes neither the eigenvalues nor controllability, and the powers of 2 add no
/// rounding; it only makes the rank decisions below independent of the state units.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "tiltrotor/analysis/modes.hpp"

namespace tiltrotor {

/// Rank of the Kalman controllability matrix [B, AB, …, A^{n−1}B] by SVD, on the raw (unbalanced)
/// pair, with the default tolerance of MATLAB/Octave rank(): max(n, n·m)·ε·σ_max.
struct KalmanRank {
  int rank = 0;
  double tolerance = 0;           ///< singular values above this count
  Eigen::VectorXd singular_values;  ///< of the Kalman matrix, descending (their spread shows the trouble)
};
/// Kalman rank of (A, B). Throws std::invalid_argument on a size mismatch or non-finite entries.
KalmanRank ControllabilityMatrixRank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

/// Orthogonal staircase form (SLICOT AB01ND, JOBZ 'N') of the balanced pair:
/// Zᵀ A Z = [Acont *; 0 Auncont], Zᵀ B = [Bcont; 0], Acont upper block Hessenberg with full-row-rank
/// sub-diagonal blocks. Backward stable; O(n³).
struct Staircase {
  int dim = 0;                   ///< NCONT: dimension of the controllable subspace
  std::vector<int> block_sizes;  ///< NBLK: orders of the diagonal blocks of Acont (their count is the controllability index)
  /// TOL passed to AB01ND: each rank decision accepts a block whose estimated reciprocal condition
  /// number exceeds TOL and whose smallest singular value exceeds TOL·‖[B A]‖_F (SLICOT MB03OY).
  double tolerance = 0;
  /// The weakest accepted rank decision: min over B1, A21, …, A_{p,p−1} of σ_min(block)/‖[B A]‖_F
  /// (0 when dim = 0). Zeroing that singular value makes the pair uncontrollable, so this bounds
  /// the relative distance to an uncontrollable pair; a value near ε means dim is ill-determined.
  double margin = 0;
  std::vector<std::complex<double>> hidden_eigenvalues;  ///< eig(Auncont) [1/s]: the n − dim uncontrollable eigenvalues
};
/// Default staircase tolerance: AB01ND's own default n²·ε.
double DefaultStaircaseTolerance(int n);
/// Controllable subspace of (A, B); tol ≤ 0 selects DefaultStaircaseTolerance(n).
Staircase ControllabilityStaircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double tol = 0);
/// Observable subspace of (A, C) by duality: the staircase of (Aᵀ, Cᵀ). dim is the observable
/// dimension and hidden_eigenvalues the n − dim unobservable eigenvalues.
Staircase ObservabilityStaircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, double tol = 0);

/// PBH tolerance on the relative margin below: √ε ≈ 1.5e-8. A computed eigenvalue is exact for a
/// matrix within ε‖A‖ of A, but a defective one (integrator chains) moves by up to (ε‖A‖)^{1/k};
/// √ε leaves room for that while staying far below the margins of controllable modes (the smallest
/// is 7.6e-4 on the hover model, 3.2e-2 on the 12-chain).
inline constexpr double kPbhTolerance = 1.4901161193847656e-08;

/// PBH margins: for each λ, σ_min([A_s − λI, B_s]) / ‖[A_s, B_s]‖_F on the balanced pair (A_s, B_s).
/// λ is uncontrollable iff the margin is 0 (rank [A − λI, B] < n); numerically, iff ≤ kPbhTolerance.
/// For observability pass (Aᵀ, Cᵀ): [A − λI; C] has the same singular values as its transpose.
std::vector<double> PbhMargins(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const std::vector<std::complex<double>>& eigenvalues);

/// Controllability Gramian W = ∫₀^∞ e^{At} B Bᵀ e^{Aᵀt} dt, the solution of A W + W Aᵀ + B Bᵀ = 0,
/// from its Cholesky factor (Hammarling's method, SLICOT SB03OD) on the raw pair. It exists only
/// when A is Hurwitz (every Re λ < 0).
struct Gramian {
  bool available = false;  ///< false when A is not (robustly) Hurwitz
  std::string reason;      ///< why it is not available
  Eigen::MatrixXd W;       ///< the Gramian [state units² · s]
  /// cond₂(W) = (σ_max(U)/σ_min(U))² with W = U Uᵀ; +∞ when W is singular (an uncontrollable state).
  /// A large value means some state directions need far more input energy than others.
  double condition = 0;
};
Gramian ControllabilityGramian(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

/// PBH result for one mode (its eigenvalues taken together: the smallest margin counts).
struct ModeStructure {
  double controllability_margin = 0;  ///< min over the mode's eigenvalues of PbhMargins(A, B)
  double observability_margin = 0;    ///< min over the mode's eigenvalues of PbhMargins(Aᵀ, Cᵀ)
  bool controllable = false;          ///< controllability_margin > kPbhTolerance
  bool observable = false;            ///< observability_margin > kPbhTolerance
};

/// Everything the `analyze` command reports.
struct StructuralAnalysis {
  int n = 0, m = 0, p = 0;        ///< states, inputs, outputs
  Staircase controllability;      ///< of (A, B)
  Staircase observability;        ///< of (A, C)
  KalmanRank kalman;              ///< raw rank(ctrb(A, B))
  ModalAnalysis modal;            ///< eigenvalues and modes of A
  std::vector<ModeStructure> pbh;  ///< one per modal.modes entry
  Gramian gramian;                ///< controllability Gramian (where A is Hurwitz)
  /// Disagreements between the tests (Kalman rank vs staircase, PBH vs staircase), in words.
  std::vector<std::string> notes;
};

/// Full structural analysis. C defaults to the identity (every state measured) when empty.
/// Eigenvalues of the staircase and of PBH are matched within ε^{1/4}·‖A‖_F (MB03RD's clustering
/// tolerance). Throws std::invalid_argument on size mismatches or non-finite entries.
StructuralAnalysis AnalyzeStructure(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                    const Eigen::MatrixXd& C = Eigen::MatrixXd());

}  // namespace tiltrotor
