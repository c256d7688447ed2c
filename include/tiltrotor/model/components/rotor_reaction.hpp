// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Rotor reaction (drag) torque: M_react = −Σ σ_i k_Q,i ω_i² n_i (MODEL_SPEC (R3)). Omitted by the
/// thesis; it sets the yaw trim and makes δ = 0 hover a non-equilibrium (MODEL_SPEC §5).
#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

template <typename T> class RotorReaction final : public ForceMomentComponent<T> {
 public:
  explicit RotorReaction(const std::array<RotorParams, 3>& rotors)
      : ForceMomentComponent<T>("rotor_reaction") {
    for (int i = 0; i < 3; ++i) sigma_k_Q_[i] = rotors[i].sigma * rotors[i].k_Q;
  }

 private:
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    for (int i = 0; i < 3; ++i) {
      const RotorKinematics<T>& rk = in.rotors[i];
      w->M_B -= (sigma_k_Q_[i] * rk.omega * rk.omega) * rk.n_B;
    }
  }
  std::array<double, 3> sigma_k_Q_{};
};

}  // namespace tiltrotor
