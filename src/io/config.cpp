// SPDX-License-Identifier: GPL-3.0-or-later
#include "tiltrotor/io/config.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/model/component.hpp"
#include "tiltrotor/model/model.hpp"
#include "control_config.hpp"
#include "yaml_reader.hpp"

namespace tiltrotor {
namespace {

std::string FormatWhat(const std::string& file, int line, int column, const std::string& key,
                       const std::string& message) {
  std::string out = file;
  if (line > 0) out += fmt::format(":{}:{}", line, column);
  out += ": ";
  if (!key.empty()) out += fmt::format("key '{}': ", key);
  return out + message;
}

// ---- vehicle schema ----------------------------------------------------------------------------------

constexpr std::string_view kVehicleKeys[] = {"name",   "description", "mass_kg", "inertia_kg_m2",
                                             "rotors", "tilt",        "aero",    "components"};
constexpr std::string_view kInertiaKeys[] = {"xx", "yy", "zz", "xy", "xz", "yz"};
constexpr std::string_view kRotorSetKeys[] = {"left", "right", "back"};  // kRotorNames order
constexpr std::string_view kRotorKeys[] = {
    "position_m",    "kT_N_s2",         "kQ_N_m_s2",     "spin",     "inertia_kg_m2", "omega_min_rad_s",
    "omega_min_rpm", "omega_max_rad_s", "omega_max_rpm", "tau_up_s", "tau_down_s",    "k_drag_N_s_m"};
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

RotorParams ReadRotor(const YamlValue& value, const std::string& field, FieldLocations* locations) {
  const YamlMap m = value.Map(kRotorKeys);
  locations->Add(field, value);
  const std::string p = field + ".";
  RotorParams r;
  const YamlValue position = m.Require("position_m", "the hub position [x, y, z] in m");
  r.position_B =
      position.Vector3({Sign::kAny, "a hub position: a list of 3 numbers [x, y, z] in m (body FRD)"});
  locations->Add(p + "position", position);
  r.k_T = RequireNumber(m, "kT_N_s2", {Sign::kNonNegative, "a thrust coefficient >= 0 N s^2"}, locations,
                        p + "k_T");
  ReadNumber(m, "kQ_N_m_s2", {Sign::kNonNegative, "a drag-torque coefficient >= 0 N m s^2"}, &r.k_Q,
             locations, p + "k_Q");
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

ComponentSwitches ReadComponents(const YamlValue& value) {
  static const std::vector<std::string_view>& names = ComponentNames();
  const YamlMap m = value.Map(names);
  ComponentSwitches s;
  for (std::string_view name : names)
    if (const auto v = m.Find(name)) ComponentSwitch(s, name) = v->Bool("true or false");
  return s;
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
  if (const auto aero = m.Find("aero")) v.aero = ReadAero(*aero, &locations);
  if (const auto c = m.Find("components")) v.components = ReadComponents(*c);
  try {
    v.Validate();
  } catch (const ParameterError& e) {
    throw locations.Translate(e);
  }
  return v;
}

VehicleParams LoadVehicleFile(const std::filesystem::path& file, std::string note) {
  const YamlDocument doc = ParseYamlFile(file, std::move(note));
  return ParseVehicle(YamlValue::Root(doc));
}

// ---- scenario schema ---------------------------------------------------------------------------------

constexpr std::string_view kScenarioKeys[] = {
    "name",       "description",   "vehicle",           "duration_s", "environment",
    "wind",       "initial_state", "initial_actuators", "inputs",     "actuators",
    "integrator", "output",        "termination",       "control"};
constexpr std::string_view kEnvironmentKeys[] = {"gravity_m_s2", "origin_altitude_m", "atmosphere"};
constexpr std::string_view kAtmosphereNames[] = {"isa", "constant"};
constexpr std::string_view kWindKeys[] = {"constant_m_s", "gusts", "turbulence"};
constexpr std::string_view kGustKeys[] = {"t_start_s", "duration_s", "amplitude_m_s"};
constexpr std::string_view kTurbulenceKeys[] = {
    "intensity", "altitude_m", "sigma_m_s", "scale_length_m", "airspeed_m_s", "sample_rate_hz", "seed"};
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
                                                 "max_rate_deg_s", "max_distance_m"};
constexpr UnitKey kMaxRate[] = {{"max_rate_rad_s", 1.0, "rad/s"}, {"max_rate_deg_s", kDegToRad, "deg/s"}};
constexpr std::string_view kActuatorsKeys[] = {"ideal"};
constexpr std::string_view kIntegratorKeys[] = {"type", "dt_s", "rtol", "atol", "dt_min_s", "linearization_rate_hz"};
constexpr std::string_view kOutputKeys[] = {"rate_hz"};

/// The five input channels [omega_l omega_r omega_b delta_l delta_r], each with its two spellings.
constexpr UnitKey kChannelOmegaL[] = {{"omega_l", 1.0, "rad/s"}, {"omega_l_rpm", kRpmToRadPerSecond, "rpm"}};
constexpr UnitKey kChannelOmegaR[] = {{"omega_r", 1.0, "rad/s"}, {"omega_r_rpm", kRpmToRadPerSecond, "rpm"}};
constexpr UnitKey kChannelOmegaB[] = {{"omega_b", 1.0, "rad/s"}, {"omega_b_rpm", kRpmToRadPerSecond, "rpm"}};
constexpr UnitKey kChannelDeltaL[] = {{"delta_l", 1.0, "rad"}, {"delta_l_deg", kDegToRad, "deg"}};
constexpr UnitKey kChannelDeltaR[] = {{"delta_r", 1.0, "rad"}, {"delta_r_deg", kDegToRad, "deg"}};
constexpr std::span<const UnitKey> kChannels[5] = {kChannelOmegaL, kChannelOmegaR, kChannelOmegaB,
                                                   kChannelDeltaL, kChannelDeltaR};
constexpr std::string_view kChannelKeys[] = {"omega_l", "omega_l_rpm", "omega_r", "omega_r_rpm",
                                             "omega_b", "omega_b_rpm", "delta_l", "delta_l_deg",
                                             "delta_r", "delta_r_deg"};
constexpr std::string_view kInputsKeys[] = {"rate_hz",     "omega_l", "omega_l_rpm", "omega_r",
                                            "omega_r_rpm", "omega_b", "omega_b_rpm", "delta_l",
                                            "delta_l_deg", "delta_r", "delta_r_deg"};

/// Schedule term types and the keys of each (the `type:` is read first to pick the key list).
constexpr std::string_view kTermTypes[] = {"constant", "trim", "step", "ramp", "table", "sine"};
constexpr std::string_view kConstantTermKeys[] = {"type", "value"};
constexpr std::string_view kTrimTermKeys[] = {"type"};
constexpr std::string_view kStepTermKeys[] = {"type", "t_s", "value"};
constexpr std::string_view kRampTermKeys[] = {"type", "t_start_s", "t_end_s", "from", "to"};
constexpr std::string_view kTableTermKeys[] = {"type", "t_s", "value"};
constexpr std::string_view kSineTermKeys[] = {"type", "amplitude", "frequency_hz", "phase", "phase_deg"};
constexpr std::span<const std::string_view> kTermKeys[] = {kConstantTermKeys, kTrimTermKeys,  kStepTermKeys,
                                                           kRampTermKeys,     kTableTermKeys, kSineTermKeys};
constexpr UnitKey kSinePhase[] = {{"phase", 1.0, "rad"}, {"phase_deg", kDegToRad, "deg"}};

/// The level hover trim, solved once on first use by a `{type: trim}` term.
class TrimResolver {
 public:
  TrimResolver(const VehicleParams& vehicle, const EnvironmentParams& env, const Vector12<double>& x0)
      : vehicle_(vehicle), env_(env), x0_(x0) {}
  /// The trim input of `channel`; a failure becomes a ConfigError at `term`.
  double Input(int channel, const YamlValue& term) {
    if (!trim_) {
      try {
        trim_ = SolveHoverTrim(Model<double>(vehicle_, env_), x0_[8], x0_.head<3>());
      } catch (const std::exception& e) {  // TrimError (or ParameterError from the model)
        throw term.Error(
            fmt::format("value {} cannot be resolved: no level hover trim at psi = {:g} deg for "
                        "this vehicle: {}",
                        term.Text(), x0_[8] / kDegToRad, e.what()));
      }
    }
    return trim_->u[channel];
  }

 private:
  const VehicleParams& vehicle_;
  const EnvironmentParams& env_;
  Vector12<double> x0_;
  std::optional<HoverTrim> trim_;
};

/// One schedule term (a number is a constant); the channel's unit applies to its values.
ScheduleTerm ReadTerm(const YamlValue& value, int channel, const UnitKey& unit, TrimResolver* trim) {
  using Type = ScheduleTerm::Type;
  const NumberSpec any{Sign::kAny, fmt::format("a number in {}", unit.unit)};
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
    throw value.ErrorAbout(
        value.ChildPath("type"),
        fmt::format("required key 'type' is missing (in the term that starts here): expected "
                    "one of constant, trim, step, ramp, table, sine"));
  const std::size_t type = type_value->Choice(kTermTypes, "term type");
  const YamlMap m = value.Map(kTermKeys[type]);
  switch (type) {
    case 0:  // constant
      term.value = RequireNumber(m, "value", any) * unit.to_si;
      break;
    case 1:  // trim
      term.value = trim->Input(channel, value);
      break;
    case 2:  // step
      term.type = Type::kStep;
      term.t_start = RequireNumber(m, "t_s", {Sign::kAny, "a step time in s"});
      term.value = RequireNumber(m, "value", any) * unit.to_si;
      break;
    case 3: {  // ramp
      term.type = Type::kRamp;
      term.t_start = RequireNumber(m, "t_start_s", {Sign::kAny, "a ramp start time in s"});
      const YamlValue end = m.Require("t_end_s", "a ramp end time in s");
      term.t_end = end.Number({Sign::kAny, "a ramp end time in s"});
      if (!(term.t_end > term.t_start))
        throw end.Error(fmt::format("value {} is out of range: expected a ramp end time > t_start_s = {:g} s",
                                    end.Text(), term.t_start));
      term.from = RequireNumber(m, "from", any) * unit.to_si;
      term.to = RequireNumber(m, "to", any) * unit.to_si;
      break;
    }
    case 4: {  // table
      term.type = Type::kTable;
      const YamlValue t = m.Require("t_s", "a list of >= 2 strictly increasing times in s");
      term.table_t = t.Numbers({Sign::kAny, "a list of >= 2 strictly increasing times in s"}, 2);
      const std::vector<YamlValue> times = t.Items("a list");
      for (std::size_t k = 1; k < term.table_t.size(); ++k)
        if (!(term.table_t[k] > term.table_t[k - 1]))
          throw times[k].Error(
              fmt::format("value {} is out of range: expected a time > the previous one ({:g} s); "
                          "table times must be strictly increasing",
                          times[k].Text(), term.table_t[k - 1]));
      const YamlValue v = m.Require("value", "a list of values, one per time");
      const std::string expected =
          fmt::format("a list of {} values in {} (one per entry of t_s)", term.table_t.size(), unit.unit);
      term.table_value = v.Numbers({Sign::kAny, expected}, 0);
      if (term.table_value.size() != term.table_t.size())
        throw v.Error(fmt::format("value {} has {} elements: expected {}", v.Text(), term.table_value.size(),
                                  expected));
      for (double& x : term.table_value) x *= unit.to_si;
      break;
    }
    default: {  // sine
      term.type = Type::kSine;
      term.amplitude = RequireNumber(m, "amplitude", any) * unit.to_si;
      term.frequency = RequireNumber(m, "frequency_hz", {Sign::kNonNegative, "a frequency >= 0 Hz"});
      ReadNumber(m, kSinePhase, {Sign::kAny, "a phase"}, &term.phase);
      break;
    }
  }
  return term;
}

/// A channel: a number, one term mapping or a list of terms (summed).
std::vector<ScheduleTerm> ReadChannel(const YamlValue& value, int channel, const UnitKey& unit,
                                      TrimResolver* trim) {
  std::vector<ScheduleTerm> terms;
  if (value.IsSequence()) {
    for (const YamlValue& item : value.Items("a list of terms"))
      terms.push_back(ReadTerm(item, channel, unit, trim));
  } else {
    terms.push_back(ReadTerm(value, channel, unit, trim));
  }
  return terms;
}

InputSchedule ReadInputs(const YamlValue& value, TrimResolver* trim, double* rate) {
  const YamlMap m = value.Map(kInputsKeys);
  ReadNumber(m, "rate_hz", {Sign::kPositive, "a command update rate > 0 Hz"}, rate);
  std::array<std::vector<ScheduleTerm>, 5> channels;
  for (int i = 0; i < 5; ++i)
    if (const auto given = m.FindOneOf(kChannels[i]))
      channels[i] = ReadChannel(given->first, i, given->second, trim);
  return InputSchedule(std::move(channels));
}

/// `initial_actuators`: `commanded` (none) or all five channels, within the actuator limits.
std::optional<Vector5<double>> ReadInitialActuators(const YamlValue& value, const VehicleParams& vehicle) {
  if (!value.IsMap()) {
    constexpr std::string_view kModes[] = {"commanded"};
    const std::string_view expected = "'commanded' or a mapping of the five channels";
    if (!value.IsScalar()) value.FailType("a mode", expected);
    value.Choice(kModes, "initial_actuators mode ('commanded' or a mapping of the five channels)");
    return std::nullopt;
  }
  const YamlMap m = value.Map(kChannelKeys);
  Vector5<double> u;
  for (int i = 0; i < 5; ++i) {
    const auto [v, unit] = m.RequireOneOf(kChannels[i], "the channel's actual position at t = 0");
    const double to_si = unit.to_si;
    double lo = 0, hi = 0;
    std::string what;
    if (i < 3) {
      lo = vehicle.rotors[i].omega_min;
      hi = vehicle.rotors[i].omega_max;
      what = fmt::format("a {} rotor speed", kRotorNames[i]);
    } else {
      lo = vehicle.tilt.delta_min;
      hi = vehicle.tilt.delta_max;
      what = fmt::format("a {} tilt angle", kRotorNames[i - 3]);
    }
    const std::string expected = fmt::format("{} in [{:.6g}, {:.6g}] {} (the vehicle's limits)", what,
                                             lo / to_si, hi / to_si, unit.unit);
    u[i] = v.Number({Sign::kAny, expected}) * to_si;
    if (u[i] < lo || u[i] > hi)
      throw v.Error(fmt::format("value {} is out of range: expected {}", v.Text(), expected));
  }
  return u;
}

WindParams ReadWind(const YamlValue& value, double default_altitude) {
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
    const auto intensity = t.Find("intensity");
    const auto sigma = t.Find("sigma_m_s");
    TurbulenceParams tp;
    if (intensity && sigma) {
      const bool sigma_later = sigma->node().Mark().pos > intensity->node().Mark().pos;
      const YamlValue& second = sigma_later ? *sigma : *intensity;
      throw second.Error(
          fmt::format("value {} conflicts with '{}' (line {}): give either 'intensity' (with "
                      "'altitude_m') or 'sigma_m_s' (with 'scale_length_m')",
                      second.Text(), (sigma_later ? *intensity : *sigma).path(),
                      (sigma_later ? *intensity : *sigma).node().Mark().line + 1));
    }
    if (intensity) {
      if (const auto s = t.Find("scale_length_m"))
        throw s->Error(
            fmt::format("value {} is not allowed here: expected 'scale_length_m' only with 'sigma_m_s' "
                        "(with 'intensity' the scale lengths follow from the altitude)",
                        s->Text()));
      const double w20 = kIntensityW20[intensity->Choice(kIntensityNames, "turbulence intensity")];
      double altitude = default_altitude;
      ReadNumber(t, "altitude_m", {Sign::kNonNegative, "an altitude above ground >= 0 m"}, &altitude);
      tp = LowAltitudeTurbulence(w20, std::max(altitude, 3.0));
    } else if (sigma) {
      if (const auto a = t.Find("altitude_m"))
        throw a->Error(fmt::format(
            "value {} is not allowed here: expected 'altitude_m' only with 'intensity'", a->Text()));
      tp.sigma = sigma->Vector3({Sign::kNonNegative, "a list of 3 RMS intensities >= 0 m/s (u, v, w)"});
      ReadVector3(t, "scale_length_m", {Sign::kPositive, "a list of 3 scale lengths > 0 m (u, v, w)"},
                  &tp.scale_length);
    } else {
      throw turbulence->ErrorAbout(
          turbulence->ChildPath("intensity"),
          "required key 'intensity' or 'sigma_m_s' is missing (in the mapping that starts "
          "here): expected an intensity class light, moderate or severe, or explicit "
          "RMS intensities sigma_m_s");
    }
    double airspeed = 0;
    if (ReadNumber(t, "airspeed_m_s", {Sign::kPositive, "a convection airspeed > 0 m/s"}, &airspeed))
      tp.airspeed = airspeed;
    ReadNumber(t, "sample_rate_hz", {Sign::kPositive, "a sample rate > 0 Hz"}, &tp.sample_rate);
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

TerminationOptions ReadTermination(const YamlValue& value) {
  const YamlMap m = value.Map(kTerminationKeys);
  TerminationOptions t;
  if (const auto g = m.Find("ground_altitude_m"); g && !g->IsNull())
    t.ground_altitude = g->Number({Sign::kAny, "a ground height above the origin in m, or null (no ground)"});
  ReadNumber(m, "max_speed_m_s", {Sign::kPositive, "a speed limit > 0 m/s"}, &t.max_speed);
  ReadNumber(m, kMaxRate, {Sign::kPositive, "an angular-rate limit > 0"}, &t.max_rate);
  ReadNumber(m, "max_distance_m", {Sign::kPositive, "a distance limit > 0 m"}, &t.max_distance);
  return t;
}

IntegratorOptions ReadIntegrator(const YamlValue& value) {
  const YamlMap m = value.Map(kIntegratorKeys);
  IntegratorOptions o;
  if (const auto type = m.Find("type"))
    o.type = static_cast<IntegratorType>(type->Choice(IntegratorTypeNames(), "integrator type"));
  ReadNumber(m, "dt_s", {Sign::kPositive, "a time step > 0 s"}, &o.dt);
  ReadNumber(m, "rtol", {Sign::kPositive, "a relative tolerance > 0"}, &o.rtol);
  ReadNumber(m, "atol", {Sign::kPositive, "an absolute tolerance > 0"}, &o.atol);
  ReadNumber(m, "dt_min_s", {Sign::kPositive, "a minimum step > 0 s"}, &o.dt_min);
  ReadNumber(m, "linearization_rate_hz", {Sign::kPositive, "a linearization rate > 0 Hz"}, &o.linearization_rate);
  return o;
}

/// `file` names the scenario (its stem is the default name); `base_dir` resolves the `vehicle:` and
/// `control.controller:` paths.
Scenario ParseScenario(const std::filesystem::path& file, const std::filesystem::path& base_dir,
                       const YamlValue& root) {
  const YamlMap m = root.Map(kScenarioKeys);
  Scenario s;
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
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw vehicle.Error(fmt::format("value {} names the vehicle file '{}', which does not exist",
                                      vehicle.Text(), path.string()));
    s.vehicle = LoadVehicleFile(path, "vehicle file referenced at " + vehicle.Where());
  }

  s.options.duration = RequireNumber(m, "duration_s", {Sign::kPositive, "a duration > 0 s"});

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
  if (const auto t = m.Find("termination")) s.options.termination = ReadTermination(*t);
  if (const auto w = m.Find("wind")) {
    const double altitude = -s.initial.x0[2] - s.options.termination.ground_altitude.value_or(0.0);
    s.wind = ReadWind(*w, std::max(altitude, 3.0));
  }

  TrimResolver trim(s.vehicle, s.environment, s.initial.x0);
  const auto inputs = m.Find("inputs");
  const auto control = m.Find("control");
  if (inputs && control)
    throw control->Error("a scenario has either 'inputs' (open loop) or 'control' (closed loop), not both");
  if (inputs) s.inputs = ReadInputs(*inputs, &trim, &s.options.input_rate);
  if (control) {
    s.control = ReadControl(*control, base_dir / file.filename(), s.vehicle, s.environment);
    s.options.input_rate = s.control->controller.rate;
  }
  if (const auto a = m.Find("initial_actuators")) s.initial.actuators = ReadInitialActuators(*a, s.vehicle);

  if (const auto a = m.Find("actuators"))
    if (const auto ideal = a->Map(kActuatorsKeys).Find("ideal"))
      s.options.ideal_actuators = ideal->Bool("true or false");
  if (const auto i = m.Find("integrator")) s.options.integrator = ReadIntegrator(*i);
  if (const auto o = m.Find("output"))
    ReadNumber(o->Map(kOutputKeys), "rate_hz", {Sign::kPositive, "an output rate > 0 Hz"},
               &s.options.output_rate);
  try {
    s.options.Validate();
  } catch (const std::invalid_argument& e) {
    throw root.Error(fmt::format("invalid simulation options: {}", e.what()));
  }
  return s;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key, std::string message)
    : std::runtime_error(FormatWhat(file, line, column, key, message)),
      file_(std::move(file)),
      key_(std::move(key)),
      line_(line),
      column_(column) {}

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
