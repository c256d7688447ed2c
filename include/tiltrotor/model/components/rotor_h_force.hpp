// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Rotor H-force (rotor drag, optional; VEHICLE_DEFAULTS row 14, the RotorS/PX4 Gazebo form):
/// F_H,i = −k_d,i ω_i v_⊥,i, where v_⊥,i is the air-relative velocity of hub i, v_a + Ω × r_i,
/// minus its component along the rotor axis n_i. Applied at the hub r_i.
#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

template <typename T> class RotorHForce final : public ForceMomentComponent<T> {
 public:
  RotorHForce(const VehicleParams& v, const EnvironmentParams&) : ForceMomentComponent<T>("rotor_h_force") {
    for (int i = 0; i < 3; ++i) {
      k_d_[i] = v.rotors[i].k_drag;
      r_B_[i] = v.rotors[i].position_B;
    }
  }

 private:
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    Vector3<T> F = Vector3<T>::Zero(), M = Vector3<T>::Zero();
    for (int i = 0; i < 3; ++i) {
      const RotorKinematics<T>& rk = in.rotors[i];
      const Vector3<T> v_hub = in.v_WB_B + in.w_NB_B.cross(r_B_[i]);
      const Vector3<T> F_i = (-k_d_[i] * rk.omega) * (v_hub - rk.n_B.dot(v_hub) * rk.n_B);
      F += F_i;
      M += r_B_[i].cross(F_i);
    }
    w->F_B += F;
    w->M_B += M;
  }
  std::array<double, 3> k_d_{};
  std::array<Eigen::Vector3d, 3> r_B_{};  // stored once, double also for AD (see rotor_thrust.hpp)
};

}  // namespace tiltrotor
