// SPDX-License-Identifier: GPL-3.0-or-later
// trajectory.mat beside trajectory.csv: the same numbers and names, read back by Octave. (SciPy's
// loadmat and pandas/numpy reading of the CSV are checked by python/tests/test_outputs.py.)
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../cli/cli_support.hpp"
#include "../octave.hpp"
#include "../test_support.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/io/output.hpp"

namespace tiltrotor {
namespace {

namespace fs = std::filesystem;

/// A short run of the spec vehicle with a yaw-producing differential tilt, so every column moves.
SimulationResult ShortRun() {
  const Model<double> model(test::SpecVehicle(), EnvironmentParams{});
  Vector5d u = SolveHoverTrim(model).u;
  u[3] += 0.02;
  u[4] -= 0.02;
  Vector12<double> x0 = Vector12<double>::Zero();
  x0[2] = -10;
  return test::SimulateConstant(model, x0, u, 0.2, 50);
}

TEST(TrajectoryMat, WrittenBesideTheCsvWithTheSameColumnsAndValues) {
  const fs::path dir = test::Scratch();
  ScenarioResult r;
  r.simulation = ShortRun();
  WriteScenarioOutputs(dir, r);
  ASSERT_TRUE(fs::exists(dir / "trajectory.csv"));
  ASSERT_TRUE(fs::exists(dir / "trajectory.mat"));
  const TrajectoryTable table = MakeTrajectoryTable(r);
  const std::vector<std::string>& columns = table.columns;
  const Eigen::MatrixXd& data = table.data;
  ASSERT_EQ(data.rows(), static_cast<Eigen::Index>(r.simulation.samples.size()));
  ASSERT_EQ(data.cols(), static_cast<Eigen::Index>(columns.size()));

  // Octave: `data` is the table, each column is also a variable of its own, `columns` names them.
  // %.17g round-trips doubles, so the comparison is exact.
  const Eigen::MatrixXd got = test::OctaveMatrix(fmt::format(
      "load('{}'); ok = iscellstr(columns) && numel(columns) == {} && strcmp(columns{{1}}, 't') && "
      "strcmp(columns{{end}}, '{}'); disp_matrix([data, t, z, cmd_delta_l, rotor_thrust_Mz_B, ok * ones(rows(data), 1)])",
      (dir / "trajectory.mat").string(), columns.size(), columns.back()));
  const Eigen::Index n = data.rows(), k = data.cols();
  ASSERT_EQ(got.rows(), n);
  ASSERT_EQ(got.cols(), k + 5);
  EXPECT_EQ(got.leftCols(k), data);
  const auto col = [&](const std::string& name) {
    return Eigen::VectorXd(data.col(std::find(columns.begin(), columns.end(), name) - columns.begin()));
  };
  EXPECT_EQ(Eigen::VectorXd(got.col(k)), col("t"));
  EXPECT_EQ(Eigen::VectorXd(got.col(k + 1)), col("z"));
  EXPECT_EQ(Eigen::VectorXd(got.col(k + 2)), col("cmd_delta_l"));
  EXPECT_EQ(Eigen::VectorXd(got.col(k + 3)), col("rotor_thrust_Mz_B"));
  EXPECT_EQ(got(0, k + 4), 1.0) << "columns is not the cell of the column names";

  // The CSV and the .mat carry the same numbers: fmt's shortest round-trip form parses back exactly.
  std::ifstream csv(dir / "trajectory.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, fmt::format("{}", fmt::join(columns, ",")));
  for (Eigen::Index i = 0; std::getline(csv, line); ++i) {
    std::stringstream ss(line);
    std::string cell;
    for (Eigen::Index c = 0; std::getline(ss, cell, ','); ++c) ASSERT_EQ(std::stod(cell), data(i, c)) << i << "," << c;
  }
}

}  // namespace
}  // namespace tiltrotor
