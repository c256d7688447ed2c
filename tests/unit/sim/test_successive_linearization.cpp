// SPDX-License-Identifier: GPL-3.0-or-later
// The successive-linearization ("exponential Euler") simulator of MODEL_SPEC §8: exact for affine
// systems, second order on the drone, its step grid, the 17-state actuator form, the scenario key and
// CLI flags, and the thesis-figure example (examples/thesis_linearization.cpp) against §8's table.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "../cli/cli_support.hpp"
#include "../test_support.hpp"
#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using test::SpecVehicle;

/// Successive linearization at `rate` [Hz] for `duration` [s]; inputs and outputs at `io_rate` [Hz].
SimulationOptions Sl(double rate, double duration, double io_rate, bool ideal = true) {
  SimulationOptions o = test::TightOptions(duration, io_rate);
  o.input_rate = io_rate;
  o.ideal_actuators = ideal;
  o.integrator.type = IntegratorType::kSuccessiveLinearization;
  o.integrator.linearization_rate = rate;
  return o;
}

/// MODEL_SPEC AT-11's manoeuvre: from hover trim, ω_l × 1.02, δ_l + 0.1, Ω₀ = [0.3, −0.2, 0.5], 1 s.
struct Manoeuvre {
  Model<double> model{SpecVehicle(), {}};
  HoverTrim trim = SolveHoverTrim(model);
  InitialConditions init;
  Vector5d u;
  /// With actuator dynamics the actuators start at the trim and lag towards the manoeuvre command.
  explicit Manoeuvre(bool ideal = true) : u(trim.u) {
    u[0] *= 1.02;
    u[3] += 0.1;
    init.x0 = trim.x;
    init.x0.tail<3>() << 0.3, -0.2, 0.5;
    if (!ideal) init.actuators = trim.u;
  }
  SimulationResult Run(const SimulationOptions& o) const {
    InputSchedule in = InputSchedule::Constant(u);
    SimulationResult r = Simulate(model, init, in, WindField(), o);
    EXPECT_EQ(r.status, SimStatus::kCompleted) << r.reason;
    return r;
  }
};

/// Largest ‖x − x_ref‖∞ over the common samples (the same output grid).
double MaxSampleError(const SimulationResult& r, const SimulationResult& ref) {
  EXPECT_EQ(r.samples.size(), ref.samples.size());
  double e = 0;
  for (std::size_t k = 0; k < std::min(r.samples.size(), ref.samples.size()); ++k)
    e = std::max(e, (r.samples[k].x - ref.samples[k].x).lpNorm<Eigen::Infinity>());
  return e;
}

// ---------------------------------------------------------------- exact for affine systems
// Free fall (u = 0: thrust, reaction and gyroscopic terms vanish; aero off) is affine in the state, so
// one linearization over the whole run is exact (MODEL_SPEC AT-11: one step of T = 1 s). The samples
// inside the step are the local affine model's solution, hence exact too. Tolerance 1e-12: the
// 18×18 Padé exponential is accurate to a few ulp of values ≤ 20.
TEST(SuccessiveLinearization, FreeFallOneStepIsExactAtEverySample) {
  const Model<double> m(SpecVehicle(), {});
  InputSchedule in = InputSchedule::Constant(Vector5d::Zero());
  SimulationOptions o = Sl(1.0, 1.0, 1.0);
  o.output_rate = 10;
  const SimulationResult r = Simulate(m, {}, in, WindField(), o);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  EXPECT_EQ(r.steps, 1);
  ASSERT_EQ(r.samples.size(), 11u);
  const double g = 9.80665;
  for (const Sample& s : r.samples) {
    EXPECT_NEAR(s.x[2], 0.5 * g * s.t * s.t, 1e-12) << s.t;
    EXPECT_NEAR(s.x[5], g * s.t, 1e-12) << s.t;
    EXPECT_NEAR(s.x.head<2>().norm() + s.x.segment<2>(3).norm() + s.x.tail<6>().norm(), 0.0, 1e-12) << s.t;
  }
  EXPECT_NEAR(r.final_state[2], 4.903325, 1e-12);
  EXPECT_NEAR(r.final_state[5], 9.80665, 1e-12);
}

// Tilted free fall (MODEL_SPEC AT-2 values) in one step of T = 2 s: Φ and Ω stay constant, V̇ = g Rᵀe_z
// is constant and Ṗ = R V is linear in V, so the linearization in the Euler angles is exact as well.
TEST(SuccessiveLinearization, TiltedFreeFallOneStepIsExact) {
  const Model<double> m(SpecVehicle(), {});
  InputSchedule in = InputSchedule::Constant(Vector5d::Zero());
  InitialConditions init;
  const double deg = std::numbers::pi / 180;
  init.x0.segment<3>(6) << 30 * deg, 20 * deg, 45 * deg;
  const SimulationResult r = Simulate(m, init, in, WindField(), Sl(0.5, 2.0, 0.5));
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  EXPECT_EQ(r.steps, 1);
  const Vector12<double>& x = r.final_state;
  EXPECT_NEAR(x.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(x[2], 19.6133, 1e-12);
  EXPECT_NEAR(x[3], -6.708143677089, 1e-11);  // AT-2 values are given to 1e-12
  EXPECT_NEAR(x[4], 9.215236639630, 1e-11);
  EXPECT_NEAR(x[5], 15.961258063610, 1e-11);
  EXPECT_NEAR((x.segment<3>(6) - init.x0.segment<3>(6)).norm(), 0.0, 1e-12);
}

// MODEL_SPEC §8: f(t) = eᵗ sin 5t solves ÿ − 2ẏ + 26y = 0 (y(0) = 0, ẏ(0) = 5). Successive linearization
// with the exponential update, x⁺ = x + Γ(T) A x (Γ from IntegratedExponential), is exact at any T, so
// the thesis's figs 5–8 say nothing about the rate the drone needs. Bounds: |y − f| ≤ 1e-12 (max |f| =
// 17.24) and |ẏ − f′| ≤ 1e-12 · max|f′| (max|f′| = 66.8); measured at most 7.8e-14 and 4.7e-13 (the
// rounding of ≤ 3000 steps, amplified by e^t ≤ 20).
TEST(SuccessiveLinearization, LinearOscillatorIsExactAtAnyPeriod) {
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -26, 2;
  for (double T : {0.3, 0.06, 0.03, 0.001}) {
    const Eigen::MatrixXd Gamma = IntegratedExponential(A, T);
    const long n = std::lround(3.0 / T);
    Eigen::Vector2d x(0, 5);
    double err_y = 0, err_yd = 0;
    for (long k = 1; k <= n; ++k) {
      x += Gamma * (A * x);  // A_k = A (LTI), f_k = A x_k
      const double t = static_cast<double>(k) * T;
      err_y = std::max(err_y, std::abs(x[0] - std::exp(t) * std::sin(5 * t)));
      err_yd = std::max(err_yd, std::abs(x[1] - std::exp(t) * (std::sin(5 * t) + 5 * std::cos(5 * t))));
    }
    EXPECT_LE(err_y, 1e-12) << "T = " << T;
    EXPECT_LE(err_yd, 66.8e-12) << "T = " << T;
  }
}

// One step at a perturbed, non-equilibrium hover state (AT-11's point), T = 0.02 s, against the 12-state
// ExponentialEulerStep of analysis/discretize.hpp (one 13×13 exponential). With ideal actuators the
// simulator runs that very step (this checks the plumbing: Euler/quaternion conversion, grid, hold).
// With actuator dynamics started at the command, u̇ = 0 at t_k; the 17-state Jacobian is block upper
// triangular, [[A, ∂f/∂u], [0, ∂u̇/∂u]], and F_k = [f_k; 0], so [Γ₁₇ F_k]_x = Γ₁₂ f_k: the independent
// 18×18 path must give the same x (its actuator states stay put).
TEST(SuccessiveLinearization, StepEqualsExponentialEulerStep) {
  const VehicleParams v = SpecVehicle();
  const Model<double> m(v, {});
  const Model<AutoDiff16> mad(v, {});
  const HoverTrim trim = SolveHoverTrim(m);
  InitialConditions init;
  init.x0 << 0.3, -0.2, -1.0, 0.4, -0.3, 0.2, 0.1, -0.05, 0.2, 0.3, -0.2, 0.1;
  const Vector5d u = trim.u + (Vector5d() << 10, -5, 3, 0.02, -0.01).finished();
  const Vector12<double> expected = ExponentialEulerStep(mad, init.x0, u, 0.02);
  for (bool ideal : {true, false}) {
    init.actuators = u;
    InputSchedule in = InputSchedule::Constant(u);
    const SimulationResult r = Simulate(m, init, in, WindField(), Sl(50, 0.02, 50, ideal));
    ASSERT_EQ(r.steps, 1);
    EXPECT_LE((r.final_state - expected).lpNorm<Eigen::Infinity>(), 1e-12)
        << (ideal ? "ideal: " : "actuators: ") << (r.final_state - expected).transpose();
    EXPECT_LE((r.samples.back().u_actual - u).lpNorm<Eigen::Infinity>(), 1e-12);
  }
}

// ---------------------------------------------------------------- second order on the drone
// AT-11's manoeuvre through Simulate(): halving T cuts the error by ≈ 4. Reference: DOPRI 5(4) at
// rtol = atol = 1e-12 (its error, ≲ 1e-10, is far below the SL errors, ≳ 1e-5).
TEST(SuccessiveLinearization, SecondOrderOnTheDrone) {
  for (bool ideal : {true, false}) {
    const Manoeuvre m(ideal);
    SimulationOptions ref_opt = test::TightOptions(1.0, 10);
    ref_opt.ideal_actuators = ideal;
    const SimulationResult ref = m.Run(ref_opt);
    const double e50 = MaxSampleError(m.Run(Sl(50, 1.0, 10, ideal)), ref);
    const double e100 = MaxSampleError(m.Run(Sl(100, 1.0, 10, ideal)), ref);
    const double e200 = MaxSampleError(m.Run(Sl(200, 1.0, 10, ideal)), ref);
    for (const auto& [coarse, fine] : {std::pair{e50, e100}, std::pair{e100, e200}}) {
      const double order = std::log2(coarse / fine);
      EXPECT_GE(order, 1.8) << (ideal ? "ideal" : "actuators") << ": errors " << coarse << ", " << fine;
      EXPECT_LE(order, 2.2) << (ideal ? "ideal" : "actuators") << ": errors " << coarse << ", " << fine;
    }
    EXPECT_LT(e200, 1e-3) << (ideal ? "ideal" : "actuators");
  }
}

// A time-varying wind: a (1 − cos) gust of [8, −6, 3] m/s over the 1 s run, body drag on, hover trim.
// The wind is taken at each step's midpoint; at the step start the method would be first order
// (measured: order 1.00 and a 50× larger error at 40 Hz).
TEST(SuccessiveLinearization, SecondOrderInAGust) {
  const Model<double> m(LoadVehicle(test::SourcePath("configs/vehicles/spec-example.yaml")), {});  // aero on
  const HoverTrim trim = SolveHoverTrim(m);
  InitialConditions init;
  init.x0 = trim.x;
  WindParams wp;
  GustParams gust;
  gust.duration = 1;
  gust.amplitude_N << 8, -6, 3;
  wp.gusts.push_back(gust);
  const WindField wind(wp, 1.0);
  auto run = [&](const SimulationOptions& o) {
    InputSchedule in = InputSchedule::Constant(trim.u);
    const SimulationResult r = Simulate(m, init, in, wind, o);
    EXPECT_EQ(r.status, SimStatus::kCompleted) << r.reason;
    return r;
  };
  const SimulationResult ref = run(test::TightOptions(1.0, 10));
  const double e40 = MaxSampleError(run(Sl(40, 1.0, 10)), ref), e80 = MaxSampleError(run(Sl(80, 1.0, 10)), ref);
  EXPECT_NEAR(std::log2(e40 / e80), 2.0, 0.2) << "errors " << e40 << ", " << e80;
}

// ---------------------------------------------------------------- the 17-state actuator form
// Forces off: only the actuators move. A motor lag ω̇ = (ω_cmd − ω)/τ_up is linear, and a rate-limited
// servo moves at the constant δ̇_max: both are affine, so the coupled step integrates them exactly at
// any period (here 10 Hz for the motor, T = 8 τ_up). Tolerance 1e-9 rad/s on 500 rad/s (2e-12 rel).
TEST(SuccessiveLinearization, ActuatorLagAndRateLimitAreIntegratedExactly) {
  VehicleParams v = SpecVehicle();
  for (std::string_view n : ComponentNames()) v.components.Set(n, false);
  const Model<double> m(v, {});
  InitialConditions init;
  init.actuators = Vector5d::Zero();
  InputSchedule in = InputSchedule::Constant((Vector5d() << 500, 0, 0, 1.0, 0).finished());
  SimulationOptions o = Sl(10, 0.1, 10, false);
  o.output_rate = 100;  // servo: saturated until δ = 1 − τ δ̇_max = 0.564 rad, t = 0.129 s > 0.1 s
  const SimulationResult r = Simulate(m, init, in, WindField(), o);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  EXPECT_EQ(r.steps, 1);
  ASSERT_EQ(r.samples.size(), 11u);
  for (const Sample& s : r.samples) {
    EXPECT_NEAR(s.u_actual[0], 500 * (1 - std::exp(-s.t / v.rotors[0].tau_up)), 1e-9) << s.t;
    EXPECT_NEAR(s.u_actual[3], v.tilt.rate_max * s.t, 1e-12) << s.t;
  }
}

// ---------------------------------------------------------------- step grid
// Steps never cross an input update: each 0.25 s hold interval at 10 Hz becomes ceil(2.5) = 3 equal
// steps, and at 8 Hz exactly 2 steps of 1/8 s. Output samples do not split steps: 7 Hz and 20 Hz
// logging give the same final state to rounding.
TEST(SuccessiveLinearization, StepsDivideHoldIntervalsAndIgnoreOutputTimes) {
  const Manoeuvre m;
  SimulationOptions o = Sl(10, 1.0, 4);
  o.output_rate = 7;
  const SimulationResult a = m.Run(o);
  o.output_rate = 20;
  const SimulationResult b = m.Run(o);
  EXPECT_EQ(a.steps, 12);
  EXPECT_EQ(b.steps, 12);
  EXPECT_LE((a.final_state - b.final_state).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_EQ(a.samples.size(), 8u);  // 0, 1/7, ..., 6/7 and the final state at 1 s
  EXPECT_EQ(b.samples.size(), 21u);
  EXPECT_EQ(m.Run(Sl(8, 1.0, 4)).steps, 8);
}

TEST(SuccessiveLinearization, OptionsAndNames) {
  SimulationOptions o;
  o.integrator.linearization_rate = 0;
  try {
    o.Validate();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("integrator.linearization_rate: value 0 must be > 0"), std::string::npos)
        << e.what();
  }
  EXPECT_STREQ(ToString(IntegratorType::kSuccessiveLinearization), "successive-linearization");
  for (IntegratorType t : {IntegratorType::kRk4, IntegratorType::kHeun, IntegratorType::kDopri5,
                           IntegratorType::kSuccessiveLinearization})
    EXPECT_EQ(IntegratorTypeFromName(ToString(t)), t);
  EXPECT_THROW(IntegratorTypeFromName("euler"), std::invalid_argument);
}

// ---------------------------------------------------------------- scenario key and CLI flags
TEST(SuccessiveLinearizationConfig, ScenarioKeysLoadAndRateMustBePositive) {
  const test::fs::path dir = test::Scratch();
  const std::string head = "vehicle: " + test::SourcePath("configs/vehicles/spec-example.yaml") +
                           "\nduration_s: 1\nintegrator: {type: successive-linearization, linearization_rate_hz: ";
  std::ofstream(dir / "ok.yaml") << head << "50}\n";
  const Scenario sc = LoadScenario(dir / "ok.yaml");
  EXPECT_EQ(sc.options.integrator.type, IntegratorType::kSuccessiveLinearization);
  EXPECT_EQ(sc.options.integrator.linearization_rate, 50.0);
  std::ofstream(dir / "bad.yaml") << head << "-5}\n";
  try {
    LoadScenario(dir / "bad.yaml");
    ADD_FAILURE() << "no exception";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("integrator.linearization_rate_hz"), std::string::npos) << what;
    EXPECT_NE(what.find("> 0 Hz"), std::string::npos) << what;
  }
}

TEST(SuccessiveLinearizationCli, FlagsSelectTheIntegratorAndItsRate) {
  const test::fs::path dir = test::Scratch();
  const std::string run =
      "simulate --vehicle configs/vehicles/spec-example.yaml --state=0,0,0,0,0,0,0,0,0,0,0,0 "
      "--input=0,0,0,0,0 --duration 1 --input-rate 10 --integrator successive-linearization ";
  const test::CliResult ok = test::Cli(run + "--linearization-rate 50 -q -o '" + (dir / "ok").string() + "'");
  ASSERT_EQ(ok.code, 0) << ok.err;
  const nlohmann::json summary = nlohmann::json::parse(test::Slurp(dir / "ok" / "summary.json"));
  EXPECT_EQ(summary.at("integrator"), "successive-linearization");
  EXPECT_EQ(summary.at("steps"), 50);  // 10 hold intervals of 0.1 s, 5 steps of 1/50 s each
  const test::CliResult bad = test::Cli(run + "--linearization-rate 0 -o '" + (dir / "bad").string() + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("linearization_rate"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::fs::exists(dir / "bad"));
}

// ---------------------------------------------------------------- the thesis-figure example
// examples/thesis_linearization.cpp writes MODEL_SPEC §8's table. The spec prints 2–4 significant
// digits, so each value must agree to half a unit in its last printed digit.
TEST(ThesisLinearizationExample, ErrorsMatchModelSpecTable) {
  const test::fs::path dir = test::Scratch();
  const std::string cmd = fmt::format("'{}' '{}' > '{}' 2>&1", TILTROTOR_EXAMPLE_THESIS_LINEARIZATION, dir.string(),
                                      (dir / "log.txt").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::Slurp(dir / "log.txt");
  const auto header = test::CsvHeader(dir / "errors.csv");
  const std::vector<std::string> expected_header = {"period_s",
                                                    "linearization_rate_hz",
                                                    "segments",
                                                    "tangent_max_error",
                                                    "taylor_bound",
                                                    "euler_accumulated_max_error",
                                                    "exponential_max_error"};
  ASSERT_EQ(header, expected_header);
  const auto rows = test::CsvRows(dir / "errors.csv");
  ASSERT_EQ(rows.size(), 4u);
  struct Row {
    double T, tangent, tangent_tol, bound, bound_tol, euler, euler_tol;
  };
  const Row table[] = {{0.3, 15.75, 0.005, 21.83, 0.005, 9.27, 0.005},
                       {0.06, 0.866, 0.0005, 0.873, 0.0005, 1.90, 0.005},
                       {0.03, 0.217, 0.0005, 0.218, 0.0005, 0.988, 0.0005},
                       {0.001, 2.0e-4, 0.05e-4, 2.4e-4, 0.05e-4, 0.034, 0.0005}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& r = rows[i];
    const Row& e = table[i];
    EXPECT_DOUBLE_EQ(r[0], e.T);
    EXPECT_NEAR(r[1], 1 / e.T, 1e-9);
    EXPECT_EQ(r[2], std::round(3 / e.T));
    EXPECT_NEAR(r[3], e.tangent, e.tangent_tol) << "T = " << e.T;
    EXPECT_NEAR(r[4], e.bound, e.bound_tol) << "T = " << e.T;
    EXPECT_NEAR(r[5], e.euler, e.euler_tol) << "T = " << e.T;
    EXPECT_LE(r[6], 1e-12) << "T = " << e.T;  // "exact for it at any T (error 1e-13)"
    EXPECT_LE(r[3], r[4]) << "the Taylor remainder bounds the tangent error, T = " << e.T;
  }
  // The figure data: the tangent columns restart on the true curve at every t_k = kT.
  const auto fig = test::CsvRows(dir / "thesis_fig5_8.csv");
  ASSERT_EQ(fig.size(), 30001u);  // t = 0:1e-4:3
  for (const std::size_t j : {0u, 3000u, 12345u, 30000u}) {
    const double t = fig[j][0];
    EXPECT_NEAR(t, 1e-4 * static_cast<double>(j), 1e-12);
    EXPECT_NEAR(fig[j][1], std::exp(t) * std::sin(5 * t), 1e-9);
  }
  for (std::size_t c = 2; c < 6; ++c)  // t = 0.3 s is a linearization instant of every T
    EXPECT_NEAR(fig[3000][c], fig[3000][1], 1e-9) << "column " << c;
  // The drone study: the error falls with the rate at second order (measured 1.98–2.00), with ideal
  // actuators (columns 3, 4) and with actuator dynamics (columns 5, 6).
  const auto study = test::CsvRows(dir / "drone_rate_study.csv");
  ASSERT_EQ(study.size(), 7u);
  const std::vector<std::string> study_header = {"linearization_rate_hz",
                                                 "period_s",
                                                 "steps",
                                                 "max_error",
                                                 "observed_order",
                                                 "max_error_actuators",
                                                 "observed_order_actuators",
                                                 "wall_time_per_step_us"};
  EXPECT_EQ(test::CsvHeader(dir / "drone_rate_study.csv"), study_header);
  for (std::size_t i = 1; i < study.size(); ++i) {
    EXPECT_EQ(study[i][2], study[i][0]) << "1 s at the rate: steps = rate";
    for (std::size_t c : {3u, 5u}) {
      EXPECT_LT(study[i][c], study[i - 1][c]) << "rate " << study[i][0] << ", column " << c;
      EXPECT_NEAR(study[i][c + 1], 2.0, 0.2) << "observed order at " << study[i][0] << " Hz, column " << c + 1;
    }
  }
}

}  // namespace
}  // namespace tiltrotor
