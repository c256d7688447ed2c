// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Control allocation (MODEL_SPEC §4): a desired body wrench W = [Fx, Fz, Mx, My, Mz] (N, N m; the
/// lateral force Fy cannot be produced) is mapped exactly to the virtual inputs
/// v = [X_l, Z_l, X_r, Z_r, T_b] = B5⁻¹ W, then to rotor speeds and tilts. When that needs more than
/// the actuators can give, the demand is reduced in a documented priority order, so thrust and
/// attitude authority are kept first:
///   1. Fz, Mx, My (thrust and roll/pitch: what keeps the vehicle in the air and upright),
///   2. Mz (yaw, by differential tilt),
///   3. Fx (forward force, by collective tilt).
/// The lowest-priority group still in the demand is scaled by the largest feasible factor in [0, 1]
/// (bisection); if even priority 1 is infeasible, Mx and My are scaled, then each rotor is clamped.
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

/// The result of one allocation.
struct Allocation {
  Vector5<double> u;         ///< [ω_l ω_r ω_b δ_l δ_r] (rad/s, rad), within the actuator limits
  Vector5<double> v;         ///< achieved virtual input [N]
  Vector5<double> wrench;    ///< achieved [Fx, Fz, Mx, My, Mz] = B5 v
  bool saturated = false;    ///< the demand had to be reduced
  double reduction = 0;      ///< ‖W − achieved‖ / ‖W‖ (0 if not saturated)
};

class Allocator {
 public:
  /// Precomputes B5⁻¹ and the thrust limits of each rotor from the vehicle's speed limits.
  explicit Allocator(const VehicleParams& vehicle);
  /// Allocate a desired wrench [Fx, Fz, Mx, My, Mz] (body axes, about the CoM).
  Allocation Allocate(const Vector5<double>& wrench) const;
  /// True if the virtual input respects every thrust and tilt limit.
  bool Feasible(const Vector5<double>& v) const;
  const Matrix5d& matrix() const { return B5_; }

 private:
  Vector5<double> Clamp(const Vector5<double>& v) const;
  VehicleParams vehicle_;
  Matrix5d B5_, B5_inv_;
  std::array<double, 3> T_min_{}, T_max_{};
};

}  // namespace tiltrotor
