// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Rotor gyroscopic moments: M_gyro = −Σ [Ω × h_i + σ_i I_r,i (ω̇_i n_i + ω_i ṅ_i)], with the spin
/// angular momentum h_i = σ_i I_r,i ω_i n_i (MODEL_SPEC (R4); replaces thesis [27]–[34]). The three
/// parts are the precession of every rotor (tail included), the spin-up torque and the tilt-rate term.
#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

/// True for a zero value whose derivatives (for AD scalars) are all zero too.
inline bool IsExactZero(double x) { return x == 0; }
template <typename D> bool IsExactZero(const Eigen::AutoDiffScalar<D>& x) {
  return x.value() == 0 && x.derivatives().isZero(0);
}

/// Net rotor spin angular momentum Σ h_i in B [kg m²/s].
template <typename T>
Vector3<T> RotorAngularMomentum(const std::array<double, 3>& sigma_I_r,
                                const std::array<RotorKinematics<T>, 3>& rotors) {
  Vector3<T> h = Vector3<T>::Zero();
  for (int i = 0; i < 3; ++i) h += (sigma_I_r[i] * rotors[i].omega) * rotors[i].n_B;
  return h;
}

template <typename T> class RotorGyroscopic final : public ForceMomentComponent<T> {
 public:
  RotorGyroscopic(const VehicleParams& v, const EnvironmentParams&) : ForceMomentComponent<T>("rotor_gyroscopic") {
    for (int i = 0; i < 3; ++i) sigma_I_r_[i] = v.rotors[i].sigma * v.rotors[i].inertia;
  }
  const std::array<double, 3>& sigma_I_r() const { return sigma_I_r_; }

 private:
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    const Vector3<T> h = RotorAngularMomentum<T>(sigma_I_r_, in.rotors);
    w->M_B -= in.w_NB_B.cross(h);
    for (int i = 0; i < 3; ++i) {
      const RotorKinematics<T>& rk = in.rotors[i];
      // With u̇ = 0 (every linearization of the Euler form) the term is an exact zero: skip it.
      if (IsExactZero(rk.omega_dot) && IsExactZero(rk.n_dot_B[0]) && IsExactZero(rk.n_dot_B[1]) &&
          IsExactZero(rk.n_dot_B[2]))
        continue;
      w->M_B -= sigma_I_r_[i] * (rk.omega_dot * rk.n_B + rk.omega * rk.n_dot_B);
    }
  }
  std::array<double, 3> sigma_I_r_{};
};

}  // namespace tiltrotor
