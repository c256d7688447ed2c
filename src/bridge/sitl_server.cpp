// SPDX-License-Identifier: GPL-3.0-or-later
// The lockstep physics server for ArduPilot's JSON SITL interface.
#include "tiltrotor/bridge/sitl_server.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace tiltrotor {

nlohmann::json SitlStats::ToJson() const {
  return {{"frames", frames},   {"replies", replies},   {"repeated", repeated},
          {"missed", missed},   {"restarts", restarts}, {"bad_datagrams", bad_datagrams}};
}

TrajectoryTable MakeSitlTrajectoryTable(const SitlFlight& flight) {
  TrajectoryTable table = MakeTrajectoryTable(flight.result);
  const Eigen::Index rows = table.data.rows(), cols = table.data.cols();
  if (static_cast<std::size_t>(rows) != flight.pwm.size())
    throw std::logic_error(fmt::format("SITL flight: {} samples but {} PWM rows", rows, flight.pwm.size()));
  table.data.conservativeResize(rows, cols + flight.num_servos);
  for (int i = 0; i < flight.num_servos; ++i) {
    table.columns.push_back(fmt::format("pwm_{}", i + 1));
    for (Eigen::Index r = 0; r < rows; ++r)
      table.data(r, cols + i) = flight.pwm[static_cast<std::size_t>(r)][static_cast<std::size_t>(i)];
  }
  return table;
}

void WriteSitlOutputs(const std::filesystem::path& dir, const SitlFlight& flight, const ServoMap& map,
                      const nlohmann::json& extra) {
  nlohmann::json summary = ScenarioSummary(flight.result);
  nlohmann::json outputs = nlohmann::json::array();
  for (const ServoOutput& o : map.outputs())
    outputs.push_back({{"servo", o.servo}, {"function", o.function}, {"channel", flight.result.simulation.input_names.at(static_cast<std::size_t>(o.channel))}});
  summary["sitl"] = {{"frame_rate_hz", flight.frame_rate}, {"num_servos", flight.num_servos},
                     {"stats", flight.stats.ToJson()}, {"outputs", outputs}};
  summary.update(extra);
  WriteTrajectoryOutputs(dir, MakeSitlTrajectoryTable(flight), summary);
}

InitialConditions SettleOnGround(const Scenario& plant, double settle_s) {
  const VehicleParams& v = plant.vehicle;
  if (!v.landing_gear || !v.components.On("ground_contact"))
    throw std::invalid_argument("the vehicle has no landing gear (a landing_gear: block with components.ground_contact "
                                "on) to stand on");
  const double ground = plant.options.termination.ground_altitude.value_or(0.0);
  EnvironmentParams environment = plant.environment;
  environment.ground_altitude = ground;
  double lowest = -1e300;  // the gear point furthest below the CoM (body z, down) with the vehicle level
  for (const Eigen::Vector3d& r : v.landing_gear->points_B) lowest = std::max(lowest, r.z());
  InitialConditions init = plant.initial;
  init.x0.segment<3>(3).setZero();
  init.x0.segment<2>(6).setZero();  // level: roll and pitch 0, heading kept
  init.x0.tail<3>().setZero();
  init.x0[2] = -(ground + lowest);  // gear points just touching
  const Model<double> model(v, environment);
  InputVector<double> off = init.actuators.value_or(model.layout().Zero());
  for (int i = 0; i < 3; ++i) off[model.layout().omega(i)] = model.layout()[model.layout().omega(i)].min;
  off = model.layout().Saturate(off);
  init.actuators = off;
  SimulationOptions opt = plant.options;
  opt.duration = settle_s;
  opt.output_rate = 1 / settle_s;
  opt.termination.ground_altitude = ground;
  InputSchedule hold = InputSchedule::Constant(off);
  const SimulationResult r = Simulate(model, init, hold, WindField(), opt);
  if (r.status != SimStatus::kCompleted)
    throw std::runtime_error(fmt::format("the vehicle did not settle on its landing gear: {}", r.reason));
  InitialConditions settled;
  settled.x0 = r.final_state;
  settled.actuators = r.samples.back().u_actual;
  return settled;
}

struct SitlServer::Impl {
  Scenario plant;
  ServoMap map;
  SitlServerOptions options;
  int fd = -1;
  int port = 0;

  Impl(Scenario p, ServoMap m, SitlServerOptions o) : plant(std::move(p)), map(std::move(m)), options(std::move(o)) {}
  ~Impl() {
    if (fd >= 0) ::close(fd);
  }
};

namespace {

/// The flight in progress: the model, wind and Simulation, and what the server keeps between frames.
class Flight {
 public:
  Flight(const Scenario& plant, const ServoPacket& first)
      : model_(plant.vehicle, plant.environment), wind_(plant.wind, plant.options.duration),
        sim_(model_, wind_, plant.options, plant.initial), duration_(plant.options.duration) {
    cmd_ = plant.initial.actuators.value_or(model_.layout().Zero());
    out_.num_servos = first.num_servos;
    SetRate(first.frame_rate);
  }

  const Model<double>& model() const { return model_; }
  const InputVector<double>& command() const { return cmd_; }
  bool stopped() const { return sim_.stopped(); }
  const std::string& reason() const { return sim_.reason(); }

  /// Advance by one frame with the command of `packet`; false if the plant's duration is reached.
  bool Advance(const ServoPacket& packet, const ServoMap& map) {
    if (packet.frame_rate != rate_) SetRate(packet.frame_rate);
    cmd_ = map.Command(packet, cmd_);
    ++frames_since_rate_;
    const double t_end = t_rate_ + static_cast<double>(frames_since_rate_) / rate_;
    if (t_end > duration_ + 1e-9) return false;
    time_ = t_end;
    if (!sim_.stopped()) {
      sim_.Hold(cmd_, std::min(t_end, duration_));
      while (out_.pwm.size() < sim_.samples().size()) out_.pwm.push_back(packet.pwm);
    }
    last_pwm_ = packet.pwm;
    return true;
  }

  SensorReply Reply() const {
    SensorReply r;
    const IntegratorState& s = sim_.state();
    const Eigen::Vector4d q = s.segment<4>(6).normalized();
    const Eigen::Matrix3d R = RotationFromQuaternion<double>(q);
    r.timestamp = time_;
    r.position_N = s.head<3>();
    r.velocity_N = R * s.segment<3>(3);
    r.quaternion = q;
    r.gyro_B = s.segment<3>(10);
    r.accel_B = sim_.stopped() ? Eigen::Vector3d(R.transpose() * Eigen::Vector3d(0, 0, -model_.environment().gravity))
                               : sim_.SpecificForce_B();
    const Eigen::Vector3d air_B = s.segment<3>(3) - R.transpose() * sim_.wind_N();
    r.airspeed = std::max(0.0, air_B.x());
    return r;
  }

  /// End the flight; `why` says what ended it (the physics' own reason if it stopped).
  SitlFlight Finish(const SitlStats& stats, const std::string& why) {
    SitlFlight f = std::move(out_);
    f.result.simulation = sim_.Finish();
    if (f.result.simulation.status == SimStatus::kCompleted)
      f.result.simulation.reason = fmt::format("the flight ended at t = {:.6g} s: {}", time_, why);
    while (f.pwm.size() < f.result.simulation.samples.size()) f.pwm.push_back(last_pwm_);
    f.frame_rate = rate_;
    f.stats = stats;
    return f;
  }

 private:
  void SetRate(double rate) {
    t_rate_ = time_;
    frames_since_rate_ = 0;
    rate_ = rate;
  }

  Model<double> model_;
  WindField wind_;
  Simulation sim_;
  double duration_;
  InputVector<double> cmd_;
  SitlFlight out_;
  std::array<std::uint16_t, kSitlMaxServos> last_pwm_{};
  double rate_ = 0, t_rate_ = 0, time_ = 0;
  long frames_since_rate_ = 0;
};

}  // namespace

SitlServer::SitlServer(Scenario plant, ServoMap map, SitlServerOptions options)
    : impl_(std::make_unique<Impl>(std::move(plant), std::move(map), std::move(options))) {
  for (const auto& [name, v] : {std::pair{"gyro noise", impl_->options.gyro_noise_std},
                                std::pair{"accelerometer noise", impl_->options.accel_noise_std}})
    if (!(std::isfinite(v) && v >= 0 && v < 1e3))
      throw std::invalid_argument(fmt::format("{} {:g} must be a standard deviation in [0, 1000)", name, v));
  // One ground for the gear and for the crash check: termination.ground_altitude (none: no ground).
  impl_->plant.environment.ground_altitude = impl_->plant.options.termination.ground_altitude;
  const ActuatorLayout layout(impl_->plant.vehicle);
  if (layout.names() != impl_->map.layout().names())
    throw std::invalid_argument(fmt::format("the servo map drives the channels {}; the vehicle has {}",
                                            fmt::join(impl_->map.layout().names(), ", "),
                                            fmt::join(layout.names(), ", ")));
  impl_->fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (impl_->fd < 0) throw std::runtime_error(fmt::format("cannot open a UDP socket: {}", std::strerror(errno)));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(impl_->options.port));
  if (::inet_pton(AF_INET, impl_->options.address.c_str(), &a.sin_addr) != 1)
    throw std::invalid_argument(fmt::format("address '{}' is not an IPv4 address", impl_->options.address));
  if (::bind(impl_->fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    throw std::runtime_error(fmt::format("cannot listen on UDP {}:{}: {}", impl_->options.address, impl_->options.port,
                                         std::strerror(errno)));
  socklen_t len = sizeof a;
  ::getsockname(impl_->fd, reinterpret_cast<sockaddr*>(&a), &len);
  impl_->port = ntohs(a.sin_port);
}

SitlServer::~SitlServer() = default;

int SitlServer::port() const { return impl_->port; }

SitlStats SitlServer::Serve(const std::function<void(const SitlFlight&)>& on_flight) {
  Impl& m = *impl_;
  SitlStats stats;
  std::optional<Flight> flight;
  std::uint32_t last_count = 0;
  std::string reply;
  sockaddr_in peer{};
  socklen_t peer_len = sizeof peer;
  std::array<std::byte, 2048> buf{};
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_datagram = Clock::now(), last_warning{}, wall0{};
  long bad_since_warning = 0;
  std::mt19937_64 rng(m.options.noise_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  bool crash_reported = false;
  const auto end_flight = [&](const std::string& why) {
    if (flight) on_flight(flight->Finish(stats, why));
    flight.reset();
  };
  std::string why_end = "the server was interrupted (Ctrl-C or SIGTERM)";
  const auto send = [&] {
    ::sendto(m.fd, reply.data(), reply.size(), 0, reinterpret_cast<const sockaddr*>(&peer), peer_len);
    ++stats.replies;
  };
  while (!InterruptRequested() && (m.options.max_frames == 0 || stats.frames < m.options.max_frames)) {
    pollfd p{m.fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) {
      if (m.options.idle_timeout_s > 0 && flight &&
          std::chrono::duration<double>(Clock::now() - last_datagram).count() > m.options.idle_timeout_s) {
        why_end = fmt::format("no packet for {:g} s (--idle-timeout)", m.options.idle_timeout_s);
        m.options.warn(why_end);
        break;
      }
      continue;
    }
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    const ssize_t n = ::recvfrom(m.fd, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) continue;
    last_datagram = Clock::now();
    std::string why;
    const std::optional<ServoPacket> packet =
        DecodeServoPacket(std::span<const std::byte>(buf.data(), static_cast<std::size_t>(n)), &why);
    const bool too_few = packet && packet->num_servos < m.map.max_servo();
    if (too_few) why = fmt::format("{} servo outputs; the servo map reads output {}", packet->num_servos, m.map.max_servo());
    if (!packet || too_few) {
      ++stats.bad_datagrams;
      ++bad_since_warning;
      if (last_datagram - last_warning >= std::chrono::seconds(1)) {
        m.options.warn(fmt::format("dropped {} datagram(s) that are not servo packets ({} in all); the last: {}",
                                   bad_since_warning, stats.bad_datagrams, why));
        last_warning = last_datagram;
        bad_since_warning = 0;
      }
      continue;
    }
    peer = from;
    peer_len = from_len;
    if (flight && packet->frame_count == last_count) {  // the autopilot missed our reply: send it again
      ++stats.repeated;
      send();
      continue;
    }
    if (flight && packet->frame_count < last_count) {
      ++stats.restarts;
      m.options.warn(fmt::format("the autopilot restarted (frame {} after {}): the vehicle is reset",
                                 packet->frame_count, last_count));
      end_flight("the autopilot restarted");
    }
    if (!flight) {
      flight.emplace(m.plant, *packet);
      wall0 = Clock::now();
      crash_reported = false;
    } else if (packet->frame_count > last_count + 1) {
      stats.missed += packet->frame_count - last_count - 1;
    }
    last_count = packet->frame_count;
    if (!flight->Advance(*packet, m.map)) {
      why_end = fmt::format("it reached the longest flight, {:g} s (--duration)", m.plant.options.duration);
      m.options.warn(why_end);
      break;
    }
    ++stats.frames;
    if (flight->stopped() && !crash_reported) {
      m.options.warn(fmt::format("the physics stopped: {}; the vehicle stays there until the autopilot restarts",
                                 flight->reason()));
      crash_reported = true;
    }
    SensorReply r = flight->Reply();
    for (int i = 0; i < 3; ++i) {
      if (m.options.gyro_noise_std > 0) r.gyro_B[i] += m.options.gyro_noise_std * normal(rng);
      if (m.options.accel_noise_std > 0) r.accel_B[i] += m.options.accel_noise_std * normal(rng);
    }
    reply = EncodeSensorReply(r);
    if (m.options.realtime) std::this_thread::sleep_until(wall0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(r.timestamp)));
    send();
  }
  if (m.options.max_frames > 0 && stats.frames >= m.options.max_frames)
    why_end = fmt::format("{} frames served (--frames)", stats.frames);
  end_flight(why_end);
  return stats;
}

}  // namespace tiltrotor
