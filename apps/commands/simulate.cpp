// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor simulate`: a scenario file, or a constant input from the command line.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "progress.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/control/scenario.hpp"

namespace tiltrotor::cli {
namespace {

struct SimulateArgs {
  std::string scenario, vehicle, state, input, wind, output_dir, integrator;
  std::optional<double> duration, dt, rtol, atol, output_rate, input_rate, ground_altitude, linearization_rate;
  bool ideal = false;
  bool quiet = false;
};

/// The command-line flag of a SimulationOptions field (ParameterError::field()) and its value, if it
/// was given; an error about a field that was not given is about a count the flags changed, and
/// then names --duration (or --integrator, which switches the counted quantity).
std::optional<std::string> FlagOf(const SimulateArgs& a, const std::string& field) {
  const std::pair<const char*, std::optional<double>> flags[] = {
      {"duration", a.duration},       {"input_rate", a.input_rate},
      {"output_rate", a.output_rate}, {"integrator.dt", a.dt},
      {"integrator.rtol", a.rtol},    {"integrator.atol", a.atol},
      {"integrator.linearization_rate", a.linearization_rate}, {"termination.ground_altitude", a.ground_altitude}};
  const auto given = [&](const char* name) -> std::optional<double> {
    for (const auto& [f, v] : flags)
      if (name == std::string_view(f)) return v;
    return std::nullopt;
  };
  const auto flag = [](std::string name) {
    name = name.substr(name.find('.') + 1);  // integrator.dt -> dt
    std::replace(name.begin(), name.end(), '_', '-');
    return "--" + name;
  };
  if (const auto v = given(field.c_str())) return fmt::format("{} {:g}", flag(field), *v);
  if (a.duration) return fmt::format("--duration {:g}", *a.duration);
  if (!a.integrator.empty()) return "--integrator " + a.integrator;
  return std::nullopt;
}

int RunSimulate(const SimulateArgs& a) {
  Scenario sc;
  if (!a.scenario.empty()) {
    if (!a.vehicle.empty() || !a.state.empty() || !a.input.empty())
      throw UsageError("simulate: give either SCENARIO.yaml or --vehicle/--state/--input, not both");
    sc = LoadScenario(a.scenario);
  } else {
    if (a.vehicle.empty() || a.state.empty() || a.input.empty() || !a.duration)
      throw UsageError("simulate: without a scenario file, --vehicle, --state, --input and --duration are required");
    sc.name = "cli";
    sc.vehicle = LoadVehicle(a.vehicle);
    sc.initial.x0 = ParseVector("--state", a.state, 12);
    sc.inputs = InputSchedule::Constant(ParseInputs("--input", a.input, ActuatorLayout(sc.vehicle)));
  }
  SimulationOptions& o = sc.options;
  if (a.duration) o.duration = *a.duration;
  if (!a.integrator.empty()) o.integrator.type = IntegratorTypeFromName(a.integrator);
  if (a.linearization_rate) o.integrator.linearization_rate = *a.linearization_rate;
  if (a.dt) o.integrator.dt = *a.dt;
  if (a.rtol) o.integrator.rtol = *a.rtol;
  if (a.atol) o.integrator.atol = *a.atol;
  if (a.output_rate) o.output_rate = *a.output_rate;
  if (a.input_rate) o.input_rate = *a.input_rate;
  if (a.ground_altitude) o.termination.ground_altitude = *a.ground_altitude;
  if (a.ideal) o.ideal_actuators = true;
  if (!a.wind.empty()) sc.wind.constant_N = ParseVector("--wind", a.wind, 3);
  try {
    o.Validate();
  } catch (const ParameterError& e) {
    const std::optional<std::string> flag = FlagOf(a, e.field());
    throw UsageError(fmt::format("simulate: {}{}", flag ? *flag + ": " : "", e.what()));
  }
  if (sc.control && a.input_rate)
    throw UsageError("simulate: --input-rate does not apply to a closed-loop scenario (the controller's rate_hz is the "
                     "command rate)");
  CheckOutputDirectory(a.output_dir);
  // Ctrl-C or SIGTERM ends the run after its current step and writes what was computed (status
  // interrupted, exit 1); a second signal kills at once.
  for (const int sig : {SIGINT, SIGTERM})
    std::signal(sig, [](int s) {
      RequestInterrupt();
      std::signal(s, SIG_DFL);
    });
  // A run that takes more than a second shows its progress in seconds of flight (stderr).
  Progress progress(static_cast<long>(std::ceil(o.duration)), "s of flight", a.quiet);
  o.progress = [&progress](double t) { progress.Set(static_cast<long>(t), fmt::format("t = {:.1f} s", t)); };
  const ScenarioResult result = RunScenario(sc);
  if (progress.shown()) {
    progress.Set(static_cast<long>(result.simulation.t_final), fmt::format("t = {:.1f} s", result.simulation.t_final));
    progress.Finish();
  }
  const SimulationResult& r = result.simulation;
  WriteScenarioOutputs(a.output_dir, result, ScenarioDescriptionJson(sc));
  if (!a.quiet) {
    std::cout << fmt::format("{}: {}\n", ToString(r.status), r.reason);
    if (const auto& c = result.closed_loop) {
      const FlightMetrics& m = c->metrics;
      std::cout << fmt::format("controller {}: {}; rms position error {:.3g} m, max {:.3g} m, settle time {}\n",
                               c->controller, m.stable ? "stable" : "NOT stable: " + m.unstable_reason,
                               m.rms_position_error_m, m.max_position_error_m,
                               std::isfinite(m.settle_time_s) ? fmt::format("{:.3g} s", m.settle_time_s) : "never");
      if (c->reference_delay > 0)
        std::cout << fmt::format("the reference was held back by {:.3g} s (the controller's reference governor, a "
                                 "land leg's wait over the point)\n",
                                 c->reference_delay);
      else if (c->reference_delay < 0)
        std::cout << fmt::format("the controller ran the reference ahead by {:.3g} s (its path follower)\n",
                                 -c->reference_delay);
      if (const auto& mission = c->mission) {
        using Leg = MissionLeg::Type;
        double energy = 0;
        for (const LegMetrics& l : mission->legs) energy += l.energy_J;
        const std::string landing =
            std::isnan(mission->landing_error_m)
                ? fmt::format("did not land (at the end {:.3g} m up{})", -r.samples.back().x[2],
                              mission->legs.back().t_end > r.samples.back().t
                                  ? fmt::format("; the mission ends at t = {:.4g} s, after the run: raise duration_s",
                                                mission->legs.back().t_end)
                                  : "")
                : fmt::format("landed {:.3g} m from the point{}", mission->landing_error_m,
                              std::isnan(mission->touchdown_speed_m_s)
                                  ? ""
                                  : fmt::format(" at {:.3g} m/s", mission->touchdown_speed_m_s));
        // What the mission has: a hover-only one has no transition, stall margin or cruise to report.
        const double forward = mission->MaxAltitudeLoss(Leg::kTransition),
                     back = mission->MaxAltitudeLoss(Leg::kBackTransition);
        const auto loss = [](double l) { return std::isnan(l) ? std::string("–") : fmt::format("{:.3g} m", l); };
        const std::string transitions =
            std::isnan(forward) && std::isnan(back)
                ? "no transitions"
                : fmt::format("transitions lose {} (forward) and {} (back)", loss(forward), loss(back));
        const double margin = mission->MinForwardFlightStallMargin(), per_km = mission->EnergyPerKm(Leg::kCruise);
        std::cout << fmt::format(
            "mission: {}{}; {}, {}; shaft energy {:.3g} kJ{}\n", transitions,
            std::isnan(margin) ? "" : fmt::format(", least stall margin {:.3g} deg", margin), landing,
            c->disarm_time ? fmt::format("disarmed at {:.4g} s", *c->disarm_time) : "not disarmed", energy / 1000,
            std::isnan(per_km) ? "" : fmt::format(" (cruise {:.3g} kJ/km)", per_km / 1000));
      }
    }
    std::cout << fmt::format("wrote {}/trajectory.csv ({} samples), trajectory.mat and summary.json\n", a.output_dir,
                             r.samples.size());
  }
  return r.status == SimStatus::kCompleted ? 0 : 1;
}

}  // namespace

Command RegisterSimulate(CLI::App& parent) {
  auto a = std::make_shared<SimulateArgs>();
  CLI::App* sim = parent.add_subcommand("simulate", "Simulate a scenario file, or a constant input from the command line");
  sim->add_option("scenario", a->scenario, "Scenario YAML file (see docs/simulate.md)");
  sim->add_option("-o,--output", a->output_dir, "Output directory (trajectory.csv, trajectory.mat, summary.json)")->required();
  sim->add_option("--vehicle", a->vehicle, "Vehicle YAML file (quick run without a scenario)");
  sim->add_option("--state", a->state,
                  "Initial state: 12 comma-separated numbers x,y,z,u,v,w,phi,theta,psi,p,q,r (SI, rad)");
  sim->add_option("--input", a->input, "Constant input, one value per actuator channel: omega_l,omega_r,omega_b,delta_l,delta_r[,eta_l,eta_r] (rad/s, rad)");
  sim->add_option("--duration", a->duration, "Duration [s]");
  sim->add_option("--integrator", a->integrator,
                  "rk4 (fixed step, the default), heun (fixed step, 2nd order, half the cost), dopri5 (adaptive) or "
                  "successive-linearization (exponential Euler)")
      ->check(CLI::IsMember(std::vector<std::string>(IntegratorTypeNames().begin(), IntegratorTypeNames().end())));
  sim->add_option("--dt", a->dt, "RK4/Heun step / DOPRI initial step [s]");
  sim->add_option("--rtol", a->rtol, "DOPRI relative tolerance");
  sim->add_option("--atol", a->atol, "DOPRI absolute tolerance");
  sim->add_option("--linearization-rate", a->linearization_rate, "Successive-linearization rate 1/T [Hz]");
  sim->add_option("--output-rate", a->output_rate, "Logged sample rate [Hz]");
  sim->add_option("--input-rate", a->input_rate, "Command update (ZOH) rate [Hz]");
  sim->add_option("--ground-altitude", a->ground_altitude, "End the run when the altitude -z falls below this [m]");
  sim->add_option("--wind", a->wind, "Constant wind wx,wy,wz in NED [m/s]");
  sim->add_flag("--ideal-actuators", a->ideal, "Actual actuator positions = commanded (jump rule at updates)");
  sim->add_flag("-q,--quiet", a->quiet, "Print nothing on success");
  return {sim, [a] { return RunSimulate(*a); }};
}

}  // namespace tiltrotor::cli
