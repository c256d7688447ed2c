// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/analysis/discretize.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace tiltrotor {

DiscreteLti ZeroOrderHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * T;
  M.topRightCorner(n, m) = B * T;
  const Eigen::MatrixXd E = M.exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

Eigen::MatrixXd IntegratedExponential(const Eigen::MatrixXd& A, double T) {
  return ZeroOrderHold(A, Eigen::MatrixXd::Identity(A.rows(), A.rows()), T).B_d;
}

Vector12<double> ExponentialEulerStep(const Model<AutoDiff17>& model, const Vector12<double>& x,
                                      const Vector5<double>& u, double T, const Eigen::Vector3d& wind_N) {
  const Linearization lin = Linearize(model, x, u, wind_N);
  Eigen::Matrix<double, 13, 13> M = Eigen::Matrix<double, 13, 13>::Zero();
  M.topLeftCorner<12, 12>() = lin.A * T;
  M.topRightCorner<12, 1>() = lin.f0 * T;
  const Eigen::Matrix<double, 13, 13> E = M.exp();
  return x + E.topRightCorner<12, 1>();
}

}  // namespace tiltrotor
