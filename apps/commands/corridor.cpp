// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor corridor`: the conversion corridor of a winged tilt-rotor (VTOL_SPEC §6) as
// DIR/corridor.json and DIR/corridor.csv, with a table on stdout (docs/corridor.md); `tiltrotor plot
// DIR` draws it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common.hpp"
#include "progress.hpp"
#include "tiltrotor/analysis/corridor.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/corridor_output.hpp"
#include "tiltrotor/math/units.hpp"

namespace tiltrotor::cli {
namespace {

struct CorridorArgs {
  std::string vehicle, airspeeds = "0:1:25", tilts = "0:1:95", position, output;
  bool scan_all = false, quiet = false;
};

/// "START:STEP:STOP" (inclusive, STEP > 0) or "A,B,C" (ascending): the grid values.
std::vector<double> ParseGrid(const std::string& flag, const std::string& text) {
  if (text.find(':') == std::string::npos) {
    const Eigen::VectorXd v = ParseVector(flag, text, static_cast<int>(std::count(text.begin(), text.end(), ',')) + 1);
    return std::vector<double>(v.data(), v.data() + v.size());
  }
  std::string t = text;
  std::replace(t.begin(), t.end(), ':', ',');
  const Eigen::VectorXd p = ParseVector(flag, t, 3);
  if (!(p[1] > 0) || !(p[2] >= p[0]))
    throw UsageError(fmt::format("{}: '{}' must be START:STEP:STOP with STEP > 0 and STOP >= START", flag, text));
  const double n = std::floor((p[2] - p[0]) / p[1] + 1e-9) + 1;
  if (n > 10000) throw UsageError(fmt::format("{}: '{}' gives {:.0f} values; at most 10000", flag, text, n));
  std::vector<double> v;
  for (int k = 0; k < static_cast<int>(n); ++k) v.push_back(p[0] + k * p[1]);
  return v;
}

int RunCorridor(const CorridorArgs& a) {
  const VehicleParams vehicle = LoadVehicle(a.vehicle);
  const Model<double> model(vehicle, EnvironmentParams{});
  CorridorSpec spec;
  spec.airspeeds = ParseGrid("--airspeeds", a.airspeeds);
  for (double d : ParseGrid("--tilts", a.tilts)) spec.tilts.push_back(d * kDegToRad);
  if (!a.position.empty()) spec.p_NB_N = ParseVector("--position", a.position, 3);
  spec.scan_all = a.scan_all;
  try {
    spec.Validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  Progress progress(static_cast<long>(spec.airspeeds.size()), "airspeeds", a.quiet);
  spec.progress = [&](int done, int) {
    progress.Step(fmt::format("V = {:g} m/s", spec.airspeeds[static_cast<std::size_t>(done - 1)]));
  };
  const Corridor c = ComputeCorridor(model, spec);
  progress.Finish();
  WriteCorridorOutputs(a.output, c);
  if (!a.quiet) {
    std::cout << fmt::format("{}: conversion corridor, {} trims in {:.2f} s\n", c.vehicle, c.trims, c.wall_time_s);
    std::cout << "  V [m/s]  feasible delta_c [deg]      min-power: delta_c [deg]  theta [deg]  alpha [deg]  P [W]\n";
    for (const CorridorSpeed& s : c.speeds) {
      std::string intervals;
      for (const auto& [lo, hi] : s.intervals)
        intervals += fmt::format("{}{:g}-{:g}", intervals.empty() ? "" : ", ", lo * kRadToDeg, hi * kRadToDeg);
      std::string mp = "      -";
      if (const auto& t = s.min_power)
        mp = fmt::format("{:10.2f}  {:11.2f}  {:11.2f}  {:6.2f}",
                         0.5 * (t->u[model.layout().tilt(kLeft)] + t->u[model.layout().tilt(kRight)]) * kRadToDeg,
                         t->x[7] * kRadToDeg, t->alpha * kRadToDeg, t->shaft_power);
      std::cout << fmt::format("  {:7g}  {:26}  {}\n", s.airspeed, intervals.empty() ? "none" : intervals, mp);
    }
    const auto speed = [](const std::optional<double>& v) { return v ? fmt::format("{:.4f} m/s", *v) : "not reached"; };
    std::cout << fmt::format("airplane trim: stall speed {}, top speed {}\n", speed(c.stall_speed), speed(c.top_speed));
    std::cout << fmt::format("wrote {}/corridor.json and corridor.csv (`tiltrotor plot {}` draws it)\n", a.output,
                             a.output);
  }
  return 0;
}

}  // namespace

Command RegisterCorridor(CLI::App& parent) {
  auto a = std::make_shared<CorridorArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "corridor", "Conversion corridor of a winged tilt-rotor: feasible (airspeed, tilt) trims, the min-power "
                  "schedule and the stall and top speeds (VTOL_SPEC §6, docs/corridor.md)");
  cmd->add_option("--vehicle", a->vehicle, "Vehicle YAML file (with a wing and elevons)")->required();
  cmd->add_option("--airspeeds", a->airspeeds, "Airspeed grid [m/s]: START:STEP:STOP or a list; default 0:1:25");
  cmd->add_option("--tilts", a->tilts, "Collective-tilt grid [deg]: START:STEP:STOP or a list; default 0:1:95");
  cmd->add_option("--position", a->position, "Position x,y,z in NED [m] (z sets the air density); default 0,0,0");
  cmd->add_flag("--scan-all", a->scan_all,
                "Solve every grid point (finds disjoint tilt intervals; slower). Default: trace each airspeed "
                "outwards from its min-power tilt to the first infeasible tilt on each side");
  cmd->add_option("-o,--output", a->output, "Output directory (corridor.json, corridor.csv)")->required();
  cmd->add_flag("-q,--quiet", a->quiet, "No progress and no table");
  return {cmd, [a] { return RunCorridor(*a); }};
}

}  // namespace tiltrotor::cli
