// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/control/references/waypoints.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "common.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {
namespace {

/// d^k/dσ^k σ^n.
double PowerDerivative(int n, int k, double s) {
  if (k > n) return 0;
  double c = 1;
  for (int i = 0; i < k; ++i) c *= n - i;
  return c * std::pow(s, n - k);
}

/// f(m) f(n)/(m + n − 7), f(m) = m!/(m−4)!: ∫₀¹ (d⁴σ^m/dσ⁴)(d⁴σ^n/dσ⁴) dσ.
double SnapGram(int m, int n) {
  if (m < 4 || n < 4) return 0;
  return PowerDerivative(m, 4, 1) * PowerDerivative(n, 4, 1) / (m + n - 7);
}

}  // namespace

using namespace references;

std::vector<Setpoint> WaypointReference::TimedAtSpeed(std::vector<Setpoint> points, double speed,
                                                      double t_start) {
  CheckPositive(speed, "speed", "a mean speed [m/s]");
  if (!std::isfinite(speed) || !std::isfinite(t_start))
    throw ParameterError("speed", "the speed and the start time must be finite");
  double t = t_start;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0) {
      const double d = (points[k].p_N - points[k - 1].p_N).norm();
      if (!(d > 0))
        throw ParameterError(fmt::format("points[{}].p", k),
                             "expected a position different from the previous point's (with a speed, "
                             "each segment's duration is its length / speed)");
      t += d / speed;
    }
    points[k].t = t;
  }
  return points;
}

WaypointReference::WaypointReference(std::vector<Setpoint> points, Smoothing smoothing) {
  if (points.size() < 2) throw ParameterError("points", "expected at least two waypoints");
  CheckTimes(points, "points");
  const int n = static_cast<int>(points.size()) - 1;  // segments
  Eigen::Matrix<double, Eigen::Dynamic, 4> w(n + 1, 4);
  for (int k = 0; k <= n; ++k) {
    times_.push_back(points[k].t);
    w.row(k) << points[k].p_N.transpose(), points[k].psi;
  }
  coefficients_.assign(n, Eigen::Matrix<double, 8, 4>::Zero());
  if (smoothing == Smoothing::kMinJerk) {
    for (int k = 0; k < n; ++k) {
      const Eigen::RowVector4d delta = w.row(k + 1) - w.row(k);
      coefficients_[k].row(0) = w.row(k);
      coefficients_[k].row(3) = 10 * delta;
      coefficients_[k].row(4) = -15 * delta;
      coefficients_[k].row(5) = 6 * delta;
    }
    return;
  }
  // Minimum snap: the KKT system [2Q Aᵀ; A 0][c; λ] = [0; b] of min cᵀQc s.t. Ac = b, in the
  // normalized time σ of each segment (c: 8 coefficients per segment, one column per coordinate).
  // ∫ ‖d⁴p/dt⁴‖² dt over segment k is (1/T_k⁷) cᵀ G c; the costs are scaled by T̄⁷ (T̄ the mean
  // duration) and derivative constraints by T̄^d to keep the system well scaled.
  std::vector<double> T(n);
  double mean = 0;
  for (int k = 0; k < n; ++k) mean += (T[k] = times_[k + 1] - times_[k]) / n;
  const int unknowns = 8 * n, constraints = 2 * n + 6 + 3 * (n - 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(unknowns + constraints, unknowns + constraints);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns + constraints, 4);
  for (int k = 0; k < n; ++k) {
    const double weight = std::pow(mean / T[k], 7);
    for (int a = 4; a < 8; ++a)
      for (int b = 4; b < 8; ++b) K(8 * k + a, 8 * k + b) = 2 * weight * SnapGram(a, b);
  }
  int row = unknowns;
  const auto add = [&](int r, int col, double value) {
    K(r, col) += value;
    K(col, r) += value;
  };
  for (int k = 0; k < n; ++k) {  // pass through both ends of each segment
    add(row, 8 * k, 1);
    rhs.row(row++) = w.row(k);
    for (int m = 0; m < 8; ++m) add(row, 8 * k + m, 1);
    rhs.row(row++) = w.row(k + 1);
  }
  for (int d = 1; d <= 3; ++d) {  // at rest at both ends
    add(row++, d, PowerDerivative(d, d, 0));
    for (int m = d; m < 8; ++m) add(row, 8 * (n - 1) + m, PowerDerivative(m, d, 1));
    ++row;
  }
  for (int k = 1; k < n; ++k)  // continuous v, a, j at interior points
    for (int d = 1; d <= 3; ++d) {
      for (int m = d; m < 8; ++m)
        add(row, 8 * (k - 1) + m, PowerDerivative(m, d, 1) * std::pow(mean / T[k - 1], d));
      add(row, 8 * k + d, -PowerDerivative(d, d, 0) * std::pow(mean / T[k], d));
      ++row;
    }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
  if (!lu.isInvertible())
    throw ParameterError("points", "the minimum-snap system is singular (are the times distinct?)");
  const Eigen::MatrixXd solution = lu.solve(rhs);
  for (int k = 0; k < n; ++k) coefficients_[k] = solution.middleRows(8 * k, 8);
}

Eigen::Vector4d WaypointReference::Derivative(double t, int order) const {
  if (order < 0 || order > 7) throw ParameterError("order", "expected a derivative order in 0..7");
  const int n = static_cast<int>(coefficients_.size());
  if (t < times_.front() || t > times_.back()) {
    if (order > 0) return Eigen::Vector4d::Zero();
    if (t < times_.front()) return coefficients_.front().row(0).transpose();
    return coefficients_.back().colwise().sum().transpose();
  }
  const int k = std::clamp(
      static_cast<int>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1, 0, n - 1);
  const double T = times_[k + 1] - times_[k];
  const double s = std::clamp((t - times_[k]) / T, 0.0, 1.0);
  Eigen::Matrix<double, 1, 8> basis;
  for (int m = 0; m < 8; ++m) basis[m] = PowerDerivative(m, order, s);
  return (basis * coefficients_[k]).transpose() / std::pow(T, order);
}

ReferenceSample WaypointReference::At(double t) const {
  ReferenceSample r;
  const Eigen::Vector4d p = Derivative(t, 0), v = Derivative(t, 1), a = Derivative(t, 2), j = Derivative(t, 3);
  r.p_N = p.head<3>();
  r.psi = p[3];
  r.v_N = v.head<3>();
  r.psi_rate = v[3];
  r.a_N = a.head<3>();
  r.j_N = j.head<3>();
  return r;
}

}  // namespace tiltrotor
