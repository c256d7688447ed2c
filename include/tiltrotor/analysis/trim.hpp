// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Hover trim via virtual inputs (MODEL_SPEC §4, §5).
#include <stdexcept>
#include <string>

#include "tiltrotor/model/model.hpp"

namespace tiltrotor {

using Matrix5d = Eigen::Matrix<double, 5, 5>;

/// Thrown when no trim exists; the message says why (e.g. which limit is exceeded).
class TrimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// B5: the map from virtual inputs v = [X_l, Z_l, X_r, Z_r, T_b] to [Fx, Fz, Mx, My, Mz] of thrust,
/// thrust moment and reaction torque (MODEL_SPEC §4; the Fy row is identically zero).
Matrix5d VirtualInputMatrix(const VehicleParams& vehicle);

/// Allocation: actuator positions u = [ω_l ω_r ω_b δ_l δ_r] producing the virtual input v
/// (T_j = √(X_j² + Z_j²), δ_j = atan2(X_j, Z_j), ω = √(T/k_T)). Limits are not applied.
Vector5<double> InputsFromVirtual(const VehicleParams& vehicle, const Vector5<double>& v);

struct HoverTrim {
  Vector5<double> v;        ///< virtual input v* [N]
  Vector5<double> u;        ///< actuator input u* (rad/s, rad)
  Vector12<double> x;       ///< trim state (V = 0, Ω = 0, φ = 0)
  double residual = 0;      ///< ‖f(x*, u*)‖∞ of the 12-state model
};

/// Hover trim at heading psi, position p_N and pitch theta (MODEL_SPEC §5: φ = 0 and the 5×5 linear
/// solve B5 v = [m g sθ, −m g cθ, 0, 0, 0]). Requires no body drag at rest (true without wind).
/// Throws TrimError if the trim needs negative thrust (CoM not between the front rotors and the
/// tail), a tilt outside the servo range or a rotor speed beyond its limit.
HoverTrim SolveHoverTrim(const Model<double>& model, double psi = 0, const Eigen::Vector3d& p_N = Eigen::Vector3d::Zero(),
                         double theta = 0);

}  // namespace tiltrotor
