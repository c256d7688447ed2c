// SPDX-License-Identifier: GPL-3.0-or-later
// The `tiltrotor` Python module: vehicles and scenarios (YAML files or dicts), the model's
// right-hand side, simulation with named result columns, trim, exact linearization and the
// structural analysis. Arrays are numpy, angles radians, SI throughout; C++ errors become Python
// exceptions with the same messages. docs/python.md.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tiltrotor/analysis/controllability.hpp"
#include "tiltrotor/analysis/corridor.hpp"
#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/analysis_json.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/corridor_output.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/provenance.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/sim/simulator.hpp"
#include "bindings.hpp"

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

std::string DictToYaml(const py::dict& d) {
  YAML::Emitter out;
  out << ToYaml(d, "");
  return out.c_str();
}

bool IsPath(const py::handle& o) {
  return py::isinstance<py::str>(o) || py::isinstance(o, py::module_::import("os").attr("PathLike"));
}
VehicleParams LoadVehicleObject(const py::object& source) {
  if (py::isinstance<py::dict>(source)) return LoadVehicleFromText(DictToYaml(source.cast<py::dict>()), "<dict>");
  if (IsPath(source)) return LoadVehicle(PathString(source));
  throw py::type_error("load_vehicle: expected a YAML file path or a dict with the keys of a vehicle file");
}

Scenario LoadScenarioObject(const py::object& source, const py::object& base_dir) {
  if (py::isinstance<py::dict>(source))
    return LoadScenarioFromText(DictToYaml(source.cast<py::dict>()), "<dict>", base_dir.is_none() ? "." : PathString(base_dir));
  if (IsPath(source)) return LoadScenario(PathString(source));
  throw py::type_error("load_scenario: expected a YAML file path or a dict with the keys of a scenario file");
}

// ---- commands from Python -------------------------------------------------------------------------------

/// A CommandSource that calls a Python callable commands(t, x) -> one number per actuator channel.
class PyCommandSource final : public CommandSource {
 public:
  PyCommandSource(py::function f, const ActuatorLayout& layout) : f_(std::move(f)), layout_(layout) {}
  InputVector<double> Command(double t, const Vector12<double>& x) override {
    const py::object r = f_(t, py::array_t<double>(12, x.data()));
    const py::array_t<double, py::array::c_style | py::array::forcecast> a(r);
    if (a.size() != layout_.size())
      throw py::value_error(fmt::format("commands(t, x) must return {} numbers [{}] (rad/s, rad), got {} at t = {}",
                                        layout_.size(), fmt::join(layout_.names(), ", "),
                                        py::repr(r).cast<std::string>(), t));
    return Eigen::Map<const Eigen::VectorXd>(a.data(), layout_.size());
  }

 private:
  py::function f_;
  const ActuatorLayout& layout_;
};

// ---- results ----------------------------------------------------------------------------------------

/// The inverse of ToString(SimStatus) (an unpickled Result).
SimStatus SimStatusFromName(const std::string& name) {
  for (const SimStatus s : {SimStatus::kCompleted, SimStatus::kNanDetected, SimStatus::kGroundImpact,
                            SimStatus::kStepSizeUnderflow, SimStatus::kStateLimitExceeded, SimStatus::kInterrupted})
    if (name == ToString(s)) return s;
  throw py::value_error(fmt::format("Result: unknown status '{}'", name));
}

/// A simulation result: the trajectory as a samples × columns table with named columns.
struct Result {
  ScenarioResult run;
  TrajectoryTable table;
  nlohmann::json description;  ///< ScenarioDescriptionJson of the scenario flown (summary.json, as the CLI's)

  Result(ScenarioResult r, const Scenario& sc)
      : run(std::move(r)), table(MakeTrajectoryTable(run)), description(ScenarioDescriptionJson(sc)) {}
  Result(SimulationResult r, const Scenario& sc) : Result(ScenarioResult{std::move(r), std::nullopt}, sc) {}
  /// An unpickled result: the table, the summary and the scalars, without the per-sample log.
  Result(ScenarioResult r, TrajectoryTable t, nlohmann::json summary)
      : run(std::move(r)), table(std::move(t)), stored_summary(std::move(summary)) {}
  std::optional<nlohmann::json> stored_summary;  ///< set for an unpickled result
  /// summary.json's content: the run's summary and the scenario description, as `tiltrotor simulate` writes it.
  nlohmann::json Summary() const {
    if (stored_summary) return *stored_summary;
    nlohmann::json j = ScenarioSummary(run);
    j.update(description);
    return j;
  }
  const SimulationResult& sim() const { return run.simulation; }
  Eigen::Index num_inputs() const { return static_cast<Eigen::Index>(run.simulation.input_names.size()); }
  Eigen::MatrixXd Block(Eigen::Index first, Eigen::Index n) const { return table.data.middleCols(first, n); }
  Eigen::VectorXd Column(const std::string& name) const {
    const auto& columns = table.columns;
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end())
      throw py::key_error(fmt::format("no column '{}'; the columns are {}", name, fmt::join(columns, ", ")));
    return table.data.col(it - columns.begin());
  }
};

py::object JsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

Model<double> MakeModel(const VehicleParams& v) { return Model<double>(v, EnvironmentParams{}); }

/// How often a simulate() without Python callbacks looks for Ctrl-C [s of wall time].
constexpr double kSignalCheckInterval_s = 0.05;

Result RunSimulation(Scenario sc, const py::object& commands) {
  sc.options.Validate();
  if (commands.is_none()) {
    // Ctrl-C: every 50 ms of wall time the run looks for a pending signal (in the main thread) and
    // ends with the KeyboardInterrupt it raised.
    sc.options.progress_interval_s = kSignalCheckInterval_s;
    sc.options.progress = [](double) {
      const py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    };
    py::gil_scoped_release release;  // no Python inside but the check: other Python threads may run meanwhile
    return Result(RunScenario(sc), sc);  // open loop, or the scenario's closed loop (control: section)
  }
  if (!py::hasattr(commands, "__call__"))
    throw py::type_error("simulate: commands must be a callable commands(t, x) -> one number per actuator channel");
  const Model<double> model(sc.vehicle, sc.environment);
  const WindField wind(sc.wind, sc.options.duration);
  PyCommandSource source(commands.cast<py::function>(), model.layout());
  return Result(Simulate(model, sc.initial, source, wind, sc.options), sc);
}

/// One value per actuator channel of the vehicle (ValueError naming the channels otherwise).
InputVector<double> Inputs(const VehicleParams& vehicle, const Eigen::VectorXd& v, const char* what) {
  const ActuatorLayout layout(vehicle);
  if (v.size() != layout.size())
    throw py::value_error(fmt::format("{} must have {} elements [{}] (this vehicle's actuator channels), got {}", what,
                                      layout.size(), fmt::join(layout.names(), " "), v.size()));
  return v;
}
Eigen::Vector3d Vec3(const std::optional<Eigen::VectorXd>& v, const char* what) {
  if (!v) return Eigen::Vector3d::Zero();
  if (v->size() != 3) throw py::value_error(fmt::format("{} must have 3 elements (NED), got {}", what, v->size()));
  return *v;
}

/// The linearization point: (x, u) if given, else the level hover trim at heading `yaw`.
std::pair<Vector12<double>, InputVector<double>> Point(const VehicleParams& v, const std::optional<Eigen::VectorXd>& x,
                                                       const std::optional<Eigen::VectorXd>& u, double yaw, const char* fn) {
  if (x.has_value() != u.has_value()) throw py::value_error(fmt::format("{}: x and u go together (or neither: hover trim)", fn));
  if (x) return {Vec12(*x, "x"), Inputs(v, *u, "u")};
  const HoverTrim t = SolveHoverTrim(MakeModel(v), yaw);
  return {t.x, t.u};
}

// ---- a step-wise environment ------------------------------------------------------------------------

/// A scenario stepped one command period at a time (Gymnasium's reset/step conventions), on the
/// library's Simulation stepper: the same steps as Simulate(), so an episode driven by the
/// scenario's own commands is `simulate(scenario)` to the last bit.
class Env {
 public:
  /// `action`: "actuators" or "wrench" (ActionMap), allocated for the nominal vehicle (the scenario's
  /// before its faults).
  Env(Scenario sc, const std::string& action)
      : sc_(std::move(sc)),
        actions_(sc_.control && sc_.control->model ? *sc_.control->model : sc_.vehicle, sc_.environment, action) {
    sc_.options.Validate();
    Reset(std::nullopt);
  }

  /// A new episode from the scenario's initial state; `seed` replaces the turbulence seed.
  py::tuple Reset(std::optional<std::uint64_t> seed) {
    if (seed && sc_.wind.turbulence) sc_.wind.turbulence->seed = *seed;
    sim_.reset();
    model_ = std::make_unique<Model<double>>(sc_.vehicle, sc_.environment);
    wind_ = std::make_unique<WindField>(sc_.wind, sc_.options.duration);
    sim_ = std::make_unique<Simulation>(*model_, *wind_, sc_.options, sc_.initial);
    steps_ = 0;
    done_ = false;
    return py::make_tuple(Observation(), Info());
  }

  /// Hold the command of `action` (ActionMap; saturated by the actuators) for one period
  /// 1/input_rate: (obs, reward, terminated, truncated, info).
  py::tuple Step(const Eigen::VectorXd& action) {
    if (done_) throw py::value_error("Env.step: the episode has ended (terminated or truncated): call reset()");
    Allocation allocation;
    const InputVector<double> u = actions_.Command(action, "Env.step", &allocation);
    const double t_end = std::min(static_cast<double>(steps_ + 1) / sc_.options.input_rate, sc_.options.duration);
    bool alive = false;
    {
      py::gil_scoped_release release;
      alive = sim_->Hold(u, t_end);
    }
    ++steps_;
    const bool terminated = !alive;
    const bool truncated = alive && sim_->time() >= sc_.options.duration - 1e-12;
    done_ = terminated || truncated;
    py::dict info = Info();
    info["u_command"] = Eigen::VectorXd(u);
    if (actions_.wrench()) {
      info["wrench_achieved"] = Eigen::VectorXd(allocation.wrench);
      info["saturated"] = allocation.saturated;
    }
    return py::make_tuple(Observation(), Reward(), terminated, truncated, info);
  }

  /// The episode so far as a Result (columns as trajectory.csv); ends the episode.
  Result Finish() {
    done_ = true;
    if (!sim_) throw py::value_error("Env.result: the episode's result was already taken: call reset()");
    Result r(sim_->Finish(), sc_);
    sim_.reset();
    return r;
  }

  double time() const { return sim_ ? sim_->time() : sc_.options.duration; }
  double dt() const { return 1.0 / sc_.options.input_rate; }
  const ActionMap& actions() const { return actions_; }
  const Scenario& scenario() const { return sc_; }

 private:
  Vector12<double> Observation() const { return sim_->EulerState(); }
  /// −‖p − p_ref(t)‖ [m] with the scenario's reference (a closed-loop scenario's), else 0.
  double Reward() const {
    if (!sc_.control) return 0;
    return -(sim_->EulerState().head<3>() - sc_.control->reference->At(sim_->time()).p_N).norm();
  }
  py::dict Info() const {
    py::dict d;
    d["t"] = sim_->time();
    d["u_actual"] = Eigen::VectorXd(sim_->actuators());
    d["wind_N"] = Eigen::Vector3d(sim_->wind_N());
    d["specific_force_B"] = Eigen::Vector3d(sim_->SpecificForce_B());
    d["status"] = sim_->stopped() ? std::string(ToString(sim_->status())) : std::string("running");
    d["reason"] = sim_->stopped() ? sim_->reason() : std::string();
    if (sc_.control) d["reference_p_N"] = Eigen::Vector3d(sc_.control->reference->At(sim_->time()).p_N);
    return d;
  }

  Scenario sc_;
  ActionMap actions_;
  std::unique_ptr<Model<double>> model_;
  std::unique_ptr<WindField> wind_;
  std::unique_ptr<Simulation> sim_;
  long steps_ = 0;
  bool done_ = false;
};

const char* kSimulateDoc = R"doc(Run one simulation and return a Result (named columns, numpy arrays).

Two forms:

simulate(scenario, commands=None)
    Run a Scenario (load_scenario): its open-loop inputs, or its closed loop when it has a
    `control:` section (docs/CONTROL.md; the result then has the ref_* columns and the summary the
    metrics). With `commands` a Python callable replaces the scenario's inputs or controller.

simulate(vehicle, x0, u=None, commands=None, duration=10.0, integrator='rk4', dt=1e-3, rtol=1e-8,
         atol=1e-10, output_rate=100.0, input_rate=500.0, ideal_actuators=False, wind=None,
         ground_altitude=None, initial_actuators=None, linearization_rate=None)
    A quick run of a Vehicle from the 12-state x0 = [x y z u v w phi theta psi p q r] (SI, rad)
    with either a constant input u = [omega_l omega_r omega_b delta_l delta_r] (rad/s, rad) or a
    command callable.

commands(t, x) -> 5 numbers is called once per input period 1/input_rate with the time [s] and
the 12-state x (numpy); its command is held (zero-order hold) until the next call, as by a
discrete controller. Commands are saturated to the actuator limits by the simulator; the result's
u_cmd column keeps them as given.

Integrators: 'rk4' (fixed step dt), 'heun' (fixed step dt, 2nd order, half the cost of rk4),
'dopri5' (adaptive, rtol/atol), 'successive-linearization'
(the thesis's discrete simulator, linearization_rate in Hz). The wind is constant, NED [m/s]. A run
that ends early (ground impact below ground_altitude [m], NaN, state limit) still returns its data:
check Result.status and Result.reason.)doc";

}  // namespace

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

  // ---- Scenario ----
  py::class_<Scenario>(m, "Scenario", "A loaded scenario (load_scenario); run it with simulate(scenario).")
      .def_readwrite("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readwrite("vehicle", &Scenario::vehicle)
      .def_property(
          "duration", [](const Scenario& s) { return s.options.duration; }, [](Scenario& s, double d) { s.options.duration = d; },
          "[s]")
      .def_property(
          "initial_state", [](const Scenario& s) { return Vector12<double>(s.initial.x0); },
          [](Scenario& s, const Eigen::VectorXd& x) { s.initial.x0 = Vec12(x, "initial_state"); }, "x0 (12, SI, rad)")
      .def_property(
          "integrator", [](const Scenario& s) { return std::string(ToString(s.options.integrator.type)); },
          [](Scenario& s, const std::string& t) { s.options.integrator.type = IntegratorTypeFromName(t); },
          "'rk4', 'heun', 'dopri5' or 'successive-linearization'")
      .def_property(
          "dt", [](const Scenario& s) { return s.options.integrator.dt; }, [](Scenario& s, double v) { s.options.integrator.dt = v; },
          "RK4 and Heun step / DOPRI initial step [s]")
      .def_property(
          "output_rate", [](const Scenario& s) { return s.options.output_rate; }, [](Scenario& s, double v) { s.options.output_rate = v; },
          "[Hz]")
      .def_property(
          "input_rate", [](const Scenario& s) { return s.options.input_rate; }, [](Scenario& s, double v) { s.options.input_rate = v; },
          "command update (ZOH) rate [Hz]")
      .def_property(
          "ideal_actuators", [](const Scenario& s) { return s.options.ideal_actuators; },
          [](Scenario& s, bool v) { s.options.ideal_actuators = v; })
      .def_property_readonly(
          "controller", [](const Scenario& s) { return s.control ? py::object(py::str(s.control->controller.name)) : py::object(py::none()); },
          "the controller's name for a closed-loop scenario (control: section), else None")
      .def(
          "reference",
          [](const Scenario& s, double t) {
            if (!s.control) throw py::value_error(fmt::format("Scenario.reference: '{}' has no control: section", s.name));
            return ReferenceDict(s.control->reference->At(t));
          },
          "t"_a,
          "The closed loop's reference at time t [s]: {position, velocity, acceleration, jerk (NED), yaw, yaw_rate, "
          "phase}, as Controller.update takes it.")
      .def(py::pickle(
          [](const Scenario& s) {
            if (s.sources.empty() || s.base_dir.empty())
              throw py::type_error("Scenario: only a loaded scenario (load_scenario) can be pickled");
            const SimulationOptions& o = s.options;
            return py::make_tuple(s.sources[0].path, s.sources[0].text, s.base_dir, s.name, VehicleJson(s.vehicle).dump(),
                                  o.duration, Vector12<double>(s.initial.x0), std::string(ToString(o.integrator.type)),
                                  o.integrator.dt, o.output_rate, o.input_rate, o.ideal_actuators);
          },
          [](const py::tuple& t) {
            if (t.size() != 12) throw py::value_error("Scenario: not a pickled Scenario");
            // Reloaded from its text (the controller file it names is read again), then what Python
            // can change set as it was.
            Scenario s = LoadScenarioFromText(t[1].cast<std::string>(), t[0].cast<std::string>(), t[2].cast<std::string>());
            s.name = t[3].cast<std::string>();
            s.vehicle = VehicleFromJson(nlohmann::json::parse(t[4].cast<std::string>()));
            s.options.duration = t[5].cast<double>();
            s.initial.x0 = t[6].cast<Vector12<double>>();
            s.options.integrator.type = IntegratorTypeFromName(t[7].cast<std::string>());
            s.options.integrator.dt = t[8].cast<double>();
            s.options.output_rate = t[9].cast<double>();
            s.options.input_rate = t[10].cast<double>();
            s.options.ideal_actuators = t[11].cast<bool>();
            return s;
          }))
      .def("__copy__", [](const Scenario& s) { return s; })
      .def("__deepcopy__", [](const Scenario& s, py::dict) { return s; }, "memo"_a)
      .def("__repr__", [](const Scenario& s) {
        return fmt::format("<tiltrotor.Scenario '{}', vehicle '{}', {} s>", s.name, s.vehicle.name, s.options.duration);
      });

  m.def("load_vehicle", &LoadVehicleObject, "source"_a,
        R"doc(Load a vehicle from a YAML file path, or build it from a dict with the same keys as a vehicle file
(schema: docs/simulate.md, example configs/vehicles/tt1.yaml). The dict goes through the same
checked loader, so errors are the same ConfigError messages, with '<dict>' for the file name.)doc");
  m.def("load_scenario", &LoadScenarioObject, "source"_a, "base_dir"_a = py::none(),
        R"doc(Load a scenario from a YAML file path, or build it from a dict with the keys of a scenario file.
For a dict, a `vehicle:` path is relative to base_dir (default: the current directory); `vehicle`
may also be a dict. Trims in the inputs (`trim`) are resolved at load time. Raises ConfigError.)doc");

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

  // ---- simulation ----
  py::class_<Result>(m, "Result",
                     "A simulation result: arrays over the logged samples (rows) with named columns, as trajectory.csv.")
      .def_property_readonly("t", [](const Result& r) { return Eigen::VectorXd(r.table.data.col(0)); }, "time [s] (n,)")
      .def_property_readonly("x", [](const Result& r) { return r.Block(1, 12); }, "12-state (n, 12), columns STATE_NAMES")
      .def_property_readonly("u_actual", [](const Result& r) { return r.Block(13, r.num_inputs()); },
                             "actual actuator positions (n, m), columns input_names")
      .def_property_readonly("u_cmd", [](const Result& r) { return r.Block(13 + r.num_inputs(), r.num_inputs()); },
                             "held commands (n, m), as given")
      .def_property_readonly("q_NB", [](const Result& r) { return r.Block(13 + 2 * r.num_inputs(), 4); },
                             "attitude quaternion qw qx qy qz (n, 4)")
      .def_property_readonly("wind_N", [](const Result& r) { return r.Block(17 + 2 * r.num_inputs(), 3); },
                             "wind NED [m/s] (n, 3)")
      .def_property_readonly("input_names", [](const Result& r) { return r.sim().input_names; },
                             "the actuator channels of u_actual and u_cmd (the vehicle's input_names)")
      .def_property_readonly("columns", [](const Result& r) { return r.table.columns; },
                             "column names of to_numpy(), as in trajectory.csv (a closed loop adds ref_x_N ... ref_psi)")
      .def_property_readonly("status", [](const Result& r) { return std::string(ToString(r.sim().status)); },
                             "'completed', 'ground_impact', 'nan_detected', 'state_limit_exceeded', 'step_size_underflow' or 'interrupted'")
      .def_property_readonly("reason", [](const Result& r) { return r.sim().reason; })
      .def_property_readonly("t_final", [](const Result& r) { return r.sim().t_final; })
      .def_property_readonly("final_state", [](const Result& r) { return Vector12<double>(r.sim().final_state); })
      .def_property_readonly("steps", [](const Result& r) { return r.sim().steps; })
      .def_property_readonly("components", [](const Result& r) { return r.sim().component_names; })
      .def_property_readonly("summary", [](const Result& r) { return JsonToPython(r.Summary()); },
                             "the content of summary.json as a dict, as Result.write writes it (a closed loop adds "
                             "controller, metrics)")
      .def("column", &Result::Column, "name"_a, "One column by name (n,)")
      .def("__getitem__", &Result::Column, "name"_a)
      .def("__len__", [](const Result& r) { return r.table.data.rows(); })
      .def("to_numpy", [](const Result& r) { return r.table.data; }, "The whole table (n, len(columns))")
      .def(
          "to_dataframe",
          [](const Result& r) {
            py::module_ pd;
            try {
              pd = py::module_::import("pandas");
            } catch (const py::error_already_set&) {
              throw py::import_error("to_dataframe needs pandas (Debian: apt-get install python3-pandas)");
            }
            return pd.attr("DataFrame")(r.table.data, "columns"_a = r.table.columns);
          },
          "A pandas.DataFrame with the named columns (needs pandas)")
      .def(
          "write",
          [](const Result& r, const py::object& dir, const py::dict& extra) {
            nlohmann::json summary = r.Summary();
            summary.update(nlohmann::json::parse(py::module_::import("json").attr("dumps")(extra).cast<std::string>()));
            WriteTrajectoryOutputs(PathString(dir), r.table, summary);
          },
          "dir"_a, "extra"_a = py::dict(),
          "Write DIR/trajectory.csv, trajectory.mat and summary.json (as `tiltrotor simulate`: with the scenario and "
          "vehicle names, the vehicle geometry for `tiltrotor report` and the integrator); `extra` is merged into the "
          "summary")
      .def(py::pickle(
          [](const Result& r) {
            const SimulationResult& sim = r.sim();
            return py::make_tuple(r.table.columns, r.table.data, r.Summary().dump(), std::string(ToString(sim.status)),
                                  sim.reason, sim.t_final, Vector12<double>(sim.final_state), sim.steps,
                                  sim.component_names, sim.input_names);
          },
          [](const py::tuple& t) {
            if (t.size() != 10) throw py::value_error("Result: not a pickled Result");
            ScenarioResult run;
            SimulationResult& sim = run.simulation;
            sim.status = SimStatusFromName(t[3].cast<std::string>());
            sim.reason = t[4].cast<std::string>();
            sim.t_final = t[5].cast<double>();
            sim.final_state = t[6].cast<Vector12<double>>();
            sim.steps = t[7].cast<long>();
            sim.component_names = t[8].cast<std::vector<std::string>>();
            sim.input_names = t[9].cast<std::vector<std::string>>();
            TrajectoryTable table;
            table.columns = t[0].cast<std::vector<std::string>>();
            table.data = t[1].cast<Eigen::MatrixXd>();
            return Result(std::move(run), std::move(table), nlohmann::json::parse(t[2].cast<std::string>()));
          }))
      .def("__repr__", [](const Result& r) {
        return fmt::format("<tiltrotor.Result {}, {} samples, t_final = {} s>", ToString(r.sim().status), r.table.data.rows(), r.sim().t_final);
      });

  m.def(
      "simulate", [](const Scenario& sc, const py::object& commands) { return RunSimulation(sc, commands); }, "scenario"_a,
      "commands"_a = py::none(), kSimulateDoc);
  m.def(
      "simulate",
      [](const VehicleParams& v, const Eigen::VectorXd& x0, std::optional<Eigen::VectorXd> u, const py::object& commands,
         double duration, const std::string& integrator, double dt, double rtol, double atol, double output_rate,
         double input_rate, bool ideal, std::optional<Eigen::VectorXd> wind, std::optional<double> ground_altitude,
         std::optional<Eigen::VectorXd> initial_actuators, std::optional<double> linearization_rate) {
        if (u.has_value() == !commands.is_none())
          throw py::value_error("simulate: give either a constant input u or a commands(t, x) callable");
        Scenario sc;
        sc.name = "python";
        sc.vehicle = v;
        sc.initial.x0 = Vec12(x0, "x0");
        if (initial_actuators) sc.initial.actuators = Inputs(v, *initial_actuators, "initial_actuators");
        if (u) sc.inputs = InputSchedule::Constant(Inputs(v, *u, "u"));
        SimulationOptions& o = sc.options;
        o.duration = duration;
        o.integrator.type = IntegratorTypeFromName(integrator);
        o.integrator.dt = dt;
        o.integrator.rtol = rtol;
        o.integrator.atol = atol;
        o.integrator.linearization_rate = linearization_rate.value_or(1.0 / dt);
        o.output_rate = output_rate;
        o.input_rate = input_rate;
        o.ideal_actuators = ideal;
        o.termination.ground_altitude = ground_altitude;
        sc.wind.constant_N = Vec3(wind, "wind");
        return RunSimulation(sc, commands);
      },
      "vehicle"_a, "x0"_a, "u"_a = py::none(), "commands"_a = py::none(), "duration"_a = 10.0, "integrator"_a = "rk4",
      "dt"_a = 1e-3, "rtol"_a = 1e-8, "atol"_a = 1e-10, "output_rate"_a = 100.0, "input_rate"_a = 500.0,
      "ideal_actuators"_a = false, "wind"_a = py::none(), "ground_altitude"_a = py::none(),
      "initial_actuators"_a = py::none(), "linearization_rate"_a = py::none());

  // ---- step-wise environment ----
  py::class_<Env>(m, "Env", R"doc(A scenario stepped one command period at a time, with Gymnasium's API conventions (docs/python.md).

env = Env(scenario); obs, info = env.reset(seed=None); obs, reward, terminated, truncated, info = env.step(action)

obs: the 12-state [x y z u v w phi theta psi p q r] (SI, rad). action (action_names), held for dt =
1/input_rate and saturated by the actuators: with action='actuators' one command per actuator channel
(rad/s, rad); with action='wrench' a body wrench [Fx, Fz, Mx, My, Mz] (N, N m, FRD, about the CoM)
that the nominal vehicle's control allocation turns into rotor speeds and tilts (info: u_command,
wrench_achieved, saturated). reward: −‖p − p_ref(t)‖
[m] for a scenario with a reference (its control: section; its controller is not used), else 0.
terminated: the run stopped early (ground impact, NaN, a state limit: info['status'], info['reason']);
truncated: the scenario's duration was reached. result(): the episode as a Result (trajectory.csv's
columns). Driven by the scenario's own commands an episode is simulate(scenario) to the last bit.)doc")
      .def(py::init<Scenario, const std::string&>(), "scenario"_a, "action"_a = "actuators")
      .def("reset", &Env::Reset, "seed"_a = py::none(), "A new episode; seed replaces the turbulence seed. Returns (obs, info).")
      .def("step", &Env::Step, "action"_a, "Returns (obs, reward, terminated, truncated, info).")
      .def("result", &Env::Finish, "The episode so far as a Result; ends the episode.")
      .def_property_readonly("t", &Env::time, "time [s]")
      .def_property_readonly("dt", &Env::dt, "the command period 1/input_rate [s]")
      .def_property_readonly("action_names", [](const Env& e) { return e.actions().names(); })
      .def_property_readonly("action_type", [](const Env& e) { return e.actions().wrench() ? "wrench" : "actuators"; })
      .def_property_readonly("observation_names", [](const Env&) { return std::vector<std::string>(StateNames().begin(), StateNames().end()); })
      .def_property_readonly(
          "action_space", [](const Env& e) { return e.actions().Space(); },
          "the actuator ranges, or an unbounded wrench (a gymnasium Box if gymnasium is installed, else a dict)")
      .def_property_readonly(
          "observation_space", [](const Env&) { return ObservationBox(); }, "unbounded 12-state");

  // ---- trim ----
  py::class_<TrimResult>(m, "Trim", "A steady-flight trim (x*, u*) with f(x*, u*) = x_dot* (docs/trim.md).")
      .def_readonly("x", &TrimResult::x, "trim state (12, SI, rad)")
      .def_readonly("u", &TrimResult::u, "trim input, one per actuator channel (vehicle.input_names; rad/s, rad)")
      .def_readonly("v", &TrimResult::v, "virtual input [X_l Z_l X_r Z_r T_b] [N]")
      .def_readonly("x_dot", &TrimResult::x_dot, "the steady derivative (zero at hover)")
      .def_readonly("residual", &TrimResult::residual, "||f(x*, u*) - x_dot*||_inf")
      .def_readonly("fixed", &TrimResult::fixed, "the trim variables held (name: SI value)")
      .def_readonly("objective", &TrimResult::objective)
      .def_readonly("input_names", &TrimResult::input_names, "the actuator channels of u")
      .def_readonly("iterations", &TrimResult::iterations)
      .def_property_readonly(
          "margins",
          [](const TrimResult& t) {
            py::dict d;
            for (std::size_t i = 0; i < t.margins.size(); ++i)
              d[py::str(t.input_names[i])] = py::make_tuple(t.margins[i].to_min, t.margins[i].to_max);
            return d;
          },
          "{input: (to_min, to_max)} distance to the actuator limits (rad/s, rad)")
      .def("__repr__", [](const TrimResult& t) {
        return fmt::format("<tiltrotor.Trim u = [{:.6g}], residual {:.3g}>", fmt::join(t.u, ", "), t.residual);
      });
  py::class_<ForwardTrim>(m, "ForwardTrim",
                          "A forward-flight trim of a winged vehicle (VTOL_SPEC §5): airplane, min-power or corridor; "
                          "docs/airplane.md.")
      .def_property_readonly("mode", [](const ForwardTrim& t) { return std::string(ToString(t.mode)); })
      .def_readonly("feasible", &ForwardTrim::feasible, "every rule of VTOL_SPEC §5 met")
      .def_readonly("converged", &ForwardTrim::converged, "the equations are solved (residual <= 1e-9)")
      .def_readonly("violations", &ForwardTrim::violations, "each broken rule, with its numbers")
      .def_readonly("x", &ForwardTrim::x, "trim state (12, SI, rad)")
      .def_readonly("u", &ForwardTrim::u, "trim input, one per actuator channel (input_names; rad/s, rad)")
      .def_readonly("input_names", &ForwardTrim::input_names)
      .def_readonly("residual", &ForwardTrim::residual, "||[V_dot, Omega_dot]||_inf")
      .def_readonly("alpha", &ForwardTrim::alpha, "angle of attack [rad]")
      .def_readonly("beta", &ForwardTrim::beta, "sideslip [rad]")
      .def_readonly("airspeed", &ForwardTrim::airspeed, "V_a [m/s]")
      .def_readonly("thrust", &ForwardTrim::thrust, "T_i [N] (left, right, back)")
      .def_readonly("shaft_power", &ForwardTrim::shaft_power, "P = sum Q_i omega_i [W]")
      .def_readonly("theta_margin", &ForwardTrim::theta_margin, "theta_max - |theta| [rad]")
      .def_readonly("phi_margin", &ForwardTrim::phi_margin, "phi_max - |phi| [rad]")
      .def_readonly("stall_margin", &ForwardTrim::stall_margin, "alpha_0 - 3 deg - alpha [rad]")
      .def_readonly("wing_matters", &ForwardTrim::wing_matters)
      .def_readonly("solver", &ForwardTrim::solver)
      .def_readonly("iterations", &ForwardTrim::iterations)
      .def_property_readonly(
          "margins",
          [](const ForwardTrim& t) {
            py::dict d;
            for (std::size_t i = 0; i < t.margins.size(); ++i)
              d[py::str(t.input_names[i])] = py::make_tuple(t.margins[i].to_min, t.margins[i].to_max);
            return d;
          },
          "{input: (to_min, to_max)} distance to the actuator limits (rad/s, rad)")
      .def("__repr__", [](const ForwardTrim& t) {
        return fmt::format("<tiltrotor.ForwardTrim {} {}, P = {:.4g} W, alpha = {:.3g} deg>", ToString(t.mode),
                           t.feasible ? "feasible" : "infeasible", t.shaft_power, t.alpha * kRadToDeg);
      });
  m.def(
      "trim",
      [](const VehicleParams& v, double airspeed, double climb_rate, double yaw, double turn_rate,
         std::optional<Eigen::VectorXd> position, std::optional<Eigen::VectorXd> wind, std::map<std::string, double> fix,
         double tolerance, int max_evaluations, std::optional<std::string> mode,
         std::optional<double> tilt) -> py::object {
        const Model<double> model = MakeModel(v);
        const bool winged = v.wing && v.components.On("wing") && model.layout().num_surfaces() == 2;
        const std::string how = mode.value_or(winged && fix.empty() ? "min-power" : "level");
        if (how != "level") {
          if (!fix.empty() || turn_rate != 0 || wind)
            throw py::value_error(fmt::format("trim: fix, turn_rate and wind are for mode='level' (not '{}')", how));
          ForwardTrimSpec spec;
          spec.mode = ForwardTrimModeFromName(how);
          if ((spec.mode == ForwardTrimMode::kCorridor) != tilt.has_value())
            throw py::value_error("trim: mode='corridor' takes tilt (the collective tilt [rad]); other modes do not");
          spec.airspeed = airspeed;
          spec.climb_rate = climb_rate;
          spec.psi = yaw;
          spec.p_NB_N = Vec3(position, "position");
          spec.collective_tilt = tilt.value_or(0.0);
          ForwardTrim t;
          {
            py::gil_scoped_release release;  // no Python inside
            t = SolveForwardTrim(model, spec);
          }
          return py::cast(std::move(t));
        }
        if (tilt) throw py::value_error("trim: tilt is for mode='corridor'");
        TrimSpec spec;
        spec.speed = airspeed;
        spec.climb_rate = climb_rate;
        spec.psi = yaw;
        spec.turn_rate = turn_rate;
        spec.p_NB_N = Vec3(position, "position");
        spec.wind_N = Vec3(wind, "wind");
        spec.fixed = std::move(fix);
        spec.tolerance = tolerance;
        spec.max_evaluations = max_evaluations;
        return py::cast(SolveTrim(model, spec));
      },
      "vehicle"_a, "airspeed"_a = 0.0, "climb_rate"_a = 0.0, "yaw"_a = 0.0, "turn_rate"_a = 0.0, "position"_a = py::none(),
      "wind"_a = py::none(), "fix"_a = std::map<std::string, double>{}, "tolerance"_a = 1e-10, "max_evaluations"_a = 400,
      "mode"_a = py::none(), "tilt"_a = py::none(),
      R"doc(Solve a steady-flight trim (hover, forward flight, climb, coordinated turn), as `tiltrotor trim`.

mode: 'level' (returns a Trim: the multicopter-style trim, with `fix`), or for a vehicle with a wing and
elevons 'airplane', 'min-power' (its default) or 'corridor' with tilt = the collective tilt [rad]
(VTOL_SPEC §5; returns a ForwardTrim with alpha, beta, thrust, shaft_power, feasible, violations).

airspeed: horizontal speed along the heading [m/s] (over the ground; the airspeed in still air);
climb_rate: up positive [m/s]; yaw: heading psi [rad]; turn_rate: heading rate [rad/s], > 0 turns
right; position: NED [m] (z sets the ISA density); wind: constant, NED [m/s] (straight flight);
fix: {name: SI value} for trim variables phi, theta, omega_l, omega_r, omega_b, delta_l, delta_r
(default: level fuselage theta = 0 if feasible). Raises TrimError when no trim exists (the message
says which limit), ValueError for a bad request.)doc");
  m.def(
      "corridor",
      [](const VehicleParams& v, std::optional<std::vector<double>> airspeeds, std::optional<std::vector<double>> tilts,
         bool scan_all, const py::object& output) {
        CorridorSpec spec = CorridorSpec::Default();
        if (airspeeds) spec.airspeeds = *airspeeds;
        if (tilts) spec.tilts = *tilts;
        spec.scan_all = scan_all;
        Corridor c;
        {
          py::gil_scoped_release release;
          c = ComputeCorridor(MakeModel(v), spec);
        }
        if (!output.is_none()) WriteCorridorOutputs(PathString(output), c);
        return JsonToPython(CorridorJson(c));
      },
      "vehicle"_a, "airspeeds"_a = py::none(), "tilts"_a = py::none(), "scan_all"_a = false, "output"_a = py::none(),
      R"doc(The conversion corridor (VTOL_SPEC §6), as `tiltrotor corridor`: a dict with the keys of
corridor.json (docs/corridor.md). airspeeds [m/s] and tilts [rad] default to 0:1:25 m/s and 0:1:95 deg;
output: a directory to write corridor.json and corridor.csv into (optional).)doc");

  py::class_<HoverTrim>(m, "HoverTrim", "The hover trim of MODEL_SPEC §5 (virtual-input solve).")
      .def_readonly("x", &HoverTrim::x)
      .def_readonly("u", &HoverTrim::u)
      .def_readonly("v", &HoverTrim::v)
      .def_readonly("residual", &HoverTrim::residual);
  m.def(
      "hover_trim",
      [](const VehicleParams& v, double yaw, std::optional<Eigen::VectorXd> position, double theta) {
        return SolveHoverTrim(MakeModel(v), yaw, Vec3(position, "position"), theta);
      },
      "vehicle"_a, "yaw"_a = 0.0, "position"_a = py::none(), "theta"_a = 0.0,
      "Hover trim at heading yaw, position (NED) and pitch theta [rad] by the 5x5 virtual-input solve (MODEL_SPEC §5). "
      "Raises TrimError.");

  // ---- linearization ----
  py::class_<LinearModel>(m, "LinearModel",
                          "xdot ~ f0 + A (x - x0) + B (u - u0), y ~ y0 + C (x - x0) + D (u - u0), with names and units.")
      .def_property_readonly("form", [](const LinearModel& l) { return std::string(ToString(l.form)); }, "'euler' or 'actuator'")
      .def_readonly("A", &LinearModel::A)
      .def_readonly("B", &LinearModel::B)
      .def_readonly("C", &LinearModel::C)
      .def_readonly("D", &LinearModel::D)
      .def_readonly("f0", &LinearModel::f0)
      .def_readonly("y0", &LinearModel::y0)
      .def_readonly("x0", &LinearModel::x0)
      .def_readonly("u0", &LinearModel::u0)
      .def_readonly("state_names", &LinearModel::state_names)
      .def_readonly("input_names", &LinearModel::input_names)
      .def_readonly("output_names", &LinearModel::output_names)
      .def_readonly("state_units", &LinearModel::state_units)
      .def_readonly("input_units", &LinearModel::input_units)
      .def_readonly("output_units", &LinearModel::output_units)
      .def("__iter__", [](const LinearModel& l) { return py::iter(py::make_tuple(l.A, l.B, l.C, l.D)); },
           "A, B, C, D = linearize(...) unpacks the four matrices")
      .def("__repr__", [](const LinearModel& l) {
        return fmt::format("<tiltrotor.LinearModel {} form, {} states, {} inputs, {} outputs>", ToString(l.form), l.A.rows(),
                           l.B.cols(), l.C.rows());
      });
  m.def(
      "linearize",
      [](const VehicleParams& v, std::optional<Eigen::VectorXd> x, std::optional<Eigen::VectorXd> u, const std::string& form,
         const std::vector<std::string>& outputs, std::optional<Eigen::VectorXd> wind, std::optional<Eigen::VectorXd> cmd) {
        if (form != "euler" && form != "actuator")
          throw py::value_error(fmt::format("linearize: form must be 'euler' or 'actuator', got '{}'", form));
        if (wind && !x) throw py::value_error("linearize: wind needs x and u (the hover trim assumes still air)");
        const auto [x0, u0] = Point(v, x, u, 0.0, "linearize");
        const EnvironmentParams env;
        const Model<AutoDiff16> model(v, env);
        if (form == "actuator")
          return LinearizeActuator(model, x0, u0, cmd ? Inputs(v, *cmd, "cmd") : u0, outputs, Vec3(wind, "wind"));
        if (cmd) throw py::value_error("linearize: cmd is for form='actuator'");
        return LinearizeEuler(model, x0, u0, outputs, Vec3(wind, "wind"));
      },
      "vehicle"_a, "x"_a = py::none(), "u"_a = py::none(), "form"_a = "euler", "outputs"_a = std::vector<std::string>{"state"},
      "wind"_a = py::none(), "cmd"_a = py::none(),
      R"doc(Exact linearization (forward-mode AD) at (x, u), or at the level hover trim when both are None,
as `tiltrotor linearize` (docs/linearize.md). Returns a LinearModel (A, B, C, D, f0, names, units;
`A, B, C, D = linearize(v)` unpacks).

form='euler': 12 states, inputs = actual actuator positions (u_dot = 0).
form='actuator': 12 + m states [x; actuator positions], inputs = commands; cmd defaults to u.
outputs: output sets stacked in C, D (OUTPUT_SETS: state, altitude, velocity_N, airspeed_B,
euler, rates, specific_force_B). wind: constant, NED [m/s].)doc");

  m.def(
      "analyze",
      [](const VehicleParams& v, std::optional<Eigen::VectorXd> x, std::optional<Eigen::VectorXd> u,
         std::optional<std::vector<std::string>> outputs, double yaw) {
        const auto [x0, u0] = Point(v, x, u, yaw, "analyze");
        const Linearization lin = Linearize(Model<AutoDiff16>(v, EnvironmentParams{}), x0, u0);
        std::vector<std::string> chosen;
        std::vector<int> rows;
        const auto& all = StateNames();
        for (int i = 0; i < 12; ++i)
          if (!outputs || std::find(outputs->begin(), outputs->end(), all[static_cast<std::size_t>(i)]) != outputs->end()) rows.push_back(i);
        if (outputs)
          for (const std::string& name : *outputs)
            if (std::find_if(all.begin(), all.end(), [&](const char* s) { return name == s; }) == all.end())
              throw py::value_error(fmt::format("analyze: '{}' is not a state name; expected some of {}", name, fmt::join(all, ",")));
        Eigen::MatrixXd C = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), 12);
        for (std::size_t k = 0; k < rows.size(); ++k) {
          C(static_cast<Eigen::Index>(k), rows[k]) = 1;
          chosen.emplace_back(all[static_cast<std::size_t>(rows[k])]);
        }
        nlohmann::json j = StructuralAnalysisJson(AnalyzeStructure(lin.A, lin.B, C));
        j["state"] = std::vector<double>(x0.data(), x0.data() + 12);
        j["input"] = std::vector<double>(u0.data(), u0.data() + u0.size());
        j["f0"] = std::vector<double>(lin.f0.data(), lin.f0.data() + 12);
        j["f0_inf_norm"] = lin.f0.lpNorm<Eigen::Infinity>();
        j["outputs"] = chosen;
        return JsonToPython(j);
      },
      "vehicle"_a, "x"_a = py::none(), "u"_a = py::none(), "outputs"_a = py::none(), "yaw"_a = 0.0,
      R"doc(Structural analysis of the 12-state linearization at (x, u), or at the hover trim at heading yaw
[rad]: controllability/observability (SLICOT staircase, PBH, Kalman rank), eigenvalues, modes with
participation, Gramian condition. Returns a dict with the keys of `tiltrotor analyze` JSON
(docs/analyze.md); complex numbers are [re, im]. outputs: measured state names (default all).)doc");

  m.def(
      "zoh",
      [](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T) {
        const DiscreteLti d = ZeroOrderHold(A, B, T);
        return py::make_tuple(d.A_d, d.B_d);
      },
      "A"_a, "B"_a, "T"_a, "Zero-order-hold discretization with period T [s]: returns (A_d, B_d) = (e^{AT}, (int_0^T e^{As} ds) B).");

  BindControl(m);
  BindVecEnv(m);
  RegisterWithGymnasium(m);  // last: its ScenarioEnv uses Env, Scenario and load_scenario
}
