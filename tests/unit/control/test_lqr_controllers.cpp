// SPDX-License-Identifier: GPL-3.0-or-later
// The linear-optimal controllers (lqr, lqi, dlqr, place, lqr-scheduled) in closed loop with the full
// tt1 model (actuator lag and rate limits, saturation, rotor gyroscopics, drag), RK4 at 1 kHz,
// control at 500 Hz (250 Hz for dlqr's second rate), actuators starting at the hover trim.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_support.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/control/controller.hpp"
#include "tiltrotor/control/lqr.hpp"
#include "tiltrotor/control/references/setpoint.hpp"
#include "tiltrotor/math/rotation.hpp"

namespace tiltrotor {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

VehicleParams Tt1() { return LoadVehicle(test::SourcePath("configs/vehicles/tt1.yaml")); }

/// p(t) = p0 + v t at heading ψ (constant velocity; the project's reference library is elsewhere).
class ConstantVelocityReference final : public Reference {
 public:
  ConstantVelocityReference(const Eigen::Vector3d& p0, const Eigen::Vector3d& v, double psi) : p0_(p0), v_(v), psi_(psi) {}
  ReferenceSample At(double t) const override {
    ReferenceSample s;
    s.p_N = p0_ + v_ * t;
    s.v_N = v_;
    s.psi = psi_;
    return s;
  }

 private:
  Eigen::Vector3d p0_, v_;
  double psi_;
};

struct Flight {
  SimulationResult result;
  ControllerStats stats;
};

/// Fly `type` (designed on `model`) against the plant `plant` from x0, actuators at the plant's hover trim.
Flight Fly(const std::string& type, const Vector12<double>& x0, const Reference& ref, double duration,
           const VehicleParams& plant, const VehicleParams& model, double rate = 500, const WindField& wind = {},
           const ControllerOptions& options = {}, std::optional<Vector5d> actuators = std::nullopt) {
  const ControllerSetup setup{model, {}, rate};
  std::unique_ptr<Controller> c = MakeController(type, setup, options);
  ClosedLoop loop(*c, ref);
  const Model<double> m(plant, {});
  InitialConditions init;
  init.x0 = x0;
  init.actuators = actuators ? InputVector<double>(*actuators) : SolveHoverTrim(m).u;
  SimulationOptions o;
  o.duration = duration;
  o.input_rate = rate;
  o.output_rate = 50;
  o.integrator.type = IntegratorType::kRk4;
  o.integrator.dt = 1e-3;
  Flight f{Simulate(m, init, loop, wind, o), {}};
  f.stats = c->stats();
  return f;
}

/// The hover point at 10 m altitude, heading 0.
Vector12<double> Hover() {
  Vector12<double> x = Vector12<double>::Zero();
  x[2] = -10;
  return x;
}

struct RecoveryCase {
  const char* name;
  Vector12<double> dx;
};

std::vector<RecoveryCase> RecoveryCases() {
  Vector12<double> roll = Vector12<double>::Zero(), pitch = roll, yaw = roll, vel = roll, all = roll;
  roll[6] = 30 * kDeg;
  pitch[7] = 20 * kDeg;
  yaw[8] = 90 * kDeg;
  vel[3] = 3.0;  // 3 m/s (body x = north at ψ = 0)
  all = roll + pitch + yaw + vel;
  return {{"roll30", roll}, {"pitch20", pitch}, {"yaw90", yaw}, {"velocity3", vel}, {"combined", all}};
}

class Recovery : public ::testing::TestWithParam<std::string> {};

TEST_P(Recovery, SettlesFromEachDisturbanceAndAllCombined) {
  const VehicleParams v = Tt1();
  const SetpointReference ref(Eigen::Vector3d(0, 0, -10), 0.0);
  for (const RecoveryCase& c : RecoveryCases()) {
    SCOPED_TRACE(c.name);
    const Flight f = Fly(GetParam(), Hover() + c.dx, ref, 12.0, v, v);
    ASSERT_EQ(f.result.status, SimStatus::kCompleted) << f.result.reason;
    const Vector12<double>& x = f.result.final_state;
    // The slowest closed-loop mode of the default weights is ≈ −1.0 1/s (position): after 12 s an
    // initial excursion of a few metres has decayed by e^{−12} (measured final errors ≈ 1e-5 m); 2 cm, 0.2°, 0.01 m/s, 0.01 rad/s
    // leave room for the actuator lag the 12-state design ignores (it only slows the tail).
    EXPECT_LT((x.head<3>() - Eigen::Vector3d(0, 0, -10)).norm(), 0.02);
    EXPECT_LT(x.segment<3>(3).norm(), 0.01);
    EXPECT_LT(std::abs(x[6]), 0.2 * kDeg);
    EXPECT_LT(std::abs(x[7]), 0.2 * kDeg);
    EXPECT_LT(std::abs(WrapAngle(x[8])), 0.2 * kDeg);
    EXPECT_LT(x.tail<3>().norm(), 0.01);
  }
}

INSTANTIATE_TEST_SUITE_P(LqrFamily, Recovery, ::testing::Values("lqr", "lqi", "dlqr", "place", "lqr-scheduled"),
                         [](const auto& param_info) {
                           std::string s = param_info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

TEST(LqrControllers, TenMetrePositionStep) {
  const VehicleParams v = Tt1();
  const SetpointReference ref(Eigen::Vector3d(10, 0, -10), 0.0);
  for (const char* type : {"lqr", "lqi", "dlqr", "place"}) {
    SCOPED_TRACE(type);
    const Flight f = Fly(type, Hover(), ref, 15.0, v, v);
    ASSERT_EQ(f.result.status, SimStatus::kCompleted) << f.result.reason;
    double max_x = 0, max_tilt = 0;
    for (const Sample& s : f.result.samples) {
      max_x = std::max(max_x, s.x[0]);
      max_tilt = std::max({max_tilt, std::abs(s.x[6]), std::abs(s.x[7])});
    }
    EXPECT_NEAR(f.result.final_state[0], 10.0, 0.02);  // settled: 10.1 s to 5 cm measured (slowest mode ≈ 1 1/s)
    EXPECT_NEAR(f.result.final_state[2], -10.0, 0.02);
    EXPECT_LT(max_x, 10.0 * 1.15);  // overshoot below 15 % (measured values in docs/control-lqr.md)
    EXPECT_LT(max_tilt, 45 * kDeg);  // stays well inside the small-angle design region
  }
}

TEST(LqrControllers, LqiRemovesTheOffsetOfAMassMismatchThatLqrLeaves) {
  const VehicleParams model = Tt1();
  VehicleParams plant = model;
  plant.mass *= 1.1;  // the controller believes 1.0 kg; the plant weighs 1.1 kg
  const SetpointReference ref(Eigen::Vector3d(0, 0, -10), 0.0);
  const Flight lqr = Fly("lqr", Hover(), ref, 20.0, plant, model);
  const Flight lqi = Fly("lqi", Hover(), ref, 20.0, plant, model);
  ASSERT_EQ(lqr.result.status, SimStatus::kCompleted) << lqr.result.reason;
  ASSERT_EQ(lqi.result.status, SimStatus::kCompleted) << lqi.result.reason;
  // lqr: the missing 0.98 N of thrust is bought with a steady altitude error ΔF/(∂F/∂z of the gain):
  // 0.26 m measured (the plant sinks below the setpoint); lqi integrates it away (5e-6 m measured
  // after 20 s; 1 mm allows for a slower tail on other machines' rounding).
  const double e_lqr = std::abs(lqr.result.final_state[2] + 10), e_lqi = std::abs(lqi.result.final_state[2] + 10);
  EXPECT_GT(e_lqr, 0.1);
  EXPECT_GT(lqr.result.final_state[2] + 10, 0.0);  // below the setpoint (z down)
  EXPECT_LT(e_lqi, 1e-3);
  EXPECT_LT(lqi.result.final_state.head<2>().norm(), 1e-3);
}

TEST(LqrControllers, LqiRemovesTheOffsetOfAConstantWindThatLqrLeaves) {
  const VehicleParams v = Tt1();
  WindParams wp;
  wp.constant_N = Eigen::Vector3d(3, 0, 0);  // 3 m/s from the south
  const WindField wind(wp, 25.0);
  const SetpointReference ref(Eigen::Vector3d(0, 0, -10), 0.0);
  const Flight lqr = Fly("lqr", Hover(), ref, 20.0, v, v, 500, wind);
  const Flight lqi = Fly("lqi", Hover(), ref, 20.0, v, v, 500, wind);
  ASSERT_EQ(lqr.result.status, SimStatus::kCompleted) << lqr.result.reason;
  ASSERT_EQ(lqi.result.status, SimStatus::kCompleted) << lqi.result.reason;
  // Drag ½ρ C_D A V² ≈ 0.11 N pushes north; lqr holds it with a steady downwind error (7.3 cm
  // measured), lqi with none (2e-7 m measured).
  EXPECT_GT(lqr.result.final_state[0], 0.03);
  EXPECT_LT(std::abs(lqi.result.final_state[0]), 1e-3);
}

TEST(LqrControllers, DlqrAt250HzAndLqrAgreeOnHoverRecovery) {
  const VehicleParams v = Tt1();
  const SetpointReference ref(Eigen::Vector3d(0, 0, -10), 0.0);
  Vector12<double> x0 = Hover();
  x0[6] = 30 * kDeg;
  const Flight d = Fly("dlqr", x0, ref, 12.0, v, v, 250);
  ASSERT_EQ(d.result.status, SimStatus::kCompleted) << d.result.reason;
  EXPECT_LT((d.result.final_state.head<3>() - Eigen::Vector3d(0, 0, -10)).norm(), 0.02);
  EXPECT_LT(std::abs(d.result.final_state[6]), 0.2 * kDeg);
}

TEST(LqrControllers, ScheduledTracksEightMetresPerSecond) {
  const VehicleParams v = Tt1();
  const Model<double> m(v, {});
  TrimSpec spec;
  spec.speed = 8;
  spec.p_NB_N = Eigen::Vector3d(0, 0, -10);
  const TrimResult trim = SolveTrim(m, spec);
  const ConstantVelocityReference ref(Eigen::Vector3d(0, 0, -10), Eigen::Vector3d(8, 0, 0), 0.0);
  Vector12<double> x0 = trim.x;
  x0[0] = -1.0;  // 1 m behind the reference, 0.5 m low
  x0[2] = -9.5;
  const Flight f = Fly("lqr-scheduled", x0, ref, 10.0, v, v, 500, {}, {}, trim.u);
  ASSERT_EQ(f.result.status, SimStatus::kCompleted) << f.result.reason;
  const Vector12<double>& x = f.result.final_state;
  const ReferenceSample r = ref.At(f.result.t_final);
  // Settled on the 8 m/s trim: position error 2 cm, ground speed within 0.01 m/s.
  EXPECT_LT((x.head<3>() - r.p_N).norm(), 0.02);
  const Eigen::Vector3d v_N = RotationFromEuler(x[6], x[7], x[8]) * x.segment<3>(3);
  EXPECT_NEAR(v_N.x(), 8.0, 0.01);
  EXPECT_NEAR(x[7], trim.x[7], 0.2 * kDeg);  // at the trim pitch
  // The hover lqr has the hover trim input and gains: at 8 m/s it needs a large state error to
  // produce the forward-flight input, so its tracking error is larger.
  const Flight h = Fly("lqr", x0, ref, 10.0, v, v, 500, {}, {}, trim.u);
  ASSERT_EQ(h.result.status, SimStatus::kCompleted) << h.result.reason;
  EXPECT_GT((h.result.final_state.head<3>() - r.p_N).norm(), 0.05);
}

TEST(LqrControllers, HeadingDesignIsTheRotatedHoverDesign) {
  // The model is yaw-equivariant: the CARE gain at the hover linearization at ψ = 0.7 is the ψ = 0
  // gain with its position columns rotated, which StateError applies at run time.
  const VehicleParams v = Tt1();
  const Model<double> m(v, {});
  const Model<AutoDiff16> ad(v, {});
  const HoverTrim t0 = SolveHoverTrim(m, 0.0), t1 = SolveHoverTrim(m, 0.7);
  const Linearization l0 = Linearize(ad, t0.x, t0.u), l1 = Linearize(ad, t1.x, t1.u);
  Eigen::VectorXd q(12), r(5);
  q << 1, 1, 4, 1, 1, 4, 33, 33, 8, 0.9, 0.9, 0.9;
  r << 4.4e-5, 4.4e-5, 4.4e-5, 14.6, 14.6;
  const Eigen::MatrixXd K0 = Care(l0.A, l0.B, q.asDiagonal().toDenseMatrix(), r.asDiagonal().toDenseMatrix()).K;
  const Eigen::MatrixXd K1 = Care(l1.A, l1.B, q.asDiagonal().toDenseMatrix(), r.asDiagonal().toDenseMatrix()).K;
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(12, 12);
  T.topLeftCorner(3, 3) = RotationFromEuler(0.0, 0.0, 0.7);
  EXPECT_LT((K1 - K0 * T.transpose()).norm() / K0.norm(), 1e-9);  // both to the Riccati residual
}

TEST(LqrControllers, PlaceWithFasterPolesRecovers) {
  // User poles: the lqr closed-loop spectrum of the default weights, 1.3 times faster.
  const VehicleParams v = Tt1();
  const HoverTrim t = SolveHoverTrim(Model<double>(v, {}));
  const Linearization l = Linearize(Model<AutoDiff16>(v, {}), t.x, t.u);
  Eigen::VectorXd q(12), r(5);
  q << 1, 1, 4, 1, 1, 4, 1 / std::pow(10 * kDeg, 2), 1 / std::pow(10 * kDeg, 2), 1 / std::pow(20 * kDeg, 2),
      1 / std::pow(60 * kDeg, 2), 1 / std::pow(60 * kDeg, 2), 1 / std::pow(60 * kDeg, 2);
  r << 1 / 150.0 / 150.0, 1 / 150.0 / 150.0, 1 / 150.0 / 150.0, 1 / std::pow(15 * kDeg, 2), 1 / std::pow(15 * kDeg, 2);
  const Eigen::VectorXcd E = Care(l.A, l.B, q.asDiagonal().toDenseMatrix(), r.asDiagonal().toDenseMatrix()).E;
  std::vector<double> re(12), im(12);
  for (int i = 0; i < 12; ++i) {
    re[static_cast<std::size_t>(i)] = 1.3 * E[i].real();
    im[static_cast<std::size_t>(i)] = 1.3 * E[i].imag();
  }
  ControllerOptions o;
  o.Set("poles_real_1_s", re);
  o.Set("poles_imag_1_s", im);
  const SetpointReference ref(Eigen::Vector3d(0, 0, -10), 0.0);
  for (const RecoveryCase& c : RecoveryCases()) {
    SCOPED_TRACE(c.name);
    const Flight f = Fly("place", Hover() + c.dx, ref, 12.0, v, v, 500, {}, o);
    ASSERT_EQ(f.result.status, SimStatus::kCompleted) << f.result.reason;
    EXPECT_LT((f.result.final_state.head<3>() - Eigen::Vector3d(0, 0, -10)).norm(), 0.02);  // faster than lqr
    EXPECT_LT(f.result.final_state.tail<3>().norm(), 0.01);
  }
}

TEST(LqrControllers, BadOptionsNameTheKey) {
  const ControllerSetup setup{Tt1(), {}, 500};
  ControllerOptions o;
  o.Set("max_position_error_m", std::vector<double>{1, 1});
  EXPECT_THROW(MakeController("lqr", setup, o), ParameterError);
  ControllerOptions p;
  p.Set("poles_imag_1_s", std::vector<double>{1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});  // not conjugate-closed
  try {
    MakeController("place", setup, p);
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "poles_real_1_s");
  }
}

}  // namespace
}  // namespace tiltrotor
