// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor linearize`: exact A, B, C, D (and f0) at the hover trim or a given point, as JSON
// (stdout or FILE.json) or a MAT v5 file (FILE.mat) with the same variables. docs/linearize.md.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "common.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/mat.hpp"
#include "tiltrotor/io/output.hpp"

namespace tiltrotor::cli {
namespace {

struct LinearizeArgs {
  std::string vehicle, at, state, input, wind, form = "euler", outputs = "state", output;
  double airspeed = 0;
  std::optional<double> tilt_deg;
  bool quiet = false;
};

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) items.push_back(item);
  return items;
}

nlohmann::json Rows(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const Eigen::RowVectorXd r = M.row(i);
    rows.push_back(std::vector<double>(r.data(), r.data() + r.size()));
  }
  return rows;
}

std::vector<double> Values(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

nlohmann::json ToJson(const LinearModel& lm, const std::string& vehicle, const std::string& point) {
  return {{"vehicle", vehicle},
          {"point", point},
          {"form", ToString(lm.form)},
          {"A", Rows(lm.A)},
          {"B", Rows(lm.B)},
          {"C", Rows(lm.C)},
          {"D", Rows(lm.D)},
          {"f0", Values(lm.f0)},
          {"y0", Values(lm.y0)},
          {"x0", Values(lm.x0)},
          {"u0", Values(lm.u0)},
          {"state_names", lm.state_names},
          {"input_names", lm.input_names},
          {"output_names", lm.output_names},
          {"units", {{"state", lm.state_units}, {"input", lm.input_units}, {"output", lm.output_units}}}};
}

std::vector<MatField> ToMat(const LinearModel& lm, const std::string& vehicle, const std::string& point) {
  return {{"vehicle", vehicle},
          {"point", point},
          {"form", std::string(ToString(lm.form))},
          {"A", lm.A},
          {"B", lm.B},
          {"C", lm.C},
          {"D", lm.D},
          {"f0", Eigen::MatrixXd(lm.f0)},
          {"y0", Eigen::MatrixXd(lm.y0)},
          {"x0", Eigen::MatrixXd(lm.x0)},
          {"u0", Eigen::MatrixXd(lm.u0)},
          {"state_names", lm.state_names},
          {"input_names", lm.input_names},
          {"output_names", lm.output_names},
          {"units", MatStruct{{{"state", lm.state_units}, {"input", lm.input_units}, {"output", lm.output_units}}}}};
}

int RunLinearize(const LinearizeArgs& a) {
  const bool given = !a.state.empty() || !a.input.empty();
  if (given && !a.at.empty()) throw UsageError("linearize: give either --at trim or --state/--input, not both");
  if (given && (a.state.empty() || a.input.empty()))
    throw UsageError("linearize: --state and --input must be given together");
  if (!given && !a.wind.empty())
    throw UsageError("linearize: --wind needs --state/--input (the trims assume still air)");
  if (given && (a.airspeed != 0 || a.tilt_deg))
    throw UsageError("linearize: --airspeed and --tilt-deg choose a trim (--at); not with --state/--input");
  const std::filesystem::path out(a.output);
  const std::string ext = out.extension().string();
  if (!a.output.empty() && ext != ".json" && ext != ".mat")
    throw UsageError(fmt::format("-o: '{}' must end in .json or .mat", a.output));
  const std::vector<std::string> outputs = SplitList(a.outputs);

  const VehicleParams vehicle = LoadVehicle(a.vehicle);
  const EnvironmentParams env;
  Vector12<double> x;
  InputVector<double> u;
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();
  if (given) {
    x = ParseVector("--state", a.state, 12);
    u = ParseInputs("--input", a.input, ActuatorLayout(vehicle));
    if (!a.wind.empty()) wind = ParseVector("--wind", a.wind, 3);
  } else {
    const TrimPoint p = ResolveTrimPoint(Model<double>(vehicle, env), a.at.empty() ? "trim" : a.at, a.airspeed,
                                         a.tilt_deg, 0.0);
    x = p.x;
    u = p.u;
  }
  // Actuator form: the actual positions equal the command (settled actuators, u̇ = 0).
  const Model<AutoDiff16> model(vehicle, env);
  const LinearModel lm = a.form == "actuator" ? LinearizeActuator(model, x, u, u, outputs, wind)
                                              : LinearizeEuler(model, x, u, outputs, wind);
  const std::string point = given ? "given" : a.at.empty() ? "trim" : a.at;
  if (a.output.empty()) {
    std::cout << ToJson(lm, vehicle.name, point).dump(2) << "\n";
    return 0;
  }
  if (ext == ".mat")
    WriteMatFile(out, ToMat(lm, vehicle.name, point));
  else
    WriteFileAtomic(out, [&](std::ostream& os) { os << ToJson(lm, vehicle.name, point).dump(2) << "\n"; });
  if (!a.quiet)
    std::cout << fmt::format("wrote {} ({} form, {} states, {} inputs, {} outputs, max |f0| = {:.3g})\n", a.output,
                             ToString(lm.form), lm.A.rows(), lm.B.cols(), lm.C.rows(),
                             lm.f0.lpNorm<Eigen::Infinity>());
  return 0;
}

}  // namespace

Command RegisterLinearize(CLI::App& parent) {
  auto a = std::make_shared<LinearizeArgs>();
  CLI::App* lin = parent.add_subcommand("linearize", "Exact A, B, C, D at the hover trim or a given point (JSON or .mat)");
  lin->add_option("--vehicle", a->vehicle, "Vehicle YAML file")->required();
  lin->add_option("--at", a->at,
                  "Linearization point: trim (the level hover trim; the default), or for a vehicle with a wing and "
                  "elevons airplane, min-power or corridor at --airspeed (VTOL_SPEC §5)")
      ->check(CLI::IsMember(kTrimPointNames));
  lin->add_option("--airspeed", a->airspeed, "Airspeed of a forward-flight trim (--at airplane|min-power|corridor) [m/s]");
  lin->add_option("--tilt-deg", a->tilt_deg, "Collective tilt of --at corridor [deg]");
  lin->add_option("--state", a->state, "State: 12 comma-separated numbers x,y,z,u,v,w,phi,theta,psi,p,q,r (SI, rad)");
  lin->add_option("--input", a->input,
                  "Input: one value per actuator channel, omega_l,omega_r,omega_b,delta_l,delta_r[,eta_l,eta_r] (rad/s, rad)");
  lin->add_option("--wind", a->wind, "Constant wind wx,wy,wz in NED [m/s] (with --state/--input)");
  lin->add_option("--form", a->form, "euler (12 states, the default) or actuator (12 + m states, commanded inputs)")
      ->check(CLI::IsMember({"euler", "actuator"}));
  lin->add_option("--outputs", a->outputs,
                  fmt::format("Output sets for C, D, comma-separated (default state): {}", fmt::join(OutputSetNames(), ", ")));
  lin->add_option("-o,--output", a->output, "Write FILE.json or FILE.mat (MAT v5) instead of JSON on stdout");
  lin->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return {lin, [a] { return RunLinearize(*a); }};
}

}  // namespace tiltrotor::cli
