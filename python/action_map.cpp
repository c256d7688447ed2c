// SPDX-License-Identifier: GPL-3.0-or-later
// The actions of tiltrotor.Env and tiltrotor.VecEnv (bindings.hpp ActionMap): actuator commands, or a
// body wrench through the control allocation; and their action and observation spaces.
#include <fmt/ranges.h>

#include <limits>

#include "bindings.hpp"
#include "tiltrotor/model/model.hpp"

namespace py = pybind11;

namespace tiltrotor::python {

namespace {
const std::vector<std::string> kWrenchNames{"Fx_N", "Fz_N", "Mx_N_m", "My_N_m", "Mz_N_m"};
}  // namespace

ActionMap::ActionMap(const VehicleParams& nominal, const EnvironmentParams& environment, const std::string& kind)
    : layout_(nominal) {
  if (kind == "wrench") allocator_.emplace(nominal, environment);
  else if (kind != "actuators")
    throw py::value_error(fmt::format("action must be 'actuators' (one command per actuator channel) or 'wrench' "
                                      "([Fx, Fz, Mx, My, Mz] through the allocation), got '{}'",
                                      kind));
}

std::vector<std::string> ActionMap::names() const { return wrench() ? kWrenchNames : layout_.names(); }

py::object ActionMap::Space() const {
  if (!wrench()) return ActionBox(layout_);
  const double inf = std::numeric_limits<double>::infinity();
  return Box(Eigen::VectorXd::Constant(5, -inf), Eigen::VectorXd::Constant(5, inf), kWrenchNames);
}

InputVector<double> ActionMap::Command(const Eigen::VectorXd& action, const char* what, Allocation* allocation) const {
  if (action.size() != size())
    throw py::value_error(fmt::format("{}: the action must have {} values [{}] ({}), got {}", what, size(),
                                      fmt::join(names(), ", "), wrench() ? "N, N m" : "rad/s, rad", action.size()));
  if (!wrench()) return action;
  const VirtualVector w = action;
  Allocation a = allocator_->Allocate(w);
  InputVector<double> u = a.u;
  if (allocation) *allocation = std::move(a);
  return u;
}

py::object ActionBox(const ActuatorLayout& layout) {
  Eigen::VectorXd lo(layout.size()), hi(layout.size());
  for (int i = 0; i < layout.size(); ++i) lo[i] = layout[i].min, hi[i] = layout[i].max;
  return Box(lo, hi, layout.names());
}

py::object ObservationBox() {
  const double inf = std::numeric_limits<double>::infinity();
  return Box(Eigen::VectorXd::Constant(12, -inf), Eigen::VectorXd::Constant(12, inf),
             std::vector<std::string>(StateNames().begin(), StateNames().end()));
}

}  // namespace tiltrotor::python
