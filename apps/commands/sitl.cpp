// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor sitl`: the physics server for ArduPilot SITL (`--model JSON`), docs/ardupilot.md.
#include <fmt/format.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <cstdint>
#include <optional>

#include "common.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/bridge/sitl_server.hpp"

namespace tiltrotor::cli {
namespace {

struct SitlArgs {
  std::string vehicle, scenario, servo_map, output_dir, address = "127.0.0.1";
  int port = kSitlBasePort, instance = 0;
  bool realtime = false, quiet = false;
  double duration = 3600, output_rate = 100, physics_rate = 1200, idle_timeout = 0;
  double gyro_noise_deg_s = 0, accel_noise_m_s2 = 0;
  std::uint64_t noise_seed = 1;
  long frames = 0;
};

/// configs/sitl/STEM-servos.yaml beside the vehicle's directory (configs/vehicles/STEM.yaml).
std::filesystem::path DefaultServoMap(const std::filesystem::path& vehicle) {
  return vehicle.parent_path() / ".." / "sitl" / (vehicle.stem().string() + "-servos.yaml");
}

int RunSitl(const SitlArgs& a) {
  if (a.vehicle.empty() == a.scenario.empty())
    throw UsageError("sitl: give the vehicle (--vehicle V.yaml) or a scenario (--scenario S.yaml), one of them");
  if (a.instance < 0 || a.instance > 100) throw UsageError(fmt::format("sitl: --instance {} is not in 0..100", a.instance));
  Scenario plant;
  std::filesystem::path vehicle_file = a.vehicle;
  if (!a.scenario.empty()) {
    plant = LoadScenario(a.scenario);
    if (plant.control)
      throw UsageError(fmt::format("sitl: {} is a closed-loop scenario; in SITL the autopilot is the controller: "
                                   "remove its control: section",
                                   a.scenario));
    vehicle_file = a.scenario;
  } else {
    plant.name = "sitl";
    plant.vehicle = LoadVehicle(a.vehicle);
    plant.options.termination.ground_altitude = 0.0;
  }
  if (!(a.duration > 0)) throw UsageError(fmt::format("sitl: --duration {:g} must be > 0", a.duration));
  if (!(a.physics_rate > 0)) throw UsageError(fmt::format("sitl: --physics-rate {:g} must be > 0", a.physics_rate));
  plant.options.duration = a.duration;
  plant.options.output_rate = a.output_rate;
  plant.options.input_rate = a.physics_rate;  // only bounds the step count (Validate): one hold per frame
  plant.options.integrator.dt = 1 / a.physics_rate;
  try {
    plant.options.Validate();
  } catch (const ParameterError& e) {
    throw UsageError(fmt::format("sitl: {}", e.what()));
  }
  if (plant.vehicle.landing_gear && plant.vehicle.components.On("ground_contact")) {
    if (!plant.options.termination.ground_altitude) plant.options.termination.ground_altitude = 0.0;
    plant.initial = SettleOnGround(plant);
  } else if (-plant.initial.x0[2] <= plant.options.termination.ground_altitude.value_or(-1e300)) {
    throw UsageError("sitl: the vehicle has no landing gear (landing_gear: and components.ground_contact: on) and "
                     "starts on the ground; the autopilot arms on the ground: fly a vehicle with gear "
                     "(configs/vehicles/tt1-vtol.yaml) or start it in the air with --scenario");
  }
  const std::filesystem::path map_file =
      (a.servo_map.empty() ? DefaultServoMap(vehicle_file) : std::filesystem::path(a.servo_map)).lexically_normal();
  if (a.servo_map.empty() && !std::filesystem::exists(map_file))
    throw UsageError(fmt::format("sitl: no servo map given and none at {}: pass --servo-map M.yaml (docs/ardupilot.md)",
                                 map_file.string()));
  const ActuatorLayout layout(plant.vehicle);
  const ServoMap map = LoadServoMap(map_file, layout);
  CheckOutputDirectory(a.output_dir);
  SitlServerOptions opt;
  opt.address = a.address;
  opt.port = a.port + 10 * a.instance;
  opt.realtime = a.realtime;
  opt.max_frames = a.frames;
  opt.idle_timeout_s = a.idle_timeout;
  opt.gyro_noise_std = a.gyro_noise_deg_s * 3.14159265358979323846 / 180;
  opt.accel_noise_std = a.accel_noise_m_s2;
  opt.noise_seed = a.noise_seed;
  const bool quiet = a.quiet;
  opt.warn = [quiet](const std::string& s) {
    if (!quiet) std::cerr << "sitl: " << s << "\n";
  };
  for (const int sig : {SIGINT, SIGTERM})
    std::signal(sig, [](int s) {
      RequestInterrupt();
      std::signal(s, SIG_DFL);
    });
  SitlServer server(plant, map, opt);
  if (!quiet)
    std::cout << fmt::format("sitl: {} on UDP {}:{} (ArduPilot: --model JSON:{}), servo map {}; Ctrl-C ends the "
                             "flight and writes {}\n",
                             plant.vehicle.name, a.address, server.port(), a.address, map_file.string(), a.output_dir)
              << std::flush;
  SimStatus last = SimStatus::kCompleted;
  long flights = 0;
  const nlohmann::json description = ScenarioDescriptionJson(plant);
  server.Serve([&](const SitlFlight& f) {
    ++flights;
    last = f.result.simulation.status;
    WriteSitlOutputs(a.output_dir, f, map, description);
    if (!quiet)
      std::cout << fmt::format("flight {}: {}: {}; {} frames at {:g} Hz; wrote {}/trajectory.csv ({} samples), "
                               "trajectory.mat and summary.json\n",
                               flights, ToString(last), f.result.simulation.reason, f.stats.frames, f.frame_rate,
                               a.output_dir, f.result.simulation.samples.size());
  });
  if (flights == 0 && !quiet) std::cout << "sitl: no servo packet arrived; nothing written\n";
  return last == SimStatus::kCompleted || last == SimStatus::kInterrupted ? 0 : 1;
}

}  // namespace

Command RegisterSitl(CLI::App& parent) {
  auto a = std::make_shared<SitlArgs>();
  CLI::App* s = parent.add_subcommand("sitl", "Physics server for ArduPilot SITL (JSON interface, lockstep; docs/ardupilot.md)");
  s->add_option("--vehicle", a->vehicle, "Vehicle YAML file; it starts settled on its landing gear at the origin");
  s->add_option("--scenario", a->scenario,
                "Scenario YAML file instead of --vehicle: its vehicle, environment, wind, initial state, integrator and "
                "termination (open loop; its inputs are ignored)");
  s->add_option("--servo-map", a->servo_map,
                "Servo map YAML (default: configs/sitl/STEM-servos.yaml beside the vehicle's directory)");
  s->add_option("-o,--output", a->output_dir, "Output directory (trajectory.csv with pwm_N columns, trajectory.mat, "
                                              "summary.json), written at the end and at each autopilot restart")
      ->required();
  s->add_option("--port", a->port, "UDP port of instance 0 (ArduPilot's default 9002)")->check(CLI::Range(0, 65535));
  s->add_option("--instance", a->instance, "SITL instance N (-I N): listens on port + 10 N");
  s->add_option("--address", a->address, "Address to listen on");
  s->add_flag("--realtime", a->realtime, "Pace the physics to the wall clock (lockstep needs no pacing)");
  s->add_option("--duration", a->duration, "Longest flight [s] (physics time)");
  s->add_option("--physics-rate", a->physics_rate, "Integrator rate [Hz]: RK4 steps no longer than 1/rate; a frame "
                                                   "of the autopilot takes the fewest equal steps");
  s->add_option("--output-rate", a->output_rate, "Logged sample rate [Hz]");
  s->add_option("--frames", a->frames, "Stop after this many frames (0: no limit)");
  s->add_option("--idle-timeout", a->idle_timeout, "Stop after this long without a packet [s] (0: wait for ever)");
  s->add_option("--gyro-noise-deg-s", a->gyro_noise_deg_s, "White noise on the gyro, standard deviation per axis [deg/s]")
      ->check(CLI::Range(0.0, 1000.0));
  s->add_option("--accel-noise-m-s2", a->accel_noise_m_s2, "White noise on the accelerometer, per axis [m/s^2]")
      ->check(CLI::Range(0.0, 1000.0));
  s->add_option("--noise-seed", a->noise_seed, "Seed of the sensor noise");
  s->add_flag("-q,--quiet", a->quiet, "Print nothing but errors");
  return {s, [a] { return RunSitl(*a); }};
}

}  // namespace tiltrotor::cli
