// SPDX-License-Identifier: GPL-3.0-or-later
// Campaign files: loading and validation, the parameter-path table, seeds and sampling.
#include <fmt/format.h>

#include <algorithm>
#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/io/config.hpp"
#include "schema_builder.hpp"
#include "yaml_reader.hpp"

namespace tiltrotor {
namespace {

/// How a parameter path changes a scenario: `apply(run, base, value)`.
struct ParameterPath {
  ParameterPathInfo info;
  bool positive;      ///< the value must be > 0 (scales, mass)
  bool closed_loop;   ///< needs a `control:` section in the base scenario
  std::function<void(Scenario&, const Scenario&, double)> apply;
};

void ShiftCom(Scenario& s, const Scenario& base, int axis, double d) {
  // The CoM moves by d along body axis `axis`: every point's position relative to the CoM moves by −d.
  // (Applied relative to the base, so x, y and z offsets compose.)
  for (int i = 0; i < 3; ++i) {
    s.vehicle.rotors[i].position_B[axis] = base.vehicle.rotors[i].position_B[axis] - d;
  }
  s.vehicle.aero.center_of_pressure_B[axis] = base.vehicle.aero.center_of_pressure_B[axis] - d;
  if (s.vehicle.wing && base.vehicle.wing)
    s.vehicle.wing->r_ac_B[axis] = base.vehicle.wing->r_ac_B[axis] - d;
}

/// Rotor i's thrust (resp. torque) law = the base's × v: k_T, or every C_T of a propeller.
void ScaleRotorLaw(Scenario& s, const Scenario& base, double v, bool thrust) {
  for (int i = 0; i < 3; ++i) {
    RotorParams& r = s.vehicle.rotors[i];
    const RotorParams& b = base.vehicle.rotors[i];
    (thrust ? r.k_T : r.k_Q) = thrust ? b.k_T : b.k_Q;
    if (r.propeller && b.propeller) (thrust ? r.propeller->C_T : r.propeller->C_Q) = thrust ? b.propeller->C_T : b.propeller->C_Q;
    thrust ? r.ScaleThrust(v) : r.ScaleTorque(v);
  }
}

const std::vector<ParameterPath>& Paths() {
  static const std::vector<ParameterPath> paths = [] {
    std::vector<ParameterPath> p;
    const auto add = [&](std::string_view path, std::string_view desc, bool positive, bool closed,
                         std::function<void(Scenario&, const Scenario&, double)> f) {
      p.push_back({{path, desc}, positive, closed, std::move(f)});
    };
    add("vehicle.mass_kg", "plant mass [kg] (replaces the base value)", true,
        false, [](Scenario& s, const Scenario&, double v) { s.vehicle.mass = v; });
    add("vehicle.mass_scale", "plant mass = base mass x value", true, false,
        [](Scenario& s, const Scenario& b, double v) { s.vehicle.mass = b.vehicle.mass * v; });
    add("vehicle.inertia_scale", "plant inertia matrix = base inertia x value", true, false,
        [](Scenario& s, const Scenario& b, double v) { s.vehicle.inertia = b.vehicle.inertia * v; });
    add("vehicle.kT_scale", "every rotor's thrust law = base x value (k_T, or a propeller's C_T(J))", true, false,
        [](Scenario& s, const Scenario& b, double v) { ScaleRotorLaw(s, b, v, true); });
    add("vehicle.kQ_scale", "every rotor's drag-torque law = base x value (k_Q, or a propeller's C_Q(J))", true, false,
        [](Scenario& s, const Scenario& b, double v) { ScaleRotorLaw(s, b, v, false); });
    static const std::string rotor_paths[3] = {"vehicle.rotors.left.kT_scale", "vehicle.rotors.right.kT_scale",
                                               "vehicle.rotors.back.kT_scale"};
    for (int i = 0; i < 3; ++i)
      add(rotor_paths[i], "this rotor's thrust law x value (after vehicle.kT_scale)", true, false,
          [i](Scenario& s, const Scenario&, double v) { s.vehicle.rotors[i].ScaleThrust(v); });
    static const std::string com_paths[3] = {"vehicle.com_offset_m.x", "vehicle.com_offset_m.y",
                                             "vehicle.com_offset_m.z"};
    for (int a = 0; a < 3; ++a)
      add(com_paths[a], "CoM displacement along this body axis [m]: rotor positions, the centre of pressure and the wing's r_ac move by -value",
          false, false, [a](Scenario& s, const Scenario& b, double v) { ShiftCom(s, b, a, v); });
    static const std::string wind_paths[3] = {"wind.constant_m_s.x", "wind.constant_m_s.y", "wind.constant_m_s.z"};
    for (int a = 0; a < 3; ++a)
      add(wind_paths[a], "mean wind, this NED component [m/s] (replaces the base value)", false, false,
          [a](Scenario& s, const Scenario&, double v) { s.wind.constant_N[a] = v; });
    struct State {
      const char* path;
      int index;
      double to_si;
      const char* desc;
    };
    static const State states[] = {
        {"initial_state.x", 0, 1, "initial north position [m]"},
        {"initial_state.y", 1, 1, "initial east position [m]"},
        {"initial_state.z", 2, 1, "initial down position [m]"},
        {"initial_state.u", 3, 1, "initial body velocity u [m/s]"},
        {"initial_state.v", 4, 1, "initial body velocity v [m/s]"},
        {"initial_state.w", 5, 1, "initial body velocity w [m/s]"},
        {"initial_state.phi_deg", 6, kDegToRad, "initial roll [deg]"},
        {"initial_state.theta_deg", 7, kDegToRad, "initial pitch [deg]"},
        {"initial_state.psi_deg", 8, kDegToRad, "initial yaw [deg]"},
        {"initial_state.p_deg_s", 9, kDegToRad, "initial roll rate [deg/s]"},
        {"initial_state.q_deg_s", 10, kDegToRad, "initial pitch rate [deg/s]"},
        {"initial_state.r_deg_s", 11, kDegToRad, "initial yaw rate [deg/s]"},
    };
    for (const State& st : states)
      add(st.path, st.desc, false, false,
          [st](Scenario& s, const Scenario&, double v) { s.initial.x0[st.index] = v * st.to_si; });
    add("control.model_mismatch.mass_scale", "controller's model mass = nominal x value", true, true,
        [](Scenario& s, const Scenario&, double v) { s.control->mismatch.mass_scale = v; });
    add("control.model_mismatch.inertia_scale", "controller's model inertia = nominal x value", true, true,
        [](Scenario& s, const Scenario&, double v) { s.control->mismatch.inertia_scale = v; });
    add("control.model_mismatch.thrust_coefficient_scale", "controller's model thrust law (k_T or C_T(J)) = nominal x value", true, true,
        [](Scenario& s, const Scenario&, double v) { s.control->mismatch.thrust_coefficient_scale = v; });
    return p;
  }();
  return paths;
}

/// Settings that exist but are not numbers (a clear message instead of "unknown path").
constexpr std::string_view kNonNumericPrefixes[] = {
    "name", "description", "vehicle.name", "vehicle.components", "integrator.type", "actuators.ideal",
    "control.controller", "control.reference", "inputs", "base", "environment.atmosphere"};

const ParameterPath* FindPath(std::string_view path) {
  for (const ParameterPath& p : Paths())
    if (p.info.path == path) return &p;
  return nullptr;
}

constexpr MetricInfo kMetrics[] = {
    {"t_final_s", false, false, "time the run ended [s]"},
    {"final_distance_m", false, false, "distance between the initial and the final position [m]"},
    {"stable", true, true, "FlightMetrics::stable (1/0)"},
    {"settle_time_s", true, false, "settling time [s] (NaN: never settles)"},
    {"overshoot_m", true, false, "overshoot [m]"},
    {"rms_position_error_m", true, false, "RMS position error [m]"},
    {"max_position_error_m", true, false, "largest position error [m]"},
    {"final_position_error_m", true, false, "final position error [m]"},
    {"rms_yaw_error_deg", true, false, "RMS heading error [deg]"},
    {"max_attitude_deg", true, false, "largest |roll| or |pitch| [deg]"},
    {"saturation_fraction", true, false, "fraction of control updates that saturated"},
    {"max_saturation", true, false, "largest fraction of a command that was cut"},
    {"control_effort", true, false, "normalised RMS command deviation"},
    {"command_variation_per_s", true, false, "normalised command total variation per second"},
    {"energy_J", true, false, "rotor shaft energy [J]"},
};

const MetricInfo* FindMetric(std::string_view name) {
  for (const MetricInfo& m : kMetrics)
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<std::string_view> MetricNames() {
  std::vector<std::string_view> n;
  for (const MetricInfo& m : kMetrics) n.push_back(m.name);
  return n;
}

constexpr std::string_view kCampaignKeys[] = {"name", "description", "base", "runs", "seed",
                                              "parameters", "metrics", "pass", "worst_by"};
constexpr std::string_view kDistKeys[] = {"dist", "low", "high", "mean", "sigma", "values", "count"};
constexpr std::string_view kDistNames[] = {"uniform", "normal", "log-uniform", "choice", "grid"};
constexpr std::string_view kCriterionKeys[] = {"min", "max"};

double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

Distribution ReadDistribution(const YamlValue& v, const ParameterPath& path) {
  Distribution d;
  const NumberSpec any{Sign::kAny, "a number"};
  if (v.IsScalar()) {
    d.kind = Distribution::Kind::kFixed;
    d.a = v.Number(any);
    if (path.positive && !(d.a > 0)) throw v.Error(fmt::format("value {} must be > 0 for this path", v.Text()));
    return d;
  }
  if (!v.IsMap()) v.FailType("a list", "a number or a distribution {dist: uniform|normal|log-uniform|choice|grid, ...}");
  const YamlMap m = v.Map(kDistKeys);
  const YamlValue dist = m.Require("dist", "a distribution name");
  const std::size_t kind = dist.Choice(kDistNames, "distribution");
  // Which keys each distribution takes; any other key given is an error at that key.
  static const std::vector<std::vector<std::string_view>> allowed = {
      {"low", "high"}, {"mean", "sigma", "low", "high"}, {"low", "high"}, {"values"}, {"values", "low", "high", "count"}};
  for (const std::string_view key : kDistKeys) {
    if (key == "dist") continue;
    const auto given = m.Find(key);
    if (given && std::find(allowed[kind].begin(), allowed[kind].end(), key) == allowed[kind].end())
      throw given->Error(fmt::format("'{}' does not apply to dist {} (its keys: {})", key, kDistNames[kind],
                                     fmt::join(allowed[kind], ", ")));
  }
  const auto positive_support = [&](double low, const YamlValue& at) {
    if (path.positive && !(low > 0))
      throw at.Error(fmt::format("the distribution can draw values <= 0 (low {}), but {} must be > 0", low,
                                 path.info.path));
  };
  switch (kind) {
    case 0:
    case 2: {
      d.kind = kind == 0 ? Distribution::Kind::kUniform : Distribution::Kind::kLogUniform;
      d.a = RequireNumber(m, "low", any);
      d.b = RequireNumber(m, "high", any);
      if (d.a > d.b) throw m.Find("low")->Error(fmt::format("low {} > high {}", d.a, d.b));
      if (kind == 2 && !(d.a > 0)) throw m.Find("low")->Error(fmt::format("value {} must be > 0 for log-uniform", d.a));
      positive_support(d.a, *m.Find("low"));
      break;
    }
    case 1: {
      d.kind = Distribution::Kind::kNormal;
      d.a = RequireNumber(m, "mean", any);
      d.b = RequireNumber(m, "sigma", {Sign::kNonNegative, "a standard deviation sigma >= 0"});
      if (const auto l = m.Find("low")) d.low = l->Number(any);
      if (const auto h = m.Find("high")) d.high = h->Number(any);
      if (d.low && d.high && *d.low >= *d.high)
        throw m.Find("low")->Error(fmt::format("low {} >= high {}", *d.low, *d.high));
      if (d.b == 0) {
        if ((d.low && d.a < *d.low) || (d.high && d.a > *d.high))
          throw m.Find("mean")->Error("sigma is 0 and the mean lies outside [low, high]");
      } else {
        const double pl = d.low ? Phi((*d.low - d.a) / d.b) : 0.0, ph = d.high ? Phi((*d.high - d.a) / d.b) : 1.0;
        if (!(ph - pl > 1e-12))
          throw m.self().Error(fmt::format("[low, high] holds probability {:.3g} of the normal distribution", ph - pl));
      }
      if (path.positive) {
        if (!d.low && d.b > 0)
          throw m.Require("sigma", "").Error(fmt::format(
              "an untruncated normal can draw values <= 0, but {} must be > 0: give low: (> 0)", path.info.path));
        if (d.low) positive_support(*d.low, *m.Find("low"));
        if (!d.low && !(d.a > 0)) positive_support(d.a, *m.Find("mean"));
      }
      break;
    }
    case 3:
    case 4: {
      d.kind = kind == 3 ? Distribution::Kind::kChoice : Distribution::Kind::kGrid;
      if (const auto vals = m.Find("values")) {
        if (m.Find("low") || m.Find("high") || m.Find("count"))
          throw vals->Error("give either values: or low:, high:, count:");
        d.values = vals->Numbers(any, 1);
        for (std::size_t i = 0; i < d.values.size(); ++i)
          if (path.positive && !(d.values[i] > 0))
            throw vals->Error(fmt::format("value {} must be > 0 for {}", d.values[i], path.info.path));
      } else if (kind == 4) {
        const double low = RequireNumber(m, "low", any), high = RequireNumber(m, "high", any);
        const YamlValue cv = m.Require("count", "a number of grid points >= 1");
        const std::uint64_t n = cv.Unsigned("a number of grid points >= 1");
        if (n < 1) throw cv.Error("expected a number of grid points >= 1");
        if (low > high) throw m.Find("low")->Error(fmt::format("low {} > high {}", low, high));
        positive_support(low, *m.Find("low"));
        for (std::uint64_t i = 0; i < n; ++i)
          d.values.push_back(n == 1 ? low : low + (high - low) * static_cast<double>(i) / static_cast<double>(n - 1));
      } else {
        m.Require("values", "a list of values");
      }
      break;
    }
  }
  return d;
}

/// The uniform double in [0, 1) of a 64-bit word (53 bits).
double Unit(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }

/// A SplitMix64 stream.
struct Stream {
  std::uint64_t state;
  std::uint64_t Next() {
    state += 0x9E3779B97F4A7C15ULL;
    return SplitMix64(state);
  }
};

double Draw(const Distribution& d, std::uint64_t seed) {
  Stream s{seed};
  switch (d.kind) {
    case Distribution::Kind::kFixed:
      return d.a;
    case Distribution::Kind::kUniform:
      return d.a + (d.b - d.a) * Unit(s.Next());
    case Distribution::Kind::kLogUniform:
      return std::exp(std::log(d.a) + (std::log(d.b) - std::log(d.a)) * Unit(s.Next()));
    case Distribution::Kind::kNormal: {
      if (d.b == 0) return d.a;
      // Inverse CDF on the (truncated) probability interval: one draw, no rejection loop.
      const double pl = d.low ? Phi((*d.low - d.a) / d.b) : 0.0, ph = d.high ? Phi((*d.high - d.a) / d.b) : 1.0;
      double u = pl + (ph - pl) * ((static_cast<double>(s.Next() >> 11) + 0.5) * 0x1.0p-53);
      u = std::clamp(u, 1e-300, 1.0 - 1e-16);
      double x = d.a - d.b * std::sqrt(2.0) * boost::math::erfc_inv(2.0 * u);
      if (d.low) x = std::max(x, *d.low);
      if (d.high) x = std::min(x, *d.high);
      return x;
    }
    case Distribution::Kind::kChoice: {
      const auto n = d.values.size();
      return d.values[std::min<std::size_t>(n - 1, static_cast<std::size_t>(Unit(s.Next()) * static_cast<double>(n)))];
    }
    case Distribution::Kind::kGrid:
      break;  // by run index (SampleParameters)
  }
  return d.a;
}

}  // namespace

std::span<const ParameterPathInfo> CampaignParameterPaths() {
  static const std::vector<ParameterPathInfo> infos = [] {
    std::vector<ParameterPathInfo> v;
    for (const ParameterPath& p : Paths()) v.push_back(p.info);
    return v;
  }();
  return infos;
}

std::span<const MetricInfo> CampaignMetrics() { return kMetrics; }

std::uint64_t Fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t RunSeed(std::uint64_t master, long index) {
  return SplitMix64(master + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(index) + 1));
}

std::uint64_t SubSeed(std::uint64_t run_seed, std::string_view name) { return SplitMix64(run_seed ^ Fnv1a(name)); }

void SetCampaignRuns(Campaign& c, long runs) {
  if (runs < 1) throw std::invalid_argument(fmt::format("--runs {}: expected a number of runs >= 1", runs));
  const std::uint64_t file_hash = c.fingerprint ^ Fnv1a(fmt::format("runs={} seed={}", c.runs, c.seed));
  c.runs = runs;
  c.fingerprint = file_hash ^ Fnv1a(fmt::format("runs={} seed={}", c.runs, c.seed));
}

Campaign LoadCampaign(const std::filesystem::path& file) {
  const YamlDocument doc = ParseYamlFile(file);
  const YamlValue root = YamlValue::Root(doc);
  const YamlMap m = root.Map(kCampaignKeys);
  Campaign c;
  c.file = file.string();
  c.name = file.stem().string();
  if (const auto n = m.Find("name")) c.name = n->String("a campaign name");
  if (const auto d = m.Find("description")) c.description = d->String("a description (text)");
  const YamlValue base = m.Require("base", "the base scenario file (relative to this file)");
  const std::filesystem::path base_path = file.parent_path() / base.String("a scenario file");
  if (const auto why = NotAFile(base_path))
    throw base.Error(fmt::format("value {} names the base scenario '{}', {}", base.Text(), base_path.string(), *why));
  c.base = LoadScenario(base_path);
  c.base.sources.insert(c.base.sources.begin(), SourceFile{file.string(), doc.text});  // provenance: the campaign first
  const YamlValue runs = m.Require("runs", "a number of runs >= 1");
  const std::uint64_t n = runs.Unsigned("a number of runs >= 1");
  if (n < 1 || n > 100000000) throw runs.Error("expected a number of runs in [1, 1e8]");
  c.runs = static_cast<long>(n);
  if (const auto s = m.Find("seed")) c.seed = s->Unsigned("a master seed (integer >= 0)");

  const bool closed = c.base.control.has_value();
  if (const auto params = m.Find("parameters")) {
    if (!params->IsMap()) params->FailType("not a mapping", "a mapping of parameter paths to distributions");
    std::vector<std::string_view> names;
    for (const ParameterPathInfo& p : CampaignParameterPaths()) names.push_back(p.path);
    for (const auto& kv : params->node()) {
      const std::string key = kv.first.as<std::string>();
      const YamlValue v(doc, kv.second, params->ChildPath(key), kv.first.Mark());
      const ParameterPath* p = FindPath(key);
      if (!p) {
        for (const std::string_view prefix : kNonNumericPrefixes)
          if (key == prefix || key.rfind(std::string(prefix) + ".", 0) == 0)
            throw v.Error(fmt::format("'{}' is not a number: only numeric parameters can be sampled", key));
        const auto hint = Suggest(key, names);
        throw v.Error(fmt::format("unknown parameter path '{}'{}; valid: {}", key,
                                  hint ? fmt::format(" (did you mean '{}'?)", *hint) : "", fmt::join(names, ", ")));
      }
      if (p->closed_loop && !closed)
        throw v.Error(fmt::format("'{}' needs a closed-loop base scenario (a control: section)", key));
      if (std::any_of(c.parameters.begin(), c.parameters.end(), [&](const CampaignParameter& q) { return q.path == key; }))
        throw v.Error("parameter given twice");
      c.parameters.push_back({key, ReadDistribution(v, *p)});
    }
  }

  const auto check_metric = [&](const YamlValue& at, const std::string& name) {
    const MetricInfo* mi = FindMetric(name);
    if (!mi) {
      const auto names = MetricNames();
      const auto hint = Suggest(name, names);
      throw at.Error(fmt::format("unknown metric '{}'{}; valid: {}", name,
                                 hint ? fmt::format(" (did you mean '{}'?)", *hint) : "", fmt::join(names, ", ")));
    }
    if (mi->closed_loop && !closed)
      throw at.Error(fmt::format("metric '{}' needs a closed-loop base scenario (a control: section)", name));
    return mi;
  };
  if (const auto ms = m.Find("metrics")) {
    for (const YamlValue& item : ms->Items("a list of metric names")) {
      const std::string name = item.String("a metric name");
      check_metric(item, name);
      if (std::find(c.metrics.begin(), c.metrics.end(), name) != c.metrics.end()) throw item.Error("metric listed twice");
      c.metrics.push_back(name);
    }
  } else if (closed) {
    c.metrics = {"stable", "settle_time_s", "max_position_error_m", "rms_position_error_m", "final_position_error_m",
                 "max_attitude_deg", "saturation_fraction"};
  } else {
    c.metrics = {"t_final_s", "final_distance_m"};
  }
  if (const auto pass = m.Find("pass")) {
    if (!pass->IsMap()) pass->FailType("not a mapping", "a mapping of metric names to criteria");
    for (const auto& kv : pass->node()) {
      const std::string key = kv.first.as<std::string>();
      const YamlValue v(doc, kv.second, pass->ChildPath(key), kv.first.Mark());
      const MetricInfo* mi = check_metric(v, key);
      PassCriterion crit{key, {}, {}, {}};
      if (mi->boolean) {
        crit.equals = v.Bool("true or false");
      } else {
        const YamlMap cm = v.Map(kCriterionKeys);
        ReadNumber(cm, "min", {Sign::kAny, "a number"}, &crit.min.emplace());
        if (!cm.Find("min")) crit.min.reset();
        ReadNumber(cm, "max", {Sign::kAny, "a number"}, &crit.max.emplace());
        if (!cm.Find("max")) crit.max.reset();
        if (!crit.min && !crit.max) throw v.Error("expected {min: A} and/or {max: B}");
        if (crit.min && crit.max && *crit.min > *crit.max)
          throw v.Error(fmt::format("min {} > max {}", *crit.min, *crit.max));
      }
      if (std::find(c.metrics.begin(), c.metrics.end(), key) == c.metrics.end()) c.metrics.push_back(key);
      c.pass.push_back(crit);
    }
  }
  if (const auto w = m.Find("worst_by")) {
    c.worst_by = w->String("a metric name");
    const MetricInfo* mi = check_metric(*w, c.worst_by);
    if (mi->boolean) throw w->Error("worst_by needs a numeric metric (larger = worse)");
    if (std::find(c.metrics.begin(), c.metrics.end(), c.worst_by) == c.metrics.end()) c.metrics.push_back(c.worst_by);
  } else {
    for (const std::string& name : c.metrics)
      if (!FindMetric(name)->boolean && (c.worst_by.empty() || name == "max_position_error_m")) c.worst_by = name;
  }

  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  c.fingerprint = Fnv1a(ss.str()) ^ Fnv1a(fmt::format("runs={} seed={}", c.runs, c.seed));
  return c;
}

std::vector<double> SampleParameters(const Campaign& c, long index) {
  const std::uint64_t seed = RunSeed(c.seed, index);
  std::vector<double> out(c.parameters.size());
  // Grids: mixed-radix digits of the run index, the last grid parameter varying fastest.
  std::uint64_t rest = static_cast<std::uint64_t>(index);
  for (std::size_t k = c.parameters.size(); k-- > 0;) {
    const Distribution& d = c.parameters[k].distribution;
    if (d.kind != Distribution::Kind::kGrid) continue;
    out[k] = d.values[rest % d.values.size()];
    rest /= d.values.size();
  }
  for (std::size_t k = 0; k < c.parameters.size(); ++k)
    if (c.parameters[k].distribution.kind != Distribution::Kind::kGrid)
      out[k] = Draw(c.parameters[k].distribution, SubSeed(seed, c.parameters[k].path));
  return out;
}

Scenario MakeRunScenario(const Campaign& c, const std::vector<double>& values, std::uint64_t run_seed) {
  Scenario s = c.base;
  if (s.control && !s.control->model) s.control->model = c.base.vehicle;
  // In the table's order, not the file's, so that e.g. a rotor's kT_scale applies after vehicle.kT_scale.
  for (const ParameterPath& p : Paths())
    for (std::size_t k = 0; k < c.parameters.size(); ++k)
      if (c.parameters[k].path == p.info.path) p.apply(s, c.base, values[k]);
  if (s.wind.turbulence) s.wind.turbulence->seed = SubSeed(run_seed, "wind.turbulence.seed");
  if (s.control) s.control->sensor.seed = SubSeed(run_seed, "control.sensor.seed");
  return s;
}

schema::Json schema::CampaignSchema() {
  constexpr std::string_view kRequired[] = {"base", "runs"}, kDistRequired[] = {"dist"};
  std::vector<std::string_view> paths;
  for (const ParameterPathInfo& p : CampaignParameterPaths()) paths.push_back(p.path);
  const std::vector<std::string_view> metrics = MetricNames();
  const Json distribution =
      Mapping(kDistKeys, {{"dist", Enum(kDistNames)}, {"values", ListOf(Number(), 1)}}, kDistRequired);
  return Mapping(kCampaignKeys,
                 {{"name", String()},
                  {"description", String()},
                  {"base", String()},
                  {"runs", {{"type", "integer"}, {"minimum", 1}}},
                  {"seed", {{"type", "integer"}, {"minimum", 0}}},
                  {"parameters", MapOf(Enum(paths), AnyOf({Number(), distribution}))},
                  {"metrics", ListOf(Enum(metrics))},
                  {"pass", MapOf(Enum(metrics), AnyOf({Bool(), Mapping(kCriterionKeys, {{"min", Number()}, {"max", Number()}})}))},
                  {"worst_by", Enum(metrics)}},
                 kRequired);
}

}  // namespace tiltrotor
