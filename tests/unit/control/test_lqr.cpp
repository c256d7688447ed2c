// SPDX-License-Identifier: GPL-3.0-or-later
// Design numerics of control/lqr.hpp: CARE/DARE (SB02MD, SB02OD fallback) against closed forms and
// Octave's lqr/dlqr (with a cross term), the two solvers against each other and the fallback
// criteria, the integral augmentation, and the robust pole placement against Octave's
// place where that works (single input: the gain is unique) and on the 12×5 hover model, where
// SB01BD (and so Octave's place) returns a useless gain.
#include <gtest/gtest.h>

#include <string>

#include "../octave.hpp"
#include "../test_support.hpp"
#include "tiltrotor/analysis/discretize.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"
#include "tiltrotor/control/lqr.hpp"

namespace tiltrotor {
namespace {

using test::OctaveLiteral;
using test::OctaveMatrix;
using cd = std::complex<double>;

/// The exact 12-state hover linearization of tt1 at ψ = 0.
Linearization HoverModel() {
  const VehicleParams v = LoadVehicle(test::SourcePath("configs/vehicles/tt1.yaml"));
  const EnvironmentParams env{};
  const HoverTrim trim = SolveHoverTrim(Model<double>(v, env));
  return Linearize(Model<AutoDiff16>(v, env), trim.x, trim.u);
}

/// Weights in the scale of the hover model (Bryson: 1 m, 1 m/s, 0.2 rad, 1 rad/s; 100 rad/s, 0.2 rad).
Eigen::MatrixXd HoverQ() {
  Eigen::VectorXd q(12);
  q << 1, 1, 1, 1, 1, 1, 25, 25, 25, 1, 1, 1;
  return q.asDiagonal();
}
Eigen::MatrixXd HoverR() {
  Eigen::VectorXd r(5);
  r << 1e-4, 1e-4, 1e-4, 25, 25;
  return r.asDiagonal();
}
Eigen::MatrixXd HoverN() {  // a small cross term keeping [Q N; Nᵀ R] > 0
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(12, 5);
  N(2, 0) = N(2, 1) = N(2, 2) = 1e-3;
  N(8, 3) = 0.5;
  N(8, 4) = -0.5;
  return N;
}

/// Relative Frobenius distance.
double Rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

/// The message of the std::runtime_error `f` throws ("" if none).
template <class F> std::string RuntimeMessage(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Care, DoubleIntegratorClosedForm) {
  // ẍ = u, Q = I, R = 1: S = [√3 1; 1 √3], K = [1 √3], closed loop s² + √3 s + 1 (ζ = √3/2, ωn = 1).
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const RiccatiSolution s = Care(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  const double r3 = std::sqrt(3.0);
  EXPECT_NEAR(s.K(0, 0), 1.0, 1e-12);  // well conditioned 2×2: a few ulps
  EXPECT_NEAR(s.K(0, 1), r3, 1e-12);
  EXPECT_NEAR(s.S(0, 0), r3, 1e-12);
  EXPECT_NEAR(s.S(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(s.S(1, 1), r3, 1e-12);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(s.E[i].real(), -r3 / 2, 1e-12);
  EXPECT_NEAR(std::abs(s.E[0].imag()), 0.5, 1e-12);
  EXPECT_LT(s.residual, 1e-14);
}

TEST(Dare, ScalarClosedForm) {
  // x⁺ = x + u, q = r = 1: S² − S − 1 = 0 → S = φ (golden ratio), K = S/(1 + S) = 1/φ, λ = 1 − K.
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  const RiccatiSolution s = Dare(one, one, one, one);
  const double phi = (1 + std::sqrt(5.0)) / 2;
  EXPECT_NEAR(s.S(0, 0), phi, 1e-13);
  EXPECT_NEAR(s.K(0, 0), 1 / phi, 1e-13);
  EXPECT_NEAR(s.E[0].real(), 1 - 1 / phi, 1e-13);
}

TEST(Care, MatchesOctaveLqrOnTheHoverModelWithCrossTerm) {
  const Linearization lin = HoverModel();
  const Eigen::MatrixXd A = lin.A, B = lin.B;
  const RiccatiSolution s = Care(A, B, HoverQ(), HoverR(), HoverN());
  const std::string setup = fmt::format("pkg load control; A = {}; B = {}; Q = {}; R = {}; N = {};", OctaveLiteral(A),
                                        OctaveLiteral(B), OctaveLiteral(HoverQ()), OctaveLiteral(HoverR()),
                                        OctaveLiteral(HoverN()));
  const Eigen::MatrixXd K_oct = OctaveMatrix(setup + "[K, S] = lqr(A, B, Q, R, N); disp_matrix(K)");
  const Eigen::MatrixXd S_oct = OctaveMatrix(setup + "[K, S] = lqr(A, B, Q, R, N); disp_matrix(S)");
  ASSERT_EQ(K_oct.rows(), 5);
  // SB02MD here, SB02OD in Octave; both residuals are ~1e-13, so agreement to 1e-9 relative leaves
  // room for the two methods' different rounding.
  EXPECT_LT(Rel(s.K, K_oct), 1e-9);
  EXPECT_LT(Rel(s.S, S_oct), 1e-9);
  EXPECT_LT(s.residual, 1e-10);
  for (Eigen::Index i = 0; i < 12; ++i) EXPECT_LT(s.E[i].real(), 0);
}

TEST(Dare, MatchesOctaveDlqrWithCrossTermOnTheDiscretizedHoverModel) {
  const Linearization lin = HoverModel();
  const DiscreteLti d = ZeroOrderHold(lin.A, lin.B, 1.0 / 250);
  const double T = 1.0 / 250;  // weights scaled by T (the sampled continuous cost, to first order)
  const Eigen::MatrixXd Q = HoverQ() * T, R = HoverR() * T, N = HoverN() * T;
  const RiccatiSolution s = Dare(d.A_d, d.B_d, Q, R, N);
  const std::string setup = fmt::format("pkg load control; A = {}; B = {}; Q = {}; R = {}; N = {};",
                                        OctaveLiteral(d.A_d), OctaveLiteral(d.B_d), OctaveLiteral(Q), OctaveLiteral(R),
                                        OctaveLiteral(N));
  const Eigen::MatrixXd K_oct = OctaveMatrix(setup + "[K, S] = dlqr(A, B, Q, R, N); disp_matrix(K)");
  const Eigen::MatrixXd S_oct = OctaveMatrix(setup + "[K, S] = dlqr(A, B, Q, R, N); disp_matrix(S)");
  ASSERT_EQ(K_oct.rows(), 5);
  // The DARE at a 4 ms period is stiffer (eigenvalues near 1): 1e-7 relative.
  EXPECT_LT(Rel(s.K, K_oct), 1e-7);
  EXPECT_LT(Rel(s.S, S_oct), 1e-7);
  for (Eigen::Index i = 0; i < 12; ++i) EXPECT_LT(std::abs(s.E[i]), 1);
}

TEST(Care, FailureMessagesSayWhy) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;  // the unstable mode 1 is not reached by B
  B << 0, 1;
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2), I1 = Eigen::MatrixXd::Identity(1, 1);
  EXPECT_NE(RuntimeMessage([&] { Care(A, B, I2, I1); }).find("not stabilisable"), std::string::npos);
  EXPECT_NE(RuntimeMessage([&] { Care(A, B, I2, I1); }).find("1"), std::string::npos);
  A(0, 0) = -1;
  EXPECT_NE(RuntimeMessage([&] { Care(A, B, I2, -I1); }).find("R is not positive definite"), std::string::npos);
  EXPECT_NE(RuntimeMessage([&] { Dare(0.5 * A, B, I2, Eigen::MatrixXd::Zero(1, 1)); }).find("R is not positive definite"),
            std::string::npos);
  // A zero residual tolerance is not met by a residual with rounding in it: the residual check must
  // fire with its own message (after SB02MD is rejected for the same reason, SB02OD runs).
  Eigen::MatrixXd A2(2, 2), B2(2, 1);
  A2 << -1, 0.3, 0.7, -2;
  B2 << 0.2, 1;
  ASSERT_GT(Care(A2, B2, I2, I1, {}, 1.0, RiccatiSolver::kGeneralizedSchur).residual, 0.0);
  EXPECT_NE(RuntimeMessage([&] { Care(A2, B2, I2, I1, {}, 0.0); }).find("residual is too large"), std::string::npos);
  Eigen::MatrixXd N(2, 1);
  N << 10, 0;  // Q − N R⁻¹ Nᵀ < 0
  EXPECT_NE(RuntimeMessage([&] { Care(A, B, I2, I1, N); }).find("not positive semidefinite"), std::string::npos);
  EXPECT_THROW(Care(A, B, Eigen::MatrixXd::Identity(3, 3), I1), std::invalid_argument);
}

/// Largest distance from an eigenvalue of `a` to the nearest of `b`, relative to max |b| (the two
/// solvers' E come from separate eigensolver runs, so their order may differ).
double SpectrumDistance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  double d = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) d = std::max(d, (b.array() - a[i]).abs().minCoeff());
  return d / b.cwiseAbs().maxCoeff();
}

TEST(Care, HamiltonianSchurIsChosenOnTheHoverModelAndAgreesWithSb02od) {
  const Linearization lin = HoverModel();
  const Eigen::MatrixXd A = lin.A, B = lin.B;
  for (const Eigen::MatrixXd& N : {Eigen::MatrixXd(), HoverN()}) {
    const RiccatiSolution fast = Care(A, B, HoverQ(), HoverR(), N);
    const RiccatiSolution ref = Care(A, B, HoverQ(), HoverR(), N, kRiccatiResidualTolerance, RiccatiSolver::kGeneralizedSchur);
    EXPECT_EQ(fast.solver, RiccatiSolver::kHamiltonianSchur) << fast.fallback_reason;
    EXPECT_EQ(fast.fallback_reason, "");
    EXPECT_EQ(ref.solver, RiccatiSolver::kGeneralizedSchur);
    // Two backward-stable methods on a problem with rcond ≈ 1e-2..1e-3 and residuals ~1e-14: they agree
    // to ~1e-12 here; 1e-9 is the bound the Octave comparison (same algorithm) already uses.
    EXPECT_LT(Rel(fast.K, ref.K), 1e-9);
    EXPECT_LT(Rel(fast.S, ref.S), 1e-9);
    EXPECT_LT(SpectrumDistance(fast.E, ref.E), 1e-9);
    EXPECT_LT(fast.residual, 1e-12);
    EXPECT_GT(fast.rcond, kSchurMinRcond);
  }
}

TEST(Care, HamiltonianSchurIsKeptForAnIllConditionedDiagonalR) {
  // Two decoupled double integrators, the second input 1e10 times cheaper (cond(R) = 1e10). Forming
  // B R⁻¹ Bᵀ is exact here, and SB02MD stays accurate (measured: residual 3e-12, K to 1.2e-11;
  // SB02OD: residual 1.5e-8, K to 4e-8): no fallback on cond(R).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4), B = Eigen::MatrixXd::Zero(4, 2);
  A(0, 1) = A(2, 3) = 1;
  B(1, 0) = B(3, 1) = 1;
  const double r2 = 1e-10;
  Eigen::MatrixXd R(2, 2);
  R << 1, 0, 0, r2;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(4, 4);
  const RiccatiSolution s = Care(A, B, Q, R);
  EXPECT_EQ(s.solver, RiccatiSolver::kHamiltonianSchur) << s.fallback_reason;
  // Closed form per axis (ẍ = u, Q = I, r): K = [1/√r, √((1 + 2√r)/r)], zero coupling.
  EXPECT_NEAR(s.K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(s.K(0, 1), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s.K(1, 2) * std::sqrt(r2), 1.0, 1e-10);  // relative (the entry is 1e5); measured 1.2e-11
  EXPECT_NEAR(s.K(1, 3) / std::sqrt((1 + 2 * std::sqrt(r2)) / r2), 1.0, 1e-10);
  EXPECT_LT(std::abs(s.K(0, 2)) + std::abs(s.K(0, 3)) + std::abs(s.K(1, 0)) + std::abs(s.K(1, 1)), 1e-6);
  EXPECT_LT(s.residual, 1e-10);
}

TEST(Care, FallsBackToSb02odForANearlyUncontrollableModeAndAgreesWithOctave) {
  // ẋ₁ = x₁ + εu, ẋ₂ = −x₂ + u with ε = 3e-4: the unstable mode is barely reachable, ‖S‖ ≈ 3e7, and
  // SB02MD's rcond of U₁₁ (≈ 3e-8) is far below kSchurMinRcond: auto runs SB02OD.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 3e-4, 1;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2), R = Eigen::MatrixXd::Identity(1, 1);
  const RiccatiSolution s = Care(A, B, Q, R);
  EXPECT_EQ(s.solver, RiccatiSolver::kGeneralizedSchur);
  EXPECT_NE(s.fallback_reason.find("rcond"), std::string::npos) << s.fallback_reason;
  EXPECT_LT(s.residual, 1e-9);  // measured 2e-10 (SB02MD: 2e-9)
  const std::string setup = fmt::format("pkg load control; A = {}; B = {}; Q = {}; R = {};", OctaveLiteral(A),
                                        OctaveLiteral(B), OctaveLiteral(Q), OctaveLiteral(R));
  const Eigen::MatrixXd K_oct = OctaveMatrix(setup + "K = lqr(A, B, Q, R); disp_matrix(K)");
  const Eigen::MatrixXd S_oct = OctaveMatrix(setup + "[K, S] = lqr(A, B, Q, R); disp_matrix(S)");
  // Same algorithm as Octave; the problem's condition (≈ 1/rcond ≈ 1e8) times ε allows ~1e-8.
  EXPECT_LT(Rel(s.K, K_oct), 1e-7);
  EXPECT_LT(Rel(s.S, S_oct), 1e-7);
  // Forced, SB02MD's result is still accepted by the residual check and agrees with the fallback
  // to ε/rcond ≈ 1e-8 (1e-6 with margin).
  const RiccatiSolution fast = Care(A, B, Q, R, {}, kRiccatiResidualTolerance, RiccatiSolver::kHamiltonianSchur);
  EXPECT_EQ(fast.solver, RiccatiSolver::kHamiltonianSchur);
  EXPECT_LT(fast.rcond, kSchurMinRcond);
  EXPECT_LT(Rel(fast.K, s.K), 1e-6);
  EXPECT_LT(Rel(fast.S, s.S), 1e-6);
  EXPECT_LT(SpectrumDistance(fast.E, s.E), 1e-6);
}

TEST(Dare, HamiltonianSchurOnTheHoverModelAndFallbackForASingularA) {
  const Linearization lin = HoverModel();
  const DiscreteLti d = ZeroOrderHold(lin.A, lin.B, 1.0 / 250);
  const double T = 1.0 / 250;
  const RiccatiSolution fast = Dare(d.A_d, d.B_d, HoverQ() * T, HoverR() * T, HoverN() * T);
  const RiccatiSolution ref = Dare(d.A_d, d.B_d, HoverQ() * T, HoverR() * T, HoverN() * T, kRiccatiResidualTolerance,
                                   RiccatiSolver::kGeneralizedSchur);
  EXPECT_EQ(fast.solver, RiccatiSolver::kHamiltonianSchur) << fast.fallback_reason;
  EXPECT_EQ(ref.solver, RiccatiSolver::kGeneralizedSchur);
  // As the Octave dlqr comparison: eigenvalues near 1 at 4 ms make the DARE stiffer, 1e-7.
  EXPECT_LT(Rel(fast.K, ref.K), 1e-7);
  EXPECT_LT(Rel(fast.S, ref.S), 1e-7);
  EXPECT_LT(SpectrumDistance(fast.E, ref.E), 1e-7);

  // x₁⁺ = x₁ + x₂, x₂⁺ = u (a one-step input delay): A is singular, SB02MD cannot build the
  // symplectic matrix (INFO 1), SB02OD can. Octave's dlqr is the reference.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 1, 0, 0;
  B << 0, 1;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2), R = Eigen::MatrixXd::Identity(1, 1);
  const RiccatiSolution s = Dare(A, B, Q, R);
  EXPECT_EQ(s.solver, RiccatiSolver::kGeneralizedSchur);
  EXPECT_NE(s.fallback_reason.find("INFO = 1"), std::string::npos) << s.fallback_reason;
  const std::string setup = fmt::format("pkg load control; A = {}; B = {}; Q = {}; R = {};", OctaveLiteral(A),
                                        OctaveLiteral(B), OctaveLiteral(Q), OctaveLiteral(R));
  const Eigen::MatrixXd K_oct = OctaveMatrix(setup + "[K, S] = dlqr(A, B, Q, R); disp_matrix(K)");
  const Eigen::MatrixXd S_oct = OctaveMatrix(setup + "[K, S] = dlqr(A, B, Q, R); disp_matrix(S)");
  EXPECT_LT(Rel(s.K, K_oct), 1e-12);  // 2×2, well conditioned, same algorithm: a few ulps
  EXPECT_LT(Rel(s.S, S_oct), 1e-12);
  EXPECT_THROW(Dare(A, B, Q, R, {}, kRiccatiResidualTolerance, RiccatiSolver::kHamiltonianSchur), std::runtime_error);
}

TEST(LqiAugment, BuildsTheIntegratorRowsAndIsSolvableOnHover) {
  const Linearization lin = HoverModel();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(4, 12);
  C(0, 0) = C(1, 1) = C(2, 2) = C(3, 8) = 1;  // x, y, z, ψ
  const AugmentedSystem a = LqiAugment(lin.A, lin.B, C);
  ASSERT_EQ(a.A.rows(), 16);
  EXPECT_EQ(a.A.topLeftCorner(12, 12), Eigen::MatrixXd(lin.A));
  EXPECT_EQ(a.A.bottomLeftCorner(4, 12), C);
  EXPECT_EQ(a.A.rightCols(4).norm(), 0.0);
  EXPECT_EQ(a.B.bottomRows(4).norm(), 0.0);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(16, 16);
  Q.topLeftCorner(12, 12) = HoverQ();
  const RiccatiSolution s = Care(a.A, a.B, Q, HoverR());
  for (Eigen::Index i = 0; i < 16; ++i) EXPECT_LT(s.E[i].real(), 0);  // the integrators are stabilised
}

TEST(PlacePoles, SingleInputMatchesOctavePlace) {
  // Single input: the gain is unique (Ackermann), so ours and SB01BD's must agree.
  Eigen::MatrixXd A(3, 3), B(3, 1);
  A << 0, 1, 0, 0, 0, 1, 2, -1, 0.5;
  B << 0, 0, 1;
  Eigen::VectorXcd p(3);
  p << cd(-1, 0), cd(-2, 1.5), cd(-2, -1.5);
  const PolePlacement pp = PlacePoles(A, B, p);
  const Eigen::MatrixXd K_oct = OctaveMatrix(fmt::format("pkg load control; disp_matrix(place({}, {}, [-1, -2+1.5i, -2-1.5i]))",
                                                         OctaveLiteral(A), OctaveLiteral(B)));
  EXPECT_LT(Rel(pp.K, K_oct), 1e-12);  // a 3×3 companion form: rounding only
  EXPECT_LT(pp.max_relative_error, 1e-12);
}

TEST(PlacePoles, MultiInputAchievesTheSameSpectrumAsOctavePlace) {
  Eigen::MatrixXd A(4, 4), B(4, 2);
  A << 0, 1, 0, 0, 3, 0, 0, 2, 0, 0, 0, 1, 0, -2, 0, 0;
  B << 0, 0, 1, 0, 0, 0, 0, 1;
  Eigen::VectorXcd p(4);
  p << cd(-1, 0), cd(-2, 0), cd(-3, 1), cd(-3, -1);
  const PolePlacement pp = PlacePoles(A, B, p);
  // The gain is not unique for m > 1: compare what matters, the achieved spectra (sorted).
  const Eigen::MatrixXd K_oct = OctaveMatrix(fmt::format("pkg load control; disp_matrix(place({}, {}, [-1 -2 -3+1i -3-1i]))",
                                                         OctaveLiteral(A), OctaveLiteral(B)));
  const Eigen::VectorXcd e_oct = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K_oct).eigenvalues();
  for (Eigen::Index j = 0; j < 4; ++j) {
    double best = 1e300;
    for (Eigen::Index i = 0; i < 4; ++i) best = std::min(best, std::abs(e_oct[i] - pp.achieved[j]));
    EXPECT_LT(best, 1e-9) << j;  // both exact to rounding on this well-conditioned 4×4
  }
  EXPECT_LT(pp.max_relative_error, 1e-10);
}

TEST(PlacePoles, SucceedsOnTheHoverModelWhereSb01bdFails) {
  const Linearization lin = HoverModel();
  Eigen::VectorXcd p(12);
  p << cd(-2, 1.5), cd(-2, -1.5), cd(-2.5, 1.5), cd(-2.5, -1.5), -3, -3.5, -4, -6, -8, -10, -12, -14;
  const PolePlacement pp = PlacePoles(lin.A, lin.B, p);
  EXPECT_LT(pp.max_relative_error, 1e-8);  // verified inside to 1e-6; measured ~1e-12
  EXPECT_LT(pp.K.norm(), 1e5);             // a usable gain (SB01BD: ≈ 3e66)
  EXPECT_LT(pp.eigenvector_condition, 1e6);
  // Octave's place (SB01BD) on the same data: with these distinct poles it works here too (the
  // NUMERICS.md failure needs other pole sets); both must reach the same spectrum.
  const Eigen::MatrixXd K_oct = OctaveMatrix(fmt::format("pkg load control; disp_matrix(place({}, {}, {}))",
                                                         OctaveLiteral(lin.A), OctaveLiteral(lin.B),
                                                         "[-2+1.5i -2-1.5i -2.5+1.5i -2.5-1.5i -3 -3.5 -4 -6 -8 -10 -12 -14]"));
  ASSERT_EQ(K_oct.rows(), 5);
  const Eigen::VectorXcd e_oct = Eigen::EigenSolver<Eigen::MatrixXd>(lin.A - lin.B * K_oct).eigenvalues();
  for (Eigen::Index j = 0; j < 12; ++j) {
    double best = 1e300;
    for (Eigen::Index i = 0; i < 12; ++i) best = std::min(best, std::abs(e_oct[i] - pp.achieved[j]));
    EXPECT_LT(best, 1e-6 * std::abs(pp.achieved[j])) << j;
  }
}

TEST(PlacePoles, ReportsWantedAndAchievedWhenItCannotPlace) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << -1, 0, 0, 1;
  B << 0, 1;  // the mode −1 is uncontrollable: a pole at −5 for it cannot be achieved
  Eigen::VectorXcd p(2);
  p << -5, -2;
  const std::string msg = RuntimeMessage([&] { PlacePoles(A, B, p); });
  EXPECT_NE(msg.find("wanted"), std::string::npos) << msg;
  EXPECT_NE(msg.find("achieved"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-5"), std::string::npos) << msg;
  Eigen::VectorXcd q(2);
  q << cd(-1, 1), cd(-2, 0);  // not closed under conjugation
  EXPECT_THROW(PlacePoles(A, B, q), std::invalid_argument);
}

}  // namespace
}  // namespace tiltrotor
