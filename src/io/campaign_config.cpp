// SPDX-License-Identifier: GPL-3.0-or-later
// Campaign files: loading and validation against the study layer's parameter-path and metric tables.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <variant>

#include "tiltrotor/io/campaign.hpp"
#include "tiltrotor/io/config.hpp"
#include "schema_builder.hpp"
#include "yaml_reader.hpp"

namespace tiltrotor {
namespace {

/// Settings that exist but are not numbers (a clear message instead of "unknown path").
constexpr std::string_view kNonNumericPrefixes[] = {
    "name", "description", "vehicle.name", "vehicle.components", "integrator.type", "actuators.ideal",
    "control.controller", "control.reference", "inputs", "base", "environment.atmosphere"};

std::vector<std::string_view> MetricNames() {
  std::vector<std::string_view> n;
  for (const MetricInfo& m : CampaignMetrics()) n.push_back(m.name);
  return n;
}

constexpr std::string_view kCampaignKeys[] = {"name", "description", "base", "runs", "seed",
                                              "parameters", "metrics", "pass", "worst_by"};
constexpr std::string_view kDistKeys[] = {"dist", "low", "high", "mean", "sigma", "values", "count"};
constexpr std::string_view kDistNames[] = {"uniform", "normal", "log-uniform", "choice", "grid"};
constexpr std::string_view kCriterionKeys[] = {"min", "max"};

/// Where a parameter's values are checked at load: each end of the distribution's support (the least
/// and the largest value of a choice or a grid; a normal's mean where it is not truncated).
std::vector<double> Probes(const Distribution& d) {
  std::vector<double> probes;
  switch (d.kind) {
    case Distribution::Kind::kFixed: probes = {d.a}; break;
    case Distribution::Kind::kUniform:
    case Distribution::Kind::kLogUniform: probes = {d.a, d.b}; break;
    case Distribution::Kind::kNormal: probes = {d.low.value_or(d.a), d.high.value_or(d.a)}; break;
    case Distribution::Kind::kChoice:
    case Distribution::Kind::kGrid: {
      const auto [lo, hi] = std::minmax_element(d.values.begin(), d.values.end());
      probes = {*lo, *hi};
      break;
    }
  }
  if (probes.size() == 2 && probes[0] == probes[1]) probes.pop_back();
  return probes;
}

/// A controller-option parameter: the base scenario's controller is built with the option at the
/// Probes, so that a key the controller does not read, one that is not a number, or a value out of its
/// range (an interval) is an error at the parameter, before any run; two designs at most, however
/// long a list of values.
void CheckControllerOption(const Scenario& base, const std::string& option, const Distribution& d, const YamlValue& at) {
  const std::vector<double> probes = Probes(d);
  const ClosedLoopSpec& control = *base.control;
  const VehicleParams model = ControllerModel(base.Nominal(), control.mismatch);
  for (const double value : probes) {
    ControllerOptions options = control.controller.options;
    options.Set(option, value);
    try {
      (void)MakeController(control.controller.type,
                           ControllerSetup{model, ControllerEnvironment(base.environment), control.controller.rate},
                           options);
    } catch (const ParameterError& e) {
      std::string message = e.what();
      if (message.rfind(e.field() + ": ", 0) == 0) message = message.substr(e.field().size() + 2);
      throw at.Error(fmt::format("option '{}' of controller '{}' (type {}) at {:g}: {}", e.field(),
                                 control.controller.name, control.controller.type, value, message));
    }
  }
}

/// A wing-number parameter (vehicle.wing.KEY): the base vehicle has a wing and the wing the number;
/// returns whether the number must be > 0 (the distribution's support is checked as a scale's).
bool CheckWingNumberKey(const Scenario& base, std::string_view key, const YamlValue& at) {
  if (!base.vehicle.wing)
    throw at.Error(fmt::format("'{}{}' needs a base vehicle with a wing ('{}' has none)", kWingNumberPath, key,
                               base.vehicle.name));
  const WingNumber* n = FindWingNumber(key);
  if (!n) {
    std::vector<std::string_view> keys;
    for (const WingNumber& w : WingNumbers()) keys.push_back(w.key);
    const auto hint = Suggest(key, keys);
    throw at.Error(fmt::format("the wing has no number '{}'{}; its numbers (as in vehicle files): {}", key,
                               hint ? fmt::format(" (did you mean '{}'?)", *hint) : "", fmt::join(keys, ", ")));
  }
  return n->sign == WingNumber::Sign::kPositive;
}

/// A wing-number parameter's values at the Probes: each gives a valid wing (its sign, and
/// WingParams' constraints with the base's other numbers), or an error at the parameter.
void CheckWingNumber(const Scenario& base, std::string_view key, const Distribution& d, const YamlValue& at) {
  for (const double value : Probes(d)) {
    VehicleParams v = base.vehicle;
    try {
      SetWingNumber(v, key, value);
    } catch (const ParameterError& e) {
      throw at.Error(fmt::format("{}{} at {:g}: {}", kWingNumberPath, key, value, e.what()));
    }
  }
}

/// A mission-leg parameter: the base scenario's reference is a mission with that leg, the key is a
/// number of that leg's type (a did-you-mean), and the mission can be built with the value at the
/// Probes (a deceleration too short for its stop point, a take-off below the vehicle, ...).
void CheckMissionLeg(const Scenario& base, const MissionLegPath& path, const Distribution& d, const YamlValue& at) {
  const auto* mission = dynamic_cast<const MissionReference*>(base.control->reference.get());
  if (!mission)
    throw at.Error("control.reference.legs[N].KEY needs a base scenario whose reference is a mission "
                   "(reference: {type: mission, legs: [...]})");
  const std::vector<MissionLeg>& legs = mission->legs();
  if (path.leg >= legs.size()) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < legs.size(); ++k) names.push_back(fmt::format("legs[{}] {}", k, ToString(legs[k].type)));
    throw at.Error(fmt::format("the base mission has no leg {}: its {} legs are {}", path.leg, legs.size(),
                               fmt::join(names, ", ")));
  }
  const MissionLeg::Type type = legs[path.leg].type;
  std::vector<std::string_view> keys;
  for (const MissionLegNumber& n : MissionLegNumbers(type)) keys.push_back(n.key);
  if (std::find(keys.begin(), keys.end(), path.key) == keys.end()) {
    const auto hint = Suggest(path.key, keys);
    throw at.Error(fmt::format("legs[{}] is a {} leg, which has no numeric key '{}'{}; its numeric keys: {}", path.leg,
                               ToString(type), path.key, hint ? fmt::format(" (did you mean '{}'?)", *hint) : "",
                               fmt::join(keys, ", ")));
  }
  const std::string own = fmt::format("legs[{}]", path.leg);
  for (const double value : Probes(d)) {
    try {
      const std::pair<MissionLegPath, double> change{path, value};
      (void)MissionWithLegValues(*mission, {&change, 1});
    } catch (const ParameterError& e) {
      std::string message = e.what();
      // The leg's own field is the key's (its SI name says no more); another leg's stays named.
      if (e.field() == own || e.field().rfind(own + ".", 0) == 0) message = message.substr(e.field().size() + 2);
      throw at.Error(fmt::format("legs[{}] ({}) {} at {:g}: {}", path.leg, ToString(type), path.key, value, message));
    }
  }
}

/// A duration parameter: the run at each of its Probes is within the simulator's bounds (steps,
/// samples, turbulence samples), checked as the base scenario's duration is.
void CheckDuration(const Scenario& base, const Distribution& d, const YamlValue& at) {
  for (const double value : Probes(d)) {
    try {
      SimulationOptions options = base.options;
      options.duration = value;
      options.Validate();
      if (base.wind.turbulence) CheckTurbulenceSamples(*base.wind.turbulence, value);
    } catch (const ParameterError& e) {
      throw at.Error(fmt::format("at {:g} s: {}", value, e.what()));
    }
  }
}

/// A seed parameter (wind.turbulence.seed) lists its seeds: a grid or a choice of integers in
/// [0, 2^53] (a double holds them exactly).
void CheckSeeds(const Distribution& d, const YamlValue& at) {
  if (d.kind != Distribution::Kind::kGrid && d.kind != Distribution::Kind::kChoice)
    throw at.Error("a seed is not sampled from a range: give its values, {dist: grid, values: [...]} or dist: choice");
  for (const double value : d.values)
    if (!(value >= 0 && value <= 9007199254740992.0 && value == std::floor(value)))
      throw at.Error(fmt::format("seed {:g} is not an integer in [0, 2^53]", value));
}

/// A mission-leg parameter must not push the mission's end past the run's end where the base's
/// mission ends within it: its landing would silently not be flown (NaN landing metrics). Checked at
/// each leg parameter's Probes, the others at the base's values, against the shortest duration.
void CheckMissionFits(const Campaign& c, const std::vector<YamlValue>& at) {
  const auto* mission = c.base.control ? dynamic_cast<const MissionReference*>(c.base.control->reference.get()) : nullptr;
  if (!mission) return;
  double duration = c.base.options.duration;
  for (const CampaignParameter& p : c.parameters)
    if (p.path == "duration_s") {
      const std::vector<double> probes = Probes(p.distribution);
      duration = *std::min_element(probes.begin(), probes.end());
    }
  if (mission->EndTime() > duration) return;  // the base does not fly it to the end either
  for (std::size_t k = 0; k < c.parameters.size(); ++k) {
    const CampaignParameter& p = c.parameters[k];
    const auto leg = ParseMissionLegPath(p.path);
    if (!leg) continue;
    for (const double value : Probes(p.distribution)) {
      const std::pair<MissionLegPath, double> change{*leg, value};
      const double end = MissionWithLegValues(*mission, {&change, 1})->EndTime();
      if (end > duration)
        throw at[k].Error(fmt::format("at {:g} the mission ends at {:.1f} s, after the run ({:g} s): its last legs "
                                      "would not be flown; lengthen the runs with duration_s (a parameter too)",
                                      value, end, duration));
    }
  }
}

Distribution ReadDistribution(const YamlValue& v, const ParameterPathInfo& path) {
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
                                 path.path));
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
        const double mass = NormalMass(d);
        if (!(mass > 1e-12))
          throw m.self().Error(fmt::format("[low, high] holds probability {:.3g} of the normal distribution", mass));
      }
      if (path.positive) {
        if (!d.low && d.b > 0)
          throw m.Require("sigma", "").Error(fmt::format(
              "an untruncated normal can draw values <= 0, but {} must be > 0: give low: (> 0)", path.path));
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
            throw vals->Error(fmt::format("value {} must be > 0 for {}", d.values[i], path.path));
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

}  // namespace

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
    std::vector<YamlValue> at;  // each parameter's value, for errors about several
    for (const auto& kv : params->node()) {
      const std::string key = kv.first.as<std::string>();
      const YamlValue v(doc, kv.second, params->ChildPath(key), kv.first.Mark());
      const ParameterPathInfo* p = FindCampaignParameterPath(key);
      if (!p) {
        if (key.starts_with(kMissionLegPath))
          throw v.Error(fmt::format("'{}' is not a mission-leg path: expected control.reference.legs[N].KEY (N a leg's "
                                    "index from 0, KEY one of its numeric keys)", key));
        for (const std::string_view prefix : kNonNumericPrefixes)
          if (key == prefix || key.rfind(std::string(prefix) + ".", 0) == 0)
            throw v.Error(fmt::format("'{}' is not a number: only numeric parameters can be sampled", key));
        const auto hint = Suggest(key, names);
        throw v.Error(fmt::format("unknown parameter path '{}'{}; valid: {}", key,
                                  hint ? fmt::format(" (did you mean '{}'?)", *hint) : "", fmt::join(names, ", ")));
      }
      if (p->closed_loop && !closed)
        throw v.Error(fmt::format("'{}' needs a closed-loop base scenario (a control: section)", key));
      if ((key == "wind.turbulence.sigma_scale" || key == "wind.turbulence.seed") && !c.base.wind.turbulence)
        throw v.Error(fmt::format("'{}' needs a base scenario with turbulence (wind.turbulence)", key));
      if (key == "control.model_mismatch.lift_coefficient_scale" && !c.base.vehicle.wing)
        throw v.Error(fmt::format("'{}' needs a base vehicle with a wing ('{}' has none)", key, c.base.vehicle.name));
      if (std::any_of(c.parameters.begin(), c.parameters.end(), [&](const CampaignParameter& q) { return q.path == key; }))
        throw v.Error("parameter given twice");
      ParameterPathInfo info = *p;
      const std::string_view wing_key = WingNumberKey(key);
      if (!wing_key.empty()) {
        info.positive = CheckWingNumberKey(c.base, wing_key, v);
        info.path = key;  // errors name the number, not the family
      }
      c.parameters.push_back({key, ReadDistribution(v, info)});
      at.push_back(v);
      if (const std::string_view option = ControllerOptionKey(key); !option.empty())
        CheckControllerOption(c.base, std::string(option), c.parameters.back().distribution, v);
      if (const auto leg = ParseMissionLegPath(key)) CheckMissionLeg(c.base, *leg, c.parameters.back().distribution, v);
      if (key == "duration_s") CheckDuration(c.base, c.parameters.back().distribution, v);
      if (key == "wind.turbulence.seed") CheckSeeds(c.parameters.back().distribution, v);
      if (!wing_key.empty()) CheckWingNumber(c.base, wing_key, c.parameters.back().distribution, v);
    }
    CheckMissionFits(c, at);
  }

  const auto check_metric = [&](const YamlValue& at, const std::string& name) {
    const MetricInfo* mi = FindCampaignMetric(name);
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
      if (!FindCampaignMetric(name)->boolean && (c.worst_by.empty() || name == "max_position_error_m")) c.worst_by = name;
  }

  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  c.fingerprint = Fnv1a(ss.str()) ^ Fnv1a(fmt::format("runs={} seed={}", c.runs, c.seed));
  return c;
}

schema::Json schema::CampaignSchema(std::span<const ControllerTypeOptions> controllers) {
  constexpr std::string_view kRequired[] = {"base", "runs"}, kDistRequired[] = {"dist"};
  std::vector<std::string_view> paths;
  for (const ParameterPathInfo& p : CampaignParameterPaths())
    if (ControllerOptionKey(p.path).empty() && WingNumberKey(p.path).empty() && !p.path.starts_with(kMissionLegPath))
      paths.push_back(p.path);
  // The wing-number family: every number of the wing block.
  std::vector<std::string> wing_paths;
  for (const WingNumber& w : WingNumbers()) wing_paths.push_back(std::string(kWingNumberPath) + std::string(w.key));
  paths.insert(paths.end(), wing_paths.begin(), wing_paths.end());
  // The controller-option family: every numeric option some controller type reads.
  std::set<std::string> options;
  for (const ControllerTypeOptions& t : controllers)
    for (const auto& [key, value] : t.defaults)
      if (std::holds_alternative<double>(value)) options.insert(std::string(kControllerOptionPath) + key);
  paths.insert(paths.end(), options.begin(), options.end());
  // The mission-leg family: an index and any leg type's numeric key.
  std::set<std::string_view> leg_keys;
  for (int type = 0; type <= static_cast<int>(MissionLeg::Type::kLand); ++type)
    for (const MissionLegNumber& n : MissionLegNumbers(static_cast<MissionLeg::Type>(type))) leg_keys.insert(n.key);
  const Json leg_path = {{"type", "string"},
                         {"pattern", fmt::format("^control\\.reference\\.legs\\[[0-9]+\\]\\.({})$", fmt::join(leg_keys, "|"))}};
  const std::vector<std::string_view> metrics = MetricNames();
  const Json distribution =
      Mapping(kDistKeys, {{"dist", Enum(kDistNames)}, {"values", ListOf(Number(), 1)}}, kDistRequired);
  return Mapping(kCampaignKeys,
                 {{"name", String()},
                  {"description", String()},
                  {"base", String()},
                  {"runs", {{"type", "integer"}, {"minimum", 1}}},
                  {"seed", {{"type", "integer"}, {"minimum", 0}}},
                  {"parameters", MapOf(AnyOf({Enum(paths), leg_path}), AnyOf({Number(), distribution}))},
                  {"metrics", ListOf(Enum(metrics))},
                  {"pass", MapOf(Enum(metrics), AnyOf({Bool(), Mapping(kCriterionKeys, {{"min", Number()}, {"max", Number()}})}))},
                  {"worst_by", Enum(metrics)}},
                 kRequired);
}

}  // namespace tiltrotor
