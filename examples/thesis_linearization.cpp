// SPDX-License-Identifier: GPL-3.0-or-later
// The thesis's figures 5–8 redone as data (Pessoa 2017, [63]–[67]; MODEL_SPEC §8), the error table of
// MODEL_SPEC §8, and the drone study: how the error of the successive-linearization simulator falls
// with its rate.
//
//   thesis_linearization DIR [VEHICLE.yaml]
//
// writes DIR/thesis_fig5_8.csv, DIR/errors.csv and DIR/drone_rate_study.csv (the vehicle defaults to
// the MODEL_SPEC §2 example, aero off as in §11). Plots: /usr/bin/python3
// scripts/plot_thesis_linearization.py DIR. Discussion and numbers: docs/successive-linearization.md.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <vector>

#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/io/output.hpp"
#include "tiltrotor/sim/simulator.hpp"

namespace fs = std::filesystem;
using namespace tiltrotor;

namespace {

// ---- the thesis's example [63]: f(t) = eᵗ sin 5t on [0, 3] s ----------------------------------------

double F(double t) { return std::exp(t) * std::sin(5 * t); }
/// f′(t) = eᵗ (sin 5t + 5 cos 5t).
double Fd(double t) { return std::exp(t) * (std::sin(5 * t) + 5 * std::cos(5 * t)); }
/// f″(t) = eᵗ (−24 sin 5t + 10 cos 5t).
double Fdd(double t) { return std::exp(t) * (-24 * std::sin(5 * t) + 10 * std::cos(5 * t)); }

/// Linearization periods of figs 5–8: 3.33, 16.67 and 33.33 Hz, and 1 kHz for the continuous limit.
constexpr std::array<double, 4> kPeriods{0.3, 0.06, 0.03, 0.001};
/// Plot grid t_j = j·dt (the figures' resolution; the maxima below are over this grid).
constexpr double kGridDt = 1e-4;
constexpr long kGridN = 30000;  // 3 s

struct ScalarErrors {
  double tangent = 0;  ///< max |f(t_k) + f′(t_k)(t − t_k) − f(t)| (tangent restarted at each t_k, [65]–[67])
  double taylor = 0;   ///< ½ max|f″| T² (Taylor remainder bound of the tangent)
  double euler = 0;    ///< max |y(t) − f(t)|, y the tangents chained without restart (y_{k+1} = y_k + T f′(t_k))
  double exponential = 0;  ///< max |y_k − f(t_k)| of x⁺ = x + Γ(T) A x on ÿ − 2ẏ + 26y = 0 (exact method)
};

/// Fills column p + 2 of `fig` with the tangent approximation of period kPeriods[p] and returns the errors.
ScalarErrors ScalarStudy(std::size_t p, std::vector<std::array<double, 6>>& fig) {
  const double T = kPeriods[p];
  const long per = std::lround(T / kGridDt);  // grid points per period
  ScalarErrors e;
  double y_k = 0;      // the accumulated Euler value at t_k
  double max_fdd = 0;  // max |f″| over the grid so far
  for (long j = 0; j <= kGridN; ++j) {
    const long k = j / per;
    const double t = static_cast<double>(j) * kGridDt, t_k = static_cast<double>(k * per) * kGridDt;
    if (j > 0 && j % per == 0) y_k += T * Fd(t_k - T);  // chain the previous segment's tangent
    const double tangent = F(t_k) + Fd(t_k) * (t - t_k);
    fig[static_cast<std::size_t>(j)][p + 2] = tangent;
    e.tangent = std::max(e.tangent, std::abs(tangent - F(t)));
    e.euler = std::max(e.euler, std::abs(y_k + Fd(t_k) * (t - t_k) - F(t)));
    max_fdd = std::max(max_fdd, std::abs(Fdd(t)));
  }
  e.taylor = 0.5 * max_fdd * T * T;
  // Successive linearization with the exponential update. The system is LTI, so the Jacobian A_k = A
  // and Γ are the same at every t_k; f_k = A x_k.
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -26, 2;
  const Eigen::MatrixXd Gamma = IntegratedExponential(A, T);
  Eigen::VectorXd x(2);
  x << 0, 5;  // y(0) = 0, ẏ(0) = 5
  for (long k = 1; k * per <= kGridN; ++k) {
    x += Gamma * (A * x);
    e.exponential = std::max(e.exponential, std::abs(x[0] - F(static_cast<double>(k) * T)));
  }
  return e;
}

void WriteScalarStudy(const fs::path& dir) {
  std::vector<std::array<double, 6>> fig(kGridN + 1);
  for (long j = 0; j <= kGridN; ++j) {
    const double t = static_cast<double>(j) * kGridDt;
    fig[static_cast<std::size_t>(j)][0] = t;
    fig[static_cast<std::size_t>(j)][1] = F(t);
  }
  std::array<ScalarErrors, kPeriods.size()> errors;
  for (std::size_t p = 0; p < kPeriods.size(); ++p) errors[p] = ScalarStudy(p, fig);
  WriteFileAtomic(dir / "thesis_fig5_8.csv", [&](std::ostream& out) {
    out << "t_s,f,tangent_T0.3s,tangent_T0.06s,tangent_T0.03s,tangent_T0.001s\n";
    for (const auto& r : fig)
      out << fmt::format("{:.4f},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", r[0], r[1], r[2], r[3], r[4], r[5]);
  });
  WriteFileAtomic(dir / "errors.csv", [&](std::ostream& out) {
    out << "period_s,linearization_rate_hz,segments,tangent_max_error,taylor_bound,euler_accumulated_max_error,"
           "exponential_max_error\n";
    for (std::size_t p = 0; p < kPeriods.size(); ++p) {
      const ScalarErrors& e = errors[p];
      out << fmt::format("{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g}\n", kPeriods[p], 1 / kPeriods[p],
                         std::lround(3 / kPeriods[p]), e.tangent, e.taylor, e.euler, e.exponential);
    }
  });
  for (std::size_t p = 0; p < kPeriods.size(); ++p)
    std::cout << fmt::format(
        "T = {:5} s ({:7.2f} Hz): tangent {:.4g}, ½max|f''|T² {:.4g}, accumulated Euler {:.4g}, "
        "exponential update {:.2g}\n",
        kPeriods[p], 1 / kPeriods[p], errors[p].tangent, errors[p].taylor, errors[p].euler, errors[p].exponential);
}

// ---- the drone: MODEL_SPEC AT-11's manoeuvre -----------------------------------------------------

/// Largest ‖x − x_ref‖∞ over the logged samples (both runs log at the same 10 Hz grid).
double MaxSampleError(const SimulationResult& r, const SimulationResult& ref) {
  if (r.status != SimStatus::kCompleted || r.samples.size() != ref.samples.size())
    throw std::runtime_error(fmt::format("drone study: run ended early ({}): {}", ToString(r.status), r.reason));
  double e = 0;
  for (std::size_t k = 0; k < r.samples.size(); ++k)
    e = std::max(e, (r.samples[k].x - ref.samples[k].x).lpNorm<Eigen::Infinity>());
  return e;
}

void WriteDroneStudy(const fs::path& dir, const fs::path& vehicle_file) {
  VehicleParams vehicle = LoadVehicle(vehicle_file);
  vehicle.components.Set("aero_drag", false);  // MODEL_SPEC §11: aero off unless stated
  const Model<double> model(vehicle, {});
  const HoverTrim trim = SolveHoverTrim(model);
  InputVector<double> u = trim.u;  // ω_l × 1.02, δ_l + 0.1, Ω₀ = [0.3, −0.2, 0.5], 1 s
  u[0] *= 1.02;
  u[3] += 0.1;
  InitialConditions init;
  init.x0 = trim.x;
  init.x0.tail<3>() << 0.3, -0.2, 0.5;

  SimulationOptions base;
  base.duration = 1;
  base.input_rate = 10;  // a constant command: every rate below is a multiple, so T = 1/rate exactly
  base.output_rate = 10;
  auto run = [&](const SimulationOptions& o, bool ideal) {
    InputSchedule in = InputSchedule::Constant(u);
    InitialConditions ic = init;
    if (!ideal) ic.actuators = trim.u;  // the actuators lag from the trim towards the command
    SimulationOptions oi = o;
    oi.ideal_actuators = ideal;
    return Simulate(model, ic, in, WindField(), oi);
  };
  SimulationOptions dopri = base;
  dopri.integrator.type = IntegratorType::kDopri5;
  dopri.integrator.rtol = dopri.integrator.atol = 1e-12;
  const std::array<SimulationResult, 2> ref{run(dopri, true), run(dopri, false)};

  struct Row {
    double rate, error[2], order[2], us_per_step;
    long steps;
  };
  std::vector<Row> rows;
  for (double rate : {10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
    SimulationOptions o = base;
    o.integrator.type = IntegratorType::kSuccessiveLinearization;
    o.integrator.linearization_rate = rate;
    constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
    Row row{rate, {}, {kNan, kNan}, 0, 0};
    for (int a = 0; a < 2; ++a) {
      const SimulationResult r = run(o, a == 0);
      row.error[a] = MaxSampleError(r, ref[static_cast<std::size_t>(a)]);
      if (!rows.empty())
        row.order[a] = std::log(rows.back().error[a] / row.error[a]) / std::log(rate / rows.back().rate);
      if (a == 0) {
        row.steps = r.steps;
        row.us_per_step = 1e6 * r.wall_time_s / static_cast<double>(r.steps);
      }
    }
    rows.push_back(row);
  }
  WriteFileAtomic(dir / "drone_rate_study.csv", [&](std::ostream& out) {
    out << "linearization_rate_hz,period_s,steps,max_error,observed_order,max_error_actuators,"
           "observed_order_actuators,wall_time_per_step_us\n";
    for (const Row& r : rows)
      out << fmt::format("{},{},{},{:.6e},{:.4f},{:.6e},{:.4f},{:.3f}\n", r.rate, 1 / r.rate, r.steps, r.error[0],
                         r.order[0], r.error[1], r.order[1], r.us_per_step);
  });
  std::cout << "drone, AT-11 manoeuvre, max |x - x_DOPRI|_inf over the 10 Hz samples:\n";
  for (const Row& r : rows)
    std::cout << fmt::format(
        "  {:6} Hz: ideal {:.3e} (order {:.2f}), actuator dynamics {:.3e} (order {:.2f}), "
        "{:.2f} us/step\n",
        r.rate, r.error[0], r.order[0], r.error[1], r.order[1], r.us_per_step);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: thesis_linearization DIR [VEHICLE.yaml]\n";
    return 2;
  }
  try {
    const fs::path dir = argv[1];
    fs::create_directories(dir);
    WriteScalarStudy(dir);
    WriteDroneStudy(
        dir, argc == 3 ? fs::path(argv[2]) : fs::path(TILTROTOR_SOURCE_DIR) / "configs/vehicles/spec-example.yaml");
    std::cout << fmt::format("wrote {0}/thesis_fig5_8.csv, {0}/errors.csv and {0}/drone_rate_study.csv\n",
                             dir.string());
  } catch (const ConfigError& e) {  // a bad vehicle file
    std::cerr << "thesis_linearization: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "thesis_linearization: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
