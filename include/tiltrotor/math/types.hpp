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

/// Forward-mode AD scalar with a fixed derivative vector over (x, u): 12 + 5 = 17 directions.
using AutoDiff17 = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNumStates + kNumInputs, 1>>;
/// AD scalar over the actuator-state form (x, u_actual, u_cmd): 12 + 5 + 5 = 22 directions.
using AutoDiff22 = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNumStates + 2 * kNumInputs, 1>>;

/// Plain value of a scalar (identity for double, `.value()` for AutoDiff).
inline double ValueOf(double x) { return x; }
template <typename D> double ValueOf(const Eigen::AutoDiffScalar<D>& x) { return x.value(); }

}  // namespace tiltrotor
