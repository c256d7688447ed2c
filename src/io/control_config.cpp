// SPDX-License-Identifier: GPL-3.0-or-later
#include "control_config.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "reference_config.hpp"
#include "schema_builder.hpp"
#include "tiltrotor/io/config.hpp"

namespace tiltrotor {
namespace {

constexpr std::string_view kControllerKeys[] = {"name", "type", "description", "rate_hz", "options"};
constexpr std::string_view kControlKeys[] = {"controller", "reference", "sensor", "model_mismatch", "metrics",
                                             "evaluate_with"};
constexpr std::string_view kSensorKeys[] = {"noise_std", "airspeed_noise_m_s", "delay_steps", "seed"};
constexpr std::string_view kMismatchKeys[] = {"mass_scale", "inertia_scale", "thrust_coefficient_scale",
                                              "lift_coefficient_scale"};
constexpr std::string_view kMetricKeys[] = {"settle_position_m", "settle_yaw_deg",    "stable_position_m",
                                            "stable_rate_rad_s", "stable_attitude_deg", "final_window_s"};

/// One option value as the controller will read it: a number, a list of numbers or a string.
ControllerOptions::Value ReadOptionValue(const YamlValue& v) {
  if (v.IsSequence()) return v.Numbers({Sign::kAny, "a list of numbers"}, 1);
  if (!v.IsScalar()) v.FailType("a mapping", "a number, a list of numbers or a name");
  double d = 0;
  if (YAML::convert<double>::decode(v.node(), d)) return v.Number({Sign::kAny, "a finite number"});
  return v.String("a number, a list of numbers or a name");
}

ControllerConfig LoadControllerFile(const std::filesystem::path& file, std::string note,
                                    std::vector<SourceFile>* sources = nullptr) {
  const YamlDocument doc = ParseYamlFile(file, std::move(note));
  ControllerConfig c = ReadControllerConfig(YamlValue::Root(doc), file.stem().string());
  if (sources) sources->push_back({file.string(), doc.text});
  return c;
}

}  // namespace

ControllerConfig ReadControllerConfig(const YamlValue& value, const std::string& default_name) {
  const YamlMap m = value.Map(kControllerKeys);
  ControllerConfig c;
  c.name = default_name;
  c.location = value.Location();
  if (const auto n = m.Find("name")) c.name = n->String("a controller name");
  c.type = m.Require("type", "a controller type").String("a controller type");
  const auto& types = ControllerTypes();
  if (std::none_of(types.begin(), types.end(), [&](const ControllerType& t) { return t.name == c.type; })) {
    std::vector<std::string_view> names;
    for (const ControllerType& t : types) names.push_back(t.name);
    m.Find("type")->Choice(names, "controller type");
  }
  if (const auto d = m.Find("description")) c.description = d->String("a description (text)");
  if (const auto rate = ReadNumber(m, "rate_hz", {Sign::kPositive, "a control rate > 0 Hz"}, &c.rate))
    c.rate_location = rate->Location();
  if (const auto opts = m.Find("options")) {
    if (!opts->IsMap()) opts->FailType("not a mapping", "a mapping of option names to values");
    for (const auto& kv : opts->node()) {
      const std::string key = kv.first.as<std::string>();
      const YamlValue v(value.document(), kv.second, opts->ChildPath(key), kv.first.Mark());
      c.options.Set(key, ReadOptionValue(v));
      c.option_locations[key] = {value.document().file, kv.first.Mark().line + 1, kv.first.Mark().column + 1,
                                 v.path()};
    }
  }
  return c;
}

ClosedLoopSpec ReadControl(const YamlValue& value, const std::filesystem::path& scenario_file,
                           const VehicleParams& plant, std::vector<SourceFile>* sources) {
  const YamlMap m = value.Map(kControlKeys);
  ClosedLoopSpec spec;
  const YamlValue ctrl = m.Require("controller", "a controller file path (relative to this file) or a mapping");
  if (ctrl.IsMap()) {
    spec.controller = ReadControllerConfig(ctrl, "inline");
  } else {
    const std::string text = ctrl.String("a controller file path (relative to this file) or a mapping");
    const std::filesystem::path path = (scenario_file.parent_path() / text).lexically_normal();
    if (const auto why = NotAFile(path))
      throw ctrl.Error(fmt::format("value {} names the controller file '{}', {}", ctrl.Text(), path.string(), *why));
    spec.controller = LoadControllerFile(path, "controller file referenced at " + ctrl.Where(), sources);
  }
  spec.reference = ReadReference(m.Require("reference", "a reference trajectory mapping (docs/references.md)"));
  if (const auto s = m.Find("sensor")) {
    const YamlMap sm = s->Map(kSensorKeys);
    if (const auto n = sm.Find("noise_std")) {
      const std::vector<double> sd = n->Numbers({Sign::kNonNegative, "12 standard deviations >= 0 (SI), one per state"}, 12);
      if (sd.size() != 12) throw n->Error(fmt::format("expected 12 standard deviations (one per state), got {}", sd.size()));
      spec.sensor.noise_std = Eigen::Map<const Vector12<double>>(sd.data());
    }
    ReadNumber(sm, "airspeed_noise_m_s", {Sign::kNonNegative, "a standard deviation >= 0 [m/s]"},
               &spec.sensor.airspeed_noise_std);
    if (const auto d = sm.Find("delay_steps")) {
      const std::string expected =
          fmt::format("a whole number of control periods in [0, {}] (kMaxSensorDelaySteps: one stored state each)",
                      kMaxSensorDelaySteps);
      const std::uint64_t steps = d->Unsigned(expected);
      if (steps > static_cast<std::uint64_t>(kMaxSensorDelaySteps))
        throw d->Error(fmt::format("value {} is out of range: expected {}", d->Text(), expected));
      spec.sensor.delay_steps = static_cast<int>(steps);
    }
    if (const auto d = sm.Find("seed")) spec.sensor.seed = d->Unsigned("a seed (integer >= 0)");
  }
  if (const auto e = m.Find("evaluate_with")) {
    const std::string expected = "a list of controller names (files in configs/controllers/ without .yaml)";
    for (const YamlValue& item : e->Items(expected)) spec.evaluate_with.push_back(item.String(expected));
    if (spec.evaluate_with.empty()) throw e->Error("expected at least one controller name (omit the key for all)");
  }
  FieldLocations mismatch_locations;
  if (const auto mm = m.Find("model_mismatch")) {
    mismatch_locations.Add("", *mm);
    const YamlMap mmap = mm->Map(kMismatchKeys);
    const NumberSpec factor{Sign::kPositive, "a scale factor > 0 (controller model / plant)"};
    ReadNumber(mmap, "mass_scale", factor, &spec.mismatch.mass_scale, &mismatch_locations, "mass_scale");
    ReadNumber(mmap, "inertia_scale", factor, &spec.mismatch.inertia_scale, &mismatch_locations, "inertia_scale");
    ReadNumber(mmap, "thrust_coefficient_scale", factor, &spec.mismatch.thrust_coefficient_scale,
               &mismatch_locations, "thrust_coefficient_scale");
    ReadNumber(mmap, "lift_coefficient_scale", factor, &spec.mismatch.lift_coefficient_scale, &mismatch_locations,
               "lift_coefficient_scale");
  }
  if (const auto mt = m.Find("metrics")) {
    const YamlMap mm = mt->Map(kMetricKeys);
    MetricOptions& o = spec.metrics;
    const NumberSpec positive{Sign::kPositive, "a threshold > 0"};
    ReadNumber(mm, "settle_position_m", positive, &o.settle_position);
    ReadNumber(mm, "stable_position_m", positive, &o.stable_position);
    ReadNumber(mm, "stable_rate_rad_s", positive, &o.stable_rate);
    ReadNumber(mm, "final_window_s", positive, &o.final_window);
    if (ReadNumber(mm, "settle_yaw_deg", positive, &o.settle_yaw)) o.settle_yaw *= kDegToRad;
    if (ReadNumber(mm, "stable_attitude_deg", positive, &o.stable_attitude)) o.stable_attitude *= kDegToRad;
  }
  try {
    (void)ControllerModel(plant, spec.mismatch);  // the scaled vehicle is valid (its design: CheckScenario)
  } catch (const ParameterError& e) {
    throw mismatch_locations.Translate(e);
  }
  return spec;
}


namespace schema {

Json ControllerSchema(std::span<const ControllerTypeOptions> controllers) {
  std::vector<std::string_view> names;
  std::vector<Json> variants;
  for (const ControllerTypeOptions& type : controllers) {
    Json options = Json::object();
    for (const auto& option : type.defaults)  // (a pair, not a structured binding: clang 14 cannot capture one)
      std::visit([&](const auto& v) { options[option.first] = {{"default", v}}; }, option.second);
    names.push_back(type.type);
    variants.push_back(Mapping(kControllerKeys, {{"name", String()},
                                                 {"description", String()},
                                                 {"rate_hz", Number()},
                                                 {"options", {{"type", "object"}, {"properties", std::move(options)}}}}));
  }
  return ByType(names, std::move(variants));
}

Json ControlSchema() {
  constexpr std::string_view kRequired[] = {"controller", "reference"};
  return Mapping(kControlKeys,
                 {{"controller", AnyOf({String(), Ref("controller")})},
                  {"reference", ReferenceSchema()},
                  {"sensor", Mapping(kSensorKeys, {{"noise_std", Numbers(12)}})},
                  {"model_mismatch", Mapping(kMismatchKeys)},
                  {"metrics", Mapping(kMetricKeys)},
                  {"evaluate_with", ListOf(String(), 1)}},
                 kRequired);
}

}  // namespace schema

ControllerConfig LoadController(const std::filesystem::path& file) { return LoadControllerFile(file, {}); }

}  // namespace tiltrotor
