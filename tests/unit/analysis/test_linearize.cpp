// SPDX-License-Identifier: GPL-3.0-or-later
// Linearization with names: the hover blocks of MODEL_SPEC §6 entry by entry, the named outputs in
// closed form, AD against central differences at random points (12- and 17-state forms), and the
// relation between the actuator form and the Euler form at the hover trim.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "../test_support.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/actuators.hpp"

namespace tiltrotor {
namespace {

using test::SpecVehicle;

constexpr double kG = 9.80665;

/// |a − e| ≤ tol (1 + |e|) for every entry, reporting the first few offenders by name.
void ExpectMatrixNear(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, double tol, const char* what) {
  ASSERT_EQ(actual.rows(), expected.rows()) << what;
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  int reported = 0;
  for (Eigen::Index i = 0; i < actual.rows(); ++i)
    for (Eigen::Index j = 0; j < actual.cols(); ++j)
      if (!(std::abs(actual(i, j) - expected(i, j)) <= tol * (1 + std::abs(expected(i, j)))) && reported++ < 10)
        ADD_FAILURE() << what << "(" << i << "," << j << ") = " << actual(i, j) << ", expected " << expected(i, j);
}

/// The spec vehicle at its level hover trim with heading ψ = 0.7 rad away from the origin.
struct Hover {
  VehicleParams v = SpecVehicle();
  Model<double> m{v, {}};
  double psi = 0.7;
  HoverTrim trim = SolveHoverTrim(m, psi, Eigen::Vector3d(3, -2, -10));
};

/// Rotor spin angular momentum Σ σ_i I_r,i ω_i n_i (MODEL_SPEC §3.4), from the parameters.
Eigen::Vector3d RotorMomentumFromParams(const VehicleParams& v, const Vector5d& u) {
  Eigen::Vector3d H = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d n = i < 2 ? Eigen::Vector3d(std::sin(u[3 + i]), 0, -std::cos(u[3 + i])) : Eigen::Vector3d(0, 0, -1);
    H += v.rotors[i].sigma * v.rotors[i].inertia * u[i] * n;
  }
  return H;
}

TEST(LinearizeHover, ABlocksMatchModelSpecSection6EntryByEntry) {
  const Hover h;
  const LinearModel lm = LinearizeEuler(Model<AutoDiff16>(h.v, {}), h.trim.x, h.trim.u);
  // §6: Ṗ = Rz(ψ)V, V̇_x = −gθ, V̇_y = +gφ, Φ̇ = Ω, Ω̇ = J⁻¹[H_r]×Ω; every other entry is zero at hover
  // (V = Ω = 0, aero off: the thrust does not depend on the state).
  const Eigen::Vector3d H = RotorMomentumFromParams(h.v, h.trim.u);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12);
  A.block<3, 3>(0, 3) = Eigen::AngleAxisd(h.psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  A(3, 7) = -kG;
  A(4, 6) = kG;
  A.block<3, 3>(6, 9).setIdentity();
  A.block<3, 3>(9, 9) = h.v.inertia.inverse() * Skew<double>(H);
  // AD is exact: the entries differ from the closed forms by rounding only (|A| ≤ 10, a few ulp).
  ExpectMatrixNear(lm.A, A, 1e-14, "A");
  EXPECT_LE(lm.f0.lpNorm<Eigen::Infinity>(), 1e-12);
  // The gyroscopic block has eigenvalues 0 and ±0.54i (quoted to two digits in MODEL_SPEC §6).
  const Eigen::EigenSolver<Eigen::Matrix3d> es(lm.A.block<3, 3>(9, 9));
  std::vector<double> im;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(es.eigenvalues()[i].real(), 0.0, 1e-14);
    im.push_back(es.eigenvalues()[i].imag());
  }
  std::sort(im.begin(), im.end());
  EXPECT_NEAR(im[0], -0.54, 0.005);
  EXPECT_NEAR(im[1], 0.0, 1e-14);
  EXPECT_NEAR(im[2], 0.54, 0.005);
  RecordProperty("gyro_eigenvalue_imag", fmt::format("{:.6g}", im[2]));
}

TEST(LinearizeHover, BMatchesVirtualInputChainOfModelSpecSection6) {
  const Hover h;
  const LinearModel lm = LinearizeEuler(Model<AutoDiff16>(h.v, {}), h.trim.x, h.trim.u);
  // §6: ∂[Fx, Fz, Mx, My, Mz]/∂u = B5 · ∂v/∂u, with ∂(X, Z)/∂(ω, δ) = [[2k_Tω sδ, T cδ], [2k_Tω cδ, −T sδ]]
  // per front rotor and ∂T_b/∂ω_b = 2k_T,b ω_b; B = [0; ∂F/∂u / m; 0; J⁻¹ ∂M/∂u] (Fy ≡ 0).
  const Vector5d& u = h.trim.u;
  Eigen::Matrix<double, 5, 5> dv_du = Eigen::Matrix<double, 5, 5>::Zero();  // rows X_l Z_l X_r Z_r T_b
  for (int j = 0; j < 2; ++j) {
    const double kT = h.v.rotors[j].k_T, w = u[j], d = u[3 + j], T = kT * w * w;
    dv_du(2 * j, j) = 2 * kT * w * std::sin(d);
    dv_du(2 * j, 3 + j) = T * std::cos(d);
    dv_du(2 * j + 1, j) = 2 * kT * w * std::cos(d);
    dv_du(2 * j + 1, 3 + j) = -T * std::sin(d);
  }
  dv_du(4, 2) = 2 * h.v.rotors[2].k_T * u[2];
  const Eigen::Matrix<double, 5, 5> W = VirtualInputMatrix(h.v) * dv_du;  // rows Fx Fz Mx My Mz
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(12, 5);
  B.row(3) = W.row(0) / h.v.mass;
  B.row(5) = W.row(1) / h.v.mass;
  B.bottomRows<3>() = h.v.inertia.inverse() * W.bottomRows<3>();
  ExpectMatrixNear(lm.B, B, 1e-13, "B");
  // The default output set is the state: C = I, D = 0, named and united like the states.
  ExpectMatrixNear(lm.C, Eigen::MatrixXd::Identity(12, 12), 0, "C");
  ExpectMatrixNear(lm.D, Eigen::MatrixXd::Zero(12, 5), 0, "D");
  const std::vector<std::string> units{"m", "m", "m", "m/s", "m/s", "m/s", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s"};
  EXPECT_EQ(lm.state_units, units);
  EXPECT_EQ(lm.output_units, units);
  EXPECT_EQ(lm.state_names, lm.output_names);
  EXPECT_EQ(lm.state_names, std::vector<std::string>(StateNames().begin(), StateNames().end()));
  EXPECT_EQ(lm.input_names, (std::vector<std::string>{"omega_l", "omega_r", "omega_b", "delta_l", "delta_r"}));
  EXPECT_EQ(lm.input_units, (std::vector<std::string>{"rad/s", "rad/s", "rad/s", "rad", "rad"}));
  EXPECT_EQ(lm.x0, Eigen::VectorXd(h.trim.x));
  EXPECT_EQ(lm.u0, Eigen::VectorXd(h.trim.u));
}

TEST(LinearizeOutputs, NamedOutputsMatchClosedFormsAtHover) {
  const Hover h;
  const std::vector<std::string> sets{"altitude", "velocity_N", "airspeed_B", "euler", "rates", "specific_force_B"};
  const LinearModel lm = LinearizeEuler(Model<AutoDiff16>(h.v, {}), h.trim.x, h.trim.u, sets);
  EXPECT_EQ(lm.output_names,
            (std::vector<std::string>{"h", "v_NB_x_N", "v_NB_y_N", "v_NB_z_N", "v_WB_x_B", "v_WB_y_B", "v_WB_z_B", "phi",
                                      "theta", "psi", "p", "q", "r", "specific_force_x_B", "specific_force_y_B",
                                      "specific_force_z_B"}));
  EXPECT_EQ(lm.output_units,
            (std::vector<std::string>{"m", "m/s", "m/s", "m/s", "m/s", "m/s", "m/s", "rad", "rad", "rad", "rad/s",
                                      "rad/s", "rad/s", "m/s^2", "m/s^2", "m/s^2"}));
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(16, 12), D = Eigen::MatrixXd::Zero(16, 5);
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(16);
  C(0, 2) = -1;  // h = h_origin − z
  y0[0] = 10;
  C.block<3, 3>(1, 3) = Eigen::AngleAxisd(h.psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // R V, φ = θ = 0
  C.block<3, 3>(4, 3).setIdentity();                                                           // V − Rᵀw, w = 0
  C.block<3, 3>(7, 6).setIdentity();
  y0[9] = h.psi;
  C.block<3, 3>(10, 9).setIdentity();
  // Accelerometer at hover: (F − F_g)/m = thrust/m, independent of the state; it reads −g along z_B.
  D.bottomRows<3>() = LinearizeEuler(Model<AutoDiff16>(h.v, {}), h.trim.x, h.trim.u).B.middleRows<3>(3);
  y0[15] = -kG;
  ExpectMatrixNear(lm.C, C, 1e-14, "C");  // (m g Rᵀe_z)/m − g Rᵀe_z: a few ulp of g
  ExpectMatrixNear(lm.D, D, 1e-15, "D");
  ExpectMatrixNear(lm.y0, y0, 1e-13, "y0");
}

/// A vehicle with every component on (aero drag, H-force) so that all terms are exercised.
VehicleParams FullVehicle() {
  VehicleParams v = SpecVehicle();
  v.components.Set("aero_drag", true);
  v.components.Set("rotor_h_force", true);
  for (RotorParams& r : v.rotors) r.k_drag = 8e-5;
  return v;
}

struct RandomPoint {
  Vector12<double> x;
  Vector5d u, cmd;
  Eigen::Vector3d wind;
};

/// A random point away from the kinks: |θ| < 0.6, rotor speeds 400–900 rad/s, tilts −0.1–0.7 rad, commands
/// 5–80 rad/s and 0.05–0.8 rad away from the actual positions (tilt rates up to 8 rad/s: some beyond the
/// 4.36 rad/s limit), inside the actuator ranges.
RandomPoint MakeRandomPoint(std::mt19937& rng, const TiltServoParams& tilt) {
  std::uniform_real_distribution<double> U(-1, 1), W(400, 900), E(5, 80), DE(0.05, 0.8);
  RandomPoint p;
  for (int i = 0; i < 12; ++i) p.x[i] = U(rng) * (i < 3 ? 20 : i < 6 ? 4 : i < 9 ? 0.6 : 1.5);
  for (int i = 0; i < 3; ++i) p.u[i] = W(rng);
  for (int j = 3; j < 5; ++j) p.u[j] = 0.3 + 0.4 * U(rng);
  for (int i = 0; i < 5; ++i) {
    const double offset = i < 3 ? E(rng) : DE(rng);
    p.cmd[i] = p.u[i] + (U(rng) < 0 ? -offset : offset);
    if (i >= 3 && p.cmd[i] < tilt.delta_min) p.cmd[i] = p.u[i] + offset;  // stay inside the servo range
  }
  for (int i = 0; i < 3; ++i) p.wind[i] = 3 * U(rng);
  return p;
}

/// Central difference of g along direction j with step h: (g(+h) − g(−h)) / 2h.
template <typename F> Eigen::VectorXd CentralDifference(const F& g, const Eigen::VectorXd& z, Eigen::Index j, double h) {
  Eigen::VectorXd zp = z, zm = z;
  zp[j] += h;
  zm[j] -= h;
  return (g(zp) - g(zm)) / (2 * h);
}

// f is smooth away from the kinks; central differences have O(h²) truncation and O(eps|f|/h)
// rounding error, so with h = 1e-6 max(1, |z_j|) they agree with the exact Jacobian to ≈ 1e-8
// relative. 1e-6 (1 + |J|) leaves a 100× margin and still catches any wrong term (≥ 1e-3 here).
constexpr double kFdTol = 1e-6;

TEST(LinearizeEuler, JacobiansAndOutputsMatchCentralDifferencesAtRandomPoints) {
  const VehicleParams v = FullVehicle();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  const std::vector<std::string> sets{"state", "altitude", "velocity_N", "airspeed_B", "specific_force_B"};
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const RandomPoint p = MakeRandomPoint(rng, v.tilt);
    const LinearModel lm = LinearizeEuler(ma, p.x, p.u, sets, p.wind);
    auto fy = [&](const Eigen::VectorXd& z) {  // z = [x; u] → [f; y]
      const Vector12<double> x = z.head<12>();
      const Vector5d u = z.tail<5>();
      Eigen::VectorXd out(12 + lm.C.rows());
      out << md.EulerDerivative(x, u, Vector5d::Zero(), p.wind),
          EvaluateOutputs(md, LinearForm::kEuler, x, u, Vector5d::Zero(), sets, p.wind);
      return out;
    };
    Eigen::VectorXd z(17);
    z << p.x, p.u;
    const Eigen::VectorXd value = fy(z);
    ExpectMatrixNear(lm.f0, value.head<12>(), 1e-15, "f0");
    ExpectMatrixNear(lm.y0, value.tail(lm.C.rows()), 1e-15, "y0");
    Eigen::MatrixXd fd(value.size(), 17);
    for (int j = 0; j < 17; ++j) fd.col(j) = CentralDifference(fy, z, j, 1e-6 * std::max(1.0, std::abs(z[j])));
    ExpectMatrixNear(lm.A, fd.topLeftCorner(12, 12), kFdTol, "A");
    ExpectMatrixNear(lm.B, fd.topRightCorner(12, 5), kFdTol, "B");
    ExpectMatrixNear(lm.C, fd.bottomLeftCorner(lm.C.rows(), 12), kFdTol, "C");
    ExpectMatrixNear(lm.D, fd.bottomRightCorner(lm.C.rows(), 5), kFdTol, "D");
  }
}

TEST(LinearizeActuator, JacobiansMatchCentralDifferencesAtRandomPoints) {
  const VehicleParams v = FullVehicle();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  const std::vector<std::string> sets{"state", "airspeed_B", "specific_force_B"};
  std::mt19937 rng(5);
  int spin_up = 0, spin_down = 0, rate_limited = 0, rate_linear = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const RandomPoint p = MakeRandomPoint(rng, v.tilt);
    for (int i = 0; i < 3; ++i) (p.cmd[i] > p.u[i] ? spin_up : spin_down)++;
    for (int j = 3; j < 5; ++j) (std::abs(p.cmd[j] - p.u[j]) / v.tilt.tau > v.tilt.rate_max ? rate_limited : rate_linear)++;
    const LinearModel lm = LinearizeActuator(ma, p.x, p.u, p.cmd, sets, p.wind);
    auto fy = [&](const Eigen::VectorXd& z) {  // z = [x; u; cmd] → [f; u̇; y], with the simulator's actuator law
      const Vector12<double> x = z.head<12>();
      const Vector5d u = z.segment<5>(12), cmd = z.tail<5>();
      const Vector5d ud = md.actuators().Rates<double>(u, cmd);
      Eigen::VectorXd out(17 + lm.C.rows());
      out << md.EulerDerivative(x, u, ud, p.wind), ud, EvaluateOutputs(md, LinearForm::kActuator, x, u, ud, sets, p.wind);
      return out;
    };
    Eigen::VectorXd z(22);
    z << p.x, p.u, p.cmd;
    const Eigen::VectorXd value = fy(z);
    ExpectMatrixNear(lm.f0, value.head<17>(), 1e-15, "f0");
    ExpectMatrixNear(lm.y0, value.tail(lm.C.rows()), 1e-15, "y0");
    Eigen::MatrixXd fd(value.size(), 22);
    for (int j = 0; j < 22; ++j) fd.col(j) = CentralDifference(fy, z, j, 1e-6 * std::max(1.0, std::abs(z[j])));
    ExpectMatrixNear(lm.A, fd.topLeftCorner(17, 17), kFdTol, "A");
    ExpectMatrixNear(lm.B, fd.topRightCorner(17, 5), kFdTol, "B");
    ExpectMatrixNear(lm.C, fd.bottomLeftCorner(lm.C.rows(), 17), kFdTol, "C");
    ExpectMatrixNear(lm.D, fd.bottomRightCorner(lm.C.rows(), 5), kFdTol, "D");
  }
  // Every branch of the actuator law was exercised.
  EXPECT_GT(spin_up, 0);
  EXPECT_GT(spin_down, 0);
  EXPECT_GT(rate_limited, 0);
  EXPECT_GT(rate_linear, 0);
}

TEST(LinearizeActuator, HoverBlocksRelateToEulerFormAndUseSmallSignalBranch) {
  const Hover h;
  const VehicleParams& v = h.v;
  const Vector5d& u = h.trim.u;
  const LinearModel e = LinearizeEuler(Model<AutoDiff16>(v, {}), h.trim.x, u);
  const LinearModel a = LinearizeActuator(Model<AutoDiff16>(v, {}), h.trim.x, u, u);
  ASSERT_EQ(a.A.rows(), 17);
  ASSERT_EQ(a.B.cols(), 5);
  EXPECT_LE(a.f0.lpNorm<Eigen::Infinity>(), 1e-12);
  // With u̇ = 0 at the equilibrium the rigid-body block is the Euler form's A (the same arithmetic).
  ExpectMatrixNear(a.A.topLeftCorner(12, 12), e.A, 1e-15, "A17 top-left");
  // Actuator rows: u̇ = (cmd − u)/τ with the small-signal branch (τ_down for the motors at cmd = ω).
  Eigen::VectorXd inv_tau(5);
  inv_tau << 1 / v.rotors[0].tau_down, 1 / v.rotors[1].tau_down, 1 / v.rotors[2].tau_down, 1 / v.tilt.tau,
      1 / v.tilt.tau;
  ExpectMatrixNear(a.A.bottomLeftCorner(5, 12), Eigen::MatrixXd::Zero(5, 12), 0, "A17 actuator/state");
  ExpectMatrixNear(a.A.bottomRightCorner(5, 5), Eigen::MatrixXd((-inv_tau).asDiagonal()), 1e-15, "A17 actuator block");
  ExpectMatrixNear(a.B.bottomRows(5), Eigen::MatrixXd(inv_tau.asDiagonal()), 1e-15, "B17 actuator block");
  // The gyroscopic spin-up and tilt-rate terms of (R4) enter through u̇ = (cmd − u)/τ: the rigid-body
  // rows of B17 are J⁻¹ ∂M_gyro/∂u̇ · diag(1/τ), with ∂M/∂ω̇_i = −σ_i I_r,i n_i and
  // ∂M/∂δ̇_j = −σ_j I_r,j ω_j [cδ_j, 0, sδ_j]; they cancel against the same term in A17's coupling block.
  Eigen::MatrixXd B_top = Eigen::MatrixXd::Zero(12, 5);
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = v.rotors[i];
    const Eigen::Vector3d n = i < 2 ? Eigen::Vector3d(std::sin(u[3 + i]), 0, -std::cos(u[3 + i])) : Eigen::Vector3d(0, 0, -1);
    B_top.block<3, 1>(9, i) = v.inertia.inverse() * (-r.sigma * r.inertia * n) * inv_tau[i];
    if (i < 2)
      B_top.block<3, 1>(9, 3 + i) = v.inertia.inverse() *
                                    (-r.sigma * r.inertia * u[i] * Eigen::Vector3d(std::cos(u[3 + i]), 0, std::sin(u[3 + i]))) *
                                    inv_tau[3 + i];
  }
  ExpectMatrixNear(a.B.topRows(12), B_top, 1e-14, "B17 rigid-body rows");
  ExpectMatrixNear(a.A.topRightCorner(12, 5) + a.B.topRows(12), e.B, 1e-14, "A17 coupling + B17 = B12");
  // Names: the actual positions are states, the commands are the inputs.
  EXPECT_EQ(a.state_names.size(), 17u);
  EXPECT_EQ(a.state_names[12], "omega_l");
  EXPECT_EQ(a.state_names[16], "delta_r");
  EXPECT_EQ(a.state_units[12], "rad/s");
  EXPECT_EQ(a.state_units[16], "rad");
  EXPECT_EQ(a.input_names,
            (std::vector<std::string>{"cmd_omega_l", "cmd_omega_r", "cmd_omega_b", "cmd_delta_l", "cmd_delta_r"}));
  ExpectMatrixNear(a.C, Eigen::MatrixXd::Identity(17, 17), 0, "C17");
  EXPECT_EQ(a.output_names, a.state_names);

  // Without the gyroscopic component u̇ does not enter f: the coupling block is exactly B12 and B17 = [0; diag(1/τ)].
  VehicleParams ng = v;
  ng.components.Set("rotor_gyroscopic", false);
  const LinearModel e0 = LinearizeEuler(Model<AutoDiff16>(ng, {}), h.trim.x, u);
  const LinearModel a0 = LinearizeActuator(Model<AutoDiff16>(ng, {}), h.trim.x, u, u);
  ExpectMatrixNear(a0.A.topRightCorner(12, 5), e0.B, 0, "A17 coupling without gyro");
  ExpectMatrixNear(a0.B.topRows(12), Eigen::MatrixXd::Zero(12, 5), 0, "B17 rigid-body rows without gyro");
}

TEST(LinearizeErrors, BadOutputsPointsAndCommandsAreRejectedWithTheirValues) {
  const Hover h;
  const Model<AutoDiff16> m17(h.v, {});
  const Model<AutoDiff16> m22(h.v, {});
  auto message = [](const auto& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no std::invalid_argument");
  };
  EXPECT_NE(message([&] { LinearizeEuler(m17, h.trim.x, h.trim.u, {"state", "airspeed"}); })
                .find("unknown output set 'airspeed'; valid sets are state, altitude"),
            std::string::npos);
  EXPECT_NE(message([&] { LinearizeEuler(m17, h.trim.x, h.trim.u, {"euler", "euler"}); }).find("'euler' is listed twice"),
            std::string::npos);
  Vector12<double> x = h.trim.x;
  x[7] = std::numbers::pi / 2;  // θ = 90°: W(Φ) is singular
  EXPECT_NE(message([&] { LinearizeEuler(m17, x, h.trim.u); }).find("rad of +-90 deg, where the Euler rate matrix W"),
            std::string::npos);
  EXPECT_NE(message([&] { LinearizeActuator(m22, x, h.trim.u, h.trim.u); }).find("W of (K2) is singular"),
            std::string::npos);
  x[7] = std::nan("");
  EXPECT_NE(message([&] { LinearizeEuler(m17, x, h.trim.u); }).find("x0 = ["), std::string::npos);
  Vector5d cmd = h.trim.u;
  cmd[0] = 1600;  // beyond omega_max = 1500 rad/s
  EXPECT_NE(message([&] { LinearizeActuator(m22, h.trim.x, h.trim.u, cmd); })
                .find("cmd0 omega_l = 1600 is outside the actuator range [0, 1500]"),
            std::string::npos);
}

}  // namespace
}  // namespace tiltrotor
