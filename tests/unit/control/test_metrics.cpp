// SPDX-License-Identifier: GPL-3.0-or-later
// Flight metrics on synthetic runs whose values follow by hand, and the controller-model mismatch.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "tiltrotor/control/metrics.hpp"
#include "tiltrotor/control/scenario.hpp"
#include "tiltrotor/model/wing.hpp"

namespace tiltrotor {
namespace {

/// 101 samples over 1 s: x = 1 m for i < 50, −0.05 m for 50 ≤ i < 60 (inside the 0.1 m band, past
/// the target), 0 after; the reference is the origin; ω = 500 rad/s on every rotor.
SimulationResult SyntheticRun(const VehicleParams& v) {
  SimulationResult r;
  for (int i = 0; i <= 100; ++i) {
    Sample s;
    s.t = 0.01 * i;
    s.x.setZero();
    s.x[0] = i < 50 ? 1.0 : i < 60 ? -0.05 : 0.0;
    if (i == 20) s.x[6] = 0.2;  // one sample with a 0.2 rad roll
    // The left tilt steps from a quarter to three quarters of its range at i = 50.
    const double range = v.tilt.delta_max - v.tilt.delta_min;
    s.u_cmd.resize(5);
    s.u_cmd << 500, 500, 500, v.tilt.delta_min + (i < 50 ? 0.25 : 0.75) * range, 0;
    s.u_actual = s.u_cmd;
    r.samples.push_back(s);
  }
  r.t_final = 1.0;
  r.final_state = r.samples.back().x;
  return r;
}

TEST(Metrics, ValuesOfASyntheticRunFollowByHand) {
  const VehicleParams v = test::SpecVehicle();
  const SimulationResult run = SyntheticRun(v);
  const std::vector<ReferenceSample> ref(run.samples.size());
  ControllerStats stats;
  stats.updates = 250;
  stats.saturated_updates = 25;
  stats.max_saturation = 0.3;
  MetricOptions o;
  o.final_window = 0.3;
  const FlightMetrics m = ComputeMetrics(run, ref, stats, Model<double>(v, {}), o);
  EXPECT_TRUE(m.stable) << m.unstable_reason;
  // Exact sums over the samples (the only rounding is in the sums themselves: 1e-14).
  EXPECT_NEAR(m.rms_position_error_m, std::sqrt((50 * 1.0 + 10 * 0.0025) / 101.0), 1e-14);
  EXPECT_DOUBLE_EQ(m.max_position_error_m, 1.0);
  EXPECT_DOUBLE_EQ(m.final_position_error_m, 0.0);
  EXPECT_DOUBLE_EQ(m.settle_time_s, 0.5);    // the first sample inside the band for good is i = 50
  EXPECT_NEAR(m.overshoot_m, 0.05, 1e-15);   // past the target, against the initial error
  EXPECT_NEAR(m.max_attitude_deg, 0.2 * 180 / M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(m.saturation_fraction, 0.1);
  EXPECT_DOUBLE_EQ(m.max_saturation, 0.3);
  // Command effort: the tilt channel is 0.5 (normalised) away from the first command in 51 of
  // 101 samples; its total variation is one step of 0.5 over 1 s.
  EXPECT_NEAR(m.control_effort, std::sqrt(51 * 0.25 / 101.0), 1e-14);
  EXPECT_NEAR(m.command_variation_per_s, 0.5, 1e-14);
  // Shaft energy at constant speed: Σ kQ ω³ × 1 s.
  double power = 0;
  for (const RotorParams& r : v.rotors) power += r.k_Q * 500.0 * 500.0 * 500.0;
  EXPECT_NEAR(m.energy_J, power, 1e-9 * power);
}

TEST(Metrics, EachStabilityCriterionFailsWithItsNumbers) {
  const VehicleParams v = test::SpecVehicle();
  const std::vector<ReferenceSample> ref(101);
  MetricOptions o;
  o.final_window = 0.3;
  {
    SimulationResult run = SyntheticRun(v);
    run.samples[90].x[11] = 2.0;  // 2 rad/s yaw rate in the final window
    const FlightMetrics m = ComputeMetrics(run, ref, {}, Model<double>(v, {}), o);
    EXPECT_FALSE(m.stable);
    EXPECT_NE(m.unstable_reason.find("body rate 2 rad/s > 1 rad/s"), std::string::npos) << m.unstable_reason;
  }
  {
    SimulationResult run = SyntheticRun(v);
    run.samples[95].x[1] = 1.5;  // 1.5 m off in the final window
    const FlightMetrics m = ComputeMetrics(run, ref, {}, Model<double>(v, {}), o);
    EXPECT_FALSE(m.stable);
    EXPECT_NE(m.unstable_reason.find("position error 1.5 m > 1 m"), std::string::npos) << m.unstable_reason;
    EXPECT_NEAR(m.settle_time_s, 0.96, 1e-15);  // back inside the band for good from the next sample
  }
  {
    SimulationResult run = SyntheticRun(v);
    run.samples[10].x[7] = 1.5;  // 86° pitch
    EXPECT_NE(ComputeMetrics(run, ref, {}, Model<double>(v, {}), o).unstable_reason.find("attitude reached 85.9 deg > 80 deg"),
              std::string::npos);
  }
  {
    SimulationResult run = SyntheticRun(v);
    run.status = SimStatus::kGroundImpact;
    run.reason = "hit the ground";
    const FlightMetrics m = ComputeMetrics(run, ref, {}, Model<double>(v, {}), o);
    EXPECT_FALSE(m.stable);
    EXPECT_EQ(m.unstable_reason, "run ended early: ground_impact (hit the ground)");
    EXPECT_TRUE(std::isnan(m.settle_time_s));
  }
  EXPECT_THROW(ComputeMetrics(SyntheticRun(v), std::vector<ReferenceSample>(3), {}, Model<double>(v, {}), o), std::invalid_argument);
}

TEST(Metrics, ReferenceErrorsUseTheReferenceAtEachSample) {
  // The vehicle sits still at x = 1 m while the reference is there: zero error, settled at once.
  const VehicleParams v = test::SpecVehicle();
  SimulationResult run = SyntheticRun(v);
  std::vector<ReferenceSample> ref(run.samples.size());
  for (std::size_t i = 0; i < ref.size(); ++i) ref[i].p_N.x() = run.samples[i].x[0];
  const FlightMetrics m = ComputeMetrics(run, ref, {}, Model<double>(v, {}), {});
  EXPECT_DOUBLE_EQ(m.rms_position_error_m, 0.0);
  EXPECT_DOUBLE_EQ(m.settle_time_s, 0.0);
  // Heading error wraps: ψ = 179°, ψ_ref = −179° is a 2° error.
  for (auto& s : run.samples) s.x[8] = 179 * M_PI / 180;
  for (auto& r : ref) r.psi = -179 * M_PI / 180;
  EXPECT_NEAR(ComputeMetrics(run, ref, {}, Model<double>(v, {}), {}).rms_yaw_error_deg, 2.0, 1e-9);
}

TEST(ControllerModel, ScalesMassInertiaAndThrustCoefficient) {
  const VehicleParams plant = test::SpecVehicle();
  const VehicleParams m = ControllerModel(plant, {1.2, 0.8, 1.1});
  EXPECT_DOUBLE_EQ(m.mass, 1.2 * plant.mass);
  EXPECT_TRUE(m.inertia.isApprox(0.8 * plant.inertia, 1e-15));
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(m.rotors[i].k_T, 1.1 * plant.rotors[i].k_T);
    EXPECT_DOUBLE_EQ(m.rotors[i].k_Q, plant.rotors[i].k_Q);  // only the thrust coefficient
  }
  try {
    ControllerModel(plant, {1.0, -1.0, 1.0});
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "inertia_scale");
  }
}

TEST(ControllerModel, ScalesTheWingsAttachedFlowLiftOnly) {
  const VehicleParams plant = LoadVehicle(test::SourcePath("configs/vehicles/tt1-vtol.yaml"));
  ModelMismatch mismatch;
  mismatch.lift_coefficient_scale = 0.8;
  const VehicleParams m = ControllerModel(plant, mismatch);
  const WingParams &w = *m.wing, &p = *plant.wing;
  EXPECT_DOUBLE_EQ(w.C_L_0, 0.8 * p.C_L_0);
  EXPECT_DOUBLE_EQ(w.C_L_alpha, 0.8 * p.C_L_alpha);
  EXPECT_DOUBLE_EQ(w.C_L_q, 0.8 * p.C_L_q);
  EXPECT_DOUBLE_EQ(w.C_L_eta, 0.8 * p.C_L_eta);
  EXPECT_DOUBLE_EQ(w.C_N_90, p.C_N_90);  // the flat plate, the stall, drag and moments are kept
  EXPECT_DOUBLE_EQ(w.stall_angle, p.stall_angle);
  EXPECT_DOUBLE_EQ(w.C_D_p, p.C_D_p);
  EXPECT_DOUBLE_EQ(w.C_m_alpha, p.C_m_alpha);
  EXPECT_DOUBLE_EQ(m.mass, plant.mass);
  // Below the stall the blend is ~0, so the model's C_L(alpha) is 0.8 x the plant's.
  EXPECT_NEAR(CalcWingCoefficients<double>(w, 0.05).C_L, 0.8 * CalcWingCoefficients<double>(p, 0.05).C_L, 1e-6);
  try {
    ControllerModel(test::SpecVehicle(), mismatch);  // no wing
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "lift_coefficient_scale");
    EXPECT_NE(std::string(e.what()).find("needs a vehicle with a wing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tiltrotor
