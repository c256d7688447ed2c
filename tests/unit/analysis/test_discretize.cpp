// SPDX-License-Identifier: GPL-3.0-or-later
// Discretization: ZOH and Tustin (with and without prewarping) against Octave's c2d at the hover
// trim of the spec-example vehicle (both state forms), closed forms, and the prewarping property.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "../octave.hpp"
#include "../test_support.hpp"
#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using test::OctaveLiteral;
using test::OctaveMatrix;
using test::SpecVehicle;

/// max |a − e| / max(1, max |e|): the error relative to the matrix's scale.
double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& e) {
  EXPECT_EQ(a.rows(), e.rows());
  EXPECT_EQ(a.cols(), e.cols());
  if (a.rows() != e.rows() || a.cols() != e.cols() || e.size() == 0) return a.size() == e.size() ? 0 : INFINITY;
  return (a - e).cwiseAbs().maxCoeff() / std::max(1.0, e.cwiseAbs().maxCoeff());
}

/// The hover-trim model of the spec vehicle with outputs that give a non-zero D (the accelerometer).
LinearModel HoverModel(LinearForm form) {
  const VehicleParams v = SpecVehicle();
  const HoverTrim trim = SolveHoverTrim(Model<double>(v, {}), 0.4);
  const std::vector<std::string> outputs{"state", "altitude", "specific_force_B"};
  return form == LinearForm::kEuler ? LinearizeEuler(Model<AutoDiff16>(v, {}), trim.x, trim.u, outputs)
                                    : LinearizeActuator(Model<AutoDiff16>(v, {}), trim.x, trim.u, trim.u, outputs);
}

/// Octave's c2d(ss(A, B, C, D), T, args) as one matrix [A_d B_d; C_d D_d].
Eigen::MatrixXd OctaveC2d(const LinearModel& lm, double T, const std::string& args) {
  return OctaveMatrix(fmt::format("pkg load control; sys = c2d(ss({}, {}, {}, {}), {:.17g}, {}); "
                                  "disp_matrix([sys.a sys.b; sys.c sys.d])",
                                  OctaveLiteral(lm.A), OctaveLiteral(lm.B), OctaveLiteral(lm.C), OctaveLiteral(lm.D), T,
                                  args));
}

struct Blocks {
  Eigen::MatrixXd A, B, C, D;
};
Blocks Split(const Eigen::MatrixXd& M, Eigen::Index n, Eigen::Index m) {
  const Eigen::Index p = M.rows() - n;
  return {M.topLeftCorner(n, n), M.topRightCorner(n, m), M.bottomLeftCorner(p, n), M.bottomRightCorner(p, m)};
}

// Tolerances against Octave. ZOH: Eigen's Padé scaling-and-squaring exp() and SLICOT MB05ND (used by
// Octave) are different backward-stable algorithms; for ‖AT‖ ≤ 1 both are accurate to a few ulp of
// ‖e^{AT}‖, so 1e-13 relative bounds the difference with margin (measured: ≈ 1e-16).
// Tustin: the same SLICOT AB04MD with the same α, β on the same data; only the LAPACK/BLAS call
// order may differ (≈ 1e-16 measured), and 1e-13 relative still catches a wrong β (2/T vs prewarped
// differ at 1e-6 relative here) or a wrong realization (√(2β) scaling) by many orders of magnitude.
constexpr double kOctaveTol = 1e-13;

TEST(DiscretizeOctave, ZeroOrderHoldMatchesC2dZohAtHoverTrim) {
  const double T = 0.02;
  for (const LinearForm form : {LinearForm::kEuler, LinearForm::kActuator}) {
    const LinearModel lm = HoverModel(form);
    const DiscreteLti zoh = ZeroOrderHold(lm.A, lm.B, T);
    const Eigen::MatrixXd ref = OctaveC2d(lm, T, "'zoh'");
    ASSERT_EQ(ref.rows(), lm.A.rows() + lm.C.rows()) << ToString(form);
    const Blocks o = Split(ref, lm.A.rows(), lm.B.cols());
    EXPECT_LE(RelativeError(zoh.A_d, o.A), kOctaveTol) << ToString(form);
    EXPECT_LE(RelativeError(zoh.B_d, o.B), kOctaveTol) << ToString(form);
    EXPECT_EQ(o.C, lm.C) << "ZOH keeps C";
    EXPECT_EQ(o.D, lm.D) << "ZOH keeps D";
    RecordProperty(std::string("zoh_rel_error_") + ToString(form),
                   fmt::format("{:.3g}", std::max(RelativeError(zoh.A_d, o.A), RelativeError(zoh.B_d, o.B))));
  }
}

TEST(DiscretizeOctave, TustinMatchesC2dTustinAndPrewarpAtHoverTrim) {
  const double T = 0.02, w0 = 30;  // rad/s, prewarping at about the actuator bandwidth
  for (const LinearForm form : {LinearForm::kEuler, LinearForm::kActuator}) {
    const LinearModel lm = HoverModel(form);
    for (const double prewarp : {0.0, w0}) {
      const DiscreteStateSpace d = Tustin(lm.A, lm.B, lm.C, lm.D, T, prewarp);
      const Eigen::MatrixXd ref = OctaveC2d(lm, T, prewarp > 0 ? fmt::format("'prewarp', {:.17g}", prewarp) : "'tustin'");
      ASSERT_EQ(ref.rows(), lm.A.rows() + lm.C.rows()) << ToString(form);
      const Blocks o = Split(ref, lm.A.rows(), lm.B.cols());
      const double err = std::max({RelativeError(d.A_d, o.A), RelativeError(d.B_d, o.B), RelativeError(d.C_d, o.C),
                                   RelativeError(d.D_d, o.D)});
      EXPECT_LE(err, kOctaveTol) << ToString(form) << " prewarp " << prewarp;
      EXPECT_EQ(d.T, T);
      RecordProperty(fmt::format("tustin_rel_error_{}_{}", ToString(form), prewarp), fmt::format("{:.3g}", err));
    }
  }
}

TEST(Discretize, ZeroOrderHoldOfDoubleIntegratorIsClosedForm) {
  // ẍ = u: A_d = [[1, T], [0, 1]], B_d = [T²/2, T] exactly.
  Eigen::Matrix2d A;
  A << 0, 1, 0, 0;
  const Eigen::Vector2d B(0, 1);
  const double T = 0.3;
  const DiscreteLti d = ZeroOrderHold(A, B, T);
  EXPECT_LE(RelativeError(d.A_d, (Eigen::Matrix2d() << 1, T, 0, 1).finished()), 1e-15);
  EXPECT_LE(RelativeError(d.B_d, Eigen::Vector2d(T * T / 2, T)), 1e-15);
}

TEST(Discretize, TustinOfFirstOrderSystemIsClosedForm) {
  // ẋ = a x + b u, y = c x + d u, β = 2/T: A_d = (β + a)/(β − a), B_d = √(2β) b/(β − a),
  // C_d = √(2β) c/(β − a), D_d = d + c b/(β − a).
  const double a = -3, b = 2, c = 0.5, d = 0.1, T = 0.1, beta = 2 / T;
  const DiscreteStateSpace s = Tustin(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                                      Eigen::MatrixXd::Constant(1, 1, c), Eigen::MatrixXd::Constant(1, 1, d), T);
  EXPECT_NEAR(s.A_d(0, 0), (beta + a) / (beta - a), 1e-15);
  EXPECT_NEAR(s.B_d(0, 0), std::sqrt(2 * beta) * b / (beta - a), 1e-15);
  EXPECT_NEAR(s.C_d(0, 0), std::sqrt(2 * beta) * c / (beta - a), 1e-15);
  EXPECT_NEAR(s.D_d(0, 0), d + c * b / (beta - a), 1e-15);
}

/// H(s) = C (sI − A)⁻¹ B + D at a complex frequency.
Eigen::MatrixXcd Response(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                          const Eigen::MatrixXd& D, std::complex<double> s) {
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(A.rows(), A.cols()) - A.cast<std::complex<double>>();
  return C.cast<std::complex<double>>() * M.partialPivLu().solve(B.cast<std::complex<double>>()) +
         D.cast<std::complex<double>>();
}

TEST(Discretize, PrewarpedTustinMatchesTheFrequencyResponseAtTheWarpFrequency) {
  // The defining property of prewarping: H_d(e^{jω₀T}) = H(jω₀) exactly; plain Tustin warps ω₀ to
  // (2/T) tan(ω₀T/2) and misses it. Hover model, ω₀T = 1 (a large warp, so the difference is clear).
  const LinearModel lm = HoverModel(LinearForm::kEuler);
  const double T = 0.05, w0 = 20;
  const std::complex<double> j(0, 1), z = std::exp(j * w0 * T);
  const Eigen::MatrixXcd Hc = Response(lm.A, lm.B, lm.C, lm.D, j * w0);
  const double scale = Hc.cwiseAbs().maxCoeff();
  const DiscreteStateSpace pw = Tustin(lm.A, lm.B, lm.C, lm.D, T, w0);
  const DiscreteStateSpace tu = Tustin(lm.A, lm.B, lm.C, lm.D, T);
  // Rounding in the solves with (βI − A) and (zI − A_d), both well conditioned here: ≪ 1e-12.
  EXPECT_LE((Response(pw.A_d, pw.B_d, pw.C_d, pw.D_d, z) - Hc).cwiseAbs().maxCoeff() / scale, 1e-12);
  EXPECT_GT((Response(tu.A_d, tu.B_d, tu.C_d, tu.D_d, z) - Hc).cwiseAbs().maxCoeff() / scale, 1e-2);
}

TEST(Discretize, BadArgumentsAreRejectedWithTheirValues) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2), B = Eigen::MatrixXd::Ones(2, 1);
  const Eigen::MatrixXd C = Eigen::MatrixXd::Ones(1, 2), D = Eigen::MatrixXd::Zero(1, 1);
  auto message = [](const auto& f) {
    try {
      f();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message([&] { ZeroOrderHold(A, B, 0); }).find("T = 0 s must be finite and > 0"), std::string::npos);
  EXPECT_NE(message([&] { ZeroOrderHold(A, B, NAN); }).find("T = nan s"), std::string::npos);
  EXPECT_NE(message([&] { ZeroOrderHold(Eigen::MatrixXd::Ones(2, 3), B, 1); }).find("A is 2x3"), std::string::npos);
  EXPECT_NE(message([&] { ZeroOrderHold(A, Eigen::MatrixXd::Ones(3, 1), 1); }).find("B has 3 rows; expected 2"),
            std::string::npos);
  EXPECT_NE(message([&] { Tustin(A, B, Eigen::MatrixXd::Ones(1, 3), D, 0.1); }).find("C has 3 columns"), std::string::npos);
  EXPECT_NE(message([&] { Tustin(A, B, C, Eigen::MatrixXd::Zero(2, 1), 0.1); }).find("D is 2x1; expected 1x1"),
            std::string::npos);
  EXPECT_NE(message([&] { Tustin(A, B, C, D, 0.1, 40); }).find("must be 0 (none) or in (0, pi/T)"), std::string::npos);
  // A = (2/T) I makes βI − A singular: SLICOT reports it, and so must Tustin.
  EXPECT_NE(message([&] { Tustin(20 * A, B, C, D, 0.1); }).find("beta I - A is singular (A has the eigenvalue beta = 20"),
            std::string::npos);
}

}  // namespace
}  // namespace tiltrotor
