// SPDX-License-Identifier: GPL-3.0-or-later
// The wing kernels of VTOL_SPEC §2–§3 against the acceptance values of §9 (W-1 … W-4) for the
// tt1-vtol wing of §7, an independent Beard-form reference, AutoDiff vs central differences, the
// V_a → 0 and crosswind limits, and WingParams::Validate.
#include "tiltrotor/model/wing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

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

double Deg(double degrees) { return degrees * kDegToRad; }

/// The tt1-vtol wing, exactly the numbers of VTOL_SPEC §7.
WingParams Tt1VtolWing() {
  WingParams p;
  p.area = 0.20;
  p.span = 0.76;
  p.efficiency = 0.8;
  p.r_ac_B = {0, 0, 0};
  p.C_L_0 = 0.05;
  p.C_L_alpha = 3.3;
  p.C_L_q = 3.24;
  p.C_L_eta = 0.2;
  p.C_D_p = 0.03;
  p.C_D_eta = 0.005;
  p.stall_rate = 50;
  p.stall_angle = Deg(15);
  p.C_N_90 = 1.2;
  p.C_m_0 = 0.02;
  p.C_m_alpha = -0.2;
  p.C_m_q = -1.1;
  p.C_m_eta = -0.30;
  p.C_Y_beta = -0.318;
  p.C_Y_p = 0.078;
  p.C_Y_r = 0.288;
  p.C_l_beta = -0.032;
  p.C_l_p = -0.207;
  p.C_l_r = 0.036;
  p.C_l_eta = 0.15;
  p.C_n_beta = 0.112;
  p.C_n_p = -0.053;
  p.C_n_r = -0.104;
  p.C_n_eta = -0.0033;
  return p;
}

void ExpectRel(double actual, double expected, double rel, const std::string& what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

WingLoads<double> Loads(const WingParams& p, const Eigen::Vector3d& v, const Eigen::Vector3d& w = Eigen::Vector3d::Zero(),
                        double eta_l = 0, double eta_r = 0, double rho = kRho) {
  return CalcWingLoads<double>(p, v, w, eta_l, eta_r, rho);
}

Eigen::Vector3d CruiseVelocity() { return 16 * Eigen::Vector3d(std::cos(Deg(4)), 0, std::sin(Deg(4))); }

// ---- VTOL_SPEC §9 acceptance values ----

TEST(WingAcceptance, W1aCruiseWrenchLiftDragBlend) {
  const WingLoads<double> r = Loads(Tt1VtolWing(), CruiseVelocity());
  ExpectRel(r.wrench.F_B[0], -0.6640025161, 1e-9, "F_x");
  ExpectRel(r.wrench.F_B[2], -8.860308269, 1e-9, "F_z");
  ExpectRel(r.wrench.M_B[1], 0.04980906236, 1e-9, "M_y");
  ExpectRel(r.lift, 8.79240653, 1e-9, "L");
  ExpectRel(r.drag, 1.280448901, 1e-9, "D");
  ExpectRel(r.sigma, 6.783379664e-5, 1e-9, "sigma");
  // β = 0 and Ω = η = 0: the lateral terms are products with an exact 0.
  EXPECT_EQ(r.wrench.F_B[1], 0.0);
  EXPECT_EQ(r.wrench.M_B[0], 0.0);
  EXPECT_EQ(r.wrench.M_B[2], 0.0);
  EXPECT_NEAR(r.air.alpha, Deg(4), 1e-15);
  EXPECT_EQ(r.air.beta, 0.0);
  EXPECT_NEAR(r.air.V_a, 16, 1e-14);
  EXPECT_NEAR(r.air.V_xz, 16, 1e-14);
}

TEST(WingAcceptance, W1bRatesAndElevons) {
  const WingLoads<double> r =
      Loads(Tt1VtolWing(), CruiseVelocity(), Eigen::Vector3d(0.3, -0.2, 0.1), Deg(5), Deg(-3));
  const Eigen::Vector3d F{-0.6789437055, 0.03887856, -8.803556104};
  const Eigen::Vector3d M{0.2164541373, 0.02153206352, -0.0203775572};
  for (int i = 0; i < 3; ++i) {
    ExpectRel(r.wrench.F_B[i], F[i], 1e-9, "F[" + std::to_string(i) + "]");
    ExpectRel(r.wrench.M_B[i], M[i], 1e-9, "M[" + std::to_string(i) + "]");
  }
  // r_ac = 0: the moment about the CoM is the aerodynamic moment.
  EXPECT_EQ(r.M_ac_B, r.wrench.M_B);
}

/// Beard & McLain (2012) ch. 4 written literally with V_a, q̄ = ½ρV_a², the rate terms as
/// c/(2V_a) q and b/(2V_a) p, r, the body-axis coefficients C_X = −C_D cos α + C_L sin α,
/// C_Z = −C_D sin α − C_L cos α, and the spec's coefficient functions with σ in its exponential form.
/// Valid for β = 0 (where V_xz = V_a) and for α where the exponentials do not overflow.
Wrench<double> BeardReference(const WingParams& p, const Eigen::Vector3d& v_a, const Eigen::Vector3d& w_B,
                              double eta_l, double eta_r, double rho) {
  const double Va = v_a.norm();
  const double alpha = std::atan2(v_a[2], v_a[0]);
  const double beta = std::asin(v_a[1] / Va);
  const double M = p.stall_rate, a0 = p.stall_angle;
  const double e_minus = std::exp(-M * (alpha - a0)), e_plus = std::exp(M * (alpha + a0));
  const double sigma = (1 + e_minus + e_plus) / ((1 + e_minus) * (1 + e_plus));
  const double attached = e_minus * e_plus / ((1 + e_minus) * (1 + e_plus));  // 1 − σ, written out
  const double AR = p.span * p.span / p.area;
  const double C_L_lin = p.C_L_0 + p.C_L_alpha * alpha;
  const double sa = std::sin(alpha), ca = std::cos(alpha);
  const double C_L = attached * C_L_lin + sigma * p.C_N_90 * sa * ca;
  const double C_D = p.C_D_p + attached * C_L_lin * C_L_lin / (kPi * p.efficiency * AR) + sigma * p.C_N_90 * sa * sa;
  const double C_m = attached * (p.C_m_0 + p.C_m_alpha * alpha) - sigma * p.C_N_90 * sa / 4;
  const double eta_e = (eta_l + eta_r) / 2, eta_a = (eta_l - eta_r) / 2;
  const double dC_L = attached * p.C_L_eta * eta_e;
  const double dC_D = attached * p.C_D_eta * (std::abs(eta_l) + std::abs(eta_r)) / 2;
  const double c = p.area / p.span, b = p.span, S = p.area;
  const double P = w_B[0], Q = w_B[1], R = w_B[2];
  const double qbar = 0.5 * rho * Va * Va;
  const double C_X = -C_D * ca + C_L * sa, C_X_q = p.C_L_q * sa, C_X_eta = -dC_D * ca + dC_L * sa;
  const double C_Z = -C_D * sa - C_L * ca, C_Z_q = -p.C_L_q * ca, C_Z_eta = -dC_D * sa - dC_L * ca;
  Wrench<double> out;
  out.F_B[0] = qbar * S * (C_X + C_X_q * c / (2 * Va) * Q + C_X_eta);
  out.F_B[1] = qbar * S * (p.C_Y_beta * beta + p.C_Y_p * b / (2 * Va) * P + p.C_Y_r * b / (2 * Va) * R);
  out.F_B[2] = qbar * S * (C_Z + C_Z_q * c / (2 * Va) * Q + C_Z_eta);
  const Eigen::Vector3d M_ac{
      qbar * S * b * (p.C_l_beta * beta + p.C_l_p * b / (2 * Va) * P + p.C_l_r * b / (2 * Va) * R + attached * p.C_l_eta * eta_a),
      qbar * S * c * (C_m + p.C_m_q * c / (2 * Va) * Q + attached * p.C_m_eta * eta_e),
      qbar * S * b * (p.C_n_beta * beta + p.C_n_p * b / (2 * Va) * P + p.C_n_r * b / (2 * Va) * R + attached * p.C_n_eta * eta_a)};
  out.M_B = p.r_ac_B.cross(out.F_B) + M_ac;
  return out;
}

// W-1c: at β = 0 the cross-flow wing is Beard's form. The two differ only in rounding (ℓ w − d u
// against q̄ S C_X with cos α, sin α of atan2; the logistic rewrite of σ against the spec's
// exponentials; ¼ρScV q against q̄ S C c/(2V) q), so the error is compared with the size of the
// terms that are rounded, not per component (F_x, M_y, … cross zero in the sweep, where a relative
// bound per component is meaningless): ‖F‖ for the force (L and D are a rotation of F_x, F_z) and
// ‖M_ac‖ + ‖r_ac‖‖F‖ for the moment about the CoM. Each component is a sum of ≤ 4 rounded products
// of ≤ 6 factors in either form, each with its own rounding, and C_m, C_L are themselves sums with
// cancellation near the stall: measured worst 3.4 ε (F) and 4.4 ε (M, 9.7e-16) over this sweep,
// with and without FMA contraction. The spec's 1e-15 is 4.5 ε, too close to that for a test (other
// points reach it), so the bound is 2e-15 = 9 ε: far below any modelling difference (V_a in place
// of V_xz at β = 1° changes the longitudinal forces by 3e-4).
TEST(WingAcceptance, W1cEqualsBeardFormAtZeroSideslip) {
  for (const Eigen::Vector3d& r_ac : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.03, -0.01, 0.02)}) {
    WingParams p = Tt1VtolWing();
    p.r_ac_B = r_ac;
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> speed(0.5, 30), rate(-2, 2), eta(-0.5, 0.5), rho(0.9, 1.3);
    double worst_F = 0, worst_M = 0;
    int n = 0;
    for (double alpha_deg = -169.75; alpha_deg < 150; alpha_deg += 0.25, ++n) {
      const double Va = speed(rng), a = Deg(alpha_deg);
      const Eigen::Vector3d v{Va * std::cos(a), 0, Va * std::sin(a)};
      const Eigen::Vector3d w{rate(rng), rate(rng), rate(rng)};
      const double el = n % 5 == 0 ? 0.0 : eta(rng), er = eta(rng), dens = rho(rng);
      const Wrench<double> ref = BeardReference(p, v, w, el, er, dens);
      const WingLoads<double> got = CalcWingLoads<double>(p, v, w, el, er, dens);
      const double scale_F = ref.F_B.norm(), scale_M = got.M_ac_B.norm() + r_ac.norm() * scale_F;
      const double eF = (got.wrench.F_B - ref.F_B).lpNorm<Eigen::Infinity>() / scale_F;
      const double eM = (got.wrench.M_B - ref.M_B).lpNorm<Eigen::Infinity>() / scale_M;
      worst_F = std::max(worst_F, eF);
      worst_M = std::max(worst_M, eM);
      EXPECT_LE(eF, 2e-15) << "alpha " << alpha_deg << " F " << got.wrench.F_B.transpose() << " ref "
                           << ref.F_B.transpose();
      EXPECT_LE(eM, 2e-15) << "alpha " << alpha_deg << " M " << got.wrench.M_B.transpose() << " ref "
                           << ref.M_B.transpose();
    }
    EXPECT_GT(n, 1200);
    std::cout << "[ W-1c ] r_ac = " << r_ac.transpose() << ": worst error / scale: F " << worst_F / kEps
              << " eps, M " << worst_M / kEps << " eps over " << n << " angles\n";
  }
}

TEST(WingAcceptance, W2HoverInPureCrosswind) {
  const WingParams p = Tt1VtolWing();
  const Eigen::Vector3d v{0, 5, 0};
  const WingLoads<double> r = Loads(p, v);
  EXPECT_EQ(r.lift, 0.0);
  EXPECT_EQ(r.drag, 0.0);
  EXPECT_EQ(r.wrench.M_B[1], 0.0);
  EXPECT_EQ(r.wrench.F_B[0], 0.0);
  EXPECT_EQ(r.wrench.F_B[2], 0.0);
  EXPECT_EQ(r.air.beta, kPi / 2);
  EXPECT_EQ(r.air.alpha, 0.0);
  EXPECT_EQ(r.air.V_xz, 0.0);
  ExpectRel(r.wrench.F_B[1], -1.529759273, 1e-9, "F_y");
  ExpectRel(r.wrench.M_B[0], -0.1169929104, 1e-9, "M_x");
  ExpectRel(r.wrench.M_B[2], 0.4094751865, 1e-9, "M_z");

  // The AutoDiff Jacobian at the cone V_xz = 0 is finite (every input direction).
  Vector3<AD> v_ad, w_ad;
  for (int i = 0; i < 3; ++i) {
    v_ad[i] = AD(v[i], AD::DerType::Unit(i));
    w_ad[i] = AD(0.0, AD::DerType::Unit(3 + i));
  }
  const WingLoads<AD> ra =
      CalcWingLoads<AD>(p, v_ad, w_ad, AD(0.0, AD::DerType::Unit(6)), AD(0.0, AD::DerType::Unit(7)),
                        AD(kRho, AD::DerType::Unit(8)));
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(ra.wrench.F_B[i].derivatives().allFinite()) << i;
    EXPECT_TRUE(ra.wrench.M_B[i].derivatives().allFinite()) << i;
    ExpectSameValue(ra.wrench.F_B[i].value(), r.wrench.F_B[i], r.wrench.F_B.norm(), "F");
    ExpectSameValue(ra.wrench.M_B[i].value(), r.wrench.M_B[i], r.wrench.M_B.norm(), "M");
  }

  // The cone is a kink in u. Exactly, F_y(u) = ½ρ(25 + u²) S C_Yβ atan2(5, |u|)
  // = K[25π/2 − 5|u| + (π/2)u² − (2/15)|u|³ + …], K = ½ρSC_Yβ, so the one-sided derivatives are
  // ∓5K = ±½ρ V_a S |C_Yβ| = ±0.194775 exactly. The spec's ±0.1947749917 is a forward difference
  // at h ≈ 1e-7 (its O(h) truncation (π/2)K h = −6.1e-9 plus round-off ≈ ε|F_y|/h): 4.3e-8 relative
  // off the limit. Here: one-sided differences on each side, Richardson-extrapolated,
  // 2 D(h/2) − D(h) = −5K + K h²/15 + round-off: at h = 1e-4 truncation 1.3e-10 and round-off
  // ≈ 3 ε|F_y|/h ≈ 1e-11 of the value, hence 1e-9 relative.
  const auto F_y = [&](double u) { return Loads(p, Eigen::Vector3d(u, 5, 0)).wrench.F_B[1]; };
  const double exact = 0.5 * kRho * 5 * p.area * std::abs(p.C_Y_beta);
  EXPECT_NEAR(exact, 0.194775, 1e-15);
  EXPECT_NEAR(exact, 0.1947749917, 5e-8 * exact);  // the spec's figure, to its difference error
  for (const double side : {+1.0, -1.0}) {
    const double h = side * 1e-4;
    const double D_h = (F_y(h) - F_y(0)) / h, D_h2 = (F_y(h / 2) - F_y(0)) / (h / 2);
    ExpectRel(2 * D_h2 - D_h, side * exact, 1e-9, side > 0 ? "dF_y/du, u -> 0+" : "dF_y/du, u -> 0-");
  }
}

TEST(WingAcceptance, W3ZeroAirspeedGivesExactlyZero) {
  const WingParams p = Tt1VtolWing();
  for (const Eigen::Vector3d& r_ac : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.05, 0.01, -0.02)}) {
    WingParams q = p;
    q.r_ac_B = r_ac;
    const WingLoads<double> r = Loads(q, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.3, -0.2, 0.1), Deg(5), Deg(-3));
    EXPECT_EQ(r.wrench.F_B, Eigen::Vector3d::Zero());
    EXPECT_EQ(r.wrench.M_B, Eigen::Vector3d::Zero());
    EXPECT_EQ(r.lift, 0.0);
    EXPECT_EQ(r.drag, 0.0);
    EXPECT_EQ(r.air.V_a, 0.0);
    EXPECT_EQ(r.air.alpha, 0.0);
    EXPECT_EQ(r.air.beta, 0.0);
  }
}

TEST(WingAcceptance, W4CoefficientTableAndMaxLift) {
  const WingParams p = Tt1VtolWing();
  const double alpha_deg[] = {-15, 0, 5, 10, 12, 15, 20, 45, 90, 135, 180};
  const double C_L[] = {-0.5569689899, 0.04999979342, 0.3379414045, 0.6206674165, 0.7073523293, 0.6069689899,
                        0.3959375194,  0.6,           0,            -0.6,         0};
  const double C_D[] = {0.1158292208, 0.03034443015, 0.04573669689, 0.08375882826, 0.1040604673, 0.1277319216,
                        0.1711109533, 0.63,          1.23,          0.63,          0.03};
  const double C_m[] = {0.07500279555, 0.01999991737, 0.002542053247, -0.0153742533, -0.02464049021, -0.05500279555,
                        -0.1019421289, -0.2121320344, -0.3,           -0.2121320344, 0};
  for (int i = 0; i < 11; ++i) {
    const WingCoefficients<double> k = CalcWingCoefficients<double>(p, Deg(alpha_deg[i]));
    const std::string at = " at alpha = " + std::to_string(alpha_deg[i]);
    // "≈ 0" in the spec (sin 90° cos 90°, sin 180° in double): absolute, a few ulp of C_N90.
    const auto check = [&](double got, double expected, const char* name) {
      if (expected == 0)
        EXPECT_NEAR(got, 0, 1e-15) << name << at;
      else
        ExpectRel(got, expected, 1e-9, name + at);
    };
    check(k.C_L, C_L[i], "C_L");
    check(k.C_D, C_D[i], "C_D");
    check(k.C_m, C_m[i], "C_m");
    EXPECT_NEAR(k.blend.sigma + k.blend.one_minus_sigma, 1.0, 2 * kEps) << at;
  }
  const MaxLiftCoefficient m = CalcMaxLiftCoefficient(p);
  ExpectRel(m.C_L_max, 0.719730508, 1e-9, "C_L,max");
  ExpectRel(m.alpha * kRadToDeg, 12.83057833, 1e-9, "alpha at C_L,max");
  // It is a maximum: dC_L/dα = 0 there, and C_L is lower on either side.
  const WingCoefficients<AD> k = CalcWingCoefficients<AD>(p, AD(m.alpha, AD::DerType::Unit(0)));
  EXPECT_NEAR(k.C_L.derivatives()[0], 0, 1e-12);
  EXPECT_LT(CalcWingCoefficients<double>(p, m.alpha - 1e-4).C_L, m.C_L_max);
  EXPECT_LT(CalcWingCoefficients<double>(p, m.alpha + 1e-4).C_L, m.C_L_max);
}

// ---- the stall blend ----

TEST(WingStallBlend, EqualsTheExponentialFormAndNeverOverflows) {
  const WingParams p = Tt1VtolWing();
  for (double alpha_deg = -179.5; alpha_deg <= 180; alpha_deg += 0.5) {
    const double a = Deg(alpha_deg);
    const double e_minus = std::exp(-p.stall_rate * (a - p.stall_angle)), e_plus = std::exp(p.stall_rate * (a + p.stall_angle));
    const double sigma = (1 + e_minus + e_plus) / ((1 + e_minus) * (1 + e_plus));
    const StallBlend<double> s = CalcStallBlend<double>(p, a);
    EXPECT_NEAR(s.sigma, sigma, 4 * kEps * sigma) << alpha_deg;
    EXPECT_NEAR(s.one_minus_sigma, e_minus * e_plus / ((1 + e_minus) * (1 + e_plus)),
                8 * kEps * s.one_minus_sigma) << alpha_deg;
  }
  // σ is symmetric in α (both stalls share M and α₀), 1/2 at ±α₀ to within e^{−2Mα₀}.
  EXPECT_NEAR(CalcStallBlend<double>(p, p.stall_angle).sigma, 0.5, 1e-11);
  EXPECT_NEAR(CalcStallBlend<double>(p, -p.stall_angle).sigma, 0.5, 1e-11);
  // Any M > 0 and any α: finite, in [0, 1], finite AutoDiff derivatives (the exponential form
  // overflows to inf/inf = NaN for M (π + α₀) > 709).
  for (const double M : {1e-3, 1.0, 50.0, 1e3, 1e6, 1e300}) {
    WingParams q = p;
    q.stall_rate = M;
    for (double alpha_deg = -180; alpha_deg <= 180; alpha_deg += 0.25) {
      const StallBlend<AD> s = CalcStallBlend<AD>(q, AD(Deg(alpha_deg), AD::DerType::Unit(0)));
      ASSERT_TRUE(std::isfinite(s.sigma.value()) && std::isfinite(s.one_minus_sigma.value())) << M << " " << alpha_deg;
      EXPECT_GE(s.sigma.value(), 0);
      EXPECT_LE(s.sigma.value(), 1);
      EXPECT_TRUE(s.sigma.derivatives().allFinite()) << M << " " << alpha_deg;
      const WingCoefficients<AD> k = CalcWingCoefficients<AD>(q, AD(Deg(alpha_deg), AD::DerType::Unit(0)));
      EXPECT_TRUE(std::isfinite(k.C_L.value()) && std::isfinite(k.C_D.value()) && std::isfinite(k.C_m.value()));
      EXPECT_TRUE(k.C_L.derivatives().allFinite() && k.C_D.derivatives().allFinite() &&
                  k.C_m.derivatives().allFinite());
    }
  }
}

// ---- air data ----

TEST(WingAirAngles, DefinitionsAndGuards) {
  const AirAngles<double> a = CalcAirAngles<double>(Eigen::Vector3d(3, 4, -12));
  EXPECT_NEAR(a.V_a, 13, 1e-14);
  EXPECT_NEAR(a.V_xz, std::sqrt(153.0), 1e-14);
  EXPECT_EQ(a.alpha, std::atan2(-12.0, 3.0));
  EXPECT_EQ(a.beta, std::atan2(4.0, std::sqrt(153.0)));
  // Backward flight: α = ±π at w = ±0 (the range is (−π, π]).
  EXPECT_EQ(CalcAirAngles<double>(Eigen::Vector3d(-5, 0, 0)).alpha, kPi);
  // Vertical descent (air from below, w_a > 0): α = +90°.
  EXPECT_EQ(CalcAirAngles<double>(Eigen::Vector3d(0, 0, 3)).alpha, kPi / 2);
  // Crosswind and rest: the guarded angles are 0 with zero derivatives.
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(0, -2, 0), Eigen::Vector3d(0, 0, 0)}) {
    Vector3<AD> v_ad;
    for (int i = 0; i < 3; ++i) v_ad[i] = AD(v[i], AD::DerType::Unit(i));
    const AirAngles<AD> g = CalcAirAngles<AD>(v_ad);
    EXPECT_EQ(g.alpha.value(), 0.0);
    EXPECT_EQ(g.V_xz.value(), 0.0);
    EXPECT_TRUE(g.alpha.derivatives().isZero(0));
    EXPECT_TRUE(g.V_xz.derivatives().isZero(0));
    EXPECT_TRUE(g.beta.derivatives().allFinite());
    EXPECT_TRUE(g.V_a.derivatives().allFinite());
  }
  EXPECT_EQ(CalcAirAngles<double>(Eigen::Vector3d(0, -2, 0)).beta, -kPi / 2);
}

// ---- continuity at the special points of §2 ----

TEST(WingContinuity, AcrossBackwardFlightTheConeAndRest) {
  WingParams p = Tt1VtolWing();
  p.r_ac_B = {0.02, 0, -0.01};
  const Eigen::Vector3d w{0.4, -0.3, 0.2};
  // α jumps from +π to −π at w_a = 0 in backward flight; the wrench does not (to 1e-12 N).
  const WingLoads<double> up = Loads(p, Eigen::Vector3d(-10, 1, 1e-13), w, 0.1, -0.2);
  const WingLoads<double> down = Loads(p, Eigen::Vector3d(-10, 1, -1e-13), w, 0.1, -0.2);
  EXPECT_GT(up.air.alpha - down.air.alpha, 6.28);
  EXPECT_LT((up.wrench.F_B - down.wrench.F_B).norm(), 1e-12);
  EXPECT_LT((up.wrench.M_B - down.wrench.M_B).norm(), 1e-12);
  // Towards the cone V_xz = 0 from any direction in the x–z plane: the crosswind wrench.
  const WingLoads<double> cone = Loads(p, Eigen::Vector3d(0, 5, 0), w, 0.1, -0.2);
  for (double phi = 0; phi < 2 * kPi; phi += 0.3) {
    const double eps = 1e-9;
    const WingLoads<double> near = Loads(p, Eigen::Vector3d(eps * std::cos(phi), 5, eps * std::sin(phi)), w, 0.1, -0.2);
    EXPECT_LT((near.wrench.F_B - cone.wrench.F_B).norm(), 1e-8) << phi;
    EXPECT_LT((near.wrench.M_B - cone.wrench.M_B).norm(), 1e-8) << phi;
  }
  // Towards rest: |wrench| = O(V_a) (the rate terms are linear in V_a).
  for (double scale : {1e-3, 1e-6, 1e-9}) {
    const WingLoads<double> r = Loads(p, scale * Eigen::Vector3d(0.6, -0.48, 0.64), w, 0.1, -0.2);
    EXPECT_LT(r.wrench.F_B.norm(), 0.1 * scale);
    EXPECT_LT(r.wrench.M_B.norm(), 0.1 * scale);
  }
}

// ---- AutoDiff vs central differences, double vs AutoDiff ----

constexpr int kIn = 9;   // u, v, w, p, q, r, η_l, η_r, ρ
constexpr int kOut = 8;  // F (3), M (3), L, D

template <typename T> Eigen::Matrix<T, kOut, 1> WingOutputs(const WingParams& p, const Eigen::Matrix<T, kIn, 1>& x) {
  const WingLoads<T> r = CalcWingLoads<T>(p, x.template head<3>(), x.template segment<3>(3), x[6], x[7], x[8]);
  Eigen::Matrix<T, kOut, 1> y;
  y << r.wrench.F_B, r.wrench.M_B, r.lift, r.drag;
  return y;
}

struct AdCheck {
  Eigen::Matrix<double, kOut, 1> value;
  Eigen::Matrix<double, kOut, kIn> jacobian;
};

AdCheck WingAutoDiff(const WingParams& p, const Eigen::Matrix<double, kIn, 1>& x) {
  Eigen::Matrix<AD, kIn, 1> x_ad;
  for (int j = 0; j < kIn; ++j) x_ad[j] = AD(x[j], AD::DerType::Unit(j));
  const Eigen::Matrix<AD, kOut, 1> y = WingOutputs<AD>(p, x_ad);
  AdCheck out;
  for (int i = 0; i < kOut; ++i) {
    out.value[i] = y[i].value();
    out.jacobian.row(i) = y[i].derivatives().head<kIn>().transpose();
  }
  return out;
}

/// double and AutoDiff values agree (scalar_agreement.hpp: bit for bit without FMA contraction).
void ExpectSameOutputs(const Eigen::Matrix<double, kOut, 1>& ad, const Eigen::Matrix<double, kOut, 1>& d) {
  const double scale = d.lpNorm<Eigen::Infinity>();
  for (int i = 0; i < kOut; ++i) ExpectSameValue(ad[i], d[i], scale, ("output " + std::to_string(i)).c_str());
}

// Central differences. Their error is the truncation h²|f'''|/6 plus the round-off ≈ ε|f|/h. The
// third derivative is largest through the stall blend (σ''' ~ M³ = 1.25e5 per rad³, α' ≤ 1/V_xz,
// f ∝ q̄ ∝ V²): |f'''| ≲ 1.5e4/V_xz. Two bands:
//  * 200 points with 0.5 ≤ V_xz, V_a ≤ 30 m/s, steps h_j = 1e-6 max(1, |x_j|): truncation ≲ 5e-9,
//    round-off ≲ 2e-16 · 60 N / 1e-6 ≈ 1e-8; bound 1e-7 (1 + |J|) + 100 ε‖f‖∞/h.
//  * 60 slow points, 1e-4 ≤ V_a ≤ 0.5 m/s (log-uniform), velocity steps h = 1e-7 V_a (the
//    derivatives scale with V_a there): truncation ≲ 3e-10 V_a, round-off ≈ 2e-10 V_a; bound
//    1e-7 (|J| + V_a) + 100 ε‖f‖∞/h.
// Both are far below any wrong derivative (Jacobian entries 1e-3 … 10 in the first band).
TEST(WingJacobian, AutoDiffEqualsCentralDifferencesAtRandomPoints) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(-1, 1), speed(0.5, 30), log_slow(std::log(1e-4), std::log(0.5)),
      rate(-3, 3), eta(-0.6, 0.6), rho(0.7, 1.4);
  int tested = 0;
  double worst = 0;
  constexpr int kFast = 200, kSlow = 60;
  while (tested < kFast + kSlow) {
    const bool slow = tested >= kFast;
    WingParams p = Tt1VtolWing();
    p.r_ac_B = tested % 2 ? Eigen::Vector3d{0.04 * unit(rng), 0.04 * unit(rng), 0.04 * unit(rng)} : Eigen::Vector3d::Zero();
    Eigen::Vector3d dir{unit(rng), unit(rng), unit(rng)};
    if (dir.norm() < 0.1 || dir.norm() > 1) continue;
    const double Va = slow ? std::exp(log_slow(rng)) : speed(rng);
    const Eigen::Vector3d v = Va * dir.normalized();
    // Away from the kinks: the cone V_xz = 0, and |η| = 0.
    const double V_xz = std::hypot(v[0], v[2]);
    if (slow ? V_xz < 0.3 * Va : (V_xz < 0.05 * Va || V_xz < 0.5)) continue;
    Eigen::Matrix<double, kIn, 1> x;
    x << v[0], v[1], v[2], rate(rng), rate(rng), rate(rng), eta(rng), eta(rng), rho(rng);
    if (std::abs(x[6]) < 1e-3 || std::abs(x[7]) < 1e-3) continue;
    // Not within the difference stencil of α = ±π (the branch of atan2).
    if (v[0] < 0 && std::abs(v[2]) < 1e-3 * Va) continue;
    ++tested;
    const AdCheck ad = WingAutoDiff(p, x);
    const Eigen::Matrix<double, kOut, 1> f = WingOutputs<double>(p, x);
    ExpectSameOutputs(ad.value, f);
    for (int j = 0; j < kIn; ++j) {
      const double h = slow && j < 3 ? 1e-7 * Va : 1e-6 * std::max(1.0, std::abs(x[j]));
      Eigen::Matrix<double, kIn, 1> xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      const Eigen::Matrix<double, kOut, 1> cd = (WingOutputs<double>(p, xp) - WingOutputs<double>(p, xm)) / (2 * h);
      for (int i = 0; i < kOut; ++i) {
        const double tol =
            1e-7 * (std::abs(ad.jacobian(i, j)) + (slow ? Va : 1.0)) + 100 * kEps * f.lpNorm<Eigen::Infinity>() / h;
        const double err = std::abs(ad.jacobian(i, j) - cd[i]);
        worst = std::max(worst, err / tol);
        EXPECT_LE(err, tol) << "d out" << i << "/d in" << j << " at " << x.transpose() << ": AD " << ad.jacobian(i, j)
                            << " CD " << cd[i];
      }
    }
  }
  std::cout << "[ wing AD ] worst |AD - CD| / tol = " << worst << " over " << tested << " points\n";
}

// V_a → 0 (including magnitudes where V_a² is subnormal or underflows) and hover in a pure
// crosswind: the values and all AutoDiff derivatives are finite, and double equals AutoDiff.
TEST(WingJacobian, FiniteAtRestAndInCrosswind) {
  const WingParams p = Tt1VtolWing();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1), rate(-3, 3), eta(-0.6, 0.6);
  for (const double scale : {1e-9, 1e-100, 1e-155, 1e-160, 1e-200, 1e-320, 0.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::Matrix<double, kIn, 1> x;
      x << scale * unit(rng), scale * unit(rng), scale * unit(rng), rate(rng), rate(rng), rate(rng), eta(rng), eta(rng),
          kRho;
      const AdCheck ad = WingAutoDiff(p, x);
      ASSERT_TRUE(ad.value.allFinite()) << scale;
      ASSERT_TRUE(ad.jacobian.allFinite()) << scale << "\n" << ad.jacobian;
      ExpectSameOutputs(ad.value, WingOutputs<double>(p, x));
      // The wrench is O(V_a), and its gradient stays bounded (rate terms: ¼ρSb(C p + C r) v̂).
      EXPECT_LE(ad.value.lpNorm<Eigen::Infinity>(), 1.0 * scale + 1e-300);
      EXPECT_LT(ad.jacobian.lpNorm<Eigen::Infinity>(), 1.0) << scale;
    }
  }
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, kIn, 1> x;
    x << 0, 10 * unit(rng), 0, rate(rng), rate(rng), rate(rng), eta(rng), eta(rng), kRho;
    const AdCheck ad = WingAutoDiff(p, x);
    ASSERT_TRUE(ad.value.allFinite());
    ASSERT_TRUE(ad.jacobian.allFinite()) << ad.jacobian;
    ExpectSameOutputs(ad.value, WingOutputs<double>(p, x));
  }
}

// ---- WingParams::Validate ----

TEST(WingValidate, AcceptsTt1VtolAndBoundaryValues) {
  EXPECT_NO_THROW(Tt1VtolWing().Validate());
  WingParams p = Tt1VtolWing();
  p.efficiency = 1;
  p.C_N_90 = 0;
  p.stall_angle = Deg(44.9);
  EXPECT_NO_THROW(p.Validate());
  EXPECT_NEAR(Tt1VtolWing().chord(), 0.26316, 1e-5);      // §7
  EXPECT_NEAR(Tt1VtolWing().aspect_ratio(), 2.888, 1e-3);  // §7
}


TEST(WingValidate, RejectsEveryBound) {
  const auto with = [](const std::function<void(WingParams&)>& change) {
    WingParams p = Tt1VtolWing();
    change(p);
    return p;
  };
  for (double bad : {0.0, -0.2}) {
    ExpectRejected(with([&](WingParams& p) { p.area = bad; }), "area");
    ExpectRejected(with([&](WingParams& p) { p.span = bad; }), "span");
    ExpectRejected(with([&](WingParams& p) { p.efficiency = bad; }), "efficiency");
    ExpectRejected(with([&](WingParams& p) { p.stall_rate = bad; }), "stall_rate");
    ExpectRejected(with([&](WingParams& p) { p.stall_angle = bad; }), "stall_angle");
  }
  ExpectRejected(with([](WingParams& p) { p.efficiency = 1.0000001; }), "efficiency");
  ExpectRejected(with([](WingParams& p) { p.stall_angle = kPi / 4; }), "stall_angle");
  ExpectRejected(with([](WingParams& p) { p.stall_angle = 1.0; }), "stall_angle");
  ExpectRejected(with([](WingParams& p) { p.C_N_90 = -0.01; }), "C_N_90");
  ExpectRejected(WingParams{}, "area");  // a default-constructed wing is not a wing
  ExpectRejected(with([](WingParams& p) { p.area = -1; }), "area", "wing.");
  // Every number must be finite, each named.
  const std::vector<std::pair<std::string, double WingParams::*>> fields = {
      {"area", &WingParams::area},           {"span", &WingParams::span},
      {"efficiency", &WingParams::efficiency}, {"C_L_0", &WingParams::C_L_0},
      {"C_L_alpha", &WingParams::C_L_alpha}, {"C_L_q", &WingParams::C_L_q},
      {"C_L_eta", &WingParams::C_L_eta},     {"C_D_p", &WingParams::C_D_p},
      {"C_D_eta", &WingParams::C_D_eta},     {"stall_rate", &WingParams::stall_rate},
      {"stall_angle", &WingParams::stall_angle}, {"C_N_90", &WingParams::C_N_90},
      {"C_m_0", &WingParams::C_m_0},         {"C_m_alpha", &WingParams::C_m_alpha},
      {"C_m_q", &WingParams::C_m_q},         {"C_m_eta", &WingParams::C_m_eta},
      {"C_Y_beta", &WingParams::C_Y_beta},   {"C_Y_p", &WingParams::C_Y_p},
      {"C_Y_r", &WingParams::C_Y_r},         {"C_l_beta", &WingParams::C_l_beta},
      {"C_l_p", &WingParams::C_l_p},         {"C_l_r", &WingParams::C_l_r},
      {"C_l_eta", &WingParams::C_l_eta},     {"C_n_beta", &WingParams::C_n_beta},
      {"C_n_p", &WingParams::C_n_p},         {"C_n_r", &WingParams::C_n_r},
      {"C_n_eta", &WingParams::C_n_eta}};
  EXPECT_EQ(fields.size(), 27u);
  for (const auto& [name, member] : fields)
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()}) {
      WingParams p = Tt1VtolWing();
      p.*member = bad;
      ExpectRejected(p, name);
    }
  for (int i = 0; i < 3; ++i) {
    WingParams p = Tt1VtolWing();
    p.r_ac_B[i] = std::numeric_limits<double>::quiet_NaN();
    ExpectRejected(p, "r_ac_B[" + std::to_string(i) + "]");
  }
}

}  // namespace
}  // namespace tiltrotor
