// SPDX-License-Identifier: GPL-3.0-or-later
// Closed-loop tests of the pid, ndi and smc flight controllers (docs/control-nonlinear.md) on the
// default vehicle configs/vehicles/tt1.yaml: full model (body drag, rotor gyroscopics), first-order
// actuator lags, RK4 at 1 kHz, controller at 250 Hz (ZOH). Tolerances are set from the measured values
// (printed by each test, recorded in docs/control-nonlinear.md) with a margin, and say why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../test_support.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/control/pid_tuning.hpp"
#include "tiltrotor/control/references/setpoint.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/wind.hpp"

namespace tiltrotor {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

VehicleParams Tt1() { return LoadVehicle(test::SourcePath("configs/vehicles/tt1.yaml")); }

/// The plant with mass, inertia and every k_T scaled (a ±20 % mismatch against the nominal model).
/// Mass, inertia and every k_T scaled by s (the scenario files' model_mismatch, applied either way).
VehicleParams Scaled(const VehicleParams& v, double s) { return ControllerModel(v, {s, s, s}); }

/// Gerono lemniscate (figure-8) in the horizontal plane at altitude z0, heading held at 0:
/// p = [A sin ωt, (A/2) sin 2ωt, z0]; the speed is largest at the centre crossing, A ω √2.
class Lemniscate final : public Reference {
 public:
  Lemniscate(double peak_speed, double amplitude, double z0)
      : A_(amplitude), w_(peak_speed / (amplitude * std::sqrt(2.0))), z0_(z0) {}
  double period() const { return 2 * kPi / w_; }
  ReferenceSample At(double t) const override {
    ReferenceSample r;
    const double s1 = std::sin(w_ * t), c1 = std::cos(w_ * t), s2 = std::sin(2 * w_ * t), c2 = std::cos(2 * w_ * t);
    const double B = A_ / 2, w = w_;
    r.p_N = {A_ * s1, B * s2, z0_};
    r.v_N = {A_ * w * c1, 2 * B * w * c2, 0};
    r.a_N = {-A_ * w * w * s1, -4 * B * w * w * s2, 0};
    r.j_N = {-A_ * w * w * w * c1, -8 * B * w * w * w * c2, 0};
    return r;
  }

 private:
  double A_, w_, z0_;
};

/// Straight run along north: v = V/2 (1 − cos(π t/T)) up to V in T, cruise for Tc, back to rest in T.
class SpeedRun final : public Reference {
 public:
  SpeedRun(double V, double T, double Tc, double z0) : V_(V), T_(T), Tc_(Tc), z0_(z0) {}
  double end() const { return 2 * T_ + Tc_; }
  ReferenceSample At(double t) const override {
    ReferenceSample r;
    r.p_N.z() = z0_;
    const double x_acc = V_ * T_ / 2;  // distance covered while accelerating
    auto ramp = [&](double tau, double* x, double* v, double* a) {  // accelerating phase, tau ∈ [0, T]
      *x = V_ / 2 * (tau - T_ / kPi * std::sin(kPi * tau / T_));
      *v = V_ / 2 * (1 - std::cos(kPi * tau / T_));
      *a = V_ * kPi / (2 * T_) * std::sin(kPi * tau / T_);
    };
    double x = 0, v = 0, a = 0;
    if (t <= 0) {
    } else if (t < T_) {
      ramp(t, &x, &v, &a);
    } else if (t < T_ + Tc_) {
      x = x_acc + V_ * (t - T_), v = V_;
    } else if (t < end()) {  // mirror of the ramp
      double xr, vr, ar;
      ramp(end() - t, &xr, &vr, &ar);
      x = 2 * x_acc + V_ * Tc_ - xr, v = vr, a = -ar;
    } else {
      x = 2 * x_acc + V_ * Tc_;
    }
    r.p_N.x() = x, r.v_N.x() = v, r.a_N.x() = a;
    return r;
  }

 private:
  double V_, T_, Tc_, z0_;
};

/// Records every command (for the chattering measure).
class Recorder final : public CommandSource {
 public:
  explicit Recorder(CommandSource& inner) : inner_(inner) {}
  InputVector<double> Command(double t, const Vector12<double>& x) override {
    commands.push_back(inner_.Command(t, x));
    return commands.back();
  }
  std::vector<InputVector<double>> commands;

 private:
  CommandSource& inner_;
};

struct Flight {
  SimulationResult sim;
  ControllerStats stats;
  std::vector<InputVector<double>> commands;
  double rms_position = 0, max_position = 0;  ///< tracking error |p − p_ref| over the samples in [t_from, end] [m]
  double final_position = 0;                  ///< at the end [m]
  double final_attitude = 0;                  ///< angle of R_ref ᵀ R (level, ψ_ref) at the end [rad]
  double final_speed = 0;                     ///< |v| at the end [m/s]
  /// Total variation of the rotor-speed commands per second, Σ|Δω| / duration [rad/s²].
  double omega_variation = 0;
};

struct FlightSetup {
  VehicleParams plant = Tt1();
  VehicleParams model = Tt1();
  ControllerOptions options;
  WindField wind;
  double rate = 250;
  double t_from = 0;  ///< start of the error statistics [s]
  SensorParams sensor;
};

Flight Fly(const std::string& type, const Reference& ref, const Vector12<double>& x0, double duration,
           const FlightSetup& s = {}) {
  const Model<double> plant(s.plant, {});
  ControllerSetup cs;
  cs.vehicle = s.model;
  cs.rate = s.rate;
  const std::unique_ptr<Controller> c = MakeController(type, cs, s.options);
  ClosedLoop loop(*c, ref, s.sensor);
  Recorder rec(loop);
  InitialConditions init;
  init.x0 = x0;
  SimulationOptions o;
  o.duration = duration;
  o.input_rate = s.rate;
  o.output_rate = 100;
  o.integrator.type = IntegratorType::kRk4;
  o.integrator.dt = 1e-3;
  Flight f;
  f.sim = Simulate(plant, init, rec, s.wind, o);
  f.stats = c->stats();
  f.commands = rec.commands;
  double sum2 = 0;
  int n = 0;
  for (const Sample& smp : f.sim.samples) {
    if (smp.t < s.t_from - 1e-9) continue;
    const double e = (smp.x.head<3>() - ref.At(smp.t).p_N).norm();
    sum2 += e * e, ++n;
    f.max_position = std::max(f.max_position, e);
  }
  f.rms_position = n ? std::sqrt(sum2 / n) : 0;
  const Vector12<double>& xf = f.sim.final_state;
  const ReferenceSample rf = ref.At(f.sim.t_final);
  f.final_position = (xf.head<3>() - rf.p_N).norm();
  const Eigen::Matrix3d R = RotationFromEuler(xf[6], xf[7], xf[8]), Rr = RotationFromEuler(0.0, 0.0, rf.psi);
  f.final_attitude = Eigen::AngleAxisd(Rr.transpose() * R).angle();
  f.final_speed = xf.segment<3>(3).norm();
  double tv = 0;
  for (std::size_t k = 1; k < f.commands.size(); ++k) tv += (f.commands[k] - f.commands[k - 1]).head<3>().cwiseAbs().sum();
  f.omega_variation = tv / duration;
  std::printf("[%s] status=%s rms=%.4f max=%.4f final_pos=%.2e final_att=%.3f deg speed=%.2e sat=%ld/%ld "
              "maxsat=%.3f TV=%.1f rad/s^2\n",
              type.c_str(), ToString(f.sim.status), f.rms_position, f.max_position, f.final_position,
              f.final_attitude / kDeg, f.final_speed, f.stats.saturated_updates, f.stats.updates,
              f.stats.max_saturation, f.omega_variation);
  return f;
}

/// Largest climb above the target (−z beyond −z_target) [m].
double ClimbOvershoot(const Flight& f, double z_target) {
  double z_min = z_target;
  for (const Sample& smp : f.sim.samples) z_min = std::min(z_min, smp.x[2]);
  return z_target - z_min;
}

const Eigen::Vector3d kHoverPoint(0, 0, -20);

/// 30° roll, 20° pitch, 90° heading error, 3 m/s forward, 1 m/s sideways and 1 m/s down, at the setpoint.
Vector12<double> Upset() {
  Vector12<double> x = Vector12<double>::Zero();
  x.head<3>() = kHoverPoint;
  x[3] = 3, x[4] = 1, x[5] = 1;
  x[6] = 30 * kDeg, x[7] = 20 * kDeg, x[8] = 90 * kDeg;
  return x;
}

Vector12<double> AtRest(const Eigen::Vector3d& p, double psi = 0) {
  Vector12<double> x = Vector12<double>::Zero();
  x.head<3>() = p;
  x[8] = psi;
  return x;
}

class EveryController : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryController, RecoversHoverFromAnUpset) {
  const SetpointReference ref(kHoverPoint, 0.0);
  const Flight f = Fly(GetParam(), ref, Upset(), 10.0);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_EQ(f.stats.updates, 2500);
  // After 10 s all loops (slowest pole ≈ 0.4–0.9 rad/s, integrators included) have settled: the
  // residual is set by the measured values below with ~5× margin.
  EXPECT_LT(f.final_position, 0.05);
  EXPECT_LT(f.final_attitude, 0.5 * kDeg);
  EXPECT_LT(f.final_speed, 0.05);
  // The 3 m/s initial velocity carries the vehicle 1.4–1.6 m away (measured) before it is stopped.
  EXPECT_LT(f.max_position, 2.5);
}

TEST_P(EveryController, WrapsTheYawError) {
  // From ψ = −179° to ψ_ref = +179° is a 2° turn through ±180°, not 358° through 0: the heading
  // must stay within a few degrees of ±180° all the time.
  const SetpointReference ref(kHoverPoint, 179 * kDeg);
  const Flight f = Fly(GetParam(), ref, AtRest(kHoverPoint, -179 * kDeg), 5.0);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  double min_abs_psi = kPi;
  for (const Sample& smp : f.sim.samples) min_abs_psi = std::min(min_abs_psi, std::abs(smp.x[8]));
  EXPECT_GT(min_abs_psi, 175 * kDeg);
  EXPECT_LT(f.final_attitude, 0.2 * kDeg);
}

TEST_P(EveryController, HoversWithNavigationNoise) {
  // White noise of a typical navigation filter output on every state (seeded: deterministic):
  // 2 cm position, 5 cm/s velocity, 0.5° attitude, 1°/s rate. The hover stays within decimetres.
  FlightSetup s;
  s.sensor.noise_std << 0.02, 0.02, 0.02, 0.05, 0.05, 0.05, 0.5 * kDeg, 0.5 * kDeg, 0.5 * kDeg, 1 * kDeg,
      1 * kDeg, 1 * kDeg;
  s.sensor.seed = 11;
  s.t_from = 2;
  const SetpointReference ref(kHoverPoint, 0.0);
  const Flight f = Fly(GetParam(), ref, AtRest(kHoverPoint), 12.0, s);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_LT(f.rms_position, 0.05);  // measured 7–12 mm
}

TEST_P(EveryController, FirstCommandAtHoverIsTheTrim) {
  // The trim feed-forward: at the hover point with zero error every law demands [0, −m g, 0, 0, 0],
  // which the allocation maps to the hover trim u* (incl. the differential tilt against the tail
  // reaction torque, MODEL_SPEC §5). Rounding only: 1e-9 relative.
  const VehicleParams v = Tt1();
  const HoverTrim trim = SolveHoverTrim(Model<double>(v, {}));
  ControllerSetup cs;
  cs.vehicle = v;
  const std::unique_ptr<Controller> c = MakeController(GetParam(), cs, {});
  const SetpointReference ref(Eigen::Vector3d::Zero(), 0.0);
  c->Reset(0, Vector12<double>::Zero(), ref.At(0), 0.0);
  const Vector5d u = c->Update(0, Vector12<double>::Zero(), ref.At(0), 0.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(u[i], trim.u[i], 1e-9 * trim.u[i]);
  for (int i = 3; i < 5; ++i) EXPECT_NEAR(u[i], trim.u[i], 1e-10);
  EXPECT_EQ(c->stats().saturated_updates, 0);
}

TEST_P(EveryController, RejectsBadOptions) {
  ControllerSetup cs;
  cs.vehicle = Tt1();
  ControllerOptions unknown;
  unknown.Set("no_such_gain", 1.0);
  EXPECT_THROW(MakeController(GetParam(), cs, unknown), ParameterError);
  ControllerOptions bad;
  bad.Set("forward_force", std::string("sideways"));
  EXPECT_THROW(MakeController(GetParam(), cs, bad), ParameterError);
  ControllerOptions negative;
  negative.Set("tilt_max_deg", -5.0);
  EXPECT_THROW(MakeController(GetParam(), cs, negative), ParameterError);
}

TEST(ControllerOptions, ResolvedHoldsTheGivenValuesAndTheDefaultsThatWereRead) {
  ControllerOptions o;
  o.Set("gain", 3.0);
  o.Set("unread", 1.0);
  EXPECT_EQ(o.Number("gain", 1.0), 3.0);
  EXPECT_EQ(o.Number("limit", 2.5), 2.5);
  EXPECT_EQ(o.Numbers("weights", 2, {1.0, 4.0}), (std::vector<double>{1.0, 4.0}));
  EXPECT_EQ(o.Choice("mode", {"a", "b"}, "b"), "b");
  const std::map<std::string, ControllerOptions::Value> r = o.Resolved();
  const std::map<std::string, ControllerOptions::Value> expected{
      {"gain", 3.0}, {"limit", 2.5}, {"weights", std::vector<double>{1.0, 4.0}}, {"mode", std::string("b")}};
  EXPECT_EQ(r, expected);  // "unread" was never read: not part of what the controller used
  // What a real design reads: every option of pid with its default, none given.
  ControllerSetup cs;
  cs.vehicle = Tt1();
  const ControllerOptions none;
  (void)MakeController("pid", cs, none);
  EXPECT_GE(none.Resolved().size(), 5u);
}

INSTANTIATE_TEST_SUITE_P(FlightControllers, EveryController, ::testing::Values("pid", "ndi", "smc"));

TEST(PidTuning, GainsFromBandwidthsAreTheHoverClosedForms) {
  const VehicleParams v = Tt1();
  PidBandwidths b;
  b.rate = 20, b.yaw_rate = 6, b.attitude = 7, b.yaw = 2, b.velocity = 2, b.position = 0.8;
  const PidGains g = PidGains::FromBandwidths(v, b);
  // Ω̇ = M/J_ii: a moment gain J_ii ω closes a rate loop of bandwidth ω (exact for the integrator).
  EXPECT_DOUBLE_EQ(g.rate_kp.x(), 0.0165 * 20);
  EXPECT_DOUBLE_EQ(g.rate_kp.y(), 0.025 * 20);
  EXPECT_DOUBLE_EQ(g.rate_kp.z(), 0.0282 * 6);
  EXPECT_DOUBLE_EQ(g.rate_ki.x(), 0.2 * 0.0165 * 20 * 20);
  EXPECT_DOUBLE_EQ(g.attitude_kp.z(), 2.0);
  EXPECT_DOUBLE_EQ(g.velocity_ki.x(), 0.25 * 4.0);
  EXPECT_DOUBLE_EQ(g.position_kp.z(), 0.8);
  b.rate = 0;
  EXPECT_THROW(PidGains::FromBandwidths(v, b), ParameterError);
}

TEST(Ndi, PositionStep) {
  const SetpointReference ref(kHoverPoint + Eigen::Vector3d(10, 0, 0), 0.0);
  const Flight f = Fly("ndi", ref, AtRest(kHoverPoint), 15.0);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_LT(f.final_position, 0.01);  // measured 1.9e-3 m after 15 s
  // No overshoot beyond 0.5 m (the speed-limited approach is well damped).
  double x_max = 0;
  for (const Sample& s : f.sim.samples) x_max = std::max(x_max, s.x[0]);
  EXPECT_LT(x_max, 10.5);
}

TEST(Ndi, YawTurn180) {
  const SetpointReference ref(kHoverPoint, kPi);
  const Flight f = Fly("ndi", ref, AtRest(kHoverPoint), 10.0);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_LT(f.final_attitude, 0.5 * kDeg);  // measured 0.06°
  EXPECT_LT(f.max_position, 0.02);          // measured 3 mm: the turn hardly moves the CoM
}

class NdiMismatch : public ::testing::TestWithParam<double> {};

TEST_P(NdiMismatch, PlantScaledAgainstTheModel) {
  // Plant mass, inertia and k_T scaled by s, controller on the nominal model (s = 1.2: heavier and
  // stronger; s = 0.8 the other way). The integral action removes the steady force error.
  FlightSetup s;
  s.plant = Scaled(Tt1(), GetParam());
  const SetpointReference ref(kHoverPoint, 0.0);
  const Flight up = Fly("ndi", ref, Upset(), 12.0, s);
  ASSERT_EQ(up.sim.status, SimStatus::kCompleted) << up.sim.reason;
  EXPECT_LT(up.final_position, 0.05);
  EXPECT_LT(up.final_attitude, 0.5 * kDeg);
  const SetpointReference step(kHoverPoint + Eigen::Vector3d(10, 0, 0), 0.0);
  const Flight st = Fly("ndi", step, AtRest(kHoverPoint), 15.0, s);
  ASSERT_EQ(st.sim.status, SimStatus::kCompleted) << st.sim.reason;
  EXPECT_LT(st.final_position, 0.01);  // measured 1.9e-3 m
}

TEST_P(NdiMismatch, ModelScaledAgainstThePlant) {
  FlightSetup s;
  s.model = Scaled(Tt1(), GetParam());
  const SetpointReference ref(kHoverPoint, 0.0);
  const Flight up = Fly("ndi", ref, Upset(), 12.0, s);
  ASSERT_EQ(up.sim.status, SimStatus::kCompleted) << up.sim.reason;
  EXPECT_LT(up.final_position, 0.05);
  EXPECT_LT(up.final_attitude, 0.5 * kDeg);
}

INSTANTIATE_TEST_SUITE_P(PlusMinus20Percent, NdiMismatch, ::testing::Values(0.8, 1.2));

Vector12<double> OnLemniscate(const Lemniscate& ref) {
  const ReferenceSample r0 = ref.At(0);
  Vector12<double> x = AtRest(r0.p_N);
  x.segment<3>(3) = r0.v_N;  // ψ = 0, level: body = NED
  return x;
}

TEST(Ndi, TracksAFigure8At3MetresPerSecond) {
  const Lemniscate ref(3.0, 6.0, kHoverPoint.z());
  FlightSetup s;
  const Flight f = Fly("ndi", ref, OnLemniscate(ref), 2 * ref.period(), s);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  // Target of the brief: RMS ≤ 0.15 m at 3 m/s; measured 0.9 mm (max 1.9 mm): assert 1 cm.
  EXPECT_LT(f.rms_position, 0.01);
  EXPECT_LT(f.max_position, 0.02);
}

TEST(Ndi, RunsAt500Hz) {
  const Lemniscate ref(3.0, 6.0, kHoverPoint.z());
  FlightSetup s;
  s.rate = 500;
  const Flight f = Fly("ndi", ref, OnLemniscate(ref), ref.period(), s);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_EQ(f.stats.updates, static_cast<long>(std::ceil(ref.period() * 500)));  // one update per 2 ms
  EXPECT_LT(f.rms_position, 0.01);  // as at 250 Hz (the gains do not depend on the rate)
}

TEST(FlightControllers, Figure8AllControllers) {
  const Lemniscate ref(3.0, 6.0, kHoverPoint.z());
  for (const char* type : {"pid", "smc"}) {
    const Flight f = Fly(type, ref, OnLemniscate(ref), 2 * ref.period());
    ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
    EXPECT_LT(f.rms_position, 0.05) << type;  // measured 0.018 (pid), 0.020 (smc)
  }
}

TEST(Ndi, AcceleratesTo8MetresPerSecondAndBack) {
  const SpeedRun ref(8.0, 5.0, 3.0, kHoverPoint.z());
  const Flight f = Fly("ndi", ref, AtRest(kHoverPoint), ref.end() + 5.0);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_LT(f.max_position, 0.03);  // measured 9 mm at ±2.5 m/s², with the drag feed-forward
  EXPECT_LT(f.final_position, 0.01);
}

TEST(Ndi, HoldsPositionIn5MetresPerSecondWindWithModerateTurbulence) {
  WindParams w;
  w.constant_N = {5, 0, 0};
  w.turbulence = LowAltitudeTurbulence(15.4, 20.0);  // moderate: W20 = 15.4 m/s, 20 m above ground
  w.turbulence->seed = 3;
  FlightSetup s;
  s.wind = WindField(w, 30.0);
  s.t_from = 10;  // after the mean wind has been integrated out
  const SetpointReference ref(kHoverPoint, 0.0);
  const Flight f = Fly("ndi", ref, AtRest(kHoverPoint), 30.0, s);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_LT(f.rms_position, 0.1);  // measured 0.024 m RMS, 0.067 m max
  // TT-1 has only C_D A = 0.02 m² of body drag: with the rotor H-force on (plant and model), the
  // wind acts on the rotors too (F_H = −k_d ω v_⊥, ≈ 0.3 N per rotor at 5 m/s).
  s.plant.components.Set("rotor_h_force", true);
  s.model.components.Set("rotor_h_force", true);
  const Flight h = Fly("ndi", ref, AtRest(kHoverPoint), 30.0, s);
  ASSERT_EQ(h.sim.status, SimStatus::kCompleted) << h.sim.reason;
  EXPECT_LT(h.rms_position, 0.2);  // measured 0.083 m
}

TEST(Ndi, SaturatingClimbStep) {
  // 15 m climb with a 3 rad/s position loop and a 10 m/s climb limit: the demand exceeds the
  // rotors' thrust (T_max = 3 × 5.14 N ≈ 1.57 m g), the allocation saturates, the integrators stop.
  FlightSetup s;
  s.options.Set("position_bandwidth_rad_s", std::vector<double>{3, 3, 3});
  s.options.Set("speed_max_z_m_s", 10.0);
  const SetpointReference ref(kHoverPoint + Eigen::Vector3d(0, 0, -15), 0.0);
  const Flight f = Fly("ndi", ref, AtRest(kHoverPoint), 15.0, s);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_GT(f.stats.saturated_updates, 10);
  EXPECT_LT(f.final_position, 0.05);
  EXPECT_LT(ClimbOvershoot(f, -35.0), 1.5);
}

TEST(Pid, AntiWindupOnASaturatingClimb) {
  // Same saturating 15 m climb as for ndi; the pid's velocity integrator sees the whole climb-rate
  // deficit while the rotors are at their limit. Conditional integration and back-calculation must
  // both give less overshoot than no anti-windup.
  const SetpointReference ref(kHoverPoint + Eigen::Vector3d(0, 0, -15), 0.0);
  double overshoot[3];
  const char* modes[3] = {"none", "conditional", "back_calculation"};
  for (int k = 0; k < 3; ++k) {
    FlightSetup s;
    s.options.Set("position_bandwidth_rad_s", 2.0);
    s.options.Set("velocity_bandwidth_rad_s", 4.0);
    s.options.Set("speed_max_z_m_s", 10.0);
    s.options.Set("anti_windup", std::string(modes[k]));
    const Flight f = Fly("pid", ref, AtRest(kHoverPoint), 15.0, s);
    ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
    EXPECT_GT(f.stats.saturated_updates, 10);
    overshoot[k] = ClimbOvershoot(f, -35.0);
    std::printf("  anti_windup=%s overshoot=%.3f m final=%.2e m\n", modes[k], overshoot[k], f.final_position);
    EXPECT_LT(f.final_position, 0.1) << modes[k];
  }
  EXPECT_LT(overshoot[1], overshoot[0]);
  EXPECT_LT(overshoot[2], overshoot[0]);
}

TEST(FlightControllers, ForwardForceSplitOnTheSpeedRun) {
  // The 0 → 8 m/s → 0 run (peak ±2.5 m/s²) with each forward-force mode and controller.
  const SpeedRun ref(8.0, 5.0, 3.0, kHoverPoint.z());
  for (const char* mode : {"tilt", "pitch", "blend"}) {
    for (const char* type : {"ndi", "pid", "smc"}) {
      FlightSetup s;
      s.options.Set("forward_force", std::string(mode));
      const Flight f = Fly(type, ref, AtRest(kHoverPoint), ref.end() + 5.0, s);
      ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
      double theta_max = 0;
      for (const Sample& smp : f.sim.samples) theta_max = std::max(theta_max, std::abs(smp.x[7]));
      std::printf("  forward_force=%s %s: max error %.3f m, rms %.3f m, max |theta| %.1f deg\n", mode, type,
                  f.max_position, f.rms_position, theta_max / kDeg);
      if (std::string(mode) == "tilt") {
        // Collective tilt alone cannot brake at 2.5 m/s²: δ ≥ −10° gives at most ≈ T sin 10° ≈
        // 0.17 g ≈ 1.7 m/s², and Fx is the first demand the allocator drops; the vehicle overshoots
        // by metres (measured ≈ 9 m) and is still moving 5 s later. This is why pitch is the default.
        EXPECT_GT(f.max_position, 3.0) << type;
        EXPECT_GT(f.stats.saturated_updates, 1000) << type;
        EXPECT_LT(theta_max, 1 * kDeg) << type;  // the fuselage does stay level
      } else {
        // Measured: pitch 0.009 (ndi) – 0.11 m (pid), blend 0.15–0.39 m; 2× margin on the worst.
        EXPECT_LT(f.max_position, std::string(mode) == "pitch" ? 0.25 : 0.8) << mode << " " << type;
        EXPECT_LT(f.final_position, 0.05) << mode << " " << type;
      }
    }
  }
}

class SmcMismatch : public ::testing::TestWithParam<double> {};

TEST_P(SmcMismatch, PlantScaledAgainstTheModel) {
  FlightSetup s;
  s.plant = Scaled(Tt1(), GetParam());
  const SetpointReference ref(kHoverPoint, 0.0);
  const Flight f = Fly("smc", ref, Upset(), 12.0, s);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_LT(f.final_position, 0.02);  // measured 5 mm after 12 s
  EXPECT_LT(f.final_attitude, 0.5 * kDeg);
}

TEST_P(SmcMismatch, ModelScaledAgainstThePlant) {
  FlightSetup s;
  s.model = Scaled(Tt1(), GetParam());
  const SetpointReference ref(kHoverPoint, 0.0);
  const Flight f = Fly("smc", ref, Upset(), 12.0, s);
  ASSERT_EQ(f.sim.status, SimStatus::kCompleted) << f.sim.reason;
  EXPECT_LT(f.final_position, 0.02);
  EXPECT_LT(f.final_attitude, 0.5 * kDeg);
}

INSTANTIATE_TEST_SUITE_P(PlusMinus20Percent, SmcMismatch, ::testing::Values(0.8, 1.2));

TEST(Smc, BoundaryLayerKeepsChatteringLow) {
  // With Φ → 0 the law approaches sign(s): in sampled time it switches every period around s = 0.
  const SetpointReference ref(kHoverPoint, 0.0);
  const Flight layer = Fly("smc", ref, Upset(), 8.0);
  FlightSetup thin;
  thin.options.Set("rate_boundary_rad_s", std::vector<double>{1e-4, 1e-4, 1e-4});
  thin.options.Set("velocity_boundary_m_s", std::vector<double>{1e-4, 1e-4, 1e-4});
  const Flight sign = Fly("smc", ref, Upset(), 8.0, thin);
  ASSERT_EQ(layer.sim.status, SimStatus::kCompleted) << layer.sim.reason;
  // Measured: 258 vs 59 000 rad/s² (the thin layer also fails to settle: 7° attitude error left).
  EXPECT_LT(layer.omega_variation, 0.02 * sign.omega_variation);
}

}  // namespace
}  // namespace tiltrotor
