// SPDX-License-Identifier: GPL-3.0-or-later
// The component registry: name → factory, in evaluation order.
#include <fmt/format.h>

#include "tiltrotor/model/components/aero_drag.hpp"
#include "tiltrotor/model/components/gravity.hpp"
#include "tiltrotor/model/components/rotor_gyroscopic.hpp"
#include "tiltrotor/model/components/rotor_h_force.hpp"
#include "tiltrotor/model/components/rotor_reaction.hpp"
#include "tiltrotor/model/components/rotor_thrust.hpp"

namespace tiltrotor {

const std::vector<std::string_view>& ComponentNames() {
  static const std::vector<std::string_view> names{"gravity",          "rotor_thrust",
                                                   "rotor_reaction",   "rotor_gyroscopic",
                                                   "aero_drag",        "rotor_h_force"};
  return names;
}

bool& ComponentSwitch(ComponentSwitches& s, std::string_view name) {
  if (name == "gravity") return s.gravity;
  if (name == "rotor_thrust") return s.rotor_thrust;
  if (name == "rotor_reaction") return s.rotor_reaction;
  if (name == "rotor_gyroscopic") return s.rotor_gyroscopic;
  if (name == "aero_drag") return s.aero_drag;
  if (name == "rotor_h_force") return s.rotor_h_force;
  throw ParameterError(std::string(name), fmt::format("unknown component; valid components are {}",
                                                      fmt::join(ComponentNames(), ", ")));
}

template <typename T>
std::vector<std::unique_ptr<ForceMomentComponent<T>>> MakeComponents(const VehicleParams& v,
                                                                      const EnvironmentParams& env) {
  std::vector<std::unique_ptr<ForceMomentComponent<T>>> out;
  ComponentSwitches s = v.components;
  for (std::string_view name : ComponentNames()) {
    if (!ComponentSwitch(s, name)) continue;
    if (name == "gravity") out.push_back(std::make_unique<Gravity<T>>(v.mass, env.gravity));
    if (name == "rotor_thrust") out.push_back(std::make_unique<RotorThrust<T>>(v.rotors));
    if (name == "rotor_reaction") out.push_back(std::make_unique<RotorReaction<T>>(v.rotors));
    if (name == "rotor_gyroscopic") out.push_back(std::make_unique<RotorGyroscopic<T>>(v.rotors));
    if (name == "aero_drag") out.push_back(std::make_unique<AeroDrag<T>>(v.aero));
    if (name == "rotor_h_force") out.push_back(std::make_unique<RotorHForce<T>>(v.rotors));
  }
  return out;
}

template std::vector<std::unique_ptr<ForceMomentComponent<double>>> MakeComponents<double>(
    const VehicleParams&, const EnvironmentParams&);
template std::vector<std::unique_ptr<ForceMomentComponent<AutoDiff16>>> MakeComponents<AutoDiff16>(
    const VehicleParams&, const EnvironmentParams&);
template std::vector<std::unique_ptr<ForceMomentComponent<AutoDiff22>>> MakeComponents<AutoDiff22>(
    const VehicleParams&, const EnvironmentParams&);

}  // namespace tiltrotor
