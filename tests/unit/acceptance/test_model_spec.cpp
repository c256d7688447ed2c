// SPDX-License-Identifier: GPL-3.0-or-later
// MODEL_SPEC §11 acceptance tests AT-1 … AT-12, with the §2 example vehicle, at the stated tolerances.
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <numbers>
#include <string_view>

#include "../test_support.hpp"
#include "tiltrotor/analysis/controllability.hpp"
#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/math/atmosphere.hpp"
#include "tiltrotor/math/rotation.hpp"
#include "tiltrotor/model/components/aero_drag.hpp"

namespace tiltrotor {
namespace {

using test::SimulateConstant;
using test::SpecVehicle;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
const Vector5d kZero5 = Vector5d::Zero();
const Eigen::Vector3d kNoWind = Eigen::Vector3d::Zero();

void ExpectNear(const Eigen::VectorXd& got, const Eigen::VectorXd& want, double tol, const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (Eigen::Index i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << what << "[" << i << "]";
}

Wrench<double> TotalWrench(const Model<double>& m, const Vector12<double>& x, const Vector5d& u,
                           const Vector5d& ud = Vector5d::Zero(), const Eigen::Vector3d& wind = kNoWind) {
  Wrench<double> t;
  for (const Wrench<double>& w : m.ComponentWrenches(x, u, ud, wind)) t += w;
  return t;
}

/// The wrench of the component named `name` (a test failure if the model has no such component).
Wrench<double> NamedWrench(const Model<double>& m, std::string_view name, const Vector12<double>& x,
                           const Vector5d& u, const Vector5d& ud, const Eigen::Vector3d& wind) {
  const std::vector<Wrench<double>> ws = m.ComponentWrenches(x, u, ud, wind);
  for (std::size_t i = 0; i < ws.size(); ++i)
    if (m.components()[i]->name() == name) return ws[i];
  ADD_FAILURE() << "no " << name << " component";
  return {};
}

// ---------------------------------------------------------------- AT-1, AT-2: free fall
TEST(AcceptanceAT1, FreeFallLevel) {
  const Model<double> m(SpecVehicle(), {});
  const auto r = SimulateConstant(m, Vector12<double>::Zero(), kZero5, 2.0);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  const double d = 0.5 * 9.80665 * 4;  // ½ g t² = 19.6133
  ExpectNear(r.final_state.head<3>(), Eigen::Vector3d(0, 0, d), 1e-9, "P");
  ExpectNear(r.final_state.segment<3>(3), Eigen::Vector3d(0, 0, 9.80665 * 2), 1e-9, "V");
  ExpectNear(r.final_state.tail<6>(), Eigen::VectorXd::Zero(6), 1e-9, "Phi, Omega");
}

TEST(AcceptanceAT2, FreeFallTiltedUsesTransposedRotation) {
  const Model<double> m(SpecVehicle(), {});
  Vector12<double> x0 = Vector12<double>::Zero();
  x0.segment<3>(6) << 30 * kDeg, 20 * kDeg, 45 * kDeg;
  const auto r = SimulateConstant(m, x0, kZero5, 2.0);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  ExpectNear(r.final_state.head<3>(), Eigen::Vector3d(0, 0, 19.6133), 1e-9, "P");
  ExpectNear(r.final_state.segment<3>(3), Eigen::Vector3d(-6.708143677089, 9.215236639630, 15.961258063610), 1e-9,
             "V_B");
  ExpectNear(r.final_state.segment<3>(6), x0.segment<3>(6), 1e-9, "Phi");
  // The body gravity direction is row 3 of R, not the thesis's column 3 ([0.563, −0.144, 0.814]).
  const Wrench<double> w = TotalWrench(m, x0, kZero5);
  ExpectNear(w.F_B / (2.0 * 9.80665), Eigen::Vector3d(-0.342020143, 0.469846310, 0.813797681), 1e-9, "g_B");
}

// ---------------------------------------------------------------- AT-3: torque-free rigid body
struct Invariants {
  double energy;
  Eigen::Vector3d H_N;
};
Invariants RigidInvariants(const Model<double>& m, const Sample& s, const Vector5d& u) {
  const Eigen::Vector3d w = s.x.segment<3>(9);
  const Eigen::Matrix3d R = RotationFromQuaternion<double>(s.q_NB.normalized());
  const Eigen::Vector3d h = m.RotorMomentum(u);
  return {0.5 * w.dot(m.vehicle().inertia * w), R * (m.vehicle().inertia * w + h)};
}

TEST(AcceptanceAT3, TorqueFreeBodyConservesEnergyAndMomentum) {
  const Model<double> m(SpecVehicle(), {});
  Vector12<double> x0 = Vector12<double>::Zero();
  x0.tail<3>() << 0.5, -0.4, 0.9;
  const auto r = SimulateConstant(m, x0, kZero5, 20.0);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  const Invariants i0 = RigidInvariants(m, r.samples.front(), kZero5);
  EXPECT_NEAR(i0.energy, 0.03035, 1e-12);
  for (const Sample& s : r.samples) {
    const Invariants i = RigidInvariants(m, s, kZero5);
    EXPECT_NEAR(i.energy / i0.energy, 1.0, 1e-9) << "t = " << s.t;
    EXPECT_LE((i.H_N - i0.H_N).norm() / i0.H_N.norm(), 1e-9) << "t = " << s.t;
  }
}

TEST(AcceptanceAT3, QuaternionPassesThroughEulerSingularity) {
  const Model<double> m(SpecVehicle(), {});
  Vector12<double> x0 = Vector12<double>::Zero();
  x0.tail<3>() << 0.01, 2.0, 0.01;
  const auto r = SimulateConstant(m, x0, kZero5, 5.0, 1000);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  const Invariants i0 = RigidInvariants(m, r.samples.front(), kZero5);
  double max_theta = 0;
  for (const Sample& s : r.samples) {
    max_theta = std::max(max_theta, std::abs(s.x[7]));
    const Invariants i = RigidInvariants(m, s, kZero5);
    EXPECT_NEAR(i.energy / i0.energy, 1.0, 1e-9) << "t = " << s.t;
    EXPECT_LE((i.H_N - i0.H_N).norm() / i0.H_N.norm(), 1e-9) << "t = " << s.t;
    EXPECT_NEAR(s.q_NB.norm(), 1.0, 1e-9) << "t = " << s.t;
  }
  EXPECT_GT(max_theta, 89 * kDeg);
}

// ---------------------------------------------------------------- AT-4: kinematics
TEST(AcceptanceAT4, EulerRateMatrix) {
  ExpectNear(Eigen::Map<const Eigen::VectorXd>(EulerRateMatrix(0.0, 0.0).eval().data(), 9),
             Eigen::Map<const Eigen::VectorXd>(Eigen::Matrix3d::Identity().eval().data(), 9), 0, "W(0,0)");
  ExpectNear(EulerRateMatrix(kPi / 2, 0.0) * Eigen::Vector3d(0, 0.2, 0), Eigen::Vector3d(0, 0, 0.2), 1e-15,
             "W(90deg,0) [0,0.2,0]");
}

TEST(AcceptanceAT4, RotationRateMatchesBodyRatesAtRandomStates) {
  // dR/dt = Σ ∂R/∂Φ_k Φ̇_k with Φ̇ = W Ω, computed exactly by AD, must equal R [Ω]×.
  using AD3 = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  std::srand(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d phi = Eigen::Vector3d::Random().cwiseProduct(Eigen::Vector3d(kPi, 1.4, kPi));
    const Eigen::Vector3d w = Eigen::Vector3d::Random() * 3;
    const Eigen::Vector3d phidot = EulerRateMatrix(phi[0], phi[1]) * w;
    const Matrix3<AD3> R = RotationFromEuler(AD3(phi[0], Eigen::Vector3d::Unit(0)), AD3(phi[1], Eigen::Vector3d::Unit(1)),
                                             AD3(phi[2], Eigen::Vector3d::Unit(2)));
    Eigen::Matrix3d Rdot, Rv;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Rdot(i, j) = R(i, j).derivatives().dot(phidot);
        Rv(i, j) = R(i, j).value();
      }
    EXPECT_LE((Rdot - Rv * Skew<double>(w)).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
  }
}

TEST(AcceptanceAT4, PrincipalAxisSpinWhileRolled) {
  const Model<double> m(SpecVehicle(), {});
  Vector12<double> x0 = Vector12<double>::Zero();
  x0[6] = kPi / 2;
  x0[10] = 0.2;
  const auto r = SimulateConstant(m, x0, kZero5, 3.0);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  ExpectNear(r.final_state.segment<3>(6), Eigen::Vector3d(kPi / 2, 0, 0.6), 1e-9, "Phi");
}

TEST(AcceptanceAT4, BodyVelocityRotatedIntoInertialFrame) {
  EnvironmentParams env;
  env.gravity = 0;
  const Model<double> m(SpecVehicle(), env);
  Vector12<double> x0 = Vector12<double>::Zero();
  x0[8] = kPi / 2;
  x0[3] = 1.0;
  const auto r = SimulateConstant(m, x0, kZero5, 2.0);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  ExpectNear(r.final_state.head<3>(), Eigen::Vector3d(0, 2, 0), 1e-9, "P");
}

// ---------------------------------------------------------------- AT-5: hover trim, controllability
TEST(AcceptanceAT5, HoverTrimMatchesSpecAndClosedForm) {
  const Model<double> m(SpecVehicle(), {});
  const HoverTrim trim = SolveHoverTrim(m);
  Vector5d v_spec, u_spec;
  v_spec << -0.104282407385, 7.839526532923, 0.104282407385, 7.851113467077, 3.92266;
  u_spec << 722.9670389608, 723.5010252019, 626.3114241334, -0.0133013462983, 0.0132817180396;
  ExpectNear(trim.v, v_spec, 1e-11, "v*");  // the spec prints 12 significant digits
  ExpectNear(trim.u, u_spec, 1e-6, "u*");

  // Closed form of MODEL_SPEC §5 for the mirror-symmetric layout (a = 0.10, b = 0.30, c = 0.40).
  const VehicleParams& p = m.vehicle();
  const double a = p.rotors[kLeft].position_B.x(), b = p.rotors[kRight].position_B.y();
  const double c = -p.rotors[kBack].position_B.x(), mg = p.mass * 9.80665;
  const double sigma = p.rotors[kLeft].sigma, kappa = p.rotors[kLeft].k_Q / p.rotors[kLeft].k_T;
  const double kappa_b = p.rotors[kBack].k_Q / p.rotors[kBack].k_T, sigma_b = p.rotors[kBack].sigma;
  const double Tb = mg * a / (a + c), Zsum = mg * c / (a + c);
  const double X = -sigma_b * kappa_b * Tb * b / (2 * (b * b + kappa * kappa));
  const double Zdiff = 2 * sigma * kappa * X / b;
  Vector5d v_closed;
  v_closed << X, (Zsum + Zdiff) / 2, -X, (Zsum - Zdiff) / 2, Tb;
  ExpectNear(trim.v, v_closed, 1e-12, "closed form vs 5x5 solve");
}

TEST(AcceptanceAT5, TrimResidualAtAnyHeadingAndPosition) {
  const Model<double> m(SpecVehicle(), {});
  for (double psi : {0.0, 0.7, -2.5, kPi}) {
    const HoverTrim trim = SolveHoverTrim(m, psi, Eigen::Vector3d(120.0, -35.0, -80.0));
    EXPECT_LE(trim.residual, 1e-12) << "psi = " << psi;
    const Vector12<double> f = m.EulerDerivative(trim.x, trim.u, kZero5, kNoWind);
    EXPECT_LE(f.lpNorm<Eigen::Infinity>(), 1e-12) << "psi = " << psi;
  }
}

TEST(AcceptanceAT5, ThesisZeroTiltHoverIsNotAnEquilibrium) {
  VehicleParams no_torque = SpecVehicle();
  no_torque.components.Set("rotor_reaction", false);  // the thesis's model: δ = 0 hover exists only if k_Q = 0
  const HoverTrim thesis = SolveHoverTrim(Model<double>(no_torque, {}));
  EXPECT_NEAR(thesis.u[3], 0.0, 1e-15);
  EXPECT_NEAR(thesis.u[4], 0.0, 1e-15);
  // AT-5: the true trim u* with δ forced to 0 is not an equilibrium once the reaction torque is
  // modelled: ṙ = 1.041276 rad/s² (the spec quotes 7 significant digits).
  const Model<double> m(SpecVehicle(), {});
  const HoverTrim trim = SolveHoverTrim(m);
  Vector5d u = trim.u;
  u.tail<2>().setZero();
  EXPECT_NEAR(m.EulerDerivative(trim.x, u, kZero5, kNoWind)[11], 1.041276, 5e-7);
  // The thesis's own δ = 0 hover (no reaction torque in its model) spins up in yaw at a similar rate.
  EXPECT_GT(m.EulerDerivative(thesis.x, thesis.u, kZero5, kNoWind)[11], 1.0);
}

TEST(AcceptanceAT5, FullRankAtHoverTrimAndPbhFindsNothing) {
  const VehicleParams v = SpecVehicle();
  const Model<double> m(v, {});
  const Model<AutoDiff16> mad(v, {});
  const HoverTrim trim = SolveHoverTrim(m);
  const Linearization lin = Linearize(mad, trim.x, trim.u);
  EXPECT_LE(lin.f0.lpNorm<Eigen::Infinity>(), 1e-12);
  const StructuralAnalysis s = AnalyzeStructure(lin.A, lin.B);
  EXPECT_EQ(s.kalman.rank, 12);
  EXPECT_EQ(s.controllability.dim, 12);  // the AB01ND staircase
  for (const ModeStructure& mode : s.pbh) EXPECT_TRUE(mode.controllable) << mode.controllability_margin;
}

// ---------------------------------------------------------------- AT-6 … AT-8: control signs
struct Perturbed {
  Eigen::Vector3d M;   // total moment at the perturbed input
  Eigen::Vector3d dM;  // its change from the trim
  Vector12<double> f;
};
Perturbed PerturbTrim(const Vector5d& du_mult, const Vector5d& du_add) {
  const Model<double> m(SpecVehicle(), {});
  const HoverTrim trim = SolveHoverTrim(m);
  const Vector5d u = trim.u.cwiseProduct(du_mult) + du_add;
  const Eigen::Vector3d M = TotalWrench(m, trim.x, u).M_B;
  return {M, M - TotalWrench(m, trim.x, trim.u).M_B, m.EulerDerivative(trim.x, u, kZero5, kNoWind)};
}
Vector5d Mult(double l, double r, double b) { return (Vector5d() << l, r, b, 1, 1).finished(); }

TEST(AcceptanceAT6, FasterLeftRotorRollsRight) {
  const Perturbed p = PerturbTrim(Mult(1.01, 1, 1), kZero5);
  ExpectNear(p.dM, Eigen::Vector3d(0.0473072796, 0.015862252151, 0.001997418472), 1e-10, "dM");
  ExpectNear(p.f.tail<3>(), Eigen::Vector3d(1.582645664223, 0.396556303765, 0.086045163341), 1e-12, "Omega_dot");
  EXPECT_GT(p.f[9], 0);
  EXPECT_NEAR(p.f[5], -0.078787, 5e-7);
}

TEST(AcceptanceAT7, TailRotorPitchesNoseDown) {
  const Perturbed p = PerturbTrim(Mult(1, 1, 1.01), kZero5);
  ExpectNear(p.dM, Eigen::Vector3d(0, -0.0315381864, 0.001261527456), 1e-10, "dM");
  ExpectNear(p.f.tail<3>(), Eigen::Vector3d(0.001404818993, -0.78845466, 0.0210722849), 1e-8, "Omega_dot");
  EXPECT_LT(p.f[10], 0);
  EXPECT_NEAR(PerturbTrim(Mult(1.01, 1.01, 1), kZero5).f[10], 0.788455, 5e-7);
}

TEST(AcceptanceAT8, DifferentialTiltYawsRightCollectiveTiltGoesForward) {
  const Perturbed d = PerturbTrim(Mult(1, 1, 1), (Vector5d() << 0, 0, 0, 0.05, -0.05).finished());
  EXPECT_NEAR(d.M.z(), 0.235339982615, 1e-12);
  EXPECT_NEAR(d.f[11], 3.916514, 5e-7);
  const Perturbed c = PerturbTrim(Mult(1, 1, 1), (Vector5d() << 0, 0, 0, 0.05, 0.05).finished());
  EXPECT_NEAR(c.f[3], 0.392102576263, 1e-12);
  EXPECT_NEAR(c.f[10], -1.029279, 5e-7);
}

// ---------------------------------------------------------------- AT-9, AT-10: reaction, gyroscopics
VehicleParams RotorsAtCom() {
  VehicleParams v = SpecVehicle();
  for (RotorParams& r : v.rotors) r.position_B.setZero();
  return v;
}

TEST(AcceptanceAT9, ReactionTorqueTurnsAirframeAgainstRotor) {
  EnvironmentParams env;
  env.gravity = 0;
  const Model<double> m(RotorsAtCom(), env);
  const Vector12<double> x = Vector12<double>::Zero();
  const Vector5d tail = (Vector5d() << 0, 0, 500, 0, 0).finished();
  const Wrench<double> w = TotalWrench(m, x, tail);
  ExpectNear(w.F_B, Eigen::Vector3d(0, 0, -2.5), 1e-12, "F");
  ExpectNear(w.M_B, Eigen::Vector3d(0, 0, 0.04), 1e-12, "M");
  ExpectNear(m.EulerDerivative(x, tail, kZero5, kNoWind).tail<3>(),
             Eigen::Vector3d(0.044543429844, 0, 0.668151447661), 1e-12, "Omega_dot");
  const Vector5d left = (Vector5d() << 500, 0, 0, kPi / 2, 0).finished();
  ExpectNear(TotalWrench(m, x, left).M_B, Eigen::Vector3d(-0.0625, 0, 0), 1e-12, "left at 90 deg");
}

TEST(AcceptanceAT10, GyroscopicMomentsOfSingleRotors) {
  const Model<double> m(RotorsAtCom(), {});
  auto gyro = [&](const Vector12<double>& x, const Vector5d& u, const Vector5d& ud) {
    return Eigen::Vector3d(NamedWrench(m, "rotor_gyroscopic", x, u, ud, kNoWind).M_B);
  };
  const Vector12<double> x0 = Vector12<double>::Zero();
  const Vector5d tilt_rate = (Vector5d() << 0, 0, 0, 1, 0).finished();
  ExpectNear(gyro(x0, (Vector5d() << 500, 0, 0, 0, 0).finished(), tilt_rate), Eigen::Vector3d(-0.03, 0, 0),
             1e-15, "delta = 0");
  ExpectNear(gyro(x0, (Vector5d() << 500, 0, 0, kPi / 2, 0).finished(), tilt_rate),
             Eigen::Vector3d(0, 0, -0.03), 1e-15, "delta = 90");
  Vector12<double> xq = x0;
  xq[10] = 1.0;
  const Vector5d tail = (Vector5d() << 0, 0, 500, 0, 0).finished();
  ExpectNear(m.RotorMomentum(tail), Eigen::Vector3d(0, 0, -0.015), 1e-15, "h_b");
  ExpectNear(gyro(xq, tail, kZero5), Eigen::Vector3d(0.015, 0, 0), 1e-15, "-Omega x h_b");
}

// The flywheel setup: k_T = k_Q = g = 0, spinning rotors, prescribed tilt δ(t) with its exact rate.
namespace odeint = boost::numeric::odeint;
using State13 = Vector13<double>;
using Dopri13 = odeint::runge_kutta_dopri5<State13, double, State13, double, odeint::vector_space_algebra>;

struct Flywheel {
  const Model<double>& model;
  std::function<void(double, Vector5d&, Vector5d&)> inputs;  // (t, u, u̇)
  bool drop_tilt_rate = false;

  void operator()(const State13& s, State13& ds, double t) const {
    Vector5d u, ud;
    inputs(t, u, ud);
    if (drop_tilt_rate) ud.tail<2>().setZero();
    ds = model.QuaternionDerivative(s, u, ud, kNoWind);
  }
  Eigen::Vector3d H_N(const State13& s, double t) const {
    Vector5d u, ud;
    inputs(t, u, ud);
    const Eigen::Vector3d w = s.tail<3>();
    return RotationFromQuaternion<double>(s.segment<4>(6).normalized()) *
           (model.vehicle().inertia * w + model.RotorMomentum(u));
  }
};

Model<double> FlywheelModel() {
  VehicleParams v = SpecVehicle();
  for (RotorParams& r : v.rotors) r.k_T = r.k_Q = 0;
  EnvironmentParams env;
  env.gravity = 0;
  return Model<double>(v, env);
}

/// Integrate and return the maximum relative drift of H_N (and of the body energy if asked).
std::pair<double, double> FlywheelDrift(Flywheel& fw, const Eigen::Vector3d& w0, double duration) {
  Vector12<double> x0 = Vector12<double>::Zero();
  x0.tail<3>() = w0;
  State13 s = QuaternionStateFromEulerState(x0);
  const Eigen::Vector3d H0 = fw.H_N(s, 0);
  const double E0 = 0.5 * w0.dot(fw.model.vehicle().inertia * w0);
  double dH = 0, dE = 0;
  odeint::integrate_const(odeint::make_controlled(1e-13, 1e-13, Dopri13()), std::ref(fw), s, 0.0, duration, 0.01,
                          [&](const State13& st, double t) {
                            dH = std::max(dH, (fw.H_N(st, t) - H0).norm() / H0.norm());
                            const Eigen::Vector3d w = st.tail<3>();
                            dE = std::max(dE, std::abs(0.5 * w.dot(fw.model.vehicle().inertia * w) / E0 - 1));
                          });
  return {dH, dE};
}

TEST(AcceptanceAT10, FlywheelConservesAngularMomentumWithTiltRates) {
  const Model<double> m = FlywheelModel();
  Flywheel fw{m, [](double t, Vector5d& u, Vector5d& ud) {
                u << 700, 650, 600, 0.4 * std::sin(2 * t), -0.3 * std::sin(3 * t);
                ud << 0, 0, 0, 0.8 * std::cos(2 * t), -0.9 * std::cos(3 * t);
              }};
  const Eigen::Vector3d w0(0.3, -0.2, 0.4);
  EXPECT_LE(FlywheelDrift(fw, w0, 10.0).first, 1e-9);
  fw.drop_tilt_rate = true;  // omitting the δ̇ term must break conservation (reference: ≈ 2.2 relative)
  EXPECT_GT(FlywheelDrift(fw, w0, 10.0).first, 0.5);
}

TEST(AcceptanceAT10, FlywheelWithFixedTiltConservesEnergyAndMomentum) {
  const Model<double> m = FlywheelModel();
  Flywheel fw{m, [](double, Vector5d& u, Vector5d& ud) {
                u << 700, 650, 600, 0.4, -0.3;
                ud.setZero();
              }};
  const auto [dH, dE] = FlywheelDrift(fw, Eigen::Vector3d(0.3, -0.2, 0.4), 10.0);
  EXPECT_LE(dH, 1e-9);
  EXPECT_LE(dE, 1e-9);
}

TEST(AcceptanceAT10, JumpRuleMatchesSmoothTiltStep) {
  const Model<double> m = FlywheelModel();
  const Vector5d u0 = (Vector5d() << 700, 650, 600, 0, 0).finished();
  const Vector5d u1 = (Vector5d() << 700, 650, 600, 0.3, 0).finished();
  const Eigen::Vector3d expected = -(m.vehicle().inertia.inverse() * (m.RotorMomentum(u1) - m.RotorMomentum(u0)));
  ExpectNear(expected, Eigen::Vector3d(-0.416738672, 0, -0.045155747), 1e-9, "-J^-1 dh");

  // A smoothstep tilt 0 → 0.3 rad over 1 ms, integrated with its exact rate.
  const double Ts = 1e-3;
  Flywheel fw{m, [&](double t, Vector5d& u, Vector5d& ud) {
                const double s = std::clamp(t / Ts, 0.0, 1.0);
                u = u0;
                ud.setZero();
                u[3] = 0.3 * s * s * (3 - 2 * s);
                ud[3] = (t < Ts) ? 0.3 * 6 * s * (1 - s) / Ts : 0.0;
              }};
  State13 s = QuaternionStateFromEulerState(Vector12<double>::Zero());
  odeint::integrate_adaptive(odeint::make_controlled(1e-13, 1e-13, Dopri13()), std::ref(fw), s, 0.0, Ts, 1e-6);
  const Eigen::Vector3d w = s.tail<3>();
  for (int i : {0, 2}) EXPECT_NEAR(w[i] / expected[i], 1.0, 1e-3) << i;

  // The simulator's ideal-actuator jump rule at a ZOH step gives the same rate (to rounding).
  Vector12<double> x0 = Vector12<double>::Zero();
  std::vector<std::vector<ScheduleTerm>> ch(5);
  for (int i = 0; i < 3; ++i) {
    ScheduleTerm c;
    c.value = u0[i];
    ch[i].push_back(c);
  }
  ScheduleTerm step;
  step.type = ScheduleTerm::Type::kStep;
  step.t_start = 0.05;
  step.value = 0.3;
  ch[3].push_back(step);
  InputSchedule sched(ch);
  InitialConditions init;
  init.x0 = x0;
  SimulationOptions opt = test::TightOptions(0.1, 1000);
  opt.input_rate = 100;
  const SimulationResult r = Simulate(m, init, sched, WindField(), opt);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  const Sample& before = r.samples[49];
  const Sample& after = r.samples[51];
  EXPECT_NEAR(before.x.tail<3>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(after.u_actual[3], 0.3, 1e-15);
  // Right after the jump Ω ≈ −J⁻¹Δh (then it precesses slowly: gyroscopic coupling ~ 1 rad/s).
  for (int i : {0, 2}) EXPECT_NEAR(after.x[9 + i] / expected[i], 1.0, 5e-3) << i;
}

// ---------------------------------------------------------------- AT-11: discretisation
TEST(AcceptanceAT11, ExponentialEulerFreeFallIsExact) {
  const Model<AutoDiff16> mad(SpecVehicle(), {});
  const Vector12<double> x1 = ExponentialEulerStep(mad, Vector12<double>::Zero(), kZero5, 1.0);
  EXPECT_NEAR(x1[2], 4.903325, 1e-12);
  EXPECT_NEAR(x1[5], 9.80665, 1e-12);
}

TEST(AcceptanceAT11, ThesisFormEqualsExponentialEulerAndVanLoanEqualsSeries) {
  const VehicleParams v = SpecVehicle();
  const Model<double> m(v, {});
  const Model<AutoDiff16> mad(v, {});
  const HoverTrim trim = SolveHoverTrim(m);
  Vector12<double> x = trim.x;
  x << 0.3, -0.2, -1.0, 0.4, -0.3, 0.2, 0.1, -0.05, 0.2, 0.3, -0.2, 0.1;
  const Vector5d u = trim.u + (Vector5d() << 10, -5, 3, 0.02, -0.01).finished();
  const double T = 0.02;
  const Linearization lin = Linearize(mad, x, u);
  const Eigen::MatrixXd Gamma = IntegratedExponential(lin.A, T);
  const DiscreteLti zoh = ZeroOrderHold(lin.A, lin.B, T);
  // Thesis [72]: X⁺ = A_D X + B_D [f − F X] with B_D := Γ (12×12) and F = A.
  const Eigen::VectorXd thesis = zoh.A_d * x + Gamma * (lin.f0 - lin.A * x);
  ExpectNear(thesis, ExponentialEulerStep(mad, x, u, T), 1e-12, "[72] vs x + Gamma f");
  // Van Loan B_D vs the series Σ A^k T^{k+1}/(k+1)! B.
  Eigen::MatrixXd series = Eigen::MatrixXd::Zero(12, 5), term = T * lin.B;
  for (int k = 0; k < 30; ++k) {
    series += term;
    term = lin.A * term * T / (k + 2);
  }
  EXPECT_LE((zoh.B_d - series).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(AcceptanceAT11, SuccessiveLinearizationIsSecondOrder) {
  const VehicleParams v = SpecVehicle();
  const Model<double> m(v, {});
  const Model<AutoDiff16> mad(v, {});
  const HoverTrim trim = SolveHoverTrim(m);
  Vector5d u = trim.u;
  u[0] *= 1.02;
  u[3] += 0.1;
  Vector12<double> x0 = trim.x;
  x0.tail<3>() << 0.3, -0.2, 0.5;
  const Vector12<double> ref = SimulateConstant(m, x0, u, 1.0).final_state;
  auto error = [&](int n) {
    Vector12<double> x = x0;
    for (int k = 0; k < n; ++k) x = ExponentialEulerStep(mad, x, u, 1.0 / n);
    return (x - ref).norm();
  };
  const double e1 = error(50), e2 = error(100);
  EXPECT_GT(std::log2(e1 / e2), 1.8) << "errors " << e1 << ", " << e2;
}

// ---------------------------------------------------------------- AT-12: atmosphere and drag
TEST(AcceptanceAT12, IsaValues) {
  const AirData<double> a0 = IsaAtmosphere(0.0);
  EXPECT_NEAR(a0.density, 1.2250, 5e-5);
  EXPECT_DOUBLE_EQ(a0.temperature, 288.15);
  EXPECT_DOUBLE_EQ(a0.pressure, 101325.0);
  EXPECT_NEAR(a0.speed_of_sound, 340.294, 5e-4);
  EXPECT_NEAR(a0.viscosity, 1.7894e-5, 5e-10);
  // The spec prints 6 decimals (1.1116425 is printed as 1.111642): tolerance one unit of the last place.
  EXPECT_NEAR(IsaAtGeopotential(1000.0).density, 1.111642, 1e-6);
  EXPECT_NEAR(IsaAtGeopotential(5000.0).density, 0.736116, 1e-6);
  EXPECT_NEAR(IsaAtmosphere(5000.0).density, 0.736429, 1e-6);
  EXPECT_DOUBLE_EQ(IsaAtGeopotential(11000.0).temperature, 216.65);
  EXPECT_NEAR(IsaAtGeopotential(11000.0).density, 0.363918, 1e-6);
}

TEST(AcceptanceAT12, TerminalFallSpeedWithFormDrag) {
  VehicleParams v = SpecVehicle();
  v.components.Set("aero_drag", true);
  v.aero.wetted_area.setZero();
  EnvironmentParams env;
  env.constant_atmosphere = true;  // ρ fixed at 1.225
  const Model<double> m(v, env);
  const auto r = SimulateConstant(m, Vector12<double>::Zero(), kZero5, 30.0);
  ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
  EXPECT_NEAR(std::sqrt(2 * 2.0 * 9.80665 / (1.225 * 1.2 * 0.20)), 11.550922453, 1e-9);
  // ISA ρ(0) = 1.2250002 kg/m³ (not the rounded 1.225): the simulated terminal speed uses it.
  const double vt = std::sqrt(2 * 2.0 * 9.80665 / (IsaAtmosphere(0.0).density * 1.2 * 0.20));
  EXPECT_NEAR(r.final_state[5] / vt, 1.0, 1e-6);
}

TEST(AcceptanceAT12, HeadwindDragAndSkinFrictionContinuity) {
  VehicleParams v = SpecVehicle();
  v.components.Set("aero_drag", true);
  const Model<double> m(v, {});
  const Eigen::Vector3d F =
      NamedWrench(m, "aero_drag", Vector12<double>::Zero(), kZero5, kZero5, Eigen::Vector3d(-10, 0, 0)).F_B;
  ExpectNear(F, Eigen::Vector3d(-2.513457371259, 0, 0), 1e-11, "F_aero");
  EXPECT_NEAR(SkinFrictionCoefficient(5e5 * (1 - 1e-12)), SkinFrictionCoefficient(5e5), 2e-6);
}

}  // namespace
}  // namespace tiltrotor
