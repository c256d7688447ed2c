// SPDX-License-Identifier: GPL-3.0-or-later
// Google Benchmarks of the linear-optimal controllers on TT-1 (configs/vehicles/tt1.yaml):
//  * BM_ClosedLoopLqr10s/rk4, /heun: a 10-s closed-loop flight (recovery from 30° roll and 3 m/s),
//    lqr at 500 Hz, full model (actuator lag, gyroscopics, drag), physics at 1 kHz with RK4 (4 RHS
//    per step) or Heun (2 RHS per step), log at 10 Hz; the counter max_position_difference_m is the
//    largest distance between the logged positions and those of the same flight with RK4 at 0.1 ms;
//  * BM_CareHover12x5: one Care() (input checks, SB02MD or its SB02OD fallback, residual and
//    eig(A − BK) included) on the exact hover model; the label names the solver that ran;
//  * BM_CareHover12x5Sb02od: the same with the SB02OD solver forced (the former path);
//  * BM_DareHover12x5: one Dare() on its 500-Hz zero-order-hold discretization (weights × T);
//  * BM_CareVsOctaveLqr: in one run, N Care() calls timed here and N Octave `lqr` calls timed by
//    octave-cli's tic/toc on the same matrices; counters ours_us, octave_us (wall time per call) and
//    speedup, and the same from CPU time (ours_cpu_us, octave_cpu_us from Octave's cputime,
//    speedup_cpu), which a loaded shared machine distorts less.
// Run: build/bench/tiltrotor_bench --benchmark_filter='Lqr|Care|Dare'. Figures: docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/lqr.hpp"
#include "tiltrotor/control/references/setpoint.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/sim/simulator.hpp"

#ifndef TILTROTOR_SOURCE_DIR
#error "TILTROTOR_SOURCE_DIR must be defined (bench/CMakeLists.txt)"
#endif

namespace {

using namespace tiltrotor;  // NOLINT(google-build-using-namespace): benchmark file

VehicleParams Tt1() { return LoadVehicle(std::string(TILTROTOR_SOURCE_DIR) + "/configs/vehicles/tt1.yaml"); }

struct HoverProblem {
  Eigen::MatrixXd A, B, Q, R;
};

const HoverProblem& Problem() {
  static const HoverProblem p = [] {
    const VehicleParams v = Tt1();
    const HoverTrim trim = SolveHoverTrim(Model<double>(v, {}));
    const Linearization lin = Linearize(Model<AutoDiff16>(v, {}), trim.x, trim.u);
    Eigen::VectorXd q(12), r(5);
    q << 1, 1, 4, 1, 1, 4, 33, 33, 8, 0.9, 0.9, 0.9;
    r << 4.4e-5, 4.4e-5, 4.4e-5, 14.6, 14.6;
    return HoverProblem{lin.A, lin.B, q.asDiagonal(), r.asDiagonal()};
  }();
  return p;
}

void BM_ClosedLoopLqr10s(benchmark::State& state, IntegratorType integrator) {
  const VehicleParams v = Tt1();
  const Model<double> model(v, {});
  const std::unique_ptr<Controller> lqr = MakeController("lqr", ControllerSetup{v, {}, 500}, ControllerOptions{});
  const SetpointReference ref(Eigen::Vector3d(0, 0, -10), 0.0);
  InitialConditions init;
  init.x0[2] = -10;
  init.x0[3] = 3.0;
  init.x0[6] = 0.5236;
  init.actuators = SolveHoverTrim(model).u;
  SimulationOptions o;
  o.duration = 10;
  o.input_rate = 500;
  o.output_rate = 10;
  o.integrator.type = IntegratorType::kRk4;
  o.integrator.dt = 1e-4;
  const SimulationResult reference = [&] {
    ClosedLoop loop(*lqr, ref);
    return Simulate(model, init, loop, WindField(), o);
  }();
  o.integrator.type = integrator;
  o.integrator.dt = 1e-3;
  SimulationResult r;
  for (auto _ : state) {
    ClosedLoop loop(*lqr, ref);
    r = Simulate(model, init, loop, WindField(), o);
    benchmark::DoNotOptimize(r.final_state.data());
  }
  double max_difference = 0;
  for (std::size_t i = 0; i < r.samples.size() && i < reference.samples.size(); ++i)
    max_difference = std::max(max_difference, (r.samples[i].x.head<3>() - reference.samples[i].x.head<3>()).norm());
  state.counters["final_position_error_m"] = (r.final_state.head<3>() - Eigen::Vector3d(0, 0, -10)).norm();
  state.counters["max_position_difference_m"] = max_difference;
  state.SetLabel(fmt::format("10 s, lqr 500 Hz, {} 1 kHz, full model", ToString(integrator)));
}
BENCHMARK_CAPTURE(BM_ClosedLoopLqr10s, rk4, IntegratorType::kRk4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopLqr10s, heun, IntegratorType::kHeun)->Unit(benchmark::kMillisecond);

void RunCare(benchmark::State& state, RiccatiSolver solver) {
  const HoverProblem& p = Problem();
  RiccatiSolver ran = RiccatiSolver::kAuto;
  for (auto _ : state) {
    RiccatiSolution s = Care(p.A, p.B, p.Q, p.R, {}, kRiccatiResidualTolerance, solver);
    benchmark::DoNotOptimize(s.K.data());
    ran = s.solver;
  }
  state.SetLabel(RiccatiSolverName(ran));
}
void BM_CareHover12x5(benchmark::State& state) { RunCare(state, RiccatiSolver::kAuto); }
BENCHMARK(BM_CareHover12x5)->Unit(benchmark::kMicrosecond);
void BM_CareHover12x5Sb02od(benchmark::State& state) { RunCare(state, RiccatiSolver::kGeneralizedSchur); }
BENCHMARK(BM_CareHover12x5Sb02od)->Unit(benchmark::kMicrosecond);

void BM_DareHover12x5(benchmark::State& state) {
  const HoverProblem& p = Problem();
  const double T = 1.0 / 500;
  const DiscreteLti d = ZeroOrderHold(p.A, p.B, T);
  const Eigen::MatrixXd Q = p.Q * T, R = p.R * T;
  RiccatiSolver ran = RiccatiSolver::kAuto;
  for (auto _ : state) {
    RiccatiSolution s = Dare(d.A_d, d.B_d, Q, R);
    benchmark::DoNotOptimize(s.K.data());
    ran = s.solver;
  }
  state.SetLabel(RiccatiSolverName(ran));
}
BENCHMARK(BM_DareHover12x5)->Unit(benchmark::kMicrosecond);

std::string Literal(const Eigen::MatrixXd& M) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) s += fmt::format("{:.17g} ", M(i, j));
    s += ";";
  }
  return s + "]";
}

struct OctaveTiming {
  double wall = -1, cpu = -1;  ///< per call [s]; −1: Octave did not run
};

/// Per-call wall (tic/toc) and CPU (cputime) time of Octave's lqr on the hover problem (n calls
/// after one warm-up).
OctaveTiming OctaveLqrSeconds(const HoverProblem& p, int n) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / fmt::format("tiltrotor-bench-lqr-{}.m", static_cast<long>(::getpid()));
  std::ofstream(file) << fmt::format(
      "pkg load control; A = {}; B = {}; Q = {}; R = {}; K = lqr(A, B, Q, R);\n"
      "t = tic; c = cputime; for k = 1:{}, K = lqr(A, B, Q, R); end;\n"
      "printf('%.9g %.9g\\n', toc(t) / {}, (cputime - c) / {});\n",
      Literal(p.A), Literal(p.B), Literal(p.Q), Literal(p.R), n, n, n);
  const std::string cmd =
      fmt::format("OPENBLAS_NUM_THREADS=1 octave-cli -q --no-history --no-init-file '{}' 2>/dev/null", file.string());
  OctaveTiming t;
  if (FILE* f = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, f)) {
      double wall = 0, cpu = 0;
      if (std::sscanf(buf, "%lf %lf", &wall, &cpu) == 2) t = {wall, cpu};
    }
    ::pclose(f);
  }
  std::filesystem::remove(file);
  return t;
}

/// CPU time of this process [s].
double ProcessCpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_CareVsOctaveLqr(benchmark::State& state) {
  const HoverProblem& p = Problem();
  const int n = 200;
  double ours = 0, ours_cpu = 0;
  OctaveTiming octave;
  for (auto _ : state) {
    RiccatiSolution warm = Care(p.A, p.B, p.Q, p.R);
    benchmark::DoNotOptimize(warm.K.data());
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ProcessCpuSeconds();
    for (int k = 0; k < n; ++k) {
      RiccatiSolution s = Care(p.A, p.B, p.Q, p.R);
      benchmark::DoNotOptimize(s.K.data());
    }
    ours_cpu = (ProcessCpuSeconds() - c0) / n;
    ours = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
    octave = OctaveLqrSeconds(p, n);
  }
  if (octave.wall <= 0) {
    state.SkipWithError("octave-cli with the control package did not run");
    return;
  }
  state.counters["ours_us"] = ours * 1e6;
  state.counters["octave_us"] = octave.wall * 1e6;
  state.counters["speedup"] = octave.wall / ours;
  state.counters["ours_cpu_us"] = ours_cpu * 1e6;
  state.counters["octave_cpu_us"] = octave.cpu * 1e6;
  state.counters["speedup_cpu"] = octave.cpu > 0 ? octave.cpu / ours_cpu : 0.0;
}
BENCHMARK(BM_CareVsOctaveLqr)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
