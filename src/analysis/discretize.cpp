// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/discretize.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "slicot.hpp"

namespace tiltrotor {
namespace {

void RequireSampleTime(const char* what, double T) {
  if (!(std::isfinite(T) && T > 0))
    throw std::invalid_argument(fmt::format("{}: sample time T = {} s must be finite and > 0", what, T));
}

void RequireShapes(const char* what, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  if (A.rows() != A.cols() || A.rows() == 0)
    throw std::invalid_argument(fmt::format("{}: A is {}x{}; expected a non-empty square matrix", what, A.rows(), A.cols()));
  if (B.rows() != A.rows())
    throw std::invalid_argument(fmt::format("{}: B has {} rows; expected {} (the rows of A)", what, B.rows(), A.rows()));
}

/// A copy with at least one row, so SLICOT gets a valid leading dimension max(1, rows).
Eigen::MatrixXd Padded(const Eigen::MatrixXd& M, Eigen::Index cols) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(1, M.rows()), std::max<Eigen::Index>(1, cols));
  P.topLeftCorner(M.rows(), M.cols()) = M;
  return P;
}

}  // namespace

DiscreteLti ZeroOrderHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T) {
  RequireShapes("ZeroOrderHold", A, B);
  RequireSampleTime("ZeroOrderHold", T);
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * T;
  M.topRightCorner(n, m) = B * T;
  const Eigen::MatrixXd E = M.exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

Eigen::MatrixXd IntegratedExponential(const Eigen::MatrixXd& A, double T) {
  return ZeroOrderHold(A, Eigen::MatrixXd::Identity(A.rows(), A.cols()), T).B_d;
}

DiscreteStateSpace Tustin(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                          const Eigen::MatrixXd& D, double T, double prewarp_rad_s) {
  const char* what = "Tustin";
  RequireShapes(what, A, B);
  RequireSampleTime(what, T);
  if (C.cols() != A.rows())
    throw std::invalid_argument(fmt::format("{}: C has {} columns; expected {} (the rows of A)", what, C.cols(), A.rows()));
  if (D.rows() != C.rows() || D.cols() != B.cols())
    throw std::invalid_argument(
        fmt::format("{}: D is {}x{}; expected {}x{} (rows of C x columns of B)", what, D.rows(), D.cols(), C.rows(), B.cols()));
  if (!(std::isfinite(prewarp_rad_s) && prewarp_rad_s >= 0 && prewarp_rad_s * T < std::numbers::pi))
    throw std::invalid_argument(fmt::format(
        "{}: prewarp frequency {} rad/s must be 0 (none) or in (0, pi/T) = (0, {}) rad/s", what, prewarp_rad_s,
        std::numbers::pi / T));
  const double beta = prewarp_rad_s > 0 ? prewarp_rad_s / std::tan(prewarp_rad_s * T / 2) : 2 / T;
  const double alpha = 1;
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols()), p = static_cast<int>(C.rows());
  Eigen::MatrixXd a = A, b = Padded(B, m), c = Padded(C, n), d = Padded(D, m);
  const int lda = n, ldb = n, ldc = static_cast<int>(c.rows()), ldd = static_cast<int>(d.rows());
  const int ldwork = std::max(1, 64 * n);  // ≥ max(1, N); N·NB with a generous block size
  std::vector<int> iwork(static_cast<std::size_t>(n));
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  int info = 0;
  ab04md_("C", &n, &m, &p, &alpha, &beta, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, d.data(), &ldd,
          iwork.data(), dwork.data(), &ldwork, &info, 1);
  if (info < 0) throw std::logic_error(fmt::format("{}: SLICOT AB04MD rejected argument {}", what, -info));
  if (info > 0)
    throw std::runtime_error(fmt::format(
        "{}: beta I - A is singular (A has the eigenvalue beta = {} rad/s); choose another T or prewarp frequency",
        what, beta));
  return {a, b.topLeftCorner(n, m), c.topLeftCorner(p, n), d.topLeftCorner(p, m), T};
}

Vector12<double> ExponentialEulerStep(const Model<AutoDiff16>& model, const Vector12<double>& x,
                                      const InputVector<double>& u, double T, const Eigen::Vector3d& wind_N) {
  const Linearization lin = Linearize(model, x, u, wind_N);
  Eigen::Matrix<double, 13, 13> M = Eigen::Matrix<double, 13, 13>::Zero();
  M.topLeftCorner<12, 12>() = lin.A * T;
  M.topRightCorner<12, 1>() = lin.f0 * T;
  const Eigen::Matrix<double, 13, 13> E = M.exp();
  return x + E.topRightCorner<12, 1>();
}

}  // namespace tiltrotor
