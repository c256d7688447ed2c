// SPDX-License-Identifier: GPL-3.0-or-later
// Google Benchmarks of the TT-1 model at its hover trim (SolveHoverTrim) with a small perturbation:
// one right-hand-side evaluation, one RK4 step of the simulator's 18-state integrator state, a
// hand-written 12-state tricopter RK4 baseline, a 10-s open-loop flight through Simulate(), the
// exact 12x17 Jacobian and the hover trim. Run and results: docs/PERFORMANCE.md. Shared CPUs: run
// with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true and compare medians.
#include <benchmark/benchmark.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/actuators.hpp"
#include "tiltrotor/model/model.hpp"
#include "tiltrotor/model/wind.hpp"
#include "tiltrotor/sim/input_schedule.hpp"
#include "tiltrotor/sim/steppers.hpp"
#include "tiltrotor/sim/integrator_rhs.hpp"
#include "tiltrotor/sim/simulator.hpp"

#ifndef TILTROTOR_SOURCE_DIR
#error "TILTROTOR_SOURCE_DIR must be defined (bench/CMakeLists.txt)"
#endif

namespace {

using namespace tiltrotor;  // NOLINT(google-build-using-namespace): benchmark file
namespace odeint = boost::numeric::odeint;
using Vector5d = Eigen::Matrix<double, 5, 1>;  // the hand-written baseline's fixed five inputs

// ---------------------------------------------------------------------------------------------
// Fixture: TT-1 from configs/vehicles/tt1.yaml, full and minimal component sets, hover trims and
// the perturbed operating points. Built once, on first use.
// ---------------------------------------------------------------------------------------------

/// One perturbed operating point near a hover trim.
struct Point {
  Vector12<double> x;      ///< 12-state Euler interface
  Vector13<double> s;      ///< the same state in the integrator's quaternion form
  InputVector<double> u;      ///< actual actuator positions
  InputVector<double> cmd;    ///< held command (the trim input)
  InputVector<double> u_dot;  ///< actuator rates from the actuator dynamics (nonzero)
  Eigen::Vector3d wind_N;  ///< constant wind [m/s], NED
};

enum class Variant { kFull, kMinimal, kFullConstAtmosphere };

struct Fixture {
  EnvironmentParams env;
  EnvironmentParams env_const;  ///< constant_atmosphere = true (diagnostic: the cost of the ISA per RHS)
  VehicleParams full_vehicle, minimal_vehicle;
  std::unique_ptr<Model<double>> full, minimal, full_const;
  std::unique_ptr<Model<AutoDiff16>> full_ad, minimal_ad;
  HoverTrim full_trim, minimal_trim;
  Point full_point, minimal_point;

  const Model<double>& model(Variant v) const {
    return v == Variant::kFull ? *full : v == Variant::kMinimal ? *minimal : *full_const;
  }
  const Point& point(Variant v) const { return v == Variant::kMinimal ? minimal_point : full_point; }
  const HoverTrim& trim(Variant v) const { return v == Variant::kMinimal ? minimal_trim : full_trim; }
};

Point Perturb(const VehicleParams& veh, const HoverTrim& trim) {
  Point p;
  Vector12<double> dx;
  dx << 0.10, -0.05, 0.02,   // position [m]
      0.40, -0.20, 0.10,     // body velocity [m/s]
      0.02, -0.015, 0.03,    // roll, pitch, yaw [rad]
      0.05, -0.04, 0.03;     // body rates [rad/s]
  p.x = trim.x + dx;
  p.s = QuaternionStateFromEulerState(p.x);
  const ActuatorLayout layout(veh);
  p.cmd = layout.Saturate(trim.u);
  p.u = trim.u;
  p.u[0] *= 1.010;
  p.u[1] *= 0.992;
  p.u[2] *= 1.005;
  p.u[3] += 0.010;
  p.u[4] -= 0.012;
  p.u_dot = ActuatorDynamics(layout).Rates<double>(p.u, p.cmd);
  p.wind_N << 1.5, -0.8, 0.2;
  return p;
}

Fixture MakeFixture() {
  Fixture f;
  const VehicleParams tt1 = LoadVehicle(std::string(TILTROTOR_SOURCE_DIR) + "/configs/vehicles/tt1.yaml");
  f.full_vehicle = tt1;
  for (std::string_view name : {"aero_drag", "rotor_h_force"}) f.full_vehicle.components.Set(name, true);  // all six, k_drag from the file
  f.minimal_vehicle = tt1;
  for (std::string_view name : {"rotor_reaction", "rotor_gyroscopic", "aero_drag", "rotor_h_force"})
    f.minimal_vehicle.components.Set(name, false);
  f.env_const.constant_atmosphere = true;
  f.full = std::make_unique<Model<double>>(f.full_vehicle, f.env);
  f.minimal = std::make_unique<Model<double>>(f.minimal_vehicle, f.env);
  f.full_const = std::make_unique<Model<double>>(f.full_vehicle, f.env_const);
  f.full_ad = std::make_unique<Model<AutoDiff16>>(f.full_vehicle, f.env);
  f.minimal_ad = std::make_unique<Model<AutoDiff16>>(f.minimal_vehicle, f.env);
  f.full_trim = SolveHoverTrim(*f.full);
  f.minimal_trim = SolveHoverTrim(*f.minimal);
  f.full_point = Perturb(f.full_vehicle, f.full_trim);
  f.minimal_point = Perturb(f.minimal_vehicle, f.minimal_trim);
  if (f.full->components().size() != 6 || f.minimal->components().size() != 2)
    throw std::runtime_error("unexpected component count");
  return f;
}

/// The fixture, or nullptr after SkipWithError (e.g. the vehicle file failed to load).
const Fixture* Get(benchmark::State& state) {
  static const std::unique_ptr<Fixture> fixture = []() -> std::unique_ptr<Fixture> {
    try {
      return std::make_unique<Fixture>(MakeFixture());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench fixture: %s\n", e.what());
      return nullptr;
    }
  }();
  if (!fixture) state.SkipWithError("fixture setup failed (see stderr)");
  return fixture.get();
}

// ---------------------------------------------------------------------------------------------
// The simulator's integrator right-hand side (include/tiltrotor/sim/integrator_rhs.hpp):
// 13 rigid-body states + 5 actual actuator positions.
// ---------------------------------------------------------------------------------------------

using SimState = IntegratorState;
using Rk4 = Rk4Stepper;

WindField ConstantWind(const Eigen::Vector3d& w_N, double duration) {
  WindParams wp;
  wp.constant_N = w_N;
  return WindField(wp, duration);
}

// ---------------------------------------------------------------------------------------------
// Baseline: a plain tricopter written directly with fixed-size Eigen (no components, no virtual
// calls, no actuator states): thrust k_T ω² along the tilt axes of the held inputs, gravity and the
// rigid body, with TT-1's parameters. Physically identical to the minimal model with ideal
// actuators (checked against it at start-up).
// ---------------------------------------------------------------------------------------------

struct Tricopter {
  double inv_mass = 1, mg = 0;
  Eigen::Matrix3d J, J_inv;
  std::array<Eigen::Vector3d, 3> r;
  std::array<double, 3> k_T{}, inv_tau_up{}, inv_tau_down{};
  double inv_tau_tilt = 0, tilt_rate_max = 0;

  explicit Tricopter(const VehicleParams& v, const EnvironmentParams& env)
      : inv_mass(1 / v.mass), mg(v.mass * env.gravity), J(v.inertia), J_inv(v.inertia.inverse()),
        inv_tau_tilt(1 / v.tilt.tau), tilt_rate_max(v.tilt.rate_max) {
    for (int i = 0; i < 3; ++i) {
      r[i] = v.rotors[i].position_B;
      k_T[i] = v.rotors[i].k_T;
      inv_tau_up[i] = 1 / v.rotors[i].tau_up;
      inv_tau_down[i] = 1 / v.rotors[i].tau_down;
    }
  }
  /// The actuator laws of ActuatorDynamics, fixed size: motor lags and rate-limited tilt servos.
  Vector5d ActuatorRates(const Vector5d& u, const Vector5d& cmd) const {
    Vector5d ud;
    for (int i = 0; i < 3; ++i) {
      const double e = cmd[i] - u[i];
      ud[i] = e * (e > 0 ? inv_tau_up[i] : inv_tau_down[i]);
    }
    for (int j = 3; j < 5; ++j) ud[j] = std::clamp((cmd[j] - u[j]) * inv_tau_tilt, -tilt_rate_max, tilt_rate_max);
    return ud;
  }
};

/// Held inputs of one step: rotor speeds and the thrust axes of the held tilts (sincos once a step).
struct TricopterInput {
  Eigen::Vector3d omega;
  std::array<Eigen::Vector3d, 3> n;
};

inline TricopterInput MakeTricopterInput(const Vector5d& u) {
  TricopterInput in;
  in.omega = u.head<3>();
  for (int j = 0; j < 2; ++j) in.n[j] << std::sin(u[3 + j]), 0.0, -std::cos(u[3 + j]);
  in.n[2] << 0.0, 0.0, -1.0;
  return in;
}

/// Thrust force and moment about the CoM, body axes.
inline void TricopterThrust(const Tricopter& p, const TricopterInput& in, Eigen::Vector3d& F, Eigen::Vector3d& M) {
  F.setZero();
  M.setZero();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d Fi = (p.k_T[i] * in.omega[i] * in.omega[i]) * in.n[i];
    F += Fi;
    M += p.r[i].cross(Fi);
  }
}

using State12 = Eigen::Matrix<double, 12, 1>;
using State13 = Eigen::Matrix<double, 13, 1>;

/// 12-state Euler-angle RHS: x = [p_N, v_B, φθψ, Ω].
inline State12 TricopterEulerRhs(const Tricopter& p, const State12& x, const TricopterInput& in) {
  const double sf = std::sin(x[6]), cf = std::cos(x[6]);
  const double st = std::sin(x[7]), ct = std::cos(x[7]);
  const double sp = std::sin(x[8]), cp = std::cos(x[8]);
  Eigen::Matrix3d R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
      sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
      -st, ct * sf, ct * cf;
  const Eigen::Vector3d v = x.segment<3>(3), w = x.segment<3>(9);
  Eigen::Vector3d F, M;
  TricopterThrust(p, in, F, M);
  F += p.mg * R.row(2).transpose();
  State12 xd;
  xd.segment<3>(0) = R * v;
  xd.segment<3>(3) = p.inv_mass * F - w.cross(v);
  const double ict = 1 / ct, a = w[1] * sf + w[2] * cf;
  xd[6] = w[0] + a * st * ict;
  xd[7] = w[1] * cf - w[2] * sf;
  xd[8] = a * ict;
  xd.segment<3>(9) = p.J_inv * (M - w.cross(p.J * w));
  return xd;
}

/// 13-state quaternion RHS (q̇ with the same normalisation term as the library).
inline State13 TricopterQuaternionRhs(const Tricopter& p, const State13& x, const TricopterInput& in) {
  const Eigen::Vector4d q = x.segment<4>(6);
  const Eigen::Matrix3d R = RotationFromQuaternion<double>(q);
  const Eigen::Vector3d v = x.segment<3>(3), w = x.segment<3>(10);
  Eigen::Vector3d F, M;
  TricopterThrust(p, in, F, M);
  F += p.mg * R.row(2).transpose();
  State13 xd;
  xd.segment<3>(0) = R * v;
  xd.segment<3>(3) = p.inv_mass * F - w.cross(v);
  xd.segment<4>(6) = QuaternionDerivative<double>(q, w);
  xd.segment<3>(10) = p.J_inv * (M - w.cross(p.J * w));
  return xd;
}

using State18 = Eigen::Matrix<double, 18, 1>;

/// 18-state: the quaternion tricopter plus the 5 actuator states with first-order dynamics (the
/// minimal model's physics as the simulator integrates it): the tilt sincos is in every stage.
inline State18 TricopterActuatorRhs(const Tricopter& p, const State18& x, const Vector5d& cmd) {
  const Vector5d u = x.tail<5>();
  State18 xd;
  xd.head<13>() = TricopterQuaternionRhs(p, x.head<13>(), MakeTricopterInput(u));
  xd.tail<5>() = p.ActuatorRates(u, cmd);
  return xd;
}

/// Classical RK4, fixed-size Eigen, inputs held over the step.
template <typename X, typename Rhs> inline void Rk4Step(X& x, double h, const Rhs& f) {
  const X k1 = f(x);
  const X k2 = f(X(x + (0.5 * h) * k1));
  const X k3 = f(X(x + (0.5 * h) * k2));
  const X k4 = f(X(x + h * k3));
  x += (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
}

/// The baseline must reproduce the library's minimal model (same physics), or it is no baseline.
bool BaselineAgrees(const Fixture& f, std::string* why) {
  const Point& pt = f.minimal_point;
  const Tricopter tri(f.minimal_vehicle, f.env);
  const TricopterInput in = MakeTricopterInput(pt.u);
  const State12 e_ref = f.minimal->EulerDerivative(pt.x, pt.u, pt.u_dot, pt.wind_N);
  const State13 q_ref = f.minimal->QuaternionDerivative(pt.s, pt.u, pt.u_dot, pt.wind_N);
  const double e_err = (TricopterEulerRhs(tri, pt.x, in) - e_ref).lpNorm<Eigen::Infinity>();
  const double q_err = (TricopterQuaternionRhs(tri, pt.s, in) - q_ref).lpNorm<Eigen::Infinity>();
  State18 s;
  s.head<13>() = pt.s;
  s.tail<5>() = pt.u;
  State18 a_ref;
  a_ref.head<13>() = q_ref;
  a_ref.tail<5>() = pt.u_dot;
  const double a_err = (TricopterActuatorRhs(tri, s, pt.cmd) - a_ref).lpNorm<Eigen::Infinity>();
  if (e_err < 1e-10 && q_err < 1e-10 && a_err < 1e-10) return true;
  *why = "baseline disagrees with the minimal model: Euler " + std::to_string(e_err) + ", quaternion " +
         std::to_string(q_err) + ", with actuators " + std::to_string(a_err);
  return false;
}

const Tricopter* GetTricopter(benchmark::State& state, const Fixture& f) {
  static const bool ok = [&f] {
    std::string why;
    if (BaselineAgrees(f, &why)) return true;
    std::fprintf(stderr, "%s\n", why.c_str());
    return false;
  }();
  static const Tricopter tri(f.minimal_vehicle, f.env);
  if (!ok) {
    state.SkipWithError("baseline check failed (see stderr)");
    return nullptr;
  }
  return &tri;
}

// ---------------------------------------------------------------------------------------------
// 1. One RHS evaluation.
// ---------------------------------------------------------------------------------------------

void BM_QuaternionDerivative(benchmark::State& state, Variant variant) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Model<double>& m = f->model(variant);
  Point p = f->point(variant);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);  // the inputs may change: nothing is hoisted out of the loop
    Vector13<double> xd = m.QuaternionDerivative(p.s, p.u, p.u_dot, p.wind_N);
    benchmark::DoNotOptimize(xd);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_EulerDerivative(benchmark::State& state, Variant variant) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Model<double>& m = f->model(variant);
  Point p = f->point(variant);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    Vector12<double> xd = m.EulerDerivative(p.x, p.u, p.u_dot, p.wind_N);
    benchmark::DoNotOptimize(xd);
  }
  state.SetItemsProcessed(state.iterations());
}

// ---------------------------------------------------------------------------------------------
// 2. One RK4 step of the simulator's 18-state integrator state (actuator dynamics on).
// ---------------------------------------------------------------------------------------------

void BM_Rk4Step(benchmark::State& state, Variant variant) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Point& p = f->point(variant);
  const WindField wind = ConstantWind(p.wind_N, 10);
  const IntegratorRhs rhs{f->model(variant), wind, false, p.cmd};
  Rk4 rk4;
  SimState s0 = SimState::Zero();
  s0.head<13>() = p.s;
  s0.segment(13, p.u.size()) = p.u;
  double t = 0.5;
  const double dt = 1e-3;
  for (auto _ : state) {
    SimState s = s0;  // every step starts from the same point: the timing does not drift with the state
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(t);
    rk4.do_step(std::ref(rhs), s, t, dt);  // by reference, as the simulator (odeint copies a system passed by value)
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}

// ---------------------------------------------------------------------------------------------
// 3. Baseline: hand-written 12-state (Euler) and 13-state (quaternion) tricopter RK4 step, and
// their RHS.
// ---------------------------------------------------------------------------------------------

void BM_BaselineEulerRhs(benchmark::State& state) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Tricopter* tri = GetTricopter(state, *f);
  if (!tri) return;
  State12 x = f->minimal_point.x;
  TricopterInput in = MakeTricopterInput(f->minimal_point.u);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(in);
    State12 xd = TricopterEulerRhs(*tri, x, in);
    benchmark::DoNotOptimize(xd);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_BaselineQuaternionRhs(benchmark::State& state) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Tricopter* tri = GetTricopter(state, *f);
  if (!tri) return;
  State13 x = f->minimal_point.s;
  TricopterInput in = MakeTricopterInput(f->minimal_point.u);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(in);
    State13 xd = TricopterQuaternionRhs(*tri, x, in);
    benchmark::DoNotOptimize(xd);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_BaselineEulerRk4Step(benchmark::State& state) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Tricopter* tri = GetTricopter(state, *f);
  if (!tri) return;
  const State12 x0 = f->minimal_point.x;
  Vector5d u = f->minimal_point.u;
  const double dt = 1e-3;
  for (auto _ : state) {
    State12 x = x0;
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(u);
    const TricopterInput in = MakeTricopterInput(u);  // the held inputs' thrust axes: once per step
    Rk4Step(x, dt, [&](const State12& xs) { return TricopterEulerRhs(*tri, xs, in); });
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_BaselineQuaternionRk4Step(benchmark::State& state) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Tricopter* tri = GetTricopter(state, *f);
  if (!tri) return;
  const State13 x0 = f->minimal_point.s;
  Vector5d u = f->minimal_point.u;
  const double dt = 1e-3;
  for (auto _ : state) {
    State13 x = x0;
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(u);
    const TricopterInput in = MakeTricopterInput(u);
    Rk4Step(x, dt, [&](const State13& xs) { return TricopterQuaternionRhs(*tri, xs, in); });
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}

/// The quaternion baseline with the actuator states: the direct equivalent of BM_Rk4Step/minimal.
void BM_BaselineActuatorRk4Step(benchmark::State& state) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Tricopter* tri = GetTricopter(state, *f);
  if (!tri) return;
  const Point& p = f->minimal_point;
  State18 x0;
  x0.head<13>() = p.s;
  x0.tail<5>() = p.u;
  Vector5d cmd = p.cmd;
  const double dt = 1e-3;
  for (auto _ : state) {
    State18 x = x0;
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(cmd);
    Rk4Step(x, dt, [&](const State18& xs) { return TricopterActuatorRhs(*tri, xs, cmd); });
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}

// ---------------------------------------------------------------------------------------------
// 4. A 10-s open-loop flight through Simulate(): RK4, dt = 1 ms, input 1 kHz, output 10 Hz.
// ---------------------------------------------------------------------------------------------

void BM_Simulate10s(benchmark::State& state, Variant variant) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Model<double>& m = f->model(variant);
  const Point& p = f->point(variant);
  const double duration = 10;
  SimulationOptions opt;
  opt.duration = duration;
  opt.input_rate = 1000;
  opt.output_rate = 10;
  opt.ideal_actuators = false;  // actuator dynamics on
  opt.integrator.type = IntegratorType::kRk4;
  opt.integrator.dt = 1e-3;
  InitialConditions init;
  init.x0 = p.x;
  init.actuators = p.u;
  InputSchedule schedule = InputSchedule::Constant(f->trim(variant).u);  // open loop: the trim command
  const WindField wind = ConstantWind(p.wind_N, duration);
  long steps = 0;
  for (auto _ : state) {
    SimulationResult r = Simulate(m, init, schedule, wind, opt);
    benchmark::DoNotOptimize(r);
    if (r.status != SimStatus::kCompleted || r.steps != 10000) {
      state.SkipWithError(("the flight did not complete 10000 steps: " + r.reason).c_str());
      break;
    }
    steps += r.steps;
  }
  state.SetItemsProcessed(steps);  // items = RK4 steps
  state.counters["s_per_step"] =  // wall time per RK4 step, everything included (printed e.g. 1.2u = 1.2 µs)
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["realtime_x"] =
      benchmark::Counter(duration, benchmark::Counter::kIsIterationInvariantRate);  // simulated s per wall s
}

// ---------------------------------------------------------------------------------------------
// 5. Analysis: the exact 12x17 Jacobian (forward-mode AD) and the hover trim.
// ---------------------------------------------------------------------------------------------

void BM_Linearize(benchmark::State& state, Variant variant) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Model<AutoDiff16>& m = variant == Variant::kMinimal ? *f->minimal_ad : *f->full_ad;
  Point p = f->point(variant);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    Linearization lin = Linearize(m, p.x, p.u, p.wind_N);
    benchmark::DoNotOptimize(lin);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SolveHoverTrim(benchmark::State& state, Variant variant) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Model<double>& m = f->model(variant);
  double psi = 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(psi);
    HoverTrim trim = SolveHoverTrim(m, psi);
    benchmark::DoNotOptimize(trim);
  }
  state.SetItemsProcessed(state.iterations());
}

/// One successive-linearization ("exponential Euler") step of the 12-state model at 1 kHz:
/// exact Jacobian + one 13×13 exponential (issue target ≤ 8 µs).
void BM_ExponentialEulerStep(benchmark::State& state, Variant variant) {
  const Fixture* f = Get(state);
  if (!f) return;
  const Model<AutoDiff16>& m = variant == Variant::kMinimal ? *f->minimal_ad : *f->full_ad;
  Point p = f->point(variant);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    Vector12<double> x = ExponentialEulerStep(m, p.x, p.u, 1e-3, p.wind_N);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}

/// The general trim solver (Levenberg–Marquardt with the exact Jacobian): hover, and 5 m/s forward.
void BM_SolveTrim(benchmark::State& state, double speed) {
  const Fixture* f = Get(state);
  if (!f) return;
  TrimSpec spec;
  spec.speed = speed;
  spec.psi = 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(spec);
    TrimResult trim = SolveTrim(*f->full, spec);
    benchmark::DoNotOptimize(trim);
  }
  state.SetItemsProcessed(state.iterations());
}

// ---------------------------------------------------------------------------------------------
// Diagnostics for the profile: the pieces of one full-model RHS, measured in isolation.
// ---------------------------------------------------------------------------------------------

/// One component's CalcAndAdd on a ComponentInput built as Model::MakeInput builds it.
void BM_Component(benchmark::State& state) {
  const Fixture* f = Get(state);
  if (!f) return;
  const auto idx = static_cast<std::size_t>(state.range(0));
  const auto& c = *f->full->components().at(idx);
  state.SetLabel(c.name());
  const Point& p = f->full_point;
  ComponentInput<double> in;
  in.R_NB = RotationFromQuaternion<double>(p.s.segment<4>(6));
  in.v_NB_B = p.s.segment<3>(3);
  in.w_NB_B = p.s.segment<3>(10);
  in.v_WB_B = in.v_NB_B - in.R_NB.transpose() * p.wind_N;
  in.air = IsaAtmosphere<double>(-p.s[2]);
  for (int j = 0; j < 2; ++j) {
    const double s = std::sin(p.u[3 + j]), co = std::cos(p.u[3 + j]);
    in.rotors[j].n_B << s, 0, -co;
    in.rotors[j].n_dot_B << p.u_dot[3 + j] * co, 0, p.u_dot[3 + j] * s;
  }
  in.rotors[2].n_B << 0, 0, -1;
  in.rotors[2].n_dot_B.setZero();
  for (int i = 0; i < 3; ++i) {
    in.rotors[i].omega = p.u[i];
    in.rotors[i].omega_dot = p.u_dot[i];
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    Wrench<double> w;
    c.CalcAndAdd(in, &w);
    benchmark::DoNotOptimize(w);
  }
  state.SetItemsProcessed(state.iterations());
}

/// The ISA evaluation MakeInput does on every RHS when constant_atmosphere is false.
void BM_IsaAtmosphere(benchmark::State& state) {
  double h = 0.02;
  for (auto _ : state) {
    benchmark::DoNotOptimize(h);
    AirData<double> a = IsaAtmosphere<double>(h);
    benchmark::DoNotOptimize(a);
  }
  state.SetItemsProcessed(state.iterations());
}

/// WindField::At for a constant wind (called once per RK4 stage).
void BM_WindAt(benchmark::State& state) {
  const WindField wind = ConstantWind(Eigen::Vector3d(1.5, -0.8, 0.2), 10);
  double t = 0.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t);
    Eigen::Vector3d w = wind.At(t);
    benchmark::DoNotOptimize(w);
  }
  state.SetItemsProcessed(state.iterations());
}

/// The quaternion → Euler conversion Simulate() does at every input update (for CommandSource::Command).
void BM_EulerStateFromQuaternionState(benchmark::State& state) {
  const Fixture* f = Get(state);
  if (!f) return;
  Vector13<double> s = f->full_point.s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    Vector12<double> x = EulerStateFromQuaternionState(s);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}

// Registration. Times are per item (one RHS, one step, one flight, one Jacobian, one trim).
BENCHMARK_CAPTURE(BM_QuaternionDerivative, full, Variant::kFull);
BENCHMARK_CAPTURE(BM_QuaternionDerivative, minimal, Variant::kMinimal);
BENCHMARK_CAPTURE(BM_QuaternionDerivative, full_const_atmosphere, Variant::kFullConstAtmosphere);
BENCHMARK_CAPTURE(BM_EulerDerivative, full, Variant::kFull);
BENCHMARK_CAPTURE(BM_EulerDerivative, minimal, Variant::kMinimal);
BENCHMARK_CAPTURE(BM_Rk4Step, full, Variant::kFull);
BENCHMARK_CAPTURE(BM_Rk4Step, minimal, Variant::kMinimal);
BENCHMARK_CAPTURE(BM_Rk4Step, full_const_atmosphere, Variant::kFullConstAtmosphere);
BENCHMARK(BM_BaselineEulerRhs);
BENCHMARK(BM_BaselineQuaternionRhs);
BENCHMARK(BM_BaselineEulerRk4Step);
BENCHMARK(BM_BaselineQuaternionRk4Step);
BENCHMARK(BM_BaselineActuatorRk4Step);
BENCHMARK_CAPTURE(BM_Simulate10s, full, Variant::kFull)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, minimal, Variant::kMinimal)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Linearize, full, Variant::kFull)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Linearize, minimal, Variant::kMinimal)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SolveHoverTrim, full, Variant::kFull);
BENCHMARK_CAPTURE(BM_SolveHoverTrim, minimal, Variant::kMinimal);
BENCHMARK_CAPTURE(BM_ExponentialEulerStep, full, Variant::kFull)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SolveTrim, hover, 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SolveTrim, forward_5_m_s, 5.0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Component)->DenseRange(0, 5);
BENCHMARK(BM_IsaAtmosphere);
BENCHMARK(BM_WindAt);
BENCHMARK(BM_EulerStateFromQuaternionState);

}  // namespace
