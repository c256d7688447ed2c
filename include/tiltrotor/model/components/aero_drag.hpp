// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Body aerodynamic drag (MODEL_SPEC §3.5; replaces thesis [74]–[86]): per body axis j, form drag
/// F_f,j = −½ρ C_D,j A_j |u_j| u_j e_j on the normal component u_j = e_j·v_a, and skin friction
/// F_s,j = −½ρ C_f(Re_j) S_wet,j |t_j| t_j on the tangential flow t_j = v_a − u_j e_j, with
/// Re_j = ρ|t_j|L_ref/μ. All planes act at r_cp. ρ and μ come from the ISA at the vehicle's altitude.
#include <cmath>

#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

/// C_f(Re) |t| for the tangential speed |t| = `t` and Re = |t| / ν_L, with ν_L = μ/(ρ L_ref): the
/// flat-plate skin-friction coefficient (MODEL_SPEC §3.5; laminar Blasius below Re = 5e5,
/// Prandtl–Schlichting with the transition correction above, continuous at 5e5) times the speed.
/// The laminar branch is written 1.328 √(|t| ν_L) (= 1.328 |t| / √Re), which needs no division.
template <typename T> T SkinFrictionTimesSpeed(const T& t, const T& nu_L) {
  using std::pow;
  using std::sqrt;
  if (t < 5e5 * nu_L) return 1.328 * sqrt(t * nu_L);
  const T Re = t / nu_L;
  return (0.074 / pow(Re, 0.2) - 1742.0 / Re) * t;
}

/// The skin-friction coefficient C_f(Re) itself.
template <typename T> T SkinFrictionCoefficient(const T& Re) { return SkinFrictionTimesSpeed<T>(Re, T(1)) / Re; }

template <typename T> class AeroDrag final : public ForceMomentComponent<T> {
 public:
  AeroDrag(const VehicleParams& v, const EnvironmentParams&) : ForceMomentComponent<T>("aero_drag"), p_(v.aero) {
    const AeroParams& p = v.aero;
    cd_area_ = p.cd.cwiseProduct(p.area);
    r_cp_ = p.center_of_pressure_B;
  }

 private:
  bool DoNeedsAirData() const override { return true; }
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    using std::abs;
    using std::sqrt;
    const Vector3<T>& va = in.v_WB_B;
    const T half_rho = T(0.5) * in.air.density;
    const T nu_L = in.air.viscosity / (in.air.density * p_.reference_length);  // |t|/Re [m/s]
    const T va2 = va.squaredNorm();
    Vector3<T> F = Vector3<T>::Zero();
    for (int j = 0; j < 3; ++j) {
      const T uj = va[j];
      F[j] -= half_rho * cd_area_[j] * abs(uj) * uj;  // form drag on plane j
      // Skin friction −k t_j, k = ½ρ S_wet,j C_f |t_j|, on the components i ≠ j of v_a (those of t_j),
      // subtracted on every path with k = 0 where there is none (F_i − 0·v_i is F_i exactly). When it
      // was subtracted only where k > 0, GCC kept F on the stack, stored its elements one by one and
      // read them back as vectors, which the stores cannot forward (docs/PERFORMANCE.md).
      T k = T(0);
      if (p_.wetted_area[j] > 0) {
        const T t2 = va2 - uj * uj;  // |t_j|²: the flow tangential to plane j
        if (ValueOf(t2) > 0) k = half_rho * p_.wetted_area[j] * SkinFrictionTimesSpeed<T>(sqrt(t2), nu_L);
      }
      for (int i = 0; i < 3; ++i)
        if (i != j) F[i] -= k * va[i];
    }
    w->F_B += F;
    w->M_B += r_cp_.cross(F);  // all planes act at r_cp
  }
  Eigen::Vector3d cd_area_;
  Eigen::Vector3d r_cp_;  // double also for AD (see rotor_thrust.hpp)
  AeroParams p_;
};

}  // namespace tiltrotor
