// SPDX-License-Identifier: GPL-3.0-or-later
// Propellers in axial inflow (VTOL_SPEC §4) against the acceptance values of §9 (W-5) for the
// tt1-vtol propeller of §7, the C¹ join at hover, the windmilling clip, AutoDiff vs central
// differences, the axial-inflow helper and PropellerParams::Validate.
#include "tiltrotor/model/propeller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "../test_support.hpp"
#include "scalar_agreement.hpp"
#include "tiltrotor/math/units.hpp"
#include "tiltrotor/model/params.hpp"

namespace tiltrotor {
namespace {

using test::ExpectRejected;

using AD = AutoDiff16;
using test::ExpectSameValue;
constexpr double kRho = 1.225;  // VTOL_SPEC §9
constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The tt1-vtol propeller (all three rotors), VTOL_SPEC §7.
PropellerParams Tt1VtolPropeller() {
  PropellerParams p;
  p.diameter = 0.1778;
  p.C_T = {0.1167, 0.0144, -0.1480};
  p.C_Q = {0.0088, 0.0129, -0.0216};
  return p;
}

void ExpectRel(double actual, double expected, double rel, const std::string& what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

PropellerLoads<double> Loads(double omega, double V_ax, double rho = kRho) {
  return CalcPropellerLoads<double>(Tt1VtolPropeller(), omega, V_ax, rho);
}

TEST(PropellerAcceptance, W5ThrustAndTorque) {
  const double V_ax[] = {-5, 0, 10, 20};
  const double T[] = {2.86028201, 2.931293152, 2.500174647, 0.9227745628};
  const double Q[] = {0.02799033439, 0.03930092989, 0.04704958211, 0.02505315679};
  for (int i = 0; i < 4; ++i) {
    const PropellerLoads<double> l = Loads(900, V_ax[i]);
    ExpectRel(l.thrust, T[i], 1e-9, "T at V_ax = " + std::to_string(V_ax[i]));
    ExpectRel(l.torque, Q[i], 1e-9, "Q at V_ax = " + std::to_string(V_ax[i]));
  }
  // A stopped rotor in a 10 m/s inflow gives nothing (ρ C_T2 D² V² < 0 is clipped).
  const PropellerLoads<double> stopped = Loads(0, 10);
  EXPECT_EQ(stopped.thrust, 0.0);
  EXPECT_EQ(stopped.torque, 0.0);
  // Static equivalent.
  const PropellerParams p = Tt1VtolPropeller();
  ExpectRel(p.StaticThrustCoefficient(kRho), 3.618880435e-6, 1e-9, "k_T");
  ExpectRel(p.StaticTorqueCoefficient(kRho), 4.851966653e-8, 1e-9, "k_Q");
}

TEST(PropellerAcceptance, StaticLawAtZeroInflow) {
  const PropellerParams p = Tt1VtolPropeller();
  for (const double rho : {1.225, 1.0, 0.7}) {
    const double k_T = p.StaticThrustCoefficient(rho), k_Q = p.StaticTorqueCoefficient(rho);
    for (double omega = 0; omega <= 1171; omega += 58.55) {
      const PropellerLoads<double> l = Loads(omega, 0, rho);
      // Two roundings of the same product in a different order: a few ε.
      EXPECT_NEAR(l.thrust, k_T * omega * omega, 4 * kEps * l.thrust) << omega;
      EXPECT_NEAR(l.torque, k_Q * omega * omega, 4 * kEps * l.torque) << omega;
    }
  }
}

// For V_ax ≥ 0 the law is T = ρ n² D⁴ C_T(J), J = V_ax/(nD): the form with the division.
TEST(PropellerLaw, EqualsTheAdvanceRatioFormInClimb) {
  const PropellerParams p = Tt1VtolPropeller();
  const double D = p.diameter;
  for (double omega = 100; omega <= 1171; omega += 53.5)
    for (double V = 0; V <= 25; V += 0.75) {
      const double n = omega / (2 * kPi), J = V / (n * D);
      const double C_T = p.C_T[0] + p.C_T[1] * J + p.C_T[2] * J * J;
      const double C_Q = p.C_Q[0] + p.C_Q[1] * J + p.C_Q[2] * J * J;
      const double T = std::max(0.0, kRho * n * n * std::pow(D, 4) * C_T);
      const double Q = std::max(0.0, kRho * n * n * std::pow(D, 5) * C_Q);
      const PropellerLoads<double> l = Loads(omega, V);
      // Relative to the largest term ρ C_T0 D⁴ n² (T itself → 0 at C_T's root).
      EXPECT_NEAR(l.thrust, T, 16 * kEps * kRho * p.C_T[0] * std::pow(D, 4) * n * n) << omega << " " << V;
      EXPECT_NEAR(l.torque, Q, 16 * kEps * kRho * p.C_Q[0] * std::pow(D, 5) * n * n) << omega << " " << V;
    }
}

// Descent: the linear term continues, the quadratic one stops, so ∂T/∂V_ax is continuous through
// hover (ρ C_T1 D³ n on both sides) while ∂²T/∂V_ax² jumps from 0 to 2ρ C_T2 D².
TEST(PropellerLaw, ContinuouslyDifferentiableThroughHover) {
  const PropellerParams p = Tt1VtolPropeller();
  const double D = p.diameter;
  for (const double omega : {300.0, 900.0, 1171.0}) {
    const double n = omega / (2 * kPi);
    const double dT = kRho * p.C_T[1] * D * D * D * n, dQ = kRho * p.C_Q[1] * D * D * D * D * n;
    for (const double V : {-1e-12, 0.0, 1e-12}) {
      const PropellerLoads<AD> l =
          CalcPropellerLoads<AD>(p, AD(omega), AD(V, AD::DerType::Unit(0)), AD(kRho));
      ExpectRel(l.thrust.derivatives()[0], dT, 1e-9, "dT/dV_ax");
      ExpectRel(l.torque.derivatives()[0], dQ, 1e-9, "dQ/dV_ax");
    }
    // One-sided differences on each side: the same slope (to their O(h) truncation, ≤ ρ|C_T2|D² h).
    const double h = 1e-5;
    const double T0 = Loads(omega, 0).thrust;
    const double right = (Loads(omega, h).thrust - T0) / h, left = (T0 - Loads(omega, -h).thrust) / h;
    EXPECT_NEAR(right, dT, 2 * kRho * std::abs(p.C_T[2]) * D * D * h + 1e-9) << omega;
    EXPECT_NEAR(left, dT, 1e-9) << omega;  // T is linear in V_ax for V_ax < 0
    // The second derivative jumps: 0 below, 2ρC_T2D² above.
    const double d2_left = (Loads(omega, -2 * h).thrust - 2 * Loads(omega, -h).thrust + T0) / (h * h);
    const double d2_right = (Loads(omega, 2 * h).thrust - 2 * Loads(omega, h).thrust + T0) / (h * h);
    EXPECT_NEAR(d2_left, 0, 1e-4) << omega;
    EXPECT_NEAR(d2_right, 2 * kRho * p.C_T[2] * D * D, 1e-4) << omega;
  }
}

// The windmilling clip: beyond C_T's root J₀ ≈ 0.94 (spec §4) there is no negative thrust.
TEST(PropellerLaw, NoThrustBeyondTheRootOfC_T) {
  const PropellerParams p = Tt1VtolPropeller();
  const double J0 = (p.C_T[1] + std::sqrt(p.C_T[1] * p.C_T[1] - 4 * p.C_T[2] * p.C_T[0])) / (-2 * p.C_T[2]);
  EXPECT_NEAR(J0, 0.94, 0.005);
  const double omega = 800, n = omega / (2 * kPi);
  const double V0 = J0 * n * p.diameter;
  EXPECT_GT(Loads(omega, V0 * (1 - 1e-9)).thrust, 0);
  EXPECT_EQ(Loads(omega, V0 * (1 + 1e-9)).thrust, 0.0);
  const PropellerLoads<AD> l = CalcPropellerLoads<AD>(p, AD(omega, AD::DerType::Unit(0)),
                                                      AD(1.5 * V0, AD::DerType::Unit(1)), AD(kRho, AD::DerType::Unit(2)));
  EXPECT_EQ(l.thrust.value(), 0.0);
  EXPECT_TRUE(l.thrust.derivatives().isZero(0));
  // Rest: nothing, with zero derivatives.
  const PropellerLoads<AD> rest = CalcPropellerLoads<AD>(p, AD(0.0, AD::DerType::Unit(0)), AD(0.0, AD::DerType::Unit(1)),
                                                         AD(kRho, AD::DerType::Unit(2)));
  EXPECT_EQ(rest.thrust.value(), 0.0);
  EXPECT_EQ(rest.torque.value(), 0.0);
  EXPECT_TRUE(rest.thrust.derivatives().allFinite() && rest.torque.derivatives().allFinite());
}

// AutoDiff vs central differences in (ω, V_ax, ρ), away from the kinks (V_ax = 0 and the clips:
// points whose difference stencil crosses one are redrawn). T and Q are polynomials of degree 2 in
// ω and V_ax and linear in ρ, so a central difference is exact up to round-off, ≈ ε s/h with s the
// size of the summed terms (ρ C_T0 D⁴ n² + …; T itself → 0 by cancellation at the clip): with
// h = 1e-6 max(1, |x|) that is ≲ 1e-9 N/(unit), and the bound 1e-9 (1 + |J|) + 100 ε s/h covers it.
TEST(PropellerJacobian, AutoDiffEqualsCentralDifferencesAtRandomPoints) {
  const PropellerParams p = Tt1VtolPropeller();
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> omega(0, 1171), V_ax(-15, 30), rho(0.7, 1.4);
  const auto eval = [&](const Eigen::Vector3d& x) {
    const PropellerLoads<double> l = CalcPropellerLoads<double>(p, x[0], x[1], x[2]);
    return Eigen::Vector2d(l.thrust, l.torque);
  };
  // The unclipped polynomials, to keep stencils off the clips.
  const auto inner = [&](const Eigen::Vector3d& x) {
    const double n = x[0] / (2 * kPi), Vp = std::max(x[1], 0.0), D = p.diameter;
    return Eigen::Vector2d(
        x[2] * (p.C_T[0] * std::pow(D, 4) * n * n + p.C_T[1] * std::pow(D, 3) * n * x[1] + p.C_T[2] * D * D * Vp * Vp),
        x[2] * (p.C_Q[0] * std::pow(D, 5) * n * n + p.C_Q[1] * std::pow(D, 4) * n * x[1] + p.C_Q[2] * std::pow(D, 3) * Vp * Vp));
  };
  // The size of the terms that are summed (T, Q → 0 at the clip by cancellation): the round-off scale.
  const auto term_scale = [&](const Eigen::Vector3d& x) {
    const double n = x[0] / (2 * kPi), V = std::abs(x[1]), Vp = std::max(x[1], 0.0), D = p.diameter;
    return Eigen::Vector2d(
        x[2] * (p.C_T[0] * std::pow(D, 4) * n * n + std::abs(p.C_T[1]) * std::pow(D, 3) * n * V +
                std::abs(p.C_T[2]) * D * D * Vp * Vp),
        x[2] * (p.C_Q[0] * std::pow(D, 5) * n * n + std::abs(p.C_Q[1]) * std::pow(D, 4) * n * V +
                std::abs(p.C_Q[2]) * std::pow(D, 3) * Vp * Vp));
  };
  int tested = 0, clipped = 0;
  while (tested < 200) {
    const Eigen::Vector3d x{omega(rng), V_ax(rng), rho(rng)};
    if (std::abs(x[1]) < 1e-3) continue;
    const Eigen::Vector2d in = inner(x);
    if (std::abs(in[0]) < 1e-4 || std::abs(in[1]) < 1e-6) continue;
    ++tested;
    if (in[0] < 0 || in[1] < 0) ++clipped;
    Eigen::Matrix<AD, 3, 1> xa;
    for (int j = 0; j < 3; ++j) xa[j] = AD(x[j], AD::DerType::Unit(j));
    const PropellerLoads<AD> la = CalcPropellerLoads<AD>(p, xa[0], xa[1], xa[2]);
    const Eigen::Vector2d f = eval(x), scale = term_scale(x);
    ExpectSameValue(la.thrust.value(), f[0], scale[0], "T");
    ExpectSameValue(la.torque.value(), f[1], scale[1], "Q");
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
      Eigen::Vector3d xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      const Eigen::Vector2d cd = (eval(xp) - eval(xm)) / (2 * h);
      const double ad[2] = {la.thrust.derivatives()[j], la.torque.derivatives()[j]};
      for (int i = 0; i < 2; ++i) {
        const double tol = 1e-9 * (1 + std::abs(ad[i])) + 100 * kEps * scale[i] / h;
        EXPECT_NEAR(ad[i], cd[i], tol) << "output " << i << " input " << j << " at " << x.transpose();
      }
    }
  }
  EXPECT_GT(clipped, 10);  // the sample includes windmilling points (zero Jacobian)
}

// V_ax,i = (v_a + Ω × r_i)·n_i, against the components written out.
TEST(PropellerInflow, AxialInflowAtTheHub) {
  const Eigen::Vector3d v{10, 1, -2}, w{0.1, 0.2, 0.3}, r{0.1, -0.3, -0.05};
  const double delta = 80 * kDegToRad;
  const Eigen::Vector3d n{std::sin(delta), 0, -std::cos(delta)};
  const Eigen::Vector3d w_cross_r{w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]};
  const double expected = (v[0] + w_cross_r[0]) * n[0] + (v[1] + w_cross_r[1]) * n[1] + (v[2] + w_cross_r[2]) * n[2];
  EXPECT_NEAR(CalcAxialInflow<double>(v, w, r, n), expected, 1e-14);
  // Airplane mode, straight flight: V_ax = u_a.
  EXPECT_EQ(CalcAxialInflow<double>(Eigen::Vector3d(16, 0, 1), Eigen::Vector3d::Zero(), r, Eigen::Vector3d::UnitX()), 16.0);
  // Hover, climbing at 2 m/s (w_a = −2, thrust axis −z_B): air enters from the front, V_ax = +2.
  EXPECT_EQ(CalcAxialInflow<double>(Eigen::Vector3d(0, 0, -2), Eigen::Vector3d::Zero(), r, -Eigen::Vector3d::UnitZ()), 2.0);
  // Derivatives: ∂V_ax/∂v_a = n, ∂V_ax/∂Ω = r × n.
  Vector3<AD> va, wa;
  for (int i = 0; i < 3; ++i) {
    va[i] = AD(v[i], AD::DerType::Unit(i));
    wa[i] = AD(w[i], AD::DerType::Unit(3 + i));
  }
  const AD V = CalcAxialInflow<AD>(va, wa, r, n.cast<AD>());
  EXPECT_NEAR(V.value(), expected, 1e-14);
  const Eigen::Vector3d r_cross_n = r.cross(n);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(V.derivatives()[i], n[i], 1e-15);
    EXPECT_NEAR(V.derivatives()[3 + i], r_cross_n[i], 1e-15);
  }
}

// ---- PropellerParams::Validate ----


TEST(PropellerValidate, AcceptsTt1VtolRejectsEveryBound) {
  EXPECT_NO_THROW(Tt1VtolPropeller().Validate());
  PropellerParams ok = Tt1VtolPropeller();
  ok.C_T[1] = -0.05;  // measured propellers may have C_T1 ≤ 0 (spec §4)
  EXPECT_NO_THROW(ok.Validate());
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN(), kInf = std::numeric_limits<double>::infinity();
  for (const double bad : {0.0, -0.1, kNan, kInf}) {
    PropellerParams p = Tt1VtolPropeller();
    p.diameter = bad;
    ExpectRejected(p, "diameter");
  }
  for (int i = 0; i < 3; ++i)
    for (const double bad : {kNan, kInf, -kInf}) {
      PropellerParams p = Tt1VtolPropeller();
      p.C_T[i] = bad;
      ExpectRejected(p, "C_T[" + std::to_string(i) + "]");
      p = Tt1VtolPropeller();
      p.C_Q[i] = bad;
      ExpectRejected(p, "C_Q[" + std::to_string(i) + "]");
    }
  for (const double bad : {0.0, -0.01}) {
    PropellerParams p = Tt1VtolPropeller();
    p.C_T[0] = bad;
    ExpectRejected(p, "C_T[0]");
    p = Tt1VtolPropeller();
    p.C_Q[0] = bad;
    ExpectRejected(p, "C_Q[0]");
  }
  ExpectRejected(PropellerParams{}, "diameter");
  PropellerParams p = Tt1VtolPropeller();
  p.C_Q[0] = 0;
  ExpectRejected(p, "C_Q[0]", "rotors.left.propeller.");
}

}  // namespace
}  // namespace tiltrotor
