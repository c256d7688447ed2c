// SPDX-License-Identifier: GPL-3.0-or-later
// The report's column operations: the position error and the min–max decimation that keeps spikes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tiltrotor/io/trajectory_columns.hpp"

namespace tiltrotor {
namespace {

/// t, x and a smooth y over n rows, with one spike in y at row `spike`.
TrajectoryColumns Smooth(std::size_t n, std::size_t spike) {
  TrajectoryColumns t;
  t.names = {"t", "x", "y"};
  t.cols.assign(3, std::vector<double>(n));
  t.rows = n;
  for (std::size_t i = 0; i < n; ++i) {
    t.cols[0][i] = 0.001 * static_cast<double>(i);
    t.cols[1][i] = std::sin(t.cols[0][i]);
    t.cols[2][i] = std::cos(t.cols[0][i]);
  }
  t.cols[2][spike] = 50.0;
  return t;
}

TEST(TrajectoryColumns, DecimationKeepsTheEndsAndEverySpikeWithinTheBudget) {
  const TrajectoryColumns t = Smooth(10'007, 7'321);
  const DecimatedRows d = DecimateKeepingExtremes(t, {1, 2}, 500);
  ASSERT_GT(d.buckets, 0u);
  EXPECT_LE(d.idx.size(), 500u);
  EXPECT_GT(d.idx.size(), 400u);  // the bisection uses the budget (≤ 6 rows a bucket: ≥ 67 buckets), not a few
  EXPECT_EQ(d.idx.front(), 0u);
  EXPECT_EQ(d.idx.back(), t.rows - 1);
  EXPECT_TRUE(std::is_sorted(d.idx.begin(), d.idx.end()));
  EXPECT_NE(std::find(d.idx.begin(), d.idx.end(), 7'321u), d.idx.end());  // an even spread (every 20th) misses it
  // The most buckets that fit: a budget of exactly what it kept gives the same rows.
  EXPECT_EQ(DecimateKeepingExtremes(t, {1, 2}, d.idx.size()).idx, d.idx);
  // A short run is kept whole; a budget below one bucket's rows is refused with what it needs.
  EXPECT_EQ(DecimateKeepingExtremes(Smooth(300, 10), {1, 2}, 500).idx.size(), 300u);
  EXPECT_EQ(DecimateKeepingExtremes(Smooth(300, 10), {1, 2}, 500).buckets, 0u);
  try {
    (void)DecimateKeepingExtremes(t, {1, 2}, 3);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("each of its 2 plotted columns are 6 samples"), std::string::npos) << e.what();
  }
}

TEST(TrajectoryColumns, PositionErrorColumnsOnlyForAClosedLoop) {
  TrajectoryColumns t;
  t.names = {"t", "x", "y", "z"};
  t.cols = {{0, 1}, {3, 1}, {4, 2}, {0, -12}};
  t.rows = 2;
  AddPositionErrorColumns(&t);
  EXPECT_EQ(t.names.size(), 4u);  // no reference: nothing added
  t.names.insert(t.names.end(), {"ref_x_N", "ref_y_N", "ref_z_N"});
  t.cols.insert(t.cols.end(), {{0, 1}, {0, 2}, {0, 0}});
  AddPositionErrorColumns(&t);
  ASSERT_EQ(t.names.back(), "pos_err_m");
  EXPECT_EQ(t.cols.back()[0], 5.0);   // |(3, 4, 0)|
  EXPECT_EQ(t.cols.back()[1], 12.0);  // |(0, 0, −12)|
  EXPECT_EQ(t.names[t.names.size() - 2], "pos_err_z_N");
  EXPECT_EQ(t.cols[t.cols.size() - 2][1], -12.0);
}

TEST(TrajectoryColumns, JsonHasConstantsAsOneNumberAndNonFiniteAsNull) {
  TrajectoryColumns t;
  t.names = {"t", "a", "b"};
  t.cols = {{0, 0.5, 1}, {2, 2, 2}, {1.23456789, NAN, 3}};
  t.rows = 3;
  EXPECT_EQ(TrajectoryColumnsJson(t, {0, 1, 2}, {0, 1, 2}), R"({"t":[0,0.5,1],"a":2,"b":[1.23457,null,3]})");
}

}  // namespace
}  // namespace tiltrotor
