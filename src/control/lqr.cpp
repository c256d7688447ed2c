// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/lqr.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "../analysis/slicot.hpp"
#include "tiltrotor/analysis/controllability.hpp"
#include "tiltrotor/analysis/modes.hpp"

namespace tiltrotor {
namespace {

using cd = std::complex<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();

void CheckSquare(const char* what, const char* name, const Eigen::MatrixXd& M, Eigen::Index n) {
  if (M.rows() != n || M.cols() != n)
    throw std::invalid_argument(fmt::format("{}: {} is {}×{}, expected {}×{}", what, name, M.rows(), M.cols(), n, n));
  if (!M.allFinite()) throw std::invalid_argument(fmt::format("{}: {} has a non-finite entry", what, name));
}

void CheckSymmetric(const char* what, const char* name, const Eigen::MatrixXd& M) {
  const double asym = (M - M.transpose()).norm();
  if (asym > 1e-10 * std::max(M.norm(), 1e-300))
    throw std::invalid_argument(fmt::format("{}: {} is not symmetric (‖{} − {}ᵀ‖_F = {:.3g})", what, name, name, name, asym));
}

std::string List(const std::vector<cd>& v) {
  std::vector<std::string> s;
  for (cd z : v) s.push_back(FormatEigenvalue(z));
  return fmt::format("[{}]", fmt::join(s, ", "));
}

std::string List(const Eigen::VectorXcd& v) { return List(std::vector<cd>(v.data(), v.data() + v.size())); }

std::string InfoMessage(int info) {
  switch (info) {
    case 1: return "the extended matrix pencil is singular (possibly by rounding)";
    case 2: return "the QZ algorithm failed to converge";
    case 3: return "reordering of the generalized eigenvalues failed";
    case 4: return "after reordering, rounding moved eigenvalues across the stability boundary (an eigenvalue of "
                   "the Hamiltonian/symplectic pencil is on or near it: (Q, A) has an unobservable mode there, or "
                   "(A, B) an uncontrollable one)";
    case 5: return "the stable deflating subspace does not have dimension n (eigenvalues on the stability boundary: "
                   "(A, B) not stabilisable or (Q, A) not detectable there)";
    case 6: return "the solution's linear system is singular (no stabilising solution: (Q, A) not detectable or "
                   "(A, B) not stabilisable)";
    default: return fmt::format("illegal argument {}", -info);
  }
}

std::string SchurInfoMessage(int info) {
  switch (info) {
    case 1: return "A − B R⁻¹ Nᵀ is (numerically) singular (the discrete symplectic matrix needs its inverse)";
    case 2: return "the Hamiltonian/symplectic matrix could not be reduced to real Schur form";
    case 3: return "its real Schur form could not be ordered";
    case 4: return "it has fewer than n stable eigenvalues (eigenvalues on or near the stability boundary)";
    case 5: return "U₁₁ in S = U₂₁U₁₁⁻¹ is singular to working precision";
    default: return fmt::format("illegal argument {}", -info);
  }
}

/// The validated, symmetrised data of one Riccati problem, with R = L Lᵀ (Cholesky) and the data
/// of the equivalent problem without cross term: A − Bₜ Nₜᵀ, G = Bₜ Bₜᵀ, Q − Nₜ Nₜᵀ.
struct Problem {
  bool discrete = false;
  const char* what = "";
  const Eigen::MatrixXd* A = nullptr;
  const Eigen::MatrixXd* B = nullptr;
  Eigen::MatrixXd Q, R, N;  ///< N = 0 (n×m) without cross term
  bool cross = false;       ///< N ≠ 0
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::MatrixXd Bt, Nt, Qt;   ///< B L⁻ᵀ, N L⁻ᵀ, Q − N R⁻¹ Nᵀ
};

/// Smallest and largest-magnitude eigenvalue of a symmetric matrix (its diagonal if it is diagonal:
/// the common weights, no eigensolver needed).
std::pair<double, double> SymmetricEigenRange(const Eigen::MatrixXd& M) {
  if (M.isDiagonal(0.0)) return {M.diagonal().minCoeff(), M.diagonal().cwiseAbs().maxCoeff()};
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues();
  return {e.minCoeff(), e.cwiseAbs().maxCoeff()};
}

void Prepare(Problem& p, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q_in,
             const Eigen::MatrixXd& R_in, const Eigen::MatrixXd& N_in) {
  const char* what = p.what;
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n == 0 || A.cols() != n) throw std::invalid_argument(fmt::format("{}: A is {}×{}, expected a non-empty square matrix", what, A.rows(), A.cols()));
  if (B.rows() != n || m == 0)
    throw std::invalid_argument(fmt::format("{}: B is {}×{}, expected {} rows and at least one column", what, B.rows(), m, n));
  if (!A.allFinite() || !B.allFinite()) throw std::invalid_argument(fmt::format("{}: A or B has a non-finite entry", what));
  CheckSquare(what, "Q", Q_in, n);
  CheckSquare(what, "R", R_in, m);
  CheckSymmetric(what, "Q", Q_in);
  CheckSymmetric(what, "R", R_in);
  if (N_in.size() != 0 && (N_in.rows() != n || N_in.cols() != m || !N_in.allFinite()))
    throw std::invalid_argument(fmt::format("{}: N is {}×{}, expected {}×{} and finite (or empty for no cross term)", what,
                                            N_in.rows(), N_in.cols(), n, m));
  p.A = &A;
  p.B = &B;
  p.N = N_in.size() == 0 ? Eigen::MatrixXd::Zero(n, m) : N_in;
  p.cross = p.N.cwiseAbs().maxCoeff() > 0;
  p.Q = 0.5 * (Q_in + Q_in.transpose());
  p.R = 0.5 * (R_in + R_in.transpose());

  // R > 0 (u = −Kx needs R⁻¹).
  const auto [r_min, r_max] = SymmetricEigenRange(p.R);
  if (!(r_min > 1e-14 * std::max(r_max, 1e-300)))
    throw std::runtime_error(fmt::format("{}: R is not positive definite (its smallest eigenvalue is {:.6g}, largest {:.6g})",
                                         what, r_min, r_max));
  p.llt.compute(p.R);
  p.Bt = p.llt.matrixL().solve(B.transpose()).transpose();
  p.Qt = p.Q;
  if (p.cross) {
    p.Nt = p.llt.matrixL().solve(p.N.transpose()).transpose();
    p.Qt.noalias() -= p.Nt * p.Nt.transpose();
    p.Qt = 0.5 * (p.Qt + p.Qt.transpose());
  }
  // [Q N; Nᵀ R] ≥ 0 (a non-negative cost) ⇔ its Schur complement Q − N R⁻¹ Nᵀ ≥ 0, as R > 0.
  const auto [qt_min, qt_max] = SymmetricEigenRange(p.Qt);
  if (qt_min < -1e-10 * std::max({qt_max, r_max, p.Q.cwiseAbs().maxCoeff()}))
    throw std::runtime_error(fmt::format(
        "{}: the cost [Q N; Nᵀ R] is not positive semidefinite: Q − N R⁻¹ Nᵀ must be ≥ 0 (its smallest eigenvalue is "
        "{:.6g})", what, qt_min));
}

/// Stabilisability: every uncontrollable eigenvalue (orthogonal staircase) must be stable. The
/// uncontrollable eigenvalues stay in eig(A − BK) for every K, so a stable closed loop proves
/// stabilisability: the staircase runs only to explain a failure.
void CheckStabilisable(const Problem& p) {
  const Staircase st = ControllabilityStaircase(*p.A, *p.B);
  std::vector<cd> bad;
  for (cd h : st.hidden_eigenvalues)
    if (p.discrete ? std::abs(h) >= 1 - 1e-10 : h.real() >= -1e-10 * std::max(1.0, std::abs(h))) bad.push_back(h);
  if (!bad.empty())
    throw std::runtime_error(fmt::format("{}: (A, B) is not stabilisable: the uncontrollable eigenvalues {} are not {}",
                                         p.what, List(bad),
                                         p.discrete ? "inside the unit circle" : "in the open left half-plane"));
}

/// S (symmetrised X), K, the relative residual and E = eig(A − BK) from a solver's X; returns
/// whether the closed loop is stable. The residual reuses the products K needs (a few n×n ones).
bool Complete(const Problem& p, const Eigen::MatrixXd& X, RiccatiSolution& sol) {
  const Eigen::MatrixXd &A = *p.A, &B = *p.B;
  sol.S = 0.5 * (X + X.transpose());
  const Eigen::MatrixXd& S = sol.S;
  Eigen::MatrixXd Res;
  double scale = 0;
  if (p.discrete) {
    const Eigen::MatrixXd SB = S * B, SA = S * A;
    const Eigen::MatrixXd G = p.R + B.transpose() * SB;
    sol.K = G.partialPivLu().solve(SB.transpose() * A + p.N.transpose());  // LU: see NUMERICS (not Cholesky)
    const Eigen::MatrixXd AtSA = A.transpose() * SA, cross_term = (A.transpose() * SB + p.N) * sol.K;
    Res = AtSA - S - cross_term + p.Q;
    scale = AtSA.norm() + S.norm() + cross_term.norm() + p.Q.norm();
  } else {
    // W = L⁻¹(BᵀS + Nᵀ) = BₜᵀS + Nₜᵀ: K = L⁻ᵀW and (SB + N)R⁻¹(BᵀS + Nᵀ) = WᵀW.
    Eigen::MatrixXd W = p.Bt.transpose() * S;
    if (p.cross) W += p.Nt.transpose();
    sol.K = p.llt.matrixU().solve(W);
    const Eigen::MatrixXd AtS = A.transpose() * S, cross_term = W.transpose() * W;
    Res = AtS + AtS.transpose() - cross_term + p.Q;
    scale = 2 * AtS.norm() + cross_term.norm() + p.Q.norm();
  }
  sol.residual = scale > 0 ? Res.norm() / scale : Res.norm();
  sol.E = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * sol.K, false).eigenvalues();
  bool stable = sol.K.allFinite();
  for (Eigen::Index i = 0; i < sol.E.size(); ++i) stable = stable && (p.discrete ? std::abs(sol.E[i]) < 1 : sol.E[i].real() < 0);
  return stable;
}

/// SB02MD's arrays, kept per thread and sized once per n (LDWORK from a DGEES workspace query).
struct SchurWorkspace {
  int n = -1, ldwork = 0;
  Eigen::MatrixXd A, G, X, S, U;
  Eigen::VectorXd wr, wi, dwork;
  std::vector<int> iwork, bwork;
  void Resize(int n_new) {
    if (n_new == n) return;
    n = n_new;
    const int two_n = 2 * n;
    A.resize(n, n);
    G.resize(n, n);
    X.resize(n, n);
    S.resize(two_n, two_n);
    U.resize(two_n, two_n);
    wr.resize(two_n);
    wi.resize(two_n);
    iwork.assign(two_n, 0);
    bwork.assign(two_n, 0);
    double opt = 0;
    int sdim = 0, query = -1, info = 0;
    dgees_("V", "N", nullptr, &two_n, S.data(), &two_n, &sdim, wr.data(), wi.data(), U.data(), &two_n, &opt, &query,
           nullptr, &info, 1, 1);
    // DGEES's optimum for the 2n Schur form; 6n is SB02MD's minimum; 64n covers the inversion of A
    // (DGETRI) in the discrete case.
    ldwork = std::max({6 * n, info == 0 ? static_cast<int>(opt) : 0, 64 * n}) + 16;
    dwork.resize(ldwork);
  }
};

/// The fast path: SB02MD on the problem without cross term. Returns "" and fills `sol` when the
/// result is accepted, else the reason it is not (see kSchurMinRcond). `valid` tells whether `sol`
/// nevertheless holds a stable solution within the residual tolerance (rejected on rcond only).
std::string TrySchur(const Problem& p, double residual_tolerance, RiccatiSolution& sol, bool& valid) {
  valid = false;
  const int n = static_cast<int>(p.A->rows()), two_n = 2 * n;
  thread_local SchurWorkspace w;
  w.Resize(n);
  w.A = *p.A;
  if (p.cross) w.A.noalias() -= p.Bt * p.Nt.transpose();
  w.G.noalias() = p.Bt * p.Bt.transpose();
  w.X = p.Qt;
  double rcond = 0;
  int info = 0;
  // Continuous: stable eigenvalues first. Discrete: H built from A (HINV 'D'), so |λ| > 1 first.
  sb02md_(p.discrete ? "D" : "C", "D", "U", "G", p.discrete ? "U" : "S", &n, w.A.data(), &n, w.G.data(), &n,
          w.X.data(), &n, &rcond, w.wr.data(), w.wi.data(), w.S.data(), &two_n, w.U.data(), &two_n, w.iwork.data(),
          w.dwork.data(), &w.ldwork, w.bwork.data(), &info, 1, 1, 1, 1, 1);
  if (info != 0) return fmt::format("SB02MD failed (INFO = {}): {}", info, SchurInfoMessage(info));
  sol.rcond = rcond;
  sol.solver = RiccatiSolver::kHamiltonianSchur;
  if (!Complete(p, w.X, sol)) return fmt::format("its closed loop is not stable (eigenvalues {})", List(sol.E));
  if (!(sol.residual <= residual_tolerance))
    return fmt::format("its relative residual {:.3g} exceeds the tolerance {:.3g}", sol.residual, residual_tolerance);
  valid = true;
  if (!(rcond >= kSchurMinRcond))
    return fmt::format("SB02MD's rcond of U₁₁ is {:.3g} < {:.3g}", rcond, kSchurMinRcond);
  return {};
}

/// SB02OD on the original data (never forms R⁻¹), then the same completion and checks.
RiccatiSolution SolveGeneralized(Problem& p, double residual_tolerance, RiccatiSolution sol) {
  const char* what = p.what;
  const Eigen::MatrixXd &A = *p.A, &B = *p.B;
  const bool discrete = p.discrete;

  const Eigen::Index n = A.rows(), m = B.cols();
  const int ni = static_cast<int>(n), mi = static_cast<int>(m), p_out = 0, two_n = 2 * ni, ld_st = 2 * ni + mi;
  const int ldwork = std::max({7 * (2 * ni + 1) + 16, 16 * ni, 2 * ni + mi, 3 * mi}) * 4 + 64;
  Eigen::MatrixXd X(n, n), S(ld_st, ld_st), T(ld_st, ld_st), U(two_n, two_n);
  Eigen::VectorXd alfar(two_n), alfai(two_n), beta(two_n), dwork(ldwork);
  std::vector<int> iwork(std::max({1, mi, two_n})), bwork(two_n);
  double rcond = 0, tol = 0;
  int info = 0;
  sb02od_(discrete ? "D" : "C", "B", "N", "U", p.cross ? "N" : "Z", "S", &ni, &mi, &p_out, A.data(), &ni, B.data(), &ni,
          p.Q.data(), &ni, p.R.data(), &mi, p.N.data(), &ni, &rcond, X.data(), &ni, alfar.data(), alfai.data(),
          beta.data(), S.data(), &ld_st, T.data(), &ld_st, U.data(), &two_n, &tol, iwork.data(), dwork.data(), &ldwork,
          bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  if (info != 0) {
    CheckStabilisable(p);
    throw std::runtime_error(fmt::format("{}: SLICOT SB02OD failed (INFO = {}): {}", what, info, InfoMessage(info)));
  }
  sol.rcond = rcond;
  sol.solver = RiccatiSolver::kGeneralizedSchur;
  if (!Complete(p, X, sol)) {
    CheckStabilisable(p);
    throw std::runtime_error(fmt::format("{}: the closed loop A − BK is not stable (eigenvalues {}): (Q, A) has an "
                                         "unobservable mode on the stability boundary", what, List(sol.E)));
  }
  if (!(sol.residual <= residual_tolerance))
    throw std::runtime_error(fmt::format("{}: the Riccati residual is too large: relative residual {:.3g} > tolerance "
                                         "{:.3g} (ill-conditioned problem; SB02OD rcond = {:.3g})",
                                         what, sol.residual, residual_tolerance, rcond));
  return sol;
}

RiccatiSolution SolveRiccati(bool discrete, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q_in, const Eigen::MatrixXd& R_in, const Eigen::MatrixXd& N_in,
                             double residual_tolerance, RiccatiSolver solver) {
  Problem p;
  p.discrete = discrete;
  p.what = discrete ? "Dare" : "Care";
  const char* what = p.what;
  Prepare(p, A, B, Q_in, R_in, N_in);

  if (solver == RiccatiSolver::kGeneralizedSchur) return SolveGeneralized(p, residual_tolerance, RiccatiSolution{});
  RiccatiSolution fast;
  bool valid = false;
  std::string reason = TrySchur(p, residual_tolerance, fast, valid);
  // Forced SB02MD: the rcond criterion only chooses between solvers, so a valid result is returned.
  if (reason.empty() || (solver == RiccatiSolver::kHamiltonianSchur && valid)) return fast;
  if (solver == RiccatiSolver::kHamiltonianSchur)
    throw std::runtime_error(fmt::format("{}: the Hamiltonian Schur solution (SB02MD) is not accepted: {}", what, reason));
  RiccatiSolution sol;
  sol.fallback_reason = reason;
  if (!valid) return SolveGeneralized(p, residual_tolerance, std::move(sol));
  // Rejected on rcond only: SB02OD is given the chance, but if it fails the SB02MD result stands.
  try {
    return SolveGeneralized(p, residual_tolerance, std::move(sol));
  } catch (const std::runtime_error& e) {
    fast.fallback_reason = fmt::format("{}; SB02OD was tried and failed ({}), so the SB02MD result is kept", reason, e.what());
    return fast;
  }
}

/// Orthonormal basis (n×m) of ker(U₁ᴴ(A − λI)), the eigenvectors x with (A − λI)x ∈ range(B).
Eigen::MatrixXcd AdmissibleSubspace(const Eigen::MatrixXd& A, const Eigen::MatrixXd& U1, cd lambda, Eigen::Index m) {
  const Eigen::Index n = A.rows();
  if (U1.cols() == 0) return Eigen::MatrixXcd::Identity(n, n);
  if (lambda.imag() == 0) {
    const Eigen::MatrixXd M = U1.transpose() * (A - lambda.real() * Eigen::MatrixXd::Identity(n, n));
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
    return svd.matrixV().rightCols(m).cast<cd>();
  }
  const Eigen::MatrixXcd M = U1.transpose().cast<cd>() * (A.cast<cd>() - lambda * Eigen::MatrixXcd::Identity(n, n));
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(M, Eigen::ComputeFullV);
  return svd.matrixV().rightCols(m);
}

}  // namespace

RiccatiSolution Care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& N, double residual_tolerance,
                     RiccatiSolver solver) {
  return SolveRiccati(false, A, B, Q, R, N, residual_tolerance, solver);
}

RiccatiSolution Dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& N, double residual_tolerance,
                     RiccatiSolver solver) {
  return SolveRiccati(true, A, B, Q, R, N, residual_tolerance, solver);
}

const char* RiccatiSolverName(RiccatiSolver solver) {
  switch (solver) {
    case RiccatiSolver::kAuto: return "auto";
    case RiccatiSolver::kHamiltonianSchur: return "SB02MD (Hamiltonian Schur)";
    case RiccatiSolver::kGeneralizedSchur: return "SB02OD (generalized Schur)";
  }
  return "?";
}

AugmentedSystem LqiAugment(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C_int) {
  const Eigen::Index n = A.rows(), m = B.cols(), k = C_int.rows();
  if (A.cols() != n || B.rows() != n)
    throw std::invalid_argument(fmt::format("LqiAugment: A is {}×{} and B {}×{}, expected n×n and n×m", n, A.cols(), B.rows(), m));
  if (C_int.cols() != n)
    throw std::invalid_argument(fmt::format("LqiAugment: C_int has {} columns, expected {} (the states)", C_int.cols(), n));
  AugmentedSystem s;
  s.A = Eigen::MatrixXd::Zero(n + k, n + k);
  s.A.topLeftCorner(n, n) = A;
  s.A.bottomLeftCorner(k, n) = C_int;
  s.B = Eigen::MatrixXd::Zero(n + k, m);
  s.B.topRows(n) = B;
  return s;
}

PolePlacement PlacePoles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXcd& poles,
                         const PlaceOptions& options) {
  const double tolerance = options.tolerance;
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n == 0 || A.cols() != n || B.rows() != n || m == 0 || m > n)
    throw std::invalid_argument(fmt::format("PlacePoles: A is {}×{} and B {}×{}, expected n×n and n×m with 1 ≤ m ≤ n",
                                            A.rows(), A.cols(), B.rows(), m));
  if (!A.allFinite() || !B.allFinite() || !poles.allFinite())
    throw std::invalid_argument("PlacePoles: A, B or the poles have a non-finite entry");
  if (poles.size() != n)
    throw std::invalid_argument(fmt::format("PlacePoles: {} poles given, expected {} (the states)", poles.size(), n));
  const Eigen::MatrixXcd& D = options.desired_eigenvectors;
  if (D.size() != 0 && (D.rows() != n || D.cols() != n || !D.allFinite()))
    throw std::invalid_argument(fmt::format("PlacePoles: desired_eigenvectors is {}×{}, expected {}×{} and finite",
                                            D.rows(), D.cols(), n, n));
  const double pole_scale = std::max(poles.cwiseAbs().maxCoeff(), 1e-300);

  // Order: real poles, then each complex pair as (λ, λ̄) with Im λ > 0.
  std::vector<cd> lam;
  std::vector<int> kind;    // 0 real, 1 first of a pair, 2 its conjugate
  std::vector<Eigen::Index> origin;  // index into `poles`
  std::vector<bool> used(n, false);
  const double imag_tol = 1e-12 * pole_scale;
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::abs(poles[i].imag()) <= imag_tol) {
      lam.emplace_back(poles[i].real(), 0.0);
      kind.push_back(0);
      origin.push_back(i);
      used[i] = true;
    }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (used[i] || poles[i].imag() < 0) continue;
    Eigen::Index partner = -1;
    for (Eigen::Index j = 0; j < n && partner < 0; ++j)
      if (!used[j] && poles[j].imag() < 0 && std::abs(poles[j] - std::conj(poles[i])) <= 1e-10 * pole_scale) partner = j;
    if (partner < 0) break;
    used[i] = used[partner] = true;
    lam.push_back(poles[i]);
    lam.push_back(std::conj(poles[i]));
    kind.push_back(1);
    kind.push_back(2);
    origin.push_back(i);
    origin.push_back(partner);
  }
  if (static_cast<Eigen::Index>(lam.size()) != n)
    throw std::invalid_argument(fmt::format("PlacePoles: the poles {} are not closed under complex conjugation", List(poles)));
  for (const cd& l : lam) {
    const auto mult = std::count_if(lam.begin(), lam.end(), [&](cd z) { return std::abs(z - l) <= 1e-12 * pole_scale; });
    if (mult > m)
      throw std::invalid_argument(fmt::format("PlacePoles: the pole {} is repeated {} times, more than the {} inputs allow",
                                              FormatEigenvalue(l), mult, m));
  }

  // B = U [Z; 0].
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> rank_qr(B);
  if (rank_qr.rank() < m)
    throw std::invalid_argument(fmt::format("PlacePoles: B has rank {} < {} (its columns are dependent)", rank_qr.rank(), m));
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(B);
  const Eigen::MatrixXd U = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd Z = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd U0 = U.leftCols(m), U1 = U.rightCols(n - m);

  Eigen::MatrixXd M_cl(n, n);  // wanted closed-loop matrix A − BK
  PolePlacement out;
  if (m == n) {  // any real matrix with the wanted spectrum: 2×2 rotation blocks for pairs
    M_cl.setZero();
    for (Eigen::Index j = 0; j < n; ++j) {
      if (kind[j] == 0) M_cl(j, j) = lam[j].real();
      if (kind[j] == 1) M_cl.block(j, j, 2, 2) << lam[j].real(), lam[j].imag(), -lam[j].imag(), lam[j].real();
    }
    out.eigenvector_condition = 1;
  } else {
    // KNV method 0: each x_j in its admissible subspace S_j, rotated towards the normal of the others.
    std::vector<Eigen::MatrixXcd> Sj(n);
    Eigen::MatrixXcd X(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      if (kind[j] == 2) {
        Sj[j] = Sj[j - 1].conjugate();
        X.col(j) = X.col(j - 1).conjugate();
        continue;
      }
      Sj[j] = AdmissibleSubspace(A, U1, lam[j], m);
      Eigen::Index same = 0;  // repeated poles start from different basis vectors
      for (Eigen::Index i = 0; i < j; ++i) same += std::abs(lam[i] - lam[j]) <= 1e-12 * pole_scale;
      X.col(j) = Sj[j].col(same % m);
      if (kind[j] == 1 && m > 1) X.col(j) = (Sj[j].col(same % m) + cd(0, 1) * Sj[j].col((same + 1) % m)).normalized();
      if (D.size() != 0) {  // eigenstructure assignment: project the desired vector
        const Eigen::VectorXcd d = D.col(origin[j]);
        Eigen::VectorXcd x;
        if (kind[j] == 0) {
          const Eigen::MatrixXd Sr = Sj[j].real();
          x = (Sr * (Sr.transpose() * d.real())).cast<cd>();
        } else {
          x = Sj[j] * (Sj[j].adjoint() * d);
        }
        if (x.norm() > 1e-12 * std::max(d.norm(), 1e-300)) X.col(j) = x.normalized();
      }
    }
    for (Eigen::Index j = 0; j < n; ++j)
      if (kind[j] == 2) X.col(j) = X.col(j - 1).conjugate();
    double det_old = 0;
    for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
      for (Eigen::Index j = 0; j < n; ++j) {
        if (kind[j] == 2) continue;
        Eigen::MatrixXcd others(n, n - 1);
        others << X.leftCols(j), X.rightCols(n - 1 - j);
        Eigen::HouseholderQR<Eigen::MatrixXcd> oq(others);
        const Eigen::VectorXcd y = (oq.householderQ() * Eigen::MatrixXcd::Identity(n, n)).col(n - 1);
        Eigen::VectorXcd x;
        if (kind[j] == 0) {
          const Eigen::MatrixXd Sr = Sj[j].real();
          const Eigen::VectorXd xr = Sr * (Sr.transpose() * y.real()), xi = Sr * (Sr.transpose() * y.imag());
          x = (xr.norm() >= xi.norm() ? xr : xi).cast<cd>();
        } else {
          x = Sj[j] * (Sj[j].adjoint() * y);
        }
        if (x.norm() < 1e-14) continue;
        X.col(j) = x.normalized();
        if (kind[j] == 1) X.col(j + 1) = X.col(j).conjugate();
      }
      const double det = std::abs(X.partialPivLu().determinant());
      if (sweep > 0 && std::abs(det - det_old) <= 1e-6 * std::max(det, 1e-300)) break;
      det_old = det;
    }
    Eigen::VectorXcd lambda(n);
    for (Eigen::Index j = 0; j < n; ++j) lambda[j] = lam[j];
    // M = X Λ X⁻¹, from Xᵀ Mᵀ = (X Λ)ᵀ.
    const Eigen::MatrixXcd XL = X * lambda.asDiagonal();
    const Eigen::MatrixXcd Mc = X.transpose().partialPivLu().solve(XL.transpose()).transpose();
    M_cl = Mc.real();
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(X).singularValues();
    out.eigenvector_condition = sv[n - 1] > 0 ? sv[0] / sv[n - 1] : std::numeric_limits<double>::infinity();
  }
  out.K = Z.triangularView<Eigen::Upper>().solve(U0.transpose() * (A - M_cl));

  // Verify: match each wanted pole to the nearest unused achieved eigenvalue.
  const Eigen::VectorXcd e = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * out.K, false).eigenvalues();
  std::vector<bool> taken(n, false);
  out.achieved.resize(n);
  Eigen::VectorXcd wanted(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    wanted[j] = lam[j];
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!taken[i] && (best < 0 || std::abs(e[i] - lam[j]) < std::abs(e[best] - lam[j]))) best = i;
    taken[best] = true;
    out.achieved[j] = e[best];
    const double err = std::abs(e[best] - lam[j]) / std::max({std::abs(lam[j]), 1e-3 * pole_scale, 1e-300});
    out.max_relative_error = std::max(out.max_relative_error, err);
  }
  if (!out.K.allFinite() || !(out.max_relative_error <= tolerance))
    throw std::runtime_error(fmt::format(
        "PlacePoles: the closed-loop eigenvalues were not achieved (largest relative error {:.3g} > {:.3g}; "
        "eigenvector condition {:.3g}; ‖K‖ = {:.3g}): wanted {}, achieved {}",
        out.max_relative_error, tolerance, out.eigenvector_condition, out.K.norm(), List(wanted), List(out.achieved)));
  return out;
}

}  // namespace tiltrotor
