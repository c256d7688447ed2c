// SPDX-License-Identifier: GPL-3.0-or-later
#include "reference_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "schema_builder.hpp"
#include "tiltrotor/control/references/figure8.hpp"
#include "tiltrotor/control/references/setpoint.hpp"
#include "tiltrotor/control/references/speed_profile.hpp"
#include "tiltrotor/control/references/steps.hpp"
#include "tiltrotor/control/references/waypoints.hpp"
#include "tiltrotor/control/references/yaw.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {
namespace {

// ---- schema --------------------------------------------------------------------------------------------

constexpr std::string_view kSetpointKeys[] = {"type", "yaw", "position_m", "psi", "psi_deg"};
constexpr std::string_view kStepsKeys[] = {"type", "yaw", "points"};
constexpr std::string_view kStepPointKeys[] = {"t_s", "position_m", "psi", "psi_deg"};
constexpr std::string_view kWaypointsKeys[] = {"type", "yaw", "smoothing", "speed_m_s", "t_start_s", "points"};
constexpr std::string_view kWaypointKeys[] = {"t_s", "position_m", "psi", "psi_deg"};
constexpr std::string_view kSmoothingNames[] = {"min-jerk", "min-snap"};  // Smoothing order
constexpr std::string_view kFigure8Keys[] = {
    "type",           "yaw",  "center_m", "length_m", "width_m",   "heading", "heading_deg", "mean_speed_m_s",
    "peak_speed_m_s", "laps", "ramp_s",   "t_start_s", "psi",      "psi_deg"};
constexpr std::string_view kSpeedProfileKeys[] = {"type",    "yaw",       "start_m",   "heading",
                                                  "heading_deg", "speed_m_s", "accel_m_s2", "cruise_s",
                                                  "t_start_s", "psi",     "psi_deg"};

constexpr std::string_view kYawTypes[] = {"constant", "step", "ramp", "face-velocity"};
constexpr std::string_view kYawConstantKeys[] = {"type", "psi", "psi_deg"};
constexpr std::string_view kYawStepKeys[] = {"type", "t_s", "to", "to_deg", "from", "from_deg"};
constexpr std::string_view kYawRampKeys[] = {"type",     "t_start_s", "to",           "to_deg",      "from",
                                             "from_deg", "rate_rad_s", "rate_deg_s", "accel_rad_s2", "accel_deg_s2"};
constexpr std::string_view kYawFaceVelocityKeys[] = {"type", "min_speed_m_s"};
constexpr std::span<const std::string_view> kYawTypeKeys[] = {kYawConstantKeys, kYawStepKeys, kYawRampKeys,
                                                              kYawFaceVelocityKeys};

constexpr UnitKey kPsi[] = {{"psi", 1.0, "rad"}, {"psi_deg", kDegToRad, "deg"}};
constexpr UnitKey kHeading[] = {{"heading", 1.0, "rad"}, {"heading_deg", kDegToRad, "deg"}};
constexpr UnitKey kTo[] = {{"to", 1.0, "rad"}, {"to_deg", kDegToRad, "deg"}};
constexpr UnitKey kFrom[] = {{"from", 1.0, "rad"}, {"from_deg", kDegToRad, "deg"}};
constexpr UnitKey kRate[] = {{"rate_rad_s", 1.0, "rad/s"}, {"rate_deg_s", kDegToRad, "deg/s"}};
constexpr UnitKey kAccel[] = {{"accel_rad_s2", 1.0, "rad/s^2"}, {"accel_deg_s2", kDegToRad, "deg/s^2"}};
constexpr UnitKey kFigureSpeed[] = {{"mean_speed_m_s", 1.0, {}}, {"peak_speed_m_s", 1.0, {}}};

const NumberSpec kPosition{Sign::kAny, "a position: a list of 3 numbers [north, east, down] in m"};

Eigen::Vector3d RequirePosition(const YamlMap& m, std::string_view key, FieldLocations* locations,
                                const std::string& field) {
  const YamlValue v = m.Require(key, kPosition.expected);
  locations->Add(field, v);
  return v.Vector3(kPosition);
}

/// `type:` of a mapping, read first to choose its keys.
std::size_t ReadType(const YamlValue& value, std::span<const std::string_view> types, std::string_view what) {
  std::string names;
  for (std::string_view t : types) names += (names.empty() ? "" : ", ") + std::string(t);
  if (!value.IsMap()) value.FailType("a mapping", fmt::format("a {} mapping {{type: {}, ...}}", what, names));
  const auto type = value.Peek("type");
  if (!type)
    throw value.ErrorAbout(value.ChildPath("type"),
                           fmt::format("required key 'type' is missing (in the mapping that starts here): "
                                       "expected a {} type, one of {}",
                                       what, names));
  return type->Choice(types, fmt::format("{} type", what));
}

/// A list of points (steps or waypoints): t_s as `times` says, position_m (required for the first,
/// else the previous one's by default when `position_optional`), psi (default: the previous one's, 0).
enum class Times { kRequired, kForbidden };
std::vector<Setpoint> ReadPoints(const YamlMap& m, std::span<const std::string_view> keys, std::size_t min_size,
                                 Times times, bool position_optional, const std::string& field,
                                 FieldLocations* locations) {
  const std::string expected =
      fmt::format("a list of at least {} point mapping{} {{{}position_m, psi_deg}}", min_size,
                  min_size == 1 ? "" : "s", times == Times::kRequired ? "t_s, " : "");
  const YamlValue list = m.Require("points", expected);
  const std::vector<YamlValue> items = list.Items(expected);
  if (items.size() < min_size)
    throw list.Error(fmt::format("value {} has {} point{}: expected {}", list.Text(), items.size(),
                                 items.size() == 1 ? "" : "s", expected));
  locations->Add(field, list);
  std::vector<Setpoint> points;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const YamlMap p = items[k].Map(keys);
    const std::string f = fmt::format("{}[{}]", field, k);
    locations->Add(f, items[k]);
    Setpoint s;
    if (times == Times::kRequired) {
      s.t = RequireNumber(p, "t_s", {Sign::kAny, "the time in s at which the point is reached"}, locations,
                          f + ".t");
    } else if (const auto t = p.Find("t_s")) {
      throw t->Error(fmt::format("value {} is not allowed here: expected no 't_s' when the reference gives "
                                 "'speed_m_s' (the times follow from the speed)",
                                 t->Text()));
    }
    if (k > 0 && position_optional && !p.Find("position_m")) {
      s.p_N = points.back().p_N;
    } else {
      s.p_N = RequirePosition(p, "position_m", locations, f + ".p");
    }
    s.psi = k > 0 ? points.back().psi : 0.0;
    if (const auto psi = FindNumber(p, kPsi, {Sign::kAny, "a heading"}, locations, f + ".psi")) s.psi = *psi;
    points.push_back(s);
  }
  return points;
}

// ---- reference types -----------------------------------------------------------------------------------

std::shared_ptr<const Reference> ReadSetpoint(const YamlMap& m, FieldLocations* locations) {
  const Eigen::Vector3d p = RequirePosition(m, "position_m", locations, "position");
  const double psi = FindNumber(m, kPsi, {Sign::kAny, "a heading"}).value_or(0.0);
  return std::make_shared<SetpointReference>(p, psi);
}

std::shared_ptr<const Reference> ReadSteps(const YamlMap& m, FieldLocations* locations) {
  return std::make_shared<StepsReference>(
      ReadPoints(m, kStepPointKeys, 1, Times::kRequired, true, "setpoints", locations));
}

std::shared_ptr<const Reference> ReadWaypoints(const YamlMap& m, FieldLocations* locations) {
  Smoothing smoothing = Smoothing::kMinJerk;
  if (const auto s = m.Find("smoothing"))
    smoothing = static_cast<Smoothing>(s->Choice(kSmoothingNames, "smoothing"));
  const auto speed =
      FindNumber(m, "speed_m_s", {Sign::kPositive, "a mean speed along the path > 0 m/s"}, locations, "speed");
  const auto t_start = m.Find("t_start_s");
  if (t_start && !speed)
    throw t_start->Error(fmt::format("value {} is not allowed here: expected 't_start_s' only with "
                                     "'speed_m_s' (else each point gives its t_s)",
                                     t_start->Text()));
  std::vector<Setpoint> points =
      ReadPoints(m, kWaypointKeys, 2, speed ? Times::kForbidden : Times::kRequired, false, "points", locations);
  if (speed) {
    const double t0 = FindNumber(m, "t_start_s", {Sign::kAny, "a start time in s"}).value_or(0.0);
    points = WaypointReference::TimedAtSpeed(std::move(points), *speed, t0);
  }
  return std::make_shared<WaypointReference>(std::move(points), smoothing);
}

std::shared_ptr<const Reference> ReadFigure8(const YamlMap& m, FieldLocations* locations) {
  Figure8Params f;
  f.center_N = RequirePosition(m, "center_m", locations, "center");
  f.length = RequireNumber(m, "length_m", {Sign::kPositive, "a length along the main axis > 0 m"}, locations,
                           "length");
  f.width = FindNumber(m, "width_m", {Sign::kPositive, "a width across the main axis > 0 m"}, locations, "width")
                .value_or(f.length / 2);
  f.heading = FindNumber(m, kHeading, {Sign::kAny, "the direction of the main axis"}).value_or(0.0);
  m.RequireOneOf(kFigureSpeed, "the speed on the laps > 0 m/s (mean along the path, or peak)");
  f.peak_speed = m.Find("peak_speed_m_s").has_value();
  f.speed = *FindNumber(m, kFigureSpeed, {Sign::kPositive, "a speed > 0 m/s"}, locations, "speed");
  if (const auto laps = m.Find("laps")) {
    const std::uint64_t n = laps->Unsigned("a number of laps: an integer >= 1");
    if (n < 1 || n > 1'000'000)
      throw laps->Error(fmt::format("value {} is out of range: expected a number of laps in 1..1000000",
                                    laps->Text()));
    f.laps = static_cast<int>(n);
  }
  f.ramp = FindNumber(m, "ramp_s", {Sign::kPositive, "a ramp-in and ramp-out time > 0 s"}, locations, "ramp")
               .value_or(0.0);
  f.t_start = FindNumber(m, "t_start_s", {Sign::kAny, "a start time in s"}).value_or(0.0);
  f.psi = FindNumber(m, kPsi, {Sign::kAny, "a heading"}).value_or(f.heading);
  return std::make_shared<Figure8Reference>(f);
}

std::shared_ptr<const Reference> ReadSpeedProfile(const YamlMap& m, FieldLocations* locations) {
  SpeedProfileParams s;
  s.start_N = RequirePosition(m, "start_m", locations, "start");
  s.heading = FindNumber(m, kHeading, {Sign::kAny, "the direction of travel"}).value_or(0.0);
  s.speed = RequireNumber(m, "speed_m_s", {Sign::kPositive, "a cruise speed > 0 m/s"}, locations, "speed");
  s.accel = RequireNumber(m, "accel_m_s2", {Sign::kPositive, "an acceleration limit > 0 m/s^2"}, locations,
                          "accel");
  s.cruise_time = RequireNumber(m, "cruise_s", {Sign::kNonNegative, "a time at cruise speed >= 0 s"},
                                locations, "cruise_time");
  s.t_start = FindNumber(m, "t_start_s", {Sign::kAny, "a start time in s"}).value_or(0.0);
  s.psi = FindNumber(m, kPsi, {Sign::kAny, "a heading"}).value_or(s.heading);
  return std::make_shared<SpeedProfileReference>(s);
}

YawProfile ReadYaw(const YamlValue& value, FieldLocations* locations) {
  const std::size_t type = ReadType(value, kYawTypes, "yaw profile");
  const YamlMap m = value.Map(kYawTypeKeys[type]);
  locations->Add("yaw", value);
  const NumberSpec heading{Sign::kAny, "a heading"};
  switch (type) {
    case 0:
      return YawProfile::Constant(RequireNumber(m, kPsi, heading, locations, "yaw.psi"));
    case 1: {
      const double t = RequireNumber(m, "t_s", {Sign::kAny, "the step time in s"});
      const double to = RequireNumber(m, kTo, {Sign::kAny, "the heading after the step"}, locations, "yaw.psi");
      return YawProfile::Step(t, to, FindNumber(m, kFrom, heading, locations, "yaw.psi_from"));
    }
    case 2: {
      const double t = FindNumber(m, "t_start_s", {Sign::kAny, "the ramp start time in s"}).value_or(0.0);
      const double to = RequireNumber(m, kTo, {Sign::kAny, "the heading at the end of the ramp"}, locations,
                                      "yaw.psi");
      const double rate = RequireNumber(m, kRate, {Sign::kPositive, "a turn rate > 0"}, locations, "yaw.rate");
      const double accel = FindNumber(m, kAccel, {Sign::kPositive, "a yaw acceleration limit > 0"}, locations,
                                      "yaw.accel")
                               .value_or(std::numeric_limits<double>::infinity());
      return YawProfile::Ramp(t, to, rate, accel, FindNumber(m, kFrom, heading, locations, "yaw.psi_from"));
    }
    default:
      return YawProfile::FaceVelocity(
          FindNumber(m, "min_speed_m_s", {Sign::kPositive, "a minimum horizontal speed > 0 m/s"}, locations,
                     "yaw.min_speed")
              .value_or(0.5));
  }
}

// The JSON Schema of each type's mapping (tiltrotor/io/schema.hpp), from the key tables above.
using schema::Json;
Json YawSchema() {
  std::vector<Json> variants;
  for (std::span<const std::string_view> keys : kYawTypeKeys) variants.push_back(schema::Mapping(keys));
  return schema::ByType(kYawTypes, std::move(variants));
}
Json SetpointSchema() {
  constexpr std::string_view kRequired[] = {"type", "position_m"};
  return schema::Mapping(kSetpointKeys, {{"yaw", YawSchema()}, {"position_m", schema::Numbers(3)}}, kRequired);
}
Json StepsSchema() {
  constexpr std::string_view kRequired[] = {"type", "points"}, kPointRequired[] = {"t_s"};
  const Json point = schema::Mapping(kStepPointKeys, {{"position_m", schema::Numbers(3)}}, kPointRequired);
  return schema::Mapping(kStepsKeys, {{"yaw", YawSchema()}, {"points", schema::ListOf(point, 1)}}, kRequired);
}
Json WaypointsSchema() {
  constexpr std::string_view kRequired[] = {"type", "points"};
  const Json point = schema::Mapping(kWaypointKeys, {{"position_m", schema::Numbers(3)}});
  return schema::Mapping(kWaypointsKeys,
                         {{"yaw", YawSchema()}, {"smoothing", schema::Enum(kSmoothingNames)},
                          {"points", schema::ListOf(point, 2)}},
                         kRequired);
}
Json Figure8Schema() {
  constexpr std::string_view kRequired[] = {"type", "center_m", "length_m"};
  return schema::Mapping(kFigure8Keys, {{"yaw", YawSchema()}, {"center_m", schema::Numbers(3)}}, kRequired);
}
Json SpeedProfileSchema() {
  constexpr std::string_view kRequired[] = {"type", "start_m", "speed_m_s", "accel_m_s2", "cruise_s"};
  return schema::Mapping(kSpeedProfileKeys, {{"yaw", YawSchema()}, {"start_m", schema::Numbers(3)}}, kRequired);
}

/// The reference types: the `type:` name, the keys of its mapping, its reader and its schema. A new
/// type is one reader and one schema (here, or in its own file like the mission's) and one row.
struct ReferenceType {
  std::string_view name;
  std::span<const std::string_view> keys;
  std::shared_ptr<const Reference> (*read)(const YamlMap&, FieldLocations*);
  Json (*schema)();
};
const std::vector<ReferenceType>& ReferenceTypes() {
  static const std::vector<ReferenceType> types{
      {"setpoint", kSetpointKeys, ReadSetpoint, SetpointSchema},
      {"steps", kStepsKeys, ReadSteps, StepsSchema},
      {"waypoints", kWaypointsKeys, ReadWaypoints, WaypointsSchema},
      {"figure8", kFigure8Keys, ReadFigure8, Figure8Schema},
      {"speed-profile", kSpeedProfileKeys, ReadSpeedProfile, SpeedProfileSchema},
      {"mission", MissionKeys(), ReadMission, schema::MissionSchema},
  };
  return types;
}
const std::vector<std::string_view>& ReferenceTypeNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const ReferenceType& t : ReferenceTypes()) n.push_back(t.name);
    return n;
  }();
  return names;
}

}  // namespace

schema::Json schema::ReferenceSchema() {
  std::vector<Json> variants;
  for (const ReferenceType& t : ReferenceTypes()) variants.push_back(t.schema());
  return ByType(ReferenceTypeNames(), std::move(variants));
}

std::shared_ptr<const Reference> ReadReference(const YamlValue& value) {
  const ReferenceType& type = ReferenceTypes()[ReadType(value, ReferenceTypeNames(), "reference")];
  const YamlMap m = value.Map(type.keys);
  FieldLocations locations;
  locations.Add("", value);
  try {
    std::shared_ptr<const Reference> reference = type.read(m, &locations);
    const bool has_yaw = std::find(type.keys.begin(), type.keys.end(), "yaw") != type.keys.end();
    if (const auto yaw = has_yaw ? m.Find("yaw") : std::nullopt) {
      const YawProfile profile = ReadYaw(*yaw, &locations);
      if (const auto yaw_type = yaw->Peek("type")) locations.Add("yaw.type", *yaw_type);
      reference = std::make_shared<YawReference>(reference, profile);
    }
    return reference;
  } catch (const ParameterError& e) {
    throw locations.Translate(e);
  }
}

}  // namespace tiltrotor
