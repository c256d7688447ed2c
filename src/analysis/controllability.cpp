// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/controllability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "slicot.hpp"

namespace tiltrotor {
namespace {

using cd = std::complex<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// A square and finite, B with A's row count and finite; `what` names the function.
void CheckPair(const char* what, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  if (A.rows() != A.cols() || A.rows() == 0)
    throw std::invalid_argument(fmt::format("{}: A is {}×{}, expected a non-empty square matrix", what, A.rows(), A.cols()));
  if (B.rows() != A.rows())
    throw std::invalid_argument(fmt::format("{}: B has {} rows, expected {} (the rows of A)", what, B.rows(), A.rows()));
  if (!A.allFinite() || !B.allFinite())
    throw std::invalid_argument(fmt::format("{}: A or B has a non-finite entry, expected finite values", what));
}

/// C with A's column count and finite.
void CheckOutputs(const char* what, const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  if (C.cols() != A.rows())
    throw std::invalid_argument(fmt::format("{}: C has {} columns, expected {} (the rows of A)", what, C.cols(), A.rows()));
  if (!C.allFinite()) throw std::invalid_argument(fmt::format("{}: C has a non-finite entry, expected finite values", what));
}

/// (A, B) balanced by TB01ID (JOB 'B'): D⁻¹AD, D⁻¹B.
struct BalancedPair {
  Eigen::MatrixXd A, B;
};
BalancedPair Balance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  BalancedPair s{A, B};
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols()), p = 0, one = 1;
  Eigen::VectorXd scale(n);
  double maxred = 0, dummy = 0;
  int info = 0;
  tb01id_(m > 0 ? "B" : "N", &n, &m, &p, &maxred, s.A.data(), &n, m > 0 ? s.B.data() : &dummy, &n, &dummy, &one,
          scale.data(), &info, 1);
  if (info != 0) throw std::runtime_error(fmt::format("TB01ID failed (INFO = {})", info));
  return s;
}

std::vector<cd> Eigenvalues(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return {};
  const Eigen::VectorXcd e = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
  return {e.data(), e.data() + e.size()};
}

/// A note naming the eigenvalues the staircase hides that no PBH-flagged mode has (within `tol`),
/// and the PBH-flagged modes none of whose eigenvalues the staircase hides; empty when they agree.
/// `property` is "controllability" or "observability".
std::string CompareHidden(const char* property, const Staircase& staircase, const ModalAnalysis& modal,
                          const std::vector<bool>& flagged, double tol) {
  const auto near = [&](cd a, cd b) { return std::abs(a - b) <= tol; };
  std::vector<std::string> only_staircase, only_pbh;
  for (cd h : staircase.hidden_eigenvalues) {
    bool found = false;
    for (std::size_t i = 0; i < modal.modes.size() && !found; ++i)
      if (flagged[i])
        for (cd l : modal.modes[i].eigenvalues) found = found || near(h, l);
    if (!found && h.imag() >= 0) only_staircase.push_back(FormatEigenvalue(h));
  }
  for (std::size_t i = 0; i < modal.modes.size(); ++i) {
    if (!flagged[i]) continue;
    bool found = false;
    for (cd l : modal.modes[i].eigenvalues)
      for (cd h : staircase.hidden_eigenvalues) found = found || near(h, l);
    if (!found) only_pbh.push_back(FormatEigenvalue(modal.modes[i].eigenvalue));
  }
  if (only_staircase.empty() && only_pbh.empty()) return {};
  return fmt::format("the staircase and PBH disagree on {}: eigenvalues lacking it by the staircase only [{}], by "
                     "PBH only [{}]; the pair is within rounding of the boundary (compare the staircase margin "
                     "{:.3g} and the PBH margins with their tolerances)",
                     property, fmt::join(only_staircase, ", "), fmt::join(only_pbh, ", "), staircase.margin);
}

}  // namespace

KalmanRank ControllabilityMatrixRank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  CheckPair("ControllabilityMatrixRank", A, B);
  const Eigen::Index n = A.rows(), m = B.cols();
  KalmanRank r;
  if (m == 0) return r;
  Eigen::MatrixXd K(n, n * m);
  Eigen::MatrixXd blk = B;
  for (Eigen::Index k = 0; k < n; ++k) {
    K.middleCols(k * m, m) = blk;
    blk = A * blk;
  }
  r.singular_values = Eigen::JacobiSVD<Eigen::MatrixXd>(K).singularValues();
  r.tolerance = static_cast<double>(std::max(n * m, n)) * kEps * r.singular_values[0];
  r.rank = static_cast<int>((r.singular_values.array() > r.tolerance).count());
  return r;
}

double DefaultStaircaseTolerance(int n) { return static_cast<double>(n) * n * kEps; }

Staircase ControllabilityStaircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double tol) {
  CheckPair("ControllabilityStaircase", A, B);
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols()), one = 1;
  BalancedPair s = Balance(A, B);
  const double fnorm = std::hypot(s.A.norm(), s.B.norm());  // ‖[B A]‖_F, AB01ND's reference for rank decisions
  Staircase out;
  out.tolerance = tol > 0 ? tol : DefaultStaircaseTolerance(n);
  if (!(out.tolerance <= 1))
    throw std::invalid_argument(fmt::format("ControllabilityStaircase: tol = {}, expected ≤ 1", out.tolerance));
  int ncont = 0, indcon = 0, info = 0;
  std::vector<int> nblk(static_cast<std::size_t>(n)), iwork(static_cast<std::size_t>(std::max(1, m)));
  std::vector<double> tau(static_cast<std::size_t>(n));
  const int ldwork = std::max({1, n, 3 * m}) * 32;  // ≥ max(1, N, 3M); the extra is for blocked DORMQR
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  double z = 0, dummy_b = 0;
  ab01nd_("N", &n, &m, s.A.data(), &n, m > 0 ? s.B.data() : &dummy_b, &n, &ncont, &indcon, nblk.data(), &z, &one,
          tau.data(), &out.tolerance, iwork.data(), dwork.data(), &ldwork, &info, 1);
  if (info != 0) throw std::runtime_error(fmt::format("ControllabilityStaircase: AB01ND failed (INFO = {})", info));
  out.dim = ncont;
  out.block_sizes.assign(nblk.begin(), nblk.begin() + indcon);
  const auto smin = [](const Eigen::MatrixXd& M) { return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues().minCoeff(); };
  if (indcon > 0) {
    double weakest = smin(s.B.topRows(nblk[0]));
    for (int k = 1, row = nblk[0], col = 0; k < indcon; col = row, row += nblk[k], ++k)
      weakest = std::min(weakest, smin(s.A.block(row, col, nblk[k], nblk[k - 1])));
    out.margin = weakest / fnorm;
  }
  out.hidden_eigenvalues = Eigenvalues(s.A.bottomRightCorner(n - ncont, n - ncont));
  return out;
}

Staircase ObservabilityStaircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, double tol) {
  CheckOutputs("ObservabilityStaircase", A, C);
  return ControllabilityStaircase(A.transpose(), C.transpose(), tol);
}

std::vector<double> PbhMargins(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const std::vector<cd>& eigenvalues) {
  CheckPair("PbhMargins", A, B);
  const Eigen::Index n = A.rows(), m = B.cols();
  const BalancedPair s = Balance(A, B);
  const double norm = std::hypot(s.A.norm(), s.B.norm());
  Eigen::MatrixXcd M(n, n + m);
  M.rightCols(m) = s.B.cast<cd>();
  std::vector<double> out;
  for (cd l : eigenvalues) {
    M.leftCols(n) = s.A.cast<cd>() - l * Eigen::MatrixXcd::Identity(n, n);
    const double smin = Eigen::JacobiSVD<Eigen::MatrixXcd>(M).singularValues()[n - 1];
    out.push_back(norm > 0 ? smin / norm : 0.0);
  }
  return out;
}

Gramian ControllabilityGramian(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  CheckPair("ControllabilityGramian", A, B);
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  Eigen::MatrixXd a = A, q(n, n), b = Eigen::MatrixXd::Zero(n, std::max(m, n));
  b.leftCols(m) = B;
  Eigen::VectorXd wr(n), wi(n);
  const int ldwork = std::max(1, 4 * n + std::min(m, n)) * 8;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  double scale = 1;
  int info = 0;
  sb03od_("C", "N", "T", &n, &m, a.data(), &n, q.data(), &n, b.data(), &n, &scale, wr.data(), wi.data(), dwork.data(),
          &ldwork, &info, 1, 1, 1);
  Gramian g;
  if (info == 1 || info == 2) {
    g.reason = fmt::format("A is {} Hurwitz (max Re λ = {:.6g}): the Gramian integral {}",
                           info == 2 ? "not" : "only just", wr.maxCoeff(), info == 2 ? "diverges" : "is ill-posed");
    return g;
  }
  if (info != 0) throw std::runtime_error(fmt::format("ControllabilityGramian: SB03OD failed (INFO = {})", info));
  const Eigen::MatrixXd U = b.topLeftCorner(n, n).triangularView<Eigen::Upper>().toDenseMatrix() / scale;
  g.available = true;
  g.W = U * U.transpose();
  const Eigen::VectorXd su = Eigen::JacobiSVD<Eigen::MatrixXd>(U).singularValues();
  g.condition = su[n - 1] > 0 ? std::pow(su[0] / su[n - 1], 2) : std::numeric_limits<double>::infinity();
  return g;
}

StructuralAnalysis AnalyzeStructure(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C_in) {
  CheckPair("AnalyzeStructure", A, B);
  const Eigen::MatrixXd C = C_in.size() == 0 ? Eigen::MatrixXd::Identity(A.rows(), A.cols()) : C_in;
  CheckOutputs("AnalyzeStructure", A, C);
  StructuralAnalysis r;
  r.n = static_cast<int>(A.rows());
  r.m = static_cast<int>(B.cols());
  r.p = static_cast<int>(C.rows());
  r.controllability = ControllabilityStaircase(A, B);
  r.observability = ObservabilityStaircase(A, C);
  r.kalman = ControllabilityMatrixRank(A, B);
  r.modal = AnalyzeModes(A);
  r.gramian = ControllabilityGramian(A, B);

  std::vector<cd> lambdas;  // the upper members suffice: margins of conjugates are equal
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < r.modal.modes.size(); ++i)
    for (cd l : r.modal.modes[i].eigenvalues)
      if (l.imag() >= 0) {
        lambdas.push_back(l);
        owner.push_back(i);
      }
  const std::vector<double> mc = PbhMargins(A, B, lambdas), mo = PbhMargins(A.transpose(), C.transpose(), lambdas);
  r.pbh.assign(r.modal.modes.size(), {INFINITY, INFINITY, false, false});
  for (std::size_t j = 0; j < lambdas.size(); ++j) {
    ModeStructure& s = r.pbh[owner[j]];
    s.controllability_margin = std::min(s.controllability_margin, mc[j]);
    s.observability_margin = std::min(s.observability_margin, mo[j]);
  }
  std::vector<bool> uncontrollable, unobservable;
  for (ModeStructure& s : r.pbh) {
    s.controllable = s.controllability_margin > kPbhTolerance;
    s.observable = s.observability_margin > kPbhTolerance;
    uncontrollable.push_back(!s.controllable);
    unobservable.push_back(!s.observable);
  }

  if (r.kalman.rank != r.controllability.dim) {
    const Eigen::VectorXd& sv = r.kalman.singular_values;
    r.notes.push_back(fmt::format(
        "rank(ctrb) = {} but the staircase gives {}: the Kalman matrix's singular values span {:.3g} … {:.3g} "
        "(tolerance {:.3g}), so its raw rank is not reliable; trust the staircase and PBH",
        r.kalman.rank, r.controllability.dim, sv.size() > 0 ? sv[0] : 0.0, sv.size() > 0 ? sv[sv.size() - 1] : 0.0,
        r.kalman.tolerance));
  }
  const double match_tol = std::pow(kEps, 0.25) * A.norm();
  for (const std::string& note :
       {CompareHidden("controllability", r.controllability, r.modal, uncontrollable, match_tol),
        CompareHidden("observability", r.observability, r.modal, unobservable, match_tol)})
    if (!note.empty()) r.notes.push_back(note);
  return r;
}

}  // namespace tiltrotor
