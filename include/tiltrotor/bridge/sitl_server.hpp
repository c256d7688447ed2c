// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The physics server behind `tiltrotor sitl`: ArduPilot SITL (`--model JSON`) sends a servo packet
/// per frame over UDP; the server advances the vehicle by one frame (1/frame_rate) with the commands
/// the servo map makes of the packet, and answers with one sensor reply (io/sitl.hpp). Lockstep: the
/// physics advances only when a new frame arrives, so the autopilot may run at any speed.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/io/sitl.hpp"

namespace tiltrotor {

struct SitlServerOptions {
  std::string address = "127.0.0.1";  ///< the address to listen on
  int port = kSitlBasePort;           ///< UDP port; 0 picks a free one (tests)
  /// Pace the physics to the wall clock: never reply before the wall time since the first frame
  /// reaches the physics time (for a ground station watching a flight; lockstep needs no pacing).
  bool realtime = false;
  /// Stop after this many frames (0: no limit).
  long max_frames = 0;
  /// Stop after this long without a datagram once one has come [s] (0: wait for ever).
  double idle_timeout_s = 0;
  /// Sensor noise added to every reply: white, Gaussian, per axis, from `noise_seed` (0: none). The
  /// position, velocity and attitude are sent exact: ArduPilot's own SIM_GPS_*, SIM_BARO_* and
  /// SIM_MAG_* parameters add their sensors' errors.
  double gyro_noise_std = 0;   ///< [rad/s]
  double accel_noise_std = 0;  ///< [m/s²]
  std::uint64_t noise_seed = 1;
  /// Where warnings go (bad datagrams: at most one line a second with the count; restarts; a crash).
  std::function<void(const std::string&)> warn = [](const std::string&) {};
};

/// Counters of one server run.
struct SitlStats {
  long frames = 0;        ///< physics frames advanced (one per new frame_count)
  long replies = 0;       ///< sensor replies sent (frames + resends)
  long repeated = 0;      ///< packets with the last frame_count again: the last reply was resent
  long missed = 0;        ///< frame counts skipped (each gap advances the physics by one frame only)
  long restarts = 0;      ///< the autopilot restarted (frame_count went back): the vehicle was reset
  long bad_datagrams = 0; ///< datagrams that were not servo packets: counted and dropped
  nlohmann::json ToJson() const;
};

/// One flight: from the first frame (or a restart) to the end of the run or the next restart.
struct SitlFlight {
  ScenarioResult result;   ///< the simulation, as `simulate` records it
  /// The pulse widths [µs] held at each logged sample (result.simulation.samples order).
  std::vector<std::array<std::uint16_t, kSitlMaxServos>> pwm;
  int num_servos = 16;     ///< outputs the autopilot sends (16 or 32)
  double frame_rate = 0;   ///< the autopilot's frame rate [Hz] (the last one seen)
  SitlStats stats;         ///< the counters up to the end of this flight
};

/// The flight's table: MakeTrajectoryTable's columns and pwm_1 … pwm_N (N = num_servos).
TrajectoryTable MakeSitlTrajectoryTable(const SitlFlight& flight);
/// Write DIR/trajectory.csv, trajectory.mat and summary.json (with "sitl": the counters, the frame
/// rate and the servo map's outputs) atomically; `extra` is merged into the summary.
void WriteSitlOutputs(const std::filesystem::path& dir, const SitlFlight& flight, const ServoMap& map,
                      const nlohmann::json& extra = nlohmann::json::object());

/// The plant a SITL run flies: a scenario's vehicle, environment, wind, initial state and simulation
/// options (integrator, termination, output rate, duration: the longest flight). The ground, for the
/// landing gear and for the crash check, is termination.ground_altitude (none: no ground).
class SitlServer {
 public:
  /// Binds the UDP socket (std::runtime_error naming the address and port if it cannot) and checks
  /// that `map` fits the vehicle (std::invalid_argument).
  SitlServer(Scenario plant, ServoMap map, SitlServerOptions options);
  ~SitlServer();

  /// The port the server listens on (the bound one when options.port was 0).
  int port() const;
  /// Serve until an interrupt (RequestInterrupt()), max_frames, the idle timeout or the end of the
  /// plant's duration. `on_flight` receives every finished flight: at each restart and at the end.
  SitlStats Serve(const std::function<void(const SitlFlight&)>& on_flight);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The state a vehicle settles to on its landing gear with the motors off: `plant.initial` (its x, y,
/// ψ) moved to the ground of `termination.ground_altitude` (0 if unset), level and at rest, simulated for `settle_s`
/// seconds with every rotor at its minimum speed, the tilts and surfaces at their initial positions.
InitialConditions SettleOnGround(const Scenario& plant, double settle_s = 2.0);

}  // namespace tiltrotor
