// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The actuator layout a vehicle declares (VTOL_SPEC §1): its channels, in input-vector order, with
/// their names, units, ranges and servo/motor dynamics. Every layer reads the layout instead of
/// assuming an input count: the simulator's state, the controllers' commands, the linearization's
/// B and D columns, the CSV/MAT/JSON column names, the CLI's --input and the Python bindings.
///
/// The thesis vehicle has five channels, u = [ω_l ω_r ω_b δ_l δ_r]; a vehicle with elevons has seven,
/// u = [ω_l ω_r ω_b δ_l δ_r η_l η_r] (η trailing edge down positive).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tiltrotor/model/params.hpp"

namespace tiltrotor {

/// What a channel drives.
enum class ActuatorKind {
  kRotorSpeed,  ///< ω of rotor `target` (a motor: first-order lag, τ_up / τ_down) [rad/s]
  kTilt,        ///< δ of front rotor `target` (a servo: lag, rate limit) [rad]
  kSurface,     ///< η of control surface `target` (a servo: lag, rate limit) [rad]
};

/// One actuator channel. Values SI; `deg_at_boundary` says whether configs and reports give it in
/// degrees (tilts and surfaces) or in its SI unit (rotor speeds, rad/s).
struct ActuatorChannel {
  std::string name;      ///< "omega_l", "delta_r", "eta_l": CSV/JSON column, CLI and schedule key
  ActuatorKind kind = ActuatorKind::kRotorSpeed;
  int target = 0;        ///< rotor index (kRotorSpeed, kTilt: RotorIndex) or surface index (kSurface)
  double min = 0, max = 0;   ///< range; commands saturate here [rad/s or rad]
  double tau_up = 0;         ///< first-order time constant when the command is above the position [s]
  double tau_down = 0;       ///< … when it is at or below [s] (= tau_up for servos)
  double rate_max = 0;       ///< servo rate limit [rad/s]; +inf for motors (no limit)
  bool deg_at_boundary = false;
  const char* unit() const { return kind == ActuatorKind::kRotorSpeed ? "rad/s" : "rad"; }
};

/// Surface indices (ActuatorChannel::target of a kSurface channel) of the elevons.
enum SurfaceIndex : int { kElevonLeft = 0, kElevonRight = 1 };
/// Most control surfaces a layout can hold (kMaxInputs − 5).
inline constexpr int kMaxSurfaces = kMaxInputs - 5;

/// The channels of one vehicle, built from its parameters: the three rotor speeds, the two tilts and,
/// if the vehicle has elevons (VehicleParams::elevons), η_l and η_r. Immutable; cheap to copy.
class ActuatorLayout {
 public:
  explicit ActuatorLayout(const VehicleParams& vehicle);

  int size() const { return static_cast<int>(channels_.size()); }
  const ActuatorChannel& operator[](int i) const { return channels_[static_cast<std::size_t>(i)]; }
  const std::vector<ActuatorChannel>& channels() const { return channels_; }
  /// Channel names in order (CSV/JSON columns).
  const std::vector<std::string>& names() const { return names_; }
  /// Number of control-surface channels (0 or 2).
  int num_surfaces() const { return num_surfaces_; }
  /// Channel index of rotor i's speed ω_i (RotorIndex), of front rotor j's tilt δ_j, of surface k's η_k.
  int omega(int rotor) const { return omega_[static_cast<std::size_t>(rotor)]; }
  int tilt(int front_rotor) const { return tilt_[static_cast<std::size_t>(front_rotor)]; }
  int surface(int k) const { return surface_[static_cast<std::size_t>(k)]; }

  /// Index of the channel called `name`, or none.
  std::optional<int> Find(std::string_view name) const;
  /// Index of the channel called `name`; throws ParameterError(`what`) naming the vehicle's channels
  /// (and the nearest one) if it has none of that name, e.g. "eta_l" on a five-input vehicle.
  int Index(std::string_view name, const std::string& what = "input") const;

  /// The command clamped to every channel's range.
  InputVector<double> Saturate(const InputVector<double>& cmd) const;
  /// Throws std::invalid_argument naming `what` if `u` does not have one value per channel.
  void RequireSize(const InputVector<double>& u, const std::string& what) const;
  /// A zero vector of the layout's size.
  InputVector<double> Zero() const { return InputVector<double>::Zero(size()); }

 private:
  std::vector<ActuatorChannel> channels_;
  std::vector<std::string> names_;
  int num_surfaces_ = 0;
  std::array<int, 3> omega_{};
  std::array<int, 2> tilt_{};
  std::array<int, kMaxSurfaces> surface_{};
};

}  // namespace tiltrotor
