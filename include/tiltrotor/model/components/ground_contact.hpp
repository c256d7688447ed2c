// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Ground contact through landing gear: each contact point r_i (B) below the ground plane
/// z_N = z_g (EnvironmentParams::ground_altitude) is a spring–damper along the ground normal that
/// only pushes, with regularised Coulomb friction in the ground plane (docs/model.md):
/// ```
/// d_i = z_N,i − z_g (penetration, > 0 below the ground),  v_i = R (V + Ω × r_i) (point velocity, N)
/// F_n,i = max(0, k d_i + c ḋ_i) where d_i > 0, else 0     (ḋ_i = v_i,z; never pulls)
/// F_t,i = −μ F_n,i [v_i,x, v_i,y] / √(v_i,x² + v_i,y² + v_ε²)
/// F_i = Rᵀ [F_t,i; −F_n,i],  M_i = r_i × F_i
/// ```
/// The regularisation speed v_ε makes friction smooth (a stiff viscous law below v_ε) instead of a
/// stick–slip switch; a resting vehicle creeps at most at O(v_ε · tangential load / (μ F_n)).
/// Without a ground (ground_altitude unset) the component adds nothing.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

template <typename T> class GroundContact final : public ForceMomentComponent<T> {
 public:
  GroundContact(const VehicleParams& v, const EnvironmentParams& env) : ForceMomentComponent<T>("ground_contact") {
    if (!v.landing_gear)
      throw ParameterError("components.ground_contact", "the ground_contact component needs the vehicle's landing_gear");
    gear_ = *v.landing_gear;
    if (env.ground_altitude) ground_z_N_ = -*env.ground_altitude;
    for (const Eigen::Vector3d& r : gear_.points_B) reach_ = std::max(reach_, r.norm());
  }

 private:
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    using std::sqrt;
    if (!ground_z_N_) return;
    // No point lies farther than reach_ from the CoM (|r_N,z| ≤ |r|): above the ground by more, none touches.
    if (ValueOf(in.z_N) + reach_ < *ground_z_N_) return;
    for (const Eigen::Vector3d& r : gear_.points_B) {
      const Vector3<T> r_T = r.cast<T>();
      const Vector3<T> r_N = in.R_NB * r_T;
      const T d = in.z_N + r_N.z() - *ground_z_N_;
      if (!(ValueOf(d) > 0)) continue;
      const Vector3<T> v_N = in.R_NB * Vector3<T>(in.v_NB_B + in.w_NB_B.cross(r_T));
      const T push = gear_.stiffness * d + gear_.damping * v_N.z();
      if (!(ValueOf(push) > 0)) continue;  // the damper would pull: no force
      const T slip = sqrt(v_N.x() * v_N.x() + v_N.y() * v_N.y() + gear_.friction_speed * gear_.friction_speed);
      const T friction_per_speed = -gear_.friction * push / slip;
      const Vector3<T> F_N(friction_per_speed * v_N.x(), friction_per_speed * v_N.y(), -push);
      const Vector3<T> F_B = in.R_NB.transpose() * F_N;
      w->F_B += F_B;
      w->M_B += r_T.cross(F_B);
    }
  }
  LandingGearParams gear_;
  std::optional<double> ground_z_N_;
  double reach_ = 0;  ///< the farthest contact point from the CoM [m]
};

}  // namespace tiltrotor
