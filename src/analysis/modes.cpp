// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/modes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "slicot.hpp"

namespace tiltrotor {
namespace {

using cd = std::complex<double>;

/// Least stable first: Re λ descending, then Im λ descending (a pair's upper member first).
bool LessStable(cd a, cd b) { return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag(); }

/// ω_n, ζ and τ of the mode's representative eigenvalue.
void SetFrequencyAndDamping(Mode& mode) {
  const cd l = mode.eigenvalue;
  mode.natural_frequency = std::abs(l);
  const double zeta = mode.natural_frequency > 0 ? -l.real() / mode.natural_frequency
                                                : std::numeric_limits<double>::quiet_NaN();
  mode.damping_ratio = zeta == 0 ? 0.0 : zeta;  // +0 for an undamped pair, not −0
  mode.time_constant = l.real() != 0 ? -1 / l.real() : std::numeric_limits<double>::infinity();
}

}  // namespace

const char* ToString(ModeKind kind) {
  switch (kind) {
    case ModeKind::kReal: return "real";
    case ModeKind::kOscillatory: return "oscillatory";
    case ModeKind::kCluster: return "cluster";
  }
  return "?";
}

ModalAnalysis AnalyzeModes(const Eigen::MatrixXd& A, double pmax) {
  if (A.rows() != A.cols() || A.rows() == 0)
    throw std::invalid_argument(fmt::format("AnalyzeModes: A is {}×{}, expected a non-empty square matrix", A.rows(), A.cols()));
  if (!A.allFinite()) throw std::invalid_argument("AnalyzeModes: A has a non-finite entry, expected finite values");
  if (!(pmax >= 1)) throw std::invalid_argument(fmt::format("AnalyzeModes: pmax = {}, expected ≥ 1", pmax));
  const int n = static_cast<int>(A.rows());
  int info = 0;

  // Balance A (TB01ID, JOB 'N': A only; exact power-of-2 diagonal similarity).
  Eigen::MatrixXd T = A;
  Eigen::VectorXd scale(n);
  double maxred = 0, dummy = 0;
  const int zero = 0, one = 1;
  tb01id_("N", &n, &zero, &zero, &maxred, T.data(), &n, &dummy, &one, &dummy, &one, scale.data(), &info, 1);
  if (info != 0) throw std::runtime_error(fmt::format("AnalyzeModes: TB01ID failed (INFO = {})", info));

  // Real Schur form (LAPACK DGEES, canonical 2×2 blocks), then block-diagonalize it (MB03RD).
  Eigen::MatrixXd X(n, n);
  Eigen::VectorXd wr(n), wi(n);
  int sdim = 0, lwork = -1;
  double query = 0;
  dgees_("V", "N", nullptr, &n, T.data(), &n, &sdim, wr.data(), wi.data(), X.data(), &n, &query, &lwork, nullptr, &info,
         1, 1);
  lwork = std::max(3 * n, static_cast<int>(query));
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dgees_("V", "N", nullptr, &n, T.data(), &n, &sdim, wr.data(), wi.data(), X.data(), &n, work.data(), &lwork, nullptr,
         &info, 1, 1);
  if (info != 0) throw std::runtime_error(fmt::format("AnalyzeModes: DGEES failed (INFO = {})", info));
  int nblocks = 0;
  std::vector<int> block_size(static_cast<std::size_t>(n));
  const double cluster_tol = 0;  // MB03RD default: relative ε^{1/4}·max|λ|
  mb03rd_("U", "S", &n, &pmax, T.data(), &n, X.data(), &n, &nblocks, block_size.data(), wr.data(), wi.data(),
          &cluster_tol, work.data(), &info, 1, 1);
  if (info != 0) throw std::runtime_error(fmt::format("AnalyzeModes: MB03RD failed (INFO = {})", info));

  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(X);
  const Eigen::MatrixXd Y = lu.inverse();
  const Eigen::VectorXd sx = Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues();

  ModalAnalysis out;
  out.transform_condition = sx[0] / sx[n - 1];
  for (int i = 0; i < n; ++i) out.eigenvalues.emplace_back(wr[i], wi[i]);
  std::sort(out.eigenvalues.begin(), out.eigenvalues.end(), LessStable);

  for (int b = 0, s = 0; b < nblocks; s += block_size[static_cast<std::size_t>(b)], ++b) {
    const int k = block_size[static_cast<std::size_t>(b)];
    Mode mode;
    mode.dimension = k;
    for (int j = s; j < s + k; ++j) mode.eigenvalues.emplace_back(wr[j], wi[j]);
    std::sort(mode.eigenvalues.begin(), mode.eigenvalues.end(), LessStable);
    mode.eigenvalue = mode.eigenvalues.front();
    // diag of the spectral projector, state by state: Σ_ab X(i, s+a) Π(a, b) Y(s+b, i) with Π = I
    // for a real block; for a pair Π = (T_c − λ̄ I)/(λ − λ̄) picks the λ part of the 2×2 block.
    Eigen::VectorXcd d(n);
    if (k == 1) {
      mode.kind = ModeKind::kReal;
      d = (X.col(s).array() * Y.row(s).transpose().array()).cast<cd>();
    } else if (k == 2 && wi[s] != 0) {
      mode.kind = ModeKind::kOscillatory;
      const cd l = mode.eigenvalue;
      const Eigen::Matrix2cd Pi =
          (T.block<2, 2>(s, s).cast<cd>() - std::conj(l) * Eigen::Matrix2cd::Identity()) / (l - std::conj(l));
      const Eigen::MatrixXcd XP = X.middleCols(s, 2).cast<cd>() * Pi;
      d = (XP.array() * Y.middleRows(s, 2).transpose().cast<cd>().array()).rowwise().sum();
    } else {
      mode.kind = ModeKind::kCluster;
      d = (X.middleCols(s, k).array() * Y.middleRows(s, k).transpose().array()).rowwise().sum().cast<cd>();
    }
    mode.participation = d.cwiseAbs();
    mode.participation /= mode.participation.sum();  // Σ d = trace P_c = k (or 1 for a pair), so the sum is > 0
    SetFrequencyAndDamping(mode);
    out.modes.push_back(std::move(mode));
  }
  std::stable_sort(out.modes.begin(), out.modes.end(), [](const Mode& a, const Mode& b) {
    return a.eigenvalue.real() != b.eigenvalue.real() ? a.eigenvalue.real() > b.eigenvalue.real()
                                                      : a.natural_frequency < b.natural_frequency;
  });
  return out;
}

std::string FormatEigenvalue(cd lambda) {
  if (lambda.imag() == 0) return fmt::format("{:.6g}", lambda.real());
  return fmt::format("{:.6g} ± {:.6g}i", lambda.real(), std::abs(lambda.imag()));
}

std::vector<int> DominantStates(const Mode& mode, double share) {
  std::vector<int> idx(static_cast<std::size_t>(mode.participation.size()));
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return mode.participation[a] > mode.participation[b]; });
  std::size_t keep = 1;
  while (keep < idx.size() && mode.participation[idx[keep]] >= share) ++keep;
  idx.resize(std::min(keep, idx.size()));
  return idx;
}

}  // namespace tiltrotor
