// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Rotor reaction (drag) torque: M_react = −Σ σ_i Q_i n_i, Q_i = k_Q,i ω_i² for a static rotor
/// (MODEL_SPEC (R3)) or the propeller law (VTOL_SPEC §4; RotorKinematics::torque). Omitted by the
/// thesis; it sets the yaw trim and makes δ = 0 hover a non-equilibrium (MODEL_SPEC §5).
#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

template <typename T> class RotorReaction final : public ForceMomentComponent<T> {
 public:
  RotorReaction(const VehicleParams& v, const EnvironmentParams&) : ForceMomentComponent<T>("rotor_reaction") {
    for (int i = 0; i < 3; ++i) sigma_[i] = v.rotors[i].sigma;
  }

 private:
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    Vector3<T> M = w->M_B;  // a local sum in the order of `w->M_B -= …` (see rotor_thrust.hpp)
    for (int i = 0; i < 3; ++i) {
      const RotorKinematics<T>& rk = in.rotors[i];
      M -= (sigma_[i] * rk.torque) * rk.n_B;
    }
    w->M_B = M;
  }
  std::array<double, 3> sigma_{};
};

}  // namespace tiltrotor
