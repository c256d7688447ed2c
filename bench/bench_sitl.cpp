// SPDX-License-Identifier: GPL-3.0-or-later
// `tiltrotor sitl`: lockstep frames per second with tt1-vtol, served to a fake autopilot over UDP on
// loopback (issue target: ≥ 20 000 frames/s on one core). The process is pinned to one CPU, so the
// server and the fake autopilot share it: frames/s is the one-core figure with the autopilot's own
// work included; server_cpu_us_per_frame is the server thread's CPU per frame alone.
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <ctime>
#include <thread>

#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/sitl.hpp"
#include "tiltrotor/bridge/sitl_server.hpp"

namespace tiltrotor {
namespace {

double ThreadCpuSeconds(pthread_t t) {
  clockid_t id;
  pthread_getcpuclockid(t, &id);
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_SitlLockstepFrames(benchmark::State& state) {
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(0, &one);
  cpu_set_t saved;
  sched_getaffinity(0, sizeof saved, &saved);
  sched_setaffinity(0, sizeof one, &one);  // this thread; the server thread inherits it

  Scenario plant;
  plant.vehicle = LoadVehicle(std::string(TILTROTOR_SOURCE_DIR) + "/configs/vehicles/tt1-vtol.yaml");
  plant.options.termination.ground_altitude = 0.0;
  plant.options.duration = 3600;
  plant.options.integrator.dt = 1.0 / 1200;
  plant.initial = SettleOnGround(plant);
  const ActuatorLayout layout(plant.vehicle);
  const ServoMap map = LoadServoMap(std::string(TILTROTOR_SOURCE_DIR) + "/configs/sitl/tt1-vtol-servos.yaml", layout);
  SitlServerOptions o;
  o.port = 0;
  o.idle_timeout_s = 0.5;
  SitlServer server(plant, map, o);
  std::thread serving([&] { server.Serve([](const SitlFlight&) {}); });

  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(server.port()));
  ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  ServoPacket p;
  p.num_servos = 16;
  p.frame_rate = 1200;
  p.pwm = map.Pwm(plant.initial.actuators.value());
  char buf[4096];
  std::uint32_t frame = 0;
  const auto one_frame = [&] {
    p.frame_count = frame++;
    const std::vector<std::byte> d = EncodeServoPacket(p);
    ::send(fd, d.data(), d.size(), 0);
    pollfd pf{fd, POLLIN, 0};
    if (::poll(&pf, 1, 2000) <= 0 || ::recv(fd, buf, sizeof buf, 0) <= 0) return false;
    return true;
  };
  for (int i = 0; i < 100; ++i) one_frame();  // warm-up: the first frame builds the flight
  const double cpu0 = ThreadCpuSeconds(serving.native_handle());
  long frames = 0;
  for (auto _ : state) {
    if (!one_frame()) {
      state.SkipWithError("no reply from the server");
      break;
    }
    ++frames;
  }
  const double cpu = ThreadCpuSeconds(serving.native_handle()) - cpu0;
  ::close(fd);
  serving.join();  // the idle timeout ends it
  sched_setaffinity(0, sizeof saved, &saved);
  state.SetItemsProcessed(frames);
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["server_cpu_us_per_frame"] = frames > 0 ? 1e6 * cpu / static_cast<double>(frames) : 0;
}
BENCHMARK(BM_SitlLockstepFrames)->UseRealTime()->MinTime(2.0);

}  // namespace
}  // namespace tiltrotor
