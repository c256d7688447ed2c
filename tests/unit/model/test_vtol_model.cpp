// SPDX-License-Identifier: GPL-3.0-or-later
// The full tt1-vtol model (VTOL_SPEC §7: every component on, wing and propellers included, seven
// inputs): AutoDiff Jacobians (Linearize, LinearizeEuler, LinearizeActuator, 12×19 and 19-state forms,
// two AD passes of 16 directions) against central differences of the double model at random points
// away from the kinks; the cone kink of hover in a pure crosswind (one-sided differences) and
// V_a → 0; double vs AutoDiff values; and that the actuator layout does not change the physics (a
// five-input and a seven-input vehicle with the elevons at zero and the wing off).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "../test_support.hpp"
#include "scalar_agreement.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/actuators.hpp"
#include "tiltrotor/model/wing.hpp"

namespace tiltrotor {
namespace {

using test::SourcePath;
constexpr double kPi = std::numbers::pi;

VehicleParams Tt1Vtol() { return LoadVehicle(SourcePath("configs/vehicles/tt1-vtol.yaml")); }

/// tt1-vtol with every component on, the rotor H-force included (k_drag from the file), so that the
/// Jacobian tests see all of them.
VehicleParams FullVtol() {
  VehicleParams v = Tt1Vtol();
  v.components.Set("rotor_h_force", true);
  return v;
}

InputVector<double> Zero7() { return InputVector<double>::Zero(7); }

struct Point {
  Vector12<double> x;
  InputVector<double> u, cmd;
  Eigen::Vector3d wind;
};

/// A random point of the flight envelope away from every kink the model has (VTOL_SPEC §3, §4,
/// MODEL_SPEC §3.5): the wing's cone V_xz = 0 (V_xz ≥ 1 m/s), |η| at 0 (|η| ≥ 0.03 rad), the
/// propeller's V_+ and max(0, ·) clips (|V_ax| ≥ 0.5 m/s and T, Q well above 0 — J ≤ 0.6 here), the
/// body drag's |u_j| u_j and its skin-friction branch at Re = 5e5 and √|t| at |t| = 0 (each air-relative
/// body component ≥ 0.5 m/s, the speed ≤ 14 m/s), the motor lag's τ_up/τ_down switch at cmd = ω
/// (|cmd − ω| ≥ 5 rad/s) and the servo rate limits (|cmd − δ| ≤ 0.3 rad < τ·rate_max, also for η).
/// With `cruise`, the air-relative velocity is that of forward flight with attached flow on the wing
/// (u_a 6–13 m/s, α between −8° and 10°, sideslip up to ±15°), where the elevons act; otherwise the
/// air comes from any direction (hover, backward flight, descent, crosswind, post-stall).
Point RandomPoint(std::mt19937& rng, const Model<double>& m, bool cruise = false) {
  std::uniform_real_distribution<double> U(-1, 1);
  for (;;) {
    Point p;
    p.x << 30 * U(rng), 30 * U(rng), -100 + 30 * U(rng), 8 * U(rng), 8 * U(rng), 8 * U(rng), 1.0 * U(rng),
        1.0 * U(rng), kPi * U(rng), 2 * U(rng), 2 * U(rng), 2 * U(rng);
    p.wind << 4 * U(rng), 4 * U(rng), U(rng);
    if (cruise) {
      const double ua = 9.5 + 3.5 * U(rng), alpha = (1 + 9 * U(rng)) * kPi / 180, beta = 15 * U(rng) * kPi / 180;
      const Eigen::Vector3d va(ua, ua * std::tan(beta), ua * std::tan(alpha));
      p.x.segment<3>(3) = va + RotationFromEuler(p.x[6], p.x[7], p.x[8]).transpose() * p.wind;
    }
    p.u.resize(7);
    p.cmd.resize(7);
    for (int i = 0; i < 3; ++i) p.u[i] = 800 + 250 * U(rng);
    for (int i = 3; i < 5; ++i) p.u[i] = 0.8 + 0.9 * U(rng);
    for (int i = 5; i < 7; ++i) p.u[i] = 0.45 * U(rng);
    for (int i = 0; i < 3; ++i) p.cmd[i] = std::clamp(p.u[i] + 100 * U(rng), 0.0, 1171.0);
    for (int i = 3; i < 5; ++i) p.cmd[i] = std::clamp(p.u[i] + 0.3 * U(rng), -10 * kPi / 180, 100 * kPi / 180);
    for (int i = 5; i < 7; ++i) p.cmd[i] = std::clamp(p.u[i] + 0.3 * U(rng), -kPi / 6, kPi / 6);
    // Reject the points near a kink.
    const Eigen::Matrix3d R = RotationFromEuler(p.x[6], p.x[7], p.x[8]);
    const Eigen::Vector3d va = p.x.segment<3>(3) - R.transpose() * p.wind;
    bool ok = std::hypot(va[0], va[2]) >= 1 && va.norm() <= 14;
    for (int j = 0; j < 3; ++j) ok = ok && std::abs(va[j]) >= 0.5;
    for (int i = 5; i < 7; ++i) ok = ok && std::abs(p.u[i]) >= 0.03;
    for (int i = 0; i < 3; ++i) ok = ok && std::abs(p.cmd[i] - p.u[i]) >= 5;
    for (int i = 3; i < 7; ++i) ok = ok && std::abs(p.cmd[i] - p.u[i]) >= 1e-3;
    const auto ops = m.RotorOperatingPoints(p.x, p.u, p.wind);
    for (int i = 0; i < 3; ++i) ok = ok && std::abs(ops[i].inflow) >= 0.5 && ops[i].loads.thrust > 0.2 && ops[i].loads.torque > 0;
    if (ok) return p;
  }
}

/// Central difference of g along direction k of a flat parameter vector, step h.
template <typename G> Eigen::VectorXd Central(const G& g, Eigen::VectorXd z, int k, double h) {
  Eigen::VectorXd zp = z, zm = z;
  zp[k] += h;
  zm[k] -= h;
  return (g(zp) - g(zm)) / (2 * h);
}

/// Step of the central differences: 1e-6 relative (absolute for |z| < 1). Truncation O(h² f''') ≈
/// 1e-12 relative; rounding ≈ ε |f| / h ≈ 2e-10 |f| — so AD and the differences agree to ~1e-8 of the
/// column's scale, and 1e-6 (1 + |FD|) leaves two orders of margin for the stall blend's steep
/// derivatives (M = 50 /rad) while still failing on any wrong term (the smallest physical entries
/// tested are ~1e-3).
double Step(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }
constexpr double kJacTol = 1e-6;

TEST(VtolModelJacobian, EulerFormEqualsCentralDifferencesAt60RandomPoints) {
  const VehicleParams v = FullVtol();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  ASSERT_EQ(md.num_inputs(), 7);
  // 10 state + 7 input directions: two AutoDiff16 passes; η_r (direction 16) is in the second.
  ASSERT_EQ(EulerDirections(7), 17);
  ASSERT_EQ(ChunkCount(EulerDirections(7)), 2);
  std::mt19937 rng(20240611);
  double worst = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Point p = RandomPoint(rng, md, trial % 2 == 0);
    const LinearModel lm = LinearizeEuler(ma, p.x, p.u, {"state"}, p.wind);
    const Linearization lin = Linearize(ma, p.x, p.u, p.wind);
    ASSERT_EQ(lm.A.rows(), 12);
    ASSERT_EQ(lm.B.cols(), 7);
    // The bare and the named form are the same AD computation.
    EXPECT_EQ(Eigen::MatrixXd(lin.A), lm.A);
    EXPECT_EQ(Eigen::MatrixXd(lin.B), lm.B);
    EXPECT_EQ(Eigen::VectorXd(lin.f0), lm.f0);
    EXPECT_LE((lm.f0 - md.EulerDerivative(p.x, p.u, Zero7(), p.wind)).cwiseAbs().maxCoeff(),
              1e-12 * (1 + lm.f0.cwiseAbs().maxCoeff()));
    Eigen::VectorXd z(19);
    z << p.x, p.u;
    const auto f = [&](const Eigen::VectorXd& zz) -> Eigen::VectorXd {
      const Vector12<double> x = zz.head<12>();
      const InputVector<double> u = zz.tail(7);
      return md.EulerDerivative(x, u, Zero7(), p.wind);
    };
    for (int k = 0; k < 19; ++k) {
      const Eigen::VectorXd fd = Central(f, z, k, Step(z[k]));
      const Eigen::VectorXd ad = k < 12 ? Eigen::VectorXd(lm.A.col(k)) : Eigen::VectorXd(lm.B.col(k - 12));
      for (int i = 0; i < 12; ++i) {
        const double err = std::abs(ad[i] - fd[i]) / (1 + std::abs(fd[i]));
        worst = std::max(worst, err);
        EXPECT_LE(err, kJacTol) << "trial " << trial << ": d f" << i << " / d z" << k << ": AD " << ad[i] << ", FD "
                                << fd[i];
      }
    }
    // The second pass is not a copy of zeros: in attached flow η_r moves the wing's pitching moment,
    // ∂q̇/∂η_r = ½ q̄_xz S c (1 − σ) C_mη / J_yy ≈ −(7 … 33) rad/s² per rad here.
    if (trial % 2 == 0) {
      EXPECT_LT(lm.B(10, 6), -1.0) << trial;
    }
  }
  std::cout << "[ euler form ] worst |AD - FD| / (1 + |FD|) = " << worst << "\n";
}

TEST(VtolModelJacobian, ActuatorFormEqualsCentralDifferencesAt50RandomPoints) {
  const VehicleParams v = FullVtol();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  const ActuatorDynamics& act = md.actuators();
  // 10 + 2·7 = 24 directions: two passes.
  ASSERT_EQ(ChunkCount(EulerDirections(14)), 2);
  std::mt19937 rng(77);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Point p = RandomPoint(rng, md, trial % 2 == 0);
    const LinearModel lm = LinearizeActuator(ma, p.x, p.u, p.cmd, {"state"}, p.wind);
    ASSERT_EQ(lm.A.rows(), 19);
    ASSERT_EQ(lm.A.cols(), 19);
    ASSERT_EQ(lm.B.cols(), 7);
    ASSERT_EQ(lm.input_names[6], "cmd_eta_r");
    ASSERT_EQ(lm.state_names[18], "eta_r");
    // z = [x; u; cmd]: F(z) = [f(x, u, u̇); u̇], u̇ = Rates(u, cmd).
    Eigen::VectorXd z(26);
    z << p.x, p.u, p.cmd;
    const auto F = [&](const Eigen::VectorXd& zz) -> Eigen::VectorXd {
      const Vector12<double> x = zz.head<12>();
      const InputVector<double> u = zz.segment(12, 7), cmd = zz.tail(7);
      const InputVector<double> ud = act.Rates<double>(u, cmd);
      Eigen::VectorXd out(19);
      out << md.EulerDerivative(x, u, ud, p.wind), ud;
      return out;
    };
    EXPECT_LE((lm.f0 - F(z)).cwiseAbs().maxCoeff(), 1e-12 * (1 + lm.f0.cwiseAbs().maxCoeff()));
    for (int k = 0; k < 26; ++k) {
      const Eigen::VectorXd fd = Central(F, z, k, Step(z[k]));
      const Eigen::VectorXd ad = k < 19 ? Eigen::VectorXd(lm.A.col(k)) : Eigen::VectorXd(lm.B.col(k - 19));
      for (int i = 0; i < 19; ++i) {
        const double err = std::abs(ad[i] - fd[i]) / (1 + std::abs(fd[i]));
        worst = std::max(worst, err);
        EXPECT_LE(err, kJacTol) << "trial " << trial << ": d F" << i << " / d z" << k;
      }
    }
    // The elevon servo rows: η̇ = (cmd − η)/τ_η with τ_η = 0.05 s, exactly.
    EXPECT_EQ(lm.A(17, 17), -1 / 0.05);
    EXPECT_EQ(lm.B(18, 6), 1 / 0.05);
  }
  std::cout << "[ actuator form ] worst |AD - FD| / (1 + |FD|) = " << worst << "\n";
}

TEST(VtolModelJacobian, HoverInAPureCrosswindIsTheConeKink) {
  // VTOL_SPEC §3/W-2: hover with v_a = [0, 5, 0] (a 5 m/s wind from the left, level attitude): the
  // wing's F_y = q̄ S C_Yβ β with β = atan2(v, V_xz) has a cone kink in (u, w). The one-sided
  // derivatives of v̇ along u are ±(−q̄ S C_Yβ / 5)/m = ±0.1947749917 s⁻¹ at ρ = 1.225 (z = 0); every
  // other component is smooth along u at that point (the rotors' forces have no y part, the body drag's
  // y force does not depend on u there). AD takes the guarded branch (∂β/∂u = 0), which is the mean of
  // the one-sided slopes, i.e. the central difference; the Jacobian is finite.
  const VehicleParams v = Tt1Vtol();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  const HoverTrim h = SolveHoverTrim(md);
  const Eigen::Vector3d wind(0, -5, 0);  // NED: v_a = V − Rᵀ w = [0, 5, 0]
  const LinearModel lm = LinearizeEuler(ma, h.x, h.u, {"state"}, wind);
  ASSERT_TRUE(lm.A.allFinite());
  ASSERT_TRUE(lm.B.allFinite());
  const double h1 = 1e-7;
  for (int k : {3, 5}) {  // u and w
    SCOPED_TRACE(k == 3 ? "along u" : "along w");
    Vector12<double> xp = h.x, xm = h.x;
    xp[k] += h1;
    xm[k] -= h1;
    const Vector12<double> f0 = md.EulerDerivative(h.x, h.u, Zero7(), wind);
    const Vector12<double> fwd = (md.EulerDerivative(xp, h.u, Zero7(), wind) - f0) / h1;
    const Vector12<double> bwd = (f0 - md.EulerDerivative(xm, h.u, Zero7(), wind)) / h1;
    // One-sided: the kink's ±0.1947749917 (O(h) truncation, ≈ 0.1 h here: 1e-6 relative is ample).
    EXPECT_NEAR(fwd[4], 0.1947749917, 1e-6 * 0.1947749917);
    EXPECT_NEAR(bwd[4], -0.1947749917, 1e-6 * 0.1947749917);
    // AD = the mean of the one-sided slopes in every row (the other rows are smooth or kink symmetrically).
    const Vector12<double> mean = 0.5 * (fwd + bwd);
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(lm.A(i, k), mean[i], 1e-5 * (1 + std::abs(mean[i]))) << "row " << i;
  }
  // The wing's own numbers of W-2 through the full model: its wrench in the component list. W-2 is at
  // ρ = 1.225; the model uses the ISA density at z = 0 (1.5e-8 relative above it): scale by it.
  const double rho_scale = md.RotorOperatingPoints(h.x, h.u, wind)[0].density / 1.225;
  EXPECT_NEAR(rho_scale, 1.0, 1e-7);
  const auto ws = md.ComponentWrenches(h.x, h.u, Zero7(), wind);
  for (std::size_t i = 0; i < ws.size(); ++i) {
    if (md.components()[i]->name() != "wing") continue;
    EXPECT_NEAR(ws[i].F_B[1], -1.529759273 * rho_scale, 1e-9 * 1.53);
    EXPECT_NEAR(ws[i].M_B[0], -0.1169929104 * rho_scale, 1e-9 * 0.117);
    EXPECT_NEAR(ws[i].M_B[2], 0.4094751865 * rho_scale, 1e-9 * 0.41);
    EXPECT_EQ(ws[i].F_B[0], 0.0);
    EXPECT_EQ(ws[i].F_B[2], 0.0);
  }
}

TEST(VtolModelJacobian, FiniteAndContinuousAsTheAirspeedVanishes) {
  // V_a → 0 (hover in still air and approaching it from any direction): f continuous, the AD Jacobian
  // finite, no NaN, also with body rates and elevon deflections (the rate terms scale with V_a).
  const VehicleParams v = FullVtol();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  const HoverTrim h = SolveHoverTrim(Model<double>(Tt1Vtol(), {}));
  InputVector<double> u = h.u;
  u[5] = 0.2;
  u[6] = -0.1;
  Vector12<double> x = h.x;
  x.tail<3>() << 0.3, -0.2, 0.1;
  const Vector12<double> f0 = md.EulerDerivative(x, u, Zero7(), Eigen::Vector3d::Zero());
  ASSERT_TRUE(f0.allFinite());
  const LinearModel at_rest = LinearizeEuler(ma, x, u);
  EXPECT_TRUE(at_rest.A.allFinite());
  EXPECT_TRUE(at_rest.B.allFinite());
  const LinearModel act = LinearizeActuator(ma, x, u, u);
  EXPECT_TRUE(act.A.allFinite());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d dir = Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized();
    double previous = std::numeric_limits<double>::infinity();
    for (double s : {1e-1, 1e-3, 1e-6, 1e-9, 1e-12}) {
      Vector12<double> xs = x;
      xs.segment<3>(3) = s * dir;
      const Vector12<double> f = md.EulerDerivative(xs, u, Zero7(), Eigen::Vector3d::Zero());
      ASSERT_TRUE(f.allFinite()) << s;
      const LinearModel lm = LinearizeEuler(ma, xs, u);
      ASSERT_TRUE(lm.A.allFinite() && lm.B.allFinite()) << s;
      const double d = (f - f0).cwiseAbs().maxCoeff();
      // The wrench terms are O(V_a) (rate terms, propeller inflow, rotor H-force k_d ω v_⊥ ≈ 0.08 s N
      // per rotor, ≈ 4 s rad/s² through the arms and J) and O(V_a²): the gap shrinks linearly with s.
      EXPECT_LE(d, 10 * s) << "trial " << trial << ", s = " << s;
      EXPECT_LE(d, previous);
      previous = d;
    }
  }
}

TEST(VtolModelScalars, DoubleAndAutoDiffValuesAgreeAt50RandomPoints) {
  // The two instantiations run the same operations in the same order; GCC contracts a*b + c into an
  // FMA per instantiation (-march=native, -ffp-contract=fast), and in the AD code a product whose
  // value also feeds the derivative is not fused, so the values can differ by a few ulps of the
  // vector's magnitude (scalar_agreement.hpp: 8 ε of ‖f‖∞).
  const VehicleParams v = FullVtol();
  const Model<double> md(v, {});
  const Model<AutoDiff16> ma(v, {});
  std::mt19937 rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    const Point p = RandomPoint(rng, md, trial % 2 == 0);
    const InputVector<double> ud = md.actuators().Rates<double>(p.u, p.cmd);
    const Vector12<double> fd = md.EulerDerivative(p.x, p.u, ud, p.wind);
    const Vector12<AutoDiff16> fa = ma.EulerDerivative(p.x.cast<AutoDiff16>(), InputVector<AutoDiff16>(p.u.cast<AutoDiff16>()),
                                                       InputVector<AutoDiff16>(ud.cast<AutoDiff16>()),
                                                       p.wind.cast<AutoDiff16>());
    const double scale = fd.cwiseAbs().maxCoeff();
    for (int i = 0; i < 12; ++i)
      test::ExpectSameValue(fa[i].value(), fd[i], scale, ("f[" + std::to_string(i) + "]").c_str());
    // Component by component too (the wing and the propellers are new), at the scale of the wrenches
    // that are summed: a component's own result can be a small difference of larger terms (the
    // propeller's C_Q0 n² + C_Q1 n V_ax + C_Q2 V_+² near the windmill root, the reaction torques of the
    // two front rotors), where the few-ulp FMA difference of the terms is many ulps of the result.
    const auto wd = md.ComponentWrenches(p.x, p.u, ud, p.wind);
    const auto wa = ma.ComponentWrenches(p.x.cast<AutoDiff16>(), InputVector<AutoDiff16>(p.u.cast<AutoDiff16>()),
                                         InputVector<AutoDiff16>(ud.cast<AutoDiff16>()), p.wind.cast<AutoDiff16>());
    ASSERT_EQ(wd.size(), wa.size());
    double s = 0;
    for (const Wrench<double>& w : wd) s = std::max({s, w.F_B.cwiseAbs().maxCoeff(), w.M_B.cwiseAbs().maxCoeff()});
    for (std::size_t c = 0; c < wd.size(); ++c) {
      for (int i = 0; i < 3; ++i) {
        test::ExpectSameValue(wa[c].F_B[i].value(), wd[c].F_B[i], s, md.components()[c]->name().c_str());
        test::ExpectSameValue(wa[c].M_B[i].value(), wd[c].M_B[i], s, md.components()[c]->name().c_str());
      }
    }
  }
}

/// `v` with elevons added (seven channels): the layout changes, the physics must not.
VehicleParams WithElevons(VehicleParams v) {
  v.elevons = ElevonServoParams{};
  return v;
}

/// Compare a five-input and a seven-input model (elevons at zero or anything: no wing) at random points.
void ExpectSamePhysics(const VehicleParams& five, const VehicleParams& seven, unsigned seed) {
  const Model<double> m5(five, {}), m7(seven, {});
  ASSERT_EQ(m5.num_inputs(), 5);
  ASSERT_EQ(m7.num_inputs(), 7);
  ASSERT_FALSE(seven.components.On("wing"));
  std::vector<std::string> n5, n7;
  for (const auto& c : m5.components()) n5.push_back(c->name());
  for (const auto& c : m7.components()) n7.push_back(c->name());
  EXPECT_EQ(n5, n7);
  const Model<AutoDiff16> a5(five, {}), a7(seven, {});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 30; ++trial) {
    Vector12<double> x;
    x << 10 * U(rng), 10 * U(rng), -50 + 20 * U(rng), 6 * U(rng), 6 * U(rng), 6 * U(rng), U(rng), U(rng), 3 * U(rng),
        2 * U(rng), 2 * U(rng), 2 * U(rng);
    InputVector<double> u5(5), ud5(5);
    for (int i = 0; i < 3; ++i) u5[i] = 700 + 300 * U(rng);
    for (int i = 3; i < 5; ++i) u5[i] = 0.8 + 0.9 * U(rng);
    for (int i = 0; i < 5; ++i) ud5[i] = (i < 3 ? 300 : 2) * U(rng);
    const Eigen::Vector3d wind(3 * U(rng), 3 * U(rng), U(rng));
    InputVector<double> u7(7), ud7(7);
    u7 << u5, 0.0, 0.0;
    ud7 << ud5, 0.0, 0.0;
    const Vector12<double> f5 = m5.EulerDerivative(x, u5, ud5, wind);
    EXPECT_EQ(f5, m7.EulerDerivative(x, u7, ud7, wind)) << trial;  // the same operations: bit for bit
    const auto w5 = m5.ComponentWrenches(x, u5, ud5, wind), w7 = m7.ComponentWrenches(x, u7, ud7, wind);
    for (std::size_t c = 0; c < w5.size(); ++c) {
      EXPECT_EQ(w5[c].F_B, w7[c].F_B) << n5[c];
      EXPECT_EQ(w5[c].M_B, w7[c].M_B) << n5[c];
    }
    EXPECT_EQ(m5.RotorMomentum(u5), m7.RotorMomentum(u7));
    // Without a wing the elevons do nothing at all.
    InputVector<double> u7e = u7;
    u7e[5] = 0.3;
    u7e[6] = -0.2;
    EXPECT_EQ(f5, m7.EulerDerivative(x, u7e, ud7, wind));
    // Linearizations: the same A, the same B for the five common channels, zero elevon columns.
    const Linearization l5 = Linearize(a5, x, u5, wind), l7 = Linearize(a7, x, u7, wind);
    EXPECT_EQ(l5.A, l7.A);
    EXPECT_EQ(Eigen::MatrixXd(l5.B), Eigen::MatrixXd(l7.B.leftCols(5)));
    EXPECT_EQ(Eigen::MatrixXd(l7.B.rightCols(2)), Eigen::MatrixXd::Zero(12, 2));
  }
  // A simulation: the same trajectory, the elevon channels carried along unchanged.
  const HoverTrim h5 = SolveHoverTrim(m5), h7 = SolveHoverTrim(m7);
  EXPECT_EQ(Eigen::VectorXd(h5.u), Eigen::VectorXd(h7.u.head(5)));
  EXPECT_EQ(h7.u[5], 0.0);
  EXPECT_EQ(h7.u[6], 0.0);
  Vector12<double> x0 = h5.x;
  x0.tail<3>() << 0.2, -0.1, 0.05;
  x0[3] = 1.5;
  InitialConditions init;
  init.x0 = x0;
  SimulationOptions o = test::TightOptions(1.0);
  o.ideal_actuators = false;  // the actuator states (with the elevons' own) are integrated too
  InputSchedule s5 = InputSchedule::Constant(h5.u), s7 = InputSchedule::Constant(h7.u);
  const SimulationResult r5 = Simulate(m5, init, s5, WindField(), o);
  const SimulationResult r7 = Simulate(m7, init, s7, WindField(), o);
  ASSERT_EQ(r5.status, SimStatus::kCompleted) << r5.reason;
  ASSERT_EQ(r7.status, SimStatus::kCompleted) << r7.reason;
  ASSERT_EQ(r5.samples.size(), r7.samples.size());
  EXPECT_EQ(r7.input_names.size(), 7u);
  for (std::size_t k = 0; k < r5.samples.size(); ++k) {
    // The integrator's error norm sees the elevon states too (constant here), so the steps may differ by
    // rounding: 1e-10 is the tolerance of TightOptions (1e-12) times the horizon's growth.
    EXPECT_LE((r5.samples[k].x - r7.samples[k].x).cwiseAbs().maxCoeff(), 1e-9) << "t = " << r5.samples[k].t;
    EXPECT_EQ(r7.samples[k].u_actual[5], 0.0);
  }
}

TEST(VtolModelLayout, FiveAndSevenInputTt1AreTheSameRigidBody) {
  // TT-1 (static rotors, tt1.yaml) with and without an elevon layout.
  const VehicleParams tt1 = LoadVehicle(SourcePath("configs/vehicles/tt1.yaml"));
  ExpectSamePhysics(tt1, WithElevons(tt1), 3);
}

TEST(VtolModelLayout, Tt1VtolWithTheWingOffIsTheFiveInputVehicle) {
  // tt1-vtol (propellers) with the wing off, seven channels, against the same vehicle declared
  // without elevons (five channels).
  VehicleParams seven = Tt1Vtol();
  seven.components.Set("wing", false);
  VehicleParams five = seven;
  five.elevons.reset();
  ExpectSamePhysics(five, seven, 4);
}

}  // namespace
}  // namespace tiltrotor
