// SPDX-License-Identifier: GPL-3.0-or-later
// The `tiltrotor` Python module: its docstring, version, provenance, config directory and exceptions,
// then the bindings of each layer (bindings.hpp), in the order their signatures need: a type is bound
// before the functions that take or return it. Arrays are numpy, angles radians, SI throughout; C++
// errors become Python exceptions with the same messages. docs/python.md.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <exception>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/provenance.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/params.hpp"

namespace py = pybind11;

PYBIND11_MODULE(tiltrotor, m) {
  using namespace tiltrotor;
  using namespace tiltrotor::python;
  m.doc() = R"doc(tiltrotor: model, simulate, analyse and control the tilt-rotor tricopter.

Inputs u = [omega_l, omega_r, omega_b, delta_l, delta_r] (rad/s, rad); 12-state
x = [x, y, z, u, v, w, phi, theta, psi, p, q, r] (NED position, FRD body velocity, Z-Y-X Euler
angles, body rates). SI units, radians, numpy arrays. See docs/python.md.

Functions: load_vehicle, load_scenario, rhs, wrenches, simulate, trim, hover_trim, linearize,
analyze, zoh, lqr, dlqr; Env (a scenario stepped one command period at a time); Controller (a
shipped controller called step by step). Errors: ConfigError (bad YAML or dict, with file:line:column), ParameterError (bad
parameter), both ValueError; TrimError (no trim exists), a RuntimeError.)doc";
  m.attr("__version__") = Version();
  // Provenance (summary.json): the Python process's command line, as `python3 script.py ARGS`.
  {
    const py::module_ sys = py::module_::import("sys");
    std::vector<std::string> command{py::str(sys.attr("executable"))};
    if (py::hasattr(sys, "argv"))
      for (const py::handle a : sys.attr("argv")) command.push_back(py::str(a));
    SetCommandLine(std::move(command));
  }
  m.def(
      "config_dir",
      []() -> py::object {
        const py::module_ os = py::module_::import("os");
        const py::object path = py::module_::import("pathlib").attr("Path");
        std::vector<py::object> candidates;
        const py::object env = os.attr("environ").attr("get")("TILTROTOR_CONFIG_DIR");
        if (!env.is_none()) candidates.push_back(path(env));
        candidates.push_back(path(py::module_::import("sys").attr("prefix")).attr("joinpath")("share/tiltrotor/configs"));
        const py::object here = path(py::module_::import("tiltrotor").attr("__file__")).attr("resolve")();
        const py::object parents = here.attr("parents");
        if (py::len(parents) > 3)  // cmake --install: PREFIX/lib/python3/dist-packages/tiltrotor*.so
          candidates.push_back(parents[py::int_(3)].attr("joinpath")("share/tiltrotor/configs"));
        candidates.push_back(path(TILTROTOR_SOURCE_CONFIGS));  // the source tree this module was built from
        for (const py::object& c : candidates)
          if (c.attr("is_dir")().cast<bool>()) return c;
        return py::none();
      },
      "The shipped configs/ (vehicles, scenarios, controllers, campaigns) as a pathlib.Path: $TILTROTOR_CONFIG_DIR, "
      "else sys.prefix/share/tiltrotor/configs (pip install), else PREFIX/share/tiltrotor/configs beside the module "
      "(cmake --install), else the source tree's; None if none exists.");
  m.attr("STATE_NAMES") = std::vector<std::string>(StateNames().begin(), StateNames().end());
  std::vector<std::string> sets;
  for (auto s : OutputSetNames()) sets.emplace_back(s);
  m.attr("OUTPUT_SETS") = sets;

  // ---- exceptions: same messages as the CLI ----
  static py::exception<ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  config_error.doc() = "A bad vehicle/scenario file or dict; str() is 'FILE:LINE:COL: key 'K': MESSAGE'. "
                       "Attributes: file, line, column, key.";
  static py::exception<ParameterError> parameter_error(m, "ParameterError", PyExc_ValueError);
  static py::exception<TrimError> trim_error(m, "TrimError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      py::object exc = py::handle(config_error.ptr())(e.what());
      exc.attr("file") = e.file();
      exc.attr("line") = e.line();
      exc.attr("column") = e.column();
      exc.attr("key") = e.key();
      PyErr_SetObject(config_error.ptr(), exc.ptr());
    } catch (const ParameterError& e) {
      parameter_error(e.what());
    } catch (const TrimError& e) {
      trim_error(e.what());
    }
  });

  BindModel(m);
  BindSimulation(m);
  BindAnalysis(m);
  BindControl(m);
  BindVecEnv(m);
  RegisterWithGymnasium(m);  // last: its ScenarioEnv uses Env, Scenario and load_scenario
}
