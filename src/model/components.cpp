// SPDX-License-Identifier: GPL-3.0-or-later
// The component registry: one line per component (name, description, default, feed-forward,
// factories), in evaluation order.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tiltrotor/model/components/aero_drag.hpp"
#include "tiltrotor/model/components/gravity.hpp"
#include "tiltrotor/model/components/ground_contact.hpp"
#include "tiltrotor/model/components/rotor_gyroscopic.hpp"
#include "tiltrotor/model/components/rotor_h_force.hpp"
#include "tiltrotor/model/components/rotor_reaction.hpp"
#include "tiltrotor/model/components/rotor_thrust.hpp"
#include "tiltrotor/model/components/wing.hpp"

namespace tiltrotor {
namespace {

template <typename T, template <typename> class C>
std::unique_ptr<ForceMomentComponent<T>> Make(const VehicleParams& v, const EnvironmentParams& env) {
  return std::make_unique<C<T>>(v, env);
}
/// One table row: the component class C with its factories for double and AutoDiff16.
template <template <typename> class C>
ComponentType Row(std::string_view name, std::string_view description, bool default_on, bool feed_forward) {
  return {name, description, default_on, feed_forward, &Make<double, C>, &Make<AutoDiff16, C>};
}

}  // namespace

const std::vector<ComponentType>& ComponentTypes() {
  static const std::vector<ComponentType> table{
      //            name                description                                        on     feed-forward
      Row<Gravity>("gravity", "weight m g along z_N (MODEL_SPEC §3.2)", true, false),
      Row<RotorThrust>("rotor_thrust", "rotor thrust T_i n_i at the hubs (R1), (R2)", true, false),
      Row<RotorReaction>("rotor_reaction", "rotor drag torque -sigma_i Q_i n_i (R3)", true, false),
      Row<RotorGyroscopic>("rotor_gyroscopic", "rotor precession, spin-up and tilt-rate moments (R4)", true, true),
      Row<AeroDrag>("aero_drag", "body form drag and skin friction (MODEL_SPEC §3.5)", false, true),
      Row<RotorHForce>("rotor_h_force", "rotor in-plane drag -k_d omega v_perp (H-force)", false, true),
      Row<Wing>("wing", "wing and elevons: lift, drag, moments with the stall blend (VTOL_SPEC §3)", false, true),
      Row<GroundContact>("ground_contact", "landing gear on the ground: spring-damper and friction per contact point", false, false),
  };
  return table;
}

const std::vector<std::string_view>& ComponentNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const ComponentType& c : ComponentTypes()) n.push_back(c.name);
    return n;
  }();
  return names;
}

namespace {
std::size_t ComponentIndex(std::string_view name) {
  const auto& names = ComponentNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  throw ParameterError(std::string(name), fmt::format("unknown component; valid components are {}",
                                                      fmt::join(names, ", ")));
}
}  // namespace

const ComponentType& FindComponentType(std::string_view name) { return ComponentTypes()[ComponentIndex(name)]; }

ComponentSwitches::ComponentSwitches() {
  const auto& table = ComponentTypes();
  if (table.size() > on_.size()) throw std::logic_error("ComponentSwitches: the registry outgrew its switch array");
  for (std::size_t i = 0; i < table.size(); ++i) on_[i] = table[i].default_on;
}
bool ComponentSwitches::On(std::string_view name) const { return on_[ComponentIndex(name)]; }
void ComponentSwitches::Set(std::string_view name, bool on) { on_[ComponentIndex(name)] = on; }

template <typename T>
std::vector<std::unique_ptr<ForceMomentComponent<T>>> MakeComponents(const VehicleParams& v,
                                                                      const EnvironmentParams& env) {
  std::vector<std::unique_ptr<ForceMomentComponent<T>>> out;
  for (const ComponentType& c : ComponentTypes()) {
    if (!v.components.On(c.name)) continue;
    if constexpr (std::is_same_v<T, double>) out.push_back(c.make_double(v, env));
    else out.push_back(c.make_autodiff(v, env));
  }
  return out;
}

template std::vector<std::unique_ptr<ForceMomentComponent<double>>> MakeComponents<double>(
    const VehicleParams&, const EnvironmentParams&);
template std::vector<std::unique_ptr<ForceMomentComponent<AutoDiff16>>> MakeComponents<AutoDiff16>(
    const VehicleParams&, const EnvironmentParams&);

}  // namespace tiltrotor
