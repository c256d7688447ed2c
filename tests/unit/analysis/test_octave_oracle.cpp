// SPDX-License-Identifier: GPL-3.0-or-later
// The Octave oracle itself works (so a failing cross-check means the C++ side, not the harness).
#include <gtest/gtest.h>

#include "../octave.hpp"

namespace tiltrotor {
namespace {

TEST(OctaveOracle, RoundTripsAMatrixAndRunsTheControlPackage) {
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -2, -3;
  const Eigen::MatrixXd back = test::OctaveMatrix("A = " + test::OctaveLiteral(A) + "; disp_matrix(A)");
  ASSERT_EQ(back.rows(), 2);
  EXPECT_EQ(back, A);
  // eig of the companion matrix of s² + 3s + 2: −1 and −2.
  const Eigen::MatrixXd e = test::OctaveMatrix("pkg load control; A = " + test::OctaveLiteral(A) +
                                               "; disp_matrix(sort(eig(A)))");
  ASSERT_EQ(e.rows(), 2);
  EXPECT_NEAR(e(0, 0), -2, 1e-14);
  EXPECT_NEAR(e(1, 0), -1, 1e-14);
}

}  // namespace
}  // namespace tiltrotor
