// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The wing with its elevons (VTOL_SPEC §3): cross-flow lift, drag and pitching moment with the stall
/// blend, lateral stability and rate derivatives, elevon terms, about the aerodynamic reference point
/// r_ac; the kernels are in model/wing.hpp. It reads the CoM's air velocity, the body rates, the
/// elevon deflections (ComponentInput::surfaces; zero for a vehicle without elevons) and the ISA
/// density. Not modelled: slipstream over the wing, ground effect, dynamic stall (docs/airplane.md).
#include <stdexcept>

#include "tiltrotor/model/component.hpp"
#include "tiltrotor/model/wing.hpp"

namespace tiltrotor {

template <typename T> class Wing final : public ForceMomentComponent<T> {
 public:
  Wing(const VehicleParams& v, const EnvironmentParams&) : ForceMomentComponent<T>("wing") {
    if (!v.wing) throw ParameterError("components.wing", "the wing component needs the vehicle's wing parameters");
    p_ = *v.wing;
  }

 private:
  bool DoNeedsAirData() const override { return true; }
  void DoCalcAndAdd(const ComponentInput<T>& in, Wrench<T>* w) const override {
    *w += CalcWingWrench<T>(p_, in.v_WB_B, in.w_NB_B, in.surfaces[kElevonLeft], in.surfaces[kElevonRight],
                            in.air.density);
  }
  WingParams p_;
};

}  // namespace tiltrotor
