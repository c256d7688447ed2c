// SPDX-License-Identifier: GPL-3.0-or-later
// SimulationBatch, the core of Python's VecEnv: one step of n TT-1 vehicles near the hover trim, one
// RK4 step (dt = 1 ms) per command period (1 kHz), on 1 or 2 threads, against the bare RK4 step of
// the same flight (BM_BatchBareRk4). The target (16): per vehicle ≤ 1.25× the bare step,
// and ≥ 1.8× faster on two threads than on one. items_per_second counts vehicle-steps.
// The Python layer on top (numpy in and out, no per-vehicle Python) is measured by
// bench/vec_env.py.
#include <benchmark/benchmark.h>

#include <functional>

#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/sim/batch.hpp"
#include "tiltrotor/sim/steppers.hpp"

namespace tiltrotor {
namespace {

/// The flight both benchmarks fly: TT-1 0.5 % off its hover trim on the left rotor at 1 km (a slow
/// roll and drift: the states move, as in an episode), one RK4 step of 1 ms per command.
struct Flight {
  BatchRun run;
  InputVector<double> cmd;
  Flight() {
    run.vehicle = LoadVehicle(std::string(TILTROTOR_SOURCE_DIR) + "/configs/vehicles/tt1.yaml");
    const Model<double> model(run.vehicle, run.environment);
    const HoverTrim trim = SolveHoverTrim(model, 0.0);
    run.initial.x0 = trim.x;
    run.initial.x0[2] = -1000;
    run.options.duration = 1e5;
    run.options.input_rate = 1000;
    run.options.integrator.dt = 1e-3;
    cmd = trim.u;
    cmd[0] *= 1.005;
  }
};

void BM_BatchStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Flight f;
  SimulationBatch batch(n, static_cast<int>(state.range(1)));
  for (std::size_t i = 0; i < n; ++i) batch.Start(i, f.run);
  const SimulationBatch::Rows u = f.cmd.transpose().replicate(static_cast<Eigen::Index>(n), 1);
  SimulationBatch::Rows x(static_cast<Eigen::Index>(n), 12);
  const std::vector<std::uint8_t> active(n, 1);
  for (auto _ : state) {
    batch.Step(u, active, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_BatchStep)->ArgsProduct({{1, 1024}, {1, 2}})->ArgNames({"n", "threads"})->UseRealTime()->Unit(benchmark::kMicrosecond);

/// The bare plant step of the same flight: one RK4 step of the integrator state, nothing else (no
/// termination checks, no hold bookkeeping, no 12-state output): the reference of BM_BatchStep.
void BM_BatchBareRk4(benchmark::State& state) {
  const Flight f;
  const Model<double> model(f.run.vehicle, f.run.environment);
  const WindField wind;
  const IntegratorRhs rhs{model, wind, false, f.cmd};
  Rk4Stepper rk4;
  IntegratorState s = IntegratorState::Zero();
  s.head<13>() = QuaternionStateFromEulerState(f.run.initial.x0);
  s.segment(13, f.cmd.size()) = f.cmd;
  double t = 0;
  for (auto _ : state) {
    rk4.do_step(std::ref(rhs), s, t, 1e-3);  // by reference, as the simulator (odeint copies a system passed by value)
    t += 1e-3;
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BatchBareRk4);

}  // namespace
}  // namespace tiltrotor
