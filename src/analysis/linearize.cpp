// SPDX-License-Identifier: GPL-3.0-or-later
// Exact Jacobians by forward-mode AD: the 12-state Euler form (AutoDiff16, no directions for the
// horizontal position, of which f does not depend) and the 17-state actuator form (AutoDiff22), plus the named output sets (one templated output function for double and AD).
#include "tiltrotor/analysis/linearize.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/actuators.hpp"

namespace tiltrotor {
namespace {

enum class OutputSet { kState, kAltitude, kVelocityN, kAirspeedB, kEuler, kRates, kSpecificForceB };

/// One selectable output set: its CLI/API name and, except for "state", three or one named outputs.
struct OutputSetInfo {
  std::string_view name;
  OutputSet set;
  std::vector<const char*> outputs;
  const char* unit;
};

const std::vector<OutputSetInfo>& OutputSetTable() {
  static const std::vector<OutputSetInfo> table{
      {"state", OutputSet::kState, {}, ""},
      {"altitude", OutputSet::kAltitude, {"h"}, "m"},
      {"velocity_N", OutputSet::kVelocityN, {"v_NB_x_N", "v_NB_y_N", "v_NB_z_N"}, "m/s"},
      {"airspeed_B", OutputSet::kAirspeedB, {"v_WB_x_B", "v_WB_y_B", "v_WB_z_B"}, "m/s"},
      {"euler", OutputSet::kEuler, {"phi", "theta", "psi"}, "rad"},
      {"rates", OutputSet::kRates, {"p", "q", "r"}, "rad/s"},
      {"specific_force_B",
       OutputSet::kSpecificForceB,
       {"specific_force_x_B", "specific_force_y_B", "specific_force_z_B"},
       "m/s^2"},
  };
  return table;
}

const std::array<const char*, 12> kStateUnits{"m",   "m",   "m",   "m/s",   "m/s",   "m/s",
                                              "rad", "rad", "rad", "rad/s", "rad/s", "rad/s"};
const std::array<const char*, 5> kInputUnits{"rad/s", "rad/s", "rad/s", "rad", "rad"};

/// The table rows of `names`, in the given order; unknown or repeated names throw.
std::vector<const OutputSetInfo*> ParseOutputSets(const std::vector<std::string>& names) {
  const auto& table = OutputSetTable();
  std::vector<const OutputSetInfo*> sets;
  for (const std::string& name : names) {
    const auto it = std::find_if(table.begin(), table.end(), [&](const OutputSetInfo& i) { return i.name == name; });
    if (it == table.end())
      throw std::invalid_argument(
          fmt::format("outputs: unknown output set '{}'; valid sets are {}", name, fmt::join(OutputSetNames(), ", ")));
    if (std::find(sets.begin(), sets.end(), &*it) != sets.end())
      throw std::invalid_argument(fmt::format("outputs: output set '{}' is listed twice", name));
    sets.push_back(&*it);
  }
  return sets;
}

/// y(x, u, ẋ) of the output sets, stacked (the same code for double and both AD scalars).
/// `xdot` is the 12-state derivative at the point (it gives R v and V̇ without recomputing them).
template <typename T>
std::vector<T> OutputValues(const Model<T>& model, LinearForm form, const Vector12<T>& x, const Vector5<T>& u,
                            const Vector12<T>& xdot, const Vector3<T>& wind_N,
                            const std::vector<const OutputSetInfo*>& sets) {
  const Matrix3<T> R_NB = RotationFromEuler(x[6], x[7], x[8]);
  const Vector3<T> v_NB_B = x.template segment<3>(StateIndex::kVel);
  const Vector3<T> w_NB_B = x.template segment<3>(StateIndex::kRate);
  std::vector<T> y;
  auto append = [&y](const Vector3<T>& a) { y.insert(y.end(), a.data(), a.data() + 3); };
  for (const OutputSetInfo* s : sets) {
    switch (s->set) {
      case OutputSet::kState:
        y.insert(y.end(), x.data(), x.data() + 12);
        if (form == LinearForm::kActuator) y.insert(y.end(), u.data(), u.data() + 5);
        break;
      case OutputSet::kAltitude:
        y.push_back(T(model.environment().origin_altitude) - x[2]);
        break;
      case OutputSet::kVelocityN:
        append(xdot.template segment<3>(StateIndex::kPos));
        break;
      case OutputSet::kAirspeedB:
        append(v_NB_B - R_NB.transpose() * wind_N);
        break;
      case OutputSet::kEuler:
        append(x.template segment<3>(StateIndex::kEuler));
        break;
      case OutputSet::kRates:
        append(w_NB_B);
        break;
      case OutputSet::kSpecificForceB: {
        Vector3<T> a = xdot.template segment<3>(StateIndex::kVel) + w_NB_B.cross(v_NB_B);
        if (model.vehicle().components.gravity) a -= T(model.environment().gravity) * R_NB.row(2).transpose();
        append(a);
        break;
      }
    }
  }
  return y;
}

/// An AD vector with values v and unit derivative directions first, first + 1, ….
template <typename AD, int N> Eigen::Matrix<AD, N, 1> Seeded(const Eigen::Matrix<double, N, 1>& v, int first) {
  Eigen::Matrix<AD, N, 1> s;
  for (int i = 0; i < N; ++i) s[i] = AD(v[i], AD::DerType::Unit(first + i));
  return s;
}

template <int N> std::string Show(const Eigen::Matrix<double, N, 1>& v) { return fmt::format("[{}]", fmt::join(v, ", ")); }

template <int N> void RequireFinite(const char* what, const char* name, const Eigen::Matrix<double, N, 1>& v) {
  if (!v.allFinite()) throw std::invalid_argument(fmt::format("{}: {} = {} is not finite", what, name, Show(v)));
}

/// The Euler form needs cos θ ≠ 0 (W of (K2) has 1/cos θ entries, its θ-derivative 1/cos² θ). Within
/// √eps of ±90° these overflow the meaning of double (‖A‖ > 1e15), so such points are refused.
void RequireRegularEuler(const char* what, double theta) {
  const double tol = std::sqrt(std::numeric_limits<double>::epsilon());
  if (std::abs(std::cos(theta)) < tol)
    throw std::invalid_argument(fmt::format(
        "{}: theta = {} rad is within {:.2g} rad of +-90 deg, where the Euler rate matrix W of (K2) is singular; "
        "the Euler-angle form has no linearization there",
        what, theta, tol));
}

/// Values and the Jacobian rows (JacobianRow) split into the first n (state) and the other (input) columns.
template <typename AD>
void Split(const std::vector<AD>& g, Eigen::Index n, Eigen::VectorXd* value, Eigen::MatrixXd* d_state,
           Eigen::MatrixXd* d_input) {
  const auto rows = static_cast<Eigen::Index>(g.size());
  using Row = decltype(JacobianRow(std::declval<const AD&>()));
  const Eigen::Index m = Row::ColsAtCompileTime - n;
  value->resize(rows);
  d_state->resize(rows, n);
  d_input->resize(rows, m);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const AD& gr = g[static_cast<std::size_t>(r)];
    const Row row = JacobianRow(gr);
    (*value)[r] = gr.value();
    d_state->row(r) = row.head(n);
    d_input->row(r) = row.tail(m);
  }
}

/// Fill a LinearModel from the AD state derivative f and outputs y, with names and units.
template <typename AD>
LinearModel Assemble(const char* what, LinearForm form, const std::vector<AD>& f, const std::vector<AD>& y,
                     const std::vector<const OutputSetInfo*>& sets, const Vector12<double>& x0,
                     const Vector5<double>& u0, const Vector5<double>& input0) {
  LinearModel lm;
  lm.form = form;
  const bool act = form == LinearForm::kActuator;
  const Eigen::Index n = act ? 17 : 12;
  Split(f, n, &lm.f0, &lm.A, &lm.B);
  Split(y, n, &lm.y0, &lm.C, &lm.D);
  if (!act) {  // AutoDiff16 has no x, y directions: the state outputs x, y get their ∂y/∂x = 1 here
    Eigen::Index row = 0;
    for (const OutputSetInfo* s : sets) {
      if (s->set == OutputSet::kState) {
        lm.C(row, 0) = 1;
        lm.C(row + 1, 1) = 1;
      }
      row += s->set == OutputSet::kState ? n : static_cast<Eigen::Index>(s->outputs.size());
    }
  }
  lm.x0.resize(n);
  lm.x0.head<12>() = x0;
  if (act) lm.x0.tail<5>() = u0;
  lm.u0 = input0;
  for (int i = 0; i < 12; ++i) {
    lm.state_names.emplace_back(StateNames()[i]);
    lm.state_units.emplace_back(kStateUnits[i]);
  }
  for (int i = 0; i < 5; ++i) {
    if (act) {
      lm.state_names.emplace_back(InputNames()[i]);
      lm.state_units.emplace_back(kInputUnits[i]);
    }
    lm.input_names.push_back(act ? fmt::format("cmd_{}", InputNames()[i]) : std::string(InputNames()[i]));
    lm.input_units.emplace_back(kInputUnits[i]);
  }
  for (const OutputSetInfo* s : sets) {
    if (s->set == OutputSet::kState) {
      lm.output_names.insert(lm.output_names.end(), lm.state_names.begin(), lm.state_names.end());
      lm.output_units.insert(lm.output_units.end(), lm.state_units.begin(), lm.state_units.end());
      continue;
    }
    for (const char* o : s->outputs) {
      lm.output_names.emplace_back(o);
      lm.output_units.emplace_back(s->unit);
    }
  }
  const bool finite = lm.A.allFinite() && lm.B.allFinite() && lm.C.allFinite() && lm.D.allFinite() &&
                      lm.f0.allFinite() && lm.y0.allFinite();
  if (!finite)
    throw std::invalid_argument(fmt::format(
        "{}: the Jacobian at x0 = {}, u0 = {} is not finite (overflow in the model)", what, Show(x0), Show(u0)));
  return lm;
}

}  // namespace

Linearization Linearize(const Model<AutoDiff16>& model, const Vector12<double>& x0, const Vector5<double>& u0,
                        const Eigen::Vector3d& wind_N) {
  Vector12<AutoDiff16> x;
  Vector5<AutoDiff16> u;
  SeedEulerJacobian(x0, u0, &x, &u);
  const Vector12<AutoDiff16> f =
      model.EulerDerivative(x, u, Vector5<AutoDiff16>::Zero(), wind_N.cast<AutoDiff16>());
  Linearization lin;
  for (int r = 0; r < 12; ++r) {
    const auto row = JacobianRow(f[r]);
    lin.f0[r] = f[r].value();
    lin.A.row(r) = row.head<12>();
    lin.B.row(r) = row.tail<5>();
  }
  return lin;
}

const char* ToString(LinearForm form) { return form == LinearForm::kActuator ? "actuator" : "euler"; }

const std::vector<std::string_view>& OutputSetNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const OutputSetInfo& i : OutputSetTable()) n.push_back(i.name);
    return n;
  }();
  return names;
}

LinearModel LinearizeEuler(const Model<AutoDiff16>& model, const Vector12<double>& x0, const Vector5<double>& u0,
                           const std::vector<std::string>& outputs, const Eigen::Vector3d& wind_N) {
  const char* what = "LinearizeEuler";
  RequireFinite(what, "x0", x0);
  RequireFinite(what, "u0", u0);
  RequireFinite(what, "wind_N", Eigen::Vector3d(wind_N));
  RequireRegularEuler(what, x0[7]);
  const auto sets = ParseOutputSets(outputs);
  Vector12<AutoDiff16> x;
  Vector5<AutoDiff16> u;
  SeedEulerJacobian(x0, u0, &x, &u);
  const Vector3<AutoDiff16> w = wind_N.cast<AutoDiff16>();
  const Vector12<AutoDiff16> xdot = model.EulerDerivative(x, u, Vector5<AutoDiff16>::Zero(), w);
  const std::vector<AutoDiff16> f(xdot.data(), xdot.data() + 12);
  return Assemble(what, LinearForm::kEuler, f, OutputValues(model, LinearForm::kEuler, x, u, xdot, w, sets), sets, x0,
                  u0, u0);
}

LinearModel LinearizeActuator(const Model<AutoDiff22>& model, const Vector12<double>& x0, const Vector5<double>& u0,
                              const Vector5<double>& cmd0, const std::vector<std::string>& outputs,
                              const Eigen::Vector3d& wind_N) {
  const char* what = "LinearizeActuator";
  RequireFinite(what, "x0", x0);
  RequireFinite(what, "u0", u0);
  RequireFinite(what, "cmd0", cmd0);
  RequireFinite(what, "wind_N", Eigen::Vector3d(wind_N));
  RequireRegularEuler(what, x0[7]);
  const VehicleParams& veh = model.vehicle();
  const Vector5<double> sat = SaturateCommand(veh, cmd0);
  for (int i = 0; i < 5; ++i)
    if (sat[i] != cmd0[i])
      throw std::invalid_argument(fmt::format(
          "{}: cmd0 {} = {} is outside the actuator range [{}, {}] (the simulator would saturate it)", what,
          InputNames()[i], cmd0[i], i < 3 ? veh.rotors[i].omega_min : veh.tilt.delta_min,
          i < 3 ? veh.rotors[i].omega_max : veh.tilt.delta_max));
  const auto sets = ParseOutputSets(outputs);
  // Directions: 0–11 x, 12–16 the actual positions u, 17–21 the command. ActuatorDynamics::Rates takes a
  // double command and depends on (cmd − u) only, so evaluating it at u − (cmd − cmd0) with the
  // command's directions subtracted gives ∂u̇/∂cmd = −∂u̇/∂u exactly, in the same AD pass.
  using D = AutoDiff22::DerType;
  const Vector12<AutoDiff22> x = Seeded<AutoDiff22>(x0, 0);
  const Vector5<AutoDiff22> u = Seeded<AutoDiff22>(u0, 12);
  Vector5<AutoDiff22> u_minus_dcmd;
  for (int i = 0; i < 5; ++i) u_minus_dcmd[i] = AutoDiff22(u0[i], D::Unit(12 + i) - D::Unit(17 + i));
  const Vector5<AutoDiff22> u_dot = model.actuators().Rates<AutoDiff22>(u_minus_dcmd, cmd0);
  const Vector3<AutoDiff22> w = wind_N.cast<AutoDiff22>();
  const Vector12<AutoDiff22> xdot = model.EulerDerivative(x, u, u_dot, w);
  std::vector<AutoDiff22> f(xdot.data(), xdot.data() + 12);
  f.insert(f.end(), u_dot.data(), u_dot.data() + 5);
  return Assemble(what, LinearForm::kActuator, f, OutputValues(model, LinearForm::kActuator, x, u, xdot, w, sets),
                  sets, x0, u0, cmd0);
}

Eigen::VectorXd EvaluateOutputs(const Model<double>& model, LinearForm form, const Vector12<double>& x,
                                const Vector5<double>& u, const Vector5<double>& u_dot,
                                const std::vector<std::string>& outputs, const Eigen::Vector3d& wind_N) {
  const auto sets = ParseOutputSets(outputs);
  const Vector12<double> xdot = model.EulerDerivative(x, u, u_dot, wind_N);
  const std::vector<double> y = OutputValues(model, form, x, u, xdot, Vector3<double>(wind_N), sets);
  return Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
}

}  // namespace tiltrotor
