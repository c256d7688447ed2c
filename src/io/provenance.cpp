// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/provenance.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "tiltrotor/model/component.hpp"

namespace tiltrotor {
namespace {

using nlohmann::json;

// ---- the vehicle, both ways: one field list per struct (Fields), a writer and a reader ----------

template <typename V> void Fields(PropellerParams& p, V&& f) {
  f("diameter", p.diameter), f("C_T", p.C_T), f("C_Q", p.C_Q);
}
template <typename V> void Fields(RotorParams& r, V&& f) {
  f("position_B", r.position_B), f("k_T", r.k_T), f("k_Q", r.k_Q), f("sigma", r.sigma), f("inertia", r.inertia);
  f("omega_min", r.omega_min), f("omega_max", r.omega_max), f("tau_up", r.tau_up), f("tau_down", r.tau_down);
  f("k_drag", r.k_drag), f("propeller", r.propeller);
}
template <typename V> void Fields(TiltServoParams& t, V&& f) {
  f("delta_min", t.delta_min), f("delta_max", t.delta_max), f("tau", t.tau), f("rate_max", t.rate_max);
}
template <typename V> void Fields(ElevonServoParams& e, V&& f) {
  f("eta_max", e.eta_max), f("tau", e.tau), f("rate_max", e.rate_max);
}
template <typename V> void Fields(WingParams& w, V&& f) {
  f("area", w.area), f("span", w.span), f("efficiency", w.efficiency), f("r_ac_B", w.r_ac_B);
  f("C_L_0", w.C_L_0), f("C_L_alpha", w.C_L_alpha), f("C_L_q", w.C_L_q), f("C_L_eta", w.C_L_eta);
  f("C_D_p", w.C_D_p), f("C_D_eta", w.C_D_eta), f("stall_rate", w.stall_rate), f("stall_angle", w.stall_angle);
  f("C_N_90", w.C_N_90), f("C_m_0", w.C_m_0), f("C_m_alpha", w.C_m_alpha), f("C_m_q", w.C_m_q);
  f("C_m_eta", w.C_m_eta), f("C_Y_beta", w.C_Y_beta), f("C_Y_p", w.C_Y_p), f("C_Y_r", w.C_Y_r);
  f("C_l_beta", w.C_l_beta), f("C_l_p", w.C_l_p), f("C_l_r", w.C_l_r), f("C_l_eta", w.C_l_eta);
  f("C_n_beta", w.C_n_beta), f("C_n_p", w.C_n_p), f("C_n_r", w.C_n_r), f("C_n_eta", w.C_n_eta);
}
template <typename V> void Fields(LandingGearParams& g, V&& f) {
  f("points_B", g.points_B), f("stiffness", g.stiffness), f("damping", g.damping), f("friction", g.friction);
  f("friction_speed", g.friction_speed);
}
template <typename V> void Fields(AeroParams& a, V&& f) {
  f("area", a.area), f("cd", a.cd), f("wetted_area", a.wetted_area), f("reference_length", a.reference_length);
  f("center_of_pressure_B", a.center_of_pressure_B);
}
template <typename V> void Fields(VehicleParams& v, V&& f) {
  f("name", v.name), f("mass", v.mass), f("inertia", v.inertia), f("rotors", v.rotors), f("tilt", v.tilt);
  f("elevons", v.elevons), f("wing", v.wing), f("landing_gear", v.landing_gear), f("aero", v.aero);
  f("components", v.components);
}

// The rest of a scenario (written only: provenance).
template <typename V> void Fields(EnvironmentParams& e, V&& f) {
  f("gravity", e.gravity), f("origin_altitude", e.origin_altitude), f("constant_atmosphere", e.constant_atmosphere);
  f("ground_altitude", e.ground_altitude);
}
template <typename V> void Fields(GustParams& g, V&& f) {
  f("t_start", g.t_start), f("duration", g.duration), f("amplitude_N", g.amplitude_N);
}
template <typename V> void Fields(TurbulenceParams& t, V&& f) {
  f("sigma", t.sigma), f("scale_length", t.scale_length), f("airspeed", t.airspeed), f("sample_rate", t.sample_rate);
  f("seed", t.seed);
}
template <typename V> void Fields(WindParams& w, V&& f) {
  f("constant_N", w.constant_N), f("gusts", w.gusts), f("turbulence", w.turbulence);
}
template <typename V> void Fields(InitialConditions& i, V&& f) { f("x0", i.x0), f("actuators", i.actuators); }
template <typename V> void Fields(IntegratorOptions& i, V&& f) {
  f("type", i.type), f("dt", i.dt), f("rtol", i.rtol), f("atol", i.atol), f("dt_min", i.dt_min);
  f("linearization_rate", i.linearization_rate);
}
template <typename V> void Fields(TerminationOptions& t, V&& f) {
  f("ground_altitude", t.ground_altitude), f("touchdown_speed_max", t.touchdown_speed_max);
  f("max_speed", t.max_speed), f("max_rate", t.max_rate), f("max_distance", t.max_distance);
}
template <typename V> void Fields(SimulationOptions& o, V&& f) {
  f("duration", o.duration), f("input_rate", o.input_rate), f("output_rate", o.output_rate);
  f("ideal_actuators", o.ideal_actuators), f("integrator", o.integrator), f("termination", o.termination);
}
template <typename V> void Fields(SensorParams& p, V&& f) {
  f("noise_std", p.noise_std), f("airspeed_noise_std", p.airspeed_noise_std), f("delay_steps", p.delay_steps);
  f("seed", p.seed);
}
template <typename V> void Fields(ModelMismatch& m, V&& f) {
  f("mass_scale", m.mass_scale), f("inertia_scale", m.inertia_scale);
  f("thrust_coefficient_scale", m.thrust_coefficient_scale), f("lift_coefficient_scale", m.lift_coefficient_scale);
}
template <typename V> void Fields(MetricOptions& m, V&& f) {
  f("settle_position", m.settle_position), f("settle_yaw", m.settle_yaw), f("stable_position", m.stable_position);
  f("stable_rate", m.stable_rate), f("stable_attitude", m.stable_attitude), f("final_window", m.final_window);
}
template <typename V> void Fields(SourceFile& s, V&& f) { f("path", s.path), f("text", s.text); }

template <typename T> constexpr bool kHasFields = requires(T& t) { Fields(t, [](const char*, auto&) {}); };
template <typename T> struct IsOptional : std::false_type {};
template <typename T> struct IsOptional<std::optional<T>> : std::true_type {};

template <typename T> json ToJson(const T& x) {
  if constexpr (kHasFields<T>) {
    json j = json::object();
    Fields(const_cast<T&>(x), [&j](const char* name, const auto& field) { j[name] = ToJson(field); });
    return j;
  } else if constexpr (IsOptional<T>::value) {
    return x ? ToJson(*x) : json(nullptr);
  } else if constexpr (std::is_same_v<T, IntegratorType>) {
    return ToString(x);
  } else if constexpr (std::is_same_v<T, ComponentSwitches>) {
    json j = json::object();
    for (const std::string_view name : ComponentNames()) j[std::string(name)] = x.On(name);
    return j;
  } else if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>) {
    if constexpr (T::ColsAtCompileTime == 1) return std::vector<double>(x.data(), x.data() + x.size());
    else {
      json rows = json::array();
      for (Eigen::Index r = 0; r < x.rows(); ++r) rows.push_back(ToJson(Eigen::Vector3d(x.row(r).transpose())));
      return rows;
    }
  } else if constexpr (requires { x.begin(); } && !std::is_same_v<T, std::string>) {
    json a = json::array();
    for (const auto& e : x) a.push_back(ToJson(e));
    return a;
  } else {
    return x;
  }
}

template <typename T> void FromJson(const json& j, T& x) {
  if constexpr (kHasFields<T>) {
    Fields(x, [&j](const char* name, auto& field) { FromJson(j.at(name), field); });
  } else if constexpr (IsOptional<T>::value) {
    if (j.is_null()) {
      x.reset();
    } else {
      x.emplace();
      FromJson(j, *x);
    }
  } else if constexpr (std::is_same_v<T, ComponentSwitches>) {
    for (const auto& item : j.items()) x.Set(item.key(), item.value().template get<bool>());
  } else if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>) {
    if constexpr (T::ColsAtCompileTime == 1) {
      for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = j.at(static_cast<std::size_t>(i)).template get<double>();
    } else {
      for (Eigen::Index r = 0; r < x.rows(); ++r)
        for (Eigen::Index c = 0; c < x.cols(); ++c)
          x(r, c) = j.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).template get<double>();
    }
  } else if constexpr (requires { x.push_back(*x.begin()); } && !std::is_same_v<T, std::string>) {
    x.clear();
    for (const json& e : j) FromJson(e, x.emplace_back());
  } else if constexpr (requires { x.begin(); } && !std::is_same_v<T, std::string>) {  // std::array
    if (j.size() != x.size()) throw std::invalid_argument(fmt::format("expected {} elements, got {}", x.size(), j.size()));
    std::size_t i = 0;
    for (auto& e : x) FromJson(j.at(i++), e);
  } else {
    x = j.template get<T>();
  }
}


/// The closed loop, with the controller's nominal model (the scenario's, recorded here as before it
/// was the closed loop's own).
json Control(const ClosedLoopSpec& c, const std::optional<VehicleParams>& model) {
  json options = json::object();
  for (const auto& [key, value] : c.controller.options.Resolved())
    std::visit([&options, &key](const auto& v) { options[key] = v; }, value);
  return {{"controller",
           {{"name", c.controller.name}, {"type", c.controller.type}, {"rate", c.controller.rate}, {"options", options}}},
          {"sensor", ToJson(c.sensor)},
          {"mismatch", ToJson(c.mismatch)},
          {"model", ToJson(model)},
          {"metrics", ToJson(c.metrics)},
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

json VehicleJson(const VehicleParams& vehicle) { return ToJson(vehicle); }

VehicleParams VehicleFromJson(const json& j) {
  VehicleParams v;
  try {
    FromJson(j, v);
  } catch (const json::exception& e) {
    throw std::invalid_argument(fmt::format("VehicleFromJson: not a vehicle's JSON (VehicleJson): {}", e.what()));
  }
  v.Validate();
  return v;
}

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
  return {{"units", "SI (m, kg, s, rad, N); keys are the C++ field names (docs/simulate.md, Provenance)"},
          {"name", s.name},
          {"description", s.description},
          {"vehicle", ToJson(s.vehicle)},
          {"environment", ToJson(s.environment)},
          {"wind", ToJson(s.wind)},
          {"initial", ToJson(s.initial)},
          {"options", ToJson(s.options)},
          {"control", s.control ? Control(*s.control, s.nominal_vehicle) : json(nullptr)},
          {"files", ToJson(s.sources)}};
}

json ScenarioProvenanceJson(const Scenario& scenario) {
  json p = ProvenanceJson();
  p["configuration"] = ScenarioConfigurationJson(scenario);
  return p;
}

}  // namespace tiltrotor
