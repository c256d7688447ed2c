// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Rotor thrust: T_i along n_i, applied at r_i (MODEL_SPEC (R1), (R2); thesis [10]–[26] with the tail
/// moment sign of [25] corrected to [−y_b, x_b, 0] T_b by construction). T_i is the rotor model's
/// (RotorKinematics::thrust: k_T ω² for a static rotor, the propeller law of VTOL_SPEC §4 otherwise).
#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

template <typename T> class RotorThrust final : public ForceMomentComponent<T> {
 public:
  RotorThrust(const VehicleParams& v, const EnvironmentParams&) : ForceMomentComponent<T>("rotor_thrust") {
    for (int i = 0; i < 3; ++i) r_B_[i] = v.rotors[i].position_B;
  }

 private:
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    // Accumulated in a local copy (registers: `w` might alias `in` for the compiler), in the same
    // order as adding into *w directly.
    Wrench<T> sum = *w;
    for (int i = 0; i < 3; ++i) {
      const RotorKinematics<T>& rk = in.rotors[i];
      AddForceAtPoint<T>(r_B_[i], rk.thrust * rk.n_B, &sum);  // the force at the hub
    }
    *w = sum;
  }
  // Stored once (not `position_B.cast<T>()` per call, which copies through the stack), as double
  // also for AD scalars: a constant × AD product is one pass over the derivatives, AD × AD two.
  std::array<Eigen::Vector3d, 3> r_B_{};
};

}  // namespace tiltrotor
