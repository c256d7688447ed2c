// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Gravity: F_g = m g R_NBᵀ e_z = m g [−sθ, sφcθ, cφcθ] (MODEL_SPEC (G); corrects thesis [19]–[21],
/// which used R instead of Rᵀ). No moment about the CoM.
#include "tiltrotor/model/component.hpp"

namespace tiltrotor {

template <typename T> class Gravity final : public ForceMomentComponent<T> {
 public:
  Gravity(const VehicleParams& v, const EnvironmentParams& env)
      : ForceMomentComponent<T>("gravity"), mg_(v.mass * env.gravity) {}

 private:
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    w->F_B += mg_ * in.R_NB.row(2).transpose();  // row 3 of R_NB = R_NBᵀ e_z
  }
  double mg_;
};

}  // namespace tiltrotor
