// SPDX-License-Identifier: GPL-3.0-or-later
// The reader of a `reference: {type: mission, ...}` mapping (docs/references.md "mission").
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>

#include "reference_config.hpp"
#include "schema_builder.hpp"
#include "tiltrotor/control/references/mission.hpp"

namespace tiltrotor {
namespace {

constexpr std::string_view kKeys[] = {"type", "start_m", "psi", "psi_deg", "t_start_s", "planned_wind_m_s", "legs"};
constexpr std::string_view kLegTypes[] = {"takeoff", "hover", "transition", "cruise", "back-transition", "land"};
constexpr std::string_view kTakeoffKeys[] = {"type", "altitude_m", "climb_rate_m_s", "vertical_accel_m_s2"};
constexpr std::string_view kHoverKeys[] = {"type", "duration_s"};
constexpr std::string_view kTransitionKeys[] = {"type",       "airspeed_m_s", "heading",          "heading_deg",
                                                "accel_m_s2", "yaw_rate_deg_s", "yaw_accel_deg_s2"};
constexpr std::string_view kCruiseKeys[] = {"type",       "airspeed_m_s", "waypoints_m",    "loiter",
                                            "bank_max_deg", "accel_m_s2", "altitude_m", "climb_rate_m_s",
                                            "vertical_accel_m_s2"};
constexpr std::string_view kBackTransitionKeys[] = {"type",         "to_m",    "heading", "heading_deg",
                                                    "decel_m_s2", "bank_max_deg"};
constexpr std::string_view kLandKeys[] = {"type", "altitude_m", "descent_rate_m_s", "vertical_accel_m_s2",
                                          "descend_within_m"};
constexpr std::span<const std::string_view> kLegKeys[] = {kTakeoffKeys, kHoverKeys, kTransitionKeys,
                                                          kCruiseKeys, kBackTransitionKeys, kLandKeys};
constexpr std::string_view kLoiterKeys[] = {"radius_m", "turns", "direction"};
constexpr std::string_view kDirections[] = {"cw", "ccw"};
constexpr double kDeg = 3.14159265358979323846 / 180;
constexpr UnitKey kPsi[] = {{"psi", 1.0, "rad"}, {"psi_deg", kDeg, "deg"}};
constexpr UnitKey kHeading[] = {{"heading", 1.0, "rad"}, {"heading_deg", kDeg, "deg"}};

/// A list of [north, east] points in m.
std::vector<Eigen::Vector2d> ReadPoints2(const YamlValue& v, const std::string& field, FieldLocations* locations) {
  locations->Add(field, v);
  std::vector<Eigen::Vector2d> out;
  const std::vector<YamlValue> items = v.Items("a list of points [north, east] in m");
  if (items.empty()) throw v.Error("expected at least one point [north, east] in m");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::vector<double> p = items[i].Numbers({Sign::kAny, "a point [north, east] in m"}, 2);
    if (p.size() != 2) throw items[i].Error("expected a point [north, east]: two numbers in m");
    out.emplace_back(p[0], p[1]);
  }
  return out;
}

MissionLeg ReadLeg(const YamlValue& value, const std::string& field, FieldLocations* locations) {
  if (!value.IsMap()) value.FailType("a mapping", "a leg mapping {type: takeoff | hover | transition | cruise | "
                                                   "back-transition | land, ...}");
  const auto type_node = value.Peek("type");
  if (!type_node)
    throw value.ErrorAbout(value.ChildPath("type"), "required key 'type' is missing: expected a leg type, one of "
                                                    "takeoff, hover, transition, cruise, back-transition, land");
  const std::size_t type = type_node->Choice(kLegTypes, "leg type");
  const YamlMap m = value.Map(kLegKeys[type]);
  // Each key is read only for the leg types that have it (reading another is a schema error).
  const auto has = [&](std::string_view key) {
    return std::find(kLegKeys[type].begin(), kLegKeys[type].end(), key) != kLegKeys[type].end();
  };
  locations->Add(field, value);
  locations->Add(field + ".type", *type_node);
  MissionLeg leg;
  leg.type = static_cast<MissionLeg::Type>(type);
  const auto at = [&](const char* name) { return field + "." + name; };
  const NumberSpec positive_speed{Sign::kPositive, "a speed > 0 m/s"};
  const NumberSpec positive_accel{Sign::kPositive, "an acceleration > 0 m/s^2"};
  /// An optional number of this leg type's schema, in SI (`to_si` converts its unit).
  const auto number = [&](std::string_view key, const NumberSpec& spec, const char* name,
                          double to_si = 1.0) -> std::optional<double> {
    if (!has(key)) return std::nullopt;
    const auto v = FindNumber(m, key, spec, locations, at(name));
    return v ? std::optional<double>(*v * to_si) : std::nullopt;
  };
  leg.altitude = number("altitude_m", {Sign::kAny, "an altitude in m (up)"}, "altitude");
  leg.vertical_speed = number("climb_rate_m_s", positive_speed, "vertical_speed").value_or(leg.vertical_speed);
  leg.descent_speed = number("descent_rate_m_s", positive_speed, "descent_speed").value_or(leg.descent_speed);
  leg.vertical_accel = number("vertical_accel_m_s2", positive_accel, "vertical_accel").value_or(leg.vertical_accel);
  leg.descend_within =
      number("descend_within_m", {Sign::kNonNegative, "a distance >= 0 m from the point (0: the descent never waits)"},
             "descend_within")
          .value_or(leg.descend_within);
  leg.duration = number("duration_s", {Sign::kNonNegative, "a hover time >= 0 s"}, "duration").value_or(0.0);
  if (leg.type == MissionLeg::Type::kTransition) {
    leg.airspeed = RequireNumber(m, "airspeed_m_s", positive_speed, locations, at("airspeed"));
    leg.heading = RequireNumber(m, kHeading, {Sign::kAny, "the direction of flight from north"}, locations,
                                at("heading"));
  } else {
    leg.airspeed = number("airspeed_m_s", positive_speed, "airspeed").value_or(0.0);
  }
  if (leg.type == MissionLeg::Type::kBackTransition)
    leg.approach_heading = FindNumber(m, kHeading, {Sign::kAny, "the track heading of the final approach, from north"},
                                      locations, at("heading"));
  leg.accel = number("accel_m_s2", positive_accel, "accel")
                  .value_or(number("decel_m_s2", positive_accel, "accel").value_or(leg.accel));
  leg.yaw_rate = number("yaw_rate_deg_s", {Sign::kPositive, "a turn rate > 0 deg/s"}, "yaw_rate", kDeg)
                     .value_or(leg.yaw_rate);
  leg.yaw_accel = number("yaw_accel_deg_s2", {Sign::kPositive, "a yaw acceleration > 0 deg/s^2"}, "yaw_accel", kDeg)
                      .value_or(leg.yaw_accel);
  leg.bank_max = number("bank_max_deg", {Sign::kPositive, "a bank angle in (0, 90) deg"}, "bank_max", kDeg)
                     .value_or(leg.bank_max);
  if (has("waypoints_m"))
    if (const auto w = m.Find("waypoints_m")) leg.waypoints = ReadPoints2(*w, at("waypoints"), locations);
  if (has("to_m"))
    if (const auto to = m.Find("to_m")) {
      const std::vector<double> p = to->Numbers({Sign::kAny, "a point [north, east] in m"}, 2);
      if (p.size() != 2) throw to->Error("expected a point [north, east]: two numbers in m");
      leg.waypoints = {Eigen::Vector2d(p[0], p[1])};
      locations->Add(at("to"), *to);
    }
  if (has("loiter"))
    if (const auto l = m.Find("loiter")) {
      const YamlMap lm = l->Map(kLoiterKeys);
      if (!leg.waypoints.empty()) locations->Add(at("waypoints"), *l);  // "either waypoints or a loiter": here
      const YamlValue turns = lm.Require("turns", "a number of turns > 0");
      leg.loiter_turns = turns.Number({Sign::kPositive, "a number of turns > 0"});
      if (leg.loiter_turns > 1e4) throw turns.Error("value " + turns.Text() + " is out of range: expected at most 10000 turns");
      ReadNumber(lm, "radius_m", {Sign::kPositive, "a loiter radius > 0 m"}, &leg.loiter_radius, locations,
                 at("loiter_radius"));
      if (const auto d = lm.Find("direction")) leg.loiter_clockwise = d->Choice(kDirections, "direction (seen from above)") == 0;
    }
  return leg;
}

}  // namespace

std::span<const std::string_view> MissionKeys() { return kKeys; }

schema::Json schema::MissionSchema() {
  constexpr std::string_view kRequired[] = {"type", "legs"}, kLoiterRequired[] = {"turns"};
  std::vector<Json> legs;
  for (std::span<const std::string_view> keys : kLegKeys) {
    // The structured keys, for the leg types that have them.
    std::vector<Child> children;
    const auto add = [&](std::string_view key, Json value) {
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) children.emplace_back(key, std::move(value));
    };
    add("waypoints_m", ListOf(Numbers(2), 1));
    add("to_m", Numbers(2));
    add("loiter", Mapping(kLoiterKeys, {{"direction", Enum(kDirections)}}, kLoiterRequired));
    legs.push_back(Mapping(keys, std::move(children)));
  }
  return Mapping(kKeys, {{"start_m", Numbers(3)}, {"planned_wind_m_s", Numbers(2)}, {"legs", ListOf(ByType(kLegTypes, std::move(legs)))}}, kRequired);
}

std::shared_ptr<const Reference> ReadMission(const YamlMap& m, FieldLocations* locations) {
  MissionStart start;
  if (const auto s = m.Find("start_m")) {
    start.p_N = s->Vector3({Sign::kAny, "a position: a list of 3 numbers [north, east, down] in m"});
    locations->Add("start", *s);
  }
  start.psi = FindNumber(m, kPsi, {Sign::kAny, "a heading"}).value_or(0.0);
  start.t_start = FindNumber(m, "t_start_s", {Sign::kAny, "a start time in s"}).value_or(0.0);
  if (const auto w = m.Find("planned_wind_m_s")) {
    const std::vector<double> v = w->Numbers({Sign::kAny, "a wind [north, east] in m/s"}, 2);
    if (v.size() != 2) throw w->Error("expected the planned wind [north, east]: two numbers in m/s (where the air goes)");
    start.wind.x() = v[0];
    start.wind.y() = v[1];
    locations->Add("planned_wind", *w);
  }
  const YamlValue legs_node = m.Require("legs", "a list of legs {type: takeoff | hover | transition | cruise | "
                                                "back-transition | land, ...}");
  locations->Add("legs", legs_node);
  const std::vector<YamlValue> items = legs_node.Items("a list of legs");
  if (items.size() > 10000) throw legs_node.Error("expected at most 10000 legs");
  std::vector<MissionLeg> legs;
  for (std::size_t k = 0; k < items.size(); ++k) legs.push_back(ReadLeg(items[k], fmt::format("legs[{}]", k), locations));
  return std::make_shared<MissionReference>(start, std::move(legs));
}

}  // namespace tiltrotor
