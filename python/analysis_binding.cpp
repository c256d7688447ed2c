// SPDX-License-Identifier: GPL-3.0-or-later
// The analysis in Python (docs/python.md): trims (trim, hover_trim; Trim, ForwardTrim, HoverTrim),
// the conversion corridor, exact linearization (linearize, LinearModel), the structural analysis
// (analyze) and zero-order-hold discretization (zoh). States are the 12-state
// [x y z u v w phi theta psi p q r] (NED position [m], FRD body velocity [m/s], Z-Y-X Euler angles
// [rad], body rates [rad/s]); inputs one value per actuator channel (rad/s, rad); positions and the
// wind NED [m], [m/s]; airspeeds [m/s], angles [rad].
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "tiltrotor/analysis/controllability.hpp"
#include "tiltrotor/analysis/corridor.hpp"
#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/analysis_json.hpp"
#include "tiltrotor/io/corridor_output.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/model.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tiltrotor::python {
namespace {

/// A trim's (Trim's, ForwardTrim's) distance to the actuator limits by channel: {input: (to_min, to_max)}.
template <class TrimT>
py::dict Margins(const TrimT& t) {
  py::dict d;
  for (std::size_t i = 0; i < t.margins.size(); ++i)
    d[py::str(t.input_names[i])] = py::make_tuple(t.margins[i].to_min, t.margins[i].to_max);
  return d;
}

/// The linearization point: (x, u) if given, else the level hover trim at heading `yaw`.
std::pair<Vector12<double>, InputVector<double>> Point(const VehicleParams& v, const std::optional<Eigen::VectorXd>& x,
                                                       const std::optional<Eigen::VectorXd>& u, double yaw, const char* fn) {
  if (x.has_value() != u.has_value()) throw py::value_error(fmt::format("{}: x and u go together (or neither: hover trim)", fn));
  if (x) return {Vec12(*x, "x"), Inputs(v, *u, "u")};
  const HoverTrim t = SolveHoverTrim(MakeModel(v), yaw);
  return {t.x, t.u};
}

}  // namespace

void BindAnalysis(py::module_& m) {
  // ---- trim ----
  py::class_<TrimResult>(m, "Trim", "A steady-flight trim (x*, u*) with f(x*, u*) = x_dot* (docs/trim.md).")
      .def_readonly("x", &TrimResult::x, "trim state (12, SI, rad)")
      .def_readonly("u", &TrimResult::u, "trim input, one per actuator channel (vehicle.input_names; rad/s, rad)")
      .def_readonly("v", &TrimResult::v, "virtual input [X_l Z_l X_r Z_r T_b] [N]")
      .def_readonly("x_dot", &TrimResult::x_dot, "the steady derivative (12, state units per s; zero at hover)")
      .def_readonly("residual", &TrimResult::residual, "||f(x*, u*) - x_dot*||_inf")
      .def_readonly("fixed", &TrimResult::fixed, "the trim variables held (name: SI value)")
      .def_readonly("objective", &TrimResult::objective,
                    "how the free direction was chosen (user fixes, level fuselage, nearest pitch)")
      .def_readonly("input_names", &TrimResult::input_names, "the actuator channels of u")
      .def_readonly("iterations", &TrimResult::iterations, "Jacobian evaluations, summed over all solves")
      .def_property_readonly("margins", &Margins<TrimResult>,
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
      .def_property_readonly("margins", &Margins<ForwardTrim>,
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
      .def_readonly("x", &HoverTrim::x, "trim state (12, SI, rad; at rest, phi = 0)")
      .def_readonly("u", &HoverTrim::u, "trim input, one per actuator channel (rad/s, rad; control surfaces 0)")
      .def_readonly("v", &HoverTrim::v, "virtual input [X_l Z_l X_r Z_r T_b] [N]")
      .def_readonly("residual", &HoverTrim::residual, "||f(x*, u*)||_inf of the 12-state model");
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
      .def_readonly("A", &LinearModel::A, "df/dx (n, n); x and f in state_units (f per s)")
      .def_readonly("B", &LinearModel::B, "df/du (n, m); u in input_units")
      .def_readonly("C", &LinearModel::C, "dy/dx (p, n); y in output_units")
      .def_readonly("D", &LinearModel::D, "dy/du (p, m)")
      .def_readonly("f0", &LinearModel::f0, "f(x0, u0) (n) [state units per s]; zero at an equilibrium")
      .def_readonly("y0", &LinearModel::y0, "y(x0, u0) (p) [output units]")
      .def_readonly("x0", &LinearModel::x0, "the state of the linearization point (n) [state units]")
      .def_readonly("u0", &LinearModel::u0, "the input of the linearization point (m) [input units]")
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
}

}  // namespace tiltrotor::python
