// SPDX-License-Identifier: GPL-3.0-or-later
// Exact Jacobians by forward-mode AD (AutoDiff16 passes of 16 directions; no directions for the
// horizontal position, of which f does not depend): the 12-state Euler form and the (12 + m)-state
// actuator form, plus the named output sets (one templated output function for double and AD).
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
std::vector<T> OutputValues(const Model<T>& model, LinearForm form, const Vector12<T>& x, const InputVector<T>& u,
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
        if (form == LinearForm::kActuator) y.insert(y.end(), u.data(), u.data() + u.size());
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
        if (model.vehicle().components.On("gravity")) a -= T(model.environment().gravity) * R_NB.row(2).transpose();
        append(a);
        break;
      }
    }
  }
  return y;
}

template <typename V> std::string Show(const V& v) { return fmt::format("[{}]", fmt::join(v, ", ")); }

template <typename V> void RequireFinite(const char* what, const char* name, const V& v) {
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

/// The AD direction of every Jacobian column (−1: none, the column is zero): states first, then inputs.
struct Columns {
  std::vector<int> state, input;
  int directions = 0;  ///< number of directions (max + 1)
};

/// Values and Jacobian entries of the AD values `g` of one pass (directions offset … offset + 15),
/// written into value (first pass only), d_state and d_input.
void Collect(const std::vector<AutoDiff16>& g, const Columns& cols, int offset, Eigen::VectorXd* value,
             Eigen::MatrixXd* d_state, Eigen::MatrixXd* d_input) {
  const auto rows = static_cast<Eigen::Index>(g.size());
  if (offset == 0) {
    value->resize(rows);
    d_state->setZero(rows, static_cast<Eigen::Index>(cols.state.size()));
    d_input->setZero(rows, static_cast<Eigen::Index>(cols.input.size()));
  }
  const auto put = [offset](const AutoDiff16& v, const std::vector<int>& dirs, auto row) {
    for (std::size_t c = 0; c < dirs.size(); ++c)
      if (dirs[c] >= offset && dirs[c] < offset + kAdWidth) row[static_cast<Eigen::Index>(c)] = v.derivatives()[dirs[c] - offset];
  };
  for (Eigen::Index r = 0; r < rows; ++r) {
    const AutoDiff16& gr = g[static_cast<std::size_t>(r)];
    if (offset == 0) (*value)[r] = gr.value();
    put(gr, cols.state, d_state->row(r));
    put(gr, cols.input, d_input->row(r));
  }
}

/// Names, units, point and the "state" outputs' ∂x/∂x = 1 for x, y (which have no AD direction).
void Finish(const char* what, const Model<AutoDiff16>& model, LinearModel* lm, const std::vector<const OutputSetInfo*>& sets,
            const Vector12<double>& x0, const InputVector<double>& u0, const InputVector<double>& input0) {
  const bool act = lm->form == LinearForm::kActuator;
  const ActuatorLayout& layout = model.layout();
  const Eigen::Index n = act ? 12 + layout.size() : 12;
  Eigen::Index row = 0;
  for (const OutputSetInfo* s : sets) {
    if (s->set == OutputSet::kState) {
      lm->C(row, 0) = 1;
      lm->C(row + 1, 1) = 1;
    }
    row += s->set == OutputSet::kState ? n : static_cast<Eigen::Index>(s->outputs.size());
  }
  lm->x0.resize(n);
  lm->x0.head<12>() = x0;
  if (act) lm->x0.tail(layout.size()) = u0;
  lm->u0 = input0;
  for (int i = 0; i < 12; ++i) {
    lm->state_names.emplace_back(StateNames()[i]);
    lm->state_units.emplace_back(StateUnits()[i]);
  }
  for (const ActuatorChannel& c : layout.channels()) {
    if (act) {
      lm->state_names.push_back(c.name);
      lm->state_units.emplace_back(c.unit());
    }
    lm->input_names.push_back(act ? "cmd_" + c.name : c.name);
    lm->input_units.emplace_back(c.unit());
  }
  for (const OutputSetInfo* s : sets) {
    if (s->set == OutputSet::kState) {
      lm->output_names.insert(lm->output_names.end(), lm->state_names.begin(), lm->state_names.end());
      lm->output_units.insert(lm->output_units.end(), lm->state_units.begin(), lm->state_units.end());
      continue;
    }
    for (const char* o : s->outputs) {
      lm->output_names.emplace_back(o);
      lm->output_units.emplace_back(s->unit);
    }
  }
  const bool finite = lm->A.allFinite() && lm->B.allFinite() && lm->C.allFinite() && lm->D.allFinite() &&
                      lm->f0.allFinite() && lm->y0.allFinite();
  if (!finite)
    throw std::invalid_argument(fmt::format(
        "{}: the Jacobian at x0 = {}, u0 = {} is not finite (overflow in the model)", what, Show(x0), Show(u0)));
}

/// The Euler-form columns: x, y none, the other states 0–9, input j 10 + j.
Columns EulerColumns(int m) {
  Columns c;
  for (int i = 0; i < 12; ++i) c.state.push_back(StateDirection(i));
  for (int j = 0; j < m; ++j) c.input.push_back(InputDirection(j));
  c.directions = EulerDirections(m);
  return c;
}

}  // namespace

Linearization Linearize(const Model<AutoDiff16>& model, const Vector12<double>& x0, const InputVector<double>& u0,
                        const Eigen::Vector3d& wind_N) {
  const int m = model.num_inputs();
  model.layout().RequireSize(u0, "Linearize: u0");
  const Vector3<AutoDiff16> w = wind_N.cast<AutoDiff16>();
  const InputVector<AutoDiff16> u_dot = InputVector<AutoDiff16>::Zero(m);
  Linearization lin;
  lin.A.setZero();
  lin.B.setZero(12, m);
  const int directions = EulerDirections(m);
  for (int offset = 0; offset < directions; offset += kAdWidth) {  // one AD pass per 16 directions
    const EulerPointAd p = SeedEulerPoint(x0, u0, offset);
    const Vector12<AutoDiff16> f = model.EulerDerivative(p.x, p.u, u_dot, w);
    for (int r = 0; r < 12; ++r) {
      const auto& d = f[r].derivatives();
      if (offset == 0) lin.f0[r] = f[r].value();
      for (int c = 2; c < 12; ++c)
        if (StateDirection(c) >= offset && StateDirection(c) < offset + kAdWidth) lin.A(r, c) = d[StateDirection(c) - offset];
      for (int j = 0; j < m; ++j)
        if (InputDirection(j) >= offset && InputDirection(j) < offset + kAdWidth) lin.B(r, j) = d[InputDirection(j) - offset];
    }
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

LinearModel LinearizeEuler(const Model<AutoDiff16>& model, const Vector12<double>& x0, const InputVector<double>& u0,
                           const std::vector<std::string>& outputs, const Eigen::Vector3d& wind_N) {
  const char* what = "LinearizeEuler";
  model.layout().RequireSize(u0, "LinearizeEuler: u0");
  RequireFinite(what, "x0", x0);
  RequireFinite(what, "u0", u0);
  RequireFinite(what, "wind_N", Eigen::Vector3d(wind_N));
  RequireRegularEuler(what, x0[7]);
  const auto sets = ParseOutputSets(outputs);
  const int m = model.num_inputs();
  const Columns cols = EulerColumns(m);
  const Vector3<AutoDiff16> w = wind_N.cast<AutoDiff16>();
  LinearModel lm;
  lm.form = LinearForm::kEuler;
  for (int offset = 0; offset < cols.directions; offset += kAdWidth) {
    Vector12<AutoDiff16> x;
    InputVector<AutoDiff16> u(m);
    for (int i = 0; i < 12; ++i) x[i] = SeedDirection(x0[i], cols.state[static_cast<std::size_t>(i)], offset);
    for (int j = 0; j < m; ++j) u[j] = SeedDirection(u0[j], cols.input[static_cast<std::size_t>(j)], offset);
    const Vector12<AutoDiff16> xdot = model.EulerDerivative(x, u, InputVector<AutoDiff16>::Zero(m), w);
    Collect(std::vector<AutoDiff16>(xdot.data(), xdot.data() + 12), cols, offset, &lm.f0, &lm.A, &lm.B);
    Collect(OutputValues(model, LinearForm::kEuler, x, u, xdot, w, sets), cols, offset, &lm.y0, &lm.C, &lm.D);
  }
  Finish(what, model, &lm, sets, x0, u0, u0);
  return lm;
}

LinearModel LinearizeActuator(const Model<AutoDiff16>& model, const Vector12<double>& x0, const InputVector<double>& u0,
                              const InputVector<double>& cmd0, const std::vector<std::string>& outputs,
                              const Eigen::Vector3d& wind_N) {
  const char* what = "LinearizeActuator";
  const ActuatorLayout& layout = model.layout();
  layout.RequireSize(u0, "LinearizeActuator: u0");
  layout.RequireSize(cmd0, "LinearizeActuator: cmd0");
  RequireFinite(what, "x0", x0);
  RequireFinite(what, "u0", u0);
  RequireFinite(what, "cmd0", cmd0);
  RequireFinite(what, "wind_N", Eigen::Vector3d(wind_N));
  RequireRegularEuler(what, x0[7]);
  const int m = layout.size();
  const InputVector<double> sat = layout.Saturate(cmd0);
  for (int i = 0; i < m; ++i)
    if (sat[i] != cmd0[i])
      throw std::invalid_argument(fmt::format(
          "{}: cmd0 {} = {} is outside the actuator range [{}, {}] (the simulator would saturate it)", what,
          layout[i].name, cmd0[i], layout[i].min, layout[i].max));
  const auto sets = ParseOutputSets(outputs);
  // Directions: the states as in the Euler form (x, y none), 10 … 10+m−1 the actual positions u,
  // 10+m … 10+2m−1 the command. ActuatorDynamics::Rates takes a double command and depends on
  // (cmd − u) only, so evaluating it at u − (cmd − cmd0) with the command's directions subtracted gives
  // ∂u̇/∂cmd = −∂u̇/∂u exactly, in the same AD pass.
  Columns cols = EulerColumns(m);  // state columns: x (12) then u (m); input columns: cmd (m)
  for (int j = 0; j < m; ++j) {
    cols.state.push_back(InputDirection(j));
    cols.input[static_cast<std::size_t>(j)] = InputDirection(m + j);
  }
  cols.directions = EulerDirections(2 * m);
  const Vector3<AutoDiff16> w = wind_N.cast<AutoDiff16>();
  LinearModel lm;
  lm.form = LinearForm::kActuator;
  for (int offset = 0; offset < cols.directions; offset += kAdWidth) {
    Vector12<AutoDiff16> x;
    InputVector<AutoDiff16> u(m), u_minus_dcmd(m);
    for (int i = 0; i < 12; ++i) x[i] = SeedDirection(x0[i], cols.state[static_cast<std::size_t>(i)], offset);
    for (int j = 0; j < m; ++j) {
      u[j] = SeedDirection(u0[j], InputDirection(j), offset);
      u_minus_dcmd[j] = u[j];
      u_minus_dcmd[j].derivatives() -= SeedDirection(0.0, InputDirection(m + j), offset).derivatives();
    }
    const InputVector<AutoDiff16> u_dot = model.actuators().Rates<AutoDiff16>(u_minus_dcmd, cmd0);
    const Vector12<AutoDiff16> xdot = model.EulerDerivative(x, u, u_dot, w);
    std::vector<AutoDiff16> f(xdot.data(), xdot.data() + 12);
    f.insert(f.end(), u_dot.data(), u_dot.data() + m);
    Collect(f, cols, offset, &lm.f0, &lm.A, &lm.B);
    Collect(OutputValues(model, LinearForm::kActuator, x, u, xdot, w, sets), cols, offset, &lm.y0, &lm.C, &lm.D);
  }
  Finish(what, model, &lm, sets, x0, u0, cmd0);
  return lm;
}

Eigen::VectorXd EvaluateOutputs(const Model<double>& model, LinearForm form, const Vector12<double>& x,
                                const InputVector<double>& u, const InputVector<double>& u_dot,
                                const std::vector<std::string>& outputs, const Eigen::Vector3d& wind_N) {
  const auto sets = ParseOutputSets(outputs);
  const Vector12<double> xdot = model.EulerDerivative(x, u, u_dot, wind_N);
  const std::vector<double> y = OutputValues(model, form, x, u, xdot, Vector3<double>(wind_N), sets);
  return Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
}

}  // namespace tiltrotor
