// SPDX-License-Identifier: GPL-3.0-or-later
// The model in Python (docs/python.md): vehicles from YAML files or dicts (Vehicle, load_vehicle),
// the model's right-hand side (rhs) and each component's wrench (wrenches). States are the 12-state
// x = [x y z u v w phi theta psi p q r] (NED position [m], FRD body velocity [m/s], Z-Y-X Euler
// angles [rad], body rates [rad/s]); inputs one value per actuator channel (rad/s, rad); forces and
// moments body FRD, about the CoM; the wind NED [m/s].
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/provenance.hpp"
#include "tiltrotor/model/model.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tiltrotor::python {
namespace {

// ---- dicts → the checked YAML loader ----------------------------------------------------------------

/// A Python value as a YAML node: dicts, lists/tuples/numpy arrays, numbers, bools, strings, None,
/// paths. Numbers are written with repr() (shortest round trip), so nothing is lost.
YAML::Node ToYaml(const py::handle& o, const std::string& where) {
  if (o.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(o)) return YAML::Node(o.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(o) || py::isinstance<py::float_>(o))
    return YAML::Node(py::repr(o).cast<std::string>());
  if (py::isinstance<py::str>(o)) return YAML::Node(o.cast<std::string>());
  const py::module_ np = py::module_::import("numpy");
  if (py::isinstance(o, np.attr("generic"))) return ToYaml(o.attr("item")(), where);
  if (py::isinstance(o, np.attr("ndarray"))) return ToYaml(o.attr("tolist")(), where);
  if (py::isinstance(o, py::module_::import("os").attr("PathLike")))
    return YAML::Node(py::str(py::module_::import("os").attr("fspath")(o)).cast<std::string>());
  if (py::isinstance<py::dict>(o)) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [k, v] : o.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error(fmt::format("{}: dict keys must be strings, got {}", where, py::repr(k).cast<std::string>()));
      const std::string key = k.cast<std::string>();
      n[key] = ToYaml(v, where.empty() ? key : where + "." + key);
    }
    return n;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& v : o) n.push_back(ToYaml(v, where));
    return n;
  }
  throw py::type_error(fmt::format("{}: cannot use a {} in a vehicle/scenario dict (dicts, lists, numbers, "
                                   "bools, strings and None only)",
                                   where.empty() ? "value" : "key '" + where + "'",
                                   py::str(o.get_type().attr("__name__")).cast<std::string>()));
}

VehicleParams LoadVehicleObject(const py::object& source) {
  if (py::isinstance<py::dict>(source)) return LoadVehicleFromText(DictToYaml(source.cast<py::dict>()), "<dict>");
  if (IsPath(source)) return LoadVehicle(PathString(source));
  throw py::type_error("load_vehicle: expected a YAML file path or a dict with the keys of a vehicle file");
}

}  // namespace

std::string DictToYaml(const py::dict& d) {
  YAML::Emitter out;
  out << ToYaml(d, "");
  return out.c_str();
}

void BindModel(py::module_& m) {
  // ---- Vehicle ----
  py::class_<VehicleParams>(m, "Vehicle", "Vehicle parameters (SI), from load_vehicle(). Copyable with copy.copy(); picklable (every field).")
      .def(py::pickle([](const VehicleParams& v) { return VehicleJson(v).dump(); },
                      [](const std::string& json) { return VehicleFromJson(nlohmann::json::parse(json)); }))
      .def_readwrite("name", &VehicleParams::name)
      .def_readonly("mass", &VehicleParams::mass, "m [kg]")
      .def_property_readonly("inertia", [](const VehicleParams& v) { return Eigen::Matrix3d(v.inertia); }, "J about the CoM, body FRD [kg m^2]")
      .def_property_readonly(
          "components",
          [](const VehicleParams& v) {
            py::dict d;
            for (auto name : ComponentNames()) d[py::str(std::string(name))] = v.components.On(name);
            return d;
          },
          "Which force/moment components are on: {name: bool}")
      .def(
          "set_component",
          [](VehicleParams& v, const std::string& name, bool on) { v.components.Set(name, on); },
          "name"_a, "on"_a, "Switch a component on or off (ParameterError for an unknown name)")
      .def_property_readonly(
          "input_names", [](const VehicleParams& v) { return ActuatorLayout(v).names(); },
          "The actuator channels, the order of every input vector u: omega_l, omega_r, omega_b, delta_l, delta_r "
          "and, with elevons, eta_l, eta_r")
      .def("__copy__", [](const VehicleParams& v) { return v; })
      .def("__deepcopy__", [](const VehicleParams& v, py::dict) { return v; }, "memo"_a)
      .def("__repr__", [](const VehicleParams& v) { return fmt::format("<tiltrotor.Vehicle '{}', {} kg>", v.name, v.mass); });

  m.def("load_vehicle", &LoadVehicleObject, "source"_a,
        R"doc(Load a vehicle from a YAML file path, or build it from a dict with the same keys as a vehicle file
(schema: docs/simulate.md, example configs/vehicles/tt1.yaml). The dict goes through the same
checked loader, so errors are the same ConfigError messages, with '<dict>' for the file name.)doc");

  // ---- model ----
  m.def(
      "rhs",
      [](const VehicleParams& v, const Eigen::VectorXd& x, const Eigen::VectorXd& u, std::optional<Eigen::VectorXd> u_dot,
         std::optional<Eigen::VectorXd> wind) {
        const Model<double> model = MakeModel(v);
        const InputVector<double> ud = u_dot ? Inputs(v, *u_dot, "u_dot") : model.layout().Zero();
        return Vector12<double>(model.EulerDerivative(Vec12(x, "x"), Inputs(v, u, "u"), ud, Vec3(wind, "wind")));
      },
      "vehicle"_a, "x"_a, "u"_a, "u_dot"_a = py::none(), "wind"_a = py::none(),
      R"doc(The 12-state derivative xdot = f(x, u, u_dot) (MODEL_SPEC §3.7), as `tiltrotor rhs`.

x: [x y z u v w phi theta psi p q r] (SI, rad); u: actual actuator positions, one per channel of
vehicle.input_names ([omega_l omega_r omega_b delta_l delta_r], with elevons also [eta_l eta_r];
rad/s, rad); u_dot: their rates (default 0; feeds the gyroscopic terms); wind: constant wind NED
[m/s]. Standard environment (g = 9.80665, ISA).)doc");
  m.def(
      "wrenches",
      [](const VehicleParams& v, const Eigen::VectorXd& x, const Eigen::VectorXd& u, std::optional<Eigen::VectorXd> u_dot,
         std::optional<Eigen::VectorXd> wind) {
        py::dict d;
        const Model<double> model = MakeModel(v);
        const InputVector<double> ud = u_dot ? Inputs(v, *u_dot, "u_dot") : model.layout().Zero();
        const std::vector<Wrench<double>> ws = model.ComponentWrenches(Vec12(x, "x"), Inputs(v, u, "u"), ud, Vec3(wind, "wind"));
        for (std::size_t i = 0; i < ws.size(); ++i)
          d[py::str(model.components()[i]->name())] = py::make_tuple(Eigen::Vector3d(ws[i].F_B), Eigen::Vector3d(ws[i].M_B));
        return d;
      },
      "vehicle"_a, "x"_a, "u"_a, "u_dot"_a = py::none(), "wind"_a = py::none(),
      "Each enabled component's wrench at (x, u): {name: (force_B [N], moment_B [N m])}, body FRD.");
}

}  // namespace tiltrotor::python
