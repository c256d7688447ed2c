// SPDX-License-Identifier: GPL-3.0-or-later
// The simulation in Python (docs/python.md): scenarios from YAML files or dicts (Scenario,
// load_scenario), runs with named result columns as trajectory.csv's (simulate, Result), and a
// scenario stepped one command period at a time with Gymnasium's conventions (Env). States are the
// 12-state [x y z u v w phi theta psi p q r] (NED position [m], FRD body velocity [m/s], Z-Y-X Euler
// angles [rad], body rates [rad/s]); inputs and commands one value per actuator channel (rad/s, rad);
// the wind NED [m/s]; times [s].
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/provenance.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/wind.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tiltrotor::python {
namespace {

/// Read and check (CheckScenario: the trims, the controller's design), so that errors are raised here.
Scenario LoadScenarioObject(const py::object& source, const py::object& base_dir) {
  Scenario s;
  if (py::isinstance<py::dict>(source))
    s = LoadScenarioFromText(DictToYaml(source.cast<py::dict>()), "<dict>", base_dir.is_none() ? "." : PathString(base_dir));
  else if (IsPath(source))
    s = LoadScenario(PathString(source));
  else
    throw py::type_error("load_scenario: expected a YAML file path or a dict with the keys of a scenario file");
  CheckScenario(s);
  return s;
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
        actions_(sc_.Nominal(), sc_.environment, action) {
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

void BindSimulation(py::module_& m) {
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
          [](Scenario& s, bool v) { s.options.ideal_actuators = v; },
          "True: the actual actuator positions are the held commands (saturated), without actuator dynamics")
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

  m.def("load_scenario", &LoadScenarioObject, "source"_a, "base_dir"_a = py::none(),
        R"doc(Load a scenario from a YAML file path, or build it from a dict with the keys of a scenario file.
For a dict, a `vehicle:` path is relative to base_dir (default: the current directory); `vehicle`
may also be a dict. The scenario is checked as it loads (the inputs' `trim` terms have a trim, the
controller's design accepts its options). Raises ConfigError.)doc");

  // ---- simulation ----
  py::class_<Result>(m, "Result",
                     "A simulation result: arrays over the logged samples (rows) with named columns, as trajectory.csv.")
      .def_property_readonly("t", [](const Result& r) { return Eigen::VectorXd(r.table.data.col(0)); }, "time [s] (n,)")
      .def_property_readonly("x", [](const Result& r) { return r.Block(1, 12); }, "12-state (n, 12), columns STATE_NAMES (SI, rad)")
      .def_property_readonly("u_actual", [](const Result& r) { return r.Block(13, r.num_inputs()); },
                             "actual actuator positions (n, m), columns input_names (rad/s, rad)")
      .def_property_readonly("u_cmd", [](const Result& r) { return r.Block(13 + r.num_inputs(), r.num_inputs()); },
                             "held commands (n, m), as given (rad/s, rad)")
      .def_property_readonly("q_NB", [](const Result& r) { return r.Block(13 + 2 * r.num_inputs(), 4); },
                             "attitude quaternion qw qx qy qz (n, 4), rotating body FRD into NED")
      .def_property_readonly("wind_N", [](const Result& r) { return r.Block(17 + 2 * r.num_inputs(), 3); },
                             "wind NED [m/s] (n, 3)")
      .def_property_readonly("input_names", [](const Result& r) { return r.sim().input_names; },
                             "the actuator channels of u_actual and u_cmd (the vehicle's input_names)")
      .def_property_readonly("columns", [](const Result& r) { return r.table.columns; },
                             "column names of to_numpy(), as in trajectory.csv (a closed loop adds ref_x_N ... ref_psi)")
      .def_property_readonly("status", [](const Result& r) { return std::string(ToString(r.sim().status)); },
                             "'completed', 'ground_impact', 'nan_detected', 'state_limit_exceeded', 'step_size_underflow' or 'interrupted'")
      .def_property_readonly("reason", [](const Result& r) { return r.sim().reason; },
                             "what ended the run, when, and the state then")
      .def_property_readonly("t_final", [](const Result& r) { return r.sim().t_final; }, "the time the run ended [s]")
      .def_property_readonly("final_state", [](const Result& r) { return Vector12<double>(r.sim().final_state); },
                             "the 12-state at t_final (SI, rad)")
      .def_property_readonly("steps", [](const Result& r) { return r.sim().steps; }, "accepted integrator steps")
      .def_property_readonly("components", [](const Result& r) { return r.sim().component_names; },
                             "the model's force/moment components (their NAME_Fx_B ... NAME_Mz_B columns)")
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
      .def_property_readonly(
          "action_names", [](const Env& e) { return e.actions().names(); },
          "the action's values: the actuator channels (rad/s, rad), or Fx_N Fz_N Mx_N_m My_N_m Mz_N_m (body FRD)")
      .def_property_readonly(
          "action_type", [](const Env& e) { return e.actions().wrench() ? "wrench" : "actuators"; },
          "'actuators' or 'wrench'")
      .def_property_readonly(
          "observation_names",
          [](const Env&) { return std::vector<std::string>(StateNames().begin(), StateNames().end()); },
          "STATE_NAMES: NED position [m], FRD body velocity [m/s], Z-Y-X Euler angles [rad], body rates [rad/s]")
      .def_property_readonly(
          "action_space", [](const Env& e) { return e.actions().Space(); },
          "the actuator ranges, or an unbounded wrench (a gymnasium Box if gymnasium is installed, else a dict)")
      .def_property_readonly(
          "observation_space", [](const Env&) { return ObservationBox(); }, "unbounded 12-state");
}

}  // namespace tiltrotor::python
