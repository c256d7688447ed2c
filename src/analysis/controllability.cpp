// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/controllability.hpp"

#include <algorithm>
#include <limits>

namespace tiltrotor {

KalmanRank ControllabilityMatrixRank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd C(n, n * m);
  Eigen::MatrixXd blk = B;
  for (Eigen::Index k = 0; k < n; ++k) {
    C.middleCols(k * m, m) = blk;
    blk = A * blk;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C);
  const Eigen::VectorXd s = svd.singularValues();
  KalmanRank r;
  r.tolerance = static_cast<double>(std::max(n * m, n)) * std::numeric_limits<double>::epsilon() * s[0];
  r.rank = static_cast<int>((s.array() > r.tolerance).count());
  return r;
}

std::vector<std::complex<double>> PbhUncontrollableModes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                         double rtol) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd AB(n, n + m);
  AB << A, B;
  const double scale = AB.norm();
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<std::complex<double>> out;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = es.eigenvalues()[i];
    Eigen::MatrixXcd M(n, n + m);
    M << A.cast<std::complex<double>>() - lambda * Eigen::MatrixXcd::Identity(n, n), B.cast<std::complex<double>>();
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(M);
    if (svd.singularValues()[n - 1] <= rtol * scale) out.push_back(lambda);
  }
  return out;
}

}  // namespace tiltrotor
