// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of airplane mode (issue "Airplane mode", VTOL_SPEC): the seven-input tt1-vtol against
// the five-input TT-1 in the same run (RK4 step, exact Jacobian), the airplane trim, a min-power
// trim and the whole default conversion corridor (26 × 96 grid). Figures: docs/PERFORMANCE.md.
//   build/bench/tiltrotor_bench --benchmark_filter='Vtol|Tt1Rk4' --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "tiltrotor/analysis/corridor.hpp"
#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/sim/steppers.hpp"

#ifndef TILTROTOR_SOURCE_DIR
#error "TILTROTOR_SOURCE_DIR must be defined (bench/CMakeLists.txt)"
#endif

namespace {

using namespace tiltrotor;  // NOLINT(google-build-using-namespace): benchmark file
namespace odeint = boost::numeric::odeint;

/// tt1-vtol at its airplane trim at 16 m/s, perturbed like the TT-1 fixture of bench_model.cpp
/// (so that no term is at a special value: rates, a sideslip, actuators off their commands).
struct VtolFixture {
  std::unique_ptr<Model<double>> model;
  std::unique_ptr<Model<AutoDiff16>> ad;
  Vector12<double> x;
  InputVector<double> u, cmd;
  Eigen::Vector3d wind_N{1.5, -0.8, 0.2};
};

const VtolFixture* Get(benchmark::State& state) {
  static const std::unique_ptr<VtolFixture> f = []() -> std::unique_ptr<VtolFixture> {
    try {
      auto v = std::make_unique<VtolFixture>();
      const VehicleParams vehicle = LoadVehicle(std::string(TILTROTOR_SOURCE_DIR) + "/configs/vehicles/tt1-vtol.yaml");
      v->model = std::make_unique<Model<double>>(vehicle, EnvironmentParams{});
      v->ad = std::make_unique<Model<AutoDiff16>>(vehicle, EnvironmentParams{});
      ForwardTrimSpec spec;
      spec.mode = ForwardTrimMode::kAirplane;
      spec.airspeed = 16;
      spec.p_NB_N.z() = -50;
      const ForwardTrim t = SolveForwardTrim(*v->model, spec);
      if (!t.feasible) throw std::runtime_error("the 16 m/s airplane trim is not feasible");
      v->cmd = t.u;
      v->x = t.x;
      Vector12<double> dx;
      dx << 0.10, -0.05, 0.02, 0.40, -0.20, 0.10, 0.02, -0.015, 0.03, 0.05, -0.04, 0.03;
      v->x += dx;
      v->u = t.u;
      v->u[0] *= 1.010;
      v->u[1] *= 0.992;
      v->u[2] = 50;
      v->u[3] -= 0.010;
      v->u[4] -= 0.012;
      v->u[5] += 0.02;
      v->u[6] -= 0.01;
      return v;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vtol bench fixture: %s\n", e.what());
      return nullptr;
    }
  }();
  if (!f) state.SkipWithError("fixture setup failed (see stderr)");
  return f.get();
}

/// One RK4 step of the simulator's integrator state from (x, u) with command cmd and wind.
void Rk4StepLoop(benchmark::State& state, const Model<double>& model, const Vector12<double>& x,
                 const InputVector<double>& u, const InputVector<double>& cmd, const Eigen::Vector3d& wind_N) {
  using Rk4 = Rk4Stepper;
  WindParams wp;
  wp.constant_N = wind_N;
  const WindField wind(wp, 10);
  const IntegratorRhs rhs{model, wind, false, model.layout().Saturate(cmd)};
  Rk4 rk4;
  const int m = model.num_inputs();
  IntegratorState s0 = IntegratorState::Zero();
  s0.head<13>() = QuaternionStateFromEulerState(x);
  s0.segment(13, m) = u;
  double t = 0.5;
  for (auto _ : state) {
    IntegratorState s = s0;  // every step from the same point
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(t);
    rk4.do_step(std::ref(rhs), s, t, 1e-3);  // by reference, as the simulator (odeint copies a system passed by value)
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}

/// tt1-vtol in cruise (13 + 7 actuator states; six components with the wing and the propeller law).
void BM_VtolRk4Step(benchmark::State& state) {
  const VtolFixture* f = Get(state);
  if (!f) return;
  Rk4StepLoop(state, *f->model, f->x, f->u, f->cmd, f->wind_N);
}
BENCHMARK(BM_VtolRk4Step);

/// The five-input TT-1 as shipped (configs/vehicles/tt1.yaml) near its hover trim: the reference of
/// "the tt1-vtol step ≤ 1.3× the TT-1 step" (same run).
void BM_Tt1Rk4Step(benchmark::State& state) {
  static const Model<double> model(LoadVehicle(std::string(TILTROTOR_SOURCE_DIR) + "/configs/vehicles/tt1.yaml"), {});
  static const HoverTrim trim = SolveHoverTrim(model);
  Vector12<double> dx;
  dx << 0.10, -0.05, 0.02, 0.40, -0.20, 0.10, 0.02, -0.015, 0.03, 0.05, -0.04, 0.03;
  InputVector<double> u = trim.u;
  u[0] *= 1.010;
  u[1] *= 0.992;
  u[2] *= 1.005;
  u[3] += 0.010;
  u[4] -= 0.012;
  Rk4StepLoop(state, model, trim.x + dx, u, trim.u, Eigen::Vector3d(1.5, -0.8, 0.2));
}
BENCHMARK(BM_Tt1Rk4Step);

/// The exact 12 × 19 Jacobian (two AD16 passes: 10 state + 7 input directions).
void BM_VtolLinearize(benchmark::State& state) {
  const VtolFixture* f = Get(state);
  if (!f) return;
  Vector12<double> x = f->x;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    Linearization lin = Linearize(*f->ad, x, f->u, f->wind_N);
    benchmark::DoNotOptimize(lin);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VtolLinearize);

/// One forward-flight trim with a prebuilt ForwardTrimSolver (its AD model and C_L,max are per
/// vehicle, built once): the airplane trim at 16 m/s, a min-power trim at 16 m/s (cold).
void BM_VtolTrim(benchmark::State& state, ForwardTrimMode mode) {
  const VtolFixture* f = Get(state);
  if (!f) return;
  ForwardTrimSolver solver(*f->model);
  ForwardTrimSpec spec;
  spec.mode = mode;
  spec.airspeed = 16;
  for (auto _ : state) {
    ForwardTrim t = solver.Solve(spec);
    benchmark::DoNotOptimize(t);
    if (!t.feasible) {
      state.SkipWithError("the trim is not feasible");
      break;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_VtolTrim, airplane, ForwardTrimMode::kAirplane);
BENCHMARK_CAPTURE(BM_VtolTrim, min_power, ForwardTrimMode::kMinPower);

/// The default corridor (26 airspeeds × 96 tilts, VTOL_SPEC §6), everything included.
void BM_VtolCorridor(benchmark::State& state) {
  const VtolFixture* f = Get(state);
  if (!f) return;
  long trims = 0;
  for (auto _ : state) {
    Corridor c = ComputeCorridor(*f->model, CorridorSpec::Default());
    trims += c.trims;
    benchmark::DoNotOptimize(c);
  }
  state.counters["trims"] = benchmark::Counter(static_cast<double>(trims), benchmark::Counter::kAvgIterations);
  state.counters["s_per_trim"] =
      benchmark::Counter(static_cast<double>(trims), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_VtolCorridor)->Unit(benchmark::kMillisecond)->Iterations(2);

/// The first 120 s of configs/scenarios/vtol-mission.yaml (take-off to the end of the back-transition)
/// at 1 kHz RK4 (issue 15: ≤ 0.25 s of CPU), with `controller` 0: its own, lqr-corridor at 500 Hz, or
/// 1: px4-style at 250 Hz. `design` includes building the controller (lqr-corridor: 13 min-power trims
/// by Ipopt and their LQR designs; px4-style: the airplane trim and lqi); `design:0` is the flight alone.
void BM_VtolMission120s(benchmark::State& state) {
  Scenario sc = LoadScenario(std::string(TILTROTOR_SOURCE_DIR) + "/configs/scenarios/vtol-mission.yaml");
  if (state.range(1) == 1)
    sc.control->controller = LoadController(std::string(TILTROTOR_SOURCE_DIR) + "/configs/controllers/px4-style.yaml");
  sc.options.duration = 120;
  const bool with_design = state.range(0) == 1;
  const Model<double> model(sc.vehicle, sc.environment);
  const WindField calm;
  ControllerSetup setup{sc.vehicle, ControllerEnvironment(sc.environment), sc.control->controller.rate};
  std::unique_ptr<Controller> designed = MakeController(sc.control->controller.type, setup, sc.control->controller.options);
  SimulationOptions o = sc.options;
  o.input_rate = sc.control->controller.rate;
  const ActuatorLayout layout(sc.vehicle);  // the land detector, as `simulate` has it
  for (auto _ : state) {
    std::unique_ptr<Controller> c = with_design ? MakeController(sc.control->controller.type, setup,
                                                                 sc.control->controller.options)
                                                : nullptr;
    Controller& controller = with_design ? *c : *designed;
    ClosedLoop loop(controller, *sc.control->reference, sc.control->sensor, nullptr, &layout);
    const SimulationResult r = Simulate(model, sc.initial, loop, calm, o);
    if (r.status != SimStatus::kCompleted) state.SkipWithError(r.reason.c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_VtolMission120s)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"design", "controller"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
