// SPDX-License-Identifier: GPL-3.0-or-later
// Google Benchmarks of NlpSolver (Ipopt 3.11 + MUMPS) on a problem of the min-power trim's size
// (VTOL_SPEC §5: 9 variables, 6 nonlinear equalities, bounds on every variable, a smooth nonlinear
// objective) and on the conversion corridor's 26 × 96 grid of such solves (§6), warm-started along
// the grid. The problem is synthetic (trig functions with dense coupling, feasible by
// construction); its functions cost ≈ 1 µs, so the times are Ipopt's own. Counters: Ipopt
// iterations per solve ("iters"), CPU time per iteration ("t_per_iter") and, for the grid, per
// trim ("t_per_trim"), printed in seconds with an SI prefix (300u = 300 µs).
//
// Shared CPUs: run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true and
// compare medians or minima (CPU column); e.g. build/bench/tiltrotor_bench --benchmark_filter=Nlp.
//
// Measured (2026-12, build/bench/tiltrotor_bench, the shared 2-core VM at a load average of 3–4,
// CPU time, median of 3–5 repetitions; under a load of 12 everything took 1.3–2× longer):
//   creating a solver (one IpoptApplication)               0.11 ms
//   fixed cost of a solve (converged at iteration 0)       0.33–0.36 ms
//   one more Ipopt iteration (exact Hessian)               ≈ 0.27 ms
//   cold trim, 8 iterations                                2.6 ms; fresh solver 3.1 ms;
//                                                          L-BFGS 9.4 ms (11 it.); adaptive μ 6.4 ms
//   warm trim, one tilt step, 3 iterations                 1.1–1.26 ms; no ReOptimize 1.3 ms;
//                                                          fresh solver 1.57 ms; L-BFGS 3.0 ms
//                                                          (5 it.); adaptive μ 2.4 ms; Ipopt's
//                                                          own settings (config 2) 2.3 ms
//   infeasible trim, warm / cold                           7.4 ms (20 it.) / 9.8 ms (29 it.)
//   corridor 26 × 96, warm from the neighbour              2.7 s  (1.09 ms/trim, 2.94 it./trim)
//   corridor, secant predictor                             1.9–2.1 s (0.77–0.83 ms/trim, 1.74 it.)
//   corridor, Ipopt's own settings                         4.8–5.1 s (1.9–2.05 ms/trim, 3.1 it.)
// Inside Ipopt 3.11 + MUMPS 5.5 two costs that no option removes dominated these figures (perf):
// Ipopt's always-on CPU timing, 260 getrusage calls per 3-iteration warm solve at ≈ 2 µs each on
// this VM (30–40 % of the solve), and MUMPS's per-call overhead (its memory-save bookkeeping,
// ≈ 25 %). src/analysis/nlp.cpp replaces both (issue 12, docs/PERFORMANCE.md "Airplane mode"); in
// one run at a load of 5–9 (2026-12-24, median of 3, old / new binary): fixed cost of a solve
// 323 / 144 µs, warm trim 1.05 / 0.41 ms (3 iterations), corridor with the predictor 1.90 / 0.86 s.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "tiltrotor/analysis/nlp.hpp"

namespace {

using namespace tiltrotor;  // NOLINT(google-build-using-namespace): benchmark file
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Vec = Eigen::Ref<const VectorXd>;

constexpr int kN = 9, kM = 6;

/// A trim-shaped NLP in x = [θ, φ, ω_l, ω_r, ω_b, δ_l, δ_r, η_l, η_r] (scaled to O(1)):
///   g(x) = A sin(M x) + B (x ∘ x) − b(s, t) = 0   (6 equations, dense Jacobian and Hessians),
///   f(x) = Σ_rotors ω³/3 + Σ_j w_j (1 − cos x_j)  (a "power" plus a smooth trig term),
/// with θ ∈ ±0.5, φ ∈ ±0.087, ω ∈ [0.05, 3], δ ∈ [0, 1.66], η ∈ ±0.5. The right-hand side b is
/// g at a reference point x_ref(s, t) inside the bounds, so every (s, t) has a feasible point;
/// s ∈ [0, 1] plays the airspeed, t ∈ [0, 1] the collective tilt of the corridor grid.
class SyntheticTrim : public NlpProblem {
 public:
  SyntheticTrim() : A_(kM, kN), B_(kM, kN), M_(kN, kN), w_(kN), b_(kM) {
    for (int i = 0; i < kN; ++i) {
      for (int j = 0; j < kN; ++j) M_(i, j) = 0.3 * std::cos(1.0 + i + 3.0 * j) + (i == j ? 1.0 : 0.0);
      w_[i] = 0.2 + 0.1 * std::sin(2.0 * i);
    }
    for (int i = 0; i < kM; ++i)
      for (int j = 0; j < kN; ++j) {
        A_(i, j) = std::cos(2.0 + 2.0 * i + 1.3 * j) + (i == j ? 1.5 : 0.0);
        B_(i, j) = 0.1 * std::sin(1.0 * i + 2.0 * j);
      }
    SetPoint(0.5, 0.5);
  }

  /// The reference point (feasible by construction) at grid parameters (s, t).
  static VectorXd Reference(double s, double t) {
    VectorXd x(kN);
    x << 0.2 - 0.3 * s, 0.02 * std::sin(3 * t), 1.2 + 0.3 * std::cos(2 * s) - 0.2 * t, 1.1 + 0.2 * s * t,
        0.9 - 0.5 * s, 0.1 + 1.4 * t, 0.1 + 1.3 * t + 0.05 * s, 0.1 * std::sin(4 * s), -0.05 + 0.1 * t;
    return x;
  }
  static NlpBounds Bounds() {
    NlpBounds b;
    b.x_lower.resize(kN);
    b.x_upper.resize(kN);
    b.x_lower << -0.5, -0.087, 0.05, 0.05, 0.05, 0.0, 0.0, -0.5, -0.5;
    b.x_upper << 0.5, 0.087, 3, 3, 3, 1.66, 1.66, 0.5, 0.5;
    b.g_lower = b.g_upper = VectorXd::Zero(kM);
    return b;
  }
  /// A generic cold start (the middle of the operating range).
  static VectorXd ColdStart() { return Reference(0.5, 0.5); }

  void SetPoint(double s, double t) {
    b_.setZero();
    VectorXd g(kM);
    Constraints(Reference(s, t), g);
    b_ = g;
  }

  int NumVariables() const override { return kN; }
  int NumConstraints() const override { return kM; }
  double Objective(const Vec& x) override {
    return x.segment<3>(2).array().cube().sum() / 3 + (w_.array() * (1 - x.array().cos())).sum();
  }
  void Gradient(const Vec& x, Eigen::Ref<VectorXd> g) override {
    g = (w_.array() * x.array().sin()).matrix();
    g.segment<3>(2) += x.segment<3>(2).array().square().matrix();
  }
  void Constraints(const Vec& x, Eigen::Ref<VectorXd> g) override {
    g = A_ * (M_ * x).array().sin().matrix() + B_ * x.array().square().matrix() - b_;
  }
  void Jacobian(const Vec& x, Eigen::Ref<MatrixXd> j) override {
    const VectorXd c = (M_ * x).array().cos();
    j = A_ * c.asDiagonal() * M_ + 2 * B_ * x.asDiagonal();
  }
  bool HasHessian() const override { return hessian_; }
  void Hessian(const Vec& x, double sigma, const Vec& lambda, Eigen::Ref<MatrixXd> h) override {
    const VectorXd s = (M_ * x).array().sin();
    const VectorXd a = -(A_.transpose() * lambda).cwiseProduct(s);
    h = M_.transpose() * a.asDiagonal() * M_;
    h.diagonal() += 2 * (B_.transpose() * lambda) + sigma * (w_.array() * x.array().cos()).matrix();
    h.diagonal().segment<3>(2) += sigma * 2 * x.segment<3>(2);
  }
  void set_hessian(bool on) { hessian_ = on; }
  /// Moves every right-hand side by d: |A sin(·)| + |B x²| ≤ 12 within the bounds, so d = 30 makes
  /// the problem infeasible.
  void ShiftRhs(double d) { b_.array() += d; }

 private:
  MatrixXd A_, B_, M_;
  VectorXd w_, b_;
  bool hessian_ = true;
};

/// Named option sets compared below.
enum class Config {
  kDefault,        ///< NlpOptions{} (exact Hessian when the problem has one)
  kLimitedMemory,  ///< NlpOptions{} with the L-BFGS Hessian
  /// Ipopt's own values of what NlpOptions{} changes for speed: MUMPS workspace + 1000 %, one
  /// iterative refinement step at least, warm starts at μ₀ = bound pushes = 1e-6.
  kIpoptDefaults,
  kAdaptive,       ///< NlpOptions{} with the adaptive barrier update (`mu_strategy adaptive`)
  kNoScaling,      ///< NlpOptions{} with `nlp_scaling_method none`
};

NlpOptions Options(Config c) {
  NlpOptions o;
  switch (c) {
    case Config::kDefault: break;
    case Config::kLimitedMemory: o.hessian = NlpHessian::kLimitedMemory; break;
    case Config::kIpoptDefaults:
      o.ipopt_options["mumps_mem_percent"] = 1000;
      o.ipopt_options["min_refinement_steps"] = 1;
      o.warm_start.mu_init = o.warm_start.bound_push = o.warm_start.mult_bound_push = 1e-6;
      break;
    case Config::kAdaptive: o.barrier = NlpBarrier::kAdaptive; break;
    case Config::kNoScaling: o.scaling = false; break;
  }
  return o;
}

/// The fastest repetition: on shared CPUs the least disturbed estimate (next to the median).
double Min(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

void Report(benchmark::State& state, long solves, long iterations) {
  state.counters["iters"] = benchmark::Counter(static_cast<double>(iterations) / static_cast<double>(solves));
  // CPU time per Ipopt iteration (printed in seconds with an SI prefix, e.g. 300u = 300 µs).
  state.counters["t_per_iter"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void Require(const NlpResult& r, benchmark::State& state) {
  if (!r.converged()) state.SkipWithError(("solve failed: " + r.message).c_str());
}

/// Creating a solver: one IpoptApplication (registers Ipopt's options) and setting the options.
void BM_NlpCreateSolver(benchmark::State& state) {
  for (auto _ : state) {
    NlpSolver solver;
    benchmark::DoNotOptimize(&solver);
  }
}
BENCHMARK(BM_NlpCreateSolver)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", Min);

/// Ipopt's fixed cost per solve: 9 variables, 6 *linear* equalities, a quadratic objective, started
/// at the solution (converges at iteration 0: set-up, evaluations, one factorization for the
/// least-squares multipliers).
void BM_NlpFixedOverhead(benchmark::State& state) {
  class Qp : public NlpProblem {
   public:
    int NumVariables() const override { return kN; }
    int NumConstraints() const override { return kM; }
    double Objective(const Vec& x) override { return 0.5 * x.squaredNorm(); }
    void Gradient(const Vec& x, Eigen::Ref<VectorXd> g) override { g = x; }
    void Constraints(const Vec& x, Eigen::Ref<VectorXd> g) override { g = x.head<kM>(); }
    void Jacobian(const Vec&, Eigen::Ref<MatrixXd> j) override { j.setZero(); j.leftCols<kM>().setIdentity(); }
    bool HasHessian() const override { return true; }
    void Hessian(const Vec&, double s, const Vec&, Eigen::Ref<MatrixXd> h) override { h.setIdentity(); h *= s; }
  } qp;
  NlpBounds b = NlpBounds::Unbounded(kN, kM);
  b.g_lower = b.g_upper = VectorXd::Zero(kM);
  NlpSolver solver(Options(static_cast<Config>(state.range(0))));
  long solves = 0, iterations = 0;
  for (auto _ : state) {
    const NlpResult r = solver.Solve(qp, b, VectorXd::Zero(kN));
    Require(r, state);
    ++solves;
    iterations += r.iterations;
  }
  state.counters["iters"] = benchmark::Counter(static_cast<double>(iterations) / static_cast<double>(solves));
}
BENCHMARK(BM_NlpFixedOverhead)->Arg(static_cast<int>(Config::kDefault))->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", Min);

/// A cold start: from the middle of the range to the trim at (s, t) = (0.2, 0.8).
void BM_NlpTrimCold(benchmark::State& state) {
  const Config config = static_cast<Config>(state.range(0));
  const bool fresh_solver = state.range(1) != 0;
  SyntheticTrim p;
  p.SetPoint(0.2, 0.8);
  const NlpBounds b = SyntheticTrim::Bounds();
  const VectorXd x0 = SyntheticTrim::ColdStart();
  NlpSolver solver(Options(config));
  long solves = 0, iterations = 0;
  for (auto _ : state) {
    NlpResult r;
    if (fresh_solver) {
      NlpSolver once(Options(config));
      r = once.Solve(p, b, x0);
    } else {
      r = solver.Solve(p, b, x0);
    }
    Require(r, state);
    ++solves;
    iterations += r.iterations;
  }
  Report(state, solves, iterations);
}
BENCHMARK(BM_NlpTrimCold)
    ->ArgNames({"config", "fresh_solver"})
    ->Args({static_cast<int>(Config::kDefault), 0})
    ->Args({static_cast<int>(Config::kDefault), 1})
    ->Args({static_cast<int>(Config::kLimitedMemory), 0})
    ->Args({static_cast<int>(Config::kIpoptDefaults), 0})
    ->Args({static_cast<int>(Config::kAdaptive), 0})
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", Min);

/// A warm start: the trim at (s, t + 1/95) from the trim at (s, t) and its multipliers — one step
/// of the corridor's tilt grid. reuse: NlpOptions::reuse_structure; fresh_solver: a new NlpSolver
/// (a new IpoptApplication) for every solve.
void BM_NlpTrimWarm(benchmark::State& state) {
  const Config config = static_cast<Config>(state.range(0));
  NlpOptions options = Options(config);
  options.reuse_structure = state.range(1) != 0;
  const bool fresh_solver = state.range(2) != 0;
  SyntheticTrim p;
  const NlpBounds b = SyntheticTrim::Bounds();
  NlpSolver solver(options);
  p.SetPoint(0.2, 0.5);
  const NlpResult from = solver.Solve(p, b, SyntheticTrim::ColdStart());
  Require(from, state);
  p.SetPoint(0.2, 0.5 + 1.0 / 95);
  long solves = 0, iterations = 0;
  for (auto _ : state) {
    NlpResult r;
    if (fresh_solver) {
      NlpSolver once(options);
      r = once.Solve(p, b, from.x, from.multipliers);
    } else {
      r = solver.Solve(p, b, from.x, from.multipliers);
    }
    Require(r, state);
    ++solves;
    iterations += r.iterations;
  }
  Report(state, solves, iterations);
}
BENCHMARK(BM_NlpTrimWarm)
    ->ArgNames({"config", "reuse", "fresh_solver"})
    ->Args({static_cast<int>(Config::kDefault), 1, 0})
    ->Args({static_cast<int>(Config::kDefault), 0, 0})
    ->Args({static_cast<int>(Config::kDefault), 1, 1})
    ->Args({static_cast<int>(Config::kLimitedMemory), 1, 0})
    ->Args({static_cast<int>(Config::kIpoptDefaults), 1, 0})
    ->Args({static_cast<int>(Config::kAdaptive), 1, 0})
    ->Args({static_cast<int>(Config::kNoScaling), 1, 0})
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", Min);

/// An infeasible trim (a corridor point outside the corridor): how long Ipopt takes to say so,
/// cold and warm-started from the neighbouring feasible trim, at the default iteration limit (200)
/// and at a tighter one (range(1); 10 stops before Ipopt has proved anything: max_iterations).
void BM_NlpTrimInfeasible(benchmark::State& state) {
  const bool warm = state.range(0) != 0;
  NlpOptions options;
  options.max_iterations = static_cast<int>(state.range(1));
  SyntheticTrim p;
  const NlpBounds b = SyntheticTrim::Bounds();
  NlpSolver solver(options);
  p.SetPoint(0.2, 0.5);
  const NlpResult from = solver.Solve(p, b, SyntheticTrim::ColdStart());
  Require(from, state);
  p.ShiftRhs(30);
  long solves = 0, iterations = 0;
  for (auto _ : state) {
    const NlpResult r = warm ? solver.Solve(p, b, from.x, from.multipliers) : solver.Solve(p, b, from.x);
    if (r.converged()) state.SkipWithError("an infeasible problem converged");
    ++solves;
    iterations += r.iterations;
    state.SetLabel(ToString(r.status));
  }
  Report(state, solves, iterations);
}
BENCHMARK(BM_NlpTrimInfeasible)
    ->ArgNames({"warm", "max_iter"})
    ->Args({0, 200})
    ->Args({1, 200})
    ->Args({1, 10})
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", Min);

/// The corridor: 26 × 96 trims, (s, t) on a grid, each warm-started from its neighbour along t
/// (and the first of a row from the previous row's first); a failed solve is retried cold. One
/// benchmark iteration is the whole grid. predictor 0: start from the neighbour's x and
/// multipliers; 1: from their secant extrapolation 2 z(t−Δ) − z(t−2Δ) (x clipped to the bounds,
/// bound multipliers to ≥ 0), which halves the distance to the solution.
void BM_NlpCorridorGrid(benchmark::State& state) {
  const Config config = static_cast<Config>(state.range(0));
  const bool secant = state.range(1) != 0;
  constexpr int kRows = 26, kCols = 96;
  SyntheticTrim p;
  const NlpBounds b = SyntheticTrim::Bounds();
  NlpSolver solver(Options(config));
  long solves = 0, iterations = 0, failures = 0;
  for (auto _ : state) {
    std::optional<NlpResult> row_start, prev, prev2;
    for (int i = 0; i < kRows; ++i) {
      for (int j = 0; j < kCols; ++j) {
        p.SetPoint(i / (kRows - 1.0), j / (kCols - 1.0));
        NlpResult r;
        if (j == 0) {
          r = row_start ? solver.Solve(p, b, row_start->x, row_start->multipliers)
                        : solver.Solve(p, b, SyntheticTrim::ColdStart());
        } else if (secant && prev2) {
          const NlpMultipliers &m1 = prev->multipliers, &m2 = prev2->multipliers;
          const VectorXd x = (2 * prev->x - prev2->x).cwiseMax(b.x_lower).cwiseMin(b.x_upper);
          const NlpMultipliers m{2 * m1.lambda - m2.lambda, (2 * m1.z_lower - m2.z_lower).cwiseMax(0.0),
                                 (2 * m1.z_upper - m2.z_upper).cwiseMax(0.0)};
          r = solver.Solve(p, b, x, m);
        } else {
          r = solver.Solve(p, b, prev->x, prev->multipliers);
        }
        if (!r.converged()) {
          ++failures;
          r = solver.Solve(p, b, SyntheticTrim::ColdStart());
        }
        ++solves;
        iterations += r.iterations;
        prev2 = j == 0 ? std::nullopt : prev;
        prev = r;
        if (j == 0) row_start = r;
      }
    }
  }
  Report(state, solves, iterations);
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["t_per_trim"] =
      benchmark::Counter(static_cast<double>(solves), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NlpCorridorGrid)
    ->ArgNames({"config", "predictor"})
    ->Args({static_cast<int>(Config::kDefault), 0})
    ->Args({static_cast<int>(Config::kDefault), 1})
    ->Args({static_cast<int>(Config::kIpoptDefaults), 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->ComputeStatistics("min", Min);

}  // namespace
