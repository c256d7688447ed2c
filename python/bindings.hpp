// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the binding files of the tiltrotor Python module share (tiltrotor_module.cpp: the module and
// its exceptions; model_binding.cpp: vehicles and the model; sim_binding.cpp: scenarios, simulation
// and Env; analysis_binding.cpp: trim, corridor, linearization and analysis; control_binding.cpp:
// controllers, references and LQR; vec_env_binding.cpp: the vectorised environment; action_map.cpp:
// the environments' actions and spaces; gym_registration.cpp: the Gymnasium registration).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "tiltrotor/control/allocation.hpp"
#include "tiltrotor/control/reference.hpp"
#include "tiltrotor/math/types.hpp"
#include "tiltrotor/model/actuator_layout.hpp"
#include "tiltrotor/model/model.hpp"

namespace tiltrotor::python {

/// os.fspath(o) as a string: a str or any path-like object.
inline std::string PathString(const pybind11::handle& o) {
  return pybind11::str(pybind11::module_::import("os").attr("fspath")(o));
}
/// Whether o is a file path: a str or an os.PathLike.
inline bool IsPath(const pybind11::handle& o) {
  return pybind11::isinstance<pybind11::str>(o) ||
         pybind11::isinstance(o, pybind11::module_::import("os").attr("PathLike"));
}

/// A Python dict as YAML text for the checked loaders (model_binding.cpp): dicts, lists/tuples/numpy
/// arrays, numbers, bools, strings, None, paths; numbers written with repr() (shortest round trip).
std::string DictToYaml(const pybind11::dict& d);

/// A JSON value as Python objects (dict, list, str, float, ...).
inline pybind11::object JsonToPython(const nlohmann::json& j) {
  return pybind11::module_::import("json").attr("loads")(j.dump());
}

/// A 12-state from numpy (ValueError naming `what` and the states otherwise).
inline Vector12<double> Vec12(const Eigen::VectorXd& v, const char* what) {
  if (v.size() != 12)
    throw pybind11::value_error(
        fmt::format("{} must have 12 elements [x y z u v w phi theta psi p q r], got {}", what, v.size()));
  return v;
}

/// One value per actuator channel of the vehicle (ValueError naming the channels otherwise).
inline InputVector<double> Inputs(const VehicleParams& vehicle, const Eigen::VectorXd& v, const char* what) {
  const ActuatorLayout layout(vehicle);
  if (v.size() != layout.size())
    throw pybind11::value_error(fmt::format("{} must have {} elements [{}] (this vehicle's actuator channels), got {}",
                                            what, layout.size(), fmt::join(layout.names(), " "), v.size()));
  return v;
}

/// A 3-vector (NED) or zero when absent (ValueError naming `what` otherwise).
inline Eigen::Vector3d Vec3(const std::optional<Eigen::VectorXd>& v, const char* what) {
  if (!v) return Eigen::Vector3d::Zero();
  if (v->size() != 3)
    throw pybind11::value_error(fmt::format("{} must have 3 elements (NED), got {}", what, v->size()));
  return *v;
}

/// The model of a vehicle in the standard environment (g = 9.80665, ISA).
inline Model<double> MakeModel(const VehicleParams& v) { return Model<double>(v, EnvironmentParams{}); }

/// Gymnasium-style space descriptions (gymnasium.spaces.Box when gymnasium is installed, else a dict
/// with low, high, shape, dtype and names).
inline pybind11::object Box(const Eigen::VectorXd& low, const Eigen::VectorXd& high,
                            const std::vector<std::string>& names) {
  using namespace pybind11::literals;
  try {
    const pybind11::module_ spaces = pybind11::module_::import("gymnasium.spaces");
    const pybind11::module_ np = pybind11::module_::import("numpy");
    return spaces.attr("Box")("low"_a = low, "high"_a = high, "dtype"_a = np.attr("float64"));
  } catch (const pybind11::error_already_set&) {
    pybind11::dict d;
    d["low"] = low;
    d["high"] = high;
    d["shape"] = pybind11::make_tuple(low.size());
    d["dtype"] = "float64";
    d["names"] = names;
    return d;
  }
}

/// The actuator ranges of `layout` as a Box, and the unbounded 12-state (action_map.cpp).
pybind11::object ActionBox(const ActuatorLayout& layout);
pybind11::object ObservationBox();

/// What an Env's or a VecEnv's action is (action_map.cpp): "actuators", one command per actuator
/// channel (rad/s, rad), or "wrench", a body wrench [Fx, Fz, Mx, My, Mz] (N, N m; FRD, about the
/// CoM) that the control allocation of the nominal vehicle (control/allocation.hpp, as a flight
/// controller's mixer) turns into rotor speeds and tilts (surfaces 0), reducing it in its priority
/// order when the actuators cannot give it.
class ActionMap {
 public:
  ActionMap(const VehicleParams& nominal, const EnvironmentParams& environment, const std::string& kind);
  bool wrench() const { return allocator_.has_value(); }
  Eigen::Index size() const { return wrench() ? 5 : layout_.size(); }
  std::vector<std::string> names() const;
  /// The action space: the actuator ranges, or an unbounded wrench (the allocation saturates).
  pybind11::object Space() const;
  /// The actuator command of an action (size() values: ValueError naming them otherwise, with `what`);
  /// a wrench's allocation also into `*allocation` if given.
  InputVector<double> Command(const Eigen::VectorXd& action, const char* what, Allocation* allocation = nullptr) const;
  const ActuatorLayout& layout() const { return layout_; }

 private:
  ActuatorLayout layout_;
  std::optional<Allocator> allocator_;
};

/// A reference sample as Python sees it: {position, velocity, acceleration, jerk, yaw, yaw_rate, phase}.
pybind11::dict ReferenceDict(const ReferenceSample& r);

/// Vehicle, load_vehicle, rhs, wrenches (model_binding.cpp).
void BindModel(pybind11::module_& m);
/// Scenario, load_scenario, Result, simulate, Env (sim_binding.cpp).
void BindSimulation(pybind11::module_& m);
/// Trim, ForwardTrim, trim, corridor, HoverTrim, hover_trim, LinearModel, linearize, analyze, zoh
/// (analysis_binding.cpp).
void BindAnalysis(pybind11::module_& m);
/// Controller, lqr, dlqr (control_binding.cpp).
void BindControl(pybind11::module_& m);
/// VecEnv (vec_env_binding.cpp).
void BindVecEnv(pybind11::module_& m);
/// "tiltrotor/Scenario-v0" and tiltrotor.ScenarioEnv when gymnasium is importable (gym_registration.cpp).
void RegisterWithGymnasium(pybind11::module_& m);

}  // namespace tiltrotor::python
