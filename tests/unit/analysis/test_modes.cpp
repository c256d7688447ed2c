// SPDX-License-Identifier: GPL-3.0-or-later
// Modes: eigenvalues vs Octave eig, ω_n / ζ / τ vs closed forms, participation factors vs Octave's
// right and left eigenvectors, and the clusters of the defective hover model.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../octave.hpp"
#include "../test_support.hpp"
#include "tiltrotor/analysis/linearize.hpp"
#include "tiltrotor/analysis/modes.hpp"
#include "tiltrotor/analysis/trim.hpp"

namespace tiltrotor {
namespace {

using cd = std::complex<double>;
using test::OctaveLiteral;
using test::OctaveMatrix;

/// Octave's eig(A) as complex numbers (disp_matrix of [real, imag]).
std::vector<cd> OctaveEig(const Eigen::MatrixXd& A) {
  const Eigen::MatrixXd e = OctaveMatrix("A = " + OctaveLiteral(A) + "; e = eig(A); disp_matrix([real(e), imag(e)])");
  std::vector<cd> out;
  for (Eigen::Index i = 0; i < e.rows(); ++i) out.emplace_back(e(i, 0), e(i, 1));
  return out;
}

/// Every eigenvalue of `want` is matched by a distinct one of `got` within rtol·max|λ| (a greedy
/// nearest match, so the order of the two lists does not matter).
void ExpectSameSpectrum(std::vector<cd> got, const std::vector<cd>& want, double rtol) {
  ASSERT_EQ(got.size(), want.size());
  double scale = 0;
  for (cd l : want) scale = std::max(scale, std::abs(l));
  for (cd w : want) {
    const auto it = std::min_element(got.begin(), got.end(), [&](cd a, cd b) { return std::abs(a - w) < std::abs(b - w); });
    EXPECT_LE(std::abs(*it - w), rtol * scale) << "Octave " << w << ", nearest " << *it;
    got.erase(it);
  }
}

void ExpectParticipationSumsToOne(const ModalAnalysis& modal) {
  for (const Mode& m : modal.modes) {
    EXPECT_NEAR(m.participation.sum(), 1.0, 1e-14) << m.eigenvalue;
    EXPECT_GE(m.participation.minCoeff(), 0.0);
  }
}

TEST(Modes, DampedOscillatorAndFirstOrderLag) {
  // [ẏ; ÿ] = [[0, 1], [−ω², −2ζω]] with ω = 2, ζ = 0.3, plus a lag ẋ3 = −0.5 x3 (τ = 2 s).
  const double wn = 2, zeta = 0.3;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  A.topLeftCorner(2, 2) << 0, 1, -wn * wn, -2 * zeta * wn;
  A(2, 2) = -0.5;
  const ModalAnalysis modal = AnalyzeModes(A);
  ASSERT_EQ(modal.modes.size(), 2u);
  const Mode& lag = modal.modes[0];  // least stable first: −0.5 > −0.6
  EXPECT_EQ(lag.kind, ModeKind::kReal);
  EXPECT_NEAR(lag.eigenvalue.real(), -0.5, 1e-15);
  EXPECT_NEAR(lag.time_constant, 2.0, 1e-14);
  EXPECT_NEAR(lag.damping_ratio, 1.0, 1e-15);
  EXPECT_NEAR(lag.participation[2], 1.0, 1e-15);  // decoupled: only x3
  const Mode& osc = modal.modes[1];
  EXPECT_EQ(osc.kind, ModeKind::kOscillatory);
  EXPECT_EQ(osc.dimension, 2);
  EXPECT_NEAR(osc.eigenvalue.real(), -zeta * wn, 1e-14);
  EXPECT_NEAR(osc.eigenvalue.imag(), wn * std::sqrt(1 - zeta * zeta), 1e-14);  // the Im > 0 member
  EXPECT_NEAR(osc.natural_frequency, wn, 1e-14);
  EXPECT_NEAR(osc.damping_ratio, zeta, 1e-14);
  EXPECT_NEAR(osc.time_constant, 1 / (zeta * wn), 1e-13);
  // Companion form: v = [1, λ], w ∝ [λ + 2ζω, 1] (w v = 2λ + 2ζω), so p_y/p_ẏ = |λ + 2ζω|/|λ| = 1.
  EXPECT_NEAR(osc.participation[0], 0.5, 1e-14);
  EXPECT_NEAR(osc.participation[1], 0.5, 1e-14);
  ExpectParticipationSumsToOne(modal);
  EXPECT_EQ(modal.eigenvalues.size(), 3u);
}

TEST(Modes, ParticipationMatchesOctaveLeftAndRightEigenvectors) {
  Eigen::MatrixXd A(5, 5);  // a coupled, diagonalizable matrix with a complex pair
  A << -1.0, 2.0, 0.0, 0.3, 0.0,  //
      -2.0, -0.5, 0.4, 0.0, 0.1,  //
      0.0, 0.3, -3.0, 1.0, 0.0,   //
      0.5, 0.0, 0.0, -4.0, 0.7,   //
      0.0, 0.2, 0.0, 0.0, -0.2;
  const ModalAnalysis modal = AnalyzeModes(A);
  ExpectSameSpectrum(modal.eigenvalues, OctaveEig(A), 1e-13);
  ExpectParticipationSumsToOne(modal);
  // Octave: [V, D, W] = eig(A) (W' A = D W'), p_ki = |V_ki W_ki| normalised per column.
  const Eigen::MatrixXd oct = OctaveMatrix("A = " + OctaveLiteral(A) + "; [V, D, W] = eig(A); P = abs(V .* W); "
                                           "P = P ./ sum(P, 1); disp_matrix([real(diag(D)).'; imag(diag(D)).'; P])");
  ASSERT_EQ(oct.rows(), 7);
  for (Eigen::Index j = 0; j < oct.cols(); ++j) {
    const cd l(oct(0, j), oct(1, j));
    const auto it = std::find_if(modal.modes.begin(), modal.modes.end(), [&](const Mode& m) {
      return std::abs(m.eigenvalue - l) < 1e-10 || std::abs(m.eigenvalue - std::conj(l)) < 1e-10;
    });
    ASSERT_NE(it, modal.modes.end()) << l;
    EXPECT_NE(it->kind, ModeKind::kCluster);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(it->participation[k], oct(2 + k, j), 1e-12) << l << " state " << k;
  }
}

TEST(Modes, ParticipationIsInvariantUnderStateScaling) {
  // Units: x → D⁻¹x changes A to D⁻¹AD, v to D⁻¹v and w to wD, so p_k = v_k w_k is unchanged.
  Eigen::MatrixXd A(4, 4);
  A << -0.3, 1.0, 0.0, 0.2, -1.0, -0.3, 0.5, 0.0, 0.0, 0.0, -2.0, 1.0, 0.1, 0.0, 0.0, -5.0;
  const Eigen::MatrixXd D = Eigen::Vector4d(1e3, 1.0, 1e-2, 7.0).asDiagonal();
  const ModalAnalysis a = AnalyzeModes(A), b = AnalyzeModes(D.inverse() * A * D);
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (std::size_t i = 0; i < a.modes.size(); ++i) {
    EXPECT_NEAR(std::abs(a.modes[i].eigenvalue - b.modes[i].eigenvalue), 0, 1e-12);
    EXPECT_LT((a.modes[i].participation - b.modes[i].participation).lpNorm<Eigen::Infinity>(), 1e-10);
  }
}

TEST(Modes, DefectiveChainIsOneCluster) {
  // ẋ_{k+1} = 50 x_k: one Jordan block of size 12 at 0. Its projector is I: every state 1/12.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12);
  for (int k = 0; k < 11; ++k) A(k + 1, k) = 50;
  const ModalAnalysis modal = AnalyzeModes(A);
  ASSERT_EQ(modal.modes.size(), 1u);
  const Mode& m = modal.modes[0];
  EXPECT_EQ(m.kind, ModeKind::kCluster);
  EXPECT_EQ(m.dimension, 12);
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(m.participation[k], 1.0 / 12, 1e-14);
  EXPECT_TRUE(std::isnan(m.damping_ratio));  // λ = 0
  EXPECT_TRUE(std::isinf(m.time_constant));
  EXPECT_EQ(DominantStates(m).size(), 12u);
}

TEST(Modes, HoverModesOfTheSpecVehicle) {
  const VehicleParams v = test::SpecVehicle();
  const HoverTrim trim = SolveHoverTrim(Model<double>(v, {}));
  const Linearization lin = Linearize(Model<AutoDiff16>(v, {}), trim.x, trim.u);
  const ModalAnalysis modal = AnalyzeModes(lin.A);
  ExpectSameSpectrum(modal.eigenvalues, OctaveEig(lin.A), 1e-10);
  ExpectParticipationSumsToOne(modal);
  ASSERT_EQ(modal.modes.size(), 2u);
  // Ten eigenvalues at 0 in integrator chains (P, V, Φ and r along the net rotor momentum H): one cluster.
  const Mode& chains = modal.modes[0];
  EXPECT_EQ(chains.kind, ModeKind::kCluster);
  EXPECT_EQ(chains.dimension, 10);
  // Its Ω part is the null vector H of J⁻¹[H]×, which leans only ~6e-5 rad off z_B (the ±0.76° trim
  // tilts): p and q take a share of 1.6e-5, r and the nine other states the rest, 10 % each.
  EXPECT_LT(chains.participation[9] + chains.participation[10], 1e-4);
  for (int k : {0, 1, 2, 3, 4, 5, 6, 7, 8, 11}) EXPECT_NEAR(chains.participation[k], 0.1, 2e-5) << k;  // ± that share
  // The gyroscopic pair: eig(J⁻¹[H]×) = 0, ±iω with ω² = HᵀJH/det J (det(λJ − [H]×) = λ(λ² det J + HᵀJH)).
  const Mode& gyro = modal.modes[1];
  EXPECT_EQ(gyro.kind, ModeKind::kOscillatory);
  Eigen::Vector3d H = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const RotorParams& r = v.rotors[static_cast<std::size_t>(i)];
    const double delta = i < 2 ? trim.u[3 + i] : 0.0;
    H += r.sigma * r.inertia * trim.u[i] * Eigen::Vector3d(std::sin(delta), 0, -std::cos(delta));
  }
  const Eigen::Matrix3d J = v.inertia;
  const double w_closed = std::sqrt(H.dot(J * H) / J.determinant());
  EXPECT_NEAR(gyro.natural_frequency, w_closed, 1e-12 * w_closed);  // ≈ 0.5415 rad/s (MODEL_SPEC §6: ±0.54i)
  EXPECT_NEAR(gyro.damping_ratio, 0.0, 1e-12);
  const std::vector<int> dom = DominantStates(gyro);
  ASSERT_EQ(dom.size(), 2u);  // the nutation moves p and q only
  EXPECT_EQ(std::min(dom[0], dom[1]), 9);
  EXPECT_EQ(std::max(dom[0], dom[1]), 10);
}

TEST(Modes, DominantStatesTakeTheLargestSharesFirst) {
  Mode m;
  m.participation = Eigen::Vector4d(0.07, 0.6, 0.03, 0.3);
  EXPECT_EQ(DominantStates(m), (std::vector<int>{1, 3, 0}));  // 0.03 < 5 %
  EXPECT_EQ(DominantStates(m, 0.5), (std::vector<int>{1}));
  EXPECT_EQ(DominantStates(m, 0.9), (std::vector<int>{1}));  // at least the largest
}

TEST(Modes, RejectsNonSquareOrNonFiniteMatrices) {
  try {
    AnalyzeModes(Eigen::MatrixXd::Zero(2, 3));
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("A is 2×3"), std::string::npos) << e.what();
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  A(0, 1) = INFINITY;
  EXPECT_THROW(AnalyzeModes(A), std::invalid_argument);
  EXPECT_THROW(AnalyzeModes(Eigen::MatrixXd::Identity(2, 2), 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace tiltrotor
