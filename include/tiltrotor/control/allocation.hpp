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
  InputVector<double> u;     ///< one value per actuator channel (rad/s, rad), within the limits; surfaces 0
  VirtualVector v;           ///< achieved virtual input [N]
  VirtualVector wrench;      ///< achieved [Fx, Fz, Mx, My, Mz] = B5 v
  bool saturated = false;    ///< the demand had to be reduced
  double reduction = 0;      ///< ‖W − achieved‖ / ‖W‖ (0 if not saturated)
};

class Allocator {
 public:
  /// Precomputes B5⁻¹ and the thrust limits of each rotor from the vehicle's speed limits, with the
  /// rotor model's static law at the ISA density of the environment's origin altitude (a static
  /// rotor ignores it).
  explicit Allocator(const VehicleParams& vehicle, const EnvironmentParams& env = {});
  /// Allocate a desired wrench [Fx, Fz, Mx, My, Mz] (body axes, about the CoM).
  Allocation Allocate(const VirtualVector& wrench) const;
  /// True if the virtual input respects every thrust and tilt limit.
  bool Feasible(const VirtualVector& v) const;
  const Matrix5d& matrix() const { return B5_; }
  const ActuatorLayout& layout() const { return layout_; }

 private:
  VirtualVector Clamp(const VirtualVector& v) const;
  VehicleParams vehicle_;
  ActuatorLayout layout_;
  double rho_;
  Matrix5d B5_, B5_inv_;
  std::array<double, 3> T_min_{}, T_max_{};
};

}  // namespace tiltrotor
