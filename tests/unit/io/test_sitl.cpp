// SPDX-License-Identifier: GPL-3.0-or-later
// ArduPilot's JSON SITL interface: the servo packet and the sensor reply (framed and spelled as
// ArduPilot's parser needs), the servo map and its errors, and the lockstep server driven over UDP on
// loopback by a test-side fake autopilot: timestamps, repeated and restarted frame counts, bad
// datagrams, the accelerometer at rest on the gear, and a hover closed through the PWM interface.
#include <arpa/inet.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <thread>

#include "../test_support.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/sitl.hpp"
#include "tiltrotor/bridge/sitl_server.hpp"
#include "tiltrotor/math/rotation.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;
using test::ExpectConfigError;
using test::SourcePath;

const std::string kMapFile = SourcePath("configs/sitl/tt1-vtol-servos.yaml");

VehicleParams Vtol() { return LoadVehicle(SourcePath("configs/vehicles/tt1-vtol.yaml")); }

// ---- ArduPilot's reading of a reply --------------------------------------------------------------------

/// The value of `key` read as ArduPilot's SIM_JSON parser reads it: the first occurrence of `key` after
/// the first occurrence of `section`, then the value starting right after the key's closing quote and
/// colon (two characters), read as a number or a list "[a, b, ...]". Nullopt where ArduPilot's read
/// fails (e.g. whitespace after the colon: its sscanf format starts with '[').
std::optional<std::vector<double>> ArduPilotRead(const std::string& json, const std::string& section,
                                                 const std::string& key, int n) {
  std::size_t p = json.find(section);
  if (p == std::string::npos) return std::nullopt;
  p = json.find(key, p + section.size() + 1);
  if (p == std::string::npos) return std::nullopt;
  const char* c = json.c_str() + p + key.size() + 2;
  std::vector<double> v;
  if (n == 1) {
    char* end = nullptr;
    v.push_back(std::strtod(c, &end));
    if (end == c) return std::nullopt;
    return v;
  }
  if (*c != '[') return std::nullopt;
  ++c;
  for (int i = 0; i < n; ++i) {
    char* end = nullptr;
    v.push_back(std::strtod(c, &end));
    if (end == c) return std::nullopt;
    c = end;
    while (*c == ' ') ++c;
    if (*c != (i + 1 < n ? ',' : ']')) return std::nullopt;
    ++c;
  }
  return v;
}

SensorReply SomeReply() {
  SensorReply r;
  r.timestamp = 12.345678901234;
  r.gyro_B = {0.1, -0.2, 0.3};
  r.accel_B = {-0.5, 0.25, -9.80665};
  r.position_N = {100.5, -20.25, -15};
  r.velocity_N = {16, 0.5, -0.125};
  r.quaternion = {0.9238795325112867, 0, 0.3826834323650898, 0};
  r.airspeed = 15.75;
  return r;
}

TEST(SitlProtocol, ReplyIsOneCompactJsonLineThatArduPilotsParserReads) {
  const SensorReply r = SomeReply();
  const std::string json = EncodeSensorReply(r);
  ASSERT_FALSE(json.empty());
  EXPECT_EQ(json.back(), '\n');
  EXPECT_EQ(json.find('\n'), json.size() - 1) << "one line";
  EXPECT_EQ(json.find(' '), std::string::npos) << "no whitespace anywhere: " << json;
  EXPECT_EQ(json.front(), '{');
  const auto read = [&](const char* section, const char* key, int n) {
    const auto v = ArduPilotRead(json, section, key, n);
    EXPECT_TRUE(v) << section << "/" << key << " not readable in " << json;
    return v.value_or(std::vector<double>(static_cast<std::size_t>(n), NAN));
  };
  EXPECT_EQ(read("", "timestamp", 1)[0], r.timestamp);  // shortest round-trip printing: exact
  const auto expect3 = [](const std::vector<double>& v, const Eigen::Vector3d& e) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(v[static_cast<std::size_t>(i)], e[i]);
  };
  expect3(read("imu", "gyro", 3), r.gyro_B);
  expect3(read("imu", "accel_body", 3), r.accel_B);
  expect3(read("", "position", 3), r.position_N);
  expect3(read("", "velocity", 3), r.velocity_N);
  const std::vector<double> q = read("", "quaternion", 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(q[static_cast<std::size_t>(i)], r.quaternion[i]);
  EXPECT_EQ(read("", "airspeed", 1)[0], r.airspeed);
}

TEST(SitlProtocol, TheTestParserRejectsWhitespaceAfterTheColonAsArduPilotDoes) {
  // Pins the rule the reply must follow: ArduPilot fails "Failed to parse Vector3f for imu/gyro" on this.
  EXPECT_FALSE(ArduPilotRead(R"({"imu": {"gyro": [0, 0, 0]}})", "imu", "gyro", 3));
  EXPECT_TRUE(ArduPilotRead(R"({"imu":{"gyro":[0,0,0]}})", "imu", "gyro", 3));
}

TEST(SitlProtocol, ServoPacketsRoundTripAndMalformedOnesAreRejectedWithAReason) {
  for (const int n : {16, 32}) {
    ServoPacket p;
    p.num_servos = n;
    p.frame_rate = 1200;
    p.frame_count = 0x89abcdefu;
    for (int i = 0; i < n; ++i) p.pwm[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(1000 + 37 * i);
    const std::vector<std::byte> d = EncodeServoPacket(p);
    ASSERT_EQ(d.size(), n == 16 ? kSitlPacketSize16 : kSitlPacketSize32);
    // Little-endian on the wire: magic 18458 = 0x481a.
    if (n == 16) {
      EXPECT_EQ(std::to_integer<int>(d[0]), 0x1a);
    }
    const auto q = DecodeServoPacket(d);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->num_servos, n);
    EXPECT_EQ(q->frame_rate, 1200);
    EXPECT_EQ(q->frame_count, 0x89abcdefu);
    EXPECT_EQ(q->pwm, p.pwm);
  }
  ServoPacket p;
  p.num_servos = 16;
  p.frame_rate = 1200;
  std::vector<std::byte> good = EncodeServoPacket(p);
  std::string why;
  const auto rejected = [&](std::vector<std::byte> d, const std::string& piece) {
    why.clear();
    EXPECT_FALSE(DecodeServoPacket(d, &why));
    EXPECT_NE(why.find(piece), std::string::npos) << why;
  };
  rejected({}, "shorter than");
  rejected({good.begin(), good.begin() + 39}, "39 bytes");
  std::vector<std::byte> longer = good;
  longer.push_back(std::byte{0});
  rejected(longer, "41 bytes");
  std::vector<std::byte> magic = good;
  magic[0] = std::byte{0x12};
  rejected(magic, "magic");
  std::vector<std::byte> rate = good;
  rate[2] = rate[3] = std::byte{0};
  rejected(rate, "frame_rate 0");
}

// ---- the servo map --------------------------------------------------------------------------------------

TEST(SitlServoMap, ShippedMapDrivesEveryChannelOfTt1VtolAndInvertsToWithinOneMicrosecond) {
  const ActuatorLayout layout(Vtol());
  const ServoMap map = LoadServoMap(kMapFile, layout);
  ASSERT_EQ(map.outputs().size(), 7u);
  EXPECT_EQ(map.max_servo(), 7);
  ServoPacket p;
  p.num_servos = 16;
  p.frame_rate = 1200;
  p.pwm[0] = p.pwm[1] = 1500;  // elevons at trim
  p.pwm[2] = p.pwm[3] = 1100;  // tilts: -10 + 0.1 * 100 = 0 deg
  p.pwm[4] = 2000;             // Motor4, the tail: full throttle
  p.pwm[5] = 1000;             // Motor1, front right: idle
  p.pwm[6] = 1250;             // Motor2, front left: a quarter
  const InputVector<double> u = map.Command(p, layout.Zero());
  const double deg = M_PI / 180;
  EXPECT_NEAR(u[layout.Index("eta_l")], 0, 1e-15);
  EXPECT_NEAR(u[layout.Index("delta_l")], 0, 1e-15);
  EXPECT_NEAR(u[layout.Index("delta_r")], 0, 1e-15);
  EXPECT_DOUBLE_EQ(u[layout.Index("omega_b")], 1171);
  EXPECT_DOUBLE_EQ(u[layout.Index("omega_r")], 0);
  EXPECT_DOUBLE_EQ(u[layout.Index("omega_l")], 1171 * 0.25);
  p.pwm[1] = 2000;  // ElevonLeft full "up" in ArduPilot's sense: trailing edge up, eta = -30 deg
  p.pwm[2] = 2500;  // beyond the range: clamped to 90 deg
  EXPECT_NEAR(map.Command(p, layout.Zero())[layout.Index("eta_l")], -30 * deg, 1e-15);
  EXPECT_NEAR(map.Command(p, layout.Zero())[layout.Index("delta_l")], 90 * deg, 1e-15);
  // A zero pulse: the motor stops, the servo holds the previous command.
  InputVector<double> previous = layout.Zero();
  previous[layout.Index("delta_r")] = 0.3;
  previous[layout.Index("omega_l")] = 500;
  p.pwm[3] = 0;
  p.pwm[6] = 0;
  const InputVector<double> held = map.Command(p, previous);
  EXPECT_EQ(held[layout.Index("delta_r")], 0.3);
  EXPECT_EQ(held[layout.Index("omega_l")], 0);
  // The inverse: PWM of a command, back through the map: within half a microsecond's worth.
  InputVector<double> cmd = layout.Zero();
  cmd << 900, 910, 920, 0.2, 0.25, 0.1, -0.15;
  ServoPacket q;
  q.num_servos = 16;
  q.frame_rate = 1200;
  const auto pwm = map.Pwm(cmd);
  std::copy(pwm.begin(), pwm.begin() + 16, q.pwm.begin());
  const InputVector<double> back = map.Command(q, layout.Zero());
  for (const ServoOutput& o : map.outputs())
    EXPECT_NEAR(back[o.channel], cmd[o.channel], 0.5 * std::abs(o.value_high - o.value_low) / 1000 + 1e-12)
        << layout[o.channel].name;
  // A 16-servo packet cannot feed a map reading output 20.
  std::vector<ServoOutput> outs = map.outputs();
  outs[0].servo = 20;
  const ServoMap wide(layout, outs);
  EXPECT_THROW(wide.Command(p, layout.Zero()), std::invalid_argument);
}

class SitlServoMapErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / fmt::format("tiltrotor-sitl-map-{}", ::getpid());
    fs::create_directories(dir_);
    std::ifstream in(kMapFile);
    shipped_.assign(std::istreambuf_iterator<char>(in), {});
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  /// The line (1-based) of the first line of the shipped map containing `needle`.
  int LineOf(const std::string& needle) const {
    std::istringstream in(shipped_);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
      if (l.find(needle) != std::string::npos) return n;
    ADD_FAILURE() << needle;
    return 0;
  }
  fs::path dir_;
  std::string shipped_;
};

TEST_F(SitlServoMapErrors, AChannelTheVehicleDoesNotHaveIsNamedWithFileLineAndTheChannels) {
  // The tt1-vtol map on the five-input tt1: eta_r (its first output) does not exist there.
  const ActuatorLayout tt1(LoadVehicle(SourcePath("configs/vehicles/tt1.yaml")));
  ExpectConfigError([&] { LoadServoMap(kMapFile, tt1); }, kMapFile, LineOf("actuator: eta_r"), "outputs[0].actuator",
                    {"eta_r", "omega_l, omega_r, omega_b, delta_l, delta_r"});
}

TEST_F(SitlServoMapErrors, EveryMistakeIsAConfigErrorAtItsKey) {
  const ActuatorLayout layout(Vtol());
  struct Case {
    std::string find, replace, key;
    std::vector<std::string> pieces;
  };
  const std::vector<Case> cases{
      {"- servo: 2\n", "- servo: 1\n", "outputs[1].servo", {"output 1 is already mapped by outputs[0]"}},
      {"- servo: 7\n", "- servo: 33\n", "outputs[6].servo", {"output 33 is not in 1..32"}},
      {"    actuator: eta_l\n", "    actuator: eta_r\n", "outputs[1].actuator", {"eta_r is already driven by outputs[0]"}},
      {"    actuator: omega_b\n", "    actuator: omega_bb\n", "outputs[4].actuator", {"omega_bb", "omega_b"}},
      {"    value_rad_s: [0, 1171]\n  - servo: 6", "    value_deg: [0, 90]\n  - servo: 6", "outputs[4].value_deg",
       {"omega_b is a rotor speed channel: give value_rad_s or value_rpm"}},
      {"    pwm_us: [1000, 2000]        # SERVO1_MIN", "    pwm_us: [1500, 1500]        # SERVO1_MIN", "outputs[0].pwm_us",
       {"two different pulse widths"}},
      {"    value_deg: [30, -30]\n  - servo: 2", "    value_deg: [30]\n  - servo: 2", "outputs[0].value_deg",
       {"value [30] has 1 element: expected two values in deg"}},
  };
  for (const Case& c : cases) {
    const std::size_t at = shipped_.find(c.find);
    ASSERT_NE(at, std::string::npos) << c.find;
    std::string text = shipped_;
    text.replace(at, c.find.size(), c.replace);
    const fs::path f = Write("map.yaml", text);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    ExpectConfigError([&] { LoadServoMap(f, layout); }, f, line, c.key, c.pieces);
  }
  // An unknown key: did-you-mean.
  std::string text = shipped_;
  text.replace(text.find("    function: Motor2"), 13, "    funtion:");
  const fs::path f = Write("typo.yaml", text);
  ExpectConfigError([&] { LoadServoMap(f, layout); }, f, LineOf("function: Motor2"), "outputs[6].funtion",
                    {"unknown key 'funtion'", "did you mean 'function'?"});
  // A channel no output drives: named, with the vehicle's channels.
  const std::size_t s7 = shipped_.find("  - servo: 7");
  const fs::path g = Write("missing.yaml", shipped_.substr(0, s7));
  try {
    LoadServoMap(g, layout);
    ADD_FAILURE() << "loaded a map without omega_l";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("channel omega_l is driven by no output"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), g.string());
  }
}

// ---- the server, against a fake autopilot on loopback ----------------------------------------------------

/// The autopilot's side of the protocol: sends servo packets, reads the replies.
class FakeAutopilot {
 public:
  explicit FakeAutopilot(int port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    EXPECT_EQ(::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
  }
  ~FakeAutopilot() { ::close(fd_); }
  void SendRaw(const std::vector<std::byte>& d) { ::send(fd_, d.data(), d.size(), 0); }
  void Send(std::uint32_t frame, const std::array<std::uint16_t, kSitlMaxServos>& pwm, std::uint16_t rate = 1200) {
    ServoPacket p;
    p.num_servos = 16;
    p.frame_rate = rate;
    p.frame_count = frame;
    p.pwm = pwm;
    SendRaw(EncodeServoPacket(p));
  }
  /// The next reply (empty after 2 s without one).
  std::string Receive() {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 2000) <= 0) return {};
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  }
  /// One lockstep frame: send, then the reply.
  std::string Frame(std::uint32_t frame, const std::array<std::uint16_t, kSitlMaxServos>& pwm) {
    Send(frame, pwm);
    return Receive();
  }

 private:
  int fd_ = -1;
};

struct Reading {
  double t;
  Eigen::Vector3d gyro, accel, p, v;
  Eigen::Vector4d q;
  double airspeed;
};
Reading Parse(const std::string& json) {
  const auto v = [&](const char* s, const char* k, int n) {
    const auto r = ArduPilotRead(json, s, k, n);
    EXPECT_TRUE(r) << k << " in " << json;
    return r.value_or(std::vector<double>(static_cast<std::size_t>(n), NAN));
  };
  const auto v3 = [&](const char* s, const char* k) {
    const auto x = v(s, k, 3);
    return Eigen::Vector3d(x[0], x[1], x[2]);
  };
  const auto q = v("", "quaternion", 4);
  return {v("", "timestamp", 1)[0], v3("imu", "gyro"), v3("imu", "accel_body"), v3("", "position"),
          v3("", "velocity"), Eigen::Vector4d(q[0], q[1], q[2], q[3]), v("", "airspeed", 1)[0]};
}

/// A server for tt1-vtol settled on its gear, serving in a thread; the flights it reports are kept.
class SitlServerTest : public ::testing::Test {
 protected:
  void Start(long max_frames = 0, double gyro_noise = 0, double accel_noise = 0) {
    plant_.vehicle = Vtol();
    plant_.options.termination.ground_altitude = 0.0;
    plant_.options.duration = 60;
    plant_.options.integrator.dt = 1.0 / 1200;
    plant_.initial = SettleOnGround(plant_);
    layout_.emplace(plant_.vehicle);
    map_.emplace(LoadServoMap(kMapFile, *layout_));
    SitlServerOptions o;
    o.port = 0;
    o.max_frames = max_frames;
    o.idle_timeout_s = 1.0;
    o.gyro_noise_std = gyro_noise;
    o.accel_noise_std = accel_noise;
    o.warn = [this](const std::string& s) { warnings_.push_back(s); };
    server_ = std::make_unique<SitlServer>(plant_, *map_, o);
    thread_ = std::thread([this] { stats_ = server_->Serve([this](const SitlFlight& f) { flights_.push_back(f); }); });
  }
  void Stop() {
    if (thread_.joinable()) thread_.join();
  }
  void TearDown() override { Stop(); }
  std::array<std::uint16_t, kSitlMaxServos> Idle() const { return map_->Pwm(plant_.initial.actuators.value()); }

  Scenario plant_;
  std::optional<ActuatorLayout> layout_;
  std::optional<ServoMap> map_;
  std::unique_ptr<SitlServer> server_;
  std::thread thread_;
  SitlStats stats_;
  std::vector<SitlFlight> flights_;
  std::vector<std::string> warnings_;
};

TEST_F(SitlServerTest, LockstepTimestampsRepeatsRestartsAndBadDatagrams) {
  Start();
  FakeAutopilot ap(server_->port());
  const auto idle = Idle();
  // Lockstep: the k-th frame's reply is at exactly k / frame_rate, at rest on the gear.
  for (std::uint32_t k = 0; k < 1200; ++k) {
    const Reading r = Parse(ap.Frame(k, idle));
    ASSERT_EQ(r.t, (k + 1) / 1200.0) << "frame " << k;
    if (k % 200 == 0) {
      // Standing on its gear: the accelerometer reads 1 g up (the ground reaction), to 1e-3 m/s².
      EXPECT_NEAR(r.accel.x(), 0, 1e-3);
      EXPECT_NEAR(r.accel.y(), 0, 1e-3);
      EXPECT_NEAR(r.accel.z(), -plant_.environment.gravity, 1e-3);
      EXPECT_LT(r.v.norm(), 1e-4);
      EXPECT_LT(r.gyro.norm(), 1e-4);
      EXPECT_NEAR(r.q[0], 1, 1e-9);
      EXPECT_LT(r.airspeed, 1e-6);
    }
  }
  // A repeated frame count: the same reply again, no physics step.
  const std::string last = ap.Frame(1199, idle);
  EXPECT_EQ(Parse(last).t, 1.0);
  // Garbage in between is dropped, counted, and the next frame still advances by one frame.
  ap.SendRaw({std::byte{1}, std::byte{2}, std::byte{3}});
  ap.SendRaw(std::vector<std::byte>(40, std::byte{0xff}));
  EXPECT_EQ(Parse(ap.Frame(1200, idle)).t, 1201 / 1200.0);
  // A gap in the frame counts (lost packets) advances one frame.
  EXPECT_EQ(Parse(ap.Frame(1205, idle)).t, 1202 / 1200.0);
  // A restart of the autopilot (frame count back to 0): a new flight from the settled state.
  const Reading restarted = Parse(ap.Frame(0, idle));
  EXPECT_EQ(restarted.t, 1 / 1200.0);
  EXPECT_NEAR(restarted.p.z(), plant_.initial.x0[2], 1e-9);
  for (std::uint32_t k = 1; k < 120; ++k) ASSERT_EQ(Parse(ap.Frame(k, idle)).t, (k + 1) / 1200.0);
  Stop();  // the idle timeout ends the run
  EXPECT_EQ(stats_.frames, 1200 + 2 + 120);
  EXPECT_EQ(stats_.repeated, 1);
  EXPECT_EQ(stats_.bad_datagrams, 2);
  EXPECT_EQ(stats_.missed, 4);
  EXPECT_EQ(stats_.restarts, 1);
  EXPECT_EQ(stats_.replies, stats_.frames + stats_.repeated);
  ASSERT_EQ(flights_.size(), 2u);
  EXPECT_NEAR(flights_[0].result.simulation.t_final, 1202 / 1200.0, 1e-12);
  EXPECT_NEAR(flights_[1].result.simulation.t_final, 120 / 1200.0, 1e-12);
  // The warnings: the bad datagrams (once: within a second), the restart, the idle end.
  ASSERT_GE(warnings_.size(), 3u);
  EXPECT_NE(warnings_[0].find("dropped 1 datagram"), std::string::npos) << warnings_[0];
  // The record: the PWM per sample, as columns.
  const TrajectoryTable table = MakeSitlTrajectoryTable(flights_[0]);
  ASSERT_EQ(table.columns.back(), "pwm_16");
  const auto col = std::find(table.columns.begin(), table.columns.end(), "pwm_5") - table.columns.begin();
  for (Eigen::Index r = 0; r < table.data.rows(); ++r) EXPECT_EQ(table.data(r, col), idle[4]);
}

TEST_F(SitlServerTest, SensorNoiseHasTheGivenStandardDeviation) {
  // White Gaussian noise per axis: over 3000 frames at rest the sample standard deviation is the
  // given one to 5 % (the standard error of a standard deviation over n samples is σ/√(2n) = 1.3 %)
  // and the mean stays at the exact reading.
  Start(0, 0.01, 0.2);
  FakeAutopilot ap(server_->port());
  const auto idle = Idle();
  const int n = 3000;
  Eigen::Vector3d sum_g = Eigen::Vector3d::Zero(), sum_g2 = sum_g, sum_a = sum_g, sum_a2 = sum_g;
  for (int k = 0; k < n; ++k) {
    const Reading r = Parse(ap.Frame(static_cast<std::uint32_t>(k), idle));
    sum_g += r.gyro;
    sum_g2 += r.gyro.cwiseAbs2();
    sum_a += r.accel;
    sum_a2 += r.accel.cwiseAbs2();
  }
  const Eigen::Vector3d mean_a = sum_a / n, mean_g = sum_g / n;
  const Eigen::Vector3d sd_g = (sum_g2 / n - mean_g.cwiseAbs2()).cwiseSqrt(), sd_a = (sum_a2 / n - mean_a.cwiseAbs2()).cwiseSqrt();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(sd_g[i], 0.01, 0.0005) << i;
    EXPECT_NEAR(sd_a[i], 0.2, 0.01) << i;
    EXPECT_NEAR(mean_g[i], 0, 4 * 0.01 / std::sqrt(n)) << i;
  }
  EXPECT_NEAR(mean_a.z(), -plant_.environment.gravity, 4 * 0.2 / std::sqrt(n));
  Stop();
}

TEST_F(SitlServerTest, AFakeAutopilotHoldsAHoverThroughThePwmInterface) {
  // The autopilot here is the project's LQR, designed at the hover trim, reading the replies as
  // ArduPilot would (position, velocity NED, quaternion, gyro) and writing PWM through the map's
  // inverse: it takes off from the gear to 2 m and must hold the altitude within 0.2 m for 10 s.
  Start();
  FakeAutopilot ap(server_->port());
  ControllerSetup setup{plant_.vehicle, ControllerEnvironment(plant_.environment), 400};
  const std::unique_ptr<Controller> lqr = MakeController("lqr", setup, ControllerOptions{});
  ReferenceSample ref;
  ref.p_N = {0, 0, -2};
  Reading r = Parse(ap.Frame(0, Idle()));
  const auto state = [](const Reading& m) {
    Vector13<double> s;
    const Eigen::Matrix3d R = RotationFromQuaternion<double>(m.q);
    s << m.p, R.transpose() * m.v, m.q, m.gyro;
    return EulerStateFromQuaternionState(s);
  };
  lqr->Reset(r.t, state(r), ref, r.airspeed);
  std::array<std::uint16_t, kSitlMaxServos> pwm{};
  double worst = 0;
  for (std::uint32_t k = 1; k < 15 * 1200; ++k) {
    if (k % 3 == 1) pwm = map_->Pwm(lqr->Update(r.t, state(r), ref, r.airspeed));  // 400 Hz
    const std::string reply = ap.Frame(k, pwm);
    ASSERT_FALSE(reply.empty()) << "no reply to frame " << k;
    r = Parse(reply);
    if (r.t >= 5) worst = std::max(worst, std::abs(-r.p.z() - 2));
  }
  EXPECT_LE(worst, 0.2) << "altitude error over the last 10 s";
  EXPECT_NEAR(-r.p.z(), 2, 0.05);
  EXPECT_LT(std::hypot(r.p.x(), r.p.y()), 0.5);
  Stop();
  ASSERT_EQ(flights_.size(), 1u);
  EXPECT_EQ(flights_[0].result.simulation.status, SimStatus::kCompleted) << flights_[0].result.simulation.reason;
}

}  // namespace
}  // namespace tiltrotor
