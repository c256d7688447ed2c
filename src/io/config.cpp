// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <deque>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/model/component.hpp"
#include "tiltrotor/model/model.hpp"
#include "control_config.hpp"
#include "schema_builder.hpp"
#include "yaml_reader.hpp"

namespace tiltrotor {
namespace {


// ---- vehicle schema ----------------------------------------------------------------------------------

constexpr std::string_view kVehicleKeys[] = {"name", "description", "mass_kg", "inertia_kg_m2", "rotors", "tilt",
                                             "elevons", "wing", "landing_gear", "aero", "components"};
constexpr std::string_view kInertiaKeys[] = {"xx", "yy", "zz", "xy", "xz", "yz"};
constexpr std::string_view kRotorSetKeys[] = {"left", "right", "back"};  // kRotorNames order
constexpr std::string_view kRotorKeys[] = {
    "position_m",    "kT_N_s2",         "kQ_N_m_s2",     "propeller", "spin",       "inertia_kg_m2", "omega_min_rad_s",
    "omega_min_rpm", "omega_max_rad_s", "omega_max_rpm", "tau_up_s",  "tau_down_s", "k_drag_N_s_m"};
constexpr std::string_view kPropellerKeys[] = {"diameter_m", "C_T", "C_Q"};
constexpr UnitKey kOmegaMin[] = {{"omega_min_rad_s", 1.0, "rad/s"},
                                 {"omega_min_rpm", kRpmToRadPerSecond, "rpm"}};
constexpr UnitKey kOmegaMax[] = {{"omega_max_rad_s", 1.0, "rad/s"},
                                 {"omega_max_rpm", kRpmToRadPerSecond, "rpm"}};
constexpr std::string_view kSpinNames[] = {"ccw", "cw"};  // sigma = +1, -1
constexpr std::string_view kTiltKeys[] = {"min",   "min_deg",        "max",           "max_deg",
                                          "tau_s", "rate_max_rad_s", "rate_max_deg_s"};
constexpr UnitKey kTiltMin[] = {{"min", 1.0, "rad"}, {"min_deg", kDegToRad, "deg"}};
constexpr UnitKey kTiltMax[] = {{"max", 1.0, "rad"}, {"max_deg", kDegToRad, "deg"}};
constexpr UnitKey kTiltRate[] = {{"rate_max_rad_s", 1.0, "rad/s"}, {"rate_max_deg_s", kDegToRad, "deg/s"}};
constexpr std::string_view kElevonKeys[] = {"max", "max_deg", "tau_s", "rate_max_rad_s", "rate_max_deg_s"};
constexpr UnitKey kElevonMax[] = {{"max", 1.0, "rad"}, {"max_deg", kDegToRad, "deg"}};
constexpr std::string_view kAeroKeys[] = {"area_m2", "cd", "wetted_area_m2", "reference_length_m",
                                          "center_of_pressure_m"};

Eigen::Matrix3d ReadInertia(const YamlValue& value) {
  const YamlMap m = value.Map(kInertiaKeys);
  const NumberSpec moment{Sign::kPositive, "a moment of inertia > 0 kg m^2"};
  const NumberSpec product{Sign::kAny, "a product of inertia in kg m^2 (I_xy = integral of x y dm)"};
  const double xx = RequireNumber(m, "xx", moment), yy = RequireNumber(m, "yy", moment),
               zz = RequireNumber(m, "zz", moment);
  double xy = 0, xz = 0, yz = 0;
  ReadNumber(m, "xy", product, &xy);
  ReadNumber(m, "xz", product, &xz);
  ReadNumber(m, "yz", product, &yz);
  Eigen::Matrix3d J;
  J << xx, -xy, -xz, -xy, yy, -yz, -xz, -yz, zz;
  return J;
}

/// `propeller: {diameter_m, C_T: [c0, c1, c2], C_Q: [c0, c1, c2]}` (VTOL_SPEC §4).
PropellerParams ReadPropeller(const YamlValue& value, const std::string& field, FieldLocations* locations) {
  const YamlMap m = value.Map(kPropellerKeys);
  locations->Add(field, value);
  PropellerParams p;
  p.diameter = RequireNumber(m, "diameter_m", {Sign::kPositive, "a propeller diameter > 0 m"}, locations,
                             field + ".diameter");
  const auto table = [&](const char* key, const char* what, std::array<double, 3>* out) {
    const std::string expected =
        fmt::format("a list of 3 {} coefficients [c0, c1, c2] of J^0, J^1, J^2 (c0 > 0: static {})", key, what);
    const YamlValue v = m.Require(key, expected);
    const std::vector<double> c = v.Numbers({Sign::kAny, expected}, 3);
    if (c.size() != 3) throw v.Error(fmt::format("value {} has {} elements: expected {}", v.Text(), c.size(), expected));
    std::copy(c.begin(), c.end(), out->begin());
    for (int i = 0; i < 3; ++i) locations->Add(fmt::format("{}.{}[{}]", field, key, i), v);
  };
  table("C_T", "thrust", &p.C_T);
  table("C_Q", "torque", &p.C_Q);
  return p;
}

RotorParams ReadRotor(const YamlValue& value, const std::string& field, FieldLocations* locations) {
  const YamlMap m = value.Map(kRotorKeys);
  locations->Add(field, value);
  const std::string p = field + ".";
  RotorParams r;
  const YamlValue position = m.Require("position_m", "the hub position [x, y, z] in m");
  r.position_B =
      position.Vector3({Sign::kAny, "a hub position: a list of 3 numbers [x, y, z] in m (body FRD)"});
  locations->Add(p + "position", position);
  if (const auto prop = m.Find("propeller")) {
    for (const char* key : {"kT_N_s2", "kQ_N_m_s2"})
      if (const auto k = m.Find(key))
        throw k->Error(fmt::format("value {} is not allowed here: a rotor with a 'propeller' gets its thrust and "
                                   "torque from the propeller's C_T and C_Q (give either kT_N_s2/kQ_N_m_s2 or "
                                   "propeller)",
                                   k->Text()));
    r.propeller = ReadPropeller(*prop, p + "propeller", locations);
  } else {
    r.k_T = RequireNumber(m, "kT_N_s2",
                          {Sign::kNonNegative, "a thrust coefficient >= 0 N s^2 (or a 'propeller' mapping)"},
                          locations, p + "k_T");
    ReadNumber(m, "kQ_N_m_s2", {Sign::kNonNegative, "a drag-torque coefficient >= 0 N m s^2"}, &r.k_Q,
               locations, p + "k_Q");
  }
  const YamlValue spin = m.Require("spin", "the spin sense ccw or cw (seen from above)");
  r.sigma = spin.Choice(kSpinNames, "spin sense (seen from above with the thrust axis up)") == 0 ? +1 : -1;
  locations->Add(p + "spin", spin);
  ReadNumber(m, "inertia_kg_m2", {Sign::kNonNegative, "a rotor polar inertia >= 0 kg m^2"}, &r.inertia,
             locations, p + "inertia");
  const auto min = ReadNumber(m, kOmegaMin, {Sign::kNonNegative, "a minimum rotor speed >= 0"}, &r.omega_min,
                              locations, p + "omega_min");
  const auto max = ReadNumber(m, kOmegaMax, {Sign::kPositive, "a maximum rotor speed > 0"}, &r.omega_max,
                              locations, p + "omega_max");
  if (!min && max) locations->Add(p + "omega_min", *max);  // omega_min >= omega_max: blame the limit given
  ReadNumber(m, "tau_up_s", {Sign::kPositive, "a spin-up time constant > 0 s"}, &r.tau_up, locations,
             p + "tau_up");
  ReadNumber(m, "tau_down_s", {Sign::kPositive, "a spin-down time constant > 0 s"}, &r.tau_down, locations,
             p + "tau_down");
  ReadNumber(m, "k_drag_N_s_m", {Sign::kNonNegative, "an H-force coefficient >= 0 N s/m"}, &r.k_drag,
             locations, p + "k_drag");
  return r;
}

TiltServoParams ReadTilt(const YamlValue& value, FieldLocations* locations) {
  const YamlMap m = value.Map(kTiltKeys);
  locations->Add("tilt", value);
  TiltServoParams t;
  const auto min =
      ReadNumber(m, kTiltMin, {Sign::kAny, "a tilt limit"}, &t.delta_min, locations, "tilt.delta_min");
  const auto max =
      ReadNumber(m, kTiltMax, {Sign::kAny, "a tilt limit"}, &t.delta_max, locations, "tilt.delta_max");
  if (!min && max) locations->Add("tilt.delta_min", *max);  // reversed limits: blame the limit given
  ReadNumber(m, "tau_s", {Sign::kPositive, "a servo time constant > 0 s"}, &t.tau, locations, "tilt.tau");
  ReadNumber(m, kTiltRate, {Sign::kPositive, "a tilt rate limit > 0"}, &t.rate_max, locations,
             "tilt.rate_max");
  return t;
}

/// The reader's sign constraint of a wing number's.
Sign ReaderSign(WingNumber::Sign s) {
  switch (s) {
    case WingNumber::Sign::kPositive: return Sign::kPositive;
    case WingNumber::Sign::kNonNegative: return Sign::kNonNegative;
    case WingNumber::Sign::kAny: break;
  }
  return Sign::kAny;
}
/// The wing block's keys: the numbers of WingNumbers() and the aerodynamic reference point.
const std::vector<std::string_view>& WingKeys() {
  static const std::vector<std::string_view> keys = [] {
    std::vector<std::string_view> k;
    for (const WingNumber& w : WingNumbers()) k.push_back(w.key);
    k.push_back("aerodynamic_center_m");
    return k;
  }();
  return keys;
}
WingParams ReadWing(const YamlValue& value, FieldLocations* locations) {
  const YamlMap m = value.Map(WingKeys());
  locations->Add("wing", value);
  WingParams w;
  for (const WingNumber& k : WingNumbers()) {
    const NumberSpec spec{ReaderSign(k.sign), std::string(k.expected)};
    const std::string field = WingField(k.key);
    if (k.required)
      w.*k.field = RequireNumber(m, k.key, spec, locations, field) * k.to_si;
    else if (ReadNumber(m, k.key, spec, &(w.*k.field), locations, field))
      w.*k.field *= k.to_si;
  }
  ReadVector3(m, "aerodynamic_center_m", {Sign::kAny, "a point: a list of 3 numbers [x, y, z] in m (body FRD)"},
              &w.r_ac_B, locations, "wing.r_ac_B");
  return w;
}

constexpr std::string_view kLandingGearKeys[] = {"points_m", "stiffness_N_m", "damping_N_s_m", "friction",
                                                 "friction_speed_m_s"};

LandingGearParams ReadLandingGear(const YamlValue& value, FieldLocations* locations) {
  const YamlMap m = value.Map(kLandingGearKeys);
  locations->Add("landing_gear", value);
  LandingGearParams g;
  const YamlValue points = m.Require("points_m", "a list of contact points [x, y, z] in m (body FRD)");
  locations->Add("landing_gear.points", points);
  const std::vector<YamlValue> items = points.Items("a list of contact points [x, y, z] in m (body FRD)");
  if (items.empty()) throw points.Error("landing gear needs at least one contact point [x, y, z] in m");
  for (std::size_t i = 0; i < items.size(); ++i) {
    locations->Add(fmt::format("landing_gear.points[{}]", i), items[i]);
    g.points_B.push_back(items[i].Vector3({Sign::kAny, "a point: a list of 3 numbers [x, y, z] in m (body FRD)"}));
  }
  g.stiffness = RequireNumber(m, "stiffness_N_m", {Sign::kPositive, "a spring stiffness per point > 0 N/m"}, locations,
                              "landing_gear.stiffness");
  ReadNumber(m, "damping_N_s_m", {Sign::kNonNegative, "a damping per point >= 0 N s/m"}, &g.damping, locations,
             "landing_gear.damping");
  ReadNumber(m, "friction", {Sign::kNonNegative, "a Coulomb friction coefficient >= 0"}, &g.friction, locations,
             "landing_gear.friction");
  ReadNumber(m, "friction_speed_m_s", {Sign::kPositive, "a friction regularisation speed > 0 m/s"},
             &g.friction_speed, locations, "landing_gear.friction_speed");
  return g;
}

ElevonServoParams ReadElevons(const YamlValue& value, FieldLocations* locations) {
  const YamlMap m = value.Map(kElevonKeys);
  locations->Add("elevons", value);
  ElevonServoParams e;
  ReadNumber(m, kElevonMax, {Sign::kPositive, "an elevon deflection limit > 0 (|eta| <= max)"}, &e.eta_max, locations,
             "elevons.eta_max");
  ReadNumber(m, "tau_s", {Sign::kPositive, "a servo time constant > 0 s"}, &e.tau, locations, "elevons.tau");
  ReadNumber(m, kTiltRate, {Sign::kPositive, "an elevon rate limit > 0"}, &e.rate_max, locations,
             "elevons.rate_max");
  return e;
}

AeroParams ReadAero(const YamlValue& value, FieldLocations* locations) {
  const YamlMap m = value.Map(kAeroKeys);
  locations->Add("aero", value);
  AeroParams a;
  ReadVector3(m, "area_m2", {Sign::kNonNegative, "a list of 3 projected areas >= 0 m^2 (x, y, z)"}, &a.area,
              locations, "aero.area");
  ReadVector3(m, "cd", {Sign::kNonNegative, "a list of 3 drag coefficients >= 0 (x, y, z)"}, &a.cd, locations,
              "aero.cd");
  ReadVector3(m, "wetted_area_m2", {Sign::kNonNegative, "a list of 3 wetted areas >= 0 m^2 (x, y, z)"},
              &a.wetted_area, locations, "aero.wetted_area");
  ReadNumber(m, "reference_length_m", {Sign::kPositive, "a reference length > 0 m"}, &a.reference_length,
             locations, "aero.reference_length");
  ReadVector3(m, "center_of_pressure_m",
              {Sign::kAny, "a point: a list of 3 numbers [x, y, z] in m (body FRD)"}, &a.center_of_pressure_B,
              locations, "aero.center_of_pressure");
  return a;
}

/// `components:` switches the given components on or off; the others keep their defaults.
void ReadComponents(const YamlValue& value, ComponentSwitches* s, FieldLocations* locations) {
  static const std::vector<std::string_view>& names = ComponentNames();
  const YamlMap m = value.Map(names);
  for (std::string_view name : names)
    if (const auto v = m.Find(name)) {
      s->Set(name, v->Bool("true or false"));
      locations->Add("components." + std::string(name), *v);
    }
}

/// A vehicle mapping (the root of a vehicle file or a scenario's inline `vehicle:`), validated.
VehicleParams ParseVehicle(const YamlValue& value) {
  FieldLocations locations;
  locations.Add("", value);
  const YamlMap m = value.Map(kVehicleKeys);
  VehicleParams v;
  if (const auto name = m.Find("name")) v.name = name->String("a vehicle name");
  if (const auto d = m.Find("description")) d->String("a description (text)");
  v.mass = RequireNumber(m, "mass_kg", {Sign::kPositive, "a mass > 0 kg"}, &locations, "mass");
  const YamlValue inertia =
      m.Require("inertia_kg_m2", "the inertia mapping {xx, yy, zz, xy, xz, yz} in kg m^2");
  v.inertia = ReadInertia(inertia);
  locations.Add("inertia", inertia);
  const YamlValue rotors = m.Require("rotors", "the rotor mappings left, right and back");
  const YamlMap rm = rotors.Map(kRotorSetKeys);
  locations.Add("rotors", rotors);
  for (int i = 0; i < 3; ++i)
    v.rotors[i] =
        ReadRotor(rm.Require(kRotorSetKeys[i], fmt::format("the {} rotor's mapping", kRotorSetKeys[i])),
                  fmt::format("rotors.{}", kRotorNames[i]), &locations);
  if (const auto tilt = m.Find("tilt")) v.tilt = ReadTilt(*tilt, &locations);
  if (const auto elevons = m.Find("elevons")) v.elevons = ReadElevons(*elevons, &locations);
  if (const auto wing = m.Find("wing")) {
    v.wing = ReadWing(*wing, &locations);
    v.components.Set("wing", true);  // a vehicle with a wing flies with it unless `components` says otherwise
  }
  if (const auto gear = m.Find("landing_gear")) {
    v.landing_gear = ReadLandingGear(*gear, &locations);
    v.components.Set("ground_contact", true);  // as the wing: on unless `components` says otherwise
  }
  if (const auto aero = m.Find("aero")) v.aero = ReadAero(*aero, &locations);
  if (const auto c = m.Find("components")) ReadComponents(*c, &v.components, &locations);
  try {
    v.Validate();
  } catch (const ParameterError& e) {
    throw locations.Translate(e);
  }
  return v;
}

VehicleParams LoadVehicleFile(const std::filesystem::path& file, std::string note,
                              std::vector<SourceFile>* sources = nullptr) {
  const YamlDocument doc = ParseYamlFile(file, std::move(note));
  VehicleParams v = ParseVehicle(YamlValue::Root(doc));
  if (sources) sources->push_back({file.string(), doc.text});
  return v;
}

// ---- scenario schema ---------------------------------------------------------------------------------

constexpr std::string_view kScenarioKeys[] = {
    "name",       "description",   "vehicle",           "duration_s", "environment",
    "wind",       "initial_state", "initial_actuators", "inputs",     "actuators",
    "integrator", "output",        "termination",       "control",    "faults"};
constexpr std::string_view kFaultKeys[] = {"rotor_thrust_scale"};
constexpr std::string_view kEnvironmentKeys[] = {"gravity_m_s2", "origin_altitude_m", "atmosphere"};
constexpr std::string_view kAtmosphereNames[] = {"isa", "constant"};
constexpr std::string_view kWindKeys[] = {"constant_m_s", "gusts", "turbulence"};
constexpr std::string_view kGustKeys[] = {"t_start_s", "duration_s", "amplitude_m_s"};
constexpr std::string_view kTurbulenceKeys[] = {
    "intensity", "w20_m_s", "altitude_m", "sigma_m_s", "scale_length_m", "airspeed_m_s", "sample_rate_hz", "seed"};
constexpr std::string_view kIntensityNames[] = {"light", "moderate", "severe"};
constexpr double kIntensityW20[] = {7.7, 15.4, 23.1};  // wind speed at 20 ft [m/s] (MIL-F-8785C)
constexpr std::string_view kInitialStateKeys[] = {"x",   "y",       "z",     "u",         "v",   "w",
                                                  "phi", "phi_deg", "theta", "theta_deg", "psi", "psi_deg",
                                                  "p",   "p_deg_s", "q",     "q_deg_s",   "r",   "r_deg_s"};
constexpr UnitKey kStateX[] = {{"x", 1.0, {}}};
constexpr UnitKey kStateY[] = {{"y", 1.0, {}}};
constexpr UnitKey kStateZ[] = {{"z", 1.0, {}}};
constexpr UnitKey kStateU[] = {{"u", 1.0, {}}};
constexpr UnitKey kStateV[] = {{"v", 1.0, {}}};
constexpr UnitKey kStateW[] = {{"w", 1.0, {}}};
constexpr UnitKey kStatePhi[] = {{"phi", 1.0, "rad"}, {"phi_deg", kDegToRad, "deg"}};
constexpr UnitKey kStateTheta[] = {{"theta", 1.0, "rad"}, {"theta_deg", kDegToRad, "deg"}};
constexpr UnitKey kStatePsi[] = {{"psi", 1.0, "rad"}, {"psi_deg", kDegToRad, "deg"}};
constexpr UnitKey kStateP[] = {{"p", 1.0, "rad/s"}, {"p_deg_s", kDegToRad, "deg/s"}};
constexpr UnitKey kStateQ[] = {{"q", 1.0, "rad/s"}, {"q_deg_s", kDegToRad, "deg/s"}};
constexpr UnitKey kStateR[] = {{"r", 1.0, "rad/s"}, {"r_deg_s", kDegToRad, "deg/s"}};
/// The 12 states in [x y z u v w phi theta psi p q r] order, with the phrase for messages.
struct StateKey {
  std::span<const UnitKey> spellings;
  std::string_view expected;
};
constexpr StateKey kStates[12] = {{kStateX, "a north position in m"},
                                  {kStateY, "an east position in m"},
                                  {kStateZ, "a down position in m (altitude above the origin is -z)"},
                                  {kStateU, "a body x velocity in m/s"},
                                  {kStateV, "a body y velocity in m/s"},
                                  {kStateW, "a body z velocity in m/s"},
                                  {kStatePhi, "a roll angle"},
                                  {kStateTheta, "a pitch angle strictly between -90 and 90 deg"},
                                  {kStatePsi, "a yaw angle"},
                                  {kStateP, "a body roll rate"},
                                  {kStateQ, "a body pitch rate"},
                                  {kStateR, "a body yaw rate"}};

constexpr std::string_view kTerminationKeys[] = {"ground_altitude_m", "max_speed_m_s", "max_rate_rad_s",
                                                 "max_rate_deg_s", "max_distance_m", "touchdown_speed_max_m_s"};
constexpr UnitKey kMaxRate[] = {{"max_rate_rad_s", 1.0, "rad/s"}, {"max_rate_deg_s", kDegToRad, "deg/s"}};
constexpr std::string_view kActuatorsKeys[] = {"ideal"};
constexpr std::string_view kIntegratorKeys[] = {"type", "dt_s", "rtol", "atol", "dt_min_s", "linearization_rate_hz"};
constexpr std::string_view kOutputKeys[] = {"rate_hz"};

/// The input-channel keys of one vehicle's actuator layout (optionally after some leading keys): each
/// channel in SI (`omega_l` rad/s, `delta_l` rad, `eta_l` rad) and in its boundary unit
/// (`omega_l_rpm`, `delta_l_deg`, `eta_l_deg`), in layout order.
class ChannelKeys {
 public:
  ChannelKeys(const ActuatorLayout& layout, std::initializer_list<std::string_view> leading) : layout_(layout) {
    keys_.assign(leading.begin(), leading.end());
    for (const ActuatorChannel& c : layout.channels()) {
      const bool speed = c.kind == ActuatorKind::kRotorSpeed;
      storage_.push_back(c.name);
      const std::string& si = storage_.back();
      storage_.push_back(c.name + (speed ? "_rpm" : "_deg"));
      const std::string& other = storage_.back();
      spellings_.push_back({UnitKey{si, 1.0, c.unit()},
                            UnitKey{other, speed ? kRpmToRadPerSecond : kDegToRad, speed ? "rpm" : "deg"}});
      keys_.push_back(si);
      keys_.push_back(other);
    }
  }
  ChannelKeys(const ChannelKeys&) = delete;
  ChannelKeys& operator=(const ChannelKeys&) = delete;

  std::span<const UnitKey> Spellings(int channel) const { return spellings_[static_cast<std::size_t>(channel)]; }
  std::span<const std::string_view> Keys() const { return keys_; }

  /// The mapping `value` read against these keys; a key that is a channel of another vehicle layout
  /// (e.g. `eta_l` for a vehicle without elevons) is reported as such, naming the vehicle's channels.
  YamlMap Map(const YamlValue& value) const {
    if (value.IsMap()) {
      VehicleParams with_elevons;
      with_elevons.elevons = ElevonServoParams{};
      const ChannelKeys all(ActuatorLayout(with_elevons), {});
      for (const auto& kv : value.node()) {
        const std::string key = kv.first.Scalar();
        const auto known = [&key](std::span<const std::string_view> keys) {
          return std::find(keys.begin(), keys.end(), key) != keys.end();
        };
        if (!known(keys_) && known(all.Keys()))
          throw YamlValue(value.document(), kv.second, value.ChildPath(key), kv.first.Mark())
              .Error(fmt::format("this vehicle has no actuator channel '{}'; its channels are {}", key,
                                 fmt::join(layout_.names(), ", ")));
      }
    }
    return value.Map(keys_);
  }

 private:
  const ActuatorLayout& layout_;
  std::deque<std::string> storage_;  ///< the key texts (stable addresses for the string_views)
  std::vector<std::array<UnitKey, 2>> spellings_;
  std::vector<std::string_view> keys_;
};

/// The reading of one term type's mapping `m` (the `type:` is read first to pick the row); the
/// channel's unit applies to its values. Adding a term type is one function and one row.
using TermReader = void (*)(const YamlMap& m, const YamlValue& value, const UnitKey& unit, ScheduleTerm* term);

NumberSpec AnyIn(const UnitKey& unit) { return {Sign::kAny, fmt::format("a number in {}", unit.unit)}; }

void ReadConstantTerm(const YamlMap& m, const YamlValue&, const UnitKey& unit, ScheduleTerm* term) {
  term->value = RequireNumber(m, "value", AnyIn(unit)) * unit.to_si;
}

void ReadTrimTerm(const YamlMap&, const YamlValue& value, const UnitKey&, ScheduleTerm* term) {
  term->type = ScheduleTerm::Type::kTrim;  // resolved when the scenario runs (sim/scenario.hpp: ResolvedInputs)
  term->where = value.Location();
}

void ReadStepTerm(const YamlMap& m, const YamlValue&, const UnitKey& unit, ScheduleTerm* term) {
  term->type = ScheduleTerm::Type::kStep;
  term->t_start = RequireNumber(m, "t_s", {Sign::kAny, "a step time in s"});
  term->value = RequireNumber(m, "value", AnyIn(unit)) * unit.to_si;
}

void ReadRampTerm(const YamlMap& m, const YamlValue&, const UnitKey& unit, ScheduleTerm* term) {
  term->type = ScheduleTerm::Type::kRamp;
  term->t_start = RequireNumber(m, "t_start_s", {Sign::kAny, "a ramp start time in s"});
  const YamlValue end = m.Require("t_end_s", "a ramp end time in s");
  term->t_end = end.Number({Sign::kAny, "a ramp end time in s"});
  if (!(term->t_end > term->t_start))
    throw end.Error(fmt::format("value {} is out of range: expected a ramp end time > t_start_s = {:g} s",
                                end.Text(), term->t_start));
  term->from = RequireNumber(m, "from", AnyIn(unit)) * unit.to_si;
  term->to = RequireNumber(m, "to", AnyIn(unit)) * unit.to_si;
}

void ReadTableTerm(const YamlMap& m, const YamlValue&, const UnitKey& unit, ScheduleTerm* term) {
  term->type = ScheduleTerm::Type::kTable;
  const YamlValue t = m.Require("t_s", "a list of >= 2 strictly increasing times in s");
  term->table_t = t.Numbers({Sign::kAny, "a list of >= 2 strictly increasing times in s"}, 2);
  const std::vector<YamlValue> times = t.Items("a list");
  for (std::size_t k = 1; k < term->table_t.size(); ++k)
    if (!(term->table_t[k] > term->table_t[k - 1]))
      throw times[k].Error(
          fmt::format("value {} is out of range: expected a time > the previous one ({:g} s); "
                      "table times must be strictly increasing",
                      times[k].Text(), term->table_t[k - 1]));
  const YamlValue v = m.Require("value", "a list of values, one per time");
  const std::string expected =
      fmt::format("a list of {} values in {} (one per entry of t_s)", term->table_t.size(), unit.unit);
  term->table_value = v.Numbers({Sign::kAny, expected}, 0);
  if (term->table_value.size() != term->table_t.size())
    throw v.Error(fmt::format("value {} has {} elements: expected {}", v.Text(), term->table_value.size(),
                              expected));
  for (double& x : term->table_value) x *= unit.to_si;
}

constexpr UnitKey kSinePhase[] = {{"phase", 1.0, "rad"}, {"phase_deg", kDegToRad, "deg"}};

void ReadSineTerm(const YamlMap& m, const YamlValue&, const UnitKey& unit, ScheduleTerm* term) {
  term->type = ScheduleTerm::Type::kSine;
  term->amplitude = RequireNumber(m, "amplitude", AnyIn(unit)) * unit.to_si;
  term->frequency = RequireNumber(m, "frequency_hz", {Sign::kNonNegative, "a frequency >= 0 Hz"});
  ReadNumber(m, kSinePhase, {Sign::kAny, "a phase"}, &term->phase);
}

/// Schedule term types: the `type:` name, the keys of its mapping, its reader.
struct TermType {
  std::string_view name;
  std::span<const std::string_view> keys;
  TermReader read;
};
constexpr std::string_view kConstantTermKeys[] = {"type", "value"};
constexpr std::string_view kTrimTermKeys[] = {"type"};
constexpr std::string_view kStepTermKeys[] = {"type", "t_s", "value"};
constexpr std::string_view kRampTermKeys[] = {"type", "t_start_s", "t_end_s", "from", "to"};
constexpr std::string_view kTableTermKeys[] = {"type", "t_s", "value"};
constexpr std::string_view kSineTermKeys[] = {"type", "amplitude", "frequency_hz", "phase", "phase_deg"};
constexpr TermType kTermTypes[] = {{"constant", kConstantTermKeys, ReadConstantTerm},
                                   {"trim", kTrimTermKeys, ReadTrimTerm},
                                   {"step", kStepTermKeys, ReadStepTerm},
                                   {"ramp", kRampTermKeys, ReadRampTerm},
                                   {"table", kTableTermKeys, ReadTableTerm},
                                   {"sine", kSineTermKeys, ReadSineTerm}};
constexpr std::array<std::string_view, std::size(kTermTypes)> kTermTypeNames = [] {
  std::array<std::string_view, std::size(kTermTypes)> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = kTermTypes[i].name;
  return names;
}();

/// One schedule term (a number is a constant); the channel's unit applies to its values.
ScheduleTerm ReadTerm(const YamlValue& value, const UnitKey& unit) {
  ScheduleTerm term;
  if (value.IsScalar()) {
    term.value =
        value.Number({Sign::kAny, fmt::format("a number in {}, a term mapping {{type: ...}} or a list of "
                                              "terms",
                                              unit.unit)}) *
        unit.to_si;
    return term;
  }
  if (!value.IsMap())
    value.FailType("a term", fmt::format("a number in {} or a term mapping {{type: ...}}", unit.unit));
  const auto type_value = value.Peek("type");
  if (!type_value)
    throw value.ErrorAbout(value.ChildPath("type"),
                           fmt::format("required key 'type' is missing (in the term that starts here): expected "
                                       "one of {}",
                                       fmt::join(kTermTypeNames, ", ")));
  const TermType& type = kTermTypes[type_value->Choice(kTermTypeNames, "term type")];
  type.read(value.Map(type.keys), value, unit, &term);
  return term;
}

/// A channel: a number, one term mapping or a list of terms (summed).
std::vector<ScheduleTerm> ReadChannel(const YamlValue& value, const UnitKey& unit) {
  std::vector<ScheduleTerm> terms;
  if (value.IsSequence()) {
    for (const YamlValue& item : value.Items("a list of terms"))
      terms.push_back(ReadTerm(item, unit));
  } else {
    terms.push_back(ReadTerm(value, unit));
  }
  return terms;
}

InputSchedule ReadInputs(const YamlValue& value, const ActuatorLayout& layout, double* rate,
                         FieldLocations* locations) {
  const ChannelKeys keys(layout, {"rate_hz"});
  const YamlMap m = keys.Map(value);
  ReadNumber(m, "rate_hz", {Sign::kPositive, "a command update rate > 0 Hz"}, rate, locations, "input_rate");
  std::vector<std::vector<ScheduleTerm>> channels(static_cast<std::size_t>(layout.size()));
  for (int i = 0; i < layout.size(); ++i)
    if (const auto given = m.FindOneOf(keys.Spellings(i)))
      channels[static_cast<std::size_t>(i)] = ReadChannel(given->first, given->second);
  return InputSchedule(std::move(channels));
}

/// `initial_actuators`: `commanded` (none) or every channel of the vehicle, within the actuator limits.
std::optional<InputVector<double>> ReadInitialActuators(const YamlValue& value, const ActuatorLayout& layout) {
  const std::string all = fmt::format("a mapping of the {} channels {}", layout.size(), fmt::join(layout.names(), ", "));
  if (!value.IsMap()) {
    constexpr std::string_view kModes[] = {"commanded"};
    const std::string expected = "'commanded' or " + all;
    if (!value.IsScalar()) value.FailType("a mode", expected);
    value.Choice(kModes, "initial_actuators mode (" + expected + ")");
    return std::nullopt;
  }
  const ChannelKeys keys(layout, {});
  const YamlMap m = keys.Map(value);
  InputVector<double> u(layout.size());
  for (int i = 0; i < layout.size(); ++i) {
    const ActuatorChannel& c = layout[i];
    const auto [v, unit] = m.RequireOneOf(keys.Spellings(i), "the channel's actual position at t = 0");
    const double to_si = unit.to_si;
    const std::string what =
        c.kind == ActuatorKind::kRotorSpeed ? fmt::format("a {} rotor speed", kRotorNames[c.target])
        : c.kind == ActuatorKind::kTilt     ? fmt::format("a {} tilt angle", kRotorNames[c.target])
                                            : fmt::format("a {} elevon angle", c.target == kElevonLeft ? "left" : "right");
    const std::string expected = fmt::format("{} in [{:.6g}, {:.6g}] {} (the vehicle's limits)", what,
                                             c.min / to_si, c.max / to_si, unit.unit);
    u[i] = v.Number({Sign::kAny, expected}) * to_si;
    if (u[i] < c.min || u[i] > c.max)
      throw v.Error(fmt::format("value {} is out of range: expected {}", v.Text(), expected));
  }
  return u;
}

/// The `wind:` mapping of a run of `duration` [s] (the turbulence it generates is bounded).
WindParams ReadWind(const YamlValue& value, double default_altitude, double duration) {
  const YamlMap m = value.Map(kWindKeys);
  WindParams w;
  ReadVector3(m, "constant_m_s",
              {Sign::kAny, "a wind velocity: a list of 3 numbers [north, east, down] in m/s"}, &w.constant_N);
  if (const auto gusts = m.Find("gusts")) {
    for (const YamlValue& item :
         gusts->Items("a list of gust mappings {t_start_s, duration_s, amplitude_m_s}")) {
      const YamlMap g = item.Map(kGustKeys);
      GustParams gust;
      gust.t_start = RequireNumber(g, "t_start_s", {Sign::kAny, "a gust start time in s"});
      gust.duration = RequireNumber(g, "duration_s", {Sign::kPositive, "a gust duration > 0 s"});
      gust.amplitude_N = g.Require("amplitude_m_s", "the peak gust velocity [north, east, down] in m/s")
                             .Vector3({Sign::kAny,
                                       "a peak gust velocity: a list of 3 numbers [north, east, down] "
                                       "in m/s"});
      w.gusts.push_back(gust);
    }
  }
  if (const auto turbulence = m.Find("turbulence")) {
    const YamlMap t = turbulence->Map(kTurbulenceKeys);
    // One of three ways to give it: an intensity class or the wind at 20 ft W20 (MIL-F-8785C's low-
    // altitude model, with the altitude), or the RMS intensities (with the scale lengths).
    const std::optional<YamlValue> ways[] = {t.Find("intensity"), t.Find("w20_m_s"), t.Find("sigma_m_s")};
    const YamlValue* first = nullptr;
    for (const auto& way : ways) {
      if (!way) continue;
      if (!first || way->node().Mark().pos < first->node().Mark().pos) first = &*way;
    }
    for (const auto& way : ways)
      if (way && &*way != first)
        throw way->Error(fmt::format("value {} conflicts with '{}' (line {}): give one of 'intensity' or 'w20_m_s' "
                                     "(with 'altitude_m') or 'sigma_m_s' (with 'scale_length_m')",
                                     way->Text(), first->path(), first->node().Mark().line + 1));
    const auto& [intensity, w20_value, sigma] = ways;
    TurbulenceParams tp;
    if (intensity || w20_value) {
      if (const auto s = t.Find("scale_length_m"))
        throw s->Error(fmt::format("value {} is not allowed here: expected 'scale_length_m' only with 'sigma_m_s' "
                                   "(with '{}' the scale lengths follow from the altitude)",
                                   s->Text(), intensity ? "intensity" : "w20_m_s"));
      const double w20 = intensity ? kIntensityW20[intensity->Choice(kIntensityNames, "turbulence intensity")]
                                   : w20_value->Number({Sign::kNonNegative, "a wind speed at 20 ft >= 0 m/s"});
      double altitude = default_altitude;
      ReadNumber(t, "altitude_m", {Sign::kNonNegative, "an altitude above ground >= 0 m"}, &altitude);
      tp = LowAltitudeTurbulence(w20, std::max(altitude, 3.0));
    } else if (sigma) {
      if (const auto a = t.Find("altitude_m"))
        throw a->Error(fmt::format(
            "value {} is not allowed here: expected 'altitude_m' only with 'intensity' or 'w20_m_s'", a->Text()));
      tp.sigma = sigma->Vector3({Sign::kNonNegative, "a list of 3 RMS intensities >= 0 m/s (u, v, w)"});
      ReadVector3(t, "scale_length_m", {Sign::kPositive, "a list of 3 scale lengths > 0 m (u, v, w)"},
                  &tp.scale_length);
    } else {
      throw turbulence->ErrorAbout(
          turbulence->ChildPath("intensity"),
          "required key 'intensity', 'w20_m_s' or 'sigma_m_s' is missing (in the mapping that starts "
          "here): expected an intensity class light, moderate or severe, the wind speed at 20 ft "
          "w20_m_s, or explicit RMS intensities sigma_m_s");
    }
    double airspeed = 0;
    if (ReadNumber(t, "airspeed_m_s", {Sign::kPositive, "a convection airspeed > 0 m/s"}, &airspeed))
      tp.airspeed = airspeed;
    FieldLocations locations;
    locations.Add("turbulence", *turbulence);
    ReadNumber(t, "sample_rate_hz", {Sign::kPositive, "a sample rate > 0 Hz"}, &tp.sample_rate, &locations,
               "turbulence.sample_rate");
    try {
      CheckTurbulenceSamples(tp, duration);
    } catch (const ParameterError& e) {
      throw locations.Translate(e);
    }
    if (const auto seed = t.Find("seed")) tp.seed = seed->Unsigned("a random seed: an integer >= 0");
    w.turbulence = tp;
  }
  return w;
}

Vector12<double> ReadInitialState(const YamlValue& value) {
  const YamlMap m = value.Map(kInitialStateKeys);
  Vector12<double> x = Vector12<double>::Zero();
  for (int i = 0; i < 12; ++i) {
    double xi = 0;
    const auto v = ReadNumber(m, kStates[i].spellings, {Sign::kAny, std::string(kStates[i].expected)}, &xi);
    if (i == 7 && v && !(std::abs(xi) < std::numbers::pi / 2))
      throw v->Error(
          fmt::format("value {} is out of range: expected a pitch angle strictly between -90 and 90 deg "
                      "(the Z-Y-X Euler angles are singular at +-90 deg)",
                      v->Text()));
    x[i] = xi;
  }
  return x;
}

// The readers of SimulationOptions' parts record where each field was given, under its name in
// SimulationOptions::Validate()'s errors.

TerminationOptions ReadTermination(const YamlValue& value, FieldLocations* locations) {
  const YamlMap m = value.Map(kTerminationKeys);
  TerminationOptions t;
  if (const auto g = m.Find("ground_altitude_m"); g && !g->IsNull())
    t.ground_altitude = g->Number({Sign::kAny, "a ground height above the origin in m, or null (no ground)"});
  ReadNumber(m, "max_speed_m_s", {Sign::kPositive, "a speed limit > 0 m/s"}, &t.max_speed, locations,
             "termination.max_speed");
  ReadNumber(m, kMaxRate, {Sign::kPositive, "an angular-rate limit > 0"}, &t.max_rate, locations,
             "termination.max_rate");
  ReadNumber(m, "max_distance_m", {Sign::kPositive, "a distance limit > 0 m"}, &t.max_distance, locations,
             "termination.max_distance");
  ReadNumber(m, "touchdown_speed_max_m_s", {Sign::kPositive, "a touchdown descent-speed limit > 0 m/s"},
             &t.touchdown_speed_max, locations, "termination.touchdown_speed_max");
  return t;
}

IntegratorOptions ReadIntegrator(const YamlValue& value, FieldLocations* locations) {
  const YamlMap m = value.Map(kIntegratorKeys);
  IntegratorOptions o;
  if (const auto type = m.Find("type"))
    o.type = static_cast<IntegratorType>(type->Choice(IntegratorTypeNames(), "integrator type"));
  ReadNumber(m, "dt_s", {Sign::kPositive, "a time step > 0 s"}, &o.dt, locations, "integrator.dt");
  ReadNumber(m, "rtol", {Sign::kPositive, "a relative tolerance > 0"}, &o.rtol, locations, "integrator.rtol");
  ReadNumber(m, "atol", {Sign::kPositive, "an absolute tolerance > 0"}, &o.atol, locations, "integrator.atol");
  ReadNumber(m, "dt_min_s", {Sign::kPositive, "a minimum step > 0 s"}, &o.dt_min, locations, "integrator.dt_min");
  ReadNumber(m, "linearization_rate_hz", {Sign::kPositive, "a linearization rate > 0 Hz"}, &o.linearization_rate,
             locations, "integrator.linearization_rate");
  return o;
}

/// `file` names the scenario (its stem is the default name); `base_dir` resolves the `vehicle:` and
/// `control.controller:` paths.
Scenario ParseScenario(const std::filesystem::path& file, const std::filesystem::path& base_dir,
                       const YamlValue& root) {
  const YamlMap m = root.Map(kScenarioKeys);
  Scenario s;
  s.sources.push_back({file.string(), root.document().text});
  std::error_code ec;
  s.base_dir = std::filesystem::absolute(base_dir, ec).lexically_normal().string();
  s.name = file.stem().string();
  if (const auto name = m.Find("name")) s.name = name->String("a scenario name");
  if (const auto d = m.Find("description")) s.description = d->String("a description (text)");

  const YamlValue vehicle =
      m.Require("vehicle", "a vehicle file path (relative to this file) or a vehicle mapping");
  if (vehicle.IsMap()) {
    s.vehicle = ParseVehicle(vehicle);
  } else {
    const std::string text =
        vehicle.String("a vehicle file path (relative to this file) or a vehicle mapping");
    const std::filesystem::path path = (base_dir / text).lexically_normal();
    if (const auto why = NotAFile(path))
      throw vehicle.Error(fmt::format("value {} names the vehicle file '{}', {}", vehicle.Text(), path.string(), *why));
    s.vehicle = LoadVehicleFile(path, "vehicle file referenced at " + vehicle.Where(), &s.sources);
  }

  FieldLocations options_at;  // where each SimulationOptions field was given (for its Validate())
  s.options.duration = RequireNumber(m, "duration_s", {Sign::kPositive, "a duration > 0 s"}, &options_at, "duration");

  if (const auto env = m.Find("environment")) {
    FieldLocations locations;
    locations.Add("", *env);
    const YamlMap em = env->Map(kEnvironmentKeys);
    ReadNumber(em, "gravity_m_s2", {Sign::kNonNegative, "a gravitational acceleration >= 0 m/s^2"},
               &s.environment.gravity, &locations, "gravity");
    ReadNumber(em, "origin_altitude_m", {Sign::kAny, "an altitude of the origin above MSL in m"},
               &s.environment.origin_altitude, &locations, "origin_altitude");
    if (const auto atm = em.Find("atmosphere"))
      s.environment.constant_atmosphere =
          atm->Choice(kAtmosphereNames, "atmosphere model ('isa' at the vehicle's altitude, or 'constant')") == 1;
    try {
      s.environment.Validate();
    } catch (const ParameterError& e) {
      throw locations.Translate(e);
    }
  }

  if (const auto x0 = m.Find("initial_state")) s.initial.x0 = ReadInitialState(*x0);
  if (const auto t = m.Find("termination")) s.options.termination = ReadTermination(*t, &options_at);
  s.environment.ground_altitude = s.options.termination.ground_altitude;  // the plane landing gear stands on
  if (const auto w = m.Find("wind")) {
    const double altitude = -s.initial.x0[2] - s.options.termination.ground_altitude.value_or(0.0);
    s.wind = ReadWind(*w, std::max(altitude, 3.0), s.options.duration);
  }

  const auto inputs = m.Find("inputs");
  const auto control = m.Find("control");
  if (inputs && control)
    throw control->Error("a scenario has either 'inputs' (open loop) or 'control' (closed loop), not both");
  const ActuatorLayout layout(s.vehicle);
  if (inputs) s.inputs = ReadInputs(*inputs, layout, &s.options.input_rate, &options_at);
  else s.inputs = InputSchedule(std::vector<std::vector<ScheduleTerm>>(static_cast<std::size_t>(layout.size())));
  if (control) {
    s.control = ReadControl(*control, base_dir / file.filename(), s.vehicle, &s.sources);
    s.options.input_rate = s.control->controller.rate;
  }
  if (const auto a = m.Find("initial_actuators")) s.initial.actuators = ReadInitialActuators(*a, layout);
  // Faults of the plant: the inputs' trims and the controller's design stay of the vehicle as it
  // should be (nominal_vehicle).
  if (const auto f = m.Find("faults")) {
    const YamlMap fm = f->Map(kFaultKeys);
    if (const auto k = fm.Find("rotor_thrust_scale")) {
      const std::vector<double> scale =
          k->Numbers({Sign::kPositive, "3 thrust factors > 0 [left, right, back] (1: as built)"}, 3);
      if (scale.size() != 3) throw k->Error(fmt::format("expected 3 factors [left, right, back], got {}", scale.size()));
      if (!s.nominal_vehicle) s.nominal_vehicle = s.vehicle;
      for (std::size_t i = 0; i < 3; ++i) s.vehicle.rotors[i].ScaleThrust(scale[i]);
    }
  }

  if (const auto a = m.Find("actuators"))
    if (const auto ideal = a->Map(kActuatorsKeys).Find("ideal"))
      s.options.ideal_actuators = ideal->Bool("true or false");
  if (const auto i = m.Find("integrator")) s.options.integrator = ReadIntegrator(*i, &options_at);
  if (const auto o = m.Find("output"))
    ReadNumber(o->Map(kOutputKeys), "rate_hz", {Sign::kPositive, "an output rate > 0 Hz"}, &s.options.output_rate,
               &options_at, "output_rate");
  try {
    s.options.Validate();
  } catch (const ParameterError& e) {
    // A count over its bound names the rate or step that sets it; one left at its default is not
    // in the file, so the error is at the duration, the other factor.
    if (s.control && e.field() == "input_rate") {
      if (const SourceLocation& at = s.control->controller.rate_location; !at.file.empty())
        throw ConfigError(at.file, at.line, at.column, at.key,
                          fmt::format("value {:g} is invalid: {}", s.control->controller.rate,
                                      e.message()));
    }
    if (!options_at.Contains(e.field())) options_at.Add(e.field(), m.Require("duration_s", ""));
    throw options_at.Translate(e);
  }
  return s;
}

}  // namespace

// ---- JSON Schemas (tiltrotor/io/schema.hpp), from the key tables above ---------------------------------

namespace schema {

Json VehicleSchema() {
  constexpr std::string_view kRotorRequired[] = {"position_m", "spin"};
  constexpr std::string_view kInertiaRequired[] = {"xx", "yy", "zz"};
  constexpr std::string_view kGearRequired[] = {"points_m", "stiffness_N_m"};
  constexpr std::string_view kVehicleRequired[] = {"mass_kg", "inertia_kg_m2", "rotors"};
  std::vector<std::string_view> wing_required;
  for (const WingNumber& w : WingNumbers())
    if (w.required) wing_required.push_back(w.key);
  const Json rotor = Mapping(
      kRotorKeys,
      {{"position_m", Numbers(3)},
       {"propeller", Mapping(kPropellerKeys, {{"diameter_m", Number()}, {"C_T", Numbers(3)}, {"C_Q", Numbers(3)}},
                             kPropellerKeys)},
       {"spin", Enum(kSpinNames)}},
      kRotorRequired);
  std::vector<Child> components;
  for (std::string_view name : ComponentNames()) components.emplace_back(name, Bool());
  std::vector<Child> wing;
  for (const WingNumber& w : WingNumbers()) wing.emplace_back(w.key, Number());
  wing.emplace_back("aerodynamic_center_m", Numbers(3));
  return Mapping(kVehicleKeys,
                 {{"name", String()},
                  {"description", String()},
                  {"mass_kg", Number()},
                  {"inertia_kg_m2", Mapping(kInertiaKeys, {}, kInertiaRequired)},
                  {"rotors", Mapping(kRotorSetKeys, {{"left", rotor}, {"right", rotor}, {"back", rotor}}, kRotorSetKeys)},
                  {"tilt", Mapping(kTiltKeys)},
                  {"elevons", Mapping(kElevonKeys)},
                  {"wing", Mapping(WingKeys(), std::move(wing), wing_required)},
                  {"landing_gear", Mapping(kLandingGearKeys, {{"points_m", ListOf(Numbers(3), 1)}}, kGearRequired)},
                  {"aero", Mapping(kAeroKeys, {{"area_m2", Numbers(3)}, {"cd", Numbers(3)}, {"wetted_area_m2", Numbers(3)},
                                               {"center_of_pressure_m", Numbers(3)}})},
                  {"components", Mapping(ComponentNames(), std::move(components))}},
                 kVehicleRequired);
}

Json ScenarioSchema() {
  constexpr std::string_view kScenarioRequired[] = {"vehicle", "duration_s"};
  constexpr std::string_view kGustRequired[] = {"t_start_s", "duration_s", "amplitude_m_s"};
  // Input channels: those of a vehicle with every kind of actuator (the loader names the ones this
  // vehicle lacks).
  VehicleParams every;
  every.elevons = ElevonServoParams{};
  const ActuatorLayout layout(every);
  const ChannelKeys inputs(layout, {"rate_hz"}), initial(layout, {});
  std::vector<Json> terms;
  for (const TermType& type : kTermTypes) terms.push_back(Mapping(type.keys));
  const Json term = ByType(kTermTypeNames, std::move(terms));
  const Json channel = AnyOf({Number(), term, ListOf(AnyOf({Number(), term}), 1)});
  std::vector<Child> input_children{{"rate_hz", Number()}};
  std::vector<Child> initial_children;
  for (std::string_view k : initial.Keys()) {
    input_children.emplace_back(k, Ref("channel"));
    initial_children.emplace_back(k, Number());
  }
  constexpr std::string_view kCommanded[] = {"commanded"};
  const Json gust = Mapping(kGustKeys, {{"amplitude_m_s", Numbers(3)}}, kGustRequired);
  Json scenario = Mapping(
      kScenarioKeys,
      {{"name", String()},
       {"description", String()},
       {"vehicle", AnyOf({String(), Ref("vehicle")})},
       {"duration_s", Number()},
       {"environment", Mapping(kEnvironmentKeys, {{"atmosphere", Enum(kAtmosphereNames)}})},
       {"wind", Mapping(kWindKeys, {{"constant_m_s", Numbers(3)},
                                    {"gusts", ListOf(gust)},
                                    {"turbulence", Mapping(kTurbulenceKeys, {{"intensity", Enum(kIntensityNames)},
                                                                             {"w20_m_s", Number()},
                                                                             {"sigma_m_s", Numbers(3)},
                                                                             {"scale_length_m", Numbers(3)}})}})},
       {"initial_state", Mapping(kInitialStateKeys)},
       {"initial_actuators", AnyOf({Enum(kCommanded), Mapping(initial.Keys(), std::move(initial_children))})},
       {"inputs", Mapping(inputs.Keys(), std::move(input_children))},
       {"actuators", Mapping(kActuatorsKeys, {{"ideal", Bool()}})},
       {"integrator", Mapping(kIntegratorKeys, {{"type", Enum(IntegratorTypeNames())}})},
       {"output", Mapping(kOutputKeys)},
       {"termination", Mapping(kTerminationKeys)},
       {"control", ControlSchema()},
       {"faults", Mapping(kFaultKeys, {{"rotor_thrust_scale", Numbers(3)}})}},
      kScenarioRequired);
  scenario["$defs"]["channel"] = channel;  // one input channel's schedule, shared by every channel key
  return scenario;
}

}  // namespace schema


VehicleParams LoadVehicle(const std::filesystem::path& file) { return LoadVehicleFile(file, {}); }

Scenario LoadScenario(const std::filesystem::path& file) {
  const YamlDocument doc = ParseYamlFile(file);
  return ParseScenario(file, file.parent_path(), YamlValue::Root(doc));
}

VehicleParams LoadVehicleFromText(const std::string& text, const std::string& source) {
  const YamlDocument doc = ParseYamlText(text, source);
  return ParseVehicle(YamlValue::Root(doc));
}

Scenario LoadScenarioFromText(const std::string& text, const std::string& source,
                              const std::filesystem::path& base_dir) {
  const YamlDocument doc = ParseYamlText(text, source);
  return ParseScenario(source, base_dir, YamlValue::Root(doc));
}

}  // namespace tiltrotor
