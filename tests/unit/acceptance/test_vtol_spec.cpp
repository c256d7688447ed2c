// SPDX-License-Identifier: GPL-3.0-or-later
// VTOL_SPEC §9 acceptance tests W-6 … W-9 (the full tt1-vtol vehicle: RHS, airplane, hover and
// min-power trims, the conversion corridor, the airplane trim's speed limits) and the consequences
// stated in §7, at the spec's tolerances: 1e-9 relative on the RHS, 1e-6 relative on Newton trims,
// min-power trims P to 1e-6 relative and angles to 0.05°, corridor edges ±1° on the 1° grid.
//
// Every trim is also checked against the rules of §5 independently of the trim's own bookkeeping:
// the residual and α are recomputed from the model at the trim's (x, u), the input ranges are read
// from the vehicle file, the kinematics (level flight at V, Ω = 0) from the state.
//
// Robustness: a trim must not depend on how it was started (cold as `tiltrotor trim` does, or warm
// from a neighbour as the corridor does), and the airplane speed limits not on the airspeed grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "tiltrotor/analysis/corridor.hpp"
#include "tiltrotor/analysis/forward_trim.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/math/rotation.hpp"

namespace tiltrotor {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
constexpr double kG = 9.80665;

// VTOL_SPEC §7, written here from the spec (not read from the vehicle file) for the independent checks.
constexpr double kPropD = 0.1778;
constexpr double kCT[3] = {0.1167, 0.0144, -0.1480};
constexpr double kCQ[3] = {0.0088, 0.0129, -0.0216};
constexpr double kWingS = 0.20;
constexpr double kMass = 1.0;
// VTOL_SPEC §9 W-4: max C_L and its angle (the reference implementation's numbers).
constexpr double kClMaxSpec = 0.719730508, kAlphaClMaxSpecDeg = 12.83057833;

const char* const kVehicleFile = "configs/vehicles/tt1-vtol.yaml";
VehicleParams Tt1Vtol() { return LoadVehicle(test::SourcePath(kVehicleFile)); }

/// |got − want| ≤ rel·|want| (with an absolute floor `abs` for expected zeros).
void ExpectRel(double got, double want, double rel, const std::string& what, double abs = 0) {
  EXPECT_NEAR(got, want, std::max(rel * std::abs(want), abs)) << what;
}

double Rho0() { return IsaAtmosphere(0.0).density; }

/// Independent check of the rules of VTOL_SPEC §5 for a level trim at airspeed V (no wind, ψ = 0).
struct RuleCheck {
  double residual = 0;  ///< ‖[V̇, Ω̇]‖∞ recomputed from the model
  double kinematics = 0;  ///< ‖R v_B − [V, 0, 0]‖ + ‖Ω‖: is it the level trim at V?
  double alpha = 0, beta = 0;  ///< recomputed from x (still air)
  bool inputs_in_range = true;
  bool wing_matters = false;
  std::vector<std::string> broken;
  bool feasible() const { return broken.empty(); }
};

RuleCheck CheckRules(const Model<double>& model, const VehicleParams& file, const Vector12<double>& x,
                     const InputVector<double>& u, double V) {
  RuleCheck c;
  const int m = model.num_inputs();
  EXPECT_EQ(u.size(), 7);
  const Vector12<double> f = model.EulerDerivative(x, u, InputVector<double>::Zero(m), Eigen::Vector3d::Zero());
  for (int k : {3, 4, 5, 9, 10, 11}) c.residual = std::max(c.residual, std::abs(f[k]));
  const Eigen::Matrix3d R = RotationFromEuler(x[6], x[7], x[8]);
  c.kinematics = (R * x.segment<3>(3) - Eigen::Vector3d(V, 0, 0)).norm() + x.tail<3>().norm();
  const double ua = x[3], va = x[4], wa = x[5];
  c.alpha = (ua * ua + wa * wa) > 0 ? std::atan2(wa, ua) : 0.0;
  c.beta = (ua * ua + va * va + wa * wa) > 0 ? std::atan2(va, std::hypot(ua, wa)) : 0.0;
  // Ranges from the vehicle file; a slack of 1e-9 (relative to max(1, |bound|)) for the solver's last digits.
  const auto in = [&](double v, double lo, double hi, const char* name) {
    const double slack_lo = 1e-9 * std::max(1.0, std::abs(lo)), slack_hi = 1e-9 * std::max(1.0, std::abs(hi));
    if (!(v >= lo - slack_lo && v <= hi + slack_hi)) {
      c.inputs_in_range = false;
      c.broken.push_back(std::string(name) + " out of range");
    }
  };
  const char* omega_names[3] = {"omega_l", "omega_r", "omega_b"};
  for (int i = 0; i < 3; ++i) in(u[i], file.rotors[i].omega_min, file.rotors[i].omega_max, omega_names[i]);
  in(u[3], file.tilt.delta_min, file.tilt.delta_max, "delta_l");
  in(u[4], file.tilt.delta_min, file.tilt.delta_max, "delta_r");
  in(u[5], -file.elevons->eta_max, file.elevons->eta_max, "eta_l");
  in(u[6], -file.elevons->eta_max, file.elevons->eta_max, "eta_r");
  if (!(c.residual <= 1e-9)) c.broken.push_back("residual");
  if (!(c.kinematics <= 1e-9 * std::max(1.0, V))) c.broken.push_back("not the level trim at V");
  if (!(std::abs(x[7]) <= 30 * kDeg + 1e-12)) c.broken.push_back("theta");
  if (!(std::abs(x[6]) <= 5 * kDeg + 1e-12)) c.broken.push_back("phi");
  const double Va = x.segment<3>(3).norm();
  c.wing_matters = 0.5 * Rho0() * Va * Va * kWingS * kClMaxSpec >= 0.2 * kMass * kG;
  if (c.wing_matters && !(c.alpha <= file.wing->stall_angle - 3 * kDeg + 1e-12)) c.broken.push_back("alpha");
  return c;
}

/// Shaft power Σ Q_i ω_i of §4 written out independently (V_ax of each rotor from the model).
double IndependentShaftPower(const Model<double>& model, const Vector12<double>& x, const InputVector<double>& u) {
  const auto ops = model.RotorOperatingPoints(x, u, Eigen::Vector3d::Zero());
  double P = 0;
  for (int i = 0; i < 3; ++i) {
    const double rho = ops[i].density, n = u[i] / (2 * kPi), V = ops[i].inflow, Vp = std::max(V, 0.0);
    const double D = kPropD;
    const double Q = std::max(0.0, rho * (kCQ[0] * std::pow(D, 5) * n * n + kCQ[1] * std::pow(D, 4) * n * V +
                                          kCQ[2] * std::pow(D, 3) * Vp * Vp));
    P += Q * u[i];
  }
  return P;
}

/// The trims of one tt1-vtol model at ISA h = 0 (shared by the tests of this file).
class VtolTrims : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    file_ = std::make_unique<VehicleParams>(Tt1Vtol());
    model_ = std::make_unique<Model<double>>(*file_, EnvironmentParams{});
    solver_ = std::make_unique<ForwardTrimSolver>(*model_);
  }
  static void TearDownTestSuite() {
    solver_.reset();
    model_.reset();
    file_.reset();
  }
  static ForwardTrim Solve(ForwardTrimMode mode, double V, double tilt_deg = 0) {
    ForwardTrimSpec s;
    s.mode = mode;
    s.airspeed = V;
    s.collective_tilt = tilt_deg * kDeg;
    return solver_->Solve(s);
  }
  static double PHover() {
    const HoverTrim h = SolveHoverTrim(*model_);
    return IndependentShaftPower(*model_, h.x, h.u);
  }
  static inline std::unique_ptr<VehicleParams> file_;
  static inline std::unique_ptr<Model<double>> model_;
  static inline std::unique_ptr<ForwardTrimSolver> solver_;
};

// ---------------------------------------------------------------- W-6: the full RHS
TEST(VtolW6, FullRightHandSideAtIsa100m) {
  const Model<double> m(Tt1Vtol(), EnvironmentParams{});
  ASSERT_EQ(m.num_inputs(), 7);
  EXPECT_EQ(m.layout().names(),
            (std::vector<std::string>{"omega_l", "omega_r", "omega_b", "delta_l", "delta_r", "eta_l", "eta_r"}));
  ExpectRel(IsaAtmosphere(100.0).density, 1.213282967, 1e-9, "ISA density at 100 m");
  Vector12<double> x;
  x << 0, 0, -100, 16, 0, 1.2, 0, 0.05, 0, 0.1, -0.05, 0.02;
  InputVector<double> u(7);
  u << 800, 810, 0, 1.5, 1.52, 0.02, -0.01;
  // The density the model uses at this point is the ISA one at h = 100 m.
  const auto ops = m.RotorOperatingPoints(x, u, Eigen::Vector3d::Zero());
  for (int i = 0; i < 3; ++i) ExpectRel(ops[i].density, 1.213282967, 1e-9, "rotor density");
  const Vector12<double> f = m.EulerDerivative(x, u, InputVector<double>::Zero(7), Eigen::Vector3d::Zero());
  const double want[12] = {16.03997917,  0,           0.3988336041, 0.2993570015, -0.1899690192, -0.5046826233,
                           0.1010008342, -0.05,       0.02002502607, 2.711630874,  1.94212237,    -0.5952685952};
  for (int i = 0; i < 12; ++i)
    ExpectRel(f[i], want[i], 1e-9, "xdot[" + std::to_string(i) + "] (" + StateNames()[i] + ")", 1e-12);
  // The wing is part of it: without the wing component the pitch and roll accelerations change.
  VehicleParams no_wing = Tt1Vtol();
  no_wing.components.Set("wing", false);
  const Vector12<double> g =
      Model<double>(no_wing, EnvironmentParams{}).EulerDerivative(x, u, InputVector<double>::Zero(7), Eigen::Vector3d::Zero());
  EXPECT_GT(std::abs(g[5] - f[5]), 1.0);  // the lift: ≈ 8 N at 16 m/s on a 1 kg vehicle
}

// ---------------------------------------------------------------- W-7: airplane trims
TEST_F(VtolTrims, W7AirplaneTrims) {
  struct Row {
    double V, theta_deg, omega, eta_deg, P;
  };
  const Row rows[] = {{12, 8.678538807, 656.2425671, -2.000726922, 25.63683859},
                      {16, 4.435153008, 804.8026914, 0.8625107687, 41.60687218},
                      {20, 2.442652725, 982.858108, 2.191240367, 72.43880427}};
  const ActuatorLayout& L = model_->layout();
  for (const Row& r : rows) {
    SCOPED_TRACE("V = " + std::to_string(r.V));
    const ForwardTrim t = Solve(ForwardTrimMode::kAirplane, r.V);
    ASSERT_TRUE(t.converged) << t.message;
    EXPECT_TRUE(t.feasible) << (t.violations.empty() ? "" : t.violations.front());
    const RuleCheck c = CheckRules(*model_, *file_, t.x, t.u, r.V);
    EXPECT_TRUE(c.feasible()) << c.broken.size();
    EXPECT_LE(c.residual, 1e-9);
    // The airplane configuration: δ = 90°, tail stopped (held, exactly).
    EXPECT_EQ(t.u[L.tilt(kLeft)], kPi / 2);
    EXPECT_EQ(t.u[L.tilt(kRight)], kPi / 2);
    EXPECT_EQ(t.u[L.omega(kBack)], 0.0);
    ExpectRel(t.x[7] / kDeg, r.theta_deg, 1e-6, "theta");
    ExpectRel(c.alpha / kDeg, r.theta_deg, 1e-6, "alpha = theta (level flight)");
    ExpectRel(t.alpha, c.alpha, 1e-12, "the trim's own alpha");
    ExpectRel(t.u[L.omega(kLeft)], r.omega, 1e-6, "omega_l");
    ExpectRel(t.u[L.omega(kRight)], r.omega, 1e-6, "omega_r");
    ExpectRel(t.u[L.surface(kElevonLeft)] / kDeg, r.eta_deg, 1e-6, "eta_l");
    ExpectRel(t.u[L.surface(kElevonRight)] / kDeg, r.eta_deg, 1e-6, "eta_r");
    ExpectRel(IndependentShaftPower(*model_, t.x, t.u), r.P, 1e-6, "P (independent)");
    ExpectRel(t.shaft_power, r.P, 1e-6, "P (the trim's)");
    // φ = 0 and symmetric: the mirror-image rotors and elevons agree far beyond the spec tolerance.
    EXPECT_LE(std::abs(t.x[6]), 1e-9);
    EXPECT_LE(std::abs(c.beta), 1e-9);
    EXPECT_LE(std::abs(t.u[0] - t.u[1]), 1e-7 * t.u[0]);
    EXPECT_LE(std::abs(t.u[5] - t.u[6]), 1e-9);
    if (r.V == 16) {
      const auto ops = model_->RotorOperatingPoints(t.x, t.u, Eigen::Vector3d::Zero());
      ExpectRel(ops[kLeft].loads.thrust, 1.088100662, 1e-6, "T_l");
      ExpectRel(ops[kRight].loads.thrust, 1.088100662, 1e-6, "T_r");
      ExpectRel(t.thrust[kLeft], 1.088100662, 1e-6, "T_l (the trim's)");
      const double J = ops[kLeft].inflow / (t.u[0] / (2 * kPi) * kPropD);
      ExpectRel(J, 0.7004485266, 1e-6, "J");
      // The axial inflow at δ = 90° and Ω = 0 is u_a = V cos α (§4).
      ExpectRel(ops[kLeft].inflow, r.V * std::cos(c.alpha), 1e-12, "V_ax");
    }
  }
}

// ---------------------------------------------------------------- W-8: hover and min-power
TEST_F(VtolTrims, W8HoverTrimAndPowerRatio) {
  const HoverTrim h = SolveHoverTrim(*model_);
  ASSERT_EQ(h.u.size(), 7);
  const double want[5] = {951.7394625, 949.615239, 950.4134926, -0.03328169772, 0.0334308174};
  for (int i = 0; i < 5; ++i) ExpectRel(h.u[i], want[i], 1e-6, "u*[" + std::to_string(i) + "]");
  EXPECT_EQ(h.u[5], 0.0);
  EXPECT_EQ(h.u[6], 0.0);
  EXPECT_LE(h.residual, 1e-9);
  const double P_hover = IndependentShaftPower(*model_, h.x, h.u);
  ExpectRel(P_hover, 125.0313924, 1e-6, "P_hover");
  const ForwardTrim a16 = Solve(ForwardTrimMode::kAirplane, 16);
  ASSERT_TRUE(a16.converged);
  ExpectRel(IndependentShaftPower(*model_, a16.x, a16.u) / P_hover, 0.3327714026, 1e-6, "P_airplane(16)/P_hover");
}

TEST_F(VtolTrims, W8MinPowerTrims) {
  struct Row {
    double V, tilt_deg, alpha_deg, P;
  };
  // V = 0: α is undefined in hover (NaN here: not compared); δ_c not listed either.
  const double kNone = std::nan("");
  const Row rows[] = {{0, kNone, kNone, 125.0313921},      {4, 20.00, 12.37, 98.6925476},
                      {8, 29.33, 12.00, 38.54792348},      {12, 71.22, 7.922, 24.78980909},
                      {16, 70.21, 3.866, 40.76407676},     {20, 71.37, 1.961, 71.53409666}};
  const ActuatorLayout& L = model_->layout();
  for (const Row& r : rows) {
    SCOPED_TRACE("V = " + std::to_string(r.V));
    const ForwardTrim t = Solve(ForwardTrimMode::kMinPower, r.V);
    EXPECT_TRUE(t.feasible) << (t.violations.empty() ? "" : t.violations.front());
    const RuleCheck c = CheckRules(*model_, *file_, t.x, t.u, r.V);
    EXPECT_TRUE(c.feasible()) << (c.broken.empty() ? "" : c.broken.front());
    ExpectRel(IndependentShaftPower(*model_, t.x, t.u), r.P, 1e-6, "P (independent)");
    ExpectRel(t.shaft_power, r.P, 1e-6, "P (the trim's)");
    const double tilt = 0.5 * (t.u[L.tilt(kLeft)] + t.u[L.tilt(kRight)]) / kDeg;
    if (!std::isnan(r.tilt_deg)) {
      EXPECT_NEAR(tilt, r.tilt_deg, 0.05) << "delta_c";
    }
    if (!std::isnan(r.alpha_deg)) {
      EXPECT_NEAR(c.alpha / kDeg, r.alpha_deg, 0.05) << "alpha";
    }
    if (r.V == 4) {
      EXPECT_NEAR(t.x[7] / kDeg, 12.37, 0.05) << "theta = alpha";
      EXPECT_NEAR(t.u[L.surface(kElevonLeft)] / kDeg, 30, 0.05) << "elevons at +30 deg";
      EXPECT_NEAR(t.u[L.surface(kElevonRight)] / kDeg, 30, 0.05) << "elevons at +30 deg";
    }
    if (r.V == 8) {
      EXPECT_NEAR(c.alpha / kDeg, 12.0, 1e-6) << "the stall rule binds";
    }
    if (r.V == 12) {
      EXPECT_LE(t.u[L.omega(kBack)], 1e-6) << "tail stopped";
      EXPECT_EQ(t.thrust[kBack], 0.0);
    }
  }
}

// Not a spec value: the rule TrimRules::surface_margin (lqr-corridor's trims, docs/control-lqr.md).
// At 4 m/s the least power puts both elevons on their +30° stop (W-8 above); with a 15° margin
// the same trim keeps them at +15°, still feasible and every other rule met, for a little more power.
TEST_F(VtolTrims, TheSurfaceMarginKeepsTheElevonsOffTheirStops) {
  ForwardTrimSpec s;
  s.mode = ForwardTrimMode::kMinPower;
  s.airspeed = 4;
  s.rules.surface_margin = 15 * kDeg;
  const ForwardTrim t = solver_->Solve(s);
  ASSERT_TRUE(t.feasible) << (t.violations.empty() ? "" : t.violations.front());
  const ActuatorLayout& L = model_->layout();
  for (const int k : {kElevonLeft, kElevonRight}) {
    EXPECT_NEAR(t.u[L.surface(k)] / kDeg, 15, 1e-3) << "on the margin's edge: least power still wants more";
  }
  EXPECT_GT(t.shaft_power, 98.6925476);  // W-8's power at 4 m/s, elevons at +30°
  EXPECT_LT(t.shaft_power, 98.6925476 * 1.05);
  // The same trim judged by the default rules is feasible too; judged with a 20° margin it breaks
  // both elevons' upper limits, by name.
  s.rules.surface_margin = 0;
  EXPECT_TRUE(solver_->Evaluate(s, t.x, t.u).feasible);
  s.rules.surface_margin = 20 * kDeg;
  const ForwardTrim judged = solver_->Evaluate(s, t.x, t.u);
  EXPECT_FALSE(judged.feasible);
  EXPECT_EQ(std::count(judged.broken_rules.begin(), judged.broken_rules.end(), "eta_l_max"), 1);
  EXPECT_EQ(std::count(judged.broken_rules.begin(), judged.broken_rules.end(), "eta_r_max"), 1);
}

// ---------------------------------------------------------------- C_L,max and §7's consequences
TEST_F(VtolTrims, MaxLiftCoefficientAndTheWingRuleThreshold) {
  ExpectRel(solver_->lift_coefficient_max(), kClMaxSpec, 1e-9, "C_L,max");
  ExpectRel(solver_->alpha_at_lift_max() / kDeg, kAlphaClMaxSpecDeg, 1e-9, "alpha at C_L,max");
  // It is a maximum of C_L(α) of §3 (the formula written out here with the §7 numbers).
  const WingParams& w = *file_->wing;
  const auto C_L = [&](double a) {
    const double M = 50, a0 = 15 * kDeg;
    const double em = std::exp(-M * (a - a0)), ep = std::exp(M * (a + a0));
    const double sigma = (1 + em + ep) / ((1 + em) * (1 + ep));
    return (1 - sigma) * (0.05 + 3.3 * a) + sigma * 1.2 * std::sin(a) * std::cos(a);
  };
  const double a_star = solver_->alpha_at_lift_max();
  ExpectRel(C_L(a_star), kClMaxSpec, 1e-9, "C_L(alpha*) by the formula");
  for (double d : {-0.5, -0.05, 0.05, 0.5}) EXPECT_LT(C_L(a_star + d * kDeg), C_L(a_star)) << d;
  EXPECT_EQ(w.stall_angle, 15 * kDeg);
  // The wing "matters" from ½ρV²S C_L,max = 0.2 m g: V = 4.7 m/s (§5).
  const double V_threshold = std::sqrt(0.2 * kMass * kG / (0.5 * Rho0() * kWingS * kClMaxSpec));
  EXPECT_NEAR(V_threshold, 4.7, 0.05);
  EXPECT_FALSE(Solve(ForwardTrimMode::kMinPower, V_threshold - 0.05).wing_matters);
  EXPECT_TRUE(Solve(ForwardTrimMode::kMinPower, V_threshold + 0.05).wing_matters);
}

TEST_F(VtolTrims, Section7CruiseNeedsAThirdOfHoverPower) {
  const double P_hover = PHover();
  const ForwardTrim a16 = Solve(ForwardTrimMode::kAirplane, 16);
  ASSERT_TRUE(a16.feasible);
  // "airplane trim at 16 m/s with α = 4.44°, 1.09 N per front rotor at ω = 805 rad/s (J = 0.70),
  // shaft power 41.6 W against 125.0 W in hover": the rounded numbers of §7.
  EXPECT_NEAR(a16.alpha / kDeg, 4.44, 0.005);
  EXPECT_NEAR(a16.thrust[kLeft], 1.09, 0.005);
  EXPECT_NEAR(a16.u[0], 805, 0.5);
  EXPECT_NEAR(a16.shaft_power, 41.6, 0.05);
  EXPECT_NEAR(P_hover, 125.0, 0.05);
  EXPECT_NEAR(a16.shaft_power / P_hover, 1.0 / 3, 0.01) << "a third of the hover power";
  // "The min-power cruise keeps δ_c ≈ 70° rather than 90° (2 % less power)."
  const ForwardTrim m16 = Solve(ForwardTrimMode::kMinPower, 16);
  ASSERT_TRUE(m16.feasible);
  const double tilt = 0.5 * (m16.u[3] + m16.u[4]) / kDeg;
  EXPECT_NEAR(tilt, 70, 1.0);
  EXPECT_NEAR(1 - m16.shaft_power / a16.shaft_power, 0.02, 0.005);
  EXPECT_LT(m16.shaft_power, a16.shaft_power);
}

TEST_F(VtolTrims, Section4WeakHeaveTermAtHover) {
  // §4: C_T1 > 0 gives "a weak +0.045 1/s heave term at hover": ∂ẇ/∂w = Σ ρ C_T1 D³ n_i cos δ_i / m
  // (V_ax = −w for the vertical rotors); the body drag adds nothing at rest (quadratic in the speed).
  const HoverTrim h = SolveHoverTrim(*model_);
  const Model<AutoDiff16> ad(*file_, EnvironmentParams{});
  const Linearization lin = Linearize(ad, h.x, h.u);
  double expected = 0;
  for (int i = 0; i < 3; ++i) {
    const double c = i < 2 ? std::cos(h.u[3 + i]) : 1.0;
    expected += Rho0() * kCT[1] * std::pow(kPropD, 3) * h.u[i] / (2 * kPi) * c * c / kMass;
  }
  EXPECT_NEAR(lin.A(5, 5), 0.045, 0.0005);
  ExpectRel(lin.A(5, 5), expected, 1e-9, "A(w, w) against the closed form");
}

TEST_F(VtolTrims, MinPowerTrimWhoseWarmStartFailsIsSolvedCold) {
  // Robustness, as for the airplane trim below: a start from the neighbour that does not converge
  // must not read as an infeasible speed. On tt1-vtol with a 0.30-m² wing of 0.95 m span (the same
  // mass, 10 % more inertia) and lqr-corridor's rules (8° from the stall, the elevons 15° inside their stops), the
  // 10 m/s trim started from the 8 m/s one hit the warm start's 40 Ipopt iterations; lqr-scheduled's
  // grid ended there, and its governor held the mission's 16 m/s cruise to 7.2 m/s. From the
  // neighbour the trim is now the cold one: the same least power.
  VehicleParams big = *file_;
  big.wing->area = 0.30;
  big.wing->span = 0.95;
  for (int i = 0; i < 3; ++i) big.inertia(i, i) *= 1.1;  // (J scales the residual's Ω̇ rows: Ipopt's path)
  const Model<double> model(big, EnvironmentParams{});
  ForwardTrimSolver solver(model);
  ForwardTrimSpec s;
  s.mode = ForwardTrimMode::kMinPower;
  s.rules.stall_margin = 8 * kDeg;
  s.rules.surface_margin = 15 * kDeg;
  // lqr-scheduled's chain of neighbours: 2 m/s, just above where the wing comes to matter, 4, 6, 8.
  const double matters = std::sqrt(TrimRules{}.wing_weight_fraction / solver.WingCapacity(1.0, Eigen::Vector3d::Zero())) * (1 + 1e-3);
  std::optional<ForwardTrim> neighbour;
  for (const double V : {2.0, matters, 4.0, 6.0, 8.0}) {
    s.airspeed = V;
    neighbour = solver.Solve(s, neighbour ? &*neighbour : nullptr);
    ASSERT_TRUE(neighbour->feasible) << V << ": " << (neighbour->violations.empty() ? "" : neighbour->violations.front());
  }
  s.airspeed = 10;
  const ForwardTrim warm = solver.Solve(s, &*neighbour);
  const ForwardTrim cold = ForwardTrimSolver(model).Solve(s);
  ASSERT_TRUE(cold.feasible) << (cold.violations.empty() ? "" : cold.violations.front());
  ASSERT_TRUE(warm.feasible) << (warm.violations.empty() ? "" : warm.violations.front());
  EXPECT_NEAR(warm.shaft_power, cold.shaft_power, 1e-6 * cold.shaft_power) << cold.shaft_power;  // both solved cold
}

TEST_F(VtolTrims, AirplaneTrimWarmStartedFromAFarNeighbourConverges) {
  // Robustness: a warm start is a hint. The airplane trim at 24 and 25 m/s converges cold; warm-started
  // from the 16 m/s trim (what ComputeCorridor passes on a coarse airspeed grid) it must converge too,
  // to the same trim.
  const ForwardTrim t16 = Solve(ForwardTrimMode::kAirplane, 16);
  ASSERT_TRUE(t16.converged);
  for (double V : {24.0, 25.0}) {
    SCOPED_TRACE("V = " + std::to_string(V));
    const ForwardTrim cold = Solve(ForwardTrimMode::kAirplane, V);
    ASSERT_TRUE(cold.converged) << cold.message;
    ForwardTrimSpec s;
    s.mode = ForwardTrimMode::kAirplane;
    s.airspeed = V;
    const ForwardTrim warm = solver_->Solve(s, &t16);
    EXPECT_TRUE(warm.converged) << warm.message;
    if (warm.converged) {
      EXPECT_NEAR(warm.u[0], cold.u[0], 1e-6 * cold.u[0]);
    }
  }
}

TEST_F(VtolTrims, AirplaneSpeedLimitsDoNotDependOnTheAirspeedGrid) {
  // `tiltrotor corridor --airspeeds LIST`: the stall and top speeds of the airplane trim are found by
  // bisection between two grid speeds that bracket them, so any grid that brackets them must give
  // W-9's 10.54493636 and 24.02045186 m/s (1e-6 relative). One tilt (90°) keeps the corridor cheap.
  const std::vector<std::vector<double>> grids = {
      {0, 5, 10, 15, 20, 25}, {10, 25}, {0, 12, 25}, {5, 15, 25}, {8, 16, 24, 25}};
  for (const std::vector<double>& g : grids) {
    std::string name;
    for (double v : g) name += std::to_string(static_cast<int>(v)) + " ";
    SCOPED_TRACE("airspeeds " + name);
    CorridorSpec spec;
    spec.airspeeds = g;
    spec.tilts = {90 * kDeg};
    const Corridor c = ComputeCorridor(*model_, spec);
    ASSERT_TRUE(c.stall_speed.has_value());
    ExpectRel(*c.stall_speed, 10.54493636, 1e-6, "stall speed");
    EXPECT_TRUE(c.top_speed.has_value()) << "top speed not found";
    if (c.top_speed) ExpectRel(*c.top_speed, 24.02045186, 1e-6, "V_max");
  }
}

// ---------------------------------------------------------------- W-9: the corridor
class VtolCorridor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    file_ = std::make_unique<VehicleParams>(Tt1Vtol());
    model_ = std::make_unique<Model<double>>(*file_, EnvironmentParams{});
    corridor_ = std::make_unique<Corridor>(ComputeCorridor(*model_, CorridorSpec::Default()));
  }
  static void TearDownTestSuite() {
    corridor_.reset();
    model_.reset();
    file_.reset();
  }
  static const CorridorPoint& Point(int v, int tilt_deg) {
    const std::size_t nt = corridor_->spec.tilts.size();
    return corridor_->points[static_cast<std::size_t>(v) * nt + static_cast<std::size_t>(tilt_deg)];
  }
  static inline std::unique_ptr<VehicleParams> file_;
  static inline std::unique_ptr<Model<double>> model_;
  static inline std::unique_ptr<Corridor> corridor_;
};

struct CorridorRow {
  int V, lo, hi;
};
// VTOL_SPEC §9 W-9, V = 0 … 24 m/s (δ_c in degrees).
constexpr CorridorRow kCorridorRows[] = {{0, 0, 40},   {1, 0, 41},   {2, 0, 41},   {3, 0, 43},   {4, 0, 44},
                                         {5, 0, 22},   {6, 0, 26},   {7, 0, 31},   {8, 0, 40},   {9, 0, 56},
                                         {10, 0, 84},  {11, 0, 95},  {12, 0, 95},  {13, 0, 95},  {14, 2, 95},
                                         {15, 4, 95},  {16, 6, 95},  {17, 7, 95},  {18, 9, 95},  {19, 11, 95},
                                         {20, 14, 95}, {21, 16, 95}, {22, 19, 95}, {23, 22, 95}, {24, 25, 95}};

TEST_F(VtolCorridor, W9GridAndRows0To24) {
  const Corridor& c = *corridor_;
  ASSERT_EQ(c.speeds.size(), 26u);
  ASSERT_EQ(c.spec.tilts.size(), 96u);
  int exact = 0;
  for (const CorridorRow& r : kCorridorRows) {
    SCOPED_TRACE("V = " + std::to_string(r.V));
    const CorridorSpeed& s = c.speeds[static_cast<std::size_t>(r.V)];
    EXPECT_EQ(s.airspeed, r.V);
    // One interval per airspeed (§6), its edges within ±1° of the spec's (the grid tolerance of §9).
    ASSERT_EQ(s.intervals.size(), 1u);
    const double lo = s.intervals[0].first / kDeg, hi = s.intervals[0].second / kDeg;
    EXPECT_NEAR(lo, r.lo, 1 + 1e-9) << "lower edge";
    EXPECT_NEAR(hi, r.hi, 1 + 1e-9) << "upper edge";
    if (std::abs(lo - r.lo) < 1e-9 && std::abs(hi - r.hi) < 1e-9) ++exact;
    // Every point inside the interval is feasible, the ones just outside are not (solved or beyond a grid end).
    for (int d = static_cast<int>(std::lround(lo)); d <= static_cast<int>(std::lround(hi)); ++d)
      EXPECT_TRUE(Point(r.V, d).feasible) << d;
    ASSERT_TRUE(s.min_power.has_value());
  }
  RecordProperty("rows_with_both_edges_exact", exact);
  std::cout << "[ corridor ] rows 0-24 with both edges exactly as in W-9: " << exact << " of 25\n";
}

/// The corridor(δ_c) trim at V: cold, and if that is not feasible warm-started from the airspeed's
/// min-power trim (the corridor itself traces each row from there).
ForwardTrim CorridorTrim(ForwardTrimSolver& solver, double V, double tilt, const ForwardTrim* warm) {
  ForwardTrimSpec spec;
  spec.mode = ForwardTrimMode::kCorridor;
  spec.airspeed = V;
  spec.collective_tilt = tilt;
  ForwardTrim t = solver.Solve(spec);
  if (!t.feasible && warm) t = solver.Solve(spec, warm);
  return t;
}

TEST_F(VtolCorridor, W9WhatBindsAtTheEdges) {
  // "Upper edges: θ = 30° binds at 0–4 m/s, then α ≤ 12° with the elevons at −30° …; lower edges from
  // 14 m/s: ω_max binds". At the last feasible grid tilt of an edge the binding rule is active (α, ω)
  // or within the one grid step of its limit (θ, η), as seen in the trim solved there.
  ForwardTrimSolver solver(*model_);
  for (const CorridorRow& r : kCorridorRows) {
    SCOPED_TRACE("V = " + std::to_string(r.V));
    const CorridorSpeed& s = corridor_->speeds[static_cast<std::size_t>(r.V)];
    ASSERT_EQ(s.intervals.size(), 1u);
    const ForwardTrim* warm = s.min_power ? &*s.min_power : nullptr;
    if (r.V <= 10) {
      const ForwardTrim t = CorridorTrim(solver, r.V, s.intervals[0].second, warm);
      ASSERT_TRUE(t.feasible) << (t.violations.empty() ? "" : t.violations.front());
      const RuleCheck rc = CheckRules(*model_, *file_, t.x, t.u, r.V);
      EXPECT_TRUE(rc.feasible());
      if (r.V <= 4) {
        EXPECT_GT(t.x[7], 29 * kDeg) << "theta near its 30 deg limit";
      } else {
        EXPECT_NEAR(rc.alpha, 12 * kDeg, 1e-6) << "the stall rule is active";
        // The elevons run towards −30° within the last grid step (at 5 m/s, q̄ is so small that they
        // swing from −8° to the limit within that one degree).
        if (r.V >= 6) {
          EXPECT_LT(t.u[5], -25 * kDeg) << "elevons towards -30 deg";
          EXPECT_LT(t.u[6], -25 * kDeg) << "elevons towards -30 deg";
        }
      }
    }
    if (r.V >= 14) {
      const ForwardTrim t = CorridorTrim(solver, r.V, s.intervals[0].first, warm);
      ASSERT_TRUE(t.feasible) << (t.violations.empty() ? "" : t.violations.front());
      EXPECT_TRUE(CheckRules(*model_, *file_, t.x, t.u, r.V).feasible());
      EXPECT_NEAR(std::max(t.u[0], t.u[1]), 1171, 1e-3) << "omega_max is active";
    }
  }
}

TEST_F(VtolCorridor, EveryFeasibleGridPointIsFoundByAColdCorridorTrim) {
  // Robustness: `tiltrotor trim --mode corridor --airspeed V --tilt-deg D` starts cold. Where the
  // corridor (warm-started along its rows) has a feasible trim, the cold solve must find one too, or
  // the command reports "no feasible trim" for a point inside the corridor. Every 4th degree of the
  // rows V = 0, 2, …, 24.
  ForwardTrimSolver solver(*model_);
  int tried = 0, missed = 0;
  std::string list;
  for (int V = 0; V <= 24; V += 2) {
    for (int d = 0; d <= 95; d += 4) {
      if (!Point(V, d).feasible) continue;
      ++tried;
      ForwardTrimSpec spec;
      spec.mode = ForwardTrimMode::kCorridor;
      spec.airspeed = V;
      spec.collective_tilt = d * kDeg;
      const ForwardTrim t = solver.Solve(spec);
      if (!t.feasible) {
        ++missed;
        list += " (" + std::to_string(V) + " m/s, " + std::to_string(d) + " deg)";
      }
    }
  }
  EXPECT_GT(tried, 200);
  EXPECT_EQ(missed, 0) << "cold corridor trims not found at" << list;
}

TEST_F(VtolCorridor, EveryMinPowerTrimOfTheScheduleIsFoundColdToo) {
  // `tiltrotor trim --airspeed V` (min-power, cold) against the corridor's schedule (warm-started from
  // the previous airspeed): the same optimum, P to 1e-6 relative, at every airspeed 0 … 24 m/s.
  ForwardTrimSolver solver(*model_);
  for (int V = 0; V <= 24; ++V) {
    const auto& mp = corridor_->speeds[static_cast<std::size_t>(V)].min_power;
    ASSERT_TRUE(mp.has_value()) << V;
    ForwardTrimSpec spec;
    spec.airspeed = V;
    const ForwardTrim t = solver.Solve(spec);
    EXPECT_TRUE(t.feasible) << "V = " << V << ": " << (t.violations.empty() ? "" : t.violations.front());
    EXPECT_NEAR(t.shaft_power, mp->shaft_power, 1e-6 * mp->shaft_power) << "V = " << V;
  }
}

TEST_F(VtolCorridor, W9MinPowerScheduleEqualsTheMinPowerTrims) {
  // The schedule's trims are warm-started from the previous airspeed: they must be the W-8 optima.
  const double P[] = {125.0313921, 98.6925476, 38.54792348, 24.78980909, 40.76407676, 71.53409666};
  const int V[] = {0, 4, 8, 12, 16, 20};
  for (int k = 0; k < 6; ++k) {
    const auto& mp = corridor_->speeds[static_cast<std::size_t>(V[k])].min_power;
    ASSERT_TRUE(mp.has_value()) << V[k];
    ExpectRel(mp->shaft_power, P[k], 1e-6, "P at V = " + std::to_string(V[k]));
  }
}

TEST_F(VtolCorridor, W9AirplaneStallAndTopSpeed) {
  ASSERT_TRUE(corridor_->stall_speed.has_value());
  ASSERT_TRUE(corridor_->top_speed.has_value());
  ExpectRel(*corridor_->stall_speed, 10.54493636, 1e-6, "stall speed");
  ExpectRel(*corridor_->top_speed, 24.02045186, 1e-6, "V_max");
  // Independently: at the stall speed the airplane trim's α is α₀ − 3° = 12°, at V_max a front rotor
  // reaches ω_max = 1171 rad/s.
  ForwardTrimSolver solver(*model_);
  ForwardTrimSpec s;
  s.mode = ForwardTrimMode::kAirplane;
  s.airspeed = *corridor_->stall_speed;
  const ForwardTrim stall = solver.Solve(s);
  ASSERT_TRUE(stall.converged);
  EXPECT_NEAR(CheckRules(*model_, *file_, stall.x, stall.u, s.airspeed).alpha / kDeg, 12, 1e-6);
  s.airspeed = *corridor_->top_speed;
  const ForwardTrim top = solver.Solve(s);
  ASSERT_TRUE(top.converged);
  EXPECT_NEAR(std::max(top.u[0], top.u[1]), 1171, 1e-5);
}

TEST_F(VtolCorridor, At25MetersPerSecondTheRulesDecide) {
  // VTOL_SPEC §9 says "none at 25"; the implementation finds a corridor there. Neither claim is
  // asserted: the corridor trim at V = 25, δ_c = 45° is checked against the rules of §5 directly.
  ForwardTrimSolver solver(*model_);
  ForwardTrimSpec spec;
  spec.mode = ForwardTrimMode::kCorridor;
  spec.airspeed = 25;
  spec.collective_tilt = 45 * kDeg;
  const ForwardTrim t = solver.Solve(spec);
  ASSERT_EQ(t.u.size(), 7);
  const RuleCheck rc = CheckRules(*model_, *file_, t.x, t.u, 25);
  // The corridor's constraints: the collective tilt and no aileron.
  EXPECT_NEAR(0.5 * (t.u[3] + t.u[4]), 45 * kDeg, 1e-9);
  EXPECT_NEAR(t.u[5], t.u[6], 1e-9);
  std::cout << "[ V = 25, delta_c = 45 ] residual " << rc.residual << ", kinematics " << rc.kinematics
            << ", theta " << t.x[7] / kDeg << " deg, phi " << t.x[6] / kDeg << " deg, alpha " << rc.alpha / kDeg
            << " deg, u = [" << t.u.transpose() << "], P = " << IndependentShaftPower(*model_, t.x, t.u)
            << " W; rules: " << (rc.feasible() ? "feasible" : "infeasible (" + rc.broken.front() + ")")
            << "; implementation: " << (t.feasible ? "feasible" : "infeasible") << "\n";
  // The implementation's verdict and its numbers are those of the rules.
  EXPECT_EQ(t.feasible, rc.feasible());
  EXPECT_NEAR(t.alpha, rc.alpha, 1e-12);
  EXPECT_LE(std::abs(t.residual - rc.residual), 1e-12);
  // And so is the corridor's classification of that grid point.
  const CorridorPoint& p = Point(25, 45);
  if (p.solved) {
    EXPECT_EQ(p.feasible, rc.feasible());
  }
  RecordProperty("v25_delta45_feasible_by_rules", rc.feasible() ? "yes" : "no");
}

}  // namespace
}  // namespace tiltrotor
