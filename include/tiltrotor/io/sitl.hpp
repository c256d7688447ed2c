// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ArduPilot's JSON SITL interface (libraries/SITL/SIM_JSON.cpp in ArduPilot): the servo packet the
/// autopilot sends, the sensor reply it expects, and the servo map that turns its PWM outputs into
/// the vehicle's actuator commands. docs/ardupilot.md describes the protocol and the files.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tiltrotor/math/types.hpp"
#include "tiltrotor/model/actuator_layout.hpp"

namespace tiltrotor {

/// Most servo outputs a packet carries (the 32-channel form).
inline constexpr int kSitlMaxServos = 32;
/// Magic numbers of the 16- and 32-channel servo packets.
inline constexpr std::uint16_t kSitlMagic16 = 18458, kSitlMagic32 = 29569;
/// Sizes of the two packets [bytes]: uint16 magic, uint16 frame_rate, uint32 frame_count, uint16 pwm[n].
inline constexpr std::size_t kSitlPacketSize16 = 8 + 2 * 16, kSitlPacketSize32 = 8 + 2 * 32;
/// The autopilot's UDP port for instance 0; instance N listens on kSitlBasePort + 10 N.
inline constexpr int kSitlBasePort = 9002;

/// One decoded servo packet.
struct ServoPacket {
  std::uint16_t frame_rate = 0;    ///< the autopilot's physics rate [Hz]: each frame advances 1/frame_rate
  std::uint32_t frame_count = 0;   ///< increments by one per frame; restarts at 0 when SITL restarts
  int num_servos = 0;              ///< 16 or 32
  std::array<std::uint16_t, kSitlMaxServos> pwm{};  ///< [µs]; 0 means no pulse on that output
};

/// Decode a datagram (little-endian). Nullopt, with `why` set, if it is not a servo packet: the wrong
/// size for its magic, an unknown magic, or a zero frame rate.
std::optional<ServoPacket> DecodeServoPacket(std::span<const std::byte> datagram, std::string* why = nullptr);
/// Encode a packet (little-endian, 16 or 32 servos): for test autopilots.
std::vector<std::byte> EncodeServoPacket(const ServoPacket& packet);

/// What the physics tells the autopilot after each frame. Frames and units as ArduPilot reads them:
/// body FRD, NED, SI.
struct SensorReply {
  double timestamp = 0;            ///< physics time [s]
  Eigen::Vector3d gyro_B;          ///< body rates p, q, r [rad/s]
  Eigen::Vector3d accel_B;         ///< specific force [m/s²] ([0, 0, −g] at rest)
  Eigen::Vector3d position_N;      ///< [m] from the origin (the autopilot's home)
  Eigen::Vector3d velocity_N;      ///< [m/s]
  Eigen::Vector4d quaternion;      ///< q_NB [w, x, y, z]
  double airspeed = 0;             ///< what a forward pitot reads: max(0, x_B of the air-relative velocity) [m/s]
};

/// The reply as ArduPilot's parser needs it: one compact JSON object (no whitespace at all: the
/// parser reads each value right after its key's colon) followed by a newline, e.g.
/// `{"timestamp":0.001,"imu":{"gyro":[0,0,0],"accel_body":[0,0,-9.80665]},"position":[...],...}\n`.
std::string EncodeSensorReply(const SensorReply& reply);

/// How one autopilot output drives one actuator channel: the pulse width is mapped linearly from
/// [pwm_low, pwm_high] to [value_low, value_high] (SI: rad/s for a motor, whose ESC sets a commanded
/// speed that the channel's motor lag follows; rad for a tilt or surface servo) and clamped there.
/// A zero pulse (output off) commands a rotor's minimum speed and holds a servo where it was.
struct ServoOutput {
  int servo = 0;            ///< the autopilot's output, 1-based (SERVOn)
  int channel = 0;          ///< the vehicle's actuator channel (layout index)
  double pwm_low = 1000, pwm_high = 2000;  ///< [µs]
  double value_low = 0, value_high = 0;    ///< the channel's command at pwm_low and at pwm_high (SI)
  std::string function;     ///< optional note: the autopilot function (e.g. "Motor1"), for messages
};

/// The servo map of one vehicle (configs/sitl/*.yaml): every actuator channel driven by exactly one
/// output.
class ServoMap {
 public:
  /// Validated against `layout`: each channel exactly once, outputs in 1..32 and distinct,
  /// pwm_low ≠ pwm_high, finite values (ParameterError naming `outputs[i].KEY` and the problem).
  ServoMap(ActuatorLayout layout, std::vector<ServoOutput> outputs);

  const std::vector<ServoOutput>& outputs() const { return outputs_; }
  /// The vehicle channels the map drives.
  const ActuatorLayout& layout() const { return layout_; }
  /// Highest 1-based output the map reads (a 16-servo packet must reach it).
  int max_servo() const { return max_servo_; }
  /// The command for a packet's pulse widths; `previous` (the last command) is held by servos
  /// whose output is off (pulse 0). Throws std::invalid_argument if the packet has fewer outputs
  /// than the map reads.
  InputVector<double> Command(const ServoPacket& packet, const InputVector<double>& previous) const;
  /// The pulse widths that command `u` (rounded to whole µs, clamped to each output's range): the
  /// inverse map, for test autopilots. Outputs the map does not use are 0.
  std::array<std::uint16_t, kSitlMaxServos> Pwm(const InputVector<double>& u) const;

 private:
  ActuatorLayout layout_;
  std::vector<ServoOutput> outputs_;
  int max_servo_ = 0;
};

/// Load a servo map file for a vehicle with `layout` (schema: docs/ardupilot.md). Throws ConfigError
/// (file:line:column, key, value, what was expected), e.g. for a channel the vehicle does not have.
ServoMap LoadServoMap(const std::filesystem::path& file, const ActuatorLayout& layout);
ServoMap LoadServoMapFromText(const std::string& text, const std::string& source, const ActuatorLayout& layout);

}  // namespace tiltrotor
