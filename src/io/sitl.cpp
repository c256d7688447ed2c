// SPDX-License-Identifier: GPL-3.0-or-later
// ArduPilot's JSON SITL interface: servo packets, sensor replies, servo maps.
#include "tiltrotor/io/sitl.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tiltrotor/io/config.hpp"
#include "yaml_reader.hpp"

namespace tiltrotor {
namespace {

std::uint16_t ReadU16(std::span<const std::byte> d, std::size_t at) {
  return static_cast<std::uint16_t>(std::to_integer<unsigned>(d[at]) | (std::to_integer<unsigned>(d[at + 1]) << 8));
}
std::uint32_t ReadU32(std::span<const std::byte> d, std::size_t at) {
  return static_cast<std::uint32_t>(ReadU16(d, at)) | (static_cast<std::uint32_t>(ReadU16(d, at + 2)) << 16);
}
void WriteU16(std::vector<std::byte>& d, std::uint16_t v) {
  d.push_back(static_cast<std::byte>(v & 0xff));
  d.push_back(static_cast<std::byte>(v >> 8));
}

}  // namespace

std::optional<ServoPacket> DecodeServoPacket(std::span<const std::byte> datagram, std::string* why) {
  const auto fail = [&](std::string reason) -> std::optional<ServoPacket> {
    if (why) *why = std::move(reason);
    return std::nullopt;
  };
  if (datagram.size() < 2) return fail(fmt::format("{} bytes: shorter than the 2-byte magic", datagram.size()));
  const std::uint16_t magic = ReadU16(datagram, 0);
  ServoPacket p;
  std::size_t expected = 0;
  if (magic == kSitlMagic16) {
    p.num_servos = 16;
    expected = kSitlPacketSize16;
  } else if (magic == kSitlMagic32) {
    p.num_servos = 32;
    expected = kSitlPacketSize32;
  } else {
    return fail(fmt::format("magic {} is neither {} (16 servos) nor {} (32 servos)", magic, kSitlMagic16, kSitlMagic32));
  }
  if (datagram.size() != expected)
    return fail(fmt::format("{} bytes with magic {}: a {}-servo packet has {} bytes", datagram.size(), magic,
                            p.num_servos, expected));
  p.frame_rate = ReadU16(datagram, 2);
  p.frame_count = ReadU32(datagram, 4);
  if (p.frame_rate == 0) return fail("frame_rate 0 Hz");
  for (int i = 0; i < p.num_servos; ++i) p.pwm[static_cast<std::size_t>(i)] = ReadU16(datagram, 8 + 2 * static_cast<std::size_t>(i));
  return p;
}

std::vector<std::byte> EncodeServoPacket(const ServoPacket& packet) {
  if (packet.num_servos != 16 && packet.num_servos != 32)
    throw std::invalid_argument(fmt::format("a servo packet has 16 or 32 servos, not {}", packet.num_servos));
  std::vector<std::byte> d;
  d.reserve(kSitlPacketSize32);
  WriteU16(d, packet.num_servos == 16 ? kSitlMagic16 : kSitlMagic32);
  WriteU16(d, packet.frame_rate);
  WriteU16(d, static_cast<std::uint16_t>(packet.frame_count & 0xffff));
  WriteU16(d, static_cast<std::uint16_t>(packet.frame_count >> 16));
  for (int i = 0; i < packet.num_servos; ++i) WriteU16(d, packet.pwm[static_cast<std::size_t>(i)]);
  return d;
}

std::string EncodeSensorReply(const SensorReply& r) {
  // {} prints the shortest representation that reads back exactly, never with spaces or separators.
  return fmt::format(
      "{{\"timestamp\":{},\"imu\":{{\"gyro\":[{},{},{}],\"accel_body\":[{},{},{}]}},\"position\":[{},{},{}],"
      "\"velocity\":[{},{},{}],\"quaternion\":[{},{},{},{}],\"airspeed\":{}}}\n",
      r.timestamp, r.gyro_B.x(), r.gyro_B.y(), r.gyro_B.z(), r.accel_B.x(), r.accel_B.y(), r.accel_B.z(),
      r.position_N.x(), r.position_N.y(), r.position_N.z(), r.velocity_N.x(), r.velocity_N.y(), r.velocity_N.z(),
      r.quaternion[0], r.quaternion[1], r.quaternion[2], r.quaternion[3], r.airspeed);
}

ServoMap::ServoMap(ActuatorLayout layout, std::vector<ServoOutput> outputs)
    : layout_(std::move(layout)), outputs_(std::move(outputs)) {
  const int num_channels = layout_.size();
  std::vector<int> driven_by(static_cast<std::size_t>(num_channels), -1);
  std::array<int, kSitlMaxServos + 1> used{};
  used.fill(-1);
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const ServoOutput& o = outputs_[i];
    const auto field = [&](const char* key) { return fmt::format("outputs[{}].{}", i, key); };
    if (o.servo < 1 || o.servo > kSitlMaxServos)
      throw ParameterError(field("servo"), fmt::format("output {} is not in 1..{}", o.servo, kSitlMaxServos));
    if (used[static_cast<std::size_t>(o.servo)] >= 0)
      throw ParameterError(field("servo"), fmt::format("output {} is already mapped by outputs[{}]", o.servo,
                                                       used[static_cast<std::size_t>(o.servo)]));
    used[static_cast<std::size_t>(o.servo)] = static_cast<int>(i);
    if (o.channel < 0 || o.channel >= num_channels)
      throw ParameterError(field("actuator"), fmt::format("channel index {} is not one of the vehicle's {} channels",
                                                          o.channel, num_channels));
    if (driven_by[static_cast<std::size_t>(o.channel)] >= 0)
      throw ParameterError(field("actuator"),
                           fmt::format("{} is already driven by outputs[{}]; each channel takes one output",
                                       layout_[o.channel].name, driven_by[static_cast<std::size_t>(o.channel)]));
    driven_by[static_cast<std::size_t>(o.channel)] = static_cast<int>(i);
    if (!(std::isfinite(o.pwm_low) && std::isfinite(o.pwm_high) && o.pwm_low >= 0 && o.pwm_high >= 0 &&
          o.pwm_low <= 65535 && o.pwm_high <= 65535 && o.pwm_low != o.pwm_high))
      throw ParameterError(field("pwm_us"), fmt::format("[{}, {}] must be two different pulse widths in 0..65535 µs",
                                                        o.pwm_low, o.pwm_high));
    if (!(std::isfinite(o.value_low) && std::isfinite(o.value_high)))
      throw ParameterError(field("value"), "both values must be finite");
    max_servo_ = std::max(max_servo_, o.servo);
  }
  for (int c = 0; c < num_channels; ++c)
    if (driven_by[static_cast<std::size_t>(c)] < 0)
      throw ParameterError("outputs", fmt::format("the vehicle's channel {} is driven by no output; every channel "
                                                  "({}) needs one",
                                                  layout_[c].name, fmt::join(layout_.names(), ", ")));
}

InputVector<double> ServoMap::Command(const ServoPacket& packet, const InputVector<double>& previous) const {
  if (packet.num_servos < max_servo_)
    throw std::invalid_argument(fmt::format("the packet has {} servo outputs; the servo map reads output {}",
                                            packet.num_servos, max_servo_));
  InputVector<double> u = previous;
  for (const ServoOutput& o : outputs_) {
    const double pwm = packet.pwm[static_cast<std::size_t>(o.servo - 1)];
    if (pwm == 0) {  // no pulse: an ESC stops its motor, a servo holds its position
      if (layout_[o.channel].kind == ActuatorKind::kRotorSpeed) u[o.channel] = layout_[o.channel].min;
      continue;
    }
    const double s = std::clamp((pwm - o.pwm_low) / (o.pwm_high - o.pwm_low), 0.0, 1.0);
    u[o.channel] = o.value_low + s * (o.value_high - o.value_low);
  }
  return u;
}

std::array<std::uint16_t, kSitlMaxServos> ServoMap::Pwm(const InputVector<double>& u) const {
  layout_.RequireSize(u, "ServoMap::Pwm command");
  std::array<std::uint16_t, kSitlMaxServos> pwm{};
  for (const ServoOutput& o : outputs_) {
    const double s = o.value_high == o.value_low ? 0.0
                                                 : std::clamp((u[o.channel] - o.value_low) / (o.value_high - o.value_low), 0.0, 1.0);
    pwm[static_cast<std::size_t>(o.servo - 1)] = static_cast<std::uint16_t>(std::lround(o.pwm_low + s * (o.pwm_high - o.pwm_low)));
  }
  return pwm;
}

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr std::string_view kMapKeys[] = {"description", "outputs"};
constexpr std::string_view kOutputKeys[] = {"servo", "function", "actuator", "pwm_us", "value_deg", "value_rad",
                                            "value_rad_s", "value_rpm"};
constexpr UnitKey kAngleValue[] = {{"value_deg", kDeg, "deg"}, {"value_rad", 1.0, "rad"}};
constexpr UnitKey kSpeedValue[] = {{"value_rad_s", 1.0, "rad/s"}, {"value_rpm", 2 * std::numbers::pi / 60, "rpm"}};

ServoMap ReadServoMap(const YamlDocument& doc, const ActuatorLayout& layout) {
  const YamlValue root = YamlValue::Root(doc);
  const YamlMap map = root.Map(kMapKeys);
  if (auto d = map.Find("description")) d->String("a description");
  std::vector<ServoOutput> outputs;
  FieldLocations where;
  const YamlValue outputs_node = map.Require("outputs", "a list of outputs {servo, actuator, pwm_us, value_*}");
  const std::vector<YamlValue> items = outputs_node.Items("a list of outputs");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string field = fmt::format("outputs[{}]", i);
    const YamlMap m = items[i].Map(kOutputKeys);
    ServoOutput o;
    const YamlValue servo = m.Require("servo", "the autopilot's output number, 1..32 (SERVOn)");
    const std::uint64_t n = servo.Unsigned(fmt::format("an output number in 1..{}", kSitlMaxServos));
    if (n < 1 || n > static_cast<std::uint64_t>(kSitlMaxServos))
      throw servo.Error(fmt::format("output {} is not in 1..{}", n, kSitlMaxServos));
    o.servo = static_cast<int>(n);
    where.Add(field + ".servo", servo);
    if (auto f = m.Find("function")) o.function = f->String("the autopilot function driving this output");
    const YamlValue actuator = m.Require("actuator", fmt::format("one of the vehicle's channels ({})",
                                                                 fmt::join(layout.names(), ", ")));
    try {
      o.channel = layout.Index(actuator.String("a channel name"), "actuator");
    } catch (const ParameterError& e) {
      throw actuator.Error(e.message());
    }
    where.Add(field + ".actuator", actuator);
    const YamlValue pwm = m.Require("pwm_us", "[pwm at the first value, pwm at the second value] in µs");
    const std::vector<double> p = pwm.Numbers({Sign::kNonNegative, "two pulse widths in µs"}, 2);
    if (p.size() != 2) throw pwm.Error("expected exactly two pulse widths [low, high] in µs");
    o.pwm_low = p[0];
    o.pwm_high = p[1];
    where.Add(field + ".pwm_us", pwm);
    const bool rotor = layout[o.channel].kind == ActuatorKind::kRotorSpeed;
    const auto spellings = rotor ? std::span<const UnitKey>(kSpeedValue) : std::span<const UnitKey>(kAngleValue);
    for (const UnitKey& wrong : rotor ? std::span<const UnitKey>(kAngleValue) : std::span<const UnitKey>(kSpeedValue))
      if (auto v = m.Find(wrong.key))
        throw v->Error(fmt::format("{} is a {} channel: give value_{}", layout[o.channel].name,
                                   rotor ? "rotor speed" : "tilt or surface angle",
                                   rotor ? "rad_s or value_rpm" : "deg or value_rad"));
    const auto [value, unit] = m.RequireOneOf(spellings, "the channel's command at the two pulse widths");
    const std::vector<double> v = value.Numbers({Sign::kAny, fmt::format("two values in {}", unit.unit)}, 2);
    if (v.size() != 2) throw value.Error(fmt::format("expected exactly two values [at pwm low, at pwm high] in {}", unit.unit));
    o.value_low = v[0] * unit.to_si;
    o.value_high = v[1] * unit.to_si;
    where.Add(field + ".value", value);
    outputs.push_back(std::move(o));
  }
  where.Add("outputs", outputs_node);
  try {
    return ServoMap(layout, std::move(outputs));
  } catch (const ParameterError& e) {
    throw where.Translate(e);
  }
}

}  // namespace

ServoMap LoadServoMap(const std::filesystem::path& file, const ActuatorLayout& layout) {
  return ReadServoMap(ParseYamlFile(file), layout);
}

ServoMap LoadServoMapFromText(const std::string& text, const std::string& source, const ActuatorLayout& layout) {
  return ReadServoMap(ParseYamlText(text, source), layout);
}

}  // namespace tiltrotor
