// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor analyze`: structural analysis of the 12-state linearization at the hover trim or at a
// given point: controllability/observability (staircase, PBH, Kalman rank), modes, Gramian.
// JSON (default) or a readable table; docs/analyze.md explains every number.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "common.hpp"
#include "tiltrotor/analysis/controllability.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/analysis_json.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::cli {
namespace {

/// ‖f0‖∞ above which the point is reported as "not an equilibrium".
constexpr double kEquilibriumTolerance = 1e-9;

struct AnalyzeArgs {
  std::string vehicle, at, state, input, outputs, inputs, format = "json", output;
  std::optional<double> yaw_deg, tilt_deg;
  double airspeed = 0;
  bool no_kinematics = false;
};

/// Indices of the comma-separated `names` in `all` (all of them when `names` is empty); an unknown
/// or repeated name is a UsageError naming `flag`.
template <typename Names>
std::vector<int> SelectNames(const char* flag, const char* what, const std::string& names,
                             const Names& all) {
  std::vector<int> picked;
  if (names.empty()) {
    for (int i = 0; i < static_cast<int>(all.size()); ++i) picked.push_back(i);
    return picked;
  }
  std::stringstream ss(names);
  for (std::string name; std::getline(ss, name, ',');) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const auto& s) { return name == s; });
    if (it == all.end())
      throw UsageError(fmt::format("{}: '{}' is not {}; expected some of {}", flag, name, what, fmt::join(all, ",")));
    const int i = static_cast<int>(it - all.begin());
    if (std::find(picked.begin(), picked.end(), i) != picked.end())
      throw UsageError(fmt::format("{}: '{}' is listed twice in '{}'", flag, name, names));
    picked.push_back(i);
  }
  return picked;
}

/// The rows of A that are kinematics, Ṗ = R V and Φ̇ = W(Φ) Ω: x, y, z, phi, theta, psi.
constexpr std::array<int, 6> kKinematicRows{0, 1, 2, 6, 7, 8};

/// Output matrix C: the rows of I for the named states (all states when `names` is empty).
Eigen::MatrixXd OutputMatrix(const std::string& names, std::vector<std::string>& chosen) {
  const auto& all = StateNames();
  const std::vector<int> rows = SelectNames("--outputs", "a state name", names, all);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), 12);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    C(static_cast<Eigen::Index>(k), rows[k]) = 1;
    chosen.emplace_back(all[static_cast<std::size_t>(rows[k])]);
  }
  return C;
}

template <typename V> std::vector<double> ToStd(const V& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::string FormatFinite(double v, const char* spec) { return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : (std::isnan(v) ? "-" : "inf"); }

std::string ToText(const StructuralAnalysis& s, const nlohmann::json& point) {
  const auto& names = StateNames();
  std::string t = fmt::format("tiltrotor analyze: {}, {}\n", point["vehicle"].get<std::string>(),
                              point["description"].get<std::string>());
  t += fmt::format("states {}, inputs {}, outputs {}\n\n", s.n, s.m, s.p);
  // Eigenvalues as text, a conjugate pair once; "none" for an empty list.
  const auto list = [](const std::vector<std::complex<double>>& v) {
    std::vector<std::string> items;
    for (auto z : v)
      if (z.imag() >= 0) items.push_back(FormatEigenvalue(z));
    return items.empty() ? std::string("none") : fmt::format("{}", fmt::join(items, ", "));
  };
  const auto hidden = [&](const Staircase& st) { return list(st.hidden_eigenvalues); };
  const auto flagged = [&](bool controllability) {
    std::vector<std::complex<double>> v;
    for (std::size_t i = 0; i < s.pbh.size(); ++i)
      if (!(controllability ? s.pbh[i].controllable : s.pbh[i].observable)) v.push_back(s.modal.modes[i].eigenvalue);
    return list(v);
  };
  t += fmt::format("controllability  staircase dim {}/{} (AB01ND, tol {:.3g}, margin {:.3g}), indices [{}]\n", s.controllability.dim,
                   s.n, s.controllability.tolerance, s.controllability.margin, fmt::join(s.controllability.block_sizes, " "));
  t += fmt::format("                 uncontrollable eigenvalues: {}\n", hidden(s.controllability));
  t += fmt::format("                 PBH (tol {:.3g}) flags: {}\n", kPbhTolerance, flagged(true));
  t += fmt::format("                 rank(ctrb) = {} (tol {:.3g})\n", s.kalman.rank, s.kalman.tolerance);
  t += fmt::format("observability    staircase dim {}/{} (margin {:.3g}); unobservable eigenvalues: {}; PBH flags: {}\n",
                   s.observability.dim, s.n, s.observability.margin, hidden(s.observability), flagged(false));
  t += s.gramian.available ? fmt::format("gramian          cond(W_c) = {:.4g}\n\n", s.gramian.condition)
                           : fmt::format("gramian          not available: {}\n\n", s.gramian.reason);
  t += fmt::format("{:>4}  {:<11}  {:<24}  {:>10}  {:>7}  {:>10}  {:>3}  {:>9}  {:>9}  {}\n", "mode", "kind",
                   "eigenvalue [1/s]", "wn [rad/s]", "zeta", "tau [s]", "dim", "PBH ctrb", "PBH obsv", "dominant states");
  for (std::size_t i = 0; i < s.modal.modes.size(); ++i) {
    const Mode& m = s.modal.modes[i];
    std::vector<std::string> dom;
    for (int k : DominantStates(m)) dom.push_back(fmt::format("{} {:.0f}%", names[static_cast<std::size_t>(k)], 100 * m.participation[k]));
    t += fmt::format("{:>4}  {:<11}  {:<24}  {:>10.5g}  {:>7}  {:>10}  {:>3}  {:>8.2e}{}  {:>8.2e}{}  {}\n", i + 1,
                     ToString(m.kind), FormatEigenvalue(m.eigenvalue), m.natural_frequency,
                     FormatFinite(m.damping_ratio, "{:.3f}"), FormatFinite(m.time_constant, "{:.4g}"), m.dimension,
                     s.pbh[i].controllability_margin, s.pbh[i].controllable ? " " : "*", s.pbh[i].observability_margin,
                     s.pbh[i].observable ? " " : "*", fmt::join(dom, ", "));
  }
  t += "(* below the PBH tolerance: the mode is uncontrollable / unobservable)\n";
  if (!s.notes.empty()) {
    t += "\nnotes:\n";
    for (const std::string& n : s.notes) t += fmt::format("  - {}\n", n);
  }
  return t;
}

int RunAnalyze(const AnalyzeArgs& a) {
  const bool given = !a.state.empty() || !a.input.empty();
  if (given && (a.state.empty() || a.input.empty())) throw UsageError("analyze: --state and --input go together");
  if (given && (!a.at.empty() || a.yaw_deg || a.airspeed != 0 || a.tilt_deg))
    throw UsageError("analyze: give either --at TRIM [--yaw-deg, --airspeed, --tilt-deg] or --state/--input, not both");
  const VehicleParams vehicle = LoadVehicle(a.vehicle);
  const Model<double> model(vehicle, EnvironmentParams{});
  const Model<AutoDiff16> model_ad(vehicle, EnvironmentParams{});

  nlohmann::json j;
  j["vehicle"] = vehicle.name;
  Vector12<double> x;
  InputVector<double> u;
  std::string point_text;
  if (given) {
    x = ParseVector("--state", a.state, 12);
    u = ParseInputs("--input", a.input, model.layout());
    j["point"] = "state";
  } else {
    const double yaw_deg = a.yaw_deg.value_or(0.0);
    const std::string at = a.at.empty() ? "trim" : a.at;
    const TrimPoint p = ResolveTrimPoint(model, at, a.airspeed, a.tilt_deg, yaw_deg);
    x = p.x;
    u = p.u;
    j["point"] = at;
    j["yaw_deg"] = yaw_deg;
    if (at != "trim") j["airspeed_m_s"] = a.airspeed;
    point_text = p.description;
  }
  std::vector<std::string> outputs;
  const Eigen::MatrixXd C = OutputMatrix(a.outputs, outputs);
  const std::vector<int> inputs = SelectNames("--inputs", "an input name", a.inputs, model.layout().names());
  const Linearization lin = Linearize(model_ad, x, u);
  Eigen::MatrixXd A = lin.A, B(12, static_cast<Eigen::Index>(inputs.size()));
  std::vector<std::string> input_names;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    B.col(static_cast<Eigen::Index>(k)) = lin.B.col(inputs[k]);
    input_names.push_back(model.layout().names()[static_cast<std::size_t>(inputs[k])]);
  }
  if (a.no_kinematics)
    for (int row : kKinematicRows) A.row(row).setZero();
  const double f0_norm = lin.f0.lpNorm<Eigen::Infinity>();
  const bool equilibrium = f0_norm <= kEquilibriumTolerance;
  j["state"] = ToStd(x);
  j["input"] = ToStd(u);
  j["f0"] = ToStd(lin.f0);
  j["f0_inf_norm"] = f0_norm;
  j["equilibrium"] = equilibrium;
  j["outputs"] = outputs;
  j["inputs"] = input_names;
  j["kinematic_rows"] = a.no_kinematics ? "zeroed" : "kept";
  std::string modified;
  if (static_cast<int>(inputs.size()) < model.num_inputs()) modified += fmt::format("; inputs {} only", fmt::join(input_names, ","));
  if (a.no_kinematics) modified += "; kinematic rows of A zeroed (thesis [95])";
  j["description"] = fmt::format("{}: {} (‖f0‖∞ = {:.3g}){}", given ? "the given point" : point_text,
                                 equilibrium ? "equilibrium" : "not an equilibrium, the analysis is of the tangent model",
                                 f0_norm, modified);

  const StructuralAnalysis s = AnalyzeStructure(A, B, C);
  j.update(StructuralAnalysisJson(s));
  const std::string text = a.format == "text" ? ToText(s, j) : j.dump(2) + "\n";
  if (a.output.empty()) {
    std::cout << text;
  } else {
    WriteFileAtomic(a.output, [&](std::ostream& out) { out << text; });
  }
  return 0;
}

}  // namespace

Command RegisterAnalyze(CLI::App& parent) {
  auto a = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "analyze", "Controllability, observability, modes and Gramian of the linearization (see docs/analyze.md)");
  cmd->add_option("--vehicle", a->vehicle, "Vehicle YAML file")->required();
  cmd->add_option("--at", a->at,
                  "Linearization point: trim (level hover, the default), or for a vehicle with a wing and elevons "
                  "airplane, min-power or corridor at --airspeed (VTOL_SPEC §5)")
      ->check(CLI::IsMember(kTrimPointNames));
  cmd->add_option("--airspeed", a->airspeed, "Airspeed of a forward-flight trim (--at airplane|min-power|corridor) [m/s]");
  cmd->add_option("--tilt-deg", a->tilt_deg, "Collective tilt of --at corridor [deg]");
  cmd->add_option("--yaw-deg", a->yaw_deg, "Heading of the hover trim [deg] (default 0)");
  cmd->add_option("--state", a->state, "State: 12 comma-separated numbers x,y,z,u,v,w,phi,theta,psi,p,q,r (SI, rad)");
  cmd->add_option("--input", a->input,
                  "Input: one value per actuator channel, omega_l,omega_r,omega_b,delta_l,delta_r[,eta_l,eta_r] (rad/s, rad)");
  cmd->add_option("--outputs", a->outputs, "Measured states for observability, comma-separated names (default: all)");
  cmd->add_option("--inputs", a->inputs,
                  "Analyze only these input columns of B, comma-separated names (default: all), e.g. omega_l,omega_r,omega_b");
  cmd->add_flag("--no-kinematics", a->no_kinematics,
                "Zero the kinematic rows (x, y, z, phi, theta, psi) of A, as if P and the Euler angles were integrated "
                "outside f (thesis [95])");
  cmd->add_option("--format", a->format, "json (default) or text")->check(CLI::IsMember({"json", "text"}));
  cmd->add_option("-o,--output", a->output, "Write to this file (atomically) instead of standard output");
  return {cmd, [a] { return RunAnalyze(*a); }};
}

}  // namespace tiltrotor::cli
