// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/provenance.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <mutex>
#include <optional>

#include "tiltrotor/model/component.hpp"

namespace tiltrotor {
namespace {

using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
json Mat(const Eigen::Matrix3d& m) { return {Vec(m.row(0)), Vec(m.row(1)), Vec(m.row(2))}; }
template <typename T, typename F>
json Optional(const std::optional<T>& v, F&& to_json) {
  return v ? to_json(*v) : json(nullptr);
}
json Number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json Propeller(const PropellerParams& p) { return {{"diameter", p.diameter}, {"C_T", p.C_T}, {"C_Q", p.C_Q}}; }

json Rotor(const RotorParams& r) {
  return {{"position_B", Vec(r.position_B)}, {"k_T", r.k_T},         {"k_Q", r.k_Q},
          {"sigma", r.sigma},                {"inertia", r.inertia}, {"omega_min", r.omega_min},
          {"omega_max", r.omega_max},        {"tau_up", r.tau_up},   {"tau_down", r.tau_down},
          {"k_drag", r.k_drag},              {"propeller", Optional(r.propeller, Propeller)}};
}

json Wing(const WingParams& w) {
  return {{"area", w.area},           {"span", w.span},           {"efficiency", w.efficiency},
          {"r_ac_B", Vec(w.r_ac_B)},  {"C_L_0", w.C_L_0},         {"C_L_alpha", w.C_L_alpha},
          {"C_L_q", w.C_L_q},         {"C_L_eta", w.C_L_eta},     {"C_D_p", w.C_D_p},
          {"C_D_eta", w.C_D_eta},     {"stall_rate", w.stall_rate}, {"stall_angle", w.stall_angle},
          {"C_N_90", w.C_N_90},       {"C_m_0", w.C_m_0},         {"C_m_alpha", w.C_m_alpha},
          {"C_m_q", w.C_m_q},         {"C_m_eta", w.C_m_eta},     {"C_Y_beta", w.C_Y_beta},
          {"C_Y_p", w.C_Y_p},         {"C_Y_r", w.C_Y_r},         {"C_l_beta", w.C_l_beta},
          {"C_l_p", w.C_l_p},         {"C_l_r", w.C_l_r},         {"C_l_eta", w.C_l_eta},
          {"C_n_beta", w.C_n_beta},   {"C_n_p", w.C_n_p},         {"C_n_r", w.C_n_r},
          {"C_n_eta", w.C_n_eta}};
}

json Gear(const LandingGearParams& g) {
  json points = json::array();
  for (const Eigen::Vector3d& p : g.points_B) points.push_back(Vec(p));
  return {{"points_B", points},
          {"stiffness", g.stiffness},
          {"damping", g.damping},
          {"friction", g.friction},
          {"friction_speed", g.friction_speed}};
}

json Vehicle(const VehicleParams& v) {
  json rotors = json::array();
  for (const RotorParams& r : v.rotors) rotors.push_back(Rotor(r));
  json components = json::object();
  for (const std::string_view name : ComponentNames()) components[std::string(name)] = v.components.On(name);
  return {{"name", v.name},
          {"mass", v.mass},
          {"inertia", Mat(v.inertia)},
          {"rotors", rotors},
          {"tilt",
           {{"delta_min", v.tilt.delta_min},
            {"delta_max", v.tilt.delta_max},
            {"tau", v.tilt.tau},
            {"rate_max", v.tilt.rate_max}}},
          {"elevons", Optional(v.elevons,
                               [](const ElevonServoParams& e) -> json {
                                 return {{"eta_max", e.eta_max}, {"tau", e.tau}, {"rate_max", e.rate_max}};
                               })},
          {"wing", Optional(v.wing, Wing)},
          {"landing_gear", Optional(v.landing_gear, Gear)},
          {"aero",
           {{"area", Vec(v.aero.area)},
            {"cd", Vec(v.aero.cd)},
            {"wetted_area", Vec(v.aero.wetted_area)},
            {"reference_length", v.aero.reference_length},
            {"center_of_pressure_B", Vec(v.aero.center_of_pressure_B)}}},
          {"components", components}};
}

json Environment(const EnvironmentParams& e) {
  return {{"gravity", e.gravity},
          {"origin_altitude", e.origin_altitude},
          {"constant_atmosphere", e.constant_atmosphere},
          {"ground_altitude", Number(e.ground_altitude)}};
}

json Wind(const WindParams& w) {
  json gusts = json::array();
  for (const GustParams& g : w.gusts)
    gusts.push_back({{"t_start", g.t_start}, {"duration", g.duration}, {"amplitude_N", Vec(g.amplitude_N)}});
  return {{"constant_N", Vec(w.constant_N)},
          {"gusts", gusts},
          {"turbulence", Optional(w.turbulence, [](const TurbulenceParams& t) -> json {
             return {{"sigma", Vec(t.sigma)},
                     {"scale_length", Vec(t.scale_length)},
                     {"airspeed", Number(t.airspeed)},
                     {"sample_rate", t.sample_rate},
                     {"seed", t.seed}};
           })}};
}

json Options(const SimulationOptions& o) {
  const IntegratorOptions& i = o.integrator;
  const TerminationOptions& t = o.termination;
  return {{"duration", o.duration},
          {"input_rate", o.input_rate},
          {"output_rate", o.output_rate},
          {"ideal_actuators", o.ideal_actuators},
          {"integrator",
           {{"type", ToString(i.type)},
            {"dt", i.dt},
            {"rtol", i.rtol},
            {"atol", i.atol},
            {"dt_min", i.dt_min},
            {"linearization_rate", i.linearization_rate}}},
          {"termination",
           {{"ground_altitude", Number(t.ground_altitude)},
            {"touchdown_speed_max", t.touchdown_speed_max},
            {"max_speed", t.max_speed},
            {"max_rate", t.max_rate},
            {"max_distance", t.max_distance}}}};
}

json Control(const ClosedLoopSpec& c) {
  json options = json::object();
  for (const auto& [key, value] : c.controller.options.Resolved())
    std::visit([&options, &key](const auto& v) { options[key] = v; }, value);
  const MetricOptions& m = c.metrics;
  return {{"controller",
           {{"name", c.controller.name}, {"type", c.controller.type}, {"rate", c.controller.rate}, {"options", options}}},
          {"sensor",
           {{"noise_std", std::vector<double>(c.sensor.noise_std.begin(), c.sensor.noise_std.end())},
            {"airspeed_noise_std", c.sensor.airspeed_noise_std},
            {"delay_steps", c.sensor.delay_steps},
            {"seed", c.sensor.seed}}},
          {"mismatch",
           {{"mass_scale", c.mismatch.mass_scale},
            {"inertia_scale", c.mismatch.inertia_scale},
            {"thrust_coefficient_scale", c.mismatch.thrust_coefficient_scale}}},
          {"model", Optional(c.model, Vehicle)},
          {"metrics",
           {{"settle_position", m.settle_position},
            {"settle_yaw", m.settle_yaw},
            {"stable_position", m.stable_position},
            {"stable_rate", m.stable_rate},
            {"stable_attitude", m.stable_attitude},
            {"final_window", m.final_window}}},
          {"evaluate_with", c.evaluate_with}};
}

std::mutex& CommandLineMutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& CommandLineStorage() {
  static std::vector<std::string> arguments;
  return arguments;
}

}  // namespace

const std::string& BuildId() {
  static const std::string id = TILTROTOR_BUILD_ID;
  return id;
}
const std::string& Version() {
  static const std::string v = TILTROTOR_VERSION;
  return v;
}
const std::string& GitCommit() {
  static const std::string c = TILTROTOR_GIT_COMMIT;
  return c;
}

void SetCommandLine(std::vector<std::string> arguments) {
  const std::lock_guard lock(CommandLineMutex());
  CommandLineStorage() = std::move(arguments);
}
std::vector<std::string> CommandLine() {
  const std::lock_guard lock(CommandLineMutex());
  return CommandLineStorage();
}

json ProvenanceJson() {
  std::error_code ec;
  const std::filesystem::path cwd = std::filesystem::current_path(ec);
  return {{"tiltrotor", {{"version", Version()}, {"build", BuildId()}, {"git_commit", GitCommit()}}},
          {"command_line", CommandLine()},
          {"working_directory", ec ? json(nullptr) : json(cwd.string())}};
}

std::string ProvenanceMarkdown(const json& p) {
  std::string command;
  for (const json& a : p.at("command_line")) {
    const std::string arg = a.get<std::string>();
    const bool plain = !arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                                             "_-+=.,/:@%") == std::string::npos;
    if (!command.empty()) command += ' ';
    if (plain) {
      command += arg;
    } else {  // single-quoted for a POSIX shell
      command += '\'';
      for (const char c : arg) command += c == '\'' ? std::string("'\\''") : std::string(1, c);
      command += '\'';
    }
  }
  const json& t = p.at("tiltrotor");
  const json& dir = p.at("working_directory");
  return fmt::format("\n---\nWritten by tiltrotor {} (commit {}; build {}){}{}\n", t.at("version").get<std::string>(),
                     t.at("git_commit").get<std::string>(), t.at("build").get<std::string>(),
                     dir.is_string() ? " in `" + dir.get<std::string>() + "`" : "",
                     command.empty() ? "." : ": `" + command + "`");
}

json ScenarioConfigurationJson(const Scenario& s) {
  json initial = {{"x0", std::vector<double>(s.initial.x0.begin(), s.initial.x0.end())},
                  {"actuators", s.initial.actuators
                                    ? json(std::vector<double>(s.initial.actuators->begin(), s.initial.actuators->end()))
                                    : json(nullptr)}};
  json files = json::array();
  for (const SourceFile& f : s.sources) files.push_back({{"path", f.path}, {"text", f.text}});
  return {{"units", "SI (m, kg, s, rad, N); keys are the C++ field names (docs/outputs.md)"},
          {"name", s.name},
          {"description", s.description},
          {"vehicle", Vehicle(s.vehicle)},
          {"environment", Environment(s.environment)},
          {"wind", Wind(s.wind)},
          {"initial", initial},
          {"options", Options(s.options)},
          {"control", s.control ? Control(*s.control) : json(nullptr)},
          {"files", files}};
}

json ScenarioProvenanceJson(const Scenario& scenario) {
  json p = ProvenanceJson();
  p["configuration"] = ScenarioConfigurationJson(scenario);
  return p;
}

}  // namespace tiltrotor
