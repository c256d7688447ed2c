// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Controllability tests: the raw Kalman rank (with its tolerance stated) and the PBH eigenvalue
/// test. Do not trust a raw rank(ctrb) alone (docs: NUMERICS "Controllability").
#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace tiltrotor {

struct KalmanRank {
  int rank = 0;
  double tolerance = 0;  ///< singular values above this count: max(n·m, n)·eps·σ_max
};
/// rank [B, AB, …, A^{n−1}B] by SVD.
KalmanRank ControllabilityMatrixRank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

/// Eigenvalues λ of A for which rank [A − λI, B] < n (PBH), with relative tolerance `rtol` on the
/// smallest singular value of [A − λI, B] relative to ‖[A, B]‖.
std::vector<std::complex<double>> PbhUncontrollableModes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                         double rtol = 1e-10);

}  // namespace tiltrotor
