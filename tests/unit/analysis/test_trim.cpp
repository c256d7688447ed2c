// SPDX-License-Identifier: GPL-3.0-or-later
// General trim (SolveTrim): hover against MODEL_SPEC AT-5 and the §5 closed form, forward flight,
// climb and descent on TT-1 against an independent force balance (MODEL_SPEC §3.5 drag written out
// here), a coordinated turn against tan φ = V ψ̇ / g and a simulation, fixes, wind and every failure.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "../test_support.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using test::SourcePath;
using test::SpecVehicle;

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kG = 9.80665;

VehicleParams Tt1() { return LoadVehicle(SourcePath("configs/vehicles/tt1.yaml")); }

TrimSpec Flight(double speed, double climb_rate = 0) {
  TrimSpec s;
  s.speed = speed;
  s.climb_rate = climb_rate;
  return s;
}

/// The message of the TrimError that `f` throws ("" if it throws none).
template <typename F> std::string TrimErrorOf(F f) {
  try {
    f();
  } catch (const TrimError& e) {
    return e.what();
  }
  return "";
}

/// Σ T_i n_i of the rotors at input u (MODEL_SPEC (R1)), B.
Eigen::Vector3d RotorForce(const VehicleParams& v, const Vector5d& u) {
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  for (int j = 0; j < 2; ++j)
    F += v.rotors[j].k_T * u[j] * u[j] * Eigen::Vector3d(std::sin(u[3 + j]), 0, -std::cos(u[3 + j]));
  F += v.rotors[kBack].k_T * u[2] * u[2] * Eigen::Vector3d(0, 0, -1);
  return F;
}

/// Body drag of MODEL_SPEC §3.5 at sea level (ISA: ρ = p0/(R T0), Sutherland μ(T0)), written out
/// independently of the library: per-axis form drag plus laminar skin friction (Re < 5e5 here).
Eigen::Vector3d SeaLevelDrag(const AeroParams& a, const Eigen::Vector3d& v_a) {
  const double T0 = 288.15, rho = 101325 / (287.05287 * T0), mu = 1.458e-6 * std::pow(T0, 1.5) / (T0 + 110.4);
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  for (int j = 0; j < 3; ++j) {
    F[j] -= 0.5 * rho * a.cd[j] * a.area[j] * std::abs(v_a[j]) * v_a[j];
    Eigen::Vector3d t = v_a;
    t[j] = 0;
    if (t.norm() == 0) continue;
    const double Re = rho * t.norm() * a.reference_length / mu;
    EXPECT_LT(Re, 5e5);  // laminar branch only
    F -= 0.5 * rho * (1.328 / std::sqrt(Re)) * a.wetted_area[j] * t.norm() * t;
  }
  return F;
}

// ------------------------------------------------------------------------------------------ hover
TEST(Trim, HoverReproducesAt5AndTheClosedForm) {
  const Model<double> m(SpecVehicle(), {});
  const TrimResult t = SolveTrim(m);
  Vector5d v_spec, u_spec;
  v_spec << -0.104282407385, 7.839526532923, 0.104282407385, 7.851113467077, 3.92266;
  u_spec << 722.9670389608, 723.5010252019, 626.3114241334, -0.0133013462983, 0.0132817180396;
  EXPECT_LE((t.v - v_spec).lpNorm<Eigen::Infinity>(), 1e-11);  // the spec prints 12 significant digits
  EXPECT_LE((t.u - u_spec).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_LE(t.residual, 1e-12);
  EXPECT_LE((t.v - SolveHoverTrim(m).v).lpNorm<Eigen::Infinity>(), 1e-12);  // the 5x5 virtual-input solve

  // MODEL_SPEC §5 closed form for the mirror-symmetric layout (a = 0.10, b = 0.30, c = 0.40 m).
  const VehicleParams& p = m.vehicle();
  const double a = p.rotors[kLeft].position_B.x(), b = p.rotors[kRight].position_B.y();
  const double c = -p.rotors[kBack].position_B.x(), mg = p.mass * kG;
  const double sigma = p.rotors[kLeft].sigma, kappa = p.rotors[kLeft].k_Q / p.rotors[kLeft].k_T;
  const double kappa_b = p.rotors[kBack].k_Q / p.rotors[kBack].k_T, sigma_b = p.rotors[kBack].sigma;
  const double Tb = mg * a / (a + c), Zsum = mg * c / (a + c);
  const double X = -sigma_b * kappa_b * Tb * b / (2 * (b * b + kappa * kappa));
  const double Zdiff = 2 * sigma * kappa * X / b;
  Vector5d v_closed;
  v_closed << X, (Zsum + Zdiff) / 2, -X, (Zsum - Zdiff) / 2, Tb;
  EXPECT_LE((t.v - v_closed).lpNorm<Eigen::Infinity>(), 1e-12);

  EXPECT_EQ(t.objective, "level fuselage (theta = 0)");
  ASSERT_EQ(t.fixed.size(), 1u);
  EXPECT_EQ(t.fixed.at("theta"), 0.0);
  EXPECT_TRUE(t.x_dot.isZero());
  // Margins in physical units: ω_max = 1500 rad/s, tilt range [−10°, 100°] (spec-example.yaml).
  EXPECT_NEAR(t.margins[0].to_max, 1500 - u_spec[0], 1e-6);
  EXPECT_NEAR(t.margins[0].to_min, u_spec[0], 1e-6);
  EXPECT_NEAR(t.margins[3].to_min, u_spec[3] + 10 * kDeg, 1e-9);
  EXPECT_NEAR(t.margins[4].to_max, 100 * kDeg - u_spec[4], 1e-9);
}

TEST(Trim, HoverAtAnyHeadingAndPosition) {
  for (const VehicleParams& v : {SpecVehicle(), Tt1()}) {  // TT-1 has drag on: zero at rest in still air
    const Model<double> m(v, {});
    const TrimResult level = SolveTrim(m);
    for (double psi : {0.7, -2.5, std::numbers::pi}) {
      TrimSpec s;
      s.psi = psi;
      s.p_NB_N << 120.0, -35.0, -80.0;
      const TrimResult t = SolveTrim(m, s);
      EXPECT_LE(t.residual, 1e-12) << v.name << " psi " << psi;
      const Vector12<double> f = m.EulerDerivative(t.x, t.u, Vector5d::Zero(), Eigen::Vector3d::Zero());
      EXPECT_LE(f.lpNorm<Eigen::Infinity>(), 1e-12) << v.name << " psi " << psi;
      EXPECT_EQ(t.x[8], psi);
      EXPECT_EQ(t.x.head<3>(), s.p_NB_N);
      EXPECT_LE((t.u - level.u).lpNorm<Eigen::Infinity>(), 1e-9) << "hover does not depend on heading or position";
    }
  }
}

// --------------------------------------------------------------------------------- forward flight
TEST(Trim, ForwardFlightOnTt1BalancesDragAndWeight) {
  const VehicleParams v = Tt1();
  ASSERT_TRUE(v.components.On("aero_drag"));
  const Model<double> m(v, {});
  const Matrix5d B5 = VirtualInputMatrix(v);
  double previous_tilt = -1;
  for (double speed : {2.0, 5.0, 8.0}) {
    const TrimResult t = SolveTrim(m, Flight(speed));
    EXPECT_LE(t.residual, 1e-10) << speed;
    EXPECT_EQ(t.x[7], 0.0);                 // default objective: level fuselage
    EXPECT_NEAR(t.x[6], 0.0, 1e-12);        // straight flight: no roll
    EXPECT_NEAR(t.x[3], speed, 1e-12);      // u = V, v = w = 0 at φ = θ = 0
    EXPECT_EQ(t.x_dot[0], speed);
    // Independent force balance at φ = θ = 0: rotor force = −(weight + drag), v_a = [V, 0, 0].
    const Eigen::Vector3d drag = SeaLevelDrag(v.aero, Eigen::Vector3d(speed, 0, 0));
    const Eigen::Vector3d rotor = RotorForce(v, t.u);
    EXPECT_LE((rotor + drag + Eigen::Vector3d(0, 0, v.mass * kG)).norm(), 1e-9) << speed;
    // Moments: thrust moment + reaction torque (B5 v) cancel (r_cp = 0, Ω = 0: no gyroscopic term).
    Vector5d wrench;
    wrench << -drag.x(), -v.mass * kG, 0, 0, 0;
    EXPECT_LE((B5 * t.v - wrench).lpNorm<Eigen::Infinity>(), 1e-10) << speed;
    // More forward (collective) tilt at higher speed; the tilt carries the drag, tan ≈ D / Z_front.
    const double tilt = 0.5 * (t.u[3] + t.u[4]);
    EXPECT_GT(tilt, previous_tilt) << speed;
    previous_tilt = tilt;
    EXPECT_NEAR(t.v[0] + t.v[2], -drag.x(), 1e-10);
  }
  EXPECT_GT(previous_tilt, 5 * kDeg);  // 8 m/s: about 7 deg
}

TEST(Trim, ForwardFlightTrimHoldsInSimulation) {
  const Model<double> m(Tt1(), {});
  TrimSpec s = Flight(5);
  s.psi = 0.4;
  s.p_NB_N << 0, 0, -20;
  const TrimResult t = SolveTrim(m, s);
  const SimulationResult r = test::SimulateConstant(m, t.x, t.u, 2.0, 10);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  Vector12<double> expected = t.x;
  expected.head<3>() += 2.0 * t.x_dot.head<3>();  // 10 m along the heading
  EXPECT_LE((r.final_state - expected).lpNorm<Eigen::Infinity>(), 1e-8);
}

TEST(Trim, ClimbAndDescentChangeTheThrustByTheVerticalDrag) {
  const VehicleParams v = Tt1();
  const Model<double> m(v, {});
  double previous_fz = 0;
  for (double climb : {-2.0, 0.0, 2.0}) {
    const TrimResult t = SolveTrim(m, Flight(5, climb));
    EXPECT_LE(t.residual, 1e-10) << climb;
    EXPECT_EQ(t.x_dot[2], -climb);  // ż = −c (NED)
    // θ = 0: v_B = v_N = [5, 0, −c]; the rotors carry weight and drag of v_a = [5, 0, −c].
    const Eigen::Vector3d rotor = RotorForce(v, t.u);
    const Eigen::Vector3d drag = SeaLevelDrag(v.aero, Eigen::Vector3d(5, 0, -climb));
    EXPECT_LE((rotor + drag + Eigen::Vector3d(0, 0, v.mass * kG)).norm(), 1e-9) << climb;
    // Climbing, drag acts down and the rotors lift more; descending, less (both beyond weight ±0.1 N).
    if (climb != -2.0) {
      EXPECT_LT(rotor.z(), previous_fz - 0.05) << climb;
    }
    previous_fz = rotor.z();
  }
}

// ------------------------------------------------------------------------------------------- turn
TEST(Trim, CoordinatedTurnBanksByTanPhiEqualsVOmegaOverG) {
  const Model<double> m(Tt1(), {});
  TrimSpec s = Flight(5);
  s.turn_rate = 0.5;
  s.p_NB_N << 0, 0, -20;
  const TrimResult t = SolveTrim(m, s);
  EXPECT_LE(t.residual, 1e-10);
  // At θ = 0, v_B = [V, 0, 0] and the side force is g sφ − V ψ̇ cφ = 0 exactly.
  EXPECT_NEAR(std::tan(t.x[6]), 5 * 0.5 / kG, 1e-12);
  EXPECT_GT(t.x[6], 0);  // right turn: right wing down
  EXPECT_NEAR(t.x[10], 0.5 * std::sin(t.x[6]), 1e-15);  // Ω = ψ̇ [0, sφ, cφ]
  EXPECT_NEAR(t.x[11], 0.5 * std::cos(t.x[6]), 1e-15);
  EXPECT_EQ(t.x_dot[8], 0.5);
  // Fly it for 2 s: a circle of radius V/ψ̇ = 10 m, heading 1 rad, attitude and speed unchanged.
  const SimulationResult r = test::SimulateConstant(m, t.x, t.u, 2.0, 10);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  Vector12<double> expected = t.x;
  expected[0] = 10 * std::sin(1.0);
  expected[1] = 10 * (1 - std::cos(1.0));
  expected[8] = 1.0;
  EXPECT_LE((r.final_state - expected).lpNorm<Eigen::Infinity>(), 1e-8);
}

// ------------------------------------------------------------------------------------------ fixes
TEST(Trim, FixingAVariableHoldsItExactly) {
  const Model<double> m(Tt1(), {});
  TrimSpec s = Flight(5);
  s.fixed["theta"] = -0.1;
  const TrimResult nose_down = SolveTrim(m, s);
  EXPECT_EQ(nose_down.x[7], -0.1);
  EXPECT_LE(nose_down.residual, 1e-10);
  EXPECT_EQ(nose_down.objective, "user fixes");
  // Pitching the nose down tilts the body thrust forward: less rotor tilt than level at 5 m/s.
  const TrimResult level = SolveTrim(m, Flight(5));
  EXPECT_LT(nose_down.u[3] + nose_down.u[4], level.u[3] + level.u[4] - 0.1);

  s.fixed = {{"delta_l", 0.0}};  // the left nacelle vertical: the pitch is solved for
  const TrimResult left_up = SolveTrim(m, s);
  EXPECT_EQ(left_up.u[3], 0.0);
  EXPECT_LE(left_up.residual, 1e-10);
  EXPECT_LT(left_up.x[7], 0.0);  // the drag is carried partly by pitching nose down

  s.fixed = {{"phi", 0.0}, {"theta", 0.0}};  // consistent in straight flight: over-determined but solvable
  const TrimResult both = SolveTrim(m, s);
  EXPECT_LE((both.u - level.u).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(Trim, ANoseUpHoverSharesTheWeightAsItsThreeBalancesSay) {
  // At rest with the nose θ up (docs/control-lqr.md "The pitch relief"): the front rotors' thrust T_f
  // tilted δ forward, the back rotor's T_b along −z_B, the hubs at the CoM's height (x_f ahead, l_b
  // behind). Horizontal T_f sin(δ − θ) = T_b sin θ, vertical T_f cos(δ − θ) + T_b cos θ = W, pitch
  // T_f cos δ x_f = T_b l_b: the back rotor's share of the weight falls as the nose rises, which is
  // what a back rotor too weak for a level hover needs. The rotors' torques and the differential
  // tilt that balances them are left out: the pitch balance has no torque in it, and the mean tilt
  // moves by 0.02° (measured).
  const VehicleParams v = Tt1();
  const double x_f = v.rotors[0].position_B.x(), l_b = -v.rotors[kBack].position_B.x(), W = v.mass * kG;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(v.rotors[i].position_B.z(), 0.0);
  ASSERT_EQ(v.rotors[0].position_B.x(), v.rotors[1].position_B.x());
  const Model<double> m(v, {});
  double previous = 1;
  for (const double theta_deg : {0.0, 20.0, 35.0}) {
    const double theta = theta_deg * kDeg;
    // δ from the horizontal and pitch balances, (l_b/x_f) sin(δ − θ) = sin θ cos δ, by bisection on [θ, 90°).
    const auto f = [&](double d) { return l_b / x_f * std::sin(d - theta) - std::sin(theta) * std::cos(d); };
    double lo = theta, hi = 89.9 * kDeg;
    for (int k = 0; k < 100; ++k) (f(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
    const double delta = 0.5 * (lo + hi);
    const double share = 1 / (l_b / x_f * std::cos(delta - theta) / std::cos(delta) + std::cos(theta));
    TrimSpec s;
    s.fixed["theta"] = theta;
    const TrimResult t = SolveTrim(m, s);
    ASSERT_LE(t.residual, 1e-10) << theta_deg;
    const double T_b = v.rotors[kBack].k_T * t.u[2] * t.u[2];
    EXPECT_NEAR(T_b / W, share, 1e-4 * share) << theta_deg;  // 0.333, 0.313, 0.273
    EXPECT_NEAR(0.5 * (t.u[3] + t.u[4]), delta, 0.05 * kDeg) << theta_deg;  // 0, 28.6°, 46.4°
    EXPECT_LT(share, previous);
    previous = share;
  }
}

TEST(Trim, FixesThatLeaveAFreeDirectionOrOverDetermineFail) {
  const Model<double> m(Tt1(), {});
  TrimSpec s = Flight(5);
  s.fixed["phi"] = 0;  // straight flight: φ = 0 anyway, pitch/collective tilt stay free
  EXPECT_NE(TrimErrorOf([&] { SolveTrim(m, s); }).find("the trim is not unique with phi = 0"), std::string::npos);
  s.fixed = {{"delta_l", 0.3}, {"delta_r", 0.3}};  // no differential tilt left for the yaw balance
  const std::string e = TrimErrorOf([&] { SolveTrim(m, s); });
  EXPECT_NE(e.find("no trim found with delta_l = 0.3, delta_r = 0.3"), std::string::npos) << e;
  EXPECT_NE(e.find("largest residual left is r_dot"), std::string::npos) << e;
  EXPECT_NE(e.find("over-determine"), std::string::npos) << e;
}

// ------------------------------------------------------------------------------------------- wind
TEST(Trim, HoverInAHeadwindEqualsStillAirFlightAndCrosswindRollsIntoTheWind) {
  const Model<double> m(Tt1(), {});
  TrimSpec s;
  s.wind_N << -3, 0, 0;  // air moving south: a 3 m/s headwind at heading north
  const TrimResult station = SolveTrim(m, s);
  const TrimResult flight = SolveTrim(m, Flight(3));
  EXPECT_LE(station.residual, 1e-10);
  EXPECT_LE((station.u - flight.u).lpNorm<Eigen::Infinity>(), 1e-9);  // same air-relative velocity
  EXPECT_TRUE(station.x_dot.isZero());
  EXPECT_EQ(station.x[3], 0.0);
  s.wind_N << 0, 3, 0;  // air moving east: drag pushes east, so roll left (φ < 0)
  const TrimResult cross = SolveTrim(m, s);
  EXPECT_LE(cross.residual, 1e-10);
  EXPECT_LT(cross.x[6], -0.5 * kDeg);
}

TEST(Trim, LinearizeAtAFlightTrimReturnsTheSteadyDerivative) {
  const VehicleParams v = Tt1();
  const Model<double> m(v, {});
  TrimSpec s = Flight(5, 1);
  s.turn_rate = -0.3;
  const TrimResult t = SolveTrim(m, s);
  const Linearization lin = Linearize(Model<AutoDiff16>(v, {}), t.x, t.u);
  EXPECT_LE((lin.f0 - t.x_dot).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_LT(t.x[6], 0);  // left turn: left wing down
}

// -------------------------------------------------------------------------------------- failures
TEST(Trim, InfeasibleSpeedNamesTheBindingRotorLimit) {
  const VehicleParams v = Tt1();
  const std::string e = TrimErrorOf([&] { SolveTrim(Model<double>(v, {}), Flight(40)); });
  // The thrust the level trim needs: the same trim with the speed limits lifted.
  VehicleParams unlimited = v;
  for (auto& r : unlimited.rotors) r.omega_max = 1e4;
  TrimSpec level = Flight(40);
  level.fixed["theta"] = 0;
  const TrimResult t = SolveTrim(Model<double>(unlimited, {}), level);
  const double needed = v.rotors[kLeft].k_T * t.u[0] * t.u[0], limit = v.rotors[kLeft].k_T * 1171.0 * 1171.0;
  EXPECT_GT(needed, limit);
  EXPECT_NE(e.find(fmt::format("left rotor: thrust needed {:.4g} N exceeds the rotor limit {:.4g} N", needed, limit)),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("no pitch within +-60 deg is feasible"), std::string::npos) << e;
}

TEST(Trim, CenterOfMassOutsideTheRotorsHasNoTrim) {
  VehicleParams behind = Tt1();
  for (auto& r : behind.rotors) r.position_B.x() += 0.3;  // tail rotor at x = +0.06 m
  const Model<double> m(behind, {});
  for (const std::string& e :
       {TrimErrorOf([&] { SolveTrim(m); }), TrimErrorOf([&] { SolveTrim(m, Flight(5)); }),
        TrimErrorOf([&] { SolveHoverTrim(m); })}) {
    EXPECT_NE(e.find("CoM behind the tail rotor"), std::string::npos) << e;
    EXPECT_NE(e.find("no hover trim exists"), std::string::npos) << e;
  }
  VehicleParams ahead = Tt1();
  for (auto& r : ahead.rotors) r.position_B.x() -= 0.15;  // front tilt axes at x = −0.03 m
  EXPECT_NE(TrimErrorOf([&] { SolveTrim(Model<double>(ahead, {})); }).find("CoM ahead of the left front rotor"),
            std::string::npos);
}

TEST(Trim, TiltLimitMovesTheDefaultPitchToTheNearestFeasible) {
  VehicleParams v = Tt1();
  v.tilt.delta_max = 3 * kDeg;  // 8 m/s level needs about 5 and 9 deg
  const Model<double> m(v, {});
  TrimSpec level = Flight(8);
  level.fixed["theta"] = 0;
  EXPECT_NE(TrimErrorOf([&] { SolveTrim(m, level); }).find("right tilt 8.859 deg is outside the servo range [-10, 3] deg"),
            std::string::npos);
  const TrimResult t = SolveTrim(m, Flight(8));
  EXPECT_LE(t.residual, 1e-10);
  EXPECT_LT(t.x[7], -1 * kDeg);  // nose down
  const double tightest = std::min(t.margins[3].to_max, t.margins[4].to_max);
  EXPECT_GE(tightest, 0);        // limits respected ...
  EXPECT_LT(tightest, 1e-8);     // ... and one is binding: the pitch is the nearest feasible to 0
  for (const ActuatorMargin& a : t.margins) EXPECT_GE(std::min(a.to_min, a.to_max), 0);
  EXPECT_EQ(t.fixed.at("theta"), t.x[7]);
  EXPECT_NE(t.objective.find("nearest feasible pitch"), std::string::npos) << t.objective;
}

TEST(Trim, BadSpecsAreInvalidArguments) {
  const Model<double> m(Tt1(), {});
  TrimSpec s;
  s.fixed["thta"] = 0;
  try {
    SolveTrim(m, s);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'thta' (valid: phi, theta, omega_l"), std::string::npos) << e.what();
  }
  TrimSpec turn_in_wind = Flight(5);
  turn_in_wind.turn_rate = 0.2;
  turn_in_wind.wind_N << 1, 0, 0;
  EXPECT_THROW(SolveTrim(m, turn_in_wind), std::invalid_argument);
  EXPECT_THROW(SolveTrim(m, Flight(std::nan(""))), std::invalid_argument);
}

}  // namespace
}  // namespace tiltrotor
