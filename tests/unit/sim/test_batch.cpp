// SPDX-License-Identifier: GPL-3.0-or-later
// SimulationBatch: each run steps exactly as Simulate() steps it alone (bit for bit, on 1 or 2
// threads, with output instants inside command periods), inactive runs wait, a run that stops early
// does not stop the others, and wrong shapes are refused.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/config.hpp"
#include "tiltrotor/sim/batch.hpp"

namespace tiltrotor {
namespace {

/// Three different flights of TT-1: hover, rolled in turbulent wind, Heun with an output rate that
/// falls inside command periods (30 Hz against 250 Hz: the output instants split the steps).
std::vector<BatchRun> Runs() {
  BatchRun base;
  base.vehicle = LoadVehicle(test::SourcePath("configs/vehicles/tt1.yaml"));
  const HoverTrim trim = SolveHoverTrim(Model<double>(base.vehicle, base.environment), 0.0);
  base.initial.x0 = trim.x;
  base.initial.x0[2] = -20;
  base.options.duration = 1.5;
  base.options.input_rate = 250;
  base.options.output_rate = 100;
  std::vector<BatchRun> runs(3, base);
  runs[1].initial.x0[6] = 0.2;  // rolled
  runs[1].wind.constant_N = {3, -1, 0};
  runs[1].wind.turbulence = TurbulenceParams{{1, 1, 0.5}, {200, 200, 50}, std::nullopt, 200, 7};
  runs[2].options.integrator.type = IntegratorType::kHeun;
  runs[2].options.output_rate = 30;
  return runs;
}

InputVector<double> Command(const BatchRun& run, std::size_t i) {
  InputVector<double> u = SolveHoverTrim(Model<double>(run.vehicle, run.environment), 0.0).u;
  u[static_cast<Eigen::Index>(i % 3)] *= 1.0 + 0.01 * static_cast<double>(i + 1);
  return u;
}

TEST(SimulationBatch, EachRunIsSimulateAloneBitForBitOnAnyThreadCount) {
  // 40 runs (the three flights with 40 commands): enough for the parallel path (16 runs per task).
  std::vector<BatchRun> runs;
  for (std::size_t i = 0; i < 40; ++i) runs.push_back(Runs()[i % 3]);
  std::vector<Vector12<double>> alone;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Model<double> model(runs[i].vehicle, runs[i].environment);
    InputSchedule u = InputSchedule::Constant(Command(runs[i], i));
    const SimulationResult r = Simulate(model, runs[i].initial, u, WindField(runs[i].wind, runs[i].options.duration),
                                        runs[i].options);
    ASSERT_EQ(r.status, SimStatus::kCompleted) << r.reason;
    alone.push_back(r.final_state);
  }
  for (const int threads : {1, 2}) {
    SimulationBatch batch(runs.size(), threads);
    for (std::size_t i = 0; i < runs.size(); ++i) batch.Start(i, runs[i]);
    SimulationBatch::Rows u(40, 5), x(40, 12);
    for (std::size_t i = 0; i < runs.size(); ++i) u.row(static_cast<Eigen::Index>(i)) = Command(runs[i], i).transpose();
    const std::vector<std::uint8_t> all(40, 1);
    int steps = 0;
    while (!batch.finished(0)) {
      batch.Step(u, all, x);
      ++steps;
    }
    EXPECT_EQ(steps, 375);  // 1.5 s at 250 Hz
    for (std::size_t i = 0; i < runs.size(); ++i) {
      EXPECT_TRUE(batch.finished(i) && !batch.stopped(i));
      EXPECT_EQ(batch.time(i), 1.5);
      EXPECT_EQ(Vector12<double>(x.row(static_cast<Eigen::Index>(i)).transpose()), alone[i]) << "run " << i << ", "
                                                                                          << threads << " threads";
      EXPECT_TRUE(batch.simulation(i).samples().empty());  // stepped, not logged
    }
    SimulationBatch::Rows after(40, 12);
    batch.Step(u, all, after);  // past the end: nothing moves
    EXPECT_EQ(batch.time(0), 1.5);
    EXPECT_EQ(after, x);
    batch.States(after);
    EXPECT_EQ(after, x);
  }
}

TEST(SimulationBatch, InactiveRunsWaitAndAStoppedRunDoesNotStopTheOthers) {
  std::vector<BatchRun> runs = Runs();
  runs[0].initial.x0[2] = -0.5;  // half a metre up with the rotors stopped: ground impact
  runs[0].options.termination.ground_altitude = 0.0;
  SimulationBatch batch(2, 2);
  batch.Start(0, runs[0]);
  batch.Start(1, runs[1]);
  SimulationBatch::Rows u(2, 5), x(2, 12);
  u.row(0).setZero();
  u.row(1) = Command(runs[1], 1).transpose();
  batch.Step(u, {1, 0}, x);
  EXPECT_EQ(batch.time(1), 0.0);  // inactive: waited
  EXPECT_EQ(batch.time(0), 1.0 / 250);
  for (int k = 0; k < 200 && !batch.stopped(0); ++k) batch.Step(u, {1, 1}, x);
  ASSERT_TRUE(batch.stopped(0));
  EXPECT_EQ(batch.status(0), SimStatus::kGroundImpact);
  EXPECT_NE(batch.reason(0).find("ground impact"), std::string::npos) << batch.reason(0);
  // √(2 · 0.5 / g) = 0.32 s of free fall (drag makes it slightly longer), then the run waits.
  EXPECT_NEAR(batch.time(0), std::sqrt(2 * 0.5 / 9.80665), 0.02);
  const double t1 = batch.time(1), t0 = batch.time(0);
  batch.Step(u, {1, 1}, x);
  EXPECT_EQ(batch.time(0), t0);
  EXPECT_EQ(batch.time(1), t1 + 1.0 / 250);
  EXPECT_FALSE(batch.stopped(1));
}

TEST(SimulationBatch, WrongShapesAndIndicesAreRefused) {
  const std::vector<BatchRun> runs = Runs();
  SimulationBatch batch(2, 1);
  EXPECT_FALSE(batch.started(1));
  EXPECT_THROW(batch.Start(2, runs[0]), std::out_of_range);
  batch.Start(0, runs[0]);
  SimulationBatch::Rows x(2, 12);
  batch.States(x);
  EXPECT_TRUE(x.row(1).isZero());  // not started
  EXPECT_THROW(batch.Step(SimulationBatch::Rows::Zero(3, 5), {1, 1}, x), std::invalid_argument);  // rows
  EXPECT_THROW(batch.Step(SimulationBatch::Rows::Zero(2, 7), {1, 1}, x), std::invalid_argument);  // channels
  EXPECT_THROW(batch.Step(SimulationBatch::Rows::Zero(2, 5), {1}, x), std::invalid_argument);     // flags
  SimulationBatch::Rows wrong(2, 11);
  EXPECT_THROW(batch.States(wrong), std::invalid_argument);
  EXPECT_THROW(batch.Step(SimulationBatch::Rows::Zero(2, 5), {1, 1}, wrong), std::invalid_argument);
  EXPECT_THROW((void)batch.time(1), std::logic_error);
  EXPECT_THROW(SimulationBatch(1, -1), std::invalid_argument);
  BatchRun bad = runs[0];
  bad.options.duration = -1;
  EXPECT_THROW(batch.Start(1, bad), std::invalid_argument);
}

}  // namespace
}  // namespace tiltrotor
