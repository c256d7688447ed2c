// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Fixed-size Eigen aliases and the automatic-differentiation scalar used across tiltrotor.
#include <Eigen/Core>
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace tiltrotor {

template <typename T> using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T> using Vector4 = Eigen::Matrix<T, 4, 1>;
template <typename T> using Vector5 = Eigen::Matrix<T, 5, 1>;
template <typename T> using Vector12 = Eigen::Matrix<T, 12, 1>;
template <typename T> using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// Number of states of the 12-state interface [x y z u v w phi theta psi p q r].
inline constexpr int kNumStates = 12;
/// Number of inputs [omega_l omega_r omega_b delta_l delta_r].
inline constexpr int kNumInputs = 5;

/// Forward-mode AD scalar of the Euler-form Jacobians ∂f/∂x (12 × 12) and ∂f/∂u (12 × 5).
/// f does not depend on the horizontal position x, y (gravity is uniform, the ISA depends on z only,
/// the wind enters f as a value), so those two columns are exactly zero and get no direction: the
/// other 10 states and the 5 inputs take directions 0–14 (StateDirection, InputDirection), padded
/// to 16 — a width Eigen vectorises and inlines, where with 17 every AD operation is an out-of-line
/// loop and the Jacobian costs 2.5× more (docs/PERFORMANCE.md). tests/unit/model/test_model.cpp
/// checks the invariance bit for bit.
using AutoDiff16 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;
/// The AutoDiff16 direction of state i (−1 for x and y, which have none) and of input j.
constexpr int StateDirection(int i) { return i < 2 ? -1 : i - 2; }
constexpr int InputDirection(int j) { return kNumStates - 2 + j; }
/// x and u as AutoDiff16 values seeded with those directions (x and y constant).
inline void SeedEulerJacobian(const Vector12<double>& x, const Vector5<double>& u, Vector12<AutoDiff16>* x_ad,
                              Vector5<AutoDiff16>* u_ad) {
  using D = AutoDiff16::DerType;
  for (int i = 0; i < kNumStates; ++i)
    (*x_ad)[i] = StateDirection(i) < 0 ? AutoDiff16(x[i], D::Zero()) : AutoDiff16(x[i], D::Unit(StateDirection(i)));
  for (int j = 0; j < kNumInputs; ++j) (*u_ad)[j] = AutoDiff16(u[j], D::Unit(InputDirection(j)));
}
/// The Jacobian row [∂v/∂x (12), ∂v/∂u (5)] of one AutoDiff16 value seeded by SeedEulerJacobian.
inline Eigen::Matrix<double, 1, kNumStates + kNumInputs> JacobianRow(const AutoDiff16& v) {
  Eigen::Matrix<double, 1, kNumStates + kNumInputs> row;
  row.head<2>().setZero();
  row.tail<kNumStates + kNumInputs - 2>() = v.derivatives().head<kNumStates + kNumInputs - 2>().transpose();
  return row;
}
/// AD scalar over the actuator-state form (x, u_actual, u_cmd): 12 + 5 + 5 = 22 directions.
using AutoDiff22 = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNumStates + 2 * kNumInputs, 1>>;

/// The row of all 22 directions of an AutoDiff22 value.
inline Eigen::Matrix<double, 1, kNumStates + 2 * kNumInputs> JacobianRow(const AutoDiff22& v) {
  return v.derivatives().transpose();
}

/// Plain value of a scalar (identity for double, `.value()` for AutoDiff).
inline double ValueOf(double x) { return x; }
template <typename D> double ValueOf(const Eigen::AutoDiffScalar<D>& x) { return x.value(); }

}  // namespace tiltrotor
