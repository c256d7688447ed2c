// SPDX-License-Identifier: GPL-3.0-or-later
// Controllability and observability: the AB01ND staircase, PBH, the raw Kalman rank and the
// Gramian on textbook systems with known answers and on the spec-example vehicle (MODEL_SPEC §6),
// cross-checked against Octave (rank(ctrb), isctrb, isobsv, lyap).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "../octave.hpp"
#include "../test_support.hpp"
#include "tiltrotor/analysis/controllability.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using test::OctaveLiteral;
using test::OctaveMatrix;

/// Octave's [rank(ctrb(A, B)); isctrb(A, B); ncont of isctrb]: the oracle of the three numbers.
Eigen::Vector3d OctaveControllability(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::MatrixXd r = OctaveMatrix("pkg load control; A = " + OctaveLiteral(A) + "; B = " + OctaveLiteral(B) +
                                         "; [c, nc] = isctrb(A, B); disp_matrix([rank(ctrb(A, B)); c; nc])");
  return r.size() == 3 ? Eigen::Vector3d(r(0), r(1), r(2)) : Eigen::Vector3d::Constant(-1);
}

/// The 12-state linearization of the spec-example vehicle (aero off) at (x, u).
Linearization SpecLinearization(const Vector12<double>& x, const Vector5d& u) {
  return Linearize(Model<AutoDiff16>(test::SpecVehicle(), {}), x, u);
}
Linearization SpecHover() {
  const HoverTrim trim = SolveHoverTrim(Model<double>(test::SpecVehicle(), {}));
  return SpecLinearization(trim.x, trim.u);
}

/// The chain of NUMERICS "Controllability": ẋ_1 = u, ẋ_{k+1} = 50 x_k (12 states).
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> TwelveChain() {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12), B = Eigen::MatrixXd::Zero(12, 1);
  for (int k = 0; k < 11; ++k) A(k + 1, k) = 50;
  B(0) = 1;
  return {A, B};
}

bool AllModesControllable(const StructuralAnalysis& s) {
  for (const ModeStructure& m : s.pbh)
    if (!m.controllable) return false;
  return true;
}

TEST(Controllability, DoubleIntegratorIsControllableByEveryTest) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const StructuralAnalysis s = AnalyzeStructure(A, B);
  EXPECT_EQ(s.controllability.dim, 2);
  EXPECT_EQ(s.controllability.block_sizes, (std::vector<int>{1, 1}));  // controllability index 2
  EXPECT_TRUE(s.controllability.hidden_eigenvalues.empty());
  EXPECT_EQ(s.kalman.rank, 2);
  EXPECT_TRUE(AllModesControllable(s));
  EXPECT_TRUE(s.notes.empty());
  EXPECT_DOUBLE_EQ(s.controllability.tolerance, 4 * std::numeric_limits<double>::epsilon());  // n²·ε
  // Balanced pair: [[0, 1], [0, 0]], [0; 1] is already balanced, so B1 = 1 and A21 = 1: margin 1/√2.
  EXPECT_NEAR(s.controllability.margin, 1 / std::sqrt(2.0), 1e-15);
  const Eigen::Vector3d oct = OctaveControllability(A, B);
  EXPECT_EQ(oct, Eigen::Vector3d(2, 1, 2));
}

TEST(Controllability, TwoIdenticalIntegratorsOnOneInputHideEigenvalueZero) {
  // ẋ1 = u, ẋ2 = u: x1 − x2 never changes. NCONT = 1 and the uncontrollable eigenvalue is 0.
  const Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, 2);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(2, 1);
  const StructuralAnalysis s = AnalyzeStructure(A, B);
  EXPECT_EQ(s.controllability.dim, 1);
  ASSERT_EQ(s.controllability.hidden_eigenvalues.size(), 1u);
  EXPECT_EQ(s.controllability.hidden_eigenvalues[0], std::complex<double>(0, 0));
  EXPECT_EQ(s.kalman.rank, 1);
  ASSERT_EQ(s.modal.modes.size(), 1u);  // the repeated eigenvalue 0 is one cluster
  EXPECT_EQ(s.pbh[0].controllability_margin, 0.0);  // [0 0 1; 0 0 1] has rank 1 exactly
  EXPECT_FALSE(s.pbh[0].controllable);
  EXPECT_TRUE(s.notes.empty());  // staircase and PBH agree
  EXPECT_EQ(OctaveControllability(A, B), Eigen::Vector3d(1, 0, 1));
}

TEST(Controllability, UncontrollableModeIsNamedWithItsEigenvalue) {
  // Three decoupled first-order lags; the input does not reach the λ = −2 one.
  Eigen::MatrixXd A = Eigen::Vector3d(-1, -2, -3).asDiagonal(), B(3, 1);
  B << 1, 0, 1;
  const StructuralAnalysis s = AnalyzeStructure(A, B);
  EXPECT_EQ(s.controllability.dim, 2);
  ASSERT_EQ(s.controllability.hidden_eigenvalues.size(), 1u);
  EXPECT_NEAR(std::abs(s.controllability.hidden_eigenvalues[0] - (-2.0)), 0, 1e-15);
  ASSERT_EQ(s.modal.modes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)  // PBH flags exactly the λ = −2 mode
    EXPECT_EQ(s.pbh[i].controllable, s.modal.modes[i].eigenvalue.real() != -2.0) << s.modal.modes[i].eigenvalue;
  EXPECT_TRUE(s.notes.empty());
  // Hurwitz but uncontrollable: the Gramian exists and is singular.
  ASSERT_TRUE(s.gramian.available);
  EXPECT_EQ(s.gramian.condition, std::numeric_limits<double>::infinity());
  EXPECT_EQ(OctaveControllability(A, B), Eigen::Vector3d(2, 0, 2));
}

TEST(Controllability, TwelveChainRankOfCtrbSaysNineStaircaseAndPbhSayTwelve) {
  const auto [A, B] = TwelveChain();
  const StructuralAnalysis s = AnalyzeStructure(A, B);
  // ctrb = diag(1, 50, …, 50¹¹): with tolerance 12·ε·50¹¹ = 1.3e4 only 50³ … 50¹¹ count.
  EXPECT_EQ(s.kalman.rank, 9);
  EXPECT_NEAR(s.kalman.tolerance, 12 * std::numeric_limits<double>::epsilon() * std::pow(50.0, 11), 1e-3);
  EXPECT_EQ(s.controllability.dim, 12);
  EXPECT_EQ(s.controllability.block_sizes, std::vector<int>(12, 1));
  EXPECT_TRUE(AllModesControllable(s));
  EXPECT_GT(s.pbh[0].controllability_margin, 1e-2);  // far from the PBH tolerance (measured 3.2e-2)
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("rank(ctrb) = 9 but the staircase gives 12"), std::string::npos) << s.notes[0];
  // Octave: the same raw rank, and isctrb (AB01OD staircase) says controllable.
  EXPECT_EQ(OctaveControllability(A, B), Eigen::Vector3d(9, 1, 12));
}

TEST(Controllability, HoverTrimOfTheSpecVehicleIsControllable) {
  const Linearization lin = SpecHover();
  const StructuralAnalysis s = AnalyzeStructure(lin.A, lin.B);
  EXPECT_EQ(s.controllability.dim, 12);
  // rank B = 5, then the five chains need one more step and pitch/roll two more.
  EXPECT_EQ(s.controllability.block_sizes, (std::vector<int>{5, 5, 1, 1}));
  EXPECT_EQ(s.kalman.rank, 12);
  EXPECT_EQ(s.observability.dim, 12);  // C = I
  EXPECT_TRUE(AllModesControllable(s));
  for (const ModeStructure& m : s.pbh) EXPECT_GT(m.controllability_margin, 1e-4);  // measured ≥ 7.6e-4
  EXPECT_GT(s.controllability.margin, 1e-4);                                       // measured 2.4e-4
  EXPECT_TRUE(s.notes.empty());
  EXPECT_FALSE(s.gramian.available);  // nine integrators: not Hurwitz
  EXPECT_NE(s.gramian.reason.find("not Hurwitz"), std::string::npos) << s.gramian.reason;
  EXPECT_EQ(OctaveControllability(lin.A, lin.B), Eigen::Vector3d(12, 1, 12));
}

TEST(Controllability, StoppedRotorsHaveNoInputAuthority) {
  // MODEL_SPEC §6: at u = 0, d(kω²)/dω = 0 and T sin δ = 0, so B ≡ 0 exactly and NCONT = 0.
  const Linearization lin = SpecLinearization(Vector12<double>::Zero(), Vector5d::Zero());
  EXPECT_TRUE(lin.B.isZero(0.0));
  const StructuralAnalysis s = AnalyzeStructure(lin.A, lin.B);
  EXPECT_EQ(s.controllability.dim, 0);
  EXPECT_EQ(s.controllability.hidden_eigenvalues.size(), 12u);
  for (auto l : s.controllability.hidden_eigenvalues) EXPECT_EQ(l, std::complex<double>(0, 0));  // nilpotent A
  EXPECT_EQ(s.kalman.rank, 0);
  for (const ModeStructure& m : s.pbh) EXPECT_FALSE(m.controllable);
  EXPECT_TRUE(s.notes.empty());
  EXPECT_EQ(OctaveControllability(lin.A, lin.B), Eigen::Vector3d(0, 0, 0));
}

TEST(Controllability, HoverWithoutTiltInputsIsUncontrollableAtZero) {
  // Only ω_l, ω_r, ω_b (thesis [104]–[106]). Exactly: at hover A has rank 8 (x, y, z, ψ never
  // appear in f), so [A − 0·I, B] has rank ≤ 8 + 3 = 11 < 12: λ = 0 is uncontrollable (PBH).
  const Linearization lin = SpecHover();
  const Eigen::MatrixXd B3 = lin.B.leftCols(3);
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(lin.A).rank(), 8);
  const StructuralAnalysis s = AnalyzeStructure(lin.A, B3);
  EXPECT_EQ(s.kalman.rank, 11);  // ctrb's singular values: 3.7 … 1.6e-2, 4.5e-9, 4.3e-18
  ASSERT_FALSE(s.pbh.empty());
  const ModalAnalysis& md = s.modal;
  for (std::size_t i = 0; i < md.modes.size(); ++i) {
    if (md.modes[i].eigenvalue == std::complex<double>(0, 0)) {
      EXPECT_LT(s.pbh[i].controllability_margin, 1e-15);  // measured 7.5e-18: zero to rounding
      EXPECT_FALSE(s.pbh[i].controllable);
    } else {
      EXPECT_TRUE(s.pbh[i].controllable);  // the gyroscopic pair ±0.54i
    }
  }
  // The staircase with AB01ND's n²ε tolerance accepts a last sub-diagonal block at rounding level
  // (4.9e-12 relative) and reports 12, as Octave's isctrb does; the notes flag both disagreements.
  EXPECT_EQ(s.controllability.dim, 12);
  EXPECT_LT(s.controllability.margin, 1e-10);
  ASSERT_EQ(s.notes.size(), 2u);
  EXPECT_NE(s.notes[0].find("rank(ctrb) = 11 but the staircase gives 12"), std::string::npos) << s.notes[0];
  EXPECT_NE(s.notes[1].find("by PBH only [0]"), std::string::npos) << s.notes[1];
  // A tolerance above that block's level gives NCONT ≤ 11, consistent with PBH and the Kalman rank.
  EXPECT_LE(ControllabilityStaircase(lin.A, B3, 1e-10).dim, 11);
  EXPECT_EQ(OctaveControllability(lin.A, B3), Eigen::Vector3d(11, 1, 12));
}

TEST(Controllability, WithoutKinematicRowsOnlyRankBIsReachable) {
  // MODEL_SPEC §6: with Ṗ and Φ̇ left out of f (thesis [95]) the reachable space is range B (5).
  const Linearization lin = SpecHover();
  Eigen::MatrixXd A = lin.A;
  for (int row : {0, 1, 2, 6, 7, 8}) A.row(row).setZero();
  const StructuralAnalysis s = AnalyzeStructure(A, lin.B);
  EXPECT_EQ(s.controllability.dim, 5);
  EXPECT_EQ(s.controllability.block_sizes, std::vector<int>{5});
  EXPECT_EQ(s.kalman.rank, 5);
  ASSERT_EQ(s.controllability.hidden_eigenvalues.size(), 7u);
  for (auto l : s.controllability.hidden_eigenvalues) EXPECT_LT(std::abs(l), 1e-8) << l;  // all zero (defective)
  EXPECT_TRUE(s.notes.empty());
  EXPECT_EQ(OctaveControllability(A, lin.B), Eigen::Vector3d(5, 0, 5));
}

TEST(Observability, ByDualityOnTheDoubleIntegrator) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const Eigen::MatrixXd position = (Eigen::MatrixXd(1, 2) << 1, 0).finished();
  const Eigen::MatrixXd velocity = (Eigen::MatrixXd(1, 2) << 0, 1).finished();
  EXPECT_EQ(ObservabilityStaircase(A, position).dim, 2);
  const Staircase v = ObservabilityStaircase(A, velocity);  // the position is never seen
  EXPECT_EQ(v.dim, 1);
  ASSERT_EQ(v.hidden_eigenvalues.size(), 1u);
  EXPECT_EQ(v.hidden_eigenvalues[0], std::complex<double>(0, 0));
  const StructuralAnalysis s = AnalyzeStructure(A, B, velocity);
  ASSERT_EQ(s.pbh.size(), 1u);
  EXPECT_FALSE(s.pbh[0].observable);
  EXPECT_TRUE(s.pbh[0].controllable);
  const Eigen::MatrixXd oct = OctaveMatrix("pkg load control; A = " + OctaveLiteral(A) +
                                           "; disp_matrix([isobsv(A, [1 0]); isobsv(A, [0 1])])");
  EXPECT_EQ(oct, Eigen::MatrixXd(Eigen::Vector2d(1, 0)));
}

TEST(Observability, HoverMeasuringOnlyTheBodyRates) {
  // A gyro alone (C = rows p, q, r) sees neither the position nor the velocity nor the attitude.
  const Linearization lin = SpecHover();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(3, 12);
  for (int k = 0; k < 3; ++k) C(k, 9 + k) = 1;
  const StructuralAnalysis s = AnalyzeStructure(lin.A, lin.B, C);
  const Eigen::MatrixXd oct = OctaveMatrix("pkg load control; A = " + OctaveLiteral(lin.A) + "; C = " +
                                           OctaveLiteral(C) + "; [o, no] = isobsv(A, C); disp_matrix([o; no])");
  ASSERT_EQ(oct.size(), 2);
  EXPECT_EQ(oct(0), 0);
  EXPECT_EQ(s.observability.dim, static_cast<int>(oct(1)));
  EXPECT_EQ(s.observability.dim, 3);  // Ω̇ depends on Ω only at hover: the rates are all that is seen
  EXPECT_EQ(s.observability.hidden_eigenvalues.size(), 9u);
}

TEST(Gramian, DiagonalPairMatchesTheClosedForm) {
  // A = diag(−1, −2), B = [1; 1]: W_ij = 1/(−λ_i − λ_j) = [[1/2, 1/3], [1/3, 1/4]].
  const Eigen::MatrixXd A = Eigen::Vector2d(-1, -2).asDiagonal();
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(2, 1);
  const Gramian g = ControllabilityGramian(A, B);
  ASSERT_TRUE(g.available) << g.reason;
  const Eigen::Matrix2d W_exact = (Eigen::Matrix2d() << 1.0 / 2, 1.0 / 3, 1.0 / 3, 1.0 / 4).finished();
  EXPECT_LT((g.W - W_exact).norm(), 1e-15);
  // cond = λ_max/λ_min of the 2×2: λ = (tr ± √(tr² − 4 det))/2, tr = 3/4, det = 1/72.
  const double tr = 0.75, det = 1.0 / 72, root = std::sqrt(tr * tr - 4 * det);
  EXPECT_NEAR(g.condition, (tr + root) / (tr - root), 1e-12 * g.condition);
}

TEST(Gramian, CoupledStablePairMatchesOctaveLyap) {
  Eigen::MatrixXd A(3, 3), B(3, 2);
  A << -1.0, 2.0, 0.5, -3.0, -4.0, 1.0, 0.2, 0.0, -0.7;
  B << 1.0, 0.0, 0.3, 2.0, -1.0, 0.5;
  const Gramian g = ControllabilityGramian(A, B);
  ASSERT_TRUE(g.available) << g.reason;
  EXPECT_LT((A * g.W + g.W * A.transpose() + B * B.transpose()).norm(), 1e-13);  // the Lyapunov residual
  const Eigen::MatrixXd oct = OctaveMatrix("pkg load control; A = " + OctaveLiteral(A) + "; B = " + OctaveLiteral(B) +
                                           "; W = lyap(A, B*B'); disp_matrix([W(:); cond(W)])");
  ASSERT_EQ(oct.size(), 10);
  EXPECT_LT((g.W.reshaped() - oct.topRows(9)).norm(), 1e-12 * g.W.norm());
  EXPECT_NEAR(g.condition, oct(9), 1e-9 * oct(9));
}

TEST(Gramian, NotAvailableForAnUnstableOrMarginalA) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0.5, 0, 0, -1;
  B << 1, 1;
  const Gramian g = ControllabilityGramian(A, B);
  EXPECT_FALSE(g.available);
  EXPECT_NE(g.reason.find("not Hurwitz (max Re λ = 0.5)"), std::string::npos) << g.reason;
}

TEST(Controllability, RejectsMismatchedOrNonFiniteInputs) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  try {
    AnalyzeStructure(A, Eigen::MatrixXd::Ones(2, 1));
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("B has 2 rows, expected 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(AnalyzeStructure(A, Eigen::MatrixXd::Ones(3, 1), Eigen::MatrixXd::Ones(1, 2)), std::invalid_argument);
  EXPECT_THROW(ControllabilityStaircase(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Ones(2, 1)), std::invalid_argument);
  Eigen::MatrixXd bad = A;
  bad(1, 1) = std::nan("");
  EXPECT_THROW(PbhMargins(bad, Eigen::MatrixXd::Ones(3, 1), {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace tiltrotor
