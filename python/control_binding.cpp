// SPDX-License-Identifier: GPL-3.0-or-later
// The control layer in Python (docs/python.md "Controllers step by step"): any controller of
// configs/controllers/ designed for a vehicle and called one control period at a time, the
// reference samples a scenario flies, and LQR design (lqr, dlqr) from matrices or a system object.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "tiltrotor/control/lqr.hpp"
#include "tiltrotor/io/config.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tiltrotor::python {
namespace {

constexpr std::array<const char*, 5> kPhaseNames{"hover", "forward_transition", "forward", "back_transition", "land"};

Eigen::Vector3d Vector3(const py::handle& v, const char* key) {
  const Eigen::VectorXd x = v.cast<Eigen::VectorXd>();
  if (x.size() != 3) throw py::value_error(fmt::format("reference '{}' must have 3 elements (NED), got {}", key, x.size()));
  return x;
}

/// A reference sample from a dict with the keys of ReferenceDict (each optional: 0, hover), or a
/// position alone (3 numbers: a setpoint at rest, heading 0).
ReferenceSample ReferenceFrom(const py::handle& r) {
  ReferenceSample s;
  if (!py::isinstance<py::dict>(r)) {
    s.p_N = Vector3(r, "position");
    return s;
  }
  const py::dict d = py::reinterpret_borrow<py::dict>(r);
  static const std::vector<std::string> keys{"position", "velocity", "acceleration", "jerk",
                                             "yaw",      "yaw_rate", "phase",        "heading_free",
                                             "wait_within"};
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      throw py::value_error(fmt::format("reference: unknown key '{}'; the keys are {}", key, fmt::join(keys, ", ")));
    if (key == "position") s.p_N = Vector3(v, "position");
    else if (key == "velocity") s.v_N = Vector3(v, "velocity");
    else if (key == "acceleration") s.a_N = Vector3(v, "acceleration");
    else if (key == "jerk") s.j_N = Vector3(v, "jerk");
    else if (key == "yaw") s.psi = v.cast<double>();
    else if (key == "yaw_rate") s.psi_rate = v.cast<double>();
    else if (key == "heading_free") s.heading_free = v.cast<bool>();
    else if (key == "wait_within") s.wait_within = v.cast<double>();
    else {
      const std::string phase = py::str(v);
      const auto it = std::find(kPhaseNames.begin(), kPhaseNames.end(), phase);
      if (it == kPhaseNames.end())
        throw py::value_error(fmt::format("reference: phase '{}' is not one of {}", phase, fmt::join(kPhaseNames, ", ")));
      s.phase = static_cast<FlightPhase>(it - kPhaseNames.begin());
    }
  }
  return s;
}

/// A controller designed once (its configuration file, a vehicle model, an environment and a rate),
/// then called like the closed loop calls it: reset at the first update, one update per period.
class PyController {
 public:
  PyController(ControllerConfig config, const VehicleParams& model, const EnvironmentParams& environment)
      : config_(std::move(config)), layout_(model) {
    py::gil_scoped_release release;  // a design can take a while (lqr-corridor: ~0.3 s); no Python inside
    controller_ = BuildController(config_, model, environment);
  }

  void Reset(double t, const Eigen::VectorXd& x, const py::handle& reference, double airspeed) {
    controller_->Reset(t, Vec12(x, "x"), ReferenceFrom(reference), airspeed);
    started_ = true;
  }
  Eigen::VectorXd Update(double t, const Eigen::VectorXd& x, const py::handle& reference, double airspeed) {
    const Vector12<double> x12 = Vec12(x, "x");
    const ReferenceSample r = ReferenceFrom(reference);
    if (!started_) {
      controller_->Reset(t, x12, r, airspeed);
      started_ = true;
    }
    return controller_->Update(t, x12, r, airspeed);
  }
  py::dict Stats() const {
    const ControllerStats& s = controller_->stats();
    py::dict d;
    d["updates"] = s.updates;
    d["saturated_updates"] = s.saturated_updates;
    d["max_saturation"] = s.max_saturation;
    py::list modes;
    for (const ModeChange& m : s.modes) modes.append(py::make_tuple(m.t, m.mode));
    d["modes"] = modes;
    return d;
  }
  const ControllerConfig& config() const { return config_; }
  const ActuatorLayout& layout() const { return layout_; }
  double reference_rate() const { return controller_->reference_rate(); }

 private:
  ControllerConfig config_;
  ActuatorLayout layout_;
  std::unique_ptr<Controller> controller_;
  bool started_ = false;
};

std::unique_ptr<PyController> ControllerFromFile(const py::object& path, const VehicleParams& vehicle,
                                                 std::optional<double> rate_hz) {
  ControllerConfig config = LoadController(PathString(path));
  if (rate_hz) {
    if (!(*rate_hz > 0) || !std::isfinite(*rate_hz))
      throw py::value_error(fmt::format("Controller: rate_hz must be a finite rate > 0 Hz, got {}", *rate_hz));
    config.rate = *rate_hz;
  }
  EnvironmentParams environment;
  return std::make_unique<PyController>(std::move(config), vehicle, environment);
}

std::unique_ptr<PyController> ControllerForScenario(const Scenario& s) {
  if (!s.control)
    throw py::value_error(fmt::format("Controller.for_scenario: scenario '{}' has no control: section", s.name));
  const ClosedLoopSpec& c = *s.control;
  return std::make_unique<PyController>(c.controller, ControllerModel(s.Nominal(), c.mismatch),
                                        s.environment);
}

/// (A, B) of a system object: anything with attributes A and B (python-control's StateSpace,
/// scipy.signal's StateSpace, tiltrotor's LinearModel).
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> SystemMatrices(const py::object& sys, const char* fn) {
  if (!py::hasattr(sys, "A") || !py::hasattr(sys, "B"))
    throw py::type_error(fmt::format("{}(sys, Q, R): sys must have attributes A and B (a state-space system), got {}",
                                     fn, std::string(py::str(py::type::of(sys)))));
  return {sys.attr("A").cast<Eigen::MatrixXd>(), sys.attr("B").cast<Eigen::MatrixXd>()};
}

}  // namespace

py::dict ReferenceDict(const ReferenceSample& r) {
  py::dict d;
  d["position"] = Eigen::Vector3d(r.p_N);
  d["velocity"] = Eigen::Vector3d(r.v_N);
  d["acceleration"] = Eigen::Vector3d(r.a_N);
  d["jerk"] = Eigen::Vector3d(r.j_N);
  d["yaw"] = r.psi;
  d["yaw_rate"] = r.psi_rate;
  d["phase"] = kPhaseNames[static_cast<std::size_t>(r.phase)];
  d["heading_free"] = r.heading_free;
  d["wait_within"] = r.wait_within;
  return d;
}

void BindControl(py::module_& m) {
  py::class_<PyController>(m, "Controller", R"doc(A controller of configs/controllers/ designed for a vehicle, called one control period at a time.

ctrl = Controller("configs/controllers/lqr.yaml", vehicle, rate_hz=None)   # designs once
ctrl = Controller.for_scenario(scenario)   # the scenario's controller, as simulate() builds it
u = ctrl.update(t, x, reference, airspeed=0.0)

x: the measured 12-state [x y z u v w phi theta psi p q r] (SI, rad); reference: a dict
{position, velocity, acceleration, jerk (NED, 3 each), yaw, yaw_rate [rad, rad/s], phase} (keys
optional, 0 / 'hover' when absent; Scenario.reference(t) returns one), or a position alone;
airspeed: what a forward pitot reads [m/s]. Returns one command per actuator channel
(action_names; rad/s, rad), to hold for 1/rate_hz. The first update resets the controller
(integrators, filters, mode machine) at its time and state, as the closed loop does; reset() does
it explicitly. Bad options raise ConfigError at their key in the file.)doc")
      .def(py::init(&ControllerFromFile), "config"_a, "vehicle"_a, "rate_hz"_a = py::none())
      .def_static("for_scenario", &ControllerForScenario, "scenario"_a,
                  "The controller of a closed-loop scenario: its model of the vehicle (model_mismatch applied), its "
                  "environment and rate, exactly as simulate(scenario) builds it.")
      .def("reset", &PyController::Reset, "t"_a, "x"_a, "reference"_a, "airspeed"_a = 0.0,
           "Start anew at time t from the measured state x (clears integrators, filters and modes).")
      .def("update", &PyController::Update, "t"_a, "x"_a, "reference"_a, "airspeed"_a = 0.0,
           "One control step: the command (numpy, one per actuator channel).")
      .def_property_readonly("name", [](const PyController& c) { return c.config().name; }, "the configuration's name")
      .def_property_readonly("type", [](const PyController& c) { return c.config().type; },
                             "the controller type (pid, ndi, lqr, ...)")
      .def_property_readonly("rate_hz", [](const PyController& c) { return c.config().rate; }, "control rate [Hz]")
      .def_property_readonly("dt", [](const PyController& c) { return 1.0 / c.config().rate; }, "1/rate_hz [s]")
      .def_property_readonly("action_names", [](const PyController& c) { return c.layout().names(); },
                             "the actuator channels of update()'s command (rad/s, rad)")
      .def_property_readonly("reference_rate", &PyController::reference_rate,
                             "the rate dτ/dt at which the caller is to advance the reference's clock from this update on, "
                             "in [0.1, 10]: 1 unless the controller governs the reference (lqr-corridor's airspeed governor, "
                             "below 1; px4-style's path follower with p1: px4, above); simulate() does it with the closed loop's ReferenceClock, docs/CONTROL.md)")
      .def_property_readonly("stats", &PyController::Stats,
                             "{updates, saturated_updates, max_saturation, modes: [(t, mode), ...]}")
      .def("__repr__", [](const PyController& c) {
        return fmt::format("<tiltrotor.Controller '{}' ({}, {} Hz)>", c.config().name, c.config().type, c.config().rate);
      });

  // Each Riccati design twice: from (A, B), and from a system object with attributes A and B.
  using Solver = RiccatiSolution (*)(const Eigen::MatrixXd&, const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                     const Eigen::MatrixXd&, const Eigen::MatrixXd&, double, RiccatiSolver);
  const auto define = [&m](const char* name, Solver solve, const char* doc) {
    const auto matrices = [solve](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                  const Eigen::MatrixXd& R, const std::optional<Eigen::MatrixXd>& N) {
      const RiccatiSolution r =
          solve(A, B, Q, R, N.value_or(Eigen::MatrixXd()), kRiccatiResidualTolerance, RiccatiSolver::kAuto);
      return py::make_tuple(r.K, r.S, r.E);
    };
    m.def(name, matrices, "A"_a, "B"_a, "Q"_a, "R"_a, "N"_a = py::none(), doc);
    m.def(
        name,
        [matrices, name](const py::object& sys, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                         const std::optional<Eigen::MatrixXd>& N) {
          const auto [A, B] = SystemMatrices(sys, name);
          return matrices(A, B, Q, R, N);
        },
        "sys"_a, "Q"_a, "R"_a, "N"_a = py::none());
  };
  define("lqr", &Care,
         "Continuous LQR like MATLAB/python-control lqr: minimises the integral of x'Qx + u'Ru + 2x'Nu for "
         "dx/dt = Ax + Bu with u = -Kx. Returns (K, S, E): the gain, the stabilising CARE solution and the "
         "closed-loop eigenvalues eig(A - BK). SLICOT SB02MD (Hamiltonian Schur), falling back to SB02OD; the "
         "Riccati residual is checked. Raises RuntimeError "
         "saying why (R not positive definite, (A, B) not stabilisable, residual too large). "
         "Also lqr(sys, Q, R, N=None) for any sys with attributes A and B (python-control's StateSpace, "
         "a LinearModel).");
  define("dlqr", &Dare,
         "Discrete LQR like MATLAB/python-control dlqr: x[k+1] = Ax[k] + Bu[k], u = -Kx. Returns (K, S, E) with "
         "E = eig(A - BK) (|E| < 1). Discretize first with zoh(A, B, T). Also dlqr(sys, Q, R, N=None) for a "
         "discrete sys with attributes A and B.");
}

}  // namespace tiltrotor::python
